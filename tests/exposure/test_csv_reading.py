"""The CSV reader without pandas (issue 19) against the pandas reading it replaced, and each refusal word for word.

The reference is the old reading written out here: ``pandas.read_csv`` of strings (comments,
skipped initial spaces, no NA guessing), ``pandas.to_numeric`` of each stripped column, the
same :func:`~biodyn_ctrl.signals.from_columns`. For ordinary decimal text the two must give
the same labels, units, rates and the same floats bit for bit -- each cell's correctly rounded
value (pandas 2.2.2 kept about 16 digits of 17-digit text; that is checked to be all).
"""

import gzip
import re

import numpy as np
import pytest

from biodyn_ctrl.errors import InputFileError
from biodyn_ctrl.exposure.records import csv_tables
from biodyn_ctrl.exposure.records.csv_tables import header_labels
from biodyn_ctrl.exposure.records.signal_files import read_csv, read_signal
from biodyn_ctrl.signals import from_columns, split_label

_NUMBER = re.compile(r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\.\d+)?\s*$")


def pandas_reading(path, fs=None, unit=None):
    """The reading before issue 19, written out: pandas tokenises, pandas.to_numeric converts, the same messages."""
    import pandas as pd

    where = str(path)

    def frame(header):
        try:
            return pd.read_csv(
                path,
                comment="#",
                dtype=str,
                skipinitialspace=True,
                keep_default_na=False,
                compression="infer",
                header=header,
            )
        except pd.errors.EmptyDataError:
            raise InputFileError(
                where, "file", "empty", "no header and no samples; expected e.g. 'time (s),a_z (m/s^2)'"
            ) from None
        except (pd.errors.ParserError, UnicodeDecodeError, EOFError, OSError, ValueError) as exc:
            raise InputFileError(where, "file", "unreadable", f"not a CSV table ({type(exc).__name__})") from None

    table, offset = frame(0), 2
    labels = [str(label) for label in table.columns]
    if all(_NUMBER.match(label) for label in labels):
        if unit is None:
            raise InputFileError(
                where,
                "header",
                ",".join(labels),
                "the first line holds numbers, not column labels: a file without a header needs "
                "the unit of its columns (unit=, --unit m/s^2) and its sample rate (fs=, --fs)",
            )
        table, offset = frame(None), 1
        table.columns = labels = [f"ch{i + 1}" for i in range(table.shape[1])]
    columns = {}
    for label in labels:
        cells = table[label].astype(str).str.strip()
        numbers = _correctly_rounded(cells, pd.to_numeric(cells, errors="coerce").to_numpy(dtype=float))
        if not np.isfinite(numbers).all():
            row = int(np.argmax(~np.isfinite(numbers)))
            cell, line = cells.iloc[row], row + offset
            if cell.lower() in ("", "nan", "na", "null", "none"):
                time = split_label(label)[0].strip().lower() in ("t", "time")
                what = "missing time stamp" if time else "missing value (NaN)"
                gap = "; fill or cut the gap" if what.startswith("missing value") else ""
                raise InputFileError(
                    where, f"column {label!r}", cell or "empty", f"{what} in data row {row + 1} (line {line}){gap}"
                )
            raise InputFileError(where, f"column {label!r}", cell, f"not a number in data row {row + 1} (line {line})")
        columns[label] = numbers
    return from_columns(columns, where, fs=fs, units=None if unit is None else dict.fromkeys(labels, unit))


def _correctly_rounded(cells, numbers):
    """pandas' numbers, each replaced by the correctly rounded value of its text (Python's ``float``).

    pandas 2.2.2 (the oldest supported) converts 17-digit text to about 16 digits: ``"0.00010042591222749875"``
    becomes 0.0001004259122274, 1e-12 off (measured); pandas 3 and numpy's reader round correctly. Within
    1e-11 the old reading agrees (checked here).
    """
    exact = numbers.copy()
    for i in np.flatnonzero(np.isfinite(numbers)):
        try:
            exact[i] = float(cells.iloc[i])
        except ValueError:  # a text pandas reads and Python does not: keep pandas' value
            continue
    finite = np.isfinite(numbers)
    assert np.all(np.abs(exact - numbers)[finite] <= 1e-11 * np.abs(exact)[finite]), "pandas far from the text"
    return exact


def _record(n=2000, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) / 500.0
    return t, rng.normal(0.0, 1.0, (n, 3)) * 10.0 ** rng.integers(-6, 4, (n, 3))


def _rows(fmt, n=2000, seed=0, sep=","):
    t, x = _record(n, seed)
    return "\n".join(f"{ti:.6f}" + "".join(sep + (fmt % float(v)) for v in row) for ti, row in zip(t, x)) + "\n"


