"""The report: which body for what, the calibrated bodies over their data, then thesis Chapter 7 reproduced and corrected.

``index.md`` opens with which model to use for what (the calibrated standing and seated bodies to
design with, the thesis body as the reproduction it is; numbers from the tables below) and the
calibrated bodies over their measured curves (:mod:`biodyn_ctrl.reproduction.calibrated_comparison`),
then every table and figure of thesis Chapter 7, ours beside the thesis's. :func:`build_report` computes, for the subject's model (default the 50th-percentile preset,
:func:`~biodyn_ctrl.body.standing.standing_model`) and for the published model
(:func:`~biodyn_ctrl.body.standing.thesis_model`), and writes into one directory:

* Table 7.1 -- natural frequencies (undamped, damped, damping ratio per mode);
* Tables 7.2/7.3 -- displacement amplitudes of the ten segment columns for 100 N on each
  foot and on each hand, CSV and Markdown, thesis values (converted to mm) beside ours;
* Figs. 7.1-7.10 -- one figure per segment, both load cases, on a fine frequency grid, with
  the published model dashed and the thesis's tabulated points as markers; a Bode overview;
* Table 7.4 -- half-power damping at the fundamental of every segment's response, beside the
  thesis and the modal damping ratio;
* Table 7.5 and Fig. 7.12 -- whole-body r.m.s. over segments (eq. 7.2) of the acceleration,
  and the velocity reading that reproduces the thesis, with the thesis's internal check;
* section 7.6 -- the BS 6841 action-level chart with the model's curves, and which exposure
  durations exceed the action level;
* how the models compare with measurements -- the computed, published and calibrated models
  (and the seated DRI spine model) over what published studies state
  (:mod:`biodyn_ctrl.reproduction.measured_comparison`);
* ``index.md`` linking all of it.

The computing lives in :mod:`biodyn_ctrl.reproduction.response_tables`, :mod:`biodyn_ctrl.reproduction.damping_tables`
and :mod:`biodyn_ctrl.reproduction.whole_body`, the drawing in :mod:`biodyn_ctrl.plots.chapter7_figures`;
this module only assembles and writes. The command ``biodyn-ctrl report`` calls
:func:`build_report`. Frequencies in Hz; SI units inside; tables state their units.
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.reproduction.calibrated_comparison import model_choice_lines
from biodyn_ctrl.reproduction.damping_tables import (
    TABLE_7_4_SEGMENTS,
    damping_comparison,
    damping_table,
    fundamental_mode,
)
from biodyn_ctrl.reproduction.index_page import write_index
from biodyn_ctrl.reproduction.markdown import markdown_table
from biodyn_ctrl.reproduction.response_tables import (
    FIGURE_NUMBERS,
    LOAD_CASES,
    SEGMENT_COLUMNS,
    natural_frequency_table,
    response_comparison,
    response_table,
    thesis_response_table,
)
from biodyn_ctrl.reproduction.whole_body import (
    comfort_exceedance,
    comfort_table,
    table_7_5_consistency,
    thesis_table_7_5,
    whole_body_curves,
    whole_body_table,
)
from biodyn_ctrl.validation import MAX_FREQUENCIES, frequency_count

__all__ = [
    "REPORT_STEPS",
    "build_report",
    # re-exported computing functions (defined in the report_* modules)
    "LOAD_CASES",
    "TABLE_7_4_SEGMENTS",
    "whole_body_curves",
    "thesis_table_7_5",
    "table_7_5_consistency",
    "damping_table",
    "comfort_table",
]

#: Step in Hz of the scan that finds the half-power points of Table 7.4.
SCAN_STEP_HZ = 0.005

#: The steps :func:`build_report` announces, in order.
REPORT_STEPS = (
    "models (computed and published)",
    "natural frequencies (Table 7.1)",
    "frequency responses (F_feet, Table 7.2)",
    "frequency responses (F_hands, Table 7.3)",
    "figures 7.1-7.10 and Bode overview",
    "half-power damping (Table 7.4)",
    "whole-body acceleration (Table 7.5, Fig. 7.12)",
    "comfort (BS 6841 action level, section 7.6)",
    "comparison with measurements",
    "index.md",
)

#: The two models of the report: key -> words.
MODEL_KEYS = {"computed": "computed model", "published": "published model"}

_FORMATS = ("png", "svg", "pdf")


def _reporter(progress):
    if progress is True:
        return lambda line: print(line, file=sys.stderr, flush=True)
    if progress is False or progress is None:
        return lambda line: None
    if callable(progress):
        return progress
    raise BiodynError("progress", progress, "must be True (lines on stderr), False or a callable taking one str")


def _model_for(subject):
    from biodyn_ctrl.body.standing import standing_model

    if subject is None:
        return standing_model()
    if isinstance(subject, str | Path):
        from biodyn_ctrl.body.anthropometry import Subject

        return standing_model(Subject.from_file(subject))
    return standing_model(subject)


class _Writer:
    """Writes the report's files and remembers them, by name relative to the output directory."""

    def __init__(self, out: Path):
        self.out = out
        self.files: dict[str, Path] = {}

    def table(self, name: str, table: pd.DataFrame, *, markdown: bool = True, digits: int = 4, index: bool = True):
        path = self.out / f"{name}.csv"
        table.to_csv(path, index=index)
        self.files[path.name] = path
        if markdown:
            md = self.out / f"{name}.md"
            md.write_text(markdown_table(table, digits=digits, index=index), encoding="utf-8")
            self.files[md.name] = md

    def figure(self, name: str, draw) -> Path:
        path = self.out / name
        draw(path)
        self.files[name] = path
        return path


