"""The calibrated standing model: its fit is reproducible, and it gives what it is calibrated to.

The targets are two stated numbers (an apparent-mass peak at 5-6 Hz for standing people, a
damping ratio of 0.475 for seated people), turned into a target curve; the tests check that
the stored targets are those of the data sets, that the target curve is what its formula and an
equivalent LumpedModel give, that re-running the fit from the stored set-up gives the stored
values back, and that the model built from the stored values has its apparent-mass peak and
its fundamental's damping ratio where they were asked for (control.damp on the state space),
with the thesis's masses and topology.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import control
import numpy as np
import pytest
import yaml

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, InputFileError, LumpedModel
from biodyn_ctrl.studies import calibration as cal
from biodyn_ctrl.studies.calibration import (
    calibrated_model,
    calibration_data,
    calibration_target,
    fit_calibration,
    read_calibration,
    target_natural_frequency,
)
from biodyn_ctrl.studies.fitting import FitWarning


@pytest.fixture(scope="module")
def refit():
    with warnings.catch_warnings():
        warnings.simplefilter("error", FitWarning)  # a fit that warns is not a calibration
        return fit_calibration()


def _dense_peak(model, lo=3.0, hi=9.0) -> tuple[float, float]:
    """The apparent-mass peak (Hz, kg) on uniform grids, 1e-3 Hz then 1e-5 Hz round the top: the route
    independent of the pole search."""

    def top(f):
        magnitude = np.abs(bd.apparent_mass(model, f).complex("F_base"))
        i = int(np.argmax(magnitude))
        return float(f[i]), float(magnitude[i])

    coarse, _ = top(np.arange(lo, hi, 1e-3))
    return top(np.arange(coarse - 2e-3, coarse + 2e-3, 1e-5))


# ---------------------------------------------------------------------------- the fit
def test_refit_gives_the_stored_values_back(refit):
    data = calibration_data()
    record = {name: (refit.parameters[name], refit.standard_errors[name]) for name in refit.parameters}
    message = (
        f"the fit moved; new values for {data.path.name}: {record}, residual_rms {refit.residual_rms:.4g}, "
        f"evaluations {refit.nfev}"
    )
    assert refit.success and not refit.at_bounds, refit.message
    for name, stored in data.fitted.items():
        # Stored to 8 digits. least_squares stops when its step is below xtol (1e-8) times the size of
        # its internal (log) variables, |log E| ~ 16, so a release that takes one step more or fewer
        # (the count is not asserted: it depends on the scipy/LAPACK build) may end ~3e-7 away.
        assert refit.parameters[name] == pytest.approx(stored, rel=2e-6), message
        assert abs(refit.parameters[name] - stored) < 0.01 * data.standard_errors[name], message
        assert refit.standard_errors[name] == pytest.approx(data.standard_errors[name], rel=5e-3), message  # 3 digits
    assert refit.residual_rms == pytest.approx(data.residual_rms, rel=1e-3), message


def test_the_fit_uses_the_stored_setup(refit):
    data = calibration_data()
    np.testing.assert_array_equal(refit.freqs_hz, np.geomspace(0.5, 10.0, 40))
    assert refit.quantity == "normalised_apparent_mass" and refit.has_phase and data.phase
    np.testing.assert_array_equal(refit.measured, calibration_target(data.freqs_hz))
    assert refit.initial == {name: spec[0] for name, spec in data.parameters.items()}
    assert refit.scales == {"elastic_modulus": "log", "damping_ratio": "log"}
    # the thesis's E is the starting point: the fit moved it by the factor that lifts 2.09 Hz to ~6.5 Hz
    assert data.parameters["elastic_modulus"][0] == pytest.approx(bd.standing_model().parameters.modulus(), rel=1e-7)


def test_fitted_modulus_agrees_with_the_scaling_law():
    """E scales every spring alike, so f ∝ √E: the E that moves the thesis model's fundamental to the
    target's f0 is E0 (f0/f1)². The fit, which also sees the higher modes, lands within 1 % of it."""
    data = calibration_data()
    thesis_like = bd.standing_model()
    e_law = thesis_like.parameters.modulus() * (data.natural_frequency_hz / thesis_like.natural_frequencies()[0]) ** 2
    assert data.fitted["elastic_modulus"] == pytest.approx(e_law, rel=0.01)
    assert data.fitted["elastic_modulus"] != pytest.approx(e_law, rel=1e-4)  # the fit is not the law restated


