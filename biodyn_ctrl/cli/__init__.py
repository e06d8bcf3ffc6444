"""The ``biodyn-ctrl`` command line: parsing, calling and formatting only.

Modules::

    options    options as data (Option) and the groups commands share: model, signals, frequencies, output
    commands   a command as data (Command: summary, examples, options, run) and its one registration
    common     what the run functions share: the model the options choose, the signals, written output
    tables     biodyn-ctrl tables: Tables 4.4-6.3 recomputed beside the thesis's
    modes      biodyn-ctrl modes: natural frequencies, damped modes, effective modal mass
    frf        biodyn-ctrl frf: steady-state frequency response tables
    bode       biodyn-ctrl bode: a Bode plot to a file
    export_tf  biodyn-ctrl export-tf: transfer functions to JSON, .mat or CSV
    report     biodyn-ctrl report: the Chapter 7 report
    exposure   biodyn-ctrl exposure: measured vibration judged by the standards
    simulate   biodyn-ctrl simulate: a measured record through the body
    fitting    biodyn-ctrl fit: a model fitted to a measured response
    population biodyn-ctrl population: many subjects, one table
    option_checks  checks of option combinations; errors renamed to the option typed
    exposure_tasks the tasks of biodyn-ctrl exposure: FILE[:T][:AXIS=COLUMN,...], durations

Each sub-command lives in a module of this package that defines ``COMMAND``, a
:class:`~biodyn_ctrl.cli.commands.Command`: its table of options (each declared once, the shared
groups from :mod:`~biodyn_ctrl.cli.options`), its examples and its run function, which receives
the parsed options typed. :func:`build_parser` registers them all the same way
(:func:`~biodyn_ctrl.cli.commands.add_command`). Errors from bad input
(:class:`~biodyn_ctrl.errors.BiodynError`) and from unreadable files become one line on stderr
and exit status 2, naming the option the user typed: each option of a table names the library
fields it feeds, a command's parser sets them as ``option_fields`` (``{"fmax_hz": "--fmax"}``),
and :func:`~biodyn_ctrl.cli.option_checks.option_error` renames.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from biodyn_ctrl.errors import BiodynError

__all__ = ["main", "build_parser"]

#: Sub-command modules, in the order ``--help`` lists them.
COMMAND_MODULES = (
    "tables",
    "modes",
    "frf",
    "bode",
    "export_tf",
    "report",
    "exposure",
    "simulate",
    "fitting",
    "population",
)

EPILOG = """examples:
  biodyn-ctrl tables                         the thesis's Tables 4.4-6.3 beside ours
  biodyn-ctrl modes --thesis                 natural frequencies of the published model
  biodyn-ctrl bode --input F_feet --output a_head --out head.png
  biodyn-ctrl export-tf --thesis --input F_feet --output a_head --format json --out tf.json
  biodyn-ctrl report --out report/           the full Chapter 7 report
  biodyn-ctrl population --n 10000 --out pop.parquet   10^4 subjects, one row each

Frequencies are in Hz on the command line; python-control works in rad/s inside.
Run 'biodyn-ctrl COMMAND --help' for the options and examples of each command."""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line on stderr and exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """The complete argument parser with every available sub-command."""
    parser = _Parser(
        prog="biodyn-ctrl",
        description="Vibration analysis of the standing human body (15-mass model) with python-control.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    from biodyn_ctrl import __version__
    from biodyn_ctrl.cli.commands import add_command

    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:  # a command whose module is not installed
            if exc.name != f"{__name__}.{name}":
                raise
            continue
        add_command(subparsers, module.COMMAND)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status (0 success, 2 bad input)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:  # as argparse does for a missing argument: usage, one error line
        parser.print_usage(sys.stderr)
        print(f"{parser.prog}: error: a command is required; run '{parser.prog} --help' for the list", file=sys.stderr)
        return 2
    try:
        return int(args.func(args) or 0)
    except BiodynError as exc:  # named as the option the user typed (a command's option_fields)
        from biodyn_ctrl.cli.option_checks import option_error

        print(
            f"biodyn-ctrl {args.command}: error: {option_error(exc, args.option_fields)}",
            file=sys.stderr,
        )
        return 2
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"biodyn-ctrl {args.command}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("biodyn-ctrl: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
