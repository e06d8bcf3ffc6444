"""Tests of the modal (pole-residue) frequency route against independent complex solves."""

from __future__ import annotations

import control
import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel, standing_model, thesis_model
from biodyn_ctrl.dynamics.eigenbasis import modal_basis
from biodyn_ctrl.dynamics.frequency_domain.pole_residue import MODAL_RTOL, pole_residue_form
from biodyn_ctrl.dynamics.frequency_domain.responses import statespace_response
from biodyn_ctrl.dynamics.systems import to_statespace

GROUPS = ["F_feet", "F_hands", "F_right_hand", "F_left_hand"]


def _complex_solve(model: LumpedModel, inputs, f_hz) -> np.ndarray:
    """x, v, a per unit force by (K - w^2 M + j w C) X = F, shape (nf, 3n, m): the independent reference."""
    w = 2 * np.pi * np.asarray(f_hz, dtype=float)
    pencil = model.K[None] - w[:, None, None] ** 2 * model.M[None] + 1j * w[:, None, None] * model.C[None]
    forces = np.column_stack([model.force_vector(name) for name in inputs])
    x = np.linalg.solve(pencil, np.broadcast_to(forces, (len(w),) + forces.shape))
    return np.concatenate([x, 1j * w[:, None, None] * x, -(w[:, None, None] ** 2) * x], axis=1)


def _normwise(approx: np.ndarray, reference: np.ndarray) -> float:
    """Worst channel's largest error relative to that channel's largest value (zero channels: absolute)."""
    peak = np.abs(reference).max(axis=0)
    error = np.abs(approx - reference).max(axis=0)
    return float(np.max(np.where(peak > 0, error / np.where(peak > 0, peak, 1.0), error)))


