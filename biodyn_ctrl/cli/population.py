"""``biodyn-ctrl population``: many subjects, the body of each (``--model``), one table (Parquet or CSV)."""

from __future__ import annotations

import math
import os
from pathlib import Path

from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.common import write_text
from biodyn_ctrl.cli.option_checks import warn_unused
from biodyn_ctrl.cli.options import Option, out_option, plot_option
from biodyn_ctrl.errors import BiodynError

EXAMPLES = """  biodyn-ctrl population --n 10000 --seed 1 --out pop.parquet
  biodyn-ctrl population --n 10000 --seed 1 --model calibrated --out calibrated.parquet --plot calibrated.png
  biodyn-ctrl population --n 10000 --seed 1 --model calibrated_seated --out seated.csv
  biodyn-ctrl population --n 2000 --seed 1 --clearance-range 0.03 0.05 --out pop.csv --plot pop.png
  biodyn-ctrl population --subjects measured.csv --out models.parquet
  biodyn-ctrl population --n 1000000 --scheduler local --out big.parquet     (a Dask LocalCluster)
  biodyn-ctrl population --n 1000000 --scheduler tcp://10.0.0.5:8786 --out big.parquet

Subjects are drawn around the thesis's 50th-percentile US male (Table 4.1, 68.44 kg) with
the relative spreads and correlations of the ANSUR II men (Gordon et al. 2014); see
docs/populations.md. --model chooses the body of each subject: standing (the thesis's equations,
the default; thesis is the same), calibrated (calibrated_model(subject)), seated, calibrated_seated;
the table's "model" column and the plot's title name it. Each row: the 31 measurements (m), body mass (kg), drawn parameters,
15 natural frequencies (Hz), 15 damping ratios, the apparent-mass peak (kg) and the head
transmissibility peak (1) with their frequencies (Hz). A --subjects table names its columns
with units, e.g. "standing_height (m)" or "L1 (cm)" and "body_mass (kg)".
The same --seed and --chunk-size give the same table in process and on Dask (needs
pip install 'biodyn_ctrl[dask]')."""

#: File types the table is written as, by suffix.
TABLE_SUFFIXES = (".parquet", ".csv")


#: The options of ``biodyn-ctrl population``, in the order ``--help`` lists them; each one's fields are the
#: arguments of biodyn_ctrl.population (and of its distributions) that it sets.
OPTIONS = (
    Option("--n", "subjects to draw; default 10000", type=int, metavar="N", exclusive="source", fields=("n",)),
    Option(
        "--subjects", "a table of measured subjects (.csv or .parquet)", type=Path, metavar="FILE", exclusive="source"
    ),
    Option(
        "--model",
        "body of each subject: standing (default), thesis (the same), calibrated, seated, calibrated_seated",
        default="standing",
        metavar="NAME",
        fields=("model",),
    ),
    Option(
        "--seed",
        "random seed (whole number ≥ 0); default: a fresh one, printed",
        type=int,
        metavar="INT",
        fields=("seed",),
    ),
    Option(
        "--spread",
        "factor on every anthropometric spread (≥ 0); default 1",
        type=float,
        metavar="F",
        fields=("spread",),
    ),
    Option(
        "--cv",
        "coefficient of variation of one variable, repeatable, e.g. body_mass=0.1",
        action="append",
        metavar="NAME=CV",
        fields=("cv",),
    ),
    Option(
        "--clearance",
        "clearance of every dashpot, fraction of D; default Table 5.5",
        type=float,
        metavar="X",
        fields=("clearance",),
    ),
    Option(
        "--clearance-range",
        "draw each subject's clearance uniformly in [LO, HI] (fractions of D)",
        type=float,
        nargs=2,
        metavar=("LO", "HI"),
        fields=("Uniform",),
    ),
    Option(
        "--elastic-modulus",
        "E in Pa; default eq. 4.2 (1.083 MPa)",
        type=float,
        metavar="PA",
        fields=("elastic_modulus",),
    ),
    Option(
        "--elastic-modulus-cv",
        "draw E log-normally around --elastic-modulus (or 1.083 MPa) with this CV",
        type=float,
        metavar="CV",
        fields=("LogNormal.cv",),
    ),
    Option("--viscosity", "blood viscosity in Pa·s; default 0.003", type=float, metavar="PA_S", fields=("viscosity",)),
    Option(
        "--stiffness-rule",
        "spring rule (see standing_model); default series",
        choices=("series", "table_4_5"),
        default="series",
        fields=("stiffness_rule",),
    ),
    Option(
        "--band",
        "band searched for the response peaks, Hz; default 0.5 80",
        type=float,
        nargs=2,
        default=(0.5, 80.0),
        metavar=("LO", "HI"),
        fields=("band_hz",),
    ),
    Option(
        "--chunk-size", "subjects per chunk; default 2000", type=int, default=2000, metavar="N", fields=("chunk_size",)
    ),
    Option(
        "--scheduler",
        "run on Dask: 'local' (a LocalCluster here) or a scheduler address tcp://host:port",
        metavar="ADDRESS",
        fields=("scheduler",),
    ),
    out_option("write the table (.parquet or .csv)"),
    plot_option("save histograms of key columns (.png, .svg, .pdf)", fields=()),
    Option(
        "--progress", "always show progress", dest="progress", action="store_true", default=None, exclusive="progress"
    ),
    Option("--no-progress", "never show progress", dest="progress", action="store_false", exclusive="progress"),
)


