"""Options judged together: a contradiction is refused (one line, exit 2), an unused option warned about.

And every error names the option (or the file) the user typed, never the library's argument.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from biodyn_ctrl.cli import main


def _run(argv, capsys, tmp_path):
    status = main([arg.replace("{tmp}", str(tmp_path)) for arg in argv])
    captured = capsys.readouterr()
    return status, captured.out, captured.err.strip().splitlines()


# ------------------------------------------------------------------ contradictions: refused before any work
@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["export-tf", "--thesis", "--format", "json", "--out", "{tmp}/x.mat"],
            "--out = '{tmp}/x.mat': the suffix .mat says a mat file, but --format json asks for json",
        ),
        (["export-tf", "--thesis", "--format", "mat", "--out", "{tmp}/x.csv"], "but --format mat asks for mat"),
        (
            ["export-tf", "--thesis", "--out", "{tmp}/x.png"],
            "a .png file is not written here; use a file ending in one of",
        ),
        (
            ["frf", "--thesis", "--json", "--out", "{tmp}/x.csv"],
            "the suffix .csv says a csv file, but --json asks for json",
        ),
        (["frf", "--thesis", "--out", "{tmp}/x.parquet"], "a .parquet file is not written here"),
        (
            ["frf", "--thesis", "--quantity", "transmissibility", "--excitation", "force"],
            "--excitation = 'force': --quantity transmissibility is a response to platform motion",
        ),
        (
            ["modes", "--thesis", "--out", "{tmp}/x.csv"],
            "a .csv file is not written here; use a file ending in one of ['.json', '.txt']",
        ),
        (
            ["modes", "--thesis", "--json", "--out", "{tmp}/x.txt"],
            "the suffix .txt says a text file, but --json asks for json",
        ),
        (["tables", "--json", "--out", "{tmp}/x.csv"], "the suffix .csv says a csv file, but --json asks for json"),
        (["tables", "--markdown", "--out", "{tmp}/x.json"], "but --markdown asks for markdown"),
        (["tables", "--out", "{tmp}/x.mat"], "a .mat file is not written here"),
        (
            ["bode", "--thesis", "--excitation", "force", "--input", "a_base", "--out", "{tmp}/b.png"],
            "--input = 'a_base': is the platform acceleration of --excitation base; give --excitation base",
        ),
        (
            ["frf", "--thesis", "--excitation", "base", "--input", "F_feet"],
            "--input = 'F_feet': is a force, but --excitation base drives the body by the platform acceleration",
        ),
        (
            ["export-tf", "--thesis", "--excitation", "force", "--input", "a_base", "--out", "{tmp}/x.json"],
            "--input = 'a_base': is the platform",
        ),
    ],
)
def test_contradictory_options_are_refused_with_one_line(argv, message, capsys, tmp_path):
    status, out, err = _run(argv, capsys, tmp_path)
    assert status == 2 and len(err) == 1, err
    assert err[0].startswith(f"biodyn-ctrl {argv[0]}: error: ") and message.replace("{tmp}", str(tmp_path)) in err[0]
    assert out == "" and list(tmp_path.iterdir()) == []  # nothing written


# ------------------------------------------------------------------ the suffix says the format
def test_export_tf_takes_the_format_from_the_suffix_and_a_matching_format_option(capsys, tmp_path):
    for argv in (["--out", "{tmp}/a.json"], ["--format", "json", "--out", "{tmp}/b.json"]):
        status, _, _ = _run(["export-tf", "--thesis", *argv], capsys, tmp_path)
        assert status == 0
    for name in ("a.json", "b.json"):
        assert json.loads((tmp_path / name).read_text())["format"] == "biodyn_ctrl transfer functions"
    status, _, _ = _run(
        ["export-tf", "--thesis", "--format", "csv", "--out", "{tmp}/c.txt", "--points", "20"], capsys, tmp_path
    )
    assert status == 0 and (tmp_path / "c.txt").read_text().startswith("frequency (Hz),")  # .txt names no format


def test_frf_modes_and_tables_write_json_for_a_json_file(capsys, tmp_path):
    for argv in (
        ["frf", "--thesis", "--fmax", "4", "--out", "{tmp}/frf.json"],
        ["modes", "--thesis", "--out", "{tmp}/modes.json"],
        ["tables", "--table", "4.5", "--out", "{tmp}/tables.json"],
    ):
        status, _, err = _run(argv, capsys, tmp_path)
        assert status == 0 and err == []
    assert json.loads((tmp_path / "frf.json").read_text())["frequency (Hz)"] == [0.0, 2.0, 4.0]
    assert json.loads((tmp_path / "modes.json").read_text())["model"] == "thesis"
    assert {row["table"] for row in json.loads((tmp_path / "tables.json").read_text())} == {"4.5"}
    status, _, _ = _run(["tables", "--table", "4.5", "--out", "{tmp}/tables.md"], capsys, tmp_path)
    assert status == 0 and (tmp_path / "tables.md").read_text().startswith("### Table 4.5")


# ------------------------------------------------------------------ options without effect: warned, once
def test_export_tf_warns_once_about_grid_options_a_json_export_ignores(capsys, tmp_path):
    status, out, err = _run(
        ["export-tf", "--thesis", "--out", "{tmp}/tf.json", "--fmin", "1", "--points", "20"], capsys, tmp_path
    )
    warnings = [line for line in err if "--fmin" in line]
    assert status == 0 and "wrote" in out
    assert warnings == [
        "biodyn-ctrl export-tf: warning: --fmin, --points do not apply to a json export (the exact "
        "state space and transfer functions; only a CSV export holds a frequency grid); ignored"
    ]


def test_export_tf_without_grid_options_says_nothing_about_them(capsys, tmp_path):
    status, _, err = _run(["export-tf", "--thesis", "--out", "{tmp}/tf.mat"], capsys, tmp_path)
    assert status == 0 and not any("do not apply" in line for line in err)


def test_export_tf_csv_uses_the_grid_options(capsys, tmp_path):
    status, _, err = _run(
        ["export-tf", "--thesis", "--out", "{tmp}/tf.csv", "--fmin", "2", "--fmax", "30"], capsys, tmp_path
    )
    frame = pd.read_csv(tmp_path / "tf.csv")
    assert status == 0 and not any("do not apply" in line for line in err)
    assert frame["frequency (Hz)"].iloc[0] == pytest.approx(2.0) and frame["frequency (Hz)"].iloc[-1] == pytest.approx(
        30.0
    )


def test_frf_warns_that_part_is_unused_for_files(capsys, tmp_path):
    status, out, err = _run(
        ["frf", "--thesis", "--input", "F_feet", "--fmax", "4", "--part", "phase", "--out", "{tmp}/f.csv"],
        capsys,
        tmp_path,
    )
    assert status == 0 and err == [
        "biodyn-ctrl frf: warning: --part does not apply to JSON or CSV output, which holds "
        "amplitude, phase, real and imag; ignored"
    ]
    assert "x_head phase (deg)" in pd.read_csv(tmp_path / "f.csv").columns


def test_fit_warns_that_a_fixed_damping_ratio_is_unused_when_it_is_fitted(capsys, tmp_path):
    data = tmp_path / "m.csv"
    data.write_text("frequency (Hz),apparent mass (kg)\n1,60\n2,62\n")  # too few points: refused after the warning
    status, _, err = _run(
        [
            "fit",
            str(data),
            "--damping",
            "modal",
            "--damping-ratio",
            "0.2",
            "--parameter",
            "damping_ratio=0.3:0.1:0.9",
            "--parameter",
            "clearance=0.03:0.01:0.1",
        ],
        capsys,
        tmp_path,
    )
    assert status == 2 and len(err) == 2
    assert err[0].startswith("biodyn-ctrl fit: warning: --damping-ratio does not apply with --parameter damping_ratio")
    assert err[1].startswith(f"biodyn-ctrl fit: error: {data}: rows = '2 points': fewer points than needed")


def test_population_warns_that_spread_and_cv_do_not_apply_to_measured_subjects(capsys, tmp_path):
    subjects = tmp_path / "s.csv"
    subjects.write_text("standing_height (m),body_mass (kg)\n1.75,70\n")  # incomplete: refused after the warning
    status, _, err = _run(
        ["population", "--subjects", str(subjects), "--spread", "2", "--cv", "body_mass=0.1", "--no-progress"],
        capsys,
        tmp_path,
    )
    assert status == 2 and err[0] == (
        "biodyn-ctrl population: warning: --spread, --cv do not apply to measured "
        "--subjects (they spread the drawn subjects' measurements); ignored"
    )


# ------------------------------------------------------------------ errors name the option typed
@pytest.mark.parametrize(
    "argv, start",
    [
        (["frf", "--thesis", "--fmin", "5", "--fmax", "1"], "--fmax = 1.0: must not be below --fmin = 5.0 Hz"),
        (["frf", "--thesis", "--fmin", "-1"], "--fmin = -1.0"),
        (["frf", "--thesis", "--output", "a_haed"], "--output = 'a_haed': unknown signal; did you mean 'a_head'?"),
        (
            ["frf", "--thesis", "--quantity", "transmissibility", "--to", "haed"],
            "--to = 'haed': unknown segment; did you mean 'head'?",
        ),
        (["frf", "--thesis", "--plot", "{tmp}/x.jpg"], "--plot = '{tmp}/x.jpg': figure files must end in one of"),
        (["frf", "--thesis", "--method", "matrix-inverse", "--excitation", "base"], "--method = 'matrix-inverse'"),
        (["bode", "--thesis", "--out", "{tmp}/x.json"], "--out = '{tmp}/x.json': figure files must end in one of"),
        (
            ["bode", "--thesis", "--excitation", "base", "--input", "F_feet", "--out", "{tmp}/b.png"],
            "--input = 'F_feet'",
        ),
        (["modes", "--thesis", "--plot", "{tmp}/m.png", "--modes", "0"], "--modes = 0: ask for 1 to "),
        (
            ["modes", "--damping", "rayleigh", "--damping-ratio", "0.1"],
            "--at-hz = None: Rayleigh damping needs two frequencies",
        ),
        (
            ["report", "--out", "{tmp}/r", "--fmax", "-1", "--quiet"],
            "--fmax = -1.0: must be a finite, non-negative frequency in Hz",
        ),
        (["population", "--n", "5", "--chunk-size", "0", "--no-progress"], "--chunk-size = 0"),
        (["population", "--n", "5", "--cv", "body_mass=-1", "--no-progress"], "--cv body_mass = -1.0"),
        (
            ["population", "--n", "5", "--clearance-range", "0.05", "0.03", "--no-progress"],
            "--clearance-range = (0.05, 0.03)",
        ),
        (["population", "--n", "5", "--elastic-modulus-cv", "-1", "--no-progress"], "--elastic-modulus-cv = -1.0"),
        (["population", "--n", "5", "--band", "5", "1", "--no-progress"], "--band = (5.0, 1.0)"),
        (["fit", "{tmp}/none.csv", "--parameter", "clearance=0.03:0.01:0.1"], "{tmp}/none.csv: "),
    ],
)
def test_errors_name_the_option_the_user_typed(argv, start, capsys, tmp_path):
    status, out, err = _run(argv, capsys, tmp_path)
    assert status == 2 and len(err) == 1 and out == "", err
    assert err[0].startswith(f"biodyn-ctrl {argv[0]}: error: {start.replace('{tmp}', str(tmp_path))}"), err[0]


def test_simulate_errors_name_its_options(capsys, tmp_path):
    record = tmp_path / "p.csv"
    t = np.arange(0.0, 0.5, 1 / 2000)
    pd.DataFrame({"time (s)": t, "a_base (m/s^2)": np.sin(2 * np.pi * 5 * t)}).to_csv(record, index=False)
    for argv, start in (
        (["--column", "a_bsae"], "--column = 'a_bsae': not in"),
        (["--output", "a_haed"], "--output = 'a_haed'"),
        (["--input", "F_feet"], "--column = 'a_base': is in m/s^2, but input F_feet is in N"),  # a force: force
        (["--excitation", "base", "--input", "F_feet"], "--input = 'F_feet'"),
        (["--out", "x.txt"], "--out = 'x.txt'"),
    ):
        status, _, err = _run(["simulate", str(record), "--thesis", *argv], capsys, tmp_path)
        assert status == 2 and len(err) == 1 and err[0].startswith(f"biodyn-ctrl simulate: error: {start}"), err


# ------------------------------------------------------------------ the default grid fits any range
@pytest.mark.parametrize(
    "fmin, fmax, step", [("1", "10", 1.0), ("0.5", "20", 0.5), ("0", "39", 1.0), ("3", "7.7", 0.1)]
)
def test_frf_default_grid_fits_any_range(fmin, fmax, step, capsys, tmp_path):
    status, _, err = _run(
        ["frf", "--thesis", "--fmin", fmin, "--fmax", fmax, "--input", "F_feet", "--output", "x_head"]
        + ["--out", "{tmp}/f.csv"],
        capsys,
        tmp_path,
    )
    freqs = pd.read_csv(tmp_path / "f.csv")["frequency (Hz)"].to_numpy()
    assert status == 0 and err == []
    assert freqs[0] == float(fmin) and freqs[-1] == pytest.approx(float(fmax))
    np.testing.assert_allclose(np.diff(freqs), step, rtol=1e-9)
