"""Tests of biodyn_ctrl.dynamics.frequency_domain.grids: the one grid builder, against the grids it replaced.

The old builders (``responses.frequency_grid``, ``solve.frequency_grid_hz``, the report's ``report_grid``
and ``curve_grid``, the CLI's ``log_frequencies``) are written out below as they were, so that the
points every caller gets are checked to be the same.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel, standing_model, thesis_model
from biodyn_ctrl.dynamics.frequency_domain.grids import fitting_step_hz, frequencies_argument, frequency_grid
from biodyn_ctrl.dynamics.frequency_domain.solve import refine_at_poles
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.validation import MAX_FREQUENCIES


# ----------------------------------------------------------------------------- the old builders, as they were
def old_linear(fmin, fmax, step):
    """``responses.frequency_grid`` and ``report_grid``: ``(fmax - fmin) / step + 1`` equal steps."""
    return np.linspace(fmin, fmax, int(round((fmax - fmin) / step)) + 1)


def old_curve_grid(model, fmin, fmax, step=0.02):
    """``response_tables.curve_grid``: at most ``step`` apart, 201 points over fn ± 20 ζ fn at light modes."""
    uniform = np.linspace(fmin, fmax, max(math.ceil((fmax - fmin) / step), 1) + 1)
    return refine_at_poles(to_statespace(model, "force").A, uniform, points_per_peak=201, widths=20.0)


def old_log_grid(system, fmin, fmax, num=500):
    """``solve.frequency_grid_hz(sys, (fmin, fmax), num)`` and the CLI's ``log_frequencies``."""
    grid = np.logspace(math.log10(fmin), math.log10(fmax), num)
    grid[0], grid[-1] = fmin, fmax
    return grid if system is None else refine_at_poles(system.A, grid)


@pytest.fixture(scope="module")
def body():
    return standing_model()


# ----------------------------------------------------------------------------- the same points as before
@pytest.mark.parametrize("fmin, fmax, step", [(0, 40, 2), (0, 40, 0.02), (1, 2, 0.25), (0.5, 40, 0.02), (5, 5, 1)])
def test_linear_grids_are_the_old_ones(fmin, fmax, step):
    np.testing.assert_array_equal(frequency_grid(fmin, fmax, step), old_linear(fmin, fmax, step))


def test_the_thesis_default_grid_is_unchanged():
    np.testing.assert_array_equal(frequency_grid(0, 40), np.arange(0.0, 41.0, 2.0))
    with pytest.raises(BiodynError, match="not a whole number of steps"):
        frequency_grid(1, 10, 2)  # a step the user gives is still never rounded


@pytest.mark.parametrize("model", [standing_model(), thesis_model()], ids=["standing", "thesis"])
def test_the_report_curve_grid_is_the_old_one(model):
    """The report's fine grid: 0.02 Hz steps (or the span in equal steps no wider), refined at light modes."""
    for fmin, fmax in ((0.0, 40.0), (1.234, 10.0)):
        points = math.ceil((fmax - fmin) / 0.02) + 1
        new = frequency_grid(fmin, fmax, points=points, spacing="linear", resolve=model)
        np.testing.assert_array_equal(new, old_curve_grid(model, fmin, fmax))


def test_the_bode_and_cli_log_grids_are_the_old_ones(body):
    system = body.to_statespace(inputs="F_feet", outputs="a_head")
    old = old_log_grid(system, 0.5, 80.0, 500)
    np.testing.assert_array_equal(frequency_grid(0.5, 80.0, points=500, resolve=body), old)
    np.testing.assert_array_equal(frequency_grid(0.5, 80.0, points=500, resolve=system), old)
    np.testing.assert_array_equal(frequencies_argument(None, body), old)  # bd.bode's default: the body's band
    np.testing.assert_array_equal(frequencies_argument((0.5, 80.0), body), old)
    np.testing.assert_array_equal(frequency_grid(1.0, 100.0, points=3), [1.0, 10.0, 100.0])  # no resolve: plain


