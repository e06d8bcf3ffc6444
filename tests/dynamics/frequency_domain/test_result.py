"""Tests of biodyn_ctrl.dynamics.frequency_domain.result: the FrequencyResponse container and its tables."""

import numpy as np
import pytest

from biodyn_ctrl import BiodynError
from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.dynamics.frequency_domain.responses import force_response, frequency_response
from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse


def test_hand_made_response_accessors():
    # X = 3 + 4j: amplitude 5, phase atan2(4, 3); -1: phase 180°.
    data = np.array([[[3 + 4j, -1.0]], [[-2j, 1e-3]]])  # (2 freqs, 1 output, 2 inputs)
    frf = FrequencyResponse(np.array([1.0, 2.0]), data, ("x_a",), ("F_a", "a_base"), None, "hand")
    np.testing.assert_allclose(frf.amplitude("x_a", "F_a"), [5.0, 2.0])
    np.testing.assert_allclose(frf.phase_deg("x_a", "F_a"), [np.degrees(np.arctan2(4, 3)), -90.0])
    np.testing.assert_allclose(frf.phase_deg("x_a", "a_base"), [180.0, 0.0])
    assert frf.unit("x_a", "F_a") == "m/N" and frf.unit("x_a", "a_base") == "m/(m/s^2)"
    table = frf.table(inputs="F_a", quantities=["real", "imag"])
    assert list(table.columns) == ["frequency (Hz)", "x_a real (m/N)", "x_a imag (m/N)"]
    np.testing.assert_allclose(table["x_a imag (m/N)"], [4.0, -2.0])
    scaled = FrequencyResponse(np.array([1.0, 2.0]), data, ("x_a",), ("F_a", "a_base"), np.array([2.0, 3.0]))
    assert scaled.unit("x_a", "F_a") == "m"


def test_table_layout(arms_tree):
    frf = force_response(arms_tree, "F_arms", frequency_grid(0, 40, 2), amplitude=100.0, quantities=["x"])
    table = frf.table()
    assert table.shape == (21, 1 + 3 * 4)
    assert list(table.columns[:5]) == [
        "frequency (Hz)",
        "x_trunk amplitude (m)",
        "x_trunk phase (deg)",
        "x_trunk real (m)",
        "x_trunk imag (m)",
    ]
    np.testing.assert_allclose(table["frequency (Hz)"], np.arange(0, 41, 2))
    np.testing.assert_allclose(table["x_left amplitude (m)"], frf.amplitude("x_left"))
    np.testing.assert_allclose(
        table["x_left amplitude (m)"] ** 2, table["x_left real (m)"] ** 2 + table["x_left imag (m)"] ** 2, rtol=1e-12
    )
    multi = frequency_response(arms_tree, [1.0, 2.0], inputs=["F_left", "F_right"], outputs=["x_trunk"])
    assert list(multi.table(quantities=["amplitude"]).columns) == [
        "frequency (Hz)",
        "x_trunk [F_left] amplitude (m/N)",
        "x_trunk [F_right] amplitude (m/N)",
    ]


def test_accessor_errors(arms_tree):
    frf = frequency_response(arms_tree, [1.0], inputs=["F_left", "F_right"], outputs=["x_trunk"])
    with pytest.raises(BiodynError, match="several inputs"):
        frf.amplitude("x_trunk")
    with pytest.raises(BiodynError, match="output = 'x_head'"):
        frf.amplitude("x_head", "F_left")
    with pytest.raises(BiodynError, match="quantities = 'power'"):
        frf.table(quantities=["power"])
    with pytest.raises(BiodynError, match="shape must be"):
        FrequencyResponse(np.zeros(2), np.zeros((3, 1, 1), complex), ("x_a",), ("F_a",))
