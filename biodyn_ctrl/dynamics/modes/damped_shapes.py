"""Damped mode shapes: the displacement part of the state matrix's eigenvectors.

For each oscillatory mode (a complex pole pair ``λ, λ̄`` of the force-excited state space,
:func:`~biodyn_ctrl.dynamics.systems.to_statespace`) the shape is the displacement block of
the eigenvector of ``λ`` (the upper ``n`` entries of ``[φ; λφ]``), turned in the complex
plane so that its largest entry is real and positive, and scaled to 1 there (of two equal
entries, as the two sides of an antisymmetric shape, the right side's). With
non-proportional damping the shape is complex -- its parts do not pass through zero
together; :attr:`ModeShapes.complexity` is the size of the imaginary part left after the
turn (0 for proportional damping). Frequencies, damping ratios and the order (by natural
frequency) are those of :func:`~biodyn_ctrl.dynamics.modes.modal.damped_modes`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from biodyn_ctrl.body.elements import check_model
from biodyn_ctrl.body.mirror import reference_entries
from biodyn_ctrl.dynamics.modes.modal import damped_modes, state_poles
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.errors import BiodynError

__all__ = ["ModeShapes", "mode_shapes"]


@dataclass(frozen=True)
class ModeShapes:
    """The oscillatory modes of a model with their shapes.

    Attributes
    ----------
    dofs : tuple of str
        Rows of :attr:`shapes`.
    frequencies_hz : numpy.ndarray
        Natural frequencies ``|λ|/2π``, Hz, ascending.
    damping_ratios : numpy.ndarray
        ``−Re λ / |λ|``.
    shapes : numpy.ndarray
        Complex, ``(n dofs, n modes)``, largest entry of each column 1.
    complexity : numpy.ndarray
        ``‖Im φ‖ / ‖φ‖`` of each normalised shape (0: a real, classical mode).
    """

    dofs: tuple
    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    shapes: np.ndarray
    complexity: np.ndarray

    def __len__(self) -> int:
        return len(self.frequencies_hz)


def mode_shapes(model) -> ModeShapes:
    """The damped, oscillatory modes of a lumped model and their displacement shapes.

    Parameters
    ----------
    model : LumpedModel
        Masses, springs and dashpots.

    Returns
    -------
    ModeShapes

    Raises
    ------
    BiodynError
        For a model with no oscillatory mode (all poles real).

    Examples
    --------
    Two equal masses on equal springs from the ground: the first mode moves both the same
    way (the upper one more), the second in opposition.

    >>> from biodyn_ctrl import LumpedModel
    >>> chain = LumpedModel({"top": 1.0, "bottom": 1.0}, [("top", "bottom", 100.0), ("bottom", "ground", 100.0)],
    ...                     [("top", "bottom", 0.1), ("bottom", "ground", 0.1)])
    >>> modes = mode_shapes(chain)
    >>> np.round(modes.shapes.real, 3).tolist()
    [[1.0, -0.618], [0.618, 1.0]]
    """
    check_model(model)
    n = model.n
    # by mirror blocks (as damped_modes finds the poles): each shape of a symmetric body is exactly
    # symmetric or antisymmetric, even where two such modes share a frequency (the feet, 88 Hz)
    poles, vectors = state_poles(to_statespace(model, "force"), vectors=True)
    reference = damped_modes(model)
    keep = [k for k, kind in enumerate(reference.kinds) if kind == "oscillatory"]
    if not keep:
        raise BiodynError("model", model.name, "has no oscillatory mode (every pole is real) to draw")
    shapes, complexity = [], []
    used: set[int] = set()
    for k in keep:
        target = reference.poles[k]
        order = np.argsort(np.abs(poles - target))
        index = next(i for i in order if i not in used)
        used.add(index)
        phi = vectors[:n, index]
        big = int(reference_entries(phi[:, None], model.dofs)[0])  # of two equal ones, the right side's
        phi = phi / phi[big]  # the largest entry becomes exactly 1
        shapes.append(phi)
        complexity.append(float(np.linalg.norm(phi.imag) / np.linalg.norm(phi)))
    return ModeShapes(
        dofs=tuple(model.dofs),
        frequencies_hz=reference.natural_frequencies_hz[keep],
        damping_ratios=reference.damping_ratios[keep],
        shapes=np.column_stack(shapes),
        complexity=np.array(complexity),
    )
