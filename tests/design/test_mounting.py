"""mount(body, support) equals the single network with the support's stages as more masses."""

from __future__ import annotations

import control
import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel, standing_model
from biodyn_ctrl.body.network import GROUND
from biodyn_ctrl.design.blocks import actuator, isolator, seat
from biodyn_ctrl.design.mounting import mount
from biodyn_ctrl.dynamics.frequency_domain.solve import ss_response

F = np.geomspace(0.5, 80.0, 200)
W = 2 * np.pi * F


def _on_stages(body: LumpedModel, stages: list[tuple[str, float, float, float]]) -> LumpedModel:
    """The body standing on a chain of stages (bottom first), written as one LumpedModel by hand.

    The body's elements to ground go to the top stage; its base_mass rides on the top stage.
    """
    top = stages[-1][0]

    def to_top(node):
        return top if node == GROUND else node

    masses = dict(zip(body.dofs, body.masses.tolist()))
    springs = [(to_top(e.node_a), to_top(e.node_b), e.value) for e in body.springs]
    dampers = [(to_top(e.node_a), to_top(e.node_b), e.value) for e in body.dampers]
    below = GROUND
    for name, m, k, c in stages:
        masses[name] = m + (body.base_mass if name == top else 0.0)
        springs.append((name, below, k))
        dampers.append((name, below, c))
        below = name
    return LumpedModel(masses, springs, dampers)


def _similarity(combined, body, stages):
    """T with x_mounted = T x_combined: body states are relative to the top stage in mount, to the floor
    in the combined model; the support's states are stage deflections (differences of neighbours)."""
    n = body.n
    names = [s[0] for s in stages]
    index = {dof: i for i, dof in enumerate(combined.dofs)}
    size = combined.n
    rel = np.zeros((size, size))  # displacement part: mounted coordinates from combined ones
    for i, dof in enumerate(body.dofs):
        rel[i, index[dof]] = 1.0
        rel[i, index[names[-1]]] = -1.0  # relative to the top stage
    for j, name in enumerate(names):
        rel[n + j, index[name]] = 1.0
        if j > 0:
            rel[n + j, index[names[j - 1]]] = -1.0
    order_m = list(range(n)) + [n + j for j in range(len(names))]
    t = np.zeros((2 * size, 2 * size))
    # mounted state order: body z (n), body zdot (n), support z (s), support zdot (s)
    s = len(names)
    rows_pos = list(range(n)) + [2 * n + j for j in range(s)]
    rows_vel = [n + i for i in range(n)] + [2 * n + s + j for j in range(s)]
    for r, row in enumerate(order_m):
        t[rows_pos[r], :size] = rel[row]
        t[rows_vel[r], size:] = rel[row]
    return t


@pytest.fixture(scope="module")
def body():
    return standing_model(clearance=0.01)


def test_mount_equals_the_single_network_to_round_off(body):
    stages = [("isolator", 25.0, 3.0e4, 700.0)]
    mounted = mount(body, isolator(25.0, 3.0e4, 700.0))
    network = _on_stages(body, stages)
    combined = network.to_statespace("base")
    t = _similarity(network, body, stages)
    a_m, b_m = np.asarray(mounted.A), np.asarray(mounted.B)
    a_c, b_c = np.asarray(combined.A), np.asarray(combined.B)
    # x_m = T x_c:  A_m = T A_c T^-1, B_m = T B_c
    np.testing.assert_allclose(a_m @ t, t @ a_c, rtol=0, atol=1e-9 * np.abs(a_c).max())
    np.testing.assert_allclose(b_m, t @ b_c, rtol=0, atol=1e-12)
    pairs = [
        ("a_head", "a_head"),
        ("a_right_foot", "a_right_foot"),
        ("F_floor", "F_base"),
        ("z_isolator", "z_isolator"),
    ]
    for out_m, out_c in pairs:
        c_m = np.asarray(mounted.C)[mounted.output_labels.index(out_m)]
        c_c = np.asarray(combined.C)[combined.output_labels.index(out_c)]
        np.testing.assert_allclose(c_m @ t, c_c, rtol=0, atol=1e-10 * max(np.abs(c_c).max(), 1.0))
    # and the responses over 0.5-80 Hz, relative to each channel's peak
    for out_m, out_c in pairs:
        h_m = ss_response(mounted[mounted.output_labels.index(out_m), 0], W)[0, 0]
        h_c = ss_response(combined[combined.output_labels.index(out_c), 0], W)[0, 0]
        assert np.max(np.abs(h_m - h_c)) <= 1e-10 * np.max(np.abs(h_c))
    np.testing.assert_allclose(np.sort_complex(mounted.poles()), np.sort_complex(combined.poles()), rtol=1e-10)


