"""The body a population study builds for each subject: a name of the model library, or a callable.

=======================  =====================================================================
``model=``               the body of each subject
=======================  =====================================================================
``"standing"``           :func:`~biodyn_ctrl.standing_model` (the thesis's equations, eq. 5.1 dashpots)
``"thesis"``             the same: the thesis's body for a subject is its equations (its printed
                         tables are one subject's and do not follow from them, ``docs/reproduction.md``)
``"calibrated"``         ``calibrated_model(subject)``: standing, dashpots by tissue group
``"seated"``             :func:`~biodyn_ctrl.seated_model` (rigid seat and footrest, eq. 5.1 dashpots)
``"calibrated_seated"``  ``calibrated_model(subject, posture="seated")``
``build``                any callable ``build(subject) -> LumpedModel`` with the 15 dofs of these bodies
=======================  =====================================================================

The named bodies are built as stacks of matrices for a whole chunk of subjects
(:mod:`biodyn_ctrl.body.stacks`); the calibrated ones apply the same stored values to every
subject (:func:`~biodyn_ctrl.studies.calibration.calibrated_settings`). A callable is called
once per subject, in a Python loop: as fast as it is, no faster.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from biodyn_ctrl.body.network import LumpedModel
from biodyn_ctrl.body.segments import SegmentParameters
from biodyn_ctrl.body.stacks.seated_stacks import seated_stack
from biodyn_ctrl.body.stacks.standing_stacks import standing_stack
from biodyn_ctrl.body.stacks.subject_batches import SubjectBatch
from biodyn_ctrl.body.standing import DOFS
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.studies.calibration import calibrated_settings

__all__ = ["POPULATION_MODELS", "PopulationBody", "population_body", "BodyStack", "body_stack"]

#: The named bodies and what each is, as tables and plots say it.
POPULATION_MODELS = {
    "standing": "standing_model(subject): the thesis's equations, eq. 5.1 dashpots",
    "thesis": "the thesis's equations for each subject (as 'standing'), eq. 5.1 dashpots",
    "calibrated": "calibrated_model(subject): standing, dashpots by tissue group, apparent-mass peak at 5.5 Hz",
    "seated": "seated_model(subject): rigid seat and footrest, eq. 5.1 dashpots",
    "calibrated_seated": "calibrated_model(subject, posture='seated'): fitted to ISO 5982 and Fairley & Griffin",
}
_POSTURE = {"calibrated": "standing", "calibrated_seated": "seated"}


@dataclass(frozen=True)
class PopulationBody:
    """Which body a population builds (picklable, for Dask workers).

    Attributes
    ----------
    name : str
        A key of :data:`POPULATION_MODELS`, or ``"build: <the callable's name>"``.
    description : str
    seated : bool
        The seated body's stack rather than the standing one's (named bodies).
    fixed : dict
        Segment parameters the named body sets itself (the calibrated moduli).
    damping_ratio : dict or None
        Tissue-group damping ratios (the calibrated bodies), else the eq. 5.1 dashpots.
    build : callable or None
        The callable, for ``model=build``.
    """

    name: str
    description: str
    seated: bool = False
    fixed: dict = field(default_factory=dict)
    damping_ratio: dict | None = None
    build: Callable | None = None


def population_body(model, parameters: dict, stiffness_rule: str) -> PopulationBody:
    """The body ``model=`` names, its options checked against it before any work.

    Raises
    ------
    BiodynError
        For an unknown name (the names listed), something neither a name nor a callable, or
        segment parameters or a stiffness rule that the body does not take (the calibrated
        bodies and a callable set their own; the seated body has its own spring rules).

    Examples
    --------
    >>> population_body("seated", {}, "series").seated
    True
    >>> try:
    ...     population_body("calibrate", {}, "series")
    ... except BiodynError as error:
    ...     print(str(error)[:65])
    model = 'calibrate': unknown body; did you mean 'calibrated'? use
    """
    names = list(POPULATION_MODELS)
    if callable(model) and not isinstance(model, str):
        label = getattr(model, "__qualname__", None) or type(model).__name__
        name = f"build: {getattr(model, '__module__', '') or ''}.{label}".replace(": .", ": ")
        _refuse_options(name, parameters, stiffness_rule, "the callable builds each body itself")
        return PopulationBody(name, "build(subject), called once per subject", build=model)
    if not isinstance(model, str) or model not in POPULATION_MODELS:
        raise BiodynError(
            "model",
            model,
            f"unknown body; {did_you_mean(model, names)}use one of {names} or a callable build(subject) -> LumpedModel",
        )
    seated = model in ("seated", "calibrated_seated")
    if model in _POSTURE:
        _refuse_options(model, parameters, stiffness_rule, "its moduli and damping come from its calibration file")
        fixed, ratios = calibrated_settings(_POSTURE[model])
        return PopulationBody(model, POPULATION_MODELS[model], seated, fixed, ratios)
    if seated and stiffness_rule != "series":
        raise BiodynError("stiffness_rule", stiffness_rule, "applies to the standing body; the seated one has its own")
    return PopulationBody(model, POPULATION_MODELS[model], seated)


def _refuse_options(name: str, parameters: dict, stiffness_rule: str, why: str) -> None:
    if parameters:
        first = sorted(parameters)[0]
        raise BiodynError(first, parameters[first], f"does not apply to model {name!r}: {why}")
    if stiffness_rule != "series":
        raise BiodynError("stiffness_rule", stiffness_rule, f"does not apply to model {name!r}: {why}")


@dataclass
class BodyStack:
    """The bodies of a chunk of subjects as stacks (SI units): masses ``(n, 15)``, K and C ``(n, 15, 15)``.

    ``base_mass`` ``(n,)``: mass riding on the base without a dof (a callable's models may have it).
    """

    masses: np.ndarray
    K: np.ndarray
    C: np.ndarray
    base_mass: np.ndarray


def body_stack(
    body: PopulationBody, batch: SubjectBatch, drawn: dict, geometry: str, stiffness_rule: str, first_row: int = 0
) -> BodyStack:
    """The bodies of every subject of ``batch``: stacked formulas for a name, a loop for a callable.

    ``drawn`` holds the segment parameters (numbers or arrays of shape ``(n,)``);
    ``first_row`` is the table row of the batch's first subject, named in errors.
    """
    n = len(batch)
    if body.build is not None:
        return _built(body, batch, first_row)
    parameters = SegmentParameters(geometry=geometry, **body.fixed, **drawn)
    if body.seated:
        stack = seated_stack(batch, parameters, body.damping_ratio)
    else:
        stack = standing_stack(batch, parameters, stiffness_rule, body.damping_ratio)
    return BodyStack(stack.masses, stack.K, stack.C, np.zeros(n))


def built_model(build: Callable, subject, row) -> LumpedModel:
    """``build(subject)``, checked: a :class:`LumpedModel` with the 15 dofs of the standing and seated bodies.

    Raises
    ------
    BiodynError
        Naming the subject's row (``row``) for a callable that raises or returns anything else.
    """
    where = f"model (subject {row})"
    try:
        model = build(subject)
    except Exception as exc:  # the user's code: any failure is reported against its subject
        raise BiodynError(where, getattr(build, "__name__", "build"), f"raised {type(exc).__name__}: {exc}") from None
    if not isinstance(model, LumpedModel):
        raise BiodynError(where, type(model).__name__, "build(subject) must return a LumpedModel")
    if sorted(model.dofs) != sorted(DOFS):
        raise BiodynError(
            where,
            model.name,
            f"has dofs {list(model.dofs)[:4]}…; a population needs the 15 dofs of the standing and seated bodies",
        )
    return model


def _built(body: PopulationBody, batch: SubjectBatch, first_row: int) -> BodyStack:
    n = len(batch)
    masses = np.empty((n, len(DOFS)))
    K = np.empty((n, len(DOFS), len(DOFS)))
    C = np.empty_like(K)
    base = np.empty(n)
    for i in range(n):  # a callable: one Python build per subject, as documented
        model = built_model(body.build, batch.subject(i), first_row + i)
        order = [model.index(dof) for dof in DOFS]
        masses[i] = model.masses[order]
        K[i] = model.K[np.ix_(order, order)]
        C[i] = model.C[np.ix_(order, order)]
        base[i] = model.base_mass
    return BodyStack(masses, K, C, base)
