# Stubs of the package mexi for editors and type checkers (docs/python.md).
from os import PathLike
from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]

class InputError(ValueError):
    """Bad input: str is 'FILE:LINE: what' (or 'FILE: what'), as the CLI prints it."""
    file: str
    line: int  # 0: no line
    message: str

class WriteError(OSError):
    """An output could not be written (the CLI's exit code 3)."""

def project_root() -> str:
    """The project root (models/, config/, data/): $MEXI_ROOT, else the source tree."""

class TickRecord(dict[str, Any]):
    """One tick's record; keys also as attributes."""
    k: int
    t: float
    percepts: list[dict[str, Any]]
    servos: dict[str, dict[str, float]]
    leds: list[int]
    bus_ok: bool
    bus_status: str
    speech: Optional[dict[str, Any]]
    times: dict[str, float]
    signals: dict[str, float]

class Trace(dict[str, npt.NDArray[np.float64]]):
    """{column name: float64 array}, in trace.csv's column order."""
    def to_pandas(self) -> Any: ...

def read_trace(path: _Path) -> Trace:
    """A trace.csv as {column: float64 array}; NaN for empty fields; bit-exact."""

class Twin:
    """The closed loop of one scenario, stepped one 40 ms tick at a time."""
    def __init__(self, scenario: _Path, seed: Optional[int] = None, config: Optional[_Path] = None) -> None: ...
    def step(self) -> TickRecord:
        """Runs the next tick (GIL released) and returns its record."""
    def run(self, seconds: Optional[float] = None) -> Optional[TickRecord]:
        """Steps for `seconds` of simulated time (None: to the end)."""
    def record(self) -> TickRecord:
        """The last tick's record."""
    def eyes(self, copy: bool = False) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.uint8]]:
        """(left, right), each (H, W, 3) uint8 BGR; read-only views unless copy."""
    def trace(self) -> Trace:
        """Every tick stepped so far, as trace.csv's columns."""
    @property
    def done(self) -> bool: ...
    @property
    def t(self) -> float: ...
    @property
    def ticks(self) -> int: ...
    @property
    def planned_ticks(self) -> int: ...
    @property
    def tick_s(self) -> float: ...
    @property
    def seed(self) -> int: ...
    @property
    def scenario_name(self) -> str: ...
    @property
    def signal_names(self) -> list[str]: ...

class Verdict(tuple[str, str, bool, Optional[float], str]):
    """(name, kind, passed, time_s, detail)."""
    @property
    def name(self) -> str: ...
    @property
    def kind(self) -> str: ...
    @property
    def passed(self) -> bool: ...
    @property
    def time_s(self) -> Optional[float]: ...
    @property
    def detail(self) -> str: ...

class RunResult:
    """What mexi.run gives back."""
    out_dir: str
    passed: bool
    ended: str
    ticks: int
    wall_s: float
    stop_signal: int
    expectations: list[Verdict]
    checks: list[Verdict]
    mujoco_warnings: int
    video_frames: int
    gl_renderer: str
    bus: str
    @property
    def trace(self) -> Trace: ...
    def to_pandas(self) -> Any: ...

def run(scenario: _Path, out: Optional[_Path] = None, seed: Optional[int] = None, config: Optional[_Path] = None,
        record: bool = False) -> RunResult:
    """Runs a scenario as `mexi run ... --quiet` does."""
