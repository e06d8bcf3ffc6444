"""The default frequency route (issue 19): the modal form certified or refined to every value's 1e-8.

The truth is an independent computation: the complex solve of ``(K − ω²M + jωC) X = F`` in absolute
coordinates (``v = jωX``, ``a = −ω²X``), the same solve with the platform's drive ``(k_g + jωc_g)`` for
the named responses, and for the relative-coordinate realisations (base excitation, a body on a seat)
the realisation's own batched LU solve wherever its rounding bound says the realisation holds the
value. Every comparison is pointwise: each value against itself.
"""

from __future__ import annotations

import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.design.blocks import seat
from biodyn_ctrl.design.mounting import mount
from biodyn_ctrl.dynamics.eigenbasis import modal_basis
from biodyn_ctrl.dynamics.frequency_domain import blocks, refinement
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import base_drive, transmissibility
from biodyn_ctrl.dynamics.frequency_domain.modal_certificate import ModalInverse, ModalStart
from biodyn_ctrl.dynamics.frequency_domain.realisation import realise
from biodyn_ctrl.dynamics.frequency_domain.refinement import (
    MIN_FREQUENCIES,
    ROUTE_SOLVE,
    _Refiner,
    _solve,
    refined_statespace_response,
)
from biodyn_ctrl.dynamics.frequency_domain.solve import ss_response
from biodyn_ctrl.dynamics.systems import to_statespace

RTOL = 1e-8
INPUTS = ["F_feet", "F_hands", "F_right_hand", "F_left_hand"]
BAND = np.geomspace(0.1, 1000.0, 1500)  # Hz: below the first mode to far above the last


def force_truth(model, omega):
    pencil = model.K[None] - omega[:, None, None] ** 2 * model.M[None] + 1j * omega[:, None, None] * model.C[None]
    forces = np.column_stack([model.force_vector(name) for name in INPUTS])
    x = np.linalg.solve(pencil, np.broadcast_to(forces, (len(omega),) + forces.shape))
    return np.concatenate([x, 1j * omega[:, None, None] * x, -(omega[:, None, None] ** 2) * x], axis=1)


def base_truth(model, omega, outputs):
    """``a_<dof>/a_base`` and ``F_base/a_base`` by the complex solve in absolute coordinates."""
    pencil = model.K[None] - omega[:, None, None] ** 2 * model.M[None] + 1j * omega[:, None, None] * model.C[None]
    drive = model.ground_stiffness()[None, :] + 1j * omega[:, None] * model.ground_damping()[None, :]
    x = np.linalg.solve(pencil, drive[..., None])[..., 0]
    rows = np.array([model.masses if name == "F_base" else np.eye(model.n)[model.index(name[2:])] for name in outputs])
    offset = np.array([getattr(model, "base_mass", 0.0) if name == "F_base" else 0.0 for name in outputs])
    return (x @ rows.T + offset)[:, :, None]


def deepest_minima(truth_fn, omega, count=30, iterations=30):
    """The deepest local minima of every channel's |H| (antiresonances), by golden section (rad/s)."""
    flat = np.abs(truth_fn(omega)).reshape(omega.size, -1)
    idx, ch = np.nonzero((flat[1:-1] < flat[:-2]) & (flat[1:-1] < flat[2:]))
    idx = idx + 1
    depth = flat[idx, ch] / np.maximum(flat[idx - 1, ch], flat[idx + 1, ch])
    keep = np.argsort(depth)[:count]
    idx, ch = idx[keep], ch[keep]
    lo, hi = omega[idx - 1], omega[idx + 1]
    g = (np.sqrt(5) - 1) / 2
    for _ in range(iterations):
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        v = np.abs(truth_fn(np.concatenate([a, b]))).reshape(2 * a.size, -1)
        left = v[np.arange(a.size), ch] < v[a.size + np.arange(a.size), ch]
        hi, lo = np.where(left, b, hi), np.where(left, lo, a)
    return (lo + hi) / 2


