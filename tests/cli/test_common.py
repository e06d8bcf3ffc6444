"""Tests of the helpers shared by the sub-commands (``biodyn_ctrl.cli.common``)."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from biodyn_ctrl.cli import build_parser, common, option_checks
from biodyn_ctrl.cli.options import add_options, frequency_options, signal_options
from biodyn_ctrl.errors import BiodynError


def _parser(**options) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="demo")
    add_options(parser, frequency_options(**options))
    return parser


def _help_of(parser: argparse.ArgumentParser, flag: str) -> str:
    return next(action.help for action in parser._actions if flag in action.option_strings)


def test_frequency_options_even_grid_defaults_and_help():
    parser = _parser(fmin=0.0, fmax=40.0, step=2.0)
    args = parser.parse_args([])
    assert (args.fmin, args.fmax, args.step) == (0.0, 40.0, None)  # None: the step that fits (grid_step)
    assert not hasattr(args, "points")
    assert _help_of(parser, "--fmin") == "first frequency in Hz; default 0"
    assert _help_of(parser, "--fmax") == "last frequency in Hz; default 40"
    assert _help_of(parser, "--step").startswith("frequency step in Hz; default 2 where it fits the range, else ")
    assert parser.parse_args(["--step", "0.5"]).step == 0.5


def test_frequency_options_log_grid_with_own_help_texts():
    parser = _parser(fmin=0.5, fmax=40.0, points=200, help_texts=("low", "high", "count"))
    args = parser.parse_args(["--points", "7"])
    assert (args.fmin, args.fmax, args.points) == (0.5, 40.0, 7) and isinstance(args.points, int)
    assert [_help_of(parser, f) for f in ("--fmin", "--fmax", "--points")] == [
        "low; default 0.5",
        "high; default 40",
        "count; default 200",
    ]
    with pytest.raises(SystemExit):
        parser.parse_args(["--points", "2.5"])  # argparse refuses a non-integer count


@pytest.mark.parametrize("options", [{}, {"step": 1.0, "points": 10}])
def test_frequency_options_need_step_or_points(options):
    with pytest.raises(TypeError, match="exactly one"):
        _parser(fmin=0.0, fmax=1.0, **options)


def test_every_command_shows_the_defaults_it_uses():
    """The help text of each frequency option states the default the command applies.

    Options left at None by argparse are filled in by the command: the grid of a CSV export
    (export-tf's CSV_GRID) and the step that fits the range (grid_step, 2 Hz for 0-40 Hz).
    """
    from biodyn_ctrl.cli.export_tf import CSV_GRID
    from biodyn_ctrl.cli.option_checks import grid_step

    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices
    checked = 0
    for name in ("bode", "export-tf", "frf", "report"):
        defaults = commands[name].parse_args(
            ["--out", "x.csv"] if name in ("export-tf", "report") else ["--out", "x.png"] if name == "bode" else []
        )
        for action in commands[name]._actions:
            if action.dest in ("fmin", "fmax", "step", "points"):
                shown = action.help.rsplit("; default ", 1)[1].split()[0]
                if action.default is not None:
                    applied = action.default
                elif action.dest == "step":
                    applied = grid_step(defaults)
                else:
                    applied = CSV_GRID[action.dest] if name == "export-tf" else None
                assert float(shown) == applied, (name, action.dest)
                checked += 1
    assert checked == 12


def test_the_log_grid_of_bode_and_export_is_log_spaced_in_hz():
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid

    args = argparse.Namespace(fmin=0.5, fmax=50.0, points=5)
    option_checks.check_band(args)
    freqs = frequency_grid(args.fmin, args.fmax, points=args.points)  # what bode and export-tf call
    np.testing.assert_allclose(freqs, [0.5, 0.5 * 10**0.5, 5.0, 5 * 10**0.5, 50.0], rtol=1e-12)


@pytest.mark.parametrize(
    "fmin, fmax, points, message",
    [
        (0.0, 40.0, 10, "--fmin = 0.0: must be a positive frequency in Hz"),
        (float("nan"), 40.0, 10, "--fmin = nan"),
        (5.0, 5.0, 10, "--fmax = 5.0: must be a finite frequency in Hz above --fmin = 5"),
        (1.0, float("inf"), 10, "--fmax = inf"),
        (1.0, 2.0, 1, "--points = 1: needs at least 2 frequencies"),
    ],
)
def test_check_band_refuses_bad_band(fmin, fmax, points, message):
    with pytest.raises(BiodynError) as info:
        option_checks.check_band(argparse.Namespace(fmin=fmin, fmax=fmax, points=points))
    assert message in str(info.value)


def test_signals_defaults_follow_the_excitation():
    ns = argparse.Namespace
    assert common.chosen_signals(ns(excitation="force", input=None, output=None), ["a_head"]) == (
        ["F_feet"],
        ["a_head"],
    )
    assert common.chosen_signals(ns(excitation="base", input=None, output=None)) == (["a_base"], None)
    assert common.chosen_signals(ns(excitation=None, input=None, output=None)) == (["a_base"], None)  # the default
    given = ns(excitation=None, input=["F_hands"], output=["x_head"])
    assert common.chosen_signals(given, ["a_head"]) == (["F_hands"], ["x_head"])


def test_signal_options_default_input_help():
    parser = argparse.ArgumentParser()
    add_options(parser, signal_options(default_output="a_head"))
    assert _help_of(parser, "--input").endswith("default: a_base, or F_feet with --excitation force")
    assert parser.parse_args([]).excitation is None  # inferred from --input by the library's rule


def test_write_text_stdout_and_file(tmp_path, capsys):
    common.write_text("one\ntwo\n", None, announce=True)
    assert capsys.readouterr().out == "one\ntwo\n"  # no "wrote" line for stdout
    target = tmp_path / "t.txt"
    common.write_text("é\n", target)
    assert target.read_text(encoding="utf-8") == "é\n" and capsys.readouterr().out == ""
    common.write_text("x\n", target, announce=True)
    assert capsys.readouterr().out == f"wrote {target}\n"


def test_write_json_round_trip_and_refuses_nan(tmp_path, capsys):
    target = tmp_path / "d.json"
    common.write_json({"a": [1, 2.5], "b": None}, target, announce=True)
    assert json.loads(target.read_text()) == {"a": [1, 2.5], "b": None}
    assert target.read_text().endswith("\n") and capsys.readouterr().out == f"wrote {target}\n"
    with pytest.raises(ValueError):
        common.write_json({"a": float("nan")}, None)


def test_json_records_are_json_safe():
    import pandas as pd

    frame = pd.DataFrame(
        {
            "name": pd.array(["a", None], dtype="string"),
            "x": np.array([1.25, np.nan]),
            "r": np.array([-np.inf, 2.0]),
            "n": pd.array([3, None], dtype="Int64"),
            "flag": np.array([True, False]),
        }
    )
    records = common.json_records(frame)
    assert records == [
        {"name": "a", "x": 1.25, "r": None, "n": 3, "flag": True},
        {"name": None, "x": None, "r": 2.0, "n": None, "flag": False},
    ]
    assert [type(v) for v in records[0].values()] == [str, float, type(None), int, bool]
    assert json.loads(json.dumps(records, allow_nan=False)) == records
