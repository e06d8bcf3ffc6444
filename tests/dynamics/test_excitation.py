"""The one rule of ``excitation=None`` (biodyn_ctrl.dynamics.excitation.infer_excitation), and that every entry point follows it."""

from __future__ import annotations

import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError
from biodyn_ctrl.dynamics.excitation import DEFAULT_EXCITATION, infer_excitation


# ----------------------------------------------------------------------------- each branch of the rule
def test_an_explicit_excitation_wins():
    assert infer_excitation("force") == "force" and infer_excitation("base") == "base"
    assert infer_excitation("force", ["F_feet", "F_hands"]) == "force"
    assert infer_excitation("base", "a_base") == "base"
    assert infer_excitation("force", ["F_typo"]) == "force"  # names of its own kind: checked later, by name


def test_without_one_the_inputs_tell_it():
    assert infer_excitation(None, "F_feet") == "force"
    assert infer_excitation(None, ["F_left", "F_right"]) == "force"
    assert infer_excitation(None, ("a_base",)) == "base"
    assert infer_excitation(None, ["F_feet", "nonsense"]) == "force"  # the unknown name is refused later


def test_with_no_inputs_named_it_is_the_platform():
    assert DEFAULT_EXCITATION == "base"
    assert infer_excitation() == infer_excitation(None, None) == infer_excitation(None, []) == "base"
    assert infer_excitation(None, ["nonsense"]) == "base"  # no known kind: the default; the name is refused later


@pytest.mark.parametrize(
    ("excitation", "inputs", "field", "fix"),
    [
        ("force", ["a_base"], "inputs", "leave out excitation (the inputs tell it) or name force inputs"),
        ("force", ["F_feet", "a_base"], "inputs", "is the platform acceleration of excitation='base'"),
        ("base", "F_feet", "inputs", "leave out excitation (the inputs tell it) or give excitation='force'"),
        (None, ["F_feet", "a_base"], "inputs", "mixes forces (F_...) with the platform acceleration a_base"),
        ("seat", None, "excitation", "must be one of ['force', 'base'], or None"),
        (0, None, "excitation", "must be one of"),
    ],
)
def test_refusals_name_the_argument_and_the_fix(excitation, inputs, field, fix):
    with pytest.raises(BiodynError) as info:
        infer_excitation(excitation, inputs)
    assert info.value.field == field and fix in info.value.reason


# ----------------------------------------------------------------------------- every entry point follows it
@pytest.fixture(scope="module")
def body():
    return bd.standing_model()


def test_to_statespace_follows_the_rule(body):
    assert body.to_statespace().input_labels == ["a_base"]
    assert body.to_statespace(inputs="F_feet").input_labels == ["F_feet"]
    assert body.to_statespace("force").input_labels == body.force_inputs()
    assert bd.to_statespace(body, outputs="F_base").input_labels == ["a_base"]
    with pytest.raises(BiodynError, match="is a force, but excitation='base'"):
        body.to_statespace("base", inputs="F_feet")
    with pytest.raises(BiodynError, match="mixes forces"):
        body.to_statespace(inputs=["a_base", "F_feet"])


def test_frequency_response_bode_and_channels_follow_the_rule(body, tmp_path):
    assert bd.frequency_response(body, [2.0], outputs="a_head").inputs == ("a_base",)
    assert bd.frequency_response(body, [2.0], inputs="F_feet", outputs="a_head").inputs == ("F_feet",)
    fig = bd.bode(body, outputs="a_head", freqs_hz=[1.0, 2.0, 3.0], phase=False)
    assert fig.axes[0].get_ylabel() == "|a_head / a_base| (1)"
    fig = bd.bode(body, "F_feet", "a_head", freqs_hz=[1.0, 2.0, 3.0], phase=False)
    assert fig.axes[0].get_ylabel() == "|a_head / F_feet| ((m/s²)/N)"
    assert bd.channel_tf(body, "a_base", "a_head").unit == "1"
    assert bd.channel_tf(body, "F_feet", "a_head", warn=False).unit == "(m/s^2)/N"
    with pytest.raises(BiodynError, match="excitation='force' was given"):
        bd.channel_tf(body, "a_base", "a_head", excitation="force")
    path = bd.export(body, tmp_path / "tf.csv", outputs=["a_head"], freqs_hz=[1.0, 2.0])
    assert "|a_head/a_base| (1)" in path.read_text().splitlines()[0]  # no inputs named: the platform
    path = bd.export(body, tmp_path / "tf_force.csv", inputs="F_feet", outputs=["a_head"], freqs_hz=[1.0, 2.0])
    assert "|a_head/F_feet|" in path.read_text().splitlines()[0]


def test_simulate_follows_the_rule(body):
    samples = np.zeros(200)
    fs = 2000.0
    assert bd.simulate(body, samples, fs, outputs=["a_head"]).attrs["inputs"] == ["a_base"]
    assert bd.simulate(body, samples, fs, inputs=["F_feet"], outputs=["x_head"]).attrs["inputs"] == ["F_feet"]
    frames = list(bd.simulate_blocks(body, samples, fs, inputs=["F_feet"], outputs=["x_head"], block_size=64))
    assert frames[0].attrs["inputs"] == ["F_feet"]
    with pytest.raises(BiodynError, match="is a force, but excitation='base'"):
        bd.simulate(body, samples, fs, excitation="base", inputs=["F_feet"])


def test_the_thesis_load_case_is_asked_for_by_name():
    """Table 7.2's load case: name the feet (or say excitation='force'); the numbers are the thesis's."""
    thesis = bd.thesis_model()
    named = bd.frequency_response(thesis, [0.0], inputs="F_feet", outputs="x_head", amplitude=100.0)
    said = bd.frequency_response(thesis, [0.0], excitation="force", outputs="x_head", amplitude=100.0)
    k15, k16 = thesis.element("K15").value, thesis.element("K16").value
    assert named.amplitude("x_head")[0] == pytest.approx(200.0 / (k15 + k16), rel=1e-9)  # 0.104 mm
    assert said.amplitude("x_head", "F_feet")[0] == pytest.approx(named.amplitude("x_head")[0], rel=1e-12)
