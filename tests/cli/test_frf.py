"""Tests of the ``biodyn-ctrl frf`` command."""

import json

import numpy as np
import pandas as pd
import pytest

from biodyn_ctrl import LumpedModel
from biodyn_ctrl.cli import main

M, K, C = 1.0, 100.0, 2.0


@pytest.fixture
def small(monkeypatch):
    model = LumpedModel(
        {"m": M}, [("m", "ground", K)], [("m", "ground", C)], input_groups={"F_feet": {"m": 1.0}}, name="osc"
    )
    monkeypatch.setattr("biodyn_ctrl.cli.common.load_model", lambda args: model)
    return model


def closed_form(freqs_hz):
    w = 2 * np.pi * np.asarray(freqs_hz)
    return 1 / (K - w**2 * M + 1j * w * C)


def test_frf_text_default_grid(small, capsys):
    assert main(["frf", "--input", "F_feet", "--amplitude", "100"]) == 0
    out = capsys.readouterr().out
    assert "F_feet = 100 N" in out and "x_m (m)" in out
    lines = out.strip().splitlines()
    assert lines[-1].split()[0] == "40"  # 0-40 Hz in 2 Hz steps
    assert float(lines[-21].split()[1]) == pytest.approx(1.0, rel=1e-3)  # 100 N / 100 N/m at 0 Hz


def test_frf_csv_matches_closed_form(small, tmp_path, capsys):
    out_file = tmp_path / "frf.csv"
    assert (
        main(
            ["frf", "--input", "F_feet", "--fmax", "5", "--step", "0.5", "--output", "x_m", "--output", "a_m"]
            + ["--out", str(out_file)]
        )
        == 0
    )
    assert "wrote 11 frequencies x 8 columns" in capsys.readouterr().out
    table = pd.read_csv(out_file)
    expected = closed_form(table["frequency (Hz)"])
    np.testing.assert_allclose(table["x_m amplitude (m/N)"], np.abs(expected), rtol=1e-12)
    np.testing.assert_allclose(table["x_m phase (deg)"], np.degrees(np.angle(expected)), atol=1e-9)
    np.testing.assert_allclose(table["x_m imag (m/N)"], expected.imag, rtol=1e-9, atol=1e-15)
    assert "a_m real ((m/s^2)/N)" in table


def test_frf_matrix_inverse_json_thesis(capsys):
    from biodyn_ctrl.body.standing import thesis_model
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
    from biodyn_ctrl.dynamics.frequency_domain.responses import force_response

    assert (
        main(["frf", "--thesis", "--input", "F_hands", "--amplitude", "100", "--method", "matrix-inverse", "--json"])
        == 0
    )
    data = json.loads(capsys.readouterr().out)
    assert data["method"] == "matrix-inverse" and data["input amplitudes"] == [100.0]
    assert data["frequency (Hz)"] == frequency_grid(0, 40, 2).tolist()
    head = next(r for r in data["responses"] if r["output"] == "x_head")
    expected = force_response(
        thesis_model(), "F_hands", frequency_grid(0, 40, 2), amplitude=100.0, quantities=["x"], algorithm="auto"
    ).amplitude("x_head")
    np.testing.assert_allclose(head["amplitude"], expected, rtol=1e-9)
    assert head["unit"] == "m"


def test_frf_base_excitation(small, capsys):
    assert (
        main(
            [
                "frf",
                "--excitation",
                "base",
                "--output",
                "a_m",
                "--output",
                "F_base",
                "--fmin",
                "0",
                "--fmax",
                "0",
                "--json",
            ]
        )
        == 0
    )
    data = json.loads(capsys.readouterr().out)
    assert data["inputs"] == ["a_base"]
    values = {r["output"]: (r["amplitude"][0], r["unit"]) for r in data["responses"]}
    assert values["a_m"] == (pytest.approx(1.0), "1") and values["F_base"] == (pytest.approx(M), "kg")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["frf", "--input", "F_nose"], "--input = 'F_nose': unknown signal; valid names are ['F_m', 'F_feet']"),
        (["frf", "--input", "F_feet", "--output", "z_m"], "--output = 'z_m': is an output of excitation='base'"),
        (["frf", "--output", "q_m"], "--output = 'q_m': unknown signal; did you mean 'a_m' or 'z_m'?"),
        (["frf", "--step", "3"], "--step = 3.0: the span"),
        (["frf", "--amplitude", "-5"], "--amplitude = -5.0: must be positive"),
        (["frf", "--excitation", "base", "--method", "matrix-inverse"], "excitation='force' only"),
        (["frf", "--method", "matrix-inverse"], "--method = 'matrix-inverse': the matrix-inverse method handles"),
    ],
)
def test_frf_bad_input_one_line(small, capsys, argv, message):
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("biodyn-ctrl frf: error:") and message in err[0]
    assert captured.out == ""


def test_frf_base_refused_for_free_body(monkeypatch, capsys):
    free = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)], name="free")
    monkeypatch.setattr("biodyn_ctrl.cli.common.load_model", lambda args: free)
    assert main(["frf", "--excitation", "base"]) == 2
    assert "no spring or damper to 'ground'" in capsys.readouterr().err


def test_frf_help_has_examples(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["frf", "--help"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    assert "--amplitude 100" in out and "Hz" in out


def test_frf_named_quantities(small, capsys, tmp_path):
    """--quantity: kg, 1, N·s/m, W/(m/s^2)^2 in the column names, the 0 Hz limits, JSON and a figure."""
    assert main(["frf", "--quantity", "apparent-mass", "--fmax", "4", "--step", "2"]) == 0
    out = capsys.readouterr().out
    assert "Apparent mass of osc on a vibrating platform" in out and "F_base (kg)" in out
    assert float(out.strip().splitlines()[-3].split()[1]) == pytest.approx(M)  # the total mass at 0 Hz
    out_file = tmp_path / "t.json"
    assert (
        main(
            [
                "frf",
                "--quantity",
                "transmissibility",
                "--to",
                "m",
                "--json",
                "--out",
                str(out_file),
                "--plot",
                str(tmp_path / "t.png"),
            ]
        )
        == 0
    )
    data = json.loads(out_file.read_text())
    assert data["quantity"] == "transmissibility" and data["responses"][0]["unit"] == "1"
    assert data["responses"][0]["amplitude"][0] == pytest.approx(1.0)
    assert (tmp_path / "t.png").stat().st_size > 1000
    capsys.readouterr()
    for quantity, unit in (
        ("impedance", "N·s/m"),
        ("absorbed-power", "W/(m/s^2)^2"),
        ("normalised-apparent-mass", "1"),
    ):
        assert main(["frf", "--quantity", quantity, "--json"]) == 0
        assert json.loads(capsys.readouterr().out)["responses"][0]["unit"] == unit


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--quantity", "transmissibility", "--to", "nose"], "unknown segment"),
        (["--quantity", "apparent-mass", "--to", "m"], "--quantity transmissibility only"),
        (["--to", "m"], "--quantity transmissibility only"),
        (["--quantity", "impedance", "--input", "F_feet"], "does not apply"),
        (["--quantity", "impedance", "--amplitude", "2"], "does not apply"),
        (["--quantity", "impedance", "--method", "matrix-inverse"], "state space only"),
        (["--quantity", "impedance", "--plot", "x.jpg"], "figure files"),
    ],
)
def test_frf_quantity_bad_input(small, capsys, argv, message):
    assert main(["frf", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