def build_report(
    out_dir,
    subject=None,
    *,
    fmin_hz: float = 0.0,
    fmax_hz: float = 40.0,
    step_hz: float | None = None,
    figure_format: str = "png",
    progress=True,
    curve_step_hz: float = 0.02,
) -> dict[str, Path]:
    """Compute and write the complete Chapter 7 report for a subject's model and the published model.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        Output directory, created if missing (figures go to ``out_dir/figures``).
    subject : Subject, str or pathlib.Path, optional
        The subject (or a YAML/JSON subject file) of the computed model; default the
        50th-percentile US male preset.
    fmin_hz, fmax_hz, step_hz : float, optional
        The coarse grid of the tables in Hz; default the thesis's 0-40 Hz in 2 Hz steps (a
        range that is not a whole number of 2 Hz steps gets the finer step that fits, as
        :func:`~biodyn_ctrl.frequency_grid` gives it; ``fmax_hz > fmin_hz``). The
        figures and the comfort view use a fine grid (steps of at most ``curve_step_hz``,
        refined near light modes) over the same range.
    figure_format : {"png", "svg", "pdf"}, optional
        Format of the figures; default PNG.
    progress : bool or callable, optional
        True (default): one line per step on stderr (``"[3/10] frequency responses ..."``);
        False: silent; a callable receives each line instead.
    curve_step_hz : float, optional
        Largest uniform step of the fine grid in Hz (the span in equal steps no wider);
        default 0.02.

    Returns
    -------
    dict of str to pathlib.Path
        Every file written, keyed by its path relative to ``out_dir`` (``"index.md"``,
        ``"table_7_2_feet_computed.csv"``, ``"figures/fig_7_01_head.png"`` ...).

    Raises
    ------
    BiodynError
        For a bad grid (negative or zero step, ``fmax_hz <= fmin_hz``, a step that does not
        divide the span, a grid of more than :data:`~biodyn_ctrl.validation.MAX_FREQUENCIES`
        frequencies: the half-power scan steps :data:`SCAN_STEP_HZ`, so ``fmax_hz - fmin_hz``
        stays under 100 Hz), an unknown format or a bad subject; checked before any computing.
    OSError
        If ``out_dir`` cannot be created or written.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:                      # doctest: +SKIP
    ...     files = build_report(tmp, progress=False)
    ...     "index.md" in files and "figures/fig_7_12_whole_body.png" in files
    True
    """
    started = time.perf_counter()
    say = _reporter(progress)
    coarse = frequency_grid(fmin_hz, fmax_hz, step_hz)  # without a step, the one that fits (2 Hz where it does)
    if coarse.size < 2:
        raise BiodynError("fmax", fmax_hz, f"must be above fmin = {fmin_hz} Hz")
    if figure_format not in _FORMATS:
        raise BiodynError("format", figure_format, f"must be one of {', '.join(_FORMATS)}")
    if not (np.isfinite(curve_step_hz) and curve_step_hz > 0):
        raise BiodynError("curve_step_hz", curve_step_hz, "must be a positive step in Hz, e.g. 0.02")
    span = float(coarse[-1] - coarse[0])  # the fine grids, refused now if too long, not after a minute
    frequency_count(
        "fmax_hz",
        fmax_hz,
        span / SCAN_STEP_HZ + 1,
        fix=f"the half-power scan steps {SCAN_STEP_HZ} Hz, so fmax_hz - fmin_hz must be under "
        f"{MAX_FREQUENCIES * SCAN_STEP_HZ:g} Hz",
    )
    frequency_count(
        "curve_step_hz", curve_step_hz, span / curve_step_hz + 1, fix="use a larger curve_step_hz or a lower fmax_hz"
    )
    out = Path(out_dir)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    probe = out / ".write_test"
    probe.write_text("", encoding="utf-8")  # fail now, not after a minute, if the directory is read-only
    probe.unlink()
    write = _Writer(out)
    step = iter(range(1, len(REPORT_STEPS) + 1))

    def announce(i_text):
        say(f"[{next(step)}/{len(REPORT_STEPS)}] {i_text}...")

    from biodyn_ctrl.body.standing import thesis_model

    announce(REPORT_STEPS[0])
    models = {"computed": _model_for(subject), "published": thesis_model()}
    curve_points = math.ceil(span / curve_step_hz) + 1  # equal steps of at most curve_step_hz
    fine = {
        key: frequency_grid(coarse[0], coarse[-1], points=curve_points, spacing="linear", resolve=m)
        for key, m in models.items()
    }

    announce(REPORT_STEPS[1])
    modes = {key: natural_frequency_table(m) for key, m in models.items()}
    for key, table in modes.items():
        write.table(f"table_7_1_{key}", table)

    responses, curves = {}, {}
    for number, (case, input_name) in zip((2, 3), LOAD_CASES.items()):
        announce(REPORT_STEPS[number])
        for key, m in models.items():
            ours = response_table(m, input_name, coarse)
            responses[key, case] = response_comparison(ours, case)
            write.table(f"table_7_{number}_{case}_{key}", responses[key, case])
            curves[key, case] = response_table(m, input_name, fine[key])

    announce(REPORT_STEPS[4])
    figures = _segment_figures(write, curves, figure_format)
    from biodyn_ctrl.plots.chapter7_figures import bode_overview

    for key, m in models.items():
        write.figure(f"figures/bode_a_head_{key}.{figure_format}", lambda p, m=m, key=key: bode_overview(m, path=p))

    announce(REPORT_STEPS[5])
    scan = np.linspace(
        max(float(coarse[0]), 0.05),
        float(coarse[-1]),
        max(int(round((coarse[-1] - coarse[0]) / SCAN_STEP_HZ)), 200) + 1,
    )
    damping = {key: damping_comparison(m, freqs_hz=scan) for key, m in models.items()}
    for key, table in damping.items():
        write.table(f"table_7_4_damping_{key}", table)
    _half_power_figure(write, curves, figure_format)

    announce(REPORT_STEPS[6])
    whole = {key: whole_body_table(m, coarse) for key, m in models.items()}
    for key, table in whole.items():
        write.table(f"table_7_5_whole_body_{key}", table)
    consistency = table_7_5_consistency()
    write.table("table_7_5_consistency", consistency)
    accel_fine = {key: whole_body_curves(m, fine[key], quantity="a") for key, m in models.items()}
    velocity_fine = {key: whole_body_curves(m, fine[key], quantity="v") for key, m in models.items()}
    _whole_body_figure(write, accel_fine, velocity_fine, figure_format)

    announce(REPORT_STEPS[7])
    exceed = {}
    for key in models:
        positive = accel_fine[key].loc[accel_fine[key].index > 0]
        exceed[key] = comfort_exceedance(positive)
        write.table(f"comfort_action_level_{key}", exceed[key], index=False)
    _comfort_figure(write, accel_fine, figure_format)

    announce(REPORT_STEPS[8])
    measured, measured_table = _measured_section(write, models["computed"], figure_format)
    calibrated, calibrated_table = _calibrated_section(write, models["computed"], figure_format)

    announce(REPORT_STEPS[9])
    summary = {
        "grid (Hz)": [float(coarse[0]), float(coarse[-1]), float(coarse[1] - coarse[0])],
        "models": {
            key: {
                "name": m.name,
                "total mass (kg)": float(m.total_mass),
                "fundamental (Hz, zeta)": list(fundamental_mode(m)),
            }
            for key, m in models.items()
        },
        "units": {"frequency": "Hz", "displacement": "mm", "acceleration": "m/s^2", "omega|x|": "mm/s"},
    }
    path = out / "summary.json"
    path.write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n", encoding="utf-8")
    write.files[path.name] = path
    write_index(
        out,
        write.files,
        models=models,
        modes=modes,
        responses=responses,
        damping=damping,
        whole=whole,
        consistency=consistency,
        exceed=exceed,
        figures=figures,
        coarse=coarse,
        fine=fine,
        seconds=time.perf_counter() - started,
        measured=measured,
        calibrated=calibrated,
        choice=model_choice_lines(calibrated_table, measured_table),
    )
    write.files["index.md"] = out / "index.md"
    return dict(write.files)


