"""The figure of a fit: measured points against the fitted model, magnitude and (where measured) phase.

Drawing only: the numbers come from :class:`biodyn_ctrl.studies.fitting.FitResult`, whose
:meth:`~biodyn_ctrl.studies.fitting.FitResult.plot` calls :func:`plot_fit`, and from
:class:`biodyn_ctrl.studies.joint_fit.JointFitResult` (:func:`plot_targets`, one column per curve). The fitted curve is
drawn on a fine grid refined around the model's lightly damped modes, so its peaks show their
true height; the measured values are drawn as points.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from biodyn_ctrl.dynamics.files.measured_files import QUANTITY_WORDS
from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.plots.figures import new_figure
from biodyn_ctrl.validation import figure_path

__all__ = ["plot_fit", "fit_label", "plot_targets", "plot_peak_fit"]


def _quantity_words(result) -> str:
    words = QUANTITY_WORDS[result.quantity][0]
    if result.quantity == "transmissibility":
        words = f"{(result.output or 'head').replace('_', ' ')} transmissibility"
    return words


_NICE_HZ = (0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0)


def _frequency_ticks(ax, low: float, high: float) -> None:
    """Plain-number ticks (0.5, 1, 2, 5 … Hz) on a logarithmic frequency axis, not powers of ten."""
    ticks = [t for t in _NICE_HZ if low * (1 - 1e-9) <= t <= high * (1 + 1e-9)]
    if len(ticks) >= 2:
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.set_xticks([], minor=True)


def _phases(measured, curve) -> tuple[np.ndarray, np.ndarray]:
    """Unwrapped phases in degrees, the model's on the measured branch (a multiple of 360° apart at most)."""
    measured_phase = np.degrees(np.unwrap(np.angle(measured)))
    model_phase = np.degrees(np.unwrap(np.angle(curve)))
    return measured_phase, model_phase + 360.0 * np.round((measured_phase[0] - model_phase[0]) / 360.0)


def fit_label(result) -> str:
    """The legend text of the fitted curve: each parameter with its standard error.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> fit_label(SimpleNamespace(parameters={"k": 5e4}, standard_errors={"k": 120.0}))
    'fitted: k = 5e+04 ± 120'
    """
    parts = [f"{name} = {value:.4g} ± {result.standard_errors[name]:.3g}" for name, value in result.parameters.items()]
    return "fitted: " + "\n".join(parts)


def plot_fit(result, path=None, *, title: str | None = None, points: int = 400, data_label: str = "measured") -> Figure:
    """Measured against fitted: the magnitude, and below it the phase when the data had one.

    Parameters
    ----------
    result : FitResult
        From :func:`biodyn_ctrl.fit`.
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file.
    title : str, optional
        Default: the quantity and the relative residual r.m.s.
    points : int
        Points of the fitted curve's base grid (refined at light modes).
    data_label : str
        Legend text of the data points; default ``"measured"`` (say ``"target"`` when the
        data are not a measurement).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from biodyn_ctrl import LumpedModel, fit
    >>> from biodyn_ctrl.studies.fitting import quantity_response
    >>> body = lambda k: LumpedModel({"m": 60.0}, [("m", "ground", k)], [("m", "ground", 900.0)])
    >>> f = np.linspace(1, 12, 12)
    >>> result = fit(body, f, quantity_response(body(4e4), f)[0].complex("F_base"), {"k": (2e4, 1e3, 1e6)})
    >>> fig = plot_fit(result)
    >>> fig.axes[0].get_ylabel(), fig.axes[1].get_ylabel(), fig.axes[1].get_xlabel()
    ('apparent mass (kg)', 'phase (deg)', 'frequency (Hz)')
    """
    path = figure_path(path)
    freqs = np.asarray(result.freqs_hz, dtype=float)
    positive = freqs[freqs > 0]
    low = positive[0] if positive.size else 0.1
    log_x = positive.size > 0 and freqs[-1] / low > 30
    spacing = "log" if log_x else "linear"
    start = low if log_x else freqs[0]
    grid = frequency_grid(start, freqs[-1], points=points, spacing=spacing, resolve=result.model)
    curve = result.fitted(grid).complex(result.signal)
    measured = np.asarray(result.measured)
    with_phase = bool(np.iscomplexobj(measured))

    fig = new_figure((7.0, 6.0 if with_phase else 4.2), path)
    axes = fig.subplots(2, 1, sharex=True) if with_phase else [fig.subplots()]
    mag_ax = axes[0]
    words, unit = _quantity_words(result), QUANTITY_WORDS[result.quantity][1]
    mag_ax.plot(freqs, np.abs(measured), "o", color="black", markersize=4, label=data_label)
    mag_ax.plot(grid, np.abs(curve), "-", color="tab:blue", label=fit_label(result))
    mag_ax.set_ylabel(f"{words} ({unit})")
    mag_ax.set_ylim(bottom=0)
    mag_ax.legend(fontsize="small", loc="best")
    if title is None:
        state = "" if result.success else " (did not converge)"
        title = f"{words[0].upper()}{words[1:]} fitted{state}: residual r.m.s. {100 * result.residual_rms:.2g} %"
    mag_ax.set_title(title)
    if with_phase:
        phase_ax = axes[1]
        measured_phase, model_phase = _phases(measured, curve)
        phase_ax.plot(freqs, measured_phase, "o", color="black", markersize=4, label=data_label)
        phase_ax.plot(grid, model_phase, "-", color="tab:blue", label="fitted")
        phase_ax.set_ylabel("phase (deg)")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        if log_x:
            ax.set_xscale("log")
            _frequency_ticks(ax, low, freqs[-1])
    axes[-1].set_xlabel("frequency (Hz)")
    if path is not None:
        fig.savefig(path)
    return fig


