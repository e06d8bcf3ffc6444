"""Measured records from files: CSV (also gzipped), Parquet and HDF5 tables, WAV and UFF via :func:`read_signal`.

:func:`read_signal` picks the reader by the file's suffix:

========================  =====================================================
``.csv``, ``.txt``,       :func:`read_csv` -- a header row of labels with units
``.csv.gz``               (:func:`biodyn_ctrl.signals.split_label`), one
                          row per sample; ``#`` starts a comment line
``.parquet``, ``.pq``     :func:`read_parquet` -- the same labels as column names
                          (pyarrow, a dependency)
``.h5``, ``.hdf5``        :func:`read_hdf5` -- one 1-D dataset per column, the unit
                          in the name or a ``unit`` attribute, the rate in a time
                          dataset or an ``fs`` attribute (h5py: the ``files``
                          extra, ``pip install 'biodyn_ctrl[files]'``)
``.wav``                  :func:`biodyn_ctrl.exposure.records.recorder_files.read_wav`
                          (with a calibration)
``.uff``, ``.unv``        :func:`biodyn_ctrl.exposure.records.recorder_files.read_uff`
                          (type 58 time responses)
========================  =====================================================

The table formats share one rule for time, units and sample rate
(:func:`biodyn_ctrl.signals.from_columns`); a file without a time column needs
``fs``, and labels without a unit (``ax``, ``time``) take ``unit`` (time columns are in s).
A CSV file without a header row -- its first line is numbers -- has the columns ``ch1``,
``ch2``, ...; it needs ``unit`` and ``fs``. Every defect -- a missing, empty, truncated or corrupted file, a bad cell, a
missing or unknown unit, irregular time stamps -- raises
:class:`~biodyn_ctrl.errors.InputFileError` whose message starts with the file name,
never another exception.
"""

from __future__ import annotations

import importlib
import re
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from biodyn_ctrl.errors import BiodynError, InputFileError
from biodyn_ctrl.exposure.records.csv_tables import bad_cell, csv_columns, csv_text, first_record, header_labels
from biodyn_ctrl.signals import UNITS, Signal, from_columns

if TYPE_CHECKING:  # pandas is imported by the Parquet reader only: CSV files are read without it
    import pandas as pd

__all__ = [
    "SUFFIXES",
    "EXAMPLES",
    "example_file",
    "file_format",
    "read_signal",
    "read_csv",
    "read_parquet",
    "read_hdf5",
]

#: File suffixes -> format name.
SUFFIXES = {
    ".csv": "csv",
    ".txt": "csv",
    ".csv.gz": "csv",
    ".parquet": "parquet",
    ".pq": "parquet",
    ".h5": "hdf5",
    ".hdf5": "hdf5",
    ".hdf": "hdf5",
    ".wav": "wav",
    ".uff": "uff",
    ".unv": "uff",
}

#: The example measurements shipped in ``biodyn_ctrl/data/measurements`` (synthetic; made by
#: ``tools/make_example_measurements.py``).
EXAMPLES = ("tractor_field.csv.gz", "tractor_road.csv.gz")

_RATE_ATTRIBUTES = ("fs", "sample_rate", "sampling_rate", "fs_hz")
_UNIT_ATTRIBUTES = ("unit", "units")
_NUMBER = re.compile(r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\.\d+)?\s*$")  # a repeat gets .1


def _unit(unit) -> str | None:
    """The ``unit`` option checked: None or a spelling of :data:`~biodyn_ctrl.signals.UNITS`."""
    if unit is not None and (not isinstance(unit, str) or unit not in UNITS):
        raise BiodynError("unit", unit, f"unknown unit; use one of {', '.join(sorted(set(UNITS)))}")
    return unit


def _labels_units(labels, unit: str | None) -> dict | None:
    return None if unit is None else {str(label): unit for label in labels}


def _existing(path) -> tuple[Path, str]:
    path = Path(path)
    where = str(path)
    if not path.is_file():
        raise InputFileError(where, "file", where, "does not exist or is not a file")
    return path, where


