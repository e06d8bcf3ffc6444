"""``biodyn-ctrl tables``: Tables 4.4, 4.5, 5.4, 5.6, 6.2 and 6.3 recomputed beside the thesis's."""

from __future__ import annotations

from biodyn_ctrl.cli.commands import Command
from biodyn_ctrl.cli.common import json_records, write_json, write_text
from biodyn_ctrl.cli.option_checks import output_format
from biodyn_ctrl.cli.options import Option, json_option, out_option, subject_option

#: What --out writes, by suffix (another suffix: CSV, or what --json/--markdown ask for).
OUT_FORMATS = {".csv": "csv", ".json": "json", ".md": "markdown"}

EXAMPLES = """  biodyn-ctrl tables                          all six tables for the 50th-percentile preset
  biodyn-ctrl tables --table 4.5 --table 5.6  only the springs and dampers
  biodyn-ctrl tables --geometry tabulated     the semi-axes Tables 4.4/5.1 evidently used
  biodyn-ctrl tables --markdown > tables.md   Markdown, one section per table
  biodyn-ctrl tables --out tables.csv         every row as CSV (tables.json: JSON records, tables.md: Markdown)

Columns: 'thesis' as printed; 'one step' = the thesis's own formula applied to its own
previous table; 'ours' = the full chain from the measurements; relative differences."""

TITLES = {
    "4.4": "Table 4.4 - semi-axes, mass and stiffness of the segments",
    "4.5": "Table 4.5 - stiffness of the spring elements",
    "5.4": "Table 5.4 - segment damping ratio for clearance X and piston length Y",
    "5.6": "Table 5.6 - damping coefficients and damping constants",
    "6.2": "Table 6.2 - stiffness matrix (non-zero entries)",
    "6.3": "Table 6.3 - damping matrix (non-zero entries)",
}


#: The choices of --table, --geometry and --stiffness-rule, as the model defines them
#: (``reproduction.model_tables.TABLES``, ``model.segments.GEOMETRIES``,
#: ``body.standing.STIFFNESS_RULES``; a test keeps them equal). Written out here so that
#: ``--help`` and argument errors need no NumPy or pandas.
TABLE_CHOICES = ("4.4", "4.5", "5.4", "5.6", "6.2", "6.3")
GEOMETRY_CHOICES = ("corrected", "tabulated")
STIFFNESS_RULE_CHOICES = ("series", "table_4_5")


#: The options of ``biodyn-ctrl tables``, in the order ``--help`` lists them.
OPTIONS = (
    subject_option("subject measurements (YAML/JSON); default: preset"),
    Option("--table", "a table to print, repeatable; default: all", action="append", choices=TABLE_CHOICES),
    Option("--geometry", "reading of Tables 4.3/5.1", choices=GEOMETRY_CHOICES, default="corrected"),
    Option("--stiffness-rule", "springs from S", choices=STIFFNESS_RULE_CHOICES, default="series"),
    Option("--markdown", "print Markdown tables", action="store_true", exclusive="format"),
    json_option("print JSON records", exclusive="format"),
    out_option("write to FILE instead: every row as CSV, or JSON (.json, --json) or Markdown (.md, --markdown)"),
)


def _formatted(frame):
    shown = frame.drop(columns=["table"]).copy()
    for column in ("thesis", "one step", "ours"):
        shown[column] = shown[column].map(lambda v: "" if v != v else f"{v:.5g}")
    for column in ("one step vs thesis", "ours vs thesis"):
        shown[column] = shown[column].map(lambda v: "" if v != v else f"{100 * v:+.1f} %")
    return shown


def run(options) -> int:
    """Print (or write) the tables the options ask for; returns the exit status 0."""
    from biodyn_ctrl.body.anthropometry import Subject
    from biodyn_ctrl.reproduction.model_tables import TABLES, compare_tables

    chosen = "json" if options.json else "markdown" if options.markdown else None
    fmt = chosen or "text"
    if options.out is not None:  # the suffix says the format; a flag that says another is refused
        fmt = output_format(
            "--out",
            options.out,
            OUT_FORMATS,
            chosen=chosen,
            chosen_option="--json" if options.json else "--markdown",
            default="csv",
        )
    subject = Subject.from_file(options.subject) if options.subject else None
    tables = tuple(options.table) if options.table else TABLES
    frame = compare_tables(subject, tables, geometry=options.geometry, stiffness_rule=options.stiffness_rule)
    if fmt == "csv":
        frame.to_csv(options.out, index=False)
        print(f"wrote {len(frame)} rows to {options.out}")
        return 0
    if fmt == "json":
        write_json(json_records(frame), options.out, announce=True)
        return 0
    sections = []
    for table in tables:
        part = _formatted(frame[frame["table"] == table])
        if fmt == "markdown":
            sections.append(f"### {TITLES[table]}\n\n{_markdown(part)}\n")
        else:
            sections.append(f"{TITLES[table]}\n{part.to_string(index=False)}\n")
    write_text(
        "\n".join(sections) + "\n" if fmt == "markdown" else "".join(s + "\n" for s in sections),
        options.out,
        announce=True,
    )
    return 0


def _markdown(frame) -> str:
    header = "| " + " | ".join(frame.columns) + " |"
    rule = "|" + "|".join("---" for _ in frame.columns) + "|"
    body = ["| " + " | ".join(str(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join([header, rule, *body])


COMMAND = Command("tables", "print the thesis's Tables 4.4-6.3 beside ours", EXAMPLES, OPTIONS, run)
