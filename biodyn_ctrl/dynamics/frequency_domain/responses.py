"""Steady-state harmonic responses: the front door :func:`frequency_response` and its routes.

:func:`frequency_response` takes a model or a python-control system (through
:func:`~biodyn_ctrl.dynamics.systems.as_system`, the one model contract), the inputs and outputs
by name, an excitation (``None``: inferred, :func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`)
and an ``algorithm``, and returns a :class:`FrequencyResponse` (``.to_control()`` gives a
:class:`control.FrequencyResponseData`). The other entry points are kept for what they are for:
:func:`matrix_inverse_response` is the thesis's method, kept for the reproduction;
:func:`force_response` is the thesis's load case (one force input, every dof), a thin wrapper;
:func:`statespace_response` is the state-space route of a python-control system, a thin wrapper.

Matrix-inverse method (thesis Chapter 6.2, eqs. 6.2–6.4)
    For a force ``f sin ωt`` the response is ``x(t) = A sin ωt + B cos ωt``.
    Substituting into ``M x'' + C x' + K x = f sin ωt`` and equating the sine and
    cosine terms gives the real ``2n × 2n`` system ::

        [[K − ω²M, −ωC], [ωC, K − ω²M]] · [A; B] = [f; 0]

    and the amplitude ``√(A² + B²)``. The thesis prints the second block row as
    ``ωC A − (K − ω²M) B = 0``; equating the cosine terms gives ``+(K − ω²M) B``,
    so the printed sign is a typographical (or programming) slip: with it ``A + jB``
    is not the response of eq. 6.1. :func:`matrix_inverse_response` solves the
    correct system, and the printed one only when asked (``as_printed=True``).
    Here ``A + jB`` equals the complex amplitude ``X`` of ``Im(X e^{jωt})``, i.e.
    ``(K − ω²M + jωC) X = f``, so the two routes agree.

State space
    ``H(jω) = C (jωI − A)⁻¹ B + D`` for all frequencies at once, by one of two routes:

    * ``algorithm="modal"``: the pole-residue form ``D + Σ R_k/(jω − λ_k)`` from one
      eigen-decomposition, evaluated for every frequency and channel as one matrix product
      (:mod:`biodyn_ctrl.dynamics.frequency_domain.pole_residue`): O(N) work per frequency and channel
      instead of an O(N³) factorisation, the residues refined so that 0 Hz and the
      high-frequency expansion are exact, and checked against the solve at the damped
      natural frequencies before it is used;
    * ``algorithm="solve"``: one batched LU solve (:func:`numpy.linalg.solve` on the
      stack of shifted matrices ``jωI − A`` of the time-scaled, balanced realisation):
      backward stable for any ``A``, including the defective double pole at 0 of a
      rigid-body mode.

    ``algorithm="auto"`` (the default) starts from the modal form and proves, frequency by
    frequency, that every value is within ``POINTWISE_RTOL`` (1e-8) of itself, corrects it by
    iterative refinement on the second-order system where the proof fails, and solves only where
    refinement cannot converge (:mod:`~biodyn_ctrl.dynamics.frequency_domain.refinement`): near the
    modal route's speed with the solve's accuracy. ``algorithm="matrix-inverse"`` takes the
    thesis's method above. python-control itself uses a Hessenberg reduction (SLICOT TB05AD);
    ``benchmarks/bench_frequency.py`` compares the speed and the accuracy of all of them.

Phase convention: the phase is ``angle(X)`` in degrees, so an input ``F sin ωt``
gives ``|X| F sin(ωt + φ)`` (the thesis's ``A sin + B cos`` with
``φ = atan2(B, A)``). Frequencies are in Hz at the user side and rad/s inside.
No Python loop runs over frequencies.
"""

from __future__ import annotations

import numpy as np

from biodyn_ctrl.body.elements import check_model, is_model
from biodyn_ctrl.dynamics.excitation import infer_excitation
from biodyn_ctrl.dynamics.frequency_domain.pole_residue import MAX_CONDITION, MODAL_RTOL, pole_residue_form
from biodyn_ctrl.dynamics.frequency_domain.refinement import refined_response, refuse_on_poles
from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse
from biodyn_ctrl.dynamics.frequency_domain.solve import ss_response
from biodyn_ctrl.dynamics.systems import as_system, select_names, system_name, to_statespace
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import frequencies_hz, real_array

