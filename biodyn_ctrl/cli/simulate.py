"""``biodyn-ctrl simulate``: pass a measured platform (or force) signal through the body."""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.common import add_model_options, make_subparser
from biodyn_ctrl.cli.exposure import metric_lines
from biodyn_ctrl.cli.exposure_tasks import add_k_option, check_k, check_weighting, parse_daily_duration
from biodyn_ctrl.cli.option_checks import MODEL_FIELDS, SIGNAL_FIELDS, check_excitation
from biodyn_ctrl.errors import BiodynError

#: The library's fields of this command's options, for errors that name the option (see biodyn_ctrl.cli.main).
OPTION_FIELDS = {
    **SIGNAL_FIELDS,
    **MODEL_FIELDS,
    "columns": "--column",
    "column": "--column",
    "hold": "--hold",
    "out": "--out",
    "path": "--out",
    "block_size": "--block-size",
    "weighting": "--weighting",
    "k": "--k",
}

__all__ = ["register", "run"]

EXAMPLES = """  biodyn-ctrl simulate platform.csv --output a_head --output F_base --out body.csv
        head acceleration and platform force for a platform acceleration record
  biodyn-ctrl simulate day.csv --thesis --out response.parquet
        every output of a long record (an 8-hour day at 1 kHz) to Parquet, in bounded memory
  biodyn-ctrl simulate platform.csv --thesis --column a_z --output a_head --weighting Wk --duration 8h
        the same through the published model, and the head's a_w, MTVV, VDV, A(8) and verdicts
  biodyn-ctrl simulate platform.csv --output a_head --weighting Wk --duration 2h --json
  biodyn-ctrl simulate push.csv --input F_feet --column F --output x_head --hold foh
        forces: naming a force input is force excitation (or say --excitation force)

FILE is a CSV (or Parquet, HDF5, UFF; see 'biodyn-ctrl exposure --help') with a header row: a time column ('time (s)' or 't [s]') and one column per
channel with its unit ('a_z (m/s^2)', 'a_z [g]', 'F (N)'); base excitation needs an
acceleration column (a_base), force excitation a force column per --input (an input group
such as F_feet applies the value at each of its masses). The sample rate must exceed twice
the model's fastest oscillatory mode (the 50th-percentile preset: 387.8 Hz; --thesis: 999.1 Hz);
resample slower records first. The output CSV has the column 'time (s)' and one column per
--output with its SI unit ('a_head (m/s^2)', 'z_head (m)', 'F_base (N)'); a .parquet file has the
same columns (and the units, rate and model in its metadata); without --out the CSV goes to stdout,
unless --weighting is given (then stdout gets the metrics). The record runs through the body in
blocks of --block-size samples with the state carried across them (the same samples as one pass),
written and evaluated as it goes, so the outputs never need memory at once; a progress bar shows
on a terminal.
With --weighting the input record itself -- the platform acceleration, the supporting surface the
criteria are defined at -- gets the metrics and verdicts (Directive 2002/44/EC, ISO 2631-1, BS 6841);
each a_ output, a body segment's response, gets its metrics marked as not the standard's: the
criteria judge vibration where it enters the body, not inside it.
--hold zoh holds each sample until the next (exact for a staircase; the response lags the
sampled waveform by half a sample), --hold foh joins the samples linearly (no lag)."""


