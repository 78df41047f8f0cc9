"""Type stubs of the Rust extension ``gannet._gannet``; use the package ``gannet``, which
wraps these calls with numpy and pandas."""

from typing import List, Optional, Tuple

class ScenarioError(ValueError):
    """Bad input: the CLI's one-line message naming the field, the value and what is allowed."""

class Scenario:
    """A checked scenario (``gannet.Scenario`` wraps it)."""

    @property
    def segments(self) -> int: ...
    def title(self) -> str: ...
    def to_json(self) -> str: ...

def scenario(
    path: Optional[str] = None,
    table_json: Optional[str] = None,
    cone: Optional[float] = None,
    spring: Optional[str] = None,
    damping: Optional[float] = None,
    speed: Optional[float] = None,
    height: Optional[float] = None,
    duration: Optional[float] = None,
) -> Scenario:
    """The scenario of a file or of a JSON table, with the drop flags set, checked."""

def simulate(scenario: Scenario, series: bool = True) -> Tuple[str, Optional[bytes]]:
    """The drop's ``gannet simulate --json`` line and, with ``series``, its ``--csv`` text."""

def law(
    depth: bytes,
    velocity: bytes,
    beta_deg: Optional[float] = None,
    diameter: Optional[float] = None,
    h_body: Optional[float] = None,
) -> Tuple[List[str], bytes]:
    """The law at each (depth, velocity) of two equal-length float64 buffers: the names of the
    values and the values, one column after another, as float64 bytes."""

def sweep(
    path: Optional[str] = None,
    spec_json: Optional[str] = None,
    runs: Optional[Tuple[int, int, int]] = None,
    engine: Optional[str] = None,
) -> Tuple[bytes, List[str], bytes]:
    """The sweep's results.csv (with ``runs`` ``(start, end, step)``, of the runs
    ``range(start, end, step)`` only, in that order; with ``engine``, ``"1d"`` or
    ``"rapier"``, its cases dropped there, as ``--engine``) in columns: the CSV text of its
    text columns (the swept fields and ``peak_kind_body``), the names of its metric columns,
    and their values as little-endian float64 bytes, one column after another, each the
    number results.csv's text reads back to (NaN where it is empty)."""

def sweep_read(
    path: Optional[str] = None, spec_json: Optional[str] = None, engine: Optional[str] = None
) -> Tuple[int, str]:
    """The sweep's number of runs, and the sweep (its ``engine`` replaced by the one given) as
    JSON text for :func:`sweep` and :func:`sweep_check` on any machine; only its first run
    built: :func:`sweep_check` checks the others."""

def output_folder(path: str) -> None:
    """Make the folder ``path`` if missing, by the CLI's rule for ``--out`` (a new folder in an
    existing one); else raise :class:`ScenarioError` with the CLI's message."""

def sweep_check(spec_json: str, start: int, end: int) -> int:
    """Runs ``start`` to ``end`` (excluded; clipped to the sweep's) of the sweep ``spec_json``
    (:func:`sweep_read`'s JSON text) built and checked, not run: how many there are. The
    first bad one raises :class:`ScenarioError` with the CLI's message."""

def fit(
    path: str,
    vary: List[str],
    fix: List[str],
    window: Optional[Tuple[float, float]] = None,
    fit_bias: bool = False,
    no_fit: bool = False,
    bootstrap: Optional[int] = None,
    seed: Optional[int] = None,
    out: Optional[str] = None,
) -> str:
    """The fit report as fit.json's text."""