__all__ = [
    "POINTWISE_RTOL",
    "ALGORITHMS",
    "FrequencyResponse",
    "frequency_response",
    "matrix_inverse_response",
    "statespace_response",
    "force_response",
]

#: The routes :func:`frequency_response` takes: the state-space ones and the thesis's method.
ALGORITHMS = ("auto", "modal", "solve", "matrix-inverse")


def _freqs(freqs_hz) -> np.ndarray:
    # 1-D, finite, >= 0, not so high that w^2 overflows, at most MAX_FREQUENCIES of them
    return frequencies_hz("freqs_hz", freqs_hz)


def _amplitudes(amplitude, n_inputs: int) -> np.ndarray | None:
    if amplitude is None:
        return None
    values = real_array("amplitude", amplitude, "N for forces, m/s^2 for a_base")
    if values.ndim == 0:
        values = np.full(n_inputs, float(values))
    if values.shape != (n_inputs,):
        raise BiodynError("amplitude", amplitude, f"give one amplitude or one per input ({n_inputs})")
    if not np.all(np.isfinite(values)) or np.any(values <= 0):
        raise BiodynError("amplitude", amplitude, "must be positive and finite (N for forces, m/s^2 for a_base)")
    return values


def _names(field: str, wanted, available: list[str], default: list[str]) -> list[str]:
    return select_names(field, wanted, available, default=default, valid="the matrix-inverse method accepts")


def _scaled(response: np.ndarray, amplitudes: np.ndarray | None) -> np.ndarray:
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is refused by FrequencyResponse
        return response if amplitudes is None else response * amplitudes[None, None, :]


def matrix_inverse_response(
    model, freqs_hz, inputs=None, *, outputs=None, amplitude=None, as_printed: bool = False
) -> FrequencyResponse:
    """Harmonic force response by the thesis's matrix-inverse method (eqs. 6.2–6.4), kept for the reproduction.

    The route of :func:`frequency_response` with ``algorithm="matrix-inverse"``: the real
    ``2n × 2n`` system of eq. 6.4 solved for all frequencies at once. It takes force inputs of
    a model only, and ``as_printed=True`` solves the system with the sign the thesis prints (see
    the module notes). For anything else, call :func:`frequency_response`.

    Parameters
    ----------
    model : LumpedModel
        Masses (kg), springs (N/m), dampers (N·s/m).
    freqs_hz : array_like
        Excitation frequencies in Hz (≥ 0).
    inputs : str or sequence of str, optional
        Force inputs (``F_<dof>`` or an input group such as ``F_feet``); default all.
    outputs : sequence of str, optional
        Any of ``x_<dof>`` (m), ``v_<dof>`` (m/s, ``jωX``), ``a_<dof>`` (m/s², ``−ω²X``);
        default every ``x_<dof>``.
    amplitude : float or sequence of float, optional
        Force amplitude per input in N (an input group applies it at each of its
        dofs, e.g. 100 N on each foot); default: response per newton.
    as_printed : bool
        Solve the system with the sign printed in the thesis (second block row
        ``ωC A − (K − ω²M) B = 0``) instead of the correct one; only to compare
        with the thesis's tables.

    Returns
    -------
    FrequencyResponse
        ``A + jB`` per output and input.

    Raises
    ------
    BiodynError
        For bad frequencies, names or amplitudes, or a frequency on an undamped pole.

    Examples
    --------
    A 1 kg, 100 N/m, 2 N·s/m oscillator at 10 rad/s responds with ``1/(jωc)``:

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    >>> x = matrix_inverse_response(osc, [10 / (2 * np.pi)]).complex("x_m")[0]
    >>> bool(np.isclose(x, 1 / (1j * 10 * 2)))
    True
    """
    check_model(model)
    freqs = _freqs(freqs_hz)
    force_names = model.force_inputs()
    inputs = _names("inputs", inputs, force_names, force_names)
    motion = [f"{q}_{d}" for q in ("x", "v", "a") for d in model.dofs]
    outputs = _names("outputs", outputs, motion, motion[: model.n])
    amplitudes = _amplitudes(amplitude, len(inputs))
    omega = 2 * np.pi * freqs
    if not as_printed:
        refuse_on_poles(to_statespace(model, "force").A, omega)

    n = model.n
    dynamic = model.K[None, :, :] - omega[:, None, None] ** 2 * model.M[None, :, :]  # K − ω²M
    damping = omega[:, None, None] * model.C[None, :, :]  # ωC
    lower_right = -dynamic if as_printed else dynamic
    system = np.block([[dynamic, -damping], [damping, lower_right]])  # (nf, 2n, 2n)
    forces = np.column_stack([model.force_vector(name) for name in inputs])  # (n, m)
    rhs = np.broadcast_to(np.vstack([forces, np.zeros_like(forces)]), (len(freqs), 2 * n, len(inputs)))
    try:
        solution = np.linalg.solve(system, rhs)
    except np.linalg.LinAlgError:
        raise BiodynError(
            "freqs_hz", freqs_hz, "the matrix of eq. 6.4 is singular at one of these frequencies"
        ) from None
    displacement = solution[:, :n, :] + 1j * solution[:, n:, :]  # X = A + jB, (nf, n, m)
    factor = {"x": np.ones_like(omega), "v": 1j * omega, "a": -(omega**2)}
    rows = []
    for name in outputs:
        kind, _, dof = name.partition("_")
        rows.append(factor[kind][:, None] * displacement[:, model.index(dof), :])
    response = np.stack(rows, axis=1)
    method = "matrix-inverse (as printed)" if as_printed else "matrix-inverse"
    scaled = _scaled(response, amplitudes)
    return FrequencyResponse(freqs, scaled, tuple(outputs), tuple(inputs), amplitudes, method, name=system_name(model))


