"""Tests of biodyn_ctrl.dynamics.frequency_domain.biodynamic: apparent mass, transmissibility, impedance, absorbed power."""

from __future__ import annotations

import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel, standing_model, thesis_model
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import (
    ABSOLUTE_ROUTE,
    absorbed_power,
    apparent_mass,
    driving_point_impedance,
    transmissibility,
)
from biodyn_ctrl.dynamics.frequency_domain.responses import statespace_response
from biodyn_ctrl.dynamics.systems import to_statespace

F = np.array([0.0, 0.5, 2.0, 5.0, 13.0, 40.0, 80.0])  # Hz


def _relative_motion(model: LumpedModel, f_hz: np.ndarray) -> np.ndarray:
    """z per unit a_base by a direct complex solve of (K - w^2 M + j w C) z = -M 1, shape (nf, n)."""
    w = 2 * np.pi * f_hz
    pencil = model.K[None] - w[:, None, None] ** 2 * model.M[None] + 1j * w[:, None, None] * model.C[None]
    return np.linalg.solve(pencil, np.broadcast_to(-model.masses, (len(f_hz), model.n))[..., None])[..., 0]


@pytest.fixture(scope="module")
def damped_body():
    return standing_model(clearance=0.01)


def test_sdof_apparent_mass_by_hand():
    m, k, c = 2.0, 800.0, 4.0
    osc = LumpedModel({"m": m}, [("m", "ground", k)], [("m", "ground", c)])
    w = 2 * np.pi * F
    expected = m * (k + 1j * w * c) / (k - w**2 * m + 1j * w * c)
    got = apparent_mass(osc, F)
    np.testing.assert_allclose(got.complex("F_base"), expected, rtol=1e-10)
    assert got.unit("F_base") == "kg" and got.quantity == "apparent mass"
    normalised = apparent_mass(osc, F, normalized=True)
    np.testing.assert_allclose(normalised.complex("F_base"), expected / m, rtol=1e-10)
    assert normalised.unit("F_base") == "1"


@pytest.mark.parametrize("build", [thesis_model, lambda: standing_model(clearance=0.01)])
def test_zero_hz_limits_on_the_body(build):
    body = build()
    assert apparent_mass(body, [0.0]).amplitude("F_base")[0] == pytest.approx(body.total_mass, rel=1e-9)
    t = transmissibility(body, [0.0], to=["head", "left_foot"])
    np.testing.assert_allclose(t.amplitude("a_head"), 1.0, rtol=1e-9)
    np.testing.assert_allclose(t.amplitude("a_left_foot"), 1.0, rtol=1e-9)
    assert driving_point_impedance(body, [0.0]).amplitude("F_base")[0] == 0.0
    assert absorbed_power(body, [0.0]).amplitude("P_absorbed")[0] == 0.0


def test_apparent_mass_and_transmissibility_against_a_direct_solve(damped_body, platform_transmissibility):
    exact = platform_transmissibility(damped_body, 2 * np.pi * F[1:])  # a / a_base, tree recursion
    mass, head = exact @ damped_body.masses, exact[:, damped_body.index("head")]
    got_mass = apparent_mass(damped_body, F).complex("F_base")
    got_head = transmissibility(damped_body, F).complex("a_head")
    # pointwise, however far down: the head's 3.9e-8 at 80 Hz is seven decades below its peak
    np.testing.assert_allclose(got_head[1:], head, rtol=1e-11)
    np.testing.assert_allclose(got_mass[1:], mass, rtol=1e-11)
    assert transmissibility(damped_body, F).method == ABSOLUTE_ROUTE
    # the state space (relative coordinates) agrees normwise: a second route
    system = to_statespace(damped_body, "base", outputs=["a_head", "F_base"])
    routes = statespace_response(system, F)
    for name, got in (("a_head", got_head), ("F_base", got_mass)):
        ref = routes.complex(name)
        assert np.abs(got - ref).max() <= 1e-9 * np.abs(ref).max()


