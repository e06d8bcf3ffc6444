"""The command table: options declared once, shared groups reused, run functions given typed options."""

from __future__ import annotations

import argparse
import dataclasses
import importlib
from pathlib import Path

import pytest

from biodyn_ctrl.cli import COMMAND_MODULES, build_parser, main
from biodyn_ctrl.cli.commands import Command, add_command
from biodyn_ctrl.cli.options import MODEL_FILE, MODEL_OPTIONS, Option, add_options, excluded_given, signal_options

#: Every command by its name, in the order of COMMAND_MODULES.
COMMANDS = {c.name: c for c in (importlib.import_module(f"biodyn_ctrl.cli.{m}").COMMAND for m in COMMAND_MODULES)}


def _parsers() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    return dict(next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices)


def test_every_command_module_declares_one_command_in_the_listed_order():
    assert [command.name for command in COMMANDS.values()] == list(_parsers())
    assert all(isinstance(command, Command) for command in COMMANDS.values())


@pytest.mark.parametrize("name", COMMANDS)
def test_typed_options_have_one_field_per_parsed_option(name):
    command = COMMANDS[name]
    parsed = {a.dest for a in _parsers()[command.name]._actions if a.dest != "help"}
    assert [f.name for f in dataclasses.fields(command.options_type)] == list(
        dict.fromkeys(o.name for o in command.options)
    )
    assert {f.name for f in dataclasses.fields(command.options_type)} == parsed


def test_typed_options_are_frozen_and_converted():
    options = COMMANDS["bode"].parse(["--fmax", "20", "--output", "a_head", "--output", "x_head", "--out", "b.png"])
    assert type(options).__name__ == "BodeOptions"
    assert (options.fmax, options.points, options.output, options.db) == (20.0, 500, ["a_head", "x_head"], False)
    assert isinstance(options.out, Path) and options.excitation is None  # not given: inferred from --input
    with pytest.raises(dataclasses.FrozenInstanceError):
        options.fmax = 10.0
    hints = {f.name: f.type for f in dataclasses.fields(type(options))}
    assert (hints["fmax"], hints["points"], hints["db"], hints["output"]) == (float, int, bool, list[str] | None)
    assert hints["excitation"] == str | None


def test_run_receives_the_typed_options(capsys):
    """The one registration: main parses, types the options and calls the command's run."""
    seen = []
    demo = Command(
        "demo", "a demo", "  biodyn-ctrl demo", (Option("--n", "a count", type=int, default=3),), seen.append
    )
    parser = argparse.ArgumentParser()
    add_command(parser.add_subparsers(dest="command"), demo)
    args = parser.parse_args(["demo", "--n", "5"])
    assert args.func(args) == 0 and seen == [demo.options_type(n=5)]


def test_shared_groups_are_the_same_declarations_in_every_command():
    """--subject ... --at-hz are one declaration, reused by every command that builds a model."""
    takers = [c for c in COMMANDS.values() if any(o.flags == ("--damping",) for o in c.options)]
    assert sorted(c.name for c in takers) == ["bode", "export-tf", "fit", "frf", "modes", "simulate"]
    for command in takers:
        assert all(any(o is shared for o in command.options) for shared in MODEL_OPTIONS), command.name
    declared = signal_options(default_output="a_head")[0]
    for name in ("bode", "export-tf", "frf"):  # not given: None, inferred from --input by the library's rule
        excitation = next(o for o in COMMANDS[name].options if o.flags == ("--excitation",))
        assert excitation.help == declared.help and excitation.fields == ("excitation",)
        assert excitation.default is None


def test_option_fields_come_from_the_options_that_feed_them():
    frf = COMMANDS["frf"].option_fields
    assert (frf["fmax_hz"], frf["outputs"], frf["path"], frf["damping_ratio"]) == (
        "--fmax",
        "--output",
        "--plot",
        "--damping-ratio",
    )
    assert frf["algorithm"] == frf["method"] == "--method"  # --method state-space is algorithm="auto"
    assert "fmax" not in COMMANDS["bode"].option_fields  # a log grid is checked as options, not fed as fields
    assert COMMANDS["tables"].option_fields == {} and COMMANDS["exposure"].option_fields == {}


def test_model_exclusions_are_data_on_the_model_option():
    """--model excludes --thesis only: with --subject it builds the named body for the subject (issue 21)."""
    assert MODEL_FILE.excludes == ("--thesis",)
    chosen = argparse.Namespace(thesis=True, subject=Path("me.yaml"))
    assert excluded_given(chosen, MODEL_FILE) == "--thesis"
    assert excluded_given(argparse.Namespace(thesis=False, subject=Path("me.yaml")), MODEL_FILE) is None


def test_model_the_subject_does_not_build_is_refused_before_any_file_is_read(capsys, tmp_path):
    assert main(["modes", "--model", "thesis", "--subject", str(tmp_path / "absent.yaml")]) == 2
    assert (
        capsys.readouterr()
        .err.strip()
        .startswith("biodyn-ctrl modes: error: --model = 'thesis': is the thesis's published body")
    )


def test_flags_keep_argparse_defaults_unless_told():
    parser = argparse.ArgumentParser()
    add_options(
        parser,
        [
            Option("--on", "a flag", action="store_true"),
            Option("--off", "a negative flag", action="store_false"),
            Option("--maybe", "a three-way flag", action="store_true", default=None, exclusive="m"),
            Option("--never", "its opposite", dest="maybe", action="store_false", exclusive="m"),
        ],
    )
    assert vars(parser.parse_args([])) == {"on": False, "off": True, "maybe": None}
    assert parser.parse_args(["--never"]).maybe is False
    with pytest.raises(SystemExit):
        parser.parse_args(["--maybe", "--never"])
