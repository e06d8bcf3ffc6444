"""Chapter 7 report, computing part 1: natural frequencies (Table 7.1) and frequency responses (Tables 7.2/7.3).

Computing only (no plotting): :mod:`biodyn_ctrl.reproduction.report` writes these tables and
:mod:`biodyn_ctrl.plots.chapter7_figures` draws them. The published values appear only in columns
whose names say ``thesis``; every other number is computed from the model.

Units: frequencies in Hz, displacements in mm in the tables (the thesis prints Table 7.2 in
mm x 100 and Table 7.3 in mm x 10; :func:`thesis_response_table` converts both to mm), forces
in N on *each* member of an input group (``F_feet``: 100 N on each foot), as in the thesis.
"""

from __future__ import annotations

from importlib import resources

import numpy as np
import pandas as pd

from biodyn_ctrl.body.normal_modes import normal_modes
from biodyn_ctrl.dynamics.frequency_domain.responses import force_response
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.errors import BiodynError

__all__ = [
    "LOAD_CASES",
    "SEGMENT_COLUMNS",
    "FIGURE_NUMBERS",
    "thesis_data_table",
    "harmonic_response",
    "natural_frequency_table",
    "thesis_response_table",
    "response_table",
    "response_comparison",
]

#: The thesis's two load cases: label -> input group of the standing model.
LOAD_CASES = {"feet": "F_feet", "hands": "F_hands"}

#: The ten columns of Tables 7.2/7.3: (thesis label, dof that represents it, segment kind, words).
SEGMENT_COLUMNS = (
    ("X1", "head", "head", "head"),
    ("X2", "neck", "neck", "neck"),
    ("X3", "upper_torso", "upper_torso", "upper torso"),
    ("X4=X5", "right_upper_arm", "upper_arm", "upper arms"),
    ("X6=X7", "right_lower_arm", "lower_arm", "lower arms"),
    ("X8", "central_torso", "central_torso", "central torso"),
    ("X9", "lower_torso", "lower_torso", "lower torso"),
    ("X10=X11", "right_upper_leg", "upper_leg", "upper legs"),
    ("X12=X13", "right_lower_leg", "lower_leg", "lower legs"),
    ("X14=X15", "right_foot", "foot", "feet"),
)

#: Thesis figure number (Figs. 7.1-7.10) of each segment kind.
FIGURE_NUMBERS = {kind: i for i, (_, _, kind, _) in enumerate(SEGMENT_COLUMNS, start=1)}

#: Printed scale of the thesis's response tables: value / scale = mm.
_THESIS_SCALE = {"feet": ("table_7_2.csv", 100.0), "hands": ("table_7_3.csv", 10.0)}


def thesis_data_table(name: str) -> pd.DataFrame:
    """A published Chapter 7 table from ``biodyn_ctrl/data`` (``table_7_2.csv`` ...), as printed.

    Parameters
    ----------
    name : str
        File name inside ``biodyn_ctrl/data``.

    Returns
    -------
    pandas.DataFrame
        The CSV (comment lines skipped), in the units the thesis prints.

    Raises
    ------
    BiodynError
        For a file that is not in the package data.

    Examples
    --------
    >>> thesis_data_table("table_7_2.csv").columns[0]
    'frequency (Hz)'
    """
    entry = resources.files("biodyn_ctrl").joinpath(f"data/{name}")
    if not entry.is_file():
        raise BiodynError("name", name, "no such table in biodyn_ctrl/data (e.g. 'table_7_2.csv')")
    with entry.open(encoding="utf-8") as handle:
        return pd.read_csv(handle, comment="#")


def harmonic_response(model, input_name: str, freqs_hz, *, amplitude_n: float = 1.0) -> np.ndarray:
    """Complex displacement amplitudes of every dof for a harmonic force, ``(K - w^2 M + j w C) X = F``.

    The thesis's matrix-inverse method (eq. 6.4, its ``A + jB``, with the sign of its second
    block row corrected) through :func:`biodyn_ctrl.dynamics.frequency_domain.responses.force_response`: one batched
    solve over all frequencies. For a force ``F sin(wt)`` the displacement is
    ``Im(X exp(jwt))``, so ``|X|`` is the amplitude.

    Parameters
    ----------
    model : LumpedModel
        Masses (kg), springs (N/m), dampers (N s/m).
    input_name : str
        A force input of the model (``"F_feet"``, ``"F_hands"``, ``"F_<dof>"``).
    freqs_hz : array_like
        Frequencies in Hz (>= 0); w = 2 pi f in rad/s.
    amplitude_n : float, optional
        Force in N on each member of the input group; default 1 N.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(freqs_hz), model.n)``, in m, columns in ``model.dofs`` order.

    Raises
    ------
    BiodynError
        For an unknown input, bad frequencies or a frequency on an undamped pole.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
    >>> x = harmonic_response(osc, "F_m", [10 / (2 * np.pi)], amplitude_n=5.0)
    >>> bool(np.isclose(x[0, 0], 5.0 / (1j * 10 * 2)))
    True
    """
    response = force_response(model, input_name, freqs_hz, amplitude=amplitude_n, quantities="x")
    return response.response[:, :, 0]


