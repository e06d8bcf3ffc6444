"""Options as data: one declaration per option, and the groups several commands share.

An :class:`Option` says what one ``add_argument`` call says -- flags, type, default, help --
and which library fields it feeds, so that an error about such a field names the option
the user typed (:func:`~biodyn_ctrl.cli.option_checks.option_error`). A command's table is
a tuple of them (:class:`~biodyn_ctrl.cli.commands.Command`); the groups here are declared
once and reused, so that an option means, defaults to and is explained the same way in
every command that takes it:

* :data:`MODEL_OPTIONS` -- ``--subject``, ``--thesis``, ``--model``, ``--damping`` ...;
* :func:`signal_options` -- ``--excitation``, ``--input``, ``--output``;
* :func:`frequency_options` -- ``--fmin``, ``--fmax`` (Hz) and ``--step`` (Hz) or ``--points``;
* :func:`out_option`, :func:`format_option`, :func:`json_option`, :func:`plot_option` -- output.

Nothing here imports NumPy: ``--help`` is argparse alone.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from biodyn_ctrl.studies.model_names import SUBJECT_BODIES, model_names

__all__ = [
    "Option",
    "add_options",
    "excluded_given",
    "DAMPING_CHOICES",
    "DEFAULT_INPUT_HELP",
    "subject_option",
    "MODEL_FILE",
    "MODEL_OPTIONS",
    "signal_options",
    "frequency_options",
    "out_option",
    "format_option",
    "json_option",
    "plot_option",
]

#: argparse's own default: None, False for ``store_true``, True for ``store_false``.
_OWN = object()

#: What each action leaves when the option is not given, unless told otherwise.
_OWN_DEFAULTS = {"store": None, "append": None, "store_true": False, "store_false": True}


@dataclass(frozen=True)
class Option:
    """One command-line option (or positional argument), as data.

    Parameters
    ----------
    flags : str or tuple of str
        ``"--fmax"``, ``("--input", "--inputs")``, or the name of a positional argument (``"file"``).
    help : str
        The ``--help`` line (ending with the default where there is one).
    type : callable, optional
        Converts the text (``float``, ``int``, ``Path``); default: the text itself.
    default : object, optional
        The value when not given; default: argparse's (None, False for a flag).
    metavar, choices, nargs, action, required, dest
        As for :meth:`argparse.ArgumentParser.add_argument` (``action`` is ``store``,
        ``store_true``, ``store_false`` or ``append``).
    exclusive : str, optional
        Options of a command with the same name here exclude each other (argparse refuses both).
    excludes : tuple of str, optional
        Options this one may not be combined with, refused with a :class:`~biodyn_ctrl.errors.BiodynError`
        where the value is used (:func:`excluded_given`; ``--model`` excludes ``--thesis``).
    fields : tuple of str, optional
        Library fields this option feeds (``("fmax", "fmax_hz")``): an error naming one names the option.

    Examples
    --------
    >>> Option("--fmax", "highest frequency in Hz; default 40", type=float, default=40.0).name
    'fmax'
    >>> Option(("--input", "--inputs"), "input signal", action="append").arguments()
    {'help': 'input signal', 'action': 'append', 'default': None}
    """

    flags: str | tuple[str, ...]
    help: str
    type: Any = None
    default: Any = _OWN
    metavar: str | tuple[str, ...] | None = None
    choices: tuple | None = None
    nargs: int | str | None = None
    action: str = "store"
    required: bool = False
    dest: str | None = None
    exclusive: str | None = None
    excludes: tuple[str, ...] = ()
    fields: tuple[str, ...] = ()

    def __post_init__(self):
        if isinstance(self.flags, str):
            object.__setattr__(self, "flags", (self.flags,))
        if self.default is _OWN:
            object.__setattr__(self, "default", _OWN_DEFAULTS[self.action])

    @property
    def name(self) -> str:
        """The attribute of the parsed options: ``dest``, else the first flag (``--no-phase`` -> ``no_phase``)."""
        return self.dest or self.flags[0].lstrip("-").replace("-", "_")

    @property
    def annotation(self) -> Any:
        """The type of the parsed value: ``bool`` for a flag, a list for a repeatable or multi-value option."""
        if self.action in ("store_true", "store_false"):
            return bool if isinstance(self.default, bool) else bool | None
        value = self.type or str
        if self.action == "append" or self.nargs not in (None, "?"):
            value = list[value]
        return value if self.default is not None or self.required else value | None

    def arguments(self) -> dict:
        """The keyword arguments of :meth:`argparse.ArgumentParser.add_argument`."""
        arguments = {"help": self.help}
        if self.action != "store":
            arguments["action"] = self.action
        for key, value in (
            ("type", self.type),
            ("metavar", self.metavar),
            ("choices", self.choices),
            ("nargs", self.nargs),
            ("dest", self.dest),
        ):
            if value is not None:
                arguments[key] = value
        arguments["default"] = self.default
        if self.required:
            arguments["required"] = True
        return arguments


def add_options(parser: argparse.ArgumentParser, options: Sequence[Option]) -> None:
    """Add ``options`` to ``parser`` in order, those of one ``exclusive`` name as a mutually exclusive group.

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_options(parser, MODEL_OPTIONS)
    >>> parser.parse_args(["--thesis"]).thesis, parser.parse_args([]).subject
    (True, None)
    >>> args = parser.parse_args(["--damping", "rayleigh", "--damping-ratio", "0.2", "0.3", "--at-hz", "2", "20"])
    >>> args.damping, args.damping_ratio, args.at_hz
    ('rayleigh', [0.2, 0.3], [2.0, 20.0])
    """
    groups: dict[str, argparse._MutuallyExclusiveGroup] = {}
    for option in options:
        target = parser
        if option.exclusive is not None:
            if option.exclusive not in groups:
                groups[option.exclusive] = parser.add_mutually_exclusive_group()
            target = groups[option.exclusive]
        target.add_argument(*option.flags, **option.arguments())


def excluded_given(values, option: Option) -> str | None:
    """The first option of ``option.excludes`` that ``values`` (parsed options) holds as given, else None.

    Examples
    --------
    >>> excluded_given(argparse.Namespace(thesis=True, subject=None), MODEL_FILE)
    '--thesis'
    """
    for flag in option.excludes:
        if getattr(values, flag.lstrip("-").replace("-", "_")):
            return flag
    return None


# ----------------------------------------------------------------------------------- which model
#: ``body.damping_options.DAMPING_KINDS`` written out: ``--help`` imports no NumPy (a test keeps them equal).
DAMPING_CHOICES = ("dashpot", "modal", "rayleigh", "segment")


def subject_option(help: str, *, exclusive: str | None = None) -> Option:
    """``--subject FILE``: a subject's measurements (YAML or JSON)."""
    return Option("--subject", help, type=Path, metavar="FILE", exclusive=exclusive)


