"""The named responses of biodynamics: apparent mass, transmissibility, impedance, absorbed power.

Each is a :class:`~biodyn_ctrl.dynamics.frequency_domain.result.FrequencyResponse` of the body on a platform
moving with acceleration ``a_base`` (base excitation, :func:`~biodyn_ctrl.dynamics.systems.to_statespace`),
with its unit in the words of the field:

=================================  ==========================  ==================  ==========
function                           ratio                       unit                at 0 Hz
=================================  ==========================  ==================  ==========
:func:`apparent_mass`              ``F_base / a_base``         kg (1 normalised)   total mass
:func:`transmissibility`           ``a_<segment> / a_base``    1                   1
:func:`driving_point_impedance`    ``F_base / v_base``         N·s/m               0
:func:`absorbed_power`             ``Re(F_base·v̄_base)/a²``    W/(m/s^2)^2         0
=================================  ==========================  ==================  ==========

``F_base`` is the force the platform exerts on the body (what a force plate under the feet
reads), ``v_base = a_base/(jω)`` the platform's velocity. The absorbed power is the mean
power the platform puts into the body per unit *r.m.s.* platform acceleration squared,
``P / a_rms² = −Im(M(jω)) / ω`` with ``M`` the apparent mass (the convention of whole-body
vibration studies, e.g. Lundström & Holmlund 1998); for a sinusoid of amplitude ``A`` the
mean power is ``A²/2`` times the value.

Frequencies in Hz at this interface; rad/s inside python-control.
"""

from __future__ import annotations

import numpy as np

from biodyn_ctrl.dynamics.frequency_domain.refinement import check_finite, refined_response, refuse_on_poles
from biodyn_ctrl.dynamics.frequency_domain.responses import POINTWISE_RTOL
from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse
from biodyn_ctrl.dynamics.frequency_domain.tree_route import MAX_FREQUENCIES, TreeNetwork
from biodyn_ctrl.dynamics.systems import checked_signals
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.validation import frequencies_hz

__all__ = [
    "QUANTITY_UNITS",
    "apparent_mass",
    "transmissibility",
    "segment_of",
    "driving_point_impedance",
    "absorbed_power",
    "base_drive",
]

#: The unit of each named response, in words users know.
QUANTITY_UNITS = {
    "apparent mass": "kg",
    "normalised apparent mass": "1",
    "transmissibility": "1",
    "driving-point impedance": "N·s/m",
    "absorbed power": "W/(m/s^2)^2",
}


#: The route of :func:`_base_response`, as :attr:`FrequencyResponse.method` reports it.
ABSOLUTE_ROUTE = (
    "absolute coordinates (a tree-shaped body, up to 2048 frequencies: eliminated from the leaves with a running "
    "error bound; otherwise, and where that bound is too wide: modal, certified or refined; solved where "
    "refinement cannot converge)"
)


def base_drive(model) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """The absolute-coordinate first-order form of ``(K − ω²M + jωC) x = (k_g + jω c_g) x_base``.

    Parameters
    ----------
    model : LumpedModel
        A model with springs or dampers to ``"ground"``.

    Returns
    -------
    tuple
        ``(A, B0, B1)``: states ``(x, v)``, ``A = [[0, I], [−M⁻¹K, −M⁻¹C]]`` (1/s),
        ``B(s) = B0 + s B1 = [0; M⁻¹k_g] + s [0; M⁻¹c_g]`` per unit ``x_base``, so that
        ``x/x_base = a/a_base``; ``B1`` is ``None`` without dampers to the ground.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)])
    >>> A, B0, B1 = base_drive(osc)
    >>> A.tolist(), B0.ravel().tolist(), B1.ravel().tolist()
    ([[0.0, 1.0], [-400.0, -2.0]], [0.0, 400.0], [0.0, 2.0])
    """
    n = model.n
    minv = 1.0 / np.diag(model.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-minv[:, None] * model.K, -minv[:, None] * model.C]])
    B0 = np.concatenate([np.zeros(n), minv * model.ground_stiffness()])[:, None]
    c_g = model.ground_damping()
    B1 = np.concatenate([np.zeros(n), minv * c_g])[:, None] if np.any(c_g) else None
    return A, B0, B1


