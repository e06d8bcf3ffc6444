"""Physical damping by tissue group: a dashpot beside every spring, one damping ratio per group.

Every spring ``k`` of a body gets a dashpot in parallel (a Kelvin–Voigt element),

    c = 2 ζ_g k / ω_ref,      ω_ref = 2π f_ref,  f_ref = 5 Hz,

with ``ζ_g`` one number for the group ``g`` of tissue the spring belongs to. ``ζ_g`` is the
damping ratio that element would give a single mass oscillating on it at ``f_ref`` (5 Hz, the
principal whole-body resonance of seated people, Fairley & Griffin 1989); equivalently every
element of the group has the loss factor ``2 ζ_g`` at 5 Hz, or the retardation time
``c/k = ζ_g/(π f_ref)``. The groups (:data:`GROUPS`):

============  ===========================================================================
``neck``      head–neck and neck–upper torso (K1, K2)
``spine``     upper–central torso and central–lower torso (K3, K8)
``arms``      shoulders and elbows (K4–K7)
``pelvis``    the hips (K9, K10) and, seated, the buttock and thigh tissue on the seat (K17–K19)
``legs``      knees, ankles and the feet on their support (K11–K16)
``backrest``  seated with a backrest only: the back's tissue against it (K20, K21)
============  ===========================================================================

Because the dashpots sit exactly where the springs are, the damping matrix has an entry only
where an element joins two masses, unlike modal or Rayleigh damping
(:mod:`biodyn_ctrl.body.damping_options`), which tie every mass to every other. The modal
damping ratio this gives mode ``r`` rises with its frequency, ``ζ_r ≈ ζ_g f_r / 5 Hz`` for a
mode carried by one group: modes far above 5 Hz are over-damped.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from biodyn_ctrl.body.damping_options import check_ratio
from biodyn_ctrl.errors import BiodynError

__all__ = [
    "GROUPS",
    "REFERENCE_FREQUENCY_HZ",
    "STANDING_GROUPS",
    "check_group_ratios",
    "group_dashpots",
    "group_damping_factors",
    "with_group_damping",
]

#: The tissue groups, in the order of reports.
GROUPS = ("neck", "spine", "arms", "pelvis", "legs", "backrest")

#: ``f_ref`` in Hz at which ``ζ_g`` is the damping ratio of each element of group ``g``.
REFERENCE_FREQUENCY_HZ = 5.0

#: The group of each spring K1–K16 of the standing body (the thesis's Fig. 4.5).
STANDING_GROUPS = {
    "K1": "neck",
    "K2": "neck",
    "K3": "spine",
    "K8": "spine",
    "K4": "arms",
    "K5": "arms",
    "K6": "arms",
    "K7": "arms",
    "K9": "pelvis",
    "K10": "pelvis",
    "K11": "legs",
    "K12": "legs",
    "K13": "legs",
    "K14": "legs",
    "K15": "legs",
    "K16": "legs",
}


def check_group_ratios(ratios, groups: Sequence[str], field: str = "damping_ratio") -> dict[str, float]:
    """``{group: ζ}`` for exactly ``groups``: one number for all, or a mapping naming each.

    Parameters
    ----------
    ratios : float or mapping of str to float
        One ratio for every group, or one per group (every group of ``groups`` named).
    groups : sequence of str
        The groups the body has.
    field : str
        Named in errors.

    Returns
    -------
    dict of str to float

    Raises
    ------
    BiodynError
        For a missing or unknown group, or a ratio that is not finite and non-negative.

    Examples
    --------
    >>> check_group_ratios(0.3, ("neck", "spine"))
    {'neck': 0.3, 'spine': 0.3}
    """
    if ratios is None:
        raise BiodynError(field, None, f"group damping needs a ratio per group {list(groups)}, e.g. 0.3")
    if isinstance(ratios, Mapping):
        unknown = sorted(set(ratios) - set(groups))
        if unknown:
            raise BiodynError(
                f"{field}[{unknown[0]!r}]", ratios[unknown[0]], f"unknown group; this body has {list(groups)}"
            )
        missing = [g for g in groups if g not in ratios]
        if missing:
            raise BiodynError(field, dict(ratios), f"give a ratio for every group; missing {missing}")
        return {g: check_ratio(f"{field}[{g!r}]", ratios[g], below_one=False) for g in groups}
    ratio = check_ratio(field, ratios, below_one=False)
    return dict.fromkeys(groups, ratio)


def group_dashpots(
    springs: Sequence[tuple],
    element_groups: Mapping[str, str],
    ratios: Mapping[str, float],
    reference_hz: float = REFERENCE_FREQUENCY_HZ,
) -> list[tuple]:
    """One dashpot beside each spring: ``c = 2 ζ_g k / (2π f_ref)`` in N·s/m.

    Parameters
    ----------
    springs : sequence of tuple
        ``(node_a, node_b, k, label)`` with ``k`` in N/m and labels ``K<i>``.
    element_groups : mapping of str to str
        The group of each spring label.
    ratios : mapping of str to float
        ``ζ_g`` of each group (checked, e.g. by :func:`check_group_ratios`).
    reference_hz : float
        ``f_ref`` in Hz.

    Returns
    -------
    list of tuple
        ``(node_a, node_b, c, "C<i>")``, the dashpot of spring ``K<i>``.

    Raises
    ------
    BiodynError
        For a spring without a group, or a group without a ratio.

    Examples
    --------
    A spring of 1e5 N/m with ζ = 0.5 at 5 Hz: ``c = 2·0.5·1e5/(2π·5)``:

    >>> c = group_dashpots([("m", "ground", 1e5, "K1")], {"K1": "legs"}, {"legs": 0.5})[0][2]
    >>> round(c, 6) == round(1e5 / (2 * math.pi * 5), 6)
    True
    """
    factors = group_damping_factors([label for *_, label in springs], element_groups, ratios, reference_hz)
    return [
        (node_a, node_b, factor * k, "C" + label.removeprefix("K"))
        for (node_a, node_b, k, label), factor in zip(springs, factors)
    ]


def group_damping_factors(
    labels: Sequence[str],
    element_groups: Mapping[str, str],
    ratios: Mapping[str, float],
    reference_hz: float = REFERENCE_FREQUENCY_HZ,
) -> list[float]:
    """``c / k = 2 ζ_g / (2π f_ref)`` in s of each spring label: its dashpot is this times its stiffness.

    The one place the formula lives; :func:`group_dashpots` applies it to one body, the stacks
    of many bodies (:mod:`biodyn_ctrl.body.stacks`) to arrays of stiffnesses.

    Raises
    ------
    BiodynError
        For a label without a group, or a group without a ratio.

    Examples
    --------
    >>> [round(f * 2 * math.pi * 5, 12) for f in group_damping_factors(["K1"], {"K1": "neck"}, {"neck": 0.25})]
    [0.5]
    """
    omega = 2.0 * math.pi * reference_hz
    factors = []
    for label in labels:
        group = element_groups.get(label)
        if group is None or group not in ratios:
            raise BiodynError(
                "springs", label, f"has no damping group; the groups are {sorted(set(element_groups.values()))}"
            )
        factors.append(2.0 * ratios[group] / omega)
    return factors


def with_group_damping(model, damping_ratio, groups: Mapping[str, str] | None = None):
    """A new model with the same masses and springs and a dashpot beside every spring by group.

    Parameters
    ----------
    model : LumpedModel
        The standing or seated body (their ``element_groups()`` name each spring's group), or
        any model with ``groups`` given.
    damping_ratio : float or mapping of str to float
        ``ζ_g`` at 5 Hz: one for every group, or ``{group: ζ}`` for every group the body has.
    groups : mapping of str to str, optional
        The group of each spring label; default ``model.element_groups()``.

    Returns
    -------
    LumpedModel
        Of the class of ``model``, no damping matrix; ``metadata["damping"]`` is
        ``{"kind": "group", "damping_ratio": {group: ζ}, "reference_hz": 5.0}``.

    Raises
    ------
    BiodynError
        For a model whose springs have no groups, or a bad ratio.

    Examples
    --------
    >>> from biodyn_ctrl import standing_model
    >>> body = with_group_damping(standing_model(), 0.3)
    >>> body.metadata["damping"]["damping_ratio"]["legs"], len(body.dampers)
    (0.3, 16)
    """
    if groups is None:
        if not hasattr(model, "element_groups"):
            raise BiodynError(
                "model",
                getattr(model, "name", model),
                "its springs have no tissue groups; give groups={label: group} or use the standing or seated body",
            )
        groups = model.element_groups()
    springs = [(e.node_a, e.node_b, e.value, e.label) for e in model.springs]
    present = [g for g in GROUPS if g in set(groups.values())] + sorted(set(groups.values()) - set(GROUPS))
    ratios = check_group_ratios(damping_ratio, present)
    record = {"kind": "group", "damping_ratio": dict(ratios), "reference_hz": REFERENCE_FREQUENCY_HZ}
    return model.replaced(
        dampers=group_dashpots(springs, groups, ratios),
        damping_matrix=None,
        metadata={**model.metadata, "damping": record},
    )
