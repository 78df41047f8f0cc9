"""Times two sweeps four ways each: the CLI's `gannet sweep` on one thread and on two
(RAYON_NUM_THREADS), and gannet.dask.sweep on gannet.dask.local_cluster's LocalCluster of 1
and of 2 single-threaded worker processes (the cluster's start not counted), in interleaved
rounds, each round's ratios taken within it. The sweeps: 20,000 1-D drops, and 240 3-D drops
in the rapier scene (oblique, bending). Each frame is checked equal to the CLI's results.csv.
Prints the machine's load (`uptime`) before every figure and Markdown tables per sweep for
docs/benchmarks.md.

    .venv/bin/python scripts/bench-sweep.py target/release/gannet [both|1d|rapier] [ROUNDS=3]
"""

import subprocess
import sys
import tempfile
import time
from statistics import median
from pathlib import Path

import gannet
import gannet.dask
from distributed import Client

# 10 cones x 10 springs x 10 speeds x 20 body lengths = 20,000 runs.
ONE_D = {
    "base": {"nose": {"beta_deg": 60}, "entry": {"speed": 3.1}, "run": {"duration": 0.05}},
    "grid": {
        "nose.beta_deg": [20 + 6 * k for k in range(10)],
        "projectile.spring": ["rigid"] + [str(1000 * (2 + 3 * k)) for k in range(9)],
        "entry.speed": [1.0 + 0.5 * k for k in range(10)],
        "nose.h_body": [0.05 + 0.02 * k for k in range(20)],
    },
}

# 3 cones x 2 springs x 5 tilts x 2 sideways speeds x 2 bending stiffnesses x 2 speeds = 240
# drops of 20 ms in the rapier scene, in steps of 10 us (2,000 steps each).
RAPIER = {
    "engine": "rapier",
    "base": {
        "nose": {"beta_deg": 45, "cross_flow_drag": 1.0},
        "entry": {"speed": 3.1},
        "projectile": {"spring": "firm", "bending_damping": 0.05},
        "run": {"duration": 0.02},
    },
    "grid": {
        "nose.beta_deg": [30, 45, 60],
        "projectile.spring": ["firm", "soft"],
        "entry.tilt_deg": [0, 5, 10, 15, 20],
        "entry.sideways_speed": [0.0, 1.0],
        "projectile.bending_stiffness": [2.0, 200.0],
        "entry.speed": [2.2, 5.4],
    },
}


def toml(spec) -> str:
    def v(x):
        return f'"{x}"' if isinstance(x, str) else repr(x)

    lines = [f'engine = "{spec["engine"]}"'] if "engine" in spec else []
    lines.append("[base]")
    for table, fields in spec["base"].items():
        lines.append(f"{table} = {{ " + ", ".join(f"{k} = {v(x)}" for k, x in fields.items()) + " }")
    lines.append("[grid]")
    for key, values in spec["grid"].items():
        lines.append(f'"{key}" = [' + ", ".join(v(x) for x in values) + "]")
    return "\n".join(lines) + "\n"


def load() -> str:
    """The load averages of `uptime` (1, 5 and 15 minutes)."""
    out = subprocess.run(["uptime"], capture_output=True, text=True).stdout
    return out.rsplit("load average:", 1)[-1].strip()


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def cli(binary: str, file: Path, out: Path, threads: str) -> float:
    env = {"RAYON_NUM_THREADS": threads, "PATH": "/usr/bin:/bin"}
    cmd = [binary, "sweep", str(file), "--out", str(out), "--no-plots"]
    seconds, _ = timed(lambda: subprocess.run(cmd, env=env, check=True, capture_output=True))
    return seconds


def cluster(file: Path, n: int, expected) -> float:
    with gannet.dask.local_cluster(n) as c_, Client(c_) as c:
        c.run(lambda: None)
        seconds, got = timed(lambda: gannet.dask.sweep(file, c))
    assert got.equals(expected), "the cluster's frame is the CLI's results.csv"
    return seconds


def bench(binary: str, name: str, spec, rounds: int) -> None:
    """`rounds` rounds of the four ways; each figure with the load before it. The machine's
    speed drifts from one minute to the next, so each round's ratios (one worker over the CLI
    on one thread, one worker over two, the CLI on one thread over two) are taken within the
    round, whose order is reversed every other round so that a drift inside one does not favour
    a side; the medians of those ratios are the figures."""
    tmp = Path(tempfile.mkdtemp())
    file = tmp / "sweep.toml"
    file.write_text(toml(spec))
    hows = ["CLI, 1 thread", "CLI, 2 threads",
            f"gannet.dask, 1 worker, {gannet.dask.BATCHES_PER_WORKER} batches",
            f"gannet.dask, 2 workers, {2 * gannet.dask.BATCHES_PER_WORKER} batches"]
    order = [hows[0], hows[2], hows[3], hows[1]]
    times = {h: [] for h in hows}
    expected = gannet._read_csv(_cli_csv(binary, file, tmp / "reference"))
    for r in range(rounds):
        for how in order if r % 2 == 0 else order[::-1]:
            before = load()
            if how.startswith("CLI"):
                threads = how.split(", ")[1][0]
                s = cli(binary, file, tmp / f"cli{threads}", threads)
            else:
                s = cluster(file, int(how.split(", ")[1][0]), expected)
            times[how].append((s, before))
    print(f"\n{name}: {len(expected)} runs, {rounds} rounds")
    print("| how | wall time (s), each round | load average before each (1 min) | median (s) |")
    print("| --- | --- | --- | --- |")
    for how in hows:
        each = ", ".join(f"{t:.2f}" for t, _ in times[how])
        loads = ", ".join(b.split(",")[0] for _, b in times[how])
        print(f"| {how} | {each} | {loads} | {median([t for t, _ in times[how]]):.2f} |")
    cli1, cli2, dask1, dask2 = ([t for t, _ in times[h]] for h in hows)
    overhead = [100 * (d / c - 1) for d, c in zip(dask1, cli1)]
    speedup = [a / b for a, b in zip(dask1, dask2)]
    cli_speedup = [a / b for a, b in zip(cli1, cli2)]
    print("\n| ratio, within each round | each round | median |")
    print("| --- | --- | --- |")
    print(f"| overhead of 1 worker over the CLI on 1 thread | "
          f"{', '.join(f'{x:+.1f} %' for x in overhead)} | {median(overhead):+.1f} % |")
    print(f"| speed-up of 2 workers over 1 | "
          f"{', '.join(f'{x:.2f}x' for x in speedup)} | {median(speedup):.2f}x |")
    print(f"| speed-up of the CLI's second thread | "
          f"{', '.join(f'{x:.2f}x' for x in cli_speedup)} | {median(cli_speedup):.2f}x |")


def _cli_csv(binary: str, file: Path, out: Path) -> bytes:
    """The CLI's results.csv of the sweep, the frame every cluster's is checked against."""
    cli(binary, file, out, "2")
    return (out / "results.csv").read_bytes()


def main(binary: str, which: str = "both", rounds: str = "3") -> None:
    if which in ("both", "1d"):
        bench(binary, "1-D drops", ONE_D, int(rounds))
    if which in ("both", "rapier"):
        bench(binary, "3-D drops in the rapier scene", RAPIER, int(rounds))


if __name__ == "__main__":
    main(*sys.argv[1:])
