"""``biodyn-ctrl simulate``: pass a measured platform (or force) signal through the body."""

from __future__ import annotations

import sys
import warnings
from dataclasses import replace
from pathlib import Path

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.exposure import metric_lines
from biodyn_ctrl.cli.exposure_tasks import check_k, check_weighting, k_option, parse_daily_duration
from biodyn_ctrl.cli.option_checks import check_excitation
from biodyn_ctrl.cli.options import MODEL_OPTIONS, Option, json_option, out_option
from biodyn_ctrl.errors import BiodynError

__all__ = ["COMMAND", "OPTIONS", "run"]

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
such as F_feet applies the value at each of its masses). Any sample rate: modes that ring at
or above fs/2 (--model thesis at 500 Hz: its 499.6 Hz mode) are residualised -- their static
part kept, so the body still weighs its whole mass -- and a note on stderr says which and the
change this makes in the record's band (0 to --band HZ, default fs/2.56); a rate so low that
the change exceeds 1 % is refused with the rate that would do. The output CSV has the column 'time (s)' and one column per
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


#: The options of ``biodyn-ctrl simulate``, in the order ``--help`` lists them.
OPTIONS = (
    Option("file", "CSV file of the input signal", type=Path, metavar="FILE"),
    *MODEL_OPTIONS,
    Option(
        "--excitation",
        "base: platform acceleration a_base under the feet; force: forces at --input; default: what --input "
        "names (F_...: force), base without --input",
        choices=("base", "force"),
        default=None,
        fields=("excitation",),
    ),
    Option(
        "--input",
        "input the signal drives, repeatable (force: F_feet, F_hands, F_<segment>; "
        "base: a_base); default a_base, required for force",
        action="append",
        metavar="NAME",
        fields=("inputs",),
    ),
    Option(
        "--output",
        "output signal, repeatable: a_<segment> (m/s^2), z_<segment> (m) and F_base (N) for "
        "base; x_/v_/a_<segment> for force; default: a_<every segment>",
        action="append",
        metavar="NAME",
        fields=("outputs",),
    ),
    Option(
        "--column",
        "CSV column (name without unit) for each --input, in order; needed if the file has "
        "several signal columns not named like the inputs",
        action="append",
        metavar="NAME",
        fields=("columns", "column"),
    ),
    Option(
        "--hold",
        "input between samples: zoh (constant) or foh (linear); default: zoh",
        choices=("zoh", "foh"),
        default="zoh",
        fields=("hold",),
    ),
    Option(
        "--band",
        "highest frequency of the record's content that matters, Hz (at most fs/2); default fs/2.56",
        type=float,
        metavar="HZ",
        fields=("band_hz",),
    ),
    out_option("write the output time series to this .csv or .parquet file, block by block", fields=("out", "path")),
    Option(
        "--block-size",
        "samples per block of the streamed run (memory ~ N x outputs x 8 bytes); default 65536",
        type=int,
        default=65536,
        metavar="N",
        fields=("block_size",),
    ),
    Option(
        "--weighting",
        "evaluate each a_ output with this weighting (Wk, Wd, Wb, Wc, Wf, Wj, Wm, Wh)",
        metavar="W",
        fields=("weighting",),
    ),
    Option("--duration", "daily exposure duration for A(8) and verdicts, e.g. 8h, 30min", metavar="T"),
    k_option(),
    json_option("print the metrics as JSON (SI units)"),
)


def _check_options(options) -> float | None:
    """Validate the evaluation options; returns the daily duration in s (None without --weighting)."""
    if options.weighting is None:
        for flag, value, given in (
            ("--duration", options.duration, options.duration is not None),
            ("--json", options.json, options.json),
            ("--k", options.k, options.k != 1.0),
        ):
            if given:
                raise BiodynError(flag, value, "only applies with --weighting (e.g. --weighting Wk --duration 8h)")
        return None
    check_weighting(options.weighting)
    if options.weighting == "We":
        raise BiodynError("--weighting", "We", "We weights rotational acceleration (rad/s^2); the a_ outputs are m/s^2")
    if options.duration is None:
        raise BiodynError("--duration", None, "give the daily exposure duration with --weighting, e.g. 8h or 30min")
    check_k(options.k)
    return parse_daily_duration(options.duration)


def _acceleration_outputs(outputs: list[str], weighting: str) -> list[str]:
    """The a_ outputs the metrics are computed for (a body response: metrics only, no verdicts)."""
    names = [name for name in outputs if name.startswith("a_")]
    if not names:
        raise BiodynError(
            "--weighting", weighting, f"needs at least one acceleration output a_<segment>; the outputs are {outputs}"
        )
    return names