def test_mount_with_base_mass_and_a_two_stage_seat():
    seated = LumpedModel(
        {"pelvis": 30.0, "torso": 20.0, "head": 5.0},
        [("pelvis", "ground", 5e4), ("torso", "pelvis", 3e4), ("head", "torso", 2e4)],
        [("pelvis", "ground", 800.0), ("torso", "pelvis", 400.0), ("head", "torso", 100.0)],
        base_mass=12.0,
        name="seated",
    )
    stages = [("suspension", 15.0, 1.2e4, 900.0), ("cushion", 3.0, 6e4, 500.0)]
    mounted = mount(seated, seat(6e4, 500.0, 3.0, suspension=(15.0, 1.2e4, 900.0)))  # an algebraic loop: base_mass
    combined = _on_stages(seated, stages).to_statespace("base")
    for out_m, out_c in [
        ("a_head", "a_head"),
        ("F_floor", "F_base"),
        ("z_suspension", "z_suspension"),
        ("a_base", "a_cushion"),
        ("a_suspension", "a_suspension"),
    ]:
        h_m = ss_response(mounted[mounted.output_labels.index(out_m), 0], W)[0, 0]
        h_c = ss_response(combined[combined.output_labels.index(out_c), 0], W)[0, 0]
        assert np.max(np.abs(h_m - h_c)) <= 1e-11 * np.max(np.abs(h_c)), out_m
    # the floor carries everything at 0 Hz: body, base mass, seat
    assert float(mounted[mounted.output_labels.index("F_floor"), 0].dcgain()) == pytest.approx(55 + 12 + 18, rel=1e-12)
    # z_cushion is the cushion's own deflection: top stage minus suspension
    zc = ss_response(mounted[mounted.output_labels.index("z_cushion"), 0], W)[0, 0]
    expected = (
        ss_response(combined[combined.output_labels.index("z_cushion"), 0], W)[0, 0]
        - ss_response(combined[combined.output_labels.index("z_suspension"), 0], W)[0, 0]
    )
    assert np.max(np.abs(zc - expected)) <= 1e-10 * np.max(np.abs(expected))


def test_blocks_wire_with_control_interconnect_too(body):
    """Without a base mass there is no algebraic loop, and python-control's own interconnect agrees."""
    support = isolator(25.0, 3.0e4, 700.0)
    by_hand = control.interconnect(
        [body.to_statespace("base", outputs=["a_head", "F_base"]), support],
        inplist=["a_floor"],
        outlist=["a_head", "F_floor"],
        check_unused=False,
    )
    ours = mount(body, support, outputs=["a_head", "F_floor"])
    h1, h2 = ss_response(by_hand, W), ss_response(ours, W)
    assert np.max(np.abs(h1 - h2)) <= 1e-9 * np.max(np.abs(h2))


def test_rigid_platform_passes_the_floor_and_carries_its_mass(body):
    mounted = mount(body, isolator(40.0, None))
    h = ss_response(mounted[[mounted.output_labels.index("a_base")], 0], W)[0, 0]
    np.testing.assert_allclose(h, 1.0, rtol=1e-14)
    assert float(mounted[mounted.output_labels.index("F_floor"), 0].dcgain()) == pytest.approx(body.total_mass + 40.0)
    # a rigid platform changes nothing for the body: its head sees what it sees on the floor
    direct = body.to_statespace("base", outputs=["a_head"])
    h1 = ss_response(mounted[mounted.output_labels.index("a_head"), 0], W)[0, 0]
    h2 = ss_response(direct, W)[0, 0]
    assert np.max(np.abs(h1 - h2)) <= 1e-12 * np.max(np.abs(h2))


def test_actuator_input_stays_an_input(body):
    mounted = mount(body, isolator(25.0, 3e4, 700.0, actuator=actuator(40.0)))
    assert mounted.input_labels == ["a_floor", "u_act"]
    assert "F_act" in mounted.output_labels and mounted.nstates == 2 * body.n + 3


def test_mount_refuses_bad_supports(body):
    with pytest.raises(BiodynError, match="lacks the port"):
        mount(body, actuator())
    with pytest.raises(BiodynError, match="continuous-time control.StateSpace"):
        mount(body, "isolator")
    with pytest.raises(BiodynError, match="model_or_system = 'int': must be a LumpedModel"):
        mount(42, isolator(20.0, 1e4))
    with pytest.raises(BiodynError, match="outputs"):
        mount(body, isolator(20.0, 1e4), outputs=["a_nose"])
    with pytest.raises(BiodynError, match="needs the input a_base"):
        mount(body.to_statespace("force"), isolator(20.0, 1e4))


def test_a_published_seated_model_on_a_seat():
    """The library's seated DRI model (a unit-mass oscillator) on a cushion: the single network again."""
    from biodyn_ctrl import published_model

    dri = published_model("dri")
    stages = [("cushion", 0.05, 2000.0, 5.0)]
    mounted = mount(dri, seat(2000.0, 5.0, 0.05))
    combined = _on_stages(dri, stages).to_statespace("base")
    for out_m, out_c in [(f"a_{dri.dofs[0]}", f"a_{dri.dofs[0]}"), ("F_floor", "F_base"), ("a_base", "a_cushion")]:
        h_m = ss_response(mounted[mounted.output_labels.index(out_m), 0], W)[0, 0]
        h_c = ss_response(combined[combined.output_labels.index(out_c), 0], W)[0, 0]
        assert np.max(np.abs(h_m - h_c)) <= 1e-11 * np.max(np.abs(h_c)), out_m


