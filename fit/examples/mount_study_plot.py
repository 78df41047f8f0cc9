"""The figure of the mount study in docs/fitting.md: the records of one drop height against the
one-body law and the law on a mounted nose, the residuals under them.

    cargo run -p gannet-fit --release --example mount_study -- --traces out/mount
    python fit/examples/mount_study_plot.py out/mount docs/img/fit-mount-150.png --height 1.5

Reads the traces the mount_study example writes (one_body.csv and mount.csv: trial, height_m,
t_s, data_g, model_g, residual_g); matplotlib as pinned in fit/benches/requirements.txt.
"""

import argparse
import csv
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def traces(path, height):
    """Each trial's columns at `height`, keyed by trial."""
    out = defaultdict(lambda: defaultdict(list))
    with open(path) as f:
        for row in csv.DictReader(f):
            if abs(float(row["height_m"]) - height) < 1e-9:
                for key in ("t_s", "data_g", "model_g", "residual_g"):
                    out[row["trial"]][key].append(float(row[key]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("traces", help="the folder mount_study --traces wrote")
    ap.add_argument("png")
    ap.add_argument("--height", type=float, default=1.5, help="drop height (m)")
    ap.add_argument("--until-ms", type=float, default=20.0)
    a = ap.parse_args()
    one = traces(os.path.join(a.traces, "one_body.csv"), a.height)
    mount = traces(os.path.join(a.traces, "mount.csv"), a.height)
    fig, (top, bottom) = plt.subplots(
        2, 1, figsize=(6.4, 4.8), sharex=True, gridspec_kw={"height_ratios": [2, 1]}
    )
    first = sorted(one)[0]
    for name in sorted(one):
        ms = [1e3 * t for t in one[name]["t_s"]]
        top.plot(ms, one[name]["data_g"], color="0.6", lw=0.7)
        bottom.plot(ms, one[name]["residual_g"], color="C0", lw=0.6, alpha=0.7)
        ms_m = [1e3 * t for t in mount[name]["t_s"]]
        bottom.plot(ms_m, mount[name]["residual_g"], color="C3", lw=0.6, alpha=0.7)
    top.plot([], [], color="0.6", label=f"records ({len(one)} trials)")
    top.plot([1e3 * t for t in one[first]["t_s"]], one[first]["model_g"], "C0", label="one body")
    top.plot([1e3 * t for t in mount[first]["t_s"]], mount[first]["model_g"], "C3",
             label="with the mount")
    top.set_ylabel("specific force (g), down positive")
    top.set_title(f"rigid 45 deg cone, drop height {a.height} m")
    top.legend(frameon=False)
    bottom.axhline(0.0, color="k", lw=0.5)
    bottom.set_ylabel("model - record (g)")
    bottom.set_xlabel("time after contact (ms)")
    bottom.set_xlim(-2.0, a.until_ms)
    fig.tight_layout()
    fig.savefig(a.png, dpi=80)


if __name__ == "__main__":
    main()
