"""Sweeps on a dask.distributed cluster: :func:`sweep` deals a sweep's runs into batches
(:func:`_split`), runs each batch as one task on the workers and puts their rows back in the
sweep's order, so that the DataFrame equals the one :func:`gannet.sweep` and the CLI's
results.csv give, each run once.

A worker that dies mid-sweep loses only its batches in flight, which the scheduler runs again
elsewhere; a batch's rows are kept once, by its index. With ``out``, each finished batch is
written to that folder (a numpy .npz) as it arrives, and a later call with the same folder
(after a crash, a stop, a lost cluster) runs only the batches not there.

Needs ``dask[distributed]`` (``pip install "./python[dask]"``).
"""

from __future__ import annotations

import json
import os
import sys
import threading
from concurrent.futures import CancelledError
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np
import pandas as pd

from . import PathLike, ScenarioError, SweepColumns, _gannet, _sweep_frame, _sweep_source

__all__ = ["sweep", "local_cluster"]

#: Batches per worker when the caller names no count: enough for the scheduler to balance
#: uneven runs and to lose little to a dead worker, few enough that a task's overhead (about
#: two milliseconds of a worker's: on 2 workers and the 20,000-drop benchmark, 32 and 64
#: batches took 6 and 18 % longer than 16, and 8 took 3 % longer) stays small beside a batch.
BATCHES_PER_WORKER = 8

#: What a resumable folder keeps beside the batches: the sweep and how it was split.
MANIFEST = "manifest.json"


def run_batch(spec_json: str, start: int, end: int, step: int) -> SweepColumns:
    """One batch on a worker: the sweep's runs ``range(start, end, step)``, their rows of
    results.csv in columns (``_gannet.sweep``'s): the numbers travel as float64, neither
    written as text on the worker nor parsed on the client."""
    return _gannet.sweep(None, spec_json, (start, end, step))