# ---------------------------------------------------------------------------- feet on the floor
def _seated_on_stages(body, stages):
    """The seated body on a seat chain with its feet on the floor, written as one LumpedModel by hand:
    the seat's elements (K17-K19) go to the top stage, the footrest's (K15, K16) stay on the floor."""
    top = stages[-1][0]
    seat_labels = {label[1:] for label in body.supports["seat"]}

    def end(element):
        on_seat = element.label[1:] in seat_labels
        return [top if (node == GROUND and on_seat) else node for node in (element.node_a, element.node_b)]

    masses = dict(zip(body.dofs, body.masses.tolist()))
    springs = [(*end(e), e.value) for e in body.springs]
    dampers = [(*end(e), e.value) for e in body.dampers]
    below = GROUND
    for name, m, k, c in stages:
        masses[name] = m
        springs.append((name, below, k))
        dampers.append((name, below, c))
        below = name
    return LumpedModel(masses, springs, dampers)


def test_feet_on_the_floor_is_the_single_network_and_minimal():
    """A seated body with its footrest on the floor, on a suspension seat: equal to the network with the seat's
    stages as masses (the footrest's elements to the floor), and without the double pole at 0 Hz the plain
    interconnection keeps (the footrest's displacement relative to the seat is minus the seat's deflection)."""
    from biodyn_ctrl.body.seated import seated_model
    from biodyn_ctrl.design.mounting import _fed_by_floor
    from biodyn_ctrl.design.wiring import connect
    from biodyn_ctrl.dynamics.systems import to_statespace

    body = seated_model(footrest="separate", damping="group", damping_ratio=0.3)
    stages = [("suspension", 15.0, 12e3, 800.0), ("cushion", 3.0, 60e3, 600.0)]
    block = seat(60e3, 600.0, 3.0, suspension=(15.0, 12e3, 800.0))
    mounted = mount(body, block)
    assert mounted.input_labels == ["a_floor"] and mounted.nstates == 2 * body.n + 4
    assert "w_footrest" not in " ".join(mounted.state_labels)
    poles = np.linalg.eigvals(mounted.A)
    assert np.abs(poles).min() > 1.0 and poles.real.max() < 0.0  # minimal and stable: no pole at 0 Hz
    network = to_statespace(_seated_on_stages(body, stages), "base")
    for ours, theirs in (("a_head", "a_head"), ("a_base", "a_cushion")):
        h_m = ss_response(mounted[mounted.output_labels.index(ours), 0], W)[0, 0]
        h_c = ss_response(network[network.output_labels.index(theirs), 0], W)[0, 0]
        assert np.max(np.abs(h_m - h_c)) <= 1e-10 * np.max(np.abs(h_c)), ours
    # the floor carries the seat (F_floor, under the seat) and the feet (the body's F_footrest)
    under_seat = ss_response(mounted[mounted.output_labels.index("F_floor"), 0], W)[0, 0]
    feet = ss_response(mounted[mounted.output_labels.index("F_footrest"), 0], W)[0, 0]
    total = ss_response(network[network.output_labels.index("F_base"), 0], W)[0, 0]
    assert np.max(np.abs(under_seat + feet - total)) <= 1e-10 * np.max(np.abs(total))
    plain = connect(
        [_fed_by_floor(to_statespace(body, "base"), ["a_footrest"]), block], inputs=["a_floor"], outputs=["a_head"]
    )
    assert int(np.sum(np.abs(np.linalg.eigvals(plain.A)) < 1e-3)) == 2  # what mount removes (a defective pair)
    head = ss_response(mounted[mounted.output_labels.index("a_head"), 0], W[:20])[0, 0]
    np.testing.assert_allclose(plain(1j * W[:20], squeeze=False)[0, 0], head, rtol=1e-8)


def test_feet_on_the_floor_against_feet_on_the_seat():
    """Feet on a footrest that rides on the seat pan and feet on the floor: the same seat, different bodies."""
    from biodyn_ctrl.body.seated import seated_model
    from biodyn_ctrl.design.seat_rating import flat_psd, seat_value

    block = seat(60e3, 600.0, 3.0, suspension=(15.0, 12e3, 800.0))
    on_pan = seat_value(mount(seated_model(damping="group", damping_ratio=0.3), block), psd=flat_psd(1.0))
    on_floor = seat_value(
        mount(seated_model(footrest="separate", damping="group", damping_ratio=0.3), block), psd=flat_psd(1.0)
    )
    assert on_pan.percent != pytest.approx(on_floor.percent, rel=0.05)
    assert 0.0 < on_pan.percent < 200.0 and 0.0 < on_floor.percent < 200.0
