"""The modal start of the refined frequency route and its a-posteriori certificate (issue 19).

On the realisation of :mod:`~biodyn_ctrl.dynamics.frequency_domain.realisation` (``As = VΛY``, left
and right eigenvectors from :func:`~biodyn_ctrl.dynamics.eigenbasis.modal_basis`):

* :class:`ModalInverse` -- ``M̃ = V (jν − Λ)⁻¹ Y`` in real form, the contraction bound
  ``ρ(ν) ≥ ‖I − M̃ (jνI − As)‖∞`` (from ``G = VY − I`` and the left eigen-residual
  ``F_L = ΛY − Y As``, each with its own rounding bound) and a bound on ``‖M̃‖∞``;
* :class:`ModalStart` -- the start ``z0 = V D(ν) Y B`` as one pole-residue GEMM, the bound on its
  error from the *exact* residual ``R = B − (jν − As) z0 = (B − V h) + Σ_t F_t h_t f_t(ν)`` (the
  eigen-residual ``F = As V − V Λ`` and ``B − V h`` computed once in double-double, Dekker products
  and pairwise sums), and one correction ``dz = M̃ R`` in single precision with the bound on its
  rounding.

``docs/theory.md`` (frequency routes) gives the derivation; the bounds are upper bounds of sums of
non-negative terms, so single precision with rows scaled by powers of two and an inflation factor
keeps them upper bounds.
"""

from __future__ import annotations

import numpy as np

from biodyn_ctrl.dynamics.frequency_domain.blocks import work_array
from biodyn_ctrl.dynamics.frequency_domain.output_start import OutputStart
from biodyn_ctrl.dynamics.frequency_domain.realisation import EPS, Realisation, single_precision

__all__ = ["ModalInverse", "ModalStart", "contraction_gain", "dd_matmul", "two_prod"]

# double-double products (once per system, O(n³)): the eigen-residual to full relative accuracy

_SPLIT = 134217729.0  # 2^27 + 1 (Veltkamp)


def two_sum(a, b):
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def two_prod(a, b):
    """``a b = p + e`` exactly (Dekker)."""
    p = a * b
    c = _SPLIT * a
    ah = c - (c - a)
    al = a - ah
    c = _SPLIT * b
    bh = c - (c - b)
    bl = b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def dd_add(ah, al, bh, bl):
    s, e = two_sum(ah, bh)
    e = e + (al + bl)
    t = s + e
    return t, e - (t - s)


def dd_matmul(a: np.ndarray, b: np.ndarray):
    """``a @ b`` of double matrices in double-double, ``(hi, lo)``: exact products, pairwise dd sums.

    Only the nonzero entries of ``a`` are multiplied (an exact zero adds nothing; a state matrix
    ``[[0, I], [−M⁻¹K, −M⁻¹C]]`` has a handful per row): the exact products of row ``i`` go to slots
    ``0, 1, …`` of ``(w, n, j)`` arrays of zeros, ``w`` the power of two at or above the longest row, and
    are summed in a pairwise tree of double-double additions, the first half of the slots with the second.
    """
    n = a.shape[0]
    rows, cols = np.nonzero(a)  # row by row
    slot = np.arange(rows.size) - np.searchsorted(rows, rows)  # the place of each entry in its row
    width = 1 << int(slot.max(initial=0)).bit_length()
    hi, lo = np.zeros((2, width, n, b.shape[1]))
    hi[slot, rows], lo[slot, rows] = two_prod(a[rows, cols][:, None], b[cols])  # exact
    while hi.shape[0] > 1:
        half = hi.shape[0] // 2
        hi, lo = dd_add(hi[:half], lo[:half], hi[half:], lo[half:])
    return hi[0], lo[0]


def dd_sub(x, y):
    return dd_add(x[0], x[1], -y[0], -y[1])


# the modal inverse


def contraction_gain(rho: np.ndarray) -> np.ndarray:
    """``ρ/(1 − ρ)``, infinite where ``ρ ≥ 1``: what an error bound ``ρ`` of the modal inverse multiplies.

    >>> contraction_gain(np.array([0.0, 0.5, 1.0])).tolist()
    [0.0, 1.0, inf]
    """
    with np.errstate(divide="ignore"):
        return np.where(rho < 1, rho / (1.0 - rho), np.inf)


