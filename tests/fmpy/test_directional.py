"""fmi2GetDirectionalDerivative as fmpy (FMU2Model.getDirectionalDerivative) calls it: the exact
partials of the FMI 2.0 SegmentedProjectile against central differences, before and past L_p."""
import ctypes
import os
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

FMUS = Path(os.environ["GANNET_FMU_DIR"])


def test_fmi2_directional_derivatives_match_central_differences():
    path = str(FMUS / "n2" / "SegmentedProjectile.fmu")
    md = read_model_description(path)
    assert md.modelExchange.providesDirectionalDerivative
    m = FMU2Model(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.modelExchange.modelIdentifier, instanceName="d")
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.newDiscreteStates()
    m.enterContinuousTimeMode()
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    unknowns = [d.variable.valueReference for d in md.derivatives] + [o.variable.valueReference for o in md.outputs]
    nx = len(states)
    worst = 0.0
    for depth in [0.008, 0.03]:
        x = np.array([depth - 1e-4, depth, 3.0, 3.1] + [0.01] * (nx - 4))
        def values(y):
            m.setContinuousStates((ctypes.c_double * nx)(*y), nx)
            return np.array(m.getReal(unknowns))
        for j in range(nx):
            values(x)
            exact = np.array(m.getDirectionalDerivative(unknowns, [states[j]], [1.0]))
            h = 1e-8 if j < 2 else 1e-6
            up, down = x.copy(), x.copy()
            up[j] += h
            down[j] -= h
            base = values(x)
            fd = (values(up) - values(down)) / (2 * h)
            floor = 1e-6 * (1 + np.abs(base)) + 1e-9 * np.maximum(np.abs(fd), np.abs(exact))
            err = np.abs(exact - fd) / np.maximum(np.maximum(np.abs(fd), np.abs(exact)), floor)
            assert err.max() < 1e-4, (md.modelVariables[states[j]].name, err.max())
            worst = max(worst, err.max())
    print(f"FMI 2.0 directional derivatives: worst relative error {worst:.2e}")
    m.terminate()
    m.freeInstance()
