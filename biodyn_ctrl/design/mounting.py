"""The body on a support: :func:`mount` wires a body model to an isolator, a seat or any support.

The body is base-excited (:func:`~biodyn_ctrl.dynamics.systems.to_statespace` with
``"base"``: input ``a_base``, output ``F_base``); the support (:mod:`biodyn_ctrl.design.blocks`,
or any system with the same ports) takes the floor's acceleration ``a_floor`` and the body's
reaction ``F_base`` and gives the acceleration ``a_base`` of what the body stands or sits on.
:func:`~biodyn_ctrl.design.wiring.connect` closes the loop between them exactly; it is an
algebraic loop when the body has a ``base_mass`` riding on the support (its ``F_base`` then
feeds through from ``a_base``), which :func:`control.interconnect` would refuse.

The result equals, to round-off, the single :class:`~biodyn_ctrl.LumpedModel` in which the
support's stages are more masses between the floor and the body (``tests/dynamics/test_mounting.py``).

**A body with a support of its own on the floor** — a seated body whose footrest is separate
(``seated_model(footrest="separate")``: inputs ``a_base`` and ``a_footrest``) — is mounted with
the seat under its pelvis and thighs and its feet on the floor: ``a_footrest`` is fed by
``a_floor``. The footrest's displacement relative to the seat, the body's states
``w_footrest``, ``wdot_footrest``, is then minus the seat's deflection, which the seat's states
already hold: the combination ``w + (x_seat − x_floor)`` has ``q'' = 0`` whatever the inputs,
an uncontrollable double pole at 0 Hz. :func:`mount` removes it exactly: the rows ``r`` with
``r [A B] = 0`` and ``p`` with ``p [A B] = [r 0]`` define the invariant subspace
``p x = r x = 0`` on which the mounted body lives, and ``w``, ``wdot`` are expressed there by
the other states. The result is minimal again (no pole at 0 Hz) and its responses are those
of the interconnection to round-off.
"""

from __future__ import annotations

import control
import numpy as np

from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.design.wiring import connect
from biodyn_ctrl.dynamics.systems import as_system, system_name, to_statespace
from biodyn_ctrl.errors import BiodynError

__all__ = ["mount", "body_system"]

#: The ports a support must have.
SUPPORT_INPUTS = ("a_floor", "F_base")
SUPPORT_OUTPUTS = ("a_base",)


def body_system(model_or_system) -> control.StateSpace:
    """The base-excited body as a system: a model's ``to_statespace("base")``, or a system as it is.

    Parameters
    ----------
    model_or_system : LumpedModel or control.StateSpace
        A model (with an element to ``"ground"``), or a continuous-time system with input
        ``a_base`` and output ``F_base`` (e.g. a reduced body, :func:`~biodyn_ctrl.design.reduction.reduce`),
        through :func:`~biodyn_ctrl.dynamics.systems.as_system`.

    Returns
    -------
    control.StateSpace

    Raises
    ------
    BiodynError
        For anything else, or a system without those ports.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)])
    >>> body_system(osc).input_labels
    ['a_base']
    """
    if is_model(model_or_system):
        return to_statespace(model_or_system, "base")
    system = as_system(model_or_system, field="model_or_system")
    if system.isdtime(strict=True):
        raise BiodynError("model_or_system", system.name, "must be a continuous-time system")
    missing = [p for p in ("a_base",) if p not in system.input_labels] + [
        p for p in ("F_base",) if p not in system.output_labels
    ]
    if missing or not all(label == "a_base" or label.startswith("a_") for label in system.input_labels):
        raise BiodynError(
            "model_or_system",
            system.name,
            "a body system needs the input a_base (and only support accelerations a_<support> beside it) "
            f"and an output F_base (missing {missing}); use model.to_statespace('base')",
        )
    return system


