"""mexi.run and mexi.Twin are the same twin as the `mexi` binary: the same trace.csv, byte for
byte, and the same signals tick for tick, bit for bit."""
import math

import numpy as np
import pytest

import mexi
from conftest import SHORT_SCENARIO


@pytest.fixture(scope="module")
def py_run(tmp_path_factory):
    return mexi.run(SHORT_SCENARIO, out=tmp_path_factory.mktemp("py") / "loud_noise")


def test_run_result(py_run):
    assert py_run.passed is True and py_run.ended == "completed" and py_run.ticks == 250
    names = [v.name for v in py_run.expectations]
    assert "heard_left" in names and "head_right" in names
    for v in py_run.expectations:
        name, kind, passed, time_s, detail = v
        assert kind in ("event", "range", "order") and passed is True and isinstance(detail, str)
        assert time_s is None or 0 <= time_s <= 10
    for f in ("trace.csv", "summary.json", "state.png", "report.html"):
        assert (py_run.out_dir and __import__("pathlib").Path(py_run.out_dir, f).is_file()), f


def test_run_trace_columns(py_run):
    trace = py_run.trace
    assert all(c.dtype == np.float64 and c.shape == (250,) for c in trace.values())
    assert np.allclose(trace["t"], np.arange(250) * 0.04)
    assert trace["percept.noise.strength"].max() > 0.2
    assert np.isnan(trace["percept.toy.distance"]).all(), "an empty field is NaN"
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            py_run.to_pandas()
    else:
        assert py_run.to_pandas().shape == (250, len(trace))


def test_trace_is_byte_identical_to_the_binarys(py_run, cli_run):
    ours = (__import__("pathlib").Path(py_run.out_dir) / "trace.csv").read_bytes()
    theirs = (cli_run / "trace.csv").read_bytes()
    assert len(ours) > 10000 and ours == theirs


def same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


def test_stepped_twin_equals_the_binarys_trace_bit_for_bit(cli_run):
    cli = mexi.read_trace(cli_run / "trace.csv")
    twin = mexi.Twin(SHORT_SCENARIO)
    assert twin.signal_names == list(cli)
    k = 0
    while not twin.done:
        signals = twin.step().signals
        bad = [n for n, v in signals.items() if not same(v, cli[n][k])]
        assert not bad, f"tick {k}: {bad[:5]} differ"
        k += 1
    assert k == len(cli["t"])
    for name, column in twin.trace().items():
        np.testing.assert_array_equal(column, cli[name], err_msg=name)
