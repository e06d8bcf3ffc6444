"""The HTML exposure report of ``biodyn-ctrl exposure --report DIR``: one self-contained page and its PNGs.

:func:`write_exposure_report` writes ``DIR/index.html`` (figures embedded, so the page is
one file to mail) and the figures as PNG files beside it. Its sections, in order:

1. **Summary** -- for the day and each task: A(8) and the daily VDV with their Directive
   2002/44/EC verdicts, the ISO 2631-1 Annex B health guidance with the rule that chose its
   method, BS 6841, the times to the action and limit values, and the notes that qualify
   them (:mod:`biodyn_ctrl.plots.exposure_summary`);
2. **Daily exposure against Directive 2002/44/EC** -- partial and daily A(8), daily VDV,
   action and limit values, the time to reach them, and their chart;
3. **ISO 2631-1 Annex B health guidance** -- every route's verdict and the chart with the
   exposure marked;
4. **BS 6841 comfort** -- the daily VDV against the action level (and the ISO 2631-1
   Annex C reactions for the comfort purpose);
5. **Per-axis results** -- weighting, k, a_w, k a_w, MTVV, VDV, crest factor, the
   running-r.m.s. ratios and the basic-method check;
6. **Time history and running r.m.s.** -- each axis weighted, its 1 s running r.m.s. and
   the maximum (MTVV);
7. **One-third-octave spectra** -- unweighted and weighted band values;
8. **Rules applied and why** -- which clause decided what.

Every figure is numbered and has a caption that says what it shows.
"""

from __future__ import annotations

import base64
import html
import math
import os
from collections.abc import Mapping
from pathlib import Path

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure.criteria import BS6841_ACTION_VDV, EU_LIMITS
from biodyn_ctrl.exposure.health import CAUTION_ZONE_8H, CAUTION_ZONE_VDV, ROUTES
from biodyn_ctrl.plots.exposure_summary import hours as _hours
from biodyn_ctrl.plots.exposure_summary import summary_html

__all__ = ["SECTIONS", "write_exposure_report"]

#: The section headings of the page, in order.
SECTIONS = (
    "Summary",
    "Daily exposure against Directive 2002/44/EC",
    "ISO 2631-1 Annex B health guidance",
    "BS 6841 comfort",
    "Per-axis results",
    "Time history and running r.m.s.",
    "One-third-octave spectra",
    "Rules applied and why",
)

_STYLE = """body{font-family:sans-serif;max-width:64em;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:right;
vertical-align:top}th{background:#eee}td.l,th.l{text-align:left}img{max-width:100%}.verdict{font-weight:bold}
.verdict.high{color:#b00}.verdict.mid{color:#a50}.verdict.low{color:#070}table.summary{width:100%}table.summary tr>th:first-child{width:15em}
table.axes td:last-child{text-align:left;min-width:14em}figure{margin:1em 0}figcaption{font-size:.9em;color:#333;max-width:50em}.note{color:#555;font-size:.9em}"""


def _e(text) -> str:
    return html.escape(str(text))


def _g(x, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x:.{digits}g}"


class _Figures:
    """Numbers the figures in the order they appear and writes each as a PNG and an embedded image."""

    def __init__(self, directory: Path):
        self.directory, self.count = directory, 0

    def __call__(self, fig, name: str, caption: str) -> str:
        self.count += 1
        path = self.directory / f"{name}.png"
        fig.savefig(path, dpi=110)
        data = base64.b64encode(path.read_bytes()).decode("ascii")
        return (
            f'<figure id="figure-{self.count}"><img alt="{_e(caption)}" src="data:image/png;base64,{data}">'
            f"<figcaption><b>Figure {self.count}.</b> {_e(caption)} <span class='note'>({_e(path.name)})"
            "</span></figcaption></figure>"
        )


def _table(header: list[str], rows: list[list[str]], css: str = "") -> str:
    head = "".join(f'<th class="{"l" if i == 0 else ""}">{_e(h)}</th>' for i, h in enumerate(header))
    body = "".join(
        "<tr>" + "".join(f'<td class="{"l" if i == 0 else ""}">{c}</td>' for i, c in enumerate(row)) + "</tr>"
        for row in rows
    )
    return f"<table class='{css}'><tr>{head}</tr>{body}</table>" if css else f"<table><tr>{head}</tr>{body}</table>"


