"""Time-domain response of the body to sampled vibration, by exact discretisation.

A sampled input -- platform acceleration ``a_base`` under the feet, or forces such as
``F_feet`` -- is passed through the state-space system of
:func:`biodyn_ctrl.dynamics.systems.to_statespace` (or any continuous-time
:class:`control.StateSpace`):

1. **Exact discretisation** at the sample interval ``T = 1/fs`` by the block matrix
   exponential (Van Loan; the same matrices as :func:`scipy.signal.cont2discrete`):

   * ``hold="zoh"`` -- the input is held constant between samples (a staircase):
     ``expm([[A, B], [0, 0]] T) = [[Φ, Γ₁], [0, I]]``, ``x[k+1] = Φ x[k] + Γ₁ u[k]``;
   * ``hold="foh"`` -- the input is interpolated linearly between samples (triangle
     hold): from ``expm([[A, B, 0], [0, 0, I/T], [0, 0, 0]] T)`` the extra block ``Γ₂``
     gives, in the state ``ξ = x − Γ₂ u``, ``ξ[k+1] = Φ ξ[k] + (Γ₁ − Γ₂ + Φ Γ₂) u[k]``
     and ``y[k] = C ξ[k] + (D + C Γ₂) u[k]``. The initial state is transformed too
     (``ξ[0] = x₀ − Γ₂ u[0]``), so a body at rest stays at rest.

   Either way the output samples are the exact response of the continuous system to
   that reconstruction of the input: no ODE solver, no truncation error.
2. **The recursion** runs in C (:mod:`biodyn_ctrl.dynamics.time_domain.recursion`): in modal
   coordinates every mode of ``Φ`` is a first-order filter (:func:`scipy.signal.lfilter`
   on complex samples), the drive and the outputs are matrix products, and Python loops
   only over the modes (15 pairs for the body) and over blocks of :data:`BLOCK_SAMPLES`
   samples, never over samples; where the eigenvectors of ``Φ`` are ill-conditioned (a
   rigid-body mode) the complex Schur form is solved state by state instead. The outputs
   agree with the sample-by-sample recursion of :func:`scipy.signal.dlsim` and
   :func:`control.forced_response` to about 1e-12 relative and come tens of times faster
   (``benchmarks/bench_simulate.py``).
3. **Streaming** (:func:`biodyn_ctrl.dynamics.time_domain.streaming.simulate_blocks`): the recursion
   keeps its state between blocks, so a record of any length passes through in bounded
   memory, to a Parquet or CSV file or into exposure metrics, with the same samples as
   one pass of :func:`simulate`.

Hold and waveform
    ZOH treats the samples as a staircase, which is the sampled waveform delayed by
    half a sample: a sine at ``f`` comes out with the extra phase ``−180°·f/fs`` and the
    gain ``sinc(f/fs)`` against ``T(j2πf)``. FOH has no delay and the gain
    ``sinc²(f/fs)``; it is the better reconstruction of measured, band-limited
    vibration, ZOH the exact one for a digitally held (staircase) input.

Any sample rate (:mod:`biodyn_ctrl.dynamics.time_domain.residualisation`)
    The output is sampled at ``fs`` too, so a mode that rings at or above the Nyquist
    frequency ``fs/2`` (its damped frequency ``|Im λ|/2π``) would alias into the band below
    it. Such modes are residualised: replaced by their static gain in the direct term, the
    kept modes simulated exactly. The response at 0 Hz stays exact (the body weighs its
    whole mass, transmissibilities are 1), and the change at ``ω`` below the fast modes is
    of the order of ``ω/ω_k`` of their static contribution; it is computed on the record's
    band (0 to ``band_hz``, default ``fs/2.56``) and reported once in a
    :class:`~biodyn_ctrl.dynamics.time_domain.residualisation.ResidualisationWarning` (the
    thesis body on a platform at 500 Hz: its 499.6 Hz mode, a change of 4e-12; the calibrated
    bodies ring below 16 Hz and lose nothing at any rate above 15 Hz). Where it
    would exceed 1 % of an output's largest response in the band, the rate is refused
    (:class:`~biodyn_ctrl.BiodynError`, before any work) with the rate that would do
    (:func:`minimum_sample_rate`). Above ``minimum_sample_rate(system)`` nothing is
    residualised. Peaks and crest factors of the output need ``fs`` well above (≈ 10×)
    the highest frequency of interest in any case.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
import scipy.linalg

from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.dynamics.excitation import infer_excitation
from biodyn_ctrl.dynamics.systems import as_system, signal_units
from biodyn_ctrl.dynamics.time_domain.recursion import balancing, discrete_recursion
from biodyn_ctrl.dynamics.time_domain.residualisation import (
    Residualisation,
    ResidualisationWarning,
    minimum_sample_rate,
    record_band,
    residualise,
)
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.signals import Signal, from_array

__all__ = [
    "HOLDS",
    "BLOCK_SAMPLES",
    "minimum_sample_rate",
    "discretize",
    "SimulationPlan",
    "plan_simulation",
    "simulate",
]

#: Input reconstructions between samples that :func:`simulate` accepts.
HOLDS = ("zoh", "foh")

#: Samples per block of the recursion (bounds the complex work arrays to a few MB per state).
BLOCK_SAMPLES = 65536


def _system_matrices(system) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    return tuple(np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))


def _check_hold(hold: object) -> str:
    if hold not in HOLDS:
        raise BiodynError(
            "hold", hold, "choose 'zoh' (staircase input) or 'foh' (linear interpolation between samples)"
        )
    return str(hold)


def _van_loan(a, b, dt: float, hold: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``Φ, Γ₁, Γ₂`` from one block matrix exponential (``Γ₂ = 0`` for ZOH)."""
    n, m = b.shape
    size = n + m if hold == "zoh" else n + 2 * m
    block = np.zeros((size, size))
    block[:n, :n] = a * dt
    block[:n, n : n + m] = b * dt
    if hold == "foh":
        block[n : n + m, n + m :] = np.eye(m)
    exp = scipy.linalg.expm(block)
    gamma2 = exp[:n, n + m :] if hold == "foh" else np.zeros((n, m))
    return exp[:n, :n], exp[:n, n : n + m], gamma2


