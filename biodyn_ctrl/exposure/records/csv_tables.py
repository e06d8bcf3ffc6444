"""CSV text to labelled columns of finite floats, without pandas: header, comments, quotes, the bad cell.

:func:`~biodyn_ctrl.exposure.records.signal_files.read_csv` reads a CSV record with these
functions. They keep the rules of the pandas reading they replace (issue 19: importing
pandas took 0.3 s of a command that only had to read a record or refuse it) --
``pandas.read_csv(comment="#", skipinitialspace=True, dtype=str, keep_default_na=False)``
and then ``pandas.to_numeric`` on each stripped cell:

* the file is UTF-8 (a leading byte-order mark is dropped), gzipped when its name ends in
  ``.gz``; line ends ``\\n``, ``\\r\\n`` or ``\\r``;
* blank lines and lines of spaces and tabs are skipped, and so are comment lines, whose
  first character other than a space or tab is ``#``; elsewhere ``#`` starts a comment
  that runs to the end of the line (not inside double quotes);
* fields are separated by commas; spaces at the start of a field are skipped; a field may
  be quoted (``"1.5"``, ``""`` for a quote inside it) and then hold commas and line ends;
* the first record is the header; an empty label is ``Unnamed: i`` (``i`` its column from
  0) and a repeated label gets ``.1``, ``.2`` ... as pandas names them;
* a cell is a number when, stripped of white space, it is a decimal number
  (``-1.5``, ``.5``, ``2.``, ``1e-3``) whose value is finite; ``nan``, ``inf``, ``1e999``,
  ``1_000``, ``0x1F`` are not; an empty cell, a missing one at the end of a short row and
  ``nan``, ``na``, ``null``, ``none`` (any case) are missing values;
* a message names the leftmost column holding a bad cell, at its first bad row, with the
  line counted as before: data row + 1 below a header, the data row without one (comment
  and blank lines not counted).

The numbers are parsed by :func:`numpy.loadtxt` (C, correctly rounded) in one call; only
when it fails, or gives a value that is not finite, are the records tokenised in Python to
find the cell to name (the error path) -- or, for the few layouts numpy reads otherwise
(a space before an opening quote, a line of spaces, ``"1"#``), to read the values.

Differences from the pandas reading, all of them files pandas read wrongly or refused
with a misleading message: a row with more fields than the header is refused (pandas
took the first column of such a table as its index and shifted every label onto the
wrong column), a comment line may be indented, a NUL byte makes the file unreadable
(a binary file, not a table), and a line end inside a quoted cell reads as ``\\n``.
"""

from __future__ import annotations

import io
import math
import re
from pathlib import Path
from typing import NamedTuple

import numpy as np

from biodyn_ctrl.errors import InputFileError
from biodyn_ctrl.signals import split_label

__all__ = ["Record", "csv_text", "first_record", "header_labels", "csv_columns", "bad_cell"]

#: A number as ``pandas.to_numeric`` reads a stripped cell (ASCII digits only).
_DECIMAL = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", re.ASCII)
_DECIMALS = re.compile(rf"(?:{_DECIMAL.pattern}\n)*{_DECIMAL.pattern}", re.ASCII)  # a column, one cell a line
_MISSING = ("", "nan", "na", "null", "none")
_TIME_NAMES = ("time", "t")
_START, _FIELD, _QUOTED, _QUOTE_IN_QUOTED = range(4)


class _OpenQuote(Exception):
    """A quoted field that runs to the end of the text."""


class Record(NamedTuple):
    """One record (row) of a CSV text: its fields and where it lies."""

    fields: list[str]
    line: int  # 1-based number of its first line
    start: int  # offset of its first character in the text
    end: int  # offset just after its last line


def _unreadable(where: str, detail: str) -> InputFileError:
    return InputFileError(where, "file", "unreadable", f"not a CSV table ({detail})".replace("\n", " "))


