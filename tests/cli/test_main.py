"""``python -m biodyn_ctrl`` is the command line."""

import subprocess
import sys


def test_python_m_runs_the_cli():
    done = subprocess.run(
        [sys.executable, "-m", "biodyn_ctrl", "--version"], capture_output=True, text=True, check=False
    )
    assert done.returncode == 0 and done.stdout.startswith("biodyn-ctrl ")
    bad = subprocess.run(
        [sys.executable, "-m", "biodyn_ctrl", "modes", "--subject", "missing.yaml"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "missing.yaml" in bad.stderr


HEAVY = ("numpy", "pandas", "scipy", "control", "matplotlib", "yaml", "pyarrow", "tqdm")

_PROBE = """
import sys
from biodyn_ctrl.cli import main
try:
    status = main(sys.argv[1:])
except SystemExit as exit:
    status = exit.code
print("LOADED", sorted(m for m in {heavy!r} if m in sys.modules), status)
"""


def _loaded(*argv):
    done = subprocess.run(
        [sys.executable, "-c", _PROBE.format(heavy=HEAVY), *argv], capture_output=True, text=True, check=False
    )
    line = [text for text in done.stdout.splitlines() if text.startswith("LOADED")][-1]
    return line


def test_help_and_argument_errors_import_no_heavy_library():
    """Issue 12 goal 5: help and usage errors are argparse alone (the timing lives in benchmarks/)."""
    assert _loaded("--help") == "LOADED [] 0"
    assert _loaded("simulate", "--help") == "LOADED [] 0"
    assert _loaded("frf", "--step", "abc") == "LOADED [] 2"
    assert _loaded("tables", "--table", "9.9") == "LOADED [] 2"
    assert _loaded("simulate", "x.csv", "--block-size", "0") == "LOADED [] 2"


def test_tables_choices_are_the_models():
    from biodyn_ctrl.body.damping_options import DAMPING_KINDS
    from biodyn_ctrl.body.segments import GEOMETRIES
    from biodyn_ctrl.body.standing import STIFFNESS_RULES
    from biodyn_ctrl.cli import options, tables
    from biodyn_ctrl.reproduction.model_tables import TABLES

    assert (tables.TABLE_CHOICES, tables.GEOMETRY_CHOICES, tables.STIFFNESS_RULE_CHOICES) == (
        tuple(TABLES),
        tuple(GEOMETRIES),
        tuple(STIFFNESS_RULES),
    )
    assert options.DAMPING_CHOICES == tuple(DAMPING_KINDS)


def test_no_command_is_a_usage_error():
    """Like argparse for a missing argument: the usage and one error line on stderr, status 2."""
    done = subprocess.run([sys.executable, "-m", "biodyn_ctrl"], capture_output=True, text=True, check=False)
    assert done.returncode == 2 and done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert lines[0].startswith("usage: biodyn-ctrl") and lines[-1].startswith(
        "biodyn-ctrl: error: a command is required"
    )
    assert sum(line.startswith("biodyn-ctrl: error") for line in lines) == 1


def test_cli_band_is_the_library_band():
    """Written out in the CLI so that --help imports no NumPy; the same numbers as the library's."""
    from biodyn_ctrl.cli.bode import BAND_HZ
    from biodyn_ctrl.validation import WHOLE_BODY_BAND_HZ

    assert BAND_HZ == WHOLE_BODY_BAND_HZ