def _discrete(a, b, c, d, dt: float, hold: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``Φ, B_d, D_d, Γ₂`` of the discrete system (``C_d = C``)."""
    phi, gamma1, gamma2 = _van_loan(a, b, dt, hold)
    if hold == "zoh":
        return phi, gamma1, d, gamma2
    return phi, gamma1 - gamma2 + phi @ gamma2, d + c @ gamma2, gamma2


def discretize(system, fs: float, hold: str = "zoh") -> tuple[control.StateSpace, np.ndarray]:
    """The exact discrete-time equivalent of a continuous system for samples at ``fs``.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system, time in s.
    fs : float
        Sample rate, Hz (sample interval ``1/fs`` s).
    hold : {"zoh", "foh"}
        Zero-order hold (staircase input) or first-order (triangle) hold.

    Returns
    -------
    discrete : control.StateSpace
        ``dt = 1/fs``, with the signal names of ``system``. For ``"foh"`` its state is
        ``ξ = x − Γ₂ u`` (same names as ``x``), as in :func:`scipy.signal.cont2discrete`.
    gamma2 : numpy.ndarray
        ``Γ₂`` (states × inputs; zeros for ZOH): start the discrete system from
        ``ξ[0] = x₀ − Γ₂ u[0]`` to reproduce the continuous state ``x₀``.

    Raises
    ------
    BiodynError
        For a discrete-time system, a bad ``fs`` or an unknown ``hold``.

    Examples
    --------
    A pure integrator ``x' = u`` under ZOH: ``x[k+1] = x[k] + u[k]/fs``.

    >>> import control
    >>> integ = control.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]])
    >>> d, g2 = discretize(integ, 100.0)
    >>> float(d.A[0, 0]), float(d.B[0, 0]), d.dt
    (1.0, 0.01, 0.01)
    """
    if not isinstance(system, control.StateSpace) or not system.isctime(strict=True):
        raise BiodynError("system", getattr(system, "name", system), "must be a continuous-time control.StateSpace")
    rate = from_array([0.0, 0.0], fs).fs  # the one validation of a sample rate
    hold = _check_hold(hold)
    a, b, c, d = _system_matrices(system)
    phi, bd, dd, gamma2 = _discrete(a, b, c, d, 1.0 / rate, hold)
    discrete = control.ss(
        phi,
        bd,
        c,
        dd,
        1.0 / rate,
        name=f"{system.name} ({hold}, {rate:g} Hz)".replace(".", "_"),  # '.' is reserved
        states=list(system.state_labels),
        inputs=list(system.input_labels),
        outputs=list(system.output_labels),
    )
    return discrete, gamma2


def _as_system(
    model_or_system, excitation: str | None, inputs, outputs, signal_columns: list[str] | None
) -> control.StateSpace:
    """The continuous system to simulate, with the chosen inputs and outputs (the model contract: as_system)."""
    if isinstance(model_or_system, control.StateSpace) and not model_or_system.isctime(strict=True):
        raise BiodynError(
            "model_or_system", model_or_system.name, "must be a continuous-time system (dt = 0); this one is discrete"
        )
    if is_model(model_or_system) and inputs is None and infer_excitation(excitation) == "force":
        available = model_or_system.force_inputs()
        if signal_columns and all(name in available for name in signal_columns):
            inputs = signal_columns
        else:
            raise BiodynError(
                "inputs",
                None,
                f"name the force input(s) the signal drives, e.g. inputs=['F_feet']; the model has {available}",
            )
    return as_system(model_or_system, excitation=excitation, inputs=inputs, outputs=outputs, field="model_or_system")


def _signal_columns(signal: Signal, inputs: list[str], columns) -> np.ndarray:
    """The samples (N, m) of the Signal's columns that feed ``inputs``, unit-checked."""
    names = list(signal.names)
    if columns is not None:
        columns = [columns] if isinstance(columns, str) else list(columns)
        if len(columns) != len(inputs):
            raise BiodynError("columns", columns, f"need one column per input {inputs}")
    elif all(name in names for name in inputs):
        columns = list(inputs)
    elif len(names) == 1 and len(inputs) == 1:
        columns = names
    else:
        raise BiodynError(
            "columns",
            None,
            f"{signal.source} has columns {names}; say which feed the inputs {inputs} (columns=[...], CLI --column)",
        )
    samples = [signal.column(column) for column in columns]  # raises for an unknown column
    for column, name in zip(columns, inputs):
        expected = signal_units(name, None)
        if expected is not None and signal.units.get(column) != expected:
            raise BiodynError(
                "columns",
                column,
                f"is in {signal.units.get(column)}, but input {name} is in {expected}; choose a column in {expected}",
            )
    return np.column_stack(samples)


