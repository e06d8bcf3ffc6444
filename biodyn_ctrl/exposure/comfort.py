"""Comfort view of thesis section 7.6: whole-body r.m.s. acceleration against the BS 6841 action level.

BS 6841:1987 (thesis section 2.4.2) uses a fourth-power time dependency: vibration dose values
(VDV, m/s^1.75) above about 15 m/s^1.75 "will usually cause severe discomfort", the *action
level*. For a steady motion of frequency-weighted r.m.s. magnitude ``a_w`` lasting ``T`` seconds
the standard's estimated VDV (:func:`biodyn_ctrl.exposure.criteria.estimated_vdv`) is

    eVDV = 1.4 * a_w * T**0.25           (m/s^1.75; crest factor below about 6)

so the weighted r.m.s. magnitude that reaches the action level ``VDV`` in ``T`` is
``a_w = VDV / (1.4 * T**0.25)``, and the unweighted r.m.s. magnitude of a sinusoid at ``f`` Hz
that does so is ``a_w / |W_b(f)|`` with ``W_b`` the BS 6841 weighting for vertical whole-body
vibration. Those curves, for 1 s, 1 min, 1 h, 8 h and 24 h over 0.5-80 Hz, are thesis
Fig. 2.3; :func:`action_level_curves` computes them, :func:`comfort_assessment` sets a model's
whole-body r.m.s. acceleration (eq. 7.2, :mod:`biodyn_ctrl.dynamics.frequency_domain.half_power`) against them, and
:func:`biodyn_ctrl.plots.comfort_chart.plot_comfort_chart` draws them.

For a pure sinusoid the true VDV is ``(3/8)**0.25 * sqrt(2) = 1.107`` times ``a_w T**0.25``, so
the estimate with 1.4 is conservative by a factor 1.26 (tested against
:func:`biodyn_ctrl.exposure.metrics.vdv` of a sampled sine).

Units: frequency in Hz, acceleration in m/s^2 r.m.s., durations in s, VDV in m/s^1.75.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure import criteria as _exposure
from biodyn_ctrl.validation import positive_array

__all__ = [
    "ACTION_LEVEL_VDV",
    "EVDV_FACTOR",
    "FIG_2_3_DURATIONS",
    "duration_label",
    "action_level_rms",
    "wb_magnitude",
    "action_level_curves",
    "comfort_assessment",
]

#: BS 6841 action level, vibration dose value in m/s^1.75 (:data:`biodyn_ctrl.exposure.criteria.BS6841_ACTION_VDV`).
ACTION_LEVEL_VDV = _exposure.BS6841_ACTION_VDV
#: BS 6841 factor of the estimated vibration dose value, eVDV = 1.4 a_rms T^(1/4)
#: (:data:`biodyn_ctrl.exposure.criteria.EVDV_FACTOR`).
EVDV_FACTOR = _exposure.EVDV_FACTOR
#: The exposure durations of thesis Fig. 2.3, label -> seconds.
FIG_2_3_DURATIONS = {"1 s": 1.0, "1 min": 60.0, "1 h": 3600.0, "8 h": 8 * 3600.0, "24 h": 24 * 3600.0}

_METHODS = ("filter", "asymptotic")

# The "filter" Wb is biodyn_ctrl.exposure.weightings' realisable BS 6841 / ISO 8041-1 filter (band-limited
# at 0.4 and 100 Hz, a-v transition at 16 Hz, upward step 2.5-4 Hz, K = 1.024); BS 6841 itself
# draws Wb by its straight-line asymptotes, offered here as method="asymptotic".


def _positive_array(field: str, value: object, unit: str) -> np.ndarray:
    """Positive finite numbers in ``unit``, at least one (every duration, frequency and dose here)."""
    return positive_array(field, value, unit, allow_empty=False)


def duration_label(seconds: float) -> str:
    """A short label for an exposure duration: ``"1 s"``, ``"1 min"``, ``"8 h"``, ``"2.5 h"``.

    Parameters
    ----------
    seconds : float
        Duration in s (positive).

    Returns
    -------
    str
        The duration in the largest of h, min, s that gives a value of at least 1.

    Raises
    ------
    BiodynError
        If ``seconds`` is not a positive finite number.

    Examples
    --------
    >>> [duration_label(t) for t in (1.0, 60.0, 3600.0, 9000.0, 0.5)]
    ['1 s', '1 min', '1 h', '2.5 h', '0.5 s']
    """
    t = float(_positive_array("duration_s", seconds, "s").reshape(-1)[0])
    for unit, size in (("h", 3600.0), ("min", 60.0)):
        if t >= size:
            return f"{t / size:g} {unit}"
    return f"{t:g} s"


def action_level_rms(duration_s, *, vdv: float = ACTION_LEVEL_VDV):
    """Weighted r.m.s. acceleration whose eVDV reaches ``vdv`` in ``duration_s``: ``vdv / (1.4 T^(1/4))``.

    Parameters
    ----------
    duration_s : float or array_like
        Exposure duration in s (positive).
    vdv : float, optional
        The dose value in m/s^1.75; default the BS 6841 action level, 15.

    Returns
    -------
    float or numpy.ndarray
        Frequency-weighted r.m.s. acceleration in m/s^2; falls as ``T^(-1/4)`` (1.5 dB per
        doubling of the duration).

    Raises
    ------
    BiodynError
        If a duration or ``vdv`` is not a positive finite number.

    Examples
    --------
    >>> round(action_level_rms(3600.0), 4)         # one hour: 15 / (1.4 * 3600**0.25)
    1.3832
    """
    t = _positive_array("duration_s", duration_s, "s")
    if np.ndim(vdv) != 0:
        raise BiodynError("vdv", vdv, "must be a single positive number in m/s^1.75")
    level = float(_positive_array("vdv", vdv, "m/s^1.75"))
    result = level / _exposure.estimated_vdv(1.0, t)  # eVDV is proportional to a_w
    return float(result) if np.ndim(result) == 0 else result


def wb_magnitude(freqs_hz, *, method: str = "filter") -> np.ndarray:
    """Magnitude of the BS 6841 frequency weighting Wb (vertical whole-body vibration).

    Parameters
    ----------
    freqs_hz : array_like
        Frequencies in Hz (positive).
    method : {"filter", "asymptotic"}, optional
        ``"filter"`` (default): the realisable, band-limited filter of BS 6841 / ISO 8041-1,
        :func:`biodyn_ctrl.exposure.weightings.weighting_factor` ``("Wb", f)``, the magnitude of the
        python-control system :func:`biodyn_ctrl.exposure.weightings.weighting` ``("Wb")``; 1.054 at
        6.3 Hz. ``"asymptotic"``: the standard's straight-line
        approximation, 0.4 below 2 Hz, f/5 from 2 to 5 Hz, 1 from 5 to 16 Hz and 16/f above.

    Returns
    -------
    numpy.ndarray
        ``|Wb(f)|``, dimensionless, shaped like ``freqs_hz``.

    Raises
    ------
    BiodynError
        If a frequency is not positive and finite or ``method`` is unknown.

    Examples
    --------
    >>> round(float(wb_magnitude(100 / (2 * 3.141592653589793))), 4)   # ISO 8041 reference, 100 rad/s
    0.8126
    >>> wb_magnitude([1.0, 4.0, 10.0, 32.0], method="asymptotic").tolist()
    [0.4, 0.8, 1.0, 0.5]
    """
    if method not in _METHODS:
        raise BiodynError("method", method, f"must be one of {', '.join(map(repr, _METHODS))}")
    f = _positive_array("freqs_hz", freqs_hz, "Hz")
    if method == "asymptotic":
        return np.select([f < 2.0, f < 5.0, f <= 16.0], [np.full_like(f, 0.4), f / 5.0, np.ones_like(f)], 16.0 / f)
    from biodyn_ctrl.exposure.weightings import weighting_factor

    return np.asarray(weighting_factor("Wb", f), dtype=float)


def _durations(durations_s) -> dict[str, float]:
    if durations_s is None:
        return dict(FIG_2_3_DURATIONS)
    if isinstance(durations_s, Mapping):
        items = {str(k): v for k, v in durations_s.items()}
    elif isinstance(durations_s, Sequence | np.ndarray):
        items = {duration_label(t): t for t in np.asarray(durations_s, dtype=float).reshape(-1)}
    else:
        items = {duration_label(durations_s): durations_s}
    if not items:
        raise BiodynError("durations_s", durations_s, "must name at least one duration in s")
    return {k: float(_positive_array(f"durations_s[{k!r}]", v, "s").reshape(-1)[0]) for k, v in items.items()}


def action_level_curves(freqs_hz=None, durations_s=None, *, vdv: float = ACTION_LEVEL_VDV, method: str = "filter"):
    """Unweighted r.m.s. acceleration equivalent to the action level, by frequency (thesis Fig. 2.3).

    Parameters
    ----------
    freqs_hz : array_like, optional
        Frequencies in Hz; default 200 points logarithmically spaced over 0.5-80 Hz.
    durations_s : mapping of str to float, sequence of float or float, optional
        Exposure durations in s (a mapping gives the column labels); default
        :data:`FIG_2_3_DURATIONS` (1 s, 1 min, 1 h, 8 h, 24 h).
    vdv : float, optional
        Dose value in m/s^1.75; default the action level 15.
    method : {"filter", "asymptotic"}, optional
        Which Wb magnitude, see :func:`wb_magnitude`.

    Returns
    -------
    pandas.DataFrame
        Index ``freq_hz`` (Hz); one column per duration label; values ``vdv / (1.4 T^(1/4)
        |Wb(f)|)`` in m/s^2 r.m.s.; ``df.attrs`` holds ``durations_s``, ``vdv`` and ``method``.

    Raises
    ------
    BiodynError
        For non-positive frequencies, durations or ``vdv``, or an unknown ``method``.

    Examples
    --------
    >>> curves = action_level_curves([10.0], {"1 h": 3600.0}, method="asymptotic")
    >>> round(float(curves.loc[10.0, "1 h"]), 4)       # |Wb| = 1 at 10 Hz
    1.3832
    """
    import pandas as pd

    f = np.geomspace(0.5, 80.0, 200) if freqs_hz is None else _positive_array("freqs_hz", freqs_hz, "Hz").reshape(-1)
    durations = _durations(durations_s)
    weights = wb_magnitude(f, method=method)
    levels = action_level_rms(np.array(list(durations.values())), vdv=vdv)
    table = pd.DataFrame(
        levels[np.newaxis, :] / weights[:, np.newaxis], index=pd.Index(f, name="freq_hz"), columns=list(durations)
    )
    table.attrs.update(durations_s=durations, vdv=float(vdv), method=method, unit="m/s^2 r.m.s.")
    return table


def comfort_assessment(
    freqs_hz, acceleration, duration_s, *, kind: str = "rms", vdv: float = ACTION_LEVEL_VDV, method: str = "filter"
):
    """A model's whole-body acceleration at each frequency against the action level for one duration.

    Each frequency is treated as a steady sinusoidal exposure of ``duration_s`` at that frequency
    alone (thesis section 7.6 reads Fig. 7.12 against Fig. 2.3 this way).

    Parameters
    ----------
    freqs_hz : array_like, shape (n,)
        Excitation frequencies in Hz (positive).
    acceleration : array_like, shape (n,)
        Whole-body acceleration in m/s^2 at those frequencies (e.g. eq. 7.2 of the segment
        amplitudes, :func:`biodyn_ctrl.reproduction.whole_body.whole_body_acceleration`); complex values enter
        through their magnitude.
    duration_s : float
        Exposure duration in s.
    kind : {"rms", "amplitude"}, optional
        ``"rms"`` (default): ``acceleration`` is already an r.m.s. value over time, as the thesis
        treats its eq. 7.2 result. ``"amplitude"``: sinusoidal amplitudes (FRF magnitudes), whose
        r.m.s. over time is ``amplitude / sqrt(2)``.
    vdv : float, optional
        Dose value in m/s^1.75; default the action level 15.
    method : {"filter", "asymptotic"}, optional
        Which Wb magnitude, see :func:`wb_magnitude`.

    Returns
    -------
    pandas.DataFrame
        Index ``freq_hz``; columns ``a_rms`` (m/s^2), ``wb`` (``|Wb|``), ``a_w_rms`` (m/s^2),
        ``evdv`` (m/s^1.75), ``action_level_rms`` (unweighted m/s^2 that reaches ``vdv`` in
        ``duration_s``), ``ratio`` (``a_rms / action_level_rms`` = ``evdv / vdv``) and
        ``below_action_level`` (bool).

    Raises
    ------
    BiodynError
        For mismatched or non-finite input, negative accelerations, non-positive frequencies or
        duration, or unknown ``kind``/``method``.

    Examples
    --------
    >>> table = comfort_assessment([10.0], [2.0], 3600.0, method="asymptotic")
    >>> round(float(table["ratio"].iloc[0]), 3), bool(table["below_action_level"].iloc[0])
    (1.446, False)
    """
    import pandas as pd

    if kind not in ("rms", "amplitude"):
        reason = "must be 'rms' or 'amplitude' (sinusoidal amplitude, r.m.s. = amplitude/sqrt(2))"
        raise BiodynError("kind", kind, reason)
    f = _positive_array("freqs_hz", freqs_hz, "Hz").reshape(-1)
    try:
        raw = np.asarray(acceleration)
        a = np.abs(raw).astype(float).reshape(-1)
    except (TypeError, ValueError):
        raise BiodynError("acceleration", acceleration, "must be numbers in m/s^2") from None
    if a.size != f.size:
        raise BiodynError("acceleration", a.size, f"must have one value per frequency ({f.size})")
    if not np.all(np.isfinite(a)) or (not np.iscomplexobj(raw) and np.any(raw.reshape(-1) < 0)):
        raise BiodynError("acceleration", acceleration, "must be finite, non-negative accelerations in m/s^2")
    if np.ndim(duration_s) != 0:
        raise BiodynError("duration_s", duration_s, "must be a single duration in s (call once per duration)")
    a_rms = a / np.sqrt(2.0) if kind == "amplitude" else a
    weights = wb_magnitude(f, method=method)
    limit = action_level_rms(duration_s, vdv=vdv) / weights
    a_w = a_rms * weights
    table = pd.DataFrame(
        {
            "a_rms": a_rms,
            "wb": weights,
            "a_w_rms": a_w,
            "evdv": _exposure.estimated_vdv(a_w, duration_s),  # BS 6841's eVDV (duration checked above)
            "action_level_rms": limit,
            "ratio": a_rms / limit,
            "below_action_level": a_rms < limit,
        },
        index=pd.Index(f, name="freq_hz"),
    )
    table.attrs.update(duration_s=float(duration_s), vdv=float(vdv), method=method, kind=kind)
    return table