def _mac(shapes: np.ndarray, vectors: np.ndarray, mass: np.ndarray) -> np.ndarray:
    """Mass-weighted modal assurance criterion between real shapes and complex vectors (columns)."""
    cross = np.abs(shapes.T @ mass @ vectors) ** 2
    norm_s = np.einsum("ij,ik,kj->j", shapes, mass, shapes)
    norm_v = np.real(np.einsum("ij,ik,kj->j", vectors.conj(), mass, vectors))
    return cross / np.outer(norm_s, norm_v)


def natural_frequency_table(model, *, thesis: bool = True, min_mac: float = 0.8) -> pd.DataFrame:
    """Table 7.1 form: undamped f1..fn ascending, with the damped mode that belongs to each.

    Each undamped mode (``K phi = omega^2 M phi``) is paired with one oscillatory pole of the
    damped system by the mass-weighted modal assurance criterion (MAC) of its mode shape and
    the displacement part of the pole's eigenvector (an optimal one-to-one assignment). Where
    no oscillatory pole has a MAC of at least ``min_mac`` (strong, non-proportional damping
    turns some modes into over-damped pairs of real poles) the damped columns are empty and
    ``note`` says so. ``modal damping ratio`` is the classical estimate ``phi' C phi / (2
    omega)`` (mass-normalised ``phi``), defined for every mode.

    Parameters
    ----------
    model : LumpedModel
        The model (kg, N/m, N s/m).
    thesis : bool, optional
        Add ``thesis f (Hz)``: Table 7.1 as printed (its f9 > f10 and f14 > f15 kept).
    min_mac : float, optional
        Smallest MAC that counts as a pairing; default 0.8.

    Returns
    -------
    pandas.DataFrame
        Index ``mode`` (1..n); columns ``undamped f (Hz)``, ``damped natural frequency (Hz)``,
        ``damped frequency (Hz)``, ``damping ratio``, ``MAC``, ``modal damping ratio``,
        ``note`` and optionally ``thesis f (Hz)``.

    Examples
    --------
    >>> from biodyn_ctrl.body.standing import standing_model
    >>> table = natural_frequency_table(standing_model())
    >>> round(float(table.loc[1, "undamped f (Hz)"]), 2), float(table.loc[1, "thesis f (Hz)"])
    (2.09, 13.82)
    """
    modes = normal_modes(model)
    omega = 2 * np.pi * modes.frequencies_hz
    phi = modes.shapes
    with np.errstate(divide="ignore", invalid="ignore"):
        modal_zeta = np.einsum("ij,ik,kj->j", phi, model.C, phi) / (2 * omega)
    poles, vectors = np.linalg.eig(np.asarray(to_statespace(model, "force").A))
    upper = poles.imag > 1e-9 * max(np.abs(poles).max(), 1.0)
    poles, vectors = poles[upper], vectors[: model.n, upper]
    n = model.n
    damped_fn = np.full(n, np.nan)
    damped_fd = np.full(n, np.nan)
    zeta = np.full(n, np.nan)
    mac_best = np.full(n, np.nan)
    notes = [""] * n
    if poles.size:
        from scipy.optimize import linear_sum_assignment

        mac = _mac(phi, vectors, model.M)
        rows, cols = linear_sum_assignment(-mac)
        for r, c in zip(rows, cols):  # a loop over modes
            mac_best[r] = mac[r, c]
            if mac[r, c] >= min_mac:
                damped_fn[r] = abs(poles[c]) / (2 * np.pi)
                damped_fd[r] = poles[c].imag / (2 * np.pi)
                zeta[r] = -poles[c].real / abs(poles[c])
        best_any = mac.max(axis=1)
        mac_best = np.where(np.isfinite(mac_best), mac_best, best_any)
    n_real = 2 * n - 2 * int(poles.size)  # the state matrix has 2n poles
    for r in range(n):
        if not np.isfinite(damped_fn[r]):
            extra = f" ({poles.size} oscillatory pole pairs, {n_real} real poles)" if n_real else ""
            notes[r] = (
                f"no oscillatory pole matches (best MAC {mac_best[r]:.2f} < {min_mac}): "
                f"damping is strong and non-proportional{extra}"
            )
    table = pd.DataFrame(
        {
            "undamped f (Hz)": modes.frequencies_hz,
            "damped natural frequency (Hz)": damped_fn,
            "damped frequency (Hz)": damped_fd,
            "damping ratio": zeta,
            "MAC": mac_best,
            "modal damping ratio": modal_zeta,
            "note": notes,
        },
        index=pd.Index(np.arange(1, n + 1), name="mode"),
    )
    if thesis:
        from biodyn_ctrl.body.standing import thesis_tables

        printed = thesis_tables()["table_7_1"]["values"]
        table.insert(0, "thesis f (Hz)", [float(v) for v in printed[:n]] + [np.nan] * max(n - len(printed), 0))
    return table


