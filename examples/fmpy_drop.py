"""Run SegmentedProjectile.fmu in fmpy and plot C_body against t* = t U0 / h.

    python examples/fmpy_drop.py [path/to/SegmentedProjectile.fmu] [out.png]

Package the FMU first with `cargo run --release -- fmu --out out/fmu`.
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402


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
