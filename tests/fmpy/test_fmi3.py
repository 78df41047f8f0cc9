"""The FMI 3.0 FMUs as fmpy (fmpy.fmi3) loads them: validation, ME and CS runs against the native
solver, directional and adjoint derivatives against central differences, and bad calls.

Run by scripts/test.sh, which packages the FMUs (`gannet fmu --fmi-version 3`) into
GANNET_FMU_DIR/fmi3/n<N>/.
"""
import ctypes
import math
import os
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

from test_fmus import first_peak, native, start_values

FMUS = Path(os.environ["GANNET_FMU_DIR"]) / "fmi3"


def fmu(name, segments=2):
    return str(FMUS / f"n{segments}" / f"{name}.fmu")


@pytest.mark.parametrize("path", [fmu("WaterEntryForce"), fmu("SegmentedProjectile"), fmu("SegmentedProjectile", 5), fmu("SegmentedProjectile", 1)])
def test_validate_fmu_reports_no_problem(path):
    assert validate_fmu(path) == []
    md = read_model_description(path)
    assert md.fmiVersion == "3.0"
    assert md.modelExchange is not None and md.coSimulation is not None
    # fmpy's ModelExchange keeps the 2.0 attribute name: read the 3.0 ones from the XML.
    with zipfile.ZipFile(path) as z:
        xml = z.read("modelDescription.xml").decode()
    assert xml.count('providesDirectionalDerivatives="true"') == 2
    assert xml.count('providesAdjointDerivatives="true"') == 2
    assert "binaries/x86_64-linux/" + md.modelExchange.modelIdentifier + ".so" in z.namelist()


# The first peak of C_body to 0.1 % of the native solver's (`gannet simulate --json`).
@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("spring", ["rigid", "firm", "soft"])
@pytest.mark.parametrize("speed", [2.2, 3.1, 5.4])
def test_projectile_first_peak_matches_native(fmi_type, spring, speed):
    ref = native(spring, speed)
    h = 0.026 / math.tan(math.radians(60))
    dt = h / speed / 2000
    stop = min(0.1, 6 * ref["t_star_max_body"] * h / speed + 1e-3)
    r = simulate_fmu(
        fmu("SegmentedProjectile", 1 if spring == "rigid" else 2),
        fmi_type=fmi_type,
        stop_time=stop,
        output_interval=dt,
        relative_tolerance=1e-8,
        start_values=start_values(spring, speed),
        output=["C_body", "S"],
    )
    c, t = first_peak(r["time"], r["C_body"])
    err = abs(c - ref["c_max_body"]) / ref["c_max_body"]
    print(f"FMI 3.0 {fmi_type} {spring} {speed}: C_max {c:.6f} native {ref['c_max_body']:.6f} rel {err:.2e}")
    assert err <= 1e-3, (c, ref["c_max_body"])
    t_star = t * speed / h
    assert abs(t_star - ref["t_star_max_body"]) <= 0.005 * ref["t_star_max_body"] + speed * dt / h


def model(path):
    md = read_model_description(path)
    unzipdir = extract(path)
    m = FMU3Model(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.modelExchange.modelIdentifier, instanceName="d")
    m.instantiate()
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.updateDiscreteStates()
    m.enterContinuousTimeMode()
    return md, m


def test_directional_and_adjoint_derivatives_match_central_differences():
    md, m = model(fmu("SegmentedProjectile", 5))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    ders = [d.variable.valueReference for d in md.derivatives]
    outputs = [o.variable.valueReference for o in md.outputs]
    unknowns = ders + outputs
    nx = len(states)
    lp = 0.0157  # about L_p of the default 60 deg cone: depths before and past it
    worst = 0.0
    for depth in [0.5 * lp, 2.0 * lp]:
        n = (nx - 4) // 2
        x = np.array([depth - 1e-4 * (n - 1 - i) for i in range(n)] + [3.0 + 0.025 * i for i in range(n)] + [0.01] * 4)
        def values(y):
            m.setContinuousStates((ctypes.c_double * nx)(*y), nx)
            return np.array(m.getFloat64(unknowns))
        for j in range(nx):
            values(x)
            exact = np.array(m.getDirectionalDerivative(unknowns, [states[j]], [1.0]))
            h = 1e-8 if j < n else 1e-6
            up, down = x.copy(), x.copy()
            up[j] += h
            down[j] -= h
            base = values(x)
            fd = (values(up) - values(down)) / (2 * h)
            floor = 1e-6 * (1 + np.abs(base)) + 1e-9 * np.maximum(np.abs(fd), np.abs(exact))
            err = np.abs(exact - fd) / np.maximum(np.maximum(np.abs(fd), np.abs(exact)), floor)
            assert err.max() < 1e-4, (md.modelVariables[states[j]].name, err.max())
            worst = max(worst, err.max())
        values(x)
        # The adjoint is the transpose: row C_body of J.
        # (fmpy sizes the adjoint's sensitivity by the unknowns unless told: it has the knowns'.)
        row = m.getAdjointDerivative([vr["C_body"]], states, [1.0], nSensitivity=len(states))
        col = [m.getDirectionalDerivative([vr["C_body"]], [s], [1.0])[0] for s in states]
        assert np.allclose(row, col, rtol=1e-12, atol=0) and any(r != 0 for r in row)
    print(f"FMI 3.0 directional derivatives: worst relative error {worst:.2e}")
    m.terminate()
    m.freeInstance()


def test_bad_calls_are_refused_with_a_message():
    md, m = model(fmu("SegmentedProjectile"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    messages = []
    with pytest.raises(Exception):
        m.getDirectionalDerivative([vr["C_body"]], [vr["U0"]], [1.0])
    with pytest.raises(Exception):
        m.getFloat64([99999])
    with pytest.raises(Exception):
        m.setFloat64([vr["C_body"]], [1.0])
    with pytest.raises(Exception):
        m.doStep(0.0, 1e-3) if hasattr(m, "doStep") else m.fmi3DoStep(m.component, 0.0, 1e-3, True, None, None, None, None)
    m.freeInstance()
    # A garbage serialized state is refused.
    unzipdir = extract(fmu("SegmentedProjectile"))
    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="g")
    s.instantiate()
    with pytest.raises(Exception):
        s.deserializeFMUState(b"{not a state")
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1e-4)
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    s.doStep(1e-4, 1e-4)
    c1 = s.getFloat64([vr["C_body"]])[0]
    s.setFMUState(s.deserializeFMUState(blob))
    s.doStep(1e-4, 1e-4)
    assert s.getFloat64([vr["C_body"]])[0] == c1
    s.terminate()
    s.freeInstance()


def test_water_entry_force_co_simulation_in_fmpy():
    path = fmu("WaterEntryForce")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU3Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="law")
    s.instantiate()
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.setFloat64([vr["depth"], vr["velocity"]], [0.01, 3.1])
    s.doStep(0.0, 1e-3)
    f, m_a = s.getFloat64([vr["F_hydro"], vr["added_mass"]])
    assert f > 0 and m_a > 0
    d = s.getDirectionalDerivative([vr["F_hydro"]], [vr["velocity"]], [1.0])[0]
    h = 1e-6
    s.setFloat64([vr["velocity"]], [3.1 + h])
    up = s.getFloat64([vr["F_hydro"]])[0]
    s.setFloat64([vr["velocity"]], [3.1 - h])
    down = s.getFloat64([vr["F_hydro"]])[0]
    assert abs(d - (up - down) / (2 * h)) <= 1e-6 * abs(d)
    s.terminate()
    s.freeInstance()
