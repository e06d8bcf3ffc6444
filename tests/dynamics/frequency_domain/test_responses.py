"""Tests of biodyn_ctrl.dynamics.frequency_domain.responses: matrix-inverse method, state-space route, tables."""

import control
import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.dynamics.frequency_domain.responses import (
    force_response,
    frequency_response,
    matrix_inverse_response,
    statespace_response,
)
from biodyn_ctrl.dynamics.systems import to_statespace

TWO_PI = 2 * np.pi
M, K, C = 2.0, 800.0, 4.0


@pytest.fixture
def osc():
    return LumpedModel({"m": M}, [("m", "ground", K)], [("m", "ground", C)])


def test_oscillator_closed_form_both_routes(osc):
    freqs = np.linspace(0, 10, 41)
    w = TWO_PI * freqs
    expected = 1 / (K - w**2 * M + 1j * w * C)
    for frf in (matrix_inverse_response(osc, freqs), frequency_response(osc, freqs, inputs="F_m")):
        np.testing.assert_allclose(frf.complex("x_m"), expected, rtol=1e-12)
        np.testing.assert_allclose(frf.amplitude("x_m"), np.abs(expected), rtol=1e-12)
        np.testing.assert_allclose(frf.phase_deg("x_m"), np.degrees(np.angle(expected)), atol=1e-9)
    assert frf.phase_deg("x_m")[-1] < -90  # above resonance (3.18 Hz) the mass lags by more than 90°


def test_a_sin_plus_b_cos_satisfies_equation_of_motion(arms_tree):
    # Independent check of eqs. 6.2-6.3: with A = Re X, B = Im X the time signal
    # x(t) = A sin ωt + B cos ωt solves M x'' + C x' + K x = f sin ωt.
    f_hz = 3.7
    w = TWO_PI * f_hz
    frf = matrix_inverse_response(arms_tree, [f_hz], ["F_arms"], amplitude=100.0)
    X = frf.response[0, :, 0]
    a, b = X.real, X.imag
    t = np.linspace(0, 1, 7)[:, None]
    x = a * np.sin(w * t) + b * np.cos(w * t)
    v = w * (a * np.cos(w * t) - b * np.sin(w * t))
    acc = -(w**2) * x
    tree = arms_tree
    residual = acc @ tree.M.T + v @ tree.C.T + x @ tree.K.T - 100.0 * tree.force_vector("F_arms") * np.sin(w * t)
    assert np.abs(residual).max() < 1e-9 * 100.0


def test_as_printed_solves_the_printed_equations(arms_tree):
    f_hz = 3.7
    w = TWO_PI * f_hz
    printed = matrix_inverse_response(arms_tree, [f_hz], ["F_arms"], as_printed=True).response[0, :, 0]
    correct = matrix_inverse_response(arms_tree, [f_hz], ["F_arms"]).response[0, :, 0]
    a, b = printed.real, printed.imag
    dyn = arms_tree.K - w**2 * arms_tree.M
    np.testing.assert_allclose(dyn @ a - w * arms_tree.C @ b, arms_tree.force_vector("F_arms"), atol=1e-12)
    np.testing.assert_allclose(w * arms_tree.C @ a - dyn @ b, 0.0, atol=1e-12)
    assert np.abs(printed - correct).max() > 1e-3 * np.abs(correct).max()


def test_matrix_inverse_agrees_with_state_space(arms_tree):
    freqs = frequency_grid(0, 40, 0.25)
    outputs = [f"{q}_{d}" for q in ("x", "v", "a") for d in arms_tree.dofs]
    mi = matrix_inverse_response(arms_tree, freqs, outputs=outputs)
    ss = frequency_response(arms_tree, freqs, inputs=arms_tree.force_inputs(), outputs=outputs)
    assert mi.outputs == ss.outputs and mi.inputs == ss.inputs
    # 1e-9 relative to each output/input pair's peak (a_<dof> is exactly 0 at 0 Hz by
    # the matrix-inverse route and round-off by the state-space route) ...
    scale = np.abs(ss.response).max(axis=0, keepdims=True)
    assert np.all(np.abs(mi.response - ss.response) <= 1e-9 * scale)
    # ... and elementwise wherever the response is not a round-off zero.
    significant = np.abs(ss.response) > 1e-6 * scale
    np.testing.assert_allclose(mi.response[significant], ss.response[significant], rtol=1e-9, atol=0)


def test_state_space_agrees_with_python_control(arms_tree):
    freqs = np.linspace(0.5, 30, 60)
    sys = to_statespace(arms_tree, outputs=["x_trunk", "a_left"], inputs=["F_arms", "F_trunk"])
    ours = statespace_response(sys, freqs)
    theirs = control.frequency_response(sys, TWO_PI * freqs)
    reference = theirs.magnitude * np.exp(1j * theirs.phase)  # (outputs, inputs, freqs)
    np.testing.assert_allclose(ours.response, np.moveaxis(reference, -1, 0), rtol=1e-9)


