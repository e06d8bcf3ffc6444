"""Batched eigenproblems and pole-residue responses against the one-model routes of dynamics.modal and biodynamic."""

import numpy as np
import pytest

from biodyn_ctrl import (
    BiodynError,
    LumpedModel,
    apparent_mass,
    damped_modes,
    natural_frequencies,
    standing_model,
    transmissibility,
)
from biodyn_ctrl.body.stacks.standing_stacks import checked_mirror_bases
from biodyn_ctrl.dynamics.modes.stacked_modes import group_poles, stacked_modes
from biodyn_ctrl.dynamics.modes.stacked_responses import (
    apparent_mass_response,
    response_peaks,
    transmissibility_response,
)


def _random_chains(count: int, seed: int = 0) -> list[LumpedModel]:
    """Chains of 4 masses on the ground with random springs and fairly heavy, non-proportional dampers."""
    rng = np.random.default_rng(seed)
    models = []
    for _ in range(count):
        masses = {f"m{i}": float(rng.uniform(0.5, 5)) for i in range(4)}
        links = [("m0", "ground"), ("m0", "m1"), ("m1", "m2"), ("m2", "m3"), ("m1", "m3")]
        springs = [(a, b, float(rng.uniform(1e3, 1e5))) for a, b in links]
        dampers = [(a, b, float(rng.uniform(1, 80))) for a, b in links]
        models.append(LumpedModel(masses, springs, dampers))
    return models


def _stack(models):
    return (np.array([np.diag(m.M) for m in models]), np.array([m.K for m in models]), np.array([m.C for m in models]))


def test_frequencies_and_damping_equal_the_one_model_routes():
    models = _random_chains(6)
    modes = stacked_modes(*_stack(models))
    natural, ratios, real = modes.damping()
    for row, model in enumerate(models):
        np.testing.assert_allclose(modes.natural_frequencies_hz[row], natural_frequencies(model), rtol=1e-12)
        reference = damped_modes(model)
        keep = np.array([kind == "oscillatory" for kind in reference.kinds])
        assert real[row] == (~keep).sum()
        count = keep.sum()
        np.testing.assert_allclose(ratios[row, :count], reference.damping_ratios[keep], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(natural[row, :count], reference.natural_frequencies_hz[keep], rtol=1e-12)
        assert np.all(np.isnan(ratios[row, count:]))


def test_responses_equal_apparent_mass_and_transmissibility():
    models = _random_chains(4, seed=1)
    modes = stacked_modes(*_stack(models))
    assert modes.blocks[0].ok.all()
    freqs = np.array([0.0, 0.7, 3.0, 11.0, 40.0, 150.0])
    mass = apparent_mass_response(modes)(2 * np.pi * freqs)
    head = transmissibility_response(modes, 3)(2 * np.pi * freqs)
    for row, model in enumerate(models):
        # relative to the value, or to the 0 Hz value where the response has fallen by 10^6 (cancellation)
        np.testing.assert_allclose(
            mass[row], apparent_mass(model, freqs).complex("F_base"), rtol=1e-9, atol=1e-12 * model.total_mass
        )
        np.testing.assert_allclose(
            head[row], transmissibility(model, freqs, to="m3").complex("a_m3"), rtol=1e-9, atol=1e-12
        )
    assert mass[:, 0] == pytest.approx([m.total_mass for m in models], rel=1e-12)  # 0 Hz: the total mass


def test_solve_route_gives_the_same_response():
    models = _random_chains(3, seed=2)
    modes = stacked_modes(*_stack(models))
    omega = 2 * np.pi * np.array([1.0, 9.0, 33.0])
    modal = apparent_mass_response(modes)(omega)
    modes.blocks[0].ok[:] = [True, False, False]  # as if two decompositions had failed their check
    mixed = apparent_mass_response(modes)
    assert mixed.fallback.tolist() == [1, 2]
    np.testing.assert_allclose(mixed(omega), modal, rtol=1e-10)


def test_peaks_of_the_standing_model_on_a_fine_grid():
    """The peak found by golden-section search is the maximum of apparent_mass on a fine grid around it."""
    model = standing_model()
    masses, K, C = _stack([model])
    sym, anti = checked_mirror_bases(model.dofs)
    modes = stacked_modes(masses, K, C, blocks=[sym, anti], vectors=[True, False])
    np.testing.assert_allclose(modes.natural_frequencies_hz[0], natural_frequencies(model), rtol=1e-12)
    peak, f_peak = response_peaks(apparent_mass_response(modes), (0.5, 80.0))
    grid = np.linspace(f_peak[0] * (1 - 1e-3), f_peak[0] * (1 + 1e-3), 4001)
    amplitude = apparent_mass(model, grid).amplitude("F_base")
    assert peak[0] == pytest.approx(amplitude.max(), rel=1e-9)
    assert f_peak[0] == pytest.approx(grid[amplitude.argmax()], abs=2 * (grid[1] - grid[0]))
    coarse = apparent_mass(model, np.linspace(0.5, 80, 2000)).amplitude("F_base")
    assert peak[0] >= coarse.max()  # nothing larger anywhere in the band


def test_peak_at_a_band_edge_and_group_poles():
    # an over-damped oscillator: |T| falls from 1 at 0 Hz, so the largest value in the band is at its low edge
    modes = stacked_modes(np.array([[1.0]]), np.array([[[100.0]]]), np.array([[[50.0]]]))
    assert modes.damping()[2][0] == 2  # two real poles
    peak, f = response_peaks(transmissibility_response(modes, 0), (0.01, 10.0))
    assert f[0] == pytest.approx(0.01)
    assert peak[0] == pytest.approx(
        abs(
            transmissibility(
                LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 50.0)]), [0.01], to="m"
            ).complex("a_m")[0]
        )
    )
    natural, ratio, real = group_poles(np.array([[-2 + 0j, -3 + 0j]]), 1)
    assert np.isnan(ratio[0, 0]) and real[0] == 2


def test_bad_stacks_and_blocks_are_refused():
    m, K, C = _stack(_random_chains(2))
    with pytest.raises(BiodynError, match="masses must be"):
        stacked_modes(m[:, :3], K, C)
    with pytest.raises(BiodynError, match="positive"):
        stacked_modes(-m, K, C)
    half = np.eye(4)[:, :2], np.eye(4)[:, 2:]
    with pytest.raises(BiodynError, match="couple the blocks"):
        stacked_modes(m, K, C, blocks=half)
    with pytest.raises(BiodynError, match="span all 4"):
        stacked_modes(m, K, C, blocks=[np.eye(4)[:, :3]])
    modes = stacked_modes(m, K, C)
    with pytest.raises(BiodynError, match="band_hz"):
        response_peaks(apparent_mass_response(modes), (10.0, 1.0))
