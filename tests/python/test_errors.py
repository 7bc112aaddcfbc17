"""Errors are Python exceptions with the CLI's one-line messages."""
import subprocess

import pytest

import mexi


def cli_error(mexi_binary, *args):
    r = subprocess.run([str(mexi_binary), "run", *args, "--quiet"], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    return r.stderr.strip().removeprefix("error: ")


def test_bad_scenario_is_an_input_error_with_file_and_line(tmp_path, mexi_binary):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nduration: ten\n")
    with pytest.raises(mexi.InputError) as twin_error:
        mexi.Twin(bad)
    e = twin_error.value
    assert isinstance(e, ValueError)
    assert str(e).startswith(f"{bad}:2: ") and e.file == str(bad) and e.line == 2 and "not a number" in e.message
    assert str(e) == cli_error(mexi_binary, str(bad), "--out", str(tmp_path / "out"))
    with pytest.raises(mexi.InputError) as run_error:
        mexi.run(bad, out=tmp_path / "out")
    assert str(run_error.value) == str(e)


def test_missing_files(tmp_path, mexi_binary):
    with pytest.raises(mexi.InputError, match="nope.yaml") as e:
        mexi.Twin(tmp_path / "nope.yaml")
    assert e.value.line == 0
    assert str(e.value) == cli_error(mexi_binary, str(tmp_path / "nope.yaml"), "--out", str(tmp_path / "out"))
    with pytest.raises(mexi.InputError) as e:
        mexi.Twin("scenarios/loud_noise.yaml", config=tmp_path / "run.yaml")
    assert str(e.value) == cli_error(mexi_binary, "scenarios/loud_noise.yaml", "--config", str(tmp_path / "run.yaml"),
                                     "--out", str(tmp_path / "out"))


def test_eyes_before_the_first_tick():
    t = mexi.Twin("scenarios/loud_noise.yaml")
    with pytest.raises(RuntimeError, match="step"):
        t.eyes()
