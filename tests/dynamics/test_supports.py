"""Several supports under base excitation: the force at each, and a footrest driven on its own (a_footrest).

Checked against the one-platform body (both inputs equal) and against an independent batched
solve in absolute coordinates, ``(K − ω²M + jωC) x = (k_s + jωc_s) x_seat + (k_f + jωc_f) x_footrest``.
"""

from __future__ import annotations

import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.body.seated import seated_model
from biodyn_ctrl.dynamics.systems import support_names, support_vectors

F = np.array([0.8, 2.5, 4.5, 9.0, 30.0])


@pytest.fixture(scope="module")
def separate():
    return seated_model(footrest="separate", damping="group", damping_ratio=0.3)


@pytest.fixture(scope="module")
def together():
    return seated_model(damping="group", damping_ratio=0.3)


def _absolute(model, freqs):
    """Accelerations and support forces per unit a_seat and a_footrest by a direct solve in absolute coordinates."""
    omega = 2 * np.pi * freqs
    k_f, c_f = support_vectors(model, "footrest")
    k_s, c_s = support_vectors(model, "seat")
    w = omega[:, None, None]
    pencil = model.K[None] - w**2 * model.M[None] + 1j * w * model.C[None]
    drive = np.stack([k_s[None] + 1j * omega[:, None] * c_s[None], k_f[None] + 1j * omega[:, None] * c_f[None]], -1)
    x = np.linalg.solve(pencil, drive)  # (nf, n, 2): per unit displacement of each support = per unit acceleration
    out = {"a_head": x[:, model.index("head"), :]}
    for name, (k, c), own in (("F_seat", (k_s, c_s), 0), ("F_footrest", (k_f, c_f), 1)):
        delta = np.zeros(2)
        delta[own] = 1.0
        impedance = k[None, :, None] + 1j * omega[:, None, None] * c[None, :, None]
        out[name] = (impedance * (delta[None, None, :] - x)).sum(axis=1) / (-(omega[:, None] ** 2))
    return out


def test_the_separate_footrest_agrees_with_an_independent_solve(separate):
    system = bd.to_statespace(separate, "base")
    assert system.input_labels == ["a_base", "a_footrest"]
    assert system.state_labels[-2:] == ["w_footrest", "wdot_footrest"]
    h = system(2j * np.pi * F)
    for name, expected in _absolute(separate, F).items():
        np.testing.assert_allclose(h[system.output_labels.index(name)].T, expected, rtol=1e-8, err_msg=name)
    np.testing.assert_allclose(  # F_base is the force through the elements that move with a_base: the seat's
        h[system.output_labels.index("F_base")], h[system.output_labels.index("F_seat")], rtol=1e-9
    )


def test_equal_inputs_give_the_one_platform_body(separate, together):
    apart, one = bd.to_statespace(separate, "base"), bd.to_statespace(together, "base")
    s = 2j * np.pi * F
    h_apart, h_one = apart(s), one(s)
    for name in one.output_labels:
        summed = h_apart[apart.output_labels.index(name)].sum(axis=0)
        if name == "F_base":  # the footrest's force is F_footrest there
            summed = summed + h_apart[apart.output_labels.index("F_footrest")].sum(axis=0)
        np.testing.assert_allclose(summed, h_one[one.output_labels.index(name), 0], rtol=1e-9, atol=1e-14, err_msg=name)


def test_support_forces_add_up_to_the_platform_force(together):
    system = bd.to_statespace(together, "base", outputs=["F_base", "F_seat", "F_footrest"])
    h = system(2j * np.pi * np.geomspace(0.5, 80.0, 25))[:, 0, :]
    np.testing.assert_allclose(h[1] + h[2], h[0], rtol=1e-10)
    np.testing.assert_allclose(bd.apparent_mass(together, [0.0]).amplitude("F_base"), together.total_mass, rtol=1e-12)


def test_the_double_pole_at_zero_shows_in_the_forces_only(separate):
    """A constant difference of the two accelerations moves the supports apart: F grows as 1/ω², while the
    head follows a footrest that moves alone by a constant share, the statics' x = K⁻¹ k_f w."""
    system = bd.to_statespace(separate, "base", outputs=["a_head", "F_footrest"])
    low = system(2j * np.pi * np.array([1e-3, 2e-3]))
    assert np.abs(low[1, 1, 0] / low[1, 1, 1]) == pytest.approx(4.0, rel=1e-3)  # F_footrest / a_footrest ∝ 1/ω²
    share = np.linalg.solve(separate.K, support_vectors(separate, "footrest")[0])[separate.index("head")]
    assert 0.0 < share < 0.1
    np.testing.assert_allclose(low[0, 1, :].real, share, rtol=1e-4)  # (f/f1)² from the static limit


def test_supports_survive_model_files_and_the_sagittal_merge(separate, tmp_path):
    back = bd.LumpedModel.from_file(separate.to_file(tmp_path / "seated.yaml"))
    assert support_names(back) == (["seat", "footrest"], ["footrest"])
    np.testing.assert_allclose(
        bd.to_statespace(back, "base")(2j * np.pi * F), bd.to_statespace(separate, "base")(2j * np.pi * F), rtol=1e-12
    )
    side = bd.sagittal_model(separate)
    k, _ = support_vectors(side, "seat")
    full, _ = support_vectors(separate, "seat")
    assert k.sum() == pytest.approx(full.sum(), rel=1e-12)  # K18 + K19 merged into one element to the seat


def test_a_footrest_input_asked_of_a_body_without_one_is_refused(together):
    for model, words in (
        (together, "moves with the platform"),
        (seated_model(footrest="none"), "has no footrest"),
        (bd.standing_model(), "has no footrest"),
    ):
        with pytest.raises(BiodynError, match=words) as info:
            bd.to_statespace(model, "base", inputs=["a_base", "a_footrest"])
        assert info.value.field == "inputs" and info.value.value == "a_footrest"


def test_one_platform_responses_of_a_body_whose_footrest_moves_apart_are_refused(separate):
    with pytest.raises(BiodynError, match="move on their own"):
        bd.apparent_mass(separate, [1.0])
    with pytest.raises(BiodynError, match="move on their own"):
        bd.transmissibility(separate, [1.0])


@pytest.mark.parametrize(
    "metadata, match",
    [
        ({"supports": {"seat": "K1"}}, "springs' labels"),
        ({"supports": {"seat": ["K9"]}}, "no element to 'ground'"),
        ({"supports": {"seat": ["K1"]}, "separate_supports": ["floor"]}, "not a support"),
    ],
)
def test_bad_support_metadata_is_refused(metadata, match):
    model = LumpedModel({"m": 1.0}, [("m", "ground", 100.0, "K1")], metadata=metadata)
    with pytest.raises(BiodynError, match=match):
        bd.to_statespace(model, "base")
    with pytest.raises(BiodynError, match=match):  # the named responses check as to_statespace does
        bd.apparent_mass(model, [1.0])
