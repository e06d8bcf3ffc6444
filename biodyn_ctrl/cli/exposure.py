"""``biodyn-ctrl exposure``: judge measured vibration as ISO 2631-1, ISO 5349-1 and Directive 2002/44/EC do.

One path for every record: each task's axes -- all of them, or with ``--weighting`` the one
channel of ``--column`` -- are evaluated by :func:`biodyn_ctrl.exposure.axes.evaluate_axes`
(the one-channel mode overrides that axis's weighting and ``k``), several tasks are combined by
:func:`biodyn_ctrl.exposure.daily.daily_exposure`, and the verdicts, the JSON keys and the
report are the same in both modes. The tasks and durations are checked before any file is
read (:mod:`biodyn_ctrl.cli.exposure_tasks`).
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from pathlib import Path

from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.common import write_json, write_text
from biodyn_ctrl.cli.exposure_tasks import (
    DURATION_LIKE,
    TaskSpec,
    check_k,
    check_weighting,
    parse_task,
    parse_tasks,
    task_axes,
)
from biodyn_ctrl.cli.options import Option, json_option, out_option
from biodyn_ctrl.errors import BiodynError, InputFileError

__all__ = ["COMMAND", "OPTIONS", "run", "parse_task", "metric_lines"]

EXAMPLES = """  biodyn-ctrl exposure seat.csv --duration 4h
        every axis of a tri-axial seat record, seated health (ISO 2631-1, Directive 2002/44/EC)
  biodyn-ctrl exposure field.csv:2h road.csv:30min --json
        a day of two tasks: partial exposures, A(8), daily VDV, time to the action and limit values
  biodyn-ctrl exposure seat.csv:4h --purpose comfort --report report/
        comfort (vector sum a_v, ISO 2631-1 Annex C) and an HTML exposure report with figures
  biodyn-ctrl exposure floor.parquet:8h --posture standing --axes x=AccX,y=AccY,z=AccZ
  biodyn-ctrl exposure cab.csv:6h logger.csv:2h:x=ch1,y=ch2,z=ch3 --unit g
        a map of axes for one task whose file names its columns otherwise (--unit: columns without one)
  biodyn-ctrl exposure raw.txt:8h --fs 1000 --unit m/s^2 --axes x=ch1,y=ch2,z=ch3
        a file without a header row: columns ch1, ch2, ... in --unit, sampled at --fs
  biodyn-ctrl exposure meter.wav:1h --calibration '98.1 m/s^2 per full scale' --axes x=ch1,y=ch2,z=ch3
  biodyn-ctrl exposure grinder.uff:30min --posture hand-arm
        hand-arm a_hv, A(8) and the ISO 5349-1 Annex C years to 10 % finger blanching
  biodyn-ctrl exposure seat.csv --weighting Wk --column a_z --duration 2.5h
        one channel as one axis of the same evaluation, with the weighting (and --k) of your choice