def test_transmissibility_far_above_the_modes_is_data_not_round_off(platform_transmissibility):
    """The thesis body's head at 1 kHz moves 1e-26 of the platform; relative coordinates give 1e-19 or 0."""
    body = standing_model()
    f = np.geomspace(0.5, 1000.0, 200)
    exact = platform_transmissibility(body, 2 * np.pi * f)
    got = transmissibility(body, f, to=list(body.dofs))
    values = np.column_stack([got.complex(f"a_{d}") for d in body.dofs])
    assert np.abs(exact[-1, body.index("head")]) < 1e-24  # genuinely that small
    np.testing.assert_allclose(values, exact, rtol=1e-8)  # the default route's promise: each value to 1e-8 of itself
    relative = statespace_response(to_statespace(body, "base", outputs=["a_head"]), f).complex("a_head")
    error = np.abs(relative - exact[:, body.index("head")]) / np.abs(exact[:, body.index("head")])
    assert error[-20:].min() > 0.5  # why the biodynamic functions do not use them


def test_an_undamped_body_at_its_resonance_is_refused_by_name():
    k = (2 * np.pi) ** 2  # 1 kg on k: resonance at exactly 1 Hz
    osc = LumpedModel({"m": 1.0}, [("m", "ground", k)], [])
    assert transmissibility(osc, [0.5], to="m").amplitude("a_m")[0] == pytest.approx(1 / (1 - 0.25))
    with pytest.raises(BiodynError, match="freqs_hz = 1.0: lies on an undamped pole"):
        transmissibility(osc, [0.5, 1.0], to="m")


def test_impedance_is_j_omega_times_apparent_mass(damped_body):
    mass = apparent_mass(damped_body, F).complex("F_base")
    impedance = driving_point_impedance(damped_body, F)
    np.testing.assert_allclose(impedance.complex("F_base"), 2j * np.pi * F * mass, rtol=1e-12)
    assert impedance.inputs == ("v_base",) and impedance.unit("F_base") == "N·s/m"


def test_absorbed_power_equals_the_power_dissipated_in_the_dampers(damped_body):
    """Energy balance: input power = sum over dashpots of c |relative velocity|^2 (r.m.s.)."""
    f = F[1:]
    z = _relative_motion(damped_body, f)
    w = 2 * np.pi * f
    dissipated = np.zeros(len(f))
    for damper in damped_body.dampers:
        ends = [z[:, damped_body.index(n)] if n != "ground" else 0.0 for n in (damper.node_a, damper.node_b)]
        dissipated += damper.value * np.abs(1j * w * (ends[0] - ends[1])) ** 2
    power = absorbed_power(damped_body, f)
    np.testing.assert_allclose(power.complex("P_absorbed").real, dissipated, rtol=1e-8)
    assert np.all(power.complex("P_absorbed").imag == 0.0)
    assert power.unit("P_absorbed") == "W/(m/s^2)^2"


def test_undamped_body_absorbs_nothing():
    osc = LumpedModel({"m": 1.0}, [("m", "ground", 1e4)])
    np.testing.assert_allclose(absorbed_power(osc, [1.0, 3.0]).amplitude("P_absorbed"), 0.0, atol=1e-15)


def test_units_in_words_in_the_table(damped_body):
    table = apparent_mass(damped_body, [1.0, 2.0]).table(quantities=["amplitude"])
    assert list(table.columns) == ["frequency (Hz)", "F_base amplitude (kg)"]


@pytest.mark.parametrize("to", ["elbow", ["head", "tail"], [], 3])
def test_unknown_segment_is_refused(damped_body, to):
    with pytest.raises(BiodynError, match="to = "):
        transmissibility(damped_body, [1.0], to=to)


def test_a_model_without_ground_is_refused():
    free = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 10.0)])
    with pytest.raises(BiodynError, match="excitation"):
        apparent_mass(free, [1.0])


# ----------------------------------------------------------------------------- bad input (issue 9, section 3)
@pytest.mark.parametrize("response", [apparent_mass, transmissibility, driving_point_impedance, absorbed_power])
@pytest.mark.parametrize(
    "freqs, fragment",
    [([1e160], "overflows"), (["1"], "not text"), (True, "not booleans"), (np.ones(20_001), "computed at once")],
)
def test_named_responses_refuse_bad_frequencies(response, freqs, fragment):
    with pytest.raises(BiodynError) as info:
        response(standing_model(), freqs)
    assert info.value.field == "freqs_hz" and fragment in info.value.reason
