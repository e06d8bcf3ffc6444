"""Transfer-function files read back: every kind of damage refused with the file's name.

The fixtures in tests/data/tf_* are exports of a 1-dof oscillator (1 kg, 100 N/m, 1 N·s/m;
outputs x_m and a_m) damaged in one way each.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import control
import numpy as np
import pytest
import scipy.io

from biodyn_ctrl import InputFileError, LumpedModel
from biodyn_ctrl.dynamics.files.matfile_structure import MAX_DEPTH, check_structure
from biodyn_ctrl.dynamics.files.tf_files import export_csv, export_json, export_mat
from biodyn_ctrl.dynamics.files.tf_readback import read_json, read_mat, read_response_csv

DATA = Path(__file__).parents[2] / "data"


@pytest.fixture(scope="module")
def osc() -> control.StateSpace:
    model = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 1.0)], name="osc")
    return model.to_statespace("force", outputs=["x_m", "a_m"])


@pytest.fixture
def exports(osc, tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return {
            "json": export_json(osc, tmp_path / "tf.json"),
            "mat": export_mat(osc, tmp_path / "tf.mat"),
            "csv": export_csv(osc, tmp_path / "tf.csv", freqs_hz=[0.5, 1.0, 2.0, 4.0]),
        }


@pytest.mark.parametrize(
    "fixture, reader, field, fragment",
    [
        # a flipped byte in the array flags of A: SciPy 1.17's loadmat dies with a segmentation fault on it
        ("tf_flags_flipped.mat", read_mat, "MAT-file", "a data element is cut short"),
        ("tf_truncated.mat", read_mat, "MAT-file", "runs past the end of its parent"),
        ("tf_nan.json", read_json, "A", "every value must be finite"),
        ("tf_duplicate_outputs.json", read_json, "outputs", "is given twice"),
        ("tf_negative_frequency.csv", read_response_csv, "row 2, frequency (Hz)", "frequencies must be positive"),
        ("tf_unsorted_frequencies.csv", read_response_csv, "row 3, frequency (Hz)", "strictly increasing"),
        ("tf_edited_amplitude.csv", read_response_csv, "|x_m/F_m| (m/N)", "the amplitude is not |Re + j Im|"),
    ],
)
def test_damaged_exports_are_refused_naming_the_file(fixture, reader, field, fragment):
    path = DATA / fixture
    with pytest.raises(InputFileError) as info:
        reader(path)
    assert str(info.value).startswith(f"{path}: ") and info.value.field == field and fragment in str(info.value)


def test_intact_exports_read_back_exactly(osc, exports):
    for reader in (read_json, read_mat):
        back = reader(exports["json" if reader is read_json else "mat"])
        for key in "ABCD":
            np.testing.assert_array_equal(getattr(back, key), getattr(osc, key))
        assert back.input_labels == osc.input_labels and back.output_labels == osc.output_labels
    frd = read_response_csv(exports["csv"])
    np.testing.assert_allclose(frd.frequency, 2 * np.pi * np.array([0.5, 1.0, 2.0, 4.0]), rtol=1e-15)


def _json_with(path: Path, change) -> Path:
    doc = json.loads(path.read_text())
    change(doc)
    out = path.with_name("changed.json")
    out.write_text(json.dumps(doc))
    return out


@pytest.mark.parametrize(
    "change, field, fragment",
    [
        (lambda d: d["state_space"]["A"][0].__setitem__(0, float("inf")), "A", "finite"),
        (lambda d: d["state_space"]["A"][0].__setitem__(0, True), "A", "numbers only"),
        (lambda d: d["state_space"]["A"][0].__setitem__(0, "1"), "A", "numbers only"),
        (lambda d: d["state_space"]["A"].append([1.0, 2.0]), "A", "must have shape (2, 2)"),
        (lambda d: d["state_space"].pop("D"), "state_space", "the matrices A, B, C, D"),
        (lambda d: d.__setitem__("version", 2), "version", "unknown version"),
        (lambda d: d.__setitem__("version", 1.0), "version", "unknown version"),
        (lambda d: d.__setitem__("format", "other"), "format", "not a biodyn_ctrl export"),
        (lambda d: d.__setitem__("inputs", "F_m"), "inputs", "list of {name, unit} records"),
        (lambda d: d["inputs"][0].__setitem__("name", ""), "inputs", "non-empty text"),
        (lambda d: d["channels"][0].__setitem__("gain", float("nan")), "channels[0].gain", "finite"),
        (lambda d: d["channels"][0].__setitem__("gain", True), "channels[0].gain", "must be a number"),
        (lambda d: d["channels"][0].__setitem__("zeros", [[1.0]]), "channels[0].zeros", "[real, imag] pairs"),
        (lambda d: d["channels"][0].__setitem__("minimal_order", 1.5), "channels[0].minimal_order", "whole number"),
        (lambda d: d["channels"][0].pop("den"), "channels[0]", "missing from the channel record"),
        (lambda d: d["channels"].append(d["channels"][0]), "channels[2]", "the channel is given twice"),
        (lambda d: d["channels"][0].__setitem__("output", "v_m"), "channels[0]", "names a signal the file's"),
    ],
)
def test_each_kind_of_bad_json_value(exports, change, field, fragment):
    path = _json_with(exports["json"], change)
    with pytest.raises(InputFileError) as info:
        read_json(path, channels=True)
    assert str(info.value).startswith(str(path)) and info.value.field == field and fragment in info.value.reason


def test_duplicate_keys_deep_nesting_and_json_nan_are_refused(exports, tmp_path):
    text = exports["json"].read_text()
    (tmp_path / "dup.json").write_text(text.replace('"version": 1', '"version": 1, "version": 2'))
    with pytest.raises(InputFileError, match="key 'version' given twice"):
        read_json(tmp_path / "dup.json")
    (tmp_path / "deep.json").write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(InputFileError, match="nesting deeper than"):
        read_json(tmp_path / "deep.json")
    (tmp_path / "bytes.json").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(InputFileError, match="not UTF-8 text"):
        read_json(tmp_path / "bytes.json")
    with pytest.raises(InputFileError, match="is not a file"):
        read_json(tmp_path)


def _mat_with(path: Path, **changes) -> Path:
    data = {k: v for k, v in scipy.io.loadmat(path).items() if not k.startswith("__")}
    for key, value in changes.items():
        if value is None:
            data.pop(key)
        else:
            data[key] = value
    out = path.with_name("changed.mat")
    scipy.io.savemat(out, data)
    return out


@pytest.mark.parametrize(
    "changes, field, fragment",
    [
        ({"A": np.array([[np.nan, 1.0], [-100.0, -1.0]])}, "A", "finite"),
        ({"A": np.ones((3, 3))}, "A", "must have shape (2, 2)"),
        ({"A": np.ones((2, 2)) * 1j}, "A", "must be real"),
        ({"A": "hello"}, "A", "regular array of numbers"),
        ({"InputName": None}, "InputName", "missing"),
        ({"InputName": np.array([[5.0]])}, "InputName", "column cell array of strings"),
        (
            {"B": np.ones((2, 2)), "D": np.zeros((2, 2)), "InputName": np.array([["F_m"], ["F_m"]], dtype=object)},
            "InputName",
            "is given twice",
        ),
    ],
)
def test_each_kind_of_bad_mat_value(exports, changes, field, fragment):
    path = _mat_with(exports["mat"], **changes)
    with pytest.raises(InputFileError) as info:
        read_mat(path)
    assert info.value.field == field and fragment in info.value.reason


def test_bad_mat_channels(exports):
    path = _mat_with(exports["mat"], k=np.array([[np.nan], [1.0]]))
    with pytest.raises(InputFileError, match="k = 'NaN or inf': every value must be finite"):
        read_mat(path, channels=True)
    path = _mat_with(exports["mat"], num=None)
    with pytest.raises(InputFileError, match="num = None: must be a 2x1 cell array"):
        read_mat(path, channels=True)


def test_mat_structure_refuses_other_files_and_versions(exports, tmp_path):
    raw = exports["mat"].read_bytes()
    check_structure(raw, "ok.mat")  # an export is consistent
    for damaged, fragment in (
        (b"", "not a MATLAB v5 file"),
        (b"\0" * 4096, "not a MATLAB v5 file"),  # SciPy reads this as a valid file
        (raw[:124] + b"\x00\x02IM" + raw[128:], r"v7\.3 \(HDF5\) files are not read"),
        (raw[:126] + b"XX" + raw[128:], "no endianness mark"),
        (raw + b"\0" * 5, "5 bytes of garbage at the end"),
        (raw[:1000], "runs past the end"),
    ):
        with pytest.raises(InputFileError, match=fragment):
            check_structure(damaged, "x.mat")


def test_compressed_mat_files_are_checked_too(osc, exports, tmp_path):
    data = {k: v for k, v in scipy.io.loadmat(exports["mat"]).items() if not k.startswith("__")}
    scipy.io.savemat(tmp_path / "z.mat", data, do_compression=True)  # MATLAB's default
    raw = (tmp_path / "z.mat").read_bytes()
    check_structure(raw, "z.mat")
    np.testing.assert_array_equal(read_mat(tmp_path / "z.mat").A, osc.A)
    damaged = bytearray(raw)
    damaged[200] ^= 0xFF  # inside the first compressed variable
    with pytest.raises(InputFileError, match="z.mat: MAT-file"):
        check_structure(bytes(damaged), "z.mat")


def test_nested_cells_are_bounded(tmp_path):
    value = np.array([[1.0]])
    for _ in range(MAX_DEPTH + 1):
        cell = np.empty((1, 1), dtype=object)
        cell[0, 0] = value
        value = cell
    scipy.io.savemat(tmp_path / "deep.mat", {"x": value})
    with pytest.raises(InputFileError, match=f"cell arrays nest deeper than {MAX_DEPTH} levels"):
        check_structure((tmp_path / "deep.mat").read_bytes(), "deep.mat")


@pytest.mark.parametrize(
    "edit, field, fragment",
    [
        (lambda lines: lines[:1], "rows", "1 to 20000 frequencies"),
        (lambda lines: [lines[0], lines[1] + ",1"] + lines[2:], "row 2", "must have 9"),
        (
            lambda lines: [lines[0], lines[1].replace(lines[1].split(",")[3], "nan", 1)] + lines[2:],
            "row 2, column 4",
            "must be finite",
        ),
        (lambda lines: [lines[0], "x" + lines[1]] + lines[2:], "row 2, column 1", "must be a number"),
        (lambda lines: [lines[0], lines[1], lines[1]] + lines[2:], "row 3, frequency (Hz)", "strictly increasing"),
        (
            lambda lines: ["frequency (Hz),Re x_m/F_m (m/N),Im x_m/F_m (m/N)", "1,2,3"],
            "header",
            "4 columns per channel",
        ),
        (lambda lines: [lines[0].replace("Re x_m", "Re v_m")] + lines[1:], "columns 2-5", "of one channel"),
        (lambda lines: [lines[0].replace("a_m", "x_m")] + lines[1:], "columns 6-9", "the channel is given twice"),
        (
            lambda lines: (
                [",".join(lines[0].split(",")[:5]) + "," + lines[0].split(",", 5)[5].replace("F_m", "F_n")] + lines[1:]
            ),
            "header",
            "every output/input pair",
        ),
        (lambda lines: [], "column 1", "must be 'frequency (Hz)'"),
    ],
)
def test_each_kind_of_bad_csv(exports, edit, field, fragment):
    lines = exports["csv"].read_text().splitlines()
    path = exports["csv"].with_name("changed.csv")
    path.write_text("\n".join(edit(lines)) + "\n")
    with pytest.raises(InputFileError) as info:
        read_response_csv(path)
    assert str(info.value).startswith(str(path)) and info.value.field == field and fragment in info.value.reason


def test_an_empty_csv_file(tmp_path):
    (tmp_path / "empty.csv").write_text("")
    with pytest.raises(InputFileError, match=r"empty\.csv: header = None: the file is empty"):
        read_response_csv(tmp_path / "empty.csv")