def _initial_state(x0, states: list[str]) -> np.ndarray:
    if x0 is None:
        return np.zeros(len(states))
    if isinstance(x0, Mapping):
        vector = np.zeros(len(states))
        for name, value in x0.items():
            if name not in states:
                raise BiodynError("x0", name, f"unknown state; the states are {states}")
            try:
                vector[states.index(name)] = float(value)
            except (TypeError, ValueError):
                raise BiodynError(
                    f"x0[{name!r}]", value, f"must be a number in {signal_units(name, None) or 'SI units'}"
                ) from None
    else:
        try:
            vector = np.asarray(x0, dtype=float)
        except (TypeError, ValueError):
            raise BiodynError("x0", x0, "must be numbers (m, m/s) or a mapping of state name to value") from None
        if vector.shape != (len(states),):
            raise BiodynError("x0", f"shape {vector.shape}", f"need one value per state ({len(states)}: {states})")
    if not np.all(np.isfinite(vector)):
        raise BiodynError("x0", x0, "every initial state must be finite")
    return vector


@dataclass(frozen=True)
class SimulationPlan:
    """A checked simulation, ready to run: the system, the rate and the discrete matrices.

    Made by :func:`plan_simulation`; :func:`simulate` runs it in one pass and
    :func:`~biodyn_ctrl.dynamics.time_domain.streaming.simulate_blocks` block by block.

    Attributes
    ----------
    system : control.StateSpace
        The continuous system with the chosen inputs and outputs.
    rate : float
        Sample rate, Hz.
    t0 : float
        Time of the first sample, s.
    hold : str
        ``"zoh"`` or ``"foh"``.
    samples : numpy.ndarray or None
        The whole input record (samples × inputs) when it was given as an array or a
        Signal; None when it arrives in blocks.
    x_start : numpy.ndarray
        The initial state (the state order of the system simulated).
    discrete : tuple
        ``(Φ, Γ, C, D_d, Γ₂, scale)`` of the exact discretisation and the state scaling.
    name : str
        What the outputs are reported as coming from: a model's own name (``"… Table 4.1 …"``,
        which a python-control identifier cannot hold), else the system's name.
    residual : Residualisation or None
        The modes residualised at this rate and the change they make in the band (then
        ``discrete`` and ``x_start`` are those of ``residual.system``); None when none.
    """

    system: control.StateSpace
    rate: float
    t0: float
    hold: str
    samples: np.ndarray | None
    x_start: np.ndarray
    discrete: tuple
    name: str = ""
    residual: Residualisation | None = None

    def recursion(self, first_sample: np.ndarray):
        """A new recursion started from :attr:`x_start` (``ξ[0] = x₀ − Γ₂ u[0]`` for FOH)."""
        phi, gamma, c, dd, gamma2, scale = self.discrete
        return discrete_recursion(phi, gamma, c, dd, self.x_start - gamma2 @ first_sample, scale)

    def frame(self, y: np.ndarray, start: int, route: str) -> pd.DataFrame:
        """Outputs ``y`` (samples × outputs) from sample number ``start`` on, as :func:`simulate` returns them."""
        names = list(self.system.output_labels)
        index = pd.Index(self.t0 + (start + np.arange(y.shape[0])) / self.rate, name="time (s)")
        frame = pd.DataFrame(y, index=index, columns=names, copy=False)
        frame.attrs = {
            "units": {name: signal_units(name, None) for name in names},
            "fs": self.rate,
            "hold": self.hold,
            "inputs": list(self.system.input_labels),
            "system": self.name or self.system.name,
            "route": route,
            "residualised_hz": [] if self.residual is None else [float(f) for f in self.residual.natural_hz],
        }
        return frame


