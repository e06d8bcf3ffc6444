"""The report's ``index.md``: which body for what and the calibrated bodies first, then every Chapter 7 table beside the thesis's, the figures, and why they differ.

Called by :func:`biodyn_ctrl.reproduction.report.build_report` with the tables it computed; writes text
only. Every number in a column or sentence about *our* results is taken from those tables;
the thesis's values appear only in columns (or sentences) that say "thesis". Links are
relative to the report directory and point only at files of the report.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from biodyn_ctrl.reproduction.markdown import markdown_table
from biodyn_ctrl.reproduction.response_tables import LOAD_CASES, SEGMENT_COLUMNS

__all__ = ["write_index"]

_DOCS = "`docs/reproduction.md` (section *Chapter 7*)"
_CASE_WORDS = {"feet": "100 N on each foot (F_feet, Table 7.2)", "hands": "100 N on each hand (F_hands, Table 7.3)"}


def _md(table: pd.DataFrame, digits: int = 4, index: bool = True) -> str:
    return markdown_table(table, digits=digits, index=index)


def _links(files: dict, *names: str) -> str:
    shown = [f"[{n}]({n})" for n in names if n in files]
    return " · ".join(shown)


def _g(value: float, digits: int = 3) -> str:
    return f"{value:.{digits}g}"


def _key_findings(models, modes, responses, damping, consistency) -> list[str]:
    """Five lines: what reproduces, what does not, and why; every number from the report's own tables."""
    f1_pub = float(modes["published"]["undamped f (Hz)"].iloc[0])
    f1_comp = float(modes["computed"]["undamped f (Hz)"].iloc[0])
    ratios = consistency.loc[consistency.index > 0, ["feet_ratio", "hands_ratio"]]
    dev = (ratios - 1).abs()
    hands_bad = dev["hands_ratio"].idxmax()
    comp = damping["computed"]
    z = comp["feet: damping ratio"].to_numpy(dtype=float)
    modal = float(comp["modal damping ratio (fundamental)"].iloc[0])
    static = responses["published", "feet"]
    static_ratio = float(static.iloc[0]["X1 head ours/thesis"]) if float(static.index[0]) == 0.0 else float("nan")
    medians = {case: _ratio_median(responses["published", case]) for case in LOAD_CASES}
    return [
        "## Thesis Chapter 7: key findings",
        "",
        "1. **Reproduced:** the thesis's Table 7.5 is eq. 7.2 of the *velocity* ω|x| of its own Tables 7.2/7.3 "
        f"(feet within {100 * float(dev['feet_ratio'].max()):.1f} %, hands within "
        f"{100 * float(dev['hands_ratio'].drop(index=hands_bad).max()):.1f} % except at {float(hands_bad):g} Hz): "
        "its unit is mm/s, not the printed mm/s².",
        "2. **Reproduced:** the half-power method (eq. 7.1) recovers the modal damping of the fundamental, "
        f"ζ = {np.nanmin(z):.2g}–{np.nanmax(z):.2g} on every segment of the computed model against its modal "
        f"ζ = {modal:.2g}.",
        f"3. **Not reproduced:** Table 7.1 — the published matrices give f1 = {f1_pub:.3g} Hz, not 13.82 Hz; no "
        "unit or scale slip turns one into the other (unexplained).",
        "4. **Not reproduced:** Tables 7.2/7.3 — even the published model's amplitudes are a median "
        f"{medians['feet']:.2g} (feet) and {medians['hands']:.2g} (hands) times the printed ones, with no single "
        + (
            f"factor; its statics are {static_ratio:.3g} times the printed 0.0061 mm (unexplained)."
            if np.isfinite(static_ratio)
            else "factor (unexplained)."
        ),
        "5. **Why the computed model differs from the published one:** it is about "
        f"{(f1_pub / f1_comp) ** 2:.1f} times softer (f1 = {f1_comp:.3g} Hz against {f1_pub:.3g} Hz) and its "
        f"blood-viscosity dashpots are weak (ζ ≈ {modal:.1g}); and the thesis's comfort reading compares mm/s "
        "with levels in m/s². The detail, section by section, follows.",
        "",
    ]


def _ratio_median(comparison: pd.DataFrame) -> float:
    ratios = comparison[[c for c in comparison.columns if c.endswith("ours/thesis")]].to_numpy(dtype=float)
    return float(np.median(ratios[np.isfinite(ratios) & (ratios > 0)]))


