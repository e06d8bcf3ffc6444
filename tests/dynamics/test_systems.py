"""Tests of biodyn_ctrl.dynamics.systems: second-order models to named state space."""

import control
import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.dynamics.systems import checked_signals, signal_names, signal_units, to_statespace

K1, K2, C1, C2 = 3000.0, 1000.0, 6.0, 2.0


@pytest.fixture
def osc():
    return LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)], name="osc")


@pytest.fixture
def chain():
    """ground -K1/C1- a (2 kg) -K2/C2- b (1 kg)."""
    return LumpedModel(
        {"a": 2.0, "b": 1.0},
        [("a", "ground", K1), ("a", "b", K2)],
        [("a", "ground", C1), ("a", "b", C2)],
        input_groups={"F_both": {"a": 1.0, "b": 1.0}},
        name="chain",
    )


@pytest.fixture
def tree():
    """A trunk on the ground with two equal branches (like two arms on a torso)."""
    return LumpedModel(
        {"trunk": 10.0, "left": 1.0, "right": 1.0},
        [("trunk", "ground", 5e4), ("trunk", "left", 2e3), ("trunk", "right", 2e3)],
        [("trunk", "ground", 50.0), ("trunk", "left", 5.0), ("trunk", "right", 5.0)],
    )


@pytest.fixture
def free():
    return LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 100.0)], [("a", "b", 1.0)])


def test_force_signal_names(chain):
    sys = to_statespace(chain, "force")
    assert sys.state_labels == ["x_a", "x_b", "v_a", "v_b"]
    assert sys.input_labels == ["F_a", "F_b", "F_both"]
    assert sys.output_labels == ["x_a", "x_b", "v_a", "v_b", "a_a", "a_b"]
    assert sys.name == "chain"
    assert signal_names(chain, "force")["inputs"] == sys.input_labels
    assert signal_names(chain)["inputs"] == ["a_base"]  # no excitation named: the platform


def test_base_signal_names(chain):
    sys = to_statespace(chain, "base")
    assert sys.state_labels == ["z_a", "z_b", "zdot_a", "zdot_b"]
    assert sys.input_labels == ["a_base"]
    assert sys.output_labels == ["a_a", "a_b", "z_a", "z_b", "F_base"]


def test_state_matrix_by_hand(chain):
    # M = diag(2, 1); K = [[K1+K2, -K2], [-K2, K2]]; C likewise.
    expected = np.array(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-(K1 + K2) / 2, K2 / 2, -(C1 + C2) / 2, C2 / 2],
            [K2, -K2, C2, -C2],
        ]
    )
    np.testing.assert_allclose(to_statespace(chain).A, expected, rtol=1e-15)


def test_static_displacement_by_hand(chain):
    # 1 N on b stretches both springs: x_a = 1/K1, x_b = 1/K1 + 1/K2.
    gain = to_statespace(chain, inputs=["F_b"], outputs=["x_a", "x_b", "a_b"]).dcgain()
    np.testing.assert_allclose(gain[:, 0], [1 / K1, 1 / K1 + 1 / K2, 0.0], atol=1e-15)


def test_oscillator_closed_form(osc):
    sys = to_statespace(osc, "force")
    for w in (3.0, 20.0, 200.0):
        h = (sys(1j * w)).ravel()
        x = 1 / (800.0 - 2.0 * w**2 + 1j * w * 4.0)
        np.testing.assert_allclose(h, [x, 1j * w * x, -(w**2) * x], rtol=1e-12)
    assert sys.D[2, 0] == pytest.approx(0.5)  # a = F/m at high frequency


def test_velocity_and_acceleration_are_derivatives(tree):
    sys = to_statespace(tree, "force")
    s = 1j * 2 * np.pi * 7.3
    h = sys(s)
    x, v, a = h[0:3], h[3:6], h[6:9]
    np.testing.assert_allclose(v, s * x, rtol=1e-11)
    np.testing.assert_allclose(a, s**2 * x, rtol=1e-10)


def test_group_input_is_sum_of_its_dofs(chain):
    sys = to_statespace(chain, "force")
    np.testing.assert_allclose(sys.B[:, 2], sys.B[:, 0] + sys.B[:, 1])
    np.testing.assert_allclose(sys.D[:, 2], sys.D[:, 0] + sys.D[:, 1])


def test_base_oscillator_closed_form(osc):
    sys = to_statespace(osc, "base")
    for w in (0.0, 5.0, 20.0, 80.0):
        h = sys(1j * w).ravel()
        den = 800.0 - 2.0 * w**2 + 1j * w * 4.0
        transmissibility = (800.0 + 1j * w * 4.0) / den
        relative = -2.0 / den
        np.testing.assert_allclose(h, [transmissibility, relative, 2.0 * transmissibility], rtol=1e-12)


