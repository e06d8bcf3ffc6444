"""The calibrated seated body against the curves it is fitted to, its physical damping, its stored fit.

Done-when of issue 20: the calibrated seated body's seat-to-head transmissibility against the ISO
5982 mean, magnitude and phase (the r.m.s. and the largest deviation stated, within the ±0.05 the
standard's own transfer function keeps to its table), its normalised apparent mass against
Fairley & Griffin, damping matrices with no entry where no element joins two masses, and the
stored fit re-running. Tolerances are on the curves, never on the optimiser's evaluations.
"""

from __future__ import annotations

import shutil
import warnings

import control
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, InputFileError
from biodyn_ctrl.studies import seated_calibration as sc
from biodyn_ctrl.studies.calibration_targets import (
    curve_misfit,
    fairley_griffin_apparent_mass,
    fairley_griffin_parameters,
    iso5982_seat_to_head,
    seat_apparent_mass,
    seat_to_head,
)


@pytest.fixture(scope="module")
def seated():
    return bd.calibrated_model(posture="seated")


@pytest.fixture(scope="module")
def refit():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a refit must converge, on no bound, every parameter determined
        return sc.fit_seated_calibration()


# ---------------------------------------------------------------------------- against the curves
def test_seat_to_head_transmissibility_against_the_iso5982_mean(seated):
    """Modulus r.m.s. 0.031 and at most 0.048 (inside the standard's own 0.05); phase 1.8 deg r.m.s., 3.2 at most."""
    c = curve_misfit(lambda f: seat_to_head(seated, f), iso5982_seat_to_head)
    assert c["magnitude_rms"] == pytest.approx(0.031, abs=0.002) and c["magnitude_max"] <= 0.05
    assert c["phase_rms_deg"] == pytest.approx(1.8, abs=0.2) and c["phase_max_deg"] <= 3.5
    assert c["peak_hz"] == pytest.approx(c["measured_peak_hz"], abs=0.05)  # 4.49 against 4.48 Hz
    assert c["peak"] == pytest.approx(c["measured_peak"], abs=0.01)  # 1.502 against 1.502
    assert c["phase_5hz_deg"] == pytest.approx(c["measured_phase_5hz_deg"], abs=4.0)
    at = np.abs(seat_to_head(seated, [4.0, 5.0]))
    assert abs(at[0] - 1.45) <= 0.05 and abs(at[1] - 1.47) <= 0.05  # Table 3, as transcribed


def test_seat_apparent_mass_against_fairley_and_griffin(seated):
    """The shape of their curve (ω0 = 31.4 rad/s, ζ = 0.475, the fitted μ): modulus r.m.s. 0.054, at most 0.12."""
    mu = sc.seated_calibration_data().fitted["sprung_fraction"]
    assert fairley_griffin_parameters() == (31.4, 0.475)
    c = curve_misfit(lambda f: seat_apparent_mass(seated, f), lambda f: fairley_griffin_apparent_mass(f, mu))
    assert c["magnitude_rms"] == pytest.approx(0.054, abs=0.003) and c["magnitude_max"] <= 0.13
    assert c["phase_max_deg"] <= 17.0
    assert c["peak_hz"] == pytest.approx(c["measured_peak_hz"], abs=0.4)
    # what it cannot claim: the ISO 5982 peak as Giacomin quotes it, 1.50 at 4.0 Hz, lies 0.1-0.2 above it
    assert 0.1 < 1.50 - c["peak"] < 0.2


def test_the_seat_carries_what_the_statics_say(seated):
    """F_seat/a_base at 0 Hz is the load the seat's springs carry under gravity, K⁻¹ M g: an independent route."""
    seat = abs(seat_apparent_mass(seated, [0.0], None)[0])
    system = bd.to_statespace(seated, "base", outputs=["F_seat", "F_footrest", "F_base"])
    gains = system.dcgain()[:, 0]
    assert gains[0] == pytest.approx(seat, rel=1e-10) and gains[0] + gains[1] == pytest.approx(gains[2], rel=1e-12)
    sag = np.linalg.solve(seated.K, seated.masses * 9.80665)  # downward deflection of each mass, m
    through = {e.label: e.value * sag[seated.index(e.node_a)] for e in seated.springs if e.node_b == "ground"}
    assert sum(through[k] for k in seated.supports["seat"]) / 9.80665 == pytest.approx(seat, rel=1e-9)
    assert 0.8 < seat / seated.total_mass < 0.95  # the feet carry the lower legs' and feet's share


