"""The figure of the models over what is stated: panels, scales, the stated marks, labels and bad input."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.patches import Polygon

from biodyn_ctrl import BiodynError
from biodyn_ctrl.plots.comparison_plots import plot_calibrated_comparison, plot_measured_comparison
from biodyn_ctrl.reproduction import calibrated_comparison as cc
from biodyn_ctrl.reproduction import measured_comparison as mc


@pytest.fixture(scope="module")
def drawn(tmp_path_factory):
    models = mc.comparison_models()
    curves = mc.comparison_curves(models, points=200)
    table = mc.comparison_table(models, curves)
    path = tmp_path_factory.mktemp("fig") / "comparison.png"
    fig = plot_measured_comparison(curves, mc.stated_values(), labels=mc.curve_labels(table), path=path)
    return fig, path, curves


def _legend_texts(fig) -> list[str]:
    return [t.get_text() for legend in fig.legends for t in legend.get_texts()]


def test_three_panels_with_units_and_log_axes(drawn):
    fig, path, _ = drawn
    assert path.read_bytes()[:4] == b"\x89PNG"
    axes = fig.axes
    assert [ax.get_ylabel() for ax in axes] == [
        "normalised apparent mass (1)",
        "head transmissibility (1)",
        "absorbed power / mass\n(W/(m/s²)² per kg)",
    ]
    assert all(ax.get_xscale() == "log" and ax.get_yscale() == "log" for ax in axes)
    assert axes[-1].get_xlabel() == "frequency (Hz)" and axes[-1].get_xlim() == pytest.approx((0.5, 40.0))
    assert not any(ax.get_legend() for ax in axes)  # one legend below the panels, none over a curve


def test_stated_values_are_drawn_where_stated(drawn):
    fig, _, _ = drawn
    stated = mc.stated_values()

    def spans(ax):
        out = []
        for patch in ax.patches:
            xs = (
                patch.get_xy()[:, 0]
                if isinstance(patch, Polygon)
                else [patch.get_x(), patch.get_x() + patch.get_width()]
            )
            out.append((min(xs), max(xs)))
        return out

    assert spans(fig.axes[0]) == [pytest.approx(stated["apparent_mass_band"])]
    assert spans(fig.axes[2]) == [pytest.approx(stated["absorbed_power_band"])]
    vertical = sorted(line.get_xdata()[0] for line in fig.axes[1].get_lines() if line.get_linestyle() == ":")
    assert vertical == list(stated["head_resonances"])
    texts = _legend_texts(fig)
    for source in ("Matsumoto & Griffin 2002", "Garg & Ross 1976", "Nawayseh & Hamdan 2020"):
        assert any(source in t for t in texts), source


def test_every_model_in_every_panel_labelled_with_its_source(drawn):
    fig, _, curves = drawn
    texts = _legend_texts(fig)
    for name in curves:
        assert sum(t.startswith(f"{name}: fundamental") for t in texts) == 1, name
        for ax in fig.axes:
            assert any(line.get_label().startswith(f"{name}:") for line in ax.get_lines()), name
    assert any("SEATED spine" in t for t in texts)


def test_bad_input():
    stated = mc.stated_values()
    with pytest.raises(BiodynError, match="curves"):
        plot_measured_comparison({}, stated)
    with pytest.raises(BiodynError, match="missing columns"):
        plot_measured_comparison({"m": pd.DataFrame({"x": [1.0]})}, stated)
    good = {"m": pd.DataFrame({c: [1.0, 2.0] for c in mc.CURVE_COLUMNS}, index=[1.0, 2.0])}
    with pytest.raises(BiodynError):
        plot_measured_comparison(good, stated, path="figure.jpg")


def test_calibrated_figure_draws_each_body_over_its_data(tmp_path):
    """Six panels on linear axes; each measured curve and each model curve where it belongs; the checks marked."""
    curves, checks = cc.calibrated_curves(points=120), cc.stated_checks()
    path = tmp_path / "calibrated.png"
    fig = plot_calibrated_comparison(curves, checks, path=path)
    assert path.read_bytes()[:4] == b"\x89PNG"
    assert len(fig.axes) == 6
    assert all(ax.get_xscale() == "linear" and ax.get_yscale() == "linear" for ax in fig.axes)
    assert [ax.get_ylabel() for ax in fig.axes] == ["modulus (1)"] * 3 + ["phase (deg)"] * 3
    head, seat = fig.axes[0], fig.axes[1]
    labels = [line.get_label() for line in head.get_lines()]
    assert labels == ["ISO 5982:2001 mean (Annex C)", "calibrated seated body"]
    np.testing.assert_allclose(head.get_lines()[0].get_ydata(), np.abs(curves["iso5982"]))
    assert any(line.get_label().startswith("ISO 5982 peak 1.50 at 4 Hz") for line in seat.get_lines())
    band = fig.axes[2].patches[0]
    xs = band.get_xy()[:, 0] if isinstance(band, Polygon) else [band.get_x(), band.get_x() + band.get_width()]
    assert (min(xs), max(xs)) == pytest.approx(checks["standing_band_hz"])
    assert head.get_ylim()[1] >= np.abs(curves["iso5982"]).max() + 0.05  # the peak and its tolerance band show
    with pytest.raises(BiodynError, match="missing"):
        plot_calibrated_comparison({"freqs_hz": [1.0]}, checks)
