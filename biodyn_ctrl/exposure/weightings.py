"""Frequency weightings for human vibration (ISO 8041-1, ISO 2631-1/-2, ISO 5349-1, BS 6841).

Each weighting ``Wb, Wc, Wd, We, Wf, Wh, Wj, Wk, Wm`` is the cascade of ISO 8041-1:2017
formulae (1)-(5): a band-limiting 2nd-order Butterworth high-pass at ``f1`` and low-pass
at ``f2``, an acceleration-velocity transition (``f3``, ``f4``, ``Q4``, gain ``K``) and an
upward step (``f5``, ``Q5``, ``f6``, ``Q6``). The parameters live in
``biodyn_ctrl/data/weightings.yaml`` (units and source clause beside each value) and are
read when first asked for.

Three realisations share one list of second-order sections (``s`` in rad/s):

* :func:`weighting` -- a :class:`control.StateSpace`, built section by section (never
  from the expanded polynomial), with named input ``a`` and output ``a_w`` so that it can
  sit behind the body model in :func:`control.interconnect`;
* :func:`weighting_response` / :func:`weighting_factor` -- the exact complex response
  and the magnitude at frequencies in Hz;
* :func:`digital_weighting` / :func:`apply_weighting` -- a digital filter for signals
  sampled at ``fs`` Hz: each analog section through the bilinear transform pre-warped at
  its own natural frequency, run by :func:`scipy.signal.sosfilt`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from importlib import resources
from typing import TYPE_CHECKING

import numpy as np
import yaml

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import real_array, sample_rate

if TYPE_CHECKING:  # python-control is imported only where a weighting becomes a state space
    import control

__all__ = [
    "WEIGHTING_NAMES",
    "MIN_FS_FACTOR",
    "WeightingParameters",
    "weighting_parameters",
    "analog_sections",
    "weighting",
    "weighting_response",
    "weighting_factor",
    "tolerance_limits",
    "digital_weighting",
    "apply_weighting",
]

#: The nine weightings, in the order of ISO 8041-1 Table 3.
WEIGHTING_NAMES = ("Wb", "Wc", "Wd", "We", "Wf", "Wh", "Wj", "Wk", "Wm")

#: Lowest accepted sample rate, as a multiple of the band-limiting corner ``f2`` (so
#: 500 Hz for the whole-body weightings, 6.3 kHz for Wh, 3.15 Hz for Wf). See
#: :func:`digital_weighting` for the accuracy this buys.
MIN_FS_FACTOR = 5.0


@dataclass(frozen=True)
class WeightingParameters:
    """The ISO 8041-1 Table 3 parameters of one weighting.

    Attributes
    ----------
    name : str
        ``"Wk"`` etc.
    f1, f2 : float
        Band-limiting corners, Hz.
    f3, f4, f5, f6 : float or None
        Transition and step corners, Hz; ``None`` where the stage is absent.
    Q1, Q2, Q4, Q5, Q6 : float or None
        Quality factors (dimensionless).
    K : float
        Gain (dimensionless).
    use, source : str
        What the weighting is for, and the clause the values come from.
    """

    name: str
    f1: float
    f2: float
    f3: float | None
    f4: float | None
    f5: float | None
    f6: float | None
    Q1: float
    Q2: float
    Q4: float | None
    Q5: float | None
    Q6: float | None
    K: float
    use: str
    source: str


@functools.lru_cache(maxsize=1)
def _table() -> dict:
    text = resources.files("biodyn_ctrl").joinpath("data/weightings.yaml").read_text(encoding="utf-8")
    return yaml.safe_load(text)


def _check_name(name: object) -> str:
    if not isinstance(name, str) or name not in WEIGHTING_NAMES:
        raise BiodynError("weighting", name, f"unknown weighting; choose one of {', '.join(WEIGHTING_NAMES)}")
    return name


def weighting_parameters(name: str) -> WeightingParameters:
    """The parameters of a weighting, read from ``data/weightings.yaml``.

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.

    Returns
    -------
    WeightingParameters
        Corner frequencies in Hz, quality factors and gain.

    Raises
    ------
    BiodynError
        If ``name`` is not a known weighting.

    Examples
    --------
    >>> p = weighting_parameters("Wk")
    >>> (p.f3, p.Q4, p.f5, p.f6)
    (12.5, 0.63, 2.37, 3.35)
    """
    name = _check_name(name)
    table = _table()
    row = table["weightings"][name]
    q = float(table["Q_band_limiting"])
    opt = {key: (None if row[key] is None else float(row[key])) for key in ("f3", "f4", "f5", "f6", "Q4", "Q5", "Q6")}
    return WeightingParameters(
        name=name,
        f1=float(row["f1"]),
        f2=float(row["f2"]),
        Q1=q,
        Q2=q,
        K=float(row["K"]),
        use=str(row["use"]),
        source=str(row["source"]),
        **opt,
    )


def analog_sections(name: str, band_limiting: bool = True) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """The analog weighting as a cascade of second-order sections in rad/s.

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.
    band_limiting : bool
        Include the band-limiting high-pass (``f1``) and low-pass (``f2``).

    Returns
    -------
    list of (str, ndarray, ndarray)
        ``(label, b, a)`` per section: ``b = [b2, b1, b0]`` and monic ``a = [1, a1, a0]``
        of ``(b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0)``, ``s`` in rad/s. Labels are
        ``"highpass"``, ``"lowpass"``, ``"transition"`` and ``"step"``; the gain ``K``
        sits in the first section.

    Raises
    ------
    BiodynError
        If ``name`` is not a known weighting.

    Examples
    --------
    >>> [label for label, b, a in analog_sections("Wk")]
    ['highpass', 'lowpass', 'transition', 'step']
    >>> [label for label, b, a in analog_sections("Wd", band_limiting=False)]
    ['transition']
    """
    p = weighting_parameters(name)
    w = {
        key: (None if getattr(p, key) is None else 2.0 * math.pi * getattr(p, key))
        for key in ("f1", "f2", "f3", "f4", "f5", "f6")
    }
    sections: list[tuple[str, np.ndarray, np.ndarray]] = []
    if band_limiting:
        w1, w2 = w["f1"], w["f2"]
        sections.append(("highpass", np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / p.Q1, w1 * w1])))
        sections.append(("lowpass", np.array([0.0, 0.0, w2 * w2]), np.array([1.0, w2 / p.Q2, w2 * w2])))
    if w["f4"] is not None:
        w4 = w["f4"]
        b = np.array([0.0, 0.0, w4 * w4]) if w["f3"] is None else np.array([0.0, w4 * w4 / w["f3"], w4 * w4])
        sections.append(("transition", b, np.array([1.0, w4 / p.Q4, w4 * w4])))
    if w["f5"] is not None:
        w5, w6 = w["f5"], w["f6"]
        sections.append(("step", np.array([1.0, w5 / p.Q5, w5 * w5]), np.array([1.0, w6 / p.Q6, w6 * w6])))
    if sections:
        label, b, a = sections[0]
        sections[0] = (label, b * p.K, a)
    return sections


def _section_statespace(b: np.ndarray, a: np.ndarray):
    """A scaled 2-state realisation of (b2 s^2 + b1 s + b0)/(s^2 + a1 s + a0)."""
    w0 = math.sqrt(a[2])
    A = np.array([[0.0, w0], [-w0, -a[1]]])
    B = np.array([[0.0], [w0]])
    C = np.array([[(b[2] - b[0] * a[2]) / (w0 * w0), (b[1] - b[0] * a[1]) / w0]])
    D = np.array([[b[0]]])
    return A, B, C, D


def weighting(
    name: str, band_limiting: bool = True, *, input_name: str = "a", output_name: str = "a_w"
) -> control.StateSpace:
    """A frequency weighting as a python-control state-space system.

    The system is the series connection of the sections of :func:`analog_sections`,
    each realised with two states scaled by its natural frequency (states
    ``highpass_1, highpass_2, lowpass_1, ...``); time in s, ``s`` in rad/s.

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.
    band_limiting : bool
        Include the band-limiting filters at ``f1`` and ``f2`` (ISO 8041-1 always
        does; ``False`` gives the transition and step alone).
    input_name, output_name : str
        Signal names, e.g. ``"a_head"`` and ``"aw_head"`` to connect behind the body
        model; defaults ``"a"`` (m/s², or rad/s² for We) and ``"a_w"`` (same unit).

    Returns
    -------
    control.StateSpace
        SISO, named ``name``.

    Raises
    ------
    BiodynError
        If ``name`` is not a known weighting.

    Examples
    --------
    >>> Wk = weighting("Wk")
    >>> Wk.nstates, Wk.input_labels, Wk.output_labels
    (8, ['a'], ['a_w'])
    >>> round(float(abs(Wk(2j * np.pi * 6.309573))), 3)  # ISO 8041-1 Table B.8: 1.054
    1.054
    """
    import control  # here, not at import: evaluating exposure needs no python-control

    sections = analog_sections(name, band_limiting)
    A = np.zeros((0, 0))
    B = np.zeros((0, 1))
    C = np.zeros((1, 0))
    D = np.ones((1, 1))
    states: list[str] = []
    for label, b, a in sections:
        As, Bs, Cs, Ds = _section_statespace(b, a)
        n = A.shape[0]
        A = np.block([[A, np.zeros((n, 2))], [Bs @ C, As]])
        B = np.vstack([B, Bs @ D])
        C = np.hstack([Ds @ C, Cs])
        D = Ds @ D
        states += [f"{label}_1", f"{label}_2"]
    if not states:  # pragma: no cover - every weighting has at least one section
        return control.ss([], [], [], D, inputs=[input_name], outputs=[output_name], name=name)
    return control.ss(A, B, C, D, inputs=[input_name], outputs=[output_name], states=states, name=name)


def _frequencies(f_hz, field: str = "frequency") -> np.ndarray:
    f = real_array(field, f_hz, "Hz")  # any shape; text, booleans and complex values refused
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise BiodynError(field, f_hz, "frequencies must be finite and non-negative, in Hz")
    return f


def weighting_response(name: str, f_hz, band_limiting: bool = True) -> np.ndarray:
    """The complex analog weighting ``H(j 2 pi f)``.

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.
    f_hz : array_like
        Frequencies in Hz (non-negative).
    band_limiting : bool
        Include the band-limiting filters.

    Returns
    -------
    ndarray of complex
        Same shape as ``f_hz``; dimensionless.

    Raises
    ------
    BiodynError
        For an unknown weighting or a negative or non-finite frequency.

    Examples
    --------
    >>> h = weighting_response("Wd", [1.0])
    >>> round(float(abs(h[0])), 3)  # ISO 8041-1 Table B.3: 1.011
    1.011
    """
    f = _frequencies(f_hz)
    # Each section (b2 s² + b1 s + b0)/(s² + a1 s + a0); above 1 rad/s as (b2 + b1 u + b0 u²)/(1 + a1 u + a0 u²)
    # with u = 1/s, so that no power of s overflows (a factor at 1e308 Hz is 0, not NaN).
    high = f > 0.5 / np.pi
    s = 2j * np.pi * np.where(high, 0.0, f)
    u = -0.5j / np.pi / np.where(high, f, 1.0)
    h = np.ones(f.shape, complex)
    for _, b, a in analog_sections(name, band_limiting):
        h = h * np.where(high, np.polyval(b[::-1], u) / np.polyval(a[::-1], u), np.polyval(b, s) / np.polyval(a, s))
    return h


def weighting_factor(name: str, f_hz, band_limiting: bool = True) -> np.ndarray:
    """The weighting factor ``|H(j 2 pi f)|`` at frequencies in Hz.

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.
    f_hz : array_like
        Frequencies in Hz.
    band_limiting : bool
        Include the band-limiting filters.

    Returns
    -------
    ndarray
        Dimensionless factors, same shape as ``f_hz``.

    Raises
    ------
    BiodynError
        For an unknown weighting or a bad frequency.

    Examples
    --------
    >>> round(float(weighting_factor("Wk", 1.0)), 4)  # ISO 8041-1 Table B.8: 0.4825
    0.4825
    """
    return np.abs(weighting_response(name, f_hz, band_limiting))


def tolerance_limits(name: str, f_hz) -> tuple[np.ndarray, np.ndarray]:
    """The ISO 8041-1 Table 5 tolerance on the weighting factor, as relative deviations.

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.
    f_hz : array_like
        Frequencies in Hz.

    Returns
    -------
    upper, lower : ndarray
        Permitted relative deviation of ``|H|`` from the design goal: ``+0.12/-0.11``
        between the transition frequencies ``ft2`` and ``ft3``, ``+0.26/-0.21`` between
        ``ft1`` and ``ft2`` and between ``ft3`` and ``ft4``, ``+0.26/-1`` (no lower
        limit) outside (Table 4 gives ``ft1..ft4``).

    Raises
    ------
    BiodynError
        For an unknown weighting or a bad frequency.

    Examples
    --------
    >>> up, lo = tolerance_limits("Wk", [1.0, 100.0, 1000.0])
    >>> up.tolist(), lo.tolist()
    ([0.12, 0.26, 0.26], [-0.11, -0.21, -1.0])
    """
    name = _check_name(name)
    f = _frequencies(f_hz)
    tol = _table()["tolerance"]
    ft1, ft2, ft3, ft4 = (10.0 ** (n / 10.0) for n in tol["transition_band_numbers"][name])
    upper = np.full(f.shape, float(tol["tail"][0]))
    lower = np.full(f.shape, float(tol["tail"][1]))
    skirt = ((f > ft1) & (f < ft2)) | ((f > ft3) & (f < ft4))
    central = (f >= ft2) & (f <= ft3)
    upper[skirt], lower[skirt] = tol["skirt"]
    upper[central], lower[central] = tol["central"]
    return upper, lower


def _check_fs(name: str, fs: object, band_limiting: bool) -> float:
    rate = sample_rate(fs)
    p = weighting_parameters(name)
    needed = MIN_FS_FACTOR * p.f2
    if rate < needed:
        raise BiodynError(
            "fs",
            fs,
            f"sample rate too low for {name}: need at least {MIN_FS_FACTOR:g} x f2 = {needed:g} Hz "
            f"(f2 = {p.f2:g} Hz is its band-limiting upper corner); resample or record faster",
        )
    return rate


def digital_weighting(name: str, fs: float, band_limiting: bool = True) -> np.ndarray:
    """The weighting as a digital filter for samples at ``fs`` Hz (second-order sections).

    Each analog section of :func:`analog_sections` goes through the bilinear transform
    pre-warped at its own natural frequency (so the band-limiting corners, the transition
    and the step resonances fall exactly where the analog ones do).

    Accuracy (measured in ``tests/exposure/test_weightings.py`` for all nine weightings and
    ``5 f2 <= fs <= 20 f2``): the digital magnitude stays within the ISO 8041-1 Table 5
    tolerance of the analog one for every frequency up to ``0.15 fs`` (and always up to
    ``0.97 f2``, which covers each weighting's nominal range of ISO 8041-1 Table 1), and
    within 1 % of it from ``f1`` up to ``0.045 fs``. Above ``0.15 fs`` the bilinear
    low-pass falls faster than the analog one (to zero at ``fs/2``).

    Parameters
    ----------
    name : str
        One of :data:`WEIGHTING_NAMES`.
    fs : float
        Sample rate, Hz; at least :data:`MIN_FS_FACTOR` times the weighting's ``f2``.
    band_limiting : bool
        Include the band-limiting filters.

    Returns
    -------
    ndarray, shape (n_sections, 6)
        ``[b0, b1, b2, 1, a1, a2]`` rows for :func:`scipy.signal.sosfilt`.

    Raises
    ------
    BiodynError
        For an unknown weighting, or an ``fs`` that is not a positive number or is too low
        (the message names ``fs`` and the minimum).

    Examples
    --------
    >>> sos = digital_weighting("Wk", 1000.0)
    >>> sos.shape
    (4, 6)
    >>> import scipy.signal
    >>> _, h = scipy.signal.sosfreqz(sos, worN=[6.309573], fs=1000.0)
    >>> round(float(abs(h[0])), 2)
    1.05
    """
    name = _check_name(name)
    rate = _check_fs(name, fs, band_limiting)
    rows = []
    with np.errstate(over="ignore", invalid="ignore"):  # an absurd fs is refused below
        for _, b, a in analog_sections(name, band_limiting):
            w0 = math.sqrt(a[2])
            half_angle = math.tan(w0 / (2.0 * rate))
            if half_angle == 0.0:  # w0 / 2fs underflows: an absurdly high fs
                raise BiodynError(
                    "fs",
                    fs,
                    f"is too high for a digital {name} filter (its coefficients overflow); resample the signal",
                )
            c = w0 / half_angle
            bz = np.array([b[0] * c * c + b[1] * c + b[2], 2.0 * (b[2] - b[0] * c * c), b[0] * c * c - b[1] * c + b[2]])
            az = np.array([c * c + a[1] * c + a[2], 2.0 * (a[2] - c * c), c * c - a[1] * c + a[2]])
            rows.append(np.concatenate([bz / az[0], az / az[0]]))
    sos = np.array(rows)
    if not np.all(np.isfinite(sos)):  # c = w0 / tan(w0 / 2fs) overflows for an absurdly high fs
        raise BiodynError(
            "fs", fs, f"is too high for a digital {name} filter (its coefficients overflow); resample the signal"
        )
    return sos


def apply_weighting(signal, fs: float, name: str, band_limiting: bool = True, axis: int = -1) -> np.ndarray:
    """Frequency-weight a sampled signal (:func:`scipy.signal.sosfilt`, zero initial state).

    The filter starts at rest, so its transient (a few periods of ``f1``) is part of the
    output; discard the first seconds of short records before judging peaks.

    Parameters
    ----------
    signal : array_like
        Samples, e.g. acceleration in m/s² (rad/s² for We); the weighted output has the
        same unit.
    fs : float
        Sample rate, Hz (see :func:`digital_weighting` for the minimum and the accuracy).
    name : str
        One of :data:`WEIGHTING_NAMES`.
    band_limiting : bool
        Include the band-limiting filters.
    axis : int
        Time axis of ``signal``.

    Returns
    -------
    ndarray
        The weighted signal, same shape.

    Raises
    ------
    BiodynError
        For an unknown weighting, a too-low ``fs``, or samples that are not finite.

    Examples
    --------
    >>> fs = 1000.0
    >>> t = np.arange(0, 20, 1 / fs)
    >>> aw = apply_weighting(np.sin(2 * np.pi * 8.0 * t), fs, "Wk")
    >>> amplitude = np.sqrt(2 * np.mean(aw[5000:] ** 2))  # steady state after 5 s
    >>> bool(abs(amplitude - weighting_factor("Wk", 8.0)) < 0.005)
    True
    """
    sos = digital_weighting(name, fs, band_limiting)
    x = real_array("signal", signal, "the signal's unit (e.g. m/s^2)")
    if not np.all(np.isfinite(x)):
        raise BiodynError("signal", "non-finite samples", "every sample must be a finite number")
    if (
        isinstance(axis, (bool, np.bool_))
        or not isinstance(axis, (int, np.integer))
        or not -x.ndim <= axis < max(x.ndim, 1)
    ):
        raise BiodynError(
            "axis", axis, f"must be the time axis of the signal, an integer from {-x.ndim} to {x.ndim - 1}"
        )
    import scipy.signal  # here, not at import: the names and tables of the weightings need no filters

    return scipy.signal.sosfilt(sos, x, axis=axis)
