"""Sweeps on a dask.distributed cluster: :func:`sweep` splits a sweep's runs into batches (the
slices of ``gannet sweep --shard K/N``), runs each batch as one task on the workers and joins
their rows in order, so that the DataFrame equals the one :func:`gannet.sweep` and the CLI's
results.csv give, each run once.

A worker that dies mid-sweep loses only its batches in flight, which the scheduler runs again
elsewhere; a batch's rows are kept once, by its index. With ``out``, each finished batch is
written to that folder as it arrives, and a later call with the same folder (after a crash, a
stop, a lost cluster) runs only the batches not there.

Needs ``dask[distributed]`` (``pip install "./python[dask]"``).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Dict, Mapping, Optional, Union

import pandas as pd

from . import PathLike, _gannet, _read_csv, _sweep_source, ScenarioError

__all__ = ["sweep", "local_cluster"]

#: Batches per worker when the caller names no count: enough for the scheduler to balance
#: uneven runs and to lose little to a dead worker, few enough that a task's overhead (about
#: a millisecond) stays small beside a batch of 30-microsecond drops.
BATCHES_PER_WORKER = 8

#: What a resumable folder keeps beside the batches: the sweep and how it was split.
MANIFEST = "manifest.json"


def run_batch(spec_json: str, index: int, count: int) -> bytes:
    """One batch on a worker: the K-th (``index``, from 1) of ``count`` slices of the sweep's
    runs, as the CSV text ``gannet sweep --shard K/N`` writes."""
    return _gannet.sweep(None, spec_json, (index, count))


def sweep(
    path_or_spec: Union[PathLike, Mapping[str, Any]],
    client: Any = None,
    *,
    out: Optional[PathLike] = None,
    batches: Optional[int] = None,
    engine: Optional[str] = None,
) -> pd.DataFrame:
    """Run a sweep file (or a dict of one) on a dask.distributed cluster: the DataFrame of its
    results.csv, equal to :func:`gannet.sweep`'s.

    ``client`` is a ``distributed.Client`` of any scheduler; without one, a ``LocalCluster``
    of one single-threaded worker process per core runs the sweep and is closed after it.
    ``batches`` is the number of tasks (default: 8 per worker, at most one per run). With
    ``out``, a folder (made if missing), the finished batches are kept there and a later call
    resumes from them. ``engine`` replaces the sweep's own, as :func:`gannet.sweep`'s: with
    ``"rapier"`` each case is a 3-D drop of milliseconds, where a cluster pays off."""
    if batches is not None and (not isinstance(batches, int) or batches < 1):
        raise ValueError(f"batches = {batches!r}: allowed a whole number of at least 1")
    path, spec = _sweep_source(path_or_spec)
    runs, spec_json = _gannet.sweep_read(path, spec, engine)
    own = None
    if client is None:
        own = _local_cluster()
        client = own[1]
    try:
        wanted = batches or BATCHES_PER_WORKER * max(1, _workers(client))
        count = max(1, min(runs, wanted))
        folder = None if out is None else Path(out)
        if folder is not None:
            count = _manifest(folder, spec_json, runs, count)
        done = _finished(folder, count)
        done.update(_run(client, spec_json, count, done, folder, runs))
    finally:
        if own is not None:
            own[1].close()
            own[0].close()
    return _read_csv(_join([done[k] for k in range(1, count + 1)]))


def local_cluster(n_workers: Optional[int] = None, **kwargs: Any):
    """A ``distributed.LocalCluster`` for sweeps, the one :func:`sweep` starts without a
    client: ``n_workers`` single-threaded worker processes (one per core by default), each
    keeping the Rust side to one thread (``RAYON_NUM_THREADS=1``; a sweep in one process
    otherwise uses every core). Further keyword arguments go to ``LocalCluster``."""
    from distributed import LocalCluster

    options = dict(
        n_workers=n_workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=":0",
        env={"RAYON_NUM_THREADS": "1"},
    )
    options.update(kwargs)
    return LocalCluster(**options)


def _local_cluster():
    from distributed import Client

    cluster = local_cluster()
    return cluster, Client(cluster)


def _workers(client: Any) -> int:
    return len(client.scheduler_info().get("workers", {}))


def _run(
    client: Any, spec_json: str, count: int, done: Dict[int, bytes], folder, runs: int
) -> Dict[int, bytes]:
    """Submit every batch not done, check every run of the sweep while the first batches run
    (a bad sweep cancels them and raises the CLI's error before any batch is kept), then each
    batch's rows as it arrives (kept in ``folder``)."""
    from distributed import as_completed

    todo = [k for k in range(1, count + 1) if k not in done]
    futures = {
        client.submit(run_batch, spec_json, k, count, pure=False): k for k in todo
    }
    try:
        # Every run built and checked on the client's cores (the GIL released meanwhile).
        checked, _ = _gannet.sweep_plan(None, spec_json)
        if checked != runs:
            raise RuntimeError(f"the sweep has {checked} runs checked but {runs} read")
    except BaseException:
        client.cancel(list(futures))
        raise
    rows: Dict[int, bytes] = {}
    for future in as_completed(list(futures)):
        k = futures[future]
        data = future.result()
        if k in rows:
            continue
        rows[k] = data
        if folder is not None:
            _keep(folder, k, count, data)
    return rows


def _batch_file(folder: Path, k: int, count: int) -> Path:
    return folder / f"batch-{k:05d}-of-{count:05d}.csv"


def _keep(folder: Path, k: int, count: int, data: bytes) -> None:
    """Write a batch's rows whole or not at all (a crash leaves no half file behind)."""
    final = _batch_file(folder, k, count)
    part = final.with_suffix(".part")
    part.write_bytes(data)
    os.replace(part, final)


def _finished(folder: Optional[Path], count: int) -> Dict[int, bytes]:
    if folder is None:
        return {}
    return {
        k: _batch_file(folder, k, count).read_bytes()
        for k in range(1, count + 1)
        if _batch_file(folder, k, count).is_file()
    }


def _manifest(folder: Path, spec_json: str, runs: int, count: int) -> int:
    """The folder's split of this sweep (written on first use); a folder of another sweep is
    refused rather than mixed in."""
    folder.mkdir(exist_ok=True)
    path = folder / MANIFEST
    if path.is_file():
        m = json.loads(path.read_text())
        if m.get("sweep") != json.loads(spec_json) or m.get("runs") != runs:
            raise ScenarioError(
                f"out: {folder} holds the batches of another sweep (allowed: the folder of this "
                "sweep, or a new one)"
            )
        return int(m["batches"])
    path.write_text(json.dumps({"sweep": json.loads(spec_json), "runs": runs, "batches": count}))
    return count


def _join(parts) -> bytes:
    """The batches' CSV texts as one: the first header, then every batch's rows in order."""
    header = parts[0].split(b"\n", 1)[0] + b"\n"
    body = b"".join(p.split(b"\n", 1)[1] for p in parts)
    return header + body
