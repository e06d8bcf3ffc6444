"""Undamped normal modes of a lumped network and its effective modal masses: mechanics, no control systems.

* Undamped modes solve the symmetric generalised eigenproblem ``K φ = ω² M φ``
  (:func:`scipy.linalg.eigh`), the counterpart of the thesis's generalised Jacobi
  method (Table 7.1). Shapes are mass-normalised, ``Φᵀ M Φ = I``; a rigid-body
  mode (``K`` singular, no element to ground) is reported as 0 Hz.
* Effective modal mass for base excitation: ``Γ_r = φ_rᵀ M 1`` (kg^0.5 with
  mass-normalised shapes) and ``m_eff,r = Γ_r²`` (kg); the effective masses sum to
  the total mass. A mode the platform cannot excite (e.g. the left/right antisymmetric
  modes of the mirror-symmetric body) has ``Γ_r = 0`` in exact arithmetic, but round-off in
  its shape leaves ``Γ_r²`` of order ``(ε κ)² M`` (ε the machine epsilon, κ the shape's
  sensitivity, large between close modes), e.g. 1.6e-25 kg; :meth:`NormalModes.table` shows
  every effective mass below :data:`ROUND_OFF_MASS_FRACTION` of the total mass as 0 (with
  its participation): 1e-12 of a 68 kg body is 68 ng, far below anything measurable and far
  above round-off (κ up to ~10⁴).

A left/right mirror-symmetric body is decomposed by its symmetric and antisymmetric blocks
(:mod:`biodyn_ctrl.body.mirror`), so every shape is exactly one or the other. Damped modes
(the poles of the state space) are in :mod:`biodyn_ctrl.dynamics.modes.modal`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg

from biodyn_ctrl.body.elements import check_model
from biodyn_ctrl.body.mirror import mirror_blocks, reference_entries

if TYPE_CHECKING:  # pandas is imported by the tables only: building a model needs none of it
    import pandas as pd

__all__ = [
    "ROUND_OFF_MASS_FRACTION",
    "NormalModes",
    "natural_frequencies",
    "normal_modes",
    "effective_modal_mass",
    "rigid_body_count",
]

#: Effective masses below this fraction of the total mass are round-off and tabulated as 0 (see above).
ROUND_OFF_MASS_FRACTION = 1e-12

REL_TOL = 1e-9  # relative size below which an eigenvalue or imaginary part counts as zero
_REPEATED_TOL = 1e-6  # relative spacing below which two eigenvalues count as one repeated one


@dataclass(frozen=True)
class NormalModes:
    """Undamped normal modes of a lumped model.

    Attributes
    ----------
    dofs : tuple of str
        Degree-of-freedom names (rows of :attr:`shapes`).
    frequencies_hz : numpy.ndarray
        Natural frequencies in Hz, ascending, shape ``(n,)``.
    shapes : numpy.ndarray
        Mass-normalised mode shapes as columns, ``Φᵀ M Φ = I``, in kg^-0.5, shape
        ``(n, n)``; each column's largest component is positive.
    participation : numpy.ndarray
        Base-excitation participation factors ``Γ_r = φ_rᵀ M 1`` in kg^0.5.
    effective_mass : numpy.ndarray
        Effective modal masses ``Γ_r²`` in kg; they sum to the total mass.
    """

    dofs: tuple
    frequencies_hz: np.ndarray
    shapes: np.ndarray
    participation: np.ndarray
    effective_mass: np.ndarray

    def table(self) -> pd.DataFrame:
        """One row per mode: frequency (Hz), participation, effective mass (kg, %, cumulative %).

        An effective mass below :data:`ROUND_OFF_MASS_FRACTION` (1e-12) of the total mass is
        round-off of a mode the platform does not excite, and is shown as 0, with its
        participation (:attr:`effective_mass` keeps the values computed).

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> osc = LumpedModel({"m": 4.0}, [("m", "ground", 400.0)])
        >>> normal_modes(osc).table()["effective mass (kg)"].tolist()
        [4.0]

        The antisymmetric modes of two equal masses on equal springs carry no mass:

        >>> pair = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "ground", 100.0), ("b", "ground", 100.0), ("a", "b", 30.0)])
        >>> table = normal_modes(pair).table()
        >>> table["effective mass (kg)"].round(12).tolist(), table["participation (kg^0.5)"].abs().round(6).tolist()
        ([2.0, 0.0], [1.414214, 0.0])
        """
        import pandas as pd

        total = float(self.effective_mass.sum())
        round_off = self.effective_mass < ROUND_OFF_MASS_FRACTION * total
        mass = np.where(round_off, 0.0, self.effective_mass)
        percent = 100.0 * mass / total
        return pd.DataFrame(
            {
                "mode": np.arange(1, len(self.frequencies_hz) + 1),
                "frequency (Hz)": self.frequencies_hz,
                "participation (kg^0.5)": np.where(round_off, 0.0, self.participation),
                "effective mass (kg)": mass,
                "effective mass (%)": percent,
                "cumulative mass (%)": np.cumsum(percent),
            }
        )

    def shapes_table(self) -> pd.DataFrame:
        """Mode shapes (kg^-0.5): rows are dofs, columns ``"mode 1 (f Hz)"`` …

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> osc = LumpedModel({"m": 4.0}, [("m", "ground", 400.0)])
        >>> normal_modes(osc).shapes_table().to_dict()
        {'mode 1 (1.592 Hz)': {'m': 0.5}}
        """
        import pandas as pd

        columns = [f"mode {r + 1} ({f:.3f} Hz)" for r, f in enumerate(self.frequencies_hz)]
        return pd.DataFrame(self.shapes, index=pd.Index(self.dofs, name="dof"), columns=columns)


def rigid_body_count(model) -> int:
    """How many rigid-body (zero-stiffness) modes a model has, from its structure alone.

    ``K = Σ k_e b_e b_eᵀ`` with every ``k_e > 0``, so ``K φ = 0`` exactly when ``φ`` is equal
    across every spring and zero at every mass with a spring to ground: one rigid-body
    mode per group of masses joined by springs that has no spring to ground. Counting
    them needs no tolerance, so a real but very soft mode (a 0.16 Hz mode nine decades
    below the stiffest) is never mistaken for one.

    Parameters
    ----------
    model : LumpedModel
        Masses (kg) and springs (N/m); dampers do not count (they carry no static load).

    Returns
    -------
    int

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> rigid_body_count(LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)]))
    1
    >>> rigid_body_count(LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0), ("b", "ground", 1e-3)]))
    0
    """
    import scipy.sparse.csgraph

    stiffness = np.asarray(model.K)
    coupled = (stiffness != 0.0) & ~np.eye(len(stiffness), dtype=bool)
    count, label = scipy.sparse.csgraph.connected_components(coupled, directed=False)
    grounded = np.zeros(count, dtype=bool)
    grounded[label[np.asarray(model.ground_stiffness()) > 0.0]] = True
    return int(np.count_nonzero(~grounded))


def _eig(model) -> tuple[np.ndarray, np.ndarray]:
    check_model(model)
    # A left/right symmetric body: symmetric and antisymmetric shapes from separate problems
    # (exactly one or the other, whatever the LAPACK build or the dof order; see .mirror).
    values, columns = [], []
    for basis in mirror_blocks([model.K, model.M], model.dofs):
        w, v = scipy.linalg.eigh(basis.T @ model.K @ basis, basis.T @ model.M @ basis)
        values.append(w)
        columns.append(basis @ v)
    order = np.argsort(np.concatenate(values), kind="stable")
    eigenvalues, shapes = np.concatenate(values)[order], np.hstack(columns)[:, order]
    # K is positive semi-definite (checked by LumpedModel): its rigid-body modes, counted from
    # the structure, are the smallest eigenvalues and exactly zero; every other one is kept
    # however small (a negative value there is round-off below resolution and reads as 0).
    rigid = rigid_body_count(model)
    eigenvalues = np.where(np.arange(len(eigenvalues)) < rigid, 0.0, np.maximum(eigenvalues, 0.0))
    return eigenvalues, shapes


def _align_repeated(eigenvalues: np.ndarray, shapes: np.ndarray, load: np.ndarray) -> np.ndarray:
    """Within each group of repeated eigenvalues, rotate the (arbitrary) basis so that
    only its first shape takes part in base excitation.

    A left/right symmetric body has double modes; eigh returns any orthonormal basis of
    each eigenspace, and the split of effective mass between its shapes would be
    arbitrary. An orthogonal rotation keeps ``Φᵀ M Φ = I`` and ``Φᵀ K Φ`` diagonal.
    """
    scale = max(float(np.abs(eigenvalues).max()), 1.0)
    start = 0
    n = len(eigenvalues)
    while start < n:
        stop = start + 1
        while stop < n and eigenvalues[stop] - eigenvalues[start] <= _REPEATED_TOL * max(
            abs(eigenvalues[start]), scale * REL_TOL
        ):
            stop += 1
        if stop - start > 1:
            block = shapes[:, start:stop]
            gamma = block.T @ load
            if np.linalg.norm(gamma) > 0:
                # Householder reflection Q (orthogonal, symmetric) with Q e1 = gamma/|gamma|.
                u = gamma / np.linalg.norm(gamma)
                e1 = np.zeros_like(u)
                e1[0] = 1.0
                w = u - e1
                q = np.eye(len(u)) if np.linalg.norm(w) == 0 else np.eye(len(u)) - 2 * np.outer(w, w) / (w @ w)
                shapes = shapes.copy()
                shapes[:, start:stop] = block @ q
        start = stop
    return shapes


def natural_frequencies(model) -> np.ndarray:
    """Undamped natural frequencies in Hz, ascending, from ``eigh(K, M)``.

    Parameters
    ----------
    model : LumpedModel
        Masses (kg) and springs (N/m); damping is ignored.

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``, in Hz; a rigid-body mode is exactly 0.

    Examples
    --------
    Two 1 kg masses on 100 N/m springs in a chain from the ground have
    ``ω² = (3 ∓ √5)/2 · 100`` (rad/s)²:

    >>> from biodyn_ctrl import LumpedModel
    >>> chain = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "ground", 100.0), ("a", "b", 100.0)])
    >>> expected = np.sqrt(np.array([3 - 5**0.5, 3 + 5**0.5]) / 2 * 100) / (2 * np.pi)
    >>> bool(np.allclose(natural_frequencies(chain), expected))
    True
    """
    eigenvalues, _ = _eig(model)
    return np.sqrt(eigenvalues) / (2 * np.pi)


def normal_modes(model) -> NormalModes:
    """Undamped, mass-normalised normal modes with base-excitation modal masses.

    Parameters
    ----------
    model : LumpedModel
        Masses (kg) and springs (N/m).

    Returns
    -------
    NormalModes
        Frequencies (Hz), shapes (``Φᵀ M Φ = I``), participation factors
        (kg^0.5) and effective masses (kg).

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> chain = LumpedModel({"a": 2.0, "b": 1.0}, [("a", "ground", 300.0), ("a", "b", 100.0)])
    >>> modes = normal_modes(chain)
    >>> bool(np.allclose(modes.shapes.T @ chain.M @ modes.shapes, np.eye(2)))
    True
    >>> round(float(modes.effective_mass.sum()), 12)
    3.0
    """
    eigenvalues, shapes = _eig(model)
    ones = model.M @ np.ones(model.n)
    shapes = _align_repeated(eigenvalues, shapes, ones)
    # Deterministic sign: the largest-magnitude component of each shape is positive (of two equal
    # ones, as the two sides of an antisymmetric shape, the right side's, whatever the dof order).
    largest = shapes[reference_entries(shapes, model.dofs), np.arange(shapes.shape[1])]
    shapes = shapes * np.where(largest < 0, -1.0, 1.0)
    participation = shapes.T @ ones
    return NormalModes(
        dofs=tuple(model.dofs),
        frequencies_hz=np.sqrt(eigenvalues) / (2 * np.pi),
        shapes=shapes,
        participation=participation,
        effective_mass=participation**2,
    )


def effective_modal_mass(model) -> pd.DataFrame:
    """Effective modal masses for base excitation, one row per undamped mode.

    Parameters
    ----------
    model : LumpedModel
        Masses (kg) and springs (N/m).

    Returns
    -------
    pandas.DataFrame
        Columns ``mode``, ``frequency (Hz)``, ``participation (kg^0.5)``,
        ``effective mass (kg)``, ``effective mass (%)``, ``cumulative mass (%)``.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> chain = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "ground", 100.0), ("a", "b", 100.0)])
    >>> round(float(effective_modal_mass(chain)["cumulative mass (%)"].iloc[-1]), 9)
    100.0
    """
    return normal_modes(model).table()
