"""The MEXI twin from Python: the C++ engine (the same rig, loop and runs as the ``mexi``
command) stepped tick by tick or run whole. See docs/python.md.

    import mexi
    twin = mexi.Twin("scenarios/walk_up.yaml")
    rec = twin.step()
    rec.signals["behavior.FollowFace.weight"]

    result = mexi.run("scenarios/loud_noise.yaml", out="out/loud")
    result.passed, result.trace["t"]
"""
import os as _os
import pkgutil as _pkgutil

# the compiled part (build/python/mexi/_mexi*.so) lives in the build tree, this file in the
# source tree: both folders are the package (PYTHONPATH=build/python:python)
__path__ = _pkgutil.extend_path(__path__, __name__)

from mexi import _mexi  # noqa: E402
from mexi._mexi import InputError, WriteError, project_root  # noqa: E402,F401

__all__ = ["Twin", "TickRecord", "Trace", "RunResult", "Verdict", "run", "read_trace", "InputError", "WriteError",
           "project_root"]


class TickRecord(dict):
    """One tick's record as a dict whose keys are also attributes.

    Keys: ``k`` (tick number), ``t`` (the tick's start, s), ``percepts`` (list of dicts: ``type``
    face|toy|tux|noise, ``strength``, ``azimuth``, ``elevation`` (rad, left/up positive),
    ``distance`` (m, NaN where unknown), ``box`` (x, y, w, h in pixels of the eye image),
    ``center`` (x, y px), ``eye`` (left|right|both|None), ``track_id``, ``missed_ticks``),
    ``servos`` ({name: {target, velocity, position, pulse_us}}, rad, rad/s, µs), ``leds`` (8
    brow levels 0..255), ``bus_ok``, ``bus_status``, ``speech`` (None or {opening, speaking}),
    ``times`` (this tick's stage seconds) and ``signals`` ({name: float}: every trace.csv
    column, named as TickSignals names them, e.g. ``behavior.FollowFace.weight``).
    """

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


class Twin:
    """The closed loop of one scenario, stepped one 40 ms tick at a time.

    The same rig and loop as ``mexi run`` (so the same signals, tick for tick), without its
    observers: nothing is written but the scene, into a temporary folder removed with the twin.

    Args:
        scenario: a scenario file (YAML, docs/scenario-format.md).
        seed: overrides the scenario's seed (as ``mexi run --seed``).
        config: a run config file (YAML, as ``mexi run --config``); None: config/run.yaml's defaults.

    Raises:
        InputError: bad input, with the CLI's message ``FILE:LINE: what``.
    """

    def __init__(self, scenario, seed=None, config=None):
        self._twin = _mexi.Twin(_os.fspath(scenario), seed, None if config is None else _os.fspath(config))

    def step(self):
        """Runs the next tick (render, perceive, decide, write, physics; the GIL is released
        meanwhile) and returns its :class:`TickRecord`. Raises RuntimeError once :attr:`done`."""
        return TickRecord(self._twin.step())

    def run(self, seconds=None):
        """Steps until ``seconds`` more of simulated time have run (None: to the end, or until
        :attr:`done`); returns the last :class:`TickRecord`, or None when no tick ran."""
        rec = None
        end = None if seconds is None else self.t + seconds - 1e-9
        while not self.done and (end is None or self.t < end):
            rec = self.step()
        return rec

    def record(self):
        """The last tick's :class:`TickRecord` (as :meth:`step` returned it)."""
        return TickRecord(self._twin.record())

    def eyes(self, copy=False):
        """Both eye images of the last tick as ``(left, right)``: numpy uint8 arrays of shape
        (H, W, 3), BGR (OpenCV's order).

        With ``copy=False`` (the default) they are read-only views of the record's images, no
        copy: their memory stays valid as long as the arrays live (the base holds a reference
        to the image buffer), but the next :meth:`step` renders into the same buffer, so their
        pixels then are the next tick's. Pass ``copy=True`` (or call ``.copy()``) to keep a
        tick's images. Raises RuntimeError before the first tick."""
        d = self._twin.eyes(copy)
        return d["left"], d["right"]

    def trace(self):
        """Every tick stepped so far as ``{signal name: float64 array}``: the columns of the
        trace.csv that ``mexi run`` writes, with the same names and values (NaN where it has an
        empty field)."""
        return Trace(self._twin.trace())

    @property
    def done(self):
        """True once every tick of the scenario (its duration) has run."""
        return self._twin.done

    @property
    def t(self):
        """Simulated seconds so far (ticks x tick_s): the start of the next tick."""
        return self._twin.t

    @property
    def ticks(self):
        """Ticks stepped so far."""
        return self._twin.ticks

    @property
    def planned_ticks(self):
        """The scenario's duration in ticks."""
        return self._twin.planned_ticks

    @property
    def tick_s(self):
        """Simulated seconds per tick (1 / the run config's tick rate)."""
        return self._twin.tick_s

    @property
    def seed(self):
        """The run's seed."""
        return self._twin.seed

    @property
    def scenario_name(self):
        """The scenario's name."""
        return self._twin.scenario_name

    @property
    def signal_names(self):
        """The signals' names, in trace.csv's column order."""
        return self._twin.signal_names

    def __repr__(self):
        return f"<mexi.Twin {self.scenario_name!r} t={self.t:.2f}s ticks={self.ticks}/{self.planned_ticks}>"


