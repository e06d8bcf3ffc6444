"""Tests of biodyn_ctrl.reproduction.response_tables: Table 7.1 and Tables 7.2/7.3 of the Chapter 7 report."""

from __future__ import annotations

import numpy as np
import pytest

from biodyn_ctrl import LumpedModel
from biodyn_ctrl.body.standing import DOFS, standing_model, thesis_model
from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.dynamics.modes.modal import damped_modes
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.reproduction.response_tables import (
    SEGMENT_COLUMNS,
    harmonic_response,
    natural_frequency_table,
    response_comparison,
    response_table,
    thesis_data_table,
    thesis_response_table,
)


@pytest.fixture(scope="module")
def published():
    return thesis_model()


@pytest.fixture(scope="module")
def computed():
    return standing_model()


def _spring(model, label):
    return next(e.value for e in model.springs if e.label == label)


def test_the_report_grid_and_its_errors():
    """The report's coarse grid is the one builder's: 0-40 Hz in 2 Hz steps, refused where a step does not fit."""
    assert frequency_grid(0, 40).tolist() == [float(f) for f in range(0, 41, 2)]
    assert frequency_grid(1, 2, 0.25).tolist() == [1.0, 1.25, 1.5, 1.75, 2.0]
    for args, field in (
        ((0, 40, -2), "step"),
        ((0, 40, 0), "step"),
        ((10, 5, 1), "fmax"),
        ((0, 40, 3), "step"),
        ((-1, 40, 1), "fmin"),
    ):
        with pytest.raises(BiodynError) as err:
            frequency_grid(*args)
        assert err.value.field == field


def test_harmonic_response_equals_python_control(published):
    f = np.array([0.0, 3.0, 17.5])
    x = harmonic_response(published, "F_hands", f, amplitude_n=100.0)
    system = to_statespace(published, inputs=["F_hands"], outputs=["x_head", "x_right_foot"])
    for k, freq in enumerate(f):  # python-control evaluates one frequency per call
        expected = 100.0 * np.asarray(system(2j * np.pi * freq)).ravel()
        np.testing.assert_allclose(x[k, [DOFS.index("head"), DOFS.index("right_foot")]], expected, rtol=1e-9)
    with pytest.raises(BiodynError, match="input"):
        harmonic_response(published, "F_nose", f)
    with pytest.raises(BiodynError, match="freqs_hz"):
        harmonic_response(published, "F_feet", [-1.0])


@pytest.mark.parametrize("make", [thesis_model, standing_model])
def test_zero_hz_rows_are_statics(make):
    """100 N on each foot: all masses ride on the ground springs, 200/(K15+K16) for every dof."""
    model = make()
    feet = response_table(model, "F_feet", [0.0])
    expected_mm = 1e3 * 200.0 / (_spring(model, "K15") + _spring(model, "K16"))
    np.testing.assert_allclose(feet.iloc[0].to_numpy(), expected_mm, rtol=1e-9)
    # 100 N on each hand: the same ground deflection at the feet, the arms stretched by 100/K4 + 100/K6 on top
    hands = response_table(model, "F_hands", [0.0]).iloc[0]
    assert hands["X14=X15 feet (mm)"] == pytest.approx(expected_mm, rel=1e-9)
    stretch = 1e3 * (100.0 / _spring(model, "K4") + 100.0 / _spring(model, "K6"))
    assert hands["X6=X7 lower arms (mm)"] - hands["X3 upper torso (mm)"] == pytest.approx(stretch, rel=1e-9)


def test_published_statics_numbers(published):
    feet = response_table(published, "F_feet", [0.0]).iloc[0]
    assert feet["X1 head (mm)"] == pytest.approx(0.1044, abs=1e-4)  # 200 N / 1916 kN/m
    hands = response_table(published, "F_hands", [0.0]).iloc[0]
    assert hands["X6=X7 lower arms (mm)"] - hands["X3 upper torso (mm)"] == pytest.approx(1.68, abs=0.01)


