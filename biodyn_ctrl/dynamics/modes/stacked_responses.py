"""Base-excitation responses of many models at once, and their peaks, from :func:`stacked_modes`.

For a model on a platform moving with acceleration ``a`` (relative coordinates
``z = x − x_base``, mass-normalised ``y = M^{1/2} z``, ``s = √m``):
``ÿ + C̃ ẏ + K̃ y = −s a``. With ``G(jω) = (K̃ − ω² I + jω C̃)⁻¹``:

* apparent mass ``F_base / a = m_tot + ω² sᵀ G s`` (kg), as
  :func:`~biodyn_ctrl.dynamics.frequency_domain.biodynamic.apparent_mass`;
* transmissibility to dof ``h``, ``a_h / a = 1 + ω² (e_h/s_h)ᵀ G s`` (1), as
  :func:`~biodyn_ctrl.dynamics.frequency_domain.biodynamic.transmissibility`.

Both are ``d₀ + ω² Σ_k ρ_k / (jω − λ_k)`` with residues ``ρ_k = (cᵀx_k)(sᵀx_k)/θ_k`` from
the excited blocks' eigenvectors — a pole–residue sum, cheap at any number of frequencies.
The pole–residue sum adds ``d₀`` to terms that cancel it at high frequency: it is accurate to
about 1e-13 of ``d₀`` (the 0 Hz value), which matters only far above the last resonance.
Models whose decomposition failed its check (:class:`~biodyn_ctrl.dynamics.modes.stacked_modes.ModalBlock`
``ok``) are evaluated by complex solves instead.

:func:`response_peaks` finds the largest magnitude in a band: every lightly or heavily damped
peak lies near the damped frequency ``Im λ`` of a pole, so the magnitude is evaluated there,
and the three largest candidates are refined by golden-section search over
``Im λ ± 4 |Re λ|``; the band edges are candidates too.
"""

from __future__ import annotations

import math

import numpy as np

from biodyn_ctrl.dynamics.modes.stacked_modes import StackedModes
from biodyn_ctrl.errors import BiodynError

__all__ = ["StackedResponse", "apparent_mass_response", "transmissibility_response", "response_peaks"]

_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
_ITERATIONS = 45  # the bracket, 8 |Re λ| wide, shrinks to 1e-9 of itself
_REFINED = 3