def test_a_system_without_a_band_gets_its_modes_widened_to_decades():
    import control

    osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[1, 0]], [[0]], inputs="F_m", outputs="x_m")
    # poles |λ| = 20 rad/s: 20/(4π) = 1.59 Hz down to 1 Hz, 20/π = 6.4 Hz up to 10 Hz, as frequency_grid_hz did
    old = refine_at_poles(osc.A, np.logspace(0.0, 1.0, 500))
    np.testing.assert_array_equal(frequency_grid(points=500, resolve=osc), old)


def test_log_grids_of_the_plots_agree_with_their_geomspace_to_round_off(body):
    """fit_plots, measured_comparison and isolation_plots built np.geomspace grids: now the one builder's."""
    new = frequency_grid(0.5, 40.0, points=600, resolve=body)
    old = refine_at_poles(to_statespace(body, "base").A, np.geomspace(0.5, 40.0, 600))
    assert new.shape == old.shape
    np.testing.assert_allclose(new, old, rtol=1e-14)


# ----------------------------------------------------------------------------- the builder itself
def test_frequency_grid():
    np.testing.assert_allclose(frequency_grid(0, 40, 2), np.arange(0, 41, 2.0))
    assert len(frequency_grid(0, 40, 0.02)) == 2001
    assert frequency_grid(5, 5, 1).tolist() == [5.0]
    np.testing.assert_allclose(frequency_grid(0, 1, points=5, spacing="linear"), [0, 0.25, 0.5, 0.75, 1])


@pytest.mark.parametrize(
    ("args", "options", "message"),
    [
        ((0, 40, 3), {}, "not a whole number of steps"),
        ((10, 5, 1), {}, "fmax = 5: must not be below"),
        ((0, 40, 0), {}, "step = 0: must be positive"),
        ((-1, 40, 1), {}, "fmin = -1"),
        ((0, "x", 1), {}, "fmax = 'x': must be a number in Hz"),
        ((0, 40, 2), {"points": 5}, "step_hz = 2: give step_hz"),
        ((0, 40, 2), {"spacing": "log"}, "takes points=, not step_hz"),
        ((0, 40), {"points": 5}, "fmin = 0.0: must be positive (in Hz) for a logarithmic grid"),
        ((1, 40), {"points": 1}, "points = 1: must be a whole number"),
        ((1, 40), {"points": 2.5}, "points = 2.5"),
        ((1, 40), {"points": MAX_FREQUENCIES + 1}, "computed at once"),
        ((1, 40), {"spacing": "octave"}, "spacing = 'octave'"),
        ((5, 5), {"points": 3, "spacing": "linear"}, "must be above fmin"),
        ((), {}, "fmin_hz = None: give the range in Hz, or resolve="),
        ((1, 40), {"points": 10, "resolve": "body"}, "resolve = 'str': must be a LumpedModel"),
        ((1, 40), {"points": 10, "resolve": standing_model(), "points_per_peak": 0}, "points_per_peak = 0"),
    ],
)
def test_frequency_grid_errors(args, options, message):
    with pytest.raises(BiodynError) as info:
        frequency_grid(*args, **options)
    assert message in str(info.value)


def test_frequency_grid_resolves_the_peaks_of_given_models(body):
    """The public way to a fine grid for curves (the notebooks' grids): uniform steps plus points at light modes."""
    from biodyn_ctrl import transmissibility

    uniform = frequency_grid(0.5, 40.0, 0.02)
    fine = frequency_grid(0.5, 40.0, 0.02, resolve=body)
    assert np.isin(uniform, fine).all() and np.all(np.diff(fine) > 0) and (fine[0], fine[-1]) == (0.5, 40.0)
    stiffer = standing_model(elastic_modulus=2e6)
    both = frequency_grid(0.5, 40.0, 0.02, resolve=[body, stiffer.to_statespace()])
    assert np.isin(fine, both).all() and len(both) > len(fine)
    peak = transmissibility(body, fine).amplitude("a_head").max()
    brute = transmissibility(body, np.linspace(2.0, 2.2, 20_000)).amplitude("a_head").max()  # 1e-5 Hz steps
    assert peak == pytest.approx(brute, rel=0.01)
    assert transmissibility(body, uniform).amplitude("a_head").max() < 0.5 * brute  # the plain grid misses it


