"""The front door ``bd.frequency_response``: against an independent complex solve, its wrappers, and python-control.

The reference is ``(K − ω²M + jωC) X = F`` solved densely at each frequency (no state space):
for force inputs ``F`` is the input's force vector; for the platform (base excitation), in
absolute coordinates, ``(K − ω²M + jωC) x = (k_g + jωc_g) x_base``, so that ``a / a_base =
x / x_base`` and the apparent mass ``F_base / a_base = Σ m_i x_i / x_base``.
"""

from __future__ import annotations

import control
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError
from biodyn_ctrl.dynamics.frequency_domain.responses import (
    force_response,
    frequency_response,
    matrix_inverse_response,
    statespace_response,
)
from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse
from biodyn_ctrl.dynamics.systems import to_statespace

FREQS_HZ = np.array([0.0, 0.5, 2.0, 5.3, 13.0, 27.0, 40.0])


def _dynamic_stiffness(model, freqs_hz):
    w = 2 * np.pi * np.asarray(freqs_hz)[:, None, None]
    return model.K[None] - w**2 * model.M[None] + 1j * w * model.C[None]  # (nf, n, n)


def dense_force_response(model, freqs_hz, input_name):
    """X per unit force, (nf, n), by a dense complex solve."""
    force = model.force_vector(input_name).astype(complex)
    rhs = np.broadcast_to(force[:, None], (len(freqs_hz), model.n, 1))
    return np.linalg.solve(_dynamic_stiffness(model, freqs_hz), rhs)[:, :, 0]


def dense_platform_response(model, freqs_hz):
    """a / a_base of every dof (nf, n) and F_base / a_base (nf,), by a dense complex solve."""
    w = 2 * np.pi * np.asarray(freqs_hz)[:, None]
    ground = model.ground_stiffness()[None, :] + 1j * w * model.ground_damping()[None, :]
    ratio = np.linalg.solve(_dynamic_stiffness(model, freqs_hz), ground[:, :, None])[:, :, 0]  # x / x_base
    return ratio, ratio @ model.masses + model.base_mass


@pytest.fixture(scope="module", params=["standing", "thesis"])
def body(request):
    return bd.standing_model() if request.param == "standing" else bd.thesis_model()


def _close(ours, reference, rtol=1e-9):
    """Within ``rtol`` of each channel's peak (columns), and elementwise where not a round-off zero."""
    scale = np.abs(reference).max(axis=0, keepdims=True)
    assert np.all(np.abs(ours - reference) <= rtol * scale)


@pytest.mark.parametrize("algorithm", ["auto", "modal", "solve", "matrix-inverse"])
@pytest.mark.parametrize("group", ["F_feet", "F_hands"])
def test_force_responses_agree_with_a_dense_complex_solve(body, group, algorithm):
    x = [f"x_{d}" for d in body.dofs]
    frf = bd.frequency_response(body, FREQS_HZ, inputs=group, outputs=x, algorithm=algorithm)
    assert frf.inputs == (group,) and frf.outputs == tuple(x)
    reference = dense_force_response(body, FREQS_HZ, group)
    _close(frf.response[:, :, 0], reference)
    if algorithm != "modal":  # the modal form is accurate to ~1e-8 of each channel's peak, not of each value
        np.testing.assert_allclose(frf.response[:, :, 0], reference, rtol=1e-8)  # displacements: never round-off


@pytest.mark.parametrize("algorithm", ["auto", "modal", "solve"])
def test_platform_responses_agree_with_a_dense_complex_solve(body, algorithm):
    outputs = [f"a_{d}" for d in body.dofs] + ["F_base"]
    frf = bd.frequency_response(body, FREQS_HZ, outputs=outputs, algorithm=algorithm)  # no inputs: the platform
    assert frf.inputs == ("a_base",)
    transmissibility, apparent_mass = dense_platform_response(body, FREQS_HZ)
    _close(frf.response[:, :-1, 0], transmissibility)
    np.testing.assert_allclose(frf.complex("F_base"), apparent_mass, rtol=1e-9)
    assert frf.complex("F_base")[0] == pytest.approx(body.total_mass, rel=1e-9)  # the whole body at 0 Hz


def test_the_wrappers_are_the_front_door(body):
    x = [f"x_{d}" for d in body.dofs]
    a = [f"a_{d}" for d in body.dofs]
    front = frequency_response(body, FREQS_HZ, inputs="F_feet", outputs=x + a, amplitude=100.0)
    load_case = force_response(body, "F_feet", FREQS_HZ, amplitude=100.0, algorithm="auto")
    np.testing.assert_array_equal(load_case.response, front.response)
    assert load_case.outputs == front.outputs and load_case.method == front.method
    thesis_method = frequency_response(
        body, FREQS_HZ, inputs="F_feet", outputs=x, amplitude=100.0, algorithm="matrix-inverse"
    )
    np.testing.assert_array_equal(
        thesis_method.response, matrix_inverse_response(body, FREQS_HZ, "F_feet", outputs=x, amplitude=100.0).response
    )
    np.testing.assert_array_equal(
        force_response(body, "F_feet", FREQS_HZ, amplitude=100.0, quantities="x").response, thesis_method.response
    )
    system = to_statespace(body, inputs=["F_feet", "F_hands"], outputs=["a_head", "x_lower_torso"])
    for algorithm in ("auto", "modal", "solve"):
        wrapped = statespace_response(system, FREQS_HZ, algorithm=algorithm)
        direct = frequency_response(system, FREQS_HZ, algorithm=algorithm)
        np.testing.assert_array_equal(wrapped.response, direct.response)
        assert wrapped.method == direct.method and wrapped.inputs == ("F_feet", "F_hands")
    assert bd.frequency_response is frequency_response


