"""The 15-mass seated body of many subjects at once: stacks of mass, stiffness and damping matrices.

The same body as :func:`~biodyn_ctrl.body.seated.seated_model` on a rigid seat with the feet
on a footrest moving with it (``footrest="base"``, no backrest: its calibrated condition), from
the same formulas — the segments (:func:`~biodyn_ctrl.body.segments.segment_properties`), the
seated springs (:func:`~biodyn_ctrl.body.seated.seated_spring_values`) and dashpots
(:func:`~biodyn_ctrl.body.seated.seated_dashpot_values`, or a dashpot beside every spring by
tissue group, :func:`~biodyn_ctrl.body.tissue_damping.group_damping_factors`) — evaluated on
arrays of subjects and assembled as ``K = Σ_e k_e b_e b_eᵀ``
(:func:`~biodyn_ctrl.body.stacks.standing_stacks.element_templates`).

The seated body is left/right symmetric like the standing one, so the same mirror bases
(:func:`~biodyn_ctrl.body.stacks.standing_stacks.checked_mirror_bases`) split its motions.
"""

from __future__ import annotations

import numpy as np

from biodyn_ctrl.body.seated import seated_dashpot_values, seated_element_groups, seated_elements, seated_spring_values
from biodyn_ctrl.body.segments import SegmentParameters, segment_properties
from biodyn_ctrl.body.stacks.standing_stacks import StandingStack, element_templates
from biodyn_ctrl.body.stacks.subject_batches import SubjectBatch
from biodyn_ctrl.body.standing import DOF_KIND, DOFS
from biodyn_ctrl.body.tissue_damping import check_group_ratios, group_damping_factors
from biodyn_ctrl.errors import BiodynError

__all__ = ["seated_stack"]


def seated_stack(batch: SubjectBatch, parameters: SegmentParameters | None = None, damping_ratio=None) -> StandingStack:
    """The seated bodies of every subject of ``batch``, as :func:`seated_model` builds each.

    Parameters
    ----------
    batch : SubjectBatch
        ``n`` subjects.
    parameters : SegmentParameters, optional
        As for :func:`seated_model`; numeric fields may be arrays of shape ``(n,)``.
    damping_ratio : float or mapping, optional
        None (default): the eq. 5.1 dashpots (``damping="dashpot"``). Else ``damping="group"``
        with this ratio at 5 Hz (one number, or ``{group: ζ}`` for neck, spine, arms, pelvis, legs).

    Returns
    -------
    StandingStack
        Of the seated body (the same fields: dofs, masses, K, C, segments).

    Raises
    ------
    BiodynError
        For a spring out of the range of a float, or a bad damping ratio.

    Examples
    --------
    >>> from biodyn_ctrl.body.anthropometry import Subject
    >>> from biodyn_ctrl.body.seated import seated_model
    >>> stack = seated_stack(SubjectBatch.from_subjects([Subject.us_male_50th()]))
    >>> bool(np.allclose(stack.K[0], seated_model().K, rtol=1e-13)), bool(np.allclose(stack.C[0], seated_model().C))
    (True, True)
    """
    parameters = SegmentParameters() if parameters is None else parameters
    properties = segment_properties(batch, parameters)
    n = len(batch)
    rows = seated_elements()
    values, _ = seated_spring_values(properties, parameters)
    k_values = np.column_stack([np.broadcast_to(value, (n,)) for value in values])
    bad = ~np.isfinite(k_values) | (k_values <= 0.0)
    if np.any(bad):
        subject, element = np.argwhere(bad)[0]
        raise BiodynError(
            "elastic_modulus", parameters.modulus(), f"leads to {rows[element][3]} of subject {subject} out of range"
        )
    if damping_ratio is None:
        beta = {dof: np.broadcast_to(properties[DOF_KIND[dof]]["damping"], (n,)) for dof in DOFS}
        c_values = np.column_stack(seated_dashpot_values(beta))
    else:
        groups = seated_element_groups()
        ratios = check_group_ratios(damping_ratio, list(dict.fromkeys(groups.values())))
        c_values = k_values * np.array(group_damping_factors([label for *_, label in rows], groups, ratios))
    masses = np.column_stack([np.broadcast_to(properties[DOF_KIND[dof]]["mass"], (n,)) for dof in DOFS])
    templates = element_templates(DOFS, [(a, b) for a, b, _, _ in rows])
    K = np.einsum("ne,eij->nij", k_values, templates)
    C = np.einsum("ne,eij->nij", c_values, templates)
    return StandingStack(DOFS, masses, K, C, properties)
