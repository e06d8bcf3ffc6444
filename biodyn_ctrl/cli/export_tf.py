"""``biodyn-ctrl export-tf``: transfer functions and state-space matrices to JSON, .mat or CSV."""

from __future__ import annotations

import sys
import warnings
from dataclasses import replace

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.bode import BAND_HZ
from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.option_checks import (
    check_band,
    check_excitation,
    given,
    output_format,
    warn_unused,
)
from biodyn_ctrl.cli.options import MODEL_OPTIONS, format_option, frequency_options, out_option, signal_options

#: What --out writes, by suffix; --format, if given, must agree with a suffix of this list.
OUT_FORMATS = {".json": "json", ".mat": "mat", ".csv": "csv"}

#: The frequencies of a CSV export: bd.export's default for a body model (the whole-body band, 500 points).
CSV_GRID = {"fmin": BAND_HZ[0], "fmax": BAND_HZ[1], "points": 500}

EXAMPLES = """  biodyn-ctrl export-tf --thesis --input F_feet --output a_head --format json --out tf.json
  biodyn-ctrl export-tf --thesis --input F_feet --input F_hands --output a_head --output x_lower_torso --out tf.mat
        MATLAB/Octave: d = load('tf.mat'); sys = ss(d.A, d.B, d.C, d.D, 'InputName', d.InputName, ...)
  biodyn-ctrl export-tf --excitation base --output a_head --output F_base --out frf.csv
        the frequency response (Hz; amplitude, phase in deg, real, imag) instead of coefficients,
        on the same 0.5-80 Hz grid as bd.export(body, "frf.csv") in Python

JSON and .mat files state "s in rad/s, time in s" and hold the state-space matrices A, B,
C, D with the state names, and zeros/poles/gain and num/den (descending powers of s) per
channel; CSV files hold the frequency response, frequency in Hz.
The num/den coefficients of a 30-state model lose digits; the command says by how much
on stderr, and the state-space matrices (or zeros/poles/gain) are then the form to use."""


#: The options of ``biodyn-ctrl export-tf``, in the order ``--help`` lists them.
OPTIONS = (
    *MODEL_OPTIONS,
    *signal_options(default_output="a_head"),
    format_option(("json", "mat", "csv"), "file format; default: the suffix of --out (which must not say another)"),
    *frequency_options(
        **CSV_GRID,
        help_texts=(
            "CSV: lowest frequency (Hz)",
            "CSV: top frequency (Hz)",
            "CSV: log-spaced frequencies (plus dense points at lightly damped modes)",
        ),
        applied_later=True,  # None: not given, so that a JSON or .mat export can say the grid options were ignored
    ),
    out_option("output file (.json, .mat or .csv)", required=True),
)


def run(options) -> int:
    """Write the export; returns the exit status 0.

    Parameters
    ----------
    options : COMMAND.options_type
        The typed options of :data:`OPTIONS` (frequencies in Hz).

    Returns
    -------
    int
        0; bad input raises :class:`~biodyn_ctrl.errors.BiodynError`, which
        :func:`biodyn_ctrl.cli.main` turns into one line on stderr and status 2.
    """
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid

    fmt = output_format(
        "--out", options.out, OUT_FORMATS, chosen=options.format, chosen_option=f"--format {options.format}"
    )
    grid = given(options, {"--fmin": None, "--fmax": None, "--points": None})
    if fmt == "csv":  # the grid options apply: their defaults too
        options = replace(options, **{name: value for name, value in CSV_GRID.items() if f"--{name}" not in grid})
        check_band(options)
    else:
        warn_unused(
            "export-tf",
            grid,
            f"to a {fmt} export (the exact state space and transfer functions; only a "
            "CSV export holds a frequency grid)",
        )
    check_excitation(options)  # a_base with force excitation, a force with base: refused
    inputs, outputs = common.chosen_signals(options, ["a_head"])
    model = common.load_model(options)  # looked up at call time, so tests can substitute a model
    if fmt == "csv":  # the grid's own checks (size, range) before python-control builds the state space
        frequency_grid(options.fmin, options.fmax, points=options.points)
    from biodyn_ctrl.dynamics.files.tf_files import export
    from biodyn_ctrl.dynamics.frequency_domain.channels import CoefficientPrecisionWarning

    system = model.to_statespace(excitation=options.excitation, inputs=inputs)
    if fmt == "csv":  # the log grid, plus points that resolve light peaks
        grid_hz = {"freqs_hz": frequency_grid(options.fmin, options.fmax, points=options.points, resolve=system)}
    else:
        grid_hz = {}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CoefficientPrecisionWarning)
        export(system, options.out, fmt, inputs, outputs, **grid_hz)
    for warning in caught:
        if issubclass(warning.category, CoefficientPrecisionWarning):
            print(f"biodyn-ctrl export-tf: warning: {warning.message}", file=sys.stderr)
        else:
            warnings.warn_explicit(warning.message, warning.category, warning.filename, warning.lineno)
    count = len(outputs) * len(inputs)
    print(f"wrote {options.out} ({fmt}; {count} channel{'s' if count > 1 else ''} of {model.name})")
    return 0


COMMAND = Command(
    "export-tf", "export transfer functions and state-space matrices (JSON, MATLAB .mat, CSV)", EXAMPLES, OPTIONS, run
)
