"""From second-order equations of motion to named python-control state-space systems.

A :class:`~biodyn_ctrl.body.network.LumpedModel` gives ``M x'' + C x' + K x = f``
(thesis eq. 6.1). This module is the one place where that second-order form
becomes first-order state space (as in vibration_toolbox's ``vibesystem``)::

    A = [[0, I], [-M⁻¹K, -M⁻¹C]]

with displacement, velocity and acceleration observation blocks giving ``C`` and
``D``. Two excitations are supported:

``"force"``
    States ``x_<dof>`` then ``v_<dof>``; inputs ``F_<dof>`` for every dof followed
    by the model's input groups (``F_feet`` …, N); outputs ``x_<dof>`` (m),
    ``v_<dof>`` (m/s) and ``a_<dof>`` (m/s², with feed-through ``D = M⁻¹ f``).
``"base"``
    The ground is a platform moving with acceleration ``a_base`` (m/s²). In
    coordinates relative to the platform, ``z = x − x_base``,
    ``M z'' + C z' + K z = −M·1·a_base``; this holds because the elements to
    ground are the only connection to the platform (their stiffness and damping
    are already in ``K`` and ``C``). States ``z_<dof>`` then ``zdot_<dof>``;
    outputs ``a_<dof>`` (absolute acceleration ``z'' + a_base``, m/s²),
    ``z_<dof>`` (m) and ``F_base`` (N).

**Supports.** A body that rests on several supports (a seated body on a seat and a footrest)
names the elements of each in ``metadata["supports"]``: ``{support: [labels of its springs
K<i>]}`` (the dashpot ``C<i>`` beside spring ``K<i>`` belongs with it). Under ``"base"`` each
support adds an output ``F_<support>``, the force through its elements on the body (N). A
support listed in ``metadata["separate_supports"]`` moves on its own: it adds the input
``a_<support>`` (m/s²) and the states ``w_<support>``, ``wdot_<support>``, its displacement
(and velocity) relative to the platform ``a_base``, ``w'' = a_<support> − a_base``, which
drives the body through its elements: ``M z'' + C z' + K z = −M·1·a_base + k_s w + c_s w'``.
That pair is a double pole at 0 Hz — a constant difference of the two accelerations moves the
supports apart without bound — which cancels from every acceleration and shows in the support
forces. ``F_base`` is then the force through the elements that move with ``a_base``; with
``a_<support> = a_base`` the response is the one-platform body's, ``F_base + F_<support>``
its ``F_base``.

``F_base = Σ m_i a_i + m_0 a_base`` is the dynamic force at the body–platform interface
(the force a force plate under the feet reads, positive in compression when
``x`` points up), ``m_0`` the model's ``base_mass`` that moves with the platform (0 for
most models); ``F_base / a_base`` is the apparent mass and tends to the total mass at 0 Hz. Time is in s, so the Laplace variable ``s`` is in rad/s.

Which excitation a call means (:func:`infer_excitation`, the one rule of the package):
an ``excitation`` given wins, and inputs of the other kind are refused; else the inputs
named tell it (every ``F_…`` is ``"force"``, ``a_base`` is ``"base"``, a mix is refused);
with no inputs named it is ``"base"`` -- the platform or seat under the body, which is what
the standards (ISO 2631-1, ISO 10326-1, ISO 5982), measured data and most users deal with.
The thesis's force load cases are asked for by naming them (``inputs="F_feet"``) or with
``excitation="force"``.

The model contract (:func:`as_system`, the one place that asks "what was I given?"):
a :class:`~biodyn_ctrl.LumpedModel` (anything :func:`~biodyn_ctrl.body.elements.is_model`
accepts), a python-control system, or any object with a ``to_statespace()`` method, made
into a named :class:`control.StateSpace` with the inputs and outputs asked for.
"""

from __future__ import annotations

import inspect
from collections.abc import Sequence

import control
import numpy as np

from biodyn_ctrl.body.elements import check_model, is_model, support_names, support_vectors
from biodyn_ctrl.dynamics.excitation import EXCITATIONS, infer_excitation
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.validation import check_signal_name