def register(subparsers) -> argparse.ArgumentParser:
    """Add the ``simulate`` sub-command."""
    parser = make_subparser(
        subparsers,
        "simulate",
        "time response of the body to a sampled platform acceleration or force (CSV in, CSV out)",
        EXAMPLES,
    )
    parser.add_argument("file", metavar="FILE", type=Path, help="CSV file of the input signal")
    add_model_options(parser)
    parser.add_argument(
        "--excitation",
        choices=("base", "force"),
        default=None,
        help="base: platform acceleration a_base under the feet; force: forces at --input; default: what --input "
        "names (F_...: force), base without --input",
    )
    parser.add_argument(
        "--input",
        action="append",
        metavar="NAME",
        help="input the signal drives, repeatable (force: F_feet, F_hands, F_<segment>; "
        "base: a_base); default a_base, required for force",
    )
    parser.add_argument(
        "--output",
        action="append",
        metavar="NAME",
        help="output signal, repeatable: a_<segment> (m/s^2), z_<segment> (m) and F_base (N) for "
        "base; x_/v_/a_<segment> for force; default: a_<every segment>",
    )
    parser.add_argument(
        "--column",
        action="append",
        metavar="NAME",
        help="CSV column (name without unit) for each --input, in order; needed if the file has "
        "several signal columns not named like the inputs",
    )
    parser.add_argument(
        "--hold",
        choices=("zoh", "foh"),
        default="zoh",
        help="input between samples: zoh (constant) or foh (linear); default: zoh",
    )
    parser.add_argument(
        "--out",
        type=Path,
        metavar="FILE",
        help="write the output time series to this .csv or .parquet file, block by block",
    )
    parser.add_argument(
        "--block-size",
        type=int,
        default=65536,
        metavar="N",
        help="samples per block of the streamed run (memory ~ N x outputs x 8 bytes); default 65536",
    )
    parser.add_argument(
        "--weighting", metavar="W", help="evaluate each a_ output with this weighting (Wk, Wd, Wb, Wc, Wf, Wj, Wm, Wh)"
    )
    parser.add_argument("--duration", metavar="T", help="daily exposure duration for A(8) and verdicts, e.g. 8h, 30min")
    add_k_option(parser)
    parser.add_argument("--json", action="store_true", help="print the metrics as JSON (SI units)")
    parser.set_defaults(func=run, option_fields=OPTION_FIELDS)
    return parser


def _check_options(args: argparse.Namespace) -> float | None:
    """Validate the evaluation options; returns the daily duration in s (None without --weighting)."""
    if args.weighting is None:
        for flag, value, given in (
            ("--duration", args.duration, args.duration is not None),
            ("--json", args.json, args.json),
            ("--k", args.k, args.k != 1.0),
        ):
            if given:
                raise BiodynError(flag, value, "only applies with --weighting (e.g. --weighting Wk --duration 8h)")
        return None
    check_weighting(args.weighting)
    if args.weighting == "We":
        raise BiodynError("--weighting", "We", "We weights rotational acceleration (rad/s^2); the a_ outputs are m/s^2")
    if args.duration is None:
        raise BiodynError("--duration", None, "give the daily exposure duration with --weighting, e.g. 8h or 30min")
    check_k(args.k)
    return parse_daily_duration(args.duration)


def _acceleration_outputs(outputs: list[str], weighting: str) -> list[str]:
    """The a_ outputs the metrics are computed for (a body response: metrics only, no verdicts)."""
    names = [name for name in outputs if name.startswith("a_")]
    if not names:
        raise BiodynError(
            "--weighting", weighting, f"needs at least one acceleration output a_<segment>; the outputs are {outputs}"
        )
    return names


def _input_exposure(signal, args: argparse.Namespace, daily: float) -> dict | None:
    """Metrics and verdicts of the platform acceleration fed to the model (None for force excitation)."""
    from biodyn_ctrl.exposure.assessment import assess

    if args.excitation != "base":
        return None
    names = list(signal.data.columns)
    column = args.column[0] if args.column else names[0] if len(names) == 1 else "a_base"
    if column not in names or signal.units.get(column) != "m/s^2":
        return None
    result = assess(signal.column(column), signal.fs, args.weighting, daily, k=args.k)
    return {"column": column, "at": "platform under the feet (supporting surface)", **result}


