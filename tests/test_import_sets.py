"""Start-up imports what the work needs (issue 19): python-control and Matplotlib only where they are used.

Each check runs in a fresh interpreter and reads ``sys.modules`` after every step, so the first step that
pulls in a heavy module is named. The last steps build a state space and draw a figure: there the modules
must be present, so the check can fail.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

HEAVY = ("control", "matplotlib", "pandas", "scipy.signal", "scipy.linalg")
DATA = Path(__file__).parent / "data"

SCRIPT = textwrap.dedent(
    """
    import sys, json
    steps = json.loads(sys.argv[1])
    seen = {}
    for name, code in steps:
        try:
            exec(code, {})
        except SystemExit:
            pass
        seen[name] = [m for m in HEAVY if m in sys.modules]
    print(json.dumps(seen))
    """
).replace("HEAVY", repr(HEAVY))


def _run(steps: list[tuple[str, str]]) -> dict[str, list[str]]:
    import json

    result = subprocess.run(
        [sys.executable, "-c", SCRIPT, json.dumps(steps)], capture_output=True, text=True, check=False, timeout=120
    )
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def record(tmp_path_factory):
    """A short three-axis seat record (CSV, m/s^2) and a malformed one."""
    folder = tmp_path_factory.mktemp("records")
    t = np.arange(0.0, 20.0, 1 / 500)
    rng = np.random.default_rng(0)
    good = folder / "seat.csv"
    with good.open("w") as handle:
        handle.write("time (s),a_x (m/s^2),a_y (m/s^2),a_z (m/s^2)\n")
        np.savetxt(handle, np.column_stack([t, rng.normal(0, 0.3, (t.size, 3))]), delimiter=",", fmt="%.6g")
    bad = folder / "bad.csv"
    bad.write_text("time (s),a_z (m/s^2)\n0,1\nfoo,bar\n")
    return folder


def test_models_modes_exposure_and_file_errors_need_neither_control_nor_matplotlib(record):
    model_file = record / "model.yaml"
    png = str(record / "b.png")
    cli = "from biodyn_ctrl.cli import main; main({!r})"
    steps = [
        ("import", "import biodyn_ctrl"),
        ("standing_model", "import biodyn_ctrl as bd; bd.standing_model()"),
        ("thesis_model", "import biodyn_ctrl as bd; bd.thesis_model()"),
        ("calibrated_model", "import biodyn_ctrl as bd; bd.calibrated_model()"),
        ("LumpedModel", "import biodyn_ctrl as bd; bd.LumpedModel({'m': 1.0}, [('m', 'ground', 100.0)])"),
        (
            "model file",
            "import biodyn_ctrl as bd; from biodyn_ctrl.body.model_files import write_model; "
            f"write_model(bd.standing_model(), {str(model_file)!r}); bd.LumpedModel.from_file({str(model_file)!r})",
        ),
        ("natural_frequencies", "import biodyn_ctrl as bd; bd.natural_frequencies(bd.standing_model())"),
        ("mode shapes", "import biodyn_ctrl as bd; bd.normal_modes(bd.standing_model()).shapes"),
        ("read_signal", f"import biodyn_ctrl as bd; bd.read_signal({str(record / 'seat.csv')!r})"),
        ("evaluate", "import numpy as np, biodyn_ctrl as bd; bd.evaluate(np.sin(np.arange(5000) / 50.0), 500.0, 'Wk')"),
        (
            "evaluate_axes and daily_exposure",
            "import biodyn_ctrl as bd; s = bd.read_signal({!r}); "
            "e = bd.evaluate_axes({{a: s.column('a_' + a) for a in 'xyz'}}, s.fs); bd.daily_exposure([(e, 3600.0)])".format(
                str(record / "seat.csv")
            ),
        ),
        ("cli exposure: missing file", cli.format(["exposure", str(record / "nosuch.csv"), "--duration", "1h"])),
        ("cli exposure: malformed file", cli.format(["exposure", str(record / "bad.csv"), "--duration", "1h"])),
        ("cli exposure: a record", cli.format(["exposure", str(record / "seat.csv"), "--duration", "1h"])),
        ("cli modes: missing model file", cli.format(["modes", "--model", str(record / "nosuch.yaml")])),
        ("cli frf: a grid too large", cli.format(["frf", "--thesis", "--step", "1e-300"])),
        ("cli frf: bad subject file", cli.format(["frf", "--subject", str(DATA / "subject_unit_mapping.yaml")])),
        ("cli bode: a grid too large", cli.format(["bode", "--thesis", "--points", "100000000", "--out", png])),
        ("cli bode: missing model file", cli.format(["bode", "--model", str(record / "nosuch.yaml"), "--out", png])),
        (
            "cli export-tf: a grid too large",
            cli.format(["export-tf", "--thesis", "--points", "100000000", "--out", str(record / "t.csv")]),
        ),
        ("cli simulate: missing record", cli.format(["simulate", str(record / "nosuch.csv")])),
        ("cli simulate: malformed record", cli.format(["simulate", str(record / "bad.csv")])),
        ("cli tables: bad choice", cli.format(["tables", "--table", "9.9"])),
        ("cli population: bad count", cli.format(["population", "--n", "0"])),
        ("state space", "import biodyn_ctrl as bd; bd.standing_model().to_statespace()"),
        ("figure", "import biodyn_ctrl as bd; bd.bode(bd.thesis_model(), inputs='F_feet', outputs='a_head')"),
    ]
    seen = _run(steps)
    light = [name for name, _ in steps[:-2]]
    heavy = {name: [m for m in seen[name] if m in ("control", "matplotlib")] for name in light}
    assert heavy == {name: [] for name in light}
    assert "control" in seen["state space"]  # the check can fail: building a state space imports it
    assert "matplotlib" in seen["figure"]  # and drawing a figure imports Matplotlib


def test_a_missing_file_is_refused_on_numpy_alone(record):
    """A command given a file that does not exist says so before pandas, SciPy (linalg, signal) or python-control load."""
    cli = "from biodyn_ctrl.cli import main; main({!r})"
    steps = [
        ("exposure", cli.format(["exposure", str(record / "nosuch.csv"), "--duration", "1h"])),
        ("simulate", cli.format(["simulate", str(record / "nosuch.csv")])),
        ("modes", cli.format(["modes", "--model", str(record / "nosuch.yaml")])),
        ("fit", cli.format(["fit", str(record / "nosuch.csv"), "--parameter", "elastic_modulus=1e6:1e5:1e8"])),
        ("the record's table", f"import biodyn_ctrl as bd; bd.read_signal({str(record / 'seat.csv')!r}).data"),
    ]
    seen = _run(steps)
    assert {name: seen[name] for name in ("exposure", "simulate", "modes", "fit")} == {
        "exposure": [],
        "simulate": [],
        "modes": [],
        "fit": [],
    }
    assert "pandas" in seen["the record's table"]  # the check can fail: a Signal's DataFrame imports pandas


def test_a_csv_record_is_read_and_a_malformed_one_refused_on_numpy_alone(record):
    """Issue 19: reading a CSV record (numpy.loadtxt) and refusing a malformed one import none of the heavy modules."""
    refuse = (
        "import biodyn_ctrl as bd\n"
        "try:\n    bd.read_signal({!r})\nexcept bd.InputFileError as exc:\n    assert 'not a number' in str(exc)\n"
        "else:\n    raise AssertionError('the malformed record was read')"
    )
    cli = "from biodyn_ctrl.cli import main; main({!r})"
    steps = [
        (
            "read the seat record",
            f"import biodyn_ctrl as bd; assert bd.read_signal({str(record / 'seat.csv')!r}).n_samples == 10000",
        ),
        ("refuse the malformed record", refuse.format(str(record / "bad.csv"))),
        ("cli exposure: malformed file", cli.format(["exposure", str(record / "bad.csv"), "--duration", "1h"])),
        ("cli simulate: malformed record", cli.format(["simulate", str(record / "bad.csv")])),
        (
            "a column of the record",
            f"import biodyn_ctrl as bd; bd.read_signal({str(record / 'seat.csv')!r}).column('a_z')",
        ),
        (
            "evaluate the record",
            "import biodyn_ctrl as bd; s = bd.read_signal({!r}); bd.evaluate(s.column('a_z'), s.fs, 'Wk')".format(
                str(record / "seat.csv")
            ),
        ),
    ]
    seen = _run(steps)
    light = [name for name, _ in steps[:-1]]
    assert {name: seen[name] for name in light} == {name: [] for name in light}
    assert "scipy.signal" in seen["evaluate the record"]  # the check can fail: the weighting filters import it
