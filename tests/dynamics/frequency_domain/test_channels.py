"""Tests of biodyn_ctrl.dynamics.frequency_domain.channels: channel transfer functions and the precision check."""

from __future__ import annotations

import warnings

import control
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.dynamics.frequency_domain.channels import (
    CoefficientPrecisionWarning,
    channel_tf,
    channel_tfs,
    channel_unit,
    conjugate_pairs,
    select_signals,
)
from biodyn_ctrl.dynamics.frequency_domain.solve import relative_error, ss_response

M, K, C = 2.0, 800.0, 4.0  # kg, N/m, N·s/m of the 1-dof oscillator (conftest make_oscillator)


def chain(n: int, ratio: float, zeta: float = 0.02) -> LumpedModel:
    """n unit masses in a chain to ground, stiffness growing by ``ratio`` per link (N/m)."""
    names = [f"m{i}" for i in range(n)]
    ks = [1e3 * ratio**i for i in range(n)]
    ends = [names[i + 1] if i + 1 < n else "ground" for i in range(n)]
    springs = [(names[i], ends[i], ks[i]) for i in range(n)]
    dampers = [(names[i], ends[i], 2 * zeta * np.sqrt(ks[i])) for i in range(n)]
    return LumpedModel({name: 1.0 for name in names}, springs, dampers)


def test_oscillator_coefficients_in_closed_form(make_oscillator):
    sys = make_oscillator(M, K, C)
    den = [1.0, C / M, K / M]
    for output, num in (("x_m", [1 / M]), ("v_m", [1 / M, 0.0]), ("a_m", [1 / M, 0.0, 0.0])):
        tf = channel_tf(sys, "F_m", output)
        np.testing.assert_allclose(tf.den, den, rtol=1e-12)
        np.testing.assert_allclose(tf.num, num, rtol=1e-12, atol=1e-12)
        assert tf.order == 2
        assert tf.gain == pytest.approx(1 / M, rel=1e-12)
    assert channel_tf(sys, "F_m", "a_m").unit == "(m/s^2)/N"


def test_oscillator_poles_and_zeros(make_oscillator):
    tf = channel_tf(make_oscillator(M, K, C), "F_m", "a_m")
    sigma, wd = C / (2 * M), np.sqrt(K / M - (C / (2 * M)) ** 2)
    np.testing.assert_allclose(np.sort_complex(tf.poles), [-sigma - 1j * wd, -sigma + 1j * wd], rtol=1e-12)
    # a = s² x: a double zero at s = 0, which rounding splits by about sqrt(eps)·ω0 (~3e-7 rad/s here)
    assert len(tf.zeros) == 2
    np.testing.assert_allclose(tf.zeros, [0.0, 0.0], atol=1e-6)
    assert abs(tf.zeros.sum()) < 1e-9


def test_poles_are_state_space_eigenvalues_and_zeros_are_the_constrained_modes():
    model = LumpedModel(
        {"a": 3.0, "b": 5.0, "c": 7.0},
        [("a", "b", 2e4), ("b", "c", 3e4), ("c", "ground", 5e4)],
        [("a", "b", 40.0), ("b", "c", 60.0), ("c", "ground", 90.0)],
    )
    sys = model.to_statespace("force")
    tf = channel_tf(sys, "F_b", "x_b")  # driving point: every mode is seen
    np.testing.assert_allclose(np.sort_complex(tf.poles), np.sort_complex(np.linalg.eigvals(sys.A)), rtol=1e-9)
    # The zeros of a driving-point receptance are the modes with that mass held fixed.
    keep = [0, 2]
    Mr, Kr, Cr = model.M[np.ix_(keep, keep)], model.K[np.ix_(keep, keep)], model.C[np.ix_(keep, keep)]
    Ar = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(Mr, Kr), -np.linalg.solve(Mr, Cr)]])
    np.testing.assert_allclose(np.sort_complex(tf.zeros), np.sort_complex(np.linalg.eigvals(Ar)), rtol=1e-8)
    assert tf.gain == pytest.approx(1 / 5.0, rel=1e-9)


def test_coefficients_match_the_matrix_inverse_response():
    model = chain(4, 3.0)
    sys = model.to_statespace("force")
    omega = np.logspace(0, 3, 50)
    tf = channel_tf(sys, "F_m3", "x_m1")
    f = model.force_vector("F_m3")
    Z = model.K[None] + 1j * omega[:, None, None] * model.C[None] - omega[:, None, None] ** 2 * model.M[None]
    x = np.linalg.solve(Z, np.broadcast_to(f, (omega.size, model.n))[..., None])[:, 1, 0]
    assert relative_error(tf.response(omega), x) < 1e-9
    assert relative_error(tf.zpk_response(omega), x) < 1e-9
    assert relative_error(tf.to_tf()(1j * omega), x) < 1e-9