def _records(records, day) -> list[tuple[dict, float, object]]:
    """The records checked: each as (axis -> samples, t0, evaluation); a BiodynError names what is wrong."""
    from biodyn_ctrl.exposure.axes import AxesEvaluation
    from biodyn_ctrl.exposure.daily import DailyExposure
    from biodyn_ctrl.exposure.records.axis_columns import axis_columns
    from biodyn_ctrl.signals import Signal

    if isinstance(records, (str, bytes, Mapping)) or not hasattr(records, "__iter__"):
        raise BiodynError("records", type(records).__name__, "give a list of (signal, evaluation) pairs")
    items = list(records)
    if not items:
        raise BiodynError("records", [], "give at least one (signal, evaluation) pair")
    out = []
    for i, item in enumerate(items):
        if not isinstance(item, (tuple, list)) or len(item) not in (2, 3):
            raise BiodynError(
                f"records[{i}]",
                type(item).__name__,
                "each record is (signal, evaluation) or (signal, evaluation, axis -> column)",
            )
        signal, e = item[0], item[1]
        columns = item[2] if len(item) == 3 else None
        if not isinstance(e, AxesEvaluation):
            raise BiodynError(f"records[{i}][1]", type(e).__name__, "must be the result of evaluate_axes()")
        if isinstance(signal, Signal):
            if columns is not None and not isinstance(columns, Mapping):
                raise BiodynError(
                    f"records[{i}][2]", type(columns).__name__, "give the axes' columns as a mapping, e.g. {'z': 'ch3'}"
                )
            try:
                found, _ = axis_columns(list(signal.names), None if columns is None else dict(columns))
            except BiodynError as exc:
                raise BiodynError(f"records[{i}][2]", exc.value, exc.reason) from None
            missing = [axis for axis in e.axes if axis not in found]
            if missing:
                raise BiodynError(
                    f"records[{i}]",
                    missing[0],
                    f"{signal.source} has no column for axis {missing[0]} "
                    f"(columns {', '.join(signal.names)}); give the "
                    f"axes' columns, e.g. {{'{missing[0]}': 'ch1'}}",
                )
            samples, t0 = {axis: signal.column(found[axis]) for axis in e.axes}, signal.t0
        elif isinstance(signal, Mapping):
            missing = [axis for axis in e.axes if axis not in signal]
            if missing:
                raise BiodynError(f"records[{i}][0]", sorted(signal), f"has no samples for axis {missing[0]}")
            samples, t0 = {axis: signal[axis] for axis in e.axes}, 0.0
        else:
            raise BiodynError(
                f"records[{i}][0]",
                type(signal).__name__,
                "must be the record's Signal (read_signal) or its axes, a mapping axis -> samples",
            )
        out.append((samples, t0, e))
    if day is not None:
        if not isinstance(day, DailyExposure):
            raise BiodynError("day", type(day).__name__, "must be the result of daily_exposure() or None")
        if len(day.tasks) != len(out):
            raise BiodynError(
                "day",
                f"{len(day.tasks)} tasks",
                f"the day combines {len(day.tasks)} tasks, the report has {len(out)} records; give the same records",
            )
    return out


def write_exposure_report(directory, records, day=None) -> Path:
    """Write the HTML exposure report of one or several evaluated records.

    Parameters
    ----------
    directory : str or os.PathLike
        Created if needed; receives ``index.html`` and the PNG figures.
    records : sequence
        Per record ``(signal, evaluation)`` or ``(signal, evaluation, columns)``: the record's
        :class:`~biodyn_ctrl.signals.Signal` (for the figures; or its axes, a mapping
        axis -> samples), its evaluation (:func:`biodyn_ctrl.exposure.axes.evaluate_axes`),
        and which column is which axis (``{"z": "ch3"}``; by default the columns named like
        the axes: ``a_x``, ``x``, ``ax``, ...).
    day : DailyExposure, optional
        The combination of the records (:func:`biodyn_ctrl.exposure.daily.daily_exposure`).

    Returns
    -------
    pathlib.Path
        The page, ``directory/index.html``.

    Raises
    ------
    BiodynError
        Naming the argument: a directory that is no path or is a file, no records, a record
        that is not (signal, evaluation), a signal without a column for an evaluated axis,
        a ``day`` that is not the combination of these records.
    """
    if not isinstance(directory, (str, os.PathLike)):
        raise BiodynError("directory", type(directory).__name__, "give the directory for the report (a str or Path)")
    out = Path(directory)
    if out.exists() and not out.is_dir():
        raise BiodynError("directory", str(out), "is a file; give a directory for the report")
    checked = _records(records, day)
    out.mkdir(parents=True, exist_ok=True)
    evaluations = [e for _, _, e in checked]
    first = evaluations[0]
    hand = first.kind == "hand-arm"
    figure = _Figures(out)
    parts = [
        f"<h1>Vibration exposure report</h1><p>{_e(', '.join(Path(e.source).name for e in evaluations))}: "
        f"{_e(first.posture)}, {_e(first.purpose)}. SI units; durations per day.</p>"
    ]
    parts.append(f"<h2>{SECTIONS[0]}</h2>" + summary_html(evaluations, day))
    parts.append(_daily_section(evaluations, day, hand, figure))
    parts.append(_health_section(evaluations, day, hand, figure))
    parts.append(_comfort_section(evaluations, day, hand))
    parts.append(_axes_section(evaluations))
    parts.append(_signal_sections(checked, figure))
    parts.append(_rules_section(evaluations, hand))
    page = out / "index.html"
    page.write_text(
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>Vibration exposure report</title>"
        f"<style>{_STYLE}</style></head><body>{''.join(parts)}</body></html>\n",
        encoding="utf-8",
    )
    return page


