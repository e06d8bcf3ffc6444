"""``biodyn-ctrl frf``: steady-state frequency response tables (the layout of Tables 7.2/7.3)."""

from __future__ import annotations

import sys
from pathlib import Path

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.common import (
    add_frequency_options,
    add_model_options,
    add_signal_options,
    make_subparser,
    write_json,
)
from biodyn_ctrl.cli.option_checks import (
    GRID_FIELDS,
    MODEL_FIELDS,
    SIGNAL_FIELDS,
    check_excitation,
    grid_step,
    output_format,
    warn_unused,
)
from biodyn_ctrl.errors import BiodynError

#: ``--quantity`` choices and the function of :mod:`biodyn_ctrl.dynamics.frequency_domain.biodynamic` behind each.
QUANTITIES = {
    "apparent-mass": "apparent_mass",
    "normalised-apparent-mass": "apparent_mass",
    "transmissibility": "transmissibility",
    "impedance": "driving_point_impedance",
    "absorbed-power": "absorbed_power",
}

#: The library's fields of this command's options, for errors that name the option (see biodyn_ctrl.cli.main).
OPTION_FIELDS = {
    **GRID_FIELDS,
    **SIGNAL_FIELDS,
    **MODEL_FIELDS,
    "to": "--to",
    "amplitude": "--amplitude",
    "method": "--method",
    "algorithm": "--method",
    "path": "--plot",
    "quantity": "--quantity",
}

#: What --out writes, by suffix (another suffix: CSV, or JSON with --json).
OUT_FORMATS = {".csv": "csv", ".json": "json"}

EXAMPLES = """  biodyn-ctrl frf --thesis --input F_feet --amplitude 100
        every segment's displacement for 100 N on each foot, 0-40 Hz in 2 Hz steps (Table 7.2)
  biodyn-ctrl frf --thesis --fmin 1 --fmax 10       1-10 Hz: the default step is then 1 Hz
  biodyn-ctrl frf --thesis --input F_hands --amplitude 100 --method matrix-inverse   (Table 7.3)
  biodyn-ctrl frf --input F_feet --output a_head --output x_head --part amplitude --part phase
  biodyn-ctrl frf --quantity apparent-mass --fmin 0.5 --fmax 20 --step 0.5
        the apparent mass F_base/a_base in kg (the total mass at 0 Hz)
  biodyn-ctrl frf --quantity transmissibility --to head --to lower_torso --plot tr.png
        platform-to-segment transmissibility (1), table and figure
  biodyn-ctrl frf --quantity impedance --json      driving-point impedance F_base/v_base (N s/m)
  biodyn-ctrl frf --quantity absorbed-power        W per (m/s^2 r.m.s.)^2 of platform vibration
  biodyn-ctrl frf --thesis --input F_feet --amplitude 100 --out table_7_2.csv
  biodyn-ctrl frf --thesis --input F_feet --out table_7_2.json      JSON, as the suffix says

Frequencies are in Hz. --quantity gives a named response of the body on a vibrating
platform (base excitation) in the unit users know: apparent-mass (kg),
normalised-apparent-mass (1), transmissibility (1, to the segments of --to, default head),
impedance (N s/m), absorbed-power (W/(m/s^2)^2). Without --amplitude the response is per
unit input (m/N, (m/s^2)/N; for base excitation m/(m/s^2), 1 for a transmissibility and kg
for the apparent mass F_base/a_base); with it, in m, m/s^2 or N. An input group such as
F_feet applies the amplitude at each of its masses (100 = 100 N on each foot). The phase
is angle(X) in degrees: an input F sin(wt) gives |X| F sin(wt + phase)."""