class Trace(dict):
    """A trace as ``{column name: numpy float64 array}``, in the file's column order."""

    def to_pandas(self):
        """The trace as a pandas DataFrame (raises ImportError where pandas is not installed)."""
        import pandas
        return pandas.DataFrame(dict(self))


def read_trace(path):
    """Reads a trace.csv as a :class:`Trace`: one float64 array per column, NaN for an empty
    field. The values are bit-exact (the file holds each double's shortest round-trip text)."""
    import numpy as np
    with open(_os.fspath(path), encoding="ascii") as f:
        names = f.readline().rstrip("\n").split(",")
        nan = float("nan")
        rows = [[float(v) if v else nan for v in line.rstrip("\n").split(",")] for line in f if line.strip()]
    values = np.array(rows, dtype=np.float64).reshape(len(rows), len(names))
    return Trace((name, np.ascontiguousarray(values[:, i])) for i, name in enumerate(names))


class Verdict(tuple):
    """One expectation's or check's verdict: (name, kind, passed, time_s, detail); also as
    attributes. kind: event, range, order, physics, limits, bus; time_s: when an event
    happened, or None."""

    __slots__ = ()

    def __new__(cls, name, kind, passed, time_s, detail):
        return super().__new__(cls, (name, kind, passed, time_s, detail))

    name = property(lambda self: self[0], doc="The expectation's name.")
    kind = property(lambda self: self[1], doc="event, range, order, physics, limits or bus.")
    passed = property(lambda self: self[2], doc="Whether it held.")
    time_s = property(lambda self: self[3], doc="When an event happened, or None.")
    detail = property(lambda self: self[4], doc="What was found, in words.")


class RunResult:
    """What :func:`run` gives back: ``passed``, ``ended`` (as summary.json has it: completed,
    interrupted by SIGINT, error: ...), ``ticks``, ``wall_s``, ``out_dir``, ``expectations`` and
    ``checks`` (lists of :class:`Verdict`), and ``trace``: the run's trace.csv, read when first
    asked for (:func:`read_trace`)."""

    def __init__(self, d):
        self.out_dir = d["out_dir"]
        self.passed = d["passed"]
        self.ended = d["ended"]
        self.ticks = d["ticks"]
        self.wall_s = d["wall_s"]
        self.stop_signal = d["stop_signal"]
        self.expectations = [Verdict(*e) for e in d["expectations"]]
        self.checks = [Verdict(*e) for e in d["checks"]]
        self.mujoco_warnings = d["mujoco_warnings"]
        self.video_frames = d["video_frames"]
        self.gl_renderer = d["gl_renderer"]
        self.bus = d["bus"]
        self._trace = None

    @property
    def trace(self):
        """The run's trace.csv as ``{column name: float64 array}`` (a :class:`Trace`)."""
        if self._trace is None:
            self._trace = read_trace(_os.path.join(self.out_dir, "trace.csv"))
        return self._trace

    def to_pandas(self):
        """The trace as a pandas DataFrame (needs pandas)."""
        return self.trace.to_pandas()

    def __repr__(self):
        return f"<mexi.RunResult {'passed' if self.passed else 'FAILED'} {self.ended} ticks={self.ticks} {self.out_dir!r}>"


def run(scenario, out=None, seed=None, config=None, record=False):
    """Runs a scenario as ``mexi run SCENARIO [--out OUT] [--seed N] [--config FILE] [--record]
    --quiet`` does, into the same files (trace.csv, summary.json, state.png, report.html,
    video.mp4 with record), with the GIL released; returns a :class:`RunResult`.

    Args:
        scenario: a scenario file.
        out: the output folder; None: out/<scenario name> (relative to the working directory).
        seed: overrides the scenario's seed.
        config: a run config file; None: config/run.yaml's defaults.
        record: also write video.mp4.

    Raises:
        InputError: bad input (the CLI's exit code 2), with its message ``FILE:LINE: what``.
        WriteError: an output could not be written (exit code 3).
    """
    return RunResult(_mexi.run(_os.fspath(scenario), None if out is None else _os.fspath(out), seed,
                               None if config is None else _os.fspath(config), record))