def test_no_warning_on_small_well_conditioned_systems(make_oscillator):
    with warnings.catch_warnings():
        warnings.simplefilter("error", CoefficientPrecisionWarning)
        for output in ("x_m", "v_m", "a_m"):
            assert channel_tf(make_oscillator(M, K, C), "F_m", output).coefficient_error < 1e-10
        assert channel_tf(chain(3, 10.0).to_statespace("force"), "F_m2", "a_m0").coefficient_error < 1e-9


def test_warning_on_ill_conditioned_chain_and_it_is_justified(chain_end_to_end):
    model = chain(8, 10.0)  # modes spread over three decades, 16 states
    sys = model.to_statespace("force")
    with pytest.warns(CoefficientPrecisionWarning, match=r"a_m0/F_m7: .* use the state-space matrices") as record:
        tf = channel_tf(sys, "F_m7", "a_m0")
    assert len(record) == 1
    assert "limit 1e-06" in str(record[0].message)
    # An independent evaluation confirms that the coefficients are that far off.
    modes = np.abs(np.linalg.eigvals(sys.A))
    omega = np.logspace(np.log10(modes.min() / 2), np.log10(2 * modes.max()), 400)
    truth = chain_end_to_end(model, omega)
    assert relative_error(tf.response(omega), truth) > 1e-3
    assert tf.coefficient_error > 1e-3
    # ... while the state-space evaluation is exact to near machine precision.
    assert relative_error(ss_response(sys, omega)[sys.output_labels.index("a_m0"), 7], truth) < 1e-10


def test_warn_false_keeps_the_measurement_silently():
    with warnings.catch_warnings():
        warnings.simplefilter("error", CoefficientPrecisionWarning)
        tf = channel_tf(chain(8, 10.0).to_statespace("force"), "F_m7", "a_m0", warn=False)
    assert tf.coefficient_error > 1e-6


def test_thesis_model_feet_to_head_measured_honestly():
    from biodyn_ctrl.body.standing import thesis_model

    model = thesis_model()
    sys = model.to_statespace("force")
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        tf = channel_tf(sys, "F_feet", "a_head")
    warned = any(issubclass(w.category, CoefficientPrecisionWarning) for w in record)
    assert warned == (tf.coefficient_error > 1e-6)
    assert len(tf.den) - 1 == tf.order and tf.order <= 30
    # Independent check with the matrix-inverse FRF over the mode band (half an octave beyond the modes).
    modes = np.abs(np.linalg.eigvals(sys.A))
    omega = np.logspace(np.log10(modes.min() / np.sqrt(2)), np.log10(np.sqrt(2) * modes.max()), 400)
    Z = model.K[None] + 1j * omega[:, None, None] * model.C[None] - omega[:, None, None] ** 2 * model.M[None]
    f = np.broadcast_to(model.force_vector("F_feet"), (omega.size, model.n))[..., None]
    a_head = -(omega**2) * np.linalg.solve(Z, f)[:, model.index("head"), 0]
    assert (
        relative_error(
            ss_response(sys, omega)[sys.output_labels.index("a_head"), sys.input_labels.index("F_feet")], a_head
        )
        < 1e-8
    )
    independent = relative_error(tf.response(omega), a_head)
    assert independent == pytest.approx(tf.coefficient_error, rel=0.5, abs=1e-8)


def test_signal_selection_errors(make_oscillator):
    sys = make_oscillator(M, K, C)
    assert select_signals(sys, None, ["a_m"]) == (["F_m"], ["a_m"])
    with pytest.raises(BiodynError, match=r"inputs = 'F_x': unknown signal.*\['F_m'\]"):
        select_signals(sys, "F_x")
    with pytest.raises(BiodynError, match="listed twice"):
        select_signals(sys, None, ["a_m", "a_m"])
    with pytest.raises(BiodynError, match="outputs"):
        select_signals(sys, None, [])
    with pytest.raises(BiodynError, match="outputs = 'a_x'"):
        channel_tf(sys, "F_m", "a_x")