HEADER = "time (s),a_x (m/s^2),a_y [g],a_z_mm/s^2\n"

FILES = {
    "6 significant digits": (HEADER + _rows("%.6g"), {}),
    "9 decimals": (HEADER + _rows("%.9f"), {}),
    "17 significant digits": (HEADER + _rows("%.17g"), {}),
    "shortest repr": (HEADER + _rows("%r"), {}),
    "exponents": (HEADER + _rows("%.4E"), {}),
    "comment lines and inline comments": (
        "# seat, run 3\n# fs = 500 Hz\n"
        + HEADER.replace("\n", " # units in SI\n")
        + _rows("%.6g").replace("\n", " # ok\n", 5),
        {},
    ),
    "leading spaces": (HEADER.replace(",", ", ") + _rows("%.6g", sep=",   "), {}),
    "blank lines and lines of spaces": ("\n" + HEADER + "\n   \n" + _rows("%.6g").replace("\n", "\n\n", 3), {}),
    "CRLF line ends, no final line end": ((HEADER + _rows("%.6g")).replace("\n", "\r\n").rstrip(), {}),
    "quoted cells": (
        '"time (s)","a_x (m/s^2)","a_y [g]","a_z_mm/s^2"\n' + re.sub(r"([^,\n]+)", r'"\1"', _rows("%.6g")),
        {},
    ),
    "a space before a quote": ('time (s), "a_x (m/s^2)"\n0, "1.5"\n0.002, "-2.25e-3"\n0.004,3\n', {}),
    "byte-order mark": ("\ufeff" + HEADER + _rows("%.6g", n=50), {}),
    "labels without units": ("t,ax,ay,az\n" + _rows("%.6g"), {"unit": "g"}),
    "repeated and empty labels": ("t,ax,ax,\n" + _rows("%.6g"), {"unit": "m/s^2"}),
    "no header": (_rows("%.8g"), {"unit": "mm/s^2", "fs": 500.0}),
    "no header, leading spaces and a comment": ("# raw\n" + _rows("%.8g", sep=", "), {"unit": "g", "fs": 500.0}),
    "integers": ("t,a_z_g\n" + "\n".join(f"{i},{(-1) ** i * i * 7}" for i in range(300)) + "\n", {}),
}


def _write(tmp_path, name, text, gz=False):
    path = tmp_path / (name.replace(" ", "_").replace(",", "") + (".csv.gz" if gz else ".csv"))
    data = text.encode("utf-8")
    path.write_bytes(gzip.compress(data) if gz else data)
    return path


@pytest.mark.parametrize("gz", [False, True], ids=["csv", "csv.gz"])
@pytest.mark.parametrize("name", list(FILES))
def test_the_reader_agrees_with_the_pandas_reading(tmp_path, name, gz):
    text, options = FILES[name]
    path = _write(tmp_path, name, text, gz)
    new, old = read_csv(path, **options), pandas_reading(path, **options)
    assert list(new.data.columns) == list(old.data.columns) and new.units == old.units
    assert new.fs == old.fs and new.t0 == old.t0 and new.n_samples == old.n_samples
    for column in old.data.columns:
        assert new.column(column).tobytes() == old.column(column).tobytes(), column  # bit for bit


def test_a_header_is_labelled_as_pandas_labels_it():
    import io

    import pandas as pd

    for header in ("a,a,b,b,b", "a,a,a.1", "a,a,a.3,a.1,a.2,a,a", ",Unnamed: 0,,Unnamed: 2", "t, ,x,x", "x,x.1,x,,"):
        expected = list(pd.read_csv(io.StringIO(header + "\n"), dtype=str, skipinitialspace=True).columns)
        fields = next(csv_tables._records(header + "\n")).fields
        assert header_labels(fields) == expected, header


def test_an_ordinary_file_is_parsed_in_one_numpy_call(tmp_path, monkeypatch):
    """The good path has no Python loop over samples: the record-by-record scan is the error path only."""
    path = _write(tmp_path, "seat", FILES["comment lines and inline comments"][0])

    def scan(*args, **kwargs):
        raise AssertionError("the Python scan ran on a well-formed file")

    monkeypatch.setattr(csv_tables, "_scanned_columns", scan)
    assert read_csv(path).n_samples == 2000
    with pytest.raises(AssertionError, match="Python scan"):
        read_csv(_write(tmp_path, "bad", HEADER + "0,1,2,x\n0.002,1,2,3\n"))


def _message(path, text):
    return f"{path}: {text}"