def test_base_zero_frequency_limits(tree):
    gain = to_statespace(tree, "base").dcgain()[:, 0]
    np.testing.assert_allclose(gain[:3], 1.0, rtol=1e-12)  # a_<dof>/a_base
    # z: the trunk spring carries all 12 kg, each branch spring its 1 kg (static, per m/s²).
    z_trunk = -12.0 / 5e4
    np.testing.assert_allclose(gain[3:6], [z_trunk, z_trunk - 1 / 2e3, z_trunk - 1 / 2e3], rtol=1e-12)
    assert gain[6] == pytest.approx(tree.total_mass, rel=1e-12)  # apparent mass


def test_base_force_is_sum_of_mass_times_acceleration(tree):
    sys = to_statespace(tree, "base")
    h = sys(1j * 2 * np.pi * 4.1).ravel()
    assert h[6] == pytest.approx(np.dot(tree.masses, h[:3]), rel=1e-12)


def test_base_equals_moving_ground_in_force_form(chain):
    # The absolute motion under a platform displacement y equals a force model with
    # forces (K1 + jωC1)·y on "a" — an independent route to the same transfer.
    w = 2 * np.pi * 9.0
    y = 1.0 / (-(w**2))  # platform displacement of a unit acceleration
    x = to_statespace(chain, inputs=["F_a"], outputs=["x_a", "x_b"])(1j * w).ravel() * (K1 + 1j * w * C1) * y
    a_abs = to_statespace(chain, "base", outputs=["a_a", "a_b"])(1j * w).ravel()
    np.testing.assert_allclose(a_abs, -(w**2) * x, rtol=1e-11)


def test_base_refused_without_ground(free):
    with pytest.raises(BiodynError, match="no spring or damper to 'ground'"):
        to_statespace(free, "base")
    assert to_statespace(free, "force").nstates == 4  # force excitation is fine
    assert to_statespace(free, inputs="F_a").nstates == 4  # a force named is force excitation
    with pytest.raises(BiodynError, match="or excitation='force'"):
        to_statespace(free)  # no inputs named: the platform, which cannot drive a free body


def test_selection_keeps_order(chain):
    sys = to_statespace(chain, inputs=["F_both", "F_a"], outputs=["a_b", "x_a"])
    assert sys.input_labels == ["F_both", "F_a"] and sys.output_labels == ["a_b", "x_a"]
    full = to_statespace(chain, "force")
    np.testing.assert_allclose(sys.D, full.D[np.ix_([5, 0], [2, 0])])
    assert to_statespace(chain, inputs="F_a").input_labels == ["F_a"]


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (
            {"inputs": ["F_c"]},
            r"inputs = 'F_c': unknown signal; did you mean 'F_a' or 'F_b'\? valid names are \['F_a', 'F_b', 'F_both'\]",
        ),
        (
            {"outputs": ["q_a"]},
            r"outputs = 'q_a': unknown signal; did you mean 'x_a', 'v_a' or 'a_a'\? valid names are",
        ),
        ({"outputs": ["z_a"]}, r"outputs = 'z_a': is an output of excitation='base', not of 'force'"),
        ({"outputs": ["x_a", "x_a"]}, "listed twice"),
        ({"inputs": []}, "is empty"),
    ],
)
def test_selection_errors(chain, options, message):
    with pytest.raises(BiodynError, match=message):
        to_statespace(chain, "force", **options)


def test_base_selection_error_lists_base_names(chain):
    with pytest.raises(BiodynError, match=r"\['a_base'\]"):
        to_statespace(chain, "base", inputs=["a_bsae"])


def test_an_output_of_the_other_excitation_says_which_it_belongs_to(chain):
    with pytest.raises(BiodynError, match="x_a = |is an output of excitation='force'.*inputs='F_feet'"):
        to_statespace(chain, outputs=["x_a"])  # no inputs named: base, whose outputs are a_, z_, F_base
    with pytest.raises(BiodynError, match="is an output of excitation='base'.*inputs='a_base'"):
        to_statespace(chain, inputs="F_a", outputs=["F_base"])


def test_unknown_excitation(chain):
    with pytest.raises(BiodynError, match="excitation = 'seat'"):
        to_statespace(chain, "seat")


def test_model_method_delegates(chain):
    assert chain.to_statespace("base", outputs=["F_base"]).output_labels == ["F_base"]


def test_poles_match_quadratic_eigenvalues(tree):
    # det(Ms² + Cs + K) = 0 ⇔ eigenvalues of A: check by the smallest singular value.
    for s in control.poles(to_statespace(tree)):
        smallest = np.linalg.svd(tree.M * s**2 + tree.C * s + tree.K, compute_uv=False)[-1]
        assert smallest < 1e-8 * np.abs(tree.K).max()


@pytest.mark.parametrize(
    ("name", "unit"),
    [
        ("x_head", "m"),
        ("z_left_foot", "m"),
        ("v_a", "m/s"),
        ("zdot_a", "m/s"),
        ("a_a", "m/s^2"),
        ("a_base", "m/s^2"),
        ("F_feet", "N"),
        ("F_base", "N"),
    ],
)
def test_signal_units(name, unit):
    assert signal_units(name) == unit


