"""Checks of user input shared by several modules: numbers, sample rates, frequencies, figure paths.

Each check returns the value converted (``float``, :class:`numpy.ndarray`, :class:`pathlib.Path`)
or raises :class:`~biodyn_ctrl.errors.BiodynError` naming the field, the value and the fix.
Units are the caller's: a sample rate in Hz, other quantities in the ``unit`` passed in.

A number is refused when it is a boolean (``True`` is not a mass), text (``"68.44"``; a
number that came quoted from a file must not bypass its unit conversion), complex, too
large for a float (a 400-digit integer) or not finite. Frequency grids are bounded here,
once for every entry point: at most :data:`MAX_FREQUENCIES` frequencies, none above
:data:`MAX_FREQUENCY_HZ`, refused before anything is allocated.
"""

from __future__ import annotations

import math
import numbers
import sys
from pathlib import Path

import numpy as np

from biodyn_ctrl.errors import BiodynError

__all__ = [
    "check_signal_name",
    "FIGURE_SUFFIXES",
    "WHOLE_BODY_BAND_HZ",
    "MAX_FREQUENCIES",
    "MAX_FREQUENCY_HZ",
    "finite_number",
    "real_array",
    "sample_rate",
    "positive_array",
    "frequency_count",
    "frequencies_hz",
    "figure_path",
]

#: File suffixes the plotting functions can save to.
FIGURE_SUFFIXES = (".png", ".svg", ".pdf")

#: The whole-body vibration band of ISO 2631-1, 0.5-80 Hz: the default frequency range of a
#: body model's Bode plots and frequency-response exports (its ``frequency_band_hz``).
WHOLE_BODY_BAND_HZ = (0.5, 80.0)

#: The most frequencies one grid or one response may hold. Responses are evaluated at every
#: frequency at once (one batched solve), so memory grows as frequencies × states²: 20 000
#: frequencies of the 30-state standing body take about 1 GB.
MAX_FREQUENCIES = 20_000

#: The highest frequency accepted, in Hz: above it ω² = (2πf)² overflows a float.
MAX_FREQUENCY_HZ = math.sqrt(sys.float_info.max) / (2.0 * math.pi)


def _is_bool(value: object) -> bool:
    return isinstance(value, (bool, np.bool_))


def is_number(value: object) -> bool:
    """A real number, Python's or NumPy's (``np.float32(2.0)``, ``np.int64(1)``), not a boolean.

    The test for hand-written checks, so that a NumPy scalar is taken wherever a Python number is.

    Examples
    --------
    >>> is_number(np.float32(2.0)), is_number(np.int64(1)), is_number(2), is_number(True), is_number("2")
    (True, True, True, False, False)
    """
    return isinstance(value, numbers.Real) and not _is_bool(value)


def is_whole_number(value: object) -> bool:
    """An integer, Python's or NumPy's (``np.int64(3)``), not a boolean.

    Examples
    --------
    >>> is_whole_number(np.int64(3)), is_whole_number(3), is_whole_number(3.0), is_whole_number(np.True_)
    (True, True, False, False)
    """
    return isinstance(value, numbers.Integral) and not _is_bool(value)


def _too_large(value: object) -> str:
    text = str(value) if isinstance(value, int) and value.bit_length() < 20000 else f"<{type(value).__name__}>"
    return f"{text[:12]}… ({len(text)} digits)" if len(text) > 15 else text