# ---------------------------------------------------------------------------- the targets
def test_targets_are_the_stated_numbers_of_the_data_sets():
    data = calibration_data()
    band = bd.measured_summary(data.data_sets["peak_frequency"])
    assert tuple(band["value"]) == data.band_hz == (5.0, 6.0) and set(band["unit"]) == {"Hz"}
    assert data.peak_hz == pytest.approx(sum(data.band_hz) / 2, abs=0)
    seated = bd.measured_summary(data.data_sets["damping_ratio"])
    stated = seated.loc[seated["quantity"].str.startswith("damping ratio"), "value"]
    assert stated.tolist() == [data.damping_ratio] == [0.475]
    postures = bd.measured_data().set_index("name")["posture"]
    assert postures[data.data_sets["peak_frequency"]].startswith("standing")
    assert postures[data.data_sets["damping_ratio"]].startswith("seated")  # as the docs say: a seated value


def test_target_values_derived_from_the_model_and_the_targets():
    data = calibration_data()
    mass = bd.effective_modal_mass(bd.standing_model())
    fraction = float(mass["effective mass (%)"].iloc[0]) / 100
    assert data.sprung_fraction == pytest.approx(fraction, rel=1e-8)
    stiffer = bd.effective_modal_mass(bd.standing_model(elastic_modulus=1e7))  # shapes do not depend on E
    assert float(stiffer["effective mass (%)"].iloc[0]) / 100 == pytest.approx(fraction, rel=1e-9)
    assert data.natural_frequency_hz == pytest.approx(
        target_natural_frequency(data.peak_hz, data.damping_ratio, data.sprung_fraction), rel=1e-7
    )


def test_target_peaks_where_asked_and_is_one_at_zero():
    f = np.arange(4.0, 7.0, 1e-5)
    magnitude = np.abs(calibration_target(f))
    assert f[np.argmax(magnitude)] == pytest.approx(5.5, abs=2e-5)
    assert calibration_target([0.0])[0] == 1.0


def test_target_is_fairley_and_griffins_structure_as_a_lumped_model():
    """(1 - mu) + mu T(f) is the normalised apparent mass of a sprung mass mu on k, c plus a base mass 1 - mu."""
    data = calibration_data()
    mu, w0, zeta = data.sprung_fraction, 2 * math.pi * data.natural_frequency_hz, data.damping_ratio
    idealised = LumpedModel(
        {"sprung": mu},
        [("sprung", "ground", w0 * w0 * mu)],
        [("sprung", "ground", 2 * zeta * w0 * mu)],
        base_mass=1.0 - mu,
    )
    f = np.geomspace(0.1, 40.0, 200)
    expected = bd.apparent_mass(idealised, f, normalized=True).complex("F_base")
    np.testing.assert_allclose(calibration_target(f), expected, rtol=1e-10)


def test_one_dof_peak_ratio_is_the_textbook_value():
    """For mu = 1 the peak of |(1 + 2jζr)/(1 - r² + 2jζr)| is at r = sqrt(sqrt(1 + 8ζ²) - 1)/(2ζ)."""
    for zeta in (0.1, 0.3, 0.475, 0.6):
        r = math.sqrt(math.sqrt(1 + 8 * zeta**2) - 1) / (2 * zeta)
        assert 1.0 / target_natural_frequency(1.0, zeta, 1.0) == pytest.approx(r, rel=1e-8)


# ---------------------------------------------------------------------------- the model
def test_resonance_lies_at_the_target():
    """The apparent mass peaks inside the stated 5-6 Hz band, and at 5.5 Hz to within the flat top of
    the target: a curve that matches the target to r.m.s. e can place its peak anywhere the target is
    within e of its maximum (5.30-5.70 Hz for e = 0.19 %), so no tighter tolerance is meaningful."""
    data = calibration_data()
    model = calibrated_model()
    peak_hz, peak_kg = _dense_peak(model)
    assert data.band_hz[0] < peak_hz < data.band_hz[1]
    f = np.arange(4.0, 7.0, 1e-4)
    target = np.abs(calibration_target(f))
    top = f[target >= (1 - data.residual_rms) * target.max()]
    assert top[0] < 5.4 and top[-1] > 5.6  # the tolerance this gives is about ±0.2 Hz
    assert top[0] <= peak_hz <= top[-1]
    assert abs(peak_hz - data.peak_hz) < 0.01  # what it achieves: 5.497 Hz
    from biodyn_ctrl.reproduction.measured_comparison import comparison_table

    row = comparison_table({"calibrated": model}).iloc[0]  # the pole-search route agrees with the grid
    assert row["apparent-mass peak (Hz)"] == pytest.approx(peak_hz, abs=2e-4)
    assert row["apparent-mass peak (kg)"] == pytest.approx(peak_kg, rel=1e-7)


