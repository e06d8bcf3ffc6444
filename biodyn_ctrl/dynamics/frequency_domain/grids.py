"""Frequency grids in Hz: the one builder, :func:`frequency_grid`.

Two spacings, as the users of this field draw and tabulate responses:

* **linear**, in a step that fits the range exactly (the thesis's Tables 7.2/7.3: 0-40 Hz in
  2 Hz steps): a step you give must divide the span (nothing is rounded); without one,
  :func:`fitting_step_hz` picks 2 Hz where it fits, else the largest 1-2-5 step below that
  does. ``points=`` with ``spacing="linear"`` gives that many equal steps instead;
* **logarithmic**, with a number of points (Bode plots, CSV exports: 500 points).

``resolve=`` adds dense points around every lightly damped mode of a model or system (a mode of
damping ratio ζ has a half-power band of ``2 ζ f_n``; where that is narrower than ten steps of
the grid, :func:`~biodyn_ctrl.dynamics.frequency_domain.solve.refine_at_poles` adds
``points_per_peak`` points over ``f_n ± peak_width·ζ·f_n``), so that a curve drawn on the grid
shows each peak at its true height. Without ``fmin_hz`` and ``fmax_hz`` the range is the
model's: its ``frequency_band_hz`` (the whole-body band of ISO 2631-1, 0.5-80 Hz, for the
standing body), else from half the lowest to twice the highest mode frequency, widened to whole
decades.

:func:`frequencies_argument` reads the ``freqs_hz`` argument of :func:`~biodyn_ctrl.bode` and of
the CSV export (None, a ``(fmin, fmax)`` tuple or the frequencies themselves) through it.
"""

from __future__ import annotations

import math

import numpy as np

from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.dynamics.frequency_domain.solve import mode_band_rad_s, refine_at_poles
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.validation import MAX_FREQUENCIES, finite_number, frequencies_hz, frequency_count

__all__ = [
    "SPACINGS",
    "PREFERRED_STEP_HZ",
    "PEAK_POINTS",
    "PLOT_POINTS",
    "fitting_step_hz",
    "frequency_grid",
    "frequencies_argument",
]

#: The spacings :func:`frequency_grid` builds.
SPACINGS = ("linear", "log")

#: The step of a linear grid where it fits the range, Hz (the thesis's tables).
PREFERRED_STEP_HZ = 2.0

#: Points added around each light mode and the half-width of that window in ``ζ f_n``, by spacing.
PEAK_POINTS = {"linear": (201, 20.0), "log": (41, 10.0)}

#: Log-spaced points of a plot or an export made without frequencies.
PLOT_POINTS = 500

#: How much finer than the preferred step a default step may be: 1-2-5 steps down to 1/100 of it.
FINEST_FITTING_FRACTION = 0.01


def _whole_steps(count: float) -> bool:
    """Whether ``count = span / step`` is a whole number, to the round-off :func:`frequency_grid` allows."""
    return abs(count - round(count)) <= 1e-9 * max(count, 1.0)


