"""The command table reproduces the parser of before it: every option, default, help text and ``--help``.

``data/parsers.json`` holds the parser of ``biodyn-ctrl`` and of every sub-command as they were
built by hand on ``main`` before the command table (issue 18, item 5): each argument with its
flags, destination, type, default, choices, metavar and help, the mutually exclusive groups,
the library fields renamed to options in errors, and the literal ``--help`` at 90 columns.

Three checks, each of which holds on every Python a user may install:

* the live parsers have the stored structure, argument by argument;
* their ``--help`` is the ``--help`` of a parser rebuilt from the stored structure on the
  running Python (argparse's layout differs between Python releases; the options must not);
* on the Python the texts were captured with, the ``--help`` is the stored text itself.

After a deliberate change to an option, regenerate the file and review its diff::

    .venv/bin/python tests/cli/test_help_texts.py --write
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from unittest import mock

import pytest

DATA = Path(__file__).parent / "data" / "parsers.json"

#: The width the stored texts were formatted for (that of docs/cli.md's directive).
WIDTH = 90

#: argparse's action classes by the ``action=`` that makes them.
_ACTIONS = {
    "_StoreAction": "store",
    "_StoreTrueAction": "store_true",
    "_StoreFalseAction": "store_false",
    "_AppendAction": "append",
    "_VersionAction": "version",
}


def _columns(width: int):
    """Make argparse format for ``width`` columns (it reads ``$COLUMNS``)."""
    return mock.patch.dict(os.environ, {"COLUMNS": str(width)})


def _subparsers(parser: argparse.ArgumentParser) -> argparse._SubParsersAction:
    return next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))


def _action(action: argparse.Action) -> dict:
    kind = type(action).__name__
    described = {
        "kind": kind,
        "option_strings": list(action.option_strings),
        "dest": action.dest,
        "nargs": action.nargs,
        "const": repr(action.const),
        "default": repr(action.default),
        "type": None if action.type is None else getattr(action.type, "__name__", repr(action.type)),
        "choices": None if action.choices is None else list(action.choices),
        "required": action.required,
        "help": action.help,
        "metavar": list(action.metavar) if isinstance(action.metavar, tuple) else action.metavar,
    }
    if isinstance(action, argparse._SubParsersAction):
        described["choices"] = [[a.dest, a.help] for a in action._choices_actions]
    return described


def describe(parser: argparse.ArgumentParser, option_fields: dict | None) -> dict:
    """A parser as data: its own settings, every argument, its exclusive groups and ``--help``."""
    index = {id(action): i for i, action in enumerate(parser._actions)}
    matcher = parser._negative_number_matcher
    return {
        "prog": parser.prog,
        "description": parser.description,
        "epilog": parser.epilog,
        "formatter_class": parser.formatter_class.__name__,
        "negative_number_pattern": matcher.pattern,
        "actions": [_action(action) for action in parser._actions],
        "exclusive_groups": [
            [index[id(a)] for a in group._group_actions] for group in parser._mutually_exclusive_groups
        ],
        "option_fields": option_fields,
        "help": parser.format_help(),
    }


def rebuilt(spec: dict) -> argparse.ArgumentParser:
    """A parser made with plain argparse calls from :func:`describe`'s data."""
    import re

    parser = argparse.ArgumentParser(
        prog=spec["prog"],
        description=spec["description"],
        epilog=spec["epilog"],
        formatter_class=getattr(argparse, spec["formatter_class"]),
    )
    parser._negative_number_matcher = re.compile(spec["negative_number_pattern"])
    group_of = {}
    for members in spec["exclusive_groups"]:
        group = parser.add_mutually_exclusive_group()
        group_of.update(dict.fromkeys(members, group))
    types = {"float": float, "int": int, "Path": Path, None: None}
    for i, action in enumerate(spec["actions"]):
        target = group_of.get(i, parser)
        kind = action["kind"]
        if kind == "_HelpAction":
            continue
        if kind == "_SubParsersAction":
            sub = parser.add_subparsers(dest=action["dest"], metavar=action["metavar"])
            for name, text in action["choices"]:
                sub.add_parser(name, help=text)
            continue
        options = {"help": action["help"], "default": eval(action["default"])}
        if kind == "_VersionAction":
            target.add_argument(*action["option_strings"], action="version", help=action["help"])
            continue
        if action["option_strings"]:
            options.update(dest=action["dest"], required=action["required"])
        if kind in ("_StoreAction", "_AppendAction"):
            metavar = action["metavar"]
            options.update(
                nargs=action["nargs"],
                type=types[action["type"]],
                choices=action["choices"],
                metavar=tuple(metavar) if isinstance(metavar, list) else metavar,
            )
        names = action["option_strings"] or [action["dest"]]
        target.add_argument(*names, action=_ACTIONS[kind], **options)
    return parser


