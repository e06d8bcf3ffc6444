"""Tests of the ``biodyn-ctrl report`` command."""

from __future__ import annotations

import pytest

from biodyn_ctrl.cli import main
from biodyn_ctrl.reproduction.report import REPORT_STEPS


def test_help_has_examples(capsys):
    with pytest.raises(SystemExit) as done:
        main(["report", "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert "examples:" in out and "biodyn-ctrl report --out report" in out and "--subject" in out
    assert "--fmin" in out and "--quiet" in out and "Hz" in out


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--step", "-2"], "--step = -2.0"),
        (["--step", "0"], "--step = 0.0"),
        (["--fmin", "10", "--fmax", "10"], "--fmax = 10.0: must be above --fmin = 10"),
        (["--fmin", "20", "--fmax", "10"], "--fmax = 10.0"),
        (["--format", "gif"], "invalid choice: 'gif'"),
        (["--step", "abc"], "invalid float value"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(tmp_path, capsys, argv, words):
    assert _status(["report", "--out", str(tmp_path / "out"), *argv]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and words in err and "report" in err
    assert not (tmp_path / "out").exists()


def _status(argv) -> int:
    """The exit status: main's return value, or SystemExit's code for argparse's own errors."""
    try:
        return main(argv)
    except SystemExit as done:
        return done.code


def test_unwritable_out_dir_exits_2(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["report", "--out", str(blocker / "out"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Not a directory" in err


def test_missing_subject_file_exits_2(tmp_path, capsys):
    assert main(["report", "--out", str(tmp_path / "out"), "--subject", str(tmp_path / "nobody.yaml"), "--quiet"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


@pytest.mark.slow
def test_cli_writes_the_report(tmp_path, capsys):
    out = tmp_path / "rep"
    assert main(["report", "--out", str(out), "--fmax", "10", "--step", "1", "--format", "svg"]) == 0
    captured = capsys.readouterr()
    assert captured.out.startswith("wrote 49 files to") and "index.md" in captured.out  # with the calibrated bodies: 3
    assert captured.err.splitlines() == [f"[{i}/10] {s}..." for i, s in enumerate(REPORT_STEPS, start=1)]
    assert (out / "index.md").is_file() and (out / "figures" / "fig_7_01_head.svg").is_file()
    assert (out / "table_7_2_feet_computed.csv").read_text().count("\n") == 12  # header + 0..10 Hz
    assert main(["report", "--out", str(out), "--fmax", "4", "--quiet"]) == 0
    assert capsys.readouterr().err == ""
