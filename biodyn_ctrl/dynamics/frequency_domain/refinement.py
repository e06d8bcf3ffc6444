"""The default frequency route: the modal form, certified or refined to every value's 1e-8 (issue 19).

``H(jω) = C (jωI − A)⁻¹ B(jω) + D(jω)``, ``B(s) = B0 + s B1`` (``B1`` only for the named responses
in absolute coordinates, whose ground drive is ``k_g + jω c_g``), at all frequencies at once, each
value to ``rtol`` (default 1e-8) of itself:

0. the modal start ``z0 = V D(ν) Y B``, one GEMM, accepted where its certificate
   (:class:`~biodyn_ctrl.dynamics.frequency_domain.modal_certificate.ModalStart`) proves it;
1. elsewhere one correction through the modal inverse in single precision, with its bound;
2. elsewhere the direct residual ``r = B_E − Q(ν) u`` of the second-order system
   (:mod:`~biodyn_ctrl.dynamics.frequency_domain.realisation`) in double, ``u ← u + M̃ r``: classical
   fixed-precision refinement, which also removes the start's own rounding far above the modes;
3. the batched LU solve of the velocity-eliminated pencil ``Q(ν)`` where step 2 fails, or at once
   where the contraction bound ``ρ(ν) > 1/4``, where the eigenvectors are too ill-conditioned
   (defective: rigid-body modes, critically damped pairs), or for fewer than 16 frequencies.

Every accepted value satisfies ``|y_p − y_p*| ≤ τ|y_p| + φ_p`` to first order, ``τ = rtol/4`` and
``φ_p`` the rounding bound of forming ``y_p = C z + D`` itself (zero for outputs that are a state,
a velocity or an acceleration). No Python loop runs over frequencies: blocks of frequencies
(:mod:`~biodyn_ctrl.dynamics.frequency_domain.blocks`) keep the work arrays in cache, each computing
its own certificate, refinement and fallback; the blocks run side by side on as many threads as BLAS
may use, each matrix product on one BLAS thread; the solve goes through chunks of :data:`SOLVE_CHUNK`.
``docs/theory.md`` (frequency routes) gives the derivation and the measurements.
"""

from __future__ import annotations

import concurrent.futures
import itertools
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from biodyn_ctrl.dynamics.eigenbasis import modal_basis
from biodyn_ctrl.dynamics.frequency_domain.blocks import (
    block_edges,
    route_workers,
    single_thread,
    thread_workspaces,
    work_array,
)
from biodyn_ctrl.dynamics.frequency_domain.modal_certificate import ModalInverse, ModalStart, contraction_gain
from biodyn_ctrl.dynamics.frequency_domain.realisation import (
    EPS,
    OutputPlan,
    Realisation,
    abs_max,
    real_matmul,
    realise,
)
from biodyn_ctrl.errors import BiodynError

__all__ = [
    "ON_POLE_RTOL",
    "Diagnostics",
    "refuse_on_poles",
    "check_finite",
    "single_thread",
    "refined_response",
    "refined_statespace_response",
]

#: Largest eigenvalue condition number for which the modal start is tried (the package's
#: ``pole_residue.MAX_CONDITION``); above it -- a rigid-body mode, a critically damped pair -- solve.
MAX_CONDITION = 1e6

#: Largest contraction bound ρ(ν) at which refinement is attempted; above it, solve at once.
MAX_CONTRACTION = 0.25

#: Below this many frequencies the eigen-decomposition costs more than the solve saves: solve.
MIN_FREQUENCIES = 16


#: Distance ``|jω − λ|``, relative to ``|λ|``, below which a frequency lies on an undamped pole.
ON_POLE_RTOL = 1e-9


