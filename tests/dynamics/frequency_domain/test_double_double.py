"""Tests of the double-double products of the modal certificate (issue 19): exact where they must be."""

from fractions import Fraction

import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import base_drive
from biodyn_ctrl.dynamics.frequency_domain.modal_certificate import dd_matmul, two_prod

U = 2.0**-53  # the unit round-off of double precision


def exact_product(a, b):
    """``a @ b`` in rational arithmetic, and ``|a| @ |b|`` (what a rounding bound scales with)."""
    fa = [[Fraction(float(x)) for x in row] for row in a]
    fb = [[Fraction(float(x)) for x in row] for row in b]
    k = range(len(fb))
    exact = [[sum((row[t] * fb[t][j] for t in k), Fraction(0)) for j in range(len(fb[0]))] for row in fa]
    size = np.abs(a) @ np.abs(b)
    return exact, size


def sparse(rng, shape, density):
    a = rng.standard_normal(shape) * 2.0 ** rng.integers(-20, 20, shape)
    return np.where(rng.random(shape) < density, a, 0.0)


def test_two_prod_is_exact():
    rng = np.random.default_rng(0)
    a, b = rng.standard_normal(200) * 1e5, rng.standard_normal(200) * 1e-7
    p, e = two_prod(a, b)
    assert all(
        Fraction(float(x)) * Fraction(float(y)) == Fraction(float(h)) + Fraction(float(lo))
        for x, y, h, lo in zip(a, b, p, e)
    )
    assert np.any(e != 0)  # the low parts carry what the rounded products lose


@pytest.mark.parametrize(
    ("shape", "density"),
    [((7, 9, 4), 0.4), ((12, 12, 5), 0.15), ((6, 5, 3), 1.0), ((5, 3, 2), 0.9), ((4, 6, 3), 0.0), ((0, 3, 2), 0.5)],
)
def test_dd_matmul_is_the_exact_product_to_double_double_rounding(shape, density):
    rng = np.random.default_rng(sum(shape))
    n, k, m = shape
    a, b = sparse(rng, (n, k), density), rng.standard_normal((k, m)) * 2.0 ** rng.integers(-20, 20, (k, m))
    if n > 1 and density:
        a[0] = 0.0  # a row of zeros
        a[1, :2] = 1.0  # and one with cancellation:  x − x
        b[1] = -b[0]
    hi, lo = dd_matmul(a, b)
    assert hi.shape == lo.shape == (n, m)
    exact, size = exact_product(a, b)
    for i in range(n):
        for j in range(m):
            value = exact[i][j]
            error = abs(Fraction(float(hi[i, j])) + Fraction(float(lo[i, j])) - value)
            assert error <= 16 * np.log2(max(k, 2) + 1) * U * U * size[i, j]  # about 2⁻¹⁰⁶ of Σ|a||b| per level
            assert abs(Fraction(float(hi[i, j])) - value) <= abs(value) * U * 1.0000001 + 16 * k * U * U * size[i, j]
            assert abs(lo[i, j]) <= U * abs(hi[i, j])  # a normalised pair


def test_dd_matmul_of_the_balanced_body_matches_the_rational_product():
    """The product the certificate makes: the sparse state matrix times its (dense) eigenvectors."""
    A, _, _ = base_drive(bd.standing_model())
    vectors = np.linalg.eig(A)[1]
    b = np.hstack([vectors.real, vectors.imag])[:, ::3]
    assert np.count_nonzero(A) < A.size / 4  # mostly zeros: the products skipped
    hi, lo = dd_matmul(A, b)
    exact, size = exact_product(A, b)
    error = np.array(
        [
            [float(abs(Fraction(float(h)) + Fraction(float(e)) - x)) for h, e, x in zip(hr, lr, xr)]
            for hr, lr, xr in zip(hi, lo, exact)
        ]
    )
    assert np.all(error <= 16 * 5 * U * U * size)
    np.testing.assert_allclose(hi, A @ b, rtol=0, atol=1e-13 * np.abs(A).max() * np.abs(b).max())
