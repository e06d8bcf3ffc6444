"""Tests of biodyn_ctrl.dynamics.time_domain.simulation: exact discretisation and the time response of the body."""

import warnings

import control
import numpy as np
import pandas as pd
import pytest
import scipy.linalg
import scipy.signal

import biodyn_ctrl.dynamics.time_domain.simulation as simulate_module
from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.body.standing import standing_model, thesis_model
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.dynamics.time_domain.residualisation import ResidualisationWarning
from biodyn_ctrl.dynamics.time_domain.simulation import discretize, minimum_sample_rate, simulate
from biodyn_ctrl.signals import from_array


@pytest.fixture(scope="module")
def damped():
    """The preset body with 1 % clearance: damping ratios 0.05-0.43, fastest mode 193.9 Hz."""
    return standing_model(clearance=0.01)


@pytest.fixture(scope="module")
def thesis():
    return thesis_model()


def transfer(system, f_hz):
    """C (jωI - A)⁻¹ B + D at one frequency, straight from the matrices (independent of simulate)."""
    a, b, c, d = (np.asarray(m) for m in (system.A, system.B, system.C, system.D))
    w = 2 * np.pi * f_hz
    return c @ np.linalg.solve(1j * w * np.eye(a.shape[0]) - a, b) + d


def fitted_phasor(t, y, f_hz):
    """Least-squares G with y = |G| sin(ωt + arg G)."""
    basis = np.column_stack([np.sin(2 * np.pi * f_hz * t), np.cos(2 * np.pi * f_hz * t)])
    (s, c), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return s + 1j * c


def step_superposition(system, u, fs):
    """Exact response to a piecewise-constant input as a sum of step responses A⁻¹(e^{Aτ} - I)B (no recursion)."""
    a, b, c, d = (np.asarray(m) for m in (system.A, system.B, system.C, system.D))
    t = np.arange(u.size) / fs
    jumps = np.diff(np.concatenate([[0.0], u]))
    step_state = np.linalg.solve(a, b[:, 0])
    x = np.zeros((u.size, a.shape[0]))
    for j in np.flatnonzero(jumps):
        tau = t[j:] - t[j]
        x[j:] += jumps[j] * ((scipy.linalg.expm(a[None] * tau[:, None, None]) - np.eye(a.shape[0])) @ step_state)
    return x @ c.T + u[:, None] @ d.T


# ---------------------------------------------------------------- steady state against T(jω)
@pytest.mark.parametrize("hold", ["zoh", "foh"])
@pytest.mark.parametrize("f_hz", [3.0, 12.0])
def test_sine_steady_state_matches_frequency_response(damped, hold, f_hz):
    fs, duration = 500.0, 20.0
    t = np.arange(int(duration * fs)) / fs
    df = simulate(damped, 0.8 * np.sin(2 * np.pi * f_hz * t), fs, outputs=["a_head", "F_base"], hold=hold)
    settled = t >= 12.0  # slowest mode: 2.1 Hz, ζ = 0.048, time constant 1.6 s: e^-7.5 left
    system = to_statespace(damped, "base", outputs=["a_head", "F_base"])
    # The held input differs from the sine by the hold's own response: ZOH = half-sample
    # delay and sinc(f/fs), FOH (linear interpolation) = sinc²(f/fs), no delay.
    x = f_hz / fs
    hold_factor = np.sinc(x) * np.exp(-1j * np.pi * x) if hold == "zoh" else np.sinc(x) ** 2
    for row, name in enumerate(["a_head", "F_base"]):
        expected = 0.8 * transfer(system, f_hz)[row, 0] * hold_factor
        got = fitted_phasor(t[settled], df[name].to_numpy()[settled], f_hz)
        # The staircase's images near fs ± f alias back onto f; the feet keep F_base's
        # apparent mass there at ~2 kg, which shows as 9e-4 at 12 Hz under ZOH only.
        rel = 1.5e-3 if (hold, name) == ("zoh", "F_base") else 1e-4
        assert abs(got) == pytest.approx(abs(expected), rel=rel)
        assert np.degrees(np.angle(got / expected)) == pytest.approx(0.0, abs=0.02)


