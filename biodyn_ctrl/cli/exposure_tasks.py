"""The tasks of ``biodyn-ctrl exposure``: ``FILE[:T][:AXIS=COLUMN,...]``, checked before any file is read.

A task is a file, how long a day it lasts and, where its columns are named otherwise, which
column is which axis. :func:`parse_tasks` reads them all and checks every duration (positive,
at most 24 h, at most 24 h in all) first, so that a mistake is named before a long record
is read; every message names what the user typed -- ``--duration``, the ``FILE:T`` token,
``--axes``. :func:`task_axes` then resolves a read record's columns into the axes to evaluate,
for every axis or for the one channel of ``--weighting``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from biodyn_ctrl.cli.options import Option
from biodyn_ctrl.errors import BiodynError, InputFileError

__all__ = ["DURATION_LIKE", "TaskSpec", "parse_daily_duration", "parse_task", "parse_tasks", "task_axes"]

#: What argparse must take as the value of ``--duration`` although it starts with ``-``: ``-2h``.
DURATION_LIKE = re.compile(r"^-\d+$|^-\d*\.\d+$|^-(\d+\.?\d*|\.\d+)\s*(h|min|s)$")

_DURATION = re.compile(r"^\s*(?P<sign>[-+]?)\s*(?P<value>\d+(?:\.\d*)?|\.\d+)\s*(?P<unit>h|min|s)\s*$")
_ATTEMPT = re.compile(r"^\s*[-+]?\s*(\d|\.\d)")  # the tail of FILE:T that is meant as a duration
_SECONDS = {"h": 3600.0, "min": 60.0, "s": 1.0}
_DAY = 86400.0


@dataclass(frozen=True)
class TaskSpec:
    """One task as typed: the file, its daily duration in s, its own axis map, the text typed and its duration."""

    path: Path
    duration: float
    axes: dict | None
    typed: str
    duration_text: str = ""


def parse_daily_duration(text: str, option: str = "--duration", value=None) -> float:
    """A daily duration (``8h``, ``30min``, ``90s``, ``2.5h``) in s: positive and at most 24 h.

    Parameters
    ----------
    text : str
        The duration.
    option : str
        What the user typed it into, for the message (``--duration`` or ``FILE:T``).
    value : str, optional
        The value to show in the message (default ``text``).

    Returns
    -------
    float
        Seconds.

    Raises
    ------
    BiodynError
        Naming ``option`` for a text that is no duration, a duration that is not positive or
        one longer than a day.

    Examples
    --------
    >>> parse_daily_duration("2.5h"), parse_daily_duration("30min")
    (9000.0, 1800.0)
    >>> parse_daily_duration("-2h")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: --duration = '-2h': the daily exposure duration must be positive
    """
    shown = text if value is None else value
    match = _DURATION.match(str(text))
    if not match:
        raise BiodynError(option, shown, "give a positive number with a unit h, min or s, e.g. 8h, 30min, 90s")
    seconds = float(match.group("value")) * _SECONDS[match.group("unit")]
    if match.group("sign") == "-" or seconds <= 0:
        raise BiodynError(option, shown, "the daily exposure duration must be positive")
    if seconds > _DAY:
        raise BiodynError(option, shown, f"{seconds / 3600:.4g} h is more than a day; a daily duration is at most 24 h")
    return seconds


def _split(text: str) -> tuple[str, str | None, str | None]:
    """``FILE[:T][:MAP]`` -> (file, duration text or None, map text or None)."""
    rest, axes = text, None
    head, sep, tail = rest.rpartition(":")
    if sep and head and "=" in tail:
        rest, axes = head, tail
    head, sep, tail = rest.rpartition(":")
    if sep and head and (_DURATION.match(tail) or (_ATTEMPT.match(tail) and not Path(rest).exists())):
        return head, tail, axes
    return rest, None, axes


def parse_task(text: str, default: str | None, several: bool, axes_option: str = "--axes") -> TaskSpec:
    """``FILE[:T][:AXIS=COLUMN,...]`` -> :class:`TaskSpec`; a FILE without T takes ``default`` (--duration).

    Examples
    --------
    >>> parse_task("field.csv:2h:x=ax,y=ay,z=az", None, True)
    TaskSpec(path=PosixPath('field.csv'), duration=7200.0, axes={'x': 'ax', 'y': 'ay', 'z': 'az'}, typed='field.csv:2h:x=ax,y=ay,z=az', duration_text='2h')
    """
    from biodyn_ctrl.exposure.records.axis_columns import parse_axis_map

    file, duration, axes = _split(text)
    mapping = parse_axis_map(axes, f"FILE:T:AXIS=COLUMN {text!r}") if axes is not None else None
    if duration is not None:
        if default is not None:
            raise BiodynError("--duration", default, f"{text} already gives its duration; give one or the other")
        return TaskSpec(Path(file), parse_daily_duration(duration, "FILE:T", text), mapping, text, duration.strip())
    if default is None:
        hint = "FILE:T for each file, e.g. field.csv:2h road.csv:30min" if several else "--duration T or FILE:T"
        raise BiodynError("FILE", text, f"no daily duration; give {hint}")
    if several:
        raise BiodynError("--duration", default, "with several files give each its own duration: FILE:T")
    return TaskSpec(Path(file), parse_daily_duration(default), mapping, text, default.strip())


def parse_tasks(texts, default: str | None) -> list[TaskSpec]:
    """Every ``FILE[:T]`` of the command, its duration checked, and their sum at most 24 h.

    Examples
    --------
    >>> [task.duration for task in parse_tasks(["a.csv:2h", "b.csv:30min"], None)]
    [7200.0, 1800.0]
    >>> parse_tasks(["a.csv:20h", "b.csv:5h"], None)
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: FILE:T = '20h + 5h': the daily durations add up to 25 h; a day has 24 h (86400 s)
    """
    texts = list(texts)
    tasks = [parse_task(text, default, len(texts) > 1) for text in texts]
    total = sum(task.duration for task in tasks)
    if total > _DAY * (1 + 1e-12):
        raise BiodynError(
            "FILE:T",
            " + ".join(task.duration_text for task in tasks),
            f"the daily durations add up to {total / 3600:.4g} h; a day has 24 h (86400 s)",
        )
    return tasks


def _file_error(where: str, exc: BiodynError, option: str) -> InputFileError:
    return InputFileError(where, option, exc.value, exc.reason)


def task_axes(
    signal, task: TaskSpec, default_map: dict | None, *, weighting: str | None = None, column: str | None = None
) -> tuple[dict[str, str], list[str]]:
    """The columns of a read record to evaluate, as axis -> column, and the columns left out.

    Every axis: the task's own map, else ``--axes``, else each column's name (``a_x``, ``x``,
    ``ax``, ...; a column that names no axis is refused). One channel (``weighting`` given):
    the one pair of a map, else ``--column`` (or the only column), whose name must give its axis.
    The units are checked (m/s², rad/s² for ``rx, ry, rz``).

    Raises
    ------
    InputFileError
        Starting with the file name and naming the option (``--axes``, ``--column``,
        ``--weighting``) for a column that is not there, is no axis, or has the wrong unit.
    """
    from biodyn_ctrl.exposure.records.axis_columns import axis_columns, axis_of, axis_unit

    where = str(task.path)
    mapping = task.axes if task.axes is not None else default_map
    option = "FILE:T:AXIS=COLUMN" if task.axes is not None else "--axes"
    names = list(signal.names)
    if weighting is not None:
        axes = _one_channel(names, mapping, option, column, where)
    else:
        try:
            axes, _left = axis_columns(names, mapping)
        except BiodynError as exc:
            raise _file_error(where, exc, option) from None
        if mapping is None:
            strange = [c for c in names if axis_of(c) is None]
            if strange:
                raise InputFileError(
                    where,
                    "column",
                    strange[0],
                    f"is not an axis (columns are {', '.join(names)}); name the axes with --axes "
                    f"or FILE:T:AXIS=COLUMN, e.g. --axes z={strange[0]}",
                )
    for axis, name in axes.items():
        expected = axis_unit(axis)
        if signal.units[name] != expected:
            raise InputFileError(where, f"column {name!r}", signal.units[name], f"axis {axis} needs {expected}")
        if weighting is not None and (weighting == "We") != (expected == "rad/s^2"):
            need = "a rotational axis rx, ry or rz (rad/s^2)" if weighting == "We" else "a translational axis (m/s^2)"
            raise InputFileError(where, "--weighting", weighting, f"needs {need}; column {name!r} is axis {axis}")
    return axes, [c for c in names if c not in axes.values()]


def _one_channel(names: list[str], mapping: dict | None, option: str, column: str | None, where: str) -> dict:
    from biodyn_ctrl.exposure.records.axis_columns import axis_of

    if mapping is not None:
        if len(mapping) != 1:
            raise InputFileError(
                where,
                option,
                ",".join(f"{a}={c}" for a, c in mapping.items()),
                "the single-channel mode (--weighting) evaluates one axis; map one, e.g. z=a_z",
            )
        ((axis, mapped),) = mapping.items()
        if column is not None and column != mapped:
            raise InputFileError(where, "--column", column, f"contradicts {option} {axis}={mapped}; give one")
        if mapped not in names:
            raise InputFileError(where, option, f"{axis}={mapped}", f"no such column; columns are {', '.join(names)}")
        return {axis: mapped}
    if column is None:
        if len(names) != 1:
            raise InputFileError(
                where, "--column", None, f"the file has several signal columns ({', '.join(names)}); name one"
            )
        column = names[0]
    if column not in names:
        raise InputFileError(where, "--column", column, f"no such column; columns are {', '.join(names)}")
    axis = axis_of(column)
    if axis is None:
        raise InputFileError(
            where,
            "--column",
            column,
            f"names no axis (a_x, x, ax, ...); say which axis it is with --axes, e.g. --axes z={column}",
        )
    return {axis: column}


def check_k(k: float) -> None:
    """Check the ``--k`` multiplying factor (dimensionless).

    Parameters
    ----------
    k : float
        The factor; must be positive (NaN is refused).

    Raises
    ------
    BiodynError
        With field ``--k`` otherwise.

    Examples
    --------
    >>> check_k(1.4) is None
    True
    """
    if not (k > 0):
        raise BiodynError("--k", k, "the multiplying factor must be positive")


def check_weighting(name: str) -> None:
    """Check that ``--weighting`` names an ISO 2631/5349 frequency weighting.

    Parameters
    ----------
    name : str
        E.g. ``"Wk"``; one of :data:`biodyn_ctrl.exposure.weightings.WEIGHTING_NAMES`.

    Raises
    ------
    BiodynError
        With field ``--weighting`` and the names to choose from.

    Examples
    --------
    >>> check_weighting("Wk") is None
    True
    """
    from biodyn_ctrl.exposure.weightings import WEIGHTING_NAMES

    if name not in WEIGHTING_NAMES:
        raise BiodynError("--weighting", name, f"unknown weighting; choose one of {', '.join(WEIGHTING_NAMES)}")


def k_option(*, hint: str | None = None) -> Option:
    """``--k FACTOR``: the axis multiplying factor of ISO 2631-1 (default 1), see :func:`check_k`.

    Parameters
    ----------
    hint : str, optional
        Shown in brackets in ``--help``, e.g. ``"1.4 for seated x, y"``.

    Examples
    --------
    >>> import argparse
    >>> from biodyn_ctrl.cli.options import add_options
    >>> parser = argparse.ArgumentParser()
    >>> add_options(parser, [k_option()])
    >>> parser.parse_args([]).k, parser.parse_args(["--k", "1.4"]).k
    (1.0, 1.4)
    """
    note = f" ({hint})" if hint else ""
    return Option(
        "--k",
        f"axis multiplying factor for A(8) and health{note}; default: 1",
        type=float,
        default=1.0,
        metavar="FACTOR",
        fields=("k",),
    )