def test_fundamental_damping_ratio_through_control_damp():
    """control.damp of the base-excitation state space: every mode has the fitted ratio, which is the
    stated 0.475 to within 1 % (the fitted 0.4744 is 0.12 % low: the body's higher modes, which the
    target's rigid mass lacks, take a little of the peak's breadth)."""
    data = calibration_data()
    model = calibrated_model()
    wn, zeta, _ = control.damp(model.to_statespace("base"), doprint=False)
    order = np.argsort(wn)
    assert zeta[order[0]] == pytest.approx(data.fitted["damping_ratio"], rel=1e-9)
    np.testing.assert_allclose(zeta, data.fitted["damping_ratio"], rtol=1e-8)
    assert abs(zeta[order[0]] - data.damping_ratio) <= 0.01 * data.damping_ratio
    modes = bd.damped_modes(model)
    assert modes.damping_ratios[0] == pytest.approx(zeta[order[0]], rel=1e-9)
    assert wn[order[0]] / (2 * np.pi) == pytest.approx(data.natural_frequency_hz, rel=0.005)
    assert 0.001 > bd.damped_modes(bd.standing_model()).damping_ratios[0]  # the thesis's, for contrast


def test_masses_and_topology_are_the_thesis_s():
    model, thesis_like = calibrated_model(), bd.standing_model()
    np.testing.assert_array_equal(model.masses, thesis_like.masses)
    assert model.dofs == thesis_like.dofs and model.total_mass == pytest.approx(68.44, rel=1e-12)
    assert [(s.node_a, s.node_b, s.label) for s in model.springs] == [
        (s.node_a, s.node_b, s.label) for s in thesis_like.springs
    ]
    ratio = calibration_data().fitted["elastic_modulus"] / thesis_like.parameters.modulus()
    np.testing.assert_allclose(model.K, ratio * thesis_like.K, rtol=1e-12)  # every spring scaled alike
    static = bd.apparent_mass(model, [0.0]).complex("F_base")[0]
    assert static.real == pytest.approx(68.44, rel=1e-9) and abs(static.imag) < 1e-9


def test_another_subject_gets_the_stored_parameters_on_its_own_segments():
    subject = bd.Subject.us_male_50th().scaled(stature=1.9, body_mass=90.0)
    model = calibrated_model(subject)
    own = bd.standing_model(subject)
    np.testing.assert_array_equal(model.masses, own.masses)
    assert model.parameters.modulus() == calibration_data().fitted["elastic_modulus"]
    assert bd.damped_modes(model).damping_ratios[0] == pytest.approx(
        calibration_data().fitted["damping_ratio"], rel=1e-9
    )
    assert model.total_mass == pytest.approx(own.total_mass) and model.total_mass != pytest.approx(68.44)
    assert _dense_peak(model)[0] != pytest.approx(_dense_peak(calibrated_model())[0], abs=1e-3)  # its own resonance


def test_model_carries_its_sources_and_record():
    model = calibrated_model()
    assert "Matsumoto" in model.source and "Fairley" in model.source and "Evaluation of damping" in model.source
    record = model.metadata["calibration"]
    assert record["parameters"] == calibration_data().fitted and "not measured" in record["target_is"]
    assert model.metadata["damping"] == {"kind": "modal", "damping_ratio": calibration_data().fitted["damping_ratio"]}
    assert calibrated_model() is not model


