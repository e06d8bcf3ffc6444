"""``biodyn-ctrl fit``: fit a model's parameters to a measured apparent mass, transmissibility or impedance."""

from __future__ import annotations

import re
import sys
import warnings
from functools import partial
from pathlib import Path

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.common import write_json
from biodyn_ctrl.cli.option_checks import warn_unused
from biodyn_ctrl.cli.options import MODEL_OPTIONS, Option, json_option, out_option, plot_option
from biodyn_ctrl.errors import BiodynError, InputFileError, did_you_mean

__all__ = ["COMMAND", "OPTIONS", "parse_parameter", "run", "STANDING_PARAMETERS"]

EXAMPLES = """  biodyn-ctrl fit measured.csv --parameter elastic_modulus=1e6:1e5:1e8 --parameter clearance=0.03:0.002:0.2
        the standing model's modulus and dashpot clearance, fitted to an apparent mass
  biodyn-ctrl fit measured.csv --damping modal \\
        --parameter elastic_modulus=1e6:1e5:1e8 --parameter damping_ratio=0.3:0.05:0.9 --out fitted.yaml --plot fit.png
        modal damping: fit one damping ratio for every mode with the modulus
  biodyn-ctrl fit head.csv --quantity transmissibility --to head --parameter elastic_modulus=1e6:1e5:1e8
  biodyn-ctrl fit measured.csv --model body.yaml --parameter springs=1:0.1:10 --parameter dampers=1:0.1:10
        a model file: scale all its springs and all its dampers (or one element by its label, e.g. K3=1:0.5:2)

DATA.csv has 'frequency (Hz)', one of 'apparent mass (kg)', 'normalised apparent mass (1)',
'transmissibility (1)', 'impedance (N s/m)', and optionally 'phase (deg)' (then magnitude and
phase are fitted, else magnitudes only); '# key: value' lines at the top are metadata.
Parameters of the standing model: elastic_modulus, bone_modulus, tissue_modulus (Pa),
viscosity (Pa s), clearance, piston_length, truncation (fractions) and, with --damping,
damping_ratio. The fit uses relative residuals and log-scaled parameters where the bounds span
a decade. A fit that does not converge is reported (exit status 1) and not written."""

#: The standing model's parameters a fit may vary (``damping_ratio`` also with ``--damping``).
STANDING_PARAMETERS = (
    "elastic_modulus",
    "bone_modulus",
    "tissue_modulus",
    "viscosity",
    "clearance",
    "piston_length",
    "truncation",
)

_QUANTITIES = ("apparent-mass", "normalised-apparent-mass", "transmissibility", "impedance")


#: The options of ``biodyn-ctrl fit``, in the order ``--help`` lists them.
OPTIONS = (
    Option("data", "the measured data (see below)", type=Path, metavar="DATA.csv"),
    Option(
        "--quantity",
        f"what DATA.csv holds, one of {', '.join(_QUANTITIES)}; default: what its magnitude column says",
        choices=_QUANTITIES,
        metavar="QUANTITY",
    ),
    Option("--to", "the segment of a transmissibility; default: head", metavar="SEGMENT", fields=("output",)),
    Option(
        "--parameter",
        "a parameter to fit with its start value and bounds, repeatable",
        action="append",
        metavar="NAME=INITIAL:LOWER:UPPER",
        required=True,
    ),
    *MODEL_OPTIONS,
    out_option("write the fitted model (.yaml, .yml or .json)"),
    plot_option("draw measured against fitted (.png, .svg, .pdf)"),
    json_option("print the fit as JSON instead of a table"),
)


def parse_parameter(text: str) -> tuple[str, tuple[float, float, float]]:
    """``"NAME=INITIAL:LOWER:UPPER"`` as ``(name, (initial, lower, upper))``.

    Raises
    ------
    BiodynError
        For any other form, or a part that is not a number.

    Examples
    --------
    >>> parse_parameter("elastic_modulus=1e6:1e5:1e8")
    ('elastic_modulus', (1000000.0, 100000.0, 100000000.0))
    """
    name, sep, spec = str(text).partition("=")
    parts = spec.split(":")
    if not sep or not name.strip() or len(parts) != 3:
        raise BiodynError("--parameter", text, "write NAME=INITIAL:LOWER:UPPER, e.g. elastic_modulus=1e6:1e5:1e8")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise BiodynError(
            "--parameter", text, "INITIAL, LOWER and UPPER must be numbers, e.g. clearance=0.03:0.002:0.2"
        ) from None
    return name.strip(), values  # type: ignore[return-value]