def _column(label: str, words: str) -> str:
    return f"{label} {words} (mm)"


def _printed_at(printed: pd.DataFrame, f: np.ndarray) -> dict[str, np.ndarray]:
    """Each column of a printed thesis table (index in Hz) at our frequencies ``f`` (Hz).

    A frequency takes the printed row within 1e-9 Hz of it; where the thesis has no such row, NaN.
    """
    match = np.isclose(f[:, None], printed.index.to_numpy()[None, :], rtol=0, atol=1e-9)
    has, row = match.any(axis=1), match.argmax(axis=1)
    return {name: np.where(has, printed[name].to_numpy()[row], np.nan) for name in printed.columns}


def thesis_response_table(case: str) -> pd.DataFrame:
    """Thesis Table 7.2 (``case="feet"``) or 7.3 (``"hands"``) converted to mm.

    Parameters
    ----------
    case : {"feet", "hands"}
        The load case: 100 N on each foot (Table 7.2, printed in mm x 100) or on each hand
        (Table 7.3, printed in mm x 10).

    Returns
    -------
    pandas.DataFrame
        Index ``frequency (Hz)``; columns ``"X1 head (mm)"`` ... ``"X14=X15 feet (mm)"``.

    Raises
    ------
    BiodynError
        For an unknown case.

    Examples
    --------
    >>> round(float(thesis_response_table("feet").loc[0.0, "X1 head (mm)"]), 6)   # printed 0.61 (mm x 100)
    0.0061
    """
    if case not in _THESIS_SCALE:
        raise BiodynError("case", case, f"must be one of {list(_THESIS_SCALE)}")
    name, scale = _THESIS_SCALE[case]
    raw = thesis_data_table(name)
    data = {_column(label, words): raw[kind].to_numpy(dtype=float) / scale for label, _, kind, words in SEGMENT_COLUMNS}
    return pd.DataFrame(data, index=pd.Index(raw.iloc[:, 0].to_numpy(dtype=float), name="frequency (Hz)"))


def response_table(model, input_name: str, freqs_hz, *, amplitude_n: float = 100.0) -> pd.DataFrame:
    """Displacement amplitudes of the ten segment columns of Tables 7.2/7.3, in mm.

    Parameters
    ----------
    model : LumpedModel
        The 15-mass standing model.
    input_name : str
        Force input, e.g. ``"F_feet"`` or ``"F_hands"``.
    freqs_hz : array_like
        Frequencies in Hz.
    amplitude_n : float, optional
        Force amplitude in N on each member of the group; default 100 N.

    Returns
    -------
    pandas.DataFrame
        Index ``frequency (Hz)``; columns ``"X1 head (mm)"`` ...; one vectorised solve.

    Raises
    ------
    BiodynError
        For an unknown input or bad frequencies.

    Examples
    --------
    >>> from biodyn_ctrl.body.standing import thesis_model
    >>> table = response_table(thesis_model(), "F_feet", [0.0])
    >>> round(float(table.iloc[0, 0]), 4)        # 200 N / (K15 + K16) = 0.104 mm
    0.1044
    """
    f = np.asarray(freqs_hz, dtype=float)
    x = np.abs(harmonic_response(model, input_name, f, amplitude_n=amplitude_n))
    data = {_column(label, words): 1e3 * x[:, model.index(dof)] for label, dof, _, words in SEGMENT_COLUMNS}
    return pd.DataFrame(data, index=pd.Index(f, name="frequency (Hz)"))


def response_comparison(ours: pd.DataFrame, case: str) -> pd.DataFrame:
    """Our Table 7.2/7.3 beside the thesis's: for each segment ``(mm)``, ``thesis (mm)`` and ``ratio``.

    Parameters
    ----------
    ours : pandas.DataFrame
        From :func:`response_table` (index in Hz).
    case : {"feet", "hands"}
        Which thesis table to set beside it.

    Returns
    -------
    pandas.DataFrame
        Index ``frequency (Hz)``; per segment ``"X1 head (mm)"``, ``"X1 head thesis (mm)"``
        (empty where the thesis has no row at that frequency) and ``"X1 head ours/thesis"``.

    Examples
    --------
    >>> from biodyn_ctrl.body.standing import thesis_model
    >>> both = response_comparison(response_table(thesis_model(), "F_feet", [0.0, 1.0]), "feet")
    >>> round(float(both.loc[0.0, "X1 head ours/thesis"]), 1), bool(np.isnan(both.loc[1.0, "X1 head thesis (mm)"]))
    (17.1, True)
    """
    printed = _printed_at(thesis_response_table(case), ours.index.to_numpy(dtype=float))
    columns = {}
    for name in ours.columns:
        thesis = printed[name]
        columns[name] = ours[name].to_numpy()
        columns[name.replace(" (mm)", " thesis (mm)")] = thesis
        with np.errstate(divide="ignore", invalid="ignore"):
            columns[name.replace(" (mm)", " ours/thesis")] = ours[name].to_numpy() / thesis
    return pd.DataFrame(columns, index=ours.index.copy())
