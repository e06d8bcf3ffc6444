"""``biodyn-ctrl report``: the complete thesis Chapter 7 report, ours beside the thesis's (``make report``)."""

from __future__ import annotations

import time
from pathlib import Path

from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.options import Option, format_option, frequency_options, out_option, subject_option

EXAMPLES = """  biodyn-ctrl report --out report
        the 50th-percentile preset and the published model, 0-40 Hz in 2 Hz steps; open report/index.md
  biodyn-ctrl report --out me --subject me.yaml
        the same for your own measurements (start from biodyn_ctrl/data/subject_template.yaml)
  biodyn-ctrl report --out fine --fmin 0 --fmax 20 --step 0.5 --format svg --quiet
        tables every 0.5 Hz up to 20 Hz, SVG figures, no progress lines
  biodyn-ctrl report --out low --fmin 1 --fmax 10     tables every 1 Hz (the 2 Hz default does not fit)

Writes into DIR: Table 7.1 (natural frequencies, damping ratios), Tables 7.2/7.3 (100 N on each
foot / each hand, displacement in mm, thesis values beside ours), Figs. 7.1-7.10 and a Bode
overview (figures/), Table 7.4 (half-power damping), Table 7.5 and Fig. 7.12 (whole-body
r.m.s., eq. 7.2), the BS 6841 comfort chart with the action-level table, and index.md linking
all of it. Frequencies are in Hz. Progress goes to stderr, one line per step."""


#: The options of ``biodyn-ctrl report``, in the order ``--help`` lists them.
OPTIONS = (
    out_option("output directory (created if missing)", metavar="DIR", required=True),
    subject_option(
        "subject measurements (YAML or JSON) for the computed model; default: the 50th-percentile US male preset"
    ),
    *frequency_options(
        fmin=0.0,
        fmax=40.0,
        step=2.0,
        help_texts=("first table frequency in Hz", "last table frequency in Hz", "table frequency step in Hz"),
    ),
    format_option(
        ("png", "svg", "pdf"), "figure format; default png", default="png", fields=("format", "figure_format")
    ),
    Option("--quiet", "no progress lines on stderr", action="store_true"),
)


def run(options) -> int:
    """Build the report; returns the exit status 0.

    Parameters
    ----------
    options : COMMAND.options_type
        The typed options of :data:`OPTIONS` (frequencies in Hz).

    Returns
    -------
    int
        0; bad input raises :class:`~biodyn_ctrl.errors.BiodynError` (and an unwritable
        directory :class:`OSError`), which :func:`biodyn_ctrl.cli.main` turns into one line on
        stderr and exit status 2.
    """
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid

    frequency_grid(options.fmin, options.fmax, options.step)  # the grid's checks before the report's imports
    from biodyn_ctrl.reproduction.report import build_report

    started = time.perf_counter()
    files = build_report(
        options.out,
        options.subject,
        fmin_hz=options.fmin,
        fmax_hz=options.fmax,
        step_hz=options.step,
        figure_format=options.format,
        progress=not options.quiet,
    )  # step None: one that fits
    print(
        f"wrote {len(files)} files to {options.out} in {time.perf_counter() - started:.1f} s; "
        f"open {Path(options.out) / 'index.md'}"
    )
    return 0


COMMAND = Command("report", "the complete Chapter 7 report (tables, figures, index.md)", EXAMPLES, OPTIONS, run)
