"""Tests of biodyn_ctrl.dynamics.frequency_domain.solve: mode band and the balanced state-space evaluation.

(The grids are in test_grids.py, the front door and its python-control FRD in test_front_door.py.)
"""

from __future__ import annotations

import numpy as np
import pytest

from biodyn_ctrl import BiodynError
from biodyn_ctrl.dynamics.frequency_domain.grids import frequencies_argument, frequency_grid
from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response
from biodyn_ctrl.dynamics.frequency_domain.solve import (
    mode_band_rad_s,
    relative_error,
    resolved,
    scaled_realisation,
    ss_response,
)

M, K, C = 2.0, 800.0, 4.0  # kg, N/m, N·s/m of the 1-dof oscillator (conftest make_oscillator)


def test_ss_response_is_accurate_across_a_long_chain(chain_end_to_end, random_chain):
    # 15 masses, 30 states: the end-to-end response spans ~16 decades over the modes.
    model = random_chain
    sys = model.to_statespace(inputs=["F_m14"], outputs=["a_m0"])
    omega = np.logspace(0, 3.5, 300)
    truth = chain_end_to_end(model, omega)
    assert np.abs(truth).max() / np.abs(truth).min() > 1e15
    assert relative_error(ss_response(sys, omega)[0, 0], truth) < 1e-9
    # The same solve on the physical realisation (m and m/s states) loses every digit up there.
    A, B, Cm = (np.asarray(m) for m in (sys.A, sys.B, sys.C))
    naive = Cm @ np.linalg.solve(1j * omega[:, None, None] * np.eye(30) - A, np.broadcast_to(B, (omega.size, 30, 1)))
    assert relative_error(naive[:, 0, 0], truth) > 1e-2


def test_frequency_response_object_in_hz(make_oscillator):
    sys = make_oscillator(M, K, C)
    resp = frequency_response(sys, [1.0, 2.0]).to_control()
    assert resp.output_labels == ["x_m", "v_m", "a_m"] and resp.input_labels == ["F_m"]
    np.testing.assert_allclose(resp.frequency, 2 * np.pi * np.array([1.0, 2.0]))
    s = 2j * np.pi
    np.testing.assert_allclose(resp.frdata[0, 0, 0], 1 / (M * s**2 + C * s + K), rtol=1e-12)
    with pytest.raises(BiodynError, match="freqs_hz"):
        frequency_response(sys, [2.0, 2.0]).to_control()  # python-control needs distinct frequencies


def test_frequency_grid_choices_and_errors(make_oscillator):
    grid = frequency_grid(points=500, resolve=make_oscillator(M, K, C))
    fn = np.sqrt(K / M) / (2 * np.pi)  # 3.18 Hz
    assert grid[0] <= fn / 2 and grid[-1] >= 2 * fn and np.all(np.diff(grid) > 0)
    assert frequencies_argument((1.0, 10.0), points=7).tolist()[::6] == [1.0, 10.0]
    assert frequencies_argument([1.0, 2.0, 3.0]).tolist() == [1.0, 2.0, 3.0]
    assert frequencies_argument([1.0, 3.0]).tolist() == [1.0, 3.0]  # a list is points, a tuple a range
    assert frequencies_argument(np.array([2.0])).tolist() == [2.0]
    for bad in ((10.0, 1.0), (0.0, 5.0), (1.0, 2.0, 3.0), [1.0, np.nan, 3.0], [3.0, 2.0, 1.0], [], "abc"):
        with pytest.raises(BiodynError, match="freqs_hz"):
            frequencies_argument(bad)
    with pytest.raises(BiodynError, match="freqs_hz"):
        frequencies_argument(None)


def test_scaled_realisation_has_the_same_response(make_oscillator):
    sys = make_oscillator(M, K, C)
    As, Bs, Cs, D, omega0 = scaled_realisation(sys)
    assert omega0 == pytest.approx(np.sqrt(K / M))
    omega = np.array([1.0, 20.0, 300.0])
    s = 1j * omega[:, None, None]
    direct = np.asarray(sys.C) @ np.linalg.solve(s * np.eye(2) - np.asarray(sys.A), np.broadcast_to(sys.B, (3, 2, 1)))
    direct = direct + np.asarray(sys.D)
    scaled = Cs @ np.linalg.solve(s / omega0 * np.eye(2) - As, np.broadcast_to(Bs, (3, 2, 1))) + D
    np.testing.assert_allclose(scaled, direct, rtol=1e-13)
    np.testing.assert_allclose(np.moveaxis(ss_response(sys, omega), -1, 0), direct, rtol=1e-13)


def test_mode_band():
    assert mode_band_rad_s(np.diag([-1.0, -100.0])) == (1.0, 100.0)
    assert mode_band_rad_s(np.zeros((2, 2))) == (1.0, 1.0)  # only rigid-body (zero) eigenvalues


def test_relative_error():
    assert relative_error(np.array([0.0, 1.0]), np.array([0.0, 1.0])) == 0.0
    assert relative_error(np.array([1e-3]), np.array([0.0])) == pytest.approx(1e-3)  # absolute where reference is 0
    assert relative_error(np.array([1.1, 2.0]), np.array([1.0, 2.0])) == pytest.approx(0.1)


