"""Modes that ring above the Nyquist frequency: residualised, their static contribution kept.

Samples at ``fs`` describe motion below the Nyquist frequency ``fs/2`` only. A mode whose
damped frequency ``|Im λ|/2π`` -- the frequency it rings at -- is at or above ``fs/2`` cannot
be followed at that rate: every step or kink of the held input rings it, and its samples
alias into the band below ``fs/2`` (the thesis body's 499.6 Hz mode sampled at 500 Hz would
come out as a 0.4 Hz oscillation). :func:`residualise` splits such a system in two,

``H(s) = H_kept(s) + H_fast(s)``,

on invariant subspaces of the state matrix (the ordered real Schur form of the balanced
``A``, decoupled by one Sylvester equation: no eigenvectors, so the repeated poles of the
mirror-symmetric body do no harm). The kept modes are simulated by the exact ZOH/FOH
recursion; the fast ones are replaced by their static gain ``H_fast(0) = −C_f A_f⁻¹ B_f``,
added to the direct term. The response at 0 Hz is therefore unchanged (the body still
weighs its whole mass, a transmissibility is still 1 there), and at ``ω`` it changes by

``E(jω) = H_fast(jω) − H_fast(0) = Σ_k jω R_k / (λ_k (jω − λ_k))``

over the fast poles ``λ_k`` with residues ``R_k``, so that, with ``ω_k = |λ_k|``,

``|E(jω)| ≤ Σ_k (|R_k| / ω_k) · (ω / ω_k) / (1 − ω / ω_k)``:

small where the band lies well below the fast modes. The change is computed exactly (not
bounded) on a grid over the record's band, 0 to ``band_hz`` (default ``fs/2.56``, the span
an FFT analyser gives a record sampled at ``fs``), and reported relative to each output's
largest response in that band: in a :class:`ResidualisationWarning` when at most
:data:`RESIDUAL_RTOL`, else as a :class:`~biodyn_ctrl.BiodynError` (the rate is too low for
the record's content). Real (non-oscillating) poles do not ring and are always kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg

from biodyn_ctrl.dynamics.eigenbasis import modal_basis
from biodyn_ctrl.dynamics.frequency_domain.pole_residue import MAX_CONDITION
from biodyn_ctrl.dynamics.frequency_domain.solve import refine_at_poles
from biodyn_ctrl.dynamics.systems import as_system
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import finite_number

__all__ = [
    "RESIDUAL_RTOL",
    "BAND_FRACTION",
    "ResidualisationWarning",
    "Residualisation",
    "ringing_frequencies",
    "record_band",
    "residualise",
    "lowest_rate",
    "minimum_sample_rate",
]

#: Largest change residualisation may make in the record's band, relative to each output's
#: largest response there; above it the sample rate is refused.
RESIDUAL_RTOL = 0.01

#: The record's band (its content that matters) as a fraction of the sample rate, by default:
#: ``1/2.56``, the span of an FFT analyser (its anti-aliasing filter leaves ``fs/2.56`` to ``fs/2``).
BAND_FRACTION = 1.0 / 2.56

_OSCILLATORY_RTOL = 1e-9  # |Im λ| / |λ| above which a pole rings
_SAME_RTOL = 1e-9  # ringing frequencies closer than this (relative) are one step (mirror pairs)
_GRID_POINTS = 1025  # over the band, plus points at the lightly damped poles (refine_at_poles)


class ResidualisationWarning(UserWarning):
    """Modes that ring above ``fs/2`` were replaced by their static contribution (see the message)."""


def ringing_frequencies(a_matrix) -> tuple[np.ndarray, np.ndarray]:
    """The damped and the natural frequencies of the oscillatory poles of ``A``, Hz, fastest first.

    Parameters
    ----------
    a_matrix : array_like
        State matrix, 1/s.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``|Im λ|/2π`` and ``|λ|/2π`` of each pole with ``Im λ > 0`` (one per pair), Hz.

    Examples
    --------
    >>> damped, natural = ringing_frequencies([[0.0, 1.0], [-1e4, -120.0]])  # ω = 100 rad/s, ζ = 0.6
    >>> round(float(damped[0] * 2 * np.pi), 6), round(float(natural[0] * 2 * np.pi), 6)
    (80.0, 100.0)
    """
    a_matrix = np.asarray(a_matrix, dtype=float)
    poles = np.linalg.eigvals(a_matrix) if a_matrix.size else np.zeros(0, complex)
    upper = poles[poles.imag > _OSCILLATORY_RTOL * np.abs(poles)]
    order = np.argsort(-upper.imag)
    return upper.imag[order] / (2 * math.pi), np.abs(upper[order]) / (2 * math.pi)


def record_band(fs: float, band_hz=None) -> float:
    """The band of a record's content that matters, Hz: ``band_hz`` checked, or ``fs/2.56``.

    Raises
    ------
    BiodynError
        For a ``band_hz`` that is not a positive number or lies above ``fs/2`` (a record
        sampled at ``fs`` holds content only below ``fs/2``: its rate must be at least twice
        its content).

    Examples
    --------
    >>> record_band(500.0), record_band(500.0, 80.0)
    (195.3125, 80.0)
    """
    if band_hz is None:
        return fs * BAND_FRACTION
    band = finite_number("band_hz", band_hz, "Hz", positive=True, allow_zero=False)
    if fs < 2.0 * band:
        raise BiodynError(
            "band_hz",
            band_hz,
            f"is above fs/2 = {fs / 2:g} Hz: a record sampled at {fs:g} Hz holds content only below {fs / 2:g} Hz "
            f"(the sample rate must be at least twice the content); record at {2 * band:g} Hz or more, "
            f"or ask for a band up to {fs / 2:g} Hz",
        )
    return band


@dataclass(frozen=True)
class Residualisation:
    """A system with its fast modes replaced by their static gain, and the change that makes.

    Attributes
    ----------
    system : control.StateSpace
        What is simulated: the kept modes (states ``kept_<k>``, in balanced Schur
        coordinates) and the direct term plus the fast modes' static gain; the inputs and
        outputs of the full system.
    projection : numpy.ndarray
        ``P`` (kept × full states): the kept state of a full state ``x`` is ``P x`` (an
        initial state's part in the fast modes is dropped; it would die out within a few
        of their periods).
    natural_hz, ringing_hz : numpy.ndarray
        Natural (``|λ|/2π``) and damped (``|Im λ|/2π``) frequency of each residualised mode, Hz,
        by natural frequency.
    band_hz : float
        The band the change was measured in, 0 to ``band_hz``.
    errors : dict
        ``{output: largest |H_sim − H| / largest |H|}`` over that band (and every input).
    worst : tuple
        ``(output, frequency in Hz)`` of the largest change.
    """

    system: control.StateSpace
    projection: np.ndarray
    natural_hz: np.ndarray
    ringing_hz: np.ndarray
    band_hz: float
    errors: dict
    worst: tuple

    @property
    def error(self) -> float:
        """The largest relative change of any output in the band."""
        return max(self.errors.values(), default=0.0)

    def describe(self, name: str, fs: float) -> str:
        """One line: which modes, at which rate, and the change in the band."""
        natural = ", ".join(f"{f:.4g}" for f in self.natural_hz)
        many = len(self.natural_hz) > 1
        output, at_hz = self.worst
        return (
            f"fs = {fs:g} Hz: {len(self.natural_hz)} mode{'s' if many else ''} of {name} "
            f"ring{'' if many else 's'} at or above fs/2 = {fs / 2:g} Hz (natural frequenc{'ies' if many else 'y'} "
            f"{natural} Hz) and {'are' if many else 'is'} residualised: static contribution kept, dynamics dropped; "
            f"the largest change in 0-{self.band_hz:.4g} Hz is {self.error:.2g} of {output}'s largest response "
            f"there (at {at_hz:.4g} Hz)"
        )


def _split(system: control.StateSpace, cut: float):
    """Kept and fast parts of ``system``: poles ringing at ``|Im λ| >= cut`` (rad/s) are fast.

    Returns ``(kept, fast, projection)`` -- ``kept = (A_k, B_k, C_k, D + static)``, ``fast = (A_f, B_f,
    C_f)`` -- or None when no pole is fast.
    """
    a, b, c, d = (np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))
    _, (scale, _) = scipy.linalg.matrix_balance(a, permute=False, separate=True)
    a_bal = a / scale[:, None] * scale[None, :]

    def kept(re, im):
        return not (abs(im) >= cut and abs(im) > _OSCILLATORY_RTOL * math.hypot(re, im))

    t, q, k = scipy.linalg.schur(a_bal, output="real", sort=kept)
    n = a.shape[0]
    if k == n:
        return None
    t11, t12, t22 = t[:k, :k], t[:k, k:], t[k:, k:]
    x = scipy.linalg.solve_sylvester(t11, -t22, t12) if k else np.zeros((0, n - k))
    b_q = q.T @ (b / scale[:, None])
    c_q = (c * scale[None, :]) @ q
    c_fast = c_q[:, k:] - c_q[:, :k] @ x
    static = -c_fast @ np.linalg.solve(t22, b_q[k:])
    projection = np.hstack([np.eye(k), x]) @ q.T / scale[None, :]
    return (t11, b_q[:k] + x @ b_q[k:], c_q[:, :k], d + static), (t22, b_q[k:], c_fast), projection


def _transfer(a, b, c, s) -> np.ndarray:
    """``C (sI − A)⁻¹ B`` at the complex frequencies ``s`` (frequencies × outputs × inputs)."""
    if a.shape[0] == 0:
        return np.zeros((s.size, c.shape[0], b.shape[1]), complex)
    basis = modal_basis(a)
    if basis.condition <= MAX_CONDITION:  # pole-residue sum: one matrix product, O(states) per value
        residues = np.einsum("ik,kj->kij", c @ basis.right, basis.left @ b).reshape(len(basis.poles), -1)
        mirrored = np.where(basis.paired, 1.0, 0.0)[:, None] * residues.conj()  # the conjugate of a pair
        lam = basis.poles[None, :]
        # einsum, not the BLAS: these small products wait for a second thread on a shared machine
        h = np.einsum("fk,kq->fq", 1.0 / (s[:, None] - lam), residues)
        h += np.einsum("fk,kq->fq", 1.0 / (s[:, None] - lam.conj()), mirrored)
        return h.reshape(s.size, c.shape[0], b.shape[1])
    return c @ np.linalg.solve(s[:, None, None] * np.eye(a.shape[0]) - a, b)


def _band_errors(system: control.StateSpace, kept, fast, band: float):
    """``{output: change}`` and ``(output, Hz)`` of the largest, on a grid over 0 to ``band``.

    The change ``H_sim − H = −(H_fast(jω) − H_fast(0))`` comes from the small fast block, and
    the response ``H = H_sim + …`` it is measured against from the kept block's modes: both
    cost ``O(states)`` per frequency and channel.
    """
    a_matrix = np.asarray(system.A, dtype=float)
    grid = refine_at_poles(a_matrix, np.linspace(0.0, band, _GRID_POINTS)[1:])
    smallest = np.linalg.svd(a_matrix, compute_uv=False)[-1]
    if smallest > 1e-12 * max(np.abs(a_matrix).max(initial=0.0), 1.0):
        grid = np.concatenate([[0.0], grid])  # 0 Hz exists only without a pole at 0
    s = 2j * np.pi * grid
    a_f, b_f, c_f = fast
    change = _transfer(a_f, b_f, c_f, s) + (c_f @ np.linalg.solve(a_f, b_f))[None]
    with np.errstate(all="ignore"):
        full = kept[3][None] + _transfer(kept[0], kept[1], kept[2], s) + change
    finite = np.isfinite(full)
    peak = np.where(finite, np.abs(full), 0.0).max(axis=0, keepdims=True)
    relative = np.divide(np.abs(change), peak, out=np.zeros(change.shape), where=finite & (peak > 0))
    errors = {name: float(relative[:, i].max(initial=0.0)) for i, name in enumerate(system.output_labels)}
    f, i, _ = np.unravel_index(int(np.argmax(relative)), relative.shape)
    return errors, (system.output_labels[i], float(grid[f]))


def _residualised(system: control.StateSpace, cut: float, band: float):
    parts = _split(system, cut)
    if parts is None:
        return None
    kept, fast, projection = parts
    reduced = control.ss(
        *kept,
        name=f"{system.name} residualised",
        inputs=list(system.input_labels),
        outputs=list(system.output_labels),
        states=[f"kept_{k}" for k in range(1, kept[0].shape[0] + 1)],
    )
    errors, worst = _band_errors(system, kept, fast, band)
    return reduced, projection, errors, worst


def residualise(system: control.StateSpace, fs: float, band_hz: float, *, name: str = "") -> Residualisation | None:
    """The system to simulate at ``fs``: its modes ringing at or above ``fs/2`` replaced by their static gain.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system, time in s.
    fs : float
        Sample rate, Hz (checked by the caller).
    band_hz : float
        The record's band, Hz (:func:`record_band`): the change is measured from 0 to it.
    name : str
        What to call the system in messages (default its name).

    Returns
    -------
    Residualisation or None
        None when no mode rings at or above ``fs/2`` (the system is simulated as it is).

    Raises
    ------
    BiodynError
        When the change in the band exceeds :data:`RESIDUAL_RTOL` of an output's largest
        response there: the message gives the rate that would do (:func:`lowest_rate`).

    Examples
    --------
    A 1 kHz mode under a 10 Hz one, at 200 Hz: the fast one goes, the static gain stays.

    >>> import control
    >>> slow = control.tf([(2 * np.pi * 10) ** 2], [1, 2 * 0.1 * 2 * np.pi * 10, (2 * np.pi * 10) ** 2])
    >>> fast = control.tf([(2 * np.pi * 1e3) ** 2], [1, 2 * 0.05 * 2 * np.pi * 1e3, (2 * np.pi * 1e3) ** 2])
    >>> both = control.ss(control.parallel(slow, fast), inputs="u", outputs="y")
    >>> done = residualise(both, 200.0, 50.0)
    >>> done.system.nstates, [round(f) for f in done.natural_hz], round(float(done.system.dcgain()), 12)
    (2, [1000], 2.0)
    >>> done.error < 2e-3
    True
    """
    ringing, natural = ringing_frequencies(system.A)
    fast = ringing >= fs / 2
    if not np.any(fast):
        return None
    kept, slowest = ringing[~fast], ringing[fast].min()
    cut = 2 * math.pi * 0.5 * (slowest + (kept.max() if kept.size else 0.0))  # midway: no pole near the cut
    reduced, projection, errors, worst = _residualised(system, cut, band_hz)
    order = np.argsort(natural[fast], kind="stable")
    done = Residualisation(reduced, projection, natural[fast][order], ringing[fast][order], band_hz, errors, worst)
    if done.error > RESIDUAL_RTOL:
        label = name or system.name
        needed = lowest_rate(system, band_hz)
        raise BiodynError(
            "fs",
            fs,
            f"sample rate too low for {label}: its modes ringing at or above fs/2 = {fs / 2:g} Hz would be "
            f"residualised, which changes {worst[0]} by {done.error:.2g} of its largest response in 0-{band_hz:.4g} Hz "
            f"(at {worst[1]:.4g} Hz; at most {RESIDUAL_RTOL:g} allowed); record or resample above {needed:.4g} Hz "
            "(bd.minimum_sample_rate(model, band_hz)), or give the narrower band that matters (band_hz, CLI --band)",
        )
    return done


def lowest_rate(system: control.StateSpace, band_hz: float) -> float:
    """The sample rate above which a record with content up to ``band_hz`` is simulated within :data:`RESIDUAL_RTOL`.

    At every rate above the result, the modes residualised there (those ringing at or above
    ``fs/2``) change no output by more than :data:`RESIDUAL_RTOL` of its largest response in
    0 to ``band_hz``, and ``fs >= 2 band_hz``. The modes leave one by one as ``fs`` falls
    past twice their ringing frequencies, so the rates tried are those steps.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system.
    band_hz : float
        The record's band, Hz.

    Returns
    -------
    float
        Hz.

    Examples
    --------
    >>> import control
    >>> fast = control.tf([(2 * np.pi * 1e3) ** 2], [1, 2 * 0.05 * 2 * np.pi * 1e3, (2 * np.pi * 1e3) ** 2])
    >>> one = control.ss(fast, inputs="u", outputs="y")
    >>> round(lowest_rate(one, 10.0), 6)  # 1 kHz seen from 0-10 Hz: static enough at any rate
    20.0
    >>> round(lowest_rate(one, 500.0), 1)  # ... but not from 0-500 Hz: keep it (fs above 2 x 998.7 Hz)
    1997.5
    """
    ringing, _ = ringing_frequencies(system.A)
    steps = [f for i, f in enumerate(ringing) if i == 0 or ringing[i - 1] - f > _SAME_RTOL * ringing[i - 1]]
    for j, highest in enumerate(steps):
        if highest < band_hz:  # this mode and the slower ones are kept at every rate >= 2 band_hz
            break
        below = steps[j + 1] if j + 1 < len(steps) else 0.0
        cut = 2 * math.pi * 0.5 * (highest + below)  # residualises the modes of steps[: j + 1]
        _, _, errors, _ = _residualised(system, cut, band_hz)
        if max(errors.values(), default=0.0) > RESIDUAL_RTOL:
            return float(max(2.0 * band_hz, 2.0 * highest))
    return float(2.0 * band_hz)


def minimum_sample_rate(
    model_or_system, band_hz=None, excitation: str | None = None, inputs=None, outputs=None
) -> float:
    """The sample rate above which a simulation is exact, or accepted for a record's band, Hz.

    Parameters
    ----------
    model_or_system : LumpedModel or control.StateSpace
        A model or a continuous-time system, time in s
        (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    band_hz : float, optional
        The record's band (its content that matters), Hz. Without it: the rate above which
        no mode is residualised -- twice the fastest ringing (damped) frequency
        ``|Im λ|/2π``, the simulation then being the exact discretisation of the whole
        system. With it: the rate above which :func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate` accepts a record with
        content up to ``band_hz`` -- at least ``2·band_hz``, and high enough that the modes
        residualised there change no output by more than 1 % of its largest response in
        0 to ``band_hz`` (:func:`lowest_rate`; see the module notes).
    excitation, inputs, outputs
        With ``band_hz`` and a model: the channels that matter, as in
        :func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate` (``excitation`` None:
        inferred from ``inputs``, ``"base"`` when none is named; a system: all of its own).

    Returns
    -------
    float
        Hz; 0 without ``band_hz`` when no pole oscillates.

    Examples
    --------
    1 kg on 10 kN/m (ω = 100 rad/s, 15.9 Hz) with light damping: nothing is residualised
    above 31.8 Hz; for content up to 1 Hz, 2 Hz is enough (the mode is static there).

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 1e4)], [("m", "ground", 2.0)])
    >>> round(minimum_sample_rate(osc), 3), round(minimum_sample_rate(osc, band_hz=1.0), 3)
    (31.829, 2.0)
    """
    if isinstance(model_or_system, control.StateSpace):
        system = model_or_system  # all of its own channels
    else:
        system = as_system(model_or_system, excitation=excitation, inputs=inputs, outputs=outputs)
    if not system.isctime(strict=True):
        raise BiodynError(
            "model_or_system", system.name, "must be a continuous-time system (dt = 0); this one is discrete"
        )
    if band_hz is None:
        ringing, _ = ringing_frequencies(system.A)
        return float(2.0 * ringing[0]) if ringing.size else 0.0
    return lowest_rate(system, finite_number("band_hz", band_hz, "Hz", positive=True, allow_zero=False))