def refuse_on_poles(a_matrix: np.ndarray, omega: np.ndarray, poles: np.ndarray | None = None) -> None:
    """Refuse frequencies on an undamped pole, where the steady response is infinite.

    Each test is relative to what it tests: ω > 0 lies on a pole λ when ``|jω − λ| ≤
    ON_POLE_RTOL·|λ|`` (a well-damped slow pole is far from 0 Hz in its own terms); 0 Hz
    lies on a pole when ``A`` itself is singular -- its smallest singular value, after
    balancing, is at the round-off of its largest (a rigid-body mode), however slow its
    non-zero poles are. ``poles`` are the eigenvalues of ``a_matrix`` if already known.
    """
    if a_matrix.size == 0:
        return
    positive = omega[omega > 0]
    bad = None
    if positive.size:
        poles = np.linalg.eigvals(a_matrix) if poles is None else poles
        poles = poles[(poles.imag > 0) & (np.abs(poles.real) <= ON_POLE_RTOL * np.abs(poles))]  # undamped ones
        if poles.size:
            near = np.abs(1j * positive[:, None] - poles[None, :]) <= ON_POLE_RTOL * np.abs(poles)[None, :]
            hits = np.flatnonzero(near.any(axis=1))
            if hits.size:
                bad = float(positive[hits[0]])
    if bad is None and np.any(omega == 0):
        balanced = scipy.linalg.matrix_balance(a_matrix, permute=False)[0]
        singular = np.linalg.svd(balanced, compute_uv=False)
        if singular[-1] <= 1e2 * a_matrix.shape[0] * np.finfo(float).eps * singular[0]:
            bad = 0.0
    if bad is not None:
        raise BiodynError(
            "freqs_hz",
            bad / (2 * np.pi),
            "lies on an undamped pole of the system (e.g. a rigid-body mode at 0 Hz), where the steady-state "
            "response is infinite; leave this frequency out",
        )


#: Frequencies per chunk of the batched LU solve (bounds its memory, ~ chunk·n²·16 bytes).
SOLVE_CHUNK = 256

ROUTE_START, ROUTE_STEP1, ROUTE_STEP2, ROUTE_SOLVE = 0, 1, 2, 3
ROUTE_NAMES = {
    ROUTE_START: "modal start certified",
    ROUTE_STEP1: "1 correction (single precision)",
    ROUTE_STEP2: "2nd correction (direct residual)",
    ROUTE_SOLVE: "solve",
}


@dataclass
class Diagnostics:
    """How each frequency was computed (``route``, :data:`ROUTE_NAMES`) and why."""

    route: np.ndarray
    rho: np.ndarray | None = None
    condition: float = float("nan")
    reason: str = ""
    extra: dict = field(default_factory=dict)

    def counts(self) -> dict:
        return {name: int(np.sum(self.route == code)) for code, name in ROUTE_NAMES.items()}

    def summary(self) -> str:
        """The routes in words, e.g. ``"modal, certified; refined at 12, solved at 3 of 100 frequencies"``."""
        counts = self.counts()
        total = int(self.route.size)
        solved = counts[ROUTE_NAMES[ROUTE_SOLVE]]
        if solved == total:
            return f"solve: {self.reason}" if self.reason else "solve"
        refined = counts[ROUTE_NAMES[ROUTE_STEP1]] + counts[ROUTE_NAMES[ROUTE_STEP2]]
        if refined == solved == 0:
            return "modal, certified"
        return f"modal, certified; refined at {refined}, solved at {solved} of {total} frequencies"


# the solve (fallback)


def _solve(real: Realisation, nu: np.ndarray, out: np.ndarray, where: np.ndarray) -> None:
    """Batched LU solve of ``Q(ν) u = B_E(ν)`` at ``nu``; the reduced solutions go to ``out[:, :, where]``."""
    ne = real.E.size
    L0, L1 = real.L01[:ne], real.L01[ne:]
    B0E = real.B0[real.E]
    B1E = None if real.B1 is None else real.B1[real.E]
    for start in range(0, nu.size, SOLVE_CHUNK):  # fixed-size chunks of frequencies (memory)
        part = nu[start : start + SOLVE_CHUNK]
        s = 1j * part
        pencil = L0[None] + s[:, None, None] * L1[None]
        if real.P.size:
            pencil[:, real.vel_in_E, real.pos_in_U] += (s * s)[:, None] / real.alpha[None, :]
        rhs = B0E[None].astype(complex) if B1E is None else B0E[None] + s[:, None, None] * B1E[None]
        u = np.linalg.solve(pencil, np.broadcast_to(rhs, (part.size,) + B0E.shape))
        u[:, real.zero[0], real.zero[1]] = 0.0  # structural zeros are exact
        out[:, :, where[start : start + part.size]] = np.transpose(u, (1, 2, 0))


