"""The calibrated standing body and the front door ``calibrated_model(subject, posture=...)``.

The standing body claims one number, the 5-6 Hz band of the apparent-mass peak (Matsumoto &
Griffin 2002); its damping is the seated calibration's tissue ratios, carried over. The tests
check that the stored fit re-runs to the stored factor, that the model built from the stored
values peaks where it was asked (a dense grid, independently of the pole search), that its
damping matrix has entries only where an element joins two masses, that the other postures and
bad input are refused by name, and that nothing is fitted at run time.
"""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest
import yaml

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, InputFileError
from biodyn_ctrl.studies import calibration as cal
from biodyn_ctrl.studies.calibration import (
    POSTURES,
    calibrated_model,
    fit_calibration,
    read_standing_calibration,
    standing_body,
    standing_calibration_data,
)
from biodyn_ctrl.studies.seated_calibration import seated_calibration_data


@pytest.fixture(scope="module")
def standing():
    return calibrated_model()


def _dense_peak(model, lo=3.0, hi=9.0) -> tuple[float, float]:
    """The apparent-mass peak (Hz, kg) on uniform grids, 1e-3 Hz then 1e-5 Hz round the top."""

    def top(f):
        magnitude = np.abs(bd.apparent_mass(model, f).complex("F_base"))
        i = int(np.argmax(magnitude))
        return float(f[i]), float(magnitude[i])

    coarse, _ = top(np.arange(lo, hi, 1e-3))
    return top(np.arange(coarse - 2e-3, coarse + 2e-3, 1e-5))


# ---------------------------------------------------------------------------- what it claims
def test_apparent_mass_peaks_at_the_centre_of_the_stated_band(standing):
    data = standing_calibration_data()
    assert data.peak_hz == 5.5 and data.band_hz == (5.0, 6.0)
    assert data.data_set == "matsumoto_griffin_2002_standing"
    f, kg = _dense_peak(standing)
    assert f == pytest.approx(5.5, abs=2e-3)
    assert 1.3 < kg / standing.total_mass < 1.6  # a heavily damped peak; its height is not claimed
    assert bd.apparent_mass(standing, [0.0]).amplitude("F_base")[0] == pytest.approx(68.44, rel=1e-10)


def test_refit_gives_the_stored_factor_back():
    stored = standing_calibration_data().fitted
    result = fit_calibration("standing")
    assert result.stiffness_factor == pytest.approx(stored["stiffness_factor"], rel=1e-5)
    assert result.factor_band == pytest.approx(stored["factor_band"], rel=1e-4)
    assert result.factor_band[0] < result.stiffness_factor < result.factor_band[1]
    assert result.peak_hz == pytest.approx(5.5, abs=1e-4)


def test_the_fit_draws_its_peak_in_the_band(tmp_path):
    result = fit_calibration("standing")
    fig = result.plot(tmp_path / "standing.png")
    assert (tmp_path / "standing.png").read_bytes()[:4] == b"\x89PNG"
    top = fig.axes[0]
    assert top.get_xscale() == "linear" and top.get_ylabel() == "apparent mass / static mass (1)"
    assert any(t.get_text() == "stated peak band 5–6 Hz" for t in top.get_legend().get_texts())
    peak = [line for line in top.get_lines() if line.get_marker() == "o"][0]
    assert peak.get_xdata()[0] == pytest.approx(5.5, abs=1e-3)


def test_damping_is_the_seated_tissues_carried_over(standing):
    seated = seated_calibration_data().fitted
    ratios = standing.metadata["damping"]["damping_ratio"]
    assert ratios["spine"] == ratios["legs"] == seated["tissue_damping_ratio"]
    assert ratios["arms"] == seated["arm_damping_ratio"]
    factor = standing_calibration_data().fitted["stiffness_factor"]
    assert standing.parameters.modulus() == pytest.approx(factor * seated["elastic_modulus"], rel=1e-12)
    assert standing.parameters.modulus_of("upper_arm") == pytest.approx(factor * seated["arm_modulus"], rel=1e-12)
    # c = 2 zeta k / (2 pi 5 Hz) beside every spring
    for spring, damper in zip(standing.springs, standing.dampers):
        group = standing.element_groups()[spring.label]
        assert damper.value * 2 * np.pi * 5.0 / (2 * spring.value) == pytest.approx(ratios[group], rel=1e-12)


def test_its_fundamental_through_control_damp(standing):
    """The modes the docs state: the fundamental near 6.4 Hz with zeta near 0.45, two routes agreeing."""
    modes = bd.damped_modes(standing)
    first = modes.kinds.index("oscillatory")
    wn, zeta, _ = control.damp(bd.to_statespace(standing, "base"), doprint=False)
    assert np.min(np.abs(wn - 2 * np.pi * modes.natural_frequencies_hz[first])) < 1e-6 * wn.max()
    assert modes.natural_frequencies_hz[first] == pytest.approx(6.415, abs=0.01)
    assert modes.damping_ratios[first] == pytest.approx(0.450, abs=0.005)