#: Every value of ``algorithm="auto"`` is within this fraction of itself
#: (:mod:`~biodyn_ctrl.dynamics.frequency_domain.refinement`); the solve covers what refinement cannot.
POINTWISE_RTOL = 1e-8


def statespace_response(system, freqs_hz, *, amplitude=None, algorithm: str = "auto") -> FrequencyResponse:
    """``C (jωI − A)⁻¹ B + D`` of a state-space system at all frequencies at once: a thin wrapper.

    Kept for code written before the front door: the same as
    ``frequency_response(system, freqs_hz, amplitude=amplitude, algorithm=algorithm)``
    (:func:`frequency_response`), every input and output of ``system``.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system, time in s, with named inputs and outputs.
    freqs_hz : array_like
        Frequencies in Hz (≥ 0); converted to ω = 2πf rad/s.
    amplitude : float or sequence of float, optional
        Input amplitude(s) in the inputs' units; default: response per unit input.
    algorithm : {"auto", "modal", "solve"}
        As in :func:`frequency_response`.

    Returns
    -------
    FrequencyResponse
        Outputs and inputs named as in ``system``.

    Raises
    ------
    BiodynError
        As :func:`frequency_response`.

    Examples
    --------
    >>> import control
    >>> lag = control.ss([[-2.0]], [[2.0]], [[1.0]], [[0.0]], inputs="u", outputs="y")
    >>> h = statespace_response(lag, [0.0, 2 / (2 * np.pi)]).complex("y")
    >>> bool(np.allclose(h, [1.0, 2 / (2j + 2)]))
    True
    """
    return frequency_response(system, freqs_hz, amplitude=amplitude, algorithm=algorithm)