def _random_model(seed: int) -> LumpedModel:
    """A random tree of 3-9 masses, every mass with a spring and a damper to its parent."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 10))
    names = [f"m{i}" for i in range(n)]
    springs, dampers = [], []
    for i, name in enumerate(names):
        parent = "ground" if i == 0 else names[int(rng.integers(0, i))]
        springs.append((name, parent, float(10 ** rng.uniform(2, 6))))
        dampers.append((name, parent, float(10 ** rng.uniform(-1, 2.5))))
    masses = {name: float(10 ** rng.uniform(-1, 1.5)) for name in names}
    return LumpedModel(masses, springs, dampers)


@pytest.mark.parametrize("build", [thesis_model, lambda: standing_model(clearance=0.01), standing_model])
def test_body_four_by_forty_five_within_goal_of_complex_solve(build):
    """Issue 12 goal 1: 4 inputs x 45 outputs, normwise <= 1e-8 against (K - w^2 M + j w C) X = F."""
    body = build()
    f = np.concatenate([[0.0], np.logspace(-1, 3, 800)])
    system = to_statespace(body, "force", inputs=GROUPS)
    response = statespace_response(system, f, algorithm="modal")
    assert response.method == "state-space (modal)"
    assert _normwise(response.response, _complex_solve(body, GROUPS, f)) <= 1e-8
    default = statespace_response(system, f)  # every value accurate: the solve where the sum cancels
    assert default.method.startswith("state-space (modal") and _normwise(default.response, response.response) <= 1e-8


@pytest.mark.parametrize("build", [thesis_model, standing_model])
def test_default_route_keeps_every_value_to_1e8_of_itself(build, tree_solve):
    """Far above the modes the modal sum cancels by many decades (x_head/F_feet at 1 kHz is 1e-30 m/N
    and its modal value off by a factor 1e7): the default route computes those values by the solve.
    The reference is an exact leaf-elimination solve of the tree (no cancellation at all)."""
    body = build()
    f = np.logspace(-1, 3, 300)
    w = 2 * np.pi * f
    outputs = [f"{q}_{d}" for q in ("x", "v") for d in body.dofs]
    system = to_statespace(body, "force", inputs=["F_feet"], outputs=outputs)
    x = tree_solve(body, w, body.force_vector("F_feet"))
    exact = np.concatenate([x, 1j * w[:, None] * x], axis=1)
    default = statespace_response(system, f).response[:, :, 0]
    assert np.max(np.abs(default - exact) / np.abs(exact)) <= 1e-8
    modal = statespace_response(system, f, algorithm="modal").response[:, :, 0]
    assert np.max(np.abs(modal - exact) / np.abs(exact)) > 1e-3  # why the default checks each value


def test_random_models_agree_with_a_complex_solve_by_either_route(tree_solve):
    """Whichever route "auto" takes, every value is within 1e-8 of itself (against the exact
    leaf-elimination solve) and within 1e-8 normwise of the plain complex solve; the modal form is
    used (for all or part of the frequencies) where its check passes, which is most of the time."""
    f = np.concatenate([[0.0], np.logspace(-2, 3, 400)])
    w = 2 * np.pi * f
    routes = []
    for seed in range(12):
        model = _random_model(seed)
        system = to_statespace(model, "force", outputs=[f"x_{d}" for d in model.dofs])
        reference = _complex_solve(model, model.force_inputs(), f)[:, : model.n]
        auto = statespace_response(system, f)
        assert _normwise(auto.response, reference) <= 1e-8, seed
        assert _normwise(statespace_response(system, f, algorithm="solve").response, reference) <= 1e-9, seed
        for j, name in enumerate(model.force_inputs()):
            exact = tree_solve(model, w, model.force_vector(name))
            assert np.max(np.abs(auto.response[:, :, j] - exact) / np.abs(exact)) <= 1e-8, (seed, name)
        routes.append(auto.method)
    assert sum(route.startswith("state-space (modal") for route in routes) >= 9, routes


def _three_arms() -> LumpedModel:
    """A trunk with three identical arms: each antisymmetric pair of arm modes is a double pole."""
    arms = ("a1", "a2", "a3")
    springs = [("trunk", "ground", 2e4)] + [(a, "trunk", 1e3) for a in arms]
    dampers = [("trunk", "ground", 40.0)] + [(a, "trunk", 3.0) for a in arms]
    return LumpedModel({"trunk": 20.0, "a1": 1.5, "a2": 1.5, "a3": 1.5}, springs, dampers)


def _twin_oscillators() -> LumpedModel:
    """Two identical, uncoupled oscillators: every pole is double."""
    return LumpedModel(
        {"l": 2.0, "r": 2.0},
        [("l", "ground", 800.0), ("r", "ground", 800.0)],
        [("l", "ground", 4.0), ("r", "ground", 4.0)],
    )


@pytest.mark.parametrize("build", [_three_arms, _twin_oscillators])
def test_repeated_poles_stay_on_the_modal_route(build):
    model = build()
    system = to_statespace(model, "force")
    poles = np.linalg.eigvals(system.A)
    gaps = np.abs(poles[:, None] - poles[None, :]) / np.abs(poles)[:, None] + np.eye(len(poles))
    assert gaps.min() < 1e-12  # the poles really are repeated
    assert pole_residue_form(system).condition < 10  # and their eigenvectors are fine
    f = np.linspace(0.0, 10.0, 301)
    response = statespace_response(system, f)
    assert response.method.startswith("state-space (modal")
    assert _normwise(response.response, _complex_solve(model, model.force_inputs(), f)) <= 1e-10


def test_critically_damped_pair_falls_back_to_the_solve():
    m, k = 2.0, 800.0
    critical = LumpedModel({"m": m}, [("m", "ground", k)], [("m", "ground", 2 * np.sqrt(k * m))])
    system = to_statespace(critical, "force", outputs=["x_m"])
    assert modal_basis(np.asarray(system.A)).condition > 1e6  # a (numerically) defective double pole
    f = np.concatenate([[0.0, 1.0, 3.18, 10.0], np.linspace(0.5, 20.0, 40)])  # enough for the modal form
    response = statespace_response(system, f)
    assert response.method.startswith("state-space (solve: eigenvalue condition")
    w = 2 * np.pi * f
    expected = 1.0 / (k - m * w**2 + 2j * w * np.sqrt(k * m))
    np.testing.assert_allclose(response.complex("x_m"), expected, rtol=1e-12)
    with pytest.raises(BiodynError, match="algorithm = 'modal'"):
        statespace_response(system, f, algorithm="modal")


def _slow_pole_model() -> LumpedModel:
    """A mass on a stiff mount with a second mass hung by a soft spring and a stiff dashpot.

    Its poles run from -1e-8 rad/s (well damped, very slow) to -2e4 rad/s: twelve decades.
    """
    return LumpedModel(
        {"a": 1.0, "b": 1.0}, [("a", "ground", 1e4), ("a", "b", 1e-4)], [("a", "ground", 10.0), ("a", "b", 1e4)]
    )


def test_slow_well_damped_pole_keeps_zero_hz_exact():
    """Issue 9: 0 Hz is not 'on an undamped pole', and the modal route gives transmissibility 1."""
    model = _slow_pole_model()
    system = to_statespace(model, "base", outputs=["a_a", "a_b", "F_base"])
    assert np.abs(np.linalg.eigvals(system.A)).min() < 1e-7  # the slow pole is there
    response = statespace_response(system, [0.0, 1e-6, 1.0], algorithm="modal")
    assert response.method == "state-space (modal)"
    np.testing.assert_allclose(response.response[0, :2, 0], 1.0, rtol=0, atol=1e-14)
    assert response.complex("F_base")[0] == pytest.approx(model.total_mass, rel=1e-14)
    solve = statespace_response(system, [0.0, 1e-6, 1.0], algorithm="solve")
    assert _normwise(response.response, solve.response) <= 1e-12


def test_residue_refinement_makes_zero_hz_and_markov_parameters_exact():
    body = standing_model(clearance=0.01)
    system = to_statespace(body, "base")
    form = pole_residue_form(system)
    As, Bs, Cs, D = form.realisation
    static = D - Cs @ np.linalg.solve(As, Bs)
    np.testing.assert_allclose(form.evaluate([0.0])[0], static, rtol=0, atol=1e-14 * np.abs(static).max())
    weight = np.where(form.paired, 2.0, 1.0)[:, None, None]
    markov = (weight * form.residues).real.sum(axis=0)  # Σ R_k over every pole, conjugates included
    np.testing.assert_allclose(markov, Cs @ Bs, rtol=0, atol=1e-13 * np.abs(Cs @ Bs).max())


def test_check_catches_a_wrong_form():
    system = to_statespace(thesis_model(), "force", inputs=["F_feet"])
    form = pole_residue_form(system)
    omega = 2 * np.pi * np.logspace(-1, 3, 50)
    assert form.check(omega) <= MODAL_RTOL
    spoiled = type(form)(
        form.omega0,
        form.poles * (1 + 1e-6),
        form.paired,
        form.residues,
        form.feedthrough,
        form.condition,
        form.realisation,
    )
    assert spoiled.check(omega) > MODAL_RTOL


def test_evaluation_is_one_route_for_any_statespace():
    """A hand-made system with real and complex poles and feed-through, against control's own evaluation."""
    rng = np.random.default_rng(3)
    a = np.diag([-1.0, -20.0, -3.0, -3.0]) + np.diag([0.0, 0.0, 40.0], 1) - np.diag([0.0, 0.0, 40.0], -1)
    t = rng.standard_normal((4, 4))
    system = control.ss(
        t @ a @ np.linalg.inv(t), rng.standard_normal((4, 2)), rng.standard_normal((3, 4)), rng.standard_normal((3, 2))
    )
    w = np.logspace(-1, 3, 200)
    form = pole_residue_form(system)
    assert sorted(form.paired.tolist()) == [False, False, True]
    expected = np.moveaxis(system(1j * w), -1, 0)
    assert _normwise(form.evaluate(w), expected) <= 1e-12
