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
"""

from __future__ import annotations

from dataclasses import dataclass

from biodyn_ctrl.errors import BiodynError

__all__ = ["GROUND", "NETWORK_ATTRIBUTES", "Element", "is_model", "check_model"]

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