def _segment_figures(write: _Writer, curves: dict, fmt: str) -> dict[str, str]:
    """Figs. 7.1-7.10: computed model solid, published model dashed, thesis table as markers."""
    from biodyn_ctrl.plots.chapter7_figures import segment_figure

    names = {}
    for label, _dof, kind, words in SEGMENT_COLUMNS:  # ten figures
        column = f"{label} {words} (mm)"
        number = FIGURE_NUMBERS[kind]
        ours = {case: (curves["computed", case].index, curves["computed", case][column]) for case in LOAD_CASES}
        published = {case: (curves["published", case].index, curves["published", case][column]) for case in LOAD_CASES}
        points = {case: (thesis_response_table(case).index, thesis_response_table(case)[column]) for case in LOAD_CASES}
        name = f"figures/fig_7_{number:02d}_{kind}.{fmt}"
        title = f"Fig. 7.{number}: {words} ({label}), 100 N on each foot / each hand"
        write.figure(
            name,
            lambda p, o=ours, r=published, t=points, title=title, words=words: segment_figure(
                title, f"{words} displacement amplitude (mm)", o, reference=r, points=t, path=p
            ),
        )
        names[kind] = name
    return names


def _half_power_figure(write: _Writer, curves: dict, fmt: str) -> None:
    """Fig. 7.11: the half-power construction on the first head response that has a clear fundamental.

    Tried in order: the published model at the feet (a broad, well-resolved peak), then at the
    hands, then the computed model. On a range without a resolvable peak the figure is left
    out and the index says so.
    """
    from biodyn_ctrl.dynamics.frequency_domain.half_power import half_power_damping
    from biodyn_ctrl.plots.chapter7_figures import half_power_figure

    for key, case in (("published", "feet"), ("published", "hands"), ("computed", "feet"), ("computed", "hands")):
        head = curves[key, case]["X1 head (mm)"]
        f, a = head.index.to_numpy(), head.to_numpy()
        try:
            result = half_power_damping(f, a, peak="first", refine_peak=True)
        except BiodynError:
            continue
        title = f"Fig. 7.11: head of the {key} model, 100 N on each {'foot' if case == 'feet' else 'hand'}"
        write.figure(
            f"figures/fig_7_11_half_power.{fmt}",
            lambda p, f=f, a=a, result=result, title=title: half_power_figure(
                f, a, result, title=title, ylabel="head displacement amplitude (mm)", path=p
            ),
        )
        return


