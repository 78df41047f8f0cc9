"""The Python package against the gannet CLI: the same scenarios give the same numbers to the
last digit (exact equality: both sides run the same Rust code through the same writers, so
any difference is a bug, not rounding), and bad input raises the CLI's one-line error."""

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pandas.testing as pdt
import pytest

import gannet
from conftest import REPO

EXAMPLES = REPO / "examples"

# (scenario file or None, flags as keyword arguments): each is run by the CLI and the package.
DROPS = [
    (None, {}),
    (None, {"cone": 45, "spring": "soft", "height": 1.0}),
    (None, {"cone": 80, "spring": "rigid", "speed": 5.4, "duration": 0.05}),
    (None, {"spring": 12000, "damping": 4}),
    (EXAMPLES / "neck.toml", {}),
    (EXAMPLES / "neck_design.toml", {"speed": 2.2}),
]


def cli_flags(path, flags):
    args = [] if path is None else ["--scenario", str(path)]
    for k, v in flags.items():
        args += [f"--{k.replace('_', '-')}", str(v)]
    return args


def scenario(path, flags):
    if path is None:
        return gannet.Scenario(**flags)
    return gannet.Scenario.from_file(path, **flags)


def read_csv(path) -> pd.DataFrame:
    """A CLI's CSV file, read as the package reads the CLI's text."""
    return gannet._read_csv(Path(path).read_bytes())


