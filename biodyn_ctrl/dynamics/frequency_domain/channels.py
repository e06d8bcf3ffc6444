"""Single-input single-output channels of a named state-space system as transfer functions.

A channel is one input/output pair of a :class:`control.StateSpace`, e.g. the head
acceleration ``a_head`` per force at the feet ``F_feet``. :func:`channel_tf` gives
it in the three classical forms, all computed from the state-space matrices:

* zeros, poles and gain (``H(s) = k ∏(s − zᵢ) / ∏(s − pᵢ)``),
* numerator and denominator coefficients in descending powers of ``s``,
* the order of its minimal realisation.

``s`` is in rad/s and time in s throughout. High-order polynomial coefficients are
numerically poor: a 30-state model's denominator spans some 80 orders of
magnitude, and rounding its coefficients to double precision moves the
resonances. Every channel is therefore checked: both forms are evaluated against
the state-space frequency response over the mode band (half an octave below the lowest
mode to half an octave above the highest, :data:`MODE_BAND`), at the frequencies where
that reference is itself known to a tenth of ``rtol`` (its rounding error is bounded by
:func:`~biodyn_ctrl.dynamics.frequency_domain.solve.ss_response`; where a response is round-off,
such as the head's absolute acceleration on a platform far above the modes, nothing can
be judged), and a :class:`CoefficientPrecisionWarning` is issued when the coefficient
form misses it by more than ``rtol`` (1e-6 by default). The state-space matrices remain
the exact description; the check's results are kept in
:attr:`ChannelTF.coefficient_error` and :attr:`ChannelTF.zpk_error`. Zeros and poles are
exact conjugate pairs (:func:`conjugate_pairs`), so ``control.zpk(z, p, k)`` accepts them.

Scaling time by ω0 and balancing the states before reducing, and taking the
coefficients from the better of ``ss2tf`` and the zpk form, matters: on the
thesis model's ``a_head/F_feet`` (30 states, denominator coefficients from 1 to
about 3e74) ``control.ss2tf`` of the physical realisation is off by about 2e-2
and ``scipy.signal.ss2zpk`` by about 1e-2, while these coefficients stay within
about 1e-9 below 80 Hz and about 5e-7 over the mode band (3.7-707 Hz).

Many channels at once (:func:`channel_tfs`, what the exporters use) share the scaling,
the check grid and one batched solve for every channel's reference, and give at most
one warning for all of them; ``benchmarks/bench_export.py`` measures the gain.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import control
import numpy as np

from biodyn_ctrl.dynamics.frequency_domain.solve import mode_band_rad_s, relative_error, scaled_realisation, ss_response
from biodyn_ctrl.dynamics.systems import as_system, select_names, signal_units
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import finite_number

__all__ = [
    "RTOL",
    "MODE_BAND",
    "CoefficientPrecisionWarning",
    "ChannelTF",
    "channel_tf",
    "channel_tfs",
    "conjugate_pairs",
    "channel_unit",
    "NAMED_RATIOS",
    "select_signals",
]

#: Default limit of the relative error of an exported form against the state space.
RTOL = 1e-6


class CoefficientPrecisionWarning(UserWarning):
    """The num/den coefficient form of a channel does not reproduce its state-space response."""


def _names(field: str, wanted, available: list[str]) -> list[str]:
    return select_names(field, wanted, available, valid=f"the system's {field} are")


def select_signals(system: control.StateSpace, inputs=None, outputs=None) -> tuple[list[str], list[str]]:
    """Check input and output names against a system; ``None`` means all of them.

    Parameters
    ----------
    system : control.StateSpace
        A system with named inputs and outputs.
    inputs, outputs : str or sequence of str, optional
        Wanted signal names.

    Returns
    -------
    tuple of list of str
        The input names and the output names, in the order given.

    Raises
    ------
    BiodynError
        For an unknown or repeated name, or an empty list.

    Examples
    --------
    >>> sys = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["F_m"], outputs=["x_m"])
    >>> select_signals(sys, "F_m")
    (['F_m'], ['x_m'])
    """
    return _names("inputs", inputs, list(system.input_labels)), _names("outputs", outputs, list(system.output_labels))


#: Ratios of signal units that have a name in words users know: (output unit, input unit) -> unit.
NAMED_RATIOS = {
    ("N", "m/s^2"): "kg",  # apparent mass
    ("N", "m/s"): "N·s/m",  # mechanical impedance
    ("N", "m"): "N/m",  # dynamic stiffness
}


def channel_unit(output_unit: str, input_unit: str) -> str:
    """The unit of an output per input in words users know: ``"1"``, ``"kg"``, ``"(m/s^2)/N"``.

    A ratio of equal units is ``"1"`` (transmissibility), force per acceleration ``"kg"``
    (apparent mass), force per velocity ``"N·s/m"`` (impedance), force per displacement
    ``"N/m"``; any other ratio is ``output/input`` with compound units in parentheses.

    Parameters
    ----------
    output_unit, input_unit : str
        Units such as those of :func:`biodyn_ctrl.dynamics.systems.signal_units`.

    Returns
    -------
    str

    Examples
    --------
    >>> channel_unit("m/s^2", "N"), channel_unit("m", "N"), channel_unit("m", "m/s^2")
    ('(m/s^2)/N', 'm/N', 'm/(m/s^2)')
    >>> channel_unit("N", "m/s^2"), channel_unit("m/s^2", "m/s^2")
    ('kg', '1')
    """
    if output_unit == input_unit:
        return "1"
    if (output_unit, input_unit) in NAMED_RATIOS:
        return NAMED_RATIOS[output_unit, input_unit]

    def wrap(unit: str) -> str:
        return f"({unit})" if any(c in unit for c in "/^·* ") else unit

    return f"{wrap(output_unit)}/{wrap(input_unit)}"


@dataclass(frozen=True)
class ChannelTF:
    """One input/output channel as transfer function: coefficients and zeros, poles, gain.

    ``H(s) = num(s)/den(s) = gain · ∏(s − zeros) / ∏(s − poles)`` with ``s`` in rad/s;
    ``num`` and ``den`` are in descending powers of ``s``, ``den`` monic.

    Attributes
    ----------
    input, output : str
        Signal names.
    unit : str
        Unit of output per input, e.g. ``"(m/s^2)/N"``.
    num, den : numpy.ndarray
        Real coefficients in descending powers of ``s``.
    zeros, poles : numpy.ndarray
        Complex, in rad/s.
    gain : float
        The ``k`` of the zero-pole-gain form.
    order : int
        States of the minimal realisation.
    coefficient_error, zpk_error : float
        Largest relative error of the num/den and of the zpk form against the
        state-space frequency response on the check grid.
    """

    input: str
    output: str
    unit: str
    num: np.ndarray
    den: np.ndarray
    zeros: np.ndarray
    poles: np.ndarray
    gain: float
    order: int
    coefficient_error: float
    zpk_error: float

    def response(self, omega) -> np.ndarray:
        """The coefficient form ``num(jω)/den(jω)`` (Horner's rule, as MATLAB's ``polyval``).

        Parameters
        ----------
        omega : array_like
            Angular frequencies in rad/s, shape ``(k,)``.

        Returns
        -------
        numpy.ndarray
            Complex response in :attr:`unit`, shape ``(k,)``.
        """
        s = 1j * np.asarray(omega, dtype=float)
        return np.polyval(self.num, s) / np.polyval(self.den, s)

    def zpk_response(self, omega) -> np.ndarray:
        """The zero-pole-gain form ``gain·∏(jω − zᵢ)/∏(jω − pᵢ)``.

        Parameters
        ----------
        omega : array_like
            Angular frequencies in rad/s, shape ``(k,)``.

        Returns
        -------
        numpy.ndarray
            Complex response in :attr:`unit`, shape ``(k,)``.
        """
        s = 1j * np.asarray(omega, dtype=float).ravel()[:, None]
        return self.gain * np.prod(s - self.zeros, axis=1) / np.prod(s - self.poles, axis=1)

    def to_tf(self) -> control.TransferFunction:
        """The coefficient form as a named :class:`control.TransferFunction`.

        Returns
        -------
        control.TransferFunction
            ``num/den`` with ``s`` in rad/s and the channel's input and output names.
        """
        return control.tf(self.num, self.den, inputs=[self.input], outputs=[self.output])


def _coefficients(num_s: np.ndarray, den_s: np.ndarray, omega0: float) -> tuple[np.ndarray, np.ndarray]:
    """Undo the frequency scaling of ``num_s(ŝ)/den_s(ŝ)``, ŝ = s/ω0, and make den monic."""
    num_s, den_s = np.atleast_1d(num_s), np.atleast_1d(den_s)
    num_s = np.concatenate([np.zeros(max(len(den_s) - len(num_s), 0)), num_s])
    powers = omega0 ** np.arange(len(den_s), dtype=float)
    den = den_s * powers
    num = num_s[-len(den_s) :] * powers
    num, den = num / den[0], den / den[0]
    nonzero = np.flatnonzero(num)
    return (num[nonzero[0] :] if nonzero.size else np.zeros(1)), den


def _zpk_shape(zeros_s: np.ndarray, poles_s: np.ndarray, s_hat: np.ndarray) -> np.ndarray:
    return np.prod(s_hat[:, None] - zeros_s, axis=1) / np.prod(s_hat[:, None] - poles_s, axis=1)


def conjugate_pairs(values, *, rtol: float = 1e-9) -> np.ndarray:
    """Roots of a real polynomial as exact conjugate pairs: ``[a + bj, a − bj, …, real …]``.

    Computed zeros come out with pairs that differ in the last digits and real roots with a
    tiny imaginary part; :func:`control.zpk` then refuses them (a complex polynomial). Each
    root whose imaginary part is below ``rtol`` of its magnitude becomes real; the others
    are matched with their nearest conjugates and each pair replaced by its mean and its
    mean's conjugate.

    Parameters
    ----------
    values : array_like
        Complex roots (rad/s), of a real polynomial up to rounding.
    rtol : float
        Relative size of an imaginary part that counts as rounding.

    Returns
    -------
    numpy.ndarray
        Complex, the same number of roots; pairs adjacent, positive imaginary part first,
        in order of magnitude, then the real roots.

    Raises
    ------
    BiodynError
        If the complex roots do not pair up (not the roots of a real polynomial).

    Examples
    --------
    >>> conjugate_pairs([1 + 2j, -3 + 1e-14j, 1 - 2.0000000001j]).tolist()
    [(1+2.00000000005j), (1-2.00000000005j), (-3+0j)]
    """
    v = np.asarray(values, dtype=complex).ravel()
    real = np.abs(v.imag) <= rtol * np.abs(v)
    upper, lower = v[~real & (v.imag > 0)], v[~real & (v.imag < 0)]
    if upper.size != lower.size:
        raise BiodynError("roots", v.tolist(), "the complex roots do not come in conjugate pairs")
    pairs = []
    if upper.size:
        from scipy.optimize import linear_sum_assignment

        rows, cols = linear_sum_assignment(np.abs(upper[:, None] - lower.conj()[None, :]))
        means = (upper[rows] + lower[cols].conj()) / 2
        if np.any(np.abs(upper[rows] - lower[cols].conj()) > 1e-6 * np.abs(means)):
            raise BiodynError("roots", v.tolist(), "the complex roots do not come in conjugate pairs")
        for m in means[np.argsort(np.abs(means), kind="stable")]:
            pairs += [m, m.conjugate()]
    reals = np.sort(v[real].real).astype(complex)
    return np.concatenate([np.asarray(pairs, dtype=complex), reals])


#: The mode band over which a channel's exported forms are judged: half an octave below the lowest
#: mode to half an octave above the highest (as factors of their frequencies).
MODE_BAND = (2**-0.5, 2**0.5)


def _check_grid(system: control.StateSpace) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Log-spaced ω over the mode band (rad/s, :data:`MODE_BAND`) and every damped natural frequency in it."""
    lo, hi = mode_band_rad_s(np.asarray(system.A))
    lo, hi = lo * MODE_BAND[0], hi * MODE_BAND[1]
    poles = np.linalg.eigvals(np.asarray(system.A)) if system.nstates else np.array([])
    undamped = np.abs(poles.real) <= 1e-9 * np.abs(poles)  # on the jω axis: the response is infinite there
    damped = np.abs(poles.imag[(poles.imag > 0) & ~undamped])
    damped = damped[(damped >= lo) & (damped <= hi)]
    omega = np.unique(np.concatenate([np.logspace(math.log10(lo), math.log10(hi), 400), damped]))
    on_axis = np.abs(poles[undamped & (poles.imag > 0)])
    if on_axis.size:  # leave out the frequencies of undamped poles (and their round-off neighbourhood)
        omega = omega[np.all(np.abs(omega[:, None] - on_axis[None, :]) > 1e-6 * on_axis[None, :], axis=1)]
    sample = (np.arange(omega.size) % 4 == 0) | np.isin(omega, damped)  # a quarter of the grid, and the modes
    return omega, sample, lo, hi