def _case_source(e) -> str:
    from biodyn_ctrl.exposure.standard_data import axes_table

    return axes_table()["cases"][e.posture][e.purpose]["source"]


def _axes_section(evaluations) -> str:
    rows = []
    for e in evaluations:
        for axis, r in e.axes.items():
            m = r.metrics
            rows.append(
                [
                    _e(f"{Path(e.source).name} {axis}"),
                    _e(r.spec.weighting),
                    _g(r.spec.k, 3),
                    _g(m.a_w),
                    _g(r.k_a_w),
                    _g(m.mtvv),
                    _g(m.vdv),
                    _g(m.crest_factor, 3),
                    _g(m.basic.mtvv_ratio, 3),
                    _g(m.basic.vdv_ratio, 3),
                    _e("sufficient" if m.basic.sufficient else "not sufficient: " + "; ".join(m.basic.reasons))
                    + ("" if r.spec.assessed else " (reported, not judged)"),
                ]
            )
    return f"<h2>{SECTIONS[4]}</h2>" + _table(
        [
            "record and axis",
            "weighting",
            "k",
            "a_w (m/s²)",
            "k a_w (m/s²)",
            "MTVV (m/s²)",
            "VDV (m/s^1.75)",
            "crest factor",
            "MTVV/a_w",
            "VDV/(a_w T^1/4)",
            "basic method (ISO 2631-1 6.2.1, 6.3.3)",
        ],
        rows,
        "axes",
    )


def _signal_sections(checked, figure: _Figures) -> str:
    from biodyn_ctrl.exposure.metrics import oscillation
    from biodyn_ctrl.exposure.weightings import apply_weighting
    from biodyn_ctrl.plots.exposure_figures import spectra_figure, time_history_figure

    prepared = []
    for i, (samples, t0, e) in enumerate(checked, start=1):
        unweighted = {axis: oscillation(x, axis)[0] for axis, x in samples.items()}
        weightings = {a: r.spec.weighting for a, r in e.axes.items()}
        prepared.append(
            (f"record{i}" if len(checked) > 1 else "record", Path(e.source).name, unweighted, weightings, t0, e)
        )
    times = []  # numbered in the order of the page: every time history, then every spectrum
    for tag, name, unweighted, weightings, t0, e in prepared:
        weighted = {axis: apply_weighting(x, e.fs, weightings[axis]) for axis, x in unweighted.items()}
        listed = ", ".join(f"{a} {w}" for a, w in weightings.items())
        times.append(
            figure(
                time_history_figure(
                    weighted, e.fs, t0=t0, title=f"{name}: weighted acceleration and 1 s running r.m.s."
                ),
                f"{tag}_time_history",
                f"{name}, {e.duration:g} s at {e.fs:g} Hz: each axis's frequency-weighted acceleration ({listed}; grey), "
                "its 1 s running r.m.s. (blue line) and the maximum of that, the MTVV (red dot). The mean of each axis "
                "was removed first.",
            )
        )
    spectra = []
    for tag, name, unweighted, weightings, _t0, e in prepared:
        band = "6.3–1250 Hz" if e.kind == "hand-arm" else "0.5–100 Hz"
        spectra.append(
            figure(
                spectra_figure(
                    unweighted, e.fs, weightings, hand=e.kind == "hand-arm", title=f"{name}: one-third-octave bands"
                ),
                f"{tag}_spectra",
                f"{name}: the r.m.s. acceleration of each axis in one-third-octave bands ({band}), unweighted (grey bars) "
                "and frequency-weighted (blue outlines): which frequencies carry the exposure.",
            )
        )
    return f"<h2>{SECTIONS[5]}</h2>" + "".join(times) + f"<h2>{SECTIONS[6]}</h2>" + "".join(spectra)


