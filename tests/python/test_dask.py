"""gannet.dask.sweep on a real LocalCluster of worker processes: the frame equals the one
process's sweep (and so the CLI's results.csv: test_package.py), each run once, with a worker
killed mid-sweep, and a sweep given a folder resumes without redoing its finished batches."""

import json
import os
import signal
import sys
import threading
import time

import numpy as np
import pandas.testing as pdt
import pytest
from distributed import Client, LocalCluster

import gannet
import gannet.dask

# 3 cones x 4 springs x 5 speeds x 10 body lengths = 600 runs, in 60 batches.
SPEC = {
    "base": {"nose": {"beta_deg": 60}, "entry": {"speed": 3.1}},
    "grid": {
        "nose.beta_deg": [30, 45, 60],
        "projectile.spring": ["rigid", "firm", "soft", "20000"],
        "entry.speed": [1.5, 2.2, 3.1, 4.2, 5.4],
        "nose.h_body": [0.05 * k for k in range(1, 11)],
    },
}
RUNS = 600


@pytest.fixture(scope="module")
def client():
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as cluster, Client(cluster) as c:
        yield c


@pytest.fixture(scope="module")
def expected():
    return gannet.sweep(SPEC)


def test_the_cluster_s_frame_is_the_sweep_s(client, expected):
    got = gannet.dask.sweep(SPEC, client, batches=60)
    assert len(got) == RUNS
    pdt.assert_frame_equal(got, expected, check_exact=True)


def test_a_worker_killed_mid_sweep_still_gives_every_run_once(client, expected, tmp_path):
    pids = list(client.run(os.getpid).values())
    out = tmp_path / "batches"
    seen = {}

    def kill_after_some_batches():
        # Wait until a few batches are in, then kill one worker process outright.
        while len(list(out.glob("batch-*.npz"))) < 3:
            time.sleep(0.005)
        seen["before"] = len(list(out.glob("batch-*.npz")))
        os.kill(pids[0], signal.SIGKILL)

    killer = threading.Thread(target=kill_after_some_batches, daemon=True)
    killer.start()
    got = gannet.dask.sweep(SPEC, client, out=out, batches=60)
    killer.join(timeout=60)
    assert "before" in seen and seen["before"] < 60, "the kill came after the sweep"
    assert pids[0] not in client.run(os.getpid).values()
    pdt.assert_frame_equal(got, expected, check_exact=True)


def test_a_sweep_with_a_folder_resumes_from_its_finished_batches(client, expected, tmp_path):
    out = tmp_path / "resume"
    first = gannet.dask.sweep(SPEC, client, out=out, batches=12)
    pdt.assert_frame_equal(first, expected, check_exact=True)
    files = sorted(out.glob("batch-*.npz"))
    assert len(files) == 12
    # Drop half the batches and mark one that stays: a resumed sweep reruns the dropped ones
    # and reads the marked one back as it is (a rerun would overwrite the mark).
    for f in files[::2]:
        f.unlink()
    kept = files[1]
    with np.load(kept) as z:
        batch = {name: z[name] for name in z.files}
    batch["values"][-1, 0] = 12345  # the last metric of the batch's first run
    with open(kept, "wb") as f:
        np.savez(f, **batch)
    again = gannet.dask.sweep(SPEC, client, out=out, batches=99)  # the folder's split wins
    assert len(again) == RUNS
    row = json.loads((out / "manifest.json").read_text())["batches"][1][0]  # batch 2's first
    assert again.iloc[row, -1] == 12345
    again.iloc[row, -1] = first.iloc[row, -1]
    pdt.assert_frame_equal(again, first, check_exact=True)
    with pytest.raises(gannet.ScenarioError, match="another sweep"):
        gannet.dask.sweep({**SPEC, "grid": {"nose.beta_deg": [45]}}, client, out=out)
    # A manifest whose batches are not a split of the sweep's runs is refused, not trusted.
    manifest = out / "manifest.json"
    for batches in ([[0, 300], [301, 600]], 12, [[0, 600, 2]], [[0, 600, 1], [0, 600, 1]],
                    [[0, 600, 0]], [[0, 300, 1], [300, 300, 1], [300, 600, 1]], [],
                    [[0, 10**12, 1]], [[0.5, 600, 1]], [["0", "600", True]]):
        m = json.loads(manifest.read_text())
        manifest.write_text(json.dumps({**m, "batches": batches}))
        with pytest.raises(gannet.ScenarioError, match="no split of this sweep's 600 runs"):
            gannet.dask.sweep(SPEC, client, out=out)