def _build(options, names: list[str]):
    """The function a fit varies, the names it accepts, and a model with its dofs (for --to)."""
    from biodyn_ctrl.body.scaling import factor_names, scaled_model

    if options.thesis or options.model is not None:
        model = common.load_model(options)
        return partial(scaled_model, model), factor_names(model), model
    from biodyn_ctrl.body.anthropometry import Subject
    from biodyn_ctrl.body.standing import standing_model

    subject = Subject.from_file(options.subject) if options.subject is not None else Subject.us_male_50th()
    damping = common.chosen_damping(options) or {"kind": "dashpot", "damping_ratio": None, "at_hz": None}
    allowed = list(STANDING_PARAMETERS) + (["damping_ratio"] if damping["kind"] != "dashpot" else [])
    fixed = {"damping": damping["kind"], "at_hz": damping["at_hz"]}
    if "damping_ratio" not in names:
        fixed["damping_ratio"] = damping["damping_ratio"]
    elif damping["damping_ratio"] is not None:
        warn_unused("fit", ["--damping-ratio"], "with --parameter damping_ratio, which fits the ratio from its INITIAL")
    return partial(standing_model, subject, **fixed), allowed, standing_model(subject)


def _checked(check, *arguments, data=None, texts=None):
    """``check(*arguments)`` with its errors named for the command line: the data file, or the ``--parameter`` typed."""
    try:
        return check(*arguments)
    except BiodynError as exc:
        if data is not None:  # the measured points themselves
            raise InputFileError(data, "rows", exc.value, exc.reason) from None
        match = re.match(r"parameters\['(.+?)'\]", exc.field)
        raise BiodynError(
            "--parameter", texts.get(match.group(1), exc.value) if match else exc.value, exc.reason
        ) from None


def run(options) -> int:
    """Carry out the command; returns 0, or 1 for a fit that did not converge.

    Parameters
    ----------
    options : COMMAND.options_type
        The typed options of :data:`OPTIONS`.

    Returns
    -------
    int
        0 for a converged fit, 1 when it did not converge (nothing is written then); bad
        input raises :class:`~biodyn_ctrl.errors.BiodynError` (status 2).
    """
    from biodyn_ctrl.dynamics.files.measured_files import quantity_key, read_measured

    data = read_measured(options.data)  # a missing or broken file is refused before the fitting modules load
    from biodyn_ctrl.dynamics.frequency_domain.biodynamic import segment_of
    from biodyn_ctrl.studies.fitting import check_data, check_parameters, fit
    from biodyn_ctrl.validation import figure_path

    quantity = data.quantity if options.quantity is None else quantity_key(options.quantity)
    if quantity != data.quantity:
        raise BiodynError(
            "--quantity",
            options.quantity,
            f"{options.data} holds {data.quantity.replace('_', ' ')} ({data.unit}); leave --quantity out or give that",
        )
    if options.to is not None and quantity != "transmissibility":
        raise BiodynError("--to", options.to, "names the segment of a transmissibility only")
    parameters = dict(parse_parameter(text) for text in options.parameter)
    if len(parameters) != len(options.parameter):
        raise BiodynError("--parameter", options.parameter, "a parameter is given twice")
    build, allowed, dofs = _build(options, list(parameters))
    for name in parameters:
        if name not in allowed:
            raise BiodynError(
                "--parameter", name, f"unknown for this model; {did_you_mean(name, allowed)}fit any of {allowed}"
            )
    texts = {parse_parameter(text)[0]: text for text in options.parameter}
    _checked(check_parameters, parameters, texts=texts)  # every check before the work starts
    _checked(check_data, data.freqs_hz, data.values, None, len(parameters), data=options.data)
    if options.to is not None:
        segment_of(dofs, options.to, "--to")
    figure_path(options.plot)
    if options.out is not None and options.out.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise BiodynError("--out", str(options.out), "the fitted model is written as .yaml, .yml or .json")
    print(
        f"fitting {len(parameters)} parameter(s) to {len(data.freqs_hz)} points of {options.data} "
        f"({'magnitude and phase' if data.phase_deg is not None else 'magnitude only'}) ...",
        file=sys.stderr,
    )
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = fit(
            build,
            data.freqs_hz,
            data.values,
            parameters,
            quantity=quantity,
            output=options.to if quantity == "transmissibility" else None,
        )
    for warning in caught:
        print(f"biodyn-ctrl fit: warning: {warning.message}", file=sys.stderr)
    if options.json:
        write_json({**result.record(), "data": str(options.data), "source": data.source}, None)
    else:
        print(result.summary())
    if not result.success:
        print(f"biodyn-ctrl fit: error: the fit did not converge ({result.message}); nothing written", file=sys.stderr)
        return 1
    if options.plot is not None:
        result.plot(options.plot)
        print(f"wrote {options.plot}", file=sys.stderr if options.json else sys.stdout)
    if options.out is not None:
        result.to_file(options.out, data_source=f"{options.data}" + (f" ({data.source})" if data.source else ""))
        print(f"wrote {options.out}", file=sys.stderr if options.json else sys.stdout)
    return 0


COMMAND = Command(
    "fit", "fit model parameters to a measured apparent mass, transmissibility or impedance", EXAMPLES, OPTIONS, run
)
