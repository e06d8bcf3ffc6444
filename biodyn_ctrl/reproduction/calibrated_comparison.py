"""The two calibrated bodies over the measured curves and stated numbers they are calibrated to.

* **Seated** (``calibrated_model(posture="seated")``): its seat-to-head transmissibility over
  the ISO 5982:2001 mean (Annex C transfer function, data set ``iso5982_2001_seat_to_head``), and
  its normalised apparent mass at the seat (``F_seat / a_base``) over Fairley & Griffin's (1989)
  curve with the fitted sprung fraction (``fairley_griffin_1989_seated``), magnitude and phase,
  0.5–20 Hz; the ISO 5982 apparent-mass peak as Giacomin quotes it (1.50 at 4.0 Hz,
  ``giacomin_2005_children_seated``) as a check, not a target.
* **Standing** (``calibrated_model()``): its normalised apparent mass over the one stated number,
  the 5–6 Hz band of the peak (``matsumoto_griffin_2002_standing``); no measured curve exists to
  draw it over.

:func:`calibrated_table` gives one row per body and curve: resonance, peak and phase at 5 Hz of
model and measurement, and the r.m.s. and largest misfit of modulus and phase
(:func:`~biodyn_ctrl.studies.calibration_targets.curve_misfit`); :func:`calibrated_curves` the
curves; :func:`calibrated_lines` the report's section and :func:`model_choice_lines` its first
section, which body to use for what (numbers from the tables).
:func:`biodyn_ctrl.plots.comparison_plots.plot_calibrated_comparison` draws them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from biodyn_ctrl.studies.calibration_targets import (
    SEATED_BAND_HZ,
    curve_misfit,
    curve_peak,
    fairley_griffin_apparent_mass,
    iso5982_seat_to_head,
    seat_apparent_mass,
    seat_to_head,
)
from biodyn_ctrl.studies.published_data import measured_summary

__all__ = [
    "CALIBRATED_COLUMNS",
    "calibrated_bodies",
    "calibrated_curves",
    "calibrated_table",
    "calibrated_lines",
    "model_choice_lines",
]

#: The columns of :func:`calibrated_table`.
CALIBRATED_COLUMNS = (
    "body",
    "curve",
    "compared with",
    "resonance (Hz)",
    "measured resonance (Hz)",
    "peak (1)",
    "measured peak (1)",
    "phase at 5 Hz (deg)",
    "measured phase at 5 Hz (deg)",
    "r.m.s. misfit (1)",
    "largest misfit (1)",
    "r.m.s. phase misfit (deg)",
    "largest phase misfit (deg)",
)

_STANDING_BAND_HZ = (0.5, 20.0)


def calibrated_bodies(subject=None) -> dict:
    """``{"seated": …, "standing": …}``: the two calibrated bodies for a subject (default the preset)."""
    from biodyn_ctrl.studies.calibration import calibrated_model

    return {"seated": calibrated_model(subject, posture="seated"), "standing": calibrated_model(subject)}


def _sprung_fraction() -> float:
    from biodyn_ctrl.studies.seated_calibration import seated_calibration_data

    return seated_calibration_data().fitted["sprung_fraction"]


def _standing_mass(model):
    from biodyn_ctrl.dynamics.frequency_domain.biodynamic import apparent_mass

    return lambda f: apparent_mass(model, f, normalized=True).complex("F_base")


def _stated(name: str, start: str) -> list[float]:
    table = measured_summary(name)
    return table.loc[table["quantity"].str.startswith(start), "value"].tolist()


def stated_checks() -> dict:
    """The stated numbers drawn as checks: ISO 5982's apparent-mass peak (as quoted) and the standing band.

    Examples
    --------
    >>> stated_checks()["iso5982_apparent_mass_peak"], stated_checks()["standing_band_hz"]
    ((4.0, 1.5), (5.0, 6.0))
    """
    peak = _stated("giacomin_2005_children_seated", "ISO 5982 mean")[0]
    at = _stated("giacomin_2005_children_seated", "ISO 5982 frequency")[0]
    band = tuple(measured_summary("matsumoto_griffin_2002_standing")["value"])
    return {"iso5982_apparent_mass_peak": (at, peak), "standing_band_hz": (float(band[0]), float(band[1]))}


def calibrated_curves(bodies: dict | None = None, *, points: int = 600) -> dict:
    """The curves of the figure: each as complex values on a linear grid, Hz.

    Returns
    -------
    dict
        ``"freqs_hz"`` (0.5–20 Hz); ``"seat_to_head"``, ``"iso5982"``: the seated body's and the
        standard's transmissibility; ``"seat_apparent_mass"``, ``"fairley_griffin"``: the
        normalised apparent mass at the seat and Fairley & Griffin's with the fitted sprung
        fraction; ``"standing_apparent_mass"``: the standing body's normalised apparent mass;
        ``"sprung_fraction"``.

    Examples
    --------
    >>> curves = calibrated_curves(points=50)
    >>> float(abs(curves["iso5982"][0])) > 0.99
    True
    """
    bodies = calibrated_bodies() if bodies is None else bodies
    f = np.linspace(*SEATED_BAND_HZ, points)
    mu = _sprung_fraction()
    return {
        "freqs_hz": f,
        "seat_to_head": seat_to_head(bodies["seated"], f),
        "iso5982": iso5982_seat_to_head(f),
        "seat_apparent_mass": seat_apparent_mass(bodies["seated"], f),
        "fairley_griffin": fairley_griffin_apparent_mass(f, mu),
        "standing_apparent_mass": _standing_mass(bodies["standing"])(f),
        "sprung_fraction": mu,
    }


def _row(body: str, curve: str, measured: str, misfit: dict | None, model_peak, measured_peak, phase5) -> dict:
    row = dict.fromkeys(CALIBRATED_COLUMNS, np.nan)
    row.update({"body": body, "curve": curve, "compared with": measured})
    row["resonance (Hz)"], row["peak (1)"] = model_peak
    row["phase at 5 Hz (deg)"] = phase5
    if measured_peak is not None:
        row["measured resonance (Hz)"], row["measured peak (1)"] = measured_peak
    if misfit is not None:
        row["measured phase at 5 Hz (deg)"] = misfit["measured_phase_5hz_deg"]
        row["r.m.s. misfit (1)"], row["largest misfit (1)"] = misfit["magnitude_rms"], misfit["magnitude_max"]
        row["r.m.s. phase misfit (deg)"] = misfit["phase_rms_deg"]
        row["largest phase misfit (deg)"] = misfit["phase_max_deg"]
    return row


def calibrated_table(bodies: dict | None = None) -> pd.DataFrame:
    """One row per body and curve (columns :data:`CALIBRATED_COLUMNS`), on 0.5–20 Hz.

    The misfits are of the moduli (``| |H| − |Y| |``, in the curve's unit, 1) and of the phases
    (``arg(H/Y)``, degrees) on 800 logarithmically spaced frequencies; the peaks are refined by
    golden-section search. The standing body has no measured curve: its row gives the model's
    numbers only (the stated band is in the text).

    Examples
    --------
    >>> table = calibrated_table().set_index("curve")
    >>> bool(table.loc["seat-to-head transmissibility", "largest misfit (1)"] <= 0.05)
    True
    """
    bodies = calibrated_bodies() if bodies is None else bodies
    seated, mu = bodies["seated"], _sprung_fraction()

    def head(f):
        return seat_to_head(seated, f)

    def seat(f):
        return seat_apparent_mass(seated, f)

    def fairley(f):
        return fairley_griffin_apparent_mass(f, mu)

    standing = _standing_mass(bodies["standing"])
    rows = []
    for curve, model, measured, words in (
        ("seat-to-head transmissibility", head, iso5982_seat_to_head, "ISO 5982:2001 mean"),
        ("normalised seat apparent mass", seat, fairley, f"Fairley & Griffin 1989, μ = {mu:.3f} fitted"),
    ):
        misfit = curve_misfit(model, measured)
        peaks = ((misfit["peak_hz"], misfit["peak"]), (misfit["measured_peak_hz"], misfit["measured_peak"]))
        rows.append(_row("seated", curve, words, misfit, *peaks, misfit["phase_5hz_deg"]))
    peak = curve_peak(standing, *_STANDING_BAND_HZ)
    phase5 = float(np.degrees(np.angle(standing(np.array([5.0]))[0])))
    band = stated_checks()["standing_band_hz"]
    words = f"the stated peak band {band[0]:g}–{band[1]:g} Hz (Matsumoto & Griffin 2002); no curve"
    rows.append(_row("standing", "normalised apparent mass", words, None, peak, None, phase5))
    return pd.DataFrame(rows, columns=list(CALIBRATED_COLUMNS))


def calibrated_lines(table: pd.DataFrame, figure: str | None, table_files: str) -> list[str]:
    """The report's section "The calibrated bodies against their data", as Markdown lines.

    Examples
    --------
    >>> calibrated_lines(calibrated_table(), None, "")[0]
    '## The calibrated bodies against their data'
    """
    from biodyn_ctrl.reproduction.markdown import markdown_table

    rows = table.set_index("curve")
    head, seat = rows.loc["seat-to-head transmissibility"], rows.loc["normalised seat apparent mass"]
    standing = rows.loc["normalised apparent mass"]
    at, peak = stated_checks()["iso5982_apparent_mass_peak"]
    low, high = stated_checks()["standing_band_hz"]
    lines = [
        "## The calibrated bodies against their data",
        "",
        "The seated body is fitted to two measured curves at once, the ISO 5982:2001 mean seat-to-head "
        "transmissibility and Fairley & Griffin's (1989) normalised apparent mass at the seat (weight 0.8); "
        f"the standing body to one stated number, the {low:g}–{high:g} Hz band of its apparent-mass peak. "
        "Both are damped by dashpots beside their springs (`biodyn_ctrl/data/calibrated_*.yaml`).",
        "",
    ]
    if figure:
        lines += [f"![the calibrated bodies over their data]({figure})", ""]
    lines += [markdown_table(table, digits=4, index=False)]
    if table_files:
        lines += [f"Files: {table_files}", ""]
    items = [
        f"* Seat-to-head transmissibility: r.m.s. misfit {head['r.m.s. misfit (1)']:.3f}, largest "
        f"{head['largest misfit (1)']:.3f} (within the ±0.05 the standard's own transfer function keeps to its "
        f"table); phase {head['r.m.s. phase misfit (deg)']:.2g}° r.m.s., {head['largest phase misfit (deg)']:.2g}° "
        f"at most; resonance {head['resonance (Hz)']:.3g} Hz against {head['measured resonance (Hz)']:.3g} Hz.",
        f"* Apparent mass at the seat: r.m.s. misfit {seat['r.m.s. misfit (1)']:.3f}, largest "
        f"{seat['largest misfit (1)']:.3f}; its peak, {seat['peak (1)']:.3g} at {seat['resonance (Hz)']:.3g} Hz, "
        f"lies {peak - seat['peak (1)']:.2f} below the {peak:g} at {at:g} Hz that ISO 5982 specifies "
        "(as Giacomin quotes it): a check the body does not meet, and no sprung fraction of Fairley & "
        "Griffin's curve reaches it either.",
        f"* Standing: the apparent mass peaks at {standing['resonance (Hz)']:.3g} Hz "
        f"({standing['peak (1)']:.3g} times the static mass); only the band is stated, so the height, the "
        "damping and everything above about 10 Hz are not calibrated. See `docs/measurements.md`.",
    ]
    return lines + ["**What it shows.**", "", *items, ""]


def _in_band(peak_hz: float, band: tuple) -> str:
    return "inside" if band[0] <= peak_hz <= band[1] else "outside"


def model_choice_lines(table: pd.DataFrame, measured: pd.DataFrame) -> list[str]:
    """The report's first section, "Which model for what", as Markdown lines.

    Parameters
    ----------
    table : pandas.DataFrame
        From :func:`calibrated_table`.
    measured : pandas.DataFrame
        From :func:`biodyn_ctrl.reproduction.measured_comparison.comparison_table` (rows
        ``standing`` and ``thesis``: the thesis body's apparent-mass peak and fundamental).

    Examples
    --------
    >>> from biodyn_ctrl.reproduction.measured_comparison import comparison_table
    >>> model_choice_lines(calibrated_table(), comparison_table())[0]
    '## Which model for what'
    """
    rows = table.set_index("curve")
    head, seat = rows.loc["seat-to-head transmissibility"], rows.loc["normalised seat apparent mass"]
    standing = rows.loc["normalised apparent mass"]
    thesis = measured.set_index("model")
    band = stated_checks()["standing_band_hz"]
    eqs, pub = thesis.loc["standing"], thesis.loc["thesis"]
    peak = "apparent-mass peak (Hz)"
    return [
        "## Which model for what",
        "",
        "* **Design with the calibrated bodies.** Standing (platforms, floors, whole-body vibration "
        f"training): `bd.calibrated_model()`, its apparent-mass peak at {standing['resonance (Hz)']:.3g} Hz "
        f"({_in_band(standing['resonance (Hz)'], band)} the stated {band[0]:g}–{band[1]:g} Hz, Matsumoto & "
        "Griffin 2002). That band is all it is fitted to: the peak's height, the damping and the response "
        "above about 10 Hz are not calibrated.",
        '* Seated (seats, cabs, vehicles): `bd.calibrated_model(posture="seated")`, fitted to the ISO 5982:2001 '
        "mean seat-to-head transmissibility (resonance "
        f"{head['resonance (Hz)']:.3g} Hz against {head['measured resonance (Hz)']:.3g} Hz, largest misfit "
        f"{head['largest misfit (1)']:.3f}) and to Fairley & Griffin's (1989) normalised apparent mass at the "
        f"seat (largest misfit {seat['largest misfit (1)']:.3f}). Both are drawn over their data in the next "
        "section.",
        "* **The thesis body is the reproduction it is, not a design model.** `standing_model()` (the thesis's "
        f"equations) peaks at {eqs[peak]:.3g} Hz, {_in_band(eqs[peak], band)} the measured band, at "
        f"{eqs['apparent-mass peak, normalised (1)']:.3g} times its static mass (damping ratio "
        f"{eqs['damping ratio of the fundamental']:.2g}); `thesis_model()` (its matrices as published) peaks at "
        f"{pub[peak]:.3g} Hz, {_in_band(pub[peak], band)} the band, at "
        f"{pub['apparent-mass peak, normalised (1)']:.3g} times its static mass, fitted to nothing measured and "
        "not reproducing the thesis's own tables. Both are kept exactly as the thesis gives them; the rest of "
        "this page reproduces and corrects thesis Chapter 7 with them.",
        "",
    ]
