"""The model options every model-building command shares: --subject, --thesis, --model FILE, --damping."""

from __future__ import annotations

import argparse

import numpy as np
import pytest

from biodyn_ctrl import standing_model, thesis_model
from biodyn_ctrl.cli import build_parser, common, main
from biodyn_ctrl.cli.options import MODEL_OPTIONS, add_options
from biodyn_ctrl.errors import BiodynError

COMMANDS = ("modes", "frf", "bode", "export-tf", "simulate")


def _args(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_options(parser, MODEL_OPTIONS)
    return parser.parse_args(list(argv))


def test_every_model_command_takes_model_and_damping_options():
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices
    for name in COMMANDS + ("fit",):
        flags = {flag for action in commands[name]._actions for flag in action.option_strings}
        assert {"--subject", "--thesis", "--model", "--damping", "--damping-ratio", "--at-hz"} <= flags, name


def test_model_file_is_loaded(tmp_path):
    path = thesis_model().to_file(tmp_path / "thesis.yaml")
    model = common.load_model(_args("--model", str(path)))
    np.testing.assert_array_equal(model.K, thesis_model().K)


@pytest.mark.parametrize(
    "argv, base, kind, options",
    [
        (["--damping", "modal", "--damping-ratio", "0.3"], standing_model, "modal", {"damping_ratio": 0.3}),
        (
            ["--damping", "rayleigh", "--damping-ratio", "0.2", "0.3", "--at-hz", "2", "20"],
            standing_model,
            "rayleigh",
            {"damping_ratio": [0.2, 0.3], "at_hz": [2.0, 20.0]},
        ),
        (["--damping", "segment", "--damping-ratio", "0.25"], standing_model, "segment", {"damping_ratio": 0.25}),
        (
            ["--thesis", "--damping", "modal", "--damping-ratio", *["0.2"] * 15],
            thesis_model,
            "modal",
            {"damping_ratio": [0.2] * 15},
        ),
    ],
)
def test_damping_options_build_the_same_model_as_the_library(argv, base, kind, options):
    model = common.load_model(_args(*argv))
    assert model.metadata["damping"]["kind"] == kind
    np.testing.assert_array_equal(model.C, base().with_damping(kind, **options).C)


def test_modes_command_reports_the_damping_asked_for(capsys):
    assert main(["modes", "--damping", "modal", "--damping-ratio", "0.3", "--json"]) == 0
    import json

    data = json.loads(capsys.readouterr().out)
    assert [round(row["damping ratio"], 9) for row in data["damped modes"]] == [0.3] * 15


def test_model_names_come_from_the_library():
    model = common.load_model(_args("--model", "thesis"))
    np.testing.assert_array_equal(model.K, thesis_model().K)
    from biodyn_ctrl.studies.library import published_model

    np.testing.assert_array_equal(common.load_model(_args("--model", "dri")).K, published_model("dri").K)


def test_unknown_model_name_lists_the_names(capsys):
    assert main(["modes", "--model", "no-such-model"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no-such-model" in err and "dri" in err


@pytest.mark.parametrize(
    "argv, message",
    [
        (["modes", "--damping-ratio", "0.3"], "--damping-ratio = [0.3]: say which damping with --damping"),
        (["modes", "--at-hz", "1", "2"], "--at-hz = [1.0, 2.0]: say which damping"),
        (["modes", "--damping", "modal"], "'modal' damping needs --damping-ratio (e.g. 0.3)"),
        (["modes", "--damping", "modal", "--damping-ratio", "1.2"], "--damping-ratio = 1.2: must be below 1"),
        (
            ["modes", "--damping", "rayleigh", "--damping-ratio", "0.2", "--at-hz", "3", "3"],
            "the two frequencies must differ",
        ),
        (["modes", "--thesis", "--damping", "segment", "--damping-ratio", "0.2"], "has no segments"),
        (
            ["modes", "--model", "nothere.txt"],
            "--model = 'nothere.txt': neither a model file (.yaml, .yml or .json) nor a name",
        ),
        (["modes", "--model", "nothere.yaml"], "nothere.yaml: file = 'nothere.yaml': does not exist"),
    ],
)
def test_bad_model_options_are_one_line_and_exit_2(capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err


def test_unknown_damping_kind_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as info:
        main(["modes", "--damping", "viscous"])
    assert info.value.code == 2 and "invalid choice: 'viscous'" in capsys.readouterr().err


def test_model_excludes_thesis_and_a_model_file_excludes_subject(capsys):
    assert main(["modes", "--model", "a.yaml", "--thesis"]) == 2
    assert "--model = 'a.yaml': give either --model or --thesis, not both" in capsys.readouterr().err
    assert main(["modes", "--model", "a.yaml", "--subject", "me.yaml"]) == 2
    assert "a model file is already built for its subject" in capsys.readouterr().err


def test_chosen_damping_without_kind_raises():
    with pytest.raises(BiodynError, match="--damping-ratio"):
        common.chosen_damping(argparse.Namespace(damping=None, damping_ratio=[0.3], at_hz=None))
