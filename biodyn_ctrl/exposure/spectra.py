"""A stated acceleration spectrum: its check, and a sampled record with that spectrum.

A floor spectrum is stated as a one-sided power spectral density ``(freqs_hz, psd)``: frequencies
in Hz, strictly increasing, and the PSD in (m/s²)²/Hz at each, read linearly between them and
zero outside (:func:`~biodyn_ctrl.design.seat_rating.flat_psd` states a flat band this way,
:func:`~biodyn_ctrl.seat_value` takes it as ``psd=``). :func:`record_from_psd` turns it into a
record to simulate or to evaluate: one random phase per frequency line of the record (a seed
for the same record again), the amplitude of each line set by the power the spectrum holds
in that line's width, so that the record's mean square is the spectrum's integral.
"""

from __future__ import annotations

import numpy as np

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.signals import Signal, from_array
from biodyn_ctrl.validation import check_signal_name, finite_number, sample_rate

__all__ = ["MAX_RECORD_SAMPLES", "check_psd", "record_from_psd"]

#: The longest record :func:`record_from_psd` makes (10⁸ samples: 800 MB of floats).
MAX_RECORD_SAMPLES = 100_000_000


def check_psd(psd) -> tuple[np.ndarray, np.ndarray]:
    """A stated spectrum ``(freqs_hz, psd)`` as two float arrays, or a :class:`BiodynError`.

    Parameters
    ----------
    psd : (array_like, array_like)
        At least two frequencies in Hz (finite, non-negative, strictly increasing) and as
        many PSD values in (m/s²)²/Hz (finite, non-negative).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        The frequencies (Hz) and the PSD ((m/s²)²/Hz).

    Raises
    ------
    BiodynError
        Naming ``psd`` and which part is wrong.

    Examples
    --------
    >>> check_psd(([1, 10], [0.1, 0.1]))[0].tolist()
    [1.0, 10.0]
    >>> check_psd(([1, 10], [0.1, -0.1]))
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: psd = 'values': must be finite and non-negative, in (m/s^2)^2/Hz
    """
    try:
        freqs, values = (np.asarray(part, dtype=float).ravel() for part in psd)
    except (TypeError, ValueError):
        raise BiodynError("psd", type(psd).__name__, "must be (freqs_hz, psd) with the PSD in (m/s^2)^2/Hz") from None
    if freqs.size < 2 or freqs.shape != values.shape:
        raise BiodynError(
            "psd",
            f"{freqs.size} frequencies, {values.size} values",
            "need at least two frequencies (Hz) and one PSD value ((m/s^2)^2/Hz) for each",
        )
    if not np.all(np.isfinite(freqs)) or freqs[0] < 0 or np.any(np.diff(freqs) <= 0):
        raise BiodynError("psd", "frequencies", "must be finite, non-negative and strictly increasing, in Hz")
    if not np.all(np.isfinite(values)) or np.any(values < 0):
        raise BiodynError("psd", "values", "must be finite and non-negative, in (m/s^2)^2/Hz")
    return freqs, values


def _line_powers(freqs: np.ndarray, values: np.ndarray, lines: np.ndarray, step: float) -> np.ndarray:
    """The mean square, (m/s²)², the spectrum holds in each line's cell ``[f - step/2, f + step/2]``.

    The PSD at the line times the part of the cell inside the stated band, so a band edge
    between lines counts only what lies inside (a flat band's total is exact).
    """
    low = np.maximum(lines - step / 2, freqs[0])
    high = np.minimum(lines + step / 2, freqs[-1])
    return np.interp(lines, freqs, values, left=0.0, right=0.0) * np.clip(high - low, 0.0, None)


