"""The one model contract (biodyn_ctrl.dynamics.systems.as_system) and the modules that call it.

It takes a LumpedModel, a python-control system or anything with ``to_statespace()``, and refuses
anything else with a BiodynError naming the argument, before any work.
"""

from __future__ import annotations

import ast
from pathlib import Path

import control
import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, LumpedModel
from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.dynamics.systems import as_system, subsystem

PACKAGE = Path(bd.__file__).parent


@pytest.fixture(scope="module")
def osc():
    return LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)], name="osc")


class OwnSystem:
    """Not a network: something of a user's that knows its state space (e.g. a reduced or seated body)."""

    def __init__(self, system):
        self.system = system
        self.asked = None

    def to_statespace(self, excitation="base"):
        self.asked = excitation
        return self.system


class NoKeywords:
    def to_statespace(self):
        return control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs="u", outputs="y", name="plain")


# ----------------------------------------------------------------------------- what it accepts
def test_a_model_becomes_its_named_state_space(osc):
    assert as_system(osc).input_labels == ["a_base"]  # the excitation rule: no inputs named, the platform
    system = as_system(osc, inputs="F_m", outputs=["x_m", "a_m"])
    assert system.input_labels == ["F_m"] and system.output_labels == ["x_m", "a_m"] and system.name == "osc"
    assert float(system.dcgain()[0, 0]) == pytest.approx(1 / 800.0, rel=1e-12)  # static compliance


def test_a_python_control_system_is_taken_as_it_is(osc):
    full = osc.to_statespace("force")
    assert as_system(full) is full  # nothing chosen: the very object
    part = as_system(full, inputs="F_m", outputs="a_m")
    assert part.output_labels == ["a_m"] and part.state_labels == full.state_labels
    np.testing.assert_array_equal(part.D, full.D[[2]][:, [0]])
    tf = control.tf([1.0], [1.0, 2.0, 400.0], inputs="F", outputs="x")
    as_ss = as_system(tf)
    assert isinstance(as_ss, control.StateSpace) and as_ss.input_labels == ["F"] and as_ss.output_labels == ["x"]
    assert complex(as_ss(20j)) == pytest.approx(complex(tf(20j)), rel=1e-12)


def test_an_object_with_to_statespace_is_asked_for_its_system(osc):
    own = OwnSystem(osc.to_statespace("base"))
    assert as_system(own, outputs="F_base").output_labels == ["F_base"] and own.asked == "base"
    as_system(own, excitation="force")
    assert own.asked == "force"  # the excitation is handed on to a to_statespace() that takes one
    assert as_system(NoKeywords()).name == "plain"  # a to_statespace() without keywords is called without


def test_every_entry_point_takes_an_object_with_to_statespace(osc):
    own = OwnSystem(osc.to_statespace("base", outputs=["a_m", "F_base"]))
    frf = bd.frequency_response(own, [0.0, 1.0])
    assert frf.inputs == ("a_base",) and frf.complex("F_base")[0] == pytest.approx(2.0, rel=1e-12)
    assert bd.channel_tf(own, "a_base", "a_m").order == 2
    assert bd.simulate(own, np.ones(50), 1000.0).columns.tolist() == ["a_m", "F_base"]
    assert bd.damped_modes(own).natural_frequencies_hz[0] == pytest.approx(np.sqrt(400.0) / (2 * np.pi), rel=1e-2)
    assert bd.mount(own, bd.isolator(10.0, None)).input_labels == ["a_floor"]


# ----------------------------------------------------------------------------- what it refuses
@pytest.mark.parametrize("given", ["body.yaml", 42, 3.5, {"m": 1.0}, None, [1, 2]], ids=repr)
def test_anything_else_is_refused_naming_the_argument(given):
    with pytest.raises(BiodynError) as info:
        as_system(given, field="model")
    assert info.value.field == "model" and info.value.value == type(given).__name__
    assert "must be a LumpedModel" in info.value.reason and "to_statespace()" in info.value.reason


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda x: bd.frequency_response(x, [1.0]), "model_or_system"),
        (lambda x: bd.bode(x), "model_or_system"),
        (lambda x: bd.channel_tf(x, "F_m", "x_m"), "model_or_system"),
        (lambda x: bd.export(x, "never.json"), "model_or_system"),
        (lambda x: bd.simulate(x, np.zeros(10), 100.0), "model_or_system"),
        (lambda x: bd.minimum_sample_rate(x), "model_or_system"),
        (lambda x: bd.damped_modes(x), "model_or_system"),
        (lambda x: bd.mount(x, bd.isolator(10.0, None)), "model_or_system"),
        (lambda x: bd.frequency_grid(1.0, 10.0, points=5, resolve=x), "resolve"),
        (lambda x: bd.to_statespace(x), "model"),
    ],
)
@pytest.mark.parametrize("given", ["body.yaml", 7, {"m": 1.0}], ids=repr)
def test_every_entry_point_refuses_the_same_way(call, field, given, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(BiodynError) as info:
        call(given)
    assert info.value.field == field and "LumpedModel" in info.value.reason
    assert not (tmp_path / "never.json").exists()


def test_a_to_statespace_that_returns_no_system_is_refused():
    class Broken:
        def to_statespace(self):
            return "not a system"

    with pytest.raises(BiodynError, match="returned str, not a control.StateSpace"):
        as_system(Broken())


def test_subsystem_names_its_choices(osc):
    full = osc.to_statespace("force")
    with pytest.raises(BiodynError, match="outputs = 'a_n': unknown signal; did you mean 'a_m'"):
        subsystem(full, outputs="a_n")


def test_is_model_is_the_one_network_test(osc):
    assert is_model(osc) and not is_model(osc.to_statespace()) and not is_model(OwnSystem(None))


def test_no_module_asks_for_the_attributes_of_a_model_or_a_system_itself():
    """The duck-type checks of issue 18 (hasattr of M, dofs, to_statespace, A) live in elements.is_model only."""
    offenders = []
    for path in sorted(PACKAGE.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "hasattr" and len(node.args) == 2:
                name = node.args[1]
                if isinstance(name, ast.Constant) and name.value in ("M", "K", "C", "dofs", "to_statespace", "A"):
                    offenders.append(f"{path.relative_to(PACKAGE)}:{node.lineno} hasattr(..., {name.value!r})")
    assert offenders == []