class ModalInverse:
    """``M̃ = T (jν − Λ)⁻¹ Y`` in real form; ``ρ(ν) ≥ ‖I − M̃ (jνI − As)‖∞`` and ``‖M̃‖∞`` bounds.

    With ``F = Λ Y − Y As`` (left eigen-residual) and ``G = V Y − I`` as computed::

        M̃ P − I = V D Y (jν − As) − I = G + V D F,      D = (jν − Λ)⁻¹,

    so ``‖I − M̃P‖∞ ≤ ‖G‖∞ + max_i Σ_k |V_ik| |D_k| Σ_j |F_kj|``, with ``|G|``, ``|F|`` each
    their computed value plus the rounding bound of computing it.
    """

    def __init__(self, As: np.ndarray, basis, U: np.ndarray, E: np.ndarray):
        n = As.shape[0]
        pairs = basis.paired
        self.lam_p, self.lam_r = basis.poles[pairs], basis.poles[~pairs].real
        vp, vr = basis.right[:, pairs], basis.right[:, ~pairs].real
        yp, yr = basis.left[pairs], basis.left[~pairs].real
        self.rp, self.rr = int(pairs.sum()), int((~pairs).sum())
        T = np.hstack([vp.real, vp.imag, vr])
        W = np.vstack([yp.real, yp.imag, yr])
        self.T, self.T_U, self.W_E, self.W = T, T[U], W[:, E], W
        self.vp, self.vr, self.yp, self.yr = vp, vr, yp, yr
        self.T32, self.U = T.astype(np.float32), U
        self.abs_T = np.abs(T)
        # ‖I − M̃P‖∞ (all rows: it bounds the error of the full state)
        v_all = np.hstack([vp, vp.conj(), vr])
        y_all = np.vstack([yp, yp.conj(), yr])
        lam_all = np.concatenate([self.lam_p, self.lam_p.conj(), self.lam_r])
        gamma = (n + 2) * EPS / (1 - (n + 2) * EPS)
        g = np.abs(v_all @ y_all - np.eye(n)) + gamma * (np.abs(v_all) @ np.abs(y_all))
        f = np.abs(lam_all[:, None] * y_all - y_all @ As) + gamma * (
            np.abs(lam_all)[:, None] * np.abs(y_all) + np.abs(y_all) @ np.abs(As)
        )
        self.g_norm = float(g.sum(axis=1).max())
        vf = np.abs(v_all) * f.sum(axis=1)[None, :]  # |V_ik| Σ_j |F_kj|
        rp = self.rp
        # for ν ≥ 0, |jν − λ̄| ≥ |jν − λ| (Im λ > 0): a conjugate's term is bounded with its partner's
        self.vf = np.hstack([vf[:, :rp] + vf[:, rp : 2 * rp], vf[:, 2 * rp :]])
        self.lam_all = lam_all
        self.lam_half = np.concatenate([self.lam_p, self.lam_r.astype(complex)])
        # ‖M̃‖∞ ≤ max_i Σ_k |T_ik| |D_k| ‖W_k,E‖₁ in the real form (a pair block: |S| + |Q|)
        wrow = np.abs(self.W_E).sum(axis=1)
        rp = self.rp
        self.h_pair = np.maximum(wrow[:rp], wrow[rp : 2 * rp])
        self.h_real = wrow[2 * rp :]
        self.t_pair = np.abs(self.T_U[:, :rp]) + np.abs(self.T_U[:, rp : 2 * rp])
        self.t_real = np.abs(self.T_U[:, 2 * rp :])

    def distances(self, nu: np.ndarray, ws=None) -> np.ndarray:
        """``|f_l(ν)| = 1/|jν − λ_l|`` for the eigenvalues with ``Im λ ≥ 0`` (``(rp + rr, F)``; each bounds its
        conjugate's for ν ≥ 0), in real arithmetic. ``ws``: a work-array pool (:class:`~biodyn_ctrl.dynamics.
        frequency_domain.blocks.Workspace`) to take the result from."""
        lr, li = self.lam_half.real[:, None], self.lam_half.imag[:, None]
        d = work_array(ws, "distances", (li.shape[0], nu.size), float)
        np.subtract(nu[None, :], li, out=d)
        d *= d
        d += lr * lr
        np.sqrt(d, out=d)
        return np.divide(1.0, d, out=d)

    def rho(self, nu: np.ndarray, dist: np.ndarray | None = None, ws=None) -> np.ndarray:
        if dist is None:
            dist = self.distances(nu)
        product = np.matmul(self.vf, dist, out=work_array(ws, "rho", (self.vf.shape[0], dist.shape[1]), float))
        return self.g_norm + product.max(axis=0)

    def factors(self, nu: np.ndarray, out: np.ndarray | None = None, ws=None) -> np.ndarray:
        """``[S; Q; R]`` (``(n, F)``): a pair's ``S = f + f̄'``, ``Q = i(f − f')``, a real pole's ``1/(jν − λ)``.

        ``det = (jν − λ)(jν − λ̄) = (a + i b1)(a + i b2)``, ``a = −σ``, ``b1,2 = ν ∓ ω``: each factor
        to one rounding, so ``det`` and the factors are accurate to a few ε (complex-normwise).
        ``out``: an ``(n, F)`` complex array to write them into (e.g. the first rows of the start's factors).
        """
        rp, rr = self.rp, self.rr
        if out is None:
            out = np.empty((2 * rp + rr, nu.size), complex)
        lam = self.lam_p[:, None]
        s = (1j * nu)[None, :]
        det = np.subtract(s, lam, out=work_array(ws, "det", (rp, nu.size), complex))
        other = np.subtract(s, lam.conj(), out=work_array(ws, "det_other", (rp, nu.size), complex))
        det *= other  # (a + i b1)(a + i b2): each factor to one rounding
        np.divide(1.0, det, out=out[rp : 2 * rp])  # 1/det
        np.subtract(s, lam.real, out=other)
        other *= 2.0
        np.multiply(out[rp : 2 * rp], other, out=out[:rp])  # S = 2 (jν − σ)/det
        out[rp : 2 * rp] *= -2.0 * lam.imag  # Q = −2ω/det
        if rr:
            np.divide(1.0, s - self.lam_r[:, None], out=out[2 * rp :])
        return out

    def inverse_norm(self, fac: np.ndarray) -> np.ndarray:
        """Bound on ``‖M̃‖∞`` per frequency."""
        rp = self.rp
        total = self.t_pair @ ((np.abs(fac[:rp]) + np.abs(fac[rp : 2 * rp])) * self.h_pair[:, None])
        if self.rr:
            total += self.t_real @ (np.abs(fac[2 * rp :]) * self.h_real[:, None])
        return total.max(axis=0)