def _rules_section(evaluations, hand: bool) -> str:
    rules = []
    for e in evaluations:
        combine = (
            "the highest k a_w (ISO 2631-1 7.2.3), a_v shown beside it"
            if e.combine == "highest"
            else "the vector sum a_v (ISO 2631-1 eq. 10 / ISO 5349-1 eq. 1)"
        )
        rules.append(
            f"{_e(Path(e.source).name)}: {_e(e.posture)} {_e(e.purpose)}; weightings and k of "
            f"{_e(_case_source(e))}; axes combined by {combine}; a_v = {_g(e.a_v)} m/s², dominant axis "
            f"{_e(e.dominant)}."
        )
    directive = (
        "A(8) from a_hv (Annex A.1, ISO 5349-1)"
        if hand
        else "A(8) and the daily VDV from the highest of "
        "1.4 a_wx, 1.4 a_wy, a_wz (Wd, Wd, Wk) per axis over the day (Annex B.1)"
    )
    items = "".join(f"<li>{r}</li>" for r in rules)
    items += (
        "<li>Each axis's mean is removed before weighting: ISO 2631-1 evaluates the oscillation (gravity or an "
        f"offset is not vibration).</li><li>Directive 2002/44/EC: {directive}.</li>"
    )
    if not hand:
        items += (
            "<li>ISO 2631-1 Annex B: the weighted r.m.s. against the eq. B.1 zone "
            f"({CAUTION_ZONE_8H['B.1'][0]:g}–{CAUTION_ZONE_8H['B.1'][1]:g} m/s² at 8 h) when the basic method is "
            "sufficient; when it is not (crest factor above 9, MTVV/a_w above 1.5 or VDV/(a_w T^1/4) above "
            f"1.75 on a judged axis, 6.2.1, 6.3.3), the measured daily VDV against {CAUTION_ZONE_VDV[0]:g}–"
            f"{CAUTION_ZONE_VDV[1]:g} m/s^1.75 (eq. B.2, B.3.2).</li>"
        )
    return f"<h2>{SECTIONS[7]}</h2><ul>{items}</ul>"


def _daily_section(evaluations, day, hand: bool, figure: _Figures) -> str:
    from biodyn_ctrl.plots.exposure_figures import daily_values_figure

    key = "hand_arm_a8" if hand else "whole_body_a8"
    action, limit, _ = EU_LIMITS[key]
    v_action, v_limit, _ = EU_LIMITS["whole_body_vdv"]
    rows, bars, vdv_bars = [], {}, {}
    for e in evaluations:
        d = e.directive
        if d is None:
            continue
        rows.append(
            [
                _e(Path(e.source).name),
                _hours(e.daily_duration),
                _g(d.a8),
                _e(d.a8_axis),
                _g(d.daily_vdv),
                _e(d.vdv_axis or "—"),
                _hours(d.time_to_action),
                _hours(d.time_to_limit),
                *("—" if t is None else _hours(t) for t in (d.time_to_action_vdv, d.time_to_limit_vdv)),
            ]
        )
    text = f"<h2>{SECTIONS[1]}</h2><p>Action and limit values: A(8) {action:g} / {limit:g} m/s²"
    text += "" if hand else f"; VDV {v_action:g} / {v_limit:g} m/s^1.75"
    text += " (Art. 3).</p>"
    text += _table(
        [
            "record",
            "per day",
            "A(8) (m/s²)",
            "axis",
            "daily VDV (m/s^1.75)",
            "axis",
            "to action value",
            "to limit value",
            "to VDV action",
            "to VDV limit",
        ],
        rows,
    )
    if day is not None:
        for t in day.tasks:
            bars[f"{t.name} (partial)"] = t.partial_a8
            if t.partial_vdv is not None:
                vdv_bars[f"{t.name} (partial)"] = t.partial_vdv
        bars["A(8) of the day"] = day.a8
        if day.daily_vdv is not None:
            vdv_bars["VDV of the day"] = day.daily_vdv
        axes = ", ".join(f"{a} {_g(v)}" for a, v in day.a8_axes.items())
        text += f"<p>A(8) per axis over the day: {_e(axes)} m/s².</p>"
        caption = (
            "Each task's partial A(8) and daily VDV contribution for its daily duration (grey) and the values "
            "of the day (blue), against the Directive 2002/44/EC action value (orange dashes) and limit value "
            "(red dashes)."
        )
    else:
        e = evaluations[0]
        if e.directive is not None:
            for axis, (k, a_w, v) in e.directive_axes.items():
                bars[f"{axis}: k A(8)"] = k * a_w * (e.daily_duration / 28800.0) ** 0.5
                if not hand:
                    vdv_bars[f"{axis}: k VDV"] = k * v * (e.daily_duration / e.duration) ** 0.25
            bars["A(8)"] = e.directive.a8
            if e.directive.daily_vdv is not None:
                vdv_bars["daily VDV"] = e.directive.daily_vdv
        caption = (
            f"Each axis's A(8) and daily VDV for {_hours(e.daily_duration)} a day, with the Directive's factors "
            "k (grey), and the Directive's values, the highest of them (blue), against the action value (orange "
            "dashes) and limit value (red dashes)."
        )
    if bars:
        fig = daily_values_figure(bars, action, limit, vdv=vdv_bars or None, vdv_action=v_action, vdv_limit=v_limit)
        text += figure(fig, "daily_values", caption)
    return text


