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

Only what a source states is stored; nothing is digitised from a figure or invented.
:func:`measured_data` lists every data set, :func:`measured_summary` gives a summary's numbers.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from biodyn_ctrl.errors import BiodynError, InputFileError
from biodyn_ctrl.mapping_files import number, read_mapping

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
_KEYS = {FORMAT_KEY, *_TEXT_KEYS, *_OPTIONAL_TEXT, "read_at", "summary"}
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
    if data["kind"] != "summary":
        raise InputFileError(path, "kind", data["kind"], "a .yaml data set holds summary numbers: 'kind: summary'")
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
    if entry["kind"] != "summary":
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