@pytest.mark.parametrize(
    "text, expected",
    [
        ("time (s),a_z (m/s^2)\n0,1\nfoo,bar\n", "column 'time (s)' = 'foo': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,abc\n", "column 'a_z_g' = 'abc': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,  1 2 \n", "column 'a_z_g' = '1 2': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,inf\n", "column 'a_z_g' = 'inf': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,1e999\n", "column 'a_z_g' = '1e999': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,1_000\n", "column 'a_z_g' = '1_000': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,0x1F\n", "column 'a_z_g' = '0x1F': not a number in data row 2 (line 3)"),
        ("t,a_z_g\n0,1\n0.002,\u22121\n", "column 'a_z_g' = '\u22121': not a number in data row 2 (line 3)"),
        (
            "t,a_z_g\n0,1\n0.002,NaN\n",
            "column 'a_z_g' = 'NaN': missing value (NaN) in data row 2 (line 3); fill or cut the gap",
        ),
        (
            "t,a_z_g\n0,1\n0.002,null\n0.004,1\n",
            "column 'a_z_g' = 'null': missing value (NaN) in data row 2 (line 3); fill or cut the gap",
        ),
        (
            "t,a_z_g\n0,1\n0.002,\n",
            "column 'a_z_g' = 'empty': missing value (NaN) in data row 2 (line 3); fill or cut the gap",
        ),
        (
            "t,a_z_g\n0,1\n0.002\n",
            "column 'a_z_g' = 'empty': missing value (NaN) in data row 2 (line 3); fill or cut the gap",
        ),
        ("t,a_z_g\n0,1\n,2\n", "column 't' = 'empty': missing time stamp in data row 2 (line 3)"),
        ("time_s,a_z_g\n0,1\nNone,2\n", "column 'time_s' = 'None': missing time stamp in data row 2 (line 3)"),
        # the leftmost column holding a bad cell is named, at its first bad row
        ("t,a_x_g,a_z_g\n0,1,x\n0.002,y,1\n", "column 'a_x_g' = 'y': not a number in data row 2 (line 3)"),
        ("0.1,0.0\n0.2,x\n", "column 'ch2' = 'x': not a number in data row 2 (line 2)"),
        ("0.1,0.0\n0.2\n", "column 'ch2' = 'empty': missing value (NaN) in data row 2 (line 2); fill or cut the gap"),
        (
            "t,a_z_g\n0,1\n0.002,2,3\n",
            "file = 'unreadable': not a CSV table (line 3 has 3 fields, the header 2; check the commas)",
        ),
        # pandas took the first column of this one as its index and read a_z as time: now refused
        (
            "t,a_z_g\n0,1,2\n0.002,2,3\n",
            "file = 'unreadable': not a CSV table (line 2 has 3 fields, the header 2; check the commas)",
        ),
        (
            "0.1,0.0\n0.2,0,1\n",
            "file = 'unreadable': not a CSV table (line 2 has 3 fields, the first line 2; check the commas)",
        ),
        ('t,a_z_g\n0,1\n0.002,"2\n3"\n0.004,1\n', "column 'a_z_g' = '2\\n3': not a number in data row 2 (line 3)"),
        ('t,a_z_g\n0,1\n0.002,"2\n', "file = 'unreadable': not a CSV table (a quote opened in line 3 is never closed)"),
        ('t,"a_z_g\n0,1\n', "file = 'unreadable': not a CSV table (a quote opened in line 1 is never closed)"),
        ("", "file = 'empty': no header and no samples; expected e.g. 'time (s),a_z (m/s^2)'"),
        ("# only\n\n  # comments\n", "file = 'empty': no header and no samples; expected e.g. 'time (s),a_z (m/s^2)'"),
        ("t,a_z_g\n0,1\n", "samples = 1: need at least 2 rows of samples"),
    ],
)
def test_broken_text_is_refused_naming_the_cell(tmp_path, text, expected):
    for gz in (False, True):
        path = _write(tmp_path, "broken", text, gz)
        unit = {"unit": "g", "fs": 100.0} if text[:1].isdigit() else {}
        with pytest.raises(InputFileError) as info:
            read_signal(path, **unit)
        assert str(info.value) == _message(path, expected)


def test_a_bad_cell_deep_in_a_long_record_is_named(tmp_path):
    """The numpy call fails; the scan finds the cell: row and line counted as the pandas reading did."""
    rows = _rows("%.6g", n=30000).split("\n")
    rows[20000] = rows[20000].rsplit(",", 1)[0] + ",12.5.3"
    path = _write(tmp_path, "long", "# a comment\n" + HEADER + "\n".join(rows))
    with pytest.raises(InputFileError) as info:
        read_csv(path)
    assert str(info.value) == _message(
        path, "column 'a_z_mm/s^2' = '12.5.3': not a number in data row 20001 (line 20002)"
    )


