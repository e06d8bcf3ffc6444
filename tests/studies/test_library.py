"""Tests of biodyn_ctrl.studies.library: each published model reproduces what its source states.

Every number a model file's ``metadata["checks"]`` quotes from its source is computed here
from the model by a route independent of how the file was written (control.damp on the
state space, a time simulation, the modes), and a model file whose checks this module
cannot compute fails :func:`test_every_check_is_computed`, so no model enters untested.
"""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.body.model_files import model_to_dict
from biodyn_ctrl.body.normal_modes import natural_frequencies
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import apparent_mass, transmissibility
from biodyn_ctrl.studies.library import LIBRARY_COLUMNS, MODELS_DIR, model_library, model_path, published_model

FILES = sorted((Path(bd.__file__).parent / MODELS_DIR).glob("*.yaml"))
NAMES = ["thesis", "standing", "calibrated", "seated", "calibrated_seated"] + [path.stem for path in FILES]
META_KEYS = {"posture", "direction", "degrees_of_freedom", "validated_against", "checks", "read_at"}


# ---------------------------------------------------------------------------- the checks
def _omega(model: LumpedModel) -> float:
    """Undamped natural angular frequency of a 1-dof model, rad/s, from its modes."""
    return float(2 * np.pi * natural_frequencies(model)[0])


def _natural_frequency(model, check):
    wn, _, _ = control.damp(model.to_statespace("base"), doprint=False)
    return {"rad/s": float(wn[0]), "Hz": float(wn[0] / (2 * np.pi))}[check["unit"]]


def _damping_ratio(model, check):
    _, zeta, _ = control.damp(model.to_statespace("base"), doprint=False)
    return float(zeta[0])


def _dri_per_velocity_change(model, check):
    """DRI = omega^2 max(X)/g of a 2 ms half-sine seat shock of 1 m/s, simulated; X = -z."""
    fs, duration, dv = 20000.0, 0.002, 1.0
    t = np.arange(int(0.3 * fs)) / fs
    pulse = np.where(t < duration, np.sin(np.pi * t / duration), 0.0)
    pulse *= dv / (pulse.sum() / fs)  # velocity change exactly 1 m/s
    dof = model.dofs[0]
    response = bd.simulate(model, pulse, fs=fs, outputs=[f"z_{dof}"], hold="foh")
    compression = -response[f"z_{dof}"].to_numpy()
    return _omega(model) ** 2 * compression.max() / model.metadata["gravity_m_per_s2"] / dv


def _stated_approximation(model, check):
    """The undamped natural frequency of a one-dof regression model, against the source's approximation.

    The source states "fn ~ 15.63 M^-0.29"; the file's value is that approximation at its body mass.
    Computed here by control.damp of the state space, to compare within the approximation's rounding.
    """
    wn, _, _ = control.damp(model.to_statespace("base"), doprint=False)
    return float(wn[0] / (2 * np.pi))


def _regression_coefficient(model, check):
    """sqrt(k1 coefficient / m1 coefficient) / 2 pi: the coefficient the regressions imply for fn."""
    reg = model.metadata["regression"]
    return float(np.sqrt(reg["k1_N_per_m"]["coefficient"] / reg["m1_kg"]["coefficient"]) / (2 * np.pi))


def _compression_at_dri(model, check):
    dri = float(check["quantity"].rsplit(" ", 1)[-1])
    return dri * model.metadata["gravity_m_per_s2"] / _omega(model) ** 2 * 1e3  # mm


#: How each stated quantity is computed, and how closely the source states it.
COMPUTE = {
    "undamped natural frequency": (_natural_frequency, 1e-9),
    "damping ratio": (_damping_ratio, 1e-9),
    "DRI per velocity change of a short shock": (_dri_per_velocity_change, 0.005),  # "3.96": 3 digits
    "spinal compression at DRI 17.7": (_compression_at_dri, 0.01),  # "about 62 mm"
    # "~ 15.63 M^-0.29": an approximation of the regressions' own 15.630 M^-0.2893 (0.3 % at 68.44 kg)
    "undamped natural frequency by the stated approximation 15.63 M^-0.29": (_stated_approximation, 0.005),
    "coefficient of the natural frequency implied by the regressions, sqrt(6701.58/0.6949)/(2 pi)": (
        _regression_coefficient,
        0.0005,
    ),
}

CHECKS = [(path.stem, i) for path in FILES for i in range(len(published_model(path.stem).metadata["checks"]))]


@pytest.mark.parametrize("name, index", CHECKS)
def test_model_reproduces_the_number_its_source_states(name, index):
    model = published_model(name)
    check = model.metadata["checks"][index]
    compute, rtol = COMPUTE[check["quantity"]]
    assert compute(model, check) == pytest.approx(check["value"], rel=rtol), check["stated"]


def test_every_check_is_computed():
    for path in FILES:
        for check in published_model(path.stem).metadata["checks"]:
            assert check["quantity"] in COMPUTE, f"{path.name}: no test computes {check['quantity']!r}"