def _modes_section(models, modes, files) -> list[str]:
    comp, pub = modes["computed"], modes["published"]
    table = pd.DataFrame(
        {
            "thesis Table 7.1 (Hz)": comp["thesis f (Hz)"],
            "computed: undamped f (Hz)": comp["undamped f (Hz)"],
            "computed: damped fn (Hz)": comp["damped natural frequency (Hz)"],
            "computed: ζ": comp["damping ratio"],
            "published: undamped f (Hz)": pub["undamped f (Hz)"],
            "published: damped fn (Hz)": pub["damped natural frequency (Hz)"],
            "published: ζ": pub["damping ratio"],
            "published: modal ζ (φᵀCφ/2ω)": pub["modal damping ratio"],
        },
        index=comp.index,
    )
    unmatched = int(pub["damped natural frequency (Hz)"].isna().sum())
    f1_pub, f1_comp = float(pub["undamped f (Hz)"].iloc[0]), float(comp["undamped f (Hz)"].iloc[0])
    ratio = f1_pub / f1_comp
    return [
        "## 7.1 Natural frequencies (Table 7.1)",
        "",
        "Undamped natural frequencies (K φ = ω² M φ, ascending), and the damped pole that belongs to each mode "
        "(paired by the mass-weighted MAC of the mode shapes, ≥ 0.8). An empty damped cell: no oscillatory pole "
        "matches that mode (see the note column of the CSV).",
        "",
        _md(table),
        f"Files: {_links(files, 'table_7_1_computed.csv', 'table_7_1_computed.md', 'table_7_1_published.csv', 'table_7_1_published.md')}",
        "",
        "**Why they differ.**",
        "",
        "* Table 7.1 cannot come from the published matrices: with the masses of Table 4.4 and the springs of "
        f"Table 4.5 the lowest mode is {_g(f1_pub, 4)} Hz, not the printed 13.82 Hz, and the thesis's own "
        "response tables peak at 2 Hz — below its lowest tabulated natural frequency. We found no unit or scale "
        "slip that turns the published matrices into Table 7.1 (unexplained).",
        "* The printed list is not ascending (f9 > f10, f14 > f15), and the text's rigid-body zero frequency "
        "cannot exist: the feet stand on the ground springs K15, K16.",
        f"* The computed model is about six times softer than the published one (see {_DOCS} and *Table 4.5*), "
        f"so its fundamental is {_g(f1_comp, 4)} Hz, {_g(ratio, 3)} times below the published model's "
        "(√6 = 2.45).",
        f"* The published model's dampers are strong and non-proportional: {unmatched} of its 15 modes have no "
        "matching oscillatory pole.",
        "",
    ]


def _statics(models) -> dict:
    out = {}
    for key, m in models.items():
        k_ground = float(m.ground_stiffness().sum())
        k4 = next(e.value for e in m.springs if e.label == "K4")
        k6 = next(e.value for e in m.springs if e.label == "K6")
        out[key] = {"k_ground": k_ground, "x0": 200.0 / k_ground, "stretch": 100.0 / k4 + 100.0 / k6}
    return out


def _compact(comparison: pd.DataFrame) -> pd.DataFrame:
    """One cell per segment: ours (thesis) in mm."""
    cells = {}
    for label, _, _, words in SEGMENT_COLUMNS:
        ours = comparison[f"{label} {words} (mm)"].to_numpy()
        thesis = comparison[f"{label} {words} thesis (mm)"].to_numpy()
        cells[f"{label} {words}"] = [
            f"{o:.3g}" + (f" ({t:.3g})" if np.isfinite(t) else "") for o, t in zip(ours, thesis)
        ]
    return pd.DataFrame(cells, index=comparison.index)