def _one_channel(
    full: control.StateSpace,
    omega0: float,
    s_hat: np.ndarray,
    reference: np.ndarray,
    judged: np.ndarray,
    sample: np.ndarray,
    names: tuple[str, str, str],
    rtol: float,
) -> ChannelTF:
    """One SISO channel on the scaled realisation ``full``: reduce, zeros/poles/gain, coefficients, errors."""
    ref = reference[judged]
    reduced = control.minreal(full, verbose=False) if full.nstates else full
    if reduced.nstates == full.nstates:
        reduced = full  # nothing removed: keep the realisation as it is
    else:  # did the reduction lose part of the response? Checked at every 4th point and at every mode.
        probe = judged & sample
        Ar, Br, Cr = (np.asarray(m) for m in (reduced.A, reduced.B, reduced.C))  # already scaled and balanced
        x = np.linalg.solve(
            s_hat[probe, None, None] * np.eye(Ar.shape[0]) - Ar, np.broadcast_to(Br, (probe.sum(),) + Br.shape)
        )
        if relative_error((Cr @ x)[:, 0, 0] + float(reduced.D[0, 0]), reference[probe]) > rtol * 1e-2:
            reduced = full  # it did: keep every state
    d = float(reduced.D[0, 0])
    if reduced.nstates == 0:
        zeros_s, poles_s, gain_s = np.array([], complex), np.array([], complex), d
        shape = np.ones(ref.shape, complex)
    else:
        poles_s = conjugate_pairs(np.linalg.eigvals(np.asarray(reduced.A)))
        zeros_s = conjugate_pairs(control.zeros(reduced))
        shape = _zpk_shape(zeros_s, poles_s, s_hat[judged])
        denom = float(np.real(np.vdot(shape, shape)))
        gain_s = float(np.real(np.vdot(shape, ref))) / denom if denom > 0 else 0.0
    candidates = [_coefficients(gain_s * np.real(np.poly(zeros_s)), np.real(np.poly(poles_s)), omega0)]
    if reduced.nstates:
        scaled_tf = control.ss2tf(reduced)
        candidates.append(
            _coefficients(np.asarray(scaled_tf.num[0][0], float), np.asarray(scaled_tf.den[0][0], float), omega0)
        )
    omega = s_hat.imag[judged] * omega0
    errors = [relative_error(np.polyval(n, 1j * omega) / np.polyval(dd, 1j * omega), ref) for n, dd in candidates]
    best = int(np.argmin(errors))
    num, den = candidates[best]
    input, output, unit = names
    return ChannelTF(
        input=input,
        output=output,
        unit=unit,
        num=num,
        den=den,
        zeros=zeros_s * omega0,
        poles=poles_s * omega0,
        gain=float(gain_s * omega0 ** (len(poles_s) - len(zeros_s))),
        order=int(reduced.nstates),
        coefficient_error=errors[best],
        zpk_error=relative_error(gain_s * shape, ref),
    )