class StackedResponse:
    """One base-excitation response ``H(ω) = d₀ + ω² cᵀ G(jω) s`` of every model of a stack.

    Parameters
    ----------
    modes : StackedModes
        From :func:`~biodyn_ctrl.dynamics.modes.stacked_modes.stacked_modes`, with eigenvectors for
        every block that ``s`` excites.
    output : numpy.ndarray
        ``c``, shape ``(n, d)``, in mass-normalised coordinates.
    static : numpy.ndarray
        ``d₀``, shape ``(n,)``.
    """

    def __init__(self, modes: StackedModes, output: np.ndarray, static: np.ndarray):
        self.modes = modes
        self.static = np.asarray(static, dtype=float)
        self.drive = np.sqrt(modes.masses)
        self.output = np.asarray(output, dtype=float)
        n = self.drive.shape[0]
        poles, residues = [], []
        self.ok = np.ones(n, dtype=bool)
        for block in modes.blocks:
            b = self.drive @ block.basis
            if np.abs(b).max(initial=0.0) <= 1e-12 * np.abs(self.drive).max():
                continue  # a block the platform does not excite
            if block.vectors is None:
                raise BiodynError("modes", "block without eigenvectors", "compute vectors for every excited block")
            c = np.einsum("nd,da->na", self.output, block.basis)
            rho = np.einsum("na,nak->nk", c, block.vectors) * np.einsum("na,nak->nk", b, block.vectors) / block.theta
            poles.append(block.poles)
            residues.append(rho)
            self.ok &= block.ok
        self.poles = np.concatenate(poles, axis=1)
        self.residues = np.concatenate(residues, axis=1)
        self.fallback = np.flatnonzero(~self.ok)

    def __call__(self, omega) -> np.ndarray:
        """Complex response at ``omega`` (rad/s), shape ``(n, k)`` (or ``(k,)`` broadcast to every model)."""
        omega = np.asarray(omega, dtype=float)
        if omega.ndim == 1:
            omega = np.broadcast_to(omega, (self.poles.shape[0], omega.shape[0]))
        terms = self.residues[:, None, :] / (1j * omega[:, :, None] - self.poles[:, None, :])
        values = self.static[:, None] + omega**2 * terms.sum(axis=2)
        if self.fallback.size:
            values[self.fallback] = self._solve(self.fallback, omega[self.fallback])
        return values

    def _solve(self, rows: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """The response of ``rows`` by complex solves of ``(K̃ − ω²I + jωC̃) y = s`` (the robust route)."""
        Kt = self.modes.K_tilde[rows][:, None]
        Ct = self.modes.C_tilde[rows][:, None]
        eye = np.eye(Kt.shape[-1])
        w = omega[:, :, None, None]
        system = Kt - w**2 * eye + 1j * w * Ct
        rhs = np.broadcast_to(self.drive[rows][:, None, :, None], system.shape[:-1] + (1,)).astype(complex)
        y = np.linalg.solve(system, rhs)[..., 0]
        return self.static[rows, None] + omega**2 * np.einsum("nd,nkd->nk", self.output[rows], y)


def apparent_mass_response(modes: StackedModes, base_mass=0.0) -> StackedResponse:
    """``F_base / a_base`` in kg of every model (``m_tot`` at 0 Hz); ``base_mass`` (kg, ``(n,)`` or one) rides on the base."""
    return StackedResponse(modes, np.sqrt(modes.masses), modes.masses.sum(axis=1) + base_mass)


def transmissibility_response(modes: StackedModes, dof: int) -> StackedResponse:
    """``a_<dof> / a_base`` (1) of every model, for the dof at index ``dof``."""
    root = np.sqrt(modes.masses)
    output = np.zeros_like(root)
    output[:, dof] = 1.0 / root[:, dof]
    return StackedResponse(modes, output, np.ones(root.shape[0]))


def response_peaks(response: StackedResponse, band_hz=(0.5, 80.0)) -> tuple[np.ndarray, np.ndarray]:
    """The largest magnitude of ``response`` in ``band_hz`` and its frequency, for every model.

    Parameters
    ----------
    response : StackedResponse
    band_hz : tuple of float
        ``(low, high)`` in Hz, ``0 ≤ low < high``.

    Returns
    -------
    peak, frequency_hz : numpy.ndarray
        ``(n,)``: ``max |H|`` over the band (the response's unit) and where it is (Hz).

    Examples
    --------
    >>> from biodyn_ctrl.dynamics.modes.stacked_modes import stacked_modes
    >>> modes = stacked_modes(np.array([[1.0]]), np.array([[[100.0]]]), np.array([[[2.0]]]))
    >>> peak, f = response_peaks(transmissibility_response(modes, 0), (0.1, 10.0))
    >>> round(float(peak[0]), 4), round(float(f[0]), 4)   # ζ = 0.1: about 1/(2ζ), near ω_n/2π = 1.59 Hz
    (5.1228, 1.5762)
    """
    low, high = (float(v) for v in band_hz)
    if not (math.isfinite(low) and math.isfinite(high) and 0.0 <= low < high):
        raise BiodynError("band_hz", band_hz, "must be (low, high) in Hz with 0 ≤ low < high")
    w_low, w_high = 2 * np.pi * low, 2 * np.pi * high
    poles = response.poles
    n = poles.shape[0]
    centre = np.abs(poles.imag)
    usable = (poles.imag > 0) & (centre >= w_low) & (centre <= w_high)
    candidates = np.where(usable, centre, w_low)
    magnitude = np.where(usable, np.abs(response(candidates)), -np.inf)
    take = min(_REFINED, poles.shape[1])
    best = np.argsort(-magnitude, axis=1)[:, :take]
    centre_best = np.take_along_axis(candidates, best, axis=1)
    width = 4.0 * np.abs(np.take_along_axis(poles.real, best, axis=1)) + 1e-9 * centre_best
    lo = np.clip(centre_best - width, w_low, w_high)
    hi = np.clip(centre_best + width, w_low, w_high)
    omega, value = _golden_maximum(lambda w: np.abs(response(w)), lo, hi)
    value = np.where(np.take_along_axis(magnitude, best, axis=1) > -np.inf, value, -np.inf)
    edges = np.broadcast_to(np.array([w_low, w_high]), (n, 2))
    edge_values = np.abs(response(edges))
    all_omega = np.hstack([omega, edges])
    all_value = np.hstack([value, edge_values])
    pick = np.argmax(all_value, axis=1)[:, None]
    return np.take_along_axis(all_value, pick, axis=1)[:, 0], np.take_along_axis(all_omega, pick, axis=1)[:, 0] / (
        2 * np.pi
    )


def _golden_maximum(function, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Golden-section search for the maximum of ``function`` on each interval ``[lo, hi]`` (arrays)."""
    a, b = lo.copy(), hi.copy()
    c = b - _GOLDEN * (b - a)
    d = a + _GOLDEN * (b - a)
    fc, fd = function(c), function(d)
    for _ in range(_ITERATIONS):
        left = fc >= fd  # the maximum lies in [a, d]
        b = np.where(left, d, b)
        a = np.where(left, a, c)
        new = np.where(left, b - _GOLDEN * (b - a), a + _GOLDEN * (b - a))
        fnew = function(new)
        c, d = np.where(left, new, d), np.where(left, c, new)
        fc, fd = np.where(left, fnew, fd), np.where(left, fc, fnew)
    omega = np.where(fc >= fd, c, d)
    return omega, np.maximum(fc, fd)