def example_file(name: str = "tractor_field.csv.gz") -> Path:
    """The path of an example measurement shipped with the package.

    Both are **synthetic** tri-axial tractor-seat records at 500 Hz (``time (s)``,
    ``a_x``, ``a_y``, ``a_z`` in m/s²): ``tractor_field.csv.gz``, 60 s across a field
    with two jolts, z with gravity left in by a DC-coupled accelerometer;
    ``tractor_road.csv.gz``, 30 s on a farm road, smooth.

    Parameters
    ----------
    name : str
        One of :data:`EXAMPLES`.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    BiodynError
        For another name.

    Examples
    --------
    >>> example_file().name
    'tractor_field.csv.gz'
    """
    from biodyn_ctrl.errors import BiodynError

    if name not in EXAMPLES:
        raise BiodynError("name", name, f"choose one of {', '.join(EXAMPLES)}")
    from importlib import resources

    return Path(str(resources.files("biodyn_ctrl").joinpath(f"data/measurements/{name}")))


def file_format(path) -> str:
    """The format of a signal file from its suffix (``"csv"``, ``"parquet"``, ``"hdf5"``, ``"wav"``, ``"uff"``).

    Examples
    --------
    >>> file_format("seat.csv.gz"), file_format("run.UFF")
    ('csv', 'uff')
    """
    name = Path(path).name.lower()
    for suffix in sorted(SUFFIXES, key=len, reverse=True):
        if name.endswith(suffix):
            return SUFFIXES[suffix]
    raise InputFileError(
        str(path),
        "suffix",
        Path(path).suffix or "none",
        f"unknown signal file format; use one of {', '.join(SUFFIXES)}",
    )


def read_signal(path, *, fs: float | None = None, calibration=None, names=None, unit: str | None = None) -> Signal:
    """Read a measured record from any supported file (the format from the suffix).

    Parameters
    ----------
    path : str or pathlib.Path
        The file; see the module's table of formats.
    fs : float, optional
        Sample rate, Hz, for a table without a time column (CSV, Parquet, HDF5).
    calibration : str or tuple, optional
        WAV only: see :func:`biodyn_ctrl.exposure.records.recorder_files.parse_calibration`.
    names : sequence of str, optional
        WAV only: channel names (default ``ch1, ch2, ...``).
    unit : str, optional
        Tables only (CSV, Parquet, HDF5): the unit of the columns whose labels carry none
        (``ax``, ``ch1`` of a CSV file without a header), e.g. ``"m/s^2"`` or ``"g"``; a
        label's own unit always wins.

    Returns
    -------
    Signal

    Raises
    ------
    BiodynError
        For an unknown ``unit``.
    InputFileError
        For an unknown suffix, an option that does not apply to the format, and every
        defect of the file (see the readers).

    Examples
    --------
    >>> import tempfile, os
    >>> p = os.path.join(tempfile.mkdtemp(), "s.csv")
    >>> _ = open(p, "w").write("a_z_g\\n0.0\\n0.1\\n0.0\\n")
    >>> read_signal(p, fs=500.0).units
    {'a_z': 'm/s^2'}
    """
    kind = file_format(path)
    where = str(path)
    unit = _unit(unit)
    if kind != "wav":
        for flag, value in (("calibration", calibration), ("names", names)):
            if value is not None:
                raise InputFileError(where, flag, value, "applies to WAV files only (the others carry their units)")
    if kind in ("wav", "uff") and fs is not None:
        raise InputFileError(where, "fs", fs, f"a {kind.upper()} file carries its sample rate; leave fs out")
    if kind in ("wav", "uff") and unit is not None:
        reason = "the calibration gives the unit" if kind == "wav" else "a UFF file carries its units"
        raise InputFileError(where, "unit", unit, f"applies to CSV, Parquet and HDF5 tables only; {reason}")
    if kind == "csv":
        return read_csv(path, fs=fs, unit=unit)
    if kind == "parquet":
        return read_parquet(path, fs=fs, unit=unit)
    if kind == "hdf5":
        return read_hdf5(path, fs=fs, unit=unit)
    from biodyn_ctrl.exposure.records.recorder_files import read_uff, read_wav

    if kind == "wav":
        return read_wav(path, calibration, names=names)
    return read_uff(path)