def test_a_free_model_resolves_too():
    """Only the poles matter: a body with no element to ground (no base excitation) still refines a grid."""
    free = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)], [("a", "b", 0.01)])
    grid = frequency_grid(0.1, 10.0, points=50, resolve=free)
    f_n = math.sqrt(200.0) / (2 * math.pi)  # the one elastic mode, 2.25 Hz
    assert np.min(np.abs(grid - f_n)) < 1e-4 and len(grid) > 50


def test_the_band_comes_from_the_model(body):
    f = frequency_grid(resolve=body)  # linear, the step that fits 0.5-80 Hz (0.5 Hz)
    assert (f[0], f[-1]) == (0.5, 80.0) and np.isin(np.arange(0.5, 80.5, 0.5), f).all()
    assert frequency_grid(fmax_hz=20.0, points=10, resolve=body)[[0, -1]].tolist() == [0.5, 20.0]


def test_frequencies_argument():
    np.testing.assert_array_equal(frequencies_argument([1.0, 2.0, 4.0]), [1.0, 2.0, 4.0])
    for bad, fragment in (
        ((1.0, 2.0, 3.0), "a tuple must be (fmin, fmax)"),
        ((2.0, 1.0), "needs fmin < fmax"),
        ([2.0, 1.0], "strictly increasing"),
        ([0.0, 1.0], "positive"),
        (None, "give frequencies in Hz or a system"),
    ):
        with pytest.raises(BiodynError, match="freqs_hz") as info:
            frequencies_argument(bad)
        assert fragment in info.value.reason


# ----------------------------------------------------------------------------- the default step (moved from test_fitting_step)
RANGES = [
    (0, 40),
    (1, 10),
    (0.5, 20),
    (0, 39),
    (3, 7.7),
    (2.5, 3.3),
    (1.234, 10),
    (0, 1 / 3),
    (0.1, 0.2),
    (7, 7.001),
    (0, 1000),
    (10, 10),
]


@pytest.mark.parametrize("fmin, fmax", RANGES)
def test_the_default_step_fits_the_range_and_is_never_coarser_than_2_hz(fmin, fmax):
    step = fitting_step_hz(fmin, fmax)
    grid = frequency_grid(fmin, fmax, step)  # refuses a step that does not fit: this is the check
    assert 0 < step <= 2.0
    assert grid[0] == fmin and grid[-1] == pytest.approx(fmax, rel=1e-12, abs=1e-12)
    if fmax > fmin:
        np.testing.assert_allclose(np.diff(grid), step, rtol=1e-9)
        assert len(grid) - 1 == pytest.approx((fmax - fmin) / step)
    np.testing.assert_array_equal(frequency_grid(fmin, fmax), grid)  # no step: this one


@pytest.mark.parametrize(
    "fmin, fmax, expected", [(0, 40, 2.0), (1, 10, 1.0), (0.5, 20, 0.5), (0, 39, 1.0), (3, 7.7, 0.1), (2.5, 3.3, 0.2)]
)
def test_the_2_hz_step_where_it_fits_else_the_largest_1_2_5_step(fmin, fmax, expected):
    assert fitting_step_hz(fmin, fmax) == pytest.approx(expected, rel=1e-15)


def test_a_range_no_1_2_5_step_fits_gets_equal_steps_below_2_hz():
    step = fitting_step_hz(1.234, 10.0)
    assert step == pytest.approx(8.766 / 5, rel=1e-12)  # 5 steps: the fewest that are at most 2 Hz
