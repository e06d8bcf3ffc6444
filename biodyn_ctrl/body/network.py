"""A general lumped spring-mass-damper network: masses, springs, dashpots, ground.

:class:`LumpedModel` turns a mapping of masses and two lists of two-terminal
elements into the mass, stiffness and damping matrices of the equations of motion
(thesis Chapter 6.1, eq. 6.1)::

    M x'' + C x' + K x = f

Every element between nodes ``a`` and ``b`` with value ``k`` adds ``+k`` to
``K[a, a]`` and ``K[b, b]`` and ``-k`` to ``K[a, b]`` and ``K[b, a]``; an element to
``"ground"`` adds only its diagonal term. This is how the thesis's stiffness and
damping matrices (Tables 6.2, 6.3) follow from its equations of motion.

The model is purely mechanical and knows nothing about control systems; the
methods :meth:`LumpedModel.to_statespace` and :meth:`LumpedModel.natural_frequencies`
hand it to :mod:`biodyn_ctrl.dynamics.systems` and :mod:`biodyn_ctrl.dynamics.modes.modal`.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence

import numpy as np

from biodyn_ctrl.body.elements import GROUND, Element
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.validation import finite_number, real_array

__all__ = ["GROUND", "Element", "LumpedModel"]


def _check_quantity(field: str, value: object, unit: str, *, positive: bool) -> float:
    number = finite_number(field, value, unit)  # no booleans, text, overflow or NaN
    if positive and number <= 0.0:
        raise BiodynError(field, value, f"must be positive (in {unit})")
    if number < 0.0:
        raise BiodynError(field, value, f"must not be negative (in {unit})")
    return number


def _plain(field: str, value: object, depth: int = 0):
    """``value`` in the plain types a model file holds, or a BiodynError naming ``field``.

    Text keys; text, finite numbers, booleans and None; lists and mappings of them, nested at
    most 10 deep. NumPy scalars become the Python numbers, booleans and text they are
    (``np.float64(1.0)`` → ``1.0``, ``np.int64(2)`` → ``2``, ``np.True_`` → ``True``), tuples and
    NumPy arrays become lists, mappings dicts: a copy, so the model file holds what the model does.
    """
    if depth > 10:
        raise BiodynError(field, "...", "metadata nests too deeply (more than 10 levels)")
    if isinstance(value, Mapping):
        plain = {}
        for key, item in value.items():
            if not isinstance(key, str):
                raise BiodynError(field, key, "metadata keys must be text")
            plain[str(key)] = _plain(f"{field}[{key!r}]", item, depth + 1)
        return plain
    if isinstance(value, np.ndarray):  # a list (of lists), or a 0-d array's one value
        return _plain(field, value.tolist(), depth)
    if isinstance(value, (list, tuple)):
        return [_plain(f"{field}[{i}]", item, depth + 1) for i, item in enumerate(value)]
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, str):
        return str(value)
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        number = float(value)
        if not math.isfinite(number):
            raise BiodynError(field, value, "metadata numbers must be finite (a model file cannot hold NaN or inf)")
        return number
    raise BiodynError(field, value, "metadata holds plain values only: text, numbers, booleans, lists, mappings")


class LumpedModel:
    """A one-dimensional lumped network of point masses, springs and viscous dashpots.

    Parameters
    ----------
    masses : mapping of str to float
        Mass of each degree of freedom in kg, in the order the dofs should have.
    springs : sequence of tuple
        ``(node_a, node_b, stiffness)`` or ``(node_a, node_b, stiffness, label)``;
        stiffness in N/m; a node is a mass name or ``"ground"``.
    dampers : sequence of tuple, optional
        The same for viscous dashpots, damping coefficient in N·s/m.
    input_groups : mapping of str to mapping of str to float, optional
        Named force inputs that act on several dofs at once, e.g.
        ``{"F_feet": {"right_foot": 1.0, "left_foot": 1.0}}``: an input value of
        1 N applies ``weight`` N at each listed dof. Names must start with ``F_``.
    name : str, optional
        A name for the model, used in system and report titles.
    base_mass : float, optional
        Mass in kg that moves rigidly with the ground platform (the part of a seated
        body's mass that a seat carries without any vibration of its own, the ``m0`` of
        many apparent-mass models). It adds ``base_mass · a_base`` to ``F_base`` under
        base excitation and counts in :attr:`total_mass`; it has no degree of freedom.
        Default 0.
    description : str, optional
        What the model is, in a sentence (shown in reports; the short :attr:`name` goes
        into system names and titles).
    source : str, optional
        The full citation of a published model, or where the values came from.
    notes : str, optional
        Anything else worth keeping with the model (kept in model files).
    metadata : mapping, optional
        Further facts kept with the model and its file: ``posture``, ``direction``,
        ``validated_against``, fitted ``parameters`` and the like: text, finite numbers,
        booleans, lists and mappings. NumPy scalars and arrays are kept as the Python numbers
        and lists they hold, tuples as lists (what a model file reads back).
    damping_matrix : array_like, optional
        A full damping matrix in N·s/m, ``n × n`` in the order of the dofs, symmetric
        positive semi-definite, added to the dashpots' matrix: the damping that is not a
        set of two-terminal dashpots (modal or Rayleigh damping, see :meth:`with_damping`).
        It acts on the velocities relative to the ground, so under base excitation it
        damps the motion relative to the platform, and its row sums are its coupling to
        the ground (:meth:`ground_damping`). Default: none.

    Attributes
    ----------
    dofs : tuple of str
        The degree-of-freedom names, in order.
    M, K, C : numpy.ndarray
        Mass (kg), stiffness (N/m) and damping (N·s/m) matrices, ``n × n``; ``C`` is the
        dashpots' matrix plus :attr:`damping_matrix`.
    damping_matrix : numpy.ndarray or None
        The full damping matrix given (N·s/m), or None.

    Raises
    ------
    BiodynError
        For a non-positive or non-finite mass, a negative or non-finite stiffness or
        damping, an element to an unknown node or from a node to itself, a damping
        matrix of the wrong shape, or a matrix that is not symmetric positive
        (semi-)definite.

    Examples
    --------
    A single-degree-of-freedom oscillator of 1 kg on a 1 kN/m spring:

    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 1000.0)], [("m", "ground", 2.0)])
    >>> osc.dofs
    ('m',)
    >>> float(osc.K[0, 0]), float(osc.C[0, 0])
    (1000.0, 2.0)
    """

    def __init__(
        self,
        masses: Mapping[str, float],
        springs: Sequence[tuple],
        dampers: Sequence[tuple] = (),
        *,
        input_groups: Mapping[str, Mapping[str, float]] | None = None,
        name: str = "lumped model",
        base_mass: float = 0.0,
        description: str = "",
        source: str = "",
        notes: str = "",
        metadata: Mapping | None = None,
        damping_matrix=None,
    ):
        if not isinstance(masses, Mapping) or len(masses) == 0:
            raise BiodynError("masses", masses, "must be a non-empty mapping of name to mass in kg")
        dofs = []
        values = []
        for dof, mass in masses.items():
            if not isinstance(dof, str) or not dof or dof == GROUND:
                raise BiodynError("masses", dof, f"a mass name must be a non-empty string other than {GROUND!r}")
            dofs.append(dof)
            values.append(_check_quantity(f"masses[{dof!r}]", mass, "kg", positive=True))
        for field, text in (("name", name), ("description", description), ("source", source), ("notes", notes)):
            if not isinstance(text, str):
                raise BiodynError(field, text, "must be text (a str)")
        self.name = name
        self.description = description
        self.source = source
        self.notes = notes
        if metadata is not None and not isinstance(metadata, Mapping):
            raise BiodynError("metadata", metadata, "must be a mapping of plain values (posture, direction, ...)")
        self.metadata = _plain("metadata", metadata or {})
        self.dofs: tuple[str, ...] = tuple(dofs)
        self._index = {dof: i for i, dof in enumerate(self.dofs)}
        self.masses = np.array(values)
        self.base_mass = _check_quantity("base_mass", base_mass, "kg", positive=False)
        self.springs = self._elements("springs", springs, "N/m")
        self.dampers = self._elements("dampers", dampers, "N·s/m")
        self.M = np.diag(self.masses)
        self.K = self._assemble(self.springs)
        self.damping_matrix = self._full_damping(damping_matrix)
        self.C = self._assemble(self.dampers)
        if self.damping_matrix is not None:
            self.C = self.C + self.damping_matrix
        self.input_groups = self._groups(input_groups or {})
        self._check_matrices()

    # ------------------------------------------------------------------ building
    def _elements(self, field: str, elements: Sequence[tuple], unit: str) -> tuple[Element, ...]:
        if isinstance(elements, (str, bytes)) or not isinstance(elements, Sequence):
            raise BiodynError(field, elements, "must be a sequence of (node_a, node_b, value) tuples")
        checked = []
        for i, element in enumerate(elements):
            where = f"{field}[{i}]"
            if not isinstance(element, (tuple, list)) or len(element) not in (3, 4):
                raise BiodynError(where, element, "must be (node_a, node_b, value) or (node_a, node_b, value, label)")
            node_a, node_b, value = element[:3]
            label = element[3] if len(element) == 4 else ""
            if not isinstance(label, str):
                raise BiodynError(where, label, "a label must be text, e.g. 'K15'")
            for node in (node_a, node_b):
                if not isinstance(node, str) or (node != GROUND and node not in self._index):
                    raise BiodynError(
                        where, node, f"unknown node; use one of the masses {list(self.dofs)} or {GROUND!r}"
                    )
            if node_a == node_b:
                raise BiodynError(where, element, "connects a node to itself")
            if label:
                where = f"{where} ({label})"
            checked.append(Element(node_a, node_b, _check_quantity(where, value, unit, positive=False), label))
        return tuple(checked)

    def _full_damping(self, matrix) -> np.ndarray | None:
        if matrix is None:
            return None
        n = len(self.dofs)
        try:
            values = np.array(real_array("damping_matrix", matrix, "N·s/m"))  # no booleans, text or overflow
        except BiodynError:
            raise BiodynError("damping_matrix", matrix, f"must be an {n} × {n} matrix of numbers in N·s/m") from None
        if values.shape != (n, n):
            raise BiodynError(
                "damping_matrix",
                f"shape {values.shape}",
                f"must be {n} × {n}, rows and columns in the order of the dofs",
            )
        if not np.all(np.isfinite(values)):
            raise BiodynError("damping_matrix", "matrix", "every entry must be a finite number in N·s/m")
        scale = float(np.abs(values).max(initial=0.0))
        if np.abs(values - values.T).max(initial=0.0) > 1e-12 * scale:
            raise BiodynError("damping_matrix", "matrix", "is not symmetric (C[i, j] must equal C[j, i])")
        return (values + values.T) / 2.0  # exact where already symmetric: (a + a)/2 == a

    def _assemble(self, elements: tuple[Element, ...]) -> np.ndarray:
        n = len(self.dofs)
        matrix = np.zeros((n, n))
        with np.errstate(over="ignore", invalid="ignore"):  # an overflow is refused by _check_matrices
            self._add(matrix, elements)
        return matrix

    def _add(self, matrix: np.ndarray, elements: tuple[Element, ...]) -> None:
        for element in elements:
            ends = [self._index[node] for node in (element.node_a, element.node_b) if node != GROUND]
            for i in ends:
                matrix[i, i] += element.value
            if len(ends) == 2:
                i, j = ends
                matrix[i, j] -= element.value
                matrix[j, i] -= element.value

    def _groups(self, groups: Mapping[str, Mapping[str, float]]) -> dict[str, dict[str, float]]:
        if not isinstance(groups, Mapping):
            raise BiodynError("input_groups", groups, "must map group names F_<name> to {dof: weight}")
        checked: dict[str, dict[str, float]] = {}
        for group, weights in groups.items():
            if not isinstance(group, str) or not group.startswith("F_"):
                raise BiodynError("input_groups", group, "an input group name must start with 'F_'")
            if group[2:] in self._index:
                raise BiodynError("input_groups", group, "clashes with the force input of a single dof")
            if not isinstance(weights, Mapping) or not weights:
                raise BiodynError(f"input_groups[{group!r}]", weights, "must map dof names to weights")
            checked[group] = {}
            for dof, weight in weights.items():
                if not isinstance(dof, str) or dof not in self._index:
                    raise BiodynError(
                        f"input_groups[{group!r}]",
                        dof,
                        f"unknown dof; {did_you_mean(dof, self.dofs)}use one of {list(self.dofs)}",
                    )
                checked[group][dof] = finite_number(f"input_groups[{group!r}][{dof!r}]", weight, "")
        return checked

    def _check_matrices(self) -> None:
        # By construction M is diagonal positive and K, C are sums of element
        # matrices with non-negative values; the checks below guard the invariant.
        # Sums of huge elements, and K/m or C/m of a tiny mass (the state matrix), must not overflow.
        for field, elements, matrix in (("springs", self.springs, self.K), ("dampers", self.dampers, self.C)):
            with np.errstate(over="ignore", invalid="ignore"):
                per_mass = np.diag(matrix) / self.masses
            for i in np.flatnonzero(~np.isfinite(per_mass)):
                dof = self.dofs[i]
                on = [e.label or f"{e.node_a}-{e.node_b}" for e in elements if dof in (e.node_a, e.node_b)]
                total = float(np.diag(matrix)[i])
                if math.isfinite(total):
                    raise BiodynError(
                        f"masses[{dof!r}]",
                        float(self.masses[i]),
                        f"is so small that the {field} on it ({', '.join(on)}, {total:.3g} in all) divided by it "
                        "overflow a float (the state matrix); check the mass and its unit (kg)",
                    )
                raise BiodynError(
                    f"{field} at {dof!r}", on, "add up to more than a float holds; check the values and units"
                )
        if np.linalg.eigvalsh(self.M).min() <= 0.0:
            raise BiodynError("M", self.masses.tolist(), "mass matrix is not positive definite")
        for field, matrix in (("K", self.K), ("C", self.C)):
            if not np.allclose(matrix, matrix.T, rtol=0.0, atol=0.0):
                raise BiodynError(field, "matrix", "is not symmetric")
            scale = max(float(np.abs(matrix).max()), 1.0)
            if np.linalg.eigvalsh(matrix).min() < -1e-9 * scale:
                raise BiodynError(field, "matrix", "is not positive semi-definite")

    # ------------------------------------------------------------------ queries
    def index(self, dof: str) -> int:
        """Position of ``dof`` in :attr:`dofs`; raises :class:`BiodynError` if unknown."""
        try:
            return self._index[dof]
        except KeyError:
            raise BiodynError(
                "dof", dof, f"unknown; {did_you_mean(dof, self.dofs)}the dofs are {list(self.dofs)}"
            ) from None

    @property
    def n(self) -> int:
        """Number of degrees of freedom."""
        return len(self.dofs)

    @property
    def total_mass(self) -> float:
        """Sum of all masses in kg, the :attr:`base_mass` included (the static load on the ground)."""
        return float(self.masses.sum()) + self.base_mass

    def ground_stiffness(self) -> np.ndarray:
        """Stiffness from each dof to ground in N/m (the base-excitation coupling), shape ``(n,)``."""
        return self._to_ground(self.springs)

    def ground_damping(self) -> np.ndarray:
        """Damping from each dof to ground in N·s/m, shape ``(n,)``.

        The dashpots to ground plus the row sums of :attr:`damping_matrix` (the force on
        each dof when every dof moves with the ground at 1 m/s is zero, so ``C·1`` is what
        ties it to the ground).
        """
        vector = self._to_ground(self.dampers)
        if self.damping_matrix is not None:
            vector = vector + self.damping_matrix.sum(axis=1)
        return vector

    def _to_ground(self, elements: tuple[Element, ...]) -> np.ndarray:
        vector = np.zeros(self.n)
        for element in elements:
            if GROUND in (element.node_a, element.node_b):
                other = element.node_b if element.node_a == GROUND else element.node_a
                vector[self._index[other]] += element.value
        return vector

    def element(self, label: str) -> Element:
        """The spring or damper with designation ``label`` (e.g. ``"K15"``)."""
        for element in self.springs + self.dampers:
            if element.label == label:
                return element
        raise BiodynError("label", label, "no spring or damper has this designation")

    def force_vector(self, input_name: str) -> np.ndarray:
        """Distribution over the dofs of a unit value of force input ``input_name``, shape ``(n,)``.

        ``"F_<dof>"`` is a unit force on that dof; a name of :attr:`input_groups`
        spreads it with the group's weights.

        Examples
        --------
        >>> two = LumpedModel({"a": 1.0, "b": 1.0}, [("a", "b", 10.0), ("b", "ground", 10.0)],
        ...                   input_groups={"F_both": {"a": 1.0, "b": 1.0}})
        >>> two.force_vector("F_both").tolist()
        [1.0, 1.0]
        """
        vector = np.zeros(self.n)
        if input_name in self.input_groups:
            for dof, weight in self.input_groups[input_name].items():
                vector[self._index[dof]] = weight
            return vector
        if input_name.startswith("F_") and input_name[2:] in self._index:
            vector[self._index[input_name[2:]]] = 1.0
            return vector
        raise BiodynError(
            "input",
            input_name,
            f"unknown force input; {did_you_mean(input_name, self.force_inputs())}use one of {self.force_inputs()}",
        )

    def force_inputs(self) -> list[str]:
        """Names of every force input: ``F_<dof>`` for each dof, then the input groups."""
        return [f"F_{dof}" for dof in self.dofs] + list(self.input_groups)

    def __repr__(self) -> str:
        full = ", damping_matrix" if self.damping_matrix is not None else ""
        return (
            f"LumpedModel(name={self.name!r}, dofs={len(self.dofs)}, springs={len(self.springs)}, "
            f"dampers={len(self.dampers)}{full}, total_mass={self.total_mass:.3f} kg)"
        )

    # ------------------------------------------------------------------ copies
    def arguments(self) -> dict:
        """The keyword arguments of :class:`LumpedModel` that build this network again.

        Examples
        --------
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 10.0, "k")], name="osc")
        >>> LumpedModel(**osc.arguments()).springs == osc.springs
        True
        """
        return {
            "masses": dict(zip(self.dofs, self.masses.tolist())),
            "springs": [(e.node_a, e.node_b, e.value, e.label) for e in self.springs],
            "dampers": [(e.node_a, e.node_b, e.value, e.label) for e in self.dampers],
            "input_groups": {g: dict(w) for g, w in self.input_groups.items()},
            "name": self.name,
            "base_mass": self.base_mass,
            "description": self.description,
            "source": self.source,
            "notes": self.notes,
            "metadata": dict(self.metadata),
            "damping_matrix": None if self.damping_matrix is None else self.damping_matrix.copy(),
        }

    def replaced(self, **changes) -> LumpedModel:
        """A new model of the same class with some of :meth:`arguments` changed.

        Attributes a subclass set after construction (a standing model's subject, segments …)
        are carried over.

        Examples
        --------
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 10.0)], name="osc")
        >>> osc.replaced(name="other").name, osc.name
        ('other', 'osc')
        """
        unknown = sorted(set(changes) - set(self.arguments()))
        if unknown:
            raise BiodynError("replaced", unknown[0], f"not an argument of LumpedModel; use {sorted(self.arguments())}")
        new = type(self).__new__(type(self))
        LumpedModel.__init__(new, **{**self.arguments(), **changes})
        for key, value in vars(self).items():
            if key not in vars(new):
                setattr(new, key, value)
        return new

    # ------------------------------------------------------------------ damping
    def with_damping(self, kind: str, *, damping_ratio=None, at_hz=None) -> LumpedModel:
        """A new model with the same masses and springs and damping of another ``kind``.

        See :func:`biodyn_ctrl.body.damping_options.damped_model`: ``"modal"``
        (``damping_ratio`` one value or one per mode), ``"rayleigh"`` (``damping_ratio``
        ``(ζ1, ζ2)`` at ``at_hz`` ``(f1, f2)``), ``"dashpot"`` (the model's own dashpots);
        a computed standing model also takes ``"segment"``.

        Examples
        --------
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 400.0)], [("m", "ground", 0.1)])
        >>> round(float(osc.with_damping("modal", damping_ratio=0.2).C[0, 0]), 12)   # 2 ζ ω m = 2·0.2·20·1
        8.0
        """
        from biodyn_ctrl.body.damping_options import damped_model

        return damped_model(self, kind, damping_ratio=damping_ratio, at_hz=at_hz)

    # ------------------------------------------------------------------ files
    def to_file(self, path):
        """Write the model to a YAML or JSON model file; see :func:`biodyn_ctrl.body.model_files.write_model`."""
        from biodyn_ctrl.body.model_files import write_model

        return write_model(self, path)

    @classmethod
    def from_file(cls, path) -> LumpedModel:
        """Read a model file; see :func:`biodyn_ctrl.body.model_files.read_model`."""
        from biodyn_ctrl.body.model_files import read_model

        return read_model(path, model_class=LumpedModel)

    # ------------------------------------------------------------------ analysis
    def to_statespace(self, excitation: str | None = None, **options):
        """The model as a :class:`control.StateSpace`; see :func:`biodyn_ctrl.dynamics.systems.to_statespace`."""
        from biodyn_ctrl.dynamics.systems import to_statespace

        return to_statespace(self, excitation=excitation, **options)

    def natural_frequencies(self):
        """Undamped natural frequencies in Hz, ascending; see :func:`biodyn_ctrl.body.normal_modes.natural_frequencies`."""
        from biodyn_ctrl.body.normal_modes import natural_frequencies

        return natural_frequencies(self)