__all__ = [
    "EXCITATIONS",
    "as_system",
    "subsystem",
    "to_statespace",
    "checked_signals",
    "signal_names",
    "signal_units",
    "select_names",
    "system_name",
    "check_model",
    "check_signal_name",
    "support_names",
    "support_vectors",
]


_UNITS = {"x": "m", "z": "m", "v": "m/s", "zdot": "m/s", "a": "m/s^2", "F": "N"}


_NO_DEFAULT = object()


def signal_units(name: str, default=_NO_DEFAULT) -> str:
    """SI unit of a signal, state or input name.

    Parameters
    ----------
    name : str
        A signal name such as ``"x_head"`` (m), ``"v_head"`` or ``"zdot_head"``
        (m/s), ``"a_head"`` or ``"a_base"`` (m/s^2), ``"F_feet"`` or ``"F_base"`` (N).
    default : object, optional
        Returned for a name of no known kind (e.g. a weighting's output) instead of raising.

    Returns
    -------
    str
        The unit, in plain ASCII: ``"m"``, ``"m/s"``, ``"m/s^2"`` or ``"N"``.

    Raises
    ------
    BiodynError
        If the name has none of the prefixes ``x_``, ``z_``, ``v_``, ``zdot_``,
        ``a_``, ``F_``.

    Examples
    --------
    >>> signal_units("a_base"), signal_units("F_feet"), signal_units("zdot_head")
    ('m/s^2', 'N', 'm/s')
    >>> signal_units("aw_head", default="1")
    '1'
    """
    prefix, sep, rest = str(name).partition("_")
    if sep and rest and prefix in _UNITS:
        return _UNITS[prefix]
    if default is not _NO_DEFAULT:
        return default
    raise BiodynError(
        "signal", name, "unknown signal kind; names start with x_, z_, v_, zdot_, a_ (motion) or F_ (force)"
    )


def system_name(model) -> str:
    """The model's name as a python-control system name: ``"."`` becomes ``"_"``.

    python-control reserves ``"."`` for ``system.signal`` references in interconnections
    and refuses system names containing it.

    Parameters
    ----------
    model : LumpedModel
        Any model (only its ``name`` is used).

    Returns
    -------
    str

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> system_name(LumpedModel({"m": 1.0}, [], name="Table 4.1 subject"))
    'Table 4_1 subject'
    """
    return str(model.name).replace(".", "_")


def subsystem(system: control.StateSpace, inputs=None, outputs=None) -> control.StateSpace:
    """The named inputs and outputs of a state-space system (all when None), names and states kept.

    Parameters
    ----------
    system : control.StateSpace
        Any system with named signals.
    inputs, outputs : str or sequence of str, optional
        Names to keep, in this order; default all.

    Returns
    -------
    control.StateSpace
        ``system`` itself when nothing is chosen, else a new system with the same states.

    Raises
    ------
    BiodynError
        For an unknown, repeated or empty choice (the message lists the valid names).

    Examples
    --------
    >>> sys = control.ss([[-1.0]], [[1.0, 2.0]], [[1.0]], [[0.0, 0.0]], inputs=["u", "w"], outputs=["y"])
    >>> subsystem(sys, "w").input_labels, float(subsystem(sys, "w").B[0, 0])
    (['w'], 2.0)
    """
    if inputs is None and outputs is None:
        return system
    ins = select_names("inputs", inputs, list(system.input_labels), valid="the system's inputs are")
    outs = select_names("outputs", outputs, list(system.output_labels), valid="the system's outputs are")
    rows = [system.output_labels.index(name) for name in outs]
    cols = [system.input_labels.index(name) for name in ins]
    a, b, c, d = (np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))
    return control.ss(
        a,
        b[:, cols],
        c[rows, :],
        d[np.ix_(rows, cols)],
        system.dt,
        name=system.name,
        states=list(system.state_labels),
        inputs=ins,
        outputs=outs,
    )


def _takes(method, name: str) -> bool:
    """Whether a callable accepts the keyword ``name``."""
    try:
        parameters = inspect.signature(method).parameters.values()
    except (TypeError, ValueError):  # no signature to read: call it without keywords
        return False
    return any(p.name == name or p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters)


