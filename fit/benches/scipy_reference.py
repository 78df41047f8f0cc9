"""The scipy reference for the fit benchmark (docs/benchmarks.md, "gannet fit against scipy").

scipy.optimize.least_squares doing the 45 degree calibration that `gannet fit` does, with the
same model: the project's own SegmentedProjectile FMU (packaged with one segment, the rigid
body), driven through fmpy. Nothing of the law is written here; this file only does what a
straightforward scipy user would: a residual function over all trials and a dense
finite-difference Jacobian.

The same fit means: the same free parameters and bounds (k, L_p/h, tau; the drag coefficient
fixed at the paper's cubic), one free contact time per trial, the bias held at the record's
free-fall reading, the same samples (each trial's window as the Rust fit chose it) and the same
residual, the model's mean of (g - a)/g over each sample interval, which is exact from the
velocity at the interval's ends: mean = 1 - (v(t1) - v(t0)) / (g (t1 - t0)). Before contact the
body falls freely, v = U0 + g t. The windows and the biases are read from the Rust fit's
fit.json (`--report`), so both fits compare the same numbers; scipy starts from the paper's
values and from contact at the authors' t = 0.

    python fit/benches/scipy_reference.py --fmu out/fmu1/SegmentedProjectile.fmu \\
        --drops $GANNET_DROPS_DIR --report out/fit45/fit.json
"""

import argparse
import json
import math
import os
import shutil
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from scipy.optimize import least_squares

# The report's names for the law's fields and the FMU's for the same values.
FMU_NAMES = {
    "nose.fit.added_mass_coefficient": "k_added_mass",
    "nose.fit.peak_depth_ratio": "Lp_over_h",
    "nose.fit.decay": "tau",
    "nose.fit.drag_coefficient": "C_ds",
}


class Body:
    """One FMU instance, reset and rerun for every evaluation of every trial."""

    def __init__(self, fmu_path, tolerance):
        md = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.unzipped = extract(fmu_path)
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="scipy",
        )
        self.fmu.instantiate()
        self.tolerance = tolerance
        self.g = md_start(md, "g")

    def velocities(self, reals, times):
        """The rear body's velocity (m/s, down) at the sorted `times` (s, 0 at contact)."""
        f = self.fmu
        f.reset()
        f.setBoolean([self.vr["use_paper_fit"]], [False])
        names = list(reals)
        f.setReal([self.vr[n] for n in names], [reals[n] for n in names])
        f.setupExperiment(tolerance=self.tolerance, startTime=0.0)
        f.enterInitializationMode()
        f.exitInitializationMode()
        v_ref = self.vr["v[1]"]
        u0 = reals["U0"]
        out = np.empty(len(times))
        now = 0.0
        for i, t in enumerate(times):
            if t <= 0.0:
                out[i] = u0 + self.g * t
                continue
            f.doStep(currentCommunicationPoint=now, communicationStepSize=t - now)
            now = t
            out[i] = f.getReal([v_ref])[0]
        return out

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def md_start(md, name):
    """A variable's start value in the model description."""
    return float(next(v.start for v in md.modelVariables if v.name == name))


def regular_clock(t):
    """The record's clock as the Rust reader rebuilds it: the least-squares line through the
    times when every time lies within a quarter interval of it (times printed to the us)."""
    k = np.arange(len(t)) - (len(t) - 1) / 2
    dt = np.dot(k, t - t.mean()) / np.dot(k, k)
    line = t.mean() + k * dt
    return line if np.all(np.abs(t - line) <= 0.25 * dt) else t


class Trial:
    """One record: its compared samples, its bias and its entry speed."""

    def __init__(self, drops, report, g):
        data = np.loadtxt(os.path.join(drops, report["file"]), delimiter=",", skiprows=1)
        clock = regular_clock(data[:, 0])
        # The window as reported, from 2 ms before the fitted contact; the Rust fit chose its
        # samples for a contact time within a sample interval of it, so take as many samples.
        first = np.searchsorted(clock, report["window_s"][0], side="left")
        end = first + report["samples"]
        dt = clock[1] - clock[0]
        self.ends = np.append(clock[first:end], clock[end - 1] + dt)
        self.data = data[first:end, 1] - report["bias_g"]
        self.u0 = math.sqrt(2 * g * report["settings"]["entry.height"])
        self.file = report["file"]

    def residuals(self, body, law, t0, g):
        """Model minus record over the compared samples (g)."""
        t = self.ends - t0
        v = body.velocities(dict(law, U0=self.u0), t)
        model = 1.0 - np.diff(v) / (g * np.diff(t))
        return model - self.data


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fmu", required=True, help="SegmentedProjectile.fmu, one segment")
    ap.add_argument("--drops", required=True, help="the authors' SR45HHH_n.csv records")
    ap.add_argument("--report", required=True, help="the Rust fit's fit.json")
    ap.add_argument("--tolerance", type=float, default=1e-9, help="the Rust fit's rtol")
    ap.add_argument("--out", help="write scipy's result here as JSON")
    args = ap.parse_args()
    rust = json.load(open(args.report))
    body = Body(args.fmu, args.tolerance)
    g = body.g
    trials = [Trial(args.drops, t, g) for t in rust["trials"]]
    fields = list(rust["params"])
    fixed = {FMU_NAMES[f]: v for f, v in rust["fixed"].items()}
    fixed.update(beta_deg=45.0, rho=997.0)
    n = len(fields)
    evaluations = [0]

    def residuals(x):
        evaluations[0] += 1
        law = dict(fixed, **{FMU_NAMES[f]: x[i] for i, f in enumerate(fields)})
        return np.concatenate(
            [tr.residuals(body, law, 1e-3 * x[n + i], g) for i, tr in enumerate(trials)]
        )

    # The paper's values and contact at the authors' t = 0 (contact times in ms, so that every
    # unknown is of order one, as a careful user would scale them).
    x0 = np.array([rust["params"][f]["initial"] for f in fields] + [0.0] * len(trials))
    lower = [rust["params"][f]["lower"] for f in fields] + [-5.0] * len(trials)
    upper = [rust["params"][f]["upper"] for f in fields] + [5.0] * len(trials)
    started = time.perf_counter()
    fit = least_squares(residuals, x0, bounds=(lower, upper), method="trf", jac="2-point")
    wall = time.perf_counter() - started
    body.close()
    rms = math.sqrt(np.mean(fit.fun**2))
    result = {
        "wall_time_s": wall,
        "evaluations": evaluations[0],
        "nfev": int(fit.nfev),
        "njev": int(fit.njev),
        "rms_g": rms,
        "params": {f: float(fit.x[i]) for i, f in enumerate(fields)},
        "t0_s": {tr.file: 1e-3 * float(fit.x[n + i]) for i, tr in enumerate(trials)},
        "status": fit.message,
        "rust_rms_g": rust["rms_g"],
        "rust_params": {f: rust["params"][f]["value"] for f in fields},
    }
    text = json.dumps(result, indent=2)
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