def fitting_step_hz(fmin_hz: float, fmax_hz: float, preferred_hz: float = PREFERRED_STEP_HZ) -> float:
    """The step in Hz of a default linear grid over ``fmin_hz``–``fmax_hz``: one that fits the range exactly.

    ``preferred_hz`` (the thesis's 2 Hz) where the span is a whole number of it; else the
    largest step of the 1-2-5 series below it (1, 0.5, 0.2, 0.1 … down to 1/100 of it)
    that divides the span; else the span in equal steps no wider than ``preferred_hz``.
    So a default grid never refuses a range: ``1``–``10`` Hz gets 1 Hz steps. Nothing is
    checked here (a non-finite or empty span gets ``preferred_hz`` back, and
    :func:`frequency_grid` refuses the range itself).

    Parameters
    ----------
    fmin_hz, fmax_hz : float
        First and last frequency in Hz.
    preferred_hz : float, optional
        The step wanted where it fits, Hz (positive); default 2.

    Returns
    -------
    float
        The step in Hz, at most ``preferred_hz``.

    Examples
    --------
    >>> fitting_step_hz(0, 40), fitting_step_hz(1, 10), fitting_step_hz(0.5, 20), fitting_step_hz(3, 7.7)
    (2.0, 1.0, 0.5, 0.1)
    >>> round(fitting_step_hz(1.234, 10), 12)  # no 1-2-5 step fits: 5 equal steps
    1.7532
    """
    span = float(fmax_hz) - float(fmin_hz)
    preferred = float(preferred_hz)
    if not (math.isfinite(span) and span > 0 and preferred > 0) or _whole_steps(span / preferred):
        return preferred
    decade = 10.0 ** math.floor(math.log10(preferred))
    candidates = sorted({m * decade * 10.0**-k for k in range(4) for m in (5.0, 2.0, 1.0)}, reverse=True)
    for step in candidates:
        if FINEST_FITTING_FRACTION * preferred <= step < preferred and _whole_steps(span / step):
            return step
    return span / math.ceil(span / preferred)


def _as_list(resolve) -> list:
    return list(resolve) if isinstance(resolve, (list, tuple)) else [resolve]


def _state_matrix(item) -> np.ndarray:
    """The state matrix of a model (its poles do not depend on the excitation; force needs no ground) or a system."""
    from biodyn_ctrl.dynamics.systems import as_system, to_statespace  # python-control only to resolve poles

    system = to_statespace(item, "force") if is_model(item) else as_system(item, field="resolve")
    return np.asarray(system.A, dtype=float)


def _band_of(item) -> tuple[float, float]:
    """A model's own band (``frequency_band_hz``), else its modes' band widened to whole decades, Hz."""
    band = getattr(item, "frequency_band_hz", None)
    if band is not None:
        return float(band[0]), float(band[1])
    lo, hi = mode_band_rad_s(_state_matrix(item))
    return 10.0 ** math.floor(math.log10(lo / (4 * math.pi))), 10.0 ** math.ceil(math.log10(hi / math.pi))


def _points(points) -> int:
    if isinstance(points, (bool, np.bool_)) or not isinstance(points, (int, np.integer)) or points < 2:
        raise BiodynError("points", points, f"must be a whole number of frequencies, 2 to {MAX_FREQUENCIES}")
    return frequency_count("points", points, int(points), fix="ask for fewer points")


def _range(fmin_hz, fmax_hz, resolve) -> tuple[float, float]:
    """``fmin_hz`` and ``fmax_hz`` as numbers in Hz; missing ones from the band of ``resolve``."""
    if fmin_hz is None or fmax_hz is None:
        if resolve is None:
            missing = "fmin_hz" if fmin_hz is None else "fmax_hz"
            raise BiodynError(
                missing, None, "give the range in Hz, or resolve= a model or system to take its band from"
            )
        band = _band_of(_as_list(resolve)[0])
        fmin_hz = band[0] if fmin_hz is None else fmin_hz
        fmax_hz = band[1] if fmax_hz is None else fmax_hz
    values = {}
    for field, value in (("fmin", fmin_hz), ("fmax", fmax_hz)):
        values[field] = finite_number(field, value, "Hz")
        if values[field] < 0:
            raise BiodynError(field, value, "must be a finite, non-negative frequency in Hz")
    if values["fmax"] < values["fmin"]:
        raise BiodynError("fmax", fmax_hz, f"must not be below fmin = {values['fmin']} Hz")
    frequencies_hz("fmax", values["fmax"])  # not beyond where w^2 overflows
    return values["fmin"], values["fmax"]


