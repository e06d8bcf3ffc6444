"""Options and helpers shared by the sub-commands: model choice, signals, frequencies, output.

Each helper here serves more than one command, so that an option means, defaults to and
is checked the same way wherever it appears (frequencies in Hz on the command line).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from biodyn_ctrl.errors import BiodynError

__all__ = [
    "make_subparser",
    "add_model_options",
    "add_signal_options",
    "chosen_signals",
    "add_frequency_options",
    "check_band",
    "named_or_file_model",
    "base_model",
    "chosen_damping",
    "load_model",
    "json_records",
    "write_text",
    "write_json",
]

#: ``model.damping_options.DAMPING_KINDS`` written out: ``--help`` imports no NumPy (a test keeps them equal).
DAMPING_CHOICES = ("dashpot", "modal", "rayleigh", "segment")

#: What ``--input`` defaults to, as :func:`add_signal_options` says in ``--help``.
DEFAULT_INPUT_HELP = "a_base, or F_feet with --excitation force"


def make_subparser(subparsers, name: str, help_text: str, examples: str) -> argparse.ArgumentParser:
    """A sub-command parser whose ``--help`` ends with ``examples``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        From :func:`biodyn_ctrl.cli.build_parser`.
    name : str
        The command, e.g. ``"bode"``.
    help_text : str
        One line for the command list and the top of ``--help``.
    examples : str
        Example calls, shown verbatim under ``examples:``.

    Returns
    -------
    argparse.ArgumentParser

    Examples
    --------
    >>> sub = argparse.ArgumentParser().add_subparsers()
    >>> make_subparser(sub, "demo", "a demo", "  demo --now").format_help().rstrip().endswith("demo --now")
    True
    """
    return subparsers.add_parser(
        name,
        help=help_text,
        description=help_text,
        epilog="examples:\n" + examples,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def add_model_options(parser: argparse.ArgumentParser) -> None:
    """``--subject FILE``, ``--thesis`` or ``--model FILE``, and ``--damping``: which model to build.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The sub-command's parser.

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_model_options(parser)
    >>> parser.parse_args(["--thesis"]).thesis, parser.parse_args([]).subject
    (True, None)
    >>> args = parser.parse_args(["--damping", "rayleigh", "--damping-ratio", "0.2", "0.3", "--at-hz", "2", "20"])
    >>> args.damping, args.damping_ratio, args.at_hz
    ('rayleigh', [0.2, 0.3], [2.0, 20.0])
    """
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--subject",
        metavar="FILE",
        type=Path,
        help="subject measurements (YAML or JSON); default: the 50th-percentile US male preset",
    )
    group.add_argument("--thesis", action="store_true", help="use the thesis's published model (Tables 4.4, 4.5, 5.6)")
    parser.add_argument(
        "--model",
        metavar="FILE",
        help="a model file (YAML or JSON, see LumpedModel.to_file), instead of --subject or --thesis",
    )
    parser.add_argument(
        "--damping",
        choices=DAMPING_CHOICES,
        metavar="KIND",
        help="replace the model's damping: dashpot (the thesis's eq. 5.1), modal (--damping-ratio in every mode, "
        "or one per mode), rayleigh (--damping-ratio Z1 Z2 --at-hz F1 F2) or segment (a ratio per segment "
        "kind, eq. 5.2); default: the model's own",
    )
    parser.add_argument(
        "--damping-ratio",
        type=float,
        nargs="+",
        metavar="R",
        help="damping ratio(s) of --damping, fractions of critical (e.g. 0.3)",
    )
    parser.add_argument(
        "--at-hz", type=float, nargs=2, metavar=("F1", "F2"), help="the two frequencies in Hz of Rayleigh damping"
    )


def add_signal_options(
    parser: argparse.ArgumentParser, *, default_input: str = DEFAULT_INPUT_HELP, default_output: str
) -> None:
    """``--excitation``, repeatable ``--input`` and ``--output`` (also spelt ``--inputs``, ``--outputs``).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The sub-command's parser.
    default_input, default_output : str
        What ``--help`` says the inputs and outputs default to (see :func:`chosen_signals`).

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_signal_options(parser, default_output="a_head")
    >>> args = parser.parse_args(["--output", "a_head", "--outputs", "x_head"])
    >>> args.excitation, args.input, args.output
    (None, None, ['a_head', 'x_head'])
    """
    parser.add_argument(
        "--excitation",
        choices=("force", "base"),
        default=None,
        help="force inputs at the masses, or base (platform) acceleration a_base; default: what --input names "
        "(F_...: force, a_base: base), base without --input",
    )
    parser.add_argument(
        "--input",
        "--inputs",
        dest="input",
        action="append",
        metavar="NAME",
        help=f"input signal, repeatable (e.g. F_feet, F_hands, F_head, a_base); default: {default_input}",
    )
    parser.add_argument(
        "--output",
        "--outputs",
        dest="output",
        action="append",
        metavar="NAME",
        help=f"output signal, repeatable (x_/v_/a_<segment>, z_<segment>, F_base); default: {default_output}",
    )


def chosen_signals(
    args: argparse.Namespace, default_outputs: list[str] | None = None
) -> tuple[list[str], list[str] | None]:
    """The inputs and outputs the options of :func:`add_signal_options` ask for.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options with ``excitation``, ``input`` and ``output``.
    default_outputs : list of str, optional
        Outputs without ``--output``; None leaves the choice to the library.

    Returns
    -------
    tuple
        ``(inputs, outputs)``: ``--input``, or without it F_feet for ``--excitation force``
        and a_base otherwise (base, the default excitation); ``--output`` or ``default_outputs``.

    Examples
    --------
    >>> chosen_signals(argparse.Namespace(excitation=None, input=None, output=None), ["a_head"])
    (['a_base'], ['a_head'])
    >>> chosen_signals(argparse.Namespace(excitation="force", input=None, output=None))
    (['F_feet'], None)
    """
    inputs = args.input or (["F_feet"] if args.excitation == "force" else ["a_base"])
    return inputs, args.output or (None if default_outputs is None else list(default_outputs))


def add_frequency_options(
    parser: argparse.ArgumentParser,
    *,
    fmin: float,
    fmax: float,
    step: float | None = None,
    points: int | None = None,
    help_texts: tuple[str, str, str] | None = None,
) -> None:
    """``--fmin``, ``--fmax`` (Hz) and either ``--step`` (Hz) or ``--points``.

    Each help text ends with "; default" and the default, so the two cannot disagree.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The sub-command's parser.
    fmin, fmax : float
        Default lowest and highest frequency in Hz.
    step : float, optional
        Preferred spacing in Hz of an even grid (``--step``, None when not given: see ``option_checks.grid_step``).
    points : int, optional
        Default number of log-spaced frequencies (``--points``).
    help_texts : tuple of three str, optional
        The help of ``--fmin``, ``--fmax`` and ``--step``/``--points`` before "; default";
        default: "first/last frequency in Hz", "frequency step in Hz" for an even grid,
        "lowest/highest frequency in Hz", "log-spaced frequencies" for a log grid.

    Raises
    ------
    TypeError
        Unless exactly one of ``step`` and ``points`` is given.

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_frequency_options(parser, fmin=0.0, fmax=40.0, step=2.0)
    >>> args = parser.parse_args(["--fmax", "20"])
    >>> args.fmin, args.fmax, args.step
    (0.0, 20.0, None)
    >>> "frequency step in Hz; default 2 where it fits" in parser.format_help()
    True
    """
    if (step is None) == (points is None):
        raise TypeError("add_frequency_options needs exactly one of step= and points=")
    if step is not None:
        texts = help_texts or ("first frequency in Hz", "last frequency in Hz", "frequency step in Hz")
        last = (
            "--step",
            float,
            None,
            "HZ",
            f"{step:g} where it fits the range, else the largest of 1, 0.5, 0.2 … that does",
        )
    else:
        texts = help_texts or ("lowest frequency in Hz", "highest frequency in Hz", "log-spaced frequencies")
        last = ("--points", int, points, "N", f"{points}")
    options = (("--fmin", float, fmin, "HZ", f"{fmin:g}"), ("--fmax", float, fmax, "HZ", f"{fmax:g}"), last)
    for (flag, kind, default, metavar, shown), text in zip(options, texts):
        parser.add_argument(flag, type=kind, default=default, metavar=metavar, help=f"{text}; default {shown}")


def check_band(args: argparse.Namespace) -> None:
    """Check ``--fmin``, ``--fmax`` (Hz) and ``--points`` of a log-spaced grid.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options with ``fmin``, ``fmax`` (Hz) and ``points``.

    Raises
    ------
    BiodynError
        Unless ``0 < fmin < fmax`` (finite) and ``points >= 2``, within the bounds of
        :mod:`biodyn_ctrl.validation`; the field is the option.

    Examples
    --------
    >>> check_band(argparse.Namespace(fmin=0.5, fmax=40.0, points=10)) is None
    True
    """
    from biodyn_ctrl.validation import frequencies_hz, frequency_count

    if not (0.0 < args.fmin < float("inf")):
        raise BiodynError("--fmin", args.fmin, "must be a positive frequency in Hz")
    if not (args.fmin < args.fmax < float("inf")):
        raise BiodynError("--fmax", args.fmax, f"must be a finite frequency in Hz above --fmin = {args.fmin:g}")
    frequencies_hz("--fmax", args.fmax)  # not where w^2 overflows
    if args.points < 2:
        raise BiodynError("--points", args.points, "needs at least 2 frequencies")
    frequency_count("--points", args.points, args.points, fix="ask for fewer points")


def named_or_file_model(text: str):
    """The model ``--model`` names: a model of the library (:func:`biodyn_ctrl.studies.library.published_model`), or a model file.

    Parameters
    ----------
    text : str
        A name of ``bd.model_library()`` (``thesis``, ``standing``, ``dri`` …) or the path of a
        ``.yaml``/``.yml``/``.json`` model file.

    Returns
    -------
    LumpedModel

    Raises
    ------
    BiodynError
        For an unknown name or an unreadable or invalid model file (naming the file).
    """
    path = Path(text)
    if path.suffix.lower() not in (".yaml", ".yml", ".json") and not path.exists():
        from biodyn_ctrl.studies.library import published_model

        try:
            return published_model(text)
        except BiodynError as exc:
            raise BiodynError(
                "--model", text, f"neither a model file (.yaml, .yml or .json) nor a name: {exc.reason}"
            ) from None
    from biodyn_ctrl.body.network import LumpedModel

    return LumpedModel.from_file(path)


def base_model(args: argparse.Namespace):
    """The model of ``--thesis``, ``--model`` or ``--subject`` (default: the preset), before ``--damping``."""
    from biodyn_ctrl.body.standing import standing_model, thesis_model

    if getattr(args, "model", None) is not None:
        other = (
            "--thesis" if getattr(args, "thesis", False) else "--subject" if getattr(args, "subject", None) else None
        )
        if other:
            raise BiodynError("--model", args.model, f"give either --model or {other}, not both")
        return named_or_file_model(args.model)
    if getattr(args, "thesis", False):
        return thesis_model()
    subject_path = getattr(args, "subject", None)
    if subject_path is not None:
        from biodyn_ctrl.body.anthropometry import Subject

        return standing_model(Subject.from_file(subject_path))
    return standing_model()


def chosen_damping(args: argparse.Namespace) -> dict | None:
    """``{"kind", "damping_ratio", "at_hz"}`` from ``--damping``, ``--damping-ratio``, ``--at-hz``; None without them.

    Raises
    ------
    BiodynError
        For ``--damping-ratio`` or ``--at-hz`` without ``--damping``.

    Examples
    --------
    >>> chosen_damping(argparse.Namespace(damping="modal", damping_ratio=[0.3], at_hz=None))
    {'kind': 'modal', 'damping_ratio': 0.3, 'at_hz': None}
    """
    kind = getattr(args, "damping", None)
    ratios = getattr(args, "damping_ratio", None)
    at_hz = getattr(args, "at_hz", None)
    if kind is None:
        for flag, value in (("--damping-ratio", ratios), ("--at-hz", at_hz)):
            if value is not None:
                raise BiodynError(flag, value, "say which damping with --damping modal|rayleigh|segment")
        return None
    ratio = ratios[0] if ratios is not None and len(ratios) == 1 else ratios
    return {"kind": kind, "damping_ratio": ratio, "at_hz": at_hz}


def load_model(args: argparse.Namespace):
    """The model the options of :func:`add_model_options` select, with the damping asked for.

    ``--thesis``, ``--model NAME_OR_FILE`` or ``--subject FILE`` (default: the 50th-percentile
    preset), then ``--damping KIND --damping-ratio R … [--at-hz F1 F2]`` if given
    (:meth:`~biodyn_ctrl.LumpedModel.with_damping`).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options with ``thesis``, ``subject`` (a path), ``model``, ``damping``,
        ``damping_ratio`` and ``at_hz``; missing ones count as not given.

    Returns
    -------
    LumpedModel

    Raises
    ------
    BiodynError, OSError
        For an unreadable or invalid subject or model file, or bad damping options.

    Examples
    --------
    >>> load_model(argparse.Namespace(thesis=True)).n
    15
    >>> load_model(argparse.Namespace(damping="modal", damping_ratio=[0.3])).metadata["damping"]["kind"]
    'modal'
    """
    model = base_model(args)
    damping = chosen_damping(args)
    if damping is None:
        return model
    return model.with_damping(damping["kind"], damping_ratio=damping["damping_ratio"], at_hz=damping["at_hz"])


def json_records(frame) -> list[dict]:
    """The rows of a table as JSON-safe dicts: missing and non-finite values become None.

    Parameters
    ----------
    frame : pandas.DataFrame
        Any table; numpy scalars become Python numbers.

    Returns
    -------
    list of dict
        One dict per row, column name to value, ready for :func:`write_json`.

    Examples
    --------
    >>> import pandas as pd
    >>> json_records(pd.DataFrame({"f (Hz)": [1.5, float("nan")], "zeta": [float("inf"), 0.1], "n": [1, 2]}))
    [{'f (Hz)': 1.5, 'zeta': None, 'n': 1}, {'f (Hz)': None, 'zeta': 0.1, 'n': 2}]
    """
    records = []
    for row in frame.astype(object).where(frame.notna(), None).to_dict(orient="records"):
        clean = {}
        for key, value in row.items():
            if hasattr(value, "item"):
                value = value.item()
            if isinstance(value, float) and not math.isfinite(value):
                value = None
            clean[key] = value
        records.append(clean)
    return records


def write_text(text: str, out: Path | None, *, announce: bool = False) -> None:
    """Write ``text`` to the file ``out`` (UTF-8) or, without one, to stdout.

    Parameters
    ----------
    text : str
        Written as is (end it with a newline).
    out : pathlib.Path or None
        The ``--out`` file; None for stdout.
    announce : bool, optional
        After writing a file, print "wrote FILE" on stdout.

    Examples
    --------
    >>> write_text("a b\\n", None)
    a b
    """
    if out is None:
        sys.stdout.write(text)
        return
    Path(out).write_text(text, encoding="utf-8")
    if announce:
        print(f"wrote {out}")


def write_json(data: object, out: Path | None, *, announce: bool = False) -> None:
    """Write ``data`` as indented JSON (no NaN) to ``out`` or to stdout, as :func:`write_text`.

    Parameters
    ----------
    data : object
        JSON-serialisable (finite floats only).
    out : pathlib.Path or None
        The ``--out`` file; None for stdout.
    announce : bool, optional
        After writing a file, print "wrote FILE" on stdout.

    Raises
    ------
    ValueError
        For NaN or infinite floats in ``data``.

    Examples
    --------
    >>> write_json({"f (Hz)": [0.5, 40]}, None)
    {
      "f (Hz)": [
        0.5,
        40
      ]
    }
    """
    write_text(json.dumps(data, indent=2, allow_nan=False) + "\n", out, announce=announce)