FILE is a CSV (also .csv.gz), Parquet, HDF5, WAV or UFF (type 58) record; FILE:T gives its daily
duration (8h, 30min, 90s, 2.5h; more than 0 and at most 24 h, and at most 24 h in all), --duration T
the duration of a single FILE; FILE:T:AXIS=COLUMN,... maps that file's columns to axes. Column
labels carry their units: 'a_z (m/s^2)', 'a_z [g]', 'a_z_g' (or --unit for those without one); a
time column 'time (s)', 't [s]', 'time_s' or 't' (seconds), or --fs for files without one. Columns
a_x, a_y, a_z (or x, y, z; ax, ay, az; back_x, feet_z, rx, ...) are the axes; --axes maps other
names. The mean of each axis (gravity left in, an offset) is removed and reported: ISO 2631-1
evaluates the oscillation."""

#: The read_signal fields as the options a user types.
_OPTIONS = {"fs": "--fs", "calibration": "--calibration", "unit": "--unit"}


#: The options of ``biodyn-ctrl exposure``, in the order ``--help`` lists them.
OPTIONS = (
    Option(
        "files",
        "measured record(s), each optionally with its daily duration and an axis map, e.g. "
        "seat.csv:2h or log.csv:2h:x=ch1,y=ch2,z=ch3",
        metavar="FILE[:T]",
        nargs="+",
    ),
    Option("--duration", "daily duration of a single FILE, e.g. 8h, 30min, 90s, 2.5h", metavar="T"),
    Option(
        "--posture",
        "seated (seat surface), standing (floor) or hand-arm (ISO 5349-1); default: seated "
        "(hand-arm with --weighting Wh)",
        choices=("seated", "standing", "hand-arm"),
    ),
    Option(
        "--purpose",
        "which ISO 2631-1 weightings, k factors and verdicts; default: health",
        default="health",
        choices=("health", "comfort", "perception"),
    ),
    Option(
        "--axes",
        "map columns to axes, e.g. x=a_x,y=a_y,z=a_z (default: columns named a_x, x, ax, ...)",
        metavar="AXIS=COLUMN,...",
    ),
    Option("--fs", "sample rate for files without a time column", type=float, metavar="HZ"),
    Option(
        "--unit",
        "unit of the columns whose labels carry none (and of a file without a header), e.g. m/s^2, g",
        metavar="UNIT",
    ),
    Option(
        "--calibration",
        "WAV only: value of one count or of full scale, e.g. '0.001 m/s^2', '98.1 m/s^2 per full scale'",
        metavar="VALUE",
    ),
    Option("--report", "write an HTML exposure report with figures to DIR", type=Path, metavar="DIR"),
    Option(
        "--weighting",
        "single-channel mode: this weighting (Wb, Wc, Wd, We, Wf, Wh, Wj, Wk, Wm) on --column, "
        "evaluated as that column's axis",
        metavar="W",
    ),
    Option(
        "--column",
        "single-channel mode: the signal column (name without unit; a_z, az, z give the axis)",
        metavar="NAME",
    ),
    Option(
        "--k",
        "single-channel mode: the axis multiplying factor (default: the standard's for the axis, 1.4 for seated x, y)",
        type=float,
        metavar="FACTOR",
    ),
    json_option("print JSON (SI units) instead of text"),
    out_option("write the output to FILE instead of stdout"),
)


@dataclass(frozen=True)
class _Evaluated:
    """One task evaluated: what was typed, the record, which column is which axis, the evaluation."""

    task: TaskSpec
    signal: object
    columns: dict
    left_out: list
    evaluation: object


def _posture(options) -> str:
    """The posture: as given, else hand-arm for --weighting Wh, else seated; Wh only on the hand."""
    hand_weighting = options.weighting == "Wh"
    posture = options.posture or ("hand-arm" if hand_weighting else "seated")
    if options.weighting is not None and hand_weighting != (posture == "hand-arm"):
        if hand_weighting:
            raise BiodynError(
                "--weighting",
                "Wh",
                f"is the hand-arm weighting (ISO 5349-1); it does not judge a "
                f"{posture} body: give --posture hand-arm or leave --posture out",
            )
        raise BiodynError(
            "--weighting", options.weighting, "the hand-arm posture weights every axis with Wh (ISO 5349-1)"
        )
    return posture


def _check_options(options) -> str:
    """Refuse options that contradict each other, before anything is read; return the posture."""
    if options.weighting is None:
        for flag, value in (("--column", options.column), ("--k", options.k)):
            if value is not None:
                raise BiodynError(
                    flag,
                    value,
                    "only with --weighting (the single-channel mode); the axes take the "
                    "weightings and k factors of ISO 2631-1 Table 1",
                )
    else:
        check_weighting(options.weighting)
        if options.k is not None:
            check_k(options.k)
    if options.fs is not None:
        from biodyn_ctrl.validation import sample_rate

        try:
            sample_rate(options.fs)
        except BiodynError as exc:
            raise BiodynError("--fs", options.fs, exc.reason) from None
    if options.report is not None:
        _check_report(options.report)
    if options.unit is not None:
        from biodyn_ctrl.signals import UNITS

        if options.unit not in UNITS:
            raise BiodynError("--unit", options.unit, f"unknown unit; use one of {', '.join(sorted(set(UNITS)))}")
    from biodyn_ctrl.exposure.axes import axis_specs

    posture = _posture(options)
    try:
        axis_specs(posture, options.purpose)
    except BiodynError as exc:
        raise BiodynError("--purpose", options.purpose, exc.reason) from None
    return posture


def _check_report(directory: Path) -> None:
    """Refuse a --report that cannot become a directory, before the records are read."""
    existing = directory
    while not existing.exists() and existing.parent != existing:
        existing = existing.parent
    if existing == directory and not directory.is_dir():
        raise BiodynError("--report", str(directory), "is a file; give a directory for the report")
    if not existing.is_dir() or not os.access(existing, os.W_OK):
        raise BiodynError("--report", str(directory), f"cannot be created: {existing} is not a writable directory")


def _read(task: TaskSpec, options):
    from biodyn_ctrl.exposure.records.signal_files import read_signal

    try:
        return read_signal(task.path, fs=options.fs, calibration=options.calibration, unit=options.unit)
    except InputFileError as exc:
        if exc.field in _OPTIONS:
            raise InputFileError(exc.path, _OPTIONS[exc.field], exc.value, exc.reason) from None
        raise


def _overrides(
    options, posture: str, axis: str, column: str, option: str, where: str
) -> tuple[dict | None, dict | None]:
    """The single-channel mode's weighting and k as overrides of the standard's for ``axis``."""
    from biodyn_ctrl.exposure.axes import axis_specs

    specs = axis_specs(posture, options.purpose)
    if axis not in specs:
        raise InputFileError(
            where,
            option,
            column,
            f"is axis {axis}, which {posture} {options.purpose} does not define "
            f"(its axes are {', '.join(specs)}); choose the --posture and "
            f"--purpose that judge it",
        )
    spec = specs[axis]
    weightings = None if options.weighting == spec.weighting else {axis: options.weighting}
    k = None if options.k is None or options.k == spec.k else {axis: options.k}
    return weightings, k


def _evaluate(task: TaskSpec, signal, options, posture: str, default_map) -> _Evaluated:
    from biodyn_ctrl.exposure.axes import evaluate_axes

    columns, left_out = task_axes(signal, task, default_map, weighting=options.weighting, column=options.column)
    weightings = k = None
    if options.weighting is not None:
        option = "FILE:T:AXIS=COLUMN" if task.axes is not None else "--axes" if default_map is not None else "--column"
        ((axis, column),) = columns.items()
        weightings, k = _overrides(options, posture, axis, column, option, str(task.path))
    axes = {axis: signal.column(column) for axis, column in columns.items()}
    try:
        evaluation = evaluate_axes(
            axes,
            signal.fs,
            posture=posture,
            purpose=options.purpose,
            weightings=weightings,
            k=k,
            daily_duration=task.duration,
            source=str(task.path),
        )
    except BiodynError as exc:
        value = f"{signal.fs:.6g} Hz" if exc.field == "fs" else exc.value
        raise InputFileError(task.path, exc.field, value, exc.reason) from None
    return _Evaluated(task, signal, columns, left_out, evaluation)


def run(options) -> int:
    """Evaluate the file(s); print text or JSON, optionally write the report. Returns 0."""
    from biodyn_ctrl.exposure.records.axis_columns import parse_axis_map

    posture = _check_options(options)
    tasks = parse_tasks(options.files, options.duration)
    default_map = parse_axis_map(options.axes, "--axes")
    signals = [_read(task, options) for task in tasks]  # every file read (or refused) before the evaluation
    from biodyn_ctrl.exposure.daily import daily_exposure  # the filters (scipy.signal) only for a good record

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the notes of each evaluation say what was done
        results = [
            _evaluate(task, signal, options, posture, default_map) for task, signal in zip(tasks, signals, strict=True)
        ]
    several = len(results) > 1
    day = None
    if several:
        try:
            day = daily_exposure([(r.evaluation, r.task.duration, r.task.path.name) for r in results])
        except BiodynError as exc:
            raise BiodynError(exc.field.replace("tasks", "FILE"), exc.value, exc.reason) from None
    page = None
    if options.report is not None:
        from biodyn_ctrl.plots.exposure_report import write_exposure_report

        page = write_exposure_report(options.report, [(r.signal, r.evaluation, r.columns) for r in results], day)
    if options.json:
        tasks_json = [
            {
                "file": str(r.task.path),
                **r.evaluation.as_dict(),
                "columns": dict(r.columns),
                "not_evaluated": r.left_out,
            }
            for r in results
        ]
        out = (
            tasks_json[0]
            if not several
            else {
                "tasks": tasks_json,
                "daily": day.as_dict(),
                "a8": day.a8,
                "daily_vdv": day.daily_vdv,
                "verdicts": day.as_dict()["verdicts"],
            }
        )
        if page is not None:
            out["report"] = str(page)
        write_json(out, options.out)
        return 0
    text = _text(results, day)
    if page is not None:
        text += f"wrote the exposure report {page}\n"
    write_text(text, options.out)
    return 0


def _hours(seconds) -> str:
    if seconds is None or seconds != seconds or seconds == float("inf"):
        return "never"
    return f"{seconds / 3600:.3g} h" if seconds >= 3600 else f"{seconds / 60:.3g} min"


def _text(results: list, day) -> str:
    lines = []
    for r in results:
        e, daily, left_out = r.evaluation, r.task.duration, r.left_out
        lines.append(
            f"{r.task.path}: {e.posture} {e.purpose}, fs = {e.fs:g} Hz, {e.duration:g} s measured, "
            f"{_hours(daily)} a day"
        )
        lines.append("  columns: " + ", ".join(f"{axis} = {column}" for axis, column in r.columns.items()))
        lines.append(
            f"  {'axis':7s}{'W':4s}{'k':>6s}{'a_w':>9s}{'k a_w':>9s}{'MTVV':>9s}{'VDV':>9s}{'crest':>7s}  basic method"
        )
        for name, r in e.axes.items():
            m = r.metrics
            basic = "sufficient" if m.basic.sufficient else "not sufficient: " + "; ".join(m.basic.reasons)
            lines.append(
                f"  {name:7s}{r.spec.weighting:4s}{r.spec.k:6.3g}{m.a_w:9.4g}{r.k_a_w:9.4g}{m.mtvv:9.4g}"
                f"{m.vdv:9.4g}{m.crest_factor:7.3g}  {basic}{'' if r.spec.assessed else ' (reported, not judged)'}"
            )
        unit = "m/s^2 (a_hv)" if e.kind == "hand-arm" else "m/s^2"
        lines.append(f"  a_v = {e.a_v:.4g} {unit} (vector sum, k applied); dominant axis {e.dominant}")
        d = e.directive
        if d is not None:
            lines.append(
                f"  Directive 2002/44/EC, {_hours(daily)} a day: A(8) = {d.a8:.4g} m/s^2 (axis {d.a8_axis}): "
                f"{d.a8_verdict.verdict} ({d.a8_verdict.action_value:g} / {d.a8_verdict.limit_value:g})"
            )
            if d.daily_vdv is not None:
                lines.append(
                    f"    daily VDV = {d.daily_vdv:.4g} m/s^1.75 (axis {d.vdv_axis}): {d.vdv_verdict.verdict} "
                    f"({d.vdv_verdict.action_value:g} / {d.vdv_verdict.limit_value:g})"
                )
            lines.append(
                f"    this record reaches the action value after {_hours(d.time_to_action)}, "
                f"the limit value after {_hours(d.time_to_limit)} a day"
            )
        if e.health is not None and day is None:
            lines += _health_lines(e.health)
        for label, value in (
            ("comfort (ISO 2631-1 C.2.3)", e.comfort),
            ("perception", e.perception),
            ("BS 6841", e.bs6841),
            ("years to 10 % finger blanching (ISO 5349-1 C)", e.years_to_blanching),
        ):
            if value is not None:
                text = (
                    " / ".join(value)
                    if isinstance(value, tuple)
                    else f"{value:.3g}"
                    if isinstance(value, float)
                    else value
                )
                lines.append(f"  {label}: {text}")
        for note in e.notes:
            lines.append(f"  note: {note}")
        if left_out:
            lines.append(f"  not evaluated (not mapped to an axis): {', '.join(left_out)}")
    if day is not None:
        lines.append(f"day of {len(day.tasks)} tasks, {_hours(day.total_duration)}:")
        for t in day.tasks:
            lines.append(
                f"  {t.name}: {_hours(t.duration)}, {t.magnitude:.4g} m/s^2 on {t.axis}, partial A(8) = "
                f"{t.partial_a8:.4g} m/s^2; alone it reaches the action value after {_hours(t.time_to_action)}, "
                f"the limit value after {_hours(t.time_to_limit)}"
            )
        axes = ", ".join(f"{axis} {value:.4g}" for axis, value in day.a8_axes.items())
        lines.append(
            f"  A(8) per axis: {axes} m/s^2 -> A(8) = {day.a8:.4g} m/s^2 ({day.a8_axis}): {day.a8_verdict.verdict}"
        )
        if day.daily_vdv is not None:
            lines.append(f"  daily VDV = {day.daily_vdv:.4g} m/s^1.75 ({day.vdv_axis}): {day.vdv_verdict.verdict}")
        if day.health is not None:
            lines += _health_lines(day.health)
        if day.bs6841 is not None:
            lines.append(f"  BS 6841: {day.bs6841}")
        if day.years_to_blanching is not None:
            lines.append(f"  years to 10 % finger blanching (ISO 5349-1 C): {day.years_to_blanching:.3g}")
    return "\n".join(lines) + "\n"


def _health_lines(h) -> list[str]:
    from biodyn_ctrl.exposure.health import ROUTES

    lines = [f"  ISO 2631-1 Annex B health guidance: {h.verdict}"]
    if h.preferred is not None:
        lines.append(f"    rule: {h.explanation}")
        for key, zone in h.routes.items():
            mark = "*" if key == h.preferred else " "
            lines.append(
                f"   {mark} {ROUTES[key]}: {zone.value:.4g} {zone.unit} (zone {zone.lower:.3g}-{zone.upper:.3g}): "
                f"{zone.verdict}"
            )
    for note in h.notes:
        lines.append(f"    note: {note}")
    return lines


def metric_lines(values: dict, units: dict, width: int = 14) -> list[str]:
    """The text lines of one channel's metrics and verdicts (from :func:`~biodyn_ctrl.exposure.assessment.assess`).

    Examples
    --------
    >>> metric_lines({"a_w": 0.51, "mtvv": None, "verdicts": {"eu_a8": "above action value"}}, {"a_w": "m/s^2"}, 5)
    ['  a_w   = 0.51 m/s^2', '  eu_a8: above action value']
    """
    lines = [
        f"  {key:{width}s} = {values[key]:.4g} {units[key]}"
        for key in ("a_w", "mtvv", "vdv", "msdv", "crest_factor", "a8", "daily_vdv")
        if values.get(key) is not None
    ]
    for key, value in values["verdicts"].items():
        lines.append(f"  {key:{width}s}: {' / '.join(value) if isinstance(value, list) else value}")
    return lines


COMMAND = Command(
    "exposure",
    "every axis of measured vibration: a_w, MTVV, VDV, a_v, A(8), daily VDV, verdicts, report",
    EXAMPLES,
    OPTIONS,
    run,
    # '--duration -2h' is a (wrong) duration, not an unknown option: it reaches the check that says so
    number_like=DURATION_LIKE,
)