def _response_section(models, responses, files, coarse) -> list[str]:
    statics = _statics(models)
    lines = [
        "## 7.3, 7.4 Frequency responses (Tables 7.2, 7.3)",
        "",
        "Displacement amplitude in **mm** of the ten segment columns; each cell is *ours (thesis)*, the "
        "thesis's values converted from mm×100 (Table 7.2) and mm×10 (Table 7.3). The CSV files hold ours, "
        "the thesis's and their ratio in separate columns.",
        "",
    ]
    for number, case in zip((2, 3), LOAD_CASES):
        for key in models:
            name = f"table_7_{number}_{case}_{key}"
            lines += [
                f"### Table 7.{number}: {_CASE_WORDS[case]} — {key} model",
                "",
                _md(_compact(responses[key, case])),
                f"Files: {_links(files, name + '.csv', name + '.md')}",
                "",
            ]
    pub, comp = statics["published"], statics["computed"]
    feet0 = {k: float(responses[k, "feet"].iloc[0, 0]) for k in models} if coarse[0] == 0 else None
    lines += [
        "**Why they differ.**",
        "",
        "* *Statics (0 Hz).* 100 N on each foot compresses the ground springs K15 + K16 = "
        f"{pub['k_ground'] / 1e3:.0f} kN/m by 200 N/(K15 + K16) = {1e3 * pub['x0']:.4g} mm, and every mass above "
        "rides on the feet without stretching any spring, so every column must show that value. "
        + (
            f"Ours: {feet0['published']:.4g} mm (published model), {feet0['computed']:.4g} mm (computed model); "
            if feet0
            else ""
        )
        + "Table 7.2 prints 0.0061–0.0063 mm"
        + (
            f", {float(responses['published', 'feet'].iloc[0]['X1 head ours/thesis']):.3g} times less than the "
            "published model gives (unexplained)"
            if feet0
            else " (unexplained)"
        )
        + ".",
        "* *Statics, hands.* Table 7.3 prints 0.062 mm for the feet under the hand force, ten times its own "
        "Table 7.2 value although the same 200 N reaches the ground through the same springs in both cases; its "
        "printed digits for the lower legs and feet (0.615, 0.62) are nearly Table 7.2's (0.62, 0.63), as if "
        "carried over between tables with different scale factors (our reading; not proven).",
        "* *Arms.* A static force at the hands must stretch the arms: with Table 4.5's springs the hands move "
        f"100 N/K4 + 100 N/K6 = {1e3 * pub['stretch']:.3g} mm more than the upper torso "
        f"(computed model: {1e3 * comp['stretch']:.3g} mm). Table 7.3 shows hands, arms and torso equal "
        "(0.2 mm) and the legs and feet at a third of it, which no spring network loaded only at the hands "
        "can do: every mass between the hands and the ground carries the whole 200 N.",
        "* *Resonances.* The thesis's tables peak at 2 Hz; the published model's fundamental is at "
        f"{_g(float(models['published'].natural_frequencies()[0]), 4)} Hz, so the published model does not "
        "reproduce its own tables. The computed model peaks near 2 Hz only because it is six times softer. "
        "Peaks read off a 2 Hz grid (the thesis's 10, 20, 28 Hz) locate a resonance no better than ±1 Hz and "
        "miss its height; see the fine-grid figures below.",
        f"* More in {_DOCS}.",
        "",
    ]
    return lines


def _ratio_summary(comparison: pd.DataFrame) -> str:
    ratios = comparison[[c for c in comparison.columns if c.endswith("ours/thesis")]].to_numpy(dtype=float)
    ratios = ratios[np.isfinite(ratios) & (ratios > 0)]
    return f"median {_ratio_median(comparison):.3g} (from {ratios.min():.2g} to {ratios.max():.2g})"


def _figures_section(files, figures, fmt, responses, models) -> list[str]:
    lines = [
        "## Figures 7.1–7.10 (segment responses) and Bode overview",
        "",
        "Ours (computed model) solid, the published model dashed, the thesis's tabulated points as circles; "
        "feet blue, hands red; logarithmic amplitude axis in mm; fine frequency grid (0.02 Hz, refined "
        "around lightly damped modes).",
        "",
    ]
    for label, _, kind, words in SEGMENT_COLUMNS:
        name = figures[kind]
        lines.append(f"* [{Path(name).stem}: {words} ({label})]({name})")
    for key in ("computed", "published"):
        name = f"figures/bode_a_head_{key}.{fmt}"
        if name in files:
            lines.append(f"* [Bode overview, {key} model: a_head/F_feet and a_head/F_hands]({name})")
    lines += [
        "",
        f"![Fig. 7.1, head]({figures['head']})",
        "",
        "**Why they differ.**",
        "",
        "* The thesis's figures are its Tables 7.2/7.3 drawn through 2 Hz samples; the circles are those samples.",
        "* Even the published model, with the thesis's own masses, springs and dampers, lies far above them: "
        "its amplitude divided by the thesis's, over all segments and frequencies, is "
        f"{_ratio_summary(responses['published', 'feet'])} for the feet and "
        f"{_ratio_summary(responses['published', 'hands'])} for the hands — no single scale factor, so no "
        "unit slip alone explains the tables (unexplained).",
        "* Its curves have one broad resonance near "
        f"{float(models['published'].natural_frequencies()[0]):.3g} Hz, where the thesis's tables peak at "
        f"2 Hz. The computed model's sharp peaks come from its very light damping (see {_DOCS}, *Table 5.6*).",
        "* The Bode overviews span the whole-body band, 0.5–80 Hz, on a logarithmic axis.",
        "",
    ]
    return lines