def capture() -> dict:
    """Every parser of ``biodyn-ctrl`` described, at :data:`WIDTH` columns."""
    from biodyn_ctrl.cli import build_parser

    with _columns(WIDTH):
        parser = build_parser()
        parsers = {"biodyn-ctrl": describe(parser, None)}
        for name, sub in _subparsers(parser).choices.items():
            parsers[name] = describe(sub, _option_fields(sub))
    return {"python": list(sys.version_info[:2]), "width": WIDTH, "parsers": parsers}


def _option_fields(sub: argparse.ArgumentParser) -> dict:
    """The library fields a sub-command renames to its options in errors (see cli.option_checks.option_error)."""
    return dict(sub._defaults.get("option_fields", {}))


STORED = json.loads(DATA.read_text(encoding="utf-8")) if DATA.exists() else None
LIVE = capture() if STORED is not None else None
NAMES = list(STORED["parsers"]) if STORED is not None else []


def test_every_command_is_stored():
    assert list(LIVE["parsers"]) == NAMES and len(NAMES) == 11


@pytest.mark.parametrize("name", NAMES)
def test_every_argument_is_as_it_was(name):
    live, stored = LIVE["parsers"][name], STORED["parsers"][name]
    for key in ("prog", "description", "epilog", "formatter_class", "negative_number_pattern"):
        assert live[key] == stored[key], (name, key)
    assert [a["dest"] for a in live["actions"]] == [a["dest"] for a in stored["actions"]], name
    for mine, before in zip(live["actions"], stored["actions"]):
        assert mine == before, (name, before["dest"])
    assert live["exclusive_groups"] == stored["exclusive_groups"], name
    assert live["option_fields"] == stored["option_fields"], name


@pytest.mark.parametrize("width", [70, WIDTH, 200])
@pytest.mark.parametrize("name", NAMES)
def test_help_is_that_of_the_stored_parser_on_this_python(name, width):
    with _columns(width):
        from biodyn_ctrl.cli import build_parser

        parser = build_parser()
        live = parser if name == "biodyn-ctrl" else _subparsers(parser).choices[name]
        assert live.format_help() == rebuilt(STORED["parsers"][name]).format_help()


@pytest.mark.parametrize("name", NAMES)
def test_help_is_the_text_captured_on_main(name):
    """Literally the stored text where argparse formats as on the Python that captured it."""
    if tuple(STORED["python"]) != sys.version_info[:2]:
        pytest.skip(f"texts captured on Python {STORED['python']}; the rebuilt parser stands in on this one")
    assert LIVE["parsers"][name]["help"] == STORED["parsers"][name]["help"]


def test_rebuilt_parser_is_faithful():
    """The rebuild itself reproduces the stored text (on the capturing Python), so the check above can fail."""
    if tuple(STORED["python"]) != sys.version_info[:2]:
        pytest.skip(f"texts captured on Python {STORED['python']}")
    with _columns(WIDTH):
        for name, spec in STORED["parsers"].items():
            assert rebuilt(spec).format_help() == spec["help"], name
    changed = json.loads(json.dumps(STORED["parsers"]["bode"]))
    changed["actions"][-2]["help"] = "another help"
    with _columns(WIDTH):
        assert rebuilt(changed).format_help() != STORED["parsers"]["bode"]["help"]


if __name__ == "__main__":  # pragma: no cover - regenerate after a deliberate change
    if sys.argv[1:] != ["--write"]:
        sys.exit("usage: python tests/cli/test_help_texts.py --write")
    DATA.parent.mkdir(exist_ok=True)
    DATA.write_text(json.dumps(capture(), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    print(f"wrote {DATA}")