def record_from_psd(psd, fs: float, duration_s: float, *, seed=None, name: str = "a_base") -> Signal:
    """A sampled acceleration record with a stated one-sided PSD (random phases).

    The record is one period of a sum of sinusoids at the lines ``k / duration_s`` (Hz), each
    with the power the spectrum holds in its line's width and a random phase: its mean is zero,
    its mean square the spectrum's integral (to round-off, for a band whose edges fall on or
    between lines), its Welch PSD the stated one. Being periodic, ``numpy.tile`` repeats it
    without a seam -- the settling period of :func:`~biodyn_ctrl.seat_value` (``settle_s=``).

    Parameters
    ----------
    psd : (array_like, array_like)
        Frequencies in Hz and the PSD in (m/s²)²/Hz at each, read linearly between them and
        zero outside (:func:`check_psd`); e.g. :func:`~biodyn_ctrl.flat_psd` or a table.
    fs : float
        Sample rate, Hz: above twice the highest frequency where the PSD is not zero.
    duration_s : float
        Length of the record, s; its lines are ``1 / duration_s`` Hz apart, so the duration
        must hold at least one line in the band where the PSD is not zero.
    seed : int or numpy.random.Generator, optional
        The random phases' seed: the same seed gives the same record. Default: fresh phases.
    name : str
        The record's channel: ``"a_base"`` (default, the platform or floor input of a body)
        or another acceleration name (``"a_floor"``, ``"a_z"``).

    Returns
    -------
    Signal
        One channel ``name`` in m/s² at ``fs``, ``round(fs * duration_s)`` samples:
        ``bd.simulate(body, record)`` takes it; ``record.column(name)`` and ``record.fs``
        are the samples and rate that ``bd.seat_value`` and ``bd.evaluate`` take.

    Raises
    ------
    BiodynError
        For a bad spectrum (negative or non-finite PSD, frequencies out of order), a spectrum
        that is zero everywhere, ``fs`` not above twice its highest frequency, a duration
        too short to hold a line of the band (or over :data:`MAX_RECORD_SAMPLES` samples), a
        bad seed or name -- before any sample is made.

    Examples
    --------
    >>> import numpy as np
    >>> import biodyn_ctrl as bd
    >>> record = bd.record_from_psd(bd.flat_psd(1.0, (0.5, 80.0)), fs=400.0, duration_s=8.0, seed=1)
    >>> record.n_samples, record.units
    (3200, {'a_base': 'm/s^2'})
    >>> round(float(np.sqrt(np.mean(record.column("a_base") ** 2))), 6)  # m/s², the stated 1.0
    1.0
    """
    freqs, values = check_psd(psd)
    rate = sample_rate(fs)
    duration = finite_number("duration_s", duration_s, "s", positive=True, allow_zero=False)
    if not isinstance(name, str) or not name.strip():
        raise BiodynError("name", name, "must be the record's channel name, e.g. 'a_base'")
    check_signal_name("name", name)
    carrying = np.flatnonzero(values > 0)
    if carrying.size == 0:
        raise BiodynError("psd", "values", "are zero everywhere: a record of this spectrum is silence")
    top = freqs[min(carrying[-1] + 1, freqs.size - 1)]  # read linearly, the PSD falls to zero at the next frequency
    if rate <= 2 * top:
        raise BiodynError(
            "fs", fs, f"must exceed twice the spectrum's highest frequency, {top:g} Hz (fs > {2 * top:g} Hz)"
        )
    samples = round(rate * duration)
    if samples > MAX_RECORD_SAMPLES:
        raise BiodynError(
            "duration_s", duration_s, f"makes {samples} samples at {rate:g} Hz, over {MAX_RECORD_SAMPLES}"
        )
    if samples < 2:
        raise BiodynError("duration_s", duration_s, f"holds fewer than 2 samples at {rate:g} Hz")
    try:
        rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    except (TypeError, ValueError):
        raise BiodynError("seed", seed, "must be a whole number >= 0, a numpy Generator or None") from None
    step = rate / samples  # Hz between lines
    lines = np.fft.rfftfreq(samples, 1 / rate)
    power = _line_powers(freqs, values, lines, step)
    power[0] = 0.0  # the mean: no line at 0 Hz
    if samples % 2 == 0:
        power[-1] = 0.0  # the Nyquist line (below fs/2 the spectrum holds the rest)
    if not np.any(power > 0):
        raise BiodynError(
            "duration_s",
            duration_s,
            f"too short: its lines are {step:g} Hz apart and none falls where the PSD is not zero",
        )
    phases = np.exp(2j * np.pi * rng.random(lines.size))
    spectrum = np.sqrt(2 * power) * phases * samples / 2  # a line of amplitude A: A n / 2 in the FFT
    return from_array(np.fft.irfft(spectrum, samples), rate, names=[name], units=["m/s^2"])
