"""The measured curves the calibrated bodies are fitted to and compared with, and how far off they are.

* :func:`iso5982_seat_to_head` — the ISO 5982:2001 mean seat-to-head transmissibility of seated
  adults, the standard's Annex C transfer function (data set ``iso5982_2001_seat_to_head``,
  :func:`~biodyn_ctrl.studies.published_data.measured_transfer_function`), 0.5–20 Hz;
* :func:`fairley_griffin_apparent_mass` — the normalised seated apparent mass of Fairley &
  Griffin (1989): their one-degree-of-freedom model with the stated ``ω0 = 31.4 rad/s`` and
  ``ζ = 0.475`` (data set ``fairley_griffin_1989_seated``), a sprung fraction ``μ`` on a spring
  and dashpot plus ``1 − μ`` moving with the seat (their ``m0``), divided by its modulus at the
  normalising frequency 0.5 Hz as their subjects' curves were. ``μ`` is **not stated** in the
  text read;
* the model's counterparts: :func:`seat_to_head` (``a_head / a_base``) and
  :func:`seat_apparent_mass` (``F_seat / a_base``, the force through the seat's elements only,
  as a force plate under the seat reads it, normalised at 0.5 Hz);
* :func:`curve_misfit` — how a model's curve departs from a measured one: the r.m.s. and the
  largest difference of the moduli and of the phases, the resonance, the peak and the phase at
  5 Hz of both.

Complex values in the package's phase convention (a lag is a negative phase); frequencies in Hz.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import scipy.optimize

from biodyn_ctrl.dynamics.frequency_domain.biodynamic import transmissibility
from biodyn_ctrl.dynamics.frequency_domain.responses import statespace_response
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.studies.published_data import measured_summary, measured_transfer_function
from biodyn_ctrl.validation import frequencies_hz

__all__ = [
    "ISO5982",
    "FAIRLEY_GRIFFIN",
    "SEATED_BAND_HZ",
    "iso5982_seat_to_head",
    "fairley_griffin_parameters",
    "fairley_griffin_apparent_mass",
    "seat_to_head",
    "seat_apparent_mass",
    "curve_peak",
    "curve_misfit",
]

#: The data sets of the two seated curves.
ISO5982 = "iso5982_2001_seat_to_head"
FAIRLEY_GRIFFIN = "fairley_griffin_1989_seated"
#: Where both seated curves are compared, Hz (the band of ISO 5982's transfer function).
SEATED_BAND_HZ = (0.5, 20.0)


@lru_cache(maxsize=1)
def _iso5982():
    return measured_transfer_function(ISO5982)


def iso5982_seat_to_head(freqs_hz) -> np.ndarray:
    """ISO 5982:2001's mean seat-to-head transmissibility (complex, 1), 0.5–20 Hz.

    Raises
    ------
    BiodynError
        For a frequency outside 0.5–20 Hz, where the standard defines it.

    Examples
    --------
    The values the transcriber checked against the standard's Table 3 (1.45 and 1.47):

    >>> np.round(np.abs(iso5982_seat_to_head([4.0, 5.0])), 4).tolist()
    [1.4719, 1.4652]
    """
    return _iso5982()(freqs_hz)


def fairley_griffin_parameters() -> tuple[float, float]:
    """``(ω0 in rad/s, ζ)`` of Fairley and Griffin's model, read from its data set.

    Examples
    --------
    >>> fairley_griffin_parameters()
    (31.4, 0.475)
    """
    table = measured_summary(FAIRLEY_GRIFFIN)
    omega = table.loc[table["unit"] == "rad/s", "value"]
    zeta = table.loc[table["quantity"].str.startswith("damping ratio"), "value"]
    return float(omega.iloc[0]), float(zeta.iloc[0])


def fairley_griffin_apparent_mass(freqs_hz, sprung_fraction: float, normalised_at_hz: float = 0.5) -> np.ndarray:
    """Fairley and Griffin's normalised seated apparent mass, complex, 1 at 0.5 Hz.

    ``M(f) = (1 − μ) + μ (1 + 2jζr)/(1 − r² + 2jζr)``, ``r = 2πf/ω0``, divided by ``|M|`` at
    ``normalised_at_hz``, with ``ω0 = 31.4`` rad/s and ``ζ = 0.475`` as stated.

    Parameters
    ----------
    freqs_hz : array_like
        Frequencies in Hz (≥ 0).
    sprung_fraction : float
        ``μ = m1/(m0 + m1)``, ``0 < μ ≤ 1`` (not stated by the source).
    normalised_at_hz : float
        The normalising frequency, Hz (the source's: 0.5 Hz).

    Raises
    ------
    BiodynError
        For a sprung fraction outside (0, 1].

    Examples
    --------
    With no mass on the seat (μ = 1) the curve peaks at 1.491 near 4.3 Hz, so no μ reaches
    the 1.50 that ISO 5982 specifies (as quoted by Giacomin):

    >>> f, peak = curve_peak(lambda x: fairley_griffin_apparent_mass(x, 1.0))
    >>> round(f, 2), round(peak, 3)
    (4.32, 1.491)
    """
    mu = float(sprung_fraction)
    if not 0.0 < mu <= 1.0:
        raise BiodynError(
            "sprung_fraction", sprung_fraction, "must be a fraction in (0, 1]: the sprung mass m1 over m0 + m1"
        )
    omega0, zeta = fairley_griffin_parameters()
    freqs = frequencies_hz("freqs_hz", freqs_hz)

    def shape(f):
        r = 2.0 * np.pi * np.asarray(f, dtype=float) / omega0
        return (1.0 - mu) + mu * (1.0 + 2j * zeta * r) / (1.0 - r * r + 2j * zeta * r)

    return shape(freqs) / abs(shape(normalised_at_hz))


def seat_to_head(model, freqs_hz) -> np.ndarray:
    """The model's complex seat-to-head transmissibility ``a_head / a_base`` (1)."""
    return transmissibility(model, freqs_hz, to="head").complex("a_head")


def seat_apparent_mass(model, freqs_hz, normalised_at_hz: float | None = 0.5) -> np.ndarray:
    """``F_seat / a_base``: the apparent mass at the seat (kg), or over its modulus at ``normalised_at_hz`` (1).

    The force through the seat's elements only (``F_seat`` of the state space), as a force
    plate under the seat reads it; the feet's share goes to the footrest.

    Parameters
    ----------
    model : LumpedModel
        A seated body (its ``metadata["supports"]`` names the seat).
    freqs_hz : array_like
        Frequencies in Hz.
    normalised_at_hz : float or None
        Divide by the modulus at this frequency (Hz); None: in kg.

    Examples
    --------
    >>> from biodyn_ctrl.body.seated import seated_model
    >>> round(float(abs(seat_apparent_mass(seated_model(), [0.0], None)[0])), 2)   # the seat carries 62.17 of 68.44 kg
    62.17
    """
    system = to_statespace(model, "base", outputs=["F_seat"])
    freqs = frequencies_hz("freqs_hz", freqs_hz)
    extra = [] if normalised_at_hz is None else [float(normalised_at_hz)]
    values = statespace_response(system, np.concatenate([extra, freqs]), algorithm="solve").complex("F_seat")
    return values if normalised_at_hz is None else values[1:] / abs(values[0])


def curve_peak(values, low: float = SEATED_BAND_HZ[0], high: float = SEATED_BAND_HZ[1]) -> tuple[float, float]:
    """``(frequency in Hz, modulus)`` of the largest ``|values(f)|`` on ``low``–``high``, refined.

    ``values`` maps an array of frequencies (Hz) to complex values. The maximum on an 800-point
    logarithmic grid is refined by bounded golden-section search between its neighbours.

    Examples
    --------
    >>> f, m = curve_peak(iso5982_seat_to_head)
    >>> round(f, 3), round(m, 4)
    (4.481, 1.5018)
    """
    grid = np.geomspace(low, high, 800)
    magnitude = np.abs(values(grid))
    i = int(np.argmax(magnitude))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    best = scipy.optimize.minimize_scalar(
        lambda f: -abs(values(np.array([f]))[0]), bounds=(a, b), method="bounded", options={"xatol": 1e-7}
    )
    return float(best.x), float(-best.fun)


def curve_misfit(model_curve, measured_curve, band_hz=SEATED_BAND_HZ, points: int = 800) -> dict:
    """How a model's complex curve departs from a measured one over a band.

    Parameters
    ----------
    model_curve, measured_curve : callable
        Each maps frequencies (Hz) to complex values.
    band_hz : (float, float)
        Where to compare, Hz.
    points : int
        Logarithmically spaced frequencies of the comparison.

    Returns
    -------
    dict
        ``magnitude_rms``, ``magnitude_max`` (of ``|H| − |Y|``, the curve's unit) and
        ``magnitude_max_at_hz``; ``phase_rms_deg``, ``phase_max_deg`` (of ``arg(H/Y)``);
        ``peak_hz``, ``peak`` and ``measured_peak_hz``, ``measured_peak``; ``phase_5hz_deg``
        and ``measured_phase_5hz_deg``.

    Examples
    --------
    >>> c = curve_misfit(iso5982_seat_to_head, iso5982_seat_to_head)
    >>> c["magnitude_max"], round(c["peak_hz"], 3)
    (0.0, 4.481)
    """
    grid = np.geomspace(*band_hz, points)
    h, y = np.asarray(model_curve(grid)), np.asarray(measured_curve(grid))
    dm = np.abs(h) - np.abs(y)
    dp = np.degrees(np.angle(h / y))
    peak_hz, peak = curve_peak(model_curve, *band_hz)
    measured_peak_hz, measured_peak = curve_peak(measured_curve, *band_hz)
    five = np.array([5.0])
    return {
        "magnitude_rms": float(np.sqrt(np.mean(dm**2))),
        "magnitude_max": float(np.abs(dm).max()),
        "magnitude_max_at_hz": float(grid[np.argmax(np.abs(dm))]),
        "phase_rms_deg": float(np.sqrt(np.mean(dp**2))),
        "phase_max_deg": float(np.abs(dp).max()),
        "peak_hz": peak_hz,
        "peak": peak,
        "measured_peak_hz": measured_peak_hz,
        "measured_peak": measured_peak,
        "phase_5hz_deg": float(np.degrees(np.angle(model_curve(five)[0]))),
        "measured_phase_5hz_deg": float(np.degrees(np.angle(measured_curve(five)[0]))),
    }