def test_generated_grids_resolve_light_peaks():
    # the preset's fundamental (2.09 Hz, ζ ≈ 0.001) has a half-power band of ~0.004 Hz
    from biodyn_ctrl import standing_model
    from biodyn_ctrl.dynamics.modes.modal import damped_modes

    model = standing_model()
    sys = model.to_statespace(inputs=["F_feet"], outputs=["a_head"])
    grid = frequency_grid(1.0, 40.0, points=500, resolve=sys)
    modes = damped_modes(model)
    fn = modes.natural_frequencies_hz[np.array(modes.kinds) == "oscillatory"][0]

    def peak_near(f):
        f = f[np.abs(f - fn) < 0.1]
        return np.abs(ss_response(sys, 2 * np.pi * f)).max()

    peak_true = peak_near(np.linspace(fn - 0.1, fn + 0.1, 200_001))  # 1e-6 Hz steps, by brute force
    assert peak_near(grid) == pytest.approx(peak_true, rel=0.01)  # within 1 % of the true peak
    assert peak_near(np.logspace(0, np.log10(40), 500)) < 0.5 * peak_true  # unrefined: badly missed
    assert np.all(np.diff(grid) > 0) and grid[0] == 1.0 and grid[-1] == 40.0


# ----------------------------------------------------------------------------- bad input (issue 9, section 3)
@pytest.mark.parametrize(
    "kwargs, field, fragment",
    [
        ({"points": 10**8}, "points", "more than the 20000 computed at once"),
        ({"points": True}, "points", "whole number of frequencies"),
        ({"points": 1.5}, "points", "whole number of frequencies"),
        ({"points": 1}, "points", "whole number of frequencies"),
        ({"freqs_hz": (1.0, 1e300)}, "freqs_hz", "overflows"),
        ({"freqs_hz": [2.0, 1.0]}, "freqs_hz", "strictly increasing"),
        ({"freqs_hz": (1.0, 2.0, 3.0)}, "freqs_hz", "a tuple must be (fmin, fmax)"),
    ],
)
def test_grid_sizes_and_ranges_are_bounded(kwargs, field, fragment):
    with pytest.raises(BiodynError) as info:
        frequencies_argument(**{"freqs_hz": (1.0, 10.0), **kwargs})
    assert info.value.field == field and fragment in info.value.reason


def test_error_bound_marks_round_off_and_only_round_off(platform_transmissibility):
    """The head's absolute acceleration on a platform is round-off above ~150 Hz; the bound says so."""
    from biodyn_ctrl import standing_model, thesis_model

    omega = 2 * np.pi * np.geomspace(0.5, 1000.0, 300)
    for model in (standing_model(), thesis_model()):
        truth = platform_transmissibility(model, omega)[:, model.index("head")]  # by leaf elimination
        h, bound = (
            v[0, 0] for v in ss_response(model.to_statespace("base", outputs=["a_head"]), omega, error_bound=True)
        )
        error = np.abs(h - truth) / np.abs(truth)
        ok = resolved(h, bound)
        assert np.all(np.abs(h - truth) <= bound / 10)  # a true bound, with room to spare
        assert error[ok].max() < 1e-3  # everything resolved is right to 0.1 %
        assert not ok[error > 1e-2].any()  # nothing wrong by 1 % counts as data
        assert (~ok).sum() > 0 and error[~ok].min() > 1e-7  # what is hidden has lost 9 of its 16 digits


def test_force_response_keeps_its_digits_over_24_decades(tree_solve):
    """With force at the feet the head's response is small but exact: nothing is hidden."""
    from biodyn_ctrl import standing_model

    model = standing_model()
    omega = 2 * np.pi * np.geomspace(0.5, 1000.0, 200)
    truth = -(omega**2) * tree_solve(model, omega, model.force_vector("F_feet"))[:, model.index("head")]
    h, bound = (
        v[0, 0]
        for v in ss_response(model.to_statespace(inputs=["F_feet"], outputs=["a_head"]), omega, error_bound=True)
    )
    assert np.abs(truth).max() / np.abs(truth).min() > 1e18
    assert relative_error(h, truth) < 1e-11 and resolved(h, bound).all()


def test_resolved_without_a_bound_uses_the_peak():
    values = np.array([[3.0, 3e-12, 2e-12, 0.0], [1e-20, 1e-30, 1e-40, 1e-21]])
    assert resolved(values).tolist() == [[True, True, False, False], [True, True, False, True]]
    assert resolved(values, np.full(values.shape, 1e-33 * (1 + 1e-9))).tolist() == [
        [True, True, True, False],
        [True, False, False, True],
    ]


def test_body_band_is_the_default_grid():
    from biodyn_ctrl import standing_model
    from biodyn_ctrl.validation import WHOLE_BODY_BAND_HZ

    model = standing_model()
    assert model.frequency_band_hz == WHOLE_BODY_BAND_HZ == (0.5, 80.0)
    sys = model.to_statespace(inputs=["F_feet"], outputs=["a_head"])
    grid = frequencies_argument(None, model)  # the band of the model (bd.bode's and the CSV export's default)
    assert (grid[0], grid[-1]) == (0.5, 80.0) and len(grid) > 500  # refined at the light modes
    np.testing.assert_array_equal(grid, frequency_grid(0.5, 80.0, points=500, resolve=sys))
