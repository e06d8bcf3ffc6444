"""Reduced models keep their names and the full model's responses (modal and balanced truncation)."""

from __future__ import annotations

import warnings

import control
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, LumpedModel, standing_model, thesis_model
from biodyn_ctrl.design.reduction import modal_projection, reduce
from biodyn_ctrl.dynamics.frequency_domain.solve import ss_response

W = 2 * np.pi * np.geomspace(0.5, 80.0, 300)
OUTPUTS = ["a_head", "F_base", "a_right_foot", "z_lower_torso"]


def _peak_relative_error(full, reduced):
    h, r = ss_response(full, W), ss_response(reduced, W)
    return max(float(np.max(np.abs(h[k, 0] - r[k, 0])) / np.max(np.abs(h[k, 0]))) for k in range(h.shape[0]))


@pytest.mark.parametrize("make", [standing_model, thesis_model, lambda: standing_model(clearance=0.01)])
def test_modal_reduction_drops_the_antisymmetric_modes_and_keeps_the_responses(make):
    full = make().to_statespace("base", outputs=OUTPUTS)
    small = reduce(full)
    assert small.input_labels == ["a_base"] and small.output_labels == OUTPUTS
    assert small.nstates <= 20  # the 5 antisymmetric (left/right) modes are gone: at most 10 symmetric ones
    assert _peak_relative_error(full, small) < 1e-9
    projected = modal_projection(full)
    # the reduced state is a projection of the full one: T A = A_r T on the kept modes
    t = projected.projection
    np.testing.assert_allclose(
        t @ np.asarray(full.A), np.asarray(projected.system.A) @ t, atol=1e-8 * np.abs(full.A).max()
    )
    np.testing.assert_allclose(t @ np.asarray(full.B), np.asarray(projected.system.B), atol=1e-12)


def test_fewer_modes_with_dc_matching():
    full = standing_model(clearance=0.01).to_statespace("base", outputs=["a_head", "F_base"])
    small = reduce(full, order=6, match_dc=True)
    assert small.nstates == 6 and small.state_labels[0].startswith("mode")
    np.testing.assert_allclose(small.dcgain(), full.dcgain(), rtol=1e-10)
    # the first resonance (2.1 Hz) is the most important mode and is kept exactly
    assert np.min(np.abs(np.abs(small.poles()) - np.abs(full.poles()).min())) < 1e-9
    low = reduce(full, max_frequency_hz=10.0)
    assert np.all(np.abs(low.poles()) / (2 * np.pi) <= 10.0)