def as_system(
    model_or_system, *, excitation: str | None = None, inputs=None, outputs=None, field: str = "model_or_system"
) -> control.StateSpace:
    """The one model contract: a named :class:`control.StateSpace` from whatever the caller was given.

    Parameters
    ----------
    model_or_system : LumpedModel, control.StateSpace, control.TransferFunction or object with to_statespace()
        A mechanical network (anything :func:`~biodyn_ctrl.body.elements.is_model` accepts) is
        made into state space by :func:`to_statespace`; a python-control system is taken as
        it is (a transfer function as its state space, names kept); any other object with a
        ``to_statespace()`` method is asked for its system (with ``excitation=`` when the
        method takes it).
    excitation : {"force", "base"}, optional
        For a network: which system (:func:`infer_excitation`: the one given, else the one
        ``inputs`` names, else ``"base"``). A python-control system has its own inputs, so it
        is not used there.
    inputs, outputs : str or sequence of str, optional
        Signal names to keep, in this order; default all.
    field : str
        The caller's name of the argument, for the error message.

    Returns
    -------
    control.StateSpace

    Raises
    ------
    BiodynError
        Naming ``field`` for anything that is none of these (a string, a number, a dict ...),
        or a ``to_statespace()`` that returns no state-space system; as :func:`to_statespace`
        and :func:`subsystem` for the excitation and the names.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)])
    >>> as_system(osc).input_labels, as_system(osc, inputs="F_m", outputs="x_m").output_labels
    (['a_base'], ['x_m'])
    >>> as_system("body.yaml", field="model")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: model = 'str': must be a LumpedModel (e.g. bd.standing_model(); a model file: LumpedModel.from_file), a python-control system (control.StateSpace) or an object with a to_statespace() method
    """
    if is_model(model_or_system):
        return to_statespace(model_or_system, excitation, inputs=inputs, outputs=outputs)
    if isinstance(model_or_system, control.TransferFunction):
        model_or_system = control.ss(
            model_or_system,
            inputs=list(model_or_system.input_labels),
            outputs=list(model_or_system.output_labels),
            name=model_or_system.name,
        )
    if isinstance(model_or_system, control.StateSpace):
        return subsystem(model_or_system, inputs, outputs)
    method = getattr(model_or_system, "to_statespace", None)
    if callable(method) and not isinstance(model_or_system, type):
        options = {"excitation": infer_excitation(excitation, inputs)} if _takes(method, "excitation") else {}
        system = method(**options)
        if not isinstance(system, control.StateSpace):
            raise BiodynError(
                field,
                type(model_or_system).__name__,
                f"its to_statespace() returned {type(system).__name__}, not a control.StateSpace",
            )
        return subsystem(system, inputs, outputs)
    raise BiodynError(
        field,
        type(model_or_system).__name__,
        "must be a LumpedModel (e.g. bd.standing_model(); a model file: LumpedModel.from_file), a python-control "
        "system (control.StateSpace) or an object with a to_statespace() method",
    )


def _has_ground(model) -> bool:
    return bool(np.any(model.ground_stiffness() > 0.0) or np.any(model.ground_damping() > 0.0))


def signal_names(model, excitation: str | None = None) -> dict[str, list[str]]:
    """Names of the states, inputs and outputs :func:`to_statespace` would give.

    Parameters
    ----------
    model : LumpedModel
        The mechanical model.
    excitation : {"force", "base"}, optional
        Force inputs at the masses, or acceleration of the ground platform; default
        ``"base"`` (:func:`infer_excitation`).

    Returns
    -------
    dict
        ``{"states": [...], "inputs": [...], "outputs": [...]}`` in system order.

    Raises
    ------
    BiodynError
        For an unknown excitation.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)])
    >>> signal_names(osc, "base")["outputs"]
    ['a_m', 'z_m', 'F_base']
    """
    dofs = list(model.dofs)
    excitation = infer_excitation(excitation)
    if excitation == "force":
        return {
            "states": [f"x_{d}" for d in dofs] + [f"v_{d}" for d in dofs],
            "inputs": list(model.force_inputs()),
            "outputs": [f"x_{d}" for d in dofs] + [f"v_{d}" for d in dofs] + [f"a_{d}" for d in dofs],
        }
    if excitation == "base":
        supports, separate = support_names(model)
        return {
            "states": [f"z_{d}" for d in dofs]
            + [f"zdot_{d}" for d in dofs]
            + [name for s in separate for name in (f"w_{s}", f"wdot_{s}")],
            "inputs": ["a_base"] + [f"a_{s}" for s in separate],
            "outputs": [f"a_{d}" for d in dofs] + [f"z_{d}" for d in dofs] + ["F_base"] + [f"F_{s}" for s in supports],
        }
    raise BiodynError("excitation", excitation, f"must be one of {list(EXCITATIONS)}")