def _base_response(model, freqs_hz, outputs: list[str]) -> FrequencyResponse:
    """Absolute accelerations and platform force per unit ``a_base``, every value to 1e-8 of itself.

    The state space works in coordinates relative to the platform, where far above the
    modes ``a = z'' + a_base`` is the difference of two nearly equal numbers: its values
    there are right only to about ``1e-16`` of the peak. In absolute coordinates
    ``(K − ω²M + jωC) x = (k_g + jωc_g) x_base`` (:func:`base_drive`) has no such cancellation, and
    ``a/a_base = x/x_base``; the default route
    (:func:`~biodyn_ctrl.dynamics.frequency_domain.refinement.refined_response`: the modal form,
    certified or refined with the second-order residual, solved where refinement cannot converge)
    keeps every value to :data:`POINTWISE_RTOL` of itself, however far down (the head's ``1e-26`` at 1 kHz).
    ``F_base = m_0 a_base + Σ m_i a_i``. Frequencies on an undamped pole are refused as
    by the state space (:func:`~biodyn_ctrl.dynamics.frequency_domain.refinement.refuse_on_poles`).
    """
    signals = checked_signals(model, "base", outputs=outputs)  # the model and names, as to_statespace checks them
    if len(signals["inputs"]) != 1:
        raise BiodynError(
            "model",
            model.name,
            f"has supports that move on their own (inputs {signals['inputs']}), so a response to one platform "
            "is not defined; build it with them on the platform (seated_model(footrest='base')), or use "
            "to_statespace(model, 'base') for each input",
        )
    freqs = frequencies_hz("freqs_hz", freqs_hz)
    A, B0, B1 = base_drive(model)
    n = model.n
    rows = np.array([model.masses if name == "F_base" else np.eye(n)[model.index(name[2:])] for name in outputs])
    rows = np.hstack([rows, np.zeros((len(outputs), n))])
    offset = np.array([getattr(model, "base_mass", 0.0) if name == "F_base" else 0.0 for name in outputs])
    omega = 2 * np.pi * freqs
    tree = TreeNetwork.of(model) if freqs.size <= MAX_FREQUENCIES else None
    if tree is None:
        y, _ = refined_response(A, B0, B1, rows, offset[:, None], None, omega, rtol=POINTWISE_RTOL)
    else:  # the same refusals as the modal route, then the tree; the modal route where its bound is too wide
        check_finite(A=A, B=B0, B1=B1)
        refuse_on_poles(A, omega)
        y, ok = tree.respond(omega, rows[:, :n], offset, POINTWISE_RTOL / 4)
        if not ok.all():
            rest = np.flatnonzero(~ok)
            y[:, :, rest], _ = refined_response(
                A, B0, B1, rows, offset[:, None], None, omega[rest], rtol=POINTWISE_RTOL
            )
    response = np.transpose(y, (2, 0, 1))
    return FrequencyResponse(freqs, response, tuple(signals["outputs"]), ("a_base",), None, ABSOLUTE_ROUTE)