def test_zoh_phase_lag_is_half_a_sample(damped):
    fs, f_hz = 400.0, 10.0
    t = np.arange(int(12 * fs)) / fs
    u = np.sin(2 * np.pi * f_hz * t)
    zoh = simulate(damped, u, fs, outputs=["a_head"])["a_head"].to_numpy()
    foh = simulate(damped, u, fs, outputs=["a_head"], hold="foh")["a_head"].to_numpy()
    lag = np.degrees(np.angle(fitted_phasor(t[t > 8], zoh[t > 8], f_hz) / fitted_phasor(t[t > 8], foh[t > 8], f_hz)))
    assert lag == pytest.approx(-180.0 * f_hz / fs, abs=0.01)  # -4.5 degrees


# ---------------------------------------------------------------- exactness
def test_zoh_exact_for_piecewise_constant_input_thesis(thesis):
    fs = 1000.0
    u = np.zeros(400)
    u[:50], u[50:120], u[200:230] = 1.0, -0.5, 2.0
    df = simulate(thesis, u, fs)
    reference = step_superposition(to_statespace(thesis, "base"), u, fs)
    scale = np.abs(reference).max(axis=0)
    assert np.all(np.abs(df.to_numpy() - reference).max(axis=0) <= 1e-10 * scale)


def test_zoh_exact_one_dof_closed_form():
    m, k, c = 2.0, 800.0, 8.0  # ω = 20 rad/s, ζ = 0.1
    osc = LumpedModel({"m": m}, [("m", "ground", k)], [("m", "ground", c)])
    fs, a0 = 100.0, 1.5
    df = simulate(osc, np.full(300, a0), fs, outputs=["z_m", "a_m"])
    t = df.index.to_numpy()
    w, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    wd = w * np.sqrt(1 - zeta**2)
    envelope = np.exp(-zeta * w * t)
    z = -a0 / w**2 * (1 - envelope * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t)))
    np.testing.assert_allclose(df["z_m"], z, rtol=0, atol=1e-12 * a0 / w**2)
    # absolute acceleration a = z'' + a_base = -(k z + c z')/m
    zdot = -a0 / w**2 * envelope * (w**2 / wd) * np.sin(wd * t)
    np.testing.assert_allclose(df["a_m"], -(k * z + c * zdot) / m, rtol=0, atol=1e-11 * a0)


def ramp_reference(system, x0, u0, rate, t):
    """Exact response to u = u0 + rate·t from x0: expm of the system augmented by u and du/dt."""
    a, b, c, d = (np.asarray(m) for m in (system.A, system.B, system.C, system.D))
    n = a.shape[0]
    aug = np.zeros((n + 2, n + 2))
    aug[:n, :n], aug[:n, n] = a, b[:, 0]
    aug[n, n + 1] = 1.0
    x = scipy.linalg.expm(aug[None] * t[:, None, None]) @ np.concatenate([x0, [u0, rate]])
    return x[:, :n] @ c.T + (u0 + rate * t)[:, None] @ d.T


def test_zoh_exact_with_feed_through_force_excitation(damped):
    fs = 400.0
    u = np.zeros(300)
    u[10:60], u[60:100] = 50.0, -20.0  # N on each foot
    outputs = ["a_right_foot", "a_head", "x_left_foot"]  # a_right_foot has D = 1/m
    df = simulate(damped, u, fs, excitation="force", inputs=["F_feet"], outputs=outputs)
    reference = step_superposition(to_statespace(damped, "force", inputs=["F_feet"], outputs=outputs), u, fs)
    scale = np.abs(reference).max(axis=0)
    assert np.all(np.abs(df.to_numpy() - reference).max(axis=0) <= 1e-10 * scale)