def csv_text(path: Path, where: str) -> str:
    """The text of a CSV file: gunzipped (``.gz``), UTF-8 decoded, line ends made ``\\n``.

    Raises
    ------
    InputFileError
        ``file = 'unreadable'`` for a file that cannot be read, a broken or truncated gzip
        stream, text that is not UTF-8, or a NUL byte (a binary file).
    """
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise _unreadable(where, f"{type(exc).__name__}: {exc}") from None
    if path.name.lower().endswith(".gz"):
        import gzip
        import zlib

        try:
            data = gzip.decompress(data)
        except (OSError, EOFError, zlib.error) as exc:
            raise _unreadable(where, f"{type(exc).__name__}: {exc}") from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise _unreadable(where, f"{type(exc).__name__}: {exc}") from None
    if "\x00" in text:
        line = text.count("\n", 0, text.index("\x00")) + 1
        raise _unreadable(where, f"a NUL byte in line {line}: a binary file")
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    return text


def _split_quoted(record: str) -> list[str] | None:
    """The fields of a record holding a double quote, by pandas' tokeniser; None while a quote is open."""
    fields, field, state = [], [], _START
    for c in record:
        if state == _START:
            if c == " ":
                continue
            if c == '"':
                state = _QUOTED
            elif c == ",":
                fields.append("")
            elif c == "#":
                break
            else:
                field.append(c)
                state = _FIELD
        elif state == _FIELD:
            if c == ",":
                fields.append("".join(field))
                field, state = [], _START
            elif c == "#":
                break
            else:
                field.append(c)
        elif state == _QUOTED:
            if c == '"':
                state = _QUOTE_IN_QUOTED
            else:
                field.append(c)
        elif c == '"':  # "" inside quotes: one quote
            field.append(c)
            state = _QUOTED
        elif c == ",":
            fields.append("".join(field))
            field, state = [], _START
        else:  # text after the closing quote joins the field, '#' included (as pandas does)
            field.append(c)
            state = _FIELD
    if state == _QUOTED:
        return None
    fields.append("".join(field))
    return fields


def _records(text: str, start: int = 0, line: int = 1):
    """Each record of ``text`` from offset ``start`` (the first line numbered ``line``)."""
    pending = None  # a record whose quote is still open: (first line, start, text so far)
    position, size = start, len(text)
    while position < size:
        stop = text.find("\n", position)
        stop = size if stop < 0 else stop
        current = text[position:stop]
        if pending is not None:
            pending = (pending[0], pending[1], pending[2] + "\n" + current)
            fields = _split_quoted(pending[2])
            if fields is not None:
                yield Record(fields, pending[0], pending[1], stop + 1)
                pending = None
        else:
            bare = current.lstrip(" \t")
            if bare and bare[0] != "#":
                if '"' not in current:
                    body = current.split("#", 1)[0] if "#" in current else current
                    fields = [field.lstrip(" ") for field in body.split(",")] if " " in body else body.split(",")
                    yield Record(fields, line, position, stop + 1)
                else:
                    fields = _split_quoted(current)
                    if fields is None:
                        pending = (line, position, current)
                    else:
                        yield Record(fields, line, position, stop + 1)
        position, line = stop + 1, line + 1
    if pending is not None:
        raise _OpenQuote(f"a quote opened in line {pending[0]} is never closed")


def first_record(text: str, where: str) -> Record:
    """The first record of a CSV text: its header, or its first row of numbers.

    Raises
    ------
    InputFileError
        ``file = 'empty'`` for a text of blank and comment lines only; ``'unreadable'``
        for a quote never closed.
    """
    try:
        record = next(_records(text), None)
    except _OpenQuote as exc:
        raise _unreadable(where, str(exc)) from None
    if record is None:
        raise InputFileError(where, "file", "empty", "no header and no samples; expected e.g. 'time (s),a_z (m/s^2)'")
    return record


def header_labels(fields: list[str]) -> list[str]:
    """Column labels from the header's fields, named as pandas names them.

    An empty field is ``Unnamed: i``; a repeated label gets ``.1``, ``.2`` ... (the
    first free one; the unnamed columns are numbered last).

    Examples
    --------
    >>> header_labels(["t", "ax", "ax", "", "ax.1"])
    ['t', 'ax', 'ax.2', 'Unnamed: 3', 'ax.1']
    """
    labels = [field if field else f"Unnamed: {i}" for i, field in enumerate(fields)]
    unnamed = [i for i, field in enumerate(fields) if not field]
    counts: dict[str, int] = {}
    for i in [i for i in range(len(labels)) if fields[i]] + unnamed:
        label = original = labels[i]
        count = counts.get(label, 0)
        while count > 0:
            counts[original] = count + 1
            label = f"{original}.{count}"
            count = count + 1 if label in labels else counts.get(label, 0)
        labels[i] = label
        counts[label] = count + 1
    return labels


