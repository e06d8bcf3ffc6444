"""Tests of biodyn_ctrl.signals: arrays and CSV files to SI signals; every defect refused."""

from pathlib import Path

import numpy as np
import pytest

from biodyn_ctrl.errors import BiodynError, InputFileError
from biodyn_ctrl.exposure.records.signal_files import read_csv
from biodyn_ctrl.signals import STANDARD_GRAVITY, TIME_RTOL, Signal, from_array, parse_label

DATA = Path(__file__).parents[0] / "data"


def write(tmp_path, text, name="s.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_from_array_one_and_several_channels():
    s = from_array(np.arange(10.0), fs=50.0)
    assert list(s.data.columns) == ["a"] and s.units == {"a": "m/s^2"}
    assert s.n_samples == 10 and s.duration == pytest.approx(0.2)
    np.testing.assert_allclose(s.time, np.arange(10) / 50.0)
    m = from_array(np.ones((4, 2)), fs=10.0, names=["a_z", "F"], units=["g", "kN"])
    assert m.units == {"a_z": "m/s^2", "F": "N"}
    np.testing.assert_allclose(m.column("a_z"), STANDARD_GRAVITY)
    np.testing.assert_allclose(m.column("F"), 1000.0)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(samples=[1.0], fs=10.0), "samples"),
        (dict(samples=[1.0, np.nan], fs=10.0), "samples"),
        (dict(samples=[1.0, 2.0], fs=0.0), "fs"),
        (dict(samples=[1.0, 2.0], fs="x"), "fs"),
        (dict(samples=np.ones((3, 2)), fs=10.0, names=["a"]), "names/units"),
        (dict(samples=[1.0, 2.0], fs=10.0, units=["furlong"]), "unit of 'a'"),
    ],
)
def test_from_array_refusals(kwargs, field):
    with pytest.raises(BiodynError) as info:
        from_array(**kwargs)
    assert info.value.field == field


def test_column_missing():
    with pytest.raises(BiodynError, match="column = 'a_y'"):
        from_array([1.0, 2.0], fs=1.0).column("a_y")


def test_parse_label():
    assert parse_label("a_z (m/s^2)") == ("a_z", "m/s^2")
    assert parse_label("t [s]") == ("t", "s")
    assert parse_label("F (N)") == ("F", "N")
    with pytest.raises(BiodynError):
        parse_label("a_z")


def test_read_csv_units_and_rate(tmp_path):
    rows = "\n".join(f"{i * 0.002:.3f},{0.1 * i:.2f},{i:.1f},{i}" for i in range(5))
    path = write(tmp_path, "# comment line\nt [s],a_z [g],a_x (m/s^2),F (N)\n" + rows + "\n")
    s = read_csv(path)
    assert s.fs == pytest.approx(500.0) and s.t0 == 0.0 and s.source == str(path)
    assert s.units == {"a_z": "m/s^2", "a_x": "m/s^2", "F": "N"}
    np.testing.assert_allclose(s.column("a_z"), 0.1 * np.arange(5) * STANDARD_GRAVITY)
    np.testing.assert_allclose(s.column("F"), np.arange(5.0))


def test_read_csv_milliseconds_and_offset(tmp_path):
    path = write(tmp_path, "time (ms),a (m/s^2)\n10,1\n12,2\n14,3\n")
    s = read_csv(path)
    assert s.fs == pytest.approx(500.0) and s.t0 == pytest.approx(0.010)


def test_time_tolerance(tmp_path):
    dt = 0.001
    t = np.arange(100) * dt
    jitter = t.copy()
    jitter[50] += 0.4 * TIME_RTOL * dt  # inside the tolerance
    ok = "\n".join(f"{x:.9f},0.0" for x in jitter)
    assert read_csv(write(tmp_path, "time (s),a (m/s^2)\n" + ok + "\n")).fs == pytest.approx(1000.0)
    jitter[50] += 2 * TIME_RTOL * dt  # outside
    bad = "\n".join(f"{x:.9f},0.0" for x in jitter)
    with pytest.raises(InputFileError, match="not uniform"):
        read_csv(write(tmp_path, "time (s),a (m/s^2)\n" + bad + "\n", "bad.csv"))


@pytest.mark.parametrize(
    "fixture, field, words",
    [
        ("signal_empty.csv", "file", "no header"),
        ("signal_header_only.csv", "samples", "at least 2"),
        ("signal_one_sample.csv", "samples", "at least 2"),
        ("signal_nonnumeric.csv", "column 'a_z (m/s^2)'", "not a number in data row 3"),
        ("signal_nan.csv", "column 'a_z (m/s^2)'", "missing value"),
        ("signal_nonuniform.csv", "column 'time (s)'", "not uniform"),
        ("signal_missing_timestamp.csv", "column 'time (s)'", "missing time stamp"),
        ("signal_decreasing_time.csv", "column 't [s]'", "must increase"),
        ("signal_no_time_column.csv", "time column", "add a column"),
        ("signal_unknown_unit.csv", "unit of 'a_z (furlong/fortnight^2)'", "unknown unit"),
        ("signal_no_unit.csv", "column", "needs a unit"),
    ],
)
def test_broken_files_refused(fixture, field, words):
    path = DATA / fixture
    with pytest.raises(InputFileError) as info:
        read_csv(path)
    assert info.value.field == field
    assert str(info.value).startswith(str(path))
    assert words in str(info.value)


def test_missing_file(tmp_path):
    with pytest.raises(InputFileError, match="does not exist"):
        read_csv(tmp_path / "nope.csv")


def test_duplicate_names_refused(tmp_path):
    path = write(tmp_path, "time (s),a_z (g),a_z (m/s^2)\n0,1,2\n1,1,2\n")
    with pytest.raises(InputFileError, match="second column named 'a_z'"):
        read_csv(path)


def test_a_signal_makes_its_dataframe_on_first_use():
    """Issue 19: a Signal keeps numpy columns; ``data`` is the same table, made when asked for."""
    import pandas as pd

    samples = np.array([[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]])
    s = from_array(samples, fs=10.0, names=["a_x", "a_z"], units=["m/s^2", "g"])
    assert s.names == ("a_x", "a_z") and s.n_samples == 3 and s._frame is None
    z = s.column("a_z")
    assert z.tolist() == [STANDARD_GRAVITY, 3 * STANDARD_GRAVITY, 5 * STANDARD_GRAVITY] and not z.flags.writeable
    frame = s.data
    assert frame is s.data and list(frame.columns) == ["a_x", "a_z"]
    np.testing.assert_array_equal(frame.to_numpy(), np.column_stack([samples[:, 0], samples[:, 1] * STANDARD_GRAVITY]))
    given = np.arange(4.0)
    t = Signal(fs=2.0, data={"a": given}, units={"a": "m/s^2"})
    assert given.flags.writeable and t.column("a").tolist() == [0.0, 1.0, 2.0, 3.0]  # the caller's array untouched
    u = Signal(fs=2.0, data=pd.DataFrame({"F": [1.0, 2.0]}), units={"F": "N"})  # a DataFrame, as before
    assert u.names == ("F",) and u.n_samples == 2 and u.column("F").tolist() == [1.0, 2.0]
    with pytest.raises(BiodynError, match="columns are a_x, a_z"):
        s.column("a_y")
