"""Transfer functions to JSON, MATLAB/Octave ``.mat`` and CSV files, and back.

Every export carries the exact description, the state-space matrices ``A, B, C, D``
of the chosen inputs and outputs with the state names, beside the per-channel
zeros, poles and gain and the numerator/denominator coefficients (descending
powers of ``s``, ``s`` in rad/s, time in s). The coefficients of a 30-state
channel are numerically poor (see :mod:`biodyn_ctrl.dynamics.frequency_domain.channels`); each channel
records how far they and its zpk form are from the state space
(``coefficient_relative_error``, ``zpk_relative_error``), and a
:class:`~biodyn_ctrl.dynamics.frequency_domain.channels.CoefficientPrecisionWarning` says when to prefer
the state-space matrices. CSV files hold the frequency response (frequency in Hz). The readers,
:func:`read_json`, :func:`read_mat` and :func:`read_response_csv`, live in
:mod:`biodyn_ctrl.dynamics.files.tf_readback` (importable from here too).

The ``.mat`` file is MATLAB v5 (read by MATLAB and GNU Octave with ``load``):
``A, B, C, D``; ``InputName, OutputName, StateName`` (and ``…Unit``) as column
cell arrays of strings; and, like MATLAB's ``tfdata``/``zpkdata``, cell arrays
``num{i,j}``, ``den{i,j}`` (row vectors), ``z{i,j}``, ``p{i,j}`` (columns) and the
matrix ``k(i,j)`` for output ``i`` and input ``j``. In MATLAB,
``ss(A, B, C, D, 'InputName', InputName, 'OutputName', OutputName)`` rebuilds it.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import control
import numpy as np
import scipy.io

from biodyn_ctrl.dynamics.files.tf_readback import (
    read_json,
    read_mat,
    read_response_csv,
)  # the readers, with every value checked
from biodyn_ctrl.dynamics.frequency_domain.channels import (
    MODE_BAND,
    RTOL,
    ChannelTF,
    channel_tfs,
    channel_unit,
)
from biodyn_ctrl.dynamics.frequency_domain.grids import frequencies_argument
from biodyn_ctrl.dynamics.frequency_domain.solve import mode_band_rad_s, ss_response
from biodyn_ctrl.dynamics.systems import as_system, signal_units
from biodyn_ctrl.errors import BiodynError

__all__ = [
    "FORMATS",
    "CONVENTIONS",
    "export",
    "export_format",
    "export_json",
    "export_mat",
    "export_csv",
    "read_json",
    "read_mat",
    "read_response_csv",
]

#: The export formats and their file suffixes.
FORMATS = {"json": ".json", "mat": ".mat", "csv": ".csv"}

#: The units statement written into every file.
CONVENTIONS = (
    "s in rad/s, time in s; SI units; num/den in descending powers of s; "
    "H(s) = num(s)/den(s) = k*prod(s - z)/prod(s - p) = C (sI - A)^-1 B + D"
)


def _select(model_or_system, inputs, outputs, excitation) -> tuple[control.StateSpace, list[str], list[str]]:
    """The named sub-system of the chosen inputs and outputs (states and names kept), and those names."""
    system = as_system(model_or_system, excitation=excitation, inputs=inputs, outputs=outputs)
    return system, list(system.input_labels), list(system.output_labels)


def _prepare(model_or_system, inputs, outputs, rtol: float, excitation) -> tuple[control.StateSpace, list[ChannelTF]]:
    """The selected sub-system (states kept, names kept) and its channels, output-major.

    What both writers of transfer functions store: :func:`_matrices` and :func:`_signals` of the
    sub-system, and the channels.
    """
    sub, inputs, outputs = _select(model_or_system, inputs, outputs, excitation)
    return sub, channel_tfs(sub, inputs, outputs, rtol=rtol)  # shared work done once, one warning at most


def _matrices(sub: control.StateSpace) -> dict[str, np.ndarray]:
    """``A, B, C, D`` as float arrays (SI units; time in s)."""
    return {key: np.asarray(getattr(sub, key), float) for key in "ABCD"}


def _signals(sub: control.StateSpace) -> dict[str, list[tuple[str, str]]]:
    """``(name, unit)`` of the inputs, outputs and states, keyed ``"input"``, ``"output"``, ``"state"``."""
    kinds = ("input", "output", "state")
    return {kind: [(name, signal_units(name, "1")) for name in getattr(sub, f"{kind}_labels")] for kind in kinds}


def _check_record(sub: control.StateSpace, rtol: float) -> dict:
    lo, hi = mode_band_rad_s(np.asarray(sub.A, float))
    return {
        "rtol": rtol,
        "from_hz": lo * MODE_BAND[0] / (2 * np.pi),
        "to_hz": hi * MODE_BAND[1] / (2 * np.pi),
        "reference": "C (jwI - A)^-1 B + D on the time-scaled, balanced realisation; relative errors are "
        "the largest over log-spaced frequencies of the mode band (half an octave below the lowest to half "
        "an octave above the highest mode, and every damped natural frequency) where that reference is "
        "itself known to rtol/10, not where it is round-off",
    }


def _pairs(values: np.ndarray) -> list[list[float]]:
    return [[float(v.real), float(v.imag)] for v in np.asarray(values, complex)]


def export_json(
    model_or_system, path, inputs=None, outputs=None, *, excitation: str | None = None, rtol: float = RTOL
) -> Path:
    """Write the chosen channels and their state-space matrices as JSON.

    Parameters
    ----------
    model_or_system : control.StateSpace or LumpedModel
        Named continuous-time system (``s`` in rad/s, time in s), or a model
        (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    path : str or Path
        The file to write.
    inputs, outputs : str or sequence of str, optional
        Signal names; default all of the system's.
    excitation : {"force", "base"}, optional
        For a model: default inferred from ``inputs`` (``F_…``: force, ``a_base``: base), and
        ``"base"`` when none is named (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`).
    rtol : float
        Relative error of a channel's coefficient form above which to warn.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    BiodynError
        For unknown signal names.

    Examples
    --------
    >>> import tempfile, os
    >>> osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[1, 0]], [[0]],
    ...                  inputs=["F_m"], outputs=["x_m"], states=["x_m", "v_m"])
    >>> path = export_json(osc, os.path.join(tempfile.mkdtemp(), "tf.json"))
    >>> doc = json.loads(path.read_text())
    >>> doc["channels"][0]["unit"], np.round(doc["channels"][0]["den"], 9).tolist()
    ('m/N', [1.0, 2.0, 400.0])
    """
    sub, channels = _prepare(model_or_system, inputs, outputs, rtol, excitation)
    signals = {kind: [{"name": n, "unit": u} for n, u in pairs] for kind, pairs in _signals(sub).items()}
    doc = {
        "format": "biodyn_ctrl transfer functions",
        "version": 1,
        "system": sub.name,
        "conventions": CONVENTIONS,
        "check": _check_record(sub, rtol),
        "inputs": signals["input"],
        "outputs": signals["output"],
        "state_space": {"states": signals["state"], **{k: m.tolist() for k, m in _matrices(sub).items()}},
        "channels": [
            {
                "input": ch.input,
                "output": ch.output,
                "unit": ch.unit,
                "num": ch.num.tolist(),
                "den": ch.den.tolist(),
                "zeros": _pairs(ch.zeros),
                "poles": _pairs(ch.poles),
                "gain": ch.gain,
                "minimal_order": ch.order,
                "coefficient_relative_error": ch.coefficient_error,
                "zpk_relative_error": ch.zpk_error,
            }
            for ch in channels
        ],
    }
    path = Path(path)
    path.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n", encoding="utf-8")
    return path


def _cellstr(names) -> np.ndarray:
    cell = np.empty((len(names), 1), dtype=object)
    for k, name in enumerate(names):
        cell[k, 0] = str(name)
    return cell


def export_mat(
    model_or_system, path, inputs=None, outputs=None, *, excitation: str | None = None, rtol: float = RTOL
) -> Path:
    """Write the chosen channels and their state-space matrices as a MATLAB v5 ``.mat`` file.

    The layout (see the module docstring) is read by MATLAB's and GNU Octave's ``load``.

    Parameters
    ----------
    model_or_system : control.StateSpace or LumpedModel
        Named continuous-time system (``s`` in rad/s, time in s), or a model
        (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    path : str or Path
        The file to write.
    inputs, outputs : str or sequence of str, optional
        Signal names; default all of the system's.
    excitation : {"force", "base"}, optional
        For a model: default inferred from ``inputs`` (``F_…``: force, ``a_base``: base), and
        ``"base"`` when none is named (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`).
    rtol : float
        Relative error of a channel's coefficient form above which to warn.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    BiodynError
        For unknown signal names.

    Examples
    --------
    >>> import tempfile, os
    >>> osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[1, 0]], [[0]],
    ...                  inputs=["F_m"], outputs=["x_m"], states=["x_m", "v_m"])
    >>> path = export_mat(osc, os.path.join(tempfile.mkdtemp(), "tf.mat"))
    >>> data = scipy.io.loadmat(path)
    >>> np.round(data["den"][0, 0], 9).tolist(), str(data["InputName"][0, 0][0])
    ([[1.0, 2.0, 400.0]], 'F_m')
    """
    sub, channels = _prepare(model_or_system, inputs, outputs, rtol, excitation)
    ny, nu = sub.noutputs, sub.ninputs
    cells = {key: np.empty((ny, nu), dtype=object) for key in ("num", "den", "z", "p", "Unit")}
    k = np.zeros((ny, nu))
    coefficient_error, zpk_error, order = (np.zeros((ny, nu)) for _ in range(3))
    for index, ch in enumerate(channels):
        i, j = divmod(index, nu)
        cells["num"][i, j] = ch.num.reshape(1, -1)
        cells["den"][i, j] = ch.den.reshape(1, -1)
        cells["z"][i, j] = ch.zeros.astype(complex).reshape(-1, 1)
        cells["p"][i, j] = ch.poles.astype(complex).reshape(-1, 1)
        cells["Unit"][i, j] = ch.unit
        k[i, j], coefficient_error[i, j], zpk_error[i, j], order[i, j] = (
            ch.gain,
            ch.coefficient_error,
            ch.zpk_error,
            ch.order,
        )
    signals = _signals(sub)
    data = {
        **_matrices(sub),
        **{f"{kind.title()}Name": _cellstr([n for n, _ in signals[kind]]) for kind in signals},
        **{f"{kind.title()}Unit": _cellstr([u for _, u in signals[kind]]) for kind in signals},
        "k": k,
        "MinimalOrder": order,
        "CoefficientRelativeError": coefficient_error,
        "ZpkRelativeError": zpk_error,
        "SystemName": str(sub.name),
        "Conventions": CONVENTIONS,
        **cells,
    }
    path = Path(path)
    scipy.io.savemat(path, data, format="5", oned_as="column", do_compression=False)
    return path


def _column_label(kind: str, ch_output: str, ch_input: str, unit: str) -> str:
    return f"{kind} {ch_output}/{ch_input} ({unit})"


def export_csv(
    model_or_system, path, inputs=None, outputs=None, *, excitation: str | None = None, freqs_hz=None
) -> Path:
    """Write the frequency response of the chosen channels as CSV (frequency in Hz).

    Columns: ``frequency (Hz)``, then for each channel ``|y/u| (unit)``,
    ``phase y/u (deg)``, ``Re y/u (unit)`` and ``Im y/u (unit)``; numbers with 17
    significant digits, so the file reads back exactly.

    Parameters
    ----------
    model_or_system : control.StateSpace or LumpedModel
        Named continuous-time system, or a model (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    path : str or Path
        The file to write.
    inputs, outputs : str or sequence of str, optional
        Signal names; default all of the system's.
    excitation : {"force", "base"}, optional
        For a model: default inferred from ``inputs`` (``F_…``: force, ``a_base``: base), and
        ``"base"`` when none is named (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`).
    freqs_hz : None, tuple (fmin, fmax) or list/array
        Frequencies in Hz (see :func:`~biodyn_ctrl.dynamics.frequency_domain.grids.frequencies_argument`);
        default for a body model its whole-body band, 0.5-80 Hz, in 500 log-spaced points plus
        dense points at its lightly damped modes (the default of ``biodyn-ctrl export-tf``),
        for another system a range spanning its modes.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    BiodynError
        For unknown signal names or bad frequencies.

    Examples
    --------
    >>> import tempfile, os
    >>> osc = control.ss([[0, 1], [-400, -2]], [[0], [0.5]], [[1, 0]], [[0]],
    ...                  inputs=["F_m"], outputs=["x_m"], states=["x_m", "v_m"])
    >>> path = export_csv(osc, os.path.join(tempfile.mkdtemp(), "frf.csv"), freqs_hz=[1.0, 2.0])
    >>> path.read_text().splitlines()[0]
    'frequency (Hz),|x_m/F_m| (m/N),phase x_m/F_m (deg),Re x_m/F_m (m/N),Im x_m/F_m (m/N)'
    """
    sub, inputs, outputs = _select(model_or_system, inputs, outputs, excitation)
    f = frequencies_argument(freqs_hz, model_or_system)  # a body model's whole-body band, refined at light modes
    response = ss_response(sub, 2 * np.pi * f)
    header = ["frequency (Hz)"]
    columns = [f]
    for a, out in enumerate(outputs):
        for b, inp in enumerate(inputs):
            unit = channel_unit(signal_units(out, "1"), signal_units(inp, "1"))
            h = response[a, b]
            header += [
                f"|{out}/{inp}| ({unit})",
                f"phase {out}/{inp} (deg)",
                _column_label("Re", out, inp, unit),
                _column_label("Im", out, inp, unit),
            ]
            columns += [np.abs(h), np.degrees(np.unwrap(np.angle(h))), h.real, h.imag]
    table = np.column_stack(columns)
    path = Path(path)
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows([[f"{v:.17g}" for v in row] for row in table])
    return path


def export_format(path, format: str | None = None, *, field: str = "path") -> str:
    """The export format: ``format`` if given, else the one the suffix of ``path`` names.

    Parameters
    ----------
    path : str or Path
        The file to write (``.json``, ``.mat`` or ``.csv``).
    format : {"json", "mat", "csv"}, optional
        An explicit format; returned unchanged (:func:`export` checks it).
    field : str
        The name to report for ``path`` in an error (e.g. ``"--out"`` on the command line).

    Returns
    -------
    str

    Raises
    ------
    BiodynError
        When ``format`` is None and the suffix names no format.

    Examples
    --------
    >>> export_format("tf.MAT"), export_format("tf.txt", "csv")
    ('mat', 'csv')
    """
    if format is not None:
        return format
    by_suffix = {suffix: name for name, suffix in FORMATS.items()}
    suffix = Path(path).suffix.lower()
    if suffix not in by_suffix:
        raise BiodynError(
            field, str(path), f"cannot tell the format from the suffix; use one of {list(by_suffix)} or give the format"
        )
    return by_suffix[suffix]


def export(
    model_or_system, path, format: str | None = None, inputs=None, outputs=None, *, excitation=None, **options
) -> Path:
    """Export the chosen channels in ``format``, or the one the file suffix names.

    Parameters
    ----------
    model_or_system : control.StateSpace or LumpedModel
        Named continuous-time system, or a model (:func:`~biodyn_ctrl.dynamics.systems.as_system`).
    path : str or Path
        The file to write; its suffix (``.json``, ``.mat``, ``.csv``) gives the format
        when ``format`` is None.
    format : {"json", "mat", "csv"}, optional
        The format.
    inputs, outputs : str or sequence of str, optional
        Signal names; default all of the system's.
    excitation : {"force", "base"}, optional
        For a model: default inferred from ``inputs`` (``F_…``: force, ``a_base``: base), and
        ``"base"`` when none is named (:func:`~biodyn_ctrl.dynamics.excitation.infer_excitation`).
    **options
        ``rtol`` for json/mat, ``freqs_hz`` (Hz) for csv.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    BiodynError
        For an unknown format or suffix, an option the format does not take, or
        unknown signal names.

    Examples
    --------
    >>> import tempfile, os
    >>> osc = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["F_m"], outputs=["x_m"])
    >>> export(osc, os.path.join(tempfile.mkdtemp(), "tf.mat")).suffix
    '.mat'
    """
    path = Path(path)
    format = export_format(path, format)
    writers = {"json": (export_json, {"rtol"}), "mat": (export_mat, {"rtol"}), "csv": (export_csv, {"freqs_hz"})}
    if format not in writers:
        raise BiodynError("format", format, f"unknown export format; use one of {list(FORMATS)}")
    writer, allowed = writers[format]
    for key in options:
        if key not in allowed:
            raise BiodynError(key, options[key], f"is not an option of the {format} export; it takes {sorted(allowed)}")
    matrices = [getattr(model_or_system, name, None) for name in ("A", "B", "C", "D")]
    if all(isinstance(m, np.ndarray) for m in matrices) and not all(np.all(np.isfinite(m)) for m in matrices):
        bad = next(name for name, m in zip("ABCD", matrices) if not np.all(np.isfinite(m)))
        raise BiodynError(
            "model_or_system",
            getattr(model_or_system, "name", "system"),
            f"has NaN or infinite entries in its {bad} matrix; "
            "check the model's values (a mass, spring or damper that is not a finite number)",
        )
    return writer(model_or_system, path, inputs, outputs, excitation=excitation, **options)