def _damping_section(damping, files, fmt) -> list[str]:
    lines = [
        "## 7.5 Damping at the fundamental mode (Table 7.4)",
        "",
        "Half-power method (eq. 7.1) on the fine-grid displacement curve of each segment, for both load "
        "cases, beside the thesis's Table 7.4 and the modal damping ratio of the model's lowest "
        "oscillatory pole. A cell with text instead of a number: the method does not apply there, and why.",
        "",
    ]
    fig_7_11 = f"figures/fig_7_11_half_power.{fmt}"
    lines += [
        f"![Fig. 7.11, the half-power construction]({fig_7_11})"
        if fig_7_11 in files
        else "Fig. 7.11 (the half-power construction) is not drawn: no head response has a resolvable "
        "fundamental peak inside the frequency range.",
        "",
    ]
    for key, table in damping.items():
        shown = pd.DataFrame(index=table.index)
        shown["thesis range (Table 5.3)"] = table["thesis range (Table 5.3)"]
        shown["thesis ζ (eq. 7.1)"] = table["thesis damping ratio (eq. 7.1)"]
        for case in LOAD_CASES:
            zeta, note = table[f"{case}: damping ratio"], table[f"{case}: note"]
            shown[f"ours ζ, {case}"] = [
                f"{z:.4g} at {f:.4g} Hz" if np.isfinite(z) else str(n)
                for z, f, n in zip(zeta, table[f"{case}: peak (Hz)"], note)
            ]
        shown["ours: modal ζ of the fundamental"] = table["modal damping ratio (fundamental)"]
        shown["its frequency (Hz)"] = table["modal natural frequency (Hz)"]
        lines += [
            f"### {key} model",
            "",
            _md(shown),
            f"Files: {_links(files, f'table_7_4_damping_{key}.csv', f'table_7_4_damping_{key}.md')}",
            "",
        ]
    comp = damping["computed"]
    z = comp["feet: damping ratio"].to_numpy(dtype=float)
    lines += [
        "**Why they differ.**",
        "",
        "* In a linear model every segment responds through the same poles, so the half-power ζ of an isolated "
        "fundamental is a property of the mode, the same for every segment: ours is "
        f"{np.nanmin(z):.3g}–{np.nanmax(z):.3g} for the computed model against its modal ζ "
        f"{float(comp['modal damping ratio (fundamental)'].iloc[0]):.3g}.",
        "* The thesis's ten different values (0.0045–0.072) cannot all belong to one mode; read off curves "
        "sampled every 2 Hz, a half-power band narrower than the grid cannot be measured at all.",
        "* Where a segment's curve starts above 0.707 × its peak (the published model's feet) or neighbouring "
        "modes overlap the band (its lower legs), the method does not apply or is biased, and the table says so.",
        "* The thesis compares its values with the segment ratios ξ of Table 5.3, which are properties of single "
        "dashpots, not of the body's modes; our computed model's dashpots are much weaker than the thesis's "
        f"(see {_DOCS}, *Table 5.6*).",
        "",
    ]
    return lines


def _consistency_view(consistency: pd.DataFrame) -> pd.DataFrame:
    """Table 7.5 against eq. 7.2 of the thesis's own displacements, with readable column names."""
    view = pd.DataFrame(index=pd.Index(consistency.index, name="frequency (Hz)"))
    for case, table in (("feet", "7.2"), ("hands", "7.3")):
        view[f"{case}: thesis Table 7.5 (printed)"] = consistency[f"{case}_printed"]
        view[f"{case}: ω·x of Table {table} (mm/s)"] = consistency[f"{case}_omega_x"]
        view[f"{case}: x r.m.s. of Table {table} (mm)"] = consistency[f"{case}_x"]
        view[f"{case}: printed / ω·x"] = consistency[f"{case}_ratio"]
    return view


