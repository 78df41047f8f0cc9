"""Run SegmentedProjectile.fmu in fmpy (ME and CS), print the first peak of C_body of each and
plot C_body and C_nose against t* = t U0 / h.

    .venv/bin/python examples/fmpy_drop.py [path/to/SegmentedProjectile.fmu] [out.png]

Package the FMU first with `cargo run --release -- fmu --out out/fmu`. It needs fmpy and
matplotlib: the venv of the tests has both (`bash scripts/test.sh` makes it, or
`python3 -m venv .venv && .venv/bin/pip install -r tests/fmpy/requirements.txt`).
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402


def first_peak(t, c):
    """The first local maximum of a sampled curve and its time. fmpy records an event's time
    twice (before and after it): keep one sample per time, so that a repeat is not a peak."""
    keep = [i for i in range(len(t)) if i + 1 == len(t) or t[i + 1] > t[i]]
    t, c = [t[i] for i in keep], [c[i] for i in keep]
    for i in range(1, len(c) - 1):
        if c[i] > c[i - 1] and c[i] > c[i + 1]:
            return c[i], t[i]
    raise SystemExit("C_body has no peak: did the FMU run?")


def main():
    fmu = sys.argv[1] if len(sys.argv) > 1 else "out/fmu/SegmentedProjectile.fmu"
    png = sys.argv[2] if len(sys.argv) > 2 else "out/fmpy_drop.png"
    beta, u0, d = 60.0, 3.1, 0.052
    h = d / 2 / math.tan(math.radians(beta))
    fig, ax = plt.subplots(figsize=(8, 5))
    for fmi_type in ["ModelExchange", "CoSimulation"]:
        r = simulate_fmu(
            fmu,
            fmi_type=fmi_type,
            stop_time=0.03,
            output_interval=1e-5,
            start_values={"beta_deg": beta, "U0": u0},
            output=["C_body", "C_nose"],
        )
        t_star = r["time"] * u0 / h
        c_max, t_max = first_peak(t_star, r["C_body"])
        print(f"{fmi_type}: first peak of C_body {c_max:.4f} at t* = {t_max:.4f}")
        ax.plot(t_star, r["C_body"], label=f"C_body ({fmi_type})")
        ax.plot(t_star, r["C_nose"], "--", label=f"C_nose ({fmi_type})")
    ax.set_xlabel("t* = t U0 / h (-)")
    ax.set_ylabel("C = F / (0.5 rho A U0^2) (-)")
    ax.set_title(f"SegmentedProjectile.fmu in fmpy: beta = {beta} deg, firm spring, U0 = {u0} m/s")
    ax.legend()
    ax.grid(True)
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
