"""Tests of the ``biodyn-ctrl simulate`` command."""

import json

import numpy as np
import pandas as pd
import pytest

from biodyn_ctrl.body.standing import standing_model
from biodyn_ctrl.cli import main
from biodyn_ctrl.dynamics.time_domain.simulation import simulate
from biodyn_ctrl.exposure.metrics import evaluate
from biodyn_ctrl.exposure.records.signal_files import read_csv

FS = 500.0  # above the preset's minimum of 387.8 Hz


def write_platform(path, fs=FS, seconds=4.0, header="time (s),a_z (m/s^2)", amplitude=0.5, f_hz=5.0):
    t = np.arange(int(seconds * fs)) / fs
    a = amplitude * np.sin(2 * np.pi * f_hz * t)
    lines = [header] + [f"{ti:.6f},{ai:.9f}" for ti, ai in zip(t, a)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def run(capsys, *argv):
    status = main(["simulate", *map(str, argv)])
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def one_error_line(err, field):
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("biodyn-ctrl simulate: error:") and field in lines[0]
    return lines[0]


@pytest.fixture(scope="module")
def preset():
    return standing_model()


def test_csv_out_matches_the_python_api(tmp_path, capsys, preset):
    src = write_platform(tmp_path / "platform.csv")
    out = tmp_path / "body.csv"
    status, stdout, err = run(capsys, src, "--output", "a_head", "--output", "F_base", "--out", out)
    assert status == 0 and err == ""
    assert stdout.strip() == f"wrote 2000 samples x 2 outputs to {out}"
    table = pd.read_csv(out)
    assert list(table.columns) == ["time (s)", "a_head (m/s^2)", "F_base (N)"]
    expected = simulate(preset, read_csv(src), outputs=["a_head", "F_base"])
    np.testing.assert_allclose(table["time (s)"], expected.index, atol=1e-12)
    np.testing.assert_allclose(table["a_head (m/s^2)"], expected["a_head"], rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(table["F_base (N)"], expected["F_base"], rtol=1e-8, atol=1e-9)


def test_csv_to_stdout_and_back_through_exposure(tmp_path, capsys):
    src = write_platform(tmp_path / "platform.csv", header="t [s],a_base (m/s^2)")
    status, stdout, _ = run(capsys, src, "--output", "a_head", "--hold", "foh")
    assert status == 0
    lines = stdout.splitlines()
    assert lines[0] == "time (s),a_head (m/s^2)" and len(lines) == 2001
    head_csv = tmp_path / "head.csv"
    head_csv.write_text(stdout, encoding="utf-8")
    # the output CSV is a valid input of the exposure command, the column named as the axis it is judged as
    status = main(["exposure", str(head_csv), "--weighting", "Wk", "--axes", "z=a_head", "--duration", "8h", "--json"])
    exposure = json.loads(capsys.readouterr().out)
    assert status == 0 and exposure["columns"] == {"z": "a_head"}
    a_w = evaluate(pd.read_csv(head_csv)["a_head (m/s^2)"], FS, "Wk").a_w
    assert exposure["axes"]["z"]["a_w"] == pytest.approx(a_w, rel=1e-9)


def test_weighting_json_has_the_metrics_per_output(tmp_path, capsys, preset):
    src = write_platform(tmp_path / "platform.csv", seconds=6.0)
    out = tmp_path / "body.csv"
    status, stdout, err = run(
        capsys,
        src,
        "--output",
        "a_head",
        "--output",
        "a_lower_torso",
        "--output",
        "F_base",
        "--weighting",
        "Wk",
        "--duration",
        "2h",
        "--json",
        "--out",
        out,
    )
    assert status == 0 and err == ""
    report = json.loads(stdout)
    assert set(report["outputs"]) == {"a_head", "a_lower_torso"} and report["not_evaluated"] == ["F_base"]
    assert report["fs"] == pytest.approx(FS) and report["csv"] == str(out) and report["daily_duration"] == 7200.0
    response = simulate(preset, read_csv(src), outputs=["a_head"])["a_head"].to_numpy()
    metrics = evaluate(response, FS, "Wk")
    head = report["outputs"]["a_head"]
    for key in ("a_w", "mtvv", "vdv", "msdv", "crest_factor", "a8"):
        assert key in head
    assert head["a_w"] == pytest.approx(metrics.a_w, rel=1e-9)
    assert head["vdv"] == pytest.approx(metrics.vdv, rel=1e-9) and head["msdv"] is None
    assert head["a8"] == pytest.approx(metrics.a_w * 0.5, rel=1e-9)  # 2 h of 8 h: sqrt(1/4)
    # a body segment's response: metrics, no verdicts of the standards (they judge the supporting surface)
    assert set(head["verdicts"]) == {"basic_method", "note"} and "not the standard's" in head["verdicts"]["note"]
    # the input record, the platform under the feet, is judged
    platform = report["input"]
    assert platform["column"] == "a_z" and "supporting surface" in platform["at"]
    expected = evaluate(read_csv(src).column("a_z"), FS, "Wk")
    assert platform["a_w"] == pytest.approx(expected.a_w, rel=1e-12)
    assert platform["a_w"] == pytest.approx(0.5 / np.sqrt(2) * 1.039, rel=0.01)  # |Wk(5 Hz)| = 1.039
    assert platform["verdicts"]["eu_a8"] == "below action value"  # 0.37 m/s^2 for 2 h: A(8) 0.18
    assert pd.read_csv(out).shape == (3000, 4)


def test_weighting_text_report(tmp_path, capsys):
    src = write_platform(tmp_path / "platform.csv", amplitude=3.0)
    status, stdout, _ = run(capsys, src, "--output", "a_head", "--weighting", "Wk", "--duration", "8h")
    assert status == 0
    assert "a_head (body response: metrics only, not the standard's verdicts):" in stdout
    assert "input a_z (platform under the feet (supporting surface)):" in stdout
    head = stdout[stdout.index("a_head (body") :]
    assert "a_w" in head and "eu_a8" not in head and "m/s^1.75" in head
    assert "eu_a8" in stdout[: stdout.index("a_head (body")]


def test_force_excitation_with_named_column(tmp_path, capsys, preset):
    src = write_platform(tmp_path / "push.csv", header="time (s),push (N),a_z (m/s^2)", amplitude=100.0)
    text = src.read_text().splitlines()
    src.write_text("\n".join([text[0]] + [row + ",0.0" for row in text[1:]]) + "\n")
    out = tmp_path / "x.csv"
    status, _, err = run(
        capsys,
        src,
        "--excitation",
        "force",
        "--input",
        "F_feet",
        "--column",
        "push",
        "--output",
        "x_head",
        "--out",
        out,
    )
    assert status == 0 and err == ""
    expected = simulate(
        preset, read_csv(src), excitation="force", inputs=["F_feet"], outputs=["x_head"], columns=["push"]
    )
    np.testing.assert_allclose(pd.read_csv(out)["x_head (m)"], expected["x_head"], rtol=1e-8, atol=1e-15)


def test_help_lists_examples(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["simulate", "--help"])
    assert exit_info.value.code == 0
    text = capsys.readouterr().out
    assert "examples:" in text and "--weighting Wk --duration 8h" in text
    assert "--band HZ" in text and "residualised" in text and "499.6 Hz mode" in text


# ---------------------------------------------------------------- bad input: one line, exit 2
def test_empty_file(tmp_path, capsys):
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    status, stdout, err = run(capsys, empty)
    assert status == 2 and stdout == ""
    assert "empty" in one_error_line(err, str(empty))


def test_non_numeric_column(tmp_path, capsys):
    bad = write_platform(tmp_path / "bad.csv")
    rows = bad.read_text().splitlines()
    rows[5] = rows[5].split(",")[0] + ",abc"
    bad.write_text("\n".join(rows) + "\n")
    status, _, err = run(capsys, bad)
    assert status == 2 and "'abc'" in one_error_line(err, "a_z (m/s^2)")


def test_non_uniform_time(tmp_path, capsys):
    bad = write_platform(tmp_path / "gap.csv")
    rows = bad.read_text().splitlines()
    del rows[100]  # one missing sample
    bad.write_text("\n".join(rows) + "\n")
    status, _, err = run(capsys, bad)
    assert status == 2 and "not uniform" in one_error_line(err, "time (s)")


@pytest.mark.parametrize("name", ["calibrated", "calibrated_seated", "thesis"])
def test_a_named_body_on_a_500_hz_record(tmp_path, capsys, name):
    """The thesis body's 499.6 Hz mode rings above fs/2: residualised, one note on stderr; the calibrated
    bodies ring below 16 Hz: no note. Either way the samples are those of the Python API."""
    import warnings

    from biodyn_ctrl.body.standing import thesis_model
    from biodyn_ctrl.dynamics.time_domain.residualisation import ResidualisationWarning
    from biodyn_ctrl.studies.calibration import calibrated_model

    build = {
        "calibrated": calibrated_model,
        "calibrated_seated": lambda: calibrated_model(posture="seated"),
        "thesis": thesis_model,
    }[name]
    src = write_platform(tmp_path / "seat.csv", fs=500.0)
    out = tmp_path / "body.csv"
    status, stdout, err = run(capsys, src, "--model", name, "--output", "a_head", "--output", "F_base", "--out", out)
    assert status == 0 and stdout.strip() == f"wrote 2000 samples x 2 outputs to {out}"
    note = err.strip().splitlines()
    if name == "thesis":
        assert len(note) == 1 and note[0].startswith("biodyn-ctrl simulate: note: fs = 500 Hz: 1 mode of thesis")
        assert "499.6 Hz" in note[0] and "residualised" in note[0]
    else:
        assert note == []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        expected = simulate(build(), read_csv(src), outputs=["a_head", "F_base"])
    assert len([w for w in caught if issubclass(w.category, ResidualisationWarning)]) == len(note)
    table = pd.read_csv(out)
    np.testing.assert_allclose(table["a_head (m/s^2)"], expected["a_head"], rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(table["F_base (N)"], expected["F_base"], rtol=1e-8, atol=1e-9)


def test_sample_rate_too_low(tmp_path, capsys):
    """At 25 Hz residualising the thesis body's modes ringing above 12.5 Hz would change its lower legs by
    4.5 % in the record's band (0-9.8 Hz), so the rate is refused, naming the rate that would do."""
    slow = write_platform(tmp_path / "slow.csv", fs=25.0, f_hz=2.0)
    status, stdout, err = run(capsys, slow, "--model", "thesis")
    assert status == 2 and stdout == ""
    line = one_error_line(err, "fs = 25.0: sample rate too low")
    assert "fs/2 = 12.5 Hz" in line and "resample above 103.9 Hz" in line and "--band" in line
    status, _, err = run(capsys, slow, "--model", "thesis", "--band", "20")
    assert status == 2 and "--band = 20.0: is above fs/2 = 12.5 Hz" in one_error_line(err, "--band")


@pytest.mark.parametrize(
    "extra, field",
    [
        (["--output", "a_nose"], "a_nose"),
        (["--output", "a_head", "--column", "a_y"], "a_y"),
        (["--excitation", "force"], "--input"),
        (["--excitation", "force", "--input", "F_feet"], "is in m/s^2, but input F_feet is in N"),
        (["--duration", "8h"], "--duration"),
        (["--weighting", "Wq", "--duration", "8h"], "--weighting"),
        (["--weighting", "Wk"], "--duration"),
        (["--weighting", "Wk", "--duration", "eight hours"], "--duration"),
        (["--weighting", "Wk", "--duration", "8h", "--output", "z_head"], "acceleration output"),
        (["--json"], "--json"),
        (["--k", "-1"], "--k = -1.0: only applies with --weighting"),
    ],
)
def test_bad_options(tmp_path, capsys, extra, field):
    src = write_platform(tmp_path / "platform.csv", seconds=2.0)
    status, stdout, err = run(capsys, src, *extra)
    assert status == 2 and stdout == ""
    one_error_line(err, field)


def test_missing_file(tmp_path, capsys):
    status, _, err = run(capsys, tmp_path / "nowhere.csv")
    assert status == 2 and "does not exist" in one_error_line(err, "nowhere.csv")


def test_parquet_out_streams_the_python_api_response(tmp_path, capsys, preset):
    src = write_platform(tmp_path / "platform.csv", seconds=3.0)
    out = tmp_path / "response.parquet"
    status, stdout, err = run(capsys, src, "--output", "a_head", "--output", "F_base", "--out", out, "--block-size", 97)
    assert status == 0 and err == "" and f"wrote 1500 samples x 2 outputs to {out}" in stdout
    table = pd.read_parquet(out)
    expected = simulate(preset, read_csv(src), outputs=["a_head", "F_base"])
    assert list(table.columns) == ["time (s)", "a_head (m/s^2)", "F_base (N)"]
    np.testing.assert_array_equal(table.iloc[:, 1:].to_numpy(), expected.to_numpy())


def test_metrics_as_it_goes_match_the_whole_record(tmp_path, capsys, preset):
    src = write_platform(tmp_path / "platform.csv", seconds=6.0)
    status, stdout, _ = run(
        capsys, src, "--output", "a_head", "--weighting", "Wk", "--duration", "8h", "--json", "--block-size", 1000
    )
    assert status == 0
    a_w = json.loads(stdout)["outputs"]["a_head"]["a_w"]
    whole = simulate(preset, read_csv(src), outputs=["a_head"])
    assert a_w == pytest.approx(evaluate(whole["a_head"].to_numpy(), FS, "Wk").a_w, rel=1e-12)


@pytest.mark.parametrize(
    "extra, field",
    [
        (["--block-size", "0"], "--block-size"),
        (["--block-size", "-3"], "--block-size"),
        (["--out", "response.txt"], "must end in .parquet"),
        (["--out", "no/such/folder/response.parquet"], "does not exist"),
    ],
)
def test_bad_stream_options_are_refused_before_any_work(tmp_path, capsys, extra, field, monkeypatch):
    monkeypatch.chdir(tmp_path)
    src = write_platform(tmp_path / "platform.csv", seconds=1.0)
    status, stdout, err = run(capsys, src, *extra)
    assert status == 2 and stdout == ""
    one_error_line(err, field)
    assert not any(tmp_path.glob("*.parquet"))
