"""mexi.Twin: stepping, the record, the eyes as arrays, the trace so far."""
import gc
import math

import numpy as np
import pytest

import mexi


@pytest.fixture(scope="module")
def twin():
    return mexi.Twin("scenarios/walk_up.yaml", seed=1)


def test_first_step_returns_the_record(twin):
    assert twin.ticks == 0 and twin.t == 0 and not twin.done
    rec = twin.step()
    assert rec.k == 0 and rec["t"] == 0.0
    assert twin.ticks == 1 and twin.t == pytest.approx(0.04)
    assert set(rec) >= {"k", "t", "percepts", "servos", "leds", "bus_ok", "speech", "signals", "times"}
    assert len(rec.servos) == 15
    for servo in rec.servos.values():
        assert set(servo) == {"target", "velocity", "position", "pulse_us"}
        assert 400 < servo["pulse_us"] < 2600
    assert rec.bus_ok is True and rec.signals["bus.ok"] == 1.0
    assert list(rec.signals) == twin.signal_names
    for name in ("t", "behavior.FollowFace.weight", "percept.face.strength", "servo.neck_pan.position"):
        assert name in rec.signals
    assert any(n.startswith("emotion.") for n in rec.signals) and any(n.startswith("drive.") for n in rec.signals)


def test_stepping_on_finds_the_face_and_follows_it(twin):
    for _ in range(3 * 25):
        rec = twin.step()
    assert rec.k == twin.ticks - 1
    faces = [p for p in rec.percepts if p["type"] == "face"]
    assert faces, "walk_up: a face is seen within 3 s"
    face = faces[0]
    assert set(face) == {"type", "strength", "azimuth", "elevation", "distance", "box", "center", "eye", "track_id",
                         "missed_ticks"}
    assert face["box"][2] > 0 and face["box"][3] > 0 and face["track_id"] >= 0
    assert rec.signals["percept.face.strength"] == max(p["strength"] for p in faces)
    assert rec.signals["servo.neck_pan.target"] == rec.servos["neck_pan"]["target"]


def test_eyes_are_uint8_bgr_views(twin):
    left, right = twin.eyes()
    for eye in (left, right):
        assert eye.dtype == np.uint8 and eye.ndim == 3 and eye.shape[2] == 3 and eye.shape[:2] == (240, 320)
        assert eye.std() > 5, "a rendered scene, not a flat image"
        assert not eye.flags.writeable, "a view of the record's image is read-only"
    assert not np.array_equal(left, right), "two eyes, two viewpoints"
    kept = left.copy()
    twin.step()
    assert not np.array_equal(left, kept), "a view shows the latest tick's pixels"
    own, _ = twin.eyes(copy=True)
    assert own.flags.writeable and own.flags.owndata
    assert np.array_equal(own, twin.eyes()[0])


def test_a_view_outlives_its_twin():
    t = mexi.Twin("scenarios/loud_noise.yaml")
    t.step()
    left, _ = t.eyes()
    kept = left.copy()
    del t
    gc.collect()
    assert np.array_equal(left, kept)


def test_trace_so_far(twin):
    trace = twin.trace()
    assert list(trace) == twin.signal_names
    assert all(c.dtype == np.float64 and len(c) == twin.ticks for c in trace.values())
    assert np.allclose(trace["t"], np.arange(twin.ticks) * 0.04)
    assert trace["behavior.FollowFace.weight"][-1] == twin.record().signals["behavior.FollowFace.weight"]


def test_runs_to_its_end_then_refuses_a_step():
    t = mexi.Twin("scenarios/loud_noise.yaml")
    last = t.run()
    assert t.done and t.ticks == t.planned_ticks == 250 and last.k == 249
    assert math.isclose(t.t, 10.0)
    with pytest.raises(RuntimeError, match="has ended"):
        t.step()


def test_run_for_some_seconds():
    t = mexi.Twin("scenarios/loud_noise.yaml")
    t.run(seconds=1.0)
    assert t.ticks == 25


def test_the_gil_is_released_while_a_tick_runs():
    # while another thread steps, this one keeps running: with the GIL held through each ~8 ms
    # tick it would get about one turn a tick (Python's switch interval is 5 ms)
    import threading
    import time
    t = mexi.Twin("scenarios/loud_noise.yaml")
    t.step()
    worker = threading.Thread(target=t.run, kwargs={"seconds": 2.0})
    turns = 0
    worker.start()
    while worker.is_alive():
        time.sleep(0.0005)
        turns += 1
    worker.join()
    assert t.ticks == 51
    assert turns > 2 * 50, f"{turns} turns of this thread during 50 ticks"