def writable_file(path: Path, suffixes, what: str) -> Path:
    """``path`` if it has one of ``suffixes`` and can be written; else :class:`BiodynError`, before any work.

    Examples
    --------
    >>> writable_file(Path("pop.csv"), TABLE_SUFFIXES, "--out").name
    'pop.csv'
    >>> writable_file(Path("pop.txt"), TABLE_SUFFIXES, "--out")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: --out = 'pop.txt': use a file ending in one of ['.parquet', '.csv']
    """
    if path.suffix.lower() not in suffixes:
        raise BiodynError(what, str(path), f"use a file ending in one of {list(suffixes)}")
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise BiodynError(what, str(path), "is a folder; name a file")
    if not folder.is_dir():
        raise BiodynError(what, str(path), f"the folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise BiodynError(what, str(path), "cannot be written (no permission)")
    return path


def _cv_options(items) -> dict[str, float]:
    result = {}
    for item in items or ():
        name, sep, value = item.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if not sep or not name or not math.isfinite(number):
            raise BiodynError("--cv", item, "write NAME=CV, e.g. body_mass=0.1")
        result[name.strip()] = number
    return result


def _read_subjects(path: Path):
    import pandas as pd

    suffix = path.suffix.lower()
    if suffix not in TABLE_SUFFIXES:
        raise BiodynError("--subjects", str(path), f"use a table ending in one of {list(TABLE_SUFFIXES)}")
    if not path.is_file():
        raise BiodynError("--subjects", str(path), "does not exist")
    try:
        return pd.read_parquet(path) if suffix == ".parquet" else pd.read_csv(path)
    except (ValueError, OSError, pd.errors.ParserError) as exc:
        raise BiodynError("--subjects", str(path), f"cannot be read as a table ({type(exc).__name__})") from None


def _key_summary(table) -> str:
    from biodyn_ctrl.studies.populations import FEATURE_COLUMNS, population_summary

    rows = ["body_mass (kg)", "standing_height (m)", "natural frequency 1 (Hz)", "damping ratio 1", *FEATURE_COLUMNS]
    summary = population_summary(table, (5, 50, 95)).loc[rows, ["P5", "P50", "P95"]]
    return summary.to_string(float_format=lambda v: f"{v:.4g}")


def run(options) -> int:
    """Carry out the command; returns 0 (bad input raises :class:`BiodynError`: one line, status 2)."""
    out = writable_file(options.out, TABLE_SUFFIXES, "--out") if options.out is not None else None
    plot = writable_file(options.plot, (".png", ".svg", ".pdf"), "--plot") if options.plot is not None else None
    if out is not None and out.suffix.lower() == ".parquet":
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise BiodynError(
                "--out", str(out), "writing Parquet needs pyarrow: pip install pyarrow, or use .csv"
            ) from None
    from biodyn_ctrl.body.stacks.distributions import LogNormal, Uniform
    from biodyn_ctrl.studies.populations import population

    parameters = {}
    if options.clearance is not None and options.clearance_range is not None:
        raise BiodynError("--clearance", options.clearance, "give --clearance or --clearance-range, not both")
    if options.clearance is not None:
        parameters["clearance"] = options.clearance
    if options.clearance_range is not None:
        parameters["clearance"] = Uniform(*options.clearance_range)
    if options.elastic_modulus_cv is not None:
        parameters["elastic_modulus"] = LogNormal(options.elastic_modulus or 1.0833e6, options.elastic_modulus_cv)
    elif options.elastic_modulus is not None:
        parameters["elastic_modulus"] = options.elastic_modulus
    if options.viscosity is not None:
        parameters["viscosity"] = options.viscosity
    settings = dict(
        seed=options.seed,
        model=options.model,
        stiffness_rule=options.stiffness_rule,
        band_hz=tuple(options.band),
        chunk_size=options.chunk_size,
        scheduler=options.scheduler,
        progress=options.progress,
        **parameters,
    )
    if options.subjects is not None:
        unused = [flag for flag, value in (("--spread", options.spread), ("--cv", options.cv)) if value is not None]
        warn_unused("population", unused, "to measured --subjects (they spread the drawn subjects' measurements)")
        table = population(subjects=_read_subjects(options.subjects), **settings)
    else:
        spread = 1.0 if options.spread is None else options.spread
        table = population(
            10000 if options.n is None else options.n, spread=spread, cv=_cv_options(options.cv), **settings
        )
    lines = [
        f"population of {len(table)} subjects, model {table.attrs['model']} (seed {table.attrs['seed']}, "
        f"chunk size {table.attrs['chunk_size']})",
        _key_summary(table),
    ]
    if out is not None:
        if out.suffix.lower() == ".parquet":
            table.to_parquet(out)
        else:
            table.to_csv(out)
        lines.append(f"wrote {out}")
    if plot is not None:
        from biodyn_ctrl.plots.population_plots import plot_population

        plot_population(table, path=plot)
        lines.append(f"wrote {plot}")
    write_text("\n".join(lines) + "\n", None)
    return 0


COMMAND = Command(
    "population",
    "population study: draw subjects, build every model, tabulate modes and response peaks",
    EXAMPLES,
    OPTIONS,
    run,
)