def run(args: argparse.Namespace) -> int:
    """Simulate block by block; write the response and (with --weighting) print the metrics. Returns 0."""
    daily = _check_options(args)
    check_excitation(args)  # a_base with force excitation, a force with base: refused
    from biodyn_ctrl.dynamics.excitation import infer_excitation

    args.excitation = infer_excitation(args.excitation, args.input)  # given, else what --input names (base without)
    if args.excitation == "force" and not args.input:
        raise BiodynError("--input", None, "force excitation needs the force input(s), e.g. --input F_feet")
    if args.block_size <= 0:
        raise BiodynError("--block-size", args.block_size, "must be a positive number of samples, e.g. 65536")

    from biodyn_ctrl.dynamics.time_domain.streaming import ExposureReducer, ResponseWriter, simulate_blocks, stream
    from biodyn_ctrl.exposure.assessment import assess_metrics
    from biodyn_ctrl.exposure.records.signal_files import read_signal

    writer = ResponseWriter(args.out) if args.out is not None else None  # refused before any long work
    signal = read_signal(args.file)
    model = common.load_model(args)  # looked up at call time, so tests can substitute a model
    outputs = args.output or [f"a_{dof}" for dof in model.dofs]
    evaluated = None if daily is None else _acceleration_outputs(outputs, args.weighting)
    frames = simulate_blocks(
        model,
        signal,
        excitation=args.excitation,
        inputs=args.input,
        outputs=outputs,
        hold=args.hold,
        columns=args.column,
        block_size=args.block_size,
    )
    reducer = None if daily is None else ExposureReducer(args.weighting, evaluated)
    sinks = [sink for sink in (writer, reducer) if sink is not None] or [ResponseWriter(sys.stdout)]
    attrs: dict = {}

    def remembered(blocks):
        for frame in blocks:
            attrs.update(frame.attrs)
            yield frame

    rows = stream(remembered(frames), *sinks)
    wrote = f"wrote {rows} samples x {len(outputs)} outputs to {args.out}"
    if daily is None:
        if args.out is not None:
            print(wrote)
        return 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the removed means are reported in the results
        results = {
            name: assess_metrics(metrics, daily, k=args.k, at_surface=False)
            for name, metrics in reducer.metrics().items()
        }
        source = _input_exposure(signal, args, daily)
    units = {
        "fs": "Hz",
        "simulated_duration": "s",
        "daily_duration": "s",
        "a_w": "m/s^2",
        "mtvv": "m/s^2",
        "vdv": "m/s^1.75",
        "msdv": "m/s^1.5",
        "crest_factor": "1",
        "a8": "m/s^2",
        "daily_vdv": "m/s^1.75",
    }
    report = {
        "file": str(args.file),
        "model": model.name,
        "excitation": args.excitation,
        "inputs": attrs["inputs"],
        "hold": args.hold,
        "fs": attrs["fs"],
        "simulated_duration": rows / attrs["fs"],
        "weighting": args.weighting,
        "daily_duration": daily,
        "k": args.k,
        "input": source,
        "outputs": results,
        "not_evaluated": [name for name in outputs if name not in results],
        "csv": None if args.out is None else str(args.out),
        "units": units,
    }
    if args.json:
        common.write_json(report, None)
        return 0
    lines = [
        f"{args.file} through {model.name} ({args.excitation}, {args.hold}), fs = {report['fs']:g} Hz, "
        f"{report['simulated_duration']:g} s; {args.weighting}, {daily:g} s daily (k = {args.k:g})"
    ]
    if source is not None:
        lines.append(f"input {source['column']} ({source['at']}):")
        lines += metric_lines(source, units, 13)
    for name, values in results.items():
        lines.append(f"{name} (body response: metrics only, not the standard's verdicts):")
        lines += metric_lines(values, units, 13)
    if report["not_evaluated"]:
        lines.append(f"not evaluated (not accelerations): {', '.join(report['not_evaluated'])}")
    if args.out is not None:
        lines.append(wrote)
    print("\n".join(lines))
    return 0