@pytest.mark.parametrize("path,flags", DROPS)
def test_simulate_equals_the_cli(cli, tmp_path, path, flags):
    csv = tmp_path / "series.csv"
    metrics = cli.json("simulate", "--json", *cli_flags(path, flags))
    with_csv = cli.json("simulate", "--json", "--csv", csv, *cli_flags(path, flags))
    r = gannet.simulate(scenario(path, flags))
    assert r.metrics == with_csv
    assert gannet.simulate(scenario(path, flags), series=False).metrics == metrics
    pdt.assert_frame_equal(r.series, read_csv(csv), check_exact=True)
    assert len(r.series) > 100
    # Each number is the double the CLI wrote, as Python's float() reads its text.
    lines = csv.read_text().splitlines()
    assert r.series.columns.tolist() == lines[0].split(",")
    for i in (0, 1, len(lines) // 2, len(lines) - 2):
        assert r.series.iloc[i].tolist() == [float(x) for x in lines[i + 1].split(",")]


def test_scenario_from_dict_is_the_file(tmp_path):
    d = {
        "nose": {"beta_deg": 45, "h_body": 0.2},
        "projectile": {"spring": "soft"},
        "entry": {"height": 0.75},
    }
    f = tmp_path / "s.toml"
    f.write_text(
        '[nose]\nbeta_deg = 45\nh_body = 0.2\n[projectile]\nspring = "soft"\n[entry]\nheight = 0.75\n'
    )
    a = gannet.simulate(gannet.Scenario.from_dict(d))
    b = gannet.simulate(gannet.Scenario.from_file(f))
    assert a.metrics == b.metrics
    assert gannet.Scenario.from_dict(d).to_dict() == gannet.Scenario.from_file(f).to_dict()
    # The flags override the dict's fields, as on the command line.
    fast = gannet.simulate(gannet.Scenario.from_dict(d, speed=5.4), series=False)
    assert fast.metrics["u0"] == 5.4


def test_law_equals_the_cli_on_its_grid(cli):
    depth = [0.0, 0.003, 0.0125, 0.04, 0.3]
    velocity = [0.5, 3.1, 5.4]
    rows = cli.json(
        "law", "--cone", "45", "--h-body", "0.2", "--json",
        "--depth", ",".join(map(str, depth)), "--velocity", ",".join(map(str, velocity)),
    )
    got = gannet.law(
        beta_deg=45, h_body=0.2, depth=np.array(depth)[:, None], velocity=np.array(velocity)
    )
    assert set(got) == set(rows[0])
    for name, values in got.items():
        assert values.shape == (len(depth), len(velocity))
        # The CLI's grid is depth by depth, each over every velocity: numpy's row order.
        assert values.ravel().tolist() == [row[name] for row in rows], name


def test_law_on_a_million_points_in_one_call():
    n = 1_000_000
    rng = np.random.default_rng(19)
    depth = rng.uniform(0.0, 0.3, n)
    velocity = rng.uniform(0.1, 6.0, n)
    out = gannet.law(beta_deg=60, depth=depth, velocity=velocity)
    assert all(v.shape == (n,) for v in out.values())
    assert np.array_equal(out["depth"], depth) and np.array_equal(out["velocity"], velocity)
    assert np.isfinite(out["F_hydro"]).all()
    # Each point is the law at that point alone: a few checked one by one.
    for i in rng.integers(0, n, 5):
        one = gannet.law(beta_deg=60, depth=depth[i], velocity=velocity[i])
        assert all(one[k] == out[k][i] for k in out)
    # The unsteady force grows with the velocity squared at a fixed depth (the law's U^2 term):
    # a check that the columns are not shuffled.
    two = gannet.law(beta_deg=60, depth=0.01, velocity=np.array([1.0, 2.0]))
    assert math.isclose(two["F_unsteady"][1], 4 * two["F_unsteady"][0], rel_tol=1e-12)


def test_sweep_equals_results_csv(cli, tmp_path):
    out = tmp_path / "sweep"
    cli.ok("sweep", EXAMPLES / "sweep.toml", "--out", out, "--no-plots")
    expected = read_csv(out / "results.csv")
    got = gannet.sweep(EXAMPLES / "sweep.toml")
    pdt.assert_frame_equal(got, expected, check_exact=True)
    assert len(got) == 27


def test_a_scenario_s_dict_is_a_scenario_again():
    for sc in (gannet.Scenario.from_file(EXAMPLES / "neck.toml"), gannet.Scenario(cone=45)):
        again = gannet.Scenario.from_dict(sc.to_dict())
        assert again.to_dict() == sc.to_dict()
        assert gannet.simulate(again, series=False).metrics == gannet.simulate(sc, series=False).metrics


def test_a_sweep_dict_s_bad_key_is_named_without_a_line_of_text_never_written():
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.sweep({"base": {"nose": {"beta_deg": 60}}, "gird": {"entry.speed": [2.2]}})
    assert str(e.value).startswith("sweep dict: unknown field `gird`"), e.value
    assert "line" not in str(e.value)


def test_sweep_from_a_dict_equals_the_file(tmp_path):
    spec = {
        "base": {"nose": {"beta_deg": 60}, "entry": {"speed": 3.1}},
        "grid": {"projectile.spring": ["rigid", "soft"], "nose.beta_deg": [45, 60]},
        "cases": [{"entry.speed": 2.2}, {"entry.speed": 4.0, "nose.h_body": 0.1}],
    }
    f = tmp_path / "sweep.toml"
    f.write_text(
        "[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n"
        '[grid]\n"projectile.spring" = ["rigid", "soft"]\n"nose.beta_deg" = [45, 60]\n'
        '[[cases]]\n"entry.speed" = 2.2\n[[cases]]\n"entry.speed" = 4.0\n"nose.h_body" = 0.1\n'
    )
    pdt.assert_frame_equal(gannet.sweep(spec), gannet.sweep(f), check_exact=True)


def test_errors_are_the_cli_s_one_line(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[nose]\nbeta_deg = 95\n[entry]\nspeed = 3.1\n")
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.Scenario.from_file(bad)
    assert str(e.value) == cli.error("simulate", "--scenario", bad)
    # A flag's error names the keyword argument where the CLI names the flag.
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.Scenario(cone=95)
    assert "--" + str(e.value) == cli.error("simulate", "--cone", "95")
    with pytest.raises(ValueError, match=r"^h_body: invalid nose.h_body: -1"):
        gannet.law(beta_deg=45, h_body=-1, depth=0, velocity=1)
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.law(beta_deg=45, depth=0.01, velocity=float("nan"))
    assert "--" + str(e.value) == cli.error("law", "--cone", "45", "--depth", "0.01", "--velocity", "NaN")
    sweep = tmp_path / "sweep.toml"
    sweep.write_text('[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n"entry.speed" = [3.1, -2]\n')
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.sweep(sweep)
    assert str(e.value) == cli.error("sweep", sweep, "--out", tmp_path / "o", "--no-plots")
    with pytest.raises(gannet.ScenarioError, match="unknown field `nozzle`"):
        gannet.Scenario.from_dict({"nozzle": {}})
    with pytest.raises(gannet.ScenarioError, match="speed and height"):
        gannet.Scenario(speed=3, height=1)
    with pytest.raises(gannet.ScenarioError, match="^cone: 'x': not a number"):
        gannet.Scenario(cone="x")
    with pytest.raises(TypeError, match="'colour'"):
        gannet.Scenario.from_dict({}, colour=1)


# The synthetic records of the fit: the 45 deg rigid cone dropped from two heights, its rear
# body's specific force in g on a 10 kHz clock from 50 ms before contact, with a small bias
# and a deterministic ripple (so that the residuals are not zero).
RATE = 10_000.0


def record(height: float, contact: float) -> str:
    s = gannet.Scenario.from_dict(
        {"projectile": {"spring": "rigid"}, "nose": {"beta_deg": 45}, "water": {"rho": 997},
         "entry": {"height": height}, "run": {"duration": 0.05, "output_interval": 1e-5}}
    )
    series = gannet.simulate(s).series
    clock = np.arange(450) / RATE - 0.02
    g = 9.81
    force = np.interp(clock - contact, series["t [s]"], series["f[1] [m/s2]"] / g, left=0.0)
    force += 0.02 + 0.01 * np.sin(2 * np.pi * 700 * clock)
    return "t_s,axial_g\n" + "".join(f"{t:.7f},{f:.6f}\n" for t, f in zip(clock, force))


def untimed(report: dict) -> dict:
    return {k: v for k, v in report.items() if k != "wall_time_s"}


def test_fit_equals_the_cli_s_json(cli, tmp_path):
    exp = tmp_path / "exp.toml"
    text = (
        '[base]\nprojectile.spring = "rigid"\nnose.beta_deg = 45\nwater.rho = 997\n'
        '[record]\ntime = "t_s"\nforce = "axial_g"\n'
    )
    for i, (h, contact) in enumerate([(0.5, 0.0), (0.5, 3e-4), (1.0, -2e-4)]):
        (tmp_path / f"r{i}.csv").write_text(record(h, contact))
        text += f'[[trials]]\nfile = "r{i}.csv"\n"entry.height" = {h}\n'
    exp.write_text(text)
    expected = cli.json("fit", exp, "--json", "--out", tmp_path / "cli")
    got = gannet.fit(exp, out=tmp_path / "py")
    # Every number equal but the fit's wall-clock time, which no two runs share.
    assert untimed(got) == untimed(expected)
    assert len(got["trials"]) == 3 and got["rms_g"] > 0
    assert json.loads((tmp_path / "py" / "fit.json").read_text()) == got
    # Options reach the fit as the flags do: one field free, the others at the paper's values.
    field = sorted(got["params"])[0]
    one = gannet.fit(exp, vary={field: (0.3, 1.5)})
    flags = ["--vary", f"{field}=0.3..1.5", "--out", tmp_path / "c1"]
    assert untimed(one) == untimed(cli.json("fit", exp, "--json", *flags))
    assert list(one["params"]) == [field] and one != got
    with pytest.raises(gannet.ScenarioError):
        gannet.fit(tmp_path / "missing.toml")
    # The CLI's checks of the fields and the bootstrap, in the fit library both call.
    with pytest.raises(gannet.ScenarioError, match="for each trial"):
        gannet.fit(exp, vary={"entry.height": (0.1, 2.0)})
    with pytest.raises(gannet.ScenarioError, match="--bootstrap 20000"):
        gannet.fit(exp, bootstrap=20000)


def test_the_gil_is_released_while_the_law_computes():
    # A thread evaluates the law on 3 * 10^6 points (about a second or more here); meanwhile
    # this thread wakes every millisecond. Were the GIL held through the call, it could not
    # wake until the call returned and would count only the wakes before and after it.
    import threading
    import time

    n = 3_000_000
    depth, velocity = np.full(n, 0.01), np.linspace(0.1, 6.0, n)
    done = {}
    worker = threading.Thread(target=lambda: done.update(out=gannet.law(depth=depth, velocity=velocity)))
    worker.start()
    wakes = 0
    while worker.is_alive():
        time.sleep(0.001)
        wakes += 1
    worker.join()
    assert done["out"]["F_hydro"].shape == (n,)
    assert wakes > 20


# Three 3-D drops of 10 ms in the rapier scene (a few ms each): vertical, oblique, bending.
RAPIER = {
    "engine": "rapier",
    "base": {
        "nose": {"beta_deg": 45, "cross_flow_drag": 1.0},
        "entry": {"speed": 3.1},
        "projectile": {"spring": "firm"},
        "run": {"duration": 0.01},
    },
    "cases": [
        {"entry.tilt_deg": 0.0},
        {"entry.tilt_deg": 20.0, "entry.sideways_speed": 1.0},
        {"entry.tilt_deg": 20.0, "projectile.bending_stiffness": 2.0},
    ],
}


def test_a_rapier_sweep_equals_the_cli_s_results_csv(cli, tmp_path):
    f = tmp_path / "rapier.toml"
    f.write_text(
        'engine = "rapier"\n[base]\nnose = { beta_deg = 45, cross_flow_drag = 1.0 }\n'
        'entry = { speed = 3.1 }\nprojectile = { spring = "firm" }\nrun = { duration = 0.01 }\n'
        '[[cases]]\n"entry.tilt_deg" = 0.0\n'
        '[[cases]]\n"entry.tilt_deg" = 20.0\n"entry.sideways_speed" = 1.0\n'
        '[[cases]]\n"entry.tilt_deg" = 20.0\n"projectile.bending_stiffness" = 2.0\n'
    )
    cli.ok("sweep", f, "--out", tmp_path / "o", "--no-plots")
    expected = read_csv(tmp_path / "o" / "results.csv")
    got = gannet.sweep(RAPIER)
    pdt.assert_frame_equal(got, expected, check_exact=True)
    pdt.assert_frame_equal(gannet.sweep(f), expected, check_exact=True)
    # What the scene cannot give is missing (NaN in the frame, empty in the CSV), the rest not.
    assert got["ledger_max_residual [1]"].isna().all()
    assert got["c_max_body [1]"].notna().all()
    # The oblique drop is its own.
    assert got["c_max_nose [1]"][1] != got["c_max_nose [1]"][0]


def test_engine_replaces_the_sweep_s_own_and_the_1d_engine_refuses_3d_fields(cli, tmp_path):
    one_d = {k: v for k, v in RAPIER.items() if k != "engine"}
    pdt.assert_frame_equal(
        gannet.sweep(one_d, engine="rapier"), gannet.sweep(RAPIER), check_exact=True
    )
    with pytest.raises(gannet.ScenarioError, match='nose.cross_flow_drag: 1 .*needs engine = "rapier"'):
        gannet.sweep(RAPIER, engine="1d")
    with pytest.raises(gannet.ScenarioError, match="one of 1d, rapier"):
        gannet.sweep(RAPIER, engine="3d")
    # A file's sweep too, its error naming the argument, not the CLI's flag.
    with pytest.raises(gannet.ScenarioError) as e:
        gannet.sweep(EXAMPLES / "sweep.toml", engine="3d")
    assert str(e.value).startswith('engine: invalid engine: "3d"'), e.value