def test_thesis_response_tables_are_converted_to_mm():
    feet, hands = thesis_response_table("feet"), thesis_response_table("hands")
    assert list(feet.columns) == [f"{label} {words} (mm)" for label, _, _, words in SEGMENT_COLUMNS]
    raw = thesis_data_table("table_7_2.csv")
    assert feet.loc[2.0, "X1 head (mm)"] == pytest.approx(raw.loc[1, "head"] / 100)  # 1.52 mm x 100
    assert hands.loc[2.0, "X6=X7 lower arms (mm)"] == pytest.approx(0.535)  # 5.35 mm x 10
    assert feet.index.tolist() == frequency_grid(0, 40, 2).tolist()
    with pytest.raises(BiodynError, match="case"):
        thesis_response_table("knees")
    with pytest.raises(BiodynError, match="name"):
        thesis_data_table("table_9_9.csv")


def test_response_comparison_columns_and_ratio(published):
    ours = response_table(published, "F_feet", [0.0, 1.0, 2.0])
    both = response_comparison(ours, "feet")
    assert both.columns[:3].tolist() == ["X1 head (mm)", "X1 head thesis (mm)", "X1 head ours/thesis"]
    assert np.isnan(both.loc[1.0, "X1 head thesis (mm)"])  # the thesis has no 1 Hz row
    assert both.loc[2.0, "X1 head ours/thesis"] == pytest.approx(ours.loc[2.0, "X1 head (mm)"] / 0.0152)


def test_natural_frequency_table(published, computed):
    table = natural_frequency_table(computed)
    expected = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(computed.M, computed.K)).real)) / (2 * np.pi)
    np.testing.assert_allclose(table["undamped f (Hz)"].to_numpy(), expected, rtol=1e-8)
    assert table["thesis f (Hz)"].tolist()[:3] == [13.82, 14.35, 23.92]
    # light damping: every mode pairs with a pole, and the pole's zeta is the modal one
    assert table["MAC"].min() > 0.99 and (table["note"] == "").all()
    modes = damped_modes(computed)
    np.testing.assert_allclose(np.sort(table["damping ratio"].to_numpy()), np.sort(modes.damping_ratios), rtol=1e-6)
    np.testing.assert_allclose(table["modal damping ratio"], table["damping ratio"], rtol=0.02)
    heavy = natural_frequency_table(published)
    assert heavy.loc[1, "undamped f (Hz)"] == pytest.approx(5.186, abs=1e-3)
    assert heavy.loc[1, "damping ratio"] == pytest.approx(0.147, abs=1e-3)
    missing = heavy["damped natural frequency (Hz)"].isna()
    assert missing.any() and heavy.loc[missing, "note"].str.startswith("no oscillatory pole").all()


def curve_grid(model, fmin, fmax):
    """The report's fine grid: 0.02 Hz steps, refined at light modes (build_report)."""
    return frequency_grid(fmin, fmax, points=int(round((fmax - fmin) / 0.02)) + 1, spacing="linear", resolve=model)


def test_curve_grid_resolves_a_light_mode():
    w = 2 * np.pi
    osc = LumpedModel({"m": 1.0}, [("m", "ground", w**2)], [("m", "ground", 2 * 0.001 * w)])  # 1 Hz, zeta 0.001
    f = curve_grid(osc, 0, 4)
    assert f[0] == 0 and f[-1] == 4 and np.all(np.diff(f) > 0)
    band = (f > 1 - 0.001) & (f < 1 + 0.001)  # the half-power band, 0.002 Hz wide
    assert band.sum() >= 5
    heavy = LumpedModel({"m": 1.0}, [("m", "ground", w**2)], [("m", "ground", 2 * 0.2 * w)])
    assert len(curve_grid(heavy, 0, 4)) == 201  # a broad peak needs no refinement: 0.02 Hz steps only
    with pytest.raises(BiodynError):
        curve_grid(osc, 4, 0)