def bad_cell(where: str, label: str, row: int, cell: str, offset: int) -> InputFileError:
    """The error for the first cell of a column that is no finite number.

    ``row`` counts data rows from 0; the message names data row ``row + 1`` and line
    ``row + offset`` (2 below a header, 1 without one).
    """
    line = row + offset
    if cell.lower() in _MISSING:
        if split_label(label)[0].strip().lower() in _TIME_NAMES:
            return InputFileError(
                where, f"column {label!r}", cell or "empty", f"missing time stamp in data row {row + 1} (line {line})"
            )
        return InputFileError(
            where,
            f"column {label!r}",
            cell or "empty",
            f"missing value (NaN) in data row {row + 1} (line {line}); fill or cut the gap",
        )
    return InputFileError(where, f"column {label!r}", cell, f"not a number in data row {row + 1} (line {line})")


def _number(cell: str) -> float | None:
    """A stripped cell's finite value, or None (what ``pandas.to_numeric`` would make NaN or inf)."""
    if _DECIMAL.fullmatch(cell) is None:
        return None
    value = float(cell)
    return value if math.isfinite(value) else None


def csv_columns(text: str, first: Record, labels: list[str], where: str, *, header: bool) -> dict[str, np.ndarray]:
    """Each column of a CSV text as finite floats, label -> 1-D array (file order).

    Parameters
    ----------
    text : str
        From :func:`csv_text`.
    first : Record
        From :func:`first_record`: the header (``header=True``; the data start after it) or
        the first row of numbers (``header=False``).
    labels : list of str
        One per column: :func:`header_labels` of the header, or ``ch1, ch2, ...``.
    where : str
        The file, for messages.
    header : bool
        Whether ``first`` is a header.

    Raises
    ------
    InputFileError
        For a row with more fields than the header (``file = 'unreadable'``), a quote never
        closed, and the first cell of the leftmost column holding one that is no finite
        number (:func:`bad_cell`).
    """
    start = first.end if header else first.start
    line = first.line + text.count("\n", first.start, first.end) if header else first.line
    data = text[start:]
    width = len(labels)
    if '"#' not in data:  # numpy reads a comment after a closing quote; pandas kept it in the cell
        import warnings

        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "input contained no data": refused below by count
                table = np.loadtxt(io.StringIO(data), delimiter=",", comments="#", quotechar='"', dtype=float, ndmin=2)
        except ValueError:
            table = None
        if (
            table is not None
            and table.shape[0] > 0
            and table.shape[1] == width
            and np.isfinite(table).all()
            and data.count('"') % 2 == 0  # numpy reads a quote left open at the end; pandas refused it
        ):
            return {label: table[:, j] for j, label in enumerate(labels)}
    return _scanned_columns(text, start, line, labels, where, offset=2 if header else 1)


def _scanned_columns(text: str, start: int, line: int, labels: list[str], where: str, offset: int) -> dict:
    """The error path: the records tokenised in Python, the first bad cell named (or the values read)."""
    width = len(labels)
    rows = []
    try:
        for record in _records(text, start, line):
            if len(record.fields) > width:
                head = "the header" if offset == 2 else "the first line"
                raise _unreadable(
                    where, f"line {record.line} has {len(record.fields)} fields, {head} {width}; check the commas"
                )
            rows.append(record.fields)
    except _OpenQuote as exc:
        raise _unreadable(where, str(exc)) from None
    columns = {}
    for j, label in enumerate(labels):
        cells = [row[j].strip() if j < len(row) else "" for row in rows]
        joined = "\n".join(cells)
        match = _DECIMALS.match(joined)  # the cells before the line where it stops are decimal numbers
        if match is None or joined.count("\n") != len(cells) - 1:  # none, or a quoted cell holds a line end
            good = 0
        elif match.end() == len(joined):
            good = len(cells)
        else:
            good = joined.count("\n", 0, match.end())
        values = np.array(cells[:good], dtype=float)
        finite = np.isfinite(values)
        if not finite.all():  # 1e999: too large for a float
            row = int(np.argmin(finite))
        elif good == len(cells):
            columns[label] = values
            continue
        else:
            row = next(i for i in range(good, len(cells)) if _number(cells[i]) is None)
        raise bad_cell(where, label, row, cells[row], offset)
    return columns
