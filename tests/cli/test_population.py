"""Tests of the ``biodyn-ctrl population`` command."""

import pandas as pd
import pytest

from biodyn_ctrl import population
from biodyn_ctrl.cli import main


def test_parquet_and_csv_tables_equal_the_library_call(tmp_path, capsys):
    expected = population(20, seed=5, chunk_size=8)
    assert (
        main(["population", "--n", "20", "--seed", "5", "--chunk-size", "8", "--out", str(tmp_path / "p.parquet")]) == 0
    )
    out = capsys.readouterr().out
    assert (
        "population of 20 subjects, model standing (seed 5" in out and "apparent mass peak (kg)" in out and "P95" in out
    )
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "p.parquet"), expected, check_exact=True)
    assert (
        main(
            [
                "population",
                "--n",
                "20",
                "--seed",
                "5",
                "--chunk-size",
                "8",
                "--out",
                str(tmp_path / "p.csv"),
                "--plot",
                str(tmp_path / "p.png"),
            ]
        )
        == 0
    )
    back = pd.read_csv(tmp_path / "p.csv", index_col="subject")
    pd.testing.assert_frame_equal(back, expected, check_exact=False, rtol=1e-12)
    assert (tmp_path / "p.png").stat().st_size > 10_000


def test_measured_subjects_and_drawn_clearance(tmp_path, capsys):
    population(4, seed=2).to_csv(tmp_path / "measured.csv")
    assert main(["population", "--subjects", str(tmp_path / "measured.csv"), "--out", str(tmp_path / "m.csv")]) == 0
    again = pd.read_csv(tmp_path / "m.csv", index_col="subject")
    assert again["natural frequency 1 (Hz)"].tolist() == pytest.approx(
        population(4, seed=2)["natural frequency 1 (Hz)"].tolist()
    )
    assert (
        main(
            [
                "population",
                "--n",
                "5",
                "--seed",
                "1",
                "--clearance-range",
                "0.03",
                "0.05",
                "--elastic-modulus-cv",
                "0.1",
                "--out",
                str(tmp_path / "c.csv"),
            ]
        )
        == 0
    )
    drawn = pd.read_csv(tmp_path / "c.csv")
    assert drawn["clearance (fraction of D)"].between(0.03, 0.05).all() and "elastic_modulus (Pa)" in drawn


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--n", "0"], "n = 0: must be ≥ 1"),
        (["--n", "-3"], "must be ≥ 1"),
        (["--n", "10", "--spread", "-1"], "a spread must be"),
        (["--n", "10", "--cv", "body_mass=-0.1"], "cv"),
        (["--n", "10", "--cv", "body_mass"], "NAME=CV"),
        (["--n", "10", "--clearance-range", "0.05", "0.03"], "negative spread"),
        (["--n", "10", "--scheduler", "nowhere"], "scheduler = 'nowhere'"),
        (["--n", "10", "--out", "pop.txt"], "--out = 'pop.txt'"),
        (["--n", "10", "--out", "/no/such/folder/pop.parquet"], "does not exist"),
        (["--n", "10", "--plot", "pop.gif"], "--plot"),
        (["--subjects", "missing.csv"], "does not exist"),
        (["--n", "10", "--model", "calibratd"], "did you mean 'calibrated'? use one of ['standing', 'thesis'"),
        (["--n", "10", "--model", "calibrated", "--clearance", "0.04"], "does not apply to model 'calibrated'"),
    ],
)
def test_bad_input_is_one_line_and_status_2(argv, message, capsys):
    assert main(["population", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err and err.startswith("biodyn-ctrl population: error:")


def test_output_folder_is_checked_before_the_work(tmp_path, capsys, monkeypatch):
    called = []
    monkeypatch.setattr("biodyn_ctrl.studies.populations.population", lambda *a, **k: called.append(1))
    (tmp_path / "out.parquet").mkdir()
    assert main(["population", "--n", "100000000", "--out", str(tmp_path / "out.parquet")]) == 2  # a folder
    assert "is a folder" in capsys.readouterr().err and not called


def test_non_integer_n_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["population", "--n", "1.5"])
    assert exit_info.value.code == 2 and "invalid int value" in capsys.readouterr().err


def test_model_calibrated_gives_the_library_table(tmp_path, capsys):
    expected = population(12, seed=3, chunk_size=5, model="calibrated")
    argv = ["population", "--n", "12", "--seed", "3", "--chunk-size", "5", "--model", "calibrated"]
    assert main([*argv, "--out", str(tmp_path / "c.parquet"), "--plot", str(tmp_path / "c.png")]) == 0
    out = capsys.readouterr().out
    assert "population of 12 subjects, model calibrated (seed 3" in out
    back = pd.read_parquet(tmp_path / "c.parquet")
    pd.testing.assert_frame_equal(back, expected, check_exact=True)
    assert back.attrs["model"] == "calibrated" and (back["model"] == "calibrated").all()
    assert main(["population", "--n", "4", "--seed", "3", "--model", "calibrated_seated"]) == 0
    assert "model calibrated_seated" in capsys.readouterr().out
