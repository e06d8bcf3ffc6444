"""The exactly rescaled realisation that the refined frequency route works on (issue 19).

``H(jω) = C (jωI − A)⁻¹ B(jω) + D(jω)``, ``B(s) = B0 + s B1``. :func:`realise` prepares a state
space for :mod:`~biodyn_ctrl.dynamics.frequency_domain.refinement`:

1. Time is scaled by ``ω0``, the power of two nearest the geometric mean of the mode band, and the
   states are balanced (:func:`scipy.linalg.matrix_balance`, powers of two), so ``As = S⁻¹ A S / ω0``
   is an *exact* rescaling of ``A``: a residual with ``As`` is the residual in the original
   coordinates, row by row times a power of two (componentwise statements are unchanged by it).
2. Position--velocity pairs. A row ``i`` of ``As`` with one entry ``α`` (at ``j``) and no input says
   ``x_i' = α x_j``, so ``x_j = (jν/α) x_i``. Eliminating the velocities leaves ``u`` (positions and
   unpaired states) and ``Q(ν) u = B_E(ν)``, ``Q = L0 + jν L1 + (jν)² L2`` -- for a network
   ``M⁻¹(K − ω²M + jωC) x = M⁻¹ f``, the second-order residual in physical coordinates.
3. Outputs by structure (:class:`OutputPlan`): an output that is a state, a velocity, or the
   derivative of a state (``C_p = c A_e`` and ``D_p = c B_e``: an acceleration under force,
   ``a = s² x``) is ``c s^k u_i`` -- without the cancellation of ``−M⁻¹Kx − M⁻¹Cv + M⁻¹f``; the
   others are ``C z + D``.
4. Structural zeros: a state no path of nonzero entries of ``A`` leads to from input ``j`` has the
   response exactly 0 (a boolean closure, once per system).

Frequencies are ``ν = ω/ω0`` here (dimensionless); ``ω`` in rad/s at the callers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from biodyn_ctrl.errors import BiodynError

__all__ = ["EPS", "Realisation", "OutputPlan", "realise", "real_matmul", "abs_max", "single_precision"]

EPS = np.finfo(float).eps


@dataclass
class Realisation:
    As: np.ndarray
    B0: np.ndarray  # scaled: (jν − As) z = B0 + jν B1
    B1: np.ndarray | None
    omega0: float
    U: np.ndarray  # reduced unknowns (states kept)
    E: np.ndarray  # equations (rows kept)
    P: np.ndarray  # position of each pair (in U)
    V: np.ndarray  # its velocity (eliminated)
    alpha: np.ndarray  # As[P, V]
    pos_in_U: np.ndarray
    vel_in_E: np.ndarray
    L01: np.ndarray  # [L0; L1], (2|E|, |U|)
    L_norms: tuple  # ‖L0‖∞, ‖L1‖∞, ‖L2‖∞
    outputs: OutputPlan
    zero: tuple = (np.zeros(0, int), np.zeros(0, int))  # (i in U, j): states no path in A leads to from input j


@dataclass
class OutputPlan:
    """``y = C z + D`` split by structure: monomial rows ``y_p = c s^k u_i + d_p(s)`` and dense rows.

    A monomial row is an output that is one state (``k = 0``), one velocity (``k = 1`` on its
    position), or the derivative of a state, ``C_p = c A_e`` (``y = c (s z_e − B_e) + D_p``) --
    for a mechanical network's accelerations ``a = s² x`` exactly, without the cancellation of
    ``−M⁻¹K x − M⁻¹C v + M⁻¹f``. A *pure* monomial row has ``d_p = 0``: its value is a state
    times a factor, so its relative error is that state's. Arrays are ``(rows, m, F)``.
    """

    p: int
    m: int
    mono_rows: np.ndarray
    mono_index: np.ndarray  # into u
    mono_coef: np.ndarray
    mono_power: np.ndarray
    mono_d0: np.ndarray  # (rows, m)
    mono_d1: np.ndarray | None
    dense_rows: np.ndarray
    Cu: np.ndarray  # dense rows on u
    Cv: np.ndarray  # dense rows on s u (velocities)
    dense_d0: np.ndarray
    dense_d1: np.ndarray | None

    def __post_init__(self):
        d = np.abs(self.mono_d0).sum(axis=1) + (0 if self.mono_d1 is None else np.abs(self.mono_d1).sum(axis=1))
        self.pure = (d == 0) & (self.mono_coef != 0)
        affine = ~self.pure & ((d != 0) | (self.mono_coef != 0))
        self.pure_static = np.unique(self.mono_index[self.pure & (self.mono_power == 0)])
        self.pure_moving = np.unique(self.mono_index[self.pure & (self.mono_power > 0)])
        self.tested = np.sort(np.concatenate([self.mono_rows[affine], self.dense_rows]))  # rows tested one by one
        self.where = {int(r): k for k, r in enumerate(self.mono_rows)}
        # per monomial row, once: (state, coefficient, power, k, has d0, has d1); rows of one state together
        self._step = [
            (
                int(self.mono_index[k]),
                float(self.mono_coef[k]),
                int(self.mono_power[k]),
                k,
                bool(self.mono_d0[k].any()),
                self.mono_d1 is not None and bool(self.mono_d1[k].any()),
            )
            for k in range(self.mono_rows.size)
        ]
        self._steps = sorted(
            ((int(self.mono_rows[k]),) + self._step[k] for k in range(self.mono_rows.size)), key=lambda step: step[1]
        )
        # the monomial rows of each power at once where they are a run of rows on a run of states (a network's
        # x_, v_, a_ outputs): one product per power instead of one per row
        self._groups = []
        for power in (0, 1, 2):
            sel = np.flatnonzero(self.mono_power == power)
            sel = sel[np.argsort(self.mono_rows[sel], kind="stable")]
            rows, index = self.mono_rows[sel], self.mono_index[sel]
            if sel.size and _is_run(rows) and _is_run(index):
                run = (slice(int(rows[0]), int(rows[-1]) + 1), slice(int(index[0]), int(index[-1]) + 1))
                self._groups.append((power,) + run + (self.mono_coef[sel][:, None, None],))
            elif sel.size:
                self._groups = None  # not runs: row by row
                break
        self._affine = [step for step in self._steps if step[5] or step[6]]

    def evaluate(self, u: np.ndarray, s: np.ndarray, rows: np.ndarray | None = None, out=None) -> np.ndarray:
        """Outputs ``rows`` (default all), ``(rows, m, F)``, of the reduced vector ``u`` (``(|U|, m, F)``)."""
        everything = rows is None
        rows = np.arange(self.p) if rows is None else rows
        y = np.empty((rows.size, self.m, s.size), complex) if out is None else out
        nu2 = (s * s).real  # s² = −ν² is real
        if everything:
            steps = self._steps
        else:
            steps = [(slot,) + self._step[self.where[int(r)]] for slot, r in enumerate(rows) if int(r) in self.where]
        # on the real views (re, im interleaved), the same products as the complex ones, bit for bit:
        # c·u, c·jν·u = (−cν Im u) + j(cν Re u), and c·(−ν²)·u on both parts
        nu = s.imag
        both = np.repeat(nu2, 2)
        uf = u.view(float) if u.dtype == complex and u.flags.c_contiguous else None
        grouped = everything and self._groups is not None and uf is not None and y.strides[-1] == y.itemsize
        if grouped:
            yf = y.view(float)
            for power, rows_run, index_run, coef in self._groups:  # at most three products per power
                _real_power(yf[rows_run], uf[index_run], coef, power, nu, both)
            steps = self._affine  # the products are made: the monomial rows' constant parts below
        for slot, index, coef, power, k, d0, d1 in steps:  # a loop over output rows (not frequencies)
            row = y[slot]
            if not grouped:
                _monomial(row, u, uf, index, coef, power, s, nu, nu2, both)
            if d0:
                y[slot] += self.mono_d0[k][:, None]
            if d1:
                y[slot] += self.mono_d1[k][:, None] * s[None, :]
        dense_slots = np.flatnonzero(np.isin(rows, self.dense_rows)) if self.dense_rows.size else rows[:0]
        if dense_slots.size:
            pick = np.searchsorted(self.dense_rows, rows[dense_slots])
            both = real_matmul(np.vstack([self.Cu[pick], self.Cv[pick]]), u)
            k = pick.size
            dense = both[:k]
            dense += both[k:] * s
            dense += self.dense_d0[pick][:, :, None]
            if self.dense_d1 is not None:
                dense += self.dense_d1[pick][:, :, None] * s
            y[dense_slots] = dense
        return y

    def errors(self, bound: np.ndarray, nu: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """``|Δy_p| ≤ (|C| b)_p`` for a bound ``b`` on ``|Δu|`` (``(|U|, m, F)`` or normwise ``(1, m, F)``)."""
        if bound.shape[0] == 1:
            return self.weights(nu, rows)[:, None, :] * bound
        a = np.abs(nu)
        out = np.empty((rows.size, self.m, nu.size))
        dense_slots = []
        for slot, row in enumerate(rows):  # output rows
            k = self.where.get(int(row))
            if k is None:
                dense_slots.append(slot)
                continue
            out[slot] = abs(self.mono_coef[k]) * a[None, :] ** self.mono_power[k] * bound[self.mono_index[k]]
        if dense_slots:
            dense_slots = np.array(dense_slots)
            pick = np.searchsorted(self.dense_rows, rows[dense_slots])
            k, m, f = bound.shape
            flat = bound.reshape(k, m * f)
            both = (np.vstack([np.abs(self.Cu[pick]), np.abs(self.Cv[pick])]) @ flat).reshape(-1, m, f)
            out[dense_slots] = both[: pick.size] + both[pick.size :] * a
        return out

    def weights(self, nu: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """``w_p(ν)`` with ``|Δy_p| ≤ w_p ‖Δu‖∞`` for ``rows``, ``(rows, F)``."""
        w = np.empty((rows.size, nu.size))
        a = np.abs(nu)
        dense_pos = {int(r): k for k, r in enumerate(self.dense_rows)}
        cu, cv = np.abs(self.Cu).sum(axis=1), np.abs(self.Cv).sum(axis=1)
        for slot, row in enumerate(rows):  # output rows
            k = self.where.get(int(row))
            if k is not None:
                w[slot] = abs(self.mono_coef[k]) * a ** self.mono_power[k]
            else:
                k = dense_pos[int(row)]
                w[slot] = cu[k] + a * cv[k]
        return w

    def floor(self, u: np.ndarray, nu: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """The rounding bound of forming each ``y_p`` of ``rows``, ``n ε (|C||z| + |D|)``: ``(rows, m, F)``.

        ``|C||z|`` is :meth:`errors` of ``|u|``; the direct parts ``|D|`` are added here.
        """
        gamma = 4 * EPS * (self.Cu.shape[1] + 2)
        a = np.abs(nu)
        size = self.errors(np.abs(u), nu, rows)
        dense_slots = []
        for slot, row in enumerate(rows):  # output rows
            k = self.where.get(int(row))
            if k is None:
                dense_slots.append(slot)
                continue
            d = np.abs(self.mono_d0[k])[:, None]
            if self.mono_d1 is not None:
                d = d + np.abs(self.mono_d1[k])[:, None] * a[None, :]
            size[slot] += d
        if dense_slots:
            dense_slots = np.array(dense_slots)
            pick = np.searchsorted(self.dense_rows, rows[dense_slots])
            dense = size[dense_slots] + np.abs(self.dense_d0[pick])[:, :, None]
            if self.dense_d1 is not None:
                dense += np.abs(self.dense_d1[pick])[:, :, None] * a
            size[dense_slots] = dense
        return gamma * size


def _monomial(row, u, uf, index, coef, power, s, nu, nu2, both) -> None:
    """``row = coef s^power u[index]``: on the real views where both are contiguous, else the complex products."""
    if uf is None or row.strides[-1] != row.itemsize:  # a strided output row
        factor = 1.0 if power == 0 else (s if power == 1 else nu2)
        np.multiply(u[index], coef * factor, out=row)
        return
    _real_power(row.view(float), uf[index], coef, power, nu, both)


def _real_power(target, source, coef, power, nu, both) -> None:
    """``target = coef s^power source`` on real views (re, im interleaved in the last axis), ``s = jν``.

    ``coef`` a number or an array broadcasting over the leading axes; ``both`` is ``−ν²`` repeated for the two parts.
    """
    if power == 0:
        np.multiply(source, coef, out=target)
    elif power == 1:
        cnu = coef * nu
        np.multiply(source[..., 1::2], -cnu, out=target[..., 0::2])
        np.multiply(source[..., 0::2], cnu, out=target[..., 1::2])
    else:
        np.multiply(source, coef * both, out=target)


def _is_run(values: np.ndarray) -> bool:
    """``values`` are ``v0, v0 + 1, …`` (a slice selects them without a copy)."""
    return bool(values.size) and np.array_equal(values, np.arange(values[0], values[0] + values.size))


def _pairs(As, B0, B1):
    """Rows ``i`` with ``x_i' = α x_j`` (one entry, no input) whose target ``j`` is a dynamic row."""
    single = np.count_nonzero(As, axis=1) == 1
    single &= ~np.any(B0 != 0, axis=1)
    if B1 is not None:
        single &= ~np.any(B1 != 0, axis=1)
    rows = np.flatnonzero(single)
    targets = np.argmax(As[rows] != 0, axis=1) if rows.size else np.zeros(0, int)
    keep = (targets != rows) & ~single[targets]
    rows, targets = rows[keep], targets[keep]
    keep = np.bincount(targets, minlength=As.shape[0])[targets] == 1  # two positions with one velocity: no pair
    return rows[keep], targets[keep]