def _whole_body_figure(write: _Writer, accel: dict, velocity: dict, fmt: str) -> None:
    from biodyn_ctrl.plots.chapter7_figures import whole_body_figure

    printed = thesis_table_7_5()
    a = {f"{MODEL_KEYS[key]}: {case}": (t.index, t[case]) for key, t in accel.items() for case in LOAD_CASES}
    v = {f"{MODEL_KEYS[key]}: {case}": (t.index, 1e3 * t[case]) for key, t in velocity.items() for case in LOAD_CASES}
    thesis = {f"thesis Table 7.5: {case}": (printed.index, printed[case]) for case in LOAD_CASES}
    write.figure(
        f"figures/fig_7_12_whole_body.{fmt}", lambda p: whole_body_figure(a, v, thesis_velocity=thesis, path=p)
    )


def _comfort_figure(write: _Writer, accel: dict, fmt: str) -> None:
    from biodyn_ctrl.plots.comfort_chart import plot_comfort_chart

    chart = {}
    for key, table in accel.items():
        shown = table.loc[table.index > 0]
        for case in LOAD_CASES:
            chart[f"{MODEL_KEYS[key]}, 100 N at the {case}"] = (  # r.m.s.: the amplitude / √2
                shown.index.to_numpy(),
                shown[case].to_numpy() / np.sqrt(2.0),
            )
    write.figure(f"figures/comfort_chart.{fmt}", lambda p: plot_comfort_chart(chart, path=p, marker=None))


