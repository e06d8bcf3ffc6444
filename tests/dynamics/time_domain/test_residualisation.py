"""Any sample rate: modes ringing above fs/2 residualised, the steady state that of the frequency response."""

import warnings

import control
import numpy as np
import pytest
import scipy.linalg

from biodyn_ctrl import BiodynError
from biodyn_ctrl.body.standing import standing_model, thesis_model
from biodyn_ctrl.dynamics.frequency_domain.responses import statespace_response
from biodyn_ctrl.dynamics.time_domain.residualisation import (
    RESIDUAL_RTOL,
    ResidualisationWarning,
    minimum_sample_rate,
    residualise,
)
from biodyn_ctrl.dynamics.time_domain.simulation import plan_simulation, simulate
from biodyn_ctrl.dynamics.time_domain.streaming import simulate_blocks
from biodyn_ctrl.studies.calibration import calibrated_model


def stiff_model():
    """The standing body stiffened to E = 10.4 MPa with modal damping ζ = 0.474 (the calibration this package
    shipped before the physical-dashpot one): feet modes at 274 Hz (ringing at 241 Hz) and a 601.1 Hz mode,
    fast and well damped, the case the residualisation tests below need (the calibrated bodies now ring
    below 16 Hz and are overdamped above, so at 500 Hz nothing of theirs is residualised)."""
    return standing_model(elastic_modulus=1.0411282e7, damping="modal", damping_ratio=0.47440867)


#: Bodies the 500 Hz test runs on: both calibrated ones (nothing rings above 16 Hz), a stiffened body
#: (:func:`stiff_model`, fastest mode 601 Hz), the thesis's (a 499.6 Hz mode, ζ = 0.009,
#: residualised) and the preset (fastest 193.9 Hz: nothing residualised at 500 Hz).
BUILDERS = {
    "stiff": stiff_model,
    "calibrated": calibrated_model,
    "seated": lambda: calibrated_model(posture="seated"),
    "thesis": thesis_model,
    "standing": standing_model,
}
#: excitation -> (inputs, outputs, drive amplitude in the input's unit)
CHANNELS = {"base": (None, ["a_head", "F_base"], 1.0), "force": (["F_feet"], ["a_head", "x_head"], 100.0)}
DRIVE_HZ = np.array([0.5, 1.3, 2.9, 5.1, 7.7, 11.3, 17.9, 26.3, 38.9, 52.7, 66.1, 80.0])
OFFSET = 0.3  # a constant part of the drive, in units of the amplitude: the 0 Hz response
IMAGES = 200  # images each side in the sums of held_response, at least; more for systems with faster poles


@pytest.fixture(scope="module")
def bodies():
    return {name: build() for name, build in BUILDERS.items()}


def _response(system, freqs_hz):
    """``H(j2πf)`` (frequencies × outputs × inputs); ``|f|`` asked, ``f < 0`` conjugated."""
    freqs_hz = np.asarray(freqs_hz, dtype=float)
    flat = np.abs(freqs_hz).ravel()
    parts = [statespace_response(system, flat[i : i + 19000]).response for i in range(0, flat.size, 19000)]
    h = np.concatenate(parts).reshape(freqs_hz.shape + parts[0].shape[1:])
    return np.where((freqs_hz < 0)[..., None, None], h.conj(), h)