def test_reciprocity(arms_tree):
    freqs = np.linspace(0, 20, 9)
    frf = matrix_inverse_response(arms_tree, freqs, ["F_trunk", "F_left", "F_right"])
    for i in arms_tree.dofs:
        for j in arms_tree.dofs:
            np.testing.assert_allclose(frf.complex(f"x_{j}", f"F_{i}"), frf.complex(f"x_{i}", f"F_{j}"), rtol=1e-10)


def test_static_group_force(arms_tree):
    # 1 N on each arm at 0 Hz: the ground spring carries 2 N, each arm spring 1 N.
    frf = matrix_inverse_response(arms_tree, [0.0], "F_arms")
    trunk = 2 / 5e4
    np.testing.assert_allclose(frf.response[0, :, 0].real, [trunk, trunk + 1 / 2e3, trunk + 1 / 3e3], rtol=1e-12)
    np.testing.assert_allclose(frf.response[0, :, 0].imag, 0.0, atol=1e-20)


def test_amplitude_scaling_and_units(arms_tree):
    unit = force_response(arms_tree, "F_arms", [0.0, 5.0], amplitude=1.0)
    scaled = force_response(arms_tree, "F_arms", [0.0, 5.0], amplitude=100.0)
    np.testing.assert_allclose(scaled.response, 100.0 * unit.response, rtol=1e-14)
    assert scaled.outputs == ("x_trunk", "x_left", "x_right", "a_trunk", "a_left", "a_right")
    assert scaled.unit("x_left") == "m" and scaled.unit("a_left") == "m/s^2"
    per_newton = frequency_response(arms_tree, [1.0], inputs=["F_arms"], outputs=["x_left", "a_left"])
    assert per_newton.unit("x_left") == "m/N" and per_newton.unit("a_left") == "(m/s^2)/N"
    base = frequency_response(arms_tree, [1.0], excitation="base", outputs=["a_left", "z_left", "F_base"])
    assert [base.unit(o) for o in base.outputs] == ["1", "m/(m/s^2)", "kg"]
    two = frequency_response(arms_tree, [1.0], inputs=["F_left", "F_right"], amplitude=[10.0, 20.0])
    np.testing.assert_allclose(two.amplitudes, [10.0, 20.0])


def test_base_excitation_oscillator(osc):
    freqs = np.array([0.0, 2.0, 5.0])
    w = TWO_PI * freqs
    frf = frequency_response(osc, freqs, outputs=["a_m", "F_base"], amplitude=0.5)  # no inputs: the platform
    transmissibility = (K + 1j * w * C) / (K - w**2 * M + 1j * w * C)
    np.testing.assert_allclose(frf.complex("a_m"), 0.5 * transmissibility, rtol=1e-12)
    np.testing.assert_allclose(frf.complex("F_base"), 0.5 * M * transmissibility, rtol=1e-12)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda m: matrix_inverse_response(m, [1.0], ["F_head"]), "inputs = 'F_head': unknown signal"),
        (lambda m: matrix_inverse_response(m, [1.0], outputs=["F_base"]), "the matrix-inverse method accepts"),
        (lambda m: matrix_inverse_response(m, [1.0], inputs=[]), "inputs = \\[\\]: is empty"),
        (lambda m: matrix_inverse_response(m, [1.0], outputs=["x_left", "x_left"]), "twice"),
        (lambda m: force_response(m, "F_arms", [1.0], amplitude="big"), "amplitude = 'big': must be a number"),
        (lambda m: matrix_inverse_response(m, [-1.0]), "non-negative"),
        (lambda m: matrix_inverse_response(m, []), "non-empty"),
        (lambda m: matrix_inverse_response(m, [np.nan]), "finite"),
        (lambda m: force_response(m, "F_arms", [1.0], amplitude=0.0), "amplitude = 0.0"),
        (lambda m: force_response(m, "F_arms", [1.0], amplitude=[1.0, 2.0]), "one per input"),
        (lambda m: force_response(m, "F_arms", [1.0], quantities=["j"]), "quantities = 'j'"),
        (lambda m: frequency_response(m, [1.0], excitation="base", algorithm="matrix-inverse"), "force' only"),
        (lambda m: frequency_response(m, [1.0], algorithm="matrix-inverse"), "name force inputs"),
        (lambda m: frequency_response(m, [1.0], algorithm="fft"), "algorithm = 'fft'"),
        (lambda m: frequency_response(to_statespace(m), [1.0], algorithm="matrix-inverse"), "takes a LumpedModel"),
    ],
)
def test_argument_errors(arms_tree, call, message):
    with pytest.raises(BiodynError, match=message):
        call(arms_tree)


