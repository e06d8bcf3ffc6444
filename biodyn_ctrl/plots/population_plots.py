"""Population figures: the spread of chosen columns of a :func:`biodyn_ctrl.population` table.

Plotting only; the numbers come from :func:`biodyn_ctrl.population` and
:func:`biodyn_ctrl.population_summary`. One histogram per column, with the 5th, 50th and
95th percentiles marked (dotted, solid, dashed) and written above it; the column name (with its unit) labels
the axis. Built with the object API (no pyplot), so it works headless.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.plots.figures import new_figure
from biodyn_ctrl.studies.populations import population_model
from biodyn_ctrl.validation import figure_path

__all__ = ["DEFAULT_COLUMNS", "plot_population"]

#: What :func:`plot_population` draws unless told otherwise.
DEFAULT_COLUMNS = (
    "body_mass (kg)",
    "standing_height (m)",
    "natural frequency 1 (Hz)",
    "damping ratio 1",
    "apparent mass peak (kg)",
    "head transmissibility peak (1)",
)
_PERCENTILES = ((5, ":"), (50, "-"), (95, "--"))


def _short(value: float) -> str:
    return f"{value:.4g}"


def plot_population(table, columns=None, *, bins: int = 40, path=None, title: str | None = None) -> Figure:
    """Histograms of population columns with their 5th, 50th and 95th percentiles.

    Parameters
    ----------
    table : pandas.DataFrame
        From :func:`biodyn_ctrl.population`.
    columns : sequence of str, optional
        Numeric columns of ``table`` (default :data:`DEFAULT_COLUMNS`, those present).
    bins : int
        Histogram bins (≥ 1).
    path : str or Path, optional
        Save the figure there (``.png``, ``.svg`` or ``.pdf``).
    title : str, optional
        Default: ``"population of N subjects, model: NAME"``, the body the table was built with.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    BiodynError
        For an empty table, an unknown or non-numeric column, bad ``bins`` or file suffix.

    Examples
    --------
    >>> from biodyn_ctrl import population
    >>> fig = plot_population(population(50, seed=3), ["body_mass (kg)", "natural frequency 1 (Hz)"])
    >>> [ax.get_xlabel() for ax in fig.axes]
    ['body_mass (kg)', 'natural frequency 1 (Hz)']
    >>> fig.axes[0].get_ylabel()
    'subjects'
    """
    import pandas as pd

    path = figure_path(path)
    if not isinstance(table, pd.DataFrame) or len(table) == 0:
        raise BiodynError("table", type(table).__name__, "must be a non-empty population table (a DataFrame)")
    if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or bins < 1:
        raise BiodynError("bins", bins, "must be a whole number ≥ 1")
    chosen = [c for c in DEFAULT_COLUMNS if c in table.columns] if columns is None else list(columns)
    if not chosen:
        raise BiodynError("columns", columns, "name at least one numeric column of the table")
    for column in chosen:
        if column not in table.columns:
            raise BiodynError("columns", column, f"not in the table; it has e.g. {list(table.columns)[-6:]}")
        if not pd.api.types.is_numeric_dtype(table[column]):
            raise BiodynError("columns", column, "is not numeric")
    ncols = min(3, len(chosen))
    nrows = math.ceil(len(chosen) / ncols)
    height = 3.4 * nrows + 0.5
    fig = new_figure((4.4 * ncols, height), path, layout=None)
    fig.subplots_adjust(
        left=0.08 if ncols > 1 else 0.15,
        right=0.97,
        bottom=0.45 / height + 0.05,
        top=1 - 0.95 / height,
        wspace=0.3,
        hspace=0.62,
    )
    axes = np.atleast_1d(fig.subplots(nrows, ncols)).ravel()
    for ax, column in zip(axes, chosen):
        values = np.asarray(table[column], dtype=float)
        values = values[np.isfinite(values)]
        if values.size == 0:
            ax.text(0.5, 0.5, "no finite values", ha="center", va="center", transform=ax.transAxes)
        else:
            ax.hist(values, bins=bins, color="#4c72b0", alpha=0.75)
            marks = []
            for percent, style in _PERCENTILES:
                value = float(np.percentile(values, percent))
                ax.axvline(value, color="black", linestyle=style, linewidth=1.0)
                marks.append(f"P{percent} {_short(value)}")
            ax.set_title("   ".join(marks) + "\n(dotted, solid, dashed)", fontsize="small")
            ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 4), useOffset=False)
        ax.set_xlabel(column)
        ax.set_ylabel("subjects")
        ax.grid(True, alpha=0.3)
    for ax in axes[len(chosen) :]:
        ax.set_visible(False)
    fig.suptitle(
        title if title is not None else f"population of {len(table)} subjects, model: {population_model(table)}"
    )
    if path is not None:
        fig.savefig(path)
    return fig