def test_no_fit_at_run_time(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("calibrated_model() must read the stored values, not fit")

    import biodyn_ctrl.studies.fitting

    monkeypatch.setattr(biodyn_ctrl.studies.fitting, "fit", refuse)  # the fit calibration.py would import
    assert calibrated_model().n == 15
    with pytest.raises(AssertionError, match="must read the stored values"):  # the patch is the one it uses
        cal.fit_calibration()


def test_the_library_and_the_command_line_know_it(capsys):
    model = bd.published_model("calibrated")
    np.testing.assert_array_equal(model.C, calibrated_model().C)
    assert model.metadata["posture"] == "standing" and all(a for a in model.metadata["read_at"])
    row = bd.model_library().set_index("name").loc["calibrated"]
    assert "SEATED" in row["description"] and "not fitted to any measured curve" in row["description"]
    assert bd.calibrated_model is calibrated_model
    import json

    from biodyn_ctrl.cli import main

    assert main(["modes", "--model", "calibrated", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["damped modes"]
    assert rows[0]["damping ratio"] == pytest.approx(calibration_data().fitted["damping_ratio"], rel=1e-9)


# ---------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("bad", ["me.yaml", 68.44, bd.thesis_model])
def test_a_subject_that_is_not_a_subject_is_refused(bad):
    with pytest.raises(BiodynError) as info:
        calibrated_model(bad)
    assert info.value.field == "subject"


def _broken(tmp_path, change) -> Path:
    data = yaml.safe_load(calibration_data().path.read_text(encoding="utf-8"))
    change(data)
    path = tmp_path / "calibration.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d.pop("fitted"), "fitted"),
        (lambda d: d["fitted"]["damping_ratio"].update(value="0.47"), "fitted.damping_ratio.value"),
        (lambda d: d.update(biodyn_ctrl_calibration=2), "biodyn_ctrl_calibration"),
        (lambda d: d["targets"]["peak_frequency"].update(band=[5.0]), "targets.peak_frequency.band"),
        (lambda d: d["target_curve"]["frequencies"].update(points=2), "target_curve.frequencies.points"),
        (lambda d: d["target_curve"]["frequencies"].update(spacing="linear"), "target_curve.frequencies.spacing"),
        (lambda d: d["fit"].update(phase="yes"), "fit.phase"),
        (lambda d: d["fit"]["parameters"]["elastic_modulus"].pop("upper"), "fit.parameters.elastic_modulus.upper"),
    ],
)
def test_a_broken_calibration_file_names_the_file_and_field(tmp_path, change, field):
    path = _broken(tmp_path, change)
    with pytest.raises(InputFileError) as info:
        read_calibration(path)
    assert info.value.field == field and str(path) in str(info.value)


def test_a_broken_setup_is_refused_before_fitting(tmp_path):
    """Bounds that do not hold the initial value: bd.fit's own check, before any optimisation."""
    path = _broken(tmp_path, lambda d: d["fit"]["parameters"]["damping_ratio"].update(initial=0.99))
    with pytest.raises(BiodynError, match="outside"):
        fit_calibration(calibration=read_calibration(path))


def test_the_alternatives_docs_measurements_rejects():
    """docs/measurements.md says why the set-up is what it is; the numbers it quotes for the alternatives."""
    data = calibration_data()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        wide = np.geomspace(0.5, 20.0, 40)  # up to 20 Hz: the higher modes pull the fit
        result = bd.fit(
            cal.calibration_build, wide, calibration_target(wide), data.parameters, quantity="normalised_apparent_mass"
        )
        assert result.parameters["damping_ratio"] == pytest.approx(0.461, abs=5e-4)
        assert _dense_peak(result.model)[0] == pytest.approx(5.54, abs=0.005)
        bare = cal._shape(data.freqs_hz / target_natural_frequency(5.5, 0.475, 1.0), 0.475, 1.0)  # mu = 1
        result = bd.fit(
            cal.calibration_build, data.freqs_hz, bare, data.parameters, quantity="normalised_apparent_mass"
        )
        assert result.parameters["damping_ratio"] == pytest.approx(0.420, abs=5e-4)
        assert _dense_peak(result.model)[0] == pytest.approx(5.59, abs=0.005)
    dashpots = bd.damped_modes(bd.standing_model(elastic_modulus=data.fitted["elastic_modulus"], clearance=0.004))
    assert dashpots.kinds[0] == "oscillatory" and dashpots.damping_ratios[0] == pytest.approx(0.23, abs=0.005)
    assert int(np.sum(dashpots.damping_ratios[:8] >= 0.999)) == 4