def apparent_mass(model, freqs_hz, *, normalized: bool = False) -> FrequencyResponse:
    """Apparent mass ``F_base / a_base`` of a body on a vibrating platform, in kg.

    Parameters
    ----------
    model : LumpedModel
        A model with at least one spring or damper to ``"ground"`` (the platform).
    freqs_hz : array_like
        Frequencies in Hz (≥ 0).
    normalized : bool
        Divide by the static (total) mass, so that the value at 0 Hz is 1 (unit ``"1"``).

    Returns
    -------
    FrequencyResponse
        Output ``F_base``, input ``a_base``, unit ``"kg"`` (or ``"1"``); it tends to the
        total mass (or 1) at 0 Hz.

    Raises
    ------
    BiodynError
        For bad frequencies, or a model with nothing to the ground.

    Examples
    --------
    A 2 kg mass on a spring: the platform carries all of it at 0 Hz.

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)])
    >>> m = apparent_mass(osc, [0.0, 1.0])
    >>> round(float(m.amplitude("F_base")[0]), 12), m.unit("F_base"), m.quantity
    (2.0, 'kg', 'apparent mass')
    >>> round(float(apparent_mass(osc, [0.0], normalized=True).amplitude("F_base")[0]), 12)
    1.0
    """
    frf = _base_response(model, freqs_hz, ["F_base"])
    values = frf.response / model.total_mass if normalized else frf.response
    quantity = "normalised apparent mass" if normalized else "apparent mass"
    return FrequencyResponse(
        frf.freqs_hz,
        values,
        frf.outputs,
        frf.inputs,
        None,
        frf.method,
        quantity=quantity,
        units={"F_base": QUANTITY_UNITS[quantity]},
    )


def transmissibility(model, freqs_hz, to="head") -> FrequencyResponse:
    """Transmissibility ``a_<segment> / a_base``: absolute acceleration over the platform's, unit 1.

    Parameters
    ----------
    model : LumpedModel
        A model with at least one element to ``"ground"``.
    freqs_hz : array_like
        Frequencies in Hz (≥ 0).
    to : str or sequence of str
        The segment (dof) name, or several; default ``"head"``. The signal name of the
        segment's acceleration is accepted too (``"a_head"`` for ``"head"``).

    Returns
    -------
    FrequencyResponse
        Outputs ``a_<segment>``, input ``a_base``, unit ``"1"``; 1 at 0 Hz.

    Raises
    ------
    BiodynError
        For an unknown segment (the message lists them) or bad frequencies.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    >>> t = transmissibility(osc, [0.0, 10 / (2 * np.pi)], to="m")
    >>> np.round(t.amplitude("a_m"), 6).tolist(), t.unit("a_m")
    ([1.0, 5.09902], '1')
    """
    if isinstance(to, str):
        segments = [to]
    elif isinstance(to, (list, tuple)):
        segments = list(to)
    else:
        raise BiodynError("to", to, f"name a segment or a list of them, from {list(model.dofs)}")
    if not segments:
        raise BiodynError("to", to, f"name a segment, one of {list(model.dofs)}")
    outputs = [f"a_{segment_of(model, segment)}" for segment in segments]
    frf = _base_response(model, freqs_hz, outputs)
    return FrequencyResponse(
        frf.freqs_hz,
        frf.response,
        frf.outputs,
        frf.inputs,
        None,
        frf.method,
        quantity="transmissibility",
        units={name: "1" for name in outputs},
    )


def segment_of(model, name, field: str = "to") -> str:
    """The segment (dof) a transmissibility goes to: ``name`` itself, or the segment of its signal ``a_<segment>``.

    Parameters
    ----------
    model : LumpedModel
        The body.
    name : str
        A dof name (``"head"``) or the signal of its absolute acceleration (``"a_head"``).
    field : str
        The argument the name came in, for the message.

    Returns
    -------
    str
        The dof name.

    Raises
    ------
    BiodynError
        For anything else, with the closest names (a signal of another kind, e.g. the relative
        displacement ``z_head``, is answered with the acceleration's name).

    Examples
    --------
    >>> from biodyn_ctrl import standing_model
    >>> segment_of(standing_model(), "a_head"), segment_of(standing_model(), "head")
    ('head', 'head')
    """
    dofs = list(model.dofs)
    if isinstance(name, str) and name in dofs:
        return name
    if isinstance(name, str) and name.startswith("a_") and name[2:] in dofs:
        return name[2:]
    if isinstance(name, str) and name.partition("_")[2] in dofs:
        segment = name.partition("_")[2]
        raise BiodynError(
            field,
            name,
            f"a transmissibility is the absolute acceleration a_{segment} over a_base; "
            f"give {segment!r} or 'a_{segment}'",
        )
    hint = did_you_mean(name, dofs + [f"a_{dof}" for dof in dofs])
    raise BiodynError(
        field, name, f"unknown segment; {hint}use one of {dofs} (or the signal of its acceleration, a_<segment>)"
    )


