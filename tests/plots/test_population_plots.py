"""The population figure: one histogram per column, percentiles marked and stated, units on the axes."""

import numpy as np
import pytest

from biodyn_ctrl import BiodynError, plot_population, population
from biodyn_ctrl.plots.population_plots import DEFAULT_COLUMNS


@pytest.fixture(scope="module")
def table():
    return population(300, seed=6)


def test_default_panels_and_percentiles(table, tmp_path):
    fig = plot_population(table, path=tmp_path / "pop.png")
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert [ax.get_xlabel() for ax in visible] == list(DEFAULT_COLUMNS)
    assert all(ax.get_ylabel() == "subjects" for ax in visible)
    masses = table["body_mass (kg)"]
    lines = [line.get_xdata()[0] for line in visible[0].get_lines()]
    np.testing.assert_allclose(lines, np.percentile(masses, [5, 50, 95]))
    assert f"P50 {np.percentile(masses, 50):.4g}" in visible[0].get_title()
    assert sum(patch.get_height() for patch in visible[0].patches) == len(table)  # every subject counted once
    assert (tmp_path / "pop.png").stat().st_size > 10_000
    assert fig.texts[0].get_text() == "population of 300 subjects, model: standing"


def test_bad_arguments(table):
    with pytest.raises(BiodynError, match="not in the table"):
        plot_population(table, ["weight"])
    with pytest.raises(BiodynError, match="bins"):
        plot_population(table, bins=0)
    with pytest.raises(BiodynError, match="figure files"):
        plot_population(table, path="pop.gif")
    with pytest.raises(BiodynError, match="non-empty"):
        plot_population(table.iloc[:0])
