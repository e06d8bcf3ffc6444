"""SEAT: the seat effective amplitude transmissibility of ISO 10326-1, two ways.

``SEAT = 100 % · a_w,interface / a_w,floor``: the frequency-weighted r.m.s. acceleration at
the interface (the seat surface, or the platform under the feet) over that of the floor it
stands on -- what the occupant feels on the support relative to what they would feel on the
floor itself (ISO 10326-1:2016; van Niekerk, Pielemeier & Greenberg, *J. Sound Vib.* 260
(2003) 867-888). 100 % for a rigid support; below 100 % where the support isolates. For
shocky floors the VDV form ``100 % · VDV_interface / VDV_floor`` is used.

From a time record
    The floor record drives the system and the analog ISO 8041-1 weighting
    (:func:`biodyn_ctrl.exposure.weightings.weighting`) cascaded behind both the interface
    and the floor, simulated exactly (:func:`biodyn_ctrl.dynamics.time_domain.simulation.simulate`, ZOH
    or FOH), so both weighted signals come from the same exact discretisation.
From a floor PSD
    ``a_w² = ∫ |W(f) H(f)|² S(f) df`` with ``S`` the one-sided floor acceleration PSD in
    (m/s²)²/Hz (linearly interpolated between the points given) and ``H`` the system's
    response, by the trapezoidal rule on a dense grid refined at the lightly damped poles.

On the same input the two agree (``tests/dynamics/test_seat_rating.py``: a multisine record
built from a PSD).
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from biodyn_ctrl.design.wiring import connect, relabel
from biodyn_ctrl.dynamics.frequency_domain.solve import refine_at_poles, ss_response
from biodyn_ctrl.dynamics.systems import signal_units
from biodyn_ctrl.dynamics.time_domain.simulation import simulate
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.exposure.metrics import vdv
from biodyn_ctrl.exposure.spectra import check_psd
from biodyn_ctrl.exposure.weightings import WEIGHTING_NAMES, weighting_response
from biodyn_ctrl.exposure.weightings import weighting as weighting_system
from biodyn_ctrl.validation import finite_number

__all__ = ["SeatValue", "seat_value", "floor_spectra", "psd_weighted_rms", "weighted_rms_pair", "psd_rms", "flat_psd"]

_GRID_POINTS = 1000


@dataclass(frozen=True)
class SeatValue:
    """A SEAT value and what it was computed from.

    Attributes
    ----------
    percent : float
        ``100 · a_w,interface / a_w,floor``, %.
    interface_rms, floor_rms : float
        Weighted r.m.s. accelerations, m/s².
    vdv_percent : float or None
        ``100 · VDV_interface / VDV_floor``, % (time records only).
    interface_vdv, floor_vdv : float or None
        Vibration dose values, m/s^1.75 (time records only).
    method : str
        ``"time record"`` or ``"PSD"``.
    weighting, output, input : str
        The ISO 8041-1 weighting and the signals compared.
    """

    percent: float
    interface_rms: float
    floor_rms: float
    vdv_percent: float | None
    interface_vdv: float | None
    floor_vdv: float | None
    method: str
    weighting: str
    output: str
    input: str


def _channel(system, output: str, input: str, weighting_name: str) -> control.StateSpace:
    if not isinstance(system, control.StateSpace) or system.isdtime(strict=True):
        raise BiodynError(
            "system",
            getattr(system, "name", system),
            "must be a continuous-time control.StateSpace, e.g. biodyn_ctrl.mount(body, support)",
        )
    if weighting_name not in WEIGHTING_NAMES:
        raise BiodynError("weighting", weighting_name, f"use one of {list(WEIGHTING_NAMES)}")
    for field, name, labels in (("output", output, system.output_labels), ("input", input, system.input_labels)):
        if name not in labels:
            raise BiodynError(
                field,
                name,
                f"not a signal of {system.name}; {did_you_mean(name, labels)}its {field}s are {list(labels)}",
            )
        unit = signal_units(name, None)
        if unit != "m/s^2" or weighting_name == "We":
            what = "rotational acceleration (rad/s^2)" if weighting_name == "We" else "acceleration (m/s^2)"
            raise BiodynError(
                "weighting",
                weighting_name,
                f"weights {what}, but {field} {name} is in {unit or 'an unknown unit'}; "
                "SEAT compares translational accelerations (a_...)",
            )
    i, j = system.output_labels.index(output), system.input_labels.index(input)
    return control.ss(
        system.A,
        system.B[:, [j]],
        system.C[[i], :],
        system.D[[i]][:, [j]],
        name="channel",
        inputs=["u"],
        outputs=["y"],
        states=list(system.state_labels),
    )


def flat_psd(rms: float, band_hz=(0.5, 80.0), points: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """A flat (band-limited white) acceleration PSD with a given unweighted r.m.s.

    The floor spectrum of :func:`seat_value` (``psd=``) and of
    :func:`~biodyn_ctrl.design.isolation_design.active_isolation` when no measured
    spectrum is at hand: the same power at every frequency of the band, zero outside it.

    Parameters
    ----------
    rms : float
        The floor's r.m.s. acceleration over the band, m/s² (positive).
    band_hz : (float, float)
        Lower and upper frequency, Hz, ``0 <= f1 < f2``; default the whole-body band 0.5-80 Hz.
    points : int
        Number of frequencies returned, at least 2 (the PSD is constant between them).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Frequencies in Hz and the PSD ``rms² / (f2 − f1)`` in (m/s²)²/Hz.

    Raises
    ------
    BiodynError
        For an ``rms`` that is not a positive number, a band that is not two frequencies
        ``0 <= f1 < f2``, or ``points`` that is not a whole number of at least 2.

    Examples
    --------
    >>> f, s = flat_psd(1.0, (1.0, 81.0))
    >>> f.tolist(), s.tolist()
    ([1.0, 81.0], [0.0125, 0.0125])
    """
    amplitude = finite_number("rms", rms, "m/s^2", positive=True, allow_zero=False)
    if isinstance(band_hz, (str, bytes)) or not hasattr(band_hz, "__len__") or len(band_hz) != 2:
        raise BiodynError("band_hz", band_hz, "must be (f1, f2) in Hz with 0 <= f1 < f2")
    lo, hi = (finite_number("band_hz", value, "Hz") for value in band_hz)
    if not 0 <= lo < hi:
        raise BiodynError("band_hz", band_hz, "must be (f1, f2) in Hz with 0 <= f1 < f2")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)) or points < 2:
        raise BiodynError("points", points, "must be a whole number of at least 2 frequencies")
    level = amplitude * amplitude / (hi - lo)  # inf, not OverflowError, for a huge rms
    if not np.isfinite(level):
        raise BiodynError("rms", rms, "is so large that its square overflows; give the r.m.s. in m/s^2")
    return np.linspace(lo, hi, int(points)), np.full(int(points), level)


def _grid(system: control.StateSpace, freqs: np.ndarray) -> np.ndarray:
    lo, hi = freqs[0], freqs[-1]
    start = lo if lo > 0 else min(freqs[1], hi) * 1e-3
    dense = np.geomspace(start, hi, _GRID_POINTS)
    grid = np.union1d(freqs, dense)
    grid = grid[(grid >= lo) & (grid <= hi)]
    positive = grid[grid > 0]
    refined = refine_at_poles(np.asarray(system.A, float), positive) if system.nstates else positive
    return np.union1d(grid[grid == 0], refined)


def floor_spectra(system, psd, *, outputs, input: str = "a_floor"):
    """The responses of some outputs on the integration grid of a floor PSD, computed once.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system.
    psd : (array_like, array_like)
        Frequencies (Hz, increasing) and the one-sided PSD of ``input``, linearly
        interpolated in between; nothing outside.
    outputs : sequence of str
        Output names.
    input : str
        The input the PSD drives.

    Returns
    -------
    grid : numpy.ndarray
        Frequencies, Hz: the PSD's, a dense logarithmic grid and points around the lightly
        damped poles (:func:`~biodyn_ctrl.dynamics.frequency_domain.solve.refine_at_poles`).
    response : numpy.ndarray
        Complex, ``(len(outputs), len(grid))``.
    level : numpy.ndarray
        The PSD on the grid.

    Examples
    --------
    >>> import control
    >>> gain = control.ss([], [], [], [[2.0]], inputs=["a_floor"], outputs=["F_x"])
    >>> grid, h, level = floor_spectra(gain, flat_psd(1.0, (1.0, 10.0)), outputs=["F_x"])
    >>> float(h[0, 0].real), float(level[0])
    (2.0, 0.1111111111111111)
    """
    if not isinstance(system, control.StateSpace) or system.isdtime(strict=True):
        raise BiodynError("system", getattr(system, "name", system), "must be a continuous-time control.StateSpace")
    outputs = [outputs] if isinstance(outputs, str) else list(outputs)
    for field, names, labels in (("output", outputs, system.output_labels), ("input", [input], system.input_labels)):
        for name in names:
            if name not in labels:
                raise BiodynError(
                    field,
                    name,
                    f"not a signal of {system.name}; {did_you_mean(name, labels)}its {field}s are {list(labels)}",
                )
    rows = [system.output_labels.index(name) for name in outputs]
    j = system.input_labels.index(input)
    channel = control.ss(system.A, system.B[:, [j]], system.C[rows, :], system.D[rows][:, [j]])
    freqs, values = check_psd(psd)
    grid = _grid(channel, freqs)
    return grid, ss_response(channel, 2 * np.pi * grid)[:, 0, :], np.interp(grid, freqs, values)


def psd_weighted_rms(system, psd, *, output: str, input: str = "a_floor", weighting: str = "Wk") -> tuple[float, float]:
    """Weighted r.m.s. of an output and of the input under an input acceleration PSD.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system with the ``input`` and ``output`` (both accelerations).
    psd : (array_like, array_like)
        Frequencies (Hz, increasing) and the one-sided input PSD ((m/s²)²/Hz), linearly
        interpolated in between; nothing outside.
    output, input : str
        Signal names.
    weighting : str
        ISO 8041-1 weighting applied to both.

    Returns
    -------
    (float, float)
        ``a_w`` of the output and of the input, m/s².

    Examples
    --------
    >>> import control
    >>> same = control.ss([], [], [], [[1.0]], inputs=["a_floor"], outputs=["a_base"])
    >>> out, inp = psd_weighted_rms(same, flat_psd(1.0, (1.0, 80.0)), output="a_base")
    >>> round(out / inp, 12)
    1.0
    """
    _channel(system, output, input, weighting)  # the checks: signals, units, weighting
    grid, h, level = floor_spectra(system, psd, outputs=[output], input=input)
    return weighted_rms_pair(grid, h[0], level, weighting)


def weighted_rms_pair(grid, response, level, weighting: str) -> tuple[float, float]:
    """``√∫|W H|² S df`` and ``√∫|W|² S df`` on a grid (Hz) for one response ``H``."""
    w = weighting_response(weighting, grid)
    inp = np.trapezoid(np.abs(w) ** 2 * level, grid)
    if inp <= 0:
        raise BiodynError(
            "psd", "values", "the weighted floor PSD is zero; give a spectrum with power in the weighting's band"
        )
    return float(np.sqrt(np.trapezoid(np.abs(w * response) ** 2 * level, grid))), float(np.sqrt(inp))


def psd_rms(system, psd, *, output: str, input: str = "a_floor") -> float:
    """Unweighted r.m.s. of any output under an input acceleration PSD: ``√∫ |H(f)|² S(f) df``.

    Parameters
    ----------
    system : control.StateSpace
        Continuous-time system.
    psd : (array_like, array_like)
        Frequencies (Hz) and the one-sided PSD of ``input`` ((m/s²)²/Hz), as for
        :func:`psd_weighted_rms`.
    output, input : str
        Signal names; the result is in the output's unit (N, m, m/s² …).

    Returns
    -------
    float

    Examples
    --------
    >>> import control
    >>> double = control.ss([], [], [], [[2.0]], inputs=["a_floor"], outputs=["F_x"])
    >>> round(psd_rms(double, flat_psd(3.0, (1.0, 10.0)), output="F_x"), 12)
    6.0
    """
    grid, h, level = floor_spectra(system, psd, outputs=[output], input=input)
    return float(np.sqrt(np.trapezoid(np.abs(h[0]) ** 2 * level, grid)))


def seat_value(
    system,
    floor=None,
    fs: float | None = None,
    *,
    psd=None,
    weighting: str = "Wk",
    output: str = "a_base",
    input: str = "a_floor",
    settle_s: float = 0.0,
    hold: str = "foh",
    band_hz: float | None = None,
) -> SeatValue:
    """The SEAT value of a support under a floor time record or a floor PSD (ISO 10326-1).

    Parameters
    ----------
    system : control.StateSpace
        The body on its support, e.g. :func:`~biodyn_ctrl.design.mounting.mount`, with the
        floor acceleration as input.
    floor : array_like, optional
        Floor acceleration samples, m/s², at ``fs``.
    fs : float, optional
        Sample rate of ``floor``, Hz; any rate at least twice the record's content: modes
        ringing at or above ``fs/2`` are residualised (their static part kept; see
        :mod:`~biodyn_ctrl.dynamics.time_domain.residualisation`), unless that changes a
        weighted signal by more than 1 % in the record's band.
    psd : (array_like, array_like), optional
        Instead of a record: frequencies (Hz) and the floor's one-sided acceleration PSD,
        (m/s²)²/Hz (see :func:`psd_weighted_rms`, :func:`flat_psd`).
    weighting : str
        ISO 8041-1 weighting, default ``"Wk"`` (vertical, whole body).
    output : str
        The interface acceleration, default ``"a_base"`` (the seat surface or platform);
        ``"a_head"`` gives the head's effective transmissibility.
    input : str
        The floor acceleration input, default ``"a_floor"``.
    settle_s : float
        Time record: seconds discarded at the start (the systems start at rest).
    hold : {"foh", "zoh"}
        Time record: the input between samples (see :func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate`).
    band_hz : float, optional
        Time record: the band of its content that matters, Hz (default ``fs/2.56``).

    Returns
    -------
    SeatValue

    Raises
    ------
    BiodynError
        For both or neither of ``floor`` and ``psd``, a missing ``fs``, a sample rate below
        twice ``band_hz`` or so low that residualisation would change the result, a weighting that does not weight the signals' quantity (a force,
        a displacement, or ``We`` on translation), an unknown signal, a bad PSD, or a
        ``settle_s`` that leaves no samples.

    Examples
    --------
    A rigid platform passes the floor's motion unchanged: SEAT = 100 %.

    >>> from biodyn_ctrl import LumpedModel
    >>> from biodyn_ctrl.design.blocks import isolator
    >>> from biodyn_ctrl.design.mounting import mount
    >>> body = LumpedModel({"m": 60.0}, [("m", "ground", 3e4)], [("m", "ground", 300.0)])
    >>> rigid = mount(body, isolator(10.0, None))
    >>> round(seat_value(rigid, psd=flat_psd(1.0)).percent, 9)
    100.0
    >>> soft = mount(body, isolator(10.0, 2e4, 400.0))
    >>> seat_value(soft, psd=flat_psd(1.0)).percent < 100.0
    True
    """
    if (floor is None) == (psd is None):
        raise BiodynError(
            "floor",
            "both" if floor is not None else None,
            "give either a floor record (floor=samples, fs=Hz) or a floor PSD (psd=(freqs_hz, values))",
        )
    if psd is not None:
        for field, value in (("fs", fs), ("band_hz", band_hz)):
            if value is not None:
                raise BiodynError(field, value, "applies to a time record only; a PSD carries its own frequencies")
        out, inp = psd_weighted_rms(system, psd, output=output, input=input, weighting=weighting)
        return SeatValue(100.0 * out / inp, out, inp, None, None, None, "PSD", weighting, output, input)
    channel = _channel(system, output, input, weighting)
    if fs is None:
        raise BiodynError("fs", None, "give the sample rate of the floor record, in Hz")
    chain = connect(
        [
            channel,
            relabel(weighting_system(weighting, input_name="y", output_name="aw_out"), name="w_out"),
            relabel(weighting_system(weighting, input_name="u", output_name="aw_in"), name="w_in"),
        ],
        inputs=["u"],
        outputs=["aw_out", "aw_in"],
        name=f"{system.name} weighted",
    )
    frame = simulate(chain, floor, fs, hold=hold, band_hz=band_hz)
    try:
        skip = float(settle_s)
    except (TypeError, ValueError):
        raise BiodynError("settle_s", settle_s, "must be a number of seconds") from None
    rate = frame.attrs["fs"]
    start = int(round(skip * rate))
    if not np.isfinite(skip) or skip < 0 or start >= len(frame) - 1:
        raise BiodynError(
            "settle_s", settle_s, f"must be at least 0 and shorter than the record ({len(frame) / rate:g} s)"
        )
    aw_out = frame["aw_out"].to_numpy()[start:]
    aw_in = frame["aw_in"].to_numpy()[start:]
    rms_out, rms_in = float(np.sqrt(np.mean(aw_out**2))), float(np.sqrt(np.mean(aw_in**2)))
    if rms_in <= 0:
        raise BiodynError(
            "floor", "record", "its weighted r.m.s. is zero; give a record with vibration in the weighting's band"
        )
    vdv_out, vdv_in = vdv(aw_out, rate), vdv(aw_in, rate)
    return SeatValue(
        100.0 * rms_out / rms_in,
        rms_out,
        rms_in,
        100.0 * vdv_out / vdv_in,
        vdv_out,
        vdv_in,
        "time record",
        weighting,
        output,
        input,
    )
