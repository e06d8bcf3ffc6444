"""Active isolation of a body on an actuated support: LQR, LQG, H₂, H∞, against passive and skyhook.

:func:`active_isolation` designs a controller for the actuator of a support
(:func:`~biodyn_ctrl.design.blocks.isolator` or :func:`~biodyn_ctrl.design.blocks.seat`
with ``actuator=``) under the body (:func:`~biodyn_ctrl.design.mounting.mount`) that
minimises the frequency-weighted (ISO 8041-1, default ``Wk``) acceleration of the head -- or
of the seat surface -- under floor vibration, with penalties on the actuator force and the
stroke:

1. **Reduce.** The design sees the floor and the actuator to the head, the stroke and the
   measurements through a modal truncation (:func:`~biodyn_ctrl.design.reduction.modal_projection`):
   the modes below ``max_frequency_hz`` that these inputs excite and outputs see -- for the
   standing body, the antisymmetric (left/right) modes go, exactly, and the well-scaled
   modal coordinates keep the Riccati solvers free of scaling warnings.
2. **Generalised plant** (python-control systems wired by name,
   :func:`~biodyn_ctrl.design.wiring.connect`): the floor ``a_floor = √(S₀/2)·w`` with
   ``S₀`` the mean level of the stated floor PSD (white noise of unit intensity ``w``), the
   ISO weighting as a system (:func:`biodyn_ctrl.exposure.weightings.weighting`) on the
   head, penalised outputs ``z = [W·a_head, q·stroke, r·u]`` (``q``, ``r`` in (m/s²)/m and
   (m/s²)/N), and sensors (:func:`~biodyn_ctrl.design.blocks.sensor`) with white noise of
   PSD ``N`` on the measurements.
3. **Synthesis** (:mod:`biodyn_ctrl.design.synthesis`): ``"lqr"`` -- state feedback of the
   reduced state (a projection of the full one, every state taken as measured) and of the
   weighting filter, which the controller runs on the head acceleration; ``"lqg"`` -- that
   gain on a Kalman filter of the measurements; ``"h2"`` -- ``control.h2syn``; ``"hinf"`` --
   ``control.hinfsyn``.
4. **Check** on the full-order body: the closed loop must be stable (else
   :class:`~biodyn_ctrl.BiodynError`), and :attr:`ActiveIsolation.comparison` tabulates
   passive (actuator off), skyhook (Karnopp's damper to an inertial reference,
   ``u = −c_sky·v``, the platform's velocity from its accelerometer by a leaky integrator at
   0.1 Hz; D. Karnopp, *J. Mech. Des.* 117(B) (1995) 177-185) and the design under the same
   floor spectrum: weighted head r.m.s., SEAT, peak transmissibility, force and stroke r.m.s.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from biodyn_ctrl.design.blocks import sensor
from biodyn_ctrl.design.mounting import mount
from biodyn_ctrl.design.reduction import ModalProjection, modal_projection
from biodyn_ctrl.design.seat_rating import flat_psd, floor_spectra, weighted_rms_pair
from biodyn_ctrl.design.synthesis import PlantPartition, h2_controller, hinf_controller, lqg_controller, lqr_gain
from biodyn_ctrl.design.wiring import connect, relabel
from biodyn_ctrl.dynamics.systems import signal_units
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure.spectra import check_psd
from biodyn_ctrl.exposure.weightings import WEIGHTING_NAMES
from biodyn_ctrl.exposure.weightings import weighting as weighting_system
from biodyn_ctrl.validation import finite_number

__all__ = ["METHODS", "DEFAULT_NOISE_PSD", "STROKE_WEIGHT", "ActiveIsolation", "active_isolation", "skyhook_controller"]

#: The synthesis methods of :func:`active_isolation`.
METHODS = ("lqr", "lqg", "h2", "hinf")

#: Sensor noise PSD by measured quantity: an accelerometer of 1 mm/s²/√Hz, a displacement
#: sensor of 1 µm/√Hz (one-sided, (m/s²)²/Hz and m²/Hz).
DEFAULT_NOISE_PSD = {"a": 1e-6, "z": 1e-12}

#: Default stroke penalty, (m/s²)/m: (2π · 1 Hz)².
STROKE_WEIGHT = (2 * math.pi) ** 2

_SKYHOOK_CORNER_HZ = 0.1  # leaky integrator from acceleration to velocity
_STABILITY_MARGIN = 1e-9  # rad/s: poles must have Re < -margin * max(1, |λ|max)


@dataclass(frozen=True)
class ActiveIsolation:
    """An active-isolation design and its comparison with passive and skyhook isolation.

    Attributes
    ----------
    method : str
        One of :data:`METHODS`.
    controller : control.StateSpace
        ``u = K y``: inputs the measurements (``<signal>_meas``; for ``"lqr"`` the plant's
        states ``x0 …``), output the actuator command.
    closed_loop, passive, skyhook : control.StateSpace
        Input ``a_floor``; outputs every output of the mounted body and support and the
        actuator command (0 for passive).
    comparison : pandas.DataFrame
        One row per strategy (``passive``, ``skyhook``, the method), under :attr:`floor_psd`.
    design : PlantPartition
        The reduced generalised plant the controller was designed on.
    reduced : ModalProjection
        The modal truncation behind it.
    floor_psd : (numpy.ndarray, numpy.ndarray)
        The floor spectrum of the comparison: Hz, (m/s²)²/Hz.
    target, stroke, control_input : str
        The weighted output, the stroke output and the actuator input.
    gamma : float or None
        The H∞ norm achieved (``"hinf"`` only).
    """

    method: str
    controller: control.StateSpace
    closed_loop: control.StateSpace
    passive: control.StateSpace
    skyhook: control.StateSpace
    comparison: pd.DataFrame
    design: PlantPartition
    reduced: ModalProjection
    floor_psd: tuple
    target: str
    stroke: str
    control_input: str
    weighting: str
    gamma: float | None = None

    def plot(self, path=None, **options):
        """Transmissibility of the target, passive vs skyhook vs the design; see
        :func:`biodyn_ctrl.plots.isolation_plots.plot_isolation`."""
        from biodyn_ctrl.plots.isolation_plots import plot_isolation

        return plot_isolation(self, path=path, **options)


def _gain(name: str, inp: str, out: str, value: float) -> control.StateSpace:
    return control.ss([], [], [], [[float(value)]], name=name, inputs=[inp], outputs=[out])


def _stable(system: control.StateSpace) -> bool:
    poles = np.linalg.eigvals(np.asarray(system.A, float)) if system.nstates else np.zeros(0)
    scale = max(1.0, float(np.abs(poles).max(initial=0.0)))
    return bool(np.all(poles.real < -_STABILITY_MARGIN * scale))


def skyhook_controller(
    sensor_signal: str, damping: float, control_input: str, *, corner_hz: float = _SKYHOOK_CORNER_HZ
) -> control.StateSpace:
    """A skyhook damper: ``u = −c·v`` with ``v`` from an accelerometer by a leaky integrator.

    Parameters
    ----------
    sensor_signal : str
        The measured acceleration (controller input ``<signal>_meas``), m/s².
    damping : float
        Skyhook damping ``c`` in N·s/m (≥ 0).
    control_input : str
        The actuator command it drives (N).
    corner_hz : float
        Corner of the leaky integrator ``1/(s + 2π f_c)``, Hz.

    Returns
    -------
    control.StateSpace

    Examples
    --------
    Well above the corner the command is ``−c a / (jω)``, i.e. ``−c v``:

    >>> k = skyhook_controller("a_base", 500.0, "u_act")
    >>> w = 2 * np.pi * 10.0
    >>> complex(np.round(k(1j * w) * 1j * w / -500.0, 3))
    (1+0.01j)
    """
    c = finite_number("skyhook_damping", damping, "N·s/m", positive=True)
    wc = 2 * math.pi * finite_number("corner_hz", corner_hz, "Hz", positive=True, allow_zero=False)
    return control.ss(
        [[-wc]],
        [[1.0]],
        [[-c]],
        [[0.0]],
        name="skyhook",
        inputs=[f"{sensor_signal}_meas"],
        outputs=[control_input],
        states=["skyhook_v"],
    )


def _noise_levels(measurements: list[str], noise_psd) -> dict[str, float]:
    levels = {}
    for name in measurements:
        if noise_psd is None:
            value = DEFAULT_NOISE_PSD[name.partition("_")[0]]
        elif isinstance(noise_psd, Mapping):
            if name not in noise_psd:
                raise BiodynError("noise_psd", dict(noise_psd), f"give a value for each measurement {measurements}")
            value = noise_psd[name]
        else:
            value = noise_psd
        unit = f"({signal_units(name)})^2/Hz"
        levels[name] = finite_number(f"noise_psd[{name!r}]", value, unit, positive=True, allow_zero=False)
    return levels


def _design_plant(
    reduced: control.StateSpace,
    weight: control.StateSpace,
    *,
    stroke,
    u_name,
    measurements,
    level,
    force_weight,
    stroke_weight,
    noise,
) -> PlantPartition:
    """The generalised plant: states [reduced plant; weighting], inputs [w_floor, v_<meas>…, u], outputs [z; y]."""
    blocks = [
        _gain("floor", "w_floor", "a_floor", math.sqrt(level / 2.0)),
        reduced,
        weight,
        _gain("force_penalty", u_name, "z_force", force_weight),
    ]
    z = ["z_comfort", "z_force"]
    if stroke_weight > 0:
        blocks.append(_gain("stroke_penalty", stroke, "z_stroke", stroke_weight))
        z.insert(1, "z_stroke")
    noise_inputs, y = [], []
    for name in measurements:
        blocks += [
            sensor(name, noise=True),
            _gain(f"{name} noise", f"v_{name}", f"{name}_noise", math.sqrt(noise[name] / 2)),
        ]
        noise_inputs.append(f"v_{name}")
        y.append(f"{name}_meas")
    plant = connect(blocks, inputs=["w_floor", *noise_inputs, u_name], outputs=[*z, *y], name="design plant")
    return PlantPartition(plant, 1 + len(noise_inputs), 1, len(z), len(y))


def _lqr_controller(
    part: PlantPartition,
    reduced: ModalProjection,
    weight: control.StateSpace,
    plant: control.StateSpace,
    target: str,
    u_name: str,
) -> control.StateSpace:
    """State feedback ``u = −K_r T x − K_w x_w`` on the full plant's state ``x``.

    ``T x`` is the reduced state; the weighting state ``x_w`` is run inside the controller on
    the full plant's target ``t = C_t x + D_tu u`` (a function of the state and the command).
    """
    gain = lqr_gain(part)
    n_r = reduced.system.nstates
    k_r, k_w = gain[:, :n_r], gain[:, n_r:]
    a_w, b_w = np.asarray(weight.A, float), np.asarray(weight.B, float)
    row = plant.output_labels.index(target)
    c_t = np.asarray(plant.C, float)[[row]]
    d_tu = np.asarray(plant.D, float)[[row]][:, [plant.input_labels.index(u_name)]]
    feedback = k_r @ reduced.projection  # u = −feedback x − k_w x_w
    a_k = a_w - b_w @ d_tu @ k_w
    b_k = b_w @ (c_t - d_tu @ feedback)
    return control.ss(
        a_k,
        b_k,
        -k_w,
        -feedback,
        name="LQR",
        inputs=[f"x{k}" for k in range(plant.nstates)],
        outputs=[u_name],
        states=[f"LQR_{k}" for k in range(a_k.shape[0])],
    )


def _with_state_outputs(plant: control.StateSpace) -> control.StateSpace:
    n = plant.nstates
    return control.ss(
        plant.A,
        plant.B,
        np.vstack([plant.C, np.eye(n)]),
        np.vstack([plant.D, np.zeros((n, plant.ninputs))]),
        name=plant.name,
        inputs=list(plant.input_labels),
        outputs=[*plant.output_labels, *(f"x{k}" for k in range(n))],
        states=list(plant.state_labels),
    )


def _closed(
    plant: control.StateSpace, controller: control.StateSpace | None, u_name: str, measurements: list[str], name: str
) -> control.StateSpace:
    outputs = [label for label in plant.output_labels if not label.startswith("x") or not label[1:].isdigit()]
    if controller is None:
        passive = connect([plant], inputs=["a_floor"], outputs=outputs, zero_inputs=[u_name], name=name)
        return control.ss(
            passive.A,
            passive.B,
            np.vstack([passive.C, np.zeros((1, passive.nstates))]),
            np.vstack([passive.D, [[0.0]]]),
            name=name,
            inputs=["a_floor"],
            outputs=[*outputs, u_name],
            states=list(passive.state_labels),
        )
    sensors = [sensor(m) for m in measurements if f"{m}_meas" in controller.input_labels]
    return connect([plant, *sensors, controller], inputs=["a_floor"], outputs=[*outputs, u_name], name=name)


def _row(system, psd, target, stroke, u_name, weighting) -> dict:
    outputs = list(dict.fromkeys([target, "a_base", u_name, stroke]))
    outputs = [o for o in outputs if o in system.output_labels]
    grid, h, level = floor_spectra(system, psd, outputs=outputs)
    response = dict(zip(outputs, h))
    aw, floor_aw = weighted_rms_pair(grid, response[target], level, weighting)
    row = {f"{target} a_w (m/s^2)": aw, f"{target} / floor a_w (%)": 100.0 * aw / floor_aw}
    if "a_base" in response:
        row["SEAT (%)"] = 100.0 * weighted_rms_pair(grid, response["a_base"], level, weighting)[0] / floor_aw
    row["peak transmissibility (1)"] = float(np.abs(response[target]).max())
    row["actuator force r.m.s. (N)"] = float(np.sqrt(np.trapezoid(np.abs(response[u_name]) ** 2 * level, grid)))
    row["stroke r.m.s. (mm)"] = 1e3 * float(np.sqrt(np.trapezoid(np.abs(response[stroke]) ** 2 * level, grid)))
    return row


def active_isolation(
    model_or_system,
    support,
    method: str = "lqr",
    *,
    target: str = "a_head",
    weighting: str = "Wk",
    floor_psd=None,
    force_weight: float | None = None,
    stroke_weight: float = STROKE_WEIGHT,
    measurements=None,
    noise_psd=None,
    max_frequency_hz: float = 100.0,
    order: int | None = None,
    skyhook_damping: float | None = None,
    gamma_factor: float = 2.0,
) -> ActiveIsolation:
    """Design an active isolator (or active seat) for a body and compare it with passive and skyhook.

    Parameters
    ----------
    model_or_system : LumpedModel or control.StateSpace
        The body (any model with an element to ``"ground"``, or a base-excited system).
    support : control.StateSpace
        An actuated support: :func:`~biodyn_ctrl.design.blocks.isolator` or
        :func:`~biodyn_ctrl.design.blocks.seat` with ``actuator=``; its one input besides
        ``a_floor`` and ``F_base`` is the actuator command.
    method : {"lqr", "lqg", "h2", "hinf"}
        See the module notes.
    target : str
        The acceleration to minimise, default ``"a_head"`` (``"a_base"``: the seat surface).
    weighting : str
        ISO 8041-1 weighting of the target, default ``"Wk"``.
    floor_psd : (array_like, array_like), optional
        The floor's acceleration PSD (Hz, (m/s²)²/Hz) of the comparison; the design assumes
        white floor vibration at its mean level. Default: 1 m/s² r.m.s., flat over 0.5-80 Hz.
    force_weight : float, optional
        ``r`` in (m/s²)/N: a force ``F`` costs as much as ``r·F`` of weighted acceleration;
        default ``0.1 / M`` with ``M`` the supported mass (body and support).
    stroke_weight : float
        ``q`` in (m/s²)/m on the stroke (≥ 0); default :data:`STROKE_WEIGHT` = (2π·1 Hz)²,
        a stroke costing what its own acceleration would at 1 Hz.
    measurements : sequence of str, optional
        Measured outputs for ``"lqg"``, ``"h2"``, ``"hinf"``; default the acceleration and
        the stroke of the actuated stage (``["a_base", "z_isolator"]`` for an isolator).
    noise_psd : float or mapping, optional
        Sensor noise PSDs ((unit)²/Hz), one for all or per measurement; default
        :data:`DEFAULT_NOISE_PSD`.
    max_frequency_hz : float
        The design model keeps the modes up to this natural frequency, Hz.
    order : int, optional
        Or keep this many states (the most important modes; see
        :func:`~biodyn_ctrl.design.reduction.modal_projection`).
    skyhook_damping : float, optional
        ``c_sky`` in N·s/m for the skyhook row; default ``ω₁·M`` (a skyhook damping ratio of
        0.5 on the lowest mode ``ω₁`` of the passive system).
    gamma_factor : float
        ``"hinf"``: the controller's γ over the least achievable one (> 1); see
        :func:`~biodyn_ctrl.design.synthesis.hinf_controller`.

    Returns
    -------
    ActiveIsolation

    Raises
    ------
    BiodynError
        For an unknown method, a support without an actuator, an unknown or non-acceleration
        target, weights that are not positive (force, noise) or not non-negative (stroke),
        a bad floor PSD, a reduction that cannot be made, a synthesis that fails, or a
        controller that does not stabilise the full-order loop.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> from biodyn_ctrl.design.blocks import actuator, isolator
    >>> body = LumpedModel({"trunk": 50.0, "head": 5.0}, [("head", "trunk", 4e4), ("trunk", "ground", 6e4)],
    ...                    [("head", "trunk", 200.0), ("trunk", "ground", 600.0)])
    >>> design = active_isolation(body, isolator(20.0, 2e4, 300.0, actuator=actuator(50.0)), "lqr")
    >>> list(design.comparison.index)
    ['passive', 'skyhook', 'lqr']
    >>> bool(design.comparison.loc["lqr", "a_head a_w (m/s^2)"] < design.comparison.loc["passive", "a_head a_w (m/s^2)"])
    True
    """
    if method not in METHODS:
        raise BiodynError("method", method, f"use one of {list(METHODS)}")
    if weighting not in WEIGHTING_NAMES or weighting == "We":
        raise BiodynError(
            "weighting", weighting, f"use a translational weighting, one of {[w for w in WEIGHTING_NAMES if w != 'We']}"
        )
    plant = mount(model_or_system, support)
    extra = [label for label in plant.input_labels if label != "a_floor"]
    if len(extra) != 1:
        raise BiodynError(
            "support",
            support.name,
            "needs exactly one actuator input besides a_floor and F_base "
            f"(it has {extra}); build it with actuator=biodyn_ctrl.actuator(...)",
        )
    u_name = extra[0]
    if target not in plant.output_labels or signal_units(target, None) != "m/s^2":
        accelerations = [o for o in plant.output_labels if signal_units(o, None) == "m/s^2"]
        raise BiodynError("target", target, f"must be an acceleration of the mounted system, one of {accelerations}")
    strokes = [o for o in support.output_labels if o.startswith("z_")]
    sky_sensors = [o for o in support.output_labels if o.startswith("a_")]
    if not strokes:
        raise BiodynError("support", support.name, "has no stroke output (z_...): a rigid support cannot be actuated")
    stroke, sky_sensor = strokes[0], sky_sensors[0]
    measurements = (
        [sky_sensor, stroke]
        if measurements is None
        else ([measurements] if isinstance(measurements, str) else list(measurements))
    )
    for name in measurements:
        if name not in plant.output_labels or name.partition("_")[0] not in ("a", "z"):
            raise BiodynError(
                "measurements",
                name,
                "must be accelerations (a_...) or relative displacements (z_...) "
                f"of the mounted system: {[o for o in plant.output_labels if o[:2] in ('a_', 'z_')]}",
            )
    if len(set(measurements)) != len(measurements) or not measurements:
        raise BiodynError("measurements", measurements, "list each measured signal once (at least one)")
    psd = flat_psd(1.0, (0.5, 80.0)) if floor_psd is None else check_psd(floor_psd)
    freqs, values = psd
    level = float(np.trapezoid(values, freqs) / (freqs[-1] - freqs[0]))
    if level <= 0:
        raise BiodynError("floor_psd", "values", "must have power in its band")
    supported = (
        abs(float(np.real(plant[plant.output_labels.index("F_floor"), 0].dcgain())))
        if "F_floor" in plant.output_labels
        else float(getattr(model_or_system, "total_mass", 1.0))
    )
    if force_weight is None:
        r = 0.1 / supported
    else:
        r = finite_number("force_weight", force_weight, "(m/s^2)/N", positive=True, allow_zero=False)
    q = finite_number("stroke_weight", stroke_weight, "(m/s^2)/m", positive=True)
    noise = _noise_levels(measurements, noise_psd) if method != "lqr" else {}

    outputs = list(dict.fromkeys([target, stroke, *measurements]))
    channels = plant[[plant.output_labels.index(o) for o in outputs], [0, plant.input_labels.index(u_name)]]
    channels = control.ss(
        channels.A,
        channels.B,
        channels.C,
        channels.D,
        name="design model",
        inputs=["a_floor", u_name],
        outputs=outputs,
        states=list(plant.state_labels),
    )
    reduced = modal_projection(channels, order, max_frequency_hz=max_frequency_hz)
    weight = relabel(weighting_system(weighting, input_name=target, output_name="z_comfort"), name="weighting")
    part = _design_plant(
        reduced.system,
        weight,
        stroke=stroke,
        u_name=u_name,
        measurements=[] if method == "lqr" else measurements,
        level=level,
        force_weight=r,
        stroke_weight=q,
        noise=noise,
    )
    gamma = None
    if method == "lqr":
        controller = _lqr_controller(part, reduced, weight, plant, target, u_name)
        loop_plant = _with_state_outputs(plant)
    else:
        if method == "lqg":
            controller = lqg_controller(part)
        elif method == "h2":
            controller = h2_controller(part)
        else:
            controller, gamma = hinf_controller(part, gamma_factor=gamma_factor)
        loop_plant = plant
    closed = _closed(loop_plant, controller, u_name, measurements, f"{method} loop")
    if not _stable(closed):
        raise BiodynError(
            "method",
            method,
            "the controller designed on the reduced model does not stabilise the "
            "full body; raise max_frequency_hz or order, or the force_weight",
        )
    passive = _closed(plant, None, u_name, [], "passive")
    poles = np.linalg.eigvals(np.asarray(passive.A, float))
    c_sky = abs(poles).min() * supported if skyhook_damping is None else skyhook_damping
    sky = _closed(plant, skyhook_controller(sky_sensor, c_sky, u_name), u_name, [sky_sensor], "skyhook")
    rows = {
        label: _row(system, psd, target, stroke, u_name, weighting)
        for label, system in (("passive", passive), ("skyhook", sky), (method, closed))
    }
    table = pd.DataFrame.from_dict(rows, orient="index")
    table.index.name = "strategy"
    table.attrs = {
        "floor": f"floor PSD {freqs[0]:g}-{freqs[-1]:g} Hz, {math.sqrt(np.trapezoid(values, freqs)):.3g} m/s^2 r.m.s.",
        "skyhook damping (N s/m)": float(c_sky),
        "weighting": weighting,
    }
    return ActiveIsolation(
        method, controller, closed, passive, sky, table, part, reduced, psd, target, stroke, u_name, weighting, gamma
    )