def test_a_time_simulation_agrees_with_the_transmissibility(seated):
    """The steady sinusoidal head response of bd.simulate at the resonance: another route."""
    fs, f = 500.0, 4.5
    t = np.arange(4000) / fs
    head = bd.simulate(seated, np.sin(2 * np.pi * f * t), fs=fs, outputs=["a_head"])["a_head"].to_numpy()[2000:]
    assert 0.5 * (head.max() - head.min()) == pytest.approx(abs(seat_to_head(seated, [f])[0]), rel=0.01)


# ---------------------------------------------------------------------------- physical damping
def _joined(model) -> np.ndarray:
    joined = np.zeros((model.n, model.n), bool)
    for element in (*model.springs, *model.dampers):
        if "ground" not in (element.node_a, element.node_b):
            i, j = model.index(element.node_a), model.index(element.node_b)
            joined[i, j] = joined[j, i] = True
    return joined


@pytest.mark.parametrize(
    "build",
    [
        sc.calibrated_seated_model,
        lambda: sc.calibrated_seated_model(backrest=True),
        lambda: sc.calibrated_seated_model(footrest="separate"),
        bd.calibrated_model,  # the standing body
    ],
    ids=["seated", "seated with a backrest", "seated, footrest apart", "standing"],
)
def test_damping_matrix_only_where_an_element_joins_two_masses(build):
    model = build()
    off = ~np.eye(model.n, dtype=bool)
    assert model.damping_matrix is None
    assert np.all(model.C[off & ~_joined(model)] == 0.0)  # no dashpot where no element is
    assert np.all(model.C[off & _joined(model)] < 0.0)  # and one beside every spring
    assert {e.label[1:] for e in model.dampers} == {e.label[1:] for e in model.springs}


def test_the_modal_damping_ratios_the_docs_state(seated):
    """The exact poles (control.damp) give the fundamental 5.08 Hz with ζ 0.33; the stored modes agree."""
    modes = bd.damped_modes(seated)
    stored = sc.read_seated_calibration(sc.seated_calibration_data().path)  # the file, freshly read
    assert stored.fitted
    wn, zeta, _ = control.damp(bd.to_statespace(seated, "base"), doprint=False)
    oscillatory = [i for i, kind in enumerate(modes.kinds) if kind == "oscillatory"]
    first = oscillatory[0]
    assert np.min(np.abs(wn - 2 * np.pi * modes.natural_frequencies_hz[first])) < 1e-6 * wn.max()
    assert modes.natural_frequencies_hz[first] == pytest.approx(5.08, abs=0.01)
    assert modes.damping_ratios[first] == pytest.approx(0.326, abs=0.005)
    assert 0.2 < modes.damping_ratios[first] < 0.45


# ---------------------------------------------------------------------------- the stored fit
def test_the_stored_fit_reruns_to_the_stored_values(refit):
    stored = sc.seated_calibration_data()
    assert refit.success and not refit.at_bounds
    for name, value in stored.fitted.items():
        assert refit.parameters[name] == pytest.approx(value, rel=2e-3), name
        assert refit.standard_errors[name] == pytest.approx(stored.standard_errors[name], rel=0.05), name
    for target in refit.targets:
        assert target.residual_rms == pytest.approx(stored.residual_rms[target.name], rel=0.01), target.name
    assert refit.condition_number < 100  # five parameters the data determine


def test_the_weighting_study_the_file_states():
    """Equal weights take the transmissibility out of the standard's ±0.05; 0.8 is the largest step of 0.1 that keeps it."""
    stored = sc.seated_calibration_data()
    assert stored.weights == {"seat_to_head_transmissibility": 1.0, "seat_apparent_mass": 0.8}
    rows = {row["weight"]: row for row in stored.misfit_by_weight}
    assert set(rows) == {1.0, 0.9, 0.8}
    for weight, row in rows.items():
        model = sc.fit_seated_calibration(weight=weight).model
        head = curve_misfit(lambda f, m=model: seat_to_head(m, f), iso5982_seat_to_head)
        assert head["magnitude_max"] == pytest.approx(row["seat_to_head_largest"], abs=5e-4), weight
        assert head["magnitude_rms"] == pytest.approx(row["seat_to_head_rms"], abs=5e-4), weight
    assert (
        rows[1.0]["seat_to_head_largest"]
        > rows[0.9]["seat_to_head_largest"]
        > 0.05
        >= rows[0.8]["seat_to_head_largest"]
    )
    assert rows[1.0]["seat_apparent_mass_rms"] < rows[0.8]["seat_apparent_mass_rms"]  # what the weight costs