def channel_tfs(
    system: control.StateSpace, inputs=None, outputs=None, *, rtol: float = RTOL, warn: bool = True
) -> list[ChannelTF]:
    """The transfer functions of many channels at once, output-major, with at most one warning.

    What they share is computed once: the scaled, balanced realisation, the check grid and the
    state-space reference of every channel (one batched solve). Each channel is then as
    :func:`channel_tf` gives it. When coefficient forms miss the state space by more than
    ``rtol``, one :class:`CoefficientPrecisionWarning` says for how many channels and how
    badly (one channel: its own message).

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system with named inputs and outputs; ``s`` in rad/s.
    inputs, outputs : str or sequence of str, optional
        Signal names; default all of the system's.
    rtol : float
        Relative error of a coefficient form above which to warn.
    warn : bool
        Set False to keep the measured errors without warning.

    Returns
    -------
    list of ChannelTF
        ``[(outputs[0], inputs[0]), (outputs[0], inputs[1]), …]``.

    Raises
    ------
    BiodynError
        For an unknown signal name or a discrete-time system.

    Warns
    -----
    CoefficientPrecisionWarning
        Once, when any channel's ``num/den`` misses the state-space response by more than ``rtol``.

    Examples
    --------
    >>> osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[1, 0], [-400, -2]], [[0], [0.5]],
    ...                  inputs=["F_m"], outputs=["x_m", "a_m"], states=["x_m", "v_m"])
    >>> [(tf.output, tf.unit, tf.order) for tf in channel_tfs(osc)]
    [('x_m', 'm/N', 2), ('a_m', '(m/s^2)/N', 2)]
    """
    if not isinstance(system, control.StateSpace):
        raise BiodynError("system", type(system).__name__, "must be a control.StateSpace (e.g. model.to_statespace())")
    if control.isdtime(system, strict=True):
        raise BiodynError("system.dt", system.dt, "must be a continuous-time system (dt = 0)")
    if not finite_number("rtol", rtol, "") > 0:
        raise BiodynError("rtol", rtol, "must be a positive relative error, e.g. 1e-6")
    inputs, outputs = select_signals(system, inputs, outputs)
    rows, cols = [system.output_labels.index(o) for o in outputs], [system.input_labels.index(i) for i in inputs]
    As, Bs, Cs, D, omega0 = scaled_realisation(system)
    Bs, Cs, D = Bs[:, cols], Cs[rows, :], D[np.ix_(rows, cols)]
    omega, sample, lo, hi = _check_grid(system)
    s_hat = 1j * omega / omega0
    reference, bound = ss_response(control.ss(As, Bs, Cs, D), omega / omega0, error_bound=True)
    # judge only where the reference itself is known to a tenth of rtol (not where it is round-off)
    judged = bound <= 0.1 * rtol * np.abs(reference)
    judged[~judged.any(axis=-1)] = True  # a channel with nothing resolved (e.g. H = 0): judge it everywhere
    results = []
    for a, output in enumerate(outputs):
        for b, input in enumerate(inputs):
            unit = channel_unit(signal_units(output, "1"), signal_units(input, "1"))
            full = control.ss(As, Bs[:, b : b + 1], Cs[a : a + 1, :], D[a : a + 1, b : b + 1])
            results.append(
                _one_channel(full, omega0, s_hat, reference[a, b], judged[a, b], sample, (input, output, unit), rtol)
            )
    if warn:
        _warn_precision(results, rtol, lo / (2 * math.pi), hi / (2 * math.pi), omega, reference, judged)
    return results