def _solved(real: Realisation, nu: np.ndarray, s: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """The outputs ``(p, m, F)`` at ``nu`` by the solve alone (into ``out`` if given)."""
    u = np.empty((real.U.size, real.outputs.m, nu.size), complex)
    _solve(real, nu, u, np.arange(nu.size))
    return real.outputs.evaluate(u, s, out=out)


# the refined route


def check_finite(**matrices) -> None:
    for name, value in matrices.items():
        if value is not None and not np.all(np.isfinite(value)):
            bad = tuple(int(i) for i in np.argwhere(~np.isfinite(value))[0])
            raise BiodynError(
                f"{name}{list(bad)}",
                float(value[bad]),
                "the system has a NaN or infinite entry, so its frequency response is undefined; "
                "check the model's masses, springs and dampers",
            )


class _Refiner:
    """The refinement steps on one set of frequencies, with work arrays reused across steps."""

    def __init__(
        self, real: Realisation, modal: ModalInverse, nu: np.ndarray, m: int, fac: np.ndarray | None = None, ws=None
    ):
        self.real, self.modal, self.ws = real, modal, ws  # ws: the thread's work arrays (or None: new ones)
        self.set_frequencies(nu, fac)
        self.m = m
        E, U = real.E, real.U
        self.ident = bool(
            real.P.size == U.size == E.size
            and np.array_equal(real.pos_in_U, np.arange(U.size))
            and np.array_equal(real.vel_in_E, np.arange(E.size))
        )  # a pure mechanical network

    def set_frequencies(self, nu: np.ndarray, fac: np.ndarray | None = None) -> None:
        """Frequencies ``nu`` and their modal factors (:meth:`ModalInverse.factors`, made here unless given)."""
        self.nu, self.s = nu, 1j * nu
        self.fac = self.modal.factors(nu) if fac is None else fac
        real = self.real
        if real.P.size:
            self.nu2_alpha = (nu * nu)[None, :] / real.alpha[:, None]

    def rhs(self) -> np.ndarray:
        real = self.real
        if real.B1 is None:
            return real.B0[real.E][:, :, None].astype(complex)
        b = work_array(self.ws, "rhs", (real.E.size, real.B0.shape[1], self.nu.size), complex)
        np.multiply(real.B1[real.E][:, :, None], self.s[None, None, :], out=b)
        b += real.B0[real.E][:, :, None]
        return b

    def residual(self, u: np.ndarray, b: np.ndarray) -> np.ndarray:
        """``B_E − (L0 + s L1 + s² L2) u``: the residual in physical coordinates, ``(|E|, m, F)``."""
        real = self.real
        ne = real.E.size
        lu = real_matmul(real.L01, u, out=work_array(self.ws, "lu", (2 * ne,) + u.shape[1:], complex))
        r = lu[ne:]
        r *= self.s  # s L1 u
        r += lu[:ne]  # + L0 u
        if real.P.size:
            if self.ident:  # + s² L2 u = −ν²/α u
                r -= u * self.nu2_alpha[:, None, :]
            else:
                r[real.vel_in_E] -= u[real.pos_in_U] * self.nu2_alpha[:, None, :]
        np.subtract(b, r, out=r)
        return r

    def correct(self, r: np.ndarray) -> np.ndarray:
        """``M̃ r = T_U (jν − Λ)⁻¹ W_E r``."""
        modal = self.modal
        rp = modal.rp
        ws = self.ws
        h = real_matmul(modal.W_E, r, out=work_array(ws, "h", (modal.W_E.shape[0],) + r.shape[1:], complex))
        S, Q, R = (x[:, None, :] for x in (self.fac[:rp], self.fac[rp : 2 * rp], self.fac[2 * rp :]))
        q = work_array(ws, "q", h.shape, complex)
        tmp = work_array(ws, "tmp", h[:rp].shape, complex)
        hre, him = h[:rp], h[rp : 2 * rp]
        np.multiply(hre, S, out=q[:rp])
        np.multiply(him, Q, out=tmp)
        q[:rp] += tmp
        np.multiply(hre, Q, out=q[rp : 2 * rp])
        np.multiply(him, S, out=tmp)
        q[rp : 2 * rp] -= tmp
        if modal.rr:
            np.multiply(h[2 * rp :], R, out=q[2 * rp :])
        return real_matmul(modal.T_U, q, out=work_array(ws, "du", (modal.T_U.shape[0],) + q.shape[1:], complex))


def _pure_ok(plan: OutputPlan, bound: np.ndarray, absu: np.ndarray, tau: float, nu: np.ndarray, ws=None) -> np.ndarray:
    """Per frequency: every pure output's state has ``bound_i ≤ τ |u_i|`` (``bound`` ``(|U| or 1, m, F)``)."""
    ok = np.ones(nu.size, bool)
    static, moving_set = plan.pure_static, plan.pure_moving

    def within(index):
        if index.size == absu.shape[0]:  # every state (``index`` is sorted and unique): no copies
            limit = np.multiply(absu, tau, out=work_array(ws, "limit", absu.shape))
            return np.less_equal(bound, limit, out=work_array(ws, "passed", limit.shape, bool)).all(axis=(0, 1))
        b = bound[index] if bound.shape[0] > 1 else bound
        return (b <= tau * absu[index]).all(axis=(0, 1))

    if static.size and np.array_equal(static, moving_set):  # the same states: one comparison
        return within(static)
    for index, moving in ((static, False), (moving_set, True)):
        if index.size:
            good = within(index)
            ok &= (good | (nu == 0)) if moving else good
    return ok


def _tested_ok(plan: OutputPlan, u, s, nu, bound, tau) -> np.ndarray:
    """Per frequency: outputs that can cancel, each against its own bound ``(|C| b)_p ≤ τ|y_p| + floor_p``.

    ``bound`` is ``(|U|, m, F)`` (componentwise) or ``(1, m, F)`` (normwise).
    """
    rows = plan.tested
    yt = plan.evaluate(u, s, rows)
    err = plan.errors(bound, nu, rows)
    limit = tau * np.abs(yt)
    good = (err <= limit).all(axis=(0, 1))
    if not good.all():  # the realisation's own rounding floor, only where the plain test fails
        loose = np.flatnonzero(~good)
        floor = plan.floor(u[:, :, loose], nu[loose], rows)
        good[loose] = (err[:, :, loose] <= limit[:, :, loose] + floor).all(axis=(0, 1))
    return good


def _refine(
    real: Realisation,
    modal: ModalInverse,
    first: ModalStart,
    nu: np.ndarray,
    rho: np.ndarray,
    fl: np.ndarray,
    rtol: float,
    max_steps: int,
    no_fallback: bool,
    ws=None,
):
    """Certified modal start, then up to two refinement steps where needed; ``(u, route)``.

    ``route`` is :data:`ROUTE_SOLVE` where nothing passed (the caller solves there). ``ws``: the thread's
    :class:`~biodyn_ctrl.dynamics.frequency_domain.blocks.Workspace` (``u`` may be one of its arrays).
    """
    plan = real.outputs
    m = plan.m
    tau = rtol / 4.0
    route = np.full(nu.size, ROUTE_SOLVE, dtype=np.int8)
    u, bound0, phi = first.start(nu, rho, fl, ws)
    zi, zj = real.zero
    u[zi, zj] = 0.0  # structural zeros are exact

    def magnitude(u_, out=None):
        absu = np.abs(u_, out=out)
        absu[zi, zj] = np.inf  # an exact zero passes
        return absu

    def accept(u_, bound_, nu_, s_):
        absu = magnitude(u_, work_array(ws, "abs_u", u_.shape))
        ok_ = _pure_ok(plan, bound_, absu, tau - EPS, nu_, ws)
        if plan.tested.size and ok_.any():
            sub = np.flatnonzero(ok_)
            ok_[sub] = _tested_ok(plan, u_[:, :, sub], s_[sub], nu_[sub], bound_[:, :, sub], tau)
        return ok_

    s = 1j * nu
    ok = accept(u, bound0, nu, s)
    route[ok] = ROUTE_START
    if ok.all() or max_steps == 0:
        if no_fallback:
            route[~ok] = ROUTE_START
        return u, route
    # step 1: the correction of the exact residual, in single precision
    todo = np.flatnonzero(~ok)
    delta_s = first.start_rounding(phi[:, todo], ws)
    tried = np.ones(todo.size, bool)
    if not no_fallback and not plan.tested.size:
        # step 1 keeps the start's own rounding (its residual is that of the exact sum): where that alone
        # exceeds τ|u_i| -- deep cancellation far above the modes -- go to step 2, which removes it
        tried = _pure_ok(plan, delta_s, magnitude(u[:, :, todo]), tau - EPS, nu[todo])
    ok1 = np.zeros(todo.size, bool)
    hopeless = np.zeros(todo.size, bool)
    if tried.any():
        sub = todo[tried]
        u1, beta1, reach = first.correct(u[:, :, sub], phi[:, sub], rho[sub], nu[sub], ws)
        u1[zi, zj] = 0.0
        passed = accept(u1, delta_s[:, :, tried] + beta1[None], nu[sub], s[sub])
        u[:, :, sub] = u1
        ok1[tried] = passed
        route[sub[passed]] = ROUTE_STEP1
        # a second step cannot pass where even its best case, ρ/(1−ρ) ρ ‖dz‖∞, exceeds τ|u_i| (pure outputs)
        if not no_fallback and not plan.tested.size and not passed.all():
            hopeless[tried] = ~passed & ~_pure_ok(plan, reach[None], magnitude(u1), tau, nu[sub])
    if ok1.all() or max_steps == 1 or hopeless[~ok1].all():
        if no_fallback:
            route[todo[~ok1]] = ROUTE_STEP1
        return u, route
    # step 2: the direct residual of the stored iterate (double), which also removes the start's rounding
    todo = todo[~ok1 & ~hopeless]
    work = _Refiner(real, modal, nu[todo], m, fac=phi[: first.n, todo], ws=ws)  # the start's factors, not made again
    rho_t = rho[todo]
    gamma = (real.As.shape[0] + 2) * EPS
    l0, l1, l2 = real.L_norms
    m_norm = modal.inverse_norm(work.fac)
    ut = np.ascontiguousarray(u[:, :, todo])
    b = work.rhs()
    b_norm = np.abs(b).max(axis=0)  # (m, 1) or (m, F)
    vel = 1.0 / np.abs(real.alpha)[:, None] if real.P.size else None
    nu_t = work.nu
    r = work.residual(ut, b)
    du = work.correct(r)
    ut += du
    ut[zi, zj] = 0.0
    a_nu = np.abs(nu_t)
    absbuf = work_array(ws, "abs_du", ut.shape)
    dz = abs_max(du, absbuf)
    if real.P.size:
        scaled = absbuf[real.pos_in_U]
        scaled *= (a_nu[None, :] * vel)[:, None, :]
        dz = np.maximum(dz, scaled.max(axis=0))
    r_norm = abs_max(r, work_array(ws, "abs_r", r.shape))
    psi = b_norm + (l0 + a_nu * l1 + a_nu**2 * l2)[None, :] * np.abs(ut).max(axis=0)
    noise = gamma * m_norm[None, :] * psi  # ≥ ‖M̃ δr‖∞, δr the rounding of the residual
    noise_m = gamma * m_norm[None, :] * r_norm  # ≥ the rounding of applying M̃
    k = contraction_gain(rho_t)[None, :]
    beta = k * (dz + 2 * noise + noise_m) + noise_m  # ≥ ‖e_u‖∞ beyond the backward-stable part, (m, F)
    ok2 = accept(ut, beta[None], nu_t, work.s)
    if no_fallback:
        ok2[:] = True
    u[:, :, todo] = ut
    route[todo[ok2]] = ROUTE_STEP2
    return u, route


def refined_response(
    A,
    B0,
    B1,
    C,
    D0,
    D1,
    omega,
    *,
    rtol: float,
    force_solve: bool = False,
    max_steps: int = 2,
    no_fallback: bool = False,
):
    """``C (jωI − A)⁻¹ (B0 + jω B1) + D0 + jω D1`` at every ω (rad/s): ``(p, m, F)`` and :class:`Diagnostics`.

    The engine of :func:`refined_statespace_response` and of the named responses (``B1``, ``D1`` may be
    ``None``). ``force_solve`` takes the fallback everywhere; ``no_fallback`` runs ``max_steps`` steps
    everywhere without the fallback (to study where refinement fails).
    """
    A, B0, C, D0 = (np.asarray(x, float) for x in (A, B0, C, D0))
    B1 = None if B1 is None else np.asarray(B1, float)
    D1 = None if D1 is None else np.asarray(D1, float)
    check_finite(A=A, B=B0, C=C, D=D0, B1=B1, D1=D1)
    omega = np.asarray(omega, float).ravel()
    if not np.all(np.isfinite(omega)) or np.any(omega < 0):
        raise BiodynError("omega", omega, "frequencies must be finite and non-negative (rad/s)")
    if isinstance(rtol, bool) or not isinstance(rtol, float | int) or not 0 < rtol < 1:
        raise BiodynError("rtol", rtol, "must be a number between 0 and 1")
    poles = np.linalg.eigvals(A) if A.size else np.zeros(0, complex)
    refuse_on_poles(A, omega, poles)
    workers = route_workers(omega.size, values=(A.shape[0] + C.shape[0]) * B0.shape[1])
    with single_thread():
        return _respond(A, B0, B1, C, D0, D1, omega, poles, rtol, force_solve, max_steps, no_fallback, workers)


def _respond(A, B0, B1, C, D0, D1, omega, poles, rtol, force_solve, max_steps, no_fallback, workers=1):
    nf = omega.size
    route = np.full(nf, ROUTE_SOLVE, dtype=np.int8)
    info = Diagnostics(route)
    real = realise(A, B0, B1, C, D0, D1, poles)
    info.extra["realisation"] = real
    nu = omega / real.omega0
    s_all = 1j * nu
    plan = real.outputs
    m = plan.m
    if A.shape[0] == 0:
        return plan.evaluate(np.empty((real.U.size, m, nf), complex), s_all), info
    if force_solve or nf < MIN_FREQUENCIES:
        info.reason = "solve asked for" if force_solve else f"fewer than {MIN_FREQUENCIES} frequencies"
        return _solved(real, nu, s_all), info
    basis = modal_basis(real.As)
    info.condition = basis.condition
    if not basis.condition <= MAX_CONDITION:  # defective (rigid body, critically damped pair) or NaN
        info.reason = f"eigenvalue condition {basis.condition:.3g} > {MAX_CONDITION:g}: no modal form"
        return _solved(real, nu, s_all), info
    modal = ModalInverse(real.As, basis, real.U, real.E)
    first = ModalStart(real, modal)
    first.prepare_correction()  # made once here, not raced for by the blocks
    y = np.empty((plan.p, m, nf), complex)
    info.rho = np.empty(nf)
    edges = block_edges(nf, workers)
    with thread_workspaces() as workspace:
        args = (real, modal, first, nu, s_all, y, route, info.rho, rtol, max_steps, no_fallback, workspace)
        if workers > 1 and len(edges) > 2:
            with concurrent.futures.ThreadPoolExecutor(workers) as pool:  # numpy and BLAS release the GIL
                jobs = [pool.submit(_respond_block, lo, hi, *args) for lo, hi in itertools.pairwise(edges)]
                for job in jobs:
                    job.result()
        else:
            for lo, hi in itertools.pairwise(edges):  # blocks of frequencies, so the work arrays stay in cache
                _respond_block(lo, hi, *args)
    info.reason = f"{int(np.sum(route == ROUTE_SOLVE))} of {nf} frequencies solved"
    return y, info


def _respond_block(
    lo, hi, real, modal, first, nu_all, s_all, y, route_all, rho_all, rtol, max_steps, no_fallback, workspace
):
    """Frequencies ``lo:hi``: the certificate's distances and ρ, the refined route, the solve where it fails."""
    plan = real.outputs
    ws = workspace()  # this thread's work arrays, reused block after block
    nu, s = nu_all[lo:hi], s_all[lo:hi]
    fl = modal.distances(nu, ws)
    rho = modal.rho(nu, fl, ws)
    rho_all[lo:hi] = rho
    route = route_all[lo:hi]
    todo = np.arange(nu.size) if no_fallback else np.flatnonzero(rho <= MAX_CONTRACTION)
    if todo.size and first.outputs is not None and not no_fallback:  # few dense outputs: made from their residues
        pick = slice(None) if todo.size == nu.size else todo
        yo, bound = first.output_start(nu[pick], rho[pick], fl[:, pick], ws)
        ok = (bound <= (rtol / 4.0 - 2 * EPS) * np.abs(yo)).all(axis=(0, 1))  # 2ε: the rounding of adding D0
        if ok.all() and todo.size == nu.size:
            y[:, :, lo:hi] = yo
        else:
            y[:, :, lo + todo[ok]] = yo[:, :, ok]
        route[todo[ok]] = ROUTE_START
        todo = todo[~ok]  # the rest: the state route below
    if todo.size:
        pick = slice(None) if todo.size == nu.size else todo  # every frequency (the usual case): views, no copies
        u, route_todo = _refine(real, modal, first, nu[pick], rho[pick], fl[:, pick], rtol, max_steps, no_fallback, ws)
        route[todo] = route_todo
        done = route_todo != ROUTE_SOLVE
        if done.all() and todo.size == nu.size:  # every frequency: the outputs go straight into y
            plan.evaluate(u, s, out=y[:, :, lo:hi])
        elif done.any():
            keep = todo[done]
            y[:, :, lo + keep] = plan.evaluate(np.ascontiguousarray(u[:, :, done]), s[keep])
    rest = np.flatnonzero(route == ROUTE_SOLVE)
    if rest.size == nu.size:
        _solved(real, nu, s, out=y[:, :, lo:hi])
    elif rest.size:
        y[:, :, lo + rest] = _solved(real, nu[rest], s[rest])


def refined_statespace_response(
    A, B, C, D, omega, *, rtol: float = 1e-8, diagnostics: bool = False, algorithm: str = "refine", max_steps: int = 2
):
    """``C (jωI − A)⁻¹ B + D`` at every ω (rad/s), each value to ``rtol`` of itself where the realisation allows.

    Parameters
    ----------
    A, B, C, D : array_like
        A continuous-time state space (``n × n``, ``n × m``, ``p × n``, ``p × m``), s in rad/s.
    omega : array_like
        Angular frequencies in rad/s (≥ 0).
    rtol : float
        Pointwise target (module notes); default 1e-8.
    diagnostics : bool
        Also return a :class:`Diagnostics` (the route of every frequency).
    algorithm : {"refine", "solve", "refine-only"}
        ``"solve"``: the batched LU solve everywhere (the fallback alone); ``"refine-only"``:
        ``max_steps`` steps everywhere and no fallback (to study where refinement fails).
    max_steps : int
        Refinement steps at most (default 2).

    Returns
    -------
    numpy.ndarray
        Complex, ``(frequencies, p, m)`` (a view of a ``(p, m, frequencies)`` array).

    Raises
    ------
    BiodynError
        For a NaN or infinite entry, bad frequencies, or a frequency on an undamped pole.

    Examples
    --------
    >>> lag = (np.array([[-2.0]]), np.array([[2.0]]), np.array([[1.0]]), np.array([[0.0]]))
    >>> h = refined_statespace_response(*lag, np.linspace(0.0, 2.0, 20))
    >>> bool(np.allclose(h[[0, -1], 0, 0], [1.0, 2 / (2j + 2)]))
    True
    """
    if algorithm not in ("refine", "solve", "refine-only"):
        raise BiodynError("algorithm", algorithm, "must be 'refine', 'solve' or 'refine-only'")
    y, info = refined_response(
        A,
        B,
        None,
        C,
        D,
        None,
        omega,
        rtol=rtol,
        force_solve=algorithm == "solve",
        max_steps=max_steps,
        no_fallback=algorithm == "refine-only",
    )
    out = np.transpose(y, (2, 0, 1))
    return (out, info) if diagnostics else out
