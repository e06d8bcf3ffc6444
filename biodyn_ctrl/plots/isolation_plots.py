"""Figures of isolation: passive vs skyhook vs an active design, and the block diagram.

* :func:`plot_isolation` -- the transmissibility from the floor to the target (the head)
  and the ISO-weighted one, for the three strategies of an
  :class:`~biodyn_ctrl.design.isolation_design.ActiveIsolation`;
* :func:`plot_block_diagram` -- the block diagram that :func:`~biodyn_ctrl.design.mounting.mount`
  and :func:`~biodyn_ctrl.design.isolation_design.active_isolation` build, with the signal
  names of the blocks.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import FancyBboxPatch

from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.dynamics.frequency_domain.solve import ss_response
from biodyn_ctrl.exposure.weightings import weighting_factor
from biodyn_ctrl.plots.figures import new_figure
from biodyn_ctrl.plots.labels import signal_description
from biodyn_ctrl.validation import figure_path

__all__ = ["plot_isolation", "plot_block_diagram"]

_METHOD_NAMES = {"lqr": "LQR", "lqg": "LQG", "h2": "H2", "hinf": "H∞"}


def plot_isolation(design, *, band_hz=None, path=None) -> Figure:
    """Transmissibility floor → target of passive, skyhook and the design, plain and weighted.

    Parameters
    ----------
    design : ActiveIsolation
        From :func:`~biodyn_ctrl.design.isolation_design.active_isolation`.
    band_hz : (float, float), optional
        Frequency range, Hz; default the band of the design's floor spectrum.
    path : str or Path, optional
        Save to ``.png``, ``.svg`` or ``.pdf``.

    Returns
    -------
    matplotlib.figure.Figure
        Top: ``|a_target / a_floor|`` (1); bottom: the same times the weighting factor.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> from biodyn_ctrl.design.blocks import actuator, isolator
    >>> from biodyn_ctrl.design.isolation_design import active_isolation
    >>> body = LumpedModel({"trunk": 50.0, "head": 5.0}, [("head", "trunk", 4e4), ("trunk", "ground", 6e4)],
    ...                    [("head", "trunk", 200.0), ("trunk", "ground", 600.0)])
    >>> fig = plot_isolation(active_isolation(body, isolator(20.0, 2e4, 300.0, actuator=actuator(50.0))))
    >>> [line.get_label() for line in fig.axes[0].get_lines()]
    ['passive', 'skyhook', 'LQR']
    """
    path = figure_path(path)
    freqs = design.floor_psd[0]
    lo, hi = (max(freqs[0], 0.1), freqs[-1]) if band_hz is None else band_hz
    grid = frequency_grid(lo, hi, points=600, resolve=design.passive)  # log-spaced, dense at light modes
    factor = weighting_factor(design.weighting, grid)
    fig = new_figure((7.0, 6.0), path)
    top, bottom = fig.subplots(2, 1, sharex=True)
    name = _METHOD_NAMES.get(design.method, design.method)
    for label, system in (("passive", design.passive), ("skyhook", design.skyhook), (name, design.closed_loop)):
        i = system.output_labels.index(design.target)
        channel = system[i, system.input_labels.index("a_floor")]
        t = np.abs(ss_response(channel, 2 * np.pi * grid)[0, 0])
        top.plot(grid, t, label=label)
        bottom.plot(grid, t * factor, label=label)
    where = signal_description(design.target).removesuffix(" acceleration")
    top.set_ylabel(f"transmissibility to {where} (1)")
    bottom.set_ylabel(f"{design.weighting}-weighted transmissibility (1)")
    for ax in (top, bottom):
        ax.set_xscale("log")
        ax.set_yscale("log")
        peak = max(float(np.max(line.get_ydata())) for line in ax.get_lines())
        ax.set_ylim(bottom=1e-3 * peak, top=2.0 * peak)  # below a thousandth of the peak: nothing to judge
        ax.grid(True, which="both", alpha=0.3)
    top.legend(fontsize="small", loc="lower left")
    top.set_title(f"floor to {where}: passive, skyhook and {name}")
    bottom.set_xlabel("frequency (Hz)")
    if path is not None:
        fig.savefig(path)
    return fig


def _box(ax, x, y, w, h, text, colour):
    ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.02", fc=colour, ec="0.2", lw=1.2))
    ax.text(x, y, text, ha="center", va="center", fontsize=9)


def _arrow(ax, start, end, label=None, *, offset=(0.0, 0.035), ha="center"):
    ax.annotate("", xy=end, xytext=start, arrowprops=dict(arrowstyle="-|>", lw=1.1, color="0.15", shrinkA=0, shrinkB=0))
    if label:
        mid = ((start[0] + end[0]) / 2 + offset[0], (start[1] + end[1]) / 2 + offset[1])
        ax.text(*mid, label, ha=ha, va="bottom", fontsize=8, family="monospace")


def plot_block_diagram(path=None) -> Figure:
    """The isolation block diagram: floor, support with actuator, body, weighting, controller.

    Parameters
    ----------
    path : str or Path, optional
        Save to ``.png``, ``.svg`` or ``.pdf``.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_block_diagram()
    >>> sorted(t.get_text() for t in fig.axes[0].texts if t.get_text().startswith("a_floor"))
    ['a_floor']
    """
    path = figure_path(path)
    fig = new_figure((8.0, 3.6), path)
    ax = fig.subplots()
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.axis("off")
    _box(ax, 0.30, 0.66, 0.2, 0.2, "support\nisolator / seat\n(blocks.isolator)", "#dbe9f6")
    _box(ax, 0.65, 0.66, 0.2, 0.2, "body\nLumpedModel\n.to_statespace('base')", "#f6e3db")
    _box(ax, 0.30, 0.2, 0.2, 0.16, "controller K\n(LQR, LQG, H2, Hinf,\nskyhook)", "#e4f2dc")
    _box(ax, 0.87, 0.3, 0.16, 0.14, "weighting\nWk (ISO 8041-1)", "#eeeeee")
    ax.text(0.04, 0.66, "a_floor", ha="center", va="center", fontsize=9, family="monospace")
    _arrow(ax, (0.09, 0.66), (0.20, 0.66))
    _arrow(ax, (0.40, 0.70), (0.55, 0.70), "a_base")
    _arrow(ax, (0.55, 0.62), (0.40, 0.62), "F_base", offset=(0.0, -0.075))
    ax.plot([0.75, 0.87], [0.66, 0.66], color="0.15", lw=1.1)
    ax.text(0.81, 0.68, "a_head", ha="center", va="bottom", fontsize=8, family="monospace")
    ax.text(
        0.805,
        0.9,
        "outputs: a_<segment>, z_<segment>,\nF_base, a_base, z_isolator, F_floor",
        ha="center",
        va="center",
        fontsize=8,
        family="monospace",
    )
    _arrow(ax, (0.87, 0.66), (0.87, 0.37))
    _arrow(ax, (0.87, 0.23), (0.87, 0.08), "a_w", offset=(0.012, -0.02), ha="left")
    _arrow(ax, (0.30, 0.56), (0.30, 0.28), "a_base_meas, z_isolator_meas", offset=(0.012, 0.0), ha="left")
    ax.plot([0.20, 0.14, 0.14], [0.2, 0.2, 0.6], color="0.15", lw=1.1)
    _arrow(ax, (0.14, 0.6), (0.20, 0.6))
    ax.text(0.13, 0.4, "u_act", ha="right", va="center", fontsize=8, family="monospace")
    ax.set_title("biodyn_ctrl.mount(body, support) and active_isolation(...): signals by name", fontsize=10)
    if path is not None:
        fig.savefig(path)
    return fig