def held_response(full, simulated, f, fs, hold):
    """The sampled steady state of a held sine, per unit: the hold theory applied to frequency responses.

    A sine sampled at ``fs`` and held (ZOH: staircase, ``Z(ν) = sinc(ν/fs) e^{-jπν/fs}``; FOH: linear,
    ``sinc²(ν/fs)``) has spectral lines at ``f + m fs``; the system passes each and the output samples
    fold them back onto ``f``. The term ``m = 0`` is the full model's ``H(j2πf)`` (what the simulation
    should reproduce); the images ``m ≠ 0`` pass through the system the samples are computed on (the
    residualised one), and so does the direct term ``D`` of the latter, which is sampled as it is
    (``Σ_m`` of each hold is 1 there): the samples differ from this by ``(H_sim − H)(j2πf)`` times the
    hold's weight at ``f``, the residualisation's change alone.
    The ZOH images fall as ``1/m²``: the sum beyond :data:`IMAGES` is added from the first Markov
    parameter, ``H − D ≈ CB/(jν)`` (good once m·fs is far above every pole: the images run to 20 times
    the fastest, which for the calibrated bodies' real poles at 51 kHz is 2000 images at 500 Hz), and ``Σ_m 1/(f + m fs)² = (π/fs)²/sin²(πf/fs)``.
    """
    fastest = np.abs(np.linalg.eigvals(np.asarray(full.A))).max() / (2 * np.pi)  # Hz
    images = max(IMAGES, int(np.ceil(20.0 * fastest / fs)))  # the tail starts 20x above the fastest pole
    m = np.concatenate([np.arange(-images, 0), np.arange(1, images + 1)])
    nu = f[:, None] + m[None, :] * fs
    d = np.asarray(simulated.D)

    def weight(x):
        return np.sinc(x) ** 2 if hold == "foh" else np.sinc(x) * np.exp(-1j * np.pi * x)

    centre = (_response(full, f) - d) * weight(f / fs)[:, None, None] + d
    images = ((_response(simulated, nu) - d) * weight(nu / fs)[..., None, None]).sum(axis=1)
    if hold == "zoh":
        markov = np.asarray(simulated.C) @ np.asarray(simulated.B)
        inside = (1.0 / nu**2).sum(axis=1) + 1.0 / f**2
        tail = (np.pi / fs) ** 2 / np.sin(np.pi * f / fs) ** 2 - inside
        images += -markov[None] * ((1 - np.exp(-2j * np.pi * f / fs)) * fs / (4 * np.pi**2) * tail)[:, None, None]
    return centre + images


def fitted(t, y, freqs, poles=()):
    """Constant and phasors ``g`` (``y = … + Σ Re(g e^{jωt})·…``, i.e. ``Im(g e^{jωt})`` for a sine) by least
    squares, with a decaying term per discrete pole ``μ`` still alive (the transient left after discarding)."""
    n = np.arange(t.size)
    columns = [np.ones_like(t)]
    for f in freqs:
        columns += [np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t)]
    for mu in poles:
        columns += [(mu**n).real, (mu**n).imag]
    coef, *_ = np.linalg.lstsq(np.column_stack(columns), y, rcond=None)
    return coef[0], coef[1 : 1 + 2 * len(freqs) : 2] + 1j * coef[2 : 2 + 2 * len(freqs) : 2]


def _drive(fs, duration, amplitude, seed=1):
    t = np.arange(int(duration * fs)) / fs
    phases = np.random.default_rng(seed).uniform(0, 2 * np.pi, DRIVE_HZ.size)
    u = amplitude * (OFFSET + np.sin(2 * np.pi * DRIVE_HZ[None, :] * t[:, None] + phases).sum(axis=1))
    return t, u, phases


def _steady(plan, t, y, start):
    """The fit on the samples from ``start`` on, with the transient of the poles not yet decayed."""
    mu = np.linalg.eigvals(plan.discrete[0])
    alive = mu[(np.abs(mu) ** start > 1e-12) & (mu.imag >= 0)]
    return fitted(t[start:] - t[start], y[start:], DRIVE_HZ, alive), np.exp(2j * np.pi * DRIVE_HZ * t[start])