def pointwise(approx, truth, mask=None):
    scale = np.abs(truth)
    ok = (scale > 0) if mask is None else (scale > 0) & mask
    return float((np.abs(approx - truth)[ok] / scale[ok]).max())


def matrices(system):
    return tuple(np.asarray(x, float) for x in (system.A, system.B, system.C, system.D))


BODIES = {
    "thesis": bd.thesis_model,
    "standing": bd.standing_model,
    "calibrated": bd.calibrated_model,
    "seated": lambda: bd.calibrated_model(posture="seated"),
}
#: The calibrated bodies' dashpots fill the antiresonances and damp far segments less steeply.
HEAVILY_DAMPED = ("calibrated", "seated")


@pytest.fixture(scope="module", params=sorted(BODIES))
def body(request):
    return request.param, BODIES[request.param]()


def test_force_response_every_value_to_1e8_of_itself(body):
    """4 force inputs × 45 outputs (x, v, a of every segment), 0.1–1000 Hz with the deepest antiresonances."""
    name, model = body
    omega = 2 * np.pi * BAND
    deep = deepest_minima(lambda w: force_truth(model, w), omega)
    omega = np.union1d(omega, deep)
    truth = force_truth(model, omega)
    system = to_statespace(model, "force", inputs=INPUTS)
    h, info = refined_statespace_response(*matrices(system), omega, diagnostics=True)
    assert pointwise(h, truth) <= RTOL
    # the front door's default is this route (Hz at the user's side)
    front = bd.frequency_response(system, omega / (2 * np.pi))
    assert front.method.startswith("state-space (modal, certified")
    assert pointwise(front.response, truth) <= RTOL
    # the comparison reached what it is meant to: far above the modes the smallest values are tiny,
    # and the antiresonances are deep (each minimum far below its channel's typical size)
    assert np.abs(truth).min() < 1e-13
    at_minima = np.abs(force_truth(model, deep)).reshape(deep.size, -1)
    depth = np.min(at_minima / np.median(np.abs(truth).reshape(omega.size, -1), axis=0))
    assert depth < (0.5 if name in HEAVILY_DAMPED else 1e-3)
    # most frequencies never reach the solve (the route is not the solve in disguise)
    assert np.mean(info.route == ROUTE_SOLVE) < 0.5


def test_named_responses_every_value_to_1e8_of_itself(body):
    """Transmissibility to every segment and the apparent mass, absolute coordinates, 0.1–1000 Hz."""
    name, model = body
    outputs = [f"a_{d}" for d in model.dofs]
    exact = base_truth(model, 2 * np.pi * BAND, outputs + ["F_base"])
    trans = transmissibility(model, BAND, to=list(model.dofs))
    mass = bd.apparent_mass(model, BAND)
    assert pointwise(trans.response, exact[:, :-1]) <= RTOL
    assert pointwise(mass.response, exact[:, -1:]) <= RTOL
    assert trans.method.startswith("absolute coordinates")
    # far above the modes, a far segment's transmissibility is tiny (less so through the calibrated dashpots)
    assert np.abs(exact).min() < (1e-6 if name in HEAVILY_DAMPED else 1e-10)


def test_base_excitation_and_a_mounted_body_agree_with_their_realisation():
    """Relative coordinates: judged where the realisation itself holds the value (ss_response's bound)."""
    omega = 2 * np.pi * np.geomspace(0.1, 1000.0, 600)
    systems = [
        to_statespace(bd.standing_model(), "base"),
        mount(bd.standing_model(), seat(60e3, 600.0, 3.0, suspension=(15.0, 12e3, 800.0))),
    ]
    for system in systems:
        solve, bound = ss_response(system, omega, error_bound=True)
        solve, bound = np.moveaxis(solve, -1, 0), np.moveaxis(bound, -1, 0)
        held = bound <= 1e-10 * np.abs(solve)
        assert held.mean() > 0.8
        h = refined_statespace_response(*matrices(system), omega)
        assert pointwise(h, solve, held) <= RTOL


