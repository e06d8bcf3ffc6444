"""Tests of biodyn_ctrl.dynamics.frequency_domain.tree_route: elimination of a tree with a running error bound.

The reference is the same system solved in exact rational arithmetic (:class:`fractions.Fraction`), by a
different algorithm (dense Gaussian elimination), then rounded once: it is within ``u`` of the exact value.
"""

from __future__ import annotations

from fractions import Fraction
from types import SimpleNamespace

import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel, calibrated_model, seated_model, standing_model, thesis_model
from biodyn_ctrl.dynamics.frequency_domain import biodynamic, tree_route
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import apparent_mass, transmissibility
from biodyn_ctrl.dynamics.frequency_domain.tree_route import TreeNetwork

U = np.finfo(float).eps / 2
BODIES = {"thesis": thesis_model, "standing": standing_model, "calibrated": calibrated_model, "seated": seated_model}


def _exact(model, omega: float) -> np.ndarray:
    """``x`` of ``(K − ω²M + jωC) x = k_g + jω c_g`` in exact complex rationals, rounded once at the end."""
    n = model.n
    w = Fraction(float(omega))

    def fr(v):
        return Fraction(float(v))

    kg, cg = model.ground_stiffness(), model.ground_damping()
    rows = [
        [(fr(model.K[i, j]) - (w * w * fr(model.M[i, i]) if i == j else 0), w * fr(model.C[i, j])) for j in range(n)]
        + [(fr(kg[i]), w * fr(cg[i]))]
        for i in range(n)
    ]

    def mul(a, b):
        return (a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0])

    def div(a, b):
        q = b[0] * b[0] + b[1] * b[1]
        return ((a[0] * b[0] + a[1] * b[1]) / q, (a[1] * b[0] - a[0] * b[1]) / q)

    for k in range(n):
        pivot = next(i for i in range(k, n) if rows[i][k] != (0, 0))
        rows[k], rows[pivot] = rows[pivot], rows[k]
        for i in range(k + 1, n):
            if rows[i][k] != (0, 0):
                f = div(rows[i][k], rows[k][k])
                rows[i] = [
                    (a[0] - p[0], a[1] - p[1]) for a, p in zip(rows[i], (mul(f, v) for v in rows[k]), strict=True)
                ]
    x = [None] * n
    for i in range(n - 1, -1, -1):
        s = rows[i][n]
        for j in range(i + 1, n):
            p = mul(rows[i][j], x[j])
            s = (s[0] - p[0], s[1] - p[1])
        x[i] = div(s, rows[i][i])
    return np.array([complex(float(a), float(b)) for a, b in x])


def _check_bound(model, omega):
    """``(x, e, reference)`` at ``omega``; asserts the bound covers the error wherever it is finite."""
    x, e = TreeNetwork.of(model).solve(np.asarray(omega, float))
    reference = np.array([_exact(model, w) for w in omega]).T
    finite = np.isfinite(e)
    error = np.abs(x - reference)
    assert np.all(error[finite] <= e[finite] + 2 * U * np.abs(reference[finite]))
    return x, e, reference