@pytest.mark.parametrize("excitation", ["base", "force"])
@pytest.mark.parametrize("start", ["rest", "moving"])
def test_foh_exact_for_ramp_with_initial_state(damped, start, excitation):
    fs, n = 400.0, 300
    if excitation == "base":
        inputs, outputs = None, ["a_head", "z_lower_torso", "F_base"]
    else:
        inputs, outputs = ["F_feet"], ["a_head", "a_left_foot", "v_neck", "x_right_foot"]  # a_left_foot: D ≠ 0
    system = to_statespace(damped, excitation, inputs=inputs, outputs=outputs)
    t = np.arange(n) / fs
    if start == "rest":
        x0, u0 = np.zeros(system.nstates), 0.0
    else:
        x0 = np.random.default_rng(3).normal(size=system.nstates) * np.r_[np.full(15, 1e-4), np.full(15, 1e-2)]
        u0 = 0.7
    rate = 3.0  # m/s^3
    df = simulate(damped, u0 + rate * t, fs, excitation, inputs, outputs, hold="foh", x0=x0)
    reference = ramp_reference(system, x0, u0, rate, t)
    scale = np.abs(reference).max(axis=0)
    assert np.all(np.abs(df.to_numpy() - reference).max(axis=0) <= 1e-10 * scale)
    # the first sample is the initial state itself, not shifted by the FOH state transform
    np.testing.assert_allclose(df.iloc[0].to_numpy(), reference[0], rtol=1e-12, atol=1e-12 * scale.max())


@pytest.mark.parametrize("hold", ["zoh", "foh"])
def test_recursion_agrees_with_dlsim(thesis, hold):
    fs = 1000.0
    u = np.random.default_rng(1).normal(size=1500)
    u[0] = 0.0  # so that the FOH state ξ starts at 0 for dlsim too
    system = to_statespace(thesis, "base")
    ad, bd, cd, dd, _ = scipy.signal.cont2discrete((system.A, system.B, system.C, system.D), 1 / fs, method=hold)
    _, reference, _ = scipy.signal.dlsim((ad, bd, cd, dd, 1 / fs), u[:, None])
    df = simulate(thesis, u, fs, hold=hold)
    scale = np.abs(reference).max(axis=0)
    assert np.all(np.abs(df.to_numpy() - reference).max(axis=0) <= 1e-9 * scale)


def test_blocks_join_exactly(damped, monkeypatch):
    u = np.random.default_rng(2).normal(size=500)
    whole = simulate(damped, u, 400.0, outputs=["a_head", "F_base"])
    monkeypatch.setattr(simulate_module, "BLOCK_SAMPLES", 37)
    pieces = simulate(damped, u, 400.0, outputs=["a_head", "F_base"])
    np.testing.assert_allclose(
        pieces.to_numpy(), whole.to_numpy(), rtol=1e-12, atol=1e-12 * np.abs(whole.to_numpy()).max()
    )


def test_discretize_matches_cont2discrete(damped):
    system = to_statespace(damped, "base", outputs=["a_head"])
    for hold in ("zoh", "foh"):
        discrete, gamma2 = discretize(system, 487.5, hold)  # a rate with a '.' (reserved in system names)
        ad, bd, cd, dd, dt = scipy.signal.cont2discrete(
            (system.A, system.B, system.C, system.D), 1 / 487.5, method=hold
        )
        for mine, ref in zip((discrete.A, discrete.B, discrete.C, discrete.D), (ad, bd, cd, dd)):
            np.testing.assert_allclose(mine, ref, rtol=1e-12, atol=1e-14 * np.abs(ref).max())
        assert discrete.dt == dt and discrete.output_labels == ["a_head"]
        assert np.any(gamma2) == (hold == "foh")
    with pytest.raises(BiodynError, match="continuous-time"):
        discretize(discrete, 487.5)
    with pytest.raises(BiodynError):
        discretize(system, 487.5, "tustin")