def finite_number(field: str, value: object, unit: str, *, positive: bool = False, allow_zero: bool = True) -> float:
    """A real, finite number as a float, refusing booleans, text, complex numbers and overflow.

    Parameters
    ----------
    field : str
        The name to report, e.g. ``"truncation"`` or ``"masses['head']"``.
    value : object
        The number: a Python or NumPy integer or float (a 0-d array too).
    unit : str
        Its unit, for the message (``"kg"``, ``"N/m"``; ``""`` for a pure number).
    positive : bool
        Refuse negative numbers (and zero, unless ``allow_zero``).
    allow_zero : bool
        With ``positive``, accept zero.

    Returns
    -------
    float

    Raises
    ------
    BiodynError
        Naming ``field`` and the value.

    Examples
    --------
    >>> finite_number("mass", 2, "kg")
    2.0
    >>> finite_number("mass", True, "kg")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: mass = True: must be a number in kg, not a boolean
    >>> finite_number("mass", "68.44", "kg")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: mass = '68.44': must be a number in kg, not text (write it without quotes)
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    in_unit = f" in {unit}" if unit else ""
    if _is_bool(value):
        raise BiodynError(field, value, f"must be a number{in_unit}, not a boolean")
    if isinstance(value, (str, bytes)):
        raise BiodynError(field, value, f"must be a number{in_unit}, not text (write it without quotes)")
    if not isinstance(value, numbers.Real):
        raise BiodynError(field, value, f"must be a real number{in_unit}")
    try:
        number = float(value)
    except OverflowError:
        raise BiodynError(field, _too_large(value), f"is too large for a floating-point number{in_unit}") from None
    if not math.isfinite(number):
        raise BiodynError(field, value, f"must be a finite number{in_unit}")
    if positive and (number < 0.0 or (number == 0.0 and not allow_zero)):
        kind = "non-negative" if allow_zero else "positive"
        raise BiodynError(field, value, f"must be {kind}" + (f" (in {unit})" if unit else ""))
    return number


def _has_bool(value: object, depth: int = 0) -> bool:
    if isinstance(value, (list, tuple)) and depth < 3:
        return any(_has_bool(item, depth + 1) for item in value)
    return _is_bool(value)


def real_array(field: str, value: object, unit: str) -> np.ndarray:
    """Real numbers as a float array, refusing booleans, text, complex values and overflow.

    Non-finite values are let through (NaN may stand for "missing"); the caller decides.

    Parameters
    ----------
    field : str
        The name to report.
    value : float or array_like
        The numbers, in ``unit``.
    unit : str
        Their unit, for the message.

    Returns
    -------
    numpy.ndarray
        Floats, the shape of ``value``.

    Raises
    ------
    BiodynError
        Naming ``field``.

    Examples
    --------
    >>> real_array("f", [1, 2.5], "Hz").tolist()
    [1.0, 2.5]
    >>> real_array("f", ["1", "2"], "Hz")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: f = ['1', '2']: must be a number (or an array of numbers) in Hz, not text
    """
    numbers_in = "must be a number (or an array of numbers)" + (f" in {unit}" if unit else "")
    if isinstance(value, (str, bytes)):
        raise BiodynError(field, value, f"{numbers_in}, not text")
    if _has_bool(value):
        raise BiodynError(field, value, f"{numbers_in}, not booleans")
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError):  # ragged nesting
        raise BiodynError(field, value, f"{numbers_in}; nested lists must be regular") from None
    kind = raw.dtype.kind
    if kind == "b":
        raise BiodynError(field, value, f"{numbers_in}, not booleans")
    if kind in "USa":
        raise BiodynError(field, value, f"{numbers_in}, not text")
    if kind == "c":
        raise BiodynError(field, value, f"{numbers_in}, real, not complex")
    if kind in "iuf":
        return raw.astype(float, copy=False)
    try:
        return np.asarray(raw, dtype=float)
    except OverflowError:
        raise BiodynError(
            field, "a number too large", f"is too large for a floating-point number (in {unit})"
        ) from None
    except (TypeError, ValueError):
        raise BiodynError(field, value, numbers_in) from None


def sample_rate(fs: object) -> float:
    """A sample rate in Hz as a positive finite float.

    Parameters
    ----------
    fs : object
        The sample rate, Hz.

    Returns
    -------
    float
        ``fs`` in Hz.

    Raises
    ------
    BiodynError
        If ``fs`` is not a number, or not positive and finite.

    Examples
    --------
    >>> sample_rate("250")
    250.0
    >>> sample_rate(0.0)
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: fs = 0.0: sample rate must be positive and finite, in Hz
    """
    if _is_bool(fs):
        raise BiodynError("fs", fs, "sample rate must be a number in Hz, not a boolean")
    try:
        rate = float(fs)  # type: ignore[arg-type]
    except (TypeError, ValueError, OverflowError):
        raise BiodynError("fs", fs, "sample rate must be a number in Hz") from None
    if not math.isfinite(rate) or rate <= 0:
        raise BiodynError("fs", fs, "sample rate must be positive and finite, in Hz")
    return rate


def positive_array(
    field: str, value: object, unit: str, *, allow_zero: bool = False, allow_empty: bool = True
) -> np.ndarray:
    """Numbers that must be positive (or non-negative) and finite, as a float array.

    Parameters
    ----------
    field : str
        The name to report, e.g. ``"T"`` or ``"freqs_hz"``.
    value : float or array_like
        The numbers, in ``unit``.
    unit : str
        Their unit, for the message (e.g. ``"s"``, ``"m/s^2"``, ``"Hz"``).
    allow_zero : bool
        Accept zeros (non-negative numbers).
    allow_empty : bool
        Accept an empty array.

    Returns
    -------
    numpy.ndarray
        ``value`` as floats, same shape (0-d for a scalar).

    Raises
    ------
    BiodynError
        If ``value`` is not numbers, is empty (when not allowed), or holds a value that is
        not finite, negative, or zero (when not allowed).

    Examples
    --------
    >>> positive_array("T", [1.0, 2.5], "s").tolist()
    [1.0, 2.5]
    >>> positive_array("a", 0.0, "m/s^2", allow_zero=True).ndim
    0
    >>> positive_array("T", -1.0, "s")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: T = -1.0: must be positive and finite, in s
    """
    if isinstance(value, (str, bytes)):
        raise BiodynError(field, value, f"must be a number in {unit}")
    x = real_array(field, value, unit)
    if not allow_empty and x.size == 0:
        raise BiodynError(field, value, f"must not be empty (values in {unit})")
    if not np.all(np.isfinite(x)) or np.any(x < 0) or (not allow_zero and np.any(x == 0)):
        kind = "non-negative" if allow_zero else "positive"
        raise BiodynError(field, value, f"must be {kind} and finite, in {unit}")
    return x


def frequency_count(field: str, value: object, count: float, *, fix: str = "use fewer frequencies") -> int:
    """Refuse a grid of more than :data:`MAX_FREQUENCIES` frequencies, before it is allocated.

    Parameters
    ----------
    field : str
        The option that asks for the grid (``"step_hz"``, ``"--points"``).
    value : object
        Its value, for the message.
    count : float
        How many frequencies it asks for (may be huge or infinite).
    fix : str
        How to ask for fewer, for the message.

    Returns
    -------
    int
        ``count`` as an integer.

    Raises
    ------
    BiodynError
        For more than :data:`MAX_FREQUENCIES` (or a count that is not finite).

    Examples
    --------
    >>> frequency_count("step", 2.0, 21)
    21
    >>> frequency_count("step", 1e-300, 4e301)
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: step = 1e-300: asks for 4e+301 frequencies, more than the 20000 computed at once; use fewer frequencies
    """
    if not math.isfinite(count) or count > MAX_FREQUENCIES:
        raise BiodynError(
            field, value, f"asks for {count:.3g} frequencies, more than the {MAX_FREQUENCIES} computed at once; {fix}"
        )
    return int(count)


def frequencies_hz(field: str, value: object, *, allow_zero: bool = True, increasing: bool = False) -> np.ndarray:
    """Frequencies in Hz as a 1-D float array: finite, in range, at most :data:`MAX_FREQUENCIES`.

    Parameters
    ----------
    field : str
        The name to report (``"freqs_hz"``).
    value : float or array_like
        One frequency or a sequence, in Hz.
    allow_zero : bool
        Accept 0 Hz (static response); else every frequency must be positive.
    increasing : bool
        Require strictly increasing frequencies.

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``, ``n >= 1``.

    Raises
    ------
    BiodynError
        For text, booleans, an empty or multi-dimensional array, a frequency that is negative
        (or zero), not finite or above :data:`MAX_FREQUENCY_HZ`, too many frequencies, or
        (with ``increasing``) frequencies out of order.

    Examples
    --------
    >>> frequencies_hz("freqs_hz", [0.0, 2.0]).tolist()
    [0.0, 2.0]
    >>> frequencies_hz("freqs_hz", [1e160])
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: freqs_hz = 1e+160: is too high: above 2.13e+153 Hz, w^2 = (2 pi f)^2 overflows
    """
    f = real_array(field, value, "Hz")
    if f.ndim > 1:
        raise BiodynError(field, f"shape {f.shape}", "must be one frequency or a 1-D sequence of them, in Hz")
    f = f.reshape(-1)
    if f.size == 0:
        raise BiodynError(field, value, "must be a non-empty sequence of frequencies in Hz")
    frequency_count(field, f"{f.size} values", f.size, fix="evaluate the response in parts")
    if not np.all(np.isfinite(f)) or np.any(f < 0.0) or (not allow_zero and np.any(f == 0.0)):
        kind = "non-negative" if allow_zero else "positive"
        raise BiodynError(field, value, f"frequencies must be {kind} and finite, in Hz")
    if np.any(f > MAX_FREQUENCY_HZ):
        raise BiodynError(
            field, float(f.max()), f"is too high: above {MAX_FREQUENCY_HZ:.3g} Hz, w^2 = (2 pi f)^2 overflows"
        )
    if increasing and f.size > 1 and np.any(np.diff(f) <= 0.0):
        raise BiodynError(field, value, "frequencies in Hz must be strictly increasing")
    return f


def figure_path(path) -> Path | None:
    """The file a figure is to be saved to, checked for a :data:`FIGURE_SUFFIXES` suffix.

    Parameters
    ----------
    path : str, Path or None
        The file name (``.png``, ``.svg`` or ``.pdf``, any case), or None for no file.

    Returns
    -------
    Path or None
        ``path`` as a :class:`pathlib.Path`; None for None.

    Raises
    ------
    BiodynError
        For another suffix.

    Examples
    --------
    >>> figure_path("out/head.PNG").name, figure_path(None)
    ('head.PNG', None)
    """
    if path is None:
        return None
    path = Path(path)
    if path.suffix.lower() not in FIGURE_SUFFIXES:
        raise BiodynError("path", str(path), f"figure files must end in one of {list(FIGURE_SUFFIXES)}")
    return path


def check_signal_name(field: str, name: str) -> None:
    """Refuse a name python-control cannot take as a signal: it reserves ``"."`` for ``system.signal``.

    Raises
    ------
    BiodynError
        Naming ``field`` and the name, before python-control's own ValueError.

    Examples
    --------
    >>> check_signal_name("masses", "a.b")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: masses = 'a.b': a name may not contain '.' (python-control reads 'system.signal' in it); write it with '_', e.g. 'a_b'
    """
    if "." in str(name):
        raise BiodynError(
            field,
            name,
            "a name may not contain '.' (python-control reads 'system.signal' in it); "
            f"write it with '_', e.g. {str(name).replace('.', '_')!r}",
        )
