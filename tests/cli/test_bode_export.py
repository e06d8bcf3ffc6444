"""Tests of the ``biodyn-ctrl bode`` and ``biodyn-ctrl export-tf`` commands."""

from __future__ import annotations

import json

import numpy as np
import pytest
import scipy.io

from biodyn_ctrl import LumpedModel
from biodyn_ctrl.cli import main
from biodyn_ctrl.dynamics.files.tf_files import read_json, read_mat, read_response_csv
from biodyn_ctrl.dynamics.frequency_domain.solve import relative_error, ss_response

M, K, C = 2.0, 800.0, 4.0


@pytest.fixture
def small(monkeypatch):
    model = LumpedModel(
        {"head": M},
        [("head", "ground", K)],
        [("head", "ground", C)],
        input_groups={"F_feet": {"head": 1.0}},
        name="osc",
    )
    monkeypatch.setattr("biodyn_ctrl.cli.common.load_model", lambda args: model)
    return model


def _one_error_line(capsys, command: str) -> str:
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert lines[0].startswith(f"biodyn-ctrl {command}: error: ")
    return lines[0]


@pytest.mark.parametrize("command, example", [("bode", "--out head.png"), ("export-tf", "--format json --out tf.json")])
def test_help_has_examples(command, example, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main([command, "--help"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    assert "examples:" in out and example in out and "Hz" in out


def test_bode_writes_png(small, tmp_path, capsys):
    out = tmp_path / "head.png"
    argv = ["bode", "--input", "F_feet", "--output", "a_head", "--fmin", "1", "--fmax", "20", "--out", str(out)]
    assert main(argv) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    stdout = capsys.readouterr().out
    assert f"wrote {out}" in stdout and "a_head/F_feet" in stdout and "1-20 Hz" in stdout


def test_bode_without_input_is_the_platform(small, tmp_path, capsys):
    """No --excitation and no --input: base excitation, as in the library (the platform under the body)."""
    assert main(["bode", "--output", "a_head", "--out", str(tmp_path / "t.png")]) == 0
    assert "a_head/a_base" in capsys.readouterr().out


def test_bode_base_excitation_pdf(small, tmp_path):
    out = tmp_path / "t.pdf"
    assert main(["bode", "--excitation", "base", "--output", "a_head", "--no-phase", "--db", "--out", str(out)]) == 0
    assert out.read_bytes()[:5] == b"%PDF-"


@pytest.mark.parametrize(
    "argv, field",
    [
        (["--input", "F_hands"], "--input = 'F_hands': unknown signal"),
        (["--output", "a_neck"], "--output = 'a_neck': unknown signal"),
        (["--fmin", "40", "--fmax", "1"], "--fmax = 1.0: must be a finite frequency in Hz above --fmin = 40"),
        (["--fmin", "0"], "--fmin = 0.0: must be a positive frequency in Hz"),
        (["--fmax", "inf"], "--fmax = inf"),
        (["--points", "1"], "--points = 1"),
    ],
)
def test_bode_bad_arguments(small, tmp_path, capsys, argv, field):
    assert main(["bode", *argv, "--out", str(tmp_path / "x.png")]) == 2
    assert field in _one_error_line(capsys, "bode")
    assert not (tmp_path / "x.png").exists()


def test_bode_bad_suffix(small, tmp_path, capsys):
    assert main(["bode", "--out", str(tmp_path / "x.jpg")]) == 2
    assert "figure files must end in one of" in _one_error_line(capsys, "bode")


def test_bode_requires_out(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["bode"])
    assert exit_info.value.code == 2
    assert "--out" in capsys.readouterr().err


@pytest.mark.parametrize("fmt", ["json", "mat"])
def test_export_tf_round_trip(small, tmp_path, capsys, fmt):
    out = tmp_path / f"tf.{fmt}"
    assert main(["export-tf", "--input", "F_feet", "--output", "a_head", "--output", "x_head", "--out", str(out)]) == 0
    assert f"wrote {out} ({fmt}; 2 channels of osc)" in capsys.readouterr().out
    back = (read_json if fmt == "json" else read_mat)(out)
    expected = small.to_statespace(inputs=["F_feet"], outputs=["a_head", "x_head"])
    omega = np.logspace(0, 3, 50)
    assert relative_error(ss_response(back, omega), ss_response(expected, omega)) < 1e-12
    channels = (read_json if fmt == "json" else read_mat)(out, channels=True)
    np.testing.assert_allclose(channels[("F_feet", "x_head")].den, [1.0, C / M, K / M], rtol=1e-12)


def test_export_tf_csv_with_format_flag(small, tmp_path, capsys):
    out = tmp_path / "frf.txt"
    argv = ["export-tf", "--format", "csv", "--input", "F_feet", "--fmin", "1", "--fmax", "10", "--points", "5"]
    argv += ["--out", str(out)]
    assert main(argv) == 0
    frd = read_response_csv(out)
    f = frd.frequency / (2 * np.pi)
    assert np.all(np.isclose(np.logspace(0, 1, 5)[:, None], f[None, :], rtol=1e-12).any(axis=1))  # the log grid
    extra = f[~np.isclose(f[:, None], np.logspace(0, 1, 5)[None, :], rtol=1e-12).any(axis=1)]
    fn = np.sqrt(K / M) / (2 * np.pi)
    assert extra.size > 10 and np.all(np.abs(extra - fn) <= 0.5 * fn + 1e-9)  # plus dense points at the mode (3.2 Hz)
    s = 1j * frd.frequency
    np.testing.assert_allclose(frd.frdata[0, 0], s**2 / (M * s**2 + C * s + K), rtol=1e-10)


@pytest.mark.parametrize(
    "argv, field",
    [
        (["--out", "tf.xls"], "--out = "),
        (["--input", "F_x", "--out", "tf.json"], "--input = 'F_x': unknown signal"),
        (["--format", "csv", "--fmin", "5", "--fmax", "5", "--out", "f.csv"], "--fmax = 5.0"),
        (["--fmin", "nan", "--out", "f.csv"], "--fmin = nan"),
    ],
)
def test_export_tf_bad_arguments(small, tmp_path, capsys, monkeypatch, argv, field):
    monkeypatch.chdir(tmp_path)
    assert main(["export-tf", *argv]) == 2
    assert field in _one_error_line(capsys, "export-tf")
    assert list(tmp_path.iterdir()) == []


def test_export_tf_unknown_format_choice(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["export-tf", "--format", "xls", "--out", "a.xls"])
    assert exit_info.value.code == 2
    assert "invalid choice" in capsys.readouterr().err


def test_export_tf_thesis(tmp_path, capsys):
    out = tmp_path / "tf.json"
    assert (
        main(
            ["export-tf", "--thesis", "--input", "F_feet", "--output", "a_head", "--format", "json", "--out", str(out)]
        )
        == 0
    )
    captured = capsys.readouterr()
    doc = json.loads(out.read_text())
    assert doc["system"] == "thesis" and len(doc["state_space"]["states"]) == 30
    err = doc["channels"][0]["coefficient_relative_error"]
    warned = "warning: a_head/F_feet: the num/den coefficients" in captured.err
    assert warned == (err > 1e-6)


def test_export_tf_thesis_mat_octave_layout(tmp_path, capsys):
    out = tmp_path / "tf.mat"
    assert main(["export-tf", "--thesis", "--input", "F_feet", "--input", "F_hands", "--out", str(out)]) == 0
    data = scipy.io.loadmat(out)
    assert data["A"].shape == (30, 30) and data["B"].shape == (30, 2) and data["num"].shape == (1, 2)


def test_plural_signal_options_are_accepted(small, tmp_path, capsys):
    """``--inputs``/``--outputs`` (as Python's ``inputs=``/``outputs=``) mean ``--input``/``--output``."""
    out = tmp_path / "tf.json"
    assert (
        main(["export-tf", "--inputs", "F_feet", "--outputs", "a_head", "--output", "x_head", "--out", str(out)]) == 0
    )
    assert [c["output"] for c in json.loads(out.read_text())["channels"]] == ["a_head", "x_head"]
    assert main(["bode", "--inputs", "F_feet", "--outputs", "x_head", "--out", str(tmp_path / "b.png")]) == 0
    assert "x_head/F_feet" in capsys.readouterr().out


def test_cli_and_python_csv_defaults_agree(tmp_path, capsys):
    """``export-tf --out f.csv`` and ``bd.export(body, "f.csv")`` write the same frequencies and values."""
    import biodyn_ctrl as bd

    cli, python = tmp_path / "cli.csv", tmp_path / "python.csv"
    assert main(["export-tf", "--output", "a_head", "--out", str(cli)]) == 0
    bd.export(bd.standing_model(), python, outputs="a_head")  # both: no input named, the platform
    assert cli.read_text() == python.read_text()
    f = read_response_csv(cli).frequency / (2 * np.pi)
    assert (f[0], f[-1]) == (pytest.approx(0.5), pytest.approx(80.0)) and len(f) > 500  # whole-body band, refined


def test_bode_default_is_the_whole_body_band(tmp_path, capsys):
    assert main(["bode", "--out", str(tmp_path / "h.png")]) == 0
    assert "0.5-80 Hz" in capsys.readouterr().out
