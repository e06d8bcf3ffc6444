"""``--subject FILE`` with ``--model NAME``: the library's body built for that subject (issue 21 item 3)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import yaml

from biodyn_ctrl import Subject, calibrated_model
from biodyn_ctrl.body.normal_modes import normal_modes
from biodyn_ctrl.cli import main
from biodyn_ctrl.dynamics.modes.modal import damped_modes
from biodyn_ctrl.studies.library import _BUILT, model_library, published_model
from biodyn_ctrl.studies.model_names import BUILT_NAMES, SUBJECT_BODIES, model_names


@pytest.fixture(scope="module")
def subject_file(tmp_path_factory):
    """A heavier, taller person than the preset: 82 kg and every length 4 % longer."""
    preset = Subject.us_male_50th()
    data = {
        "name": "tall subject",
        "units": {"length": "m", "mass": "kg"},
        "body_mass": 82.0,
        "measurements": {key: 1.04 * value for key, value in preset.measurements.items()},
    }
    path = tmp_path_factory.mktemp("subject") / "tall.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def test_modes_of_the_calibrated_body_for_a_subject_are_the_api_s(subject_file, capsys):
    assert main(["modes", "--subject", str(subject_file), "--model", "calibrated", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    model = calibrated_model(Subject.from_file(subject_file))
    normal, damped = normal_modes(model).table(), damped_modes(model).table()
    assert data["total mass (kg)"] == pytest.approx(82.0, rel=1e-12)
    cli_f = [row["frequency (Hz)"] for row in data["normal modes"]]
    np.testing.assert_allclose(cli_f, normal["frequency (Hz)"], rtol=1e-12)
    cli_zeta = [row["damping ratio"] for row in data["damped modes"]]
    np.testing.assert_allclose(cli_zeta, damped["damping ratio"], rtol=1e-9)
    preset_f = normal_modes(calibrated_model()).table()["frequency (Hz)"]
    assert abs(cli_f[0] - preset_f.iloc[0]) > 0.05  # the subject changed the body: not the preset's modes


@pytest.mark.parametrize("name, posture", [("calibrated", "standing"), ("calibrated_seated", "seated")])
def test_frf_of_a_calibrated_body_for_a_subject_is_the_api_s(subject_file, tmp_path, capsys, name, posture):
    out = tmp_path / "frf.csv"
    argv = ["frf", "--subject", str(subject_file), "--model", name, "--fmax", "20", "--step", "0.5"]
    assert main([*argv, "--output", "a_head", "--out", str(out)]) == 0
    table = pd.read_csv(out)
    import biodyn_ctrl as bd

    model = calibrated_model(Subject.from_file(subject_file), posture=posture)
    expected = bd.frequency_response(model, table["frequency (Hz)"].to_numpy(), inputs=["a_base"], outputs=["a_head"])
    np.testing.assert_allclose(table["a_head amplitude (1)"], np.abs(expected.response[:, 0, 0]), rtol=1e-9)
    assert table["a_head amplitude (1)"].iloc[0] == pytest.approx(1.0, abs=1e-9)  # 0 Hz: the head rides the base


def test_every_subject_body_of_the_library_is_built_for_the_subject(subject_file):
    subject = Subject.from_file(subject_file)
    for name in SUBJECT_BODIES:
        assert published_model(name, subject=subject).total_mass == pytest.approx(82.0, rel=1e-12), name
    giacomin = published_model("giacomin_2007_allometric", subject=subject)
    assert giacomin.total_mass == pytest.approx(82.0, rel=1e-12)  # m1 plus the mass on the seat
    np.testing.assert_array_equal(giacomin.M, published_model("giacomin_2007_allometric", body_mass=82.0).M)


def test_the_names_module_names_the_bodies_the_library_builds():
    assert tuple(_BUILT) == BUILT_NAMES
    assert model_names() == tuple(model_library()["name"])


@pytest.mark.parametrize(
    "model, message",
    [
        ("thesis", "--model = 'thesis': is the thesis's published body (its Tables 4.4-5.6), not built from a subject"),
        ("dri", "--model = 'dri': does not depend on a subject; a subject builds standing, calibrated, seated"),
        ("mine.yaml", "--model = 'mine.yaml': a model file is already built for its subject; give either"),
        ("no_such_body", "--model = 'no_such_body': neither a model file (.yaml, .yml or .json) nor a name"),
    ],
)
def test_refusals_are_one_line_before_the_subject_is_read(tmp_path, capsys, model, message):
    absent = tmp_path / "absent.yaml"  # never read: the refusal comes first
    assert main(["modes", "--subject", str(absent), "--model", model]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err


def test_help_lists_the_library_names(capsys):
    with pytest.raises(SystemExit):
        main(["modes", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for name in model_names():
        assert name in text