def test_accelerations_are_exact_multiples_of_displacement():
    """Under force, a = C z + D equals s² x exactly (C_a = A_v, D_a = B_v): the route gives −ω² x."""
    model = bd.thesis_model()
    system = to_statespace(model, "force", inputs=["F_feet"])
    omega = 2 * np.pi * np.geomspace(0.5, 200.0, 64)
    h = refined_statespace_response(*matrices(system), omega)
    n = model.n
    np.testing.assert_array_equal(h[:, 2 * n :, 0], -(omega[:, None] ** 2) * h[:, :n, 0] * 1.0)
    A, B, C, D = matrices(system)
    real = realise(A, B, None, C, D, None, np.linalg.eigvals(A))
    assert real.outputs.dense_rows.size == 0 and real.P.size == n  # every output a state, velocity or s² x
    A, B, C, D = matrices(to_statespace(model, "base"))
    real = realise(A, B, None, C, D, None, np.linalg.eigvals(A))
    assert set(real.outputs.dense_rows.tolist()) >= set(range(n))  # a = s ż + a_base cancels: kept as C z + D


def _nearly_defective(kappa=5e5, zeta=3e-9, w0=2 * np.pi * 5.0, split=1e-6):
    """Two lightly damped pairs ~1e-6 apart, coupled so that the eigenvalue condition is ``kappa`` (< 1e6)."""

    def block(s, w):
        return np.array([[s, w], [-w, s]])

    w1, w2 = w0, w0 * (1 + split)
    A = np.block([[block(-zeta * w1, w1), kappa * (w2 - w1) * np.eye(2)], [np.zeros((2, 2)), block(-zeta * w2, w2)]])
    return A, np.array([[0.0], [0.0], [0.0], [1.0]]), np.eye(4), np.zeros((4, 1))


def test_falls_back_exactly_where_refinement_cannot_converge():
    w0 = 2 * np.pi * 5.0
    A, B, C, D = _nearly_defective()
    near = np.geomspace(1e-9, 1e-3, 150)
    omega = np.sort(np.concatenate([w0 * np.linspace(0.5, 2.0, 300), w0 * (1 + near), w0 * (1 - near)]))
    h, info = refined_statespace_response(A, B, C, D, omega, diagnostics=True)
    assert 1e5 < info.condition < 1e6  # diagonalisable, below the refusal threshold
    solve = refined_statespace_response(A, B, C, D, omega, algorithm="solve")
    unchecked = refined_statespace_response(A, B, C, D, omega, algorithm="refine-only")  # 2 steps, no fallback
    miss = (np.abs(unchecked - solve) / np.abs(solve)).max(axis=(1, 2)) > RTOL
    fallback = info.route == ROUTE_SOLVE
    assert miss.any()  # there is something to fall back for
    assert np.all(fallback[miss])  # wherever two refinement steps miss 1e-8, the solve is taken
    assert np.all(np.abs(omega[fallback] / w0 - 1) < 1e-5)  # and only in a narrow band around the pair
    assert not fallback[np.abs(omega / w0 - 1) > 1e-4].any()
    assert pointwise(h, solve) <= RTOL
    assert "solved at" in info.summary()


def test_defective_rigid_body_solves_everywhere_and_refuses_0_hz():
    free = LumpedModel({"a": 1.0, "b": 2.0}, [("a", "b", 100.0)], [("a", "b", 1.0)])
    system = to_statespace(free, "force")
    omega = 2 * np.pi * np.geomspace(0.01, 100.0, 200)
    h, info = refined_statespace_response(*matrices(system), omega, diagnostics=True)
    assert np.all(info.route == ROUTE_SOLVE) and "condition" in info.reason
    expected = np.moveaxis(ss_response(system, omega), -1, 0)
    assert pointwise(h, expected) <= 1e-10
    with pytest.raises(BiodynError, match="undamped pole"):
        refined_statespace_response(*matrices(system), np.array([0.0, 1.0]))