@pytest.mark.parametrize(
    "data, words",
    [
        (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "UnicodeDecodeError"),
        (
            "t,a_z (m/s\xb2)\n0,1\n0.002,2\n".encode("latin-1"),
            "UnicodeDecodeError: 'utf-8' codec can't decode byte 0xb2",
        ),
        (b"t,a_z_g\n0,1\n0.002,2\x00\n", "a NUL byte in line 3: a binary file"),
    ],
)
def test_binary_and_undecodable_files_are_unreadable(tmp_path, data, words):
    path = tmp_path / "binary.csv"
    path.write_bytes(data)
    with pytest.raises(InputFileError) as info:
        read_csv(path)
    assert str(info.value).startswith(f"{path}: file = 'unreadable': not a CSV table (") and words in str(info.value)


def test_broken_gzip_streams_are_unreadable(tmp_path):
    whole = gzip.compress((HEADER + _rows("%.6g")).encode())
    cases = {
        "truncated": whole[: len(whole) // 2],
        "not gzip": b"time (s),a_z_g\n0,1\n",
        "bad crc": whole[:-8] + b"\0" * 8,
    }
    for name, data in cases.items():
        path = tmp_path / f"{name.replace(' ', '_')}.csv.gz"
        path.write_bytes(data)
        with pytest.raises(InputFileError, match=r"file = 'unreadable': not a CSV table \(\w+") as info:
            read_signal(path)
        assert str(info.value).startswith(str(path)), name


def _outcome(read, path, options):
    try:
        s = read(path, **options)
    except InputFileError as exc:
        return str(exc)
    return (s.names, s.units, s.fs, s.t0, [s.column(c).tobytes() for c in s.names])


QUOTED = "".join(
    ", ".join(f'"{c}"' for c in line.split(",")) + "\n" for line in (HEADER + _rows("%.5f", n=12)).splitlines()
)
SEEDS = (
    ("# seat\n" + HEADER + _rows("%.5f", n=12), {}),
    (QUOTED, {}),
    (_rows("%.4e", n=12, sep=", "), {"unit": "g", "fs": 500.0}),
    ("t,ax,ax,\n" + _rows("%.5f", n=12).replace("\n", " # c\n"), {"unit": "g"}),
)
PIECES = [
    '"',
    "#",
    " ",
    ",",
    "\n",
    "\t",
    "0",
    "5",
    ".",
    "e",
    "-",
    "+",
    "nan",
    "NA",
    "inf",
    "x",
    '""',
    "\n\n",
    ",,",
    "1e999",
]


def test_mutated_files_read_as_the_pandas_reading_reads_them(tmp_path):
    """Differential fuzz: a mutant gives the pandas reading's Signal or message, or one of the written-down differences.

    Those are: a row longer than the header (pandas shifted the labels onto the wrong columns,
    or refused it in other words), an indented comment line, the unit of a file without a
    header asked for before the rest is parsed, and the wording of 'unreadable'.
    """
    rng = np.random.default_rng(19)
    outcomes = {"same signal": 0, "same message": 0}
    differences = 0
    for i in range(400):
        text, options = SEEDS[i % len(SEEDS)]
        for _ in range(int(rng.integers(1, 4))):
            at = int(rng.integers(0, len(text) + 1))
            kind = int(rng.integers(3))
            if kind == 0:
                text = text[:at] + str(rng.choice(PIECES)) + text[at:]
            elif kind == 1:
                text = text[:at] + text[at + int(rng.integers(1, 4)) :]
            else:
                text = text[:at]
        path = tmp_path / f"mutant{i}.csv"
        path.write_text(text, encoding="utf-8", newline="")
        new, old = _outcome(read_csv, path, options), _outcome(pandas_reading, path, options)
        if new == old:
            outcomes["same signal" if isinstance(new, tuple) else "same message"] += 1
            continue
        differences += 1
        assert isinstance(new, str), f"{text!r}: read, where the pandas reading said {old}"
        unreadable = "file = 'unreadable'" in new and "file = 'unreadable'" in str(old)
        long_row = re.search(r"has \d+ fields, (the header|the first line) \d+; check the commas", new)
        indented = re.search(r"^[ \t]+#", text, flags=re.M)
        no_header = "the first line holds numbers" in new and "file = 'unreadable'" in str(old)
        assert unreadable or long_row or indented or no_header, f"{text!r}\n new: {new}\n old: {old}"
    assert differences < 100 and min(outcomes.values()) > 50, (differences, outcomes)  # most mutants read alike
