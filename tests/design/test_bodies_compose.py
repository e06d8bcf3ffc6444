"""Everything that takes a model takes the seated body and both calibrated bodies.

State space, Bode, fit, simulate, the exposure of a simulated head record, mounting on a seat,
the SEAT value, active isolation, reduction, the sagittal model and mode plots: each checked
against something that could be false (a static limit, a second route, a known number).
"""

from __future__ import annotations

import warnings

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl.body.posture import node_positions, seated_positions

matplotlib.use("Agg")

BODIES = {
    "seated": lambda: bd.seated_model(damping="group", damping_ratio=0.3),
    "calibrated standing": lambda: bd.calibrated_model(),
    "calibrated seated": lambda: bd.calibrated_model(posture="seated"),
}


@pytest.fixture(scope="module", params=list(BODIES))
def body(request):
    return BODIES[request.param]()


@pytest.fixture(scope="module")
def block():
    return bd.seat(60e3, 600.0, 3.0, suspension=(15.0, 12e3, 800.0))


def test_state_space_and_bode(body, tmp_path):
    system = bd.to_statespace(body, "base")
    assert system.input_labels == ["a_base"] and system.nstates == 2 * body.n
    assert system.dcgain()[system.output_labels.index("F_base"), 0] == pytest.approx(body.total_mass, rel=1e-9)
    force = bd.to_statespace(body, "force", inputs=["F_feet"], outputs=["a_head"])
    assert force.input_labels == ["F_feet"]
    fig = bd.bode(body, inputs="a_base", outputs="a_head", freqs_hz=(0.5, 40.0), path=tmp_path / "bode.png")
    assert (tmp_path / "bode.png").stat().st_size > 0
    plt.close(fig)


def test_fit_recovers_a_stiffness_factor(body):
    """bd.fit of the body's own transmissibility through bd.scaled_model: the factor 1 comes back."""
    f = np.geomspace(0.5, 20.0, 30)
    measured = bd.transmissibility(body, f).complex("a_head")

    def build(springs):
        return bd.scaled_model(body, springs=springs)

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = bd.fit(build, f, measured, {"springs": (0.6, 0.1, 10.0)}, quantity="transmissibility")
    assert result.parameters["springs"] == pytest.approx(1.0, rel=1e-6)


def test_simulate_and_the_exposure_of_the_head(body):
    """A 4 Hz seat sinusoid: the steady head amplitude is |T(4 Hz)|, and its Wk-weighted r.m.s. is what
    the transmissibility and the weighting give (the exposure of a simulated record)."""
    fs, f = 1000.0, 4.0
    t = np.arange(int(8 * fs)) / fs
    head = bd.simulate(body, np.sin(2 * np.pi * f * t), fs=fs, outputs=["a_head"])["a_head"].to_numpy()
    steady = head[int(4 * fs) :]
    gain = abs(bd.transmissibility(body, [f]).complex("a_head")[0])
    assert 0.5 * (steady.max() - steady.min()) == pytest.approx(gain, rel=0.01)
    metrics = bd.evaluate(steady, fs, "Wk")
    wk = abs(bd.weighting("Wk")(2j * np.pi * f))
    assert metrics.a_w == pytest.approx(gain * wk / np.sqrt(2.0), rel=0.02)


def test_mounted_on_a_seat_and_rated(body, block):
    mounted = bd.mount(body, block)
    assert mounted.input_labels == ["a_floor"]
    assert mounted.dcgain()[mounted.output_labels.index("F_floor"), 0] == pytest.approx(
        body.total_mass + 18.0, rel=1e-9
    )
    rated = bd.seat_value(mounted, psd=bd.flat_psd(1.0))
    rigid = bd.seat_value(bd.mount(body, bd.seat(1e9, 1e4, 1e-3)), psd=bd.flat_psd(1.0))
    assert rigid.percent == pytest.approx(100.0, abs=0.5)  # a rigid seat passes the floor unchanged
    assert 0.0 < rated.percent < 100.0  # this suspension isolates the Wk band


def test_active_isolation(body):
    support = bd.isolator(20.0, 8e3, 300.0, actuator=bd.actuator())
    design = bd.active_isolation(body, support, "lqr")
    assert np.all(np.linalg.eigvals(design.closed_loop.A).real < 0)
    head = design.comparison["a_head a_w (m/s^2)"]
    assert list(head.index) == ["passive", "skyhook", "lqr"]
    assert 0.0 < head["lqr"] < head["passive"]  # the controller improves on the passive isolator it drives


def test_reduce_and_sagittal(body):
    system = bd.to_statespace(body, "base", outputs=["a_head", "F_base"])
    f = np.array([1.0, 4.0, 8.0])
    exact = bd.reduce(system)  # the modes symmetric platform motion excites: an exact, smaller model
    assert exact.nstates < system.nstates and exact.output_labels == system.output_labels
    np.testing.assert_allclose(exact(2j * np.pi * f), system(2j * np.pi * f), rtol=1e-6)
    small = bd.reduce(system, 10, "balanced")
    np.testing.assert_allclose(small(2j * np.pi * f), system(2j * np.pi * f), rtol=0.01)
    side = bd.sagittal_model(body)
    np.testing.assert_allclose(
        bd.transmissibility(side, f).complex("a_head"), bd.transmissibility(body, f).complex("a_head"), rtol=1e-9
    )
    assert side.n == 10


def test_mode_plots_know_where_the_masses_sit(body, tmp_path):
    fig = bd.plot_modes(body, modes=[1, 2], path=tmp_path / "modes.png")
    assert (tmp_path / "modes.png").stat().st_size > 0
    plt.close(fig)
    positions = node_positions(body)
    if body.metadata["posture"] == "seated":
        assert positions == seated_positions(body.subject)
        assert positions["head"][1] < body.subject.L(1) - 0.2  # sitting: the head well below standing height
    else:
        assert positions["head"][1] == pytest.approx(body.subject.L(1) - body.subject.L(6) / 2)