def test_refuses_a_frequency_on_an_undamped_pole():
    osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)])  # no damper: poles at ±10j rad/s
    with pytest.raises(BiodynError, match="undamped pole"):
        refined_statespace_response(*matrices(to_statespace(osc)), np.linspace(9.0, 11.0, 21))
    with pytest.raises(BiodynError, match="undamped pole"):
        bd.frequency_response(to_statespace(osc), np.linspace(9.0, 11.0, 21) / (2 * np.pi))


@pytest.mark.parametrize("field", ["A", "B", "C", "D"])
def test_nan_entries_are_one_clear_error(field):
    A, B, C, D = matrices(to_statespace(bd.thesis_model(), "force", inputs=["F_feet"]))
    parts = {"A": A, "B": B, "C": C, "D": D}
    parts[field] = parts[field].copy()
    parts[field][1, 0] = np.nan
    with pytest.raises(BiodynError, match=rf"^{field}\[1, 0\] = nan: .*NaN"):
        refined_statespace_response(parts["A"], parts["B"], parts["C"], parts["D"], np.linspace(1, 100, 50))


def test_the_front_door_refuses_an_unknown_algorithm_and_a_nan_system():
    import control

    system = to_statespace(bd.thesis_model(), "force", inputs=["F_feet"])
    with pytest.raises(BiodynError, match=r"'auto', 'modal', 'solve'"):
        bd.frequency_response(system, [1.0, 2.0], algorithm="fastest")
    A, B, C, D = matrices(system)
    A[3, 20] = np.nan
    bad = control.ss(A, B, C, D, inputs=system.input_labels, outputs=system.output_labels)
    with pytest.raises(BiodynError, match=r"A\[3, 20\] = nan"):
        bd.frequency_response(bad, np.linspace(1.0, 10.0, 40))


def test_real_poles_and_few_frequencies():
    """An overdamped network has real poles; fewer than MIN_FREQUENCIES frequencies go to the solve."""
    chain = LumpedModel(
        {"a": 1.0, "b": 2.0, "c": 0.5},
        [("a", "ground", 1e3), ("b", "a", 2e3), ("c", "b", 5e2)],
        [("a", "ground", 400.0), ("b", "a", 300.0), ("c", "b", 90.0)],
    )
    system = to_statespace(chain, "force")
    assert np.any(np.abs(np.linalg.eigvals(system.A).imag) == 0)
    omega = 2 * np.pi * np.geomspace(0.01, 500.0, 400)
    pencil = chain.K[None] - omega[:, None, None] ** 2 * chain.M[None] + 1j * omega[:, None, None] * chain.C[None]
    x = np.linalg.solve(pencil, np.broadcast_to(np.eye(3), (omega.size, 3, 3)))
    h = refined_statespace_response(*matrices(system), omega)
    assert pointwise(h[:, :3, :3], x) <= RTOL
    few, info = refined_statespace_response(*matrices(system), omega[: MIN_FREQUENCIES - 1], diagnostics=True)
    assert np.all(info.route == ROUTE_SOLVE)
    assert pointwise(few[:, :3, :3], x[: MIN_FREQUENCIES - 1]) <= 1e-12


def _refined_reference(real, modal, nu, m):
    """``(lu, reference)``: the LU solution, and it refined twice with the direct residual."""
    lu = np.empty((real.U.size, m, nu.size), complex)
    _solve(real, nu, lu, np.arange(nu.size))
    work = _Refiner(real, modal, nu, m)
    reference = lu.copy()
    for _ in range(2):
        reference += work.correct(work.residual(reference, work.rhs()))
    return lu, reference