def test_balanced_reduction_keeps_names_and_meets_its_bound():
    full = standing_model(clearance=0.01).to_statespace("base", outputs=["a_head", "F_base"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # slycot notes when the order exceeds the minimal one
        hsv = np.sort(np.real(control.hsvd(full)))[::-1]
    small = reduce(full, order=8, method="balanced")
    assert small.input_labels == ["a_base"] and small.output_labels == ["a_head", "F_base"]
    assert small.state_labels[:2] == ["balanced_1", "balanced_2"]
    bound = 2 * hsv[8:].sum()  # || G - G_r ||_inf <= 2 sum of the dropped Hankel singular values
    error = np.abs(ss_response(full, W) - ss_response(small, W))
    assert error.max() <= bound * (1 + 1e-6)


def test_reduce_bad_input():
    full = standing_model().to_statespace("base", outputs=["a_head"])
    with pytest.raises(BiodynError, match="from 1 to 30"):
        reduce(full, order=0)
    with pytest.raises(BiodynError, match="from 1 to 30"):
        reduce(full, order=31)
    with pytest.raises(BiodynError, match="whole number"):
        reduce(full, order=2.5)
    with pytest.raises(BiodynError, match="split an oscillatory mode"):
        reduce(full, order=3)
    with pytest.raises(BiodynError, match="are excited"):
        reduce(full, order=28)
    with pytest.raises(BiodynError, match="use one of"):
        reduce(full, method="pod")
    with pytest.raises(BiodynError, match="continuous-time"):
        reduce("body")
    with pytest.raises(BiodynError, match="not diagonalisable"):
        reduce(control.ss([[0, 1], [0, 0]], [[0], [1]], [[1, 0]], [[0]]))
    with pytest.raises(BiodynError, match="modal' only"):
        reduce(full, method="balanced", max_frequency_hz=10.0)


# ----------------------------------------------------------------- the mirror map (issue 17, section 2)
def _mounted(model):
    return bd.mount(model, bd.isolator(20.0, 3e4, 600.0))


@pytest.mark.parametrize(
    "make, build, states",
    [
        (standing_model, lambda m: m.to_statespace("base", outputs=["a_head", "F_base"]), 18),
        (thesis_model, lambda m: m.to_statespace("base", outputs=["a_head", "F_base"]), 18),
        (lambda: standing_model(clearance=0.01), lambda m: m.to_statespace("base", outputs=OUTPUTS), 18),
        (standing_model, lambda m: _mounted(m), 20),  # on a seat: the isolator's states lie on the centre line
    ],
)
def test_reduction_does_not_depend_on_the_dof_order_or_tiny_asymmetries(shuffled_model, make, build, states):
    """5 antisymmetric modes (10 states) are never excited by symmetric inputs; the standing body's neck
    mode (194 Hz) takes part 1e-14 of the first mode's, five decades below ``tol``: 30 - 10 - 2 = 18."""
    body = make()
    full = build(body)
    small = reduce(full)
    assert small.nstates == states
    reference = ss_response(full, W)
    for seed in range(4):
        other = build(shuffled_model(body, seed=seed, rel=1e-12))
        assert other.state_labels != full.state_labels
        again = reduce(other)
        assert again.nstates == states, seed
        np.testing.assert_allclose(np.sort_complex(again.poles()), np.sort_complex(small.poles()), rtol=1e-9)
        rows = [again.output_labels.index(name) for name in full.output_labels]  # outputs follow the dofs
        response = ss_response(again, W)[rows]
        assert np.max(np.abs(response - reference)) <= 1e-9 * np.abs(reference).max()
    assert _peak_relative_error(full, small) < 1e-9


def test_reduction_of_an_asymmetric_body_keeps_the_antisymmetric_modes():
    body = standing_model()
    masses = dict(zip(body.dofs, body.masses.tolist()))
    masses["right_foot"] *= 1.1  # one foot heavier: the platform now rocks the body as well
    lopsided = LumpedModel(
        masses,
        [(e.node_a, e.node_b, e.value) for e in body.springs],
        [(e.node_a, e.node_b, e.value) for e in body.dampers],
        input_groups=body.input_groups,
    )
    full = lopsided.to_statespace("base", outputs=OUTPUTS)
    small = reduce(full)
    assert small.nstates > 20
    assert _peak_relative_error(full, small) < 1e-9


def test_a_right_side_input_excites_the_antisymmetric_modes():
    full = standing_model().to_statespace("force", inputs=["F_right_hand"], outputs=["a_head", "a_left_lower_arm"])
    # One hand excites the antisymmetric modes too, but not all: in antisymmetric motion the centre line
    # stands still, so the arms' two antisymmetric modes are uncoupled from the legs' three. Kept: 10
    # symmetric modes less the neck's, and the arms' 2: 22 states.
    assert reduce(full).nstates == 22
    assert _peak_relative_error(full, reduce(full)) < 1e-9


# ----------------------------------------------------------------- the static response (issue 21)
STATIC_BODIES = {
    "standing": standing_model,
    "thesis": thesis_model,
    "calibrated": bd.calibrated_model,
    "seated": lambda: bd.calibrated_model(posture="seated"),
}
#: Where each body is cut: 100 Hz, but 300 Hz for the calibrated bodies, whose dashpots give real poles
#: from 112 Hz up (their first order relaxation is felt well below its corner, f/f_k).
CUTOFF_HZ = {"standing": 100.0, "thesis": 100.0, "calibrated": 300.0, "seated": 300.0}


@pytest.fixture(scope="module")
def static_bodies():
    return {name: make() for name, make in STATIC_BODIES.items()}


@pytest.mark.parametrize("name", list(STATIC_BODIES))
def test_reduce_keeps_the_total_mass_and_the_0_hz_transmissibility(static_bodies, name):
    """Without the modes above the cut-off (standing: 194 Hz; thesis: 499.6 Hz and two real poles at 275 Hz;
    the calibrated bodies: real poles of their dashpots above 300 Hz) the reduced body still weighs its whole mass and moves
    with the platform at 0 Hz: F_base/a_base = total mass, a_head/a_base = 1."""
    body = static_bodies[name]
    full = body.to_statespace("base", outputs=["a_head", "F_base"])
    small = reduce(full, max_frequency_hz=CUTOFF_HZ[name])
    assert small.nstates < full.nstates
    static = np.asarray(small.dcgain()).ravel()
    assert static[1] == pytest.approx(body.masses.sum(), rel=1e-10)
    assert static[0] == pytest.approx(1.0, rel=1e-10)
    at_zero = bd.statespace_response(small, [0.0])  # the same through the frequency response
    assert at_zero.amplitude("F_base")[0] == pytest.approx(body.masses.sum(), rel=1e-10)
    if name in ("calibrated", "seated"):  # plain truncation loses the dropped poles' static share of the mass
        truncated = np.asarray(reduce(full, max_frequency_hz=CUTOFF_HZ[name], match_dc=False).dcgain()).ravel()
        assert truncated[1] < 0.99 * body.masses.sum()


@pytest.mark.parametrize("name", list(STATIC_BODIES))
@pytest.mark.parametrize("output", ["a_base", "a_head"])
def test_seat_value_of_the_reduced_body_equals_the_full_one(static_bodies, name, output):
    """The SEAT value (1 m/s^2 flat 0.5-80 Hz) of the reduced body on an isolator is the full body's within
    1e-3 of itself: what is left out is the dropped modes' dynamic part, of order f/f_k of their static
    share -- 5e-4 for the thesis body, whose two real poles at 275 Hz go (first order in f/f_k), 3e-4 for
    the calibrated ones cut at 300 Hz, 1e-4 for the preset (the PSD integration on the two systems' own grids). Plain
    truncation is five times further off or more where it drops static share (thesis, calibrated)."""
    support = bd.isolator(20.0, 3e4, 600.0)
    body = static_bodies[name]
    floor = bd.flat_psd(1.0)
    full_value = bd.seat_value(bd.mount(body, support), psd=floor, output=output).percent
    values = {}
    for match_dc in (True, False):
        reduced = reduce(body.to_statespace("base"), max_frequency_hz=CUTOFF_HZ[name], match_dc=match_dc)
        values[match_dc] = bd.seat_value(bd.mount(reduced, support), psd=floor, output=output).percent
    assert values[True] == pytest.approx(full_value, rel=1e-3)
    if name != "standing":  # the preset drops only its neck mode, whose static share is 1e-14
        assert abs(values[False] - full_value) > 5 * abs(values[True] - full_value)
