"""The FMUs as fmpy users load them: validation, ME (CVode) and CS runs against the native
solver, and the force law against the core.

Run by scripts/test.sh, which packages the FMUs and sets GANNET_BIN and GANNET_FMU_DIR.
"""
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ["GANNET_BIN"]
FMUS = Path(os.environ["GANNET_FMU_DIR"])

# The paper's springs (docs/model.md section 6).
SPRINGS = {"firm": (8160.0, 0.0040), "soft": (1740.0, 0.0015)}


def fmu(name, segments=2):
    return str(FMUS / f"n{segments}" / f"{name}.fmu")


def native(spring, speed, cone=60):
    out = subprocess.run(
        [BIN, "simulate", "--cone", str(cone), "--spring", spring, "--speed", str(speed), "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)


def first_peak(t, c):
    """First local maximum of a sampled curve. fmpy records an event time twice (before and
    after the event): keep one sample per time so that a repeated value is not a peak."""
    keep = np.append(np.diff(t) > 0, True)
    t, c = t[keep], c[keep]
    for i in range(1, len(c) - 1):
        if c[i] > c[i - 1] and c[i] > c[i + 1]:
            return c[i], t[i]
    raise AssertionError("no peak")


@pytest.mark.parametrize("path", [fmu("WaterEntryForce"), fmu("SegmentedProjectile"), fmu("SegmentedProjectile", 5), fmu("SegmentedProjectile", 1)])
def test_validate_fmu_reports_no_problem(path):
    assert validate_fmu(path) == []


def start_values(spring, speed):
    # The masses are the prototype's for beta_deg and the spring k names (use_prototype_masses).
    if spring == "rigid":
        return {"U0": speed}
    k, _ = SPRINGS[spring]
    return {"U0": speed, "k[1]": k, "c[1]": 10.0}


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("spring", ["rigid", "firm", "soft"])
@pytest.mark.parametrize("speed", [2.2, 3.1, 5.4])
def test_projectile_first_peak_matches_native(fmi_type, spring, speed):
    ref = native(spring, speed)
    # Sample finely enough that a peak on the L_p kink is read to better than 0.1 %.
    h = 0.026 / math.tan(math.radians(60))
    dt = h / speed / 2000
    stop = min(0.1, 6 * ref["t_star_max_body"] * h / speed + 1e-3)
    r = simulate_fmu(
        fmu("SegmentedProjectile", 1 if spring == "rigid" else 2),
        fmi_type=fmi_type,
        stop_time=stop,
        output_interval=dt,
        start_values=start_values(spring, speed),
        output=["C_body", "S"],
    )
    c, t = first_peak(r["time"], r["C_body"])
    assert abs(c - ref["c_max_body"]) <= 0.005 * ref["c_max_body"], (c, ref["c_max_body"])
    t_star = t * speed / h
    assert abs(t_star - ref["t_star_max_body"]) <= 0.005 * ref["t_star_max_body"] + speed * dt / h


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_the_readme_call_gives_the_clis_80_deg_prototype(fmi_type):
    """beta_deg and U0 alone: the 80 deg prototype's masses, the CLI's C_max within 0.1 %."""
    ref = native("firm", 5.4, cone=80)
    r = simulate_fmu(fmu("SegmentedProjectile"), fmi_type=fmi_type, stop_time=0.02,
                     output_interval=1e-5, start_values={"beta_deg": 80, "U0": 5.4},
                     output=["C_body", "C_nose"])
    c, _ = first_peak(r["time"], r["C_body"])
    assert abs(c - ref["c_max_body"]) <= 1e-3 * ref["c_max_body"], (c, ref["c_max_body"])


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_the_default_output_interval_is_the_default_experiments_step(fmi_type):
    path = fmu("SegmentedProjectile")
    step = float(read_model_description(path).defaultExperiment.stepSize)
    r = simulate_fmu(path, fmi_type=fmi_type, output=["C_body"])
    dt = np.diff(r["time"])
    assert np.median(dt[dt > 0]) == pytest.approx(step, rel=1e-9), (fmi_type, np.median(dt), step)


def test_water_entry_force_matches_the_core_law():
    depths = [-0.01, 0.0, 0.001, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.3]
    velocities = [-2.0, 0.0, 1.0, 3.1, 5.4]
    for beta in [30.0, 80.0]:
        ref = json.loads(subprocess.run(
            [BIN, "law", "--cone", str(beta), "--depth=" + ",".join(map(str, depths)),
             "--velocity=" + ",".join(map(str, velocities)), "--json"],
            check=True, capture_output=True, text=True,
        ).stdout)
        path = fmu("WaterEntryForce")
        md = read_model_description(path)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        from fmpy import extract
        unzipdir = extract(path)
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="law")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setReal([vr["beta_deg"]], [beta])
        s.exitInitializationMode()
        # The CLI and the FMU name the law's outputs from the same declaration.
        names = [k for k in ref[0] if k not in ("depth", "velocity")]
        assert len(names) == 9 and all(n in vr for n in names), names
        for row in ref:
            s.setReal([vr["depth"], vr["velocity"]], [row["depth"], row["velocity"]])
            got = s.getReal([vr[n] for n in names])
            for n, g in zip(names, got):
                want = row[n]
                assert abs(g - want) <= 1e-9 * max(abs(want), 1e-300), (beta, row["depth"], row["velocity"], n, g, want)
        s.terminate()
        s.freeInstance()


def test_bad_parameter_is_refused_by_fmpy_with_a_message(capfd):
    with pytest.raises(Exception) as e:
        simulate_fmu(fmu("SegmentedProjectile"), start_values={"beta_deg": 95.0}, debug_logging=True)
    assert "fmi2Error" in str(e.value) or "failed" in str(e.value).lower()


def test_fmpy_drop_example_runs(tmp_path):
    png = tmp_path / "drop.png"
    out = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "fmpy_drop.py"), fmu("SegmentedProjectile"), str(png)],
        check=True, capture_output=True, text=True,
    ).stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    # Its peaks are the native solver's (60 deg, firm spring, 3.1 m/s), in both interfaces.
    c_native = native("firm", 3.1)["c_max_body"]
    for fmi_type in ["ModelExchange", "CoSimulation"]:
        line = next(l for l in out.splitlines() if l.startswith(f"{fmi_type}: first peak of C_body"))
        c = float(line.split("C_body")[1].split()[0])
        assert abs(c - c_native) < 0.01 * c_native, f"{line} against the native {c_native}"