# ---------------------------------------------------------------- 500 Hz: the steady state is H(jω)
@pytest.mark.parametrize("hold", ["zoh", "foh"])
@pytest.mark.parametrize("excitation", list(CHANNELS))
@pytest.mark.parametrize("body", list(BUILDERS))
def test_steady_state_at_500_hz_equals_the_frequency_response(bodies, body, excitation, hold):
    """A sum of sines in 0.5-80 Hz and a constant, sampled at 500 Hz: after the transient, each output's
    amplitude and phase at each drive frequency are those of statespace_response of the full model (with
    the hold's own, exactly known, effect), and its mean is the 0 Hz response.

    Residualising the modes that ring above 250 Hz changes these channels by at most 1e-9 of their
    largest response in 0-195 Hz (asserted): the tolerance -- 1e-6 in amplitude (of the value, or of 1e-3
    of the channel's largest one) and 1e-4 degrees -- is that of the image sums and the fit, far above it
    and far below any effect of a dynamic mode."""
    fs, model = 500.0, bodies[body]
    inputs, outputs, amplitude = CHANNELS[excitation]
    t, u, phases = _drive(fs, 40.0, amplitude)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        plan = plan_simulation(model, u, fs, excitation, inputs, outputs, hold)
        y = simulate(model, u, fs, excitation, inputs, outputs, hold)
    full = model.to_statespace(excitation, inputs=inputs, outputs=outputs)
    poles = np.linalg.eigvals(full.A)  # independently: the modes whose damped frequency is at or above fs/2
    ringing = poles[(poles.imag > 0) & (poles.imag / (2 * np.pi) >= fs / 2)]
    residualised = plan.residual is not None
    assert residualised == (ringing.size > 0)
    assert len([w for w in caught if issubclass(w.category, ResidualisationWarning)]) == (2 if residualised else 0)
    if residualised:
        assert plan.residual.error < 1e-9
        assert np.sort(plan.residual.natural_hz) == pytest.approx(np.sort(np.abs(ringing)) / (2 * np.pi), rel=1e-6)
    expected = held_response(full, plan.residual.system if residualised else full, DRIVE_HZ, fs, hold)[:, :, 0]
    static = statespace_response(full, [0.0]).response[0, :, 0]
    for j, name in enumerate(outputs):
        (mean, got), rotate = _steady(plan, t, y[name].to_numpy(), start=int(20.0 * fs))
        want = amplitude * expected[:, j] * np.exp(1j * phases) * rotate
        scale = np.abs(want).max()  # the channel's largest response: values far below it are round-off
        assert np.all(np.abs(np.abs(got) - np.abs(want)) <= 1e-6 * np.maximum(np.abs(want), 1e-3 * scale)), name
        seen = np.abs(want) > 1e-3 * scale
        assert np.degrees(np.abs(np.angle(got[seen] / want[seen]))).max() < 1e-4, name
        assert abs(mean - OFFSET * amplitude * static[j].real) <= 1e-9 * max(scale, abs(OFFSET * amplitude * static[j]))


# ---------------------------------------------------------------- where residualisation matters
def _fast_change(full, fs, f_hz):
    """``E(jω) = H_fast(jω) − H_fast(0)`` from the eigen-decomposition of the full system, and the bound
    ``Σ |R_k|/ω_k · r/(1 − r)``, ``r = ω/ω_k``, over the poles ringing at or above fs/2 (theory.md)."""
    a, b, c = (np.asarray(m) for m in (full.A, full.B, full.C))
    lam, v = scipy.linalg.eig(a)
    w = np.linalg.inv(v)
    fast = np.abs(lam.imag) >= np.pi * fs
    s = 2j * np.pi * np.asarray(f_hz)[:, None, None]
    change, bound = 0.0, 0.0
    for k in np.flatnonzero(fast):
        residue = np.outer(c @ v[:, k], w[k] @ b)
        change = change + residue[None] * s / (lam[k] * (s - lam[k]))
        r = np.abs(s) / abs(lam[k])
        bound = bound + np.abs(residue)[None] / abs(lam[k]) * r / (1 - r)
    return np.real_if_close(change), bound


def test_the_change_at_300_hz_is_the_fast_modes_and_stays_within_its_bound(bodies):
    """At 300 Hz the stiffened body's feet modes (274 Hz, ringing at 241 Hz, ζ = 0.47) go too: the
    simulated steady state moves from H(jω) by exactly −E(jω) of the fast modes (computed here from the
    eigenvectors, independently), E is within its bound, and the reported change is its largest value."""
    fs, model = 300.0, bodies["stiff"]
    outputs = ["a_head", "F_base"]
    t, u, phases = _drive(fs, 40.0, 1.0, seed=2)
    with pytest.warns(ResidualisationWarning, match=r"3 modes .*natural frequencies 274, 274, 601\.1 Hz"):
        plan = plan_simulation(model, u, fs, outputs=outputs, hold="foh")
    with pytest.warns(ResidualisationWarning):
        y = simulate(model, u, fs, outputs=outputs, hold="foh")
    full = model.to_statespace("base", outputs=outputs)
    expected = held_response(full, plan.residual.system, DRIVE_HZ, fs, "foh")[:, :, 0]
    change, bound = _fast_change(full, fs, DRIVE_HZ)
    weight = np.sinc(DRIVE_HZ / fs) ** 2
    band = np.linspace(0.0, plan.residual.band_hz, 2001)
    band_change, band_bound = _fast_change(full, fs, band)
    peak = np.abs(statespace_response(full, band).response).max(axis=0)[:, 0]
    for j, name in enumerate(outputs):
        (mean, got), rotate = _steady(plan, t, y[name].to_numpy(), start=int(20.0 * fs))
        want = (expected[:, j] - change[:, j, 0] * weight) * np.exp(1j * phases) * rotate  # H_sim = H - E
        assert np.abs(got - want).max() <= 1e-6 * np.abs(want).max(), name
        reported = plan.residual.errors[name]
        assert reported == pytest.approx(np.abs(band_change[:, j, 0]).max() / peak[j], rel=1e-3), name
        assert np.all(np.abs(band_change[:, j, 0]) <= band_bound[:, j, 0] + 1e-12 * peak[j]), name
    # F_base feels the feet: 2 % of its value at 80 Hz, 0.4 % of its peak over 0-117 Hz; a_head hardly
    assert abs(change[-1, 1, 0]) / np.abs(statespace_response(full, [80.0]).complex("F_base"))[0] > 0.01
    assert 1e-3 < plan.residual.errors["F_base"] < RESIDUAL_RTOL and plan.residual.errors["a_head"] < 1e-9
    assert plan.residual.worst == ("F_base", pytest.approx(plan.residual.band_hz))