def _input_exposure(signal, options, daily: float) -> dict | None:
    """Metrics and verdicts of the platform acceleration fed to the model (None for force excitation)."""
    from biodyn_ctrl.exposure.assessment import assess

    if options.excitation != "base":
        return None
    names = list(signal.names)
    column = options.column[0] if options.column else names[0] if len(names) == 1 else "a_base"
    if column not in names or signal.units.get(column) != "m/s^2":
        return None
    result = assess(signal.column(column), signal.fs, options.weighting, daily, k=options.k)
    return {"column": column, "at": "platform under the feet (supporting surface)", **result}


def run(options) -> int:
    """Simulate block by block; write the response and (with --weighting) print the metrics. Returns 0."""
    daily = _check_options(options)
    check_excitation(options)  # a_base with force excitation, a force with base: refused
    from biodyn_ctrl.dynamics.excitation import infer_excitation

    # given, else what --input names (base without): the printed summary says which
    options = replace(options, excitation=infer_excitation(options.excitation, options.input))
    if options.excitation == "force" and not options.input:
        raise BiodynError("--input", None, "force excitation needs the force input(s), e.g. --input F_feet")
    if options.block_size <= 0:
        raise BiodynError("--block-size", options.block_size, "must be a positive number of samples, e.g. 65536")

    from biodyn_ctrl.exposure.records.signal_files import read_signal

    signal = read_signal(options.file)  # a missing or malformed record refused before python-control is imported
    model = common.load_model(options)  # looked up at call time, so tests can substitute a model
    from biodyn_ctrl.dynamics.time_domain.residualisation import ResidualisationWarning
    from biodyn_ctrl.dynamics.time_domain.streaming import ExposureReducer, ResponseWriter, simulate_blocks, stream
    from biodyn_ctrl.exposure.assessment import assess_metrics

    writer = ResponseWriter(options.out) if options.out is not None else None  # refused before any long work
    outputs = options.output or [f"a_{dof}" for dof in model.dofs]
    evaluated = None if daily is None else _acceleration_outputs(outputs, options.weighting)
    with warnings.catch_warnings(record=True) as notes:
        warnings.simplefilter("always", ResidualisationWarning)
        frames = simulate_blocks(
            model,
            signal,
            excitation=options.excitation,
            inputs=options.input,
            outputs=outputs,
            hold=options.hold,
            columns=options.column,
            block_size=options.block_size,
            band_hz=options.band,
        )
    for note in notes:  # one line each on stderr; other warnings as Python shows them
        if issubclass(note.category, ResidualisationWarning):
            print(f"biodyn-ctrl simulate: note: {note.message}", file=sys.stderr)
        else:
            warnings.warn_explicit(note.message, note.category, note.filename, note.lineno)
    reducer = None if daily is None else ExposureReducer(options.weighting, evaluated)
    sinks = [sink for sink in (writer, reducer) if sink is not None] or [ResponseWriter(sys.stdout)]
    attrs: dict = {}

    def remembered(blocks):
        for frame in blocks:
            attrs.update(frame.attrs)
            yield frame

    rows = stream(remembered(frames), *sinks)
    wrote = f"wrote {rows} samples x {len(outputs)} outputs to {options.out}"
    if daily is None:
        if options.out is not None:
            print(wrote)
        return 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the removed means are reported in the results
        results = {
            name: assess_metrics(metrics, daily, k=options.k, at_surface=False)
            for name, metrics in reducer.metrics().items()
        }
        source = _input_exposure(signal, options, daily)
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
        "file": str(options.file),
        "model": model.name,
        "excitation": options.excitation,
        "inputs": attrs["inputs"],
        "hold": options.hold,
        "fs": attrs["fs"],
        "simulated_duration": rows / attrs["fs"],
        "weighting": options.weighting,
        "daily_duration": daily,
        "k": options.k,
        "input": source,
        "outputs": results,
        "not_evaluated": [name for name in outputs if name not in results],
        "csv": None if options.out is None else str(options.out),
        "units": units,
    }
    if options.json:
        common.write_json(report, None)
        return 0
    lines = [
        f"{options.file} through {model.name} ({options.excitation}, {options.hold}), fs = {report['fs']:g} Hz, "
        f"{report['simulated_duration']:g} s; {options.weighting}, {daily:g} s daily (k = {options.k:g})"
    ]
    if source is not None:
        lines.append(f"input {source['column']} ({source['at']}):")
        lines += metric_lines(source, units, 13)
    for name, values in results.items():
        lines.append(f"{name} (body response: metrics only, not the standard's verdicts):")
        lines += metric_lines(values, units, 13)
    if report["not_evaluated"]:
        lines.append(f"not evaluated (not accelerations): {', '.join(report['not_evaluated'])}")
    if options.out is not None:
        lines.append(wrote)
    print("\n".join(lines))
    return 0


COMMAND = Command(
    "simulate",
    "time response of the body to a sampled platform acceleration or force (CSV in, CSV out)",
    EXAMPLES,
    OPTIONS,
    run,
)
