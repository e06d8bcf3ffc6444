"""Bode plots and frequency-response figures, in Hz, labelled with segments and units.

Plotting only: the numbers come from :mod:`biodyn_ctrl.dynamics` (which this module
imports; no computing module imports this one). A figure drawn without ``path`` is an
ordinary pyplot figure, so ``plt.show()`` displays it in a script and a notebook shows it;
with ``path`` it is saved (PNG, SVG or PDF according to the suffix) and never enters
pyplot's list of open figures, so a loop writing files leaves nothing open::

    import biodyn_ctrl as bd
    bd.bode(bd.standing_model(), inputs="F_feet", outputs="a_head", path="head.png")

No value that is round-off is drawn (see :func:`biodyn_ctrl.dynamics.frequency_domain.solve.resolved`):
the amplitude and the phase simply stop there, and the frequency axis says where.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.dynamics.frequency_domain.channels import channel_unit
from biodyn_ctrl.dynamics.frequency_domain.grids import frequencies_argument
from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse
from biodyn_ctrl.dynamics.frequency_domain.solve import resolved, ss_response
from biodyn_ctrl.dynamics.systems import as_system, signal_units
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.plots.figures import given_axes, new_figure
from biodyn_ctrl.plots.labels import grid as _grid
from biodyn_ctrl.plots.labels import pretty_unit, signal_description
from biodyn_ctrl.plots.labels import wrapped_title as _title
from biodyn_ctrl.plots.response_plots import plot_response
from biodyn_ctrl.validation import FIGURE_SUFFIXES as _FIGURE_SUFFIXES
from biodyn_ctrl.validation import figure_path

__all__ = ["FIGURE_SUFFIXES", "bode", "plot_frequency_response", "signal_description", "pretty_unit", "new_figure"]

#: File suffixes :func:`bode` and :func:`plot_frequency_response` can save to.
FIGURE_SUFFIXES = _FIGURE_SUFFIXES

#: What each of the Axes given to :func:`bode` as ``ax=`` shows.
_BODE_AXES = ("amplitude", "phase")


def _axes_pair(figure, ax, with_phase: bool, path, legend_rows: int):
    if ax is not None:
        axes = given_axes(ax, _BODE_AXES)
        return axes[0].figure, axes[0], (axes[1] if len(axes) == 2 else None)
    height = (6.0 if with_phase else 4.0) + 0.25 * legend_rows
    fig = figure if figure is not None else new_figure((7.0, height), path)
    if not isinstance(fig, Figure):
        raise BiodynError("figure", type(fig).__name__, "must be a matplotlib.figure.Figure")
    if with_phase:
        mag_ax, phase_ax = fig.subplots(2, 1, sharex=True)
        return fig, mag_ax, phase_ax
    return fig, fig.subplots(), None


def _from_system(model_or_system, inputs, outputs, freqs_hz, excitation):
    """Frequencies (Hz), values and rounding-error bounds ``(outputs, inputs, k)`` of a system's channels."""
    system = as_system(model_or_system, excitation=excitation, inputs=inputs, outputs=outputs)
    inputs, outputs = list(system.input_labels), list(system.output_labels)
    f = frequencies_argument(freqs_hz, model_or_system)  # a model's whole-body band, refined at light modes
    values, bounds = ss_response(system, 2 * np.pi * f, error_bound=True)
    units = {(o, i): channel_unit(signal_units(o, "1"), signal_units(i, "1")) for o in outputs for i in inputs}
    # a model's own name in titles ("Table 4.1"), not its python-control identifier ("Table 4_1")
    name = str(model_or_system.name) if is_model(model_or_system) else system.name
    return f, values, bounds, inputs, outputs, units, name


def _hidden_note(f: np.ndarray, shown: np.ndarray) -> str:
    """Words for the frequency axis saying where round-off was left out, or ``""``."""
    hidden = ~shown.reshape(-1, f.size).all(axis=0)
    if not hidden.any():
        return ""
    lo, hi = float(f[hidden].min()), float(f[hidden].max())
    span = (lo <= f) & (f <= hi)
    partly = "in parts of the range " if hidden[span].sum() < span.sum() else ""
    where = f"{lo:.4g} Hz" if lo == hi else f"{lo:.4g}–{hi:.4g} Hz"
    return f"\n(round-off, not drawn: {partly}{where})"