@pytest.mark.parametrize("body", list(BUILDERS))
def test_the_static_response_is_exact_at_any_accepted_rate(bodies, body):
    """At 100 Hz most modes are residualised (all but the calibrated bodies'), yet a body started in its static equilibrium under a
    constant platform acceleration stays there -- F_base = total mass x a0, a_head = a0 from the first
    sample on -- and one under a constant foot force keeps its static deflection: the fast modes' static
    part is in the direct term, the kept modes' in the projected initial state."""
    model, fs, a0, force = bodies[body], 100.0, 1.5, 100.0
    z_static = np.linalg.solve(model.K, -model.M @ np.ones(model.n) * a0)  # relative to the platform
    x_static = np.linalg.solve(model.K, model.force_vector("F_feet") * force)
    resting = {f"z_{dof}": z_static[i] for i, dof in enumerate(model.dofs)}
    pushed = {f"x_{dof}": x_static[i] for i, dof in enumerate(model.dofs)}
    poles = np.linalg.eigvals(model.to_statespace("base").A)
    ringing = int(np.count_nonzero(poles.imag / (2 * np.pi) >= fs / 2))  # modes ringing at or above fs/2
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        base = simulate(model, np.full(500, a0), fs, outputs=["a_head", "F_base"], band_hz=10.0, x0=resting)
        held = simulate(model, np.full(500, force), fs, "force", ["F_feet"], ["x_head"], band_hz=10.0, x0=pushed)
    assert len(base.attrs.get("residualised_hz", [])) == ringing
    assert len([w for w in caught if issubclass(w.category, ResidualisationWarning)]) == (2 if ringing else 0)
    assert ringing >= 3 or body in ("calibrated", "seated")  # the calibrated bodies ring below 16 Hz
    np.testing.assert_allclose(base["F_base"], model.masses.sum() * a0, rtol=1e-9)
    np.testing.assert_allclose(base["a_head"], a0, rtol=1e-9)
    np.testing.assert_allclose(held["x_head"], x_static[model.index("head")], rtol=1e-9)


def test_a_free_vibration_keeps_the_kept_modes_exactly(bodies):
    """From an initial displacement the kept modes evolve exactly; the residualised 601 Hz mode (decay
    e^-1790 t) is gone after 10 samples, after which the samples are the full system's C e^{At} x0."""
    model, fs = bodies["stiff"], 500.0
    full = model.to_statespace("base", outputs=["a_head", "z_head"])
    with pytest.warns(ResidualisationWarning):
        free = simulate(model, np.zeros(200), fs, outputs=["a_head", "z_head"], x0={"z_head": 1e-3})
    x0 = np.zeros(full.nstates)
    x0[full.state_labels.index("z_head")] = 1e-3
    t = free.index.to_numpy()[10:]
    exact = np.array([np.asarray(full.C) @ scipy.linalg.expm(np.asarray(full.A) * ti) @ x0 for ti in t])
    scale = np.abs(exact).max(axis=0)
    assert np.all(np.abs(free.to_numpy()[10:] - exact).max(axis=0) <= 1e-9 * scale)