@pytest.mark.parametrize("excitation", ["force", "base", "named"])
def test_the_start_certificate_bounds_the_actual_error(excitation):
    """Step 0 accepts the modal start on its a-posteriori bound: the bound must exceed the actual error."""
    model = bd.standing_model()  # its start errors reach 4e-9: measurable against the reference
    if excitation == "named":  # absolute coordinates, drive (k_g + s c_g) x_b: the B1 terms
        A, B, B1 = base_drive(model)
        C, D = np.hstack([np.eye(model.n), np.zeros((model.n, model.n))]), np.zeros((model.n, 1))
    else:
        system = to_statespace(model, excitation, **({"inputs": INPUTS} if excitation == "force" else {}))
        (A, B, C, D), B1 = matrices(system), None
    real = realise(A, B, B1, C, D, None, np.linalg.eigvals(A))
    modal = ModalInverse(real.As, modal_basis(real.As), real.U, real.E)
    nu = 2 * np.pi * np.geomspace(0.1, 1000.0, 1000) / real.omega0
    fl = modal.distances(nu)
    u0, bound, _ = ModalStart(real, modal).start(nu, modal.rho(nu, fl), fl)
    lu, reference = _refined_reference(real, modal, nu, u0.shape[1])
    error = np.abs(u0 - reference)
    measurable = error > 100 * np.abs(lu - reference)  # where the reference is much better than the start
    assert measurable.mean() > 0.1
    assert np.all(error[measurable] <= bound[measurable])


def _apparent_mass_rows(model, offset=None):
    """``F_base = Σ m_i x_i + m_0`` per unit ``x_base`` (absolute coordinates), as ``(C, D)``."""
    C = np.hstack([model.masses[None, :], np.zeros((1, model.n))])
    m0 = getattr(model, "base_mass", 0.0) if offset is None else offset
    return C, np.array([[m0]])


@pytest.mark.parametrize("name", sorted(BODIES))
def test_the_output_start_certificate_bounds_the_actual_error(name):
    """Few dense outputs (the apparent mass) are made from their own residues: the bound exceeds the error."""
    model = BODIES[name]()
    A, B, B1 = base_drive(model)
    C, D = _apparent_mass_rows(model)
    real = realise(A, B, B1, C, D, None, np.linalg.eigvals(A))
    modal = ModalInverse(real.As, modal_basis(real.As), real.U, real.E)
    first = ModalStart(real, modal)
    assert first.outputs is not None  # one output, 15 states: the output start applies
    nu = 2 * np.pi * np.geomspace(0.1, 1000.0, 1000) / real.omega0
    fl = modal.distances(nu)
    rho = modal.rho(nu, fl)
    y, bound = first.output_start(nu, rho, fl)
    u0, _, _ = first.start(nu, rho, fl)
    assert pointwise(y, real.outputs.evaluate(u0, 1j * nu)) <= 1e-12  # the state route's start, made another way
    lu, reference = _refined_reference(real, modal, nu, u0.shape[1])
    exact = real.outputs.evaluate(reference, 1j * nu)
    error = np.abs(y - exact)
    measurable = error > 100 * np.abs(real.outputs.evaluate(lu, 1j * nu) - exact)
    # the standing and seated bodies' start errors reach far above the reference's (a test that can fail)
    assert measurable.mean() > (0.1 if name in ("standing", "seated") else 0.01)
    assert np.all(error[measurable] <= bound[measurable])
    if name != "calibrated":  # its start is refined on the state route too (step 1 at most frequencies)
        assert np.mean(bound <= 1e-8 * np.abs(y)) > 0.9  # tight enough to accept the start nearly everywhere


