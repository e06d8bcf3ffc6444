"""The figure of a fit: measured points against the fitted model, magnitude and (where measured) phase.

Drawing only: the numbers come from :class:`biodyn_ctrl.studies.fitting.FitResult`, whose
:meth:`~biodyn_ctrl.studies.fitting.FitResult.plot` calls :func:`plot_fit`. The fitted curve is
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

__all__ = ["plot_fit", "fit_label"]


def _quantity_words(result) -> str:
    words = QUANTITY_WORDS[result.quantity][0]
    if result.quantity == "transmissibility":
        words = f"{(result.output or 'head').replace('_', ' ')} transmissibility"
    return words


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
        measured_phase = np.degrees(np.unwrap(np.angle(measured)))
        model_phase = np.degrees(np.unwrap(np.angle(curve)))
        model_phase += 360.0 * np.round((measured_phase[0] - model_phase[0]) / 360.0)  # the measured branch
        phase_ax.plot(freqs, measured_phase, "o", color="black", markersize=4, label=data_label)
        phase_ax.plot(grid, model_phase, "-", color="tab:blue", label="fitted")
        phase_ax.set_ylabel("phase (deg)")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        if log_x:
            ax.set_xscale("log")
    axes[-1].set_xlabel("frequency (Hz)")
    if path is not None:
        fig.savefig(path)
    return fig
