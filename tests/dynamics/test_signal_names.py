"""A mistyped signal or segment name is answered with the closest valid names, wherever it is looked up.

And the named responses that go to a segment take its signal name as well (``"a_head"`` for ``"head"``).
"""

from __future__ import annotations

import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response

F_HZ = np.linspace(1.0, 10.0, 4)


@pytest.fixture(scope="module")
def body():
    return bd.thesis_model()


def _entry_points(body, tmp_path):
    system = body.to_statespace("force")
    seated = bd.mount(body, bd.seat(5e4, 500.0, 5.0))
    return {
        "to_statespace outputs": (lambda: body.to_statespace(outputs=["a_haed"]), "outputs", "a_head"),
        "to_statespace inputs": (lambda: body.to_statespace(inputs=["F_feat"]), "inputs", "F_feet"),
        "bode": (lambda: bd.bode(system, "F_feet", "a_haed"), "outputs", "a_head"),
        "bode of a model": (lambda: bd.bode(body, "F_fet", "a_head"), "inputs", "F_feet"),
        "frequency_response": (lambda: frequency_response(body, F_HZ, outputs=["a_haed"]), "outputs", "a_head"),
        "matrix inverse": (
            lambda: frequency_response(body, F_HZ, inputs=["F_feat"], algorithm="matrix-inverse"),
            "inputs",
            "F_feet",
        ),
        "channel_tf": (lambda: bd.channel_tf(system, "F_feet", "x_haed"), "outputs", "x_head"),
        "export": (
            lambda: bd.export(system, tmp_path / "tf.json", inputs=["F_feet"], outputs=["a_haed"]),
            "outputs",
            "a_head",
        ),
        "simulate": (lambda: bd.simulate(body, np.zeros((100, 1)), fs=2000.0, outputs=["a_haed"]), "outputs", "a_head"),
        "seat_value": (lambda: bd.seat_value(seated, np.zeros(2000), 1000.0, output="a_bsae"), "output", "a_base"),
        "response lookup": (lambda: bd.transmissibility(body, F_HZ).complex("a_haed"), "output", "a_head"),
        "transmissibility": (lambda: bd.transmissibility(body, F_HZ, "haed"), "to", "head"),
        "fit output": (
            lambda: bd.fit(
                lambda k: body, F_HZ, np.ones(4), {"k": (1.0, 0.5, 2.0)}, quantity="transmissibility", output="a_haed"
            ),
            "output",
            "a_head",
        ),
        "dof": (lambda: body.index("hed"), "dof", "head"),
        "force input": (lambda: body.force_vector("F_hand"), "input", "F_hands"),
    }


def test_every_signal_lookup_suggests_the_name_meant(body, tmp_path):
    for label, (call, field, meant) in _entry_points(body, tmp_path).items():
        with pytest.raises(bd.BiodynError) as caught:
            call()
        assert caught.value.field == field, label
        assert f"did you mean {meant!r}" in str(caught.value), (label, str(caught.value))


def test_a_name_far_from_every_signal_gets_the_list_but_no_guess(body):
    with pytest.raises(bd.BiodynError, match="unknown signal; valid names are") as caught:
        body.to_statespace(outputs=["temperature"])
    assert "did you mean" not in str(caught.value)


def test_signal_column_of_a_record_suggests_the_column(tmp_path):
    path = tmp_path / "rec.csv"
    path.write_text("time (s),a_z (m/s^2)\n0,1\n0.001,2\n")
    with pytest.raises(bd.BiodynError, match="did you mean 'a_z'"):
        bd.read_signal(path).column("a_Z")


def test_transmissibility_takes_the_signal_name_as_well_as_the_segment(body):
    by_segment = bd.transmissibility(body, F_HZ, "head")
    by_signal = bd.transmissibility(body, F_HZ, "a_head")
    both = bd.transmissibility(body, F_HZ, ["a_head", "lower_torso"])
    assert by_signal.outputs == by_segment.outputs == ("a_head",)
    np.testing.assert_array_equal(by_signal.complex("a_head"), by_segment.complex("a_head"))
    assert both.outputs == ("a_head", "a_lower_torso")
    assert not np.allclose(both.amplitude("a_head"), both.amplitude("a_lower_torso"))  # two different channels


def test_transmissibility_refuses_a_signal_of_another_kind_with_the_acceleration_name(body):
    with pytest.raises(bd.BiodynError, match=r"^to = 'z_head': .*give 'head' or 'a_head'"):
        bd.transmissibility(body, F_HZ, "z_head")


def test_fit_of_a_transmissibility_takes_the_signal_name_and_reports_the_segment(body):
    f = np.linspace(1.0, 12.0, 15)
    measured = np.abs(bd.transmissibility(body, f, "head").complex("a_head"))
    results = [
        bd.fit(
            lambda springs: bd.scaled_model(body, springs=springs),
            f,
            measured,
            {"springs": (1.3, 0.5, 2.0)},
            quantity="transmissibility",
            output=name,
        )
        for name in ("head", "a_head")
    ]
    for result in results:
        assert result.success and result.output == "head"
        assert result.parameters["springs"] == pytest.approx(1.0, rel=1e-5)  # the body's own springs back
    assert "to the head" in results[1].summary()