def test_folding_the_s_terms_into_the_residues_keeps_the_start_within_its_rounding_bound():
    """``s (αS + βQ) = 2α + (ασ − βω)S + (αω + βσ)Q``: the folded start is the unfolded one up to its bound."""
    model = bd.calibrated_model(posture="seated")
    A, B, B1 = base_drive(model)
    C, D = np.hstack([np.eye(model.n), np.zeros((model.n, model.n))]), np.zeros((model.n, 1))
    real = realise(A, B, B1, C, D, None, np.linalg.eigvals(A))
    modal = ModalInverse(real.As, modal_basis(real.As), real.U, real.E)
    first = ModalStart(real, modal)
    nu = 2 * np.pi * np.geomspace(0.1, 1000.0, 800) / real.omega0
    phi = first.factors(nu)
    assert phi.shape[0] == first.n + 1 < first.n_terms  # half the terms of the two sources
    folded = first.start_res @ phi
    full = first._residual_factors(phi, nu)  # [S; Q; R; s S; s Q; s R; 1; s]
    terms = np.zeros((first.n_terms, real.U.size, 1))
    for k, b in enumerate([real.B0, real.B1]):  # the unfolded residues of each source, as the state start had them
        hp, hr = modal.yp @ b, modal.yr @ b
        terms[k * first.n : (k + 1) * first.n] = first._pole_residues(modal.vp[real.U], modal.vr[real.U], hp, hr)
    unfolded = terms.reshape(first.n_terms, -1).T @ full
    allowed = first.gamma_s * (first.abs_start_res @ np.abs(phi))
    assert np.all(np.abs(folded - unfolded) <= 2 * allowed)  # each within the rounding both sums may have
    assert np.max(np.abs(folded - unfolded)) < 1e-13 * np.max(np.abs(unfolded))  # normwise: round-off


@pytest.mark.parametrize("seed", range(6))
def test_the_output_start_holds_on_random_chains(seed):
    """Random chains on a platform (masses, springs and dashpots spread over decades): bound ≥ error, values to 1e-8."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 12))
    m = 10.0 ** rng.uniform(-1, 1.5, n)
    k = 10.0 ** rng.uniform(3, 6, n)  # k[0] to the platform, k[i] between i - 1 and i
    c = k * 10.0 ** rng.uniform(-4, -2, n)
    lap = np.diag(np.r_[k[1:], 0.0] + k) - np.diag(k[1:], 1) - np.diag(k[1:], -1)
    damp = np.diag(np.r_[c[1:], 0.0] + c) - np.diag(c[1:], 1) - np.diag(c[1:], -1)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-lap / m[:, None], -damp / m[:, None]]])
    B0 = np.r_[np.zeros(n), k[0] / m[0], np.zeros(n - 1)][:, None]
    B1 = np.r_[np.zeros(n), c[0] / m[0], np.zeros(n - 1)][:, None]
    C, D = np.hstack([m[None, :], np.zeros((1, n))]), np.zeros((1, 1))  # the platform's force per unit x_base
    omega = np.geomspace(0.05, 50.0, 600) * np.sqrt(k.min() / m.max())
    real = realise(A, B0, B1, C, D, None, np.linalg.eigvals(A))
    modal = ModalInverse(real.As, modal_basis(real.As), real.U, real.E)
    first = ModalStart(real, modal)
    assert first.outputs is not None
    nu = omega / real.omega0
    fl = modal.distances(nu)
    y, bound = first.output_start(nu, modal.rho(nu, fl), fl)
    lu, reference = _refined_reference(real, modal, nu, 1)
    exact = real.outputs.evaluate(reference, 1j * nu)
    error = np.abs(y - exact)
    measurable = error > 100 * np.abs(real.outputs.evaluate(lu, 1j * nu) - exact)
    assert measurable.any()
    assert np.all(error[measurable] <= bound[measurable])
    routed, _ = refinement.refined_response(A, B0, B1, C, D, None, omega, rtol=RTOL)
    solved, _ = refinement.refined_response(A, B0, B1, C, D, None, omega, rtol=RTOL, force_solve=True)
    assert pointwise(routed, solved) <= RTOL


def test_an_output_that_cancels_leaves_the_output_start_for_the_state_route(monkeypatch):
    """``F_base − M_total`` vanishes at 0 Hz: there the output start fails its test and the state route decides."""
    model = bd.standing_model()
    A, B, B1 = base_drive(model)
    C, D = _apparent_mass_rows(model, offset=-float(model.masses.sum()))
    omega = 2 * np.pi * np.geomspace(0.01, 100.0, 2000)
    y, info = refinement.refined_response(A, B, B1, C, D, None, omega, rtol=RTOL)
    low = omega < 2 * np.pi * 0.1
    assert np.any(info.route[low] != refinement.ROUTE_START)  # the output start was refused there
    assert np.all(info.route[~low] == refinement.ROUTE_START)
    # the state route alone (the output start disabled) gives the same values
    monkeypatch.setattr(refinement, "ModalStart", type("StateOnly", (ModalStart,), {"__init__": _state_only_init}))
    y_state, _ = refinement.refined_response(A, B, B1, C, D, None, omega, rtol=RTOL)
    assert pointwise(y, y_state) <= RTOL


def _state_only_init(self, real, modal):
    ModalStart.__init__(self, real, modal)
    self.outputs = None


def test_results_are_not_views_of_the_reused_work_arrays():
    """The work arrays are kept between calls: a second call must leave the first call's values alone."""
    f = np.geomspace(0.5, 80.0, 3000)
    first = bd.apparent_mass(bd.standing_model(), f).response.copy()
    kept = bd.apparent_mass(bd.standing_model(), f)
    trans = transmissibility(bd.standing_model(), f, to=["head"])
    bd.apparent_mass(bd.seated_model(), f)
    transmissibility(bd.seated_model(), f, to=["head"])
    assert np.array_equal(kept.response, first)
    assert np.array_equal(trans.response, transmissibility(bd.standing_model(), f, to=["head"]).response)