def register(subparsers) -> None:
    """Add the ``frf`` sub-command to ``subparsers`` (an argparse sub-parser action).

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        From :func:`biodyn_ctrl.cli.build_parser`.

    Examples
    --------
    >>> from biodyn_ctrl.cli import build_parser
    >>> args = build_parser().parse_args(["frf", "--thesis", "--fmax", "4"])
    >>> args.func is run
    True
    """
    parser = make_subparser(
        subparsers, "frf", "frequency response tables: amplitude, phase (deg), real, imag", EXAMPLES
    )
    add_model_options(parser)
    add_signal_options(parser, default_output="x_<every segment> (force) or a_<every segment> (base)")
    add_frequency_options(parser, fmin=0.0, fmax=40.0, step=2.0)
    parser.add_argument(
        "--amplitude",
        type=float,
        metavar="VALUE",
        help="input amplitude in N (force, per mass of a group) or m/s^2 (a_base); default: per unit input",
    )
    parser.add_argument(
        "--method",
        choices=("state-space", "matrix-inverse"),
        default="state-space",
        help="C(jwI-A)^-1 B + D, or the thesis's eq. 6.4 (force excitation only); default state-space",
    )
    parser.add_argument(
        "--part",
        action="append",
        choices=("amplitude", "phase", "real", "imag"),
        help="parts of the complex response to print, repeatable; default: amplitude (CSV and JSON hold all four)",
    )
    parser.add_argument(
        "--quantity",
        choices=tuple(QUANTITIES),
        metavar="QUANTITY",
        help="a named response of the body on a vibrating platform, instead of --input/--output: "
        + ", ".join(QUANTITIES),
    )
    parser.add_argument(
        "--to",
        action="append",
        metavar="SEGMENT",
        help="with --quantity transmissibility: the segment(s), repeatable; default head",
    )
    parser.add_argument("--plot", metavar="FILE", type=Path, help="also draw the response to FILE (.png, .svg, .pdf)")
    parser.add_argument("--json", action="store_true", help="print (or write) JSON instead of a table")
    parser.add_argument(
        "--out",
        metavar="FILE",
        type=Path,
        help="write the full table (all four parts) to FILE: CSV, or JSON for a .json file or with --json",
    )
    parser.set_defaults(func=run, option_fields=OPTION_FIELDS, excitation=None)  # None: inferred from --input


def compute(args):
    """The model and :class:`~biodyn_ctrl.dynamics.frequency_domain.responses.FrequencyResponse` the options ask for.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed ``frf`` options (frequencies in Hz, amplitude in N or m/s²).

    Returns
    -------
    tuple
        ``(model, response)``.

    Examples
    --------
    >>> from biodyn_ctrl.cli import build_parser
    >>> args = build_parser().parse_args(["frf", "--thesis", "--fmax", "4", "--input", "F_feet", "--output", "x_head"])
    >>> model, frf = compute(args)
    >>> frf.freqs_hz.tolist(), frf.outputs, frf.inputs
    ([0.0, 2.0, 4.0], ('x_head',), ('F_feet',))
    """
    from biodyn_ctrl.dynamics.excitation import infer_excitation
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
    from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response

    if getattr(args, "quantity", None) and args.excitation == "force":
        raise BiodynError(
            "--excitation",
            "force",
            f"--quantity {args.quantity} is a response to platform motion (base excitation); leave out --excitation",
        )
    model = common.load_model(args)  # looked up at call time, so tests can substitute a model
    freqs = frequency_grid(args.fmin, args.fmax, grid_step(args))  # without --step, one that fits the range
    if getattr(args, "quantity", None):
        return model, _named_quantity(args, model, freqs)
    if getattr(args, "to", None):
        raise BiodynError("--to", args.to[0], "applies to --quantity transmissibility only")
    check_excitation(args)  # a_base with force excitation, a force with base: refused
    inputs, outputs = common.chosen_signals(args)  # outputs None: the library's default, every segment
    args.excitation = infer_excitation(args.excitation, inputs)  # given, else what --input names (base without)
    frf = frequency_response(
        model,
        freqs,
        inputs=inputs,
        outputs=outputs,
        excitation=args.excitation,
        amplitude=args.amplitude,
        algorithm="auto" if args.method == "state-space" else args.method,
    )
    return model, frf


