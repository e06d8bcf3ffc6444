"""Reduced-order models that keep their signal names: modal and balanced truncation.

``method="modal"``
    The state matrix is diagonalised, ``A = V Λ V⁻¹``; each mode (a real pole, or a complex
    pair) is a term ``C v w B / (s − λ)`` (plus its conjugate). Modes that the inputs cannot
    excite or the outputs cannot see -- the left/right antisymmetric modes of a symmetric
    body under symmetric inputs -- have no term at all and are dropped exactly (also within
    a group of repeated poles, where only the excitable and visible directions are kept).
    Where the state names have a left/right mirror map (``z_right_foot`` / ``z_left_foot``,
    :mod:`.mirror`) and ``A`` commutes with it to ``tol``, the symmetric and antisymmetric
    states are decomposed separately, so every mode is exactly one or the other and which
    modes go does not depend on the LAPACK build or the order of the states (a symmetric
    and an antisymmetric foot mode of the standing body lie 1e-11 apart, and a decomposition
    of the whole ``A`` returns any mixture of the two).
    With ``order`` the modes with the largest peak contribution ``‖C v w B‖ / |Re λ|`` are
    kept; with ``max_frequency_hz`` those below a frequency. Each kept mode is realised in
    real form, scaled so that its input and output matrices have equal norms (a well-scaled
    model for ``control.lqr`` and the Riccati solvers). The reduced state is the projection
    ``x_r = T x`` of the full one (:func:`modal_projection` returns ``T``).
``method="balanced"``
    Balanced truncation by :func:`control.balred` (SLICOT ``AB09AD``/``AB09ND``), keeping the
    states of the largest Hankel singular values; the error is bounded by twice the sum of
    the dropped ones. python-control's result has no signal names; they are put back.

:func:`reduce` keeps the static response by default (``match_dc=True``): the static
contribution of the dropped modes goes into the direct term, so that the reduced model keeps
the full model's gain at 0 Hz -- a reduced body weighs its whole mass, its transmissibilities
are 1 at 0 Hz (residualisation; ``"matchdc"`` for balanced truncation). Dropping the calibrated
body's poles above 100 Hz without it loses their static share: 61.62 kg of its 68.44 kg.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from biodyn_ctrl.body.mirror import mirror_blocks
from biodyn_ctrl.errors import BiodynError

__all__ = ["REDUCTION_METHODS", "ModalProjection", "modal_projection", "reduce"]

#: The methods :func:`reduce` accepts.
REDUCTION_METHODS = ("modal", "balanced")

_CLUSTER_RTOL = 1e-8  # poles closer than this (relative) form one group of repeated poles
_EIGVEC_COND = 1e10  # eigenvector condition number above which A counts as not diagonalisable


@dataclass(frozen=True)
class ModalProjection:
    """A modal truncation: the reduced system and the projection of the full state onto it.

    Attributes
    ----------
    system : control.StateSpace
        The reduced system (signal names of the full one; states ``mode<k>``, or
        ``mode<k>_re`` / ``mode<k>_im`` for an oscillatory mode).
    projection : numpy.ndarray
        ``T`` (reduced × full states): the reduced state of a full state ``x`` is ``T x``.
    frequencies_hz : numpy.ndarray
        Natural frequency ``|λ|/2π`` of each kept mode, Hz.
    """

    system: control.StateSpace
    projection: np.ndarray
    frequencies_hz: np.ndarray


def _check_system(system) -> control.StateSpace:
    if not isinstance(system, control.StateSpace) or system.isdtime(strict=True):
        raise BiodynError(
            "system",
            getattr(system, "name", system),
            "must be a continuous-time control.StateSpace (e.g. model.to_statespace('base'))",
        )
    if system.nstates == 0:
        raise BiodynError("system", system.name, "has no states to reduce")
    return system


def _clusters(poles: np.ndarray) -> list[np.ndarray]:
    """Indices of groups of equal poles, one group per real pole or per pair (Im λ ≥ 0 side)."""
    scale = max(float(np.abs(poles).max()), 1.0)
    upper = [i for i in range(len(poles)) if poles[i].imag >= -_CLUSTER_RTOL * scale]
    groups: list[list[int]] = []
    for i in sorted(upper, key=lambda k: (abs(poles[k]), poles[k].imag)):
        for group in groups:
            if abs(poles[i] - poles[group[0]]) <= _CLUSTER_RTOL * max(abs(poles[group[0]]), scale * 1e-6):
                group.append(i)
                break
        else:
            groups.append([i])
    return [np.array(g) for g in groups]


def _orth(matrix: np.ndarray, tol: float) -> np.ndarray:
    """Orthonormal basis (columns) of the range of ``matrix``, singular values above ``tol``."""
    if matrix.size == 0:
        return np.zeros((matrix.shape[0], 0), complex)
    u, s, _ = np.linalg.svd(matrix, full_matrices=False)
    return u[:, s > tol]


def _modal_blocks(system: control.StateSpace, a: np.ndarray, tol: float) -> list[tuple]:
    """``(poles, V, V⁻¹)`` of each invariant block of ``a``, the vectors in full coordinates.

    A system whose state names have a left/right mirror map that ``a`` commutes with (to
    ``tol``) is decomposed on its symmetric and antisymmetric states separately
    (:func:`.mirror.mirror_blocks`): each mode is then exactly one or the other, whatever the
    LAPACK build or the order of the states; any other system in one block.
    """
    blocks = []
    for basis in mirror_blocks([a], system.state_labels, rtol=tol):
        poles, vectors = np.linalg.eig(basis.T @ a @ basis)
        if np.linalg.cond(vectors) > _EIGVEC_COND:
            raise BiodynError(
                "system",
                system.name,
                "has a state matrix that is not diagonalisable (a rigid-body or "
                "defective repeated pole); use method='balanced'",
            )
        left = np.linalg.inv(vectors) @ basis.T  # rows: left eigenvectors, left @ (basis @ vectors) = I
        blocks.append((poles, basis @ vectors, left))
    return blocks


def _excited_modes(poles, vectors, left, b, c, b_tol: float, c_tol: float) -> list[tuple]:
    """The modes of one block that the inputs excite and the outputs see, with their importance."""
    b_modal, c_modal = left @ b, c @ vectors
    modes = []
    for group in _clusters(poles):
        pole = poles[group[0]]
        real = abs(pole.imag) <= _CLUSTER_RTOL * max(abs(pole), 1.0)
        part = np.real if real else (lambda m: m)  # a real pole has real eigenvectors
        reach = _orth(part(b_modal[group]), b_tol)  # excitable directions of the group
        if reach.shape[1] == 0:
            continue
        seen = _orth((part(c_modal[:, group]) @ reach).conj().T, c_tol)  # ... that the outputs see
        if seen.shape[1] == 0:
            continue
        basis = reach @ seen  # group coordinates (k x r), orthonormal columns
        t_rows = basis.conj().T @ part(left[group])
        v_cols = part(vectors[:, group]) @ basis
        if real:
            pole = complex(pole.real, 0.0)
        residue = np.linalg.norm((c @ v_cols) @ (t_rows @ b), 2)
        importance = np.inf if pole.real == 0 else residue / abs(pole.real)
        modes.append((importance, pole, t_rows, v_cols, real))
    return modes


def modal_projection(
    system,
    order: int | None = None,
    *,
    max_frequency_hz: float | None = None,
    match_dc: bool = False,
    tol: float = 1e-9,
) -> ModalProjection:
    """Modal truncation of a system, with the projection of the full state.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time, diagonalisable (no rigid-body double pole at 0).
    order : int, optional
        Number of states to keep (a complex mode counts 2), from 1 to the number of
        excitable and visible states; default all of those.
    max_frequency_hz : float, optional
        Keep only modes with natural frequency ``|λ|/2π`` at or below this, Hz.
    match_dc : bool
        Add the dropped modes' static contribution to ``D`` (keeps the 0 Hz gain). Off here by
        default, so that the reduced system's ``D`` is the full one's and its state the exact
        projection ``T x`` (what a controller designed on it needs); :func:`reduce` turns it on.
    tol : float
        Relative size below which a mode's input or output coupling counts as zero, and below
        which a coupling of the symmetric and antisymmetric states (module notes) does.

    Returns
    -------
    ModalProjection

    Raises
    ------
    BiodynError
        For a system that is not continuous-time state space, an ``order`` outside
        ``1 … n`` or one that would split a complex pair (the message gives the nearest
        possible orders), a non-diagonalisable state matrix, or ``match_dc`` dropping a pole at 0.

    Examples
    --------
    >>> import control
    >>> g = control.ss(np.diag([-1.0, -50.0]), [[1.0], [1.0]], [[1.0, 1.0]], [[0.0]], inputs=["u"], outputs=["y"])
    >>> reduced = modal_projection(g, order=1, match_dc=True)
    >>> reduced.system.input_labels, reduced.system.nstates, round(float(reduced.system.dcgain()), 12)
    (['u'], 1, 1.02)
    """
    system = _check_system(system)
    a, b, c, d = (np.asarray(m, float) for m in (system.A, system.B, system.C, system.D))
    blocks = _modal_blocks(system, a, tol)
    poles = np.concatenate([block[0] for block in blocks])
    b_scale = max(max(float(np.abs(left @ b).max(initial=0.0)) for _, _, left in blocks), np.finfo(float).tiny)
    c_scale = max(max(float(np.abs(c @ vectors).max(initial=0.0)) for _, vectors, _ in blocks), np.finfo(float).tiny)
    modes = []  # (importance, pole, T rows (complex, r x n), V cols (complex, n x r), real?)
    for block_poles, vectors, left in blocks:
        modes += _excited_modes(block_poles, vectors, left, b, c, tol * b_scale, tol * c_scale)
    excited = list(modes)
    if max_frequency_hz is not None:
        limit = float(max_frequency_hz)
        if not np.isfinite(limit) or limit <= 0:
            raise BiodynError("max_frequency_hz", max_frequency_hz, "must be a positive frequency in Hz")
        modes = [m for m in modes if abs(m[1]) / (2 * np.pi) <= limit]
    sizes = {id(m): m[2].shape[0] * (1 if m[4] else 2) for m in modes}
    available = sum(sizes.values())
    if order is not None:
        try:
            wanted = int(order)
        except (TypeError, ValueError):
            raise BiodynError("order", order, "must be a whole number of states") from None
        if wanted != order or not 1 <= wanted <= system.nstates:
            raise BiodynError(
                "order", order, f"must be a whole number from 1 to {system.nstates} (the states of {system.name})"
            )
        if wanted > available:
            raise BiodynError(
                "order",
                order,
                f"only {available} states of {system.name} are excited by its inputs and "
                "seen by its outputs (in the frequency band asked for); ask for at most that",
            )
        chosen, count, possible = [], 0, set()
        for mode in sorted(modes, key=lambda m: -m[0]):
            if count + sizes[id(mode)] <= wanted:
                chosen.append(mode)
                count += sizes[id(mode)]
            possible.add(count)
        if count != wanted:
            nearest = sorted(
                possible | {count + sizes[id(m)] for m in modes if m not in chosen}, key=lambda k: abs(k - wanted)
            )
            raise BiodynError("order", order, f"would split an oscillatory mode (2 states); try {sorted(nearest[:2])}")
        modes = chosen
    if not modes:
        raise BiodynError("system", system.name, "no mode is both excited by the inputs and seen by the outputs")
    modes.sort(key=lambda m: (abs(m[1]), m[1].imag))
    rows, a_blocks, labels, freqs = [], [], [], []
    for k, (_, pole, t_rows, v_cols, real) in enumerate(modes, start=1):
        r = t_rows.shape[0]
        tags = [""] if r == 1 else [chr(ord("a") + j) for j in range(r)]
        b_part, c_part = t_rows @ b, c @ v_cols
        if real:
            t_real, b_real, c_real = t_rows.real, b_part.real, c_part.real
            block = np.eye(r) * pole.real
            names = [f"mode{k}{tag}" for tag in tags]
        else:  # z = p + jq, x ≈ V z + conj(V z): p' = σp − ωq + Re(b)u, q' = ωp + σq + Im(b)u, y = 2Re(CV)p − 2Im(CV)q
            t_real = np.vstack([t_rows.real, t_rows.imag])
            b_real = np.vstack([b_part.real, b_part.imag])
            c_real = np.hstack([2 * c_part.real, -2 * c_part.imag])
            sigma, omega = pole.real, pole.imag
            block = np.block([[sigma * np.eye(r), -omega * np.eye(r)], [omega * np.eye(r), sigma * np.eye(r)]])
            names = [f"mode{k}{tag}_re" for tag in tags] + [f"mode{k}{tag}_im" for tag in tags]
        scale = np.sqrt(max(np.linalg.norm(c_real), 1e-300) / max(np.linalg.norm(b_real), 1e-300))
        rows.append((t_real * scale, b_real * scale, c_real / scale))
        a_blocks.append(block)
        labels += names
        freqs.append(abs(pole) / (2 * np.pi))
    projection = np.vstack([r[0] for r in rows])
    b_r = np.vstack([r[1] for r in rows])
    c_r = np.hstack([r[2] for r in rows])
    a_r = _block_diagonal(a_blocks)
    d_r = d.copy()
    if match_dc:
        d_r = d + _dropped_static_gain(system, a, b, c, poles, [m for m in excited if not any(m is k for k in modes)])
        if np.all(np.abs(poles) > 1e-12 * max(float(np.abs(poles).max()), 1.0)):
            d_r = d + c @ np.linalg.solve(-a, b) - c_r @ np.linalg.solve(-a_r, b_r)  # the same, to round-off
    reduced = control.ss(
        a_r,
        b_r,
        c_r,
        d_r,
        name=f"{system.name} (modal, {len(labels)} states)".replace(".", "_"),
        inputs=list(system.input_labels),
        outputs=list(system.output_labels),
        states=labels,
    )
    return ModalProjection(reduced, projection, np.array(freqs))


def _dropped_static_gain(system, a, b, c, poles, dropped) -> np.ndarray:
    """``Σ −C v λ⁻¹ t B`` over the dropped modes (a pair counts with its conjugate), real.

    Where ``A`` is invertible the caller uses the exact difference of the two static gains
    instead; this sum serves a system with a pole at 0 that is kept (an integrator), and is
    refused only if a dropped mode sits at 0 itself.
    """
    gain = np.zeros((c.shape[0], b.shape[1]))
    scale = max(float(np.abs(poles).max()), 1.0)
    for _, pole, t_rows, v_cols, real in dropped:
        if abs(pole) <= 1e-12 * scale:
            raise BiodynError("match_dc", True, f"{system.name} drops a mode at 0 Hz, which has no static gain")
        term = (c @ v_cols) @ (t_rows @ b) / (-pole)
        gain += term.real if real else 2.0 * term.real
    return gain


def _block_diagonal(blocks: list[np.ndarray]) -> np.ndarray:
    n = sum(block.shape[0] for block in blocks)
    out = np.zeros((n, n))
    i = 0
    for block in blocks:
        k = block.shape[0]
        out[i : i + k, i : i + k] = block
        i += k
    return out


def reduce(
    system,
    order: int | None = None,
    method: str = "modal",
    *,
    max_frequency_hz: float | None = None,
    match_dc: bool = True,
    tol: float = 1e-9,
) -> control.StateSpace:
    """A reduced-order model with the signal names of the full one.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system, e.g. ``body.to_statespace("base", outputs=["a_head", "F_base"])``.
    order : int, optional
        States to keep, 1 … n. Default: modal -- every mode the inputs excite and the
        outputs see (an exact, minimal model of those channels); balanced -- the states whose
        Hankel singular value exceeds ``tol`` times the largest.
    method : {"modal", "balanced"}
        See the module notes.
    max_frequency_hz : float, optional
        Modal only: keep the modes at or below this natural frequency, Hz.
    match_dc : bool
        Keep the full model's gain at 0 Hz (default): the dropped modes' static contribution
        goes into the direct term (residualisation), so a reduced body still weighs its whole
        mass (``F_base/a_base`` at 0 Hz) and its transmissibilities are 1 at 0 Hz; the error
        left is the dropped modes' dynamic part, of order ``f/f_k`` of their static one
        (see :mod:`~biodyn_ctrl.dynamics.time_domain.residualisation`). ``False``: plain
        truncation, which loses their share of the static response.
    tol : float
        Relative threshold for "not excited / not seen" and for the left/right coupling
        (modal), or for the Hankel singular values (balanced, with ``order=None``).

    Returns
    -------
    control.StateSpace
        Same inputs and outputs; states ``mode<k>…`` (modal) or ``balanced_<k>``.

    Raises
    ------
    BiodynError
        For an unknown method, an order outside ``1 … n`` (or splitting an oscillatory pair),
        or a system the method cannot reduce (see :func:`modal_projection`).

    Examples
    --------
    The standing body under symmetric platform motion: its 5 antisymmetric (left/right)
    modes are never excited and its neck mode (194 Hz) hardly at all (participation 1e-14
    of the first mode's), so 12 of its 30 states go.

    >>> from biodyn_ctrl import standing_model
    >>> full = standing_model().to_statespace("base", outputs=["a_head", "F_base"])
    >>> small = reduce(full)
    >>> full.nstates, small.nstates, small.output_labels
    (30, 18, ['a_head', 'F_base'])

    Without the calibrated body's poles above 100 Hz (the real poles of its dashpots, 112 Hz and
    up) it still weighs 68.44 kg (``F_base/a_base`` at 0 Hz); plain truncation would lose their
    static share:

    >>> from biodyn_ctrl import calibrated_model
    >>> body = calibrated_model().to_statespace("base", outputs=["a_head", "F_base"])
    >>> [round(float(m), 2) for m in reduce(body, max_frequency_hz=100.0).dcgain().ravel()]
    [1.0, 68.44]
    >>> round(float(reduce(body, max_frequency_hz=100.0, match_dc=False).dcgain().ravel()[1]), 2)
    61.62
    """
    if method not in REDUCTION_METHODS:
        raise BiodynError("method", method, f"use one of {list(REDUCTION_METHODS)}")
    system = _check_system(system)
    if method == "modal":
        return modal_projection(system, order, max_frequency_hz=max_frequency_hz, match_dc=match_dc, tol=tol).system
    if max_frequency_hz is not None:
        raise BiodynError("max_frequency_hz", max_frequency_hz, "applies to method='modal' only")
    if order is not None:
        if not isinstance(order, (int, np.integer)) or not 1 <= order <= system.nstates:
            raise BiodynError("order", order, f"must be a whole number from 1 to {system.nstates}")
    try:
        if order is None:
            hsv = np.real(np.asarray(control.hsvd(system)))
            order = max(1, int(np.sum(hsv > tol * hsv.max())))
        reduced = control.balred(system, int(order), method="matchdc" if match_dc else "truncate")
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        raise BiodynError("system", system.name, f"balanced truncation failed ({exc}); try method='modal'") from None
    return control.ss(
        reduced.A,
        reduced.B,
        reduced.C,
        reduced.D,
        name=f"{system.name} (balanced, {reduced.nstates} states)".replace(".", "_"),
        inputs=list(system.input_labels),
        outputs=list(system.output_labels),
        states=[f"balanced_{k}" for k in range(1, reduced.nstates + 1)],
    )
