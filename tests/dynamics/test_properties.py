"""Invariants every valid network satisfies, checked on random chains and trees (Hypothesis).

Each network: 1-5 masses (0.1-100 kg) joined as a chain or a random tree, the root on the
ground, springs 1e2-1e6 N/m and dashpots 1-1e3 N·s/m on every link, sometimes extra springs
to the ground and a mass riding on the platform. The invariants come from the physics, not
from the code under test: the scaling law of ω = √(k/m), statics ``K x = F``, Maxwell-Betti
reciprocity (``K``, ``C``, ``M`` symmetric), the 0 Hz limits of base excitation, the sum of
effective modal masses, two independent routes (the thesis's real 2n × 2n system and
state space) agreeing, and files that read back exactly.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.body.model_files import write_model
from biodyn_ctrl.body.normal_modes import effective_modal_mass, natural_frequencies
from biodyn_ctrl.dynamics.files.tf_files import export_csv, export_json, export_mat
from biodyn_ctrl.dynamics.files.tf_readback import read_json, read_mat, read_response_csv
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import apparent_mass, transmissibility
from biodyn_ctrl.dynamics.frequency_domain.responses import matrix_inverse_response, statespace_response
from biodyn_ctrl.dynamics.systems import to_statespace

FAST = settings(max_examples=30, deadline=None)
EPS = np.finfo(float).eps


def _log_uniform(low: float, high: float):
    return st.floats(np.log10(low), np.log10(high)).map(lambda e: float(10.0**e))


@st.composite
def networks(draw, max_dofs: int = 5) -> LumpedModel:
    """A chain or a tree of masses, grounded at its root, every link a spring and a dashpot."""
    n = draw(st.integers(1, max_dofs))
    names = [f"m{i}" for i in range(n)]
    chain = draw(st.booleans())
    parents = [i - 1 if chain else draw(st.integers(0, i - 1)) for i in range(1, n)]
    links = [("m0", "ground")] + [(names[i + 1], names[p]) for i, p in enumerate(parents)]
    extra = draw(st.lists(st.sampled_from(names), max_size=2, unique=True))
    links += [(name, "ground") for name in extra if name != "m0"]
    springs = [(a, b, draw(_log_uniform(1e2, 1e6)), f"k{i}") for i, (a, b) in enumerate(links)]
    dampers = [(a, b, draw(_log_uniform(1.0, 1e3)), f"c{i}") for i, (a, b) in enumerate(links)]
    masses = {name: draw(_log_uniform(0.1, 100.0)) for name in names}
    base_mass = draw(st.sampled_from([0.0, 0.0, 5.0]))
    groups = {"F_all": {name: 1.0 for name in names}} if n > 1 else {}
    return LumpedModel(masses, springs, dampers, input_groups=groups, base_mass=base_mass, name="net")


def _scaled(model: LumpedModel, mass: float, stiffness: float, damping: float) -> LumpedModel:
    def rows(elements, factor):
        return [(e.node_a, e.node_b, e.value * factor, e.label) for e in elements]

    return LumpedModel(
        {d: m * mass for d, m in zip(model.dofs, model.masses)},
        rows(model.springs, stiffness),
        rows(model.dampers, damping),
        base_mass=model.base_mass * mass,
    )


def _mode_band_hz(model: LumpedModel) -> tuple[float, float]:
    f = natural_frequencies(model)
    return float(f.min()), float(f.max())


@FAST
@given(networks(), _log_uniform(0.01, 100.0), _log_uniform(0.01, 100.0))
def test_scaling_masses_by_a_and_springs_by_b_scales_frequencies_by_sqrt_b_over_a(model, a, b):
    scaled = _scaled(model, a, b, np.sqrt(a * b))
    np.testing.assert_allclose(natural_frequencies(scaled), np.sqrt(b / a) * natural_frequencies(model), rtol=1e-9)
    # dashpots scaled by sqrt(ab) keep every damping ratio: the damped poles scale the same way
    poles = np.sort_complex(np.linalg.eigvals(to_statespace(model).A))
    poles_scaled = np.sort_complex(np.linalg.eigvals(to_statespace(scaled).A))
    np.testing.assert_allclose(poles_scaled, np.sqrt(b / a) * poles, rtol=1e-7, atol=1e-9 * np.abs(poles).max())


@FAST
@given(networks())
def test_statics_the_0_hz_displacement_is_k_inverse_f(model):
    inputs = model.force_inputs()
    forces = np.column_stack([model.force_vector(name) for name in inputs])
    expected = np.linalg.solve(model.K, forces)  # x = K^-1 F, m/N
    outputs = [f"x_{d}" for d in model.dofs]
    routes = (
        matrix_inverse_response(model, [0.0], inputs, outputs=outputs),
        statespace_response(to_statespace(model, inputs=inputs, outputs=outputs), [0.0], algorithm="solve"),
    )
    for frf in routes:
        np.testing.assert_allclose(frf.response[0].real, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())
        np.testing.assert_allclose(frf.response[0].imag, 0.0, atol=1e-12 * np.abs(expected).max())


@FAST
@given(networks())
def test_0_hz_limits_of_base_excitation(model):
    # the platform carries the whole mass at 0 Hz, and every mass moves with it
    base = to_statespace(model, "base", outputs=[f"a_{d}" for d in model.dofs] + ["F_base"])
    exact = statespace_response(base, [0.0], algorithm="solve").response[0, :, 0]
    low, high = _mode_band_hz(model)  # round-off grows with the spread of the modes, cond(M^-1 K) = (high/low)^2
    np.testing.assert_allclose(exact, [1.0] * model.n + [model.total_mass], rtol=1e3 * EPS * (high / low) ** 2)
    # the named responses take the default route (the eigen-decomposition where well-conditioned),
    # which keeps fewer digits at 0 Hz (issue 9, "numerics at the edges", owned by the routes' rewrite)
    mass = apparent_mass(model, [0.0]).complex("F_base")[0]
    assert mass == pytest.approx(model.total_mass, rel=1e-6)
    for dof in model.dofs:
        assert transmissibility(model, [0.0], to=dof).complex(f"a_{dof}")[0] == pytest.approx(1.0, rel=1e-6)
    # and a force gives no velocity or acceleration at 0 Hz
    frf = matrix_inverse_response(model, [0.0], outputs=[f"{q}_{d}" for q in "va" for d in model.dofs])
    assert np.all(frf.response == 0.0)


@FAST
@given(networks(), st.data())
def test_reciprocity_x_i_per_f_j_equals_x_j_per_f_i(model, data):
    low, high = _mode_band_hz(model)
    f = data.draw(st.floats(low / 3, high * 3))
    inputs = [f"F_{d}" for d in model.dofs]
    outputs = [f"x_{d}" for d in model.dofs]
    frf = matrix_inverse_response(model, [f], inputs, outputs=outputs)
    h = frf.response[0]  # (outputs, inputs): x_i / F_j in m/N
    np.testing.assert_allclose(h, h.T, rtol=1e-9, atol=1e-12 * np.abs(h).max())
    ss = statespace_response(to_statespace(model, inputs=inputs, outputs=outputs), [f], algorithm="solve").response[0]
    np.testing.assert_allclose(ss, ss.T, rtol=1e-7, atol=1e-10 * np.abs(ss).max())


@FAST
@given(networks())
def test_effective_modal_masses_sum_to_the_moving_mass(model):
    table = effective_modal_mass(model)
    # the base_mass rides on the platform and has no mode
    assert table["effective mass (kg)"].sum() == pytest.approx(float(model.masses.sum()), rel=1e-9)
    assert np.all(table["effective mass (kg)"] >= -1e-9 * model.masses.sum())


@FAST
@given(networks(), st.data())
def test_matrix_inverse_and_state_space_routes_agree(model, data):
    low, high = _mode_band_hz(model)
    freqs = np.sort(data.draw(st.lists(st.floats(low / 3, high * 3), min_size=1, max_size=5, unique=True)))
    outputs = [f"{q}_{d}" for q in "xva" for d in model.dofs]
    inputs = model.force_inputs()
    reference = matrix_inverse_response(model, freqs, inputs, outputs=outputs).response  # (f, 3n, inputs)
    system = to_statespace(model, inputs=inputs, outputs=outputs)
    # normwise: relative to the largest displacement (velocity, acceleration) per input and frequency,
    # since a single channel may pass near an anti-resonance where only absolute accuracy is possible
    blocks = np.abs(reference).reshape(len(freqs), 3, model.n, len(inputs)).max(axis=2, keepdims=True)
    scale = np.broadcast_to(blocks, (len(freqs), 3, model.n, len(inputs))).reshape(reference.shape)
    # below the modes, a = -M^-1 (K x + C v) + D F cancels: round-off of eps (f_max/f)^2 relative to a
    cancellation = np.maximum(1.0, (high / freqs) ** 2)[:, None, None]
    # the eigen route sums modal terms that cancel there too and keeps fewer digits (issue 9, "numerics
    # at the edges", owned by the routes' rewrite): a looser bound for it
    for algorithm, tolerance in (("solve", 1e-10 + 1e3 * EPS * cancellation), ("eig", 1e-6 * cancellation)):
        try:
            ss = statespace_response(system, freqs, algorithm=algorithm).response
        except BiodynError as exc:  # the eigen route refuses an ill-conditioned eigenvector matrix, by design
            assert algorithm == "eig" and "ill-conditioned" in exc.reason
            continue
        error = np.abs(ss - reference) / np.where(scale > 0, scale, 1.0)
        assert np.all(error < tolerance), f"{algorithm}: {error.max():.3g}"


@settings(max_examples=20, deadline=None)
@given(networks(), st.sampled_from([".yaml", ".json"]))
def test_model_files_read_back_exactly(tmp_path_factory, model, suffix):
    path = write_model(model, tmp_path_factory.mktemp("m") / f"net{suffix}")
    back = LumpedModel.from_file(path)
    assert back.dofs == model.dofs and back.springs == model.springs and back.dampers == model.dampers
    assert back.masses.tolist() == model.masses.tolist() and back.base_mass == model.base_mass
    assert back.input_groups == model.input_groups and back.name == model.name


@settings(max_examples=10, deadline=None)
@given(networks(max_dofs=3))
def test_transfer_function_files_read_back_exactly(tmp_path_factory, model):
    system = to_statespace(model, outputs=[f"x_{model.dofs[-1]}", f"a_{model.dofs[0]}"], inputs=[f"F_{model.dofs[0]}"])
    folder = tmp_path_factory.mktemp("tf")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # precision warnings are not what is tested here
        files = [export_json(system, folder / "tf.json"), export_mat(system, folder / "tf.mat")]
        csv_file = export_csv(system, folder / "tf.csv", freqs_hz=(0.1, 100.0))
    for path, reader in zip(files, (read_json, read_mat)):
        back = reader(path)
        for key in "ABCD":
            np.testing.assert_array_equal(getattr(back, key), getattr(system, key))
        assert back.input_labels == system.input_labels and back.output_labels == system.output_labels
        channels = reader(path, channels=True)
        assert set(channels) == {(i, o) for i in system.input_labels for o in system.output_labels}
    frd = read_response_csv(csv_file)
    omega = frd.frequency
    expected = statespace_response(system, omega / (2 * np.pi), algorithm="solve").response  # (f, out, in)
    np.testing.assert_allclose(np.moveaxis(frd.frdata, -1, 0), expected, rtol=1e-9)