def test_rigid_body_pole_at_zero_hz_refused():
    free = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)], [("a", "b", 1.0)])
    with pytest.raises(BiodynError, match="freqs_hz = 0.0: lies on an undamped pole"):
        matrix_inverse_response(free, [0.0, 1.0])
    with pytest.raises(BiodynError, match="undamped pole"):
        frequency_response(free, [0.0, 1.0], inputs=["F_a"])
    # Away from 0 Hz a free body responds like (K − ω²M + jωC)⁻¹.
    w = TWO_PI * 1.0
    expected = np.linalg.inv(free.K - w**2 * free.M + 1j * w * free.C)
    np.testing.assert_allclose(matrix_inverse_response(free, [1.0], ["F_a", "F_b"]).response[0], expected, rtol=1e-12)


# ---------------------------------------------------------------- the thesis's 15-mass model
@pytest.fixture(scope="module")
def thesis():
    from biodyn_ctrl.body.standing import thesis_model

    return thesis_model()


@pytest.mark.parametrize("group", ["F_feet", "F_hands"])
def test_thesis_matrix_inverse_agrees_with_state_space(thesis, group):
    freqs = frequency_grid(0, 40, 0.1)
    mi = force_response(thesis, group, freqs, amplitude=100.0, algorithm="matrix-inverse")
    ss = force_response(thesis, group, freqs, amplitude=100.0, algorithm="auto")
    scale = np.abs(ss.response).max(axis=0, keepdims=True)
    assert np.all(np.abs(mi.response - ss.response) <= 1e-9 * scale)
    x = slice(0, 15)  # displacements are never round-off zeros here
    np.testing.assert_allclose(mi.response[:, x], ss.response[:, x], rtol=1e-9)


def test_thesis_static_deflection_under_feet_force(thesis):
    # 100 N on each foot: only K15/K16 carry it, so every mass moves 200 N/(K15 + K16).
    k15, k16 = thesis.element("K15").value, thesis.element("K16").value
    frf = force_response(thesis, "F_feet", [0.0], amplitude=100.0, quantities=["x"])
    np.testing.assert_allclose(frf.response[0, :, 0], 200.0 / (k15 + k16), rtol=1e-9)
    assert 200.0 / (k15 + k16) == pytest.approx(1.0438e-4, rel=1e-4)  # 0.104 mm for K15 = 958 kN/m


def test_thesis_reciprocity(thesis):
    freqs = np.array([0.0, 2.0, 5.3, 21.0])
    inputs = ["F_head", "F_right_lower_arm", "F_central_torso", "F_left_foot"]
    frf = matrix_inverse_response(thesis, freqs, inputs)
    for i in inputs:
        for j in inputs:
            np.testing.assert_allclose(frf.complex("x_" + j[2:], i), frf.complex("x_" + i[2:], j), rtol=1e-9)


def test_thesis_base_excitation_zero_hz(thesis):
    outputs = [f"a_{d}" for d in thesis.dofs] + ["F_base"]
    frf = frequency_response(thesis, [0.0, 1e-3], outputs=outputs)  # no inputs: the platform
    np.testing.assert_allclose(frf.response[:, :15, 0], 1.0, rtol=1e-6)  # transmissibility 1
    np.testing.assert_allclose(frf.complex("F_base"), thesis.total_mass, rtol=1e-6)  # apparent mass
    assert frf.complex("F_base")[0] == pytest.approx(thesis.total_mass, rel=1e-9)


def test_modal_algorithm_agrees_with_batched_solve(arms_tree, thesis):
    freqs = frequency_grid(0, 40, 0.05)
    for model in (arms_tree, thesis):
        sys = to_statespace(model, "force")
        solve = statespace_response(sys, freqs, algorithm="solve").response
        fast = statespace_response(sys, freqs, algorithm="modal")
        assert fast.method == "state-space (modal)"
        scale = np.abs(solve).max(axis=0, keepdims=True)
        assert np.all(np.abs(fast.response - solve) <= 1e-9 * scale)


def test_modal_algorithm_refuses_defective_state_matrix():
    free = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)])  # double pole at 0
    with pytest.raises(BiodynError, match="defective"):
        statespace_response(to_statespace(free, "force"), [1.0], algorithm="modal")
    auto = statespace_response(to_statespace(free, "force"), np.linspace(0.5, 5.0, 40))
    assert auto.method.startswith("state-space (solve: eigenvalue condition")  # auto falls back
    with pytest.raises(BiodynError, match="algorithm = 'lu'"):
        statespace_response(to_statespace(free, "force"), [1.0], algorithm="lu")


# ----------------------------------------------------------------------------- bad input (issue 9, section 3)
from biodyn_ctrl.validation import MAX_FREQUENCIES  # noqa: E402