def select_names(
    field: str,
    wanted,
    available: Sequence[str],
    *,
    default: Sequence[str] | None = None,
    valid: str = "valid names are",
) -> list[str]:
    """Check signal names chosen by a user against the available ones.

    Parameters
    ----------
    field : str
        What the names are for, reported in errors (``"inputs"``, ``"outputs"``).
    wanted : str, sequence of str or None
        One name, a list of names, or None for ``default`` (all of ``available`` when
        ``default`` is None).
    available : sequence of str
        The names that may be chosen.
    default : sequence of str, optional
        The names None stands for.
    valid : str
        Words before the list of valid names in the error message.

    Returns
    -------
    list of str
        The chosen names, in the order given.

    Raises
    ------
    BiodynError
        For an empty choice, an unknown name or a name listed twice.

    Examples
    --------
    >>> select_names("inputs", "F_a", ["F_a", "F_b"]), select_names("inputs", None, ["F_a", "F_b"])
    (['F_a'], ['F_a', 'F_b'])
    """
    available = list(available)
    if wanted is None:
        wanted = available if default is None else default
    elif isinstance(wanted, str):
        wanted = [wanted]
    if not isinstance(wanted, Sequence):
        raise BiodynError(field, wanted, f"must be a signal name or a list of them, from {available}")
    if len(wanted) == 0:
        raise BiodynError(field, wanted, f"is empty; give a signal name or a non-empty list of them, from {available}")
    chosen: list[str] = []
    for name in wanted:
        if not isinstance(name, str) or name not in available:
            raise BiodynError(field, name, f"unknown signal; {did_you_mean(name, available)}{valid} {available}")
        if name in chosen:
            raise BiodynError(field, name, "is listed twice")
        chosen.append(name)
    return chosen


def _select(field: str, wanted: Sequence[str] | str | None, available: list[str]) -> list[int]:
    """Positions of the ``wanted`` names in ``available`` (all of them when None)."""
    return [available.index(name) for name in select_names(field, wanted, available)]


def _refuse_outputs_of_the_other_excitation(model, excitation: str, outputs, available: list[str]) -> None:
    """Say which excitation an output belongs to when it is not one of this excitation's."""
    wanted = [outputs] if isinstance(outputs, str) else list(outputs) if isinstance(outputs, Sequence) else []
    other = "base" if excitation == "force" else "force"
    theirs = signal_names(model, other)["outputs"]
    for name in wanted:
        if name not in available and name in theirs:
            fix = (
                "name force inputs (inputs='F_feet') or give excitation='force'; with no inputs named, the platform "
                "drives the body (base excitation: outputs a_, z_, F_base)"
                if other == "force"
                else "name the platform acceleration (inputs='a_base') or give excitation='base'"
            )
            raise BiodynError("outputs", name, f"is an output of excitation='{other}', not of '{excitation}'; {fix}")


def checked_signals(model, excitation: str | None = None, *, inputs=None, outputs=None) -> dict:
    """What :func:`to_statespace` checks (raising as it does), without building the system.

    Returns
    -------
    dict
        ``excitation``; ``inputs``, ``outputs``: the system's labels; ``all``: :func:`signal_names`; ``index``:
        the labels' positions in it (inputs, outputs); ``vectors``: :func:`support_vectors` of each support.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> checked_signals(LumpedModel({"m": 1.0}, [("m", "ground", 100.0)]), outputs="F_base")["outputs"]
    ['F_base']
    """
    check_model(model)
    excitation = infer_excitation(excitation, inputs)
    names = signal_names(model, excitation)
    if excitation == "base" and not _has_ground(model):
        raise BiodynError(
            "excitation",
            excitation,
            f"model {model.name!r} has no spring or damper to 'ground', so a moving platform cannot drive it; "
            "add an element to ground, or name force inputs (inputs='F_<dof>') or excitation='force'",
        )
    if excitation == "base":
        _refuse_missing_support(model, inputs, names["inputs"])
    input_idx = _select("inputs", inputs, names["inputs"])
    _refuse_outputs_of_the_other_excitation(model, excitation, outputs, names["outputs"])
    output_idx = _select("outputs", outputs, names["outputs"])
    vectors = {s: support_vectors(model, s) for s in support_names(model)[0]} if excitation == "base" else {}
    for dof in model.dofs:
        check_signal_name("masses", dof)
    for group in model.input_groups:
        check_signal_name("input_groups", group)
    chosen = {"inputs": [names["inputs"][i] for i in input_idx], "outputs": [names["outputs"][i] for i in output_idx]}
    return chosen | {"excitation": excitation, "all": names, "vectors": vectors, "index": (input_idx, output_idx)}


