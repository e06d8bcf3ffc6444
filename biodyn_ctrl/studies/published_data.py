"""Published measurements of the body's biodynamic responses, shipped with their sources.

The data sets live in ``biodyn_ctrl/data/measured/``, in one of two forms:

* **a curve**, ``<name>.csv``: ``#`` comment lines first (``# source: …``, ``# subjects: …``,
  ``# excitation: …``, ``# posture: …``, ``# direction: …``, ``# read at: <address>``), then
  the columns ``frequency (Hz)``, the magnitude with its unit (``apparent mass (kg)``,
  ``normalised apparent mass (1)`` or ``transmissibility (1)``) and optionally
  ``phase (deg)`` — what ``pandas.read_csv(path, comment="#")`` reads;
* **summary numbers**, ``<name>.yaml``, where the source gives only numbers in its text (a
  resonance frequency, a damping ratio …), never a curve::

      biodyn_ctrl_measured: 1
      name: garg_ross_1976_standing
      kind: summary
      quantity: transmissibility (…)
      unit: "1"
      posture: standing
      direction: vertical (z)
      subjects: 12 (8 male and 4 female)
      excitation: sinusoidal vertical displacement of the feet, 1-50 Hz, …
      source: the full citation
      read_at: [the addresses where the numbers were read]
      summary:
        - {quantity: resonance frequency, value: 2, unit: Hz, stated: "the words of the source"}
      notes: free text

* **a transfer function**, ``<name>.yaml`` with ``kind: transfer_function``, where the source
  gives the curve as a rational function (ISO 5982:2001, Annex C): the same keys as a summary
  (its summary holds the numbers the source states the function reproduces) and::

      transfer_function:
        form: "H(s) = K prod_i (s^2 + a_i s + b_i) / prod_j (s^2 + c_j s + d_j)"
        variable: "s = j f with f in Hz"
        gain: 275.0
        numerator: [[a_1, b_1], ...]
        denominator: [[c_1, d_1], ...]
        frequency_range_hz: [0.5, 20.0]
        stated: "the source's words or code, as read"

  :func:`measured_transfer_function` evaluates it, inside its range only.

Only what a source states is stored; nothing is digitised from a figure or invented.
:func:`measured_data` lists every data set, :func:`measured_summary` gives a summary's numbers.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from biodyn_ctrl.errors import BiodynError, InputFileError
from biodyn_ctrl.mapping_files import number, read_mapping
from biodyn_ctrl.validation import frequencies_hz

if TYPE_CHECKING:  # pandas only for the tables: reading a data set's source needs none of it
    import pandas as pd

__all__ = [
    "MEASURED_DIR",
    "MEASURED_COLUMNS",
    "FORMAT_KEY",
    "measured_data",
    "measured_summary",
    "measured_path",
    "read_summary",
    "curve_header",
    "TransferFunctionData",
    "measured_transfer_function",
    "YAML_KINDS",
]

#: Where the data sets live, relative to the package.
MEASURED_DIR = "data/measured"

#: The key that marks a summary file (and its version).
FORMAT_KEY = "biodyn_ctrl_measured"

#: The columns of :func:`measured_data`, in order.
MEASURED_COLUMNS = (
    "name",
    "kind",
    "quantity",
    "unit",
    "posture",
    "direction",
    "subjects",
    "excitation",
    "source",
    "read at",
)

_TEXT_KEYS = ("name", "kind", "quantity", "unit", "posture", "direction", "subjects", "excitation", "source")
_OPTIONAL_TEXT = ("normalisation", "notes")
_KEYS = {FORMAT_KEY, *_TEXT_KEYS, *_OPTIONAL_TEXT, "read_at", "summary", "transfer_function"}
#: The kinds a ``.yaml`` data set may be: summary numbers, or a transfer function the source gives.
YAML_KINDS = ("summary", "transfer_function")
_TF_KEYS = {"form", "variable", "gain", "numerator", "denominator", "frequency_range_hz", "stated"}
_HEADER_KEYS = {
    "source": "source",
    "subjects": "subjects",
    "excitation": "excitation",
    "posture": "posture",
    "direction": "direction",
    "read at": "read at",
}


def _measured_dir() -> Path:
    return Path(str(resources.files("biodyn_ctrl").joinpath(MEASURED_DIR)))


def read_summary(path) -> dict:
    """Read and check a summary file (see the module docstring).

    Returns
    -------
    dict
        The file's mapping, with ``summary`` values as floats.

    Raises
    ------
    InputFileError
        Naming the file: a missing or unknown key, a key that is not text, a summary entry
        without a number, a unit or the source's words, or a ``name`` other than the file's.
    """
    path = Path(path)
    data = read_mapping(path, what="measured data file")
    if data.get(FORMAT_KEY) != 1:
        raise InputFileError(path, FORMAT_KEY, data.get(FORMAT_KEY), f"missing or unknown; write '{FORMAT_KEY}: 1'")
    unknown = sorted(set(map(str, data)) - _KEYS)
    if unknown:
        raise InputFileError(path, "key", unknown[0], f"unknown; the keys are {sorted(_KEYS)}")
    for key in _TEXT_KEYS:
        if not isinstance(data.get(key), str) or not data[key].strip():
            raise InputFileError(path, key, data.get(key), "missing or not text")
    for key in _OPTIONAL_TEXT:
        if key in data and not isinstance(data[key], str):
            raise InputFileError(path, key, data[key], "must be text")
    if data["name"] != path.stem:
        raise InputFileError(path, "name", data["name"], f"must be the file's name, {path.stem!r}")
    if data["kind"] not in YAML_KINDS:
        raise InputFileError(path, "kind", data["kind"], f"a .yaml data set is one of {list(YAML_KINDS)}")
    if (data["kind"] == "transfer_function") != ("transfer_function" in data):
        raise InputFileError(
            path,
            "transfer_function",
            data.get("transfer_function"),
            "a 'kind: transfer_function' data set, and only one, holds a transfer_function mapping",
        )
    if "transfer_function" in data:
        data = {**data, "transfer_function": _transfer_function(path, data["transfer_function"])}
    read_at = data.get("read_at")
    if not isinstance(read_at, list) or not read_at or not all(isinstance(a, str) and a for a in read_at):
        raise InputFileError(path, "read_at", read_at, "must list where the numbers were read")
    entries = data.get("summary")
    if not isinstance(entries, list) or not entries:
        raise InputFileError(path, "summary", entries, "must list the numbers the source states")
    checked = []
    for i, entry in enumerate(entries):
        where = f"summary[{i}]"
        if not isinstance(entry, dict) or set(entry) != {"quantity", "value", "unit", "stated"}:
            raise InputFileError(path, where, entry, "must be {quantity, value, unit, stated}")
        for key in ("quantity", "unit", "stated"):
            if not isinstance(entry[key], str) or not entry[key]:
                raise InputFileError(path, f"{where}.{key}", entry[key], "must be text")
        checked.append({**entry, "value": number(path, f"{where}.value", entry["value"], entry["unit"])})
    return {**data, "summary": checked}


def _factors(path, field, value) -> np.ndarray:
    if not isinstance(value, list) or not value or not all(isinstance(row, list) and len(row) == 2 for row in value):
        raise InputFileError(path, field, value, "must list pairs [a, b] of the factors s^2 + a s + b")
    return np.array(
        [[number(path, f"{field}[{i}][{j}]", x, "") for j, x in enumerate(row)] for i, row in enumerate(value)]
    )


def _transfer_function(path, block) -> dict:
    """The ``transfer_function`` mapping checked: its keys, the variable, the factors, the range."""
    if not isinstance(block, dict) or set(block) != _TF_KEYS:
        raise InputFileError(path, "transfer_function", block, f"must be a mapping of exactly {sorted(_TF_KEYS)}")
    if "s = j f" not in str(block["variable"]) or "Hz" not in str(block["variable"]):
        raise InputFileError(
            path, "transfer_function.variable", block["variable"], "must state the variable: 's = j f with f in Hz'"
        )
    band = block["frequency_range_hz"]
    if not isinstance(band, list) or len(band) != 2:
        raise InputFileError(path, "transfer_function.frequency_range_hz", band, "must be [low, high] in Hz")
    low, high = (number(path, f"transfer_function.frequency_range_hz[{i}]", v, "Hz") for i, v in enumerate(band))
    if not 0.0 <= low < high:
        raise InputFileError(path, "transfer_function.frequency_range_hz", band, "must be two increasing frequencies")
    for key in ("form", "stated"):
        if not isinstance(block[key], str) or not block[key].strip():
            raise InputFileError(path, f"transfer_function.{key}", block[key], "must be text")
    return {
        **block,
        "gain": number(path, "transfer_function.gain", block["gain"], ""),
        "numerator": _factors(path, "transfer_function.numerator", block["numerator"]),
        "denominator": _factors(path, "transfer_function.denominator", block["denominator"]),
        "frequency_range_hz": (low, high),
    }


class TransferFunctionData:
    """A measured response the source gives as a rational function of ``s = j f`` (f in Hz).

    ``H(s) = K Π(s² + a_i s + b_i) / Π(s² + c_j s + d_j)``; complex values in the phase
    convention of the package (a lag is a negative phase).

    Attributes
    ----------
    name : str
    gain : float
    numerator, denominator : numpy.ndarray
        ``(m, 2)`` rows ``(a, b)`` of the quadratic factors.
    frequency_range_hz : tuple of float
        Where the source defines it.
    data : dict
        The whole data set (source, read_at, summary …).
    """

    def __init__(self, data: dict):
        block = data["transfer_function"]
        self.name, self.data = data["name"], data
        self.gain, self.numerator, self.denominator = block["gain"], block["numerator"], block["denominator"]
        self.frequency_range_hz = block["frequency_range_hz"]

    def __call__(self, freqs_hz) -> np.ndarray:
        """The complex value at each frequency (Hz) inside :attr:`frequency_range_hz`.

        Raises
        ------
        BiodynError
            For a frequency outside the range the source defines the function on.
        """
        freqs = frequencies_hz("freqs_hz", freqs_hz)
        low, high = self.frequency_range_hz
        outside = (freqs < low) | (freqs > high)
        if np.any(outside):
            raise BiodynError(
                "freqs_hz", float(freqs[outside][0]), f"outside {low:g}-{high:g} Hz, where {self.name} is defined"
            )
        s = 1j * freqs[:, None]
        top = np.prod(s**2 + self.numerator[:, 0] * s + self.numerator[:, 1], axis=1)
        bottom = np.prod(s**2 + self.denominator[:, 0] * s + self.denominator[:, 1], axis=1)
        return self.gain * top / bottom


def measured_transfer_function(name: str) -> TransferFunctionData:
    """A data set given as a transfer function, ready to evaluate (see the module docstring).

    Raises
    ------
    BiodynError
        For an unknown name, or a data set that is not a transfer function.

    Examples
    --------
    The ISO 5982:2001 mean seat-to-head transmissibility at 4 and 5 Hz (its Table 3, as the
    transcriber states it: 1.45 and 1.47):

    >>> h = measured_transfer_function("iso5982_2001_seat_to_head")
    >>> np.round(np.abs(h([4.0, 5.0])), 4).tolist(), h.frequency_range_hz
    ([1.4719, 1.4652], (0.5, 20.0))
    """
    entry = _entry(name)
    if entry.get("kind") != "transfer_function":
        raise BiodynError("name", name, f"is a {entry.get('kind')} data set, not a transfer function")
    return TransferFunctionData(entry)


def curve_header(path) -> dict:
    """The ``#`` comment keys and the columns of a measured curve (see the module docstring).

    Raises
    ------
    InputFileError
        For a file without ``frequency (Hz)`` as its first column, or a magnitude column
        without its unit in brackets, or without ``source`` and ``read at`` comments.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "demo.csv"
    >>> _ = path.write_text("# source: a paper\\n# read at: https://example.org\\n"
    ...                     "frequency (Hz),apparent mass (kg)\\n1.0,70.0\\n")
    >>> header = curve_header(path)
    >>> header["quantity"], header["unit"], header["source"]
    ('apparent mass', 'kg', 'a paper')
    """
    path = Path(path)
    header: dict = {}
    columns = None
    try:
        with path.open(encoding="utf-8") as stream:
            for line in stream:
                if line.startswith("#"):
                    key, _, value = line[1:].partition(":")
                    if key.strip() in _HEADER_KEYS and value.strip():
                        header[_HEADER_KEYS[key.strip()]] = value.strip()
                elif line.strip():
                    columns = [c.strip() for c in line.split(",")]
                    break
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(path, "file", str(path), f"cannot be read ({type(exc).__name__})") from None
    if not columns or columns[0] != "frequency (Hz)" or len(columns) < 2:
        raise InputFileError(path, "columns", columns, "must start with 'frequency (Hz)' and a magnitude column")
    quantity, _, unit = columns[1].rpartition("(")
    if not quantity or not unit.endswith(")"):
        raise InputFileError(
            path, "columns", columns[1], "the magnitude column names its unit, e.g. 'apparent mass (kg)'"
        )
    for key in ("source", "read at"):
        if key not in header:
            raise InputFileError(path, key, None, f"missing: write '# {key}: …' at the top")
    return {
        **header,
        "name": path.stem,
        "kind": "curve",
        "quantity": quantity.strip(),
        "unit": unit[:-1],
        "columns": columns,
    }


@lru_cache(maxsize=1)
def _catalogue() -> tuple[dict, ...]:
    return _read_catalogue(_measured_dir())


def _read_catalogue(directory: Path) -> tuple[dict, ...]:
    entries = []
    for path in sorted(directory.glob("*.yaml")):
        data = read_summary(path)
        entries.append({**data, "read at": "; ".join(data["read_at"]), "path": path})
    for path in sorted(directory.glob("*.csv")):
        entries.append({**curve_header(path), "path": path})
    names = [entry["name"] for entry in entries]
    if len(set(names)) != len(names):
        raise BiodynError("measured data", names, "two data sets share a name")
    return tuple(sorted(entries, key=lambda entry: entry["name"]))


def _entry(name: object) -> dict:
    for entry in _catalogue():
        if entry["name"] == name:
            return entry
    raise BiodynError("name", name, f"unknown measured data set; the data sets are {[e['name'] for e in _catalogue()]}")


def measured_data() -> pd.DataFrame:
    """Every published data set the package ships, one row each.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`MEASURED_COLUMNS`: ``name``, ``kind`` (``"curve"``: a CSV of
        frequency and magnitude; ``"summary"``: only the numbers the source states, see
        :func:`measured_summary`), the ``quantity`` and its ``unit``, ``posture``,
        ``direction``, ``subjects``, ``excitation``, the full ``source`` and where it was
        ``read at``.

    Examples
    --------
    >>> table = measured_data()
    >>> "garg_ross_1976_standing" in set(table["name"])
    True
    >>> table.set_index("name").loc["garg_ross_1976_standing", "posture"]
    'standing'
    """
    import pandas as pd

    return pd.DataFrame(
        [{column: entry.get(column, "") for column in MEASURED_COLUMNS} for entry in _catalogue()],
        columns=list(MEASURED_COLUMNS),
    )


def measured_summary(name: str) -> pd.DataFrame:
    """The numbers a summary data set states, with their units and the source's words.

    Raises
    ------
    BiodynError
        For an unknown name (the message lists the data sets), or a curve (read it from
        :func:`measured_path`).

    Examples
    --------
    >>> table = measured_summary("garg_ross_1976_standing")
    >>> table["value"].tolist(), table["unit"].iloc[0]
    ([2.0, 6.0, 20.0], 'Hz')
    """
    import pandas as pd

    entry = _entry(name)
    if entry["kind"] not in YAML_KINDS:
        raise BiodynError("name", name, f"is a measured curve, not a summary; read {entry['path']}")
    rows = [
        {"quantity": e["quantity"], "value": e["value"], "unit": e["unit"], "as stated": e["stated"]}
        for e in entry["summary"]
    ]
    return pd.DataFrame(rows, columns=["quantity", "value", "unit", "as stated"])


def measured_path(name: str) -> Path:
    """The file of a data set of :func:`measured_data`.

    Examples
    --------
    >>> measured_path("garg_ross_1976_standing").suffix
    '.yaml'
    """
    return _entry(name)["path"]