def _linear(fmin: float, fmax: float, step_hz, points) -> np.ndarray:
    if points is not None:
        count = _points(points)
        if fmax <= fmin:
            raise BiodynError("fmax", fmax, f"must be above fmin = {fmin} Hz for {count} points")
        return np.linspace(fmin, fmax, count)
    step_given = step_hz is not None
    step = finite_number("step", step_hz, "Hz") if step_given else fitting_step_hz(fmin, fmax)
    if step <= 0:
        raise BiodynError("step", step_hz, "must be positive (in Hz)")
    count = (fmax - fmin) / step
    frequency_count("step", step, count + 1, fix=f"use a larger step or a narrower span than {fmin:g}-{fmax:g} Hz")
    if not _whole_steps(count):
        raise BiodynError("step", step_hz, f"the span {fmin}–{fmax} Hz is not a whole number of steps")
    return np.linspace(fmin, fmax, int(round(count)) + 1)


def _log(fmin: float, fmax: float, points) -> np.ndarray:
    count = PLOT_POINTS if points is None else _points(points)
    if fmin <= 0:
        raise BiodynError("fmin", fmin, "must be positive (in Hz) for a logarithmic grid")
    if fmax <= fmin:
        raise BiodynError("fmax", fmax, f"must be above fmin = {fmin} Hz")
    grid = np.logspace(math.log10(fmin), math.log10(fmax), count)
    grid[0], grid[-1] = fmin, fmax
    return grid


def frequency_grid(
    fmin_hz: float | None = None,
    fmax_hz: float | None = None,
    step_hz: float | None = None,
    *,
    points: int | None = None,
    spacing: str | None = None,
    resolve=None,
    points_per_peak: int | None = None,
    peak_width: float | None = None,
) -> np.ndarray:
    """Frequencies in Hz from ``fmin_hz`` to ``fmax_hz`` inclusive: linear or logarithmic, optionally resolving peaks.

    Parameters
    ----------
    fmin_hz, fmax_hz : float, optional
        First and last frequency in Hz, ``0 ≤ fmin_hz ≤ fmax_hz`` (``> 0`` for a log grid).
        Default: the band of the first of ``resolve`` (its ``frequency_band_hz``, 0.5-80 Hz
        for the standing body, else its modes' band widened to whole decades).
    step_hz : float, optional
        Linear spacing in Hz; ``fmax_hz − fmin_hz`` must be a whole number of steps. Default
        (linear without ``points``): the step that fits (:func:`fitting_step_hz`, 2 Hz where it
        does).
    points : int, optional
        Number of frequencies: log-spaced (the default spacing with ``points``), or equal
        steps with ``spacing="linear"``.
    spacing : {"linear", "log"}, optional
        Default ``"log"`` when ``points`` is given, else ``"linear"``.
    resolve : LumpedModel, control.StateSpace or sequence of them, optional
        Add dense points around every lightly damped mode of these models or systems whose
        half-power band is narrower than ten steps of the grid.
    points_per_peak : int, optional
        Points added around each such mode; default 201 on a linear grid, 41 on a log grid.
    peak_width : float, optional
        Half-width of each added window in ``ζ f_n``; default 20 (linear) or 10 (log).

    Returns
    -------
    numpy.ndarray
        The grid in Hz, strictly increasing (one point when ``fmin_hz == fmax_hz``).

    Raises
    ------
    BiodynError
        For non-finite or negative values, ``fmax_hz < fmin_hz``, a non-positive step or a
        span that is not a whole number of steps (nothing is rounded), both ``step_hz`` and
        ``points``, a ``points`` that is not a whole number from 2 to
        :data:`~biodyn_ctrl.validation.MAX_FREQUENCIES`, an unknown spacing, or a ``resolve``
        that is no model or system.

    Examples
    --------
    >>> frequency_grid(0, 40, 2)[[0, 1, -1]].tolist(), frequency_grid(1, 10)[:3].tolist()
    ([0.0, 2.0, 40.0], [1.0, 2.0, 3.0])
    >>> frequency_grid(1, 100, points=3).tolist()
    [1.0, 10.0, 100.0]

    The preset body's fundamental (2.09 Hz, ζ ≈ 0.001) is narrower than a 0.02 Hz step:

    >>> from biodyn_ctrl import standing_model
    >>> len(frequency_grid(0.5, 40, 0.02)), len(frequency_grid(0.5, 40, 0.02, resolve=standing_model()))
    (1976, 3986)
    >>> f = frequency_grid(points=500, resolve=standing_model())  # the body's band, 0.5-80 Hz
    >>> float(f[0]), float(f[-1]), len(f) > 500
    (0.5, 80.0, True)
    """
    if spacing is not None and spacing not in SPACINGS:
        raise BiodynError("spacing", spacing, f"must be one of {list(SPACINGS)}")
    if step_hz is not None and points is not None:
        raise BiodynError("step_hz", step_hz, "give step_hz (even steps in Hz) or points, not both")
    spacing = spacing or ("log" if points is not None else "linear")
    if spacing == "log" and step_hz is not None:
        raise BiodynError("spacing", spacing, "a logarithmic grid takes points=, not step_hz")
    fmin, fmax = _range(fmin_hz, fmax_hz, resolve)
    grid = _linear(fmin, fmax, step_hz, points) if spacing == "linear" else _log(fmin, fmax, points)
    if resolve is None:
        return grid
    default_points, default_width = PEAK_POINTS[spacing]
    per_peak = default_points if points_per_peak is None else points_per_peak
    width = default_width if peak_width is None else finite_number("peak_width", peak_width, "")
    if isinstance(per_peak, bool) or not isinstance(per_peak, (int, np.integer)) or per_peak < 1:
        raise BiodynError("points_per_peak", per_peak, "must be a positive whole number")
    if not width > 0:
        raise BiodynError("peak_width", peak_width, "must be a positive number of ζ f_n")
    refined = grid
    for item in _as_list(resolve):
        added = refine_at_poles(_state_matrix(item), grid, points_per_peak=int(per_peak), widths=width)
        refined = np.union1d(refined, added)
    return refined


