"""Gannet from Python: the water-entry force law of conical noses, drops of segmented
projectiles, design sweeps and fits on measured drops.

Every call runs the same Rust code as the ``gannet`` command line, through the same writers, so
that the results equal the CLI's to the last digit:

- :class:`Scenario` is a checked scenario (``gannet simulate --scenario FILE --cone ...``);
- :func:`simulate` runs its drop: ``.metrics`` is ``gannet simulate --json``, ``.series`` the
  ``--csv`` time series as a pandas DataFrame;
- :func:`law` evaluates the force law on numpy arrays (the names of ``gannet law --json``);
- :func:`sweep` runs a sweep file (or a dict of one) into the DataFrame of its results.csv;
- :func:`fit` calibrates the law on measured drops: the report of ``gannet fit --json``.

Bad input raises :class:`ScenarioError` (a ``ValueError``) with the CLI's one-line message,
naming the field, the value and what is allowed. The computing calls release the GIL.
"""

from __future__ import annotations

import io
import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import pandas as pd

from . import _gannet
from ._gannet import ScenarioError

__all__ = [
    "Scenario",
    "ScenarioError",
    "SimulationResult",
    "fit",
    "law",
    "simulate",
    "sweep",
]

PathLike = Union[str, "os.PathLike[str]"]
Number = Union[int, float]

#: The CLI's message for a flag that is not a number (``gannet simulate --cone x``).
_NOT_A_NUMBER = "not a number (allowed: a number such as 60, 2.5 or 1e-3)"


def _number(name: str, value: Any) -> Optional[float]:
    """``value`` as a float, or a :class:`ScenarioError` naming ``name``."""
    if value is None:
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ScenarioError(f"{name}: {value!r}: {_NOT_A_NUMBER}") from None


def _to_json(name: str, d: Mapping[str, Any]) -> str:
    """A dict as JSON text for the Rust side (TOML has no null nor NaN: refused here)."""
    if not isinstance(d, Mapping):
        raise TypeError(f"{name}: a dict, not {type(d).__name__}")
    try:
        return json.dumps(d, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise ScenarioError(f"{name}: {e}") from None


#: pandas before 3 parses floats to the nearest double only when asked (3 always does).
_ROUND_TRIP = {"float_precision": "round_trip"} if int(pd.__version__.split(".")[0]) < 3 else {}


def _read_csv(data: bytes) -> pd.DataFrame:
    """The CLI's CSV text as a frame, each number parsed to the float it was written from, each
    column's type inferred from the whole column (not from chunks of rows)."""
    return pd.read_csv(io.BytesIO(data), low_memory=False, **_ROUND_TRIP)


#: A sweep's results (or a slice of its runs) as ``_gannet.sweep`` gives them: the CSV text of
#: its text columns, the names of its metric columns, and their float64 values.
SweepColumns = Tuple[bytes, List[str], bytes]


def _sweep_frame(parts: Sequence[SweepColumns]) -> pd.DataFrame:
    """The frame of a sweep's results.csv from its slices in order: the text columns parsed
    once over every row (so that a column's type is the whole column's, as ``read_csv`` of
    results.csv infers it), the metric columns taken as they are, without a number parsed."""
    head = parts[0][0].split(b"\n", 1)[0] + b"\n"
    text = _read_csv(head + b"".join(t.split(b"\n", 1)[1] for t, _, _ in parts))
    names = parts[0][1]
    values = np.concatenate(
        [np.frombuffer(v, dtype="<f8").reshape(len(names), -1) for _, _, v in parts], axis=1
    )
    metrics = pd.DataFrame(dict(zip(names, values)), index=text.index)
    return pd.concat([text, metrics], axis=1)


def _without_none(d: Dict[str, Any]) -> Dict[str, Any]:
    """``d`` without its ``None`` values, table by table: TOML has no null, a scenario file
    leaves such a field out."""
    return {k: _without_none(v) if isinstance(v, dict) else v for k, v in d.items() if v is not None}


class Scenario:
    """A checked scenario: what to drop, into what, how, and for how long.

    ``Scenario(**flags)`` is the paper's 60 deg prototype with the firm spring at 3.1 m/s with
    the flags set; :meth:`from_file` reads a scenario file (TOML) and :meth:`from_dict` takes
    the same tables as a dict. The flags are those of ``gannet simulate``: ``cone`` (deg),
    ``spring`` (``"rigid"``, ``"firm"``, ``"soft"`` or a stiffness in N/m), ``damping``
    (N s/m), ``speed`` (m/s) or ``height`` (m), and ``duration`` (s). Every field is checked
    as the CLI checks it; a bad one raises :class:`ScenarioError`.
    """

    __slots__ = ("_inner",)

    def __init__(
        self,
        *,
        cone: Optional[Number] = None,
        spring: Union[str, Number, None] = None,
        damping: Optional[Number] = None,
        speed: Optional[Number] = None,
        height: Optional[Number] = None,
        duration: Optional[Number] = None,
    ) -> None:
        self._inner = _build(None, None, cone, spring, damping, speed, height, duration)

    @classmethod
    def from_file(cls, path: PathLike, **flags: Any) -> "Scenario":
        """The scenario file at ``path`` (a fit table it names is read relative to it), with
        ``flags`` (as :class:`Scenario`'s) set on its fields."""
        return cls._of(_build(os.fspath(path), None, **_flags(flags)))

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], **flags: Any) -> "Scenario":
        """A scenario from a dict of the scenario file's tables, e.g.
        ``{"nose": {"beta_deg": 45}, "projectile": {"spring": "soft"}, "entry": {"height": 1}}``,
        with ``flags`` set on its fields."""
        return cls._of(_build(None, _to_json("scenario", d), **_flags(flags)))

    @classmethod
    def _of(cls, inner: "_gannet.Scenario") -> "Scenario":
        s = cls.__new__(cls)
        s._inner = inner
        return s

    def to_dict(self) -> Dict[str, Any]:
        """The scenario's tables as written (the flags set, defaults filled in; a field the
        scenario leaves unset is left out, as in a file), which :meth:`from_dict` takes back."""
        return _without_none(json.loads(self._inner.to_json()))

    @property
    def segments(self) -> int:
        """The number of segments, rear body to nose."""
        return self._inner.segments

    @property
    def title(self) -> str:
        """``beta = 60 deg, firm spring (8160 N/m), U0 = 3.100 m/s``, as the CLI titles it."""
        return self._inner.title()

    def __repr__(self) -> str:
        return f"gannet.Scenario({self.title})"