def _whole_body_section(whole, consistency, files, fmt) -> list[str]:
    lines = [
        "## 7.6.1 Whole-body acceleration (eq. 7.2, Table 7.5, Fig. 7.12)",
        "",
        "Eq. 7.2 is the r.m.s. over the ten segments. *a* is eq. 7.2 of the acceleration amplitudes "
        "ω²|x| (m/s²); *a r.m.s.* is that divided by √2, the r.m.s. in time of the sinusoidal motion, which "
        "is what BS 6841 compares (section 7.6 below). *ω|x|* (mm/s) is the velocity reading that "
        "reproduces the thesis's numbers.",
        "",
    ]
    for case in LOAD_CASES:
        table = pd.DataFrame(index=whole["computed"].index)
        table["thesis Table 7.5 (printed 'mm/s² r.m.s.')"] = whole["computed"][
            f"{case}: thesis Table 7.5 (printed mm/s^2 r.m.s.)"
        ]
        for key in ("published", "computed"):
            table[f"{key}: ω|x| (mm/s)"] = whole[key][f"{case}: omega|x| eq. 7.2 (mm/s)"]
        for key in ("published", "computed"):
            table[f"{key}: a (m/s²)"] = whole[key][f"{case}: a eq. 7.2 of amplitudes (m/s^2)"]
            table[f"{key}: a r.m.s. (m/s²)"] = whole[key][f"{case}: a r.m.s. in time (m/s^2)"]
        lines += [f"### {_CASE_WORDS[case].split(' (')[0]}", "", _md(table)]
    lines += [
        f"Files: {_links(files, 'table_7_5_whole_body_computed.csv', 'table_7_5_whole_body_published.csv')}",
        "",
        "### The thesis's Table 7.5 recomputed from its own Tables 7.2/7.3",
        "",
        _md(_consistency_view(consistency)),
        f"Files: {_links(files, 'table_7_5_consistency.csv', 'table_7_5_consistency.md')}",
        "",
        f"![Fig. 7.12]({'figures/fig_7_12_whole_body.' + fmt})",
        "",
    ]
    ratios = consistency.loc[consistency.index > 0, ["feet_ratio", "hands_ratio"]]
    dev = (ratios - 1).abs()
    worst_feet = float(dev["feet_ratio"].max())
    good_hands = dev["hands_ratio"].drop(index=dev["hands_ratio"].idxmax())
    lines += [
        "**Why they differ.**",
        "",
        "* The thesis's Table 7.5 is not an acceleration: eq. 7.2 applied to ω·|x| (ω = 2πf in rad/s, |x| from "
        f"Tables 7.2/7.3) reproduces it — the feet column within {100 * worst_feet:.1f} % at every frequency "
        f"above 0 Hz, the hands column within {100 * float(good_hands.max()):.1f} % except at "
        f"{float(dev['hands_ratio'].idxmax()):g} Hz (printed/ω|x| = "
        f"{float(ratios['hands_ratio'].loc[dev['hands_ratio'].idxmax()]):.3f}, unexplained, probably a "
        "transcription slip) — so its unit is mm/s, not mm/s².",
        "* The worked example confirms it: its 0.1913 at 2 Hz is 4π × 0.0152 mm. At 0 Hz the printed values "
        "(0.006, 0.181) are the r.m.s. of the displacements themselves (ω = 0 would give 0).",
        "* A true acceleration is ω²|x|, 2πf times larger; it is what our *a* columns show, computed from the "
        f"model rather than from the thesis's tables. See {_DOCS}.",
        "",
    ]
    return lines


