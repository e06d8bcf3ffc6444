"""Transfer-function exports read back: JSON, MATLAB ``.mat`` and CSV, every value checked.

The readers of the files :mod:`biodyn_ctrl.dynamics.files.tf_files` writes. A file is read only
when all of it is what an export holds, so a damaged or edited file gives one
:class:`~biodyn_ctrl.errors.InputFileError` that names the file and the place, never a
traceback from deep inside a library, a crash, or a system silently different from the
one exported:

* the file exists, is a file and is not larger than an export can be;
* JSON through :func:`~biodyn_ctrl.mapping_files.parse_mapping` (no duplicate keys,
  bounded nesting), ``.mat`` through
  :func:`~biodyn_ctrl.dynamics.files.matfile_structure.check_structure` before SciPy reads it;
* the format marker and version; signal names that are text, not empty and not repeated;
* matrices ``A, B, C, D`` of consistent shapes, real and finite (no NaN or inf);
* each channel's numbers finite, its input and output among the signals, no channel twice;
* CSV: the header an export writes, rows of as many numbers as columns, frequencies
  positive and strictly increasing, the amplitude column equal to ``|Re + j Im|``, and
  every output/input pair present.
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

import control
import numpy as np
import scipy.io

from biodyn_ctrl.dynamics.files.matfile_structure import MAX_BYTES, check_structure
from biodyn_ctrl.dynamics.frequency_domain.channels import ChannelTF
from biodyn_ctrl.errors import InputFileError
from biodyn_ctrl.mapping_files import parse_mapping
from biodyn_ctrl.validation import MAX_FREQUENCIES

__all__ = ["FORMAT", "VERSION", "read_json", "read_mat", "read_response_csv"]

#: The format marker and version a JSON export carries.
FORMAT = "biodyn_ctrl transfer functions"
VERSION = 1

_COLUMN = re.compile(
    r"^(?P<kind>Re|Im|phase|\|) ?(?P<output>[^/\s|]+)/(?P<input>[^|\s]+)\|? \((?P<unit>[^()]*(\([^()]*\)[^()]*)*)\)$"
)


def _read_bytes(path) -> bytes:
    path = Path(path)
    try:
        if not path.exists():
            raise InputFileError(path, "file", str(path), "does not exist")
        if not path.is_file():
            raise InputFileError(path, "file", str(path), "is not a file")
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise InputFileError(
                path, "size", size, f"is over {MAX_BYTES} bytes; a transfer-function export is far smaller"
            )
        return path.read_bytes()
    except OSError as exc:
        raise InputFileError(path, "file", str(path), f"cannot be read ({type(exc).__name__}: {exc})") from None


def _text(path, raw: bytes) -> str:
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputFileError(path, "text", f"byte {exc.start}", "is not UTF-8 text; not an export") from None


def _names(path, field: str, names) -> list[str]:
    """Signal names: a list of non-empty, distinct strings."""
    if not isinstance(names, list):
        raise InputFileError(path, field, names, "must be a list of signal names")
    for name in names:
        if not isinstance(name, str) or not name.strip():
            raise InputFileError(path, field, name, "a signal name must be non-empty text")
        if "." in name:  # python-control reserves '.' for system.signal references
            raise InputFileError(path, field, name, "a signal name must not contain '.'")
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise InputFileError(path, field, repeated[0], "is given twice; every signal name must be unique")
    return names


def _array(path, field: str, value, shape: tuple[int, ...] | None = None, *, complex_ok: bool = False) -> np.ndarray:
    """A finite real (or complex) array of ``shape``; ``-1`` in the shape matches any length."""
    if isinstance(value, np.ndarray) and value.dtype.kind in "iufc":
        array = value
    else:
        if isinstance(value, (str, bytes, bool)) or _has_text_or_bool(value):
            raise InputFileError(path, field, value, "must hold numbers only")
        try:
            array = np.asarray(value)
        except (TypeError, ValueError, OverflowError):
            raise InputFileError(path, field, value, "must be a regular array of numbers") from None
        if array.dtype.kind not in "iufc":
            raise InputFileError(path, field, value, "must be a regular array of numbers")
    if array.dtype.kind == "c" and not complex_ok:
        if np.any(array.imag != 0):
            raise InputFileError(path, field, "complex values", "must be real")
        array = array.real
    array = array.astype(complex if complex_ok else float)
    if shape is not None:
        if array.size == 0 and all(s >= 0 for s in shape) and int(np.prod(shape)) == 0:
            array = array.reshape(shape)
        if array.ndim != len(shape) or any(s not in (-1, a) for s, a in zip(shape, array.shape)):
            raise InputFileError(path, field, f"shape {array.shape}", f"must have shape {shape} (from the signals)")
    if not np.all(np.isfinite(array)):
        raise InputFileError(path, field, "NaN or inf", "every value must be finite")
    return array


def _has_text_or_bool(value, depth: int = 0) -> bool:
    if isinstance(value, list) and depth < 4:
        return any(_has_text_or_bool(item, depth + 1) for item in value)
    return isinstance(value, (str, bytes, bool, dict)) or value is None


def _number(path, field: str, value, *, integer: bool = False) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputFileError(path, field, value, "must be a number")
    try:
        number = float(value) if np.isfinite(float(value)) else None
    except OverflowError:
        number = None
    if number is None or (integer and (number != int(number) or number < 0)):
        raise InputFileError(path, field, value, "must be a finite " + ("whole number >= 0" if integer else "number"))
    return number


def _system(path, matrices: dict, inputs: list[str], outputs: list[str], states: list[str], name) -> control.StateSpace:
    n, nu, ny = len(states), len(inputs), len(outputs)
    shapes = {"A": (n, n), "B": (n, nu), "C": (ny, n), "D": (ny, nu)}
    arrays = [_array(path, key, matrices[key], shapes[key]) for key in "ABCD"]
    if name is not None and (not isinstance(name, str) or "." in name):
        raise InputFileError(path, "system", name, "the system name must be text without '.'")
    return control.ss(*arrays, inputs=inputs, outputs=outputs, states=states, name=name or None)


def _channel(path, where: str, record: dict) -> ChannelTF:
    for key in ("input", "output", "unit"):
        if not isinstance(record[key], str):
            raise InputFileError(path, f"{where}.{key}", record[key], "must be text")
    return ChannelTF(
        input=record["input"],
        output=record["output"],
        unit=record["unit"],
        num=_array(path, f"{where}.num", record["num"], (-1,)),
        den=_array(path, f"{where}.den", record["den"], (-1,)),
        zeros=_array(path, f"{where}.zeros", record["zeros"], (-1,), complex_ok=True),
        poles=_array(path, f"{where}.poles", record["poles"], (-1,), complex_ok=True),
        gain=_number(path, f"{where}.gain", record["gain"]),
        order=int(_number(path, f"{where}.minimal_order", record["order"], integer=True)),
        coefficient_error=_number(path, f"{where}.coefficient_relative_error", record["coefficient_error"]),
        zpk_error=_number(path, f"{where}.zpk_relative_error", record["zpk_error"]),
    )


def _check_channel_set(path, channels: dict, inputs: list[str], outputs: list[str], key: tuple[str, str], where: str):
    if key[0] not in inputs or key[1] not in outputs:
        raise InputFileError(path, where, f"{key[1]}/{key[0]}", "names a signal the file's inputs and outputs lack")
    if key in channels:
        raise InputFileError(path, where, f"{key[1]}/{key[0]}", "the channel is given twice")


# ----------------------------------------------------------------------------- JSON
def _json_signals(path, key: str, container: dict) -> list[str]:
    records = container.get(key)
    if not isinstance(records, list) or not all(
        isinstance(r, dict) and isinstance(r.get("name"), str) for r in records
    ):
        raise InputFileError(path, key, records, "must be a list of {name, unit} records")
    return _names(path, key, [r["name"] for r in records])


def _pairs(path, field: str, value) -> np.ndarray:
    pairs = _array(path, field, value)
    if pairs.size and (pairs.ndim != 2 or pairs.shape[1] != 2):
        raise InputFileError(path, field, f"shape {pairs.shape}", "must be a list of [real, imag] pairs")
    pairs = pairs.reshape(-1, 2)
    return pairs[:, 0] + 1j * pairs[:, 1]


def read_json(path, *, channels: bool = False):
    """Read a file written by :func:`~biodyn_ctrl.dynamics.files.tf_files.export_json`.

    Parameters
    ----------
    path : str or Path
        The JSON file.
    channels : bool
        False: the state-space system; True: the channels' transfer functions.

    Returns
    -------
    control.StateSpace or dict
        The named system (time in s, ``s`` in rad/s), or ``{(input, output): ChannelTF}``.

    Raises
    ------
    InputFileError
        Naming the file: missing or unreadable, not JSON, not an export, or any value the
        module docstring lists as refused.

    Examples
    --------
    >>> import tempfile, os
    >>> from biodyn_ctrl.dynamics.files.tf_files import export_json
    >>> osc = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["F_m"], outputs=["x_m"])
    >>> back = read_json(export_json(osc, os.path.join(tempfile.mkdtemp(), "tf.json")))
    >>> back.input_labels, back.output_labels, float(back.A[0, 0])
    (['F_m'], ['x_m'], -1.0)
    """
    doc = parse_mapping(_text(path, _read_bytes(path)), path, "json", what="transfer-function file")
    if doc.get("format") != FORMAT:
        raise InputFileError(path, "format", doc.get("format"), f"not a biodyn_ctrl export (format must be {FORMAT!r})")
    version = doc.get("version")
    if version != VERSION or isinstance(version, bool) or not isinstance(version, int):
        raise InputFileError(path, "version", version, f"unknown version; this biodyn_ctrl reads version {VERSION}")
    ss_doc = doc.get("state_space")
    if not isinstance(ss_doc, dict) or not all(k in ss_doc for k in "ABCD"):
        raise InputFileError(path, "state_space", type(ss_doc).__name__, "must hold states and the matrices A, B, C, D")
    inputs, outputs = _json_signals(path, "inputs", doc), _json_signals(path, "outputs", doc)
    states = _json_signals(path, "states", ss_doc)
    system = _system(path, ss_doc, inputs, outputs, states, doc.get("system"))
    records = doc.get("channels")
    if not isinstance(records, list) or not all(isinstance(r, dict) for r in records):
        raise InputFileError(path, "channels", type(records).__name__, "must be a list of channel records")
    result = {}
    for index, record in enumerate(records):
        where = f"channels[{index}]"
        keys = (
            "input",
            "output",
            "unit",
            "num",
            "den",
            "zeros",
            "poles",
            "gain",
            "minimal_order",
            "coefficient_relative_error",
            "zpk_relative_error",
        )
        missing = [key for key in keys if key not in record]
        if missing:
            raise InputFileError(path, where, missing[0], "missing from the channel record")
        channel = _channel(
            path,
            where,
            {
                **record,
                "zeros": _pairs(path, f"{where}.zeros", record["zeros"]),
                "poles": _pairs(path, f"{where}.poles", record["poles"]),
                "order": record["minimal_order"],
                "coefficient_error": record["coefficient_relative_error"],
                "zpk_error": record["zpk_relative_error"],
            },
        )
        _check_channel_set(path, result, inputs, outputs, (channel.input, channel.output), where)
        result[(channel.input, channel.output)] = channel
    return result if channels else system


# ----------------------------------------------------------------------------- .mat
def _mat_names(path, data: dict, key: str) -> list[str]:
    if key not in data:
        raise InputFileError(path, key, None, "missing from the .mat file")
    cell = data[key]
    if not isinstance(cell, np.ndarray) or cell.dtype != object or cell.ndim != 2 or (cell.size and cell.shape[1] != 1):
        raise InputFileError(
            path, key, getattr(cell, "shape", type(cell).__name__), "must be a column cell array of strings"
        )
    return _names(path, key, [_mat_string(path, key, item) for item in cell.ravel()])


def _mat_string(path, field: str, item) -> str:
    if isinstance(item, str):
        return item
    if not isinstance(item, np.ndarray) or item.dtype.kind != "U" or item.size > 1:
        raise InputFileError(path, field, getattr(item, "dtype", type(item).__name__), "must hold strings")
    return str(item.ravel()[0]) if item.size else ""


def _mat_cells(path, data: dict, key: str, shape: tuple[int, int]) -> np.ndarray:
    cell = data.get(key)
    if not isinstance(cell, np.ndarray) or cell.dtype != object or cell.shape != shape:
        raise InputFileError(path, key, getattr(cell, "shape", None), f"must be a {shape[0]}x{shape[1]} cell array")
    return cell


def read_mat(path, *, channels: bool = False):
    """Read a file written by :func:`~biodyn_ctrl.dynamics.files.tf_files.export_mat` (or saved in that layout by MATLAB/Octave).

    Parameters
    ----------
    path : str or Path
        The ``.mat`` file (MATLAB v5/v7; v7.3 is HDF5 and refused: save with ``-v7``).
    channels : bool
        False: the state-space system; True: the channels' transfer functions.

    Returns
    -------
    control.StateSpace or dict
        The named system, or ``{(input, output): ChannelTF}``.

    Raises
    ------
    InputFileError
        Naming the file: missing, unreadable, damaged (see
        :func:`~biodyn_ctrl.dynamics.files.matfile_structure.check_structure`), not such an export,
        or any value the module docstring lists as refused.

    Examples
    --------
    >>> import tempfile, os
    >>> from biodyn_ctrl.dynamics.files.tf_files import export_mat
    >>> osc = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["F_m"], outputs=["x_m"])
    >>> tfs = read_mat(export_mat(osc, os.path.join(tempfile.mkdtemp(), "tf.mat")), channels=True)
    >>> tfs[("F_m", "x_m")].den.tolist()
    [1.0, 1.0]
    """
    raw = _read_bytes(path)
    check_structure(raw, path)  # SciPy's reader can crash on a damaged file: check it first
    try:
        data = scipy.io.loadmat(io.BytesIO(raw), squeeze_me=False, chars_as_strings=True)
    except Exception as exc:
        raise InputFileError(path, "MAT-file", type(exc).__name__, f"cannot be read ({exc})") from None
    inputs, outputs = _mat_names(path, data, "InputName"), _mat_names(path, data, "OutputName")
    states = _mat_names(path, data, "StateName")
    for key in "ABCD":
        if key not in data:
            raise InputFileError(path, key, None, "missing from the .mat file")
    name = data.get("SystemName")
    if name is not None:
        name = _mat_string(path, "SystemName", name)
    system = _system(path, data, inputs, outputs, states, name)
    if not channels:
        return system
    shape = (len(outputs), len(inputs))
    cells = {key: _mat_cells(path, data, key, shape) for key in ("num", "den", "z", "p", "Unit")}
    grids = {
        key: _array(path, key, data.get(key), shape)
        for key in ("k", "MinimalOrder", "CoefficientRelativeError", "ZpkRelativeError")
    }
    result = {}
    for i, out in enumerate(outputs):
        for j, inp in enumerate(inputs):
            where = f"channel {out}/{inp}"
            result[(inp, out)] = _channel(
                path,
                where,
                {
                    "input": inp,
                    "output": out,
                    "unit": _mat_string(path, f"Unit{{{i + 1},{j + 1}}}", cells["Unit"][i, j]),
                    "num": np.ravel(_array(path, f"num{{{i + 1},{j + 1}}}", cells["num"][i, j])),
                    "den": np.ravel(_array(path, f"den{{{i + 1},{j + 1}}}", cells["den"][i, j])),
                    "zeros": np.ravel(_array(path, f"z{{{i + 1},{j + 1}}}", cells["z"][i, j], complex_ok=True)),
                    "poles": np.ravel(_array(path, f"p{{{i + 1},{j + 1}}}", cells["p"][i, j], complex_ok=True)),
                    "gain": grids["k"][i, j],
                    "order": grids["MinimalOrder"][i, j],
                    "coefficient_error": grids["CoefficientRelativeError"][i, j],
                    "zpk_error": grids["ZpkRelativeError"][i, j],
                },
            )
    return result


# ----------------------------------------------------------------------------- CSV
def _csv_header(path, header: list[str]) -> list[tuple[str, str, str]]:
    """The ``(output, input, unit)`` of each channel; columns in the groups export_csv writes."""
    if not header or header[0] != "frequency (Hz)":
        raise InputFileError(path, "column 1", header[0] if header else None, "must be 'frequency (Hz)'")
    if (len(header) - 1) % 4 or len(header) == 1:
        raise InputFileError(
            path, "header", f"{len(header)} columns", "must be frequency (Hz) and 4 columns per channel"
        )
    channels = []
    for start in range(1, len(header), 4):
        parts = [_COLUMN.match(label) for label in header[start : start + 4]]
        kinds = [p["kind"] if p else None for p in parts]
        if kinds != ["|", "phase", "Re", "Im"] or len({(p["output"], p["input"]) for p in parts}) != 1:
            raise InputFileError(
                path,
                f"columns {start + 1}-{start + 4}",
                header[start : start + 4],
                "must be |y/u| (unit), phase y/u (deg), Re y/u (unit), Im y/u (unit) of one channel",
            )
        channel = (parts[0]["output"], parts[0]["input"], parts[2]["unit"])
        if any(c[:2] == channel[:2] for c in channels):
            raise InputFileError(
                path, f"columns {start + 1}-{start + 4}", f"{channel[0]}/{channel[1]}", "the channel is given twice"
            )
        channels.append(channel)
    return channels


def read_response_csv(path) -> control.FrequencyResponseData:
    """Read a file written by :func:`~biodyn_ctrl.dynamics.files.tf_files.export_csv` as a named frequency response.

    Parameters
    ----------
    path : str or Path
        The CSV file.

    Returns
    -------
    control.FrequencyResponseData
        ``omega`` in rad/s (the file's Hz × 2π), one channel per column group.

    Raises
    ------
    InputFileError
        Naming the file, the row or the column: not such an export, a value that is not a
        finite number, frequencies not positive and increasing, an amplitude that is not
        ``|Re + j Im|``, a missing or repeated channel.

    Examples
    --------
    >>> import tempfile, os
    >>> from biodyn_ctrl.dynamics.files.tf_files import export_csv
    >>> osc = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["F_m"], outputs=["x_m"])
    >>> frd = read_response_csv(export_csv(osc, os.path.join(tempfile.mkdtemp(), "f.csv"), freqs_hz=[0.1, 1.0]))
    >>> frd.input_labels, bool(np.isclose(frd.frequency[0], 2 * np.pi * 0.1))
    (['F_m'], True)
    """
    text = _text(path, _read_bytes(path))
    try:
        rows = list(csv.reader(io.StringIO(text, newline="")))
    except csv.Error as exc:
        raise InputFileError(path, "CSV", "document", f"not valid CSV ({exc})") from None
    if not rows:
        raise InputFileError(path, "header", None, "the file is empty")
    channels = _csv_header(path, rows[0])
    body = rows[1:]
    if not body or len(body) > MAX_FREQUENCIES:
        raise InputFileError(path, "rows", len(body), f"an export holds 1 to {MAX_FREQUENCIES} frequencies")
    for number, row in enumerate(body, start=2):
        if len(row) != len(rows[0]):
            raise InputFileError(
                path, f"row {number}", f"{len(row)} values", f"must have {len(rows[0])}, one per column"
            )
    try:
        table = np.array([[float(v) for v in row] for row in body])
    except ValueError:
        bad = next(
            (r, c, v) for r, row in enumerate(body, start=2) for c, v in enumerate(row, start=1) if not _is_float(v)
        )
        raise InputFileError(path, f"row {bad[0]}, column {bad[1]}", bad[2], "must be a number") from None
    if not np.all(np.isfinite(table)):
        r, c = np.argwhere(~np.isfinite(table))[0]
        raise InputFileError(path, f"row {r + 2}, column {c + 1}", body[r][c], "must be finite")
    freqs = table[:, 0]
    if np.any(freqs <= 0):
        row = int(np.argmax(freqs <= 0))
        raise InputFileError(path, f"row {row + 2}, frequency (Hz)", float(freqs[row]), "frequencies must be positive")
    if np.any(np.diff(freqs) <= 0):
        row = int(np.argmax(np.diff(freqs) <= 0)) + 1
        raise InputFileError(
            path,
            f"row {row + 2}, frequency (Hz)",
            float(freqs[row]),
            f"frequencies must be strictly increasing (the row before has {freqs[row - 1]:g} Hz)",
        )
    outputs = list(dict.fromkeys(c[0] for c in channels))
    inputs = list(dict.fromkeys(c[1] for c in channels))
    if len(channels) != len(outputs) * len(inputs):
        raise InputFileError(
            path, "header", f"{len(channels)} channels", f"must hold every output/input pair of {outputs} and {inputs}"
        )
    response = np.zeros((len(outputs), len(inputs), len(freqs)), complex)
    for k, (out, inp, _) in enumerate(channels):
        column = 1 + 4 * k
        h = table[:, column + 2] + 1j * table[:, column + 3]
        if not np.allclose(table[:, column], np.abs(h), rtol=1e-9, atol=0.0):
            raise InputFileError(
                path, rows[0][column], "values", "the amplitude is not |Re + j Im|; the file was edited"
            )
        response[outputs.index(out), inputs.index(inp)] = h
    return control.frd(response, 2 * np.pi * freqs, inputs=inputs, outputs=outputs)


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
