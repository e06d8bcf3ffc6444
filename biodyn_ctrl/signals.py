"""Sampled signals in SI units: the :class:`Signal`, column labels with units, the table rule.

A table of samples -- a CSV, Parquet or HDF5 file (:mod:`biodyn_ctrl.exposure.records.signal_files`),
a WAV or UFF record (:mod:`biodyn_ctrl.exposure.records.recorder_files`) -- becomes a
:class:`Signal` by one rule, :func:`from_columns`:

* column labels carry the unit in parentheses or brackets or as a ``_unit`` suffix:
  ``a_z (m/s^2)``, ``a_z [g]``, ``a_z_g``, ``time_s``; :func:`split_label` reads them;
* a time column is named ``time`` or ``t`` (any case), in ``s`` or ``ms``; without a unit
  (``t``, ``time``) it is in seconds; without a time column the sample rate ``fs`` must
  be given (``--fs`` on the command line);
* units are converted to SI here, at the edge, and nowhere else (:data:`UNITS`;
  ``g`` = 9.80665 m/s²); a unit not in :data:`UNITS` is refused with its name;
* time stamps must increase uniformly within :data:`TIME_RTOL` of the step; at least two
  samples; every value finite.

Every defect raises :class:`~biodyn_ctrl.errors.BiodynError` naming the field (a
:class:`~biodyn_ctrl.errors.InputFileError`, message starting with the file name, for
files).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from biodyn_ctrl.errors import BiodynError, InputFileError, did_you_mean
from biodyn_ctrl.validation import sample_rate

if TYPE_CHECKING:  # pandas is imported by Signal.data only: reading and evaluating a record need none of it
    import pandas as pd

__all__ = [
    "TIME_RTOL",
    "STANDARD_GRAVITY",
    "UNITS",
    "TIME_UNITS",
    "Signal",
    "split_label",
    "parse_label",
    "from_array",
    "from_columns",
]

#: Largest accepted deviation of a time step from the mean step, relative to the step.
TIME_RTOL = 1e-3

#: Standard acceleration of free fall, m/s² (the ``g`` of a CSV header).
STANDARD_GRAVITY = 9.80665

#: Accepted units: spelling -> (SI unit, factor to SI).
UNITS: dict[str, tuple[str, float]] = {
    **{
        u: ("m/s^2", 1.0)
        for u in ("m/s^2", "m/s2", "m/s²", "m s^-2", "m*s^-2", "m·s^-2", "ms^-2", "ms-2", "ms2", "mps2", "m/s/s")
    },
    **{u: ("m/s^2", 1e-3) for u in ("mm/s^2", "mm/s2", "mm/s²")},
    "g": ("m/s^2", STANDARD_GRAVITY),
    "mg": ("m/s^2", 1e-3 * STANDARD_GRAVITY),
    **{u: ("rad/s^2", 1.0) for u in ("rad/s^2", "rad/s2", "rad/s²")},
    "m/s": ("m/s", 1.0),
    "mm/s": ("m/s", 1e-3),
    "m": ("m", 1.0),
    "mm": ("m", 1e-3),
    "N": ("N", 1.0),
    "kN": ("N", 1e3),
}
#: Units of a time column -> factor to s.
TIME_UNITS = {"s": 1.0, "ms": 1e-3}
_TIME_NAMES = ("time", "t")
_LABEL = re.compile(r"^\s*(?P<name>[^(\[]*?)\s*[(\[]\s*(?P<unit>[^)\]]*?)\s*[)\]]\s*$")


@dataclass(frozen=True, eq=False, init=False)
class Signal:
    """A uniformly sampled multi-channel signal in SI units.

    Parameters
    ----------
    fs : float
        Sample rate, Hz.
    data : mapping of str to 1-D array, or pandas.DataFrame
        One column per channel (named without the unit, e.g. ``"a_z"``), values in SI.
    units : dict, optional
        Column name -> SI unit.
    t0 : float
        Time of the first sample, s.
    source : str
        File name, or ``"<array>"``.

    Attributes
    ----------
    fs : float
        Sample rate, Hz.
    names : tuple of str
        The channels' names, in order.
    data : pandas.DataFrame
        One column per channel, values in SI. Made on first use from the columns: reading
        a record and evaluating it (:meth:`column`) needs no pandas (issue 19, start-up).
    units : dict
        Column name -> SI unit (``"m/s^2"``, ``"rad/s^2"``, ``"m/s"``, ``"m"``, ``"N"``).
    t0 : float
        Time of the first sample, s.
    source : str
        File name, or ``"<array>"``.
    """

    fs: float
    units: dict
    t0: float
    source: str

    def __init__(self, fs: float, data, units: dict | None = None, t0: float = 0.0, source: str = "<array>"):
        columns = frame = None
        if isinstance(data, Mapping):
            columns = {}
            for name, values in data.items():
                view = np.asarray(values, dtype=float).view()
                view.flags.writeable = False  # as pandas' copy-on-write gives it; the caller's array stays as it was
                columns[str(name)] = view
        else:
            frame = data
        for name, value in (("fs", fs), ("units", {} if units is None else units), ("t0", t0), ("source", source)):
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_columns", columns)
        object.__setattr__(self, "_frame", frame)

    @property
    def data(self) -> pd.DataFrame:
        """The samples as a :class:`pandas.DataFrame`, one column per channel (SI units)."""
        if self._frame is None:
            import pandas as pd

            object.__setattr__(self, "_frame", pd.DataFrame(self._columns))
        return self._frame

    @property
    def names(self) -> tuple[str, ...]:
        """The channels' names, in order.

        Examples
        --------
        >>> from_array([[0.0, 1.0], [2.0, 3.0]], fs=10.0, names=["a_x", "a_z"]).names
        ('a_x', 'a_z')
        """
        return tuple(self._columns) if self._frame is None else tuple(str(c) for c in self._frame.columns)

    @property
    def n_samples(self) -> int:
        """Number of samples."""
        if self._frame is not None:
            return len(self._frame)
        return len(next(iter(self._columns.values()))) if self._columns else 0

    @property
    def duration(self) -> float:
        """Record length ``n / fs``, s."""
        return self.n_samples / self.fs

    @property
    def time(self) -> np.ndarray:
        """Sample times, s."""
        return self.t0 + np.arange(self.n_samples) / self.fs

    def column(self, name: str) -> np.ndarray:
        """The samples of one channel (SI units).

        Parameters
        ----------
        name : str
            Channel name without the unit, e.g. ``"a_z"``.

        Returns
        -------
        ndarray
            The samples, in the unit ``units[name]`` (read-only).

        Raises
        ------
        BiodynError
            If there is no such column.

        Examples
        --------
        >>> s = from_array([[0.0, 1.0], [2.0, 3.0]], fs=10.0, names=["a_x", "a_z"])
        >>> s.column("a_z").tolist()
        [1.0, 3.0]
        """
        names = self.names
        if name not in names:
            raise BiodynError(
                "column",
                name,
                f"not in {self.source}; {did_you_mean(name, names)}columns are {', '.join(names)}",
            )
        if self._frame is not None:
            return self._frame[name].to_numpy(dtype=float)
        return self._columns[name]


def split_label(label) -> tuple[str, str | None]:
    """Split a column label into its name and unit, if it has one.

    The unit is what stands in parentheses or brackets at the end (``a_z (m/s^2)``,
    ``t [s]``), or after the last underscore when that is a known unit
    (``a_z_g``, ``time_s``, ``a_x_ms2``; see :data:`UNITS` and :data:`TIME_UNITS`).

    Parameters
    ----------
    label : str
        The header cell.

    Returns
    -------
    name : str
    unit : str or None
        Exactly as written (not yet validated); None without a unit.

    Examples
    --------
    >>> split_label("a_z [g]"), split_label("time_s"), split_label("a_x_ms2"), split_label("a_z")
    (('a_z', 'g'), ('time', 's'), ('a_x', 'ms2'), ('a_z', None))
    """
    text = str(label).strip()
    match = _LABEL.match(text)
    if match and match.group("name"):
        return match.group("name"), match.group("unit")
    name, sep, suffix = text.rpartition("_")
    if sep and name and (suffix in UNITS or suffix in TIME_UNITS):
        return name, suffix
    return text, None


def parse_label(label: str) -> tuple[str, str]:
    """Split a column label such as ``"a_z (m/s^2)"``, ``"t [s]"`` or ``"a_z_g"`` into name and unit.

    Parameters
    ----------
    label : str
        The header cell.

    Returns
    -------
    name, unit : str
        The unit exactly as written (not yet validated).

    Raises
    ------
    BiodynError
        If the label has no unit (see :func:`split_label`).

    Examples
    --------
    >>> parse_label("a_z [g]")
    ('a_z', 'g')
    >>> parse_label(" time (s) ")
    ('time', 's')
    """
    name, unit = split_label(label)
    if unit is None or not name:
        raise BiodynError("column", label, "header needs a name and a unit, e.g. 'a_z (m/s^2)', 'a_z [g]' or 'a_z_g'")
    return name, unit


def _si(unit: str, column: str, source: str) -> tuple[str, float]:
    if unit not in UNITS:
        reason = f"unknown unit; use one of {', '.join(sorted(set(UNITS)))}"
        if source == "<array>":
            raise BiodynError(f"unit of {column!r}", unit, reason)
        raise InputFileError(source, f"unit of {column!r}", unit, reason)
    return UNITS[unit]


def from_array(samples, fs: float, names=None, units=None, t0: float = 0.0) -> Signal:
    """A :class:`Signal` from an array of samples.

    Parameters
    ----------
    samples : array_like, shape (n,) or (n, channels)
        Samples, one row per time step.
    fs : float
        Sample rate, Hz.
    names : sequence of str, optional
        Channel names; default ``"a"`` for one channel, ``"a_1", "a_2", ...`` otherwise.
    units : sequence of str, optional
        Unit per channel (any spelling in :data:`UNITS`); default ``"m/s^2"``. Values are
        converted to SI (e.g. ``"g"`` multiplies by 9.80665).
    t0 : float
        Time of the first sample, s.

    Returns
    -------
    Signal

    Raises
    ------
    BiodynError
        For a bad ``fs``, fewer than 2 samples, non-finite samples, a wrong number of
        names or units, or an unknown unit.

    Examples
    --------
    >>> s = from_array([0.0, 0.5, 1.0], fs=100.0, units=["g"])
    >>> s.units, round(s.duration, 3), float(s.column("a")[2])
    ({'a': 'm/s^2'}, 0.03, 9.80665)
    """
    rate = sample_rate(fs)
    x = np.asarray(samples, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or x.shape[0] < 2:
        raise BiodynError(
            "samples", f"shape {np.shape(samples)}", "need at least 2 samples (rows) of 1 or more channels"
        )
    if not np.all(np.isfinite(x)):
        row = int(np.argwhere(~np.isfinite(x))[0, 0])
        raise BiodynError("samples", f"row {row}", "every sample must be finite (no NaN or inf)")
    m = x.shape[1]
    names = list(names) if names is not None else (["a"] if m == 1 else [f"a_{i + 1}" for i in range(m)])
    units = list(units) if units is not None else ["m/s^2"] * m
    if len(names) != m or len(units) != m:
        raise BiodynError("names/units", (names, units), f"need one name and one unit for each of the {m} channels")
    columns, si_units = {}, {}
    for i, (name, unit) in enumerate(zip(names, units)):
        si, factor = _si(unit, name, "<array>")
        columns[name] = x[:, i] * factor
        si_units[name] = si
    return Signal(fs=rate, data=columns, units=si_units, t0=float(t0))


def _time_column(labels: list[str], where: str) -> tuple[int | None, float]:
    """Index of the time column (None without one) and its factor to s."""
    for i, label in enumerate(labels):
        name, unit = split_label(label)
        if name.strip().lower() in _TIME_NAMES:
            if unit is None:
                return i, 1.0  # 't' or 'time' without a unit: seconds
            if unit not in TIME_UNITS:
                raise InputFileError(where, f"unit of {label!r}", unit, "time must be in s or ms")
            return i, TIME_UNITS[unit]
    return None, 1.0


def _time_rate(t: np.ndarray, label: str, factor: float, where: str) -> float:
    """The sample rate of uniformly increasing time stamps (s), checked."""
    steps = np.diff(t)
    nominal = (t[-1] - t[0]) / (len(t) - 1)
    if nominal <= 0 or np.any(steps <= 0):
        row = int(np.argmax(steps <= 0)) + 1 if np.any(steps <= 0) else 1
        raise InputFileError(
            where,
            f"column {label!r}",
            float(t[row] / factor),
            f"time stamps must increase; data row {row + 1} does not",
        )
    deviation = np.abs(steps - nominal)
    if np.any(deviation > TIME_RTOL * nominal):
        row = int(np.argmax(deviation)) + 1
        raise InputFileError(
            where,
            f"column {label!r}",
            float(t[row] / factor),
            f"time stamps are not uniform: step {steps[row - 1]:.6g} s at data row {row + 1} differs from "
            f"the mean step {nominal:.6g} s by more than {TIME_RTOL:.1%} (missing or irregular samples)",
        )
    return float(1.0 / nominal)


def from_columns(columns, where: str, fs: float | None = None, units: dict | None = None) -> Signal:
    """A :class:`Signal` from labelled columns of numbers: the one rule for every table format.

    Parameters
    ----------
    columns : mapping
        Label -> 1-D array of finite floats (equal lengths), in file order. Labels carry
        their units (:func:`split_label`) unless ``units`` gives them.
    where : str
        The file, for messages.
    fs : float, optional
        Sample rate, Hz: required without a time column; with one, it must agree with the
        time stamps (within :data:`TIME_RTOL`).
    units : mapping, optional
        Label -> unit for labels that carry none (e.g. an HDF5 dataset's ``unit``
        attribute).

    Returns
    -------
    Signal
        Channels in SI, named without their units; ``t0`` the first time stamp (0 without
        a time column).

    Raises
    ------
    InputFileError
        For fewer than 2 samples, no time column and no ``fs``, a time unit other than s
        or ms, irregular time stamps, an ``fs`` that disagrees with them, a column without
        a unit, an unknown unit, two columns of one name, or no signal column.

    Examples
    --------
    >>> s = from_columns({"a_z [g]": np.array([0.0, 0.1, 0.0])}, "<doc>", fs=500.0)
    >>> s.fs, s.units, round(float(s.column("a_z")[1]), 5)
    (500.0, {'a_z': 'm/s^2'}, 0.98067)
    """
    labels = [str(label) for label in columns]
    values = {str(label): np.asarray(v, dtype=float) for label, v in columns.items()}
    n = min((v.size for v in values.values()), default=0)
    if n < 2:
        raise InputFileError(where, "samples", n, "need at least 2 rows of samples")
    t_index, t_factor = _time_column(labels, where)
    if t_index is None:
        if fs is None:
            raise InputFileError(
                where,
                "time column",
                "missing",
                "add a column headed 'time (s)' or 't [s]', or give the sample rate (--fs)",
            )
        rate, t0 = sample_rate(fs), 0.0
    else:
        t = values[labels[t_index]] * t_factor
        rate, t0 = _time_rate(t, labels[t_index], t_factor, where), float(t[0])
        if fs is not None and abs(sample_rate(fs) - rate) > TIME_RTOL * rate:
            raise InputFileError(
                where, "fs", fs, f"disagrees with the time column ({rate:.6g} Hz); give one or the other"
            )
    data, si_units = {}, {}
    for i, label in enumerate(labels):
        if i == t_index:
            continue
        name, unit = split_label(label)
        if unit is None and units is not None:
            unit = units.get(label)
        if not unit:
            raise InputFileError(
                where,
                "column",
                label,
                "header needs a unit, e.g. 'a_z (m/s^2)', 'a_z [g]' or 'a_z_g', "
                "or give the unit of the columns without one (unit=, --unit)",
            )
        si, factor = _si(unit, label, where)
        if name in data:
            raise InputFileError(where, "column", label, f"a second column named {name!r}; names must differ")
        data[name] = values[label] * factor
        si_units[name] = si
    if not data:
        raise InputFileError(where, "columns", labels, "no signal column beside the time column")
    return Signal(fs=rate, data=data, units=si_units, t0=t0, source=where)