def _plan(A, B0, B1, C, D0, D1, scale, omega0, U, V, P, alpha, pos_in_U) -> OutputPlan:
    """Classify the output rows (in the original coordinates, by exact equality), vectorised."""
    p, n = C.shape
    m = D0.shape[1]
    has_d1 = D1 is not None or B1 is not None
    where_u = np.full(n, -1)
    where_u[U] = np.arange(U.size)
    vel_pos = np.full(n, -1)
    vel_pos[V] = pos_in_U
    vel_alpha = np.ones(n)
    vel_alpha[V] = alpha
    Cs = C * scale[None, :]
    nnz = np.count_nonzero(C, axis=1)
    first = np.argmax(C != 0, axis=1)
    rows = np.arange(p)
    mono = nnz <= 1
    index = np.zeros(p, int)
    coef = np.zeros(p)
    power = np.zeros(p, int)
    d0 = D0.astype(float).copy()
    d1 = (np.zeros((p, m)) if D1 is None else D1.astype(float).copy()) if has_d1 else None
    single = np.flatnonzero(nnz == 1)
    k = first[single]
    in_u = where_u[k] >= 0
    index[single] = np.where(in_u, where_u[k], vel_pos[k])
    coef[single] = Cs[single, k] / np.where(in_u, 1.0, vel_alpha[k])
    power[single] = np.where(in_u, 0, 1)
    # derivative rows: C_p = c A_e exactly → y = c s_e ω0 (jν zs_e) + (D_p − c B_e)
    same = (A != 0)[None, :, :] == (C != 0)[:, None, :]
    cand_r, cand_e = np.nonzero(same.all(axis=2) & (nnz >= 2)[:, None])
    if cand_r.size:
        c = C[cand_r, first[cand_r]] / A[cand_e, first[cand_r]]
        exact = np.all(C[cand_r] == c[:, None] * A[cand_e], axis=1)
        cand_r, cand_e, c = cand_r[exact], cand_e[exact], c[exact]
        # only where D_p = c B_e (then y = c s z_e exactly, e.g. a = s² x under force); otherwise
        # y = c s z_e + (D_p − c B_e) can cancel where C z + D does not (absolute acceleration in
        # coordinates relative to a moving base), so such a row stays a dense row
        pure = np.all(D0[cand_r] == c[:, None] * B0[cand_e], axis=1)
        if B1 is not None:
            pure &= np.all(c[:, None] * B1[cand_e] == (0.0 if D1 is None else D1[cand_r]), axis=1)
        elif D1 is not None:
            pure &= np.all(D1[cand_r] == 0.0, axis=1)
        cand_r, cand_e, c = cand_r[pure], cand_e[pure], c[pure]
        cand_r, keep = np.unique(cand_r, return_index=True)  # the first equation row that matches
        cand_e, c = cand_e[keep], c[keep]
        mono[cand_r] = True
        e_in_u = where_u[cand_e] >= 0
        index[cand_r] = np.where(e_in_u, where_u[cand_e], vel_pos[cand_e])
        coef[cand_r] = c * scale[cand_e] * omega0 / np.where(e_in_u, 1.0, vel_alpha[cand_e])
        power[cand_r] = np.where(e_in_u, 1, 2)
        d0[cand_r] = D0[cand_r] - c[:, None] * B0[cand_e]
        if has_d1 and B1 is not None:
            d1[cand_r] -= c[:, None] * B1[cand_e]
    dense = rows[~mono]
    mono_rows = rows[mono]
    Cu = Cs[np.ix_(dense, U)] if dense.size else np.zeros((0, U.size))
    Cv = np.zeros((dense.size, U.size))
    if dense.size and V.size:
        Cv[:, pos_in_U] += Cs[np.ix_(dense, V)] / alpha[None, :]
    # the s-coefficients in scaled units: s (rad/s) = ω0 · jν
    return OutputPlan(
        p,
        m,
        mono_rows,
        index[mono],
        coef[mono],
        power[mono],
        d0[mono],
        None if d1 is None else d1[mono] * omega0,
        dense,
        Cu,
        Cv,
        d0[dense] if dense.size else np.zeros((0, m)),
        None if d1 is None else d1[dense] * omega0,
    )