#: ``--model NAME|FILE``: a body of the library (built for ``--subject`` where one is given) or a model file.
MODEL_FILE = Option(
    "--model",
    f"a body of the model library ({', '.join(model_names())}; see docs/models.md), built for --subject "
    f"if given ({', '.join(SUBJECT_BODIES)}; giacomin_2007_allometric takes its body mass), "
    "or a model file (YAML or JSON, see LumpedModel.to_file)",
    metavar="NAME|FILE",
    excludes=("--thesis",),
)

#: Which model a command builds (:func:`biodyn_ctrl.cli.common.load_model`) and its damping.
MODEL_OPTIONS = (
    subject_option(
        "subject measurements (YAML or JSON), alone or with --model NAME (that body built for the subject); "
        "default: the 50th-percentile US male preset",
        exclusive="source",
    ),
    Option(
        "--thesis",
        "use the thesis's published model (Tables 4.4, 4.5, 5.6)",
        action="store_true",
        exclusive="source",
    ),
    MODEL_FILE,
    Option(
        "--damping",
        "replace the model's damping: dashpot (the thesis's eq. 5.1), modal (--damping-ratio in every mode, "
        "or one per mode), rayleigh (--damping-ratio Z1 Z2 --at-hz F1 F2) or segment (a ratio per segment "
        "kind, eq. 5.2); default: the model's own",
        choices=DAMPING_CHOICES,
        metavar="KIND",
        fields=("damping",),
    ),
    Option(
        "--damping-ratio",
        "damping ratio(s) of --damping, fractions of critical (e.g. 0.3)",
        type=float,
        nargs="+",
        metavar="R",
        fields=("damping_ratio",),
    ),
    Option(
        "--at-hz",
        "the two frequencies in Hz of Rayleigh damping",
        type=float,
        nargs=2,
        metavar=("F1", "F2"),
        fields=("at_hz",),
    ),
)


# ----------------------------------------------------------------------------------- which signals
#: What ``--input`` defaults to, as :func:`signal_options` says in ``--help``.
DEFAULT_INPUT_HELP = "a_base, or F_feet with --excitation force"


def signal_options(*, default_output: str, default_input: str = DEFAULT_INPUT_HELP) -> tuple[Option, ...]:
    """``--excitation``, repeatable ``--input`` and ``--output`` (also spelt ``--inputs``, ``--outputs``).

    ``--excitation`` parses to None when not given: the command infers it from ``--input`` by the
    library's rule (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`: a force input is
    force excitation, otherwise base).

    Parameters
    ----------
    default_output, default_input : str
        What ``--help`` says the outputs and inputs default to (see :func:`biodyn_ctrl.cli.common.chosen_signals`).

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_options(parser, signal_options(default_output="a_head"))
    >>> args = parser.parse_args(["--output", "a_head", "--outputs", "x_head"])
    >>> args.excitation, args.input, args.output
    (None, None, ['a_head', 'x_head'])
    """
    return (
        Option(
            "--excitation",
            "force inputs at the masses, or base (platform) acceleration a_base; default: what --input names "
            "(F_...: force, a_base: base), base without --input",
            choices=("force", "base"),
            default=None,
            fields=("excitation",),
        ),
        Option(
            ("--input", "--inputs"),
            f"input signal, repeatable (e.g. F_feet, F_hands, F_head, a_base); default: {default_input}",
            dest="input",
            action="append",
            metavar="NAME",
            fields=("inputs",),
        ),
        Option(
            ("--output", "--outputs"),
            f"output signal, repeatable (x_/v_/a_<segment>, z_<segment>, F_base); default: {default_output}",
            dest="output",
            action="append",
            metavar="NAME",
            fields=("outputs",),
        ),
    )