def _random_forest(seed: int) -> LumpedModel:
    """A random forest on 3-14 dofs: masses, springs and dampers over decades, some elements pure springs,
    several dofs on the platform (at least one per tree)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 15))
    names = [f"d{i}" for i in range(n)]
    masses = {name: float(10 ** rng.uniform(-1, 2)) for name in names}
    springs, dampers = [], []
    for i in range(1, n):
        if rng.uniform() < 0.85:  # else d_i starts a tree of its own
            j = int(rng.integers(0, i))
            springs.append((names[i], names[j], float(10 ** rng.uniform(2, 6))))
            if rng.uniform() < 0.8:
                dampers.append((names[i], names[j], float(10 ** rng.uniform(-1, 3))))
    parent_of = {a: b for a, b, _ in springs}
    for name in names:
        root = name
        while root in parent_of:
            root = parent_of[root]
        if name == root or rng.uniform() < 0.2:
            springs.append((name, "ground", float(10 ** rng.uniform(3, 6))))
            dampers.append((name, "ground", float(10 ** rng.uniform(0, 3))))
    return LumpedModel(masses, springs, dampers)


def test_the_bodies_are_trees_and_a_loop_or_a_full_damping_matrix_is_not():
    for build in BODIES.values():
        tree = TreeNetwork.of(build())
        assert tree is not None
        assert sorted(tree.dofs.tolist()) == list(range(build().n))
        assert np.all(tree.up[tree.levels[-1][0] :] == -1)  # the last level: the roots
    loop = LumpedModel(
        {"a": 1.0, "b": 2.0, "c": 3.0},
        [("a", "b", 1e3), ("b", "c", 1e3), ("c", "a", 1e3), ("a", "ground", 1e4)],
        [("a", "ground", 10.0)],
    )
    assert TreeNetwork.of(loop) is None
    assert TreeNetwork.of(standing_model().with_damping("modal", damping_ratio=0.2)) is None  # a full C
    # Rayleigh damping, αM + βK, keeps the tree: dashpots βk_ij between the segments, αm_i + βk_g to the platform
    assert TreeNetwork.of(standing_model().with_damping("rayleigh", damping_ratio=(0.2, 0.2), at_hz=(2.0, 20.0)))


@pytest.mark.parametrize("name", BODIES)
def test_the_bound_covers_the_exact_error_on_every_body(name):
    body = BODIES[name]()
    omega = 2 * np.pi * np.array([0.0, 0.3, 2.0, 5.5, 11.0, 30.0, 80.0, 300.0, 1000.0])
    x, e, reference = _check_bound(body, omega)
    assert np.all(e <= 1e-10 * np.abs(x))  # tight: no frequency falls back (the head's 1e-26 at 1 kHz included)
    np.testing.assert_allclose(x[:, 0], 1.0, rtol=1e-14)  # 0 Hz: the body moves with the platform
    assert np.abs(x[:, -1]).min() < 1e-6  # far above the modes, values far below the peak


@pytest.mark.parametrize("seed", range(8))
def test_the_bound_covers_the_exact_error_on_random_forests(seed):
    model = _random_forest(seed)
    modes = np.sqrt(np.abs(np.linalg.eigvals(np.linalg.solve(model.M, model.K))))
    omega = np.concatenate([[0.0], np.geomspace(0.2 * modes.min(), 50 * modes.max(), 14), modes])
    x, e, reference = _check_bound(model, omega)
    assert np.mean(np.isfinite(e)) > 0.8  # the check above is not vacuous


def test_an_undamped_subtree_at_its_resonance_fails_and_the_named_responses_fall_back(monkeypatch):
    # a trunk on the platform and an arm on a pure spring: with the trunk held, the arm resonates at 10 rad/s;
    # there, a tuned absorber, it holds the trunk still (its exact motion is 0)
    body = LumpedModel(
        {"trunk": 10.0, "arm": 1.0}, [("trunk", "ground", 5e4), ("arm", "trunk", 100.0)], [("trunk", "ground", 60.0)]
    )
    omega = np.array([5.0, 10.0, 20.0])
    x, e = TreeNetwork.of(body).solve(omega)
    assert np.all(np.isinf(e[:, 1])) and np.all(np.isfinite(e[:, [0, 2]]))
    calls = []
    refined = biodynamic.refined_response

    def spy(*args, **kwargs):
        calls.append(args[6])
        return refined(*args, **kwargs)

    monkeypatch.setattr(biodynamic, "refined_response", spy)
    f = omega / (2 * np.pi)
    got = transmissibility(body, f, to=["trunk", "arm"])
    np.testing.assert_allclose(calls[0], omega[[1]])  # only the failed frequency, by the modal route
    reference = np.array([_exact(body, w) for w in omega])
    assert reference[1, 0] == 0
    for k, name in enumerate(("trunk", "arm")):
        np.testing.assert_allclose(got.complex(f"a_{name}"), reference[:, k], rtol=1e-8, atol=1e-14)


@pytest.mark.parametrize("name", BODIES)
def test_the_named_responses_by_the_tree_and_by_the_modal_route_agree(name, monkeypatch):
    body = BODIES[name]()
    f = np.geomspace(0.1, 1000.0, 400)
    by_tree = (apparent_mass(body, f).complex("F_base"), transmissibility(body, f, to=list(body.dofs)).response)
    monkeypatch.setattr(biodynamic, "MAX_FREQUENCIES", 0)  # every call by the modal route
    by_modal = (apparent_mass(body, f).complex("F_base"), transmissibility(body, f, to=list(body.dofs)).response)
    for tree_values, modal_values in zip(by_tree, by_modal, strict=True):
        np.testing.assert_allclose(tree_values, modal_values, rtol=2e-8, atol=0)  # each certified to 1e-8


def test_apparent_mass_rows_and_offset():
    body = LumpedModel(
        {"a": 2.0, "b": 3.0}, [("a", "ground", 4e3), ("b", "a", 1e3)], [("a", "ground", 20.0), ("b", "a", 5.0)]
    )
    tree = TreeNetwork.of(body)
    omega = np.array([0.0, 7.0, 25.0, 400.0])
    y, ok = tree.respond(omega, body.masses[None], np.array([1.5]), 2.5e-9)
    x = np.array([_exact(body, w) for w in omega])
    np.testing.assert_allclose(y[0, 0], x @ body.masses + 1.5, rtol=1e-12)
    assert ok.all() and y[0, 0, 0] == pytest.approx(6.5, rel=1e-15)  # 0 Hz: all of the mass


def test_results_are_not_views_of_the_kept_work_arrays():
    body = standing_model()
    tree = TreeNetwork.of(body)
    first, _ = tree.respond(np.array([3.0, 30.0]), np.eye(body.n), np.zeros(body.n), 2.5e-9)
    kept = first.copy()
    tree.respond(np.array([300.0, 600.0]), np.eye(body.n), np.zeros(body.n), 2.5e-9)
    x, _ = tree.solve(np.array([3.0, 30.0]))
    tree.solve(np.array([100.0, 200.0]))
    np.testing.assert_array_equal(first, kept)
    np.testing.assert_array_equal(x, kept[:, 0])


def test_more_frequencies_than_the_limit_take_the_modal_route(monkeypatch):
    monkeypatch.setattr(tree_route.TreeNetwork, "of", classmethod(lambda cls, model: pytest.fail("tree used")))
    body = standing_model()
    apparent_mass(body, np.linspace(0.5, 80.0, biodynamic.MAX_FREQUENCIES + 1))


def test_an_overflowing_element_fails_the_tree_and_the_named_response_says_why():
    # a "rigid" dashpot: |z + D|² overflows, which would make w = 0 and hide the child with a tiny bound
    body = LumpedModel({"p": 1.0, "c": 3.0}, [("p", "ground", 1e4)], [("c", "p", 1e155)])
    x, e = TreeNetwork.of(body).solve(np.array([10.0, 50.0, 100.0]))
    assert np.all(np.isinf(e))
    with pytest.raises(BiodynError, match="rigid link"):
        transmissibility(body, [10.0 / (2 * np.pi)], to="p")


def test_a_non_reciprocal_or_non_network_matrix_is_not_a_tree():
    body = LumpedModel({"a": 1.0, "b": 2.0}, [("a", "ground", 1e3), ("b", "a", 1e2)], [("a", "ground", 1.0)])

    def like(K=body.K, C=body.C):
        return SimpleNamespace(
            K=K, C=C, M=body.M, ground_stiffness=body.ground_stiffness, ground_damping=body.ground_damping
        )

    assert TreeNetwork.of(like()) is not None
    skew = body.K.copy()
    skew[0, 1] *= 2.0  # not symmetric
    assert TreeNetwork.of(like(K=skew)) is None
    off = body.K.copy()
    off[0, 0] += 5.0  # a diagonal that is not the sum of its elements
    assert TreeNetwork.of(like(K=off)) is None
