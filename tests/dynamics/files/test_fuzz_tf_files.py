"""Fuzzing the transfer-function read-back: damaged JSON, .mat and CSV exports.

Exports of a 2-dof chain are damaged at random (bytes truncated, flipped, deleted or inserted;
JSON keys deleted and values replaced by others of another type; CSV cells replaced) and read
back. The only outcomes allowed are a valid system (finite matrices of consistent shapes,
distinct signal names) or a :class:`~biodyn_ctrl.errors.InputFileError` whose message starts
with the file's name -- never another exception, never a hang, never a crash of the process
(SciPy's own ``loadmat`` can die with a segmentation fault on a damaged file; the structure
check of :mod:`biodyn_ctrl.dynamics.files.matfile_structure` comes first).
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import control
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from biodyn_ctrl import InputFileError, LumpedModel
from biodyn_ctrl.dynamics.files.tf_files import export_csv, export_json, export_mat
from biodyn_ctrl.dynamics.files.tf_readback import read_json, read_mat, read_response_csv

FUZZ = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(scope="module")
def exports(tmp_path_factory) -> dict[str, Path]:
    chain = LumpedModel(
        {"a": 2.0, "b": 1.0}, [("a", "ground", 1e4), ("a", "b", 5e3)], [("a", "ground", 20.0), ("a", "b", 5.0)]
    )
    system = chain.to_statespace(inputs=["F_a"], outputs=["x_b", "a_a"])
    folder = tmp_path_factory.mktemp("tf")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return {
            "json": export_json(system, folder / "tf.json"),
            "mat": export_mat(system, folder / "tf.mat"),
            "csv": export_csv(system, folder / "tf.csv", freqs_hz=(1.0, 100.0)),
        }


def _read(reader, path: Path, time_limit, **options):
    with time_limit(5.0):
        try:
            return reader(path, **options)
        except InputFileError as exc:
            assert str(exc).startswith(f"{path}: ") and "\n" not in str(exc)
            return None


def _check(result) -> None:
    if isinstance(result, control.StateSpace):
        for key in "ABCD":
            assert np.all(np.isfinite(getattr(result, key)))
        assert len(set(result.input_labels)) == result.ninputs and len(set(result.output_labels)) == result.noutputs
    elif isinstance(result, control.FrequencyResponseData):
        assert np.all(np.isfinite(result.frdata)) and np.all(np.diff(result.frequency) > 0) and result.frequency[0] > 0
    elif isinstance(result, dict):
        for channel in result.values():
            assert np.all(np.isfinite(channel.den)) and np.all(np.isfinite(channel.poles)) and np.isfinite(channel.gain)
    else:
        assert result is None


@FUZZ
@given(st.data(), st.booleans())
def test_damaged_json_documents(exports, tmp_path_factory, mutations, time_limit, data, channels):
    doc = data.draw(mutations.of_document(json.loads(exports["json"].read_text())))
    path = tmp_path_factory.mktemp("j") / "tf.json"
    path.write_text(json.dumps(doc))
    _check(_read(read_json, path, time_limit, channels=channels))


@FUZZ
@given(st.data(), st.sampled_from(["json", "mat", "csv"]), st.booleans())
def test_damaged_bytes(exports, tmp_path_factory, mutations, time_limit, data, kind, channels):
    path = tmp_path_factory.mktemp("b") / f"tf.{kind}"
    path.write_bytes(data.draw(mutations.of_bytes(exports[kind].read_bytes())))
    if kind == "csv":
        _check(_read(read_response_csv, path, time_limit))
    else:
        _check(_read(read_json if kind == "json" else read_mat, path, time_limit, channels=channels))


@FUZZ
@given(st.data())
def test_damaged_csv_cells(exports, tmp_path_factory, time_limit, data):
    rows = [line.split(",") for line in exports["csv"].read_text().splitlines()]
    for _ in range(data.draw(st.integers(1, 3))):
        r = data.draw(st.integers(0, len(rows) - 1))
        c = data.draw(st.integers(0, len(rows[r]) - 1))
        rows[r][c] = data.draw(st.sampled_from(["", "nan", "inf", "-1", "0", "1e400", "x", "1,2", '"', "Re x/y (m)"]))
    path = tmp_path_factory.mktemp("c") / "tf.csv"
    path.write_text("\n".join(",".join(row) for row in rows) + "\n")
    _check(_read(read_response_csv, path, time_limit))