def test_dri_is_the_equation_of_its_source():
    """X'' + 2 zeta omega X' + omega^2 X = z'' with the stated omega, zeta: k/m = omega^2, c/m = 2 zeta omega."""
    model = published_model("dri")
    m, k, c = model.masses[0], model.K[0, 0], model.C[0, 0]
    assert k / m == pytest.approx(52.90**2, rel=1e-12) and c / m == pytest.approx(2 * 0.224 * 52.90, rel=1e-12)


def test_dri_transmissibility_is_the_textbook_formula():
    """|T| = sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2)) of a base-driven oscillator."""
    model = published_model("dri")
    omega, zeta = _omega(model), _damping_ratio(model, {})
    f = np.linspace(0.0, 40.0, 801)
    r = 2 * np.pi * f / omega
    expected = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))
    np.testing.assert_allclose(transmissibility(model, f, to="spine").amplitude("a_spine"), expected, rtol=1e-10)


def _dri_of_half_sine(model, duration_s: float, dv: float = 1.0) -> float:
    fs = 20000.0
    t = np.arange(int(0.3 * fs)) / fs
    pulse = np.where(t < duration_s, np.sin(np.pi * t / duration_s), 0.0)
    pulse *= dv / (pulse.sum() / fs)
    z = bd.simulate(model, pulse, fs=fs, outputs=["z_spine"], hold="foh")["z_spine"].to_numpy()
    return _omega(model) ** 2 * (-z).max() / model.metadata["gravity_m_per_s2"]


def test_dri_of_a_shock_is_linear_and_falls_with_duration():
    """Twice the velocity change, twice the DRI; for a constant impulse the DRI falls as the
    shock lengthens (the source: the 3.96 rule is for shocks much shorter than ~30 ms)."""
    model = published_model("dri")
    assert _dri_of_half_sine(model, 0.002, dv=2.0) == pytest.approx(2 * _dri_of_half_sine(model, 0.002), rel=1e-9)
    dris = [_dri_of_half_sine(model, d) for d in (0.002, 0.010, 0.030)]
    assert dris[0] > dris[1] > dris[2] and dris[2] < 0.97 * 3.96


# ---------------------------------------------------------------------------- the files
@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_file_parses_validates_and_round_trips(path, tmp_path):
    model = LumpedModel.from_file(path)
    assert model.name == path.stem
    assert META_KEYS <= set(model.metadata), sorted(META_KEYS - set(model.metadata))
    meta = model.metadata
    assert meta["degrees_of_freedom"] == model.n
    assert meta["posture"] in ("seated", "standing")
    assert model.source and model.description and meta["validated_against"]
    assert meta["read_at"] and all(address.startswith(("https://", "http://")) for address in meta["read_at"])
    for check in meta["checks"]:
        assert set(check) == {"quantity", "value", "unit", "stated"} and isinstance(check["value"], (int, float))
    again = LumpedModel.from_file(model.to_file(tmp_path / path.name))
    assert model_to_dict(again) == model_to_dict(model)


# ---------------------------------------------------------------------------- the library
def test_library_table_is_complete():
    table = model_library()
    assert list(table.columns) == list(LIBRARY_COLUMNS)
    assert table["name"].tolist() == NAMES
    for row in table.itertuples(index=False):
        model = published_model(row.name)
        assert row[2] == model.n  # degrees of freedom
        assert row.citation == model.source and row.citation
        assert row.posture in ("seated", "standing")
        assert all(isinstance(value, str) and value for value in (row.direction, row.description, row[6], row.checks))
    postures = table.set_index("name")["posture"]
    assert postures["seated"] == postures["calibrated_seated"] == "seated" and postures["calibrated"] == "standing"
    assert table.set_index("name").loc["dri", "degrees of freedom"] == 1


def test_giacomin_model_follows_its_regressions_for_any_body_mass():
    """fn ≈ 15.63 M^-0.29 Hz within 1 % over the regressions' range; the static apparent mass is M;
    m1, k1, c1 the stated regressions at M; outside the range, and for other models, a clear error."""
    for mass in (5.98, 20.0, 68.44, 108.0):
        model = published_model("giacomin_2007_allometric", body_mass=mass)
        assert natural_frequencies(model)[0] == pytest.approx(15.63 * mass**-0.29, rel=0.01)
        assert apparent_mass(model, [0.0]).amplitude("F_base")[0] == pytest.approx(mass, rel=1e-12)
        assert model.masses[0] == pytest.approx(0.6949 * mass**1.0485, rel=1e-12)
        assert model.K[0, 0] == pytest.approx(6701.58 * mass**0.47, rel=1e-12)
        assert model.C[0, 0] == pytest.approx(63.45 * mass**0.74, rel=1e-12)
    stored, rebuilt = (
        published_model("giacomin_2007_allometric"),
        published_model("giacomin_2007_allometric", body_mass=68.44),
    )
    np.testing.assert_allclose(
        [rebuilt.K[0, 0], rebuilt.C[0, 0], rebuilt.base_mass],
        [stored.K[0, 0], stored.C[0, 0], stored.base_mass],
        rtol=1e-9,
    )
    with pytest.raises(BiodynError, match="5.98-108 kg"):
        published_model("giacomin_2007_allometric", body_mass=150.0)
    with pytest.raises(BiodynError, match="no regression"):
        published_model("dri", body_mass=70.0)
    with pytest.raises(BiodynError, match="Subject"):
        published_model("standing", body_mass=70.0)


