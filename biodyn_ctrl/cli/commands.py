"""A command as data -- its name, summary, examples, table of options and run function -- and its one registration.

Each command module defines ``COMMAND``, a :class:`Command`; :func:`biodyn_ctrl.cli.build_parser`
hands each to :func:`add_command`, the one place that builds a sub-command's parser from its
table, puts the examples under ``--help``, and sets ``option_fields`` (the library fields the
options feed, for :func:`~biodyn_ctrl.cli.option_checks.option_error`). The run function
receives the parsed options typed: a frozen dataclass with one field per option
(:attr:`Command.options_type`), so ``options.fmax`` is a float and ``options.output`` a list.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from biodyn_ctrl.cli.options import Option, add_options

__all__ = ["Command", "add_command", "options_type"]


def options_type(command: str, options: Sequence[Option]) -> type:
    """A frozen dataclass with one typed field per option of ``options`` (by :attr:`Option.name`).

    Examples
    --------
    >>> Demo = options_type("export-tf", [Option("--db", "in dB", action="store_true"), Option("--title", "title")])
    >>> Demo.__name__, Demo(db=True, title=None)
    ('ExportTfOptions', ExportTfOptions(db=True, title=None))
    """
    fields: dict[str, Any] = {}
    for option in options:  # several flags may share a name (--progress, --no-progress)
        fields.setdefault(option.name, option.annotation)
    name = "".join(part.capitalize() for part in re.split(r"[-_]", command)) + "Options"
    made = dataclasses.make_dataclass(name, list(fields.items()), frozen=True)
    made.__doc__ = f"The options of ``biodyn-ctrl {command}``, typed; built from its table of options."
    made.__module__ = __name__
    return made


@dataclass(frozen=True)
class Command:
    """One sub-command of ``biodyn-ctrl``.

    Parameters
    ----------
    name : str
        As typed, e.g. ``"export-tf"``.
    summary : str
        One line for the command list and the top of ``--help``.
    examples : str
        Example calls and notes, shown verbatim under ``examples:`` at the end of ``--help``.
    options : tuple of Option
        Every option and positional argument, in the order ``--help`` lists them.
    run : callable
        ``run(options) -> int``: the typed options (:attr:`options_type`) to the exit status;
        bad input raises :class:`~biodyn_ctrl.errors.BiodynError`.
    number_like : re.Pattern, optional
        Values that start with ``-`` yet are values, not options (``--duration -2h``: a wrong
        duration, refused with a message that says so, not an unknown option).

    Examples
    --------
    >>> from biodyn_ctrl.cli.options import frequency_options
    >>> demo = Command("demo", "a demo", "  biodyn-ctrl demo --fmax 10", frequency_options(fmin=0, fmax=40, step=2), print)
    >>> demo.parse(["--fmax", "10"])
    DemoOptions(fmin=0, fmax=10.0, step=None)
    >>> demo.option_fields["fmax_hz"]
    '--fmax'
    """

    name: str
    summary: str
    examples: str
    options: tuple[Option, ...]
    run: Callable[[Any], int | None]
    number_like: re.Pattern | None = None

    @functools.cached_property
    def options_type(self) -> type:
        """The frozen dataclass of this command's parsed options (made when first needed, not for ``--help``)."""
        return options_type(self.name, self.options)

    @property
    def option_fields(self) -> dict[str, str]:
        """Library field to option (``{"fmax_hz": "--fmax"}``), from each option's ``fields``."""
        return {name: option.flags[0] for option in self.options for name in option.fields}

    def typed(self, namespace: argparse.Namespace):
        """The parsed options of this command as :attr:`options_type`."""
        values = vars(namespace)
        return self.options_type(**{f.name: values[f.name] for f in dataclasses.fields(self.options_type)})

    def __call__(self, namespace: argparse.Namespace) -> int:
        """Run the command on parsed options; returns its exit status."""
        return int(self.run(self.typed(namespace)) or 0)

    def parse(self, argv: Sequence[str]):
        """The typed options of ``biodyn-ctrl NAME ARGV`` (for examples and tests).

        Examples
        --------
        >>> from biodyn_ctrl.cli.bode import COMMAND
        >>> COMMAND.parse(["--thesis", "--out", "head.png"]).fmax
        80.0
        """
        parser = argparse.ArgumentParser(prog="biodyn-ctrl")
        add_command(parser.add_subparsers(dest="command"), self)
        return self.typed(parser.parse_args([self.name, *argv]))


def add_command(subparsers, command: Command) -> argparse.ArgumentParser:
    """Add ``command``'s parser to ``subparsers`` (from :func:`biodyn_ctrl.cli.build_parser`): the one registration.

    The parser lists the options of the table in order, ends its ``--help`` with the examples,
    and sets ``func`` (the command, which types the options and runs) and ``option_fields``.

    Examples
    --------
    >>> sub = argparse.ArgumentParser().add_subparsers()
    >>> demo = Command("demo", "a demo", "  demo --now", (), print)
    >>> add_command(sub, demo).format_help().rstrip().endswith("demo --now")
    True
    """
    parser = subparsers.add_parser(
        command.name,
        help=command.summary,
        description=command.summary,
        epilog="examples:\n" + command.examples,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    if command.number_like is not None:
        parser._negative_number_matcher = command.number_like
    add_options(parser, command.options)
    parser.set_defaults(func=command, option_fields=command.option_fields)
    return parser
