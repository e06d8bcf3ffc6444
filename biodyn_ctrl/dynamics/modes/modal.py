"""Damped modes of a lumped model or of any state space: the poles of the state matrix, grouped.

* Damped modes are the poles ``λ`` of the state matrix of
  :func:`biodyn_ctrl.dynamics.systems.to_statespace`: a complex pair ``λ, λ̄`` is one
  oscillatory mode with natural frequency ``|λ|/2π``, damped frequency
  ``Im λ/2π`` (Hz) and damping ratio ``ζ = −Re λ/|λ|`` (as :func:`control.damp`);
  each real pole is reported on its own as over-damped (``ζ = 1``, no damped
  frequency); a pole at 0 is a rigid-body pole with ζ undefined (NaN).

Undamped normal modes and effective modal masses are mechanics of the network alone, in
:mod:`biodyn_ctrl.body.normal_modes`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.body.mirror import block_eig
from biodyn_ctrl.body.normal_modes import REL_TOL as _REL_TOL
from biodyn_ctrl.body.normal_modes import rigid_body_count

__all__ = ["DampedModes", "damped_modes", "state_poles"]

# A rigid-body mode is a defective double pole at 0 of the state matrix; round-off
# moves such poles by about sqrt(eps)·|A|, hence the looser tolerance for them.
_ZERO_POLE_TOL = 1e-6


@dataclass(frozen=True)
class DampedModes:
    """Poles of the state matrix grouped into damped modes.

    Attributes
    ----------
    poles : numpy.ndarray
        One representative pole per mode in rad/s (the one with ``Im λ > 0`` for a
        pair), sorted by natural frequency.
    kinds : tuple of str
        ``"oscillatory"`` (complex pair), ``"overdamped"`` (real pole) or
        ``"rigid-body"`` (pole at 0).
    """

    poles: np.ndarray
    kinds: tuple

    @property
    def natural_frequencies_hz(self) -> np.ndarray:
        """``|λ|/2π`` in Hz."""
        return np.abs(self.poles) / (2 * np.pi)

    @property
    def damped_frequencies_hz(self) -> np.ndarray:
        """``Im λ/2π`` in Hz (0 for a real pole)."""
        return np.abs(self.poles.imag) / (2 * np.pi)

    @property
    def damping_ratios(self) -> np.ndarray:
        """``−Re λ/|λ|`` (dimensionless; 1 for a real stable pole, NaN at λ = 0)."""
        magnitude = np.abs(self.poles)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(magnitude > 0, -self.poles.real / np.where(magnitude > 0, magnitude, 1.0), np.nan)

    def table(self) -> pd.DataFrame:
        """One row per damped mode, with units in the column names.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
        >>> row = damped_modes(osc).table().iloc[0]
        >>> row["kind"], round(float(row["damping ratio"]), 12)
        ('oscillatory', 0.1)
        """
        return pd.DataFrame(
            {
                "mode": np.arange(1, len(self.poles) + 1),
                "kind": list(self.kinds),
                "natural frequency (Hz)": self.natural_frequencies_hz,
                "damped frequency (Hz)": self.damped_frequencies_hz,
                "damping ratio": self.damping_ratios,
                "pole real (rad/s)": self.poles.real,
                "pole imag (rad/s)": np.abs(self.poles.imag),
            }
        )


def state_poles(system, *, vectors: bool = False):
    """Eigenvalues (and eigenvectors) of a state matrix, by mirror blocks where its state names have one.

    The poles of a left/right symmetric system are those of its symmetric and antisymmetric
    states found separately (:func:`.mirror.block_eig`), so that a symmetric and an
    antisymmetric mode of nearly one frequency are never mixed.

    Parameters
    ----------
    system : control.StateSpace
        Any state space, time in s.
    vectors : bool
        Also return the right eigenvectors (columns, full state coordinates).

    Returns
    -------
    numpy.ndarray or tuple of numpy.ndarray
        The poles in rad/s, complex ``(n,)``; with ``vectors``, ``(poles, vectors)``.

    Examples
    --------
    >>> import control
    >>> state_poles(control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]])).tolist()
    [(-2+0j)]
    """
    a_matrix = np.asarray(system.A, dtype=float)
    if a_matrix.size == 0:
        return (np.zeros(0, complex), np.zeros((0, 0), complex)) if vectors else np.zeros(0, complex)
    names = getattr(system, "state_labels", [f"state{k}" for k in range(a_matrix.shape[0])])
    if vectors:
        poles, columns, _ = block_eig(a_matrix, names, vectors=True)
        return poles, columns
    return block_eig(a_matrix, names)[0]


def damped_modes(model_or_system) -> DampedModes:
    """Damped modes from the poles of the state matrix.

    Parameters
    ----------
    model_or_system : LumpedModel or control.StateSpace
        A model (its force-excitation state space is used; the poles do not depend
        on the excitation) or any state-space system, time in s.

    Returns
    -------
    DampedModes
        One entry per complex-conjugate pair (oscillatory) and per real pole
        (over-damped, or rigid-body at 0), sorted by natural frequency; the pole
        values agree with :func:`control.damp`.

    Examples
    --------
    1 kg on 100 N/m with 2 N·s/m: ``ω_n = 10`` rad/s, ``ζ = 0.1``:

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    >>> modes = damped_modes(osc)
    >>> bool(np.isclose(modes.natural_frequencies_hz[0] * 2 * np.pi, 10.0)), modes.kinds
    (True, ('oscillatory',))
    """
    rigid = None
    from biodyn_ctrl.dynamics.systems import as_system, to_statespace  # python-control only when needed

    if is_model(model_or_system):  # the poles do not depend on the excitation; force needs no ground
        system = to_statespace(model_or_system, "force")
        rigid = rigid_body_count(model_or_system)
    else:
        system = as_system(model_or_system)
    poles = state_poles(system)
    if rigid is not None:  # each rigid-body mode is a double pole at 0: the 2·rigid smallest, exactly
        is_zero = np.argsort(np.argsort(np.abs(poles), kind="stable"), kind="stable") < 2 * rigid
    else:  # a general system: a zero pole is at the round-off of the largest (see _ZERO_POLE_TOL)
        scale = max(float(np.abs(poles).max(initial=0.0)), 1.0)
        is_zero = np.abs(poles) <= _ZERO_POLE_TOL * scale
    is_real = is_zero | (np.abs(poles.imag) <= _REL_TOL * np.abs(poles))
    keep = is_real | (poles.imag > 0)  # one pole per conjugate pair
    poles = np.where(is_real, poles.real + 0j, poles)
    poles = np.where(is_zero, 0j, poles)[keep]
    kinds = np.where(is_zero[keep], "rigid-body", np.where(is_real[keep], "overdamped", "oscillatory"))
    order = np.lexsort((-poles.real, np.abs(poles)))
    return DampedModes(poles=poles[order], kinds=tuple(str(k) for k in kinds[order]))