def test_thesis_models_carry_the_thesis_citation():
    for name, build in (("thesis", bd.thesis_model), ("standing", bd.standing_model)):
        model = published_model(name)
        assert "Evaluation of damping coefficients" in model.source and "Thapar" in model.source
        assert np.array_equal(model.K, build().K) and np.array_equal(model.M, build().M)
        assert model.metadata["degrees_of_freedom"] == 15


def test_each_call_gives_a_new_model():
    a, b = published_model("dri"), published_model("dri")
    assert a is not b
    a.metadata["posture"] = "changed"
    assert published_model("dri").metadata["posture"] == "seated"


@pytest.mark.parametrize("bad", ["nope", "DRI", "", 3, None, "dri.yaml"])
def test_unknown_names_are_refused_with_the_list(bad):
    with pytest.raises(BiodynError) as info:
        published_model(bad)
    assert info.value.field == "name" and "dri" in str(info.value) and "thesis" in str(info.value)


@pytest.mark.parametrize(
    "typo, meant", [("seatd", "seated"), ("Calibrated", "calibrated"), ("calibrated-seated", "calibrated_seated")]
)
def test_a_mistyped_name_is_answered_with_the_fix(typo, meant):
    with pytest.raises(BiodynError, match=f"did you mean '{meant}'"):
        published_model(typo)


def test_model_path():
    assert model_path("dri").is_file()
    with pytest.raises(BiodynError, match="built by a function"):
        model_path("thesis")
    with pytest.raises(BiodynError, match="unknown"):
        model_path("nope")


def test_top_level_names():
    assert bd.published_model is published_model and bd.model_library is model_library


# ---------------------------------------------------------------------------- composing
@pytest.mark.parametrize("name", NAMES)
def test_every_model_composes_with_the_rest(name, tmp_path, monkeypatch):
    """State space (force and base), apparent mass, simulation and a Bode plot of each model."""
    monkeypatch.setenv("MPLBACKEND", "Agg")
    model = published_model(name)
    force = model.to_statespace("force")
    base = model.to_statespace("base")
    assert force.ninputs >= model.n and "a_base" in base.input_labels and "F_base" in base.output_labels
    # 0 Hz: the platform carries the whole mass
    m0 = apparent_mass(model, [0.0]).complex("F_base")[0]
    assert m0.real == pytest.approx(model.total_mass, rel=1e-9) and abs(m0.imag) < 1e-9 * model.total_mass
    # a constant platform acceleration from static equilibrium, z = -K^-1 M 1: F_base = m_total at every sample
    z_static = -np.linalg.solve(model.K, model.M @ np.ones(model.n))
    x0 = {f"z_{dof}": float(z) for dof, z in zip(model.dofs, z_static)}
    fs = 4 * bd.minimum_sample_rate(base)
    df = bd.simulate(model, np.ones(200), fs=fs, outputs=["F_base"], x0=x0)
    np.testing.assert_allclose(df["F_base"].to_numpy(), model.total_mass, rtol=1e-7)
    dof = model.dofs[0]
    figure = bd.bode(model, inputs="a_base", outputs=f"a_{dof}", freqs_hz=(0.5, 50.0), path=tmp_path / "bode.png")
    assert (tmp_path / "bode.png").stat().st_size > 0
    import matplotlib.pyplot as plt

    plt.close(figure)


def test_docs_page_covers_the_library():
    """docs/models.md is in the toctree and names every model and data set with its source."""
    docs = Path(__file__).resolve().parents[2] / "docs"
    page = (docs / "models.md").read_text(encoding="utf-8")
    assert "\nmodels\n" in (docs / "index.md").read_text(encoding="utf-8")
    for name in NAMES:
        assert f"`{name}`" in page, name
        for address in published_model(name).metadata["read_at"]:
            assert not address.startswith("http") or address in page, (name, address)
    from biodyn_ctrl.studies.published_data import measured_data

    for row in measured_data().itertuples(index=False):
        assert f"`{row.name}`" in page, row.name
    assert "Looked for and left out" in page


def test_library_model_in_a_block_diagram_with_a_weighting():
    """control.interconnect: platform -> DRI spine -> ISO 2631-1 Wk weighting equals the product of the two."""
    model = published_model("dri")
    body = model.to_statespace("base", outputs=["a_spine"])
    w = bd.weighting("Wk")
    wk = control.ss(w.A, w.B, w.C, w.D, name="wk", inputs=["a_spine"], outputs=["a_w"])
    chain = control.interconnect([body, wk], inplist=["a_base"], outlist=["a_w"])
    f = np.array([0.5, 2.0, 8.42, 30.0])
    expected = transmissibility(model, f, to="spine").complex("a_spine") * wk(2j * np.pi * f)
    np.testing.assert_allclose(chain(2j * np.pi * f), expected, rtol=1e-9)