def _warn_precision(results: list[ChannelTF], rtol: float, f_lo: float, f_hi: float, omega, reference, judged) -> None:
    bad = [k for k, ch in enumerate(results) if ch.coefficient_error > rtol]
    if not bad:
        return
    band = f"{f_lo:.3g}-{f_hi:.3g} Hz"
    if len(results) == 1:
        ch = results[0]
        instead = (
            f"the zeros/poles/gain (relative error {ch.zpk_error:.1e}) or the state-space matrices A, B, C, D"
            if ch.zpk_error <= rtol
            else f"the state-space matrices A, B, C, D (the zpk form is off by {ch.zpk_error:.1e} too)"
        )
        ok = judged.reshape(-1, omega.size)[0]
        ref = reference.reshape(-1, omega.size)[0][ok]
        misfit = np.abs(ch.response(omega[ok]) - ref) / np.maximum(np.abs(ref), np.finfo(float).tiny)
        f_worst = omega[ok][int(np.argmax(misfit))] / (2 * math.pi)
        message = (
            f"{ch.output}/{ch.input}: the num/den coefficients (degree {len(ch.den) - 1}) reproduce the "
            f"state-space frequency response only to {ch.coefficient_error:.1e} relative (limit {rtol:g}; "
            f"worst at {f_worst:.3g} Hz of the mode band {band}); use {instead} instead"
        )
    else:
        worst = max(bad, key=lambda k: results[k].coefficient_error)
        zpk_ok = sum(results[k].zpk_error <= rtol for k in bad)
        errors = [results[k].coefficient_error for k in bad]
        message = (
            f"{len(bad)} of {len(results)} channels: the num/den coefficients reproduce the state-space "
            f"frequency response only to {min(errors):.1e}-{max(errors):.1e} relative over the mode band "
            f"{band} (limit {rtol:g}; worst {results[worst].output}/{results[worst].input}); "
            f"the zeros/poles/gain are within the limit for {zpk_ok} of them; use those or the state-space "
            "matrices A, B, C, D (each channel's errors are in the file)"
        )
    warnings.warn(message, CoefficientPrecisionWarning, stacklevel=3)


