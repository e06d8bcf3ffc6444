"""``biodyn-ctrl export-tf``: transfer functions and state-space matrices to JSON, .mat or CSV."""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.bode import BAND_HZ
from biodyn_ctrl.cli.common import add_frequency_options, add_model_options, add_signal_options, make_subparser
from biodyn_ctrl.cli.option_checks import (
    MODEL_FIELDS,
    SIGNAL_FIELDS,
    check_excitation,
    given,
    output_format,
    warn_unused,
)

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


def register(subparsers) -> None:
    """Add the ``export-tf`` sub-command to ``subparsers`` (an argparse sub-parser action).

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        From :func:`biodyn_ctrl.cli.build_parser`.

    Examples
    --------
    >>> from biodyn_ctrl.cli import build_parser
    >>> args = build_parser().parse_args(["export-tf", "--thesis", "--out", "tf.json"])
    >>> args.func is run, args.format
    (True, None)
    """
    parser = make_subparser(
        subparsers, "export-tf", "export transfer functions and state-space matrices (JSON, MATLAB .mat, CSV)", EXAMPLES
    )
    add_model_options(parser)
    add_signal_options(parser, default_output="a_head")
    parser.add_argument(
        "--format",
        choices=("json", "mat", "csv"),
        help="file format; default: the suffix of --out (which must not say another)",
    )
    add_frequency_options(
        parser,
        **CSV_GRID,
        help_texts=(
            "CSV: lowest frequency (Hz)",
            "CSV: top frequency (Hz)",
            "CSV: log-spaced frequencies (plus dense points at lightly damped modes)",
        ),
    )
    parser.add_argument("--out", metavar="FILE", type=Path, required=True, help="output file (.json, .mat or .csv)")
    # None: not given, so that a JSON or .mat export can say the grid options were ignored
    parser.set_defaults(func=run, option_fields={**SIGNAL_FIELDS, **MODEL_FIELDS}, fmin=None, fmax=None, points=None)


def run(args) -> int:
    """Write the export; returns the exit status 0.

    Parameters
    ----------
    args : argparse.Namespace
        As parsed by :func:`register`'s parser (frequencies in Hz).

    Returns
    -------
    int
        0; bad input raises :class:`~biodyn_ctrl.errors.BiodynError`, which
        :func:`biodyn_ctrl.cli.main` turns into one line on stderr and status 2.
    """
    from biodyn_ctrl.dynamics.files.tf_files import export
    from biodyn_ctrl.dynamics.frequency_domain.channels import CoefficientPrecisionWarning
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid

    fmt = output_format("--out", args.out, OUT_FORMATS, chosen=args.format, chosen_option=f"--format {args.format}")
    grid = given(args, {"--fmin": None, "--fmax": None, "--points": None})
    if fmt == "csv":
        for name, default in CSV_GRID.items():
            setattr(args, name, default if getattr(args, name) is None else getattr(args, name))
        common.check_band(args)
    else:
        warn_unused(
            "export-tf",
            grid,
            f"to a {fmt} export (the exact state space and transfer functions; only a "
            "CSV export holds a frequency grid)",
        )
    check_excitation(args)  # a_base with force excitation, a force with base: refused
    inputs, outputs = common.chosen_signals(args, ["a_head"])
    model = common.load_model(args)  # looked up at call time, so tests can substitute a model
    system = model.to_statespace(excitation=args.excitation, inputs=inputs)
    if fmt == "csv":  # the log grid, plus points that resolve light peaks
        options = {"freqs_hz": frequency_grid(args.fmin, args.fmax, points=args.points, resolve=system)}
    else:
        options = {}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CoefficientPrecisionWarning)
        export(system, args.out, fmt, inputs, outputs, **options)
    for warning in caught:
        if issubclass(warning.category, CoefficientPrecisionWarning):
            print(f"biodyn-ctrl export-tf: warning: {warning.message}", file=sys.stderr)
        else:
            warnings.warn_explicit(warning.message, warning.category, warning.filename, warning.lineno)
    count = len(outputs) * len(inputs)
    print(f"wrote {args.out} ({fmt}; {count} channel{'s' if count > 1 else ''} of {model.name})")
    return 0
