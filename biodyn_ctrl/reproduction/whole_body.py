"""Chapter 7 report, computing part 3: whole-body motion (eq. 7.2, Table 7.5, Fig. 7.12) and the comfort view (7.6).

:func:`whole_body_rms` is the r.m.s. over body segments of section 7.6.1 (eq. 7.2);
:func:`whole_body_acceleration` picks the thesis's ten segments out of the accelerations
of the fifteen dofs of the standing model.

What the thesis's Table 7.5 is
    Its "whole-body acceleration" is eq. 7.2 over the ten segments of the *displacement*
    amplitudes of Tables 7.2/7.3 multiplied by ``omega = 2 pi f`` (rad/s) -- dimensionally a
    velocity, ``omega |x|``, not an acceleration ``omega**2 |x|``: the worked example's 0.1913
    at 2 Hz is ``4 pi x 0.0152 mm`` (Table 7.2's head, 1.52 mm x 100). At 0 Hz the printed
    values are the displacement r.m.s. itself. :func:`table_7_5_consistency` shows this row by
    row; :func:`whole_body_curves` computes any of the three quantities from the model.

What our Table 7.5 shows
    :func:`whole_body_table`: eq. 7.2 (the r.m.s. *over the ten segments*) of the acceleration
    *amplitudes* ``omega**2 |x|`` in m/s^2 -- the thesis's definition applied to a true
    acceleration -- and, beside it, the time r.m.s. of that sinusoidal motion, amplitude/sqrt(2),
    which is the quantity BS 6841 (and so the comfort view) needs; plus the velocity reading
    ``omega |x|`` in mm/s that reproduces the thesis's numbers.

Computing only. Units: Hz, m, m/s, m/s^2, N, s. Force amplitudes act on each member of an
input group (``F_feet``: 100 N on each foot), as in the thesis.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from biodyn_ctrl.body.standing import DOFS
from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure.comfort import FIG_2_3_DURATIONS, comfort_assessment
from biodyn_ctrl.reproduction.response_tables import (
    LOAD_CASES,
    _printed_at,
    harmonic_response,
    thesis_data_table,
)

__all__ = [
    "STANDING_DOFS",
    "THESIS_RMS_SEGMENTS",
    "whole_body_rms",
    "whole_body_acceleration",
    "whole_body_curves",
    "thesis_table_7_5",
    "table_7_5_consistency",
    "whole_body_table",
    "comfort_table",
    "comfort_exceedance",
]

#: The dofs of the 15-mass standing model, in model order (thesis Fig. 4.5, masses M1..M15):
#: :data:`biodyn_ctrl.body.standing.DOFS`.
STANDING_DOFS = DOFS

#: The ten distinct segments of eq. 7.2 (X1, X2, X3, X4=X5, X6=X7, X8, X9, X10=X11, X12=X13,
#: X14=X15): one of each left/right pair -- the right one, the first of each pair in model order.
THESIS_RMS_SEGMENTS = (
    "head",
    "neck",
    "upper_torso",
    "right_upper_arm",
    "right_lower_arm",
    "central_torso",
    "lower_torso",
    "right_upper_leg",
    "right_lower_leg",
    "right_foot",
)

_QUANTITY_UNIT = {"x": "m", "v": "m/s", "a": "m/s^2"}


def _load_cases(load_cases) -> dict[str, str]:
    if not isinstance(load_cases, Mapping) or not load_cases:
        reason = "must be a non-empty mapping label -> input name, e.g. {'feet': 'F_feet'}"
        raise BiodynError("load_cases", load_cases, reason)
    return {str(k): str(v) for k, v in load_cases.items()}


def whole_body_curves(
    model,
    freqs_hz=None,
    *,
    amplitude_n: float = 100.0,
    quantity: str = "a",
    segments: str = "thesis",
    load_cases=LOAD_CASES,
) -> pd.DataFrame:
    """Whole-body r.m.s. (eq. 7.2) of the segment amplitudes for each load case (Table 7.5, Fig. 7.12).

    Parameters
    ----------
    model : LumpedModel
        The 15-mass standing model (dofs :data:`biodyn_ctrl.reproduction.whole_body.STANDING_DOFS`).
    freqs_hz : array_like, optional
        Frequencies in Hz; default 0-40 Hz in 2 Hz steps, as the thesis.
    amplitude_n : float, optional
        Force amplitude in N on each member of the input group; default 100 N.
    quantity : {"a", "v", "x"}, optional
        Amplitudes averaged: acceleration (m/s^2, default), velocity (m/s; the quantity of the
        thesis's Table 7.5) or displacement (m).
    segments : {"thesis", "all"}, optional
        The ten segments of eq. 7.2 or all fifteen dofs.
    load_cases : mapping of str to str, optional
        Column label -> force input; default :data:`LOAD_CASES` (feet, hands).

    Returns
    -------
    pandas.DataFrame
        Index ``freq_hz``; one column per load case; spatial r.m.s. of the amplitudes in the
        unit of ``quantity`` (``attrs["unit"]``). These are amplitudes of sinusoids; their r.m.s.
        over time is ``1/sqrt(2)`` of them.

    Raises
    ------
    BiodynError
        For an unknown quantity, load case or input, or bad frequencies.

    Examples
    --------
    >>> from biodyn_ctrl.body.standing import thesis_model
    >>> curves = whole_body_curves(thesis_model(), [2.0, 10.0])
    >>> list(curves.columns), curves.attrs["unit"]
    (['feet', 'hands'], 'm/s^2')
    >>> bool((curves["hands"] > curves["feet"]).all())
    True
    """
    if quantity not in _QUANTITY_UNIT:
        raise BiodynError("quantity", quantity, "must be 'a' (m/s^2), 'v' (m/s) or 'x' (m)")
    f = frequency_grid(0, 40, 2) if freqs_hz is None else np.asarray(freqs_hz, dtype=float)
    columns = {}
    omega = 2 * np.pi * f
    factor = {"x": np.ones_like(omega), "v": omega, "a": omega**2}[quantity]
    order = [model.index(dof) for dof in STANDING_DOFS]
    for label, input_name in _load_cases(load_cases).items():  # a loop over load cases, not frequencies
        x = np.abs(harmonic_response(model, input_name, f, amplitude_n=amplitude_n))
        per_dof = factor[:, None] * x[:, order]
        columns[label] = whole_body_acceleration(per_dof, segments=segments)
    table = pd.DataFrame(columns, index=pd.Index(f, name="freq_hz"))
    table.attrs.update(
        unit=_QUANTITY_UNIT[quantity], quantity=quantity, amplitude_n=float(amplitude_n), segments=segments
    )
    return table


def thesis_table_7_5() -> pd.DataFrame:
    """Thesis Table 7.5 with its printed scale factors removed (x100 at the feet, x10 at the hands).

    Returns
    -------
    pandas.DataFrame
        Index ``freq_hz``; columns ``feet``, ``hands``: the values in the unit the thesis prints,
        "mm/s^2 r.m.s." (see the module docstring: they are ``omega |x|`` in mm/s).

    Examples
    --------
    >>> round(float(thesis_table_7_5().loc[2.0, "feet"]), 4)   # the worked example's 0.1653 -> 0.1650
    0.165
    """
    raw = thesis_data_table("table_7_5.csv")
    f = raw.iloc[:, 0].to_numpy(dtype=float)
    return pd.DataFrame(
        {"feet": raw.iloc[:, 1].to_numpy(dtype=float) / 100.0, "hands": raw.iloc[:, 2].to_numpy(dtype=float) / 10.0},
        index=pd.Index(f, name="freq_hz"),
    )


def table_7_5_consistency() -> pd.DataFrame:
    """Table 7.5 recomputed from the displacements of Tables 7.2/7.3: which quantity it is.

    For each load case, eq. 7.2 over the ten printed displacement amplitudes ``x`` (mm) times
    ``omega`` and times ``omega**2`` (``omega = 2 pi f``, rad/s), beside the printed value.

    Returns
    -------
    pandas.DataFrame
        Index ``freq_hz``; for ``case`` in (feet, hands): ``<case>_printed`` (Table 7.5, as
        printed after its scale factor), ``<case>_omega_x`` (mm/s), ``<case>_omega2_x``
        (mm/s^2), ``<case>_x`` (mm) and ``<case>_ratio`` (printed / omega_x; 1 where the
        printed value is ``omega |x|``).

    Examples
    --------
    >>> check = table_7_5_consistency()
    >>> ratio = check.loc[2.0:40.0, ["feet_ratio", "hands_ratio"]]
    >>> bool(((ratio - 1).abs() < 0.07).all().all())
    True
    """
    printed = thesis_table_7_5()
    out = {}
    for case, name, scale in (("feet", "table_7_2.csv", 100.0), ("hands", "table_7_3.csv", 10.0)):
        raw = thesis_data_table(name)
        f = raw.iloc[:, 0].to_numpy(dtype=float)
        x_mm = whole_body_rms(raw.iloc[:, 1:].to_numpy(dtype=float) / scale, axis=1)
        omega = 2 * np.pi * f
        if not np.allclose(f, printed.index.to_numpy()):
            raise BiodynError("data", name, "frequencies differ from Table 7.5's; the data files are inconsistent")
        out[f"{case}_printed"] = printed[case].to_numpy()
        out[f"{case}_omega_x"] = omega * x_mm
        out[f"{case}_omega2_x"] = omega**2 * x_mm
        out[f"{case}_x"] = x_mm
        with np.errstate(divide="ignore", invalid="ignore"):
            out[f"{case}_ratio"] = np.where(omega > 0, printed[case].to_numpy() / (omega * x_mm), np.nan)
    return pd.DataFrame(out, index=printed.index)


def comfort_table(
    curves: pd.DataFrame, durations_s=None, *, kind: str = "amplitude", method: str = "filter"
) -> pd.DataFrame:
    """Each load case's whole-body acceleration against the BS 6841 action level, per duration.

    Parameters
    ----------
    curves : pandas.DataFrame
        From :func:`whole_body_curves` with ``quantity="a"`` (m/s^2), index in Hz; rows at
        0 Hz are left out (no vibration, no weighting).
    durations_s : mapping of str to float, optional
        Exposure durations in s; default 1 s, 1 min, 1 h, 8 h, 24 h.
    kind : {"amplitude", "rms"}, optional
        ``"amplitude"`` (default): the curves are sinusoidal amplitudes, r.m.s. = /sqrt(2).
        ``"rms"``: take them as r.m.s. values, as the thesis does.
    method : {"filter", "asymptotic"}, optional
        Wb magnitude, see :func:`biodyn_ctrl.exposure.comfort.wb_magnitude`.

    Returns
    -------
    pandas.DataFrame
        Long format: columns ``load_case``, ``duration``, ``duration_s``, ``freq_hz`` and the
        columns of :func:`biodyn_ctrl.exposure.comfort.comfort_assessment`.

    Raises
    ------
    BiodynError
        If ``curves`` is not acceleration in m/s^2, or for bad durations.

    Examples
    --------
    >>> curves = pd.DataFrame({"feet": [0.0, 2.0]}, index=pd.Index([0.0, 10.0], name="freq_hz"))
    >>> curves.attrs["unit"] = "m/s^2"
    >>> table = comfort_table(curves, {"1 h": 3600.0}, kind="rms", method="asymptotic")
    >>> table["freq_hz"].tolist(), bool(table["below_action_level"].iloc[0])
    ([10.0], False)
    """
    if curves.attrs.get("unit", "m/s^2") != "m/s^2":
        raise BiodynError("curves", curves.attrs.get("unit"), "must hold accelerations in m/s^2 (quantity='a')")
    durations = dict(FIG_2_3_DURATIONS) if durations_s is None else dict(durations_s)
    positive = curves.index.to_numpy(dtype=float) > 0
    frames = []
    for case in curves.columns:
        for label, seconds in durations.items():
            table = comfort_assessment(
                curves.index[positive], curves[case].to_numpy()[positive], seconds, kind=kind, method=method
            )
            table = table.reset_index()
            table.insert(0, "duration_s", float(seconds))
            table.insert(0, "duration", label)
            table.insert(0, "load_case", case)
            frames.append(table)
    return pd.concat(frames, ignore_index=True)


def whole_body_table(model, freqs_hz, *, amplitude_n: float = 100.0, load_cases=LOAD_CASES) -> pd.DataFrame:
    """Table 7.5 form: our whole-body acceleration (eq. 7.2) and the velocity reading, beside the thesis.

    Parameters
    ----------
    model : LumpedModel
        The 15-mass standing model.
    freqs_hz : array_like
        Frequencies in Hz (the report's coarse grid).
    amplitude_n : float, optional
        Force in N on each member of the group; default 100 N.
    load_cases : mapping of str to str, optional
        Label -> input; default feet and hands.

    Returns
    -------
    pandas.DataFrame
        Index ``frequency (Hz)``; per load case ``<case>: a eq. 7.2 of amplitudes (m/s^2)``,
        ``<case>: a r.m.s. in time (m/s^2)`` (= amplitude/sqrt(2)), ``<case>: omega|x| eq. 7.2
        (mm/s)`` and ``<case>: thesis Table 7.5 (printed mm/s^2 r.m.s.)`` (empty where the
        thesis has no row).

    Raises
    ------
    BiodynError
        For an unknown input or bad frequencies.

    Examples
    --------
    >>> from biodyn_ctrl.body.standing import thesis_model
    >>> table = whole_body_table(thesis_model(), [2.0])
    >>> a = table.loc[2.0, "feet: a eq. 7.2 of amplitudes (m/s^2)"]
    >>> bool(np.isclose(table.loc[2.0, "feet: a r.m.s. in time (m/s^2)"], a / np.sqrt(2)))
    True
    """
    f = np.asarray(freqs_hz, dtype=float)
    accel = whole_body_curves(model, f, amplitude_n=amplitude_n, quantity="a", load_cases=load_cases)
    velocity = whole_body_curves(model, f, amplitude_n=amplitude_n, quantity="v", load_cases=load_cases)
    printed = _printed_at(thesis_table_7_5(), f)
    columns = {}
    for case in accel.columns:
        columns[f"{case}: a eq. 7.2 of amplitudes (m/s^2)"] = accel[case].to_numpy()
        columns[f"{case}: a r.m.s. in time (m/s^2)"] = accel[case].to_numpy() / np.sqrt(2.0)
        columns[f"{case}: omega|x| eq. 7.2 (mm/s)"] = 1e3 * velocity[case].to_numpy()
        if case in printed:
            columns[f"{case}: thesis Table 7.5 (printed mm/s^2 r.m.s.)"] = printed[case]
    return pd.DataFrame(columns, index=pd.Index(f, name="frequency (Hz)"))


def _bands(f: np.ndarray, above: np.ndarray) -> str:
    """Contiguous frequency ranges where ``above`` holds, as "a-b Hz" text."""
    if not above.any():
        return ""
    edges = np.diff(np.r_[0, above.astype(int), 0])
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return ", ".join(f"{f[a]:.3g}-{f[b]:.3g} Hz" if b > a else f"{f[a]:.3g} Hz" for a, b in zip(starts, stops))


def comfort_exceedance(
    curves: pd.DataFrame, durations_s=None, *, kind: str = "amplitude", method: str = "filter"
) -> pd.DataFrame:
    """Which exposure durations exceed the BS 6841 action level (15 m/s^1.75), per load case.

    Parameters
    ----------
    curves : pandas.DataFrame
        Whole-body accelerations in m/s^2 (:func:`whole_body_curves` with ``quantity="a"``),
        index in Hz, one column per load case; use a fine grid.
    durations_s : mapping of str to float, optional
        Durations in s; default 1 s, 1 min, 1 h, 8 h, 24 h (thesis Fig. 2.3).
    kind : {"amplitude", "rms"}, optional
        As in :func:`comfort_table`; default the curves are amplitudes (r.m.s. = /sqrt(2)).
    method : {"filter", "asymptotic"}, optional
        Wb magnitude, see :func:`biodyn_ctrl.exposure.comfort.wb_magnitude`.

    Returns
    -------
    pandas.DataFrame
        One row per load case and duration: ``load case``, ``duration``, ``duration (s)``,
        ``exceeds action level`` (bool), ``largest eVDV / 15`` (the largest ratio of the
        r.m.s. acceleration to the action level over the grid), ``at (Hz)`` and
        ``frequencies above the action level``.

    Raises
    ------
    BiodynError
        As :func:`comfort_table`.

    Examples
    --------
    >>> curves = pd.DataFrame({"feet": [0.1, 5.0, 0.1]}, index=pd.Index([4.0, 8.0, 12.0], name="freq_hz"))
    >>> table = comfort_exceedance(curves, {"8 h": 28800.0}, kind="rms", method="asymptotic")
    >>> bool(table.loc[0, "exceeds action level"]), table.loc[0, "frequencies above the action level"]
    (True, '8 Hz')
    """
    long = comfort_table(curves, durations_s, kind=kind, method=method)
    rows = []
    for (case, label), group in long.groupby(["load_case", "duration"], sort=False):  # cases x durations
        ratio = group["ratio"].to_numpy()
        f = group["freq_hz"].to_numpy()
        best = int(np.argmax(ratio))
        rows.append(
            {
                "load case": case,
                "duration": label,
                "duration (s)": float(group["duration_s"].iloc[0]),
                "exceeds action level": bool((ratio >= 1.0).any()),
                "largest eVDV / 15": float(ratio[best]),
                "at (Hz)": float(f[best]),
                "frequencies above the action level": _bands(f, ratio >= 1.0),
            }
        )
    return pd.DataFrame(rows)


def _is_axis(axis) -> bool:
    return isinstance(axis, (int, np.integer)) and not isinstance(axis, (bool, np.bool_))


def whole_body_rms(values, axis: int = -1) -> np.ndarray | float:
    """Whole-body r.m.s. of segment values (thesis eq. 7.2): ``sqrt(sum(x_i**2) / n)``.

    The thesis averages over the ``n = 10`` distinct segments (X1, X2, X3, X4=X5, X6=X7, X8, X9,
    X10=X11, X12=X13, X14=X15): each left/right pair counts once, since the two sides move alike
    under the symmetric loads it studies. That weights the paired limbs half as much as an
    average over all 15 masses would; :func:`whole_body_acceleration` chooses either set.

    Parameters
    ----------
    values : array_like
        Segment accelerations (m/s^2, or any unit: the result has the same unit); complex values
        (phasors) are allowed and enter through their magnitude.
    axis : int, optional
        The axis that runs over segments; default the last.

    Returns
    -------
    float or numpy.ndarray
        The r.m.s. over ``axis``, in the unit of ``values``.

    Raises
    ------
    BiodynError
        If ``values`` is not numeric, is empty along ``axis``, has no such axis or is not finite.

    Examples
    --------
    The thesis's worked example at 2 Hz (force at the feet), ten segments:

    >>> x = [0.1913, 0.1787, 0.1796, 0.1922, 0.1984, 0.1583, 0.1419, 0.1784, 0.1099, 0.0844]
    >>> round(float(whole_body_rms(x)), 4)
    0.1653
    """
    # The thesis's intermediate squares (3.6591, 3.1943, ..., 0.7123, i.e. x_i**2 x 100) are
    # consistent with the printed values: each is the square of a number that rounds to the printed
    # 4-digit acceleration, so they were squared before rounding. They are not the squares of the
    # 4-digit values (0.1922**2 x 100 = 3.6941 is printed 3.692, whose root 0.19215 only just rounds
    # to 0.1922); both sums (27.3291 printed, 27.3311 recomputed) give 0.1653.
    try:
        x = np.asarray(values)
        if x.dtype.kind not in "iufcO":  # text or booleans are no accelerations
            raise TypeError
        x = np.abs(x.astype(complex)) if np.iscomplexobj(x) else x.astype(float)
    except (TypeError, ValueError, OverflowError):
        raise BiodynError("values", values, "must be numbers (segment accelerations)") from None
    if x.ndim == 0:
        raise BiodynError("values", values, "must be an array with an axis over segments")
    if not _is_axis(axis) or not -x.ndim <= axis < x.ndim:
        raise BiodynError("axis", axis, f"must be a valid axis of values with shape {x.shape}")
    if x.shape[axis] == 0:
        raise BiodynError("values", x.shape, f"has no segments along axis {axis}")
    if not np.all(np.isfinite(x)):
        raise BiodynError("values", values, "must be finite")
    result = np.sqrt(np.mean(x * x, axis=axis))
    return float(result) if np.ndim(result) == 0 else result


def whole_body_acceleration(accelerations, *, segments: str = "thesis", axis: int = -1):
    """Whole-body r.m.s. acceleration of the 15-mass standing model (thesis eq. 7.2).

    Parameters
    ----------
    accelerations : array_like, mapping of str to array_like, or pandas.DataFrame
        Per-dof acceleration amplitudes in m/s^2 (complex phasors allowed). An array has an axis
        of length 15 (``axis``) in model order (:data:`STANDING_DOFS`: head, neck, upper_torso,
        right_upper_arm, left_upper_arm, ..., right_foot, left_foot); a mapping or DataFrame is
        keyed by dof name (DataFrame: one column per dof, rows e.g. frequencies).
    segments : {"thesis", "all"}, optional
        ``"thesis"`` (default): the ten segments of eq. 7.2 (:data:`THESIS_RMS_SEGMENTS`, the
        right member of each left/right pair). ``"all"``: all fifteen dofs.
    axis : int, optional
        For an array, the axis that runs over the 15 dofs; default the last.

    Returns
    -------
    float, numpy.ndarray or pandas.Series
        Whole-body r.m.s. acceleration in m/s^2 (a Series indexed like the DataFrame's rows).

    Raises
    ------
    BiodynError
        If ``segments`` is unknown, the array axis does not have 15 entries, or a needed dof
        is missing from the mapping.

    Examples
    --------
    >>> import numpy as np
    >>> a = np.ones(15)
    >>> a[STANDING_DOFS.index("left_foot")] = 100.0   # ignored: the thesis uses the right foot
    >>> whole_body_acceleration(a)
    1.0
    >>> round(whole_body_acceleration(a, segments="all"), 3)
    25.838
    """
    import pandas as pd

    if segments not in ("thesis", "all"):
        raise BiodynError("segments", segments, "must be 'thesis' (the ten segments of eq. 7.2) or 'all' (15 dofs)")
    names = THESIS_RMS_SEGMENTS if segments == "thesis" else STANDING_DOFS
    if isinstance(accelerations, pd.DataFrame | Mapping):
        missing = [n for n in names if n not in accelerations]
        if missing:
            raise BiodynError("accelerations", missing[0], f"dof missing; need the columns {', '.join(names)}")
        if isinstance(accelerations, pd.DataFrame):
            table = accelerations.loc[:, list(names)].to_numpy()
            return pd.Series(whole_body_rms(table, axis=1), index=accelerations.index, name="whole_body_rms")
        stacked = np.stack([np.asarray(accelerations[n]) for n in names], axis=-1)
        return whole_body_rms(stacked, axis=-1)
    x = np.asarray(accelerations)
    if x.ndim == 0 or not _is_axis(axis) or not -x.ndim <= axis < x.ndim:
        raise BiodynError("axis", axis, f"must be a valid axis of accelerations with shape {x.shape}")
    if x.shape[axis] != len(STANDING_DOFS):
        raise BiodynError(
            "accelerations", x.shape, f"axis {axis} must have {len(STANDING_DOFS)} entries, one per dof in model order"
        )
    picked = np.take(x, [STANDING_DOFS.index(n) for n in names], axis=axis)
    return whole_body_rms(picked, axis=axis)