@pytest.mark.parametrize("runs, count", [(600, 16), (20000, 16), (17, 16), (16, 16), (5, 1)])
def test_a_sweep_s_runs_are_dealt_into_batches_each_run_once(runs, count):
    batches = [list(range(*b)) for b in gannet.dask._split(runs, count)]
    assert len(batches) == count
    assert sorted(i for b in batches for i in b) == list(range(runs)), "each run once"
    assert all(i % count == k for k, b in enumerate(batches) for i in b), "dealt like cards"
    sizes = [len(b) for b in batches]
    assert min(sizes) >= 1 and max(sizes) - min(sizes) <= 1, sizes


def test_a_rapier_sweep_on_the_cluster_is_the_sweep_s(client):
    from test_package import RAPIER

    expected = gannet.sweep(RAPIER)
    got = gannet.dask.sweep(RAPIER, client, batches=3)
    pdt.assert_frame_equal(got, expected, check_exact=True)
    # The engine given to the cluster's sweep reaches its workers.
    one_d = {k: v for k, v in RAPIER.items() if k != "engine"}
    pdt.assert_frame_equal(
        gannet.dask.sweep(one_d, client, batches=2, engine="rapier"), expected, check_exact=True
    )


def test_a_bad_run_is_refused_with_the_cli_s_message(client, cli, tmp_path):
    # The second run is bad: found by the client's check or by a worker, whichever is first.
    bad = {**SPEC, "grid": {"nose.beta_deg": [45, 60], "entry.speed": [3.1, -2]}}
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.dask.sweep(bad, client, out=tmp_path / "bad", batches=4)
    f = tmp_path / "bad.toml"
    f.write_text('[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n'
                 '"nose.beta_deg" = [45, 60]\n"entry.speed" = [3.1, -2]\n')
    assert str(e.value) == cli.error("sweep", f, "--out", tmp_path / "o", "--no-plots")
    assert not list((tmp_path / "bad").glob("batch-*.npz")), "no batch of a bad sweep is kept"


# Runs in the grid's key order (entry.speed, then nose.beta_deg fastest), three batches of
# three: the first all good (the sweep is read with its first run built), each of the others
# all bad; the sweep's first bad run is run 3, (-2, 45).
BAD = {**SPEC, "grid": {"nose.beta_deg": [45, 60, 80], "entry.speed": [3.1, -2, -3]}}
BAD_TOML = ('[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n'
            '"nose.beta_deg" = [45, 60, 80]\n"entry.speed" = [3.1, -2, -3]\n')


def test_a_bad_run_a_worker_meets_is_refused_as_the_cli_refuses_it(
    client, cli, tmp_path, monkeypatch
):
    # Without the client's check, the workers meet the bad runs; whichever batch fails first,
    # the error is the sweep's first bad run's, and nothing of the sweep stays in its folder.
    monkeypatch.setattr(gannet.dask._Check, "run", lambda self: None)
    out = tmp_path / "bad"
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.dask.sweep(BAD, client, out=out, batches=3)
    f = tmp_path / "bad.toml"
    f.write_text(BAD_TOML)
    assert str(e.value) == cli.error("sweep", f, "--out", tmp_path / "o", "--no-plots")
    assert "run [entry.speed=-2, nose.beta_deg=45]" in str(e.value)
    assert sorted(p.name for p in out.iterdir()) == [], "a bad sweep's folder keeps nothing"


def test_the_client_s_check_cancels_the_batches_when_it_finds_a_bad_run(client, cli, tmp_path):
    from distributed import Event

    release = Event("gannet-test-release", client=client)
    # A batch that would run until released: only the check can end it in time.
    waiting = client.submit(lambda: Event("gannet-test-release").wait(60), pure=False)
    runs, spec_json = gannet._gannet.sweep_read(None, json.dumps(BAD), None)
    check = gannet.dask._Check(client, spec_json, runs, [waiting])
    check.start()
    check.join(timeout=60)
    release.set()
    assert not check.is_alive()
    assert isinstance(check.error, gannet.ScenarioError)
    f = tmp_path / "bad.toml"
    f.write_text(BAD_TOML)
    assert str(check.error) == cli.error("sweep", f, "--out", tmp_path / "o", "--no-plots")
    assert waiting.cancelled()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="a thread's nice is Linux's")