def _numbers(frame: pd.DataFrame, where: str, offset: int = 2) -> dict:
    """Each column of a table (a Parquet file's) as finite floats, or a message naming the cell."""
    import pandas as pd

    values = {}
    for label in frame.columns:
        cells = frame[label].astype(str).str.strip()
        numbers = pd.to_numeric(cells, errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(numbers)
        if bad.any():
            row = int(np.argmax(bad))
            raise bad_cell(where, str(label), row, cells.iloc[row], offset)
        values[str(label)] = numbers
    return values


def read_csv(path, *, fs: float | None = None, unit: str | None = None) -> Signal:
    """Read a CSV file of samples: a header row of labels with units, one row per sample.

    A file whose first line holds numbers has no header: its columns are ``ch1``, ``ch2``,
    ... in ``unit``, sampled at ``fs`` (both needed).

    Parameters
    ----------
    path : str or pathlib.Path
        The file (``.csv``, ``.txt`` or gzipped ``.csv.gz``). Lines starting with ``#``
        are comments.
    fs : float, optional
        Sample rate, Hz, for a file without a time column.
    unit : str, optional
        The unit of the columns whose labels carry none, and of every column of a file
        without a header.

    Returns
    -------
    Signal
        Channels in SI; ``fs`` from the mean time step (or ``fs``); ``t0`` the first time
        stamp.

    Raises
    ------
    InputFileError
        (message starting with the file name) for a missing, empty or unreadable file, a
        header without units (and no ``unit``), no header and no ``unit``, an unknown
        unit, no time column and no ``fs``, a non-numeric or empty (NaN) cell, time stamps
        that do not increase uniformly within :data:`~biodyn_ctrl.signals.TIME_RTOL`,
        or fewer than 2 samples.

    Examples
    --------
    >>> import tempfile, os
    >>> p = os.path.join(tempfile.mkdtemp(), "s.csv")
    >>> _ = open(p, "w").write("time (s),a_z [g]\\n0.00,0.1\\n0.01,0.2\\n0.02,0.1\\n")
    >>> s = read_csv(p)
    >>> round(s.fs, 6), s.units, round(float(s.column("a_z")[1]), 5)
    (100.0, {'a_z': 'm/s^2'}, 1.96133)
    >>> _ = open(p, "w").write("0.1,0.0,9.9\\n0.2,0.1,9.7\\n")   # no header
    >>> read_csv(p, fs=500.0, unit="m/s^2").units
    {'ch1': 'm/s^2', 'ch2': 'm/s^2', 'ch3': 'm/s^2'}
    """
    path, where = _existing(path)
    unit = _unit(unit)
    text = csv_text(path, where)
    first = first_record(text, where)
    labels = header_labels(first.fields)
    if all(_NUMBER.match(label) for label in labels):
        if unit is None:
            raise InputFileError(
                where,
                "header",
                ",".join(labels),
                "the first line holds numbers, not column labels: a file without a header needs "
                "the unit of its columns (unit=, --unit m/s^2) and its sample rate (fs=, --fs)",
            )
        names = [f"ch{i + 1}" for i in range(len(labels))]
        columns = csv_columns(text, first, names, where, header=False)
        return from_columns(columns, where, fs=fs, units=_labels_units(names, unit))
    columns = csv_columns(text, first, labels, where, header=True)
    return from_columns(columns, where, fs=fs, units=_labels_units(labels, unit))


def _optional(module: str, what: str, where: str):
    try:
        return importlib.import_module(module)
    except ImportError:
        hint = "pip install 'biodyn_ctrl[files]'" if module == "h5py" else "reinstall biodyn_ctrl (a dependency)"
        raise InputFileError(where, "file", what, f"reading {what} needs {module}: {hint}") from None


def read_parquet(path, *, fs: float | None = None, unit: str | None = None) -> Signal:
    """Read a Parquet table of samples (column names are labels with units, as in a CSV header).

    Parameters
    ----------
    path : str or pathlib.Path
    fs : float, optional
        Sample rate, Hz, for a table without a time column.
    unit : str, optional
        The unit of the columns whose names carry none.

    Returns
    -------
    Signal

    Raises
    ------
    InputFileError
        For a missing or unreadable file, pyarrow not installed, a non-numeric column,
        a missing value, and the defects of :func:`~biodyn_ctrl.signals.from_columns`.
    """
    path, where = _existing(path)
    unit = _unit(unit)
    _optional("pyarrow", "Parquet", where)
    import pandas as pd

    try:
        frame = pd.read_parquet(path)
    except Exception as exc:  # pyarrow raises its own errors for broken files
        raise InputFileError(
            where, "file", "unreadable", f"not a Parquet table ({type(exc).__name__}: {exc})".replace("\n", " ")
        ) from None
    return from_columns(_numbers(frame, where, offset=1), where, fs=fs, units=_labels_units(frame.columns, unit))


def read_hdf5(path, *, fs: float | None = None, group: str = "/", unit: str | None = None) -> Signal:
    """Read an HDF5 file of samples: each 1-D dataset of ``group`` is one column.

    A dataset's name is its label (``"a_z (m/s^2)"``, ``"time_s"``), or its unit is in a
    ``unit`` (or ``units``) attribute. The sample rate comes from a time dataset, or an
    ``fs`` (``sample_rate``, ``sampling_rate``) attribute of the group or file, in Hz, or
    from ``fs``.

    Parameters
    ----------
    path : str or pathlib.Path
    fs : float, optional
        Sample rate, Hz, when the file has neither a time dataset nor a rate attribute.
    group : str
        The group holding the datasets (default the root).
    unit : str, optional
        The unit of the datasets with none in their name or attributes.

    Returns
    -------
    Signal

    Raises
    ------
    InputFileError
        For a missing or unreadable file, h5py not installed, a missing group, no 1-D
        datasets, datasets of different lengths, and the defects of
        :func:`~biodyn_ctrl.signals.from_columns`.
    """
    path, where = _existing(path)
    unit = _unit(unit)
    h5py = _optional("h5py", "HDF5", where)
    try:
        with h5py.File(path, "r") as handle:
            if group not in handle:
                raise InputFileError(where, "group", group, "not in the file")
            node = handle[group]
            columns, units = {}, {}
            for name, item in node.items():
                if isinstance(item, h5py.Dataset) and item.ndim == 1 and item.dtype.kind in "fiu":
                    columns[name] = np.asarray(item[()], dtype=float)
                    for attribute in _UNIT_ATTRIBUTES:
                        if attribute in item.attrs:
                            value = item.attrs[attribute]
                            units[name] = value.decode() if isinstance(value, bytes) else str(value)
            attrs = {**dict(handle.attrs), **dict(node.attrs)}
    except InputFileError:
        raise
    except Exception as exc:  # h5py raises OSError, KeyError, ValueError ... for broken files
        raise InputFileError(
            where, "file", "unreadable", f"not an HDF5 file ({type(exc).__name__}: {exc})".replace("\n", " ")
        ) from None
    if not columns:
        raise InputFileError(where, "datasets", group, "no 1-D numeric datasets (one per column) in the group")
    lengths = {name: v.size for name, v in columns.items()}
    if len(set(lengths.values())) > 1:
        raise InputFileError(where, "datasets", lengths, "the columns have different lengths")
    for name, v in columns.items():
        if not np.all(np.isfinite(v)):
            row = int(np.argmax(~np.isfinite(v)))
            raise InputFileError(
                where, f"dataset {name!r}", "NaN or inf", f"missing value at index {row}; fill or cut the gap"
            )
    if fs is None:
        for attribute in _RATE_ATTRIBUTES:
            if attribute in attrs:
                try:
                    fs = float(np.asarray(attrs[attribute]).reshape(-1)[0])
                except (TypeError, ValueError, IndexError):
                    raise InputFileError(
                        where, f"attribute {attribute!r}", attrs[attribute], "must be a number in Hz"
                    ) from None
                break
    return from_columns(columns, where, fs=fs, units={**(_labels_units(columns, unit) or {}), **units})