_FLAGS = ("cone", "spring", "damping", "speed", "height", "duration")


def _flags(flags: Mapping[str, Any]) -> Dict[str, Any]:
    """The drop flags among ``flags``; any other name is a ``TypeError``, as Python's own."""
    unknown = sorted(set(flags) - set(_FLAGS))
    if unknown:
        raise TypeError(
            f"unexpected keyword argument {unknown[0]!r} (allowed: {', '.join(_FLAGS)})"
        )
    return dict(flags)


def _build(
    path: Optional[str],
    table: Optional[str],
    cone: Any = None,
    spring: Any = None,
    damping: Any = None,
    speed: Any = None,
    height: Any = None,
    duration: Any = None,
) -> "_gannet.Scenario":
    if spring is not None and not isinstance(spring, str):
        spring = repr(_number("spring", spring))
    return _gannet.scenario(
        path,
        table,
        _number("cone", cone),
        spring,
        _number("damping", damping),
        _number("speed", speed),
        _number("height", height),
        _number("duration", duration),
    )


class SimulationResult:
    """One drop: :attr:`metrics` (``gannet simulate --json`` as a dict, SI units) and
    :attr:`series` (``gannet simulate --csv``'s time series, every ``run.output_interval``, as
    a DataFrame whose columns are the CSV's headers, e.g. ``"t [s]"``, ``"C_body [1]"``)."""

    __slots__ = ("metrics", "_csv", "_series")

    def __init__(self, metrics: Dict[str, Any], csv: Optional[bytes]) -> None:
        self.metrics: Dict[str, Any] = metrics
        self._csv = csv
        self._series: Optional[pd.DataFrame] = None

    @property
    def series(self) -> pd.DataFrame:
        """The time series (parsed on first use); ``simulate(..., series=False)`` has none."""
        if self._csv is None:
            raise ValueError("no time series: simulate(scenario, series=True) records one")
        if self._series is None:
            self._series = _read_csv(self._csv)
        return self._series

    def __repr__(self) -> str:
        return f"gannet.SimulationResult(C_max body {self.metrics.get('c_max_body')})"


