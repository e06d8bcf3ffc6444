"""The 15-mass standing model of many subjects at once: stacks of mass, stiffness and damping matrices.

The same model as :func:`~biodyn_ctrl.body.standing.standing_model` — the same segment
formulas (:func:`~biodyn_ctrl.body.segments.segment_properties`), the same spring rules
(:func:`~biodyn_ctrl.body.standing.connection_values`) and the same topology
(:data:`~biodyn_ctrl.body.standing.CONNECTIONS`) — evaluated on arrays of subjects, so that
``n`` models cost a few array operations instead of ``n`` Python builds. Each matrix is
assembled as ``K = Σ_e k_e b_e b_eᵀ`` with ``b_e`` the incidence vector of element ``e``
(``+1`` at one end, ``−1`` at the other, nothing at the ground), which is what
:class:`~biodyn_ctrl.body.network.LumpedModel` does element by element.

The body is left/right symmetric, so :func:`checked_mirror_bases` splits its motions into
symmetric ones (both sides alike, 10 coordinates) and antisymmetric ones (5): the matrices
are block-diagonal in that basis and the eigenproblems are solved on the two small blocks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from biodyn_ctrl.body.mirror import mirror_bases
from biodyn_ctrl.body.network import GROUND
from biodyn_ctrl.body.segments import SegmentParameters, segment_properties
from biodyn_ctrl.body.stacks.subject_batches import SubjectBatch
from biodyn_ctrl.body.standing import CONNECTIONS, DOF_KIND, DOFS, connection_values
from biodyn_ctrl.body.tissue_damping import STANDING_GROUPS, check_group_ratios, group_damping_factors
from biodyn_ctrl.errors import BiodynError

__all__ = ["StandingStack", "standing_stack", "element_templates", "checked_mirror_bases"]


def element_templates(dofs=DOFS, connections=CONNECTIONS) -> np.ndarray:
    """``b_e b_eᵀ`` of each element, shape ``(n_elements, n_dofs, n_dofs)``.

    Examples
    --------
    >>> templates = element_templates(("a", "b"), (("a", "b"), ("a", GROUND)))
    >>> templates[0].tolist(), templates[1].tolist()
    ([[1.0, -1.0], [-1.0, 1.0]], [[1.0, 0.0], [0.0, 0.0]])
    """
    index = {dof: i for i, dof in enumerate(dofs)}
    incidence = np.zeros((len(connections), len(dofs)))
    for e, (a, b) in enumerate(connections):
        incidence[e, index[a]] = 1.0
        if b != GROUND:
            incidence[e, index[b]] = -1.0
    return incidence[:, :, None] * incidence[:, None, :]


def checked_mirror_bases(dofs=DOFS) -> tuple[np.ndarray, np.ndarray]:
    """Orthonormal bases of the symmetric and antisymmetric motions of a left/right body, refused if it has none.

    :func:`biodyn_ctrl.body.mirror.mirror_bases`, which returns None for names without a mirror
    map, with that case refused: the stacks of standing bodies need the split.

    A dof ``right_x`` pairs with ``left_x``; the others lie on the centre line. The symmetric
    basis has a column per centre dof and ``(e_right + e_left)/√2`` per pair; the
    antisymmetric one ``(e_right − e_left)/√2`` per pair
    (:func:`biodyn_ctrl.body.mirror.mirror_bases`).

    Returns
    -------
    tuple of numpy.ndarray
        Shapes ``(n_dofs, n_symmetric)`` and ``(n_dofs, n_pairs)``.

    Raises
    ------
    BiodynError
        For a ``right_``/``left_`` dof without its partner.

    Examples
    --------
    >>> sym, anti = checked_mirror_bases(("trunk", "right_leg", "left_leg"))
    >>> sym.shape, anti.shape, bool(np.allclose(sym.T @ anti, 0))
    ((3, 2), (3, 1), True)
    """
    bases = mirror_bases(dofs)
    if bases is None:
        raise BiodynError("dofs", list(dofs), "have a right_/left_ dof without its partner: no left/right mirror")
    return bases


@dataclass
class StandingStack:
    """Standing models of ``n`` subjects as stacks of matrices (SI units).

    Attributes
    ----------
    dofs : tuple of str
        :data:`~biodyn_ctrl.body.standing.DOFS`.
    masses : numpy.ndarray
        Shape ``(n, 15)``, kg (the diagonal of each ``M``).
    K, C : numpy.ndarray
        Shape ``(n, 15, 15)``: stiffness (N/m) and damping (N·s/m).
    segments : dict
        :func:`~biodyn_ctrl.body.segments.segment_properties` of the batch.
    """

    dofs: tuple
    masses: np.ndarray
    K: np.ndarray
    C: np.ndarray
    segments: dict

    def __len__(self) -> int:
        return self.masses.shape[0]


def standing_stack(
    batch: SubjectBatch,
    parameters: SegmentParameters | None = None,
    stiffness_rule: str = "series",
    damping_ratio=None,
) -> StandingStack:
    """The standing models of every subject of ``batch``, as :func:`standing_model` builds each.

    Parameters
    ----------
    batch : SubjectBatch
        ``n`` subjects.
    parameters : SegmentParameters, optional
        As for :func:`standing_model`; numeric fields may be arrays of shape ``(n,)``.
    stiffness_rule : str
        ``"series"`` or ``"table_4_5"``.
    damping_ratio : float or mapping, optional
        None (default): the thesis's eq. 5.1 dashpots. Else a dashpot beside every spring, ``ζ_g``
        at 5 Hz per tissue group, as :func:`~biodyn_ctrl.body.tissue_damping.with_group_damping`
        gives the one model (one number, or ``{group: ζ}`` for neck, spine, arms, pelvis, legs).

    Returns
    -------
    StandingStack

    Examples
    --------
    >>> from biodyn_ctrl.body.anthropometry import Subject
    >>> from biodyn_ctrl.body.standing import standing_model
    >>> stack = standing_stack(SubjectBatch.from_subjects([Subject.us_male_50th()]))
    >>> bool(np.allclose(stack.K[0], standing_model().K, rtol=1e-13))
    True
    """
    properties = segment_properties(batch, parameters)
    n = len(batch)

    def per_dof(quantity: str) -> dict[str, np.ndarray]:
        return {dof: np.broadcast_to(properties[DOF_KIND[dof]][quantity], (n,)) for dof in DOFS}

    masses = np.column_stack([per_dof("mass")[dof] for dof in DOFS])
    k_values = np.column_stack(connection_values(per_dof("stiffness"), stiffness_rule))
    if damping_ratio is None:
        c_values = np.column_stack(connection_values(per_dof("damping"), "series"))
    else:
        labels = [f"K{i}" for i in range(1, len(CONNECTIONS) + 1)]
        ratios = check_group_ratios(damping_ratio, [g for g in dict.fromkeys(STANDING_GROUPS.values())])
        c_values = k_values * np.array(group_damping_factors(labels, STANDING_GROUPS, ratios))
    templates = element_templates()
    K = np.einsum("ne,eij->nij", k_values, templates)
    C = np.einsum("ne,eij->nij", c_values, templates)
    return StandingStack(DOFS, masses, K, C, properties)