def channel_tf(
    model_or_system, input: str, output: str, *, excitation: str | None = None, rtol: float = RTOL, warn: bool = True
) -> ChannelTF:
    """The transfer function ``output/input`` of a named state-space system.

    The channel is reduced to a minimal realisation (slycot ``tb01pd``) after
    scaling time by the geometric mean ω0 of the mode frequencies and balancing its
    states; the poles are its eigenvalues, the zeros its invariant zeros
    (:func:`control.zeros`), both as exact conjugate pairs (:func:`conjugate_pairs`, so
    that ``control.zpk(tf.zeros, tf.poles, tf.gain)`` accepts them), the gain the
    least-squares fit of the zpk form to the state-space response. The coefficients come
    from :func:`control.ss2tf` of the reduced system or from the zpk form, whichever
    reproduces the state space better. Both forms are judged over the mode band (from the
    lowest to the highest mode frequency, including every damped natural frequency), at
    the frequencies where the state-space reference is itself known to a tenth of ``rtol``
    (:func:`~biodyn_ctrl.dynamics.frequency_domain.solve.ss_response` bounds its rounding error): not
    where the response is round-off.

    Parameters
    ----------
    model_or_system : control.StateSpace or LumpedModel
        Continuous-time system with named inputs and outputs (``s`` in rad/s), or a model
        (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    input, output : str
        Signal names, e.g. ``"F_feet"`` and ``"a_head"``.
    excitation : {"force", "base"}, optional
        For a model; default inferred from ``input`` (``F_…``: force, ``a_base``: base).
    rtol : float
        Relative error of the coefficient form above which to warn.
    warn : bool
        Set False to keep the measured errors without warning.

    Returns
    -------
    ChannelTF

    Raises
    ------
    BiodynError
        For an unknown signal name, a discrete-time system or an ``rtol`` that is not positive.

    Warns
    -----
    CoefficientPrecisionWarning
        When ``num/den`` misses the state-space response by more than ``rtol``.

    Examples
    --------
    A 2 kg mass on 800 N/m with 4 N·s/m: ``x/F = 1/(2s² + 4s + 800)``.

    >>> osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[1, 0]], [[0]],
    ...                  inputs=["F_m"], outputs=["x_m"], states=["x_m", "v_m"])
    >>> tf = channel_tf(osc, "F_m", "x_m")
    >>> np.allclose(tf.num, [0.5]), np.allclose(tf.den, [1, 2, 400]), tf.order
    (True, True, 2)
    >>> bool(tf.coefficient_error < 1e-12)
    True
    >>> control.zpk(tf.zeros, tf.poles, tf.gain).poles().tolist()
    [(-1+19.974984355438178j), (-1-19.974984355438178j)]
    """
    system = as_system(model_or_system, excitation=excitation, inputs=[input], outputs=[output])
    (result,) = channel_tfs(system, [input], [output], rtol=rtol, warn=warn)
    return result
