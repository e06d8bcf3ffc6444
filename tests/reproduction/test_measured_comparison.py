"""How the models compare with measurements: the table's numbers by independent routes, the stated values."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl.reproduction import measured_comparison as mc


@pytest.fixture(scope="module")
def compared():
    models = mc.comparison_models()
    curves = mc.comparison_curves(models)
    return models, curves, mc.comparison_table(models, curves).set_index("model")


def test_the_four_models_and_the_columns(compared):
    models, curves, table = compared
    assert list(models) == list(mc.COMPARED) == table.index.tolist() == ["standing", "thesis", "calibrated", "dri"]
    assert list(table.reset_index().columns) == list(mc.TABLE_COLUMNS)
    for curve in curves.values():
        assert list(curve.columns) == list(mc.CURVE_COLUMNS) and curve.index.name == "frequency (Hz)"
        assert curve.index[0] == pytest.approx(0.5) and curve.index[-1] == pytest.approx(40.0)
    assert table.loc["dri", "posture"] == "seated" and set(table["posture"].drop("dri")) == {"standing"}


@pytest.mark.parametrize("name", ["standing", "thesis", "calibrated", "dri"])
def test_apparent_mass_peak_agrees_with_a_dense_grid(compared, name):
    """The pole search and golden-section refinement against a uniform 1e-4 Hz grid round the peak."""
    models, _, table = compared
    f0 = table.loc[name, "apparent-mass peak (Hz)"]
    f = np.arange(f0 - 0.05, f0 + 0.05, 1e-5)
    magnitude = np.abs(bd.apparent_mass(models[name], f).complex("F_base"))
    assert f[np.argmax(magnitude)] == pytest.approx(f0, abs=2e-5)
    assert table.loc[name, "apparent-mass peak (kg)"] == pytest.approx(magnitude.max(), rel=1e-6)
    assert table.loc[name, "apparent-mass peak, normalised (1)"] == pytest.approx(
        table.loc[name, "apparent-mass peak (kg)"] / models[name].total_mass, rel=1e-12
    )
    coarse = np.geomspace(0.5, 40.0, 4000)  # and it is the largest on the whole band
    assert np.abs(bd.apparent_mass(models[name], coarse).complex("F_base")).max() <= magnitude.max() * (1 + 1e-9)


def test_fundamentals_are_those_of_control_damp(compared):
    import control

    models, _, table = compared
    for name, model in models.items():
        wn, zeta, poles = control.damp(model.to_statespace("base"), doprint=False)
        oscillatory = np.abs(poles.imag) > 0
        i = np.argmin(np.where(oscillatory, wn, np.inf))
        assert table.loc[name, "fundamental (Hz)"] == pytest.approx(wn[i] / (2 * np.pi), rel=1e-9), name
        assert table.loc[name, "damping ratio of the fundamental"] == pytest.approx(zeta[i], rel=1e-7), name


def test_what_the_docs_state(compared):
    """The numbers docs/measurements.md and the report quote."""
    _, _, table = compared
    assert table.loc["standing", "apparent-mass peak (Hz)"] == pytest.approx(2.087, abs=1e-3)
    assert table.loc["standing", "apparent-mass peak (kg)"] == pytest.approx(3.22e4, rel=0.005)
    assert table.loc["standing", "head-transmissibility peak (1)"] == pytest.approx(576, rel=0.002)
    assert 5.0 < table.loc["thesis", "apparent-mass peak (Hz)"] < 6.0
    cal = table.loc["calibrated"]
    assert 5.49 < cal["apparent-mass peak (Hz)"] < 5.51 and cal["apparent-mass peak, normalised (1)"] == pytest.approx(
        1.471, abs=0.005
    )
    assert cal["damping ratio of the fundamental"] == pytest.approx(0.450, abs=5e-4)
    assert cal["absorbed-power maxima in the stated band (Hz)"] == "none"
    assert table.loc["thesis", "absorbed-power maxima in the stated band (Hz)"] == "21.6"
    assert table.loc["dri", "fundamental (Hz)"] == pytest.approx(52.90 / (2 * np.pi), rel=1e-9)


def test_no_absorbed_power_maximum_means_a_monotone_curve_in_the_band(compared):
    _, curves, table = compared
    low, high = mc.stated_values()["absorbed_power_band"]
    for name, curve in curves.items():
        inside = curve.loc[(curve.index >= low) & (curve.index <= high), mc.CURVE_COLUMNS[3]].to_numpy()
        interior = np.any((inside[1:-1] > inside[:-2]) & (inside[1:-1] >= inside[2:]))
        assert interior == (table.loc[name, "absorbed-power maxima in the stated band (Hz)"] != "none"), name


def test_local_maxima_are_parabola_vertices():
    f = np.linspace(0.0, 10.0, 41)
    values = 5.0 - (f - 3.1) ** 2  # an exact parabola, vertex between grid points
    assert mc._local_maxima(f, values, (0.0, 10.0)) == [pytest.approx(3.1, abs=1e-12)]
    assert mc._local_maxima(f, values, (4.0, 10.0)) == []
    assert mc._local_maxima(f, f.copy(), (0.0, 10.0)) == []  # monotone: no interior maximum


def test_stated_values_are_the_data_sets():
    stated = mc.stated_values()
    assert stated["apparent_mass_band"] == tuple(bd.measured_summary("matsumoto_griffin_2002_standing")["value"])
    assert stated["head_resonances"] == (2.0, 6.0, 20.0)
    assert stated["absorbed_power_band"] == (20.0, 24.0)
    assert stated["absorbed_power_band_data_set"] == "nawayseh_hamdan_2020_standing"


def test_curves_are_the_named_responses(compared):
    models, curves, _ = compared
    model, curve = models["calibrated"], curves["calibrated"]
    f = curve.index.to_numpy()[::50]
    np.testing.assert_allclose(
        curve[mc.CURVE_COLUMNS[0]].to_numpy()[::50], np.abs(bd.apparent_mass(model, f).complex("F_base")), rtol=1e-8
    )  # the default route's promise, each value to 1e-8 of itself (the full grid and these points are two runs)
    np.testing.assert_allclose(
        curve[mc.CURVE_COLUMNS[2]].to_numpy()[::50],
        bd.transmissibility(model, f, to="head").amplitude("a_head"),
        rtol=1e-8,
    )
    power = bd.absorbed_power(model, f).complex("P_absorbed").real / model.total_mass
    # P = −Im(M)/ω: the default route holds M to 1e-8 of |M| (on the full grid and on these few points alike),
    # so P to 1e-8 |M|/ω -- relative to P itself more where Im(M) is small beside |M| (low frequencies)
    scale = np.abs(bd.apparent_mass(model, f).complex("F_base")) / (2 * np.pi * f) / model.total_mass
    assert np.all(np.abs(curve[mc.CURVE_COLUMNS[3]].to_numpy()[::50] - power) <= 1e-8 * scale)
    # the sharp peaks of the nearly undamped model are resolved: its curve reaches the true peak height
    standing = curves["standing"][mc.CURVE_COLUMNS[0]]
    assert standing.max() == pytest.approx(mc.comparison_table({"standing": models["standing"]}).iloc[0, 3], rel=0.01)


def test_the_section_quotes_the_table(compared):
    _, _, table = compared
    lines = mc.comparison_lines(table.reset_index(), "figures/x.png", "[a](a)")
    text = "\n".join(lines)
    assert lines[0] == "## How the models compare with measurements" and "![" in text and "Files: [a](a)" in text
    assert "fitted to the band alone" in text and "seated" in text
    assert f"{table.loc['calibrated', 'apparent-mass peak (Hz)']:.3g} Hz" in text
    labels = mc.curve_labels(table.reset_index())
    assert set(labels) == set(mc.COMPARED) and "SEATED" in labels["calibrated"] and "SEATED" in labels["dri"]


def test_another_subject(compared):
    subject = bd.Subject.us_male_50th().scaled(stature=1.6, body_mass=55.0)
    models = mc.comparison_models(subject)
    assert models["standing"].subject == subject and models["calibrated"].subject == subject
    assert isinstance(mc.comparison_table(models), pd.DataFrame)


def test_docs_page_quotes_the_computed_numbers(compared):
    """docs/measurements.md states numbers in prose and tables; each is the computed one, as printed."""
    from pathlib import Path

    from biodyn_ctrl.studies.calibration import standing_calibration_data
    from biodyn_ctrl.studies.seated_calibration import seated_calibration_data

    page = (Path(__file__).resolve().parents[2] / "docs" / "measurements.md").read_text(encoding="utf-8")
    models, _, table = compared
    cal, sta, the = table.loc["calibrated"], table.loc["standing"], table.loc["thesis"]
    standing, seated = standing_calibration_data().fitted, seated_calibration_data().fitted
    factor = standing["stiffness_factor"]
    modes = bd.damped_modes(models["calibrated"])
    second = [f for f, k in zip(modes.natural_frequencies_hz, modes.kinds) if k == "oscillatory"][1]
    quoted = [
        f"**λ = {factor:.2f}** (E = {factor * seated['elastic_modulus'] / 1e6:.2f} MPa, the arms "
        f"{factor * seated['arm_modulus'] / 1e6:.2f} MPa)",
        f"5–6 Hz for λ from {standing['factor_band'][0]:.2f} to {standing['factor_band'][1]:.2f}",
        f"**{cal['apparent-mass peak (Hz)']:.3f} Hz with {cal['apparent-mass peak (kg)']:.2f} kg, "
        f"{cal['apparent-mass peak, normalised (1)']:.3f} times**",
        f"the fundamental is {cal['fundamental (Hz)']:.3f} Hz with ζ = {cal['damping ratio of the fundamental']:.3f}",
        f"the next oscillatory mode {second:.2f} Hz",
        f"`standing` peaks at {sta['apparent-mass peak (Hz)']:.3f} Hz",
        f"at {sta['apparent-mass peak, normalised (1)']:.0f} times its",
        f"at {the['apparent-mass peak (Hz)']:.3f} Hz and {the['apparent-mass peak, normalised (1)']:.2f} times",
        f"`calibrated` peaks at {cal['apparent-mass peak (Hz)']:.3f} Hz and "
        f"{cal['apparent-mass peak, normalised (1)']:.2f} times",
        f"one at {the['head-transmissibility maxima (Hz)'].split(',')[0]} Hz",
        f"{cal['head-transmissibility peak (1)']:.2f} at {cal['head-transmissibility peak (Hz)']:.2f} Hz",
        f"`thesis` has one at {the['absorbed-power maxima in the stated band (Hz)']} Hz",
        f"({sta['absorbed-power maxima in the stated band (Hz)'].replace(', ', ' and ')} Hz)",
    ]
    missing = [text for text in quoted if text not in page]
    assert not missing, missing