def realise(A, B0, B1, C, D0, D1, poles) -> Realisation:
    n = A.shape[0]
    magnitude = np.abs(poles)
    magnitude = magnitude[magnitude > 1e-12 * max(magnitude.max(initial=0.0), 1.0)]
    # Python floats, so that an overflow is inf without a warning
    product = float(magnitude.min()) * float(magnitude.max()) if magnitude.size else 1.0
    if not math.isfinite(product):  # poles beyond ~1e154 rad/s: no scaling (or eigen-decomposition) can serve them
        raise BiodynError(
            "model",
            f"poles up to {magnitude.max():.3g} rad/s",
            "are beyond what floating point can scale; an element is far too stiff or too strong for the masses "
            "(model a rigid link as one mass)",
        )
    omega0 = math.sqrt(product)
    omega0 = 2.0 ** round(math.log2(omega0))  # a power of two: As = A/ω0 exactly
    As = A / omega0
    if n:
        _, (scale, _) = scipy.linalg.matrix_balance(As, permute=False, separate=True)  # powers of two
    else:
        scale = np.ones(0)
    As = As * scale[None, :] / scale[:, None]
    B0s = B0 / omega0 / scale[:, None]
    B1s = None if B1 is None else B1 / scale[:, None]  # s B1 = jν ω0 B1
    P, V = _pairs(As, B0s, B1s)
    alpha = As[P, V]
    U, E = (np.flatnonzero(np.bincount(x, minlength=n) == 0) for x in (V, P))  # the states kept, the rows kept
    pos_in_U = np.searchsorted(U, P)
    vel_in_E = np.searchsorted(E, V)
    L0 = -As[np.ix_(E, U)]
    L1 = (E[:, None] == U[None, :]).astype(float)
    L1[:, pos_in_U] -= As[np.ix_(E, V)] / alpha[None, :]
    norms = (
        np.abs(L0).sum(axis=1).max(initial=0.0),
        np.abs(L1).sum(axis=1).max(initial=0.0),
        float(np.max(1.0 / np.abs(alpha), initial=0.0)),
    )
    plan = _plan(A, B0, B1, C, D0, D1, scale, omega0, U, V, P, alpha, pos_in_U)
    # structural zeros: state i is reached from input j only along nonzero entries of A (exactly 0 otherwise)
    reach = (B0 != 0) if B1 is None else (B0 != 0) | (B1 != 0)
    pattern = (A != 0).astype(float)  # counts of paths are small integers, exact in floating point
    reached = np.count_nonzero(reach)
    for _ in range(n):  # at most n steps of a boolean closure (once per system)
        reach = reach | ((pattern @ reach) > 0)
        if np.count_nonzero(reach) == reached:  # it only grows: the same count is the same set
            break
        reached = np.count_nonzero(reach)
    zero = np.nonzero(~reach[U])
    return Realisation(
        As, B0s, B1s, omega0, U, E, P, V, alpha, pos_in_U, vel_in_E, np.vstack([L0, L1]), norms, plan, zero
    )