def mount(model_or_system, support, *, outputs=None, name: str | None = None) -> control.StateSpace:
    """The body on a support, as one system driven by the floor's acceleration.

    Parameters
    ----------
    model_or_system : LumpedModel or control.StateSpace
        The body: :func:`~biodyn_ctrl.standing_model`, a published or calibrated model, a model
        from a file, or a base-excited system (input ``a_base``, output ``F_base``).
    support : control.StateSpace
        :func:`~biodyn_ctrl.design.blocks.isolator`, :func:`~biodyn_ctrl.design.blocks.seat`
        or any system with inputs ``a_floor`` and ``F_base`` and output ``a_base``; its other
        inputs (an actuator's ``u_act``) stay inputs of the result.
    outputs : sequence of str, optional
        Outputs to keep; default all: the body's (``a_<dof>`` absolute, ``z_<dof>`` relative
        to the support's top, ``F_base``) then the support's (``a_base``, deflections,
        ``F_floor`` …).
    name : str, optional
        Default ``"<body> on <support>"``.

    Returns
    -------
    control.StateSpace
        Inputs ``a_floor`` (m/s²) and the support's remaining inputs; states of the body
        then of the support.

    Raises
    ------
    BiodynError
        For a support without the ports, a body that is not a model or a base-excited
        system, or an output name that is not there.

    Examples
    --------
    A 60 kg mass on 30 kN/m on a rigid 10 kg platform: the floor carries 70 kg at 0 Hz.

    >>> from biodyn_ctrl import LumpedModel
    >>> from biodyn_ctrl.design.blocks import isolator
    >>> body = LumpedModel({"m": 60.0}, [("m", "ground", 3e4)], [("m", "ground", 300.0)])
    >>> system = mount(body, isolator(10.0, None))
    >>> system.input_labels, round(float(system.dcgain()[system.output_labels.index("F_floor"), 0]), 9)
    (['a_floor'], 70.0)
    """
    body_ss = body_system(model_or_system)
    if not isinstance(support, control.StateSpace) or support.isdtime(strict=True):
        raise BiodynError(
            "support",
            getattr(support, "name", support),
            "must be a continuous-time control.StateSpace, e.g. biodyn_ctrl.isolator(20, 8e3, 400)",
        )
    missing = [p for p in SUPPORT_INPUTS if p not in support.input_labels] + [
        p for p in SUPPORT_OUTPUTS if p not in support.output_labels
    ]
    if missing:
        raise BiodynError(
            "support",
            support.name,
            f"lacks the port(s) {missing}: a support takes a_floor (m/s^2) and F_base (N) and gives "
            "a_base (m/s^2); build one with biodyn_ctrl.isolator or biodyn_ctrl.seat",
        )
    clash = [label for label in support.output_labels if label in body_ss.output_labels]
    if clash:
        raise BiodynError("support", support.name, f"has outputs {clash} that the body has too; rename them")
    extra = [label for label in support.input_labels if label not in SUPPORT_INPUTS]
    available = [*body_ss.output_labels, *support.output_labels]
    if outputs is None:
        outputs = available
    body_name = system_name(model_or_system) if is_model(model_or_system) else body_ss.name
    on_floor = [label for label in body_ss.input_labels if label != "a_base"]  # supports of its own: the floor
    if on_floor:
        body_ss = _fed_by_floor(body_ss, on_floor)
    system = connect(
        [body_ss, support],
        inputs=["a_floor", *extra],
        outputs=outputs,
        name=name if name is not None else f"{body_name} on {support.name}",
    )
    return _without_fixed_offsets(system, len(on_floor)) if on_floor else system


def _fed_by_floor(body: control.StateSpace, on_floor: list[str]) -> control.StateSpace:
    """The body with its supports' own inputs ``a_<support>`` merged into one input ``a_floor``."""
    base = body.input_labels.index("a_base")
    floor = [body.input_labels.index(label) for label in on_floor]
    b = np.column_stack([body.B[:, base], body.B[:, floor].sum(axis=1)])
    d = np.column_stack([body.D[:, base], body.D[:, floor].sum(axis=1)])
    return control.ss(
        body.A,
        b,
        body.C,
        d,
        name=body.name,
        inputs=["a_base", "a_floor"],
        outputs=list(body.output_labels),
        states=list(body.state_labels),
    )


def _without_fixed_offsets(system: control.StateSpace, count: int) -> control.StateSpace:
    """``system`` without its ``count`` uncontrollable double poles at 0 Hz (see the module notes).

    Each support on the floor leaves one: ``r [A B] = 0`` (``r x`` is constant) and
    ``p [A B] = [r 0]`` (``p x`` grows with it); both vanish from rest, so the states named
    ``…w_<support>``, ``…wdot_<support>`` are eliminated on ``p x = r x = 0``.
    """
    a, b = np.asarray(system.A, float), np.asarray(system.B, float)
    ab = np.hstack([a, b])
    u, sigma, _ = np.linalg.svd(ab)
    scale = float(sigma.max()) if sigma.size else 1.0
    null = u[:, np.concatenate([sigma, np.zeros(a.shape[0] - sigma.size)]) <= 1e-12 * scale].T  # rows r
    drop = [i for i, label in enumerate(system.state_labels) if "_w_" in f"_{label}" or "_wdot_" in f"_{label}"]
    if null.shape[0] != count or len(drop) != 2 * count:
        raise BiodynError(
            "model_or_system",
            system.name,
            f"its {count} support(s) on the floor should leave {count} uncontrollable double pole(s) at 0 Hz, "
            f"found {null.shape[0]}; mount a body from seated_model(footrest='separate')",
        )
    target = np.hstack([null, np.zeros((count, b.shape[1]))])
    grow = np.linalg.lstsq(ab.T, target.T, rcond=None)[0].T  # rows p: p [A B] = [r 0]
    constraints = np.vstack([grow, null])
    keep = [i for i in range(a.shape[0]) if i not in drop]
    eliminated = np.linalg.solve(constraints[:, drop], -constraints[:, keep])  # x_drop = E x_keep
    t = np.zeros((a.shape[0], len(keep)))
    t[keep, np.arange(len(keep))] = 1.0
    t[drop, :] = eliminated
    return control.ss(
        a[keep] @ t,
        b[keep],
        np.asarray(system.C, float) @ t,
        system.D,
        name=system.name,
        inputs=list(system.input_labels),
        outputs=list(system.output_labels),
        states=[system.state_labels[i] for i in keep],
    )