def plot_targets(
    result, path=None, *, title: str | None = None, points: int = 400, data_label: str = "measured"
) -> Figure:
    """A joint fit: one column per target, its magnitude above and (where measured) its phase below.

    Parameters
    ----------
    result : JointFitResult
        From :func:`biodyn_ctrl.fit_targets`.
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file.
    title : str, optional
        Default: each target's relative residual r.m.s.
    points : int
        Points of each fitted curve.
    data_label : str
        Legend text of the data points.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from biodyn_ctrl import LumpedModel, apparent_mass
    >>> from biodyn_ctrl.studies.joint_fit import FitTarget, fit_targets
    >>> body = lambda k: LumpedModel({"m": 60.0}, [("m", "ground", k)], [("m", "ground", 900.0)])
    >>> f = np.linspace(1, 12, 12)
    >>> result = fit_targets(body, [FitTarget(f, apparent_mass(body(4e4), f).complex("F_base"))], {"k": (2e4, 1e3, 1e6)})
    >>> fig = plot_targets(result)
    >>> fig.axes[0].get_ylabel(), fig.axes[1].get_ylabel()
    ('apparent mass (kg)', 'phase (deg)')
    """
    path = figure_path(path)
    fits = list(result.targets)
    phase = any(t.has_phase for t in fits)
    fig = new_figure((4.4 * len(fits) + 1.0, 6.2 if phase else 3.8), path)
    grid = fig.subplots(2 if phase else 1, len(fits), squeeze=False)
    for column, target in enumerate(fits):
        freqs = np.asarray(target.freqs_hz, dtype=float)
        low = freqs[freqs > 0][0] if np.any(freqs > 0) else 0.1
        log_x = freqs[-1] / low > 30
        fine = np.geomspace(low, freqs[-1], points) if log_x else np.linspace(freqs[0], freqs[-1], points)
        curve = target.curve(result.model, fine)
        words, unit = target.target.words_and_unit()
        mag = grid[0, column]
        mag.plot(freqs, np.abs(target.measured), "o", color="black", markersize=3.5, label=data_label)
        mag.plot(fine, np.abs(curve), "-", color="tab:blue", label="fitted")
        mag.set_ylabel(f"{words} ({unit})")
        mag.set_ylim(bottom=0)
        mag.set_title(f"{target.name.replace('_', ' ')}: r.m.s. {100 * target.residual_rms:.2g} %", fontsize="medium")
        mag.legend(fontsize="small", loc="best")
        axes = [mag]
        if phase:
            ax = grid[1, column]
            if target.has_phase:
                measured, fitted = _phases(target.measured, curve)
                ax.plot(freqs, measured, "o", color="black", markersize=3.5, label=data_label)
                ax.plot(fine, fitted, "-", color="tab:blue", label="fitted")
                ax.set_ylabel("phase (deg)")
            else:
                ax.set_axis_off()
            axes.append(ax)
        for ax in axes:
            ax.grid(True, which="both", alpha=0.3)
            if log_x:
                ax.set_xscale("log")
                _frequency_ticks(ax, low, freqs[-1])
        axes[-1].set_xlabel("frequency (Hz)")
    state = "" if result.success else " (did not converge)"
    fig.suptitle(title or f"Joint fit of {len(fits)} curves{state}: all {100 * result.residual_rms:.2g} % r.m.s.")
    if path is not None:
        fig.savefig(path)
    return fig


def plot_peak_fit(result, band_hz, path=None, *, title: str | None = None) -> Figure:
    """A fit to a stated peak band: the normalised apparent mass, the band shaded, the peak marked (linear axes).

    Parameters
    ----------
    result : StandingFit
        From :func:`biodyn_ctrl.fit_calibration` (``"standing"``): ``model``, ``peak_hz``, ``peak_kg``.
    band_hz : (float, float)
        The stated band of the peak, Hz.
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    from biodyn_ctrl.dynamics.frequency_domain.biodynamic import apparent_mass

    path = figure_path(path)
    model = result.model
    f = np.linspace(0.5, 20.0, 800)
    mass = apparent_mass(model, f, normalized=True).complex("F_base")
    fig = new_figure((7.0, 5.6), path)
    top, bottom = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    words = f"stated peak band {band_hz[0]:g}–{band_hz[1]:g} Hz"
    for ax in (top, bottom):
        ax.axvspan(*band_hz, color="tab:green", alpha=0.18, linewidth=0, label=words if ax is top else None)
        ax.grid(True, alpha=0.3)
    top.plot(f, np.abs(mass), color="tab:blue", lw=2, label="calibrated standing body")
    top.plot([result.peak_hz], [result.peak_kg / model.total_mass], "o", color="tab:blue")
    top.annotate(
        f"peak {result.peak_kg / model.total_mass:.3f} at {result.peak_hz:.2f} Hz",
        (result.peak_hz, result.peak_kg / model.total_mass),
        xytext=(12, 4),
        textcoords="offset points",
    )
    top.set_ylabel("apparent mass / static mass (1)")
    top.set_ylim(bottom=0.0, top=1.2 * np.abs(mass).max())
    top.legend(fontsize="small", loc="lower left")
    bottom.plot(f, np.degrees(np.angle(mass)), color="tab:blue", lw=2)
    bottom.set_ylabel("phase (deg)")
    bottom.set_xlabel("frequency (Hz)")
    bottom.set_xlim(0.0, 20.0)
    top.set_title(title or f"Stiffness factor {result.stiffness_factor:.4g}: the peak in the stated band")
    if path is not None:
        fig.savefig(path)
    return fig