def bode(
    model_or_system,
    inputs=None,
    outputs=None,
    freqs_hz=None,
    *,
    excitation: str | None = None,
    phase: bool = True,
    dB: bool = False,
    title: str | None = None,
    figure: Figure | None = None,
    ax=None,
    path=None,
) -> Figure:
    """Bode plot (amplitude and phase against frequency in Hz) of chosen channels.

    Parameters
    ----------
    model_or_system : control.StateSpace, LumpedModel or FrequencyResponse
        Named system (``s`` in rad/s inside), or a model, made into one by
        :func:`~biodyn_ctrl.dynamics.systems.as_system`. A computed response (:func:`~biodyn_ctrl.apparent_mass`,
        :func:`~biodyn_ctrl.transmissibility` ...) is drawn on its own frequencies with
        its quantity and unit in words (kg for an apparent mass, 1 for a transmissibility;
        :func:`~biodyn_ctrl.plots.response_plots.plot_response`).
    inputs, outputs : str or sequence of str, optional
        Signal names, e.g. ``"F_feet"`` and ``"a_head"``; default all. Every
        input/output pair is drawn, overlaid.
    freqs_hz : None, tuple (fmin, fmax) or list/array
        Frequencies in Hz. Default: for a body model its whole-body band, 0.5-80 Hz
        (``model.frequency_band_hz``); for any other system from half the lowest to twice
        the highest mode frequency, widened to whole decades. A range (the default or a
        tuple) gets 500 log-spaced points plus dense points at every lightly damped mode,
        so that peaks are drawn at their true height.
    excitation : {"force", "base"}, optional
        For a model: default inferred from ``inputs`` (``F_…``: force, ``a_base``: base),
        and ``"base"``, the platform under the body, when no input is named
        (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`).
    phase : bool
        Draw the phase (degrees, unwrapped) below the amplitude.
    dB : bool
        Amplitude in dB (20·log10) instead of a logarithmic axis.
    title : str, optional
        Default: the channel in words, e.g. "head acceleration per force on feet".
    figure : matplotlib.figure.Figure, optional
        A figure to draw into (gets new subplots).
    ax : Axes or (Axes, Axes), optional
        Axes to draw into: amplitude, and phase (a list, tuple or array of two on one
        figure, e.g. ``fig.subplots(2, 1, sharex=True)``); one Axes draws the amplitude only.
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file; the figure is then not a pyplot
        figure (nothing is left open). Without it, the figure is a pyplot figure that
        ``plt.show()`` displays.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    BiodynError
        For unknown signal names, bad frequencies, an unknown file suffix or an ``ax`` that
        is not one or two matplotlib Axes.

    Notes
    -----
    Values that are round-off are not drawn, in amplitude or phase. For a system each value
    comes with the bound on its rounding error (:func:`~biodyn_ctrl.dynamics.frequency_domain.solve.ss_response`);
    a value whose bound exceeds 1e-3 of it is left out, and the frequency axis names the range
    left out. A FrequencyResponse carries no bound, so there a value below 1e-12 of its
    channel's peak is left out (:func:`~biodyn_ctrl.plots.response_plots.plot_response`).

    Examples
    --------
    >>> import control
    >>> osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[400, 2]], [[0]],
    ...                  inputs=["a_base"], outputs=["a_m"], states=["z_m", "zdot_m"])
    >>> fig = bode(osc, freqs_hz=(0.5, 40))
    >>> fig.axes[0].get_ylabel(), fig.axes[1].get_ylabel(), fig.axes[1].get_xlabel()
    ('|a_m / a_base| (1)', 'phase (deg)', 'frequency (Hz)')

    A named response is drawn in its unit:

    >>> import biodyn_ctrl as bd
    >>> body = bd.standing_model()
    >>> fig = bode(bd.apparent_mass(body, np.geomspace(0.5, 80, 200)))
    >>> fig.axes[0].get_ylabel(), fig.axes[0].get_title()
    ('apparent mass (kg)', 'apparent mass')
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    if isinstance(model_or_system, FrequencyResponse):  # a computed response: apparent mass, transmissibility ...
        if freqs_hz is not None or ax is not None or dB:
            raise BiodynError(
                "freqs_hz" if freqs_hz is not None else "ax" if ax is not None else "dB",
                freqs_hz if freqs_hz is not None else ax if ax is not None else dB,
                "a FrequencyResponse is drawn on its own frequencies, into a figure of its own, "
                "logarithmically; compute it on the frequencies you want",
            )
        return plot_response(model_or_system, outputs=outputs, phase=phase, title=title, figure=figure, path=path)
    path = figure_path(path)
    if ax is not None:  # checked before the response is computed
        given_axes(ax, _BODE_AXES)
    f, values, bounds, inputs, outputs, units, name = _from_system(
        model_or_system, inputs, outputs, freqs_hz, excitation
    )
    shown = resolved(values, bounds)
    n_channels = len(inputs) * len(outputs)
    legend_rows = 0 if n_channels == 1 else -(-n_channels // 2)
    fig, mag_ax, phase_ax = _axes_pair(figure, ax, phase, path, legend_rows)

    unit_set = {pretty_unit(u) for u in units.values()}
    single_unit = unit_set.pop() if len(unit_set) == 1 else None
    handles = []
    for a, out in enumerate(outputs):
        for b, inp in enumerate(inputs):
            h, ok = values[a, b], shown[a, b]
            label = f"|{out} / {inp}|"
            if single_unit is None:
                label += f" ({pretty_unit(units[out, inp])})"
            amplitude = np.where(ok, np.abs(h), np.nan)
            if dB:
                with np.errstate(divide="ignore", invalid="ignore"):
                    amplitude = 20 * np.log10(amplitude)
            (line,) = mag_ax.plot(f, amplitude, label=label)
            handles.append(line)
            if phase_ax is not None:
                degrees = np.full(f.shape, np.nan)
                degrees[ok] = np.degrees(np.unwrap(np.angle(h[ok])))
                phase_ax.plot(f, degrees, color=line.get_color(), label=label)
    if n_channels == 1:
        ylabel = f"|{outputs[0]} / {inputs[0]}|"
        unit_text = single_unit
    else:
        ylabel = "amplitude"
        unit_text = single_unit if single_unit is not None else "units in legend"
    mag_ax.set_ylabel(f"{ylabel} (dB re 1 {unit_text})" if dB and single_unit else f"{ylabel} ({unit_text})")
    mag_ax.set_xscale("log")
    if not dB:
        mag_ax.set_yscale("log")
    _grid(mag_ax)
    if n_channels > 1:
        if ax is None:  # our own figure: the legend below the axes, never over the curves
            fig.legend(handles=handles, loc="outside lower center", ncols=min(n_channels, 2), fontsize="small")
        else:
            mag_ax.legend(fontsize="small")
    mag_ax.set_title(_title(title if title is not None else _default_title(name, inputs, outputs)))
    bottom = phase_ax if phase_ax is not None else mag_ax
    if phase_ax is not None:
        phase_ax.set_ylabel("phase (deg)")
        phase_ax.set_xscale("log")
        _grid(phase_ax)
    bottom.set_xlabel("frequency (Hz)" + _hidden_note(f, shown))
    if path is not None:
        fig.savefig(path)
    return fig


def _default_title(name: str, inputs: list[str], outputs: list[str]) -> str:
    per = " and per ".join(signal_description(i) for i in inputs)
    if len(outputs) == 1:
        channel = f"{signal_description(outputs[0])} per {per}"
    elif len(inputs) == 1:
        channel = f"response to {signal_description(inputs[0])}"
    else:
        channel = f"{len(inputs) * len(outputs)} channels"
    return f"{name}: {channel}" if (len(inputs) * len(outputs) > 1 and name) else channel


def plot_frequency_response(
    freqs_hz,
    curves: Mapping[str, object],
    ylabel: str,
    title: str,
    path=None,
    *,
    logy: bool = True,
    ax=None,
) -> Figure:
    """Overlaid amplitude curves against frequency in Hz (e.g. one segment, two load cases).

    Parameters
    ----------
    freqs_hz : array_like
        Frequencies in Hz, shape ``(k,)``.
    curves : mapping of str to array_like
        Legend label → amplitude, each of shape ``(k,)`` (complex values are
        plotted as their magnitude).
    ylabel : str
        Amplitude label with unit, e.g. ``"|a_head / F_feet| ((m/s²)/N)"``.
    title : str
        Figure title.
    path : str or Path, optional
        Save to this ``.png``, ``.svg`` or ``.pdf`` file (then not a pyplot figure, as
        :func:`bode`).
    logy : bool
        Logarithmic amplitude axis; zeros and values below 1e-12 of a curve's peak are not drawn.
    ax : Axes, optional
        Axes to draw into; default a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    BiodynError
        For no curves, a curve whose length differs from ``freqs_hz``, bad
        frequencies, an unknown file suffix or an ``ax`` that is not a matplotlib Axes.

    Examples
    --------
    >>> f = np.array([1.0, 2.0, 4.0])
    >>> fig = plot_frequency_response(f, {"standing": [1, 3, 2], "seated": [1, 2, 1]},
    ...                               "|a_head / F_feet| ((m/s²)/N)", "head")
    >>> [line.get_label() for line in fig.axes[0].get_lines()]
    ['standing', 'seated']
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    path = figure_path(path)
    f = np.asarray(freqs_hz, dtype=float).ravel()
    if f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0.0) or np.any(np.diff(f) <= 0.0):
        raise BiodynError("freqs_hz", freqs_hz, "frequencies in Hz must be positive, finite and increasing")
    if not isinstance(curves, Mapping) or not curves:
        raise BiodynError("curves", curves, "give a mapping of legend label to amplitude array")
    own = ax is None
    if own:
        fig = new_figure((7.0, 4.0 + 0.25 * -(-len(curves) // 2)), path)
        ax = fig.subplots()
    else:
        (ax,) = given_axes(ax)
        fig = ax.figure
    handles = []
    for label, values in curves.items():
        amplitude = np.abs(np.asarray(values)).ravel()
        if amplitude.shape != f.shape:
            raise BiodynError(
                f"curves[{label!r}]", f"{amplitude.size} values", f"must have one value per frequency ({f.size})"
            )
        if logy:  # zeros (and round-off, below 1e-12 of the curve's peak) are not data
            amplitude = np.where(resolved(amplitude), amplitude, np.nan)
        handles += ax.plot(f, amplitude, label=str(label))
    ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(ylabel)
    ax.set_title(_title(title))
    _grid(ax)
    if own:  # the legend below the axes, never over the curves
        fig.legend(handles=handles, loc="outside lower center", ncols=min(len(handles), 2), fontsize="small")
    else:
        ax.legend(fontsize="small")
    if path is not None:
        fig.savefig(path)
    return fig