def _statespace_route(system, freqs_hz, amplitude, algorithm: str) -> FrequencyResponse:
    """The state-space routes of :func:`frequency_response` (``algorithm`` checked there)."""
    if not system.isctime():
        raise BiodynError("system", system.name, "must be continuous-time")
    freqs = _freqs(freqs_hz)
    amplitudes = _amplitudes(amplitude, system.ninputs)
    omega = 2 * np.pi * freqs
    a_matrix = np.asarray(system.A, dtype=float)
    method = "state-space"
    if a_matrix.size and algorithm == "auto":
        b, c, d = (np.asarray(m, dtype=float) for m in (system.B, system.C, system.D))
        y, info = refined_response(a_matrix, b, None, c, d, None, omega, rtol=POINTWISE_RTOL)
        response, method = np.transpose(y, (2, 0, 1)), f"state-space ({info.summary()})"
    elif a_matrix.size:
        refuse_on_poles(a_matrix, omega)
        response = None
        if algorithm == "modal":
            form = pole_residue_form(system)
            error = form.check(omega) if form.condition <= MAX_CONDITION else float("inf")
            if error > MODAL_RTOL:
                raise BiodynError(
                    "algorithm",
                    "modal",
                    f"the eigenvectors of this system are too ill-conditioned for the modal form (eigenvalue "
                    f"condition {form.condition:.3g}, error {error:.3g} at the natural frequencies; a rigid-body mode "
                    "or a critically damped pair makes the state matrix defective); use algorithm='solve' or 'auto'",
                )
            response, method = form.evaluate(omega), "state-space (modal)"
        if response is None:
            # one batched LU solve on the time-scaled, balanced realisation (keeps its digits
            # across long chains at high frequency; see biodyn_ctrl.dynamics.frequency_domain.solve)
            response = np.moveaxis(ss_response(system, omega), -1, 0)
    else:
        d_matrix = np.asarray(system.D, dtype=float)
        response = np.broadcast_to(d_matrix.astype(complex), (len(freqs),) + d_matrix.shape).copy()
    return FrequencyResponse(
        freqs,
        _scaled(response, amplitudes),
        tuple(system.output_labels),
        tuple(system.input_labels),
        amplitudes,
        method,
        name=str(system.name),
    )


def frequency_response(
    model_or_system,
    freqs_hz,
    *,
    inputs=None,
    outputs=None,
    excitation: str | None = None,
    amplitude=None,
    algorithm: str = "auto",
) -> FrequencyResponse:
    """The steady-state frequency response of a model or a system: the front door.

    Parameters
    ----------
    model_or_system : LumpedModel, control.StateSpace or object with to_statespace()
        A mechanical model, or a continuous-time python-control system with named signals
        (time in s), through :func:`~biodyn_ctrl.dynamics.systems.as_system`.
    freqs_hz : array_like
        Frequencies in Hz (≥ 0); ω = 2πf rad/s inside.
    inputs, outputs : str or sequence of str, optional
        Signal names. Defaults: every input of the excitation (force: every ``F_<dof>`` and
        input group; base: ``a_base``); for a model every ``x_<dof>`` (force) or ``a_<dof>``
        (base), for a system all its outputs.
    excitation : {"force", "base"}, optional
        For a model: as given, else inferred from ``inputs`` (``F_…``: force, ``a_base``:
        base), else ``"base"``, the platform under the body
        (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`). A system has its own inputs.
    amplitude : float or sequence of float, optional
        Input amplitude(s) in N (forces; an input group applies it at each of its dofs) or
        m/s² (``a_base``); default: response per unit input.
    algorithm : {"auto", "modal", "solve", "matrix-inverse"}
        ``"modal"``: the pole-residue form (tens of times faster than the solve for many
        frequencies and channels, accurate to about 1e-8 of each channel's largest value;
        refused where its check at the natural frequencies fails, e.g. for a rigid-body
        mode); ``"solve"``: the batched LU solve (robust, every value to about 1e-12 of
        itself); ``"auto"`` (default): the modal form, certified or refined so that every
        value is within :data:`POINTWISE_RTOL` of itself, and solved only at the frequencies
        where refinement cannot converge or where the modal form is impossible
        (:mod:`~biodyn_ctrl.dynamics.frequency_domain.refinement`); ``"matrix-inverse"``: the thesis's method (eqs. 6.2–6.4,
        :func:`matrix_inverse_response`), force inputs of a model only. ``"eig"`` is accepted
        as the former name of ``"modal"``.

    Returns
    -------
    FrequencyResponse
        Complex amplitudes per output and input, with units; ``.to_control()`` gives a
        :class:`control.FrequencyResponseData`.

    Raises
    ------
    BiodynError
        For something that is no model or system, bad frequencies, names or amplitudes, an
        excitation that does not match the inputs, a discrete-time system, a frequency on an
        undamped pole, an unknown algorithm, ``"modal"`` where the modal form fails its
        check, or ``"matrix-inverse"`` for a system or base excitation.

    Examples
    --------
    Transmissibility of a base-excited oscillator is 1 at 0 Hz (no inputs named: the platform):

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    >>> frf = frequency_response(osc, [0.0], outputs=["a_m", "F_base"])
    >>> round(float(frf.amplitude("a_m")[0]), 12), round(float(frf.amplitude("F_base")[0]), 12), frf.unit("F_base")
    (1.0, 1.0, 'kg')

    A force named is a force response; both routes agree:

    >>> x = frequency_response(osc, [1.0], inputs="F_m").complex("x_m")
    >>> y = frequency_response(osc, [1.0], inputs="F_m", algorithm="matrix-inverse").complex("x_m")
    >>> bool(np.allclose(x, y, rtol=1e-12))
    True
    """
    if algorithm == "eig":  # the former name of the modal route
        algorithm = "modal"
    if not isinstance(algorithm, str) or algorithm not in ALGORITHMS:
        raise BiodynError("algorithm", algorithm, f"must be one of {list(ALGORITHMS)}")
    model = is_model(model_or_system)
    if model and outputs is None:
        kind = infer_excitation(excitation, inputs)
        outputs = [f"{'x' if kind == 'force' else 'a'}_{d}" for d in model_or_system.dofs]
    if algorithm == "matrix-inverse":
        if not model:
            raise BiodynError(
                "algorithm",
                algorithm,
                "the thesis's matrix-inverse method takes a LumpedModel (M, K, C); use 'auto' for a python-control "
                "system",
            )
        if infer_excitation(excitation, inputs) != "force":
            raise BiodynError(
                "algorithm",
                algorithm,
                "the matrix-inverse method handles excitation='force' only; name force inputs (inputs='F_feet') or "
                "give excitation='force'",
            )
        return matrix_inverse_response(model_or_system, freqs_hz, inputs, outputs=outputs, amplitude=amplitude)
    system = as_system(model_or_system, excitation=excitation, inputs=inputs, outputs=outputs)
    return _statespace_route(system, freqs_hz, amplitude, algorithm)


