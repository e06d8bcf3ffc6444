"""The seated body: the thesis's 15 segments in the sitting posture, on a seat and a footrest.

The same 31 measurements (Table 4.1; they include the seated height L5 and the seated knee
height L23) and the same 15 ellipsoidal segments as the standing body
(:func:`~biodyn_ctrl.body.standing.standing_model`): the same masses (eq. 4.3), inertias
(eq. 4.4), segment stiffness (eqs. 4.2, 4.6), dashpots (eq. 5.1) and series rule (section 4.4),
the same dof names and input groups, arranged as a person sits erect on a flat rigid seat:

=====================  ==================================  =====================================
element                joins                               stiffness (N/m)
=====================  ==================================  =====================================
K1, K2 (neck)          head–neck, neck–upper torso         ``2 S_a S_b/(S_a + S_b)``, unchanged
K3, K8 (spine)         upper–central, central–lower torso  unchanged
K4–K7 (arms)           shoulders, elbows (arms hang)       unchanged
K9, K10 (pelvis)       lower torso–thigh (hip)             ``2 S_lt S⊥/(S_lt + S⊥)``
K11, K12 (legs)        thigh–lower leg (knee)              ``2 S⊥ S_ll/(S⊥ + S_ll)``
K13, K14 (legs)        lower leg–foot (ankle)              unchanged
K15, K16 (legs)        foot–footrest                       ``2 S_foot``, unchanged
K17 (pelvis)           lower torso–seat (buttocks)         ``2 S_lt^c``, **new**
K18, K19 (pelvis)      thigh–seat                          ``2 S⊥^c``, **new**
K20, K21 (backrest)    upper, central torso–backrest       ``(E_b/3) π a c / b``, not calibrated
=====================  ==================================  =====================================

* **Unchanged** (the same numbers as the standing body's, tested): the segments loaded along
  their own vertical axis as in standing — head, neck, the three torso segments, the hanging
  arms, the vertical lower legs (their length, the seated knee height L23 less the ankle
  height L29, is already the thesis's) and the feet — and the feet's support ``2 S_foot``.
* **The thigh lies horizontal**, so it carries vertical load across its diameter: eq. 4.6
  with the loading axis along its radius ``a``, the sections normal to it of semi-axes ``b``
  and ``c``: ``S⊥ = E π b c / (a ln((2 − t)/t))`` (``0.857524 E c`` for a round thigh,
  ``t = 0.05``). Nothing but the orientation of eq. 4.6 changes; it enters the series rule at
  the hip and at the knee.
* **The seat contact is the new stiffness.** The pelvis rests on the seat through the lower
  half of the lower torso, ``2 S_lt^c``, exactly as a standing foot rests on the ground through
  its lower half (K15 = ``2 S_foot``); each thigh through its lower half across its diameter,
  ``2 S⊥^c``. Its value is eq. 4.6 — modulus × contact area / effective thickness — with the
  area and thickness from the measurements and the modulus ``contact_modulus``, by default the
  segment's own ``E``, so that no number enters that the thesis does not give.
* **The backrest** (``backrest=True``) shears the soft tissue of the back of the upper and
  central torso: a layer of shear modulus ``E_b/3`` (incompressible tissue), area ``π a c``
  (the segment's frontal section) and thickness ``b`` (its half depth), ``E_b`` the
  ``backrest_modulus`` (default the contact's). **Not calibrated**: no measured curve of a body
  against a backrest was read, and this vertical shear element does not reproduce the one
  backrest number that was (``docs/models.md``); do not design with it.

Seat, footrest and backrest are elements to the network's ``"ground"``: by default
(``footrest="base"``) one rigid platform ``a_base``, the condition of the standard's data.
``metadata["supports"]`` names the elements of each support, so that the state space gives the
force at each (``F_seat``, ``F_footrest``); ``footrest="separate"`` drives the footrest by its
own acceleration ``a_footrest`` (:func:`biodyn_ctrl.to_statespace`), ``footrest="none"`` lets
the lower legs hang.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from biodyn_ctrl.body.anthropometry import Subject
from biodyn_ctrl.body.network import GROUND, LumpedModel
from biodyn_ctrl.body.segment_formulas import positive_value, truncated_ellipsoid_stiffness
from biodyn_ctrl.body.segments import SegmentParameters, body_segments, segment_properties, subject_and_parameters
from biodyn_ctrl.body.standing import DOF_KIND, DOFS, INPUT_GROUPS, THESIS_CITATION
from biodyn_ctrl.body.tissue_damping import STANDING_GROUPS, with_group_damping
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import WHOLE_BODY_BAND_HZ

__all__ = [
    "FOOTRESTS",
    "SEATED_DAMPING",
    "SEATED_GROUPS",
    "SeatedModel",
    "seated_model",
    "seated_element_groups",
    "seated_elements",
    "seated_spring_values",
    "seated_dashpot_values",
    "across_stiffness",
]

#: How the feet are supported.
FOOTRESTS = ("base", "separate", "none")
#: The kinds of damping :func:`seated_model` builds (modal or Rayleigh: ``model.with_damping``).
SEATED_DAMPING = ("dashpot", "group")

#: Connections between masses, K1–K14, numbered as in the standing body.
_INNER = (
    ("K1", "head", "neck"),
    ("K2", "neck", "upper_torso"),
    ("K3", "upper_torso", "central_torso"),
    ("K4", "upper_torso", "right_upper_arm"),
    ("K5", "upper_torso", "left_upper_arm"),
    ("K6", "right_upper_arm", "right_lower_arm"),
    ("K7", "left_upper_arm", "left_lower_arm"),
    ("K8", "central_torso", "lower_torso"),
    ("K9", "lower_torso", "right_upper_leg"),
    ("K10", "lower_torso", "left_upper_leg"),
    ("K11", "right_upper_leg", "right_lower_leg"),
    ("K12", "left_upper_leg", "left_lower_leg"),
    ("K13", "right_lower_leg", "right_foot"),
    ("K14", "left_lower_leg", "left_foot"),
)
#: Elements to a support: (label, dof, support).
_FOOTREST = (("K15", "right_foot", "footrest"), ("K16", "left_foot", "footrest"))
_SEAT = (("K17", "lower_torso", "seat"), ("K18", "right_upper_leg", "seat"), ("K19", "left_upper_leg", "seat"))
_BACKREST = (("K20", "upper_torso", "backrest"), ("K21", "central_torso", "backrest"))

#: The tissue group of every element of the seated body (:mod:`biodyn_ctrl.body.tissue_damping`).
SEATED_GROUPS = {
    **STANDING_GROUPS,
    "K17": "pelvis",
    "K18": "pelvis",
    "K19": "pelvis",
    "K20": "backrest",
    "K21": "backrest",
}


def seated_elements(footrest: str = "base", backrest: bool = False) -> list[tuple[str, str, str | None, str]]:
    """``(node_a, node_b, support or None, label)`` of every spring, in label order.

    Examples
    --------
    >>> seated_elements()[-1]
    ('left_upper_leg', 'ground', 'seat', 'K19')
    """
    rows = [(a, b, None, label) for label, a, b in _INNER]
    if footrest != "none":
        rows += [(dof, GROUND, support, label) for label, dof, support in _FOOTREST]
    rows += [(dof, GROUND, support, label) for label, dof, support in _SEAT]
    if backrest:
        rows += [(dof, GROUND, support, label) for label, dof, support in _BACKREST]
    return rows


def seated_element_groups(footrest: str = "base", backrest: bool = False) -> dict[str, str]:
    """The tissue group of each spring of a seated body with these supports.

    Examples
    --------
    >>> sorted(set(seated_element_groups().values()))
    ['arms', 'legs', 'neck', 'pelvis', 'spine']
    """
    return {label: SEATED_GROUPS[label] for *_, label in seated_elements(footrest, backrest)}


def across_stiffness(a: float, b: float, c: float, modulus: float, truncation: float = 0.05) -> float:
    """Eq. 4.6 for a segment loaded across its long axis ``c`` (a thigh on a seat), N/m.

    The loading axis is the horizontal semi-axis ``a`` and the sections normal to it are
    ellipses of semi-axes ``b`` and ``c``: ``S⊥ = E π b c / (a ln((2 − t)/t))``.

    Examples
    --------
    For a round segment ``S⊥ = 0.857524 E c`` (π/ln 39 = 0.857524):

    >>> round(across_stiffness(0.06, 0.06, 0.2, 1e6) / (0.857524 * 1e6 * 0.2), 5)
    1.0
    """
    return truncated_ellipsoid_stiffness(b, c, a, modulus, truncation)


class SeatedModel(LumpedModel):
    """A :class:`~biodyn_ctrl.LumpedModel` of the seated body that remembers how it was built.

    Attributes
    ----------
    subject : Subject
    segments : dict of kind to Segment
        The eq. 4.3–5.2 segments (masses, axes, eq. 5.1 dashpots).
    parameters : SegmentParameters
    footrest : str
        One of :data:`FOOTRESTS`.
    backrest : bool
    supports : dict of str to tuple of str
        The labels of the springs to each support the body touches (``seat``, ``footrest``,
        ``backrest``); also in ``metadata["supports"]``, which model files keep.
    stiffness : dict
        ``{"across_upper_leg": S⊥, "contact": {"lower_torso": S, "upper_leg": S}}`` in N/m.
    frequency_band_hz : tuple of float
        0.5–80 Hz, the whole-body band of ISO 2631-1.
    """

    frequency_band_hz: tuple[float, float] = WHOLE_BODY_BAND_HZ
    subject: Subject | None = None
    segments: dict | None = None
    parameters: SegmentParameters | None = None
    footrest: str = "base"
    backrest: bool = False
    supports: dict | None = None
    stiffness: dict | None = None

    def element_groups(self) -> dict[str, str]:
        """The tissue group of each spring label (:mod:`biodyn_ctrl.body.tissue_damping`)."""
        return seated_element_groups(self.footrest, self.backrest)

    def dashpots(self, segments: Mapping) -> list[tuple]:
        """Eq. 5.1 dashpots ``(node, node, N·s/m, "C<i>")`` from the segments' β.

        Between masses by the series rule ``2 β_a β_b/(β_a + β_b)`` (Table 4.6); to a support
        ``2 β`` of the segment whose half rests on it (as C15 = ``2 β_foot``), the segment's
        β reused for that half (the thigh's too: eq. 5.1 knows no direction).
        """
        beta = {dof: segments[DOF_KIND[dof]].damping for dof in DOFS}
        values = seated_dashpot_values(beta, self.footrest, self.backrest)
        return [
            (a, b, value, "C" + label[1:])
            for (a, b, _, label), value in zip(seated_elements(self.footrest, self.backrest), values)
        ]


def _modulus(field: str, value) -> float | None:
    return None if value is None else float(positive_value(field, value, "Pa"))


def _check_options(footrest, damping, backrest, damping_ratio, backrest_modulus) -> None:
    if footrest not in FOOTRESTS:
        raise BiodynError("footrest", footrest, f"unknown; use one of {list(FOOTRESTS)}")
    if damping not in SEATED_DAMPING:
        raise BiodynError(
            "damping",
            damping,
            f"unknown kind of damping for the seated body; use one of {list(SEATED_DAMPING)} "
            "(modal or Rayleigh: model.with_damping(...))",
        )
    if not isinstance(backrest, bool):
        raise BiodynError("backrest", backrest, "must be True or False")
    if damping == "dashpot" and damping_ratio is not None:
        raise BiodynError(
            "damping_ratio",
            damping_ratio,
            "the eq. 5.1 dashpots follow from the segments; for ratios use damping='group'",
        )
    if backrest_modulus is not None and not backrest:
        raise BiodynError("backrest_modulus", backrest_modulus, "applies to a backrest; give backrest=True")


def seated_spring_values(
    properties: Mapping,
    parameters: SegmentParameters,
    footrest: str = "base",
    backrest: bool = False,
    contact=None,
    back=None,
) -> tuple[list, dict]:
    """The stiffness in N/m of each spring of :func:`seated_elements`, in order, and the stiffnesses behind them.

    Parameters
    ----------
    properties : dict
        :func:`~biodyn_ctrl.body.segments.segment_properties` of one subject (numbers) or of
        many (arrays of shape ``(n,)``): the one formula for both.
    parameters : SegmentParameters
    footrest, backrest
        As :func:`seated_model`.
    contact, back : float, optional
        ``contact_modulus`` and ``backrest_modulus`` in Pa.

    Returns
    -------
    values : list
        One number (or array) per spring.
    stiffness : dict
        ``{"across_upper_leg": S⊥, "contact": {"lower_torso": S, "upper_leg": S}}`` in N/m.
    """
    t = parameters.truncation
    thigh = properties["upper_leg"]
    across = across_stiffness(thigh["a"], thigh["b"], thigh["c"], parameters.modulus_of("upper_leg"), t)
    per_dof = {dof: across if DOF_KIND[dof] == "upper_leg" else properties[DOF_KIND[dof]]["stiffness"] for dof in DOFS}
    pelvis = properties["lower_torso"]
    contact_lt = (
        pelvis["stiffness"]
        if contact is None
        else truncated_ellipsoid_stiffness(pelvis["a"], pelvis["b"], pelvis["c"], contact, t)
    )
    contact_ul = across if contact is None else across_stiffness(thigh["a"], thigh["b"], thigh["c"], contact, t)
    to_support = {
        "lower_torso": 2.0 * contact_lt,
        "right_upper_leg": 2.0 * contact_ul,
        "left_upper_leg": 2.0 * contact_ul,
        "right_foot": 2.0 * properties["foot"]["stiffness"],
        "left_foot": 2.0 * properties["foot"]["stiffness"],
    }
    for dof in ("upper_torso", "central_torso"):
        s = properties[dof]
        modulus = back if back is not None else contact if contact is not None else parameters.modulus_of(dof)
        to_support[dof] = modulus / 3.0 * math.pi * s["a"] * s["c"] / s["b"]
    values = [
        to_support[a] if b == GROUND else 2.0 * per_dof[a] * per_dof[b] / (per_dof[a] + per_dof[b])
        for a, b, _, _ in seated_elements(footrest, backrest)
    ]
    return values, {"across_upper_leg": across, "contact": {"lower_torso": contact_lt, "upper_leg": contact_ul}}


def seated_dashpot_values(beta: Mapping, footrest: str = "base", backrest: bool = False) -> list:
    """Eq. 5.1 dashpots in N·s/m beside each spring of :func:`seated_elements`, from each dof's β (numbers or arrays).

    Between masses by the series rule ``2 β_a β_b/(β_a + β_b)``; to a support ``2 β``.
    """
    return [
        2.0 * beta[a] if b == GROUND else 2.0 * beta[a] * beta[b] / (beta[a] + beta[b])
        for a, b, _, _ in seated_elements(footrest, backrest)
    ]


def _springs(subject, parameters, footrest, backrest, contact, back) -> tuple[list[tuple], dict]:
    """The springs ``(a, b, N/m, label)`` and the stiffnesses behind them."""
    values, stiffness = seated_spring_values(
        segment_properties(subject, parameters), parameters, footrest, backrest, contact, back
    )
    springs = [
        (a, b, float(value), label) for (a, b, _, label), value in zip(seated_elements(footrest, backrest), values)
    ]
    bad = [label for *_, value, label in springs if not (math.isfinite(value) and value > 0.0)]
    if bad:
        raise BiodynError("elastic_modulus", parameters.modulus(), f"leads to {bad[0]} out of the range of a float")
    stiffness = {
        "across_upper_leg": float(stiffness["across_upper_leg"]),
        "contact": {k: float(v) for k, v in stiffness["contact"].items()},
    }
    return springs, stiffness


def seated_model(
    subject: Subject | None = None,
    *,
    backrest: bool = False,
    damping: str = "dashpot",
    footrest: str = "base",
    damping_ratio=None,
    contact_modulus: float | None = None,
    backrest_modulus: float | None = None,
    **parameters,
) -> SeatedModel:
    """The 15-mass seated body computed from a subject through the thesis's equations.

    Parameters
    ----------
    subject : Subject, optional
        Default: the 50th-percentile US male preset, 68.44 kg.
    backrest : bool
        Add the back's contact with a backrest (K20, K21; not calibrated).
    damping : {"dashpot", "group"}
        ``"dashpot"`` (default): the thesis's eq. 5.1 dashpots by the series rule (ζ ≈ 0.001,
        as the standing thesis body); ``"group"``: a dashpot beside every spring with a damping
        ratio per tissue group at 5 Hz (:mod:`biodyn_ctrl.body.tissue_damping`),
        ``damping_ratio`` one number or ``{group: ζ}``. Modal or Rayleigh damping:
        :meth:`~biodyn_ctrl.LumpedModel.with_damping`.
    footrest : {"base", "separate", "none"}
        ``"base"`` (default): the feet on a footrest moving with the seat, one input
        ``a_base``; ``"separate"``: the same body, its footrest driven by its own input
        ``a_footrest`` (feet on the floor under a suspension seat, :func:`biodyn_ctrl.mount`);
        ``"none"``: the lower legs hang (no K15, K16).
    damping_ratio : float or mapping, optional
        For ``damping="group"`` only.
    contact_modulus : float, optional
        ``E`` in Pa of the tissue on the seat (K17–K19); default the segment's own ``E``.
    backrest_modulus : float, optional
        ``E`` in Pa of the back's tissue against the backrest (its shear modulus is a third of
        it); default ``contact_modulus``, else the torso segment's own ``E``. Not calibrated.
    **parameters
        Fields of :class:`~biodyn_ctrl.SegmentParameters` (``elastic_modulus``, ``moduli``,
        ``truncation``, ``viscosity``, ``clearance``, ``piston_length``, ``geometry`` …).

    Returns
    -------
    SeatedModel

    Raises
    ------
    BiodynError
        For a subject whose seated measurements contradict each other (refused by
        :class:`~biodyn_ctrl.Subject` itself), an unknown footrest, damping or parameter, a
        damping ratio where the kind takes none (or none where it needs one), or any bad value.

    Examples
    --------
    >>> body = seated_model()
    >>> body.n, round(body.total_mass, 6), body.supports["seat"]
    (15, 68.44, ('K17', 'K18', 'K19'))
    >>> import biodyn_ctrl as bd
    >>> round(float(bd.apparent_mass(body, [0.0]).amplitude("F_base")[0]), 6)
    68.44
    """
    _check_options(footrest, damping, backrest, damping_ratio, backrest_modulus)
    subject, segment_parameters = subject_and_parameters(subject, parameters, "contact_modulus, backrest_modulus")
    contact = _modulus("contact_modulus", contact_modulus)
    back = _modulus("backrest_modulus", backrest_modulus)
    segments = body_segments(subject, segment_parameters)
    springs, stiffness = _springs(subject, segment_parameters, footrest, backrest, contact, back)
    rows = seated_elements(footrest, backrest)
    supports = {
        name: [label for *_, support, label in rows if support == name]
        for name in ("seat", "footrest", "backrest")
        if any(support == name for *_, support, _ in rows)
    }
    metadata = {
        "posture": "seated",
        "footrest": footrest,
        "backrest": backrest,
        "supports": supports,
        "contact_modulus": contact,
        "backrest_modulus": back,
    }
    if footrest == "separate":
        metadata["separate_supports"] = ["footrest"]
    sides = "with a backrest" if backrest else "no backrest"
    model = SeatedModel(
        {dof: segments[DOF_KIND[dof]].mass for dof in DOFS},
        springs,
        [],
        input_groups=INPUT_GROUPS,
        name="seated",
        description=f"15-mass seated model of {subject.name}, the thesis's segments sitting ({sides}, "
        f"footrest {footrest})",
        source=THESIS_CITATION,
        metadata=metadata,
    )
    model.subject, model.segments, model.parameters = subject, segments, segment_parameters
    model.footrest, model.backrest, model.stiffness = footrest, backrest, stiffness
    model.supports = {key: tuple(value) for key, value in supports.items()}
    if damping == "group":
        return with_group_damping(model, damping_ratio)
    return model.replaced(dampers=model.dashpots(segments), metadata={**metadata, "damping": {"kind": "dashpot"}})
