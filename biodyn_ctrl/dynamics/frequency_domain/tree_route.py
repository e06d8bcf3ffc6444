"""Base-driven responses of a tree-shaped network: elimination from the leaves, with a running error bound.

The bodies are trees: every segment hangs from one other segment through one spring and dashpot
(the feet, the pelvis, the back may also rest on the platform). For a tree the dynamic stiffness
``Z(ω) = K − ω²M + jωC`` has no fill-in when it is eliminated from the leaves towards a root, and each
step is the physics of the network, with no subtraction of nearly equal numbers:

* a segment's own dynamic stiffness ``D_i = g_i − ω² m_i + Σ_c S_c`` (``g_i = k_g + jω c_g``, its
  elements to the platform; ``S_c`` its children's subtrees),
* seen through its element to its parent, ``z_i = k_i + jω c_i``, in series: ``S_i = z_i D_i w_i``,
  ``w_i = 1/(z_i + D_i)``; its share of the drive ``B_i = g_i + Σ_c t_c B_c``, ``t = z w``;
* then, from the roots outwards, ``x_i = w_i B_i + t_i x_parent``.

So far above the modes every ``x_i`` is a product of ratios, each accurate to a few ε, and not the
cancelling sum of the pole-residue form (:mod:`~biodyn_ctrl.dynamics.frequency_domain.modal_certificate`).

Every quantity ``q`` carries ``e_q ≥ |q̂ − q|`` (``q̂`` as computed, ``q`` exact for the exact inputs),
propagated with the rounding of each operation (running error analysis): a sum adds its terms' bounds and
``(terms + 1) ε Σ|terms|``; a product ``|a| e_b + |b| e_a + e_a e_b`` and ``3ε |a||b|``; ``t`` and ``S``
through their derivatives (``∂t/∂D = −t w``, ``∂t/∂z = D w²``, ``∂S/∂D = t²``, ``∂S/∂z = (D w)²``), taken
at the computed values and widened by ``1/(1 − r_d)``, ``r_d = e_d/|d̂|`` (``d = z + D``), for the exact
ones, which makes them bounds to every order. A frequency fails where some ``r_d ≥ 1/2`` (an undamped
subtree at its resonance: ``d`` may be 0) or ``|d|²`` over- or underflows. The bounds are inflated by 1 %
for the rounding of their own arithmetic; they assume no underflow, so values below :data:`TINY` fail.
The caller takes the modal route where a bound exceeds its tolerance. Cost: ``O(n)`` vector operations per
frequency, no eigen-decomposition.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from biodyn_ctrl.dynamics.frequency_domain.blocks import single_thread, thread_workspaces, work_array

__all__ = ["MAX_FREQUENCIES", "TreeNetwork"]

EPS = np.finfo(float).eps / 2  # the unit roundoff u

#: The bound's inflation for the rounding of its own arithmetic.
SAFETY = 1.01

#: Below this magnitude a value or its bound's terms may underflow: treated as failed.
TINY = 1e-250

#: Frequencies per block (the work arrays, ~200 B per dof and frequency).
TREE_BLOCK = 2048

#: Frequencies up to which the named responses take this route. It makes ~100 passes over ``(n, F)`` arrays,
#: bound by memory traffic, while the modal route's matrix products are not, but it has no eigen-decomposition
#: or certificate to set up: measured (``bench_biodynamic.py``, standing and seated bodies, interleaved) it is
#: 1.5-2.4× faster at 100-300 frequencies and 1.3-1.8× at 1000, and the modal route overtakes it at about
#: 3000 frequencies for the apparent mass (0.9× at 4096) and 8000 for every segment's transmissibility.
MAX_FREQUENCIES = 2048


@dataclass(frozen=True)
class TreeNetwork:
    """A network whose dofs form a forest, in elimination order; :meth:`of` makes it from a model.

    The dofs are stored by depth, deepest first: ``dofs[j]`` is the model's dof at position ``j``,
    ``levels`` the ``(start, stop)`` positions of each depth (the roots, depth 0, last), ``up[j]`` the
    position of the parent (``-1`` for a root), ``k_up``, ``c_up`` the element to it (N/m, N·s/m),
    ``k_ground``, ``c_ground`` the elements to the platform and ``mass`` (kg), each per position.
    The tree's diagonal is ``k_g + Σ_j k_ij`` (the elements'); ``k_slack``, ``c_slack`` are its exact
    distance from the model's ``K_ii``, ``C_ii`` (assembled in rounded sums), added to ``D_i``'s error so that
    the bound holds for the model's own matrices. Made once here for every block: ``position[i]``, the
    position of the model's dof ``i``; ``terms``, the terms of each ``D_j`` (``k_g − ω²m``, ``jω c_g``, one
    per child; ``B_j`` has one fewer), ``(n, 1)``; ``gathers``, per level but the roots', the parents'
    positions and the 0/1 matrix that adds the level's rows into them.
    """

    dofs: np.ndarray
    levels: tuple
    up: np.ndarray
    k_up: np.ndarray
    c_up: np.ndarray
    k_ground: np.ndarray
    c_ground: np.ndarray
    mass: np.ndarray
    k_slack: np.ndarray
    c_slack: np.ndarray
    position: np.ndarray
    terms: np.ndarray
    gathers: tuple

    @classmethod
    def of(cls, model) -> TreeNetwork | None:
        """The tree of ``model`` (a :class:`~biodyn_ctrl.body.network.LumpedModel`), or ``None``.

        ``None`` when the dofs joined by springs and dampers do not form a forest (a loop, a full damping
        matrix), when ``K`` and ``C`` are not the matrices of such elements (each diagonal the sum of its
        row's elements and its elements to the platform), or when a mass matrix is not diagonal and positive.
        """
        K, C, M = (np.asarray(x, float) for x in (model.K, model.C, model.M))
        n = K.shape[0]
        mass = np.diag(M).copy()
        if n == 0 or np.any(M - np.diag(mass)) or not np.all(mass > 0):
            return None
        if not (np.array_equal(K, K.T) and np.array_equal(C, C.T)):  # reciprocal elements only
            return None
        off = ~np.eye(n, dtype=bool)
        joined = ((K != 0) | (C != 0)) & off
        if np.count_nonzero(joined) // 2 > n - 1:
            return None
        k_ground = np.asarray(model.ground_stiffness(), float)
        c_ground = np.asarray(model.ground_damping(), float)
        slack = []  # |K_ii − (k_g + Σ_j k_ij)| (and C's), exactly: the tree's diagonal is the elements' own sum
        for matrix, ground in ((K, k_ground), (C, c_ground)):
            entries, minus_ground = matrix.tolist(), (-ground).tolist()
            gap = np.array([math.fsum([*row, minus_ground[i]]) for i, row in enumerate(entries)])  # K_ii − Σk_ij − k_g
            scale = np.abs(ground) + np.abs(np.where(off, matrix, 0.0)).sum(axis=1) + np.abs(np.diag(matrix))
            if not np.all(np.abs(gap) <= 1e-12 * scale):  # not a network of elements (or NaN)
                return None
            slack.append(np.abs(gap) * (1 + 2 * EPS))  # fsum rounds once
        parent, depth = _forest(joined, np.abs(k_ground) + np.abs(c_ground))
        if parent is None:
            return None
        dofs = np.lexsort((np.arange(n), -depth))  # deepest first
        position = np.empty(n, int)
        position[dofs] = np.arange(n)
        up = np.where(parent[dofs] >= 0, position[np.maximum(parent[dofs], 0)], -1)
        d = depth[dofs]
        levels = tuple(
            (int(np.searchsorted(-d, -k, "left")), int(np.searchsorted(-d, -k, "right")))
            for k in range(d.max(), -1, -1)
        )
        child = parent[dofs] >= 0
        k_up, c_up = np.zeros(n), np.zeros(n)
        k_up[child] = -K[dofs[child], parent[dofs][child]]
        c_up[child] = -C[dofs[child], parent[dofs][child]]
        terms = (3 + np.bincount(up[child], minlength=n))[:, None]
        gathers = tuple(_gather(up[lo:hi]) for lo, hi in levels[:-1])  # the last level: the roots
        return cls(
            dofs,
            levels,
            up,
            k_up,
            c_up,
            k_ground[dofs],
            c_ground[dofs],
            mass[dofs],
            slack[0][dofs],
            slack[1][dofs],
            position,
            terms,
            gathers,
        )

    def solve(self, omega: np.ndarray, ws=None) -> tuple[np.ndarray, np.ndarray]:
        """``(x, e)``: every dof's motion per unit platform motion ``(n, F)`` at ``omega`` (rad/s), in the
        model's dof order, and a bound on each value's error ``|x − x_exact|`` (``inf`` where it failed).

        Examples
        --------
        A 2 kg mass on 800 N/m and 4 N·s/m: 1 at 0 Hz, ``|k + jωc| / (ωc) = 804.0/80`` at its 20 rad/s.

        >>> from biodyn_ctrl import LumpedModel
        >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)])
        >>> x, e = TreeNetwork.of(osc).solve(np.array([0.0, 20.0]))
        >>> np.round(np.abs(x), 6).tolist(), bool(np.all(e < 1e-13 * np.abs(x)))
        ([[1.0, 10.049876]], True)
        """
        omega = np.asarray(omega, float)
        x, e, _ = self._solve(omega, ws)
        return x[self.position], e[self.position]

    def _solve(self, omega, ws=None):
        with np.errstate(all="ignore"):  # an undamped pole or an overflow leaves NaN or inf: its bound fails
            return _Elimination(self, omega, ws).run()

    def respond(self, omega: np.ndarray, rows: np.ndarray, offset: np.ndarray, tau: float):
        """``(y, ok)``: outputs ``y = rows x + offset`` ``(p, 1, F)`` and where every one is within ``τ|y_p|``.

        ``rows`` ``(p, n)`` weigh the dofs' motions in the model's order (a unit row: a transmissibility;
        the masses: the platform's force), ``offset`` ``(p,)`` is added (the platform's own mass). A row's
        bound is ``Σ|a_i| e_i`` and the rounding of its products and sum, ``(terms + 2) ε (Σ|a_i x_i| + |offset|)``;
        only the dofs a row weighs enter it.
        """
        omega = np.asarray(omega, float)
        rows, offset = np.asarray(rows, float), np.asarray(offset, float)
        y = np.empty((rows.shape[0], 1, omega.size), complex)
        ok = np.ones(omega.size, bool)
        picks = [np.flatnonzero(row) for row in rows]
        with single_thread(), thread_workspaces() as workspace, np.errstate(all="ignore"):
            ws = workspace()
            for lo in range(0, omega.size, TREE_BLOCK):
                hi = min(lo + TREE_BLOCK, omega.size)
                x, e, abs_x = self._solve(omega[lo:hi], ws)
                for p, (row, cols) in enumerate(zip(rows, picks, strict=True)):  # a few outputs
                    at = self.position[cols]
                    if cols.size == 1 and row[cols[0]] == 1.0 and offset[p] == 0.0:  # a dof itself: exact
                        y[p, 0, lo:hi] = x[at[0]]
                        bound, size = e[at[0]], abs_x[at[0]]
                    else:
                        a = row[cols]
                        y[p, 0, lo:hi] = a @ x[at] + offset[p]
                        bound = np.abs(a) @ e[at]
                        bound += (cols.size + 2) * EPS * (np.abs(a) @ abs_x[at] + abs(offset[p]))
                        bound *= SAFETY
                        size = np.abs(y[p, 0, lo:hi])
                    ok[lo:hi] &= bound <= tau * size  # NaN and inf fail
        return y, ok


def _forest(joined: np.ndarray, grounded: np.ndarray):
    """Parents and depths of a forest (``(None, None)`` if it has a loop).

    Each tree's root is its dof most firmly tied to the platform (largest ``|k_g| + |c_g|``)."""
    n = joined.shape[0]
    rows, cols = np.nonzero(joined)
    neighbours = np.split(cols, np.searchsorted(rows, np.arange(1, n)))
    neighbours = [part.tolist() for part in neighbours]
    parent, depth = [-1] * n, [-1] * n
    for root in np.argsort(-grounded, kind="stable").tolist():
        if depth[root] >= 0:
            continue
        depth[root] = 0
        stack = [root]
        while stack:
            node = stack.pop()
            for other in neighbours[node]:
                if other == parent[node]:
                    continue
                if depth[other] >= 0:
                    return None, None  # reached twice: a loop
                parent[other], depth[other] = node, depth[node] + 1
                stack.append(other)
    return np.array(parent), np.array(depth)