def test_a_model_channel_takes_its_excitation_from_the_input_and_discrete_time_is_refused():
    model = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    force = channel_tf(model, "F_m", "x_m")  # a force input: force excitation, x/F = 1/(s^2 + 2s + 100)
    np.testing.assert_allclose(force.den, [1.0, 2.0, 100.0], rtol=1e-12)
    base = channel_tf(model, "a_base", "a_m")  # the platform: transmissibility (2s + 100)/(s^2 + 2s + 100)
    np.testing.assert_allclose(base.num, [2.0, 100.0], rtol=1e-10)
    with pytest.raises(BiodynError, match="model_or_system = 'list'"):
        channel_tf([[1.0]], "F_m", "x_m")
    with pytest.raises(BiodynError, match="excitation='base' drives the body"):
        channel_tf(model, "F_m", "x_m", excitation="base")
    discrete = control.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]], dt=0.01, inputs=["F_m"], outputs=["x_m"])
    with pytest.raises(BiodynError, match="continuous-time"):
        channel_tf(discrete, "F_m", "x_m")


def test_channel_unit_in_words():
    assert channel_unit("m/s", "N") == "(m/s)/N"
    assert channel_unit("m", "m/s^2") == "m/(m/s^2)"
    # equal units are a ratio of 1 (transmissibility, force ratio); named ratios in the words of the field
    assert [channel_unit(u, u) for u in ("N", "m", "m/s", "m/s^2")] == ["1"] * 4
    assert channel_unit("N", "m/s^2") == "kg"  # apparent mass
    assert channel_unit("N", "m/s") == "N·s/m"  # impedance
    assert channel_unit("N", "m") == "N/m"  # dynamic stiffness


def test_channel_units_of_the_body_in_words():
    body = bd.standing_model().to_statespace(excitation="base", outputs=["a_head", "F_base", "z_head"])
    units = {o: channel_tf(body, "a_base", o, warn=False).unit for o in body.output_labels}
    assert units == {"a_head": "1", "F_base": "kg", "z_head": "m/(m/s^2)"}


def test_degenerate_channels():
    two = control.ss(
        [[0.0, 1.0], [-100.0, -1.0]],
        [[0.0, 0.0], [1.0, 0.0]],
        [[1.0, 0.0]],
        [[0.0, 0.0]],
        inputs=["F_a", "F_b"],
        outputs=["x_a"],
        states=["x_a", "v_a"],
    )
    nothing = channel_tf(two, "F_b", "x_a")  # F_b drives no state: H = 0
    assert (nothing.order, nothing.gain, nothing.num.tolist(), nothing.den.tolist()) == (0, 0.0, [0.0], [1.0])
    gain = control.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[2.5]], inputs=["F_a"], outputs=["a_a"])
    static = channel_tf(gain, "F_a", "a_a")
    assert (static.order, static.gain, static.num.tolist(), static.den.tolist()) == (0, 2.5, [2.5], [1.0])


def test_long_chain_end_to_end_coefficients(chain_end_to_end, random_chain):
    # 15 masses, 30 states; the response spans ~16 decades over the modes.
    model = random_chain
    sys = model.to_statespace(inputs=["F_m14"], outputs=["a_m0"])
    omega = np.logspace(0, 3.5, 300)
    truth = chain_end_to_end(model, omega)
    tf = channel_tf(sys, "F_m14", "a_m0")
    assert tf.order == 30
    assert relative_error(tf.response(omega), truth) < 1e-6
    assert relative_error(tf.zpk_response(omega), truth) < 1e-6
    # The numerator is s² ∏(c_i s + k_i) over the 14 links: 16 zeros, a double one at 0 and one at each
    # link's corner k_i/c_i. How many further zeros round-off adds far beyond the modes (where a tiny
    # leading coefficient has its roots) depends on the LAPACK build, so only the significant ones count.
    significant = tf.zeros[np.abs(tf.zeros) <= 1e3 * np.abs(tf.poles).max()]
    links = model.springs[:-1]
    corners = np.sort([k.value / c.value for k, c in zip(links, model.dampers[:-1])])
    assert len(significant) == 16
    at_zero = np.abs(significant) < 1e-3 * corners.min()
    assert at_zero.sum() == 2
    # the corners 130.5 and 131.0 rad/s come out as a close pair: roots of a degree-16 polynomial, ill-conditioned
    np.testing.assert_allclose(np.sort(np.abs(significant[~at_zero])), corners, rtol=5e-3)


# ----------------------------------------------------------------------------- bad input (issue 9, section 3)
@pytest.mark.parametrize(
    "rtol, fragment",
    [
        (-1, "positive relative error"),
        (0.0, "positive relative error"),
        (float("nan"), "finite"),
        (True, "boolean"),
        ("1e-6", "text"),
    ],
)
def test_rtol_must_be_a_positive_number(make_oscillator, rtol, fragment):
    with pytest.raises(BiodynError) as info:
        channel_tf(make_oscillator(2.0, 800.0, 4.0), "F_m", "x_m", rtol=rtol)
    assert info.value.field == "rtol" and fragment in info.value.reason