def test_streaming_gives_one_pass_and_warns_once(bodies):
    model, fs = bodies["stiff"], 500.0
    u = np.sin(2 * np.pi * 7.0 * np.arange(5000) / fs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        frames = list(simulate_blocks(model, u, fs, outputs=["a_head", "F_base"], block_size=777))
        whole = simulate(model, u, fs, outputs=["a_head", "F_base"])
    assert len(caught) == 2 and all(issubclass(w.category, ResidualisationWarning) for w in caught)
    assert len(frames) == 7 and frames[0].attrs["residualised_hz"] == whole.attrs["residualised_hz"]
    np.testing.assert_array_equal(np.vstack([f.to_numpy() for f in frames]), whole.to_numpy())


# ---------------------------------------------------------------- the rate rule and bad input
def test_minimum_sample_rate_with_a_band_is_where_refusal_starts(bodies):
    model = bodies["stiff"]
    exact = minimum_sample_rate(model)  # nothing residualised above: twice 601.1 Hz x sqrt(1 - 0.474^2)
    assert exact == pytest.approx(2 * 601.12 * np.sqrt(1 - 0.4739**2), rel=1e-3)
    needed = minimum_sample_rate(model, band_hz=80.0)  # the feet modes ring at 241 Hz and move the feet
    assert 160.0 < needed < exact and needed == pytest.approx(482.3, abs=0.1)
    u = np.zeros(64)
    with pytest.warns(ResidualisationWarning):
        simulate(model, u, needed + 0.5, band_hz=80.0)
    with pytest.raises(BiodynError, match=r"changes a_(left|right)_foot .* above 482\.3 Hz") as refused:
        simulate(model, u, needed - 0.5, band_hz=80.0)
    assert refused.value.field == "fs"
    # a_head and F_base alone do not need the feet modes: 80 Hz of content is accepted at 160 Hz
    assert minimum_sample_rate(model, 80.0, outputs=["a_head", "F_base"]) == pytest.approx(160.0)
    assert minimum_sample_rate(bodies["thesis"], band_hz=80.0) == pytest.approx(160.0)


def test_a_rate_too_low_is_refused_before_any_work(bodies):
    def never():
        raise AssertionError("the record was read before the rate was checked")
        yield

    with pytest.raises(BiodynError, match=r"fs = 25.0: sample rate too low .* fs/2 = 12.5 Hz") as refused:
        simulate_blocks(bodies["stiff"], never(), 25.0)
    assert "resample above 83.72 Hz" in str(refused.value) and "band_hz" in str(refused.value)


@pytest.mark.parametrize(
    "band, message", [(300.0, "above fs/2 = 250 Hz"), (-1.0, "positive"), (0.0, "positive"), ("fast", "number")]
)
def test_bad_band_is_refused(bodies, band, message):
    with pytest.raises(BiodynError, match=message) as refused:
        simulate(bodies["standing"], np.zeros(10), 500.0, band_hz=band)
    assert refused.value.field == "band_hz"


def test_two_mode_system_by_hand():
    """10 Hz and 1 kHz second-order low-passes in parallel, at 200 Hz: the 1 kHz one becomes its static
    gain 1, so the change is |T_fast(jω) − 1| = |ω² − 2jζω_k ω| / |ω_k² − ω² + 2jζω_k ω|, largest at the
    band's top; over the peak of |H| in the band (near 10 Hz, about 1/(2·0.1) + 1)."""
    wn, wf, zs, zf = 2 * np.pi * 10, 2 * np.pi * 1e3, 0.1, 0.05
    slow = control.tf([wn**2], [1, 2 * zs * wn, wn**2])
    fast = control.tf([wf**2], [1, 2 * zf * wf, wf**2])
    both = control.ss(control.parallel(slow, fast), inputs="u", outputs="y")
    done = residualise(both, 200.0, 50.0)
    w = 2 * np.pi * 50.0
    change = abs((-(w**2) + 2j * zf * wf * w) / (wf**2 - w**2 + 2j * zf * wf * w))
    grid = np.linspace(0, 50, 19001)
    peak = np.abs(statespace_response(both, grid).complex("y")).max()
    # the peak from the package's grid (1025 points and more at light poles) is within 1e-3 of the fine one
    assert done.errors["y"] == pytest.approx(change / peak, rel=1e-3) and done.worst == ("y", 50.0)
    assert float(done.system.dcgain()) == pytest.approx(2.0, rel=1e-13)
    assert residualise(both, 2500.0, 100.0) is None  # 1 kHz rings below 1250 Hz: kept