def to_statespace(model, excitation: str | None = None, *, inputs=None, outputs=None) -> control.StateSpace:
    """The model as a named :class:`control.StateSpace` (time in s, ``s`` in rad/s).

    Parameters
    ----------
    model : LumpedModel
        Masses (kg), springs (N/m) and dampers (N·s/m).
    excitation : {"force", "base"}, optional
        ``"force"``: force inputs ``F_<dof>`` and the model's input groups (N);
        ``"base"``: ground-platform acceleration ``a_base`` (m/s²), and ``a_<support>`` of
        each support that moves on its own (a seated body's ``a_footrest``; module notes).
        Default: inferred (:func:`infer_excitation`): ``"force"`` when ``inputs`` are forces,
        ``"base"`` when they are ``a_base`` (or ``a_<support>``) or not named.
    inputs : sequence of str, optional
        Input names to keep, in this order; default all (see :func:`signal_names`).
    outputs : sequence of str, optional
        Output names to keep, in this order; default all. Force: ``x_<dof>`` (m),
        ``v_<dof>`` (m/s), ``a_<dof>`` (m/s²). Base: ``a_<dof>`` (absolute, m/s²),
        ``z_<dof>`` (relative to the platform, m), ``F_base`` (N) and ``F_<support>`` (N)
        of each support the model names (a seated body's ``F_seat``, ``F_footrest``).

    Returns
    -------
    control.StateSpace
        With the model's name (``"."`` replaced by ``"_"``, see :func:`system_name`) and
        named states, inputs and outputs.

    Raises
    ------
    BiodynError
        For an unknown excitation, inputs of the other excitation (or a mix), an unknown or
        repeated signal name (the message lists the valid names), base excitation of a model
        with no spring or damper to ``"ground"``, or a support's input asked of a body that
        does not have that support moving on its own (``a_footrest`` of a standing body, or of a
        seated body whose footrest moves with the seat).

    Examples
    --------
    A 2 kg mass on 800 N/m: the static displacement per newton is 1/800 m and the
    acceleration feed-through is 1/m:

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)])
    >>> sys = to_statespace(osc, inputs="F_m", outputs=["x_m", "a_m"])
    >>> sys.state_labels, sys.input_labels, sys.output_labels
    (['x_m', 'v_m'], ['F_m'], ['x_m', 'a_m'])
    >>> bool(np.isclose(sys.dcgain()[0, 0], 1 / 800)), float(sys.D[1, 0])
    (True, 0.5)

    Without inputs or an excitation, the platform drives the body:

    >>> to_statespace(osc).input_labels
    ['a_base']
    """
    checked = checked_signals(model, excitation, inputs=inputs, outputs=outputs)
    excitation, names, (input_idx, output_idx) = checked["excitation"], checked["all"], checked["index"]
    n = model.n
    minv = 1.0 / np.diag(model.M)  # M is diagonal (point masses)
    stiff = minv[:, None] * model.K  # M⁻¹K
    damp = minv[:, None] * model.C  # M⁻¹C
    eye, zero = np.eye(n), np.zeros((n, n))
    a_matrix = np.block([[zero, eye], [-stiff, -damp]])
    displacement = np.hstack([eye, zero])
    velocity = np.hstack([zero, eye])
    acceleration = np.hstack([-stiff, -damp])

    if excitation == "force":
        forces = np.column_stack([model.force_vector(name) for name in names["inputs"]])  # n × m, N per unit
        b_matrix = np.vstack([np.zeros_like(forces), minv[:, None] * forces])
        c_matrix = np.vstack([displacement, velocity, acceleration])
        d_matrix = np.vstack([np.zeros_like(forces), np.zeros_like(forces), minv[:, None] * forces])
    else:
        a_matrix, b_matrix, c_matrix, d_matrix = _base_matrices(model, a_matrix, acceleration, displacement, checked)
    return control.ss(
        a_matrix,
        b_matrix[:, input_idx],
        c_matrix[output_idx, :],
        d_matrix[np.ix_(output_idx, input_idx)],
        name=system_name(model),
        states=names["states"],
        inputs=checked["inputs"],
        outputs=checked["outputs"],
    )