def test_another_subject_gets_its_own_segments_and_the_stored_values():
    tall = bd.Subject.us_male_50th().scaled(stature=1.85, body_mass=85.0)
    for posture in POSTURES:
        body = calibrated_model(tall, posture=posture)
        assert bd.apparent_mass(body, [0.0]).amplitude("F_base")[0] == pytest.approx(85.0, rel=1e-10)
        assert body.subject is tall
    assert _dense_peak(calibrated_model(tall))[0] != pytest.approx(5.5, abs=1e-3)  # its own resonance


# ---------------------------------------------------------------------------- the front door
def test_no_argument_is_the_standing_body_and_the_library_knows_both(standing):
    assert standing.metadata["posture"] == "standing" and standing.metadata["calibration"]["claims"] == cal.CLAIM
    assert bd.calibrated_model is calibrated_model and bd.fit_calibration is fit_calibration
    np.testing.assert_array_equal(bd.published_model("calibrated").C, standing.C)
    seated = bd.published_model("calibrated_seated")
    np.testing.assert_array_equal(seated.C, calibrated_model(posture="seated").C)
    assert "Matsumoto" in standing.source and "ISO 5982" in standing.source
    assert calibrated_model() is not standing


def test_no_fit_at_run_time(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("calibrated_model() must read the stored values, not fit")

    monkeypatch.setattr(cal, "fit_seated_calibration", refuse)
    monkeypatch.setattr(cal, "fit_standing_calibration", refuse)
    assert calibrated_model().n == 15 and calibrated_model(posture="seated").n == 15


def test_the_command_line_takes_the_calibrated_model(capsys):
    import json

    from biodyn_ctrl.cli import main

    assert main(["modes", "--model", "calibrated", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["damped modes"]
    first = next(row for row in rows if row["damping ratio"] < 1.0)
    assert first["damping ratio"] == pytest.approx(0.450, abs=0.005)


# ---------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("posture", ["lying", "Seated", "", None, 3])
def test_an_unknown_posture_is_refused_with_the_list(posture):
    for call in (lambda: calibrated_model(posture=posture), lambda: fit_calibration(posture)):
        with pytest.raises(BiodynError) as info:
            call()
        assert info.value.field == "posture" and "['standing', 'seated']" in str(info.value)


@pytest.mark.parametrize("bad", ["me.yaml", 68.44, bd.thesis_model])
def test_a_subject_that_is_not_a_subject_is_refused(bad):
    for posture in POSTURES:
        with pytest.raises(BiodynError) as info:
            calibrated_model(bad, posture=posture)
        assert info.value.field == "subject"


@pytest.mark.parametrize("bad", [-1.0, 0.0, float("nan"), "6", True])
def test_a_bad_stiffness_factor_is_refused(bad):
    with pytest.raises(BiodynError, match="stiffness_factor"):
        standing_body(bad, elastic_modulus=1e6, arm_modulus=1e6, tissue_damping_ratio=0.3, arm_damping_ratio=0.3)


def _broken(tmp_path, change) -> Path:
    data = yaml.safe_load(standing_calibration_data().path.read_text(encoding="utf-8"))
    change(data)
    path = tmp_path / "calibrated_standing.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d.pop("fitted"), "fitted"),
        (lambda d: d["fitted"]["stiffness_factor"].update(value="6.7"), "fitted.stiffness_factor.value"),
        (lambda d: d.update(biodyn_ctrl_calibration=1), "biodyn_ctrl_calibration"),
        (lambda d: d["targets"]["peak_frequency"].update(band=[5.0]), "targets.peak_frequency.band"),
        (lambda d: d["targets"]["peak_frequency"].update(value=7.0), "targets.peak_frequency.value"),
        (lambda d: d["fit"]["search"].update(points=2), "fit.search.points"),
        (lambda d: d["carried_over"].update(parameters=["elastic_modulus"]), "carried_over.parameters"),
        (lambda d: d["fit"]["parameters"]["stiffness_factor"].pop("upper"), "fit.parameters.stiffness_factor.upper"),
    ],
)
def test_a_broken_calibration_file_names_the_file_and_field(tmp_path, change, field):
    path = _broken(tmp_path, change)
    with pytest.raises(InputFileError) as info:
        read_standing_calibration(path)
    assert info.value.field == field and str(path) in str(info.value)


def test_bounds_that_cannot_reach_the_band_are_refused(tmp_path):
    path = _broken(tmp_path, lambda d: d["fit"]["parameters"]["stiffness_factor"].update(lower=0.1, upper=1.0))
    with pytest.raises(BiodynError, match="no factor in these bounds"):
        cal.fit_standing_calibration(calibration=read_standing_calibration(path))