# ----------------------------------------------------------------------------------- which frequencies
def frequency_options(
    *,
    fmin: float,
    fmax: float,
    step: float | None = None,
    points: int | None = None,
    help_texts: tuple[str, str, str] | None = None,
    applied_later: bool = False,
) -> tuple[Option, ...]:
    """``--fmin``, ``--fmax`` (Hz) and either ``--step`` (Hz, an even grid) or ``--points`` (a log grid).

    Each help text ends with "; default" and the default, so the two cannot disagree. An even
    grid's options feed the library's grid (fields ``fmin``, ``fmin_hz`` ...); a log grid is
    checked here (:func:`~biodyn_ctrl.cli.option_checks.check_band`) and passed on as frequencies.

    Parameters
    ----------
    fmin, fmax : float
        Default lowest and highest frequency in Hz.
    step : float, optional
        Preferred spacing in Hz of an even grid (``--step``; None when not given: see
        :func:`~biodyn_ctrl.cli.option_checks.grid_step`).
    points : int, optional
        Default number of log-spaced frequencies (``--points``).
    help_texts : tuple of three str, optional
        The help of ``--fmin``, ``--fmax`` and ``--step``/``--points`` before "; default";
        default: "first/last frequency in Hz", "frequency step in Hz" for an even grid,
        "lowest/highest frequency in Hz", "log-spaced frequencies" for a log grid.
    applied_later : bool, optional
        Parse to None when not given (the command applies the defaults where the grid applies).

    Raises
    ------
    TypeError
        Unless exactly one of ``step`` and ``points`` is given.

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_options(parser, frequency_options(fmin=0.0, fmax=40.0, step=2.0))
    >>> args = parser.parse_args(["--fmax", "20"])
    >>> args.fmin, args.fmax, args.step
    (0.0, 20.0, None)
    >>> "frequency step in Hz; default 2 where it fits" in parser.format_help()
    True
    """
    if (step is None) == (points is None):
        raise TypeError("frequency_options needs exactly one of step= and points=")
    if step is not None:
        texts = help_texts or ("first frequency in Hz", "last frequency in Hz", "frequency step in Hz")
        shown = f"{step:g} where it fits the range, else the largest of 1, 0.5, 0.2 … that does"
        last = ("--step", float, None, shown, ("step", "step_hz"))
    else:
        texts = help_texts or ("lowest frequency in Hz", "highest frequency in Hz", "log-spaced frequencies")
        last = ("--points", int, points, f"{points}", ())
    even = step is not None
    specs = (
        ("--fmin", float, fmin, f"{fmin:g}", ("fmin", "fmin_hz") if even else ()),
        ("--fmax", float, fmax, f"{fmax:g}", ("fmax", "fmax_hz") if even else ()),
        last,
    )
    return tuple(
        Option(
            flag,
            f"{text}; default {shown}",
            type=kind,
            default=None if applied_later else default,
            metavar="N" if flag == "--points" else "HZ",
            fields=fields,
        )
        for (flag, kind, default, shown, fields), text in zip(specs, texts)
    )


# ----------------------------------------------------------------------------------- where the output goes
def out_option(help: str, *, metavar: str = "FILE", required: bool = False, fields: tuple[str, ...] = ()) -> Option:
    """``--out FILE`` (or ``DIR``): where the command writes; without it, stdout where the command can."""
    return Option("--out", help, type=Path, metavar=metavar, required=required, fields=fields)


def format_option(
    choices: tuple[str, ...], help: str, *, default: str | None = None, fields: tuple[str, ...] = ()
) -> Option:
    """``--format``: one of ``choices`` (the suffix of ``--out`` must not say another)."""
    return Option("--format", help, choices=choices, default=default, fields=fields)


def json_option(help: str, *, exclusive: str | None = None) -> Option:
    """``--json``: JSON (SI units) instead of text."""
    return Option("--json", help, action="store_true", exclusive=exclusive)


def plot_option(help: str, *, fields: tuple[str, ...] = ("path",)) -> Option:
    """``--plot FILE``: also draw a figure (``path`` is the figure functions' field)."""
    return Option("--plot", help, type=Path, metavar="FILE", fields=fields)