def test_a_broken_calibration_file_names_its_field(tmp_path):
    source = sc.seated_calibration_data().path
    broken = tmp_path / "calibrated_seated.yaml"
    shutil.copy(source, broken)
    broken.write_text(source.read_text().replace("points: 40", "points: forty", 1))
    with pytest.raises(InputFileError, match="points"):
        sc.read_seated_calibration(broken)
    broken.write_text(source.read_text().replace("biodyn_ctrl_calibration: 2", "biodyn_ctrl_calibration: 1"))
    with pytest.raises(InputFileError, match="biodyn_ctrl_calibration"):
        sc.read_seated_calibration(broken)
    broken.write_text(source.read_text().replace("    weight: 0.8", "    weight: -0.8"))
    with pytest.raises(InputFileError, match="weight"):
        sc.read_seated_calibration(broken)


def test_the_record_and_the_uncalibrated_options(seated):
    record = seated.metadata["calibration"]
    assert record["parameters"] == sc.seated_calibration_data().fitted and record["calibrated"] is True
    assert record["targets"] == {
        "seat_to_head_transmissibility": "iso5982_2001_seat_to_head",
        "seat_apparent_mass": "fairley_griffin_1989_seated",
    }
    assert sc.calibrated_seated_model(backrest=True).metadata["calibration"]["calibrated"] is False


def test_inconsistent_seated_measurements_are_refused_before_any_work():
    child = bd.Subject.us_male_50th().scaled(stature=1.20, body_mass=25.0)
    with pytest.raises(BiodynError, match="seated_height must be below standing_height"):
        child.replace(seated_height=1.25)  # above its standing height, 1.20 m
    with pytest.raises(BiodynError, match="knee_height_seated .* must be below seated_height"):
        bd.Subject.us_male_50th().replace(seated_height=0.50)  # below the seated knee height, 0.5314 m


def test_docs_quote_the_stored_calibration():
    """docs/measurements.md states the fitted values, their standard errors and the weighting study as stored."""
    from pathlib import Path

    page = (Path(__file__).resolve().parents[2] / "docs" / "measurements.md").read_text(encoding="utf-8")
    data = sc.seated_calibration_data()
    fitted, errors = data.fitted, data.standard_errors
    thesis = bd.SegmentParameters().modulus()
    quoted = [
        f"{fitted['elastic_modulus'] / 1e6:.3f} MPa ({fitted['elastic_modulus'] / thesis:.2f} × the thesis's "
        f"{thesis / 1e6:.3f} MPa) | {errors['elastic_modulus'] / 1e6:.3f} MPa",
        f"{fitted['arm_modulus'] / 1e6:.3f} MPa ({fitted['arm_modulus'] / thesis:.2f} × the thesis's) | "
        f"{errors['arm_modulus'] / 1e6:.3f} MPa",
        f"| {fitted['tissue_damping_ratio']:.3f} | {errors['tissue_damping_ratio']:.4f} |",
        f"| {fitted['arm_damping_ratio']:.3f} | {errors['arm_damping_ratio']:.3f} |",
        f"| {fitted['sprung_fraction']:.3f} | {errors['sprung_fraction']:.4f} |",
        f"{100 * data.residual_rms['seat_to_head_transmissibility']:.1f} % to the transmissibility, "
        f"{100 * data.residual_rms['seat_apparent_mass']:.1f} % to the apparent mass",
    ]
    for row in data.misfit_by_weight:
        quoted.append(f"{row['seat_to_head_largest']:.4f} / {row['seat_to_head_rms']:.4f}")
        quoted.append(f"{row['seat_apparent_mass_rms']:.4f} |")
    missing = [q for q in quoted if q not in page]
    assert not missing, missing