def _gather(up: np.ndarray):
    """``(parents, matrix)``: the slice of a level's parents' positions and the 0/1 matrix adding its rows into them."""
    low = int(up.min())
    matrix = np.zeros((int(up.max()) + 1 - low, up.size))
    matrix[up - low, np.arange(up.size)] = 1.0
    return slice(low, low + matrix.shape[0]), matrix


class _Elimination:
    """One block of frequencies: the forward elimination, level by level from the deepest, then the
    back-substitution from the roots. Arrays are ``(n, F)`` by position (:class:`TreeNetwork`)."""

    def __init__(self, tree: TreeNetwork, omega: np.ndarray, ws=None):
        self.tree, self.omega, self.ws = tree, omega, ws
        n, f = tree.mass.size, omega.size
        shape = (n, f)

        def real(name):
            return work_array(ws, "tree_" + name, shape)

        def cplx(name):
            return work_array(ws, "tree_" + name, shape, complex)

        om = omega[None, :]
        w2m = np.multiply(tree.mass[:, None], (omega * omega)[None, :], out=real("w2m"))  # two roundings
        kg = tree.k_ground[:, None]
        cg_om = np.multiply(tree.c_ground[:, None], om, out=real("cg_om"))  # one rounding
        abs_cg_om = np.abs(cg_om, out=real("abs_cg_om"))
        # D_i starts as g_i − ω² m_i, B_i as g_i: with their errors and their sums of |terms|
        self.D, self.B = cplx("D"), cplx("B")
        np.subtract(kg, w2m, out=self.D.real)
        self.D.imag[...] = cg_om
        self.B.real[...] = kg
        self.B.imag[...] = cg_om
        self.sum_B = np.add(np.abs(kg), abs_cg_om, out=real("sum_B"))
        self.sum_D = np.add(self.sum_B, w2m, out=real("sum_D"))
        self.e_B = np.multiply(abs_cg_om, EPS, out=real("e_B"))
        self.e_D = np.multiply(w2m, 2.01 * EPS, out=real("e_D"))
        self.e_D += self.e_B
        if np.any(tree.k_slack) or np.any(tree.c_slack):  # the model's K_ii, C_ii against the elements' sums
            self.e_D += tree.k_slack[:, None] + tree.c_slack[:, None] * om
        # the elements to the parents: z = k + jωc (one rounding, e_z), |z| ≤ |k| + ω|c|
        c_om = np.multiply(tree.c_up[:, None], om, out=real("c_om"))
        self.z = cplx("z")
        self.z.real[...] = tree.k_up[:, None]
        self.z.imag[...] = c_om
        self.e_z = np.abs(c_om, out=real("e_z"))
        self.z_abs = np.add(self.e_z, np.abs(tree.k_up)[:, None], out=real("z_abs"))
        self.e_z *= EPS
        self.w, self.t = cplx("w"), cplx("t")
        self.abs_w, self.abs_t, self.abs_B = real("abs_w"), real("abs_t"), real("abs_B")
        self.e_w, self.e_t = real("e_w"), real("e_t")
        self.worst = np.zeros(f)  # the largest r_d per frequency

    def run(self):
        tree = self.tree
        for level, (lo, hi) in enumerate(tree.levels):
            self._eliminate(lo, hi, tree.gathers[level] if level < len(tree.gathers) else None)
        return self._substitute()

    def _reciprocal(self, r: slice, d: np.ndarray, e_d: np.ndarray) -> np.ndarray:
        """``w = 1/d = d̄/|d|²`` in real arithmetic (each part to 4 ε) and ``e_w``; returns ``1/(1 − r_d)``."""
        q = d.real * d.real
        q += d.imag * d.imag
        unsafe = ~((q >= 1e-290) & (q <= 1e290))  # |d|² overflowed or left the normal range (or NaN)
        inv = np.divide(1.0, q, out=q)
        w = self.w[r]
        np.multiply(d.real, inv, out=w.real)
        np.multiply(d.imag, inv, out=w.imag)
        np.negative(w.imag, out=w.imag)
        abs_w = np.sqrt(inv, out=self.abs_w[r])
        r_d = np.multiply(e_d, abs_w, out=e_d)
        r_d[unsafe] = np.inf  # there w = 1/d is not to 4ε (an infinite q would make w = 0 and hide a child)
        np.maximum(self.worst, r_d.max(axis=0), out=self.worst)  # NaN stays
        widen = np.subtract(1.0, r_d)
        np.divide(1.0, widen, out=widen)
        r_d *= widen
        r_d += 4.01 * EPS
        np.multiply(r_d, abs_w, out=self.e_w[r])
        return widen

    def _eliminate(self, lo: int, hi: int, gather) -> None:
        """The level ``lo:hi``; ``gather``: its parents and 0/1 matrix (:attr:`TreeNetwork.gathers`), ``None`` for the roots."""
        tree, r = self.tree, slice(lo, hi)
        D, B = self.D[r], self.B[r]
        abs_D = np.abs(D)
        e_D = self.e_D[r]
        e_D += (tree.terms[r] + 1) * EPS * self.sum_D[r]  # the rounding of its sum
        abs_B = np.abs(B, out=self.abs_B[r])
        e_B = self.e_B[r]
        e_B += tree.terms[r] * EPS * self.sum_B[r]
        if gather is None:  # the roots (depth 0): x = B / D
            self._reciprocal(r, D, e_D.copy())
            return
        z_abs, e_z = self.z_abs[r], self.e_z[r]
        d = D + self.z[r]
        e_d = abs_D + z_abs
        e_d *= EPS
        e_d += e_D
        e_d += e_z
        widen = self._reciprocal(r, d, e_d)
        abs_w = self.abs_w[r]
        t = np.multiply(self.z[r], self.w[r], out=self.t[r])  # within 3ε of |z||w| (z as a complex number)
        abs_t = np.multiply(z_abs, abs_w, out=self.abs_t[r])
        t_e_D = abs_t * e_D
        dw = abs_D * abs_w  # |1 − t| = |D w|
        dw_e_z = dw * e_z
        e_t = np.add(t_e_D, dw_e_z, out=self.e_t[r])  # ∂t/∂D = −t w, ∂t/∂z = D w², widened; rounding 8ε
        e_t *= abs_w
        e_t *= widen
        e_t += 8.1 * EPS * abs_t
        t_e_D *= abs_t  # ∂S/∂D = t², ∂S/∂z = (D w)², widened; rounding 11ε
        dw_e_z *= dw
        e_s = np.add(t_e_D, dw_e_z, out=t_e_D)
        e_s += e_z * e_D * abs_w  # the cross term of the two errors, visibly covered
        e_s *= widen
        abs_s = np.multiply(abs_D, abs_t, out=abs_D)
        e_s += 11.1 * EPS * abs_s
        p_abs = np.multiply(abs_t, abs_B)  # t B to the parent's B: |t| e_B + e_t (|B| + e_B) + 3ε |t||B|
        e_p = np.add(abs_B, e_B, out=dw)
        e_p *= e_t
        e_p += abs_t * e_B
        e_p += 3 * EPS * p_abs
        # into the parents (the next level up) through its 0/1 matrix: sums, counted in their terms
        parents, matrix = gather
        self.D[parents].view(float)[...] += matrix @ (D * t).view(float)
        self.B[parents].view(float)[...] += matrix @ (t * B).view(float)
        for target, value in ((self.e_D, e_s), (self.sum_D, abs_s), (self.e_B, e_p), (self.sum_B, p_abs)):
            target[parents] += matrix @ value

    def _substitute(self):
        tree, ws = self.tree, self.ws
        n, f = self.D.shape
        x = work_array(ws, "tree_x", (n, f), complex)
        e_x, abs_x = work_array(ws, "tree_e_x", (n, f)), work_array(ws, "tree_abs_x", (n, f))
        for lo, hi in reversed(tree.levels):  # roots first: every parent is done before its children
            r = slice(lo, hi)
            abs_w, abs_B, e_w, e_b = self.abs_w[r], self.abs_B[r], self.e_w[r], self.e_B[r]
            x_r = np.multiply(self.w[r], self.B[r], out=x[r])
            bound = np.add(abs_B, e_b, out=e_x[r])  # w B: |w| e_B + e_w (|B| + e_B) + 3ε |w||B|
            bound *= e_w
            bound += abs_w * e_b
            bound += 3 * EPS * abs_w * abs_B
            up = tree.up[lo:hi]
            if up[0] >= 0:  # + t x_p: |t| e_xp + e_t (|x_p| + e_xp) + 3ε |t||x_p|
                abs_t, e_t = self.abs_t[r], self.e_t[r]
                x_r += self.t[r] * x[up]
                a_xp, e_xp = abs_x[up], e_x[up]
                part = a_xp + e_xp
                part *= e_t
                part += abs_t * e_xp
                part += 3 * EPS * abs_t * a_xp
                bound += part
            np.abs(x_r, out=abs_x[r])
            bound += EPS * abs_x[r]
        e_x *= SAFETY
        failed = ~(self.worst < 0.5)[None, :] | ~(abs_x >= TINY) | ~(e_x <= abs_x)  # NaN fails
        e_x[failed] = np.inf
        return x, e_x, abs_x
