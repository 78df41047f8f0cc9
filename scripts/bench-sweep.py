"""Times a sweep of 20,000 1-D drops four ways: the CLI's `gannet sweep` (one thread and every
core), and gannet.dask.sweep on a LocalCluster of 1 and of 2 single-threaded worker processes
(the cluster's start not counted). Prints a Markdown table for docs/benchmarks.md.

    .venv/bin/python scripts/bench-sweep.py target/release/gannet
"""

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import gannet
import gannet.dask
from distributed import Client, LocalCluster

# 10 cones x 10 springs x 10 speeds x 20 body lengths = 20,000 runs.
SPEC = {
    "base": {"nose": {"beta_deg": 60}, "entry": {"speed": 3.1}, "run": {"duration": 0.05}},
    "grid": {
        "nose.beta_deg": [20 + 6 * k for k in range(10)],
        "projectile.spring": ["rigid"] + [str(1000 * (2 + 3 * k)) for k in range(9)],
        "entry.speed": [1.0 + 0.5 * k for k in range(10)],
        "nose.h_body": [0.05 + 0.02 * k for k in range(20)],
    },
}


def toml(spec) -> str:
    def v(x):
        return f'"{x}"' if isinstance(x, str) else repr(x)

    lines = ["[base]"]
    for table, fields in spec["base"].items():
        lines.append(f"{table} = {{ " + ", ".join(f"{k} = {v(x)}" for k, x in fields.items()) + " }")
    lines.append("[grid]")
    for key, values in spec["grid"].items():
        lines.append(f'"{key}" = [' + ", ".join(v(x) for x in values) + "]")
    return "\n".join(lines) + "\n"


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def main(binary: str) -> None:
    tmp = Path(tempfile.mkdtemp())
    file = tmp / "sweep.toml"
    file.write_text(toml(SPEC))
    rows = {}
    for threads in ("1", str(os.cpu_count())):
        env = {**os.environ, "RAYON_NUM_THREADS": threads}
        cmd = [binary, "sweep", str(file), "--out", str(tmp / f"cli{threads}"), "--no-plots"]
        rows[f"CLI, {threads} thread(s)"], _ = timed(lambda: subprocess.run(cmd, env=env, check=True, capture_output=True))
    rows["gannet.sweep (every core)"], expected = timed(lambda: gannet.sweep(file))
    for n in (1, 2):
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                          dashboard_address=":0", env={"RAYON_NUM_THREADS": "1"}) as cluster, Client(cluster) as c:
            c.run(lambda: None)
            seconds, got = timed(lambda: gannet.dask.sweep(file, c))
            assert got.equals(expected)
            rows[f"gannet.dask, {n} worker(s), {gannet.dask.BATCHES_PER_WORKER * n} batches"] = seconds
    print(f"{len(expected)} runs")
    print("| how | wall time (s) |\n| --- | --- |")
    for k, s in rows.items():
        print(f"| {k} | {s:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1])