def test_blocks_on_threads_give_the_values_of_one_thread(monkeypatch):
    """The route's blocks run side by side on threads; the values and routes are those of one thread."""
    model = bd.thesis_model()
    omega = 2 * np.pi * np.geomspace(0.1, 1000.0, 6000)
    system = to_statespace(model, "force", inputs=INPUTS)
    results = {}
    for workers in (1, 3):
        monkeypatch.setattr(refinement, "route_workers", lambda frequencies, values=None, workers=workers: workers)
        results[workers] = refined_statespace_response(*matrices(system), omega, diagnostics=True)
    (one, info_one), (three, info_three) = results[1], results[3]
    assert len(blocks.block_edges(omega.size, 3)) - 1 == 3  # three blocks, one per thread
    assert pointwise(three, one) <= 1e-12  # the same products, up to how BLAS splits a block
    assert np.all(np.isfinite(info_three.rho)) and np.allclose(info_three.rho, info_one.rho, rtol=1e-12, atol=0)
    assert np.array_equal(info_three.route, info_one.route)
    assert pointwise(three, force_truth(model, omega)) <= RTOL


def test_threads_follow_the_blas_limit():
    """As many threads as BLAS may use (at most the cores): one under a limit of one, and for short grids."""
    threadpoolctl = pytest.importorskip("threadpoolctl")
    with threadpoolctl.threadpool_limits(limits=1, user_api="blas"):
        assert blocks.route_workers(100_000) == 1
    assert blocks.route_workers(2 * blocks.MIN_BLOCK - 1) == 1
    assert 1 <= blocks.route_workers(100_000) <= blocks.MAX_WORKERS
    # a response with few values per frequency (one input, a handful of outputs) stays on one thread
    assert blocks.route_workers(100_000, values=blocks.MIN_VALUES_FOR_THREADS - 1) == 1
    assert blocks.route_workers(100_000, values=blocks.MIN_VALUES_FOR_THREADS) == blocks.route_workers(100_000)
    edges = blocks.block_edges(10_000, 2)
    sizes = np.diff(edges)
    assert edges[0] == 0 and edges[-1] == 10_000 and sizes.max() <= blocks.BLOCK and (len(sizes) % 2 == 0)