def test_the_client_s_check_runs_at_the_lowest_priority(client, monkeypatch):
    seen = []

    def record(spec_json, start, end):
        seen.append(os.getpriority(os.PRIO_PROCESS, threading.get_native_id()))
        return end - start

    monkeypatch.setattr(gannet.dask._gannet, "sweep_check", record)
    before = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())
    runs, spec_json = gannet._gannet.sweep_read(None, json.dumps(SPEC), None)
    check = gannet.dask._Check(client, spec_json, runs, [])
    check.start()
    check.join(timeout=60)
    assert check.error is None and seen and set(seen) == {19}
    assert os.getpriority(os.PRIO_PROCESS, threading.get_native_id()) == before, "only its thread"


def test_an_error_that_is_no_bad_run_keeps_the_folder_to_resume(
    client, expected, tmp_path, monkeypatch
):
    out = tmp_path / "keep"
    gannet.dask.sweep(SPEC, client, out=out, batches=6)
    for f in sorted(out.glob("batch-*.npz"))[::2]:
        f.unlink()

    def broken(spec_json, start, end, step):  # a worker's trouble that no run of the sweep causes
        import gannet

        raise gannet.ScenarioError("a worker's own trouble")

    with monkeypatch.context() as m:
        m.setattr(gannet.dask, "run_batch", broken)
        with pytest.raises(gannet.ScenarioError, match="a worker's own trouble"):
            gannet.dask.sweep(SPEC, client, out=out, batches=6)
    assert len(list(out.glob("batch-*.npz"))) == 3 and (out / "manifest.json").is_file()
    pdt.assert_frame_equal(gannet.dask.sweep(SPEC, client, out=out), expected, check_exact=True)


# Batches of runs dealt from 8 (batches=2): one batch holds every run of the first case, which
# leaves nose.h_body empty, the other every run of the second, which leaves entry.speed empty.
MIX_TOML = ('[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n'
            '"nose.beta_deg" = [45, 60]\n"projectile.spring" = ["rigid", "2000"]\n'
            '[[cases]]\n"entry.speed" = 2.2\n[[cases]]\n"nose.h_body" = 0.3\n')


def test_batches_whose_text_columns_differ_make_the_cli_s_frame(client, cli, tmp_path):
    f = tmp_path / "mix.toml"
    f.write_text(MIX_TOML)
    cli.ok("sweep", f, "--out", tmp_path / "o", "--no-plots")
    expected = gannet._read_csv((tmp_path / "o" / "results.csv").read_bytes())
    got = gannet.dask.sweep(f, client, batches=2)
    pdt.assert_frame_equal(got, expected, check_exact=True)
    assert got["nose.h_body"].isna().sum() == 4 and got["entry.speed"].isna().sum() == 4


def test_a_folder_in_a_missing_one_is_refused_as_the_cli_s_out(client, cli, tmp_path):
    out = tmp_path / "missing" / "batches"
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.dask.sweep(SPEC, client, out=out)
    f = tmp_path / "good.toml"
    f.write_text(BAD_TOML.replace("-2, -3", "2.2, 4.2"))
    refused = cli.error("sweep", f, "--out", out, "--no-plots")
    assert str(e.value) == refused.replace("--out", "out"), refused
    assert not (tmp_path / "missing").exists()


@pytest.mark.parametrize("runs", [600, 100_000])
def test_the_client_s_check_covers_every_run_in_few_calls(client, monkeypatch, runs):
    calls = []
    monkeypatch.setattr(
        gannet.dask._gannet, "sweep_check", lambda s, a, b: calls.append((a, b)) or b - a
    )
    check = gannet.dask._Check(client, "{}", runs, [])
    check.start()
    check.join(timeout=60)
    assert calls[0][0] == 0 and calls[-1][1] >= runs
    assert all(b == c for (_, b), (c, _) in zip(calls, calls[1:])), "in order, each run once"
    assert len(calls) <= gannet.dask.CHECK_CALLS, "the sweep read a bounded number of times"


def test_without_a_client_a_local_cluster_runs_it(expected):
    small = {**SPEC, "grid": {"nose.beta_deg": [45, 60], "entry.speed": [2.2, 5.4]}}
    pdt.assert_frame_equal(gannet.dask.sweep(small), gannet.sweep(small), check_exact=True)


def test_more_batches_than_runs_are_one_per_run_and_none_is_refused(client):
    small = {"base": SPEC["base"], "grid": {"entry.speed": [2.2, 3.1, 4.2]}}
    pdt.assert_frame_equal(gannet.dask.sweep(small, client, batches=50), gannet.sweep(small))
    for bad in (0, -3, 2.5):
        with pytest.raises(ValueError, match="batches"):
            gannet.dask.sweep(small, client, batches=bad)
