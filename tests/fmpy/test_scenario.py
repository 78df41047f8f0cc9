"""SegmentedProjectile FMUs packaged from scenario files (`gannet fmu --scenario FILE`), run in
fmpy with their own start values and default experiment, against `gannet simulate --scenario
FILE --json`.

Run by scripts/test.sh, which packages examples/neck.toml and examples/neck_design.toml into
GANNET_FMU_DIR/scenario/<name>/ (FMI 2.0) and GANNET_FMU_DIR/fmi3/scenario/<name>/ (FMI 3.0).
"""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ["GANNET_BIN"]
FMUS = Path(os.environ["GANNET_FMU_DIR"])

# name: (scenario file, N)
SCENARIOS = {"neck": ("examples/neck.toml", 5), "neck_design": ("examples/neck_design.toml", 8)}
VERSIONS = {"2.0": FMUS / "scenario", "3.0": FMUS / "fmi3" / "scenario"}


def fmu(version, name):
    return str(VERSIONS[version] / name / "SegmentedProjectile.fmu")


def native(name):
    out = subprocess.run(
        [BIN, "simulate", "--scenario", str(ROOT / SCENARIOS[name][0]), "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)


def first_peak(t, c):
    """The core's slamming peak on a sampled curve: the first local maximum rising more than
    1e-3 above the value at impact (before it, C_body is a solver's noise about 0). fmpy
    records an event time twice: one sample per time."""
    keep = np.append(np.diff(t) > 0, True)
    t, c = t[keep], c[keep]
    for i in range(1, len(c) - 1):
        if c[i] > c[0] + 1e-3 and c[i] > c[i - 1] and c[i] >= c[i + 1]:
            return c[i], t[i]
    raise AssertionError("no peak")


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_a_scenario_fmu_validates_and_declares_the_design(version, name):
    path = fmu(version, name)
    assert validate_fmu(path) == []
    md = read_model_description(path)
    start = {v.name: v.start for v in md.modelVariables if v.start is not None}
    n = SCENARIOS[name][1]
    assert f"m[{n}]" in start and f"m[{n + 1}]" not in start
    assert start["use_prototype_masses"] in ("false", False)
    assert Path(SCENARIOS[name][0]).name in md.description


# The default experiment samples every 100 us: a smooth maximum of C_body is read low by up to
# (omega dt)^2 / 8, 1.5e-4 for the necks' lowest modes near 350 rad/s; every 10 us, 1.5e-6, with
# CVode's error at the scenario's rtol (1e-7) beside it.
@pytest.mark.parametrize("output_interval, tolerance", [(None, 2e-4), (1e-5, 2e-5)])
@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_a_scenario_fmu_peaks_as_gannet_simulate(name, version, fmi_type, output_interval, tolerance):
    ref = native(name)
    options = {} if output_interval is None else {"output_interval": output_interval}
    r = simulate_fmu(fmu(version, name), fmi_type=fmi_type, output=["C_body"], **options)
    # The default experiment's stop time is the scenario's run.duration.
    assert abs(r["time"][-1] - 0.1) < 1e-12
    c, _ = first_peak(r["time"], r["C_body"])
    want = ref["c_max_body"]
    assert abs(c / want - 1) < tolerance, f"{name} {version} {fmi_type}: {c} vs {want}"
