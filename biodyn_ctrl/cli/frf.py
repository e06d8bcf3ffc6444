"""``biodyn-ctrl frf``: steady-state frequency response tables (the layout of Tables 7.2/7.3)."""

from __future__ import annotations

import sys

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.common import write_json
from biodyn_ctrl.cli.option_checks import check_excitation, grid_step, warn_unused, writes_json
from biodyn_ctrl.cli.options import (
    MODEL_OPTIONS,
    Option,
    frequency_options,
    json_option,
    out_option,
    plot_option,
    signal_options,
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


#: The options of ``biodyn-ctrl frf``, in the order ``--help`` lists them.
OPTIONS = (
    *MODEL_OPTIONS,
    # --excitation None when not given (inferred from --input), so that --quantity can refuse a force given
    *signal_options(default_output="x_<every segment> (force) or a_<every segment> (base)"),
    *frequency_options(fmin=0.0, fmax=40.0, step=2.0),
    Option(
        "--amplitude",
        "input amplitude in N (force, per mass of a group) or m/s^2 (a_base); default: per unit input",
        type=float,
        metavar="VALUE",
        fields=("amplitude",),
    ),
    Option(
        "--method",
        "C(jwI-A)^-1 B + D, or the thesis's eq. 6.4 (force excitation only); default state-space",
        choices=("state-space", "matrix-inverse"),
        default="state-space",
        fields=("method", "algorithm"),
    ),
    Option(
        "--part",
        "parts of the complex response to print, repeatable; default: amplitude (CSV and JSON hold all four)",
        action="append",
        choices=("amplitude", "phase", "real", "imag"),
    ),
    Option(
        "--quantity",
        "a named response of the body on a vibrating platform, instead of --input/--output: " + ", ".join(QUANTITIES),
        choices=tuple(QUANTITIES),
        metavar="QUANTITY",
        fields=("quantity",),
    ),
    Option(
        "--to",
        "with --quantity transmissibility: the segment(s), repeatable; default head",
        action="append",
        metavar="SEGMENT",
        fields=("to",),
    ),
    plot_option("also draw the response to FILE (.png, .svg, .pdf)"),
    json_option("print (or write) JSON instead of a table"),
    out_option("write the full table (all four parts) to FILE: CSV, or JSON for a .json file or with --json"),
)


def compute(options):
    """The model and :class:`~biodyn_ctrl.dynamics.frequency_domain.responses.FrequencyResponse` the options ask for.

    Parameters
    ----------
    options : COMMAND.options_type
        The typed options of :data:`OPTIONS` (frequencies in Hz, amplitude in N or m/s²).

    Returns
    -------
    tuple
        ``(model, response)``.

    Examples
    --------
    >>> model, frf = compute(COMMAND.parse(["--thesis", "--fmax", "4", "--input", "F_feet", "--output", "x_head"]))
    >>> frf.freqs_hz.tolist(), frf.outputs, frf.inputs
    ([0.0, 2.0, 4.0], ('x_head',), ('F_feet',))
    """
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid

    if options.quantity and options.excitation == "force":
        raise BiodynError(
            "--excitation",
            "force",
            f"--quantity {options.quantity} is a response to platform motion (base excitation); leave out --excitation",
        )
    model = common.load_model(options)  # looked up at call time, so tests can substitute a model
    freqs = frequency_grid(options.fmin, options.fmax, grid_step(options))  # without --step, one that fits the range
    if options.quantity:
        return model, _named_quantity(options, model, freqs)
    if options.to:
        raise BiodynError("--to", options.to[0], "applies to --quantity transmissibility only")
    check_excitation(options)  # a_base with force excitation, a force with base: refused
    inputs, outputs = common.chosen_signals(options)  # outputs None: the library's default, every segment
    from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response  # after the checks: python-control

    frf = frequency_response(
        model,
        freqs,
        inputs=inputs,
        outputs=outputs,
        excitation=_excitation(options),
        amplitude=options.amplitude,
        algorithm="auto" if options.method == "state-space" else options.method,
    )
    return model, frf


def _excitation(options) -> str:
    """``--excitation``, else what ``--input`` names (F_...: force), else base: the library's rule."""
    from biodyn_ctrl.dynamics.excitation import infer_excitation

    return infer_excitation(options.excitation, options.input)


def _named_quantity(options, model, freqs):
    """The FrequencyResponse of ``--quantity`` (base excitation, per unit input)."""
    from biodyn_ctrl.dynamics.frequency_domain import biodynamic

    for option, value in (("--input", options.input), ("--output", options.output), ("--amplitude", options.amplitude)):
        if value:
            raise BiodynError(
                option,
                value[0] if isinstance(value, list) else value,
                f"does not apply to --quantity {options.quantity} (a ratio per unit platform motion); "
                "use --to to choose the segments of a transmissibility",
            )
    if options.method != "state-space":
        raise BiodynError("--method", options.method, "--quantity is computed by state space only")
    if options.to and options.quantity != "transmissibility":
        raise BiodynError("--to", options.to[0], "applies to --quantity transmissibility only")
    function = getattr(biodynamic, QUANTITIES[options.quantity])
    if options.quantity == "transmissibility":
        return function(model, freqs, to=options.to or ["head"])
    if options.quantity == "normalised-apparent-mass":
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


def run(options) -> int:
    """Carry out the command; returns the exit status 0.

    Parameters
    ----------
    options : COMMAND.options_type
        The typed options of :data:`OPTIONS`.

    Returns
    -------
    int
        0; bad input raises :class:`~biodyn_ctrl.errors.BiodynError`, which
        :func:`biodyn_ctrl.cli.main` turns into one line on stderr and status 2.
    """
    from biodyn_ctrl.validation import figure_path

    plot_path = figure_path(options.plot)  # a bad suffix is refused before the work
    as_json = writes_json(
        options, OUT_FORMATS, default="csv"
    )  # a .json --out is JSON; --json with a .csv one is refused
    if options.part and (as_json or options.out is not None):
        warn_unused("frf", ["--part"], "to JSON or CSV output, which holds amplitude, phase, real and imag")
    model, frf = compute(options)
    if plot_path is not None:
        frf.plot(path=plot_path)
        print(f"wrote {options.plot}", file=sys.stderr if as_json and options.out is None else sys.stdout)
    if as_json:
        write_json(_json(model, frf), options.out, announce=True)
        return 0
    if options.out is not None:
        table = frf.table()
        table.to_csv(options.out, index=False)
        print(f"wrote {len(table)} frequencies x {len(table.columns) - 1} columns to {options.out}")
        return 0
    if frf.amplitudes is None:
        scale = "per unit input"
    else:
        scale = ", ".join(f"{inp} = {a:g} {_input_unit(inp)}" for inp, a in zip(frf.inputs, frf.amplitudes))
    if frf.quantity:
        print(f"{frf.quantity.capitalize()} of {model.name} on a vibrating platform ({frf.method})")
    else:
        print(f"Frequency response of {model.name} ({_excitation(options)} excitation, {frf.method}; {scale})")
    quantities = options.part or ["amplitude"]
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


COMMAND = Command("frf", "frequency response tables: amplitude, phase (deg), real, imag", EXAMPLES, OPTIONS, run)
