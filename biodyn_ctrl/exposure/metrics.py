"""Vibration metrics of sampled, frequency-weighted acceleration (ISO 2631-1, BS 6841).

Every function takes samples in SI (m/s², or rad/s² for rotation) and the sample rate
``fs`` in Hz, and is vectorised (cumulative sums, :func:`scipy.signal.lfilter`, FFTs; no
loop over samples). Functions named for a weighted quantity (``vdv``, ``mtvv``, ...)
expect an already weighted signal ``a_w`` (see :func:`biodyn_ctrl.exposure.weightings.apply_weighting`);
:func:`evaluate` weights and computes them all.

* r.m.s. ``a_w = [1/T ∫ a_w² dt]^½`` (ISO 2631-1 eq. 1; the band method of eq. 9 is in
  :mod:`biodyn_ctrl.exposure.bands`);
* running r.m.s. (eq. 2 linear, eq. 3 exponential, τ = 1 s) and MTVV (eq. 4);
* VDV ``[∫ a_w⁴ dt]^¼`` in m/s^1.75 (eq. 5); MSDV ``[∫ a_w² dt]^½`` in m/s^1.5 with Wf
  (9.2.2); crest factor (6.2.1);
* the tests of 6.2.1/6.3.3 for when the basic method is not enough (limits from
  ``data/exposure_criteria.yaml``).

Several axes -- the k factors and the vector sum -- are in :mod:`biodyn_ctrl.exposure.axes`.

:func:`evaluate` judges the oscillation: it removes the mean of the record first (a
static acceleration such as gravity left in by a DC-coupled accelerometer, or a sensor
offset, is not vibration; the weightings' band-limiting high-pass would remove it in
steady state, but a filter started from rest turns it into a spurious start-up
transient). A mean larger than the r.m.s. of the oscillation about it is reported with a
:class:`MeanRemovedWarning`; a record with no oscillation at all is refused.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass
from typing import ClassVar

import numpy as np

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure.scaled_sums import check_finite_metrics, scaled_fourth_powers, scaled_fourth_root
from biodyn_ctrl.exposure.standard_data import exposure_criteria
from biodyn_ctrl.exposure.weightings import apply_weighting, digital_weighting
from biodyn_ctrl.validation import is_number, real_array, sample_rate

__all__ = [
    "MeanRemovedWarning",
    "CREST_FACTOR_LIMIT",
    "MTVV_RATIO_LIMIT",
    "VDV_RATIO_LIMIT",
    "rms",
    "oscillation",
    "weighted_rms",
    "running_rms",
    "mtvv",
    "vdv",
    "msdv",
    "crest_factor",
    "BasicMethodCheck",
    "basic_method_check",
    "basic_method_from",
    "SignalMetrics",
    "evaluate",
]

_LIMITS = exposure_criteria()["iso_2631_1_basic_method"]

#: ISO 2631-1 6.2.1: above this crest factor the basic (r.m.s.) method may underestimate.
CREST_FACTOR_LIMIT = float(_LIMITS["crest_factor_limit"])
#: ISO 2631-1 6.3.3 eq. 6: MTVV / a_w above this calls for the additional methods.
MTVV_RATIO_LIMIT = float(_LIMITS["mtvv_ratio_limit"])
#: ISO 2631-1 6.3.3 eq. 7: VDV / (a_w T^¼) above this calls for the additional methods.
VDV_RATIO_LIMIT = float(_LIMITS["vdv_ratio_limit"])


class MeanRemovedWarning(UserWarning):
    """:func:`evaluate` removed a mean larger than the oscillation about it (gravity left in?)."""


def _samples(x, field: str = "a_w") -> np.ndarray:
    a = real_array(field, x, "the signal's unit (e.g. m/s^2)")
    if a.ndim != 1 or a.size < 2:
        raise BiodynError(field, f"shape {a.shape}", "need a 1-D array of at least 2 samples")
    if not np.all(np.isfinite(a)):
        raise BiodynError(field, "non-finite samples", "every sample must be a finite number")
    return a


def rms(x) -> float:
    """The root-mean-square value of a signal (same unit as the samples).

    Parameters
    ----------
    x : array_like
        Samples (1-D, at least 2).

    Returns
    -------
    float

    Raises
    ------
    BiodynError
        For fewer than 2 or non-finite samples.

    Examples
    --------
    >>> t = np.arange(1000) / 1000.0
    >>> round(rms(2.0 * np.sin(2 * np.pi * 5 * t)), 6)  # A / sqrt(2)
    1.414214
    """
    a = _samples(x, "signal")
    return float(np.sqrt(np.mean(a * a)))


def oscillation(a, field: str = "a") -> tuple[np.ndarray, float]:
    """The oscillating part of a record: the samples less their mean, and the mean.

    Parameters
    ----------
    a : array_like
        Samples (1-D, at least 2), e.g. acceleration in m/s².
    field : str
        The name to report.

    Returns
    -------
    oscillation : ndarray
        ``a - mean(a)``.
    mean : float
        The mean removed, in the unit of ``a``.

    Raises
    ------
    BiodynError
        For fewer than 2 or non-finite samples, or a record that does not oscillate (every
        sample the same, to 1e-12 of its size): a constant is not vibration.

    Examples
    --------
    >>> x, mean = oscillation([9.8, 10.8, 9.8, 8.8])
    >>> x.tolist(), mean
    ([0.0, 1.0, 0.0, -1.0], 9.8)
    """
    x = _samples(a, field)
    mean = float(np.mean(x))
    spread = float(np.max(x) - np.min(x))
    if spread <= 1e-12 * max(abs(mean), np.finfo(float).tiny):
        raise BiodynError(
            field,
            f"every sample {x[0]:.6g}",
            "the record is constant: there is no vibration to evaluate (a constant acceleration, "
            "e.g. gravity, is not vibration); check the channel and its calibration",
        )
    return x - mean, mean


def weighted_rms(a, fs: float, weighting: str) -> float:
    """The frequency-weighted r.m.s. acceleration ``a_w`` (ISO 2631-1 eq. 1).

    Parameters
    ----------
    a : array_like
        Unweighted acceleration, m/s² (rad/s² for We).
    fs : float
        Sample rate, Hz.
    weighting : str
        ``"Wk"``, ``"Wd"``, ... (see :mod:`biodyn_ctrl.exposure.weightings`).

    Returns
    -------
    float
        ``a_w`` in the unit of ``a``.

    Raises
    ------
    BiodynError
        For bad samples, a bad or too-low ``fs``, an unknown weighting.

    Examples
    --------
    >>> fs = 1000.0
    >>> t = np.arange(0, 30, 1 / fs)
    >>> aw = weighted_rms(np.sin(2 * np.pi * 1.0 * t), fs, "Wd")
    >>> round(aw, 2)  # |Wd(1 Hz)| / sqrt(2) = 1.011 / 1.414
    0.71
    """
    x = _samples(a, "a")
    return rms(apply_weighting(x, sample_rate(fs), weighting))


def running_rms(a_w, fs: float, tau: float = 1.0, method: str = "linear") -> np.ndarray:
    """The running r.m.s. of a weighted signal (ISO 2631-1 eqs. 2 and 3).

    Parameters
    ----------
    a_w : array_like
        Weighted acceleration, m/s².
    fs : float
        Sample rate, Hz.
    tau : float
        Integration time, s (1 s recommended by ISO 2631-1, 6.3.1).
    method : {"linear", "exponential"}
        ``"linear"``: mean square over the last ``tau`` (``round(tau fs)`` samples), one
        value per complete window, i.e. at times ``(N-1)/fs, ..., (n-1)/fs``.
        ``"exponential"``: ``1/tau ∫ a_w² e^{(t-t0)/tau} dt`` from rest, one value per sample
        (first-order filter with its exact step response, via :func:`scipy.signal.lfilter`).

    Returns
    -------
    ndarray
        Running r.m.s., m/s².

    Raises
    ------
    BiodynError
        For bad samples or ``fs``, ``tau`` not positive, a window longer than the record,
        or an unknown ``method``.

    Examples
    --------
    >>> r = running_rms(np.full(300, 0.5), fs=100.0)  # constant 0.5 m/s^2
    >>> r.shape, bool(np.allclose(r, 0.5))
    ((201,), True)
    >>> e = running_rms(np.full(3000, 0.5), fs=100.0, method="exponential")
    >>> round(float(e[-1]), 6)
    0.5
    """
    x = _samples(a_w)
    rate = sample_rate(fs)
    if not (is_number(tau) and math.isfinite(tau) and tau > 0):
        raise BiodynError("tau", tau, "integration time must be positive, in s")
    if method == "linear":
        n = int(round(tau * rate))
        if n < 1 or n > x.size:
            raise BiodynError(
                "tau", tau, f"window of {n} samples does not fit a record of {x.size} samples at {rate:g} Hz"
            )
        c = np.concatenate([[0.0], np.cumsum(x * x)])
        return np.sqrt(np.maximum(c[n:] - c[:-n], 0.0) / n)
    if method == "exponential":
        e = math.exp(-1.0 / (tau * rate))
        import scipy.signal  # here, not at import: reading a record and its errors need no filters

        return np.sqrt(np.maximum(scipy.signal.lfilter([1.0 - e], [1.0, -e], x * x), 0.0))
    raise BiodynError("method", method, "choose 'linear' or 'exponential'")


def mtvv(a_w, fs: float, tau: float = 1.0, method: str = "linear") -> float:
    """The maximum transient vibration value: the peak running r.m.s. (ISO 2631-1 eq. 4).

    Parameters
    ----------
    a_w : array_like
        Weighted acceleration, m/s².
    fs : float
        Sample rate, Hz.
    tau : float
        Integration time, s.
    method : {"linear", "exponential"}
        See :func:`running_rms`.

    Returns
    -------
    float
        MTVV, m/s².

    Raises
    ------
    BiodynError
        As :func:`running_rms`.

    Examples
    --------
    >>> x = np.zeros(1000); x[500:600] = 2.0   # a 1 s burst of 2 m/s^2 at 100 Hz
    >>> round(mtvv(x, fs=100.0), 6)
    2.0
    """
    return float(np.max(running_rms(a_w, fs, tau, method)))


def vdv(a_w, fs: float) -> float:
    """The fourth-power vibration dose value ``[∫ a_w⁴ dt]^¼`` (ISO 2631-1 eq. 5, BS 6841).

    Parameters
    ----------
    a_w : array_like
        Weighted acceleration, m/s².
    fs : float
        Sample rate, Hz.

    Returns
    -------
    float
        VDV, m/s^1.75.

    Raises
    ------
    BiodynError
        For bad samples or ``fs``.

    Examples
    --------
    >>> fs, T, A = 1000.0, 10.0, 2.0
    >>> t = np.arange(0, T, 1 / fs)
    >>> round(vdv(A * np.sin(2 * np.pi * 4 * t), fs) / (A * (3 / 8) ** 0.25 * T ** 0.25), 6)
    1.0
    """
    x = _samples(a_w)
    rate = sample_rate(fs)
    return scaled_fourth_root(np.sum(scaled_fourth_powers(x, peak := float(np.max(np.abs(x))))), peak, rate)


def msdv(a_wf, fs: float) -> float:
    """The motion sickness dose value ``[∫ a_w² dt]^½`` (ISO 2631-1 9.2.2), Wf-weighted input.

    Parameters
    ----------
    a_wf : array_like
        Acceleration weighted with Wf (vertical), m/s².
    fs : float
        Sample rate, Hz.

    Returns
    -------
    float
        MSDV, m/s^1.5.

    Raises
    ------
    BiodynError
        For bad samples or ``fs``.

    Examples
    --------
    >>> round(msdv(np.full(400, 0.5), fs=10.0), 6)  # 0.5 m/s^2 for 40 s: 0.5 * sqrt(40)
    3.162278
    """
    x = _samples(a_wf, "a_wf")
    return float(np.sqrt(np.sum(x * x) / sample_rate(fs)))


def crest_factor(a_w) -> float:
    """Peak over r.m.s. of a weighted signal (ISO 2631-1 6.2.1), dimensionless.

    Parameters
    ----------
    a_w : array_like
        Weighted acceleration, m/s².

    Returns
    -------
    float

    Raises
    ------
    BiodynError
        For bad samples or an all-zero signal.

    Examples
    --------
    >>> t = np.arange(1000) / 1000.0
    >>> round(crest_factor(np.cos(2 * np.pi * 10 * t)), 4)  # sqrt(2)
    1.4142
    """
    x = _samples(a_w)
    r = rms(x)
    if r == 0.0:
        raise BiodynError("a_w", "all zero", "the crest factor of a zero signal is undefined")
    return float(np.max(np.abs(x)) / r)


@dataclass(frozen=True)
class BasicMethodCheck:
    """The ISO 2631-1 tests of whether the basic (r.m.s.) method suffices.

    Attributes
    ----------
    crest_factor : float
        Peak / a_w; limit 9 (6.2.1).
    mtvv_ratio : float
        MTVV / a_w; limit 1.5 (6.3.3 eq. 6).
    vdv_ratio : float
        VDV / (a_w T^¼), T in s; limit 1.75 (6.3.3 eq. 7).
    sufficient : bool
        True when none of the three exceeds its limit.
    reasons : tuple of str
        One stable sentence per exceeded limit: ``"crest factor > 9"``,
        ``"MTVV/a_w > 1.5"``, ``"VDV/(a_w T^1/4) > 1.75"``.
    """

    crest_factor: float
    mtvv_ratio: float
    vdv_ratio: float
    sufficient: bool
    reasons: tuple


def basic_method_check(a_w, fs: float, tau: float = 1.0) -> BasicMethodCheck:
    """Whether the basic evaluation method is enough (ISO 2631-1 6.2.1 and 6.3.3).

    Parameters
    ----------
    a_w : array_like
        Weighted acceleration, m/s².
    fs : float
        Sample rate, Hz.
    tau : float
        Running r.m.s. integration time for the MTVV, s.

    Returns
    -------
    BasicMethodCheck

    Raises
    ------
    BiodynError
        As :func:`running_rms`, or for an all-zero signal.

    Examples
    --------
    >>> t = np.arange(0, 10, 0.001)
    >>> check = basic_method_check(np.sin(2 * np.pi * 5 * t), 1000.0)
    >>> check.sufficient, round(check.crest_factor, 3), check.reasons
    (True, 1.414, ())
    """
    x = _samples(a_w)
    rate = sample_rate(fs)
    aw = rms(x)
    return basic_method_from(crest_factor(x), mtvv(x, rate, tau) / aw, vdv(x, rate) / (aw * (x.size / rate) ** 0.25))


def basic_method_from(cf: float, mr: float, vr: float) -> BasicMethodCheck:
    """The check of :func:`basic_method_check` from its three ratios (e.g. accumulated block by block).

    Parameters
    ----------
    cf, mr, vr : float
        Crest factor, MTVV/a_w and VDV/(a_w T^¼) (T in s), dimensionless.

    Returns
    -------
    BasicMethodCheck

    Examples
    --------
    >>> basic_method_from(10.0, 1.2, 1.3).reasons
    ('crest factor > 9',)
    """
    reasons = tuple(
        text
        for text, bad in (
            (f"crest factor > {CREST_FACTOR_LIMIT:g}", cf > CREST_FACTOR_LIMIT),
            (f"MTVV/a_w > {MTVV_RATIO_LIMIT:g}", mr > MTVV_RATIO_LIMIT),
            (f"VDV/(a_w T^1/4) > {VDV_RATIO_LIMIT:g}", vr > VDV_RATIO_LIMIT),
        )
        if bad
    )
    return BasicMethodCheck(cf, mr, vr, not reasons, reasons)


@dataclass(frozen=True)
class SignalMetrics:
    """The ISO 2631-1 metrics of one weighted channel (SI units).

    Attributes
    ----------
    weighting : str
    fs : float
        Hz.
    duration : float
        s.
    a_w : float
        Weighted r.m.s., m/s².
    mtvv : float
        m/s² (linear running r.m.s., τ = 1 s).
    vdv : float
        m/s^1.75.
    msdv : float or None
        m/s^1.5, only for Wf.
    crest_factor : float
    basic : BasicMethodCheck
    peak : float
        Largest absolute weighted value, m/s².
    mean : float
        The mean removed from the unweighted record before weighting, m/s² (see
        :func:`oscillation`).
    """

    weighting: str
    fs: float
    duration: float
    a_w: float
    mtvv: float
    vdv: float
    msdv: float | None
    crest_factor: float
    basic: BasicMethodCheck
    peak: float = math.nan
    mean: float = 0.0

    #: Units of the numeric fields.
    UNITS: ClassVar[dict[str, str]] = {
        "fs": "Hz",
        "duration": "s",
        "a_w": "m/s^2",
        "mtvv": "m/s^2",
        "vdv": "m/s^1.75",
        "msdv": "m/s^1.5",
        "crest_factor": "1",
        "peak": "m/s^2",
        "mean": "m/s^2",
    }

    def as_dict(self) -> dict:
        """The metrics as plain JSON-ready values (floats, bools, strings, lists)."""
        out = asdict(self)
        out["basic"]["reasons"] = list(self.basic.reasons)
        return out


def evaluate(a, fs: float, weighting: str, tau: float = 1.0, *, remove_mean: bool = True) -> SignalMetrics:
    """Weight an acceleration record and compute a_w, MTVV, VDV, MSDV (Wf), crest factor.

    Parameters
    ----------
    a : array_like
        Unweighted acceleration, m/s² (rad/s² for We).
    fs : float
        Sample rate, Hz.
    weighting : str
        Weighting name (``"Wk"``, ``"Wd"``, ``"Wf"``, ``"Wh"``, ...).
    tau : float
        Running r.m.s. integration time, s.
    remove_mean : bool
        Remove the record's mean before weighting (default; see :func:`oscillation`).
        A mean larger than the r.m.s. of the oscillation about it warns
        (:class:`MeanRemovedWarning`). ``False`` weights the record as it is.

    Returns
    -------
    SignalMetrics

    Raises
    ------
    BiodynError
        For bad samples, a bad or too-low ``fs``, an unknown weighting, a record shorter
        than ``tau``, a constant record, or a signal that weights to zero.

    Examples
    --------
    >>> fs = 1000.0
    >>> t = np.arange(0, 20, 1 / fs)
    >>> m = evaluate(np.sin(2 * np.pi * 6.309573 * t), fs, "Wk")
    >>> bool(abs(m.a_w - 1.054 / np.sqrt(2)) < 0.01), m.msdv is None, m.basic.sufficient
    (True, True, True)

    Gravity left in changes nothing but the reported mean:

    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", MeanRemovedWarning)
    ...     g = evaluate(9.80665 + np.sin(2 * np.pi * 6.309573 * t), fs, "Wk")
    >>> bool(abs(g.a_w - m.a_w) < 1e-9), round(g.mean, 3)
    (True, 9.807)
    """
    rate = sample_rate(fs)
    digital_weighting(weighting, rate)  # an unknown weighting or a too-low fs is refused first
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is refused below, by name
        if remove_mean:
            x, mean = oscillation(a, "a")
            if abs(mean) > rms(x):
                warnings.warn(
                    f"removed a mean of {mean:.4g} (unit of the record) larger than the oscillation about it "
                    f"(r.m.s. {rms(x):.4g}): gravity or a sensor offset left in? ISO 2631-1 evaluates the oscillation",
                    MeanRemovedWarning,
                    stacklevel=2,
                )
        else:
            x, mean = _samples(a, "a"), 0.0
        aw_signal = apply_weighting(x, rate, weighting)
        check_finite_metrics({"peak a_w": float(np.max(np.abs(aw_signal)))})
        a_w, running = rms(aw_signal), mtvv(aw_signal, rate, tau)
        check_finite_metrics({"a_w": a_w, "mtvv": running})
    return SignalMetrics(
        weighting=weighting,
        fs=rate,
        duration=x.size / rate,
        a_w=a_w,
        mtvv=running,
        vdv=vdv(aw_signal, rate),
        msdv=msdv(aw_signal, rate) if weighting == "Wf" else None,
        crest_factor=crest_factor(aw_signal),
        basic=basic_method_check(aw_signal, rate, tau),
        peak=float(np.max(np.abs(aw_signal))),
        mean=mean,
    )