@pytest.mark.parametrize("name", ["head", "q_head", "x_", ""])
def test_signal_units_unknown(name):
    with pytest.raises(BiodynError, match="unknown signal kind"):
        signal_units(name)


# ---------------------------------------------------------------- the thesis's 15-mass model
def test_thesis_model_dimensions_and_zero_hz_limits():
    from biodyn_ctrl.body.standing import thesis_model

    model = thesis_model()
    force = to_statespace(model, "force")
    assert force.nstates == 30 and force.ninputs == 15 + len(model.input_groups) and force.noutputs == 45
    base = to_statespace(model, "base")
    gain = base.dcgain()[:, 0]
    np.testing.assert_allclose(gain[:15], 1.0, rtol=1e-9)  # every a_<dof>/a_base → 1
    assert gain[-1] == pytest.approx(model.total_mass, rel=1e-9)  # apparent mass → 66.578 kg
    assert model.total_mass == pytest.approx(66.578, abs=1e-3)


def test_thesis_model_static_feet_force():
    # F_feet puts 1 N on each foot; only K15 and K16 carry it, so every mass moves
    # 2 N / (K15 + K16) and nothing above the feet is strained.
    from biodyn_ctrl.body.standing import thesis_model

    model = thesis_model()
    k15, k16 = model.element("K15").value, model.element("K16").value
    gain = to_statespace(model, inputs=["F_feet"], outputs=[f"x_{d}" for d in model.dofs]).dcgain()[:, 0]
    np.testing.assert_allclose(gain, 2.0 / (k15 + k16), rtol=1e-9)


def test_system_name_without_dots():
    model = LumpedModel({"m": 1.0}, [("m", "ground", 1.0)], name="subject (Table 4.1)")
    assert to_statespace(model).name == "subject (Table 4_1)"


def test_short_system_names_keep_python_control_messages_and_titles_short(tmp_path):
    """python-control prefixes every unused signal with the system's name and titles plots with it."""
    import warnings

    import control
    import matplotlib.pyplot as plt

    from biodyn_ctrl import standing_model, thesis_model, weighting

    body = standing_model()
    assert (body.name, thesis_model().name) == ("standing", "thesis") and "Table 4.1" in body.description
    wk = weighting("Wk", input_name="a_head", output_name="aw_head")
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        control.interconnect([body.to_statespace("base"), wk], inputs=["a_base"], outputs=["aw_head"])
    (message,) = [str(w.message) for w in record]  # one warning: the 30 outputs not connected
    assert message.count("standing.") == 30 and len(message) < 1100  # 2607 characters with the long name
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        control.interconnect(
            [body.to_statespace("base", outputs=["a_head"]), wk], inputs=["a_base"], outputs=["aw_head"]
        )
    assert record == []  # take only the signals you connect: nothing to warn about
    control.bode_plot(body.to_statespace(inputs=["F_feet"], outputs=["a_head"]))
    assert plt.gcf().get_suptitle() == "Bode plot for standing"
    plt.close("all")


CALLS = [
    ("chain", {}),
    ("chain", {"excitation": "force", "inputs": ["F_both", "F_a"], "outputs": ["a_b", "x_a"]}),
    ("chain", {"outputs": ["F_base", "a_a"]}),
    ("chain", {"inputs": ["F_c"]}),
    ("chain", {"excitation": "force", "outputs": ["z_a"]}),
    ("chain", {"outputs": ["x_a"]}),
    ("chain", {"outputs": ["a_a", "a_a"]}),
    ("chain", {"inputs": []}),
    ("chain", {"excitation": "seat"}),
    ("chain", {"inputs": "a_footrest"}),
    ("free", {"excitation": "base"}),
    ("bad dof", {}),
    ("bad support", {}),
    ("text", {}),
]


@pytest.mark.parametrize(("which", "options"), CALLS)
def test_checked_signals_accepts_and_refuses_what_to_statespace_does(request, which, options):
    bad_dof = LumpedModel({"m.1": 1.0}, [("m.1", "ground", 100.0)])
    bad_support = LumpedModel({"m": 1.0}, [("m", "ground", 100.0, "K1")], metadata={"supports": {"seat": ["K9"]}})
    model = {"bad dof": bad_dof, "bad support": bad_support, "text": "body.yaml"}.get(which)
    model = request.getfixturevalue(which) if model is None else model
    try:
        system = to_statespace(model, **options)
    except BiodynError as error:
        with pytest.raises(BiodynError) as checked:
            checked_signals(model, **options)
        assert str(checked.value) == str(error)
        return
    checked = checked_signals(model, **options)
    assert checked["inputs"] == system.input_labels and checked["outputs"] == system.output_labels