def _health_section(evaluations, day, hand: bool, figure: _Figures) -> str:
    from biodyn_ctrl.plots.exposure_figures import health_chart

    text = f"<h2>{SECTIONS[2]}</h2>"
    judgement = day.health if day is not None else evaluations[0].health
    if hand:
        return text + "<p>Not applicable to hand-transmitted vibration (ISO 2631-1 judges whole-body vibration).</p>"
    if judgement is None:
        return text + f"<p>Not evaluated: the purpose is {_e(evaluations[0].purpose)}; run with --purpose health.</p>"
    text += f"<p class='verdict'>{_e(judgement.verdict)}</p><p>{_e(judgement.explanation)}.</p>"
    rows = [
        [
            _e(ROUTES[k]) + (" <b>(preferred)</b>" if k == judgement.preferred else ""),
            _g(z.value),
            _e(z.unit),
            f"{_g(z.lower, 3)}–{_g(z.upper, 3)}",
            _e(z.verdict),
        ]
        for k, z in judgement.routes.items()
    ]
    if rows:
        text += _table(["route", "value", "unit", "zone", "verdict"], rows)
        caption = (
            f"The ISO 2631-1 Annex B (Figure B.1) health guidance caution zones against the daily exposure "
            f"duration: eq. B.1 (shaded) and eq. B.2 (between the green dashes). Marked at "
            f"{_hours(judgement.duration)}: the governing k a_w (blue dot) and the measured daily VDV (red "
            "diamond), drawn as the r.m.s. whose estimated VDV 1.4 a_w T^1/4 it equals. Below the zone health "
            "effects have not been clearly documented, in it caution is indicated, above it health risks are "
            "likely."
        )
        text += figure(health_chart(judgement), "annex_b_health_chart", caption)
    text += "".join(f"<p class='note'>{_e(n)}</p>" for n in judgement.notes)
    return text


def _comfort_section(evaluations, day, hand: bool) -> str:
    text = f"<h2>{SECTIONS[3]}</h2>"
    if hand:
        return text + "<p>Not applicable to hand-transmitted vibration.</p>"
    e = evaluations[0]
    vdv = day.daily_vdv if day is not None else (e.directive.daily_vdv if e.directive is not None else None)
    verdict = day.bs6841 if day is not None else e.bs6841
    text += (
        f"<p class='verdict'>BS 6841: {_e(verdict)} (the day's highest VDV {_g(vdv)} m/s^1.75 against the action "
        f"level {BS6841_ACTION_VDV:g} m/s^1.75, above which severe discomfort is usual).</p>"
    )
    for e in evaluations:
        if e.comfort is not None:
            text += (
                f"<p>{_e(Path(e.source).name)}: ISO 2631-1 Annex C.2.3 reactions to a_v = {_g(e.a_v)} m/s²: "
                f"{_e(' / '.join(e.comfort))}.</p>"
            )
        if e.perception is not None:
            text += f"<p>{_e(Path(e.source).name)}: {_e(e.perception)}.</p>"
    return text
