"""The parts every lumped network is made of: the ground node, two-terminal elements, and what counts as a network.

:class:`Element` is one spring or dashpot between two nodes; :data:`GROUND` is the fixed
reference node (the floor, or the vibrating platform under base excitation). :func:`is_model`
is the one test of "is this a mechanical network?" (masses, ``M``, ``K``, ``C``) and
:func:`check_model` the one refusal of anything else: they ask for the attributes a network
has, not for a class, so the modules that read and write networks
(:mod:`~biodyn_ctrl.body.model_files`, :mod:`~biodyn_ctrl.body.damping_options`,
:mod:`~biodyn_ctrl.body.normal_modes`) need not import :class:`~biodyn_ctrl.LumpedModel`. A
module that takes a network *or* a python-control system calls
:func:`biodyn_ctrl.dynamics.systems.as_system` instead, which uses :func:`is_model`.
:func:`support_names` and :func:`support_vectors` read which elements join the body to each
support (a seated body's seat and footrest) from a network's ``metadata["supports"]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import check_signal_name

__all__ = ["GROUND", "NETWORK_ATTRIBUTES", "Element", "is_model", "check_model", "support_names", "support_vectors"]

#: Name of the fixed reference node (the floor or the vibrating platform).
GROUND = "ground"

#: What a mechanical network offers: its dofs and masses, the matrices ``M``, ``K``, ``C`` and its force inputs.
NETWORK_ATTRIBUTES = ("M", "K", "C", "dofs", "masses", "force_inputs")


@dataclass(frozen=True)
class Element:
    """A massless two-terminal element (spring or dashpot) of a lumped network.

    Parameters
    ----------
    node_a, node_b : str
        The connected nodes: mass names or ``"ground"``.
    value : float
        Stiffness in N/m or damping coefficient in N·s/m.
    label : str
        A designation such as ``"K15"``; empty when none was given.
    """

    node_a: str
    node_b: str
    value: float
    label: str = ""


def is_model(obj) -> bool:
    """Whether ``obj`` is a mechanical network: it has every one of :data:`NETWORK_ATTRIBUTES`.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> is_model(LumpedModel({"m": 1.0}, [("m", "ground", 1.0)])), is_model("body.yaml")
    (True, False)
    """
    return all(hasattr(obj, name) for name in NETWORK_ATTRIBUTES)


def check_model(model, field: str = "model") -> None:
    """Refuse anything that is not a mechanical model (a LumpedModel: masses, ``M``, ``K``, ``C``).

    Raises
    ------
    BiodynError
        Naming ``field`` and the type given.

    Examples
    --------
    >>> check_model("body.yaml")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: model = 'str': must be a biodyn_ctrl.LumpedModel (e.g. bd.standing_model()); read a model file with LumpedModel.from_file
    """
    if not is_model(model):
        raise BiodynError(
            field,
            type(model).__name__,
            "must be a biodyn_ctrl.LumpedModel (e.g. bd.standing_model()); "
            "read a model file with LumpedModel.from_file",
        )


def _members(label: str) -> set[str]:
    """The element numbers behind a label: ``"K17"`` -> ``{"17"}``, ``"K18+K19"`` -> ``{"18", "19"}``."""
    return {part[1:] for part in label.split("+") if len(part) > 1}


def support_names(model) -> tuple[list[str], list[str]]:
    """``(supports, separate supports)`` a model names in its metadata (see the module notes).

    Raises
    ------
    BiodynError
        For supports that are not a mapping of names to element labels, or a separate support
        that is not among them.

    Examples
    --------
    >>> from biodyn_ctrl.body.seated import seated_model
    >>> support_names(seated_model(footrest="separate"))
    (['seat', 'footrest'], ['footrest'])
    """
    metadata = getattr(model, "metadata", None) or {}
    supports = metadata.get("supports") or {}
    separate = list(metadata.get("separate_supports") or [])
    if not isinstance(supports, dict) or not all(
        isinstance(k, str) and isinstance(v, list) and v for k, v in supports.items()
    ):
        raise BiodynError("metadata['supports']", supports, "must map each support's name to its springs' labels")
    for name in separate:
        if name not in supports:
            raise BiodynError(
                "metadata['separate_supports']", name, f"is not a support; the supports are {list(supports)}"
            )
    for name in list(supports) + separate:
        check_signal_name("metadata['supports']", name)
    return list(supports), separate


def support_vectors(model, support: str) -> tuple[np.ndarray, np.ndarray]:
    """Stiffness (N/m) and damping (N·s/m) from each dof to one support, shape ``(n,)`` each.

    Examples
    --------
    >>> from biodyn_ctrl.body.seated import seated_model
    >>> k, c = support_vectors(seated_model(), "seat")
    >>> int(np.count_nonzero(k))   # the pelvis and the two thighs
    3
    """
    labels = model.metadata["supports"][support]
    numbers = set().union(*(_members(label) for label in labels))
    found: set[str] = set()
    k, c = np.zeros(model.n), np.zeros(model.n)
    for vector, elements in ((k, model.springs), (c, model.dampers)):
        for element in elements:
            if GROUND in (element.node_a, element.node_b) and element.label and _members(element.label) <= numbers:
                vector[model.index(element.node_a if element.node_b == GROUND else element.node_b)] += element.value
                found |= _members(element.label)
    if found != numbers:
        raise BiodynError(
            f"metadata['supports'][{support!r}]", labels, "names elements the model has no element to 'ground' for"
        )
    return k, c