def _array_samples(signal, fs, input_names: list[str]) -> np.ndarray:
    """An array record (samples × inputs), checked: shape, at least 2 samples, finite."""
    try:
        u = np.asarray(signal, dtype=float)
    except (TypeError, ValueError):
        raise BiodynError("signal", type(signal).__name__, "must be numbers (samples × inputs) or a Signal") from None
    m = len(input_names)
    if not (u.ndim == 1 and m == 1) and not (u.ndim == 2 and u.shape[1] == m):
        raise BiodynError(
            "signal", f"shape {u.shape}", f"need shape (samples,) or (samples, {m}) for inputs {input_names}"
        )
    if u.shape[0] < 2:
        from_array(u, fs)  # the one message for too few samples
    if not np.all(np.isfinite(u)):
        bad = int(np.flatnonzero(~np.isfinite(u).reshape(u.shape[0], -1).all(axis=1))[0])
        raise BiodynError("signal", f"sample {bad}", "every sample must be a finite number (no NaN or inf)")
    return u.reshape(u.shape[0], m)


def plan_simulation(
    model_or_system,
    signal,
    fs=None,
    excitation: str | None = None,
    inputs=None,
    outputs=None,
    hold: str = "zoh",
    *,
    x0=None,
    columns=None,
    band_hz=None,
) -> SimulationPlan:
    """Check every argument of :func:`simulate` and discretise the system, before any long work.

    Parameters
    ----------
    model_or_system, signal, fs, excitation, inputs, outputs, hold, x0, columns, band_hz
        As in :func:`simulate`; ``signal=None`` for a record that will arrive in blocks
        (then ``fs`` is required and ``columns`` is not allowed).

    Returns
    -------
    SimulationPlan

    Raises
    ------
    BiodynError
        As :func:`simulate`.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 40.0)])
    >>> plan = plan_simulation(osc, None, fs=200.0, outputs=["a_m"])
    >>> plan.rate, plan.samples is None, list(plan.system.output_labels)
    (200.0, True, ['a_m'])
    """
    hold = _check_hold(hold)
    is_signal = isinstance(signal, Signal)
    columns_given = list(signal.names) if is_signal else None
    system = _as_system(model_or_system, excitation, inputs, outputs, columns_given)
    input_names = list(system.input_labels)
    if is_signal:
        if fs is not None:
            given = from_array([0.0, 0.0], fs).fs
            if not math.isclose(given, signal.fs, rel_tol=1e-9):
                raise BiodynError("fs", fs, f"differs from the signal's own rate {signal.fs:g} Hz; leave fs out")
        u = _signal_columns(signal, input_names, columns)
        rate, t0 = signal.fs, signal.t0
    else:
        if columns is not None:
            raise BiodynError("columns", columns, "only for a Signal; order the array's columns as the inputs instead")
        if fs is None:
            raise BiodynError("fs", None, "give the sample rate of the array, in Hz")
        rate, t0 = from_array([0.0, 0.0], fs).fs, 0.0  # the one validation of a sample rate
        u = None if signal is None else _array_samples(signal, rate, input_names)
    name = str(model_or_system.name) if is_model(model_or_system) else system.name
    band = record_band(rate, band_hz)
    x_start = _initial_state(x0, list(system.state_labels))
    residual = residualise(system, rate, band, name=name)  # refuses a rate too low for the band
    simulated = system
    if residual is not None:
        warnings.warn(residual.describe(name, rate), ResidualisationWarning, stacklevel=3)
        simulated, x_start = residual.system, residual.projection @ x_start
    a, b, c, d = _system_matrices(simulated)
    phi, bd, dd, gamma2 = _discrete(a, b, c, d, 1.0 / rate, hold)
    discrete = (phi, bd, c, dd, gamma2, balancing(a, phi))
    return SimulationPlan(system, rate, t0, hold, u, x_start, discrete, name, residual)