def _split(runs: int, count: int) -> List[Tuple[int, int, int]]:
    """The sweep's runs dealt into ``count`` batches like cards, ``(start, end, step)`` as
    Python's ``range`` takes them: batch k holds runs k, k + count, k + 2 count, ... A batch
    is then a sample of the whole sweep, whose runs' costs change along its order (a stiff
    spring's drop takes more steps, a 3-D case more than a 1-D one), so that the batches cost
    alike and the workers run out of work together; the first batches kept in ``out`` already
    span the sweep."""
    return [(k, runs, count) for k in range(count)]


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
    ``out``, a folder (made if missing, in an existing one, as the CLI's ``--out``), the
    finished batches are kept there and a later call resumes from them. ``engine`` replaces
    the sweep's own, as :func:`gannet.sweep`'s: with ``"rapier"`` each case is a 3-D drop of
    milliseconds, where a cluster pays off."""
    if batches is not None and (not isinstance(batches, int) or batches < 1):
        raise ValueError(f"batches = {batches!r}: allowed a whole number of at least 1")
    path, spec = _sweep_source(path_or_spec)
    runs, spec_json = _gannet.sweep_read(path, spec, engine)
    folder = None if out is None else Path(out)
    if folder is not None:
        _gannet.output_folder(os.fspath(folder))
    own = None
    if client is None:
        own = _local_cluster()
        client = own[1]
    try:
        workers = max(1, _workers(client))
        slices = _split(runs, max(1, min(runs, batches or BATCHES_PER_WORKER * workers)))
        if folder is not None:
            slices = _manifest(folder, spec_json, runs, slices)
        done = _finished(folder, slices)
        done.update(_run(client, spec_json, slices, done, folder, runs))
    finally:
        if own is not None:
            own[1].close()
            own[0].close()
    frame = _sweep_frame([done[k] for k in range(1, len(slices) + 1)])
    # The rows in the batches' order, each run's row at its index: the sweep's order.
    dealt = np.concatenate([np.arange(*s) for s in slices])
    return frame.take(np.argsort(dealt, kind="stable")).reset_index(drop=True)


def local_cluster(n_workers: Optional[int] = None, **kwargs: Any):
    """A ``distributed.LocalCluster`` for sweeps, the one :func:`sweep` starts without a
    client: ``n_workers`` single-threaded worker processes (one per core by default), each
    keeping the Rust side to one thread (``RAYON_NUM_THREADS=1``; a sweep in one process
    otherwise uses every core), with the package imported as it starts. Further keyword
    arguments go to ``LocalCluster``."""
    from distributed import LocalCluster

    options = dict(
        n_workers=n_workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=":0",
        env={"RAYON_NUM_THREADS": "1"},
        # Imported as each worker starts, so that a sweep's first batches do not wait for it.
        preload=["gannet.dask"],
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
    client: Any,
    spec_json: str,
    slices: List[Tuple[int, int, int]],
    done: Dict[int, SweepColumns],
    folder: Optional[Path],
    runs: int,
) -> Dict[int, SweepColumns]:
    """Submit every batch not done, check every run of the sweep on the client while they run
    (:class:`_Check`), then keep each batch's rows as it arrives (in ``folder`` too). A bad
    run, found by the check or by a worker, cancels the batches, removes those kept and raises
    the CLI's error: that of the sweep's first bad run."""
    from distributed import as_completed

    count = len(slices)
    todo = [k for k in range(1, count + 1) if k not in done]
    futures = {
        client.submit(run_batch, spec_json, *slices[k - 1], pure=False): k for k in todo
    }
    check = _Check(client, spec_json, runs, list(futures))
    check.start()
    rows: Dict[int, SweepColumns] = {}
    try:
        for future in as_completed(list(futures)):
            k = futures[future]
            try:
                data = future.result()
            except Exception:
                # A batch failed, or the check found a bad run and cancelled the batches.
                client.cancel(list(futures))
                check.halt()
                bad = check.error or _first_bad_run(spec_json, runs)
                if bad is None:
                    raise  # not a bad run: the batch's own error, the folder kept to resume
                if folder is not None:
                    _forget(folder, count)
                raise bad from None
            if k in rows:
                continue
            rows[k] = data
            if folder is not None:
                _keep(folder, k, count, slices[k - 1], data)
    except BaseException:
        client.cancel(list(futures))
        raise
    finally:
        check.halt()
    # Every batch ran, so every run was built, and checked, on a worker: the check can stop.
    return rows


#: The runs :class:`_Check` builds in one call at least: a few milliseconds of a 1-D sweep's,
#: so that it stops soon when told; and at most this many calls, each of which reads the sweep
#: again (a grid of one long list is as long as the sweep: the calls then cost in all a few
#: times reading it, not runs / 1024 times).
CHECK_RUNS_PER_CALL = 1024
CHECK_CALLS = 64


class _Check(threading.Thread):
    """Every run of the sweep built and checked on the client while the workers run them, in
    order, slice by slice: a bad run found cancels the batches (``error`` holds the CLI's
    error, that of the first bad run), so that a long sweep is refused early. On Linux the
    thread runs at the lowest priority (nice 19): on a machine it shares with the workers it
    takes only what they leave. It is told to stop once every batch has run: each of their
    runs was then built, and so checked, on a worker."""

    def __init__(self, client: Any, spec_json: str, runs: int, futures: list) -> None:
        super().__init__(name="gannet-sweep-check", daemon=True)
        self.error: Optional[ScenarioError] = None
        self._client, self._spec_json, self._runs, self._futures = client, spec_json, runs, futures
        self._halted = threading.Event()

    def run(self) -> None:
        _lowest_priority()
        try:
            step = max(CHECK_RUNS_PER_CALL, -(-self._runs // CHECK_CALLS))
            for at in range(0, self._runs, step):
                if self._halted.is_set():
                    return
                _gannet.sweep_check(self._spec_json, at, at + step)
        except ScenarioError as e:  # a bad run: the caller's thread raises it
            self.error = e
            if not self._halted.is_set():
                self._client.cancel(self._futures)

    def halt(self) -> None:
        """Stop after the slice being checked, and wait for that."""
        self._halted.set()
        if self.is_alive():
            self.join()


def _lowest_priority() -> None:
    """The calling thread at nice 19, where the system sets a thread's priority (Linux; a
    thread's id given to setpriority there is the thread). Elsewhere, or where it is refused,
    it keeps its priority: the check then shares the cores evenly, as any thread."""
    if sys.platform.startswith("linux"):
        try:
            os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), 19)
        except OSError:
            pass


def _first_bad_run(spec_json: str, runs: int) -> Optional[ScenarioError]:
    """The error of the sweep's first bad run, as the CLI names it; None if every run is good."""
    try:
        _gannet.sweep_check(spec_json, 0, runs)
    except ScenarioError as e:
        return e
    return None


def _batch_file(folder: Path, k: int, count: int) -> Path:
    return folder / f"batch-{k:05d}-of-{count:05d}.npz"


def _keep(
    folder: Path, k: int, count: int, runs: Tuple[int, int, int], data: SweepColumns
) -> None:
    """Write a batch's columns (a numpy .npz: ``runs``, its ``(start, end, step)``; ``text``,
    the CSV of its text columns as bytes; ``names``; ``values``, its metric columns) whole or
    not at all: a crash leaves no half file behind."""
    text, names, values = data
    final = _batch_file(folder, k, count)
    part = final.with_suffix(".part")
    with open(part, "wb") as f:
        np.savez(
            f,
            runs=np.array(runs, dtype=np.int64),
            text=np.frombuffer(text, dtype=np.uint8),
            names=np.array(names),
            values=np.frombuffer(values, dtype="<f8").reshape(len(names), -1),
        )
    os.replace(part, final)


def _load(path: Path, runs: Tuple[int, int, int]) -> Optional[SweepColumns]:
    """The batch of the sweep's ``runs`` that :func:`_keep` wrote at ``path``; None if the
    file holds another batch, or is not one (the batch is then run again)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            if tuple(int(x) for x in z["runs"]) != tuple(runs):
                return None
            names = [str(n) for n in z["names"]]
            values = z["values"].astype("<f8")
            if values.shape != (len(names), len(range(*runs))):
                return None
            return z["text"].tobytes(), names, values.tobytes()
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _forget(folder: Path, count: int) -> None:
    """The batches a bad sweep's folder holds, and its manifest, removed: the sweep cannot end."""
    for k in range(1, count + 1):
        _batch_file(folder, k, count).unlink(missing_ok=True)
    (folder / MANIFEST).unlink(missing_ok=True)


def _slices(given: Any, runs: int) -> Optional[List[Tuple[int, int, int]]]:
    """A manifest's batches, ``(start, end, step)`` each, whole numbers, if together they hold
    each of the ``runs`` runs once, and each a run at least; else None. The sizes are checked
    before any list of runs is made, so that a corrupt manifest costs nothing."""
    try:
        slices = [tuple(s) for s in given]
    except TypeError:
        return None
    if not slices or any(
        len(s) != 3 or any(type(x) is not int for x in s) or s[0] < 0 or s[2] < 1
        for s in slices
    ):
        return None
    sizes = [len(range(*s)) for s in slices]
    if min(sizes) == 0 or sum(sizes) != runs:
        return None
    held = np.concatenate([np.arange(*s) for s in slices])
    if not np.array_equal(np.sort(held), np.arange(runs)):
        return None
    return slices


def _finished(
    folder: Optional[Path], slices: List[Tuple[int, int, int]]
) -> Dict[int, SweepColumns]:
    """The batches the folder holds, by index (from 1), each checked to be the one of its
    slice of the runs."""
    if folder is None:
        return {}
    count = len(slices)
    found = {}
    for k in range(1, count + 1):
        path = _batch_file(folder, k, count)
        batch = _load(path, slices[k - 1]) if path.is_file() else None
        if batch is not None:
            found[k] = batch
    return found


def _manifest(
    folder: Path, spec_json: str, runs: int, slices: List[Tuple[int, int, int]]
) -> List[Tuple[int, int, int]]:
    """The folder's split of this sweep, its batches' slices (written on first use); a folder
    of another sweep is refused rather than mixed in."""
    path = folder / MANIFEST
    if path.is_file():
        m = json.loads(path.read_text())
        if m.get("sweep") != json.loads(spec_json) or m.get("runs") != runs:
            raise ScenarioError(
                f"out: {folder} holds the batches of another sweep (allowed: the folder of this "
                "sweep, or a new one)"
            )
        slices = _slices(m.get("batches"), runs)
        if slices is None:
            raise ScenarioError(
                f"out: {folder}/{MANIFEST} holds no split of this sweep's {runs} runs (allowed: "
                "the folder of this sweep as gannet.dask.sweep wrote it, or a new one)"
            )
        return slices
    path.write_text(json.dumps({"sweep": json.loads(spec_json), "runs": runs, "batches": slices}))
    return slices
