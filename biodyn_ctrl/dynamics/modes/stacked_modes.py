"""Modes of many lumped models at once: batched symmetric eigenproblems and damped poles.

For a stack of ``n`` models with diagonal mass matrices (masses ``m``, shape ``(n, d)``) and
stiffness and damping stacks ``K``, ``C`` (shape ``(n, d, d)``), everything is done in
mass-normalised coordinates ``y = M^{1/2} x``, where ``K̃ = M^{-1/2} K M^{-1/2}`` and
``C̃ = M^{-1/2} C M^{-1/2}`` are symmetric:

* undamped natural frequencies: :func:`numpy.linalg.eigvalsh` of ``K̃`` on the stack, the
  eigenvalues of ``K φ = ω² M φ`` (as :func:`~biodyn_ctrl.body.normal_modes.natural_frequencies`);
* damped poles: the eigenvalues of the state matrix ``[[0, I], [−K̃, −C̃]]`` — similar to
  the one of :func:`~biodyn_ctrl.dynamics.systems.to_statespace` — with
  :func:`numpy.linalg.eig` on the stack, grouped as
  :func:`~biodyn_ctrl.dynamics.modes.modal.damped_modes` groups them;
* for responses, the eigenvectors ``x_k`` (upper half of the state eigenvectors) and
  ``θ_k = x_kᵀ (2 λ_k I + C̃) x_k``, so that ``(s² I + s C̃ + K̃)⁻¹ = Σ_k x_k x_kᵀ / (θ_k (s − λ_k))``
  (the spectral form of a symmetric quadratic eigenproblem; Tisseur & Meerbergen 2001,
  SIAM Review 43(2), eq. 3.8). Each model's decomposition is checked by the identities
  ``Σ x_k x_kᵀ/θ_k = 0`` and ``Σ λ_k x_k x_kᵀ/θ_k = I``; a model that fails them (defective
  or nearly repeated poles) is marked for the direct-solve route.

``blocks`` — orthonormal bases of invariant subspaces (e.g. the symmetric and antisymmetric
motions of a left/right body) — split every eigenproblem into smaller ones; the split is
checked, and refused if the matrices couple the blocks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from biodyn_ctrl.dynamics.modes.modal import (
    _REL_TOL,
    _ZERO_POLE_TOL,
)  # the thresholds of damped_modes, so both group poles alike
from biodyn_ctrl.errors import BiodynError

__all__ = ["ModalBlock", "StackedModes", "stacked_modes", "group_poles"]

_BLOCK_TOL = 1e-10  # coupling between blocks, relative to the matrix, above which a split is refused
_DECOMPOSITION_TOL = 1e-8  # residual of the spectral identities above which a model takes the solve route


@dataclass
class ModalBlock:
    """The eigen-decomposition of one invariant block of every model.

    Attributes
    ----------
    basis : numpy.ndarray
        ``(d, d_b)``, orthonormal columns in mass-normalised coordinates.
    poles : numpy.ndarray
        ``(n, 2 d_b)`` complex, rad/s.
    vectors, theta : numpy.ndarray or None
        ``x_k`` ``(n, d_b, 2 d_b)`` and ``θ_k`` ``(n, 2 d_b)``, when computed.
    ok : numpy.ndarray or None
        ``(n,)`` booleans: the decomposition passes the spectral identities.
    """

    basis: np.ndarray
    poles: np.ndarray
    vectors: np.ndarray | None = None
    theta: np.ndarray | None = None
    ok: np.ndarray | None = None


@dataclass
class StackedModes:
    """Undamped frequencies, damped poles and (for excited blocks) eigenvectors of ``n`` models.

    Attributes
    ----------
    masses : numpy.ndarray
        ``(n, d)`` kg.
    K_tilde, C_tilde : numpy.ndarray
        ``M^{-1/2} K M^{-1/2}`` and ``M^{-1/2} C M^{-1/2}``, ``(n, d, d)``, in 1/s² and 1/s.
    natural_frequencies_hz : numpy.ndarray
        ``(n, d)`` undamped natural frequencies, ascending.
    blocks : list of ModalBlock
    """

    masses: np.ndarray
    K_tilde: np.ndarray
    C_tilde: np.ndarray
    natural_frequencies_hz: np.ndarray
    blocks: list

    @property
    def poles(self) -> np.ndarray:
        """All poles of every model, ``(n, 2d)`` complex rad/s (blocks concatenated)."""
        return np.concatenate([block.poles for block in self.blocks], axis=1)

    def damping(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:func:`group_poles` of :attr:`poles`."""
        return group_poles(self.poles, self.masses.shape[1])