def force_response(
    model, input_name: str, freqs_hz, *, amplitude: float = 1.0, quantities=("x", "a"), algorithm="matrix-inverse"
) -> FrequencyResponse:
    """Displacement (and acceleration) of every dof for one force input: the thesis's load case, a thin wrapper.

    ``frequency_response(model, freqs_hz, inputs=[input_name], outputs=[every x_<dof>, then
    every a_<dof>], excitation="force", amplitude=amplitude, algorithm=algorithm)``
    (:func:`frequency_response`):
    the layout of Tables 7.2/7.3 (100 N on each foot or hand, every segment).

    Parameters
    ----------
    model : LumpedModel
        The mechanical model.
    input_name : str
        A force input, e.g. ``"F_feet"`` (the amplitude acts on each foot).
    freqs_hz : array_like
        Frequencies in Hz, e.g. ``frequency_grid(0, 40, 2)`` as in Tables 7.2/7.3.
    amplitude : float
        Force amplitude in N (per dof of the input group); the response is in m
        and m/s².
    quantities : sequence of {"x", "v", "a"}
        Which motions to return for every dof, in this order.
    algorithm : {"matrix-inverse", "auto", "modal", "solve"}
        Route of the computation (they agree to round-off); default the thesis's method.

    Returns
    -------
    FrequencyResponse
        Outputs ``x_<dof>`` … then ``a_<dof>`` …, one input.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 1000.0)])
    >>> frf = force_response(osc, "F_m", [0.0], amplitude=100.0)
    >>> float(frf.amplitude("x_m")[0]), frf.outputs
    (0.1, ('x_m', 'a_m'))
    """
    check_model(model)
    if isinstance(quantities, str):
        quantities = [quantities]
    if not isinstance(quantities, (list, tuple)) or not quantities:
        raise BiodynError("quantities", quantities, "give 'x' (m), 'v' (m/s), 'a' (m/s^2) or a list of them")
    for q in quantities:
        if q not in ("x", "v", "a"):
            raise BiodynError("quantities", q, "use 'x' (m), 'v' (m/s) or 'a' (m/s^2)")
    outputs = [f"{q}_{d}" for q in quantities for d in model.dofs]
    return frequency_response(
        model,
        freqs_hz,
        inputs=[input_name],
        outputs=outputs,
        excitation="force",
        amplitude=amplitude,
        algorithm=algorithm,
    )