def test_channel_tf_of_an_undamped_model_is_exact():
    tf = channel_tf(LumpedModel({"m": 1.0}, [("m", "ground", 1.0)]), "F_m", "x_m")  # x/F = 1/(s^2 + 1)
    np.testing.assert_allclose(tf.den, [1.0, 0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(tf.num, [1.0], rtol=1e-12)
    assert tf.coefficient_error < 1e-9


def test_conjugate_pairs_are_exact():
    roots = np.array([1 + 2j, -3 + 1e-14j, 1 - (2 + 1e-10) * 1j, -0.5 - 7j, -0.5 + 7.000000001j])
    paired = conjugate_pairs(roots)
    assert paired.tolist()[:2] == [paired[0], np.conj(paired[0])] and paired[0].imag > 0
    np.testing.assert_array_equal(np.sort_complex(paired), np.sort_complex(paired.conj()))  # exactly symmetric
    np.testing.assert_allclose(np.sort_complex(paired), np.sort_complex(roots), rtol=1e-9)
    assert paired[-1] == -3.0 and np.isreal(paired[-1])
    with pytest.raises(BiodynError, match="conjugate pairs"):
        conjugate_pairs([1 + 2j, 1 + 2j])


@pytest.mark.parametrize(
    "excitation, inp, out",
    [
        ("force", "F_feet", "a_head"),
        ("base", "a_base", "a_head"),
        ("base", "a_base", "F_base"),
        ("force", "F_hands", "x_lower_torso"),
    ],
)
def test_zeros_and_poles_build_a_python_control_zpk(excitation, inp, out):
    """control.zpk(z, p, k) accepts the exported roots and gives the channel's response."""
    sys = bd.standing_model().to_statespace(excitation=excitation)
    tf = channel_tf(sys, inp, out, warn=False)
    for roots in (tf.zeros, tf.poles):
        np.testing.assert_array_equal(np.sort_complex(roots), np.sort_complex(roots.conj()))
    zpk = control.zpk(tf.zeros, tf.poles, tf.gain)  # python-control multiplies the roots out into num/den
    omega = 2 * np.pi * np.geomspace(1.0, 40.0, 50)
    reference = ss_response(sys[[sys.output_labels.index(out)], [sys.input_labels.index(inp)]], omega)[0, 0]
    assert relative_error(tf.zpk_response(omega), reference) < max(10 * tf.zpk_error, 1e-12)
    assert relative_error(zpk(1j * omega), reference) < max(
        10 * tf.coefficient_error, 10 * tf.zpk_error, 1e-7
    )  # expanding 30 roots costs ~1e-8


def test_precision_is_judged_in_the_mode_band_not_on_round_off(platform_transmissibility):
    """a_head/a_base is round-off above ~150 Hz; the check judges the coefficients below, where it is data."""
    body = bd.standing_model()
    sys = body.to_statespace(excitation="base", outputs=["a_head"])
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        tf = channel_tf(sys, "a_base", "a_head")
    assert tf.coefficient_error < 1e-6 and not record  # it was "off by 1.2", measured on round-off
    # independently: against the exact-to-round-off response, wherever our state space is resolved
    omega = 2 * np.pi * np.geomspace(2.09 / np.sqrt(2), 80.0, 200)
    truth = platform_transmissibility(body, omega)[:, body.index("head")]
    assert relative_error(tf.response(omega), truth) < 1e-6


def test_many_channels_give_one_summary_warning():
    sys = bd.thesis_model().to_statespace("force", outputs=["x_head", "a_head", "a_lower_torso"])
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        tfs = channel_tfs(sys, ["F_feet", "F_hands", "F_head"], rtol=1e-12)
    assert len(tfs) == 9 and [(t.output, t.input) for t in tfs[:2]] == [("x_head", "F_feet"), ("x_head", "F_hands")]
    bad = sum(t.coefficient_error > 1e-12 for t in tfs)
    assert len(record) == 1 and issubclass(record[0].category, CoefficientPrecisionWarning)
    assert str(record[0].message).startswith(f"{bad} of 9 channels: the num/den coefficients")
    for t in tfs:  # each the same as alone, up to the noise of evaluating a degree-30 polynomial
        alone = channel_tf(sys, t.input, t.output, warn=False)
        assert alone.order == t.order and np.allclose(alone.poles, t.poles, rtol=1e-9)
        a, b = sorted((alone.coefficient_error, t.coefficient_error))
        assert b <= 3 * a + 1e-8
