"""Which excitation a call means: the one rule behind every ``excitation=None`` of the package.

A network is driven either by forces at its masses (``excitation="force"``: inputs ``F_<dof>``
and input groups such as ``F_feet``, N) or by the platform it stands or sits on
(``excitation="base"``: the input ``a_base``, m/s², and ``a_<support>`` of a support that moves
on its own, such as a seated body's ``a_footrest``). :func:`infer_excitation` decides:

1. an ``excitation`` given wins, and inputs of the other kind are refused, saying the fix;
2. else the inputs named tell it: every ``F_…`` is ``"force"``, ``a_base`` (or ``a_<support>``) is ``"base"``, and a
   mix is refused (they drive different systems);
3. with no inputs named it is :data:`DEFAULT_EXCITATION`, ``"base"``.

Why ``"base"``: the platform or seat under the body is what the standards measure and judge
(ISO 2631-1 whole-body vibration, ISO 10326-1 seat transmissibility, ISO 5982 apparent mass
and transmissibility), what measured data sets hold and what most users deal with. The
thesis's force load cases (Tables 7.2 and 7.3: 100 N on each foot or hand) are asked for by
naming them, ``inputs="F_feet"``, or with ``excitation="force"``.
"""

from __future__ import annotations

from collections.abc import Sequence

from biodyn_ctrl.errors import BiodynError

__all__ = ["EXCITATIONS", "DEFAULT_EXCITATION", "infer_excitation"]

#: The excitations a network can be built for.
EXCITATIONS = ("force", "base")

#: The excitation when neither an excitation nor an input is named: the platform (or seat) under the body.
DEFAULT_EXCITATION = "base"


#: For each excitation given: the kind of input that contradicts it, and what the refusal says.
_CONTRADICTIONS = {
    "force": (
        "base",
        "is the platform acceleration of excitation='base', but excitation='force' was given; leave out "
        "excitation (the inputs tell it) or name force inputs (F_feet, F_hands, F_<dof>)",
    ),
    "base": (
        "force",
        "is a force, but excitation='base' drives the body by the platform acceleration a_base only; "
        "leave out excitation (the inputs tell it) or give excitation='force'",
    ),
}


def _input_kind(name) -> str | None:
    """``"force"`` for ``F_…``, ``"base"`` for ``a_base`` and a support's ``a_<support>``, else None.

    A name of neither kind is refused later, by name, with the valid names listed.
    """
    if not isinstance(name, str):
        return None
    if name.startswith("a_"):  # a_base, or a support moving on its own (a seated body's a_footrest)
        return "base"
    return "force" if name.startswith("F_") else None


def infer_excitation(excitation: str | None = None, inputs=None) -> str:
    """The excitation a call means: the one given, else the one its inputs name, else ``"base"``.

    The one rule of the package (every ``excitation=None`` goes through here): an explicit
    ``excitation`` wins, and inputs of the other kind are refused; without one, the inputs
    tell it (every ``F_…`` is a force, ``a_base`` the platform); with no inputs named it is
    :data:`DEFAULT_EXCITATION`, ``"base"``: the platform or seat under the body, which the
    standards (ISO 2631-1, ISO 10326-1, ISO 5982) and measured data deal with. Names of
    neither kind are left to the check of the names, which says what the valid ones are.

    Parameters
    ----------
    excitation : {"force", "base"}, optional
        Given by the caller, or None to infer it.
    inputs : str or sequence of str, optional
        The input names asked for (``"F_feet"``, ``["F_left", "F_right"]``, ``"a_base"``).

    Returns
    -------
    str
        ``"force"`` or ``"base"``.

    Raises
    ------
    BiodynError
        For an unknown excitation, an input of the other kind than the excitation given, or
        inputs that mix forces and ``a_base``; each message says how to fix it.

    Examples
    --------
    >>> infer_excitation(), infer_excitation(inputs="F_feet"), infer_excitation("force")
    ('base', 'force', 'force')
    >>> infer_excitation("force", ["a_base"])
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: inputs = 'a_base': is the platform acceleration of excitation='base', but excitation='force' was given; leave out excitation (the inputs tell it) or name force inputs (F_feet, F_hands, F_<dof>)
    """
    if excitation is not None and excitation not in EXCITATIONS:
        raise BiodynError(
            "excitation", excitation, f"must be one of {list(EXCITATIONS)}, or None to infer it from the inputs"
        )
    if isinstance(inputs, str):
        names = [inputs]
    elif isinstance(inputs, Sequence):
        names = list(inputs)
    else:
        names = []  # None, or something the check of the names refuses
    kinds = {name: _input_kind(name) for name in names}
    if excitation is not None:  # given: it wins, and an input of the other kind is refused
        other, reason = _CONTRADICTIONS[excitation]
        for name, kind in kinds.items():
            if kind == other:
                raise BiodynError("inputs", name, reason)
        return excitation
    found = {kind for kind in kinds.values() if kind is not None}
    if len(found) > 1:
        raise BiodynError(
            "inputs",
            names,
            "mixes forces (F_...) with the platform acceleration a_base, which drive different systems; ask for "
            "each on its own (inputs='F_feet' or inputs='a_base')",
        )
    return found.pop() if found else DEFAULT_EXCITATION