# ---------------------------------------------------------------- limits worked by hand
def test_constant_platform_acceleration_zero_hz_limit(damped):
    a0, fs = 2.0, 400.0
    df = simulate(damped, np.full(int(20 * fs), a0), fs)
    last = df.iloc[-1]
    accelerations = last[[f"a_{d}" for d in damped.dofs]].to_numpy()
    np.testing.assert_allclose(accelerations, a0, rtol=1e-4)  # every mass follows the platform
    assert last["F_base"] == pytest.approx(damped.total_mass * a0, rel=1e-4)
    # static sag relative to the platform: K z = -M 1 a0
    static = np.linalg.solve(damped.K, -damped.masses * a0)
    np.testing.assert_allclose(last[[f"z_{d}" for d in damped.dofs]].to_numpy(), static, rtol=1e-4)


def test_constant_foot_force_static_deflection(thesis):
    fs, force = 1000.0, 100.0
    df = simulate(
        thesis, np.full(5000, force), fs, excitation="force", inputs=["F_feet"], outputs=[f"x_{d}" for d in thesis.dofs]
    )
    k15, k16 = thesis.element("K15").value, thesis.element("K16").value
    np.testing.assert_allclose(df.iloc[-1].to_numpy(), 2 * force / (k15 + k16), rtol=1e-6)
    assert df.attrs["units"]["x_head"] == "m" and df.attrs["inputs"] == ["F_feet"]


def test_free_vibration_from_initial_displacement():
    osc = LumpedModel({"m": 1.0}, [("m", "ground", 400.0)], [("m", "ground", 4.0)])  # ω = 20, ζ = 0.1
    df = simulate(osc, np.zeros(200), 100.0, x0={"z_m": 0.01}, outputs=["z_m"])
    t = df.index.to_numpy()
    wd = 20 * np.sqrt(1 - 0.01)
    expected = 0.01 * np.exp(-2 * t) * (np.cos(wd * t) + 2 / wd * np.sin(wd * t))
    np.testing.assert_allclose(df["z_m"], expected, rtol=0, atol=1e-14)


# ---------------------------------------------------------------- sample-rate rule
def test_minimum_sample_rate_is_twice_the_fastest_ringing_mode(thesis):
    """Without a band: the rate above which nothing is residualised, 2 |Im λ|/2π of the fastest pole."""
    assert minimum_sample_rate(thesis) == pytest.approx(2 * thesis.natural_frequencies().max(), rel=1e-3)
    assert minimum_sample_rate(standing_model()) == pytest.approx(387.8, abs=0.05)
    first_order = control.ss([[-1e4]], [[1.0]], [[1.0]], [[0.0]])
    assert minimum_sample_rate(first_order) == 0.0  # a real pole does not ring


def test_below_it_the_fast_mode_is_residualised_with_one_warning(thesis):
    with pytest.warns(ResidualisationWarning, match=r"499\.6 Hz") as caught:
        below = simulate(thesis, np.zeros(100), 999.0)
    assert len(caught) == 1 and below.attrs["residualised_hz"] == [pytest.approx(499.57, abs=0.01)]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # above the rate: nothing residualised, no warning
        above = simulate(thesis, np.zeros(100), 999.2, outputs=["a_head"])
    assert above.shape == (100, 1) and above.attrs["residualised_hz"] == []


# ---------------------------------------------------------------- signals, systems and options
def test_signal_object_gives_rate_start_time_and_units(damped):
    fs = 500.0
    samples = np.sin(2 * np.pi * 5 * np.arange(1000) / fs)
    signal = from_array(samples / 9.80665, fs, names=["a_z"], units=["g"], t0=2.0)
    df = simulate(damped, signal, outputs=["a_head"])
    assert df.index[0] == 2.0 and df.index[1] == pytest.approx(2.002) and df.attrs["fs"] == fs
    np.testing.assert_allclose(df["a_head"], simulate(damped, samples, fs, outputs=["a_head"])["a_head"], atol=1e-12)


