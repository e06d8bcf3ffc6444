"""``biodyn-ctrl modes``: natural frequencies, damped modes and effective modal mass."""

from __future__ import annotations

import sys

from biodyn_ctrl.cli import common
from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.common import json_records, write_json, write_text
from biodyn_ctrl.cli.option_checks import writes_json
from biodyn_ctrl.cli.options import MODEL_OPTIONS, Option, json_option, out_option, plot_option
from biodyn_ctrl.errors import BiodynError

#: What --out writes, by suffix (another suffix: the text tables, or JSON with --json).
OUT_FORMATS = {".json": "json", ".txt": "text"}

EXAMPLES = """  biodyn-ctrl modes                         the 50th-percentile preset
  biodyn-ctrl modes --thesis                the thesis's published model (compare Table 7.1)
  biodyn-ctrl modes --subject me.yaml --json
  biodyn-ctrl modes --subject me.yaml --model calibrated   the calibrated body built for me.yaml
  biodyn-ctrl modes --thesis --out modes.json        JSON, as the suffix says
  biodyn-ctrl modes --plot modes.png        also draw every mode shape (stick figures)
  biodyn-ctrl modes --plot low.png --modes 4   the four lowest modes only

Undamped modes solve K phi = w^2 M phi (scipy.linalg.eigh); effective modal mass
Gamma_r^2 with Gamma_r = phi_r^T M 1 (mass-normalised shapes) sums to the total mass.
Damped modes are the poles of the state matrix: a complex pair is one oscillatory mode,
each real pole is listed on its own as over-damped (damping ratio 1)."""


#: The options of ``biodyn-ctrl modes``, in the order ``--help`` lists them.
OPTIONS = (
    *MODEL_OPTIONS,
    json_option("print (or write) JSON instead of tables"),
    out_option("write to FILE instead of stdout: text tables, or JSON for a .json file or with --json"),
    plot_option("draw the mode shapes at the segments' standing heights to FILE (.png, .svg, .pdf)"),
    Option("--modes", "with --plot: draw the N lowest modes (default all)", type=int, metavar="N", fields=("modes",)),
)


def mode_tables(model) -> tuple:
    """The normal-mode table (with effective mass) and the damped-mode table of ``model``.

    Parameters
    ----------
    model : LumpedModel
        The model to analyse.

    Returns
    -------
    tuple of pandas.DataFrame
        :meth:`~biodyn_ctrl.body.normal_modes.NormalModes.table` and
        :meth:`~biodyn_ctrl.dynamics.modes.modal.DampedModes.table`.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> normal, damped = mode_tables(LumpedModel({"m": 1.0}, [("m", "ground", 1.0)], [("m", "ground", 1.0)]))
    >>> len(normal), list(damped["kind"])
    (1, ['oscillatory'])
    """
    from biodyn_ctrl.body.normal_modes import normal_modes
    from biodyn_ctrl.dynamics.modes.modal import damped_modes

    return normal_modes(model).table(), damped_modes(model).table()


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
    if options.modes is not None and options.plot is None:
        raise BiodynError("--modes", options.modes, "applies to --plot only")
    as_json = writes_json(
        options, OUT_FORMATS, default="text"
    )  # a .json --out is JSON; --json with a .txt one is refused
    model = common.load_model(options)  # looked up at call time, so tests can substitute a model
    if options.plot is not None:
        from biodyn_ctrl.plots.mode_plots import plot_modes

        plot_modes(model, modes=options.modes, path=options.plot)  # checks the suffix and the mode count first
        print(f"wrote {options.plot}", file=sys.stderr if options.out is None and as_json else sys.stdout)
    normal, damped = mode_tables(model)
    if as_json:
        data = {
            "model": model.name,
            "dofs": list(model.dofs),
            "total mass (kg)": model.total_mass,
            "normal modes": json_records(normal),
            "damped modes": json_records(damped),
        }
        write_json(data, options.out, announce=True)
        return 0
    shown = damped.drop(columns=["pole real (rad/s)", "pole imag (rad/s)"])
    lines = [
        f"Modes of {model.name}: {model.n} dofs, total mass {model.total_mass:.3f} kg",
        "",
        "Undamped natural frequencies and effective modal mass for base excitation",
        normal.to_string(index=False, float_format=lambda v: f"{v:.4g}"),
        f"sum of effective masses: {normal['effective mass (kg)'].sum():.4f} kg",
        "",
        "Damped modes (poles of the state matrix; real poles are over-damped, not paired)",
        shown.to_string(index=False, float_format=lambda v: f"{v:.4g}", na_rep="-"),
    ]
    write_text("\n".join(lines) + "\n", options.out, announce=True)
    return 0


COMMAND = Command(
    "modes", "natural frequencies (Hz), damped modes, damping ratios, effective modal mass", EXAMPLES, OPTIONS, run
)