def _named_quantity(args, model, freqs):
    """The FrequencyResponse of ``--quantity`` (base excitation, per unit input)."""
    from biodyn_ctrl.dynamics.frequency_domain import biodynamic

    for option, value in (("--input", args.input), ("--output", args.output), ("--amplitude", args.amplitude)):
        if value:
            raise BiodynError(
                option,
                value[0] if isinstance(value, list) else value,
                f"does not apply to --quantity {args.quantity} (a ratio per unit platform motion); "
                "use --to to choose the segments of a transmissibility",
            )
    if args.method != "state-space":
        raise BiodynError("--method", args.method, "--quantity is computed by state space only")
    if args.to and args.quantity != "transmissibility":
        raise BiodynError("--to", args.to[0], "applies to --quantity transmissibility only")
    function = getattr(biodynamic, QUANTITIES[args.quantity])
    if args.quantity == "transmissibility":
        return function(model, freqs, to=args.to or ["head"])
    if args.quantity == "normalised-apparent-mass":
        return function(model, freqs, normalized=True)
    return function(model, freqs)


def _json(model, frf) -> dict:
    responses = []
    for inp in frf.inputs:
        for out in frf.outputs:
            value = frf.complex(out, inp)
            responses.append(
                {
                    "output": out,
                    "input": inp,
                    "unit": frf.unit(out, inp),
                    "amplitude": [float(v) for v in abs(value)],
                    "phase (deg)": frf.phase_deg(out, inp).tolist(),
                    "real": value.real.tolist(),
                    "imag": value.imag.tolist(),
                }
            )
    return {
        "model": model.name,
        "method": frf.method,
        "quantity": frf.quantity or None,
        "inputs": list(frf.inputs),
        "input amplitudes": None if frf.amplitudes is None else frf.amplitudes.tolist(),
        "frequency (Hz)": frf.freqs_hz.tolist(),
        "responses": responses,
    }


def run(args) -> int:
    """Carry out the command for parsed ``args``; returns the exit status 0.

    Parameters
    ----------
    args : argparse.Namespace
        As parsed by :func:`register`'s parser.

    Returns
    -------
    int
        0; bad input raises :class:`~biodyn_ctrl.errors.BiodynError`, which
        :func:`biodyn_ctrl.cli.main` turns into one line on stderr and status 2.
    """
    from biodyn_ctrl.validation import figure_path

    plot_path = figure_path(args.plot)  # a bad suffix is refused before the work
    as_json = args.json
    if args.out is not None:  # a .json --out is JSON; --json with a .csv one is refused
        as_json = (
            output_format(
                "--out",
                args.out,
                OUT_FORMATS,
                chosen="json" if args.json else None,
                chosen_option="--json",
                default="csv",
            )
            == "json"
        )
    if args.part and (as_json or args.out is not None):
        warn_unused("frf", ["--part"], "to JSON or CSV output, which holds amplitude, phase, real and imag")
    model, frf = compute(args)
    if plot_path is not None:
        frf.plot(path=plot_path)
        print(f"wrote {args.plot}", file=sys.stderr if as_json and args.out is None else sys.stdout)
    if as_json:
        write_json(_json(model, frf), args.out, announce=True)
        return 0
    if args.out is not None:
        table = frf.table()
        table.to_csv(args.out, index=False)
        print(f"wrote {len(table)} frequencies x {len(table.columns) - 1} columns to {args.out}")
        return 0
    if frf.amplitudes is None:
        scale = "per unit input"
    else:
        scale = ", ".join(f"{inp} = {a:g} {_input_unit(inp)}" for inp, a in zip(frf.inputs, frf.amplitudes))
    if frf.quantity:
        print(f"{frf.quantity.capitalize()} of {model.name} on a vibrating platform ({frf.method})")
    else:
        print(f"Frequency response of {model.name} ({args.excitation} excitation, {frf.method}; {scale})")
    quantities = args.part or ["amplitude"]
    for inp in frf.inputs:
        print(f"\ninput {inp}:")
        table = frf.table(inputs=inp, quantities=quantities)
        if len(quantities) == 1:  # "x_head amplitude (m/N)" -> "x_head (m/N)" under a title
            print(f"{quantities[0]}:")
            table.columns = [c.replace(f" {quantities[0]} ", " ") for c in table.columns]
        print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    return 0


def _input_unit(name: str) -> str:
    from biodyn_ctrl.dynamics.systems import signal_units

    return signal_units(name)