def _refuse_missing_support(model, inputs, available: list[str]) -> None:
    """A support's input asked of a body that does not have it on its own: say why, and how."""
    wanted = [inputs] if isinstance(inputs, str) else list(inputs or [])
    for name in wanted:
        if isinstance(name, str) and name.startswith("a_") and name != "a_base" and name not in available:
            support = name[2:]
            supports, _ = support_names(model)
            if support in supports:
                reason = (
                    f"this body's {support} moves with the platform (one input a_base); build it with its "
                    f"{support} separate, e.g. seated_model(footrest='separate'), for an input {name}"
                )
            else:
                reason = (
                    f"model {model.name!r} has no {support}, so it has no input {name} "
                    f"(its inputs: {available}); a seated body has one: seated_model(footrest='separate')"
                )
            raise BiodynError("inputs", name, reason)


def _base_matrices(model, a_body: np.ndarray, acceleration: np.ndarray, displacement: np.ndarray, checked: dict):
    """``A, B, C, D`` under base excitation, with the supports' forces and any separate supports.

    ``z'' = −M⁻¹K z − M⁻¹C z' − 1 a_base + M⁻¹(k_s w_s + c_s w_s')``, so ``a = z'' + a_base``
    has no feed-through; ``w_s'' = a_s − a_base`` for each separate support ``s``.
    """
    n = model.n
    supports, separate = support_names(model)
    vectors = checked["vectors"]
    m = len(separate)
    minv = 1.0 / model.masses
    # the separate supports' coupling: columns of w_s, w_s' in the body's accelerations
    coupling = np.zeros((n, 2 * m))
    for j, s in enumerate(separate):
        coupling[:, 2 * j] = minv * vectors[s][0]
        coupling[:, 2 * j + 1] = minv * vectors[s][1]
    acceleration = np.hstack([acceleration, coupling])
    displacement = np.hstack([displacement, np.zeros((n, 2 * m))])
    a_matrix = np.zeros((2 * n + 2 * m, 2 * n + 2 * m))
    a_matrix[: 2 * n, : 2 * n] = a_body
    a_matrix[n : 2 * n, 2 * n :] = coupling
    b_matrix = np.zeros((2 * n + 2 * m, 1 + m))
    b_matrix[n : 2 * n, 0] = -1.0
    for j in range(m):
        a_matrix[2 * n + 2 * j, 2 * n + 2 * j + 1] = 1.0
        b_matrix[2 * n + 2 * j + 1, [0, 1 + j]] = (-1.0, 1.0)
    forces = {}
    for s, (k, c) in vectors.items():
        row = np.concatenate([-k, -c, np.zeros(2 * m)])  # −Σ (k z + c z') through the support's elements
        if s in separate:
            j = separate.index(s)
            row[2 * n + 2 * j : 2 * n + 2 * j + 2] = (k.sum(), c.sum())  # + Σ (k w + c w')
        forces[s] = row
    base_force = model.masses @ acceleration - sum((forces[s] for s in separate), np.zeros(2 * n + 2 * m))
    c_matrix = np.vstack([acceleration, displacement, base_force[None, :], *(forces[s][None, :] for s in supports)])
    d_matrix = np.zeros((c_matrix.shape[0], 1 + m))
    d_matrix[2 * n, 0] = getattr(model, "base_mass", 0.0)  # the mass riding on the platform
    return a_matrix, b_matrix, c_matrix, d_matrix