@pytest.mark.parametrize(
    "call, field, fragment",
    [
        # grids that would ask for terabytes are refused before anything is allocated
        (lambda m: frequency_grid(0, 40, 1e-300), "step", f"more than the {MAX_FREQUENCIES} computed at once"),
        (lambda m: frequency_grid(0, 40, 5e-324), "step", "computed at once"),
        (lambda m: frequency_grid(0, 40, True), "step", "not a boolean"),
        (lambda m: frequency_grid(0, "40", 2), "fmax", "not text"),
        (lambda m: frequency_grid(0, 1e160, 1e159), "fmax", "overflows"),
        (lambda m: matrix_inverse_response(m, np.ones(MAX_FREQUENCIES + 1)), "freqs_hz", "computed at once"),
        # w^2 = (2 pi f)^2 overflows: refused, not NaN
        (lambda m: matrix_inverse_response(m, [1e160]), "freqs_hz", "w^2 = (2 pi f)^2 overflows"),
        (lambda m: frequency_response(m, [1e200], inputs="F_left", outputs=["x_left"]), "freqs_hz", "overflows"),
        (lambda m: matrix_inverse_response(m, ["a"]), "freqs_hz", "not text"),
        (lambda m: matrix_inverse_response(m, True), "freqs_hz", "not booleans"),
        (lambda m: force_response(m, "F_arms", [1.0], amplitude=True), "amplitude", "not booleans"),
        (lambda m: force_response(m, "F_arms", [1.0], amplitude="1"), "amplitude", "not text"),
        (lambda m: force_response(m, "F_arms", [1.0], quantities=5), "quantities", "or a list of them"),
        # a number is not a list of names: say so, not "is empty"
        (lambda m: matrix_inverse_response(m, [1.0], 5), "inputs", "must be a signal name or a list of them"),
        (lambda m: to_statespace(m, outputs=[5]), "outputs", "unknown signal"),
        (lambda m: to_statespace("model.yaml"), "model", "must be a biodyn_ctrl.LumpedModel"),
        (lambda m: frequency_response("model.yaml", [1.0]), "model_or_system", "must be a LumpedModel"),
    ],
)
def test_bad_frequencies_amplitudes_and_names(arms_tree, call, field, fragment):
    with pytest.raises(BiodynError) as info:
        call(arms_tree)
    assert info.value.field == field and fragment in info.value.reason


def test_a_response_that_overflows_is_refused_not_handed_on():
    # frequencies in range, but 1e308 N on a soft spring (1 mm/N): never inf or NaN handed on
    soft = LumpedModel({"m": 1.0}, [("m", "ground", 1e-3)], [("m", "ground", 1.0)])
    for algorithm in ("auto", "matrix-inverse"):
        with pytest.raises(BiodynError) as info:
            force_response(soft, "F_m", [0.0, 1.0], amplitude=1e308, algorithm=algorithm)
        assert info.value.field == "freqs_hz" and info.value.value == 0.0
        assert "overflows at this frequency" in info.value.reason


def test_the_largest_grid_is_accepted(arms_tree):
    grid = frequency_grid(0.0, (MAX_FREQUENCIES - 1) * 0.01, 0.01)
    assert grid.size == MAX_FREQUENCIES
    assert frequency_response(arms_tree, grid[1:][:50], inputs="F_left", outputs=["x_left"]).freqs_hz.size == 50


def test_zero_hz_on_a_rigid_body_mode_is_refused_but_not_on_a_slow_damped_pole():
    free = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)], [("a", "b", 1.0)])
    with pytest.raises(BiodynError, match="undamped pole"):
        statespace_response(to_statespace(free, "force"), [0.0, 1.0])
    assert np.all(np.isfinite(statespace_response(to_statespace(free, "force"), [1.0]).response))
    # poles at -1e-8 rad/s and -2e4 rad/s: 0 Hz is twelve decades from the slow one in its own terms
    slow = LumpedModel(
        {"a": 1.0, "b": 1.0}, [("a", "ground", 1e4), ("a", "b", 1e-4)], [("a", "ground", 10.0), ("a", "b", 1e4)]
    )
    frf = frequency_response(slow, [0.0], excitation="base", outputs=["a_b"])
    assert frf.complex("a_b")[0] == pytest.approx(1.0, abs=1e-14)


def test_frequency_on_an_undamped_mode_is_refused_relative_to_that_mode():
    for k in (1e-2, 1e8):  # the test scales with the mode, not with the largest pole
        osc = LumpedModel({"m": 1.0}, [("m", "ground", k)])
        f_n = np.sqrt(k) / (2 * np.pi)
        with pytest.raises(BiodynError, match="undamped pole"):
            statespace_response(to_statespace(osc, "force"), [f_n])
        assert np.isfinite(statespace_response(to_statespace(osc, "force"), [f_n * (1 + 1e-6)]).response).all()
