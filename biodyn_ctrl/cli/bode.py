"""``biodyn-ctrl bode``: a Bode plot (amplitude and phase against frequency in Hz) to a file."""

from __future__ import annotations

from pathlib import Path

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.common import (
    add_frequency_options,
    add_model_options,
    add_signal_options,
    check_band,
    make_subparser,
)
from biodyn_ctrl.cli.option_checks import MODEL_FIELDS, SIGNAL_FIELDS, check_excitation

#: The whole-body band in Hz, bd.bode's default for a body model: biodyn_ctrl.validation.WHOLE_BODY_BAND_HZ,
#: written out so that --help imports no NumPy (a test checks they are equal).
BAND_HZ = (0.5, 80.0)

__all__ = ["register", "bode_signals", "check_band", "run"]

EXAMPLES = """  biodyn-ctrl bode --input F_feet --output a_head --out head.png
        head acceleration per force on the feet, preset subject, 0.5-80 Hz (the whole-body band)
  biodyn-ctrl bode --thesis --input F_hands --output a_head --output a_lower_torso --out hands.svg
  biodyn-ctrl bode --input a_base --output a_head --fmin 0.1 --fmax 100 --out trans.pdf
        head/platform transmissibility (without --input the platform drives the body: base excitation)
  biodyn-ctrl bode --subject me.yaml --input F_feet --output x_head --db --no-phase --out head.png

Frequencies are in Hz; the file type (PNG, SVG, PDF) follows the suffix of --out. Every
--input/--output pair is drawn, overlaid (--inputs/--outputs are the same options). The
grid is log-spaced with dense points at every lightly damped mode, as bd.bode's; values
that are round-off (e.g. the head's absolute acceleration far above the modes) are not drawn."""


def register(subparsers) -> None:
    """Add the ``bode`` sub-command to ``subparsers`` (an argparse sub-parser action).

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        From :func:`biodyn_ctrl.cli.build_parser`.

    Examples
    --------
    >>> from biodyn_ctrl.cli import build_parser
    >>> args = build_parser().parse_args(["bode", "--thesis", "--out", "head.png"])
    >>> args.func is run, args.fmin, args.fmax
    (True, 0.5, 80.0)
    """
    parser = make_subparser(subparsers, "bode", "Bode plot (amplitude, phase in deg) against frequency in Hz", EXAMPLES)
    add_model_options(parser)
    add_signal_options(parser, default_output="a_head")
    fmin, fmax = BAND_HZ  # the default of bd.bode for a body model
    add_frequency_options(parser, fmin=fmin, fmax=fmax, points=500)
    parser.add_argument("--db", action="store_true", help="amplitude in dB instead of a logarithmic axis")
    parser.add_argument("--no-phase", action="store_true", help="amplitude only")
    parser.add_argument("--title", help="figure title; default: the channel in words")
    parser.add_argument("--out", metavar="FILE", type=Path, required=True, help="figure file: .png, .svg or .pdf")
    parser.set_defaults(func=run, option_fields={**SIGNAL_FIELDS, **MODEL_FIELDS, "path": "--out"})


def bode_signals(args) -> tuple[list[str], list[str]]:
    """The inputs and outputs the options ask for, with the excitation's defaults.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options with ``excitation``, ``input`` and ``output``.

    Returns
    -------
    tuple of list of str

    Examples
    --------
    >>> from biodyn_ctrl.cli import build_parser
    >>> bode_signals(build_parser().parse_args(["bode", "--out", "t.png"]))
    (['a_base'], ['a_head'])
    """
    return common.chosen_signals(args, ["a_head"])


def run(args) -> int:
    """Draw and save the plot; returns the exit status 0.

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
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
    from biodyn_ctrl.plots.frequency_plots import bode

    common.check_band(args)
    check_excitation(args)  # a_base with force excitation, a force with base: refused
    inputs, outputs = bode_signals(args)
    model = common.load_model(args)  # looked up at call time, so tests can substitute a model
    # the log grid, plus points that resolve light peaks
    freqs = frequency_grid(args.fmin, args.fmax, points=args.points, resolve=model)
    bode(
        model,
        inputs,
        outputs,
        freqs,
        excitation=args.excitation,
        phase=not args.no_phase,
        dB=args.db,
        title=args.title,
        path=args.out,
    )  # the model: its name in the title, not the system's identifier
    print(
        f"wrote {args.out} ({', '.join(f'{o}/{i}' for o in outputs for i in inputs)}, "
        f"{args.fmin:g}-{args.fmax:g} Hz, {model.name})"
    )
    return 0