def _comfort_section(exceed, files, fmt) -> list[str]:
    lines = [
        "## 7.6 Comfort: BS 6841 action level (Fig. 2.3 with the model's curves)",
        "",
        f"![comfort chart](figures/comfort_chart.{fmt})",
        "",
        "Each frequency taken as a steady sinusoidal exposure of the given duration: the r.m.s. whole-body "
        "acceleration (eq. 7.2 amplitude / √2), weighted by Wb, gives eVDV = 1.4 a_w T^¼, compared with the "
        "action level 15 m/s^1.75.",
        "",
    ]
    for key, table in exceed.items():
        lines += [
            f"### {key} model",
            "",
            _md(table, index=False),
            f"Files: {_links(files, f'comfort_action_level_{key}.csv', f'comfort_action_level_{key}.md')}",
            "",
        ]
    lines += [
        "**Why they differ.**",
        "",
        "* The thesis reads its Table 7.5 values (in mm/s², really ω|x| in mm/s, of order 10⁻³–10⁻² m/s) against "
        "Fig. 2.3, whose levels are 0.5–15 m/s²: a unit mismatch of three orders of magnitude before any physics.",
        "* BS 6841 judges the weighted motion *at the supporting surface* (floor, seat, feet), not an r.m.s. over "
        "body segments, and a 100 N force is not a vibration magnitude — the answer scales with the force.",
        "* The computed model's very light damping (ζ ≈ 0.001) makes its resonance peaks, and so its "
        f"exceedances, unrealistically sharp and high. See {_DOCS}.",
        "",
    ]
    return lines


def write_index(
    out: Path,
    files: dict,
    *,
    models,
    modes,
    responses,
    damping,
    whole,
    consistency,
    exceed,
    figures,
    coarse,
    fine,
    seconds: float,
    measured: list[str] | None = None,
    calibrated: list[str] | None = None,
    choice: list[str] | None = None,
) -> Path:
    """Write ``index.md`` into ``out`` from the tables :func:`biodyn_ctrl.reproduction.report.build_report` computed.

    Parameters
    ----------
    out : pathlib.Path
        The report directory.
    files : dict of str to pathlib.Path
        Files written so far, by path relative to ``out`` (only these are linked).
    models, modes, responses, damping, whole, consistency, exceed, figures
        The models and tables of the report (see :func:`biodyn_ctrl.reproduction.report.build_report`).
    coarse : numpy.ndarray
        The tables' grid in Hz.
    fine : dict of str to numpy.ndarray
        The figures' grid in Hz per model.
    seconds : float
        Computing time so far, s.
    measured : list of str, optional
        The section "How the models compare with measurements"
        (:func:`biodyn_ctrl.reproduction.measured_comparison.comparison_lines`), placed before
        the list of files.
    calibrated, choice : list of str, optional
        The sections "The calibrated bodies against their data"
        (:func:`biodyn_ctrl.reproduction.calibrated_comparison.calibrated_lines`) and "Which model
        for what" (:func:`~biodyn_ctrl.reproduction.calibrated_comparison.model_choice_lines`),
        placed first, before the thesis's sections.

    Returns
    -------
    pathlib.Path
        The index file.

    Examples
    --------
    >>> callable(write_index)
    True
    """
    fmt = Path(figures["head"]).suffix.lstrip(".")
    comp, pub = models["computed"], models["published"]
    lines = [
        "# The calibrated bodies, and thesis Chapter 7 reproduced and corrected",
        "",
        *(choice or []),
        *(calibrated or []),
        *_key_findings(models, modes, responses, damping, consistency),
        "## The models and the grids",
        "",
        f"* **computed model** (`{comp.name}`, `standing_model()`): {comp.description or comp.name}, "
        f"{comp.total_mass:.2f} kg.",
        f"* **published model** (`{pub.name}`, `thesis_model()`): {pub.description or pub.name}, "
        f"{pub.total_mass:.3f} kg.",
        f"* Tables on {coarse[0]:g}–{coarse[-1]:g} Hz in {coarse[1] - coarse[0]:g} Hz steps; figures on "
        f"{len(fine['computed'])} (computed) and {len(fine['published'])} (published) frequencies. "
        "Force amplitude 100 N on *each* foot or hand. Displacements in mm, accelerations in m/s².",
        "* Every number in a column not marked *thesis* is computed by `biodyn_ctrl`; the thesis's values appear "
        f"only in the columns marked *thesis*. Computed in {seconds:.1f} s.",
        f"* The reasons for the differences are summarised under each section; the full account is in {_DOCS}.",
        "",
    ]
    lines += _modes_section(models, modes, files)
    lines += _response_section(models, responses, files, coarse)
    lines += _figures_section(files, figures, fmt, responses, models)
    lines += _damping_section(damping, files, fmt)
    lines += _whole_body_section(whole, consistency, files, fmt)
    lines += _comfort_section(exceed, files, fmt)
    lines += list(measured or [])
    lines += ["## All files", ""]
    lines += [f"* [{name}]({name})" for name in sorted(files) if name != "index.md"]
    path = out / "index.md"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