def frequencies_argument(freqs_hz, model_or_system=None, *, points: int = PLOT_POINTS) -> np.ndarray:
    """The ``freqs_hz`` argument of a plot or an export, in Hz: a grid made by :func:`frequency_grid`, or as given.

    Parameters
    ----------
    freqs_hz : None, tuple (fmin, fmax) or array_like
        None: ``points`` log-spaced over the band of ``model_or_system``; a tuple
        ``(fmin, fmax)`` in Hz: ``points`` log-spaced over it; both refined around the light
        modes of ``model_or_system`` (when given). Anything else is the frequencies themselves
        (positive, strictly increasing), used as they are.
    model_or_system : LumpedModel or control.StateSpace, optional
        Whose band and modes set the grid.
    points : int
        Log-spaced points of a grid made here; default 500.

    Returns
    -------
    numpy.ndarray
        Positive, strictly increasing frequencies in Hz.

    Raises
    ------
    BiodynError
        For frequencies that are not positive, finite and increasing, a tuple that is not
        ``(fmin, fmax)`` with ``fmin < fmax``, or None without a model or system.

    Examples
    --------
    >>> frequencies_argument((0.5, 40.0), points=5)[[0, -1]].tolist(), frequencies_argument([1.0, 2.0]).tolist()
    ([0.5, 40.0], [1.0, 2.0])
    """
    if freqs_hz is None:
        if model_or_system is None:
            raise BiodynError("freqs_hz", None, "give frequencies in Hz or a system to take them from")
        return frequency_grid(points=points, resolve=model_or_system)
    values = frequencies_hz("freqs_hz", freqs_hz, allow_zero=False, increasing=not isinstance(freqs_hz, tuple))
    if not isinstance(freqs_hz, tuple):
        return values
    if values.size != 2:
        raise BiodynError("freqs_hz", freqs_hz, "a tuple must be (fmin, fmax) in Hz; give points as a list or array")
    if values[1] <= values[0]:
        raise BiodynError("freqs_hz", freqs_hz, "(fmin, fmax) needs fmin < fmax, in Hz")
    return frequency_grid(float(values[0]), float(values[1]), points=points, resolve=model_or_system)