def simulate(scenario: Scenario, *, series: bool = True) -> SimulationResult:
    """Run ``scenario``'s drop (with ``series``, its time series too, as ``--csv`` does; the
    metrics come from the same run either way, as the CLI's)."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate: a gannet.Scenario, not {type(scenario).__name__}")
    metrics, csv = _gannet.simulate(scenario._inner, series)
    return SimulationResult(json.loads(metrics), csv)


def law(
    *,
    depth: Any,
    velocity: Any,
    beta_deg: Optional[Number] = None,
    diameter: Optional[Number] = None,
    h_body: Optional[Number] = None,
) -> Dict[str, np.ndarray]:
    """The force law of a cone (half-angle ``beta_deg``, base ``diameter``, body ``h_body``
    behind it; the CLI's defaults when not given) at each point of ``depth`` (m) and
    ``velocity`` (m/s), broadcast together as numpy broadcasts: a dict of arrays of their
    shape, named as ``gannet law --json`` names its keys (``depth``, ``velocity``, ``F_u``,
    ...). One call evaluates every point, in Rust, with the GIL released."""
    try:
        s, v = np.broadcast_arrays(
            np.asarray(depth, dtype=np.float64), np.asarray(velocity, dtype=np.float64)
        )
    except (TypeError, ValueError) as e:
        raise ScenarioError(f"depth and velocity: {e}") from None
    shape = s.shape
    names, data = _gannet.law(
        np.ascontiguousarray(s).tobytes(),
        np.ascontiguousarray(v).tobytes(),
        _number("beta_deg", beta_deg),
        _number("diameter", diameter),
        _number("h_body", h_body),
    )
    columns = np.frombuffer(data, dtype=np.float64).reshape(len(names), -1)
    return {name: columns[k].reshape(shape) for k, name in enumerate(names)}


def _sweep_source(path_or_spec: Union[PathLike, Mapping[str, Any]]) -> Tuple[Optional[str], Optional[str]]:
    """A sweep file's path, or a sweep dict's JSON text."""
    if isinstance(path_or_spec, Mapping):
        return None, _to_json("sweep", path_or_spec)
    return os.fspath(path_or_spec), None


def sweep(
    path_or_spec: Union[PathLike, Mapping[str, Any]], *, engine: Optional[str] = None
) -> pd.DataFrame:
    """Run a sweep file (or a dict of its tables: ``base``, ``grid``, ``cases``, and its
    ``engine``) on every core, as ``gannet sweep FILE`` does: the DataFrame of its results.csv,
    a row per run. ``engine`` (``"1d"`` or ``"rapier"``) replaces the sweep's own, as
    ``gannet sweep --engine`` does: ``"rapier"`` drops each case in the rapier3d scene, which
    takes oblique entries and bending necks (``entry.tilt_deg``, ``entry.sideways_speed``,
    ``projectile.bending_stiffness``, ...), with the same columns."""
    path, spec = _sweep_source(path_or_spec)
    return _sweep_frame([_gannet.sweep(path, spec, None, engine)])


def fit(
    experiment_path: PathLike,
    *,
    vary: Union[Mapping[str, Tuple[Number, Number]], Iterable[str], None] = None,
    fix: Union[Mapping[str, Number], Iterable[str], None] = None,
    window: Optional[Tuple[Number, Number]] = None,
    fit_bias: bool = False,
    no_fit: bool = False,
    bootstrap: Optional[int] = None,
    seed: Optional[int] = None,
    out: Optional[PathLike] = None,
) -> Dict[str, Any]:
    """Calibrate the law on the drops an experiment file lists, as ``gannet fit`` does; the
    report of ``gannet fit --json`` as a dict. ``vary`` frees fields within bounds
    (``{"projectile.spring": (2000, 30000)}`` or ``["FIELD=LO..HI"]``), ``fix`` holds fields
    (``{"FIELD": value}``), ``window`` is the fit window (s from contact), ``bootstrap`` the
    number of resamples; with ``out``, fit.toml and fit.json are written into that folder."""
    def pairs(given: Any, form: Any) -> list:
        if given is None:
            return []
        if isinstance(given, Mapping):
            return [form(k, v) for k, v in given.items()]
        return [str(s) for s in given]

    def bounds(k: str, b: Tuple[Number, Number]) -> str:
        lo, hi = b
        return f"{k}={_number(k, lo)!r}..{_number(k, hi)!r}"

    report = _gannet.fit(
        os.fspath(experiment_path),
        pairs(vary, bounds),
        pairs(fix, lambda k, v: f"{k}={_number(k, v)!r}"),
        None if window is None else (_number("window", window[0]), _number("window", window[1])),
        bool(fit_bias),
        bool(no_fit),
        bootstrap,
        seed,
        None if out is None else os.fspath(out),
    )
    return json.loads(report)
