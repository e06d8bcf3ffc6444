"""``biodyn-ctrl bode``: a Bode plot (amplitude and phase against frequency in Hz) to a file."""

from __future__ import annotations

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.option_checks import check_band, check_excitation
from biodyn_ctrl.cli.options import MODEL_OPTIONS, Option, frequency_options, out_option, signal_options

#: The whole-body band in Hz, bd.bode's default for a body model: biodyn_ctrl.validation.WHOLE_BODY_BAND_HZ,
#: written out so that --help imports no NumPy (a test checks they are equal).
BAND_HZ = (0.5, 80.0)

__all__ = ["COMMAND", "OPTIONS", "bode_signals", "run"]

EXAMPLES = """  biodyn-ctrl bode --input F_feet --output a_head --out head.png
        head acceleration per force on the feet, preset subject, 0.5-80 Hz (the whole-body band)
  biodyn-ctrl bode --thesis --input F_hands --output a_head --output a_lower_torso --out hands.svg
  biodyn-ctrl bode --input a_base --output a_head --fmin 0.1 --fmax 100 --out trans.pdf
        head/platform transmissibility (without --input the platform drives the body: base excitation)
  biodyn-ctrl bode --subject me.yaml --input F_feet --output x_head --db --no-phase --out head.png
  biodyn-ctrl bode --subject me.yaml --model calibrated_seated --output a_head --out seated.png
        seat-to-head transmissibility of the calibrated seated body built for me.yaml

Frequencies are in Hz; the file type (PNG, SVG, PDF) follows the suffix of --out. Every
--input/--output pair is drawn, overlaid (--inputs/--outputs are the same options). The
grid is log-spaced with dense points at every lightly damped mode, as bd.bode's; values
that are round-off (e.g. the head's absolute acceleration far above the modes) are not drawn."""


#: The options of ``biodyn-ctrl bode``, in the order ``--help`` lists them.
OPTIONS = (
    *MODEL_OPTIONS,
    *signal_options(default_output="a_head"),
    *frequency_options(fmin=BAND_HZ[0], fmax=BAND_HZ[1], points=500),  # the default of bd.bode for a body model
    Option("--db", "amplitude in dB instead of a logarithmic axis", action="store_true"),
    Option("--no-phase", "amplitude only", action="store_true"),
    Option("--title", "figure title; default: the channel in words"),
    out_option("figure file: .png, .svg or .pdf", required=True, fields=("path",)),
)


def bode_signals(options) -> tuple[list[str], list[str]]:
    """The inputs and outputs the options ask for, with the excitation's defaults.

    Parameters
    ----------
    options
        Parsed options with ``excitation``, ``input`` and ``output``.

    Returns
    -------
    tuple of list of str

    Examples
    --------
    >>> bode_signals(COMMAND.parse(["--out", "t.png"]))
    (['a_base'], ['a_head'])
    """
    return common.chosen_signals(options, ["a_head"])


def run(options) -> int:
    """Draw and save the plot; returns the exit status 0.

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

    check_band(options)
    check_excitation(options)  # a_base with force excitation, a force with base: refused
    inputs, outputs = bode_signals(options)
    model = common.load_model(options)  # looked up at call time, so tests can substitute a model
    # the log grid, plus points that resolve light peaks
    freqs = frequency_grid(options.fmin, options.fmax, points=options.points, resolve=model)
    from biodyn_ctrl.plots.frequency_plots import bode  # Matplotlib and python-control after the checks

    bode(
        model,
        inputs,
        outputs,
        freqs,
        excitation=options.excitation,
        phase=not options.no_phase,
        dB=options.db,
        title=options.title,
        path=options.out,
    )  # the model: its name in the title, not the system's identifier
    print(
        f"wrote {options.out} ({', '.join(f'{o}/{i}' for o in outputs for i in inputs)}, "
        f"{options.fmin:g}-{options.fmax:g} Hz, {model.name})"
    )
    return 0


COMMAND = Command("bode", "Bode plot (amplitude, phase in deg) against frequency in Hz", EXAMPLES, OPTIONS, run)