def test_a_model_and_its_system_give_the_same_response(body):
    by_model = frequency_response(body, FREQS_HZ, inputs="F_feet", outputs=["a_head", "v_neck"])
    by_system = frequency_response(body.to_statespace(inputs="F_feet", outputs=["a_head", "v_neck"]), FREQS_HZ)
    np.testing.assert_array_equal(by_model.response, by_system.response)
    assert by_model.name == by_system.name == bd.dynamics.systems.system_name(body)


def test_the_defaults_follow_the_excitation_rule():
    body = bd.standing_model()
    base = frequency_response(body, [1.0])
    assert base.inputs == ("a_base",) and base.outputs == tuple(f"a_{d}" for d in body.dofs)
    force = frequency_response(body, [1.0], excitation="force")
    assert force.inputs == tuple(body.force_inputs()) and force.outputs == tuple(f"x_{d}" for d in body.dofs)
    named = frequency_response(body, [1.0], inputs="F_hands")
    assert named.inputs == ("F_hands",) and named.outputs == force.outputs
    with pytest.raises(BiodynError, match="excitation='base' drives the body"):
        frequency_response(body, [1.0], inputs="F_hands", excitation="base")


# ----------------------------------------------------------------------------- to_control
def test_to_control_round_trip_keeps_names_values_and_frequencies_in_rad_s():
    body = bd.standing_model()
    frf = frequency_response(body, FREQS_HZ, inputs=["F_feet", "F_hands"], outputs=["a_head", "x_neck"])
    frd = frf.to_control()
    assert isinstance(frd, control.FrequencyResponseData)
    assert frd.input_labels == ["F_feet", "F_hands"] and frd.output_labels == ["a_head", "x_neck"]
    np.testing.assert_array_equal(frd.omega, 2 * np.pi * FREQS_HZ)
    np.testing.assert_array_equal(frd.frdata, np.moveaxis(frf.response, 0, -1))
    back = FrequencyResponse(
        frd.omega / (2 * np.pi), np.moveaxis(frd.frdata, -1, 0), tuple(frd.output_labels), tuple(frd.input_labels)
    )
    np.testing.assert_allclose(back.freqs_hz, frf.freqs_hz, rtol=1e-15)
    np.testing.assert_array_equal(back.response, frf.response)
    assert back.unit("a_head", "F_feet") == frf.unit("a_head", "F_feet") == "(m/s^2)/N"


def test_python_control_methods_work_on_it_and_agree_with_its_own_response():
    body = bd.standing_model()
    freqs = np.geomspace(0.5, 40.0, 60)
    system = body.to_statespace(inputs="F_feet", outputs=["a_head", "a_lower_torso"])
    frd = frequency_response(system, freqs).to_control()
    theirs = control.frequency_response(system, 2 * np.pi * freqs)  # python-control's own route (SLICOT)
    peak = theirs.magnitude.max(axis=-1, keepdims=True)  # its route keeps fewer digits far above the modes
    assert np.all(np.abs(frd.magnitude - theirs.magnitude) <= 1e-9 * peak)
    np.testing.assert_allclose(np.unwrap(frd.phase, axis=-1), np.unwrap(theirs.phase, axis=-1), atol=1e-6)
    w = 2 * np.pi * freqs[17]
    np.testing.assert_allclose(frd.eval(w), system(1j * w), rtol=1e-7)  # its own evaluation at a frequency
    doubled = frd * 2.0  # arithmetic on the FRD
    np.testing.assert_allclose(doubled.frdata, 2.0 * frd.frdata, rtol=1e-15)
    plot = control.bode_plot(frd, plot_phase=False)  # its own plotting
    line = plot.lines[0, 0][0]
    np.testing.assert_allclose(line.get_ydata(), frd.magnitude[0, 0], rtol=1e-12)
    assert frd.sysname == system.name


def test_to_control_sorts_frequencies_and_refuses_repeats():
    osc = bd.LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    frf = frequency_response(osc, [3.0, 1.0, 2.0], inputs="F_m", outputs="x_m")
    frd = frf.to_control()
    np.testing.assert_allclose(frd.omega / (2 * np.pi), [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(frd.frdata[0, 0], frf.complex("x_m")[[1, 2, 0]])
    with pytest.raises(BiodynError, match="freqs_hz = 1.0: is listed twice"):
        frequency_response(osc, [1.0, 1.0], inputs="F_m", outputs="x_m").to_control()