def simulate(
    model_or_system,
    signal,
    fs=None,
    excitation: str | None = None,
    inputs=None,
    outputs=None,
    hold: str = "zoh",
    *,
    x0=None,
    columns=None,
    band_hz=None,
) -> pd.DataFrame:
    """The time response of a model to a sampled vibration input (exact ZOH/FOH discretisation).

    Parameters
    ----------
    model_or_system : LumpedModel or control.StateSpace
        The body (e.g. :func:`~biodyn_ctrl.standing_model`), or any continuous-time system
        with named signals (time in s, ``s`` in rad/s)
        (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    signal : array_like or Signal
        Samples, one row per time step: 1-D for one input, 2-D (samples × inputs) for
        several, in SI units of the inputs (``a_base`` m/s², forces N); or a
        :class:`~biodyn_ctrl.signals.Signal` (e.g. from :func:`~biodyn_ctrl.signals.read_csv`),
        whose sample rate, start time ``t0`` and units are used (units must match).
    fs : float, optional
        Sample rate, Hz: required for an array; for a Signal leave it out (or give the
        same rate). Any rate: modes ringing at or above ``fs/2`` are residualised (see
        the module notes), unless that changes the record's band by more than 1 %.
    excitation : {"base", "force"}, optional
        ``"base"``: platform acceleration ``a_base`` under the feet; ``"force"``: forces
        at the ``inputs``. Default: inferred from ``inputs`` (``F_…``: force), and
        ``"base"`` when none is named (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`).
        Not used for a ``control.StateSpace`` (its own inputs are used).
    inputs : sequence of str, optional
        Inputs the signal drives, in column order. Base: ``["a_base"]`` (default). Force:
        e.g. ``["F_feet"]`` (100 N = 100 N on each foot); with ``excitation="force"`` and no
        inputs, the Signal's column names if they are force inputs.
    outputs : sequence of str, optional
        Output names (default: all of the system's): ``a_<dof>`` (m/s², absolute),
        ``z_<dof>`` (m, relative to the platform), ``F_base`` (N) for base excitation;
        ``x_<dof>`` (m), ``v_<dof>`` (m/s), ``a_<dof>`` (m/s²) for force excitation.
    hold : {"zoh", "foh"}
        Input held constant between samples, or interpolated linearly (see the module
        notes on the half-sample delay of ZOH).
    x0 : array_like or mapping, optional
        Initial state in the system's state order (``z_<dof>`` m then ``zdot_<dof>`` m/s,
        or ``x_``/``v_``), or ``{state name: value}`` (others 0). Default: body at rest.
    columns : sequence of str, optional
        For a Signal: the columns that feed ``inputs``, in order. Default: the columns
        named like the inputs, or the only column for one input.
    band_hz : float, optional
        The record's band, Hz: the highest frequency of its content that matters (at most
        ``fs/2``). Default ``fs/2.56``, the span of an FFT analyser at ``fs``. The change
        that residualisation makes is measured from 0 to it.

    Returns
    -------
    pandas.DataFrame
        Index ``"time (s)"`` (``t0 + k/fs``), one column per output named exactly as the
        signal; ``attrs["units"]`` maps each column to its SI unit (None for a name that
        does not tell), ``attrs`` also holds ``fs`` (Hz), ``hold``, ``inputs``, ``system`` and
        ``route`` (``"modal"`` or ``"schur"``, see :mod:`biodyn_ctrl.dynamics.time_domain.recursion`)
        and ``residualised_hz`` (natural frequencies of the residualised modes, Hz; empty
        when none).

    Raises
    ------
    BiodynError
        For an unknown excitation, hold, input, output or column; a column whose unit
        does not match its input; a signal of the wrong shape, with fewer than 2 or
        non-finite samples; a missing or conflicting ``fs``; a bad ``x0``; a ``band_hz``
        above ``fs/2``; and an ``fs`` so low that residualisation would change an output
        by more than 1 % in the band (the message gives the rate that would do).

    Warns
    -----
    ResidualisationWarning
        Once, when modes ring at or above ``fs/2``: which, and the change in the band.

    Examples
    --------
    A constant 1 m/s² platform acceleration under a damped oscillator: after settling,
    the mass follows the platform (a → 1 m/s²) and the force on the platform is m·a.

    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 40.0)])
    >>> df = simulate(osc, np.ones(2000), fs=200.0, outputs=["a_m", "F_base"])
    >>> df.index.name, df.attrs["units"]
    ('time (s)', {'a_m': 'm/s^2', 'F_base': 'N'})
    >>> round(float(df["a_m"].iloc[-1]), 6), round(float(df["F_base"].iloc[-1]), 6)
    (1.0, 2.0)
    """
    plan = plan_simulation(
        model_or_system, signal, fs, excitation, inputs, outputs, hold, x0=x0, columns=columns, band_hz=band_hz
    )
    recursion = plan.recursion(plan.samples[0])
    return plan.frame(recursion.run(plan.samples, BLOCK_SAMPLES), 0, recursion.route)