def _measured_section(write: _Writer, computed, fmt: str) -> tuple[list[str], pd.DataFrame]:
    """The models over what published studies state: the index's section and the table (written, with the figure)."""
    from biodyn_ctrl.plots.comparison_plots import plot_measured_comparison
    from biodyn_ctrl.reproduction.measured_comparison import (
        comparison_curves,
        comparison_lines,
        comparison_models,
        comparison_table,
        curve_labels,
        stated_values,
    )

    models = comparison_models(computed.subject)
    curves = comparison_curves(models)
    table = comparison_table(models, curves)
    write.table("measured_comparison", table, index=False)
    name = f"figures/measured_comparison.{fmt}"
    write.figure(name, lambda p: plot_measured_comparison(curves, stated_values(), labels=curve_labels(table), path=p))
    files = " · ".join(f"[{n}]({n})" for n in ("measured_comparison.csv", "measured_comparison.md"))
    return comparison_lines(table, name, files), table


def _calibrated_section(write: _Writer, computed, fmt: str) -> tuple[list[str], pd.DataFrame]:
    """The two calibrated bodies over their measured curves: the index's section and the table (written, with the figure)."""
    from biodyn_ctrl.plots.comparison_plots import plot_calibrated_comparison
    from biodyn_ctrl.reproduction.calibrated_comparison import (
        calibrated_bodies,
        calibrated_curves,
        calibrated_lines,
        calibrated_table,
        stated_checks,
    )

    bodies = calibrated_bodies(computed.subject)
    table = calibrated_table(bodies)
    write.table("calibrated_comparison", table, index=False)
    name = f"figures/calibrated_comparison.{fmt}"
    write.figure(name, lambda p: plot_calibrated_comparison(calibrated_curves(bodies), stated_checks(), path=p))
    files = " · ".join(f"[{n}]({n})" for n in ("calibrated_comparison.csv", "calibrated_comparison.md"))
    return calibrated_lines(table, name, files), table
