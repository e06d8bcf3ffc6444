"""The figure "How the models compare with measurements": model curves over what published studies state.

Drawing only: the curves come from
:func:`biodyn_ctrl.reproduction.measured_comparison.comparison_curves` and the stated numbers
from :func:`~biodyn_ctrl.reproduction.measured_comparison.stated_values`. Three panels share a
logarithmic frequency axis: the normalised apparent mass with the stated band of its principal
resonance shaded;
the head transmissibility with the stated resonances as vertical marks; the absorbed power per
kg with the stated band of its peak shaded. Amplitude axes are logarithmic, because the
thesis's nearly undamped model reaches hundreds where the others stay near one. One legend
below the panels names every curve with its source and every stated value with its study,
so that no legend covers a curve.

:func:`plot_calibrated_comparison` draws the two calibrated bodies over their data
(:func:`biodyn_ctrl.reproduction.calibrated_comparison.calibrated_curves`) on linear axes, where
the peaks show: the seated body's seat-to-head transmissibility and apparent mass at the seat,
magnitude above phase, and the standing body's apparent mass beside its stated band.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.plots.chapter7_figures import _positive  # zeros and non-finite values become gaps on a log axis
from biodyn_ctrl.plots.figures import new_figure
from biodyn_ctrl.validation import figure_path

__all__ = ["plot_measured_comparison", "plot_calibrated_comparison", "MODEL_STYLES"]

#: Line style of each compared model (others get the default cycle).
MODEL_STYLES = {
    "standing": {"color": "tab:red", "linestyle": "-", "linewidth": 1.0},
    "thesis": {"color": "tab:orange", "linestyle": "--", "linewidth": 1.4},
    "calibrated": {"color": "tab:blue", "linestyle": "-", "linewidth": 2.4},
    "dri": {"color": "0.45", "linestyle": "-.", "linewidth": 1.2},
}

_PANELS = (
    ("normalised apparent mass (1)", "normalised apparent mass (1)"),
    ("head transmissibility (1)", "head transmissibility (1)"),
    ("absorbed power per kg (W/(m/s^2)^2/kg)", "absorbed power / mass\n(W/(m/s²)² per kg)"),
)

#: Labelled frequencies of the logarithmic axis, Hz.
_TICKS_HZ = (0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 40.0)


def plot_measured_comparison(
    curves: Mapping, stated: Mapping, *, labels: Mapping | None = None, path=None, title: str | None = None
) -> Figure:
    """The models' apparent mass, head transmissibility and absorbed power over the stated numbers.

    Parameters
    ----------
    curves : mapping of str to pandas.DataFrame
        Model name -> its curves (index ``frequency (Hz)``, the columns of
        :data:`~biodyn_ctrl.reproduction.measured_comparison.CURVE_COLUMNS`).
    stated : mapping
        From :func:`~biodyn_ctrl.reproduction.measured_comparison.stated_values`: the bands
        ``apparent_mass_band`` and ``absorbed_power_band`` (Hz), ``head_resonances`` (Hz) and
        the ``*_source`` of each.
    labels : mapping of str to str, optional
        The legend text of each model (default its name).
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file.
    title : str, optional
        Default "How the models compare with what is stated".

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    BiodynError
        For no curves, a curve without a needed column, or an unknown file suffix.

    Examples
    --------
    >>> import numpy as np
    >>> import pandas as pd
    >>> f = np.geomspace(0.5, 40, 50)
    >>> one = pd.DataFrame({"normalised apparent mass (1)": 1 + 0 * f, "head transmissibility (1)": 1 + 0 * f,
    ...                     "absorbed power per kg (W/(m/s^2)^2/kg)": 1 / f}, index=f)
    >>> stated = {"apparent_mass_band": (5.0, 6.0), "apparent_mass_band_source": "a study",
    ...           "head_resonances": (2.0, 6.0), "head_resonances_source": "another",
    ...           "absorbed_power_band": (20.0, 24.0), "absorbed_power_band_source": "a third"}
    >>> fig = plot_measured_comparison({"calibrated": one}, stated)
    >>> len(fig.axes), fig.axes[0].get_ylabel(), fig.axes[-1].get_xlabel()
    (3, 'normalised apparent mass (1)', 'frequency (Hz)')
    """
    path = figure_path(path)
    if not isinstance(curves, Mapping) or not curves:
        raise BiodynError("curves", curves, "give a mapping model name -> its curves (comparison_curves())")
    for name, curve in curves.items():
        missing = [column for column, _ in _PANELS if column not in getattr(curve, "columns", ())]
        if missing:
            raise BiodynError(f"curves[{name!r}]", missing, "missing columns; use comparison_curves()")
    labels = dict(labels or {})
    fig = new_figure((8.5, 11.5), path)
    axes = fig.subplots(3, 1, sharex=True)
    low, high = stated["apparent_mass_band"]
    marks = [
        axes[0].axvspan(
            low,
            high,
            color="tab:green",
            alpha=0.18,
            linewidth=0,
            label=f"stated: apparent mass peaks at {low:g}–{high:g} Hz\n({stated['apparent_mass_band_source']})",
        )
    ]
    heads = stated["head_resonances"]
    marks.append(
        [
            axes[1].axvline(
                f,
                color="tab:green",
                linestyle=":",
                linewidth=2.0,
                label="stated: head resonances at "
                + ", ".join(f"{v:g}" for v in heads)
                + f" Hz\n({stated['head_resonances_source']})",
            )
            for f in heads
        ][0]
    )
    p_low, p_high = stated["absorbed_power_band"]
    marks.append(
        axes[2].axvspan(
            p_low,
            p_high,
            color="tab:purple",
            alpha=0.18,
            linewidth=0,
            label=f"stated: absorbed power peaks at {p_low:g}–{p_high:g} Hz\n({stated['absorbed_power_band_source']})",
        )
    )
    lines = []
    for name, curve in curves.items():
        style = MODEL_STYLES.get(name, {})
        f = curve.index.to_numpy(dtype=float)
        for ax, (column, _) in zip(axes, _PANELS):
            (line,) = ax.plot(f, _positive(curve[column]), label=labels.get(name, name), **style)
        lines.append(line)
    for ax, (_, ylabel) in zip(axes, _PANELS):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.25)
    fig.legend(handles=lines + marks, loc="outside lower center", fontsize="small", ncols=2, frameon=False)
    first = min(float(c.index[0]) for c in curves.values())
    last = max(float(c.index[-1]) for c in curves.values())
    axes[-1].set_xlim(first, last)
    ticks = [t for t in _TICKS_HZ if first <= t <= last]
    axes[-1].set_xticks(ticks, [f"{t:g}" for t in ticks])
    axes[-1].set_xlabel("frequency (Hz)")
    fig.suptitle(title or "How the models compare with what is stated")
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def _phase_deg(values) -> np.ndarray:
    return np.degrees(np.unwrap(np.angle(np.asarray(values))))


def plot_calibrated_comparison(curves: Mapping, checks: Mapping, *, path=None, title: str | None = None) -> Figure:
    """The calibrated seated and standing bodies over their measured curves and stated numbers.

    Parameters
    ----------
    curves : mapping
        From :func:`~biodyn_ctrl.reproduction.calibrated_comparison.calibrated_curves`:
        ``freqs_hz`` and the complex curves ``seat_to_head``, ``iso5982``, ``seat_apparent_mass``,
        ``fairley_griffin``, ``standing_apparent_mass``, and ``sprung_fraction``.
    checks : mapping
        From :func:`~biodyn_ctrl.reproduction.calibrated_comparison.stated_checks`:
        ``iso5982_apparent_mass_peak`` ``(Hz, value)`` and ``standing_band_hz``.
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file.
    title : str, optional
        Default "The calibrated bodies over their data".

    Returns
    -------
    matplotlib.figure.Figure
        Three columns (seat-to-head transmissibility, apparent mass at the seat, standing
        apparent mass), modulus above phase, linear axes.

    Examples
    --------
    >>> f = np.linspace(0.5, 20.0, 40)
    >>> one = np.ones_like(f, dtype=complex)
    >>> curves = {"freqs_hz": f, "seat_to_head": one, "iso5982": one, "seat_apparent_mass": one,
    ...           "fairley_griffin": one, "standing_apparent_mass": one, "sprung_fraction": 0.6}
    >>> fig = plot_calibrated_comparison(curves, {"iso5982_apparent_mass_peak": (4.0, 1.5), "standing_band_hz": (5.0, 6.0)})
    >>> len(fig.axes), fig.axes[0].get_ylabel()
    (6, 'modulus (1)')
    """
    path = figure_path(path)
    needed = ("freqs_hz", "seat_to_head", "iso5982", "seat_apparent_mass", "fairley_griffin", "standing_apparent_mass")
    missing = [key for key in needed if key not in curves]
    if missing:
        raise BiodynError("curves", missing, "missing; use calibrated_curves()")
    f = np.asarray(curves["freqs_hz"], dtype=float)
    fig = new_figure((12.5, 7.6), path)
    axes = fig.subplots(2, 3, sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    model = {"color": "tab:blue", "linewidth": 2.2}
    data = {"color": "black", "linestyle": "--", "linewidth": 1.6}
    mu = curves.get("sprung_fraction")
    panels = (
        ("seat_to_head", "iso5982", "seated: seat-to-head transmissibility", "ISO 5982:2001 mean (Annex C)"),
        (
            "seat_apparent_mass",
            "fairley_griffin",
            "seated: apparent mass at the seat, normalised",
            "Fairley & Griffin 1989" + ("" if mu is None else f", μ = {mu:.3f} fitted"),
        ),
    )
    for column, (ours, theirs, heading, words) in enumerate(panels):
        top, bottom = axes[0, column], axes[1, column]
        top.plot(f, np.abs(curves[theirs]), label=words, **data)
        top.plot(f, np.abs(curves[ours]), label="calibrated seated body", **model)
        bottom.plot(f, _phase_deg(curves[theirs]), **data)
        bottom.plot(f, _phase_deg(curves[ours]), **model)
        top.set_title(heading, fontsize="medium")
    band = np.abs(curves["iso5982"])
    axes[0, 0].fill_between(
        f, band - 0.05, band + 0.05, color="0.85", linewidth=0, zorder=0, label="ISO 5982 mean ± 0.05"
    )
    at, peak = checks["iso5982_apparent_mass_peak"]
    axes[0, 1].plot(
        [at],
        [peak],
        "D",
        color="tab:red",
        markersize=6,
        label=f"ISO 5982 peak {peak:.2f} at {at:g} Hz\n(as Giacomin quotes it; a check)",
    )
    low, high = checks["standing_band_hz"]
    standing = curves["standing_apparent_mass"]
    for row in (0, 1):
        axes[row, 2].axvspan(
            low,
            high,
            color="tab:green",
            alpha=0.18,
            linewidth=0,
            label=f"stated peak band {low:g}–{high:g} Hz\n(Matsumoto & Griffin 2002)" if row == 0 else None,
        )
    axes[0, 2].plot(f, np.abs(standing), label="calibrated standing body", **model)
    axes[1, 2].plot(f, _phase_deg(standing), **model)
    axes[0, 2].set_title("standing: apparent mass, normalised\n(no measured curve: only the band)", fontsize="medium")
    for column in range(3):
        axes[0, column].set_ylim(bottom=0.0)
        axes[0, column].set_ylabel("modulus (1)")
        axes[1, column].set_ylabel("phase (deg)")
        axes[1, column].set_xlabel("frequency (Hz)")
        axes[0, column].legend(fontsize="small", loc="upper right" if column == 2 else "lower left")
        for ax in axes[:, column]:
            ax.grid(True, alpha=0.3)
            ax.set_xlim(0.0, float(f[-1]))
    fig.suptitle(title or "The calibrated bodies over their data")
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
