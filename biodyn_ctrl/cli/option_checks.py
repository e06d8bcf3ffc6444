"""Options judged together: contradictions refused, unused options warned about, library fields named as options.

A command's options are declared, and parsed one by one, as its table says
(:mod:`biodyn_ctrl.cli.options`); this module holds what only the combination can tell:

* :func:`output_format` -- the format of an output file from its suffix and a format option,
  refusing a contradiction (``--format json --out x.mat``) and a suffix that names a format the
  command does not write;
* :func:`warn_unused` -- one warning line on stderr naming options that a combination leaves
  without effect (``--fmin``, ``--points`` for a JSON export);
* :func:`option_error` -- a library's :class:`~biodyn_ctrl.errors.BiodynError` with its field
  (``fmax_hz``, ``outputs``) replaced by the option the user typed (``--fmax``, ``--output``), as
  :func:`biodyn_ctrl.cli.main` applies with each command's ``option_fields``;
* :func:`grid_step` -- the ``--step`` of an even grid, by default one that fits the range;
  :func:`check_band` -- ``--fmin``, ``--fmax``, ``--points`` of a log grid (its points:
  :func:`~biodyn_ctrl.dynamics.frequency_domain.grids.frequency_grid`).

``options`` is a command's typed options (:mod:`biodyn_ctrl.cli.commands`) or any object with
the attributes named.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Mapping
from pathlib import Path

from biodyn_ctrl.errors import BiodynError, InputFileError

__all__ = [
    "KNOWN_SUFFIXES",
    "option_error",
    "warn_unused",
    "given",
    "output_format",
    "writes_json",
    "check_excitation",
    "grid_step",
    "check_band",
]

#: Suffixes that name a file format: a command refuses one that names a format it does not write
#: (``.txt`` is not among them: plain text may hold a table of any kind).
KNOWN_SUFFIXES = (
    ".csv",
    ".json",
    ".mat",
    ".md",
    ".parquet",
    ".h5",
    ".hdf5",
    ".yaml",
    ".yml",
    ".png",
    ".svg",
    ".pdf",
    ".html",
    ".uff",
    ".wav",
)


def option_error(exc: BiodynError, fields: Mapping[str, str]) -> BiodynError:
    """``exc`` with its field, and ``field =`` references in its reason, named as the command's options.

    Parameters
    ----------
    exc : BiodynError
        Raised by the library. An :class:`~biodyn_ctrl.errors.InputFileError` is returned
        unchanged (its field is a place in the file it names).
    fields : mapping of str to str
        Library field to option, e.g. ``{"fmax_hz": "--fmax"}``.

    Returns
    -------
    BiodynError
        ``exc`` itself when nothing is renamed, else a new error with the same value.

    Examples
    --------
    >>> str(option_error(BiodynError("fmax", 1.0, "must not be below fmin = 5.0 Hz"), {"fmin": "--fmin", "fmax": "--fmax"}))
    '--fmax = 1.0: must not be below --fmin = 5.0 Hz'
    >>> str(option_error(BiodynError("mass", 1.0, "bad"), {"fmax": "--fmax"}))
    'mass = 1.0: bad'
    >>> option_error(BiodynError("at_hz", None, "give at_hz=(2, 20) in Hz"), {"at_hz": "--at-hz"}).reason
    'give --at-hz (2, 20) in Hz'
    >>> option_error(BiodynError("cv['body_mass']", -1.0, "must not be negative"), {"cv": "--cv"}).field
    '--cv body_mass'
    """
    if isinstance(exc, InputFileError) or not fields:
        return exc
    reason = exc.reason
    for field, option in fields.items():
        reason = re.sub(rf"(?<![\w-]){re.escape(field)}(?= = )", option, reason)  # "above fmin = 0 Hz"
        if "_" in field:  # an identifier, never a word of English: named wherever it appears
            reason = re.sub(rf"(?<![\w-]){re.escape(field)}=(?!=) ?", option + " ", reason)  # a keyword: the option
            reason = re.sub(rf"(?<![\w-]){re.escape(field)}(?!\w)", option, reason)
    option = fields.get(exc.field, exc.field)
    item = re.fullmatch(r"([\w.]+)\[(.+?)\](.*)", exc.field)  # "cv['body_mass']": the option and the item
    if item and item.group(1) in fields:
        option = f"{fields[item.group(1)]} {item.group(2).strip(chr(39) + chr(34))}{item.group(3)}"
    if option == exc.field and reason == exc.reason:
        return exc
    return BiodynError(option, exc.value, reason)


def warn_unused(command: str, options, why: str) -> None:
    """One line on stderr: ``biodyn-ctrl COMMAND: warning: --a, --b do(es) not apply WHY; ignored``.

    Parameters
    ----------
    command : str
        The sub-command, e.g. ``"export-tf"``.
    options : sequence of str
        The options given without effect; nothing is printed for none.
    why : str
        Completes the sentence, e.g. ``"to a json export (only CSV holds a frequency grid)"``.

    Examples
    --------
    >>> import contextlib, io
    >>> err = io.StringIO()
    >>> with contextlib.redirect_stderr(err):
    ...     warn_unused("export-tf", ["--fmin", "--points"], "to a json export")
    >>> err.getvalue()
    'biodyn-ctrl export-tf: warning: --fmin, --points do not apply to a json export; ignored\\n'
    """
    options = list(options)
    if options:
        verb = "does" if len(options) == 1 else "do"
        print(f"biodyn-ctrl {command}: warning: {', '.join(options)} {verb} not apply {why}; ignored", file=sys.stderr)


def given(values, unset: Mapping[str, object]) -> list[str]:
    """The options (of ``unset``, ``{option: value when not given}``) whose parsed value in ``values`` differs.

    Examples
    --------
    >>> from argparse import Namespace
    >>> given(Namespace(fmin=None, points=20, json=False), {"--fmin": None, "--points": None, "--json": False})
    ['--points']
    """
    return [flag for flag, value in unset.items() if getattr(values, flag.lstrip("-").replace("-", "_")) != value]


def output_format(
    option: str,
    path,
    formats: Mapping[str, str],
    *,
    chosen: str | None = None,
    chosen_option: str | None = None,
    default: str | None = None,
) -> str:
    """The format an output file is written in: from ``chosen`` (a format option) or the file's suffix.

    Parameters
    ----------
    option : str
        The file's option, e.g. ``"--out"``.
    path : str or pathlib.Path
        The file.
    formats : mapping of str to str
        Suffix (``".json"``) to format (``"json"``) of every format the command writes.
    chosen : str, optional
        The format asked for by an option (``--format json``, ``--json``); None if not given.
    chosen_option : str, optional
        That option as the user typed it, for the message.
    default : str, optional
        The format of a suffix that names none (``x.out``, no suffix); None refuses such a file.

    Returns
    -------
    str

    Raises
    ------
    BiodynError
        Naming ``option``: a suffix of one format with ``chosen`` another; a suffix of a format
        the command does not write (:data:`KNOWN_SUFFIXES`); no format at all.

    Examples
    --------
    >>> formats = {".json": "json", ".mat": "mat", ".csv": "csv"}
    >>> output_format("--out", "tf.mat", formats), output_format("--out", "tf", formats, chosen="json")
    ('mat', 'json')
    >>> output_format("--out", "x.mat", formats, chosen="json", chosen_option="--format json")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: --out = 'x.mat': the suffix .mat says a mat file, but --format json asks for json; make them agree or leave out --format json
    """
    suffix = Path(path).suffix.lower()
    by_suffix = formats.get(suffix)
    if by_suffix is not None:
        if chosen is not None and chosen != by_suffix:
            raise BiodynError(
                option,
                str(path),
                f"the suffix {suffix} says a {by_suffix} file, but {chosen_option} asks "
                f"for {chosen}; make them agree or leave out {chosen_option}",
            )
        return by_suffix
    if suffix in KNOWN_SUFFIXES:
        raise BiodynError(
            option, str(path), f"a {suffix} file is not written here; use a file ending in one of {list(formats)}"
        )
    if chosen is not None:
        return chosen
    if default is None:
        raise BiodynError(option, str(path), f"cannot tell the format from the suffix; use one of {list(formats)}")
    return default


def writes_json(options, formats: Mapping[str, str], default: str) -> bool:
    """Whether a command with ``--json`` and ``--out`` writes JSON: ``--json``, or an ``--out`` ending in ``.json``.

    ``--json`` with an ``--out`` of another format's suffix is refused (:func:`output_format`);
    an ``--out`` whose suffix names no format is written as ``default``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> formats = {".json": "json", ".csv": "csv"}
    >>> [writes_json(SimpleNamespace(json=j, out=o), formats, "csv") for j, o in
    ...  [(True, None), (False, "f.json"), (False, "f.csv"), (True, "f")]]
    [True, True, False, True]
    """
    if options.out is None:
        return bool(options.json)
    chosen = "json" if options.json else None
    return (
        output_format("--out", options.out, formats, chosen=chosen, chosen_option="--json", default=default) == "json"
    )


def check_excitation(options) -> None:
    """Refuse ``--input`` names of the other ``--excitation``: ``a_base`` with force, a force with base.

    Raises
    ------
    BiodynError
        Naming ``--input`` and saying which ``--excitation`` the name belongs to.

    Examples
    --------
    >>> from argparse import Namespace
    >>> check_excitation(Namespace(excitation="base", input=["a_base"])) is None
    True
    >>> check_excitation(Namespace(excitation="force", input=["a_base"]))
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: --input = 'a_base': is the platform acceleration of --excitation base; give --excitation base, or a force input (F_feet, F_hands, F_<segment>)
    """
    for name in options.input or ():
        if name == "a_base" and options.excitation == "force":
            raise BiodynError(
                "--input",
                name,
                "is the platform acceleration of --excitation base; give --excitation "
                "base, or a force input (F_feet, F_hands, F_<segment>)",
            )
        if name.startswith("F_") and options.excitation == "base":
            raise BiodynError(
                "--input",
                name,
                "is a force, but --excitation base drives the body by the platform "
                "acceleration a_base only; give --excitation force, or leave out --input",
            )


def grid_step(options, preferred_hz: float = 2.0) -> float:
    """``--step``, or without it the step that fits ``--fmin`` to ``--fmax`` (:func:`~biodyn_ctrl.dynamics.frequency_domain.grids.fitting_step_hz`).

    Examples
    --------
    >>> from argparse import Namespace
    >>> grid_step(Namespace(fmin=1.0, fmax=10.0, step=None)), grid_step(Namespace(fmin=0, fmax=9, step=0.5))
    (1.0, 0.5)
    """
    if options.step is not None:
        return options.step
    from biodyn_ctrl.dynamics.frequency_domain.grids import fitting_step_hz

    return fitting_step_hz(options.fmin, options.fmax, preferred_hz)


def check_band(options) -> None:
    """Check ``--fmin``, ``--fmax`` (Hz) and ``--points`` of a log-spaced grid.

    Parameters
    ----------
    options
        Parsed options with ``fmin``, ``fmax`` (Hz) and ``points``.

    Raises
    ------
    BiodynError
        Unless ``0 < fmin < fmax`` (finite) and ``points >= 2``, within the bounds of
        :mod:`biodyn_ctrl.validation`; the field is the option.

    Examples
    --------
    >>> from argparse import Namespace
    >>> check_band(Namespace(fmin=0.5, fmax=40.0, points=10)) is None
    True
    """
    from biodyn_ctrl.validation import frequencies_hz, frequency_count

    if not (0.0 < options.fmin < float("inf")):
        raise BiodynError("--fmin", options.fmin, "must be a positive frequency in Hz")
    if not (options.fmin < options.fmax < float("inf")):
        raise BiodynError("--fmax", options.fmax, f"must be a finite frequency in Hz above --fmin = {options.fmin:g}")
    frequencies_hz("--fmax", options.fmax)  # not where w^2 overflows
    if options.points < 2:
        raise BiodynError("--points", options.points, "needs at least 2 frequencies")
    frequency_count("--points", options.points, options.points, fix="ask for fewer points")