def driving_point_impedance(model, freqs_hz) -> FrequencyResponse:
    """Driving-point mechanical impedance ``F_base / v_base`` at the platform, in N·s/m.

    ``v_base = a_base / (jω)``, so the impedance is ``jω`` times the apparent mass; 0 at 0 Hz.

    Parameters
    ----------
    model : LumpedModel
        A model with at least one element to ``"ground"``.
    freqs_hz : array_like
        Frequencies in Hz (≥ 0).

    Returns
    -------
    FrequencyResponse
        Output ``F_base``, input ``v_base``, unit ``"N·s/m"``.

    Examples
    --------
    A rigid 3 kg mass (very stiff spring) has the impedance of a mass, ``jωm``:

    >>> from biodyn_ctrl import LumpedModel
    >>> block = LumpedModel({"m": 3.0}, [("m", "ground", 1e12)], [("m", "ground", 1.0)])
    >>> z = driving_point_impedance(block, [1.0]).complex("F_base")[0]
    >>> bool(np.isclose(z, 2j * np.pi * 3.0, rtol=1e-6)), driving_point_impedance(block, [1.0]).unit("F_base")
    (True, 'N·s/m')
    """
    mass = apparent_mass(model, freqs_hz)
    omega = 2 * np.pi * mass.freqs_hz
    values = 1j * omega[:, None, None] * mass.response
    return FrequencyResponse(
        mass.freqs_hz,
        values,
        ("F_base",),
        ("v_base",),
        None,
        mass.method,
        quantity="driving-point impedance",
        units={"F_base": QUANTITY_UNITS["driving-point impedance"]},
    )


def absorbed_power(model, freqs_hz) -> FrequencyResponse:
    """Mean power absorbed by the body per unit r.m.s. platform acceleration squared.

    ``P / a_rms² = Re(M(jω) · conj(1/(jω))) = −Im(M(jω)) / ω`` in W/(m/s²)², with ``M`` the
    apparent mass; 0 at 0 Hz and positive wherever the body dissipates energy. The values
    are real (stored with zero imaginary part, phase 0).

    Parameters
    ----------
    model : LumpedModel
        A model with at least one element to ``"ground"``.
    freqs_hz : array_like
        Frequencies in Hz (≥ 0).

    Returns
    -------
    FrequencyResponse
        Output ``P_absorbed``, input ``a_base``, unit ``"W/(m/s^2)^2"``.

    Examples
    --------
    A single dashpot's power at 1 m/s² r.m.s. is ``c v_rms² = c / ω²`` W (mass and spring
    store energy but do not absorb it):

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 1e4)], [("m", "ground", 20.0)])
    >>> p = absorbed_power(osc, [0.0, 1.0])
    >>> float(p.complex("P_absorbed")[0].real), p.unit("P_absorbed")
    (0.0, 'W/(m/s^2)^2')
    >>> bool(p.amplitude("P_absorbed")[1] > 0)
    True
    """
    mass = apparent_mass(model, freqs_hz)
    omega = 2 * np.pi * mass.freqs_hz
    with np.errstate(divide="ignore", invalid="ignore"):
        power = np.where(omega[:, None, None] > 0, -mass.response.imag / omega[:, None, None], 0.0)
    return FrequencyResponse(
        mass.freqs_hz,
        power.astype(complex),
        ("P_absorbed",),
        ("a_base",),
        None,
        mass.method,
        quantity="absorbed power",
        units={"P_absorbed": QUANTITY_UNITS["absorbed power"]},
    )