class ModalStart:
    """The modal start, its a-posteriori certificate, and a single-precision correction.

    Start: ``z0 = V D(ν) Y B(ν)``, ``D = (jν − Λ)⁻¹`` over every eigenvalue (conjugates included),
    evaluated as one pole-residue product (a real GEMM of fixed residues with the factors
    ``S = f + f̄, Q = i(f − f̄)`` of each pair, ``1/(jν − λ)`` of each real pole, and their ``s``
    multiples when ``B1`` is given).

    Residual, exactly. With ``F = As V − V Λ`` (the eigen-residual) the identity
    ``(jνI − As) V = V (jν − Λ) − F`` gives, for ``h = Y B0`` (``h1 = Y B1``) taken as exact numbers::

        R(ν) = B(ν) − (jνI − As) z0 = g0 + s g1 + Σ_t F_t h_t f_t(ν) + s Σ_t F_t h1_t f_t(ν),

    ``g = B − V h``. ``F`` and ``g`` are computed once in double-double (O(n³)), so ``R`` is known
    to full relative accuracy as a pole-residue sum of tiny residues ``c_t = F_t h_t``.

    Certificate. The start's error is ``e0 = −P⁻¹R``, ``|e0| ≤ |M̃R| + ρ/(1−ρ) ‖M̃R‖∞`` with
    ``M̃ = V D Y``; and ``|M̃R|_i ≤ Σ_k |V_ik||f_k| (|Y_k g0| + Σ_t |Y_k c_t| |f_t| + …)``. Each
    product ``|f_k||f_t|`` is bounded by single-pole terms -- ``(|f_k| + |f_t|)/|λ_k − λ_t|``
    (partial fractions) for well separated poles, ``(|f_k|² + |f_t|²)/2`` otherwise -- so the
    whole bound is one real GEMM of fixed coefficients with ``[|f_l|, |f_l|², 1]``. Added: the
    rounding of the start's own sum, ``γ |res| |factors|`` (folded into the same GEMM).
    """

    def __init__(self, real: Realisation, modal: ModalInverse):
        n = real.As.shape[0]
        m = real.B0.shape[1]
        self.real, self.modal, self.m, self.n = real, modal, m, n
        rp, rr = modal.rp, modal.rr
        As = real.As
        vp, vr = modal.vp, modal.vr
        lam_p = modal.lam_p
        V = np.hstack([vp, vp.conj(), vr.astype(complex)])
        Y = np.vstack([modal.yp, modal.yp.conj(), modal.yr.astype(complex)])
        lam = np.concatenate([lam_p, lam_p.conj(), modal.lam_r.astype(complex)])
        self.lam_all = lam
        # F = As V − V Λ in double-double, rounded (the Im λ ≥ 0 columns; the conjugates follow)
        prod = dd_matmul(As, np.hstack([vp.real, vp.imag, vr]))
        a_re = (prod[0][:, :rp], prod[1][:, :rp])
        a_im = (prod[0][:, rp : 2 * rp], prod[1][:, rp : 2 * rp])
        vl_re = dd_sub(two_prod(vp.real, lam_p.real[None, :]), two_prod(vp.imag, lam_p.imag[None, :]))
        vl_im = dd_add(*two_prod(vp.real, lam_p.imag[None, :]), *two_prod(vp.imag, lam_p.real[None, :]))
        f_re, f_im = dd_sub(a_re, vl_re), dd_sub(a_im, vl_im)
        fp = (f_re[0] + f_re[1]) + 1j * (f_im[0] + f_im[1])
        fr = np.zeros((n, rr))
        if rr:
            fr_dd = dd_sub((prod[0][:, 2 * rp :], prod[1][:, 2 * rp :]), two_prod(vr, modal.lam_r[None, :]))
            fr = fr_dd[0] + fr_dd[1]
        F = np.hstack([fp, fp.conj(), fr.astype(complex)])
        sources = [real.B0] + ([] if real.B1 is None else [real.B1])
        self.two = len(sources) == 2
        start_res, resid_res, consts, cs, gs = [], [], [], [], []
        b_all = np.hstack(sources)
        hp_all = np.hstack([modal.yp @ b for b in sources])  # Y B for the members Im λ > 0: exact from here on
        hr_all = np.hstack([modal.yr @ b for b in sources]) if rr else np.zeros((0, b_all.shape[1]))
        # g = B − V h = B − 2 Re(Vp hp) − Vr hr, in double-double (every source's columns in one product)
        two = dd_matmul(np.hstack([vp.real, -vp.imag, 0.5 * vr]), np.vstack([hp_all.real, hp_all.imag, hr_all]))
        g_all = dd_sub((b_all, np.zeros_like(b_all)), (2 * two[0], 2 * two[1]))
        g_all = g_all[0] + g_all[1]
        for k_src in range(len(sources)):
            columns = slice(k_src * m, (k_src + 1) * m)
            hp, hr, g = hp_all[:, columns], hr_all[:, columns], g_all[:, columns]
            start_res.append(self._pole_residues(vp[real.U], vr[real.U], hp, hr))
            resid_res.append(self._pole_residues(fp, fr, hp, hr))
            consts.append(g)
            h_all = np.vstack([hp, hp.conj(), hr.astype(complex)])  # (n, m)
            cs.append(F[:, :, None] * h_all[None, :, :])  # c_t = F_t h_t: (rows, t, m)
            gs.append(g)
        terms = n * len(sources)
        self.n_terms = terms + len(sources)  # poles (per source), then 1 (and s)
        start = np.zeros((self.n_terms, real.U.size, m))
        start[:terms] = np.concatenate(start_res)
        resid = np.zeros((self.n_terms, n, m))
        resid[:terms] = np.concatenate(resid_res)
        for k, g in enumerate(consts):
            resid[terms + k] = g
        folded, folded_abs = self._fold_s(start, modal) if self.two else (start, np.abs(start))
        self.start_res = folded.reshape(n + 1, real.U.size * m).T.copy()  # (|U| m, n + 1)
        self.abs_start_res = folded_abs.reshape(n + 1, real.U.size * m).T.copy()  # bounds its rounding
        self._resid = resid  # the correction's residues are made when a correction is first needed
        self.hres32 = None
        # ---- the certificate's coefficients on [|f_l|, |f_l|², 1], per (state i in U, input j)
        aV = np.abs(V[real.U])  # (|U|, k)
        dl = np.abs(lam[:, None] - lam[None, :])
        width = np.maximum(np.abs(lam.real)[:, None], np.abs(lam.real)[None, :])
        sep = dl >= 4.0 * width
        np.fill_diagonal(sep, False)
        p_kt = np.where(sep, 1.0 / np.where(sep, dl, 1.0), 0.0)
        q_kt = np.where(sep, 0.0, 0.5)
        np.fill_diagonal(q_kt, 0.5)
        nU = real.U.size
        c1 = np.zeros((nU, m, n))  # on |f_l|
        c2 = np.zeros((nU, m, n))  # on |f_l|²
        c0 = np.zeros((nU, m))  # on 1
        alam = np.abs(lam)
        for k_src, (c, g) in enumerate(zip(cs, gs, strict=True)):
            yc = np.abs((Y @ c.reshape(n, -1)).reshape(n, n, m))  # |Y_k c_t|, (k, t, m)
            yg = np.abs(Y @ g)  # (k, m)
            if k_src == 0:  # Σ_k |V_ik| |f_k| (|Y_k g0| + Σ_t |Y_k c_t| |f_k f_t|)
                single = yg
                pair = yc
            else:  # × |s|: |s f_k| ≤ 1 + |λ_k||f_k|, |s f_k f_t| ≤ |f_k| + |λ_t| |f_k f_t|
                c0 += np.einsum("ik,kj->ij", aV, yg)
                single = alam[:, None] * yg + yc.sum(axis=1)
                pair = yc * alam[None, :, None]
            pp = pair * p_kt[:, :, None]  # (k, t, m)
            pq = pair * q_kt[:, :, None]
            c1 += aV[:, None, :] * (single + pp.sum(axis=1)).T[None, :, :]  # on |f_k|
            c1 += np.moveaxis((aV @ pp.reshape(n, -1)).reshape(nU, n, m), 1, 2)  # on |f_t|
            c2 += aV[:, None, :] * pq.sum(axis=1).T[None, :, :]
            c2 += np.moveaxis((aV @ pq.reshape(n, -1)).reshape(nU, n, m), 1, 2)
        # the rounding of the start's own sum: γ Σ |res| |φ|, |S|, |Q| ≤ |f| + |f̄|, |s f| ≤ 1 + |λ||f|
        gamma_s = self.gamma_s = self._start_gamma()
        ares = np.abs(start.reshape(self.n_terms, nU, m))
        r1 = np.zeros((nU, m, n))  # the start's own rounding, apart: an output made from the residues scales it
        r0 = np.zeros((nU, m))
        for k_src in range(len(sources)):
            block = ares[k_src * n : (k_src + 1) * n]  # (n: S rows, Q rows, R rows)
            on_pair = block[:rp] + block[rp : 2 * rp]  # (rp, |U|, m)
            per_l = np.concatenate([on_pair, on_pair, block[2 * rp :]])  # coefficient of |f_l|
            per_l = np.moveaxis(per_l, 0, 2)  # (|U|, m, n)
            if k_src == 0:
                r1 += gamma_s * per_l
            else:
                r0 += gamma_s * per_l.sum(axis=2) * 2
                r1 += gamma_s * per_l * alam[None, None, :]

        def fold(x):  # onto the members Im λ ≥ 0 (a conjugate's |f| ≤ its partner's for ν ≥ 0)
            return np.concatenate([x[..., :rp] + x[..., rp : 2 * rp], x[..., 2 * rp :]], axis=-1)

        half = rp + rr
        self.half = half
        width = 2 * half + 1
        rounding = np.concatenate([fold(r1), np.zeros((nU, m, half)), r0[:, :, None]], axis=2).reshape(nU * m, width)
        cert = np.concatenate([fold(c1), fold(c2), c0[:, :, None]], axis=2).reshape(nU * m, width) + rounding
        self.cert_scale, self.cert32, self.cert_inflate = single_precision(cert)
        # ‖R‖∞ normwise, for the ρ term: ‖g0‖ + |ν|‖g1‖ + Σ_t max_rows,j |c_t| |f_t| (+ |ν| …)
        # with |s f| ≤ 1 + |λ||f| for the s terms: ‖R‖∞ ≤ r_const + |ν| r_const_s + r_weight · |f|
        r_single = [fold(np.abs(c).max(axis=(0, 2))) for c in cs]  # (half,) per source
        alam_half = fold(np.concatenate([alam[:rp], np.zeros(rp), alam[2 * rp :]]))
        r_const = [np.abs(g).max() for g in gs]
        self.r_const = r_const[0] + (r_single[1].sum() if self.two else 0.0)
        self.r_const_s = r_const[1] if self.two else 0.0
        self.r_weight = r_single[0] + (r_single[1] * alam_half if self.two else 0.0)
        self.vy_norm = float(np.abs(V).sum(axis=1).max() * np.abs(Y).sum(axis=1).max())
        self.outputs = OutputStart.of(real, folded, cert, rounding, gamma_s)

    @staticmethod
    def _pole_residues(vp, vr, hp, hr):
        """Real residues of ``Σ c f + c̄ f'`` as ``Re c · S + Im c · Q`` (pairs) and ``c · R`` (real poles)."""
        c = vp[:, :, None] * hp[None, :, :]  # (rows, rp, m)
        out = [np.moveaxis(c.real, 1, 0), np.moveaxis(c.imag, 1, 0)]
        if hr.shape[0]:
            out.append(np.moveaxis(vr[:, :, None] * hr[None, :, :], 1, 0))
        return np.concatenate(out)  # (n, rows, m)

    @staticmethod
    def _fold_s(start: np.ndarray, modal: ModalInverse):
        """The start's residues with the ``s B1`` terms folded in: ``(n + 1, |U|, m)`` on ``[S; Q; R; 1]``, and bounds.

        ``s f = 1 + λ f`` gives, for a pair (``λ = σ + iω``), ``s S = 2 + σS + ωQ`` and ``s Q = σQ − ωS``;
        for a real pole ``s R = 1 + λR``. So ``s (αS + βQ) = 2α + (ασ − βω) S + (αω + βσ) Q``: half the
        terms, and no ``s φ`` to make. The second array, ``|res0| + |α||σ| + |β||ω|`` (and so on), bounds the
        rounding of the folded residues and their sum (:meth:`start_rounding`).
        """
        n, rp = modal.rp * 2 + modal.rr, modal.rp
        sigma, omega = modal.lam_p.real[:, None, None], modal.lam_p.imag[:, None, None]
        lam_r = modal.lam_r[:, None, None]
        alpha, beta, gamma = start[n : n + rp], start[n + rp : n + 2 * rp], start[n + 2 * rp : 2 * n]
        folded = start[: n + 1].copy()
        folded[:rp] += alpha * sigma - beta * omega
        folded[rp : 2 * rp] += alpha * omega + beta * sigma
        folded[2 * rp : n] += gamma * lam_r
        folded[n] = 2 * alpha.sum(axis=0) + gamma.sum(axis=0)
        a_alpha, a_beta, a_gamma = np.abs(alpha), np.abs(beta), np.abs(gamma)
        bound = np.abs(start[: n + 1])
        bound[:rp] += a_alpha * np.abs(sigma) + a_beta * omega
        bound[rp : 2 * rp] += a_alpha * omega + a_beta * np.abs(sigma)
        bound[2 * rp : n] += a_gamma * np.abs(lam_r)
        bound[n] = 2 * a_alpha.sum(axis=0) + a_gamma.sum(axis=0)
        return folded, bound

    def factors(self, nu: np.ndarray, ws=None) -> np.ndarray:
        """The start's frequency factors ``(n + 1, F)``: ``[S; Q; R]``, then ``1`` (the ``s`` terms are folded).

        The first ``n`` rows are :meth:`ModalInverse.factors` (written in place, no copy).
        """
        n, f = self.n, nu.size
        phi = work_array(ws, "phi", (n + 1, f), complex)
        self.modal.factors(nu, out=phi[:n], ws=ws)
        phi[n] = 1.0
        return phi

    def _residual_factors(self, phi: np.ndarray, nu: np.ndarray) -> np.ndarray:
        """The residual's factors ``(terms, F)`` from the start's: ``[S; Q; R]`` (and ``s[S; Q; R]``), ``1`` (and ``s``)."""
        if not self.two:
            return phi
        n = self.n
        s = (1j * nu)[None, :]
        return np.concatenate([phi[:n], phi[:n] * s, np.ones_like(s), s])

    def full_inverse_norm(self, fl: np.ndarray) -> np.ndarray:
        """Bound on ``‖M̃‖∞`` over every row and column: ``‖|V|‖∞ ‖|Y|‖∞ max_l |f_l|`` (it multiplies ρ)."""
        return self.vy_norm * fl.max(axis=0)

    def start(self, nu: np.ndarray, rho: np.ndarray, fl: np.ndarray, ws=None):
        """``(u0, bound, φ)``: the start ``(|U|, m, F)``, a bound on its error (same shape), the factors.

        ``fl`` is ``|f_l(ν)|`` (:meth:`ModalInverse.distances`); ``φ`` is :meth:`factors` (its first ``n``
        rows are the modal inverse's ``[S; Q; R]``).
        """
        real, m = self.real, self.m
        f = nu.size
        phi = self.factors(nu, ws)
        cert = (self.cert_scale, self.cert32, self.cert_inflate)
        u, bound = self._sum_and_bound(phi, self.start_res, cert, nu, rho, fl, ws, ("u", "certificate", "bound"))
        nU = real.U.size
        return u.reshape(nU, m, f), bound.reshape(nU, m, f), phi

    def output_start(self, nu: np.ndarray, rho: np.ndarray, fl: np.ndarray, ws=None):
        """``(y, bound)``: the outputs ``(p, m, F)`` made from their own residues, and a bound on their error.

        Only for :attr:`outputs` (every output a dense row ``C_u u + D0``, fewer than the states): ``y = (C_u
        res) φ + D0``, one small GEMM; its bound ``|C_u| (bound of u) + rounding`` is one GEMM of fixed
        coefficients (:class:`~biodyn_ctrl.dynamics.frequency_domain.output_start.OutputStart`). It leaves out the rounding of adding ``D0`` (``ε|y|``).
        """
        out = self.outputs
        phi = self.factors(nu, ws)
        cert = (out.cert_scale, out.cert32, out.cert_inflate)
        names = ("output", "output_certificate", "output_bound")
        y, bound = self._sum_and_bound(phi, out.res, cert, nu, rho, fl, ws, names, weight=out.weight)
        y += out.d0[:, None]
        shape = (out.rows // self.m, self.m, nu.size)
        return y.reshape(shape), bound.reshape(shape)

    def _sum_and_bound(self, phi, res, cert, nu, rho, fl, ws, names, weight=None):
        """``res φ`` ``(rows, F)`` and the bound on its error, ``cert·[|f|, |f|², 1] + weight ρ/(1−ρ) ‖M̃‖ ‖R‖``.

        ``cert`` is ``(row scales, cert32, inflation)`` (:func:`~biodyn_ctrl.dynamics.frequency_domain.
        realisation.single_precision`); ``weight`` per row (each state's is 1: ``None``); ``names``: the work
        arrays of the values, the single-precision product and the bound.
        """
        scale, cert32, inflate = cert
        rows, f = res.shape[0], nu.size
        values = work_array(ws, names[0], (rows, f), complex)
        np.matmul(res, phi.view(float), out=values.view(float))
        product = np.matmul(cert32, self._basis(fl, ws), out=work_array(ws, names[1], (rows, f), np.float32))
        bound = np.multiply(product, (scale * inflate)[:, None], out=work_array(ws, names[2], (rows, f)))
        normwise = self._normwise(nu, rho, fl)
        bound += normwise[None, :] if weight is None else weight[:, None] * normwise[None, :]
        return values, bound

    def _basis(self, fl: np.ndarray, ws=None) -> np.ndarray:
        """The certificate's basis ``[|f_l|, |f_l|², 1]`` in single precision, ``(2 half + 1, F)``."""
        half = self.half
        basis = work_array(ws, "basis", (2 * half + 1, fl.shape[1]), np.float32)
        basis[:half] = fl  # rounded up by the inflation (|f| in float32: relative ε32)
        np.multiply(basis[:half], basis[:half], out=basis[half : 2 * half])
        basis[-1] = 1.0
        return basis

    def _normwise(self, nu: np.ndarray, rho: np.ndarray, fl: np.ndarray) -> np.ndarray:
        """``ρ/(1−ρ) ‖M̃‖∞ ‖R‖∞`` per frequency: what each state's bound adds to its componentwise part."""
        r_norm = self.r_const + self.r_weight @ fl  # ‖R‖∞ ≤ ‖g0‖ + Σ_t max |c_t| |f_t| (+ the s terms)
        if self.two:
            r_norm += np.abs(nu) * self.r_const_s
        return contraction_gain(rho) * self.full_inverse_norm(fl) * r_norm

    def _start_gamma(self) -> float:
        """``γ`` of the start's own rounding, on the unfolded residues' terms (``|s f| ≤ 1 + |λ||f|`` for the s ones).

        One source: ``terms + 8`` (the sum, the residues' products, the factors' few ε). Two, folded
        (:meth:`_fold_s`): a folded pair's ``(|α||σ| + |β||ω|)|S| + (|α||ω| + |β||σ|)|Q|`` reaches
        ``4 (|α| + |β|)|λ||f|``, twice what the unfolded terms' ``|λ||f|`` carries, so the per-term ``γ`` is
        doubled: ``2 ((n + 1) + 4 + 8)`` for the ``n + 1`` folded terms, the folding's 4 operations and the 8.
        """
        return (2 * (self.n + 13) if self.two else self.n_terms + 8) * EPS

    def start_rounding(self, phi: np.ndarray, ws=None) -> np.ndarray:
        """``γ |res| |φ|``: the rounding of the start's sum, componentwise, ``(|U|, m, F)``."""
        out = self.abs_start_res @ np.abs(phi, out=work_array(ws, "abs_phi", phi.shape))
        out *= self.gamma_s
        return out.reshape(self.real.U.size, self.m, phi.shape[1])

    def prepare_correction(self) -> None:
        """The correction's residues ``h = W R`` (``W`` times the residual's residues), once, in single precision."""
        if self.hres32 is not None:
            return
        modal, m, n = self.modal, self.m, self.n
        hres = np.einsum("kn,tnj->tkj", modal.W, self._resid)  # (terms, n, m)
        scale = np.abs(hres).max(axis=(0, 1))
        scale = np.where(scale > 0, 2.0 ** -np.round(np.log2(np.where(scale > 0, scale, 1.0))), 1.0)
        self.col_scale = scale
        self.hmax = (np.abs(hres) * scale[None, None, :]).max(axis=2).T.copy()  # (n, terms)
        self.hres32 = (hres * scale[None, None, :]).reshape(self.n_terms, n * m).T.astype(np.float32).copy()

    def correct(self, u: np.ndarray, phi: np.ndarray, rho: np.ndarray, nu: np.ndarray, ws=None):
        """One correction in single precision: ``(u1, β̂, β̂2)``, ``β̂ = ρ/(1−ρ)(‖dz‖∞ + N_M) + N_M`` (normwise).

        ``β̂2 = ρ/(1−ρ) ρ ‖dz‖∞`` is what a further step could at best reach (a lower estimate of its bound).

        The start's own rounding is not corrected by it (its residual is that of the exact sum):
        the caller adds that part of the start's certificate.
        """
        real, modal, m, n = self.real, self.modal, self.m, self.n
        self.prepare_correction()
        phi = self._residual_factors(phi, nu)
        f = phi.shape[1]
        phi32 = work_array(ws, "phi32", phi.shape, np.complex64)
        phi32[...] = phi
        h = work_array(ws, "h32", (n * m, f), np.complex64)
        np.matmul(self.hres32, phi32.view(np.float32), out=h.view(np.float32))
        h = h.reshape(n, m, f)
        rp = modal.rp
        S, Q, R = (x[:, None, :] for x in (phi32[:rp], phi32[rp : 2 * rp], phi32[2 * rp : n]))
        q = work_array(ws, "q32", h.shape, np.complex64)
        tmp = work_array(ws, "tmp32", h[:rp].shape, np.complex64)
        np.multiply(h[:rp], S, out=q[:rp])
        np.multiply(h[rp : 2 * rp], Q, out=tmp)
        q[:rp] += tmp
        np.multiply(h[:rp], Q, out=q[rp : 2 * rp])
        np.multiply(h[rp : 2 * rp], S, out=tmp)
        q[rp : 2 * rp] -= tmp
        if modal.rr:
            np.multiply(h[2 * rp :], R, out=q[2 * rp :])
        dz = work_array(ws, "dz32", (n, m, f), np.complex64)
        np.matmul(modal.T32, q.view(np.float32).reshape(n, 2 * m * f), out=dz.view(np.float32).reshape(n, 2 * m * f))
        inv = (1.0 / self.col_scale)[None, :, None]
        u = u + dz[real.U] * inv
        dz_norm = np.abs(dz).max(axis=0) * inv[0]  # ‖dz‖∞ over the full state, (m, F)
        # N_M: rounding of h, of K h and of T q, each ≤ γ32 (n + terms) of its terms (normwise)
        abs_phi = np.abs(phi, out=work_array(ws, "abs_phi", phi.shape))
        eta = self.hmax @ abs_phi  # (n, F): Σ_t max_j |h_t| |φ_t| (scaled)
        k_abs = np.empty_like(eta)
        k_abs[:rp] = abs_phi[:rp] + abs_phi[rp : 2 * rp]
        k_abs[rp : 2 * rp] = k_abs[:rp]
        if modal.rr:
            k_abs[2 * rp :] = abs_phi[2 * rp : n]
        eta_pair = eta.copy()
        eta_pair[:rp] = np.maximum(eta[:rp], eta[rp : 2 * rp])
        eta_pair[rp : 2 * rp] = eta_pair[:rp]
        gamma32 = 3 * (n + self.n_terms + 4) * np.finfo(np.float32).eps
        noise_m = gamma32 * (modal.abs_T @ (k_abs * eta_pair)).max(axis=0)
        noise_m = noise_m[None, :] * inv[0]  # (m, F)
        k = contraction_gain(rho)[None, :]
        return u, k * (dz_norm + noise_m) + noise_m, k * rho[None, :] * dz_norm
