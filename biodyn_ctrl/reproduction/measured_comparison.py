"""How the models compare with measurements: their curves and peaks beside what published studies state.

What is stated about the standing body is only summary numbers (``docs/models.md``), so the
comparison puts each model's curves over those numbers, never over a measured curve:

* the band of the apparent mass's principal resonance, 5–6 Hz (Matsumoto & Griffin 2002);
* the head-transmissibility resonances at 2, 6 and 20 Hz (Garg & Ross 1976, as the thesis quotes);
* the band of a peak in the absorbed power, 20–24 Hz (Nawayseh & Hamdan 2020, standing on a
  vibration-training machine, 17–42 Hz).

The models (:data:`COMPARED`): ``standing`` (the thesis's equations, :func:`~biodyn_ctrl.standing_model`),
``thesis`` (its matrices as published), ``calibrated`` (:func:`~biodyn_ctrl.studies.calibration.calibrated_model`)
and ``dri`` (a *seated spine* model per kg, shown for scale: its one mass stands for the head).

:func:`comparison_table` gives one row per model: the apparent-mass peak (Hz, kg and
normalised), the fundamental's natural frequency and damping ratio (``control.damp`` of the
state space via :func:`~biodyn_ctrl.damped_modes`), the head-transmissibility peak and the
absorbed power's local maxima in the stated band. :func:`comparison_curves` gives the curves,
:func:`stated_values` the stated numbers with their sources, :func:`comparison_lines` the
report's section; :func:`biodyn_ctrl.plots.comparison_plots.plot_measured_comparison` draws it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from biodyn_ctrl.dynamics.frequency_domain.biodynamic import absorbed_power, apparent_mass, transmissibility
from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.dynamics.modes.modal import damped_modes
from biodyn_ctrl.dynamics.modes.stacked_modes import stacked_modes
from biodyn_ctrl.dynamics.modes.stacked_responses import (
    apparent_mass_response,
    response_peaks,
    transmissibility_response,
)
from biodyn_ctrl.studies.published_data import measured_data, measured_summary

__all__ = [
    "COMPARED",
    "CURVE_COLUMNS",
    "TABLE_COLUMNS",
    "comparison_models",
    "comparison_curves",
    "comparison_table",
    "stated_values",
    "comparison_lines",
    "curve_labels",
]

#: The models compared, and what each is.
COMPARED = {
    "standing": "the thesis's equations (standing_model(): Table 4.1 through eqs. 4.2-5.2)",
    "thesis": "the thesis's matrices as published (Tables 4.4, 4.5, 5.6)",
    "calibrated": "calibrated_model(): stiffness fitted to the stated 5-6 Hz, dashpots by tissue group",
    "dri": "DRI spine model: a SEATED spine, per kg (its one mass stands for the head)",
}

#: The columns of each curve of :func:`comparison_curves` (index: ``frequency (Hz)``).
CURVE_COLUMNS = (
    "apparent mass (kg)",
    "normalised apparent mass (1)",
    "head transmissibility (1)",
    "absorbed power per kg (W/(m/s^2)^2/kg)",
)

#: The columns of :func:`comparison_table`.
TABLE_COLUMNS = (
    "model",
    "posture",
    "apparent-mass peak (Hz)",
    "apparent-mass peak (kg)",
    "apparent-mass peak, normalised (1)",
    "fundamental (Hz)",
    "damping ratio of the fundamental",
    "head-transmissibility peak (Hz)",
    "head-transmissibility peak (1)",
    "head-transmissibility maxima (Hz)",
    "absorbed-power maxima in the stated band (Hz)",
)

_BAND_HZ = (0.5, 40.0)


def comparison_models(subject=None) -> dict:
    """The four models of :data:`COMPARED`, for a subject (default the preset) where it applies.

    Examples
    --------
    >>> list(comparison_models())
    ['standing', 'thesis', 'calibrated', 'dri']
    """
    from biodyn_ctrl.body.standing import standing_model, thesis_model
    from biodyn_ctrl.studies.calibration import calibrated_model
    from biodyn_ctrl.studies.library import published_model

    return {
        "standing": standing_model(subject),
        "thesis": thesis_model(),
        "calibrated": calibrated_model(subject),
        "dri": published_model("dri"),
    }


def _head(model) -> str:
    return "head" if "head" in model.dofs else model.dofs[0]


def _grid(model, points: int) -> np.ndarray:
    return frequency_grid(_BAND_HZ[0], _BAND_HZ[1], points=points, resolve=model)  # log-spaced, dense at light modes


def comparison_curves(models: dict | None = None, *, points: int = 600) -> dict:
    """Each model's apparent mass, head transmissibility and absorbed power on 0.5–40 Hz.

    Parameters
    ----------
    models : dict of str to LumpedModel, optional
        Default :func:`comparison_models`.
    points : int
        Points of the logarithmic base grid; points are added around lightly damped modes
        so that sharp peaks show their height.

    Returns
    -------
    dict of str to pandas.DataFrame
        Index ``frequency (Hz)``; columns :data:`CURVE_COLUMNS` (magnitudes). The
        transmissibility of a model without a head is to its first dof; the absorbed power
        is per unit r.m.s. platform acceleration squared and per kg of the model's mass.

    Examples
    --------
    >>> curves = comparison_curves()
    >>> float(curves["calibrated"]["normalised apparent mass (1)"].iloc[0]) > 1.0
    True
    """
    models = comparison_models() if models is None else models
    curves = {}
    for name, model in models.items():
        f = _grid(model, points)
        mass = apparent_mass(model, f).complex("F_base")
        head = _head(model)
        curves[name] = pd.DataFrame(
            {
                CURVE_COLUMNS[0]: np.abs(mass),
                CURVE_COLUMNS[1]: np.abs(mass) / model.total_mass,
                CURVE_COLUMNS[2]: transmissibility(model, f, to=head).amplitude(f"a_{head}"),
                CURVE_COLUMNS[3]: absorbed_power(model, f).complex("P_absorbed").real / model.total_mass,
            },
            index=pd.Index(f, name="frequency (Hz)"),
        )
    return curves


def stated_values() -> dict:
    """The stated numbers the models are compared with, each with its data set and source.

    Returns
    -------
    dict
        ``"apparent_mass_band"``, ``"absorbed_power_band"``: ``(low, high)`` in Hz;
        ``"head_resonances"``: the frequencies in Hz; each with ``"<key>_source"`` (a short
        citation) and ``"<key>_data_set"``.

    Examples
    --------
    >>> stated = stated_values()
    >>> stated["apparent_mass_band"], stated["head_resonances"]
    ((5.0, 6.0), (2.0, 6.0, 20.0))
    """
    names = {
        "apparent_mass_band": ("matsumoto_griffin_2002_standing", "Matsumoto & Griffin 2002"),
        "head_resonances": ("garg_ross_1976_standing", "Garg & Ross 1976, as the thesis quotes them"),
        "absorbed_power_band": ("nawayseh_hamdan_2020_standing", "Nawayseh & Hamdan 2020"),
    }
    table = measured_data().set_index("name")
    out = {}
    for key, (name, short) in names.items():
        out[key] = tuple(float(v) for v in measured_summary(name)["value"])
        out[f"{key}_source"] = short
        out[f"{key}_data_set"] = name
        out[f"{key}_subjects"] = table.loc[name, "subjects"]
    return out


def _peak(response) -> tuple[float, float]:
    value, freq = response_peaks(response, _BAND_HZ)
    return float(value[0]), float(freq[0])


def _local_maxima(f: np.ndarray, values: np.ndarray, band: tuple) -> list[float]:
    """Local maxima of a sampled curve in ``band`` (Hz), each at the vertex of the parabola through its three points."""
    i = np.flatnonzero((values[1:-1] > values[:-2]) & (values[1:-1] >= values[2:])) + 1
    f0, f1, f2 = f[i - 1], f[i], f[i + 1]
    v0, v1, v2 = values[i - 1], values[i], values[i + 1]
    denominator = (f0 - f1) * (f0 - f2) * (f1 - f2)
    a = (f2 * (v1 - v0) + f1 * (v0 - v2) + f0 * (v2 - v1)) / denominator
    b = (f2 * f2 * (v0 - v1) + f1 * f1 * (v2 - v0) + f0 * f0 * (v1 - v2)) / denominator
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(a < 0, -b / (2 * a), f1)
    vertex = np.clip(vertex, f0, f2)
    return [float(p) for p in vertex if band[0] <= p <= band[1]]


def comparison_table(models: dict | None = None, curves: dict | None = None) -> pd.DataFrame:
    """One row per model: resonance, peak and damping beside one another (columns :data:`TABLE_COLUMNS`).

    The peaks are the largest magnitudes on 0.5–40 Hz, found at the damped poles and refined
    by golden-section search (:func:`~biodyn_ctrl.dynamics.modes.stacked_responses.response_peaks`);
    the fundamental is the lowest oscillatory pole pair (natural frequency ``|λ|/2π`` and
    ``ζ = −Re λ/|λ|``); the head-transmissibility maxima (to compare with the stated
    resonances) are every local maximum of the curve of :func:`comparison_curves` on
    0.5–40 Hz, the absorbed-power maxima those inside the stated band (``"none"``: none there).

    Examples
    --------
    >>> table = comparison_table().set_index("model")
    >>> bool(5.0 < table.loc["calibrated", "apparent-mass peak (Hz)"] < 6.0)
    True
    """
    models = comparison_models() if models is None else models
    curves = comparison_curves(models) if curves is None else curves
    band = stated_values()["absorbed_power_band"]
    rows = []
    for name, model in models.items():
        modes = stacked_modes(model.masses[None], model.K[None], model.C[None])
        mass_peak, mass_f = _peak(apparent_mass_response(modes))
        head_peak, head_f = _peak(transmissibility_response(modes, model.dofs.index(_head(model))))
        damped = damped_modes(model)
        first = next(i for i, kind in enumerate(damped.kinds) if kind == "oscillatory")
        curve = curves[name]
        f = curve.index.to_numpy()
        power = _local_maxima(f, curve[CURVE_COLUMNS[3]].to_numpy(), band)
        heads = _local_maxima(f, curve[CURVE_COLUMNS[2]].to_numpy(), _BAND_HZ)
        rows.append(
            {
                "model": name,
                "posture": (model.metadata or {}).get("posture", "standing"),
                "apparent-mass peak (Hz)": mass_f,
                "apparent-mass peak (kg)": mass_peak,
                "apparent-mass peak, normalised (1)": mass_peak / model.total_mass,
                "fundamental (Hz)": float(damped.natural_frequencies_hz[first]),
                "damping ratio of the fundamental": float(damped.damping_ratios[first]),
                "head-transmissibility peak (Hz)": head_f,
                "head-transmissibility peak (1)": head_peak,
                "head-transmissibility maxima (Hz)": ", ".join(f"{p:.3g}" for p in heads) or "none",
                "absorbed-power maxima in the stated band (Hz)": ", ".join(f"{p:.3g}" for p in power) or "none",
            }
        )
    return pd.DataFrame(rows, columns=list(TABLE_COLUMNS))


#: The source of each compared model, for the figure's legend (second line).
SOURCES = {
    "standing": "the thesis's equations",
    "thesis": "the thesis's published matrices",
    "calibrated": "peak fitted to 5.5 Hz (Matsumoto & Griffin 2002);\ndashpots by tissue group, from the SEATED calibration",
    "dri": "a SEATED spine, per kg; its one mass stands\nfor the head (Brammer & Peterson 2009)",
}


def curve_labels(table: pd.DataFrame) -> dict:
    """The legend text of each model: its name and fundamental (Hz, ζ) from ``table``, then its source.

    Examples
    --------
    >>> labels = curve_labels(comparison_table())
    >>> print(labels["standing"])
    standing: fundamental 2.09 Hz, ζ = 0.00095
    the thesis's equations
    """
    out = {}
    for row in table.itertuples(index=False):
        name = row[0]
        out[name] = (
            f"{name}: fundamental {row[TABLE_COLUMNS.index('fundamental (Hz)')]:.3g} Hz, "
            f"ζ = {row[TABLE_COLUMNS.index('damping ratio of the fundamental')]:.3g}\n"
            f"{SOURCES.get(name, COMPARED.get(name, name))}"
        )
    return out


def comparison_lines(table: pd.DataFrame, figure: str | None, table_files: str) -> list[str]:
    """The report's section "How the models compare with measurements", as Markdown lines.

    Parameters
    ----------
    table : pandas.DataFrame
        From :func:`comparison_table`.
    figure : str or None
        The figure's path relative to the report (None: not drawn).
    table_files : str
        Links to the table's files, already formatted.

    Examples
    --------
    >>> lines = comparison_lines(comparison_table(), None, "")
    >>> lines[0]
    '## How the models compare with measurements'
    """
    from biodyn_ctrl.reproduction.markdown import markdown_table

    stated = stated_values()
    rows = table.set_index("model")
    low, high = stated["apparent_mass_band"]
    p_low, p_high = stated["absorbed_power_band"]
    inside = [m for m in rows.index if low <= rows.loc[m, "apparent-mass peak (Hz)"] <= high]
    lines = [
        "## How the models compare with measurements",
        "",
        "No measured curve of the standing body's apparent mass could be read; what is stated is summary numbers, "
        f"and the models are drawn over those: the band of the principal apparent-mass resonance, {low:g}–{high:g} Hz "
        f"({stated['apparent_mass_band_source']}, shaded); the head-transmissibility resonances at "
        f"{', '.join(f'{v:g}' for v in stated['head_resonances'])} Hz ({stated['head_resonances_source']}, marks); "
        f"and a peak of the absorbed power between {p_low:g} and {p_high:g} Hz ({stated['absorbed_power_band_source']}, "
        "standing on a vibration-training machine, shaded).",
        "",
        "`calibrated` is fitted to the band alone (its damping is the calibrated seated body's); `dri` is a seated "
        "spine model per kg, shown for scale only.",
        "",
    ]
    if figure:
        lines += [f"![models against what is stated]({figure})", ""]
    lines += [markdown_table(table, digits=4, index=False)]
    if table_files:
        lines += [f"Files: {table_files}", ""]
    cal = rows.loc["calibrated"] if "calibrated" in rows.index else None
    items = [
        f"* The apparent mass peaks inside the stated {low:g}–{high:g} Hz band for {_words(inside) or 'no model'}."
    ]
    if "standing" in rows.index:
        items.append(
            f"* `standing` peaks at {rows.loc['standing', 'apparent-mass peak (Hz)']:.3g} Hz with "
            f"{rows.loc['standing', 'apparent-mass peak (kg)']:.3g} kg (ζ = "
            f"{rows.loc['standing', 'damping ratio of the fundamental']:.2g}): faithful to the thesis, not "
            "credible for a person."
        )
    if cal is not None:
        items.append(
            f"* `calibrated` peaks at {cal['apparent-mass peak (Hz)']:.3g} Hz, "
            f"{cal['apparent-mass peak, normalised (1)']:.3g} times its static mass, with ζ = "
            f"{cal['damping ratio of the fundamental']:.3g} on a fundamental of {cal['fundamental (Hz)']:.3g} "
            "Hz (a heavily damped apparent mass peaks below its natural frequency)."
        )
        items.append(
            "* It is calibrated to the band only: the height of its peak and its damping come from the seated "
            "calibration's tissues; its head transmissibility "
            f"({cal['head-transmissibility peak (1)']:.3g} at {cal['head-transmissibility peak (Hz)']:.3g} Hz) "
            "and its absorbed power, which has "
            + ("no maximum" if cal["absorbed-power maxima in the stated band (Hz)"] == "none" else "a maximum")
            + f" in {p_low:g}–{p_high:g} Hz, were not calibrated: they follow from the thesis's masses and its "
            "distribution of stiffness."
        )
    power = [m for m in rows.index if rows.loc[m, "absorbed-power maxima in the stated band (Hz)"] != "none"]
    items.append(
        f"* The head-transmissibility maxima are to be read against the stated "
        f"{', '.join(f'{v:g}' for v in stated['head_resonances'])} Hz; the absorbed power has a maximum inside "
        f"{p_low:g}–{p_high:g} Hz for {_words(power) or 'no model'}. The `dri` row is per kg of its one mass. "
        "See `docs/measurements.md`."
    )
    return lines + ["**What it shows.**", "", *items, ""]  # short items, not one long paragraph


def _words(names: list) -> str:
    quoted = [f"`{n}`" for n in names]
    return " and ".join(quoted) if len(quoted) < 3 else ", ".join(quoted[:-1]) + " and " + quoted[-1]