def test_signal_column_selection_and_unit_check(damped):
    two = from_array(np.ones((10, 2)), 500.0, names=["a_x", "F"], units=["m/s^2", "N"])
    with pytest.raises(BiodynError, match="columns.*a_x.*F"):
        simulate(damped, two)
    assert simulate(damped, two, columns=["a_x"], outputs=["F_base"]).shape == (10, 1)
    with pytest.raises(BiodynError, match=r"'F'.*is in N, but input a_base is in m/s\^2"):
        simulate(damped, two, columns=["F"])
    with pytest.raises(BiodynError, match="column"):
        simulate(damped, two, columns=["a_y"])
    named = from_array(np.ones((10, 1)), 500.0, names=["F_feet"], units=["N"])
    assert simulate(damped, named, excitation="force", outputs=["x_head"]).attrs["inputs"] == ["F_feet"]
    with pytest.raises(BiodynError, match="differs from the signal's own rate"):
        simulate(damped, named, fs=1000.0, excitation="force")


def test_statespace_with_named_signals():
    sys = control.ss(
        [[0.0, 1.0], [-100.0, -2.0]],
        [[0.0], [1.0]],
        [[1.0, 0.0], [0.0, 1.0]],
        [[0.0], [0.0]],
        inputs=["u"],
        outputs=["pos", "v_mass"],
        states=["p", "q"],
        name="plant",
    )
    df = simulate(sys, np.ones(3000), 100.0, outputs=["pos", "v_mass"])
    assert df["pos"].iloc[-1] == pytest.approx(0.01, rel=1e-6)  # static gain 1/100
    assert df.attrs["units"] == {"pos": None, "v_mass": "m/s"} and df.attrs["system"] == "plant"
    with pytest.raises(BiodynError, match="continuous-time"):
        simulate(control.ss(0.5, 1.0, 1.0, 0.0, 0.1), np.ones(10), 10.0)
    with pytest.raises(BiodynError, match="outputs"):
        simulate(sys, np.ones(10), 100.0, outputs=["speed"])


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"hold": "cubic"}, "hold"),
        ({"outputs": ["a_nose"]}, "outputs"),
        ({"excitation": "wind"}, "excitation"),
        ({"excitation": "force"}, "inputs"),
        ({"excitation": "force", "inputs": ["F_tail"]}, "inputs"),
        ({"x0": [0.0, 1.0]}, "x0"),
        ({"x0": {"z_tail": 1.0}}, "x0"),
        ({"x0": {"z_head": "up"}}, "x0['z_head']"),
        ({"fs": None}, "fs"),
        ({"fs": -5.0}, "fs"),
        ({"columns": ["a"]}, "columns"),
    ],
)
def test_bad_arguments_raise_biodyn_error(damped, kwargs, field):
    options = {"fs": 500.0, **kwargs}
    with pytest.raises(BiodynError) as err:
        simulate(damped, np.zeros(20), **options)
    assert err.value.field == field


@pytest.mark.parametrize(
    "samples, fs",
    [(np.zeros((20, 2)), 500.0), (np.array([1.0]), 500.0), (np.array([0.0, np.nan, 1.0]), 500.0), ("abc", 500.0)],
)
def test_bad_samples_raise_biodyn_error(damped, samples, fs):
    with pytest.raises(BiodynError):
        simulate(damped, samples, fs)


def test_dataframe_layout(damped):
    df = simulate(damped, np.zeros(8), 400.0)
    assert isinstance(df, pd.DataFrame) and df.index.name == "time (s)"
    assert list(df.columns) == [f"a_{d}" for d in damped.dofs] + [f"z_{d}" for d in damped.dofs] + ["F_base"]
    assert df.attrs["units"]["F_base"] == "N" and df.attrs["units"]["z_head"] == "m" and df.attrs["hold"] == "zoh"
    np.testing.assert_allclose(df.index, np.arange(8) / 400.0)
    assert not df.to_numpy().any()  # at rest, no input: no motion