def real_matmul(matrix: np.ndarray, z: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Real ``matrix`` times complex ``z`` (``(k, m, F)``) as one real GEMM on the real view."""
    k, m, f = z.shape
    if not z.flags.c_contiguous:
        z = np.ascontiguousarray(z)
    if out is None:
        out = np.empty((matrix.shape[0], m, f), complex)
    np.matmul(matrix, z.view(float).reshape(k, 2 * m * f), out=out.view(float).reshape(matrix.shape[0], 2 * m * f))
    return out


def abs_max(x: np.ndarray, out: np.ndarray) -> np.ndarray:
    """``max_i |x_i|`` over the first axis of a complex ``(k, m, F)`` array (``out`` a real work array)."""
    if x.shape[0] == 0:
        return np.zeros(x.shape[1:])
    np.abs(x, out=out)
    return out.max(axis=0)


def single_precision(cert: np.ndarray):
    """``(row scales, cert32, inflation)`` of a non-negative coefficient matrix for a single-precision GEMM.

    The bound is a sum of non-negative terms: single precision with rows scaled by powers of two and the
    result inflated by ``(1 + 4 (terms + 2) ε32)`` is still an upper bound, at half the cost.
    """
    row = cert.max(axis=1)
    scale = np.where(row > 0, 2.0 ** np.round(np.log2(np.where(row > 0, row, 1.0))), 1.0)
    inflate = 1.0 + 4 * (cert.shape[1] + 2) * float(np.finfo(np.float32).eps)
    return scale, (cert / scale[:, None]).astype(np.float32), inflate
