"""Frequency response of state-space systems, evaluated so that it keeps its digits.

``C (jωI − A)⁻¹ B + D`` computed naively on the physical realisation of a lumped
model (displacements in m, velocities in m/s) loses digits wherever the response
is small compared with the states, e.g. across a long chain of masses above its
modes. :func:`ss_response` first scales time by the geometric mean ω0 of the mode
frequencies and balances the states (:func:`scipy.linalg.matrix_balance`), then
does one batched LU solve for all frequencies. Frequencies are in rad/s here; the user's
side, in Hz, is :func:`biodyn_ctrl.frequency_response` and :func:`biodyn_ctrl.frequency_grid`.

Where a response is far smaller than the terms that make it, double precision cannot
hold it: the absolute acceleration of the head on a platform shaking at 300 Hz is the
difference of two nearly equal numbers (the platform's motion and the head's motion
relative to it) and comes out as round-off near 1e-18. ``ss_response(...,
error_bound=True)`` returns, beside each value, a bound on its rounding error: that of the
sum ``C x + D``, ``(n + 1) ε (|C| |x| + |D|)``, plus the first-order effect of the solve's
backward error, ``n ε |y|ᵀ |P| |x|`` with ``P = jωI − A`` and ``yᵀ = C P⁻¹`` (Higham,
*Accuracy and Stability of Numerical Algorithms*, 2nd ed. 2002, §3.1 and §7.2). Checked
against an exact-to-round-off solution of the standing body (a tree of springs, solved by
eliminating its leaves), the true error stays below 1/20 of this bound. :func:`resolved`
says where a value's bound is at most :data:`RESOLVED_RTOL` (1e-3) of it: data, not round-off.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg

from biodyn_ctrl.validation import WHOLE_BODY_BAND_HZ

if TYPE_CHECKING:  # the systems come built; this module needs only their matrices
    import control

__all__ = [
    "WHOLE_BODY_BAND_HZ",
    "RESOLVED_RTOL",
    "PEAK_RTOL",
    "mode_band_rad_s",
    "refine_at_poles",
    "scaled_realisation",
    "scaled_response",
    "ss_response",
    "relative_error",
    "resolved",
]

#: Largest rounding-error bound, relative to the value, of a value :func:`resolved` accepts.
RESOLVED_RTOL = 1e-3

#: Without an error bound, values below this fraction of their channel's peak count as
#: round-off (an evaluation in double precision keeps about 12 digits of the peak).
PEAK_RTOL = 1e-12


def mode_band_rad_s(A: np.ndarray) -> tuple[float, float]:
    """Smallest and largest non-zero eigenvalue magnitude of a state matrix.

    Parameters
    ----------
    A : array_like
        State matrix, ``n × n`` (1/s).

    Returns
    -------
    tuple of float
        ``(lowest, highest)`` in rad/s; ``(1, 1)`` when every eigenvalue is 0.

    Examples
    --------
    >>> mode_band_rad_s(np.array([[0.0, 1.0], [-400.0, 0.0]]))
    (20.0, 20.0)
    """
    magnitudes = np.abs(np.linalg.eigvals(A)) if A.size else np.array([])
    magnitudes = magnitudes[magnitudes > 1e-12 * max(magnitudes.max(initial=0.0), 1.0)]
    if magnitudes.size == 0:
        return 1.0, 1.0
    return float(magnitudes.min()), float(magnitudes.max())


def refine_at_poles(
    A: np.ndarray, grid_hz: np.ndarray, *, points_per_peak: int = 41, widths: float = 10.0
) -> np.ndarray:
    """A frequency grid with dense points added around the lightly damped poles of ``A``.

    A mode with damping ratio ζ has a half-power band of about ``2 ζ f_n``; where that band is
    narrower than ten local grid steps, ``points_per_peak`` points are added over
    ``f_n ± widths·ζ·f_n`` (never narrower than one local step), so that a plot or a
    table on the grid shows the true height of the peak.

    Parameters
    ----------
    A : array_like
        State matrix (1/s); its complex eigenvalues are the oscillatory poles.
    grid_hz : array_like
        Positive, strictly increasing frequencies in Hz.
    points_per_peak : int
        Points added around each light mode.
    widths : float
        Half-width of each added window in units of ``ζ f_n``.

    Returns
    -------
    numpy.ndarray
        The union, strictly increasing, within the span of ``grid_hz`` (Hz).

    Examples
    --------
    A 1 Hz mode with ζ = 0.001 is not resolved by 50 log-spaced points from 0.1 to 10 Hz:

    >>> w = 2 * np.pi
    >>> A = np.array([[0.0, 1.0], [-w * w, -2 * 0.001 * w]])
    >>> grid = refine_at_poles(A, np.logspace(-1, 1, 50))
    >>> bool(np.min(np.abs(grid - np.sqrt(1 - 2 * 0.001**2))) < 1e-4)
    True
    """
    grid = np.asarray(grid_hz, dtype=float)
    poles = np.linalg.eigvals(np.asarray(A, dtype=float)) if np.size(A) else np.array([])
    poles = poles[poles.imag > 0]
    fn = np.abs(poles) / (2 * np.pi)
    zeta = -poles.real / np.abs(poles)
    if grid.size < 2 or fn.size == 0:
        return grid
    step = np.interp(fn, grid[1:], np.diff(grid))  # local spacing at each mode
    light = (fn > grid[0]) & (fn < grid[-1]) & (2 * zeta * fn < 10 * step)
    half = np.maximum(widths * zeta[light] * fn[light], step[light])
    offsets = np.linspace(-1.0, 1.0, points_per_peak)
    added = (fn[light, None] + half[:, None] * offsets[None, :]).ravel()
    merged = np.unique(np.concatenate([grid, added]))
    return merged[(merged >= grid[0]) & (merged <= grid[-1])]


def scaled_realisation(system: control.StateSpace) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float]:
    """The system with time scaled by ω0 and states balanced.

    ``H(s) = Cs (s/ω0 I − As)⁻¹ Bs + D``. ω0 is the geometric mean of the lowest and
    highest mode frequency, so the eigenvalues of ``As`` are of order 1, and the
    diagonal similarity from :func:`scipy.linalg.matrix_balance` evens out the rows
    and columns of ``As`` (displacements in m and velocities in m/s differ by the
    mode frequencies).

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system, ``s`` in rad/s.

    Returns
    -------
    tuple
        ``(As, Bs, Cs, D, omega0)``: dimensionless matrices and ω0 in rad/s.

    Examples
    --------
    >>> import control
    >>> sys = control.ss([[0.0, 1.0], [-400.0, -2.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> As, Bs, Cs, D, omega0 = scaled_realisation(sys)
    >>> round(omega0, 9), bool(np.allclose(np.abs(np.linalg.eigvals(As)), 1.0))
    (20.0, True)
    """
    A, B, C, D = (np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))
    lo, hi = mode_band_rad_s(A)
    omega0 = math.sqrt(lo * hi)
    As, Bs = A / omega0, B / omega0
    if A.shape[0]:
        _, (scale, _) = scipy.linalg.matrix_balance(As, permute=False, separate=True)
        As = As * scale[None, :] / scale[:, None]
        Bs, C = Bs / scale[:, None], C * scale[None, :]
    return As, Bs, C, D, omega0


def ss_response(system: control.StateSpace, omega, *, error_bound: bool = False):
    """Frequency response ``C (jωI − A)⁻¹ B + D`` of a continuous-time system, batched.

    It is evaluated on the time-scaled, balanced realisation (:func:`scaled_realisation`):
    on the physical realisation, a channel across a long chain of masses loses all
    its digits at high frequency (a 15-mass chain's end-to-end acceleration per
    force came out wrong by a factor 2 there), on this one it keeps about 12.

    Parameters
    ----------
    system : control.StateSpace
        The system (``s`` in rad/s).
    omega : array_like
        Angular frequencies in rad/s, shape ``(k,)``.
    error_bound : bool
        Also return the bound on the rounding error of each value (see the module's
        introduction): ``(n + 1) ε (|C| |x| + |D|) + n ε |y|ᵀ |P| |x|`` on the scaled
        realisation, ``x = P⁻¹ B``, ``yᵀ = C P⁻¹``, ``P = jω/ω0 I − As``, ``n`` states. It
        costs a second batched solve (with the outputs as right-hand sides).

    Returns
    -------
    numpy.ndarray or tuple of numpy.ndarray
        Complex, shape ``(noutputs, ninputs, k)``; with ``error_bound``, also the real,
        non-negative bounds of the same shape (in the response's units).

    Examples
    --------
    >>> import control
    >>> sys = control.ss([[-2.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> complex(np.round(ss_response(sys, [2.0])[0, 0, 0], 12))
    (0.25-0.25j)
    >>> h, bound = ss_response(sys, [2.0], error_bound=True)
    >>> bool(0 < bound[0, 0, 0] < 1e-15)
    True
    """
    As, Bs, Cs, D, omega0 = scaled_realisation(system)
    omega = np.asarray(omega, dtype=float).ravel()
    if not error_bound:
        return np.moveaxis(scaled_response((As, Bs, Cs, D), omega / omega0), 0, -1)
    eps = np.finfo(float).eps
    if As.shape[0] == 0:
        h = np.repeat(D[:, :, None].astype(complex), omega.size, axis=2)
        return h, eps * np.abs(h)
    pencil = 1j * (omega / omega0)[:, None, None] * np.eye(As.shape[0]) - As
    X = np.linalg.solve(pencil, np.broadcast_to(Bs, (omega.size,) + Bs.shape))
    Y = np.linalg.solve(np.swapaxes(pencil, 1, 2), np.broadcast_to(Cs.T, (omega.size,) + Cs.T.shape))
    n = As.shape[0]
    solve = np.swapaxes(np.abs(Y), 1, 2) @ (np.abs(pencil) @ np.abs(X))
    bound = (n + 1) * eps * (np.abs(Cs) @ np.abs(X) + np.abs(D)) + n * eps * solve
    return np.moveaxis(Cs @ X + D, 0, -1), np.moveaxis(bound, 0, -1)


def scaled_response(realisation, nu) -> np.ndarray:
    """``Cs (jν I − As)⁻¹ Bs + D`` of a scaled realisation, one batched LU solve.

    Parameters
    ----------
    realisation : tuple
        ``(As, Bs, Cs, D)`` from :func:`scaled_realisation`.
    nu : array_like
        Dimensionless frequencies ``ω/ω0``, shape ``(k,)``.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(k, noutputs, ninputs)``.

    Examples
    --------
    >>> lag = (np.array([[-1.0]]), np.array([[1.0]]), np.array([[1.0]]), np.array([[0.0]]))
    >>> complex(scaled_response(lag, [1.0])[0, 0, 0])
    (0.5-0.5j)
    """
    As, Bs, Cs, D = realisation
    nu = np.asarray(nu, dtype=float).ravel()
    if As.shape[0] == 0:
        return np.repeat(D[None, :, :].astype(complex), nu.size, axis=0)
    pencil = 1j * nu[:, None, None] * np.eye(As.shape[0]) - As
    X = np.linalg.solve(pencil, np.broadcast_to(Bs, (nu.size,) + Bs.shape))
    return Cs @ X + D


def resolved(values, bound=None, *, axis: int = -1) -> np.ndarray:
    """Where a response is data and not round-off.

    With a rounding-error ``bound`` (from :func:`ss_response`), a value is resolved when
    its bound is at most :data:`RESOLVED_RTOL` (1e-3) of it. Without one, when it is at
    least :data:`PEAK_RTOL` (1e-12) of its channel's largest value along ``axis`` (the
    digits an evaluation in double precision keeps). Exact zeros are never resolved.

    Parameters
    ----------
    values : array_like
        Complex or real response values (any unit).
    bound : array_like, optional
        Non-negative error bounds of the same shape and unit.
    axis : int
        The frequency axis (for the peak without a bound).

    Returns
    -------
    numpy.ndarray of bool
        Same shape as ``values``.

    Examples
    --------
    >>> resolved(np.array([1.0, 1e-3, 1e-18, 0.0]), np.array([1e-16, 1e-16, 1e-16, 0.0])).tolist()
    [True, True, False, False]
    >>> resolved(np.array([2.0, 1e-11, 1e-13])).tolist()
    [True, True, False]
    """
    magnitude = np.abs(np.asarray(values))
    if bound is not None:
        return (magnitude > 0) & (np.asarray(bound) <= RESOLVED_RTOL * magnitude)
    peak = np.max(magnitude, axis=axis, keepdims=True, initial=0.0)
    return (magnitude > 0) & (magnitude >= PEAK_RTOL * peak)


def relative_error(approx: np.ndarray, reference: np.ndarray) -> float:
    """Largest pointwise ``|approx − reference| / |reference|`` (absolute where the reference is 0).

    Parameters
    ----------
    approx, reference : array_like
        Values of the same shape (any unit, the same for both).

    Returns
    -------
    float
        The largest relative error, rounded to 15 decimals.

    Examples
    --------
    >>> relative_error(np.array([1.0, 2.2]), np.array([1.0, 2.0]))
    0.1
    """
    difference = np.abs(np.asarray(approx) - np.asarray(reference))
    scale = np.abs(np.asarray(reference))
    rel = np.divide(difference, scale, out=difference.copy(), where=scale > 0.0)
    return round(float(np.max(rel, initial=0.0)), 15)