def group_poles(poles: np.ndarray, n_modes: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Oscillatory modes of each row of poles, sorted by natural frequency, as :func:`damped_modes` sorts them.

    Parameters
    ----------
    poles : numpy.ndarray
        ``(n, p)`` complex, rad/s, conjugate pairs included.
    n_modes : int
        Columns of the result (the dofs); rows with fewer oscillatory modes are padded with NaN.

    Returns
    -------
    natural_hz, damping_ratio : numpy.ndarray
        ``(n, n_modes)``: ``|λ|/2π`` (Hz) and ``−Re λ/|λ|`` of the oscillatory modes
        (one pole per complex pair), ascending in natural frequency.
    overdamped : numpy.ndarray
        ``(n,)`` integers: real (over-damped or rigid-body) poles of each row.

    Examples
    --------
    >>> p = np.array([[-1 + 10j, -1 - 10j, -0.5 + 2j, -0.5 - 2j, -3.0 + 0j, -7.0 + 0j]])
    >>> f, z, real = group_poles(p, 3)
    >>> np.round(z, 4).tolist(), real.tolist()
    ([[0.2425, 0.0995, nan]], [2])
    """
    magnitude = np.abs(poles)
    scale = np.maximum(magnitude.max(axis=1, initial=0.0), 1.0)[:, None]
    is_zero = magnitude <= _ZERO_POLE_TOL * scale
    is_real = is_zero | (np.abs(poles.imag) <= _REL_TOL * magnitude)
    oscillatory = ~is_real & (poles.imag > 0)
    key = np.where(oscillatory, magnitude, np.inf)
    order = np.argsort(key, axis=1, kind="stable")[:, :n_modes]
    chosen = np.take_along_axis(poles, order, axis=1)
    valid = np.take_along_axis(oscillatory, order, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        natural = np.where(valid, np.abs(chosen) / (2 * np.pi), np.nan)
        ratio = np.where(valid, -chosen.real / np.abs(chosen), np.nan)
    if natural.shape[1] < n_modes:
        pad = np.full((poles.shape[0], n_modes - natural.shape[1]), np.nan)
        natural, ratio = np.hstack([natural, pad]), np.hstack([ratio, pad])
    return natural, ratio, is_real.sum(axis=1)


def _check_stack(masses, K, C) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = np.asarray(masses, dtype=float)
    K = np.asarray(K, dtype=float)
    C = np.asarray(C, dtype=float)
    if m.ndim != 2 or K.shape != m.shape + (m.shape[1],) or C.shape != K.shape:
        raise BiodynError("stack", (m.shape, K.shape, C.shape), "masses must be (n, d) and K, C (n, d, d)")
    if not np.all(np.isfinite(m)) or np.any(m <= 0):
        raise BiodynError("masses", "stack", "must be positive and finite, in kg")
    if not (np.all(np.isfinite(K)) and np.all(np.isfinite(C))):
        raise BiodynError("K, C", "stack", "must be finite")
    return m, K, C


def _blocks(basis_list, d: int) -> list[np.ndarray]:
    if basis_list is None:
        return [np.eye(d)]
    bases = [np.asarray(b, dtype=float) for b in basis_list if np.asarray(b).shape[1] > 0]
    full = np.hstack(bases)
    if full.shape != (d, d) or not np.allclose(full.T @ full, np.eye(d), atol=1e-12):
        raise BiodynError(
            "blocks", [b.shape for b in bases], f"must be orthonormal bases that together span all {d} dofs"
        )
    return bases


def stacked_modes(masses, K, C, *, blocks=None, vectors=None) -> StackedModes:
    """Natural frequencies, damped poles and eigenvectors of a stack of models.

    Parameters
    ----------
    masses : array_like
        ``(n, d)`` masses in kg (the diagonals of the mass matrices).
    K, C : array_like
        ``(n, d, d)`` stiffness (N/m) and damping (N·s/m) matrices.
    blocks : list of array_like, optional
        Orthonormal bases ``(d, d_b)`` of invariant subspaces, together spanning all dofs
        (see :func:`biodyn_ctrl.body.stacks.standing_stacks.checked_mirror_bases`). Default: one block.
        The basis acts on mass-normalised coordinates, so paired dofs must have equal masses.
    vectors : list of bool, optional
        For each block, whether to compute eigenvectors (for responses). Default: all.

    Returns
    -------
    StackedModes

    Raises
    ------
    BiodynError
        For wrong shapes, non-positive masses, or blocks that the matrices couple.

    Examples
    --------
    Two uncoupled oscillators (1 kg on 100 N/m, ζ = 0.1) in one stack:

    >>> m = np.array([[1.0]]); k = np.array([[[100.0]]]); c = np.array([[[2.0]]])
    >>> modes = stacked_modes(m, k, c)
    >>> bool(np.isclose(modes.natural_frequencies_hz[0, 0] * 2 * np.pi, 10.0))
    True
    >>> round(float(modes.damping()[1][0, 0]), 12)
    0.1
    """
    m, K, C = _check_stack(masses, K, C)
    n, d = m.shape
    root = np.sqrt(m)
    scale = 1.0 / (root[:, :, None] * root[:, None, :])
    Kt = K * scale
    Ct = C * scale
    bases = _blocks(blocks, d)
    wanted = [True] * len(bases) if vectors is None else list(vectors)
    size = np.abs(Kt).max(axis=(1, 2)) + np.abs(Ct).max(axis=(1, 2))
    frequencies = []
    result = []
    for index, basis in enumerate(bases):
        Kb = basis.T @ Kt @ basis
        Cb = basis.T @ Ct @ basis
        if len(bases) > 1:
            rest = np.hstack([b for j, b in enumerate(bases) if j != index])
            coupling = np.abs(basis.T @ (Kt + Ct) @ rest).max(axis=(1, 2))
            if np.any(coupling > _BLOCK_TOL * size):
                raise BiodynError(
                    "blocks",
                    f"coupling {coupling.max():.3g}",
                    "the matrices couple the blocks; the split does not hold",
                )
        eig = np.linalg.eigvalsh(Kb)
        top = np.maximum(np.abs(eig).max(axis=1, keepdims=True), 1.0)
        frequencies.append(np.sqrt(np.where(np.abs(eig) <= _REL_TOL * top, 0.0, np.maximum(eig, 0.0))) / (2 * np.pi))
        db = basis.shape[1]
        A = np.zeros((n, 2 * db, 2 * db))
        A[:, :db, db:] = np.eye(db)
        A[:, db:, :db] = -Kb
        A[:, db:, db:] = -Cb
        if index < len(wanted) and wanted[index]:
            poles, states = np.linalg.eig(A)
            x = states[:, :db, :]
            theta = 2.0 * poles * (x * x).sum(axis=1) + (x * (Cb @ x)).sum(axis=1)
            with np.errstate(divide="ignore", invalid="ignore"):
                weights = 1.0 / theta
                xt = x.transpose(0, 2, 1)
                zero = (x * weights[:, None, :]) @ xt
                unit = (x * (weights * poles)[:, None, :]) @ xt - np.eye(db)
                residual = np.maximum(np.abs(zero).max(axis=(1, 2)), np.abs(unit).max(axis=(1, 2)))
            ok = np.isfinite(residual) & (residual < _DECOMPOSITION_TOL)
            result.append(ModalBlock(basis, poles, x, theta, ok))
        else:
            result.append(ModalBlock(basis, np.linalg.eigvals(A)))
    natural = np.sort(np.concatenate(frequencies, axis=1), axis=1)
    return StackedModes(m, Kt, Ct, natural, result)
