"""Tests of biodyn_ctrl.reproduction.report: the complete Chapter 7 report (files, links, tables, statics, damping)."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from biodyn_ctrl.body.standing import standing_model, thesis_model
from biodyn_ctrl.dynamics.modes.modal import damped_modes
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.reproduction.report import REPORT_STEPS, build_report, markdown_table
from biodyn_ctrl.reproduction.response_tables import SEGMENT_COLUMNS

TABLES = (
    [f"table_7_1_{m}" for m in ("computed", "published")]
    + [f"table_7_{n}_{case}_{m}" for n, case in ((2, "feet"), (3, "hands")) for m in ("computed", "published")]
    + [f"table_7_4_damping_{m}" for m in ("computed", "published")]
    + [f"table_7_5_whole_body_{m}" for m in ("computed", "published")]
    + ["table_7_5_consistency"]
    + [f"comfort_action_level_{m}" for m in ("computed", "published")]
    + ["measured_comparison", "calibrated_comparison"]
)
FIGURES = [f"figures/fig_7_{i:02d}_{kind}.png" for i, (_, _, kind, _) in enumerate(SEGMENT_COLUMNS, start=1)] + [
    "figures/fig_7_11_half_power.png",
    "figures/fig_7_12_whole_body.png",
    "figures/comfort_chart.png",
    "figures/bode_a_head_computed.png",
    "figures/bode_a_head_published.png",
    "figures/measured_comparison.png",
    "figures/calibrated_comparison.png",
]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    lines = []
    files = build_report(out, progress=lines.append)
    return out, files, lines


def _csv(out, name):
    return pd.read_csv(out / f"{name}.csv", index_col=0)


@pytest.mark.slow
def test_report_holds_every_table_and_figure(report):
    out, files, lines = report
    expected = {f"{t}.{ext}" for t in TABLES for ext in ("csv", "md")} | set(FIGURES) | {"index.md", "summary.json"}
    assert set(files) == expected
    for name in expected:
        assert (out / name).is_file() and (out / name).stat().st_size > 100, name
    assert (out / FIGURES[0]).read_bytes()[:4] == b"\x89PNG"
    assert lines == [f"[{i}/{len(REPORT_STEPS)}] {step}..." for i, step in enumerate(REPORT_STEPS, start=1)]


@pytest.mark.slow
def test_index_links_resolve(report):
    out, files, _ = report
    text = (out / "index.md").read_text(encoding="utf-8")
    targets = re.findall(r"\]\(([^)]+)\)", text)
    assert len(targets) > 40
    for target in targets:
        assert not target.startswith(("http:", "https:", "/")), target
        assert (out / target).is_file(), target
    linked = set(targets)
    assert set(FIGURES) <= linked and {f"{t}.csv" for t in TABLES} <= linked
    for title in ("Table 7.1", "Table 7.2", "Table 7.3", "Table 7.4", "Table 7.5", "Fig. 7.12", "BS 6841"):
        assert title in text
    assert text.count("**Why they differ.**") == 6 and "docs/reproduction.md" in text


def _prose(text: str) -> list[str]:
    """The paragraphs and list items of a Markdown page (tables, headings and images left out)."""
    units = []
    for block in re.split(r"\n\s*\n", text):
        lines = block.strip("\n").splitlines()
        if not lines or lines[0].startswith(("|", "#", "![", "```")):
            continue
        item: list[str] = []
        for line in lines:
            if re.match(r"(\* |\d+\. )", line) and item:
                units.append(" ".join(item))
                item = []
            item.append(line)
        units.append(" ".join(item))
    return units


@pytest.mark.slow
def test_index_opens_with_key_findings_and_reads_in_short_paragraphs(report):
    out, _, _ = report
    text = (out / "index.md").read_text(encoding="utf-8")
    sections = re.findall(r"^## (.+)$", text, flags=re.M)
    assert sections[2] == "Thesis Chapter 7: key findings"  # after which body for what and the calibrated bodies
    findings = re.search(r"## Thesis Chapter 7: key findings\n\n(.*?)\n\n##", text, flags=re.S).group(1).splitlines()
    assert len(findings) == 5 and [line[:3] for line in findings] == ["1. ", "2. ", "3. ", "4. ", "5. "]
    assert (
        sum("**Reproduced:**" in line for line in findings) == 2
        and sum("**Not reproduced:**" in line for line in findings) == 2
    )
    assert "Why" in findings[4] and all(len(line) < 400 for line in findings)
    assert "13.82 Hz" in findings[2] and "mm/s" in findings[0]
    assert _prose("para one\nstill one\n\n* item\n* item two\n\n| a |\n") == [
        "para one still one",
        "* item",
        "* item two",
    ]
    longest = max(_prose(text), key=len)
    assert len(longest) < 600, longest


@pytest.mark.slow
def test_comparison_with_measurements_section(report):
    """The section names what is stated and its sources, shows the figure and the table of every model."""
    out, files, _ = report
    text = (out / "index.md").read_text(encoding="utf-8")
    section = text[text.index("## How the models compare with measurements") : text.index("## All files")]
    assert "](figures/measured_comparison.png)" in section and "fitted to the band alone" in section
    for source in ("Matsumoto & Griffin 2002", "Garg & Ross 1976", "Nawayseh & Hamdan 2020"):
        assert source in section, source
    table = pd.read_csv(out / "measured_comparison.csv")
    assert table["model"].tolist() == ["standing", "thesis", "calibrated", "dri"]
    peaks = table.set_index("model")["apparent-mass peak (Hz)"]
    assert 5.0 < peaks["calibrated"] < 6.0 and peaks["standing"] == pytest.approx(2.087, abs=1e-3)


@pytest.mark.slow
def test_index_opens_with_which_model_for_what(report):
    """The first page names the calibrated bodies to design with and the thesis body as the reproduction,
    with numbers from the computed tables, and shows the calibrated bodies over their data before any thesis table."""
    out, _, _ = report
    text = (out / "index.md").read_text(encoding="utf-8")
    sections = re.findall(r"^## (.+)$", text, flags=re.M)
    assert sections[:2] == ["Which model for what", "The calibrated bodies against their data"]
    first = text[text.index("## Which model for what") : text.index("## The calibrated bodies against their data")]
    assert "`bd.calibrated_model()`" in first and '`bd.calibrated_model(posture="seated")`' in first
    assert "ISO 5982:2001" in first and "Fairley & Griffin" in first and "5–6 Hz" in first
    assert "`standing_model()`" in first and "`thesis_model()`" in first and "reproduction" in first
    calibrated = pd.read_csv(out / "calibrated_comparison.csv").set_index("curve")
    standing = calibrated.loc["normalised apparent mass", "resonance (Hz)"]
    head = calibrated.loc["seat-to-head transmissibility"]
    assert 5.0 <= standing <= 6.0 and f"peak at {standing:.3g} Hz (inside the stated 5–6 Hz" in first
    assert f"{head['resonance (Hz)']:.3g} Hz against {head['measured resonance (Hz)']:.3g} Hz" in first
    assert f"largest misfit {head['largest misfit (1)']:.3f}" in first
    measured = pd.read_csv(out / "measured_comparison.csv").set_index("model")
    thesis_peak = measured.loc["standing", "apparent-mass peak (Hz)"]
    assert f"peaks at {thesis_peak:.3g} Hz, outside the measured band" in first
    figure = text.index("](figures/calibrated_comparison.png)")
    assert figure < text.index("## Thesis Chapter 7: key findings") < text.index("## 7.1 Natural frequencies")
    assert figure < text.index("| seat-to-head transmissibility |") < text.index("Table 7.1")


@pytest.mark.slow
def test_calibrated_bodies_section(report):
    """The calibrated seated and standing bodies over their data: the figure, the table and its misfits."""
    out, _, _ = report
    text = (out / "index.md").read_text(encoding="utf-8")
    section = text[text.index("## The calibrated bodies against their data") : text.index("## Thesis Chapter 7")]
    assert "](figures/calibrated_comparison.png)" in section and "ISO 5982" in section
    assert (out / "figures" / "calibrated_comparison.png").read_bytes()[:4] == b"\x89PNG"
    table = pd.read_csv(out / "calibrated_comparison.csv").set_index("curve")
    head = table.loc["seat-to-head transmissibility"]
    assert head["largest misfit (1)"] <= 0.05 and head["r.m.s. phase misfit (deg)"] < 2.5
    assert f"largest {head['largest misfit (1)']:.3f}" in section
    assert table.loc["normalised apparent mass", "body"] == "standing"


@pytest.mark.slow
def test_tables_have_columns_with_units(report):
    out, _, _ = report
    modes = _csv(out, "table_7_1_computed")
    assert {"thesis f (Hz)", "undamped f (Hz)", "damped natural frequency (Hz)", "damping ratio"} <= set(modes)
    feet = _csv(out, "table_7_2_feet_computed")
    assert feet.index.name == "frequency (Hz)" and feet.index.tolist() == list(np.arange(0.0, 41.0, 2.0))
    for label, _, _, words in SEGMENT_COLUMNS:
        assert {f"{label} {words} (mm)", f"{label} {words} thesis (mm)", f"{label} {words} ours/thesis"} <= set(feet)
    whole = _csv(out, "table_7_5_whole_body_published")
    assert "feet: a eq. 7.2 of amplitudes (m/s^2)" in whole and "hands: omega|x| eq. 7.2 (mm/s)" in whole
    comfort = pd.read_csv(out / "comfort_action_level_published.csv")
    assert list(comfort.columns) == [
        "load case",
        "duration",
        "duration (s)",
        "exceeds action level",
        "largest eVDV / 15",
        "at (Hz)",
        "frequencies above the action level",
    ]
    assert len(comfort) == 10
    # thesis values only in thesis columns: Table 7.2 head at 2 Hz, 1.52 mm x 100
    assert feet.loc[2.0, "X1 head thesis (mm)"] == pytest.approx(0.0152)
    assert feet.loc[2.0, "X1 head (mm)"] != pytest.approx(0.0152, rel=0.5)


@pytest.mark.slow
@pytest.mark.parametrize("key, make", [("published", thesis_model), ("computed", standing_model)])
def test_zero_hz_rows_equal_statics(report, key, make):
    out, _, _ = report
    model = make()
    k15, k16 = (next(e.value for e in model.springs if e.label == k) for k in ("K15", "K16"))
    row = _csv(out, f"table_7_2_feet_{key}").loc[0.0]
    ours = row[[f"{label} {words} (mm)" for label, _, _, words in SEGMENT_COLUMNS]].to_numpy(dtype=float)
    np.testing.assert_allclose(ours, 1e3 * 200.0 / (k15 + k16), rtol=1e-9)


@pytest.mark.slow
def test_half_power_equals_modal_zeta_of_the_light_fundamental(report):
    out, _, _ = report
    table = _csv(out, "table_7_4_damping_computed")
    zeta = float(damped_modes(standing_model()).damping_ratios[0])
    for case in ("feet", "hands"):
        np.testing.assert_allclose(table[f"{case}: damping ratio"], zeta, rtol=0.05)
    published = _csv(out, "table_7_4_damping_published")
    assert np.isnan(published.loc["foot", "feet: damping ratio"])
    assert published.loc["foot", "feet: note"].startswith("not applicable")


def test_markdown_table_escapes_and_formats():
    table = pd.DataFrame(
        {"a|b": [1.23456, np.nan], "ok": [True, False], "text": ["x|y", "z"]}, index=pd.Index([1, 2], name="mode")
    )
    lines = markdown_table(table, digits=3).splitlines()
    assert lines[0] == "| mode | a\\|b | ok | text |" and lines[1] == "|---|---|---|---|"
    assert lines[2] == "| 1 | 1.23 | yes | x\\|y |" and lines[3] == "| 2 |  | no | z |"
    assert markdown_table(table, index=False).splitlines()[0] == "| a\\|b | ok | text |"


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"step_hz": -2}, "step"),
        ({"fmax_hz": 0}, "fmax"),
        ({"fmin_hz": 5, "fmax_hz": 5}, "fmax"),
        ({"figure_format": "gif"}, "format"),
        ({"progress": "yes"}, "progress"),
        ({"step_hz": 3}, "step"),
    ],
)
def test_bad_arguments_fail_before_writing(tmp_path, kwargs, field):
    with pytest.raises(BiodynError) as err:
        build_report(tmp_path / "out", **kwargs)
    assert err.value.field == field
    assert not (tmp_path / "out").exists()


def test_unwritable_directory_is_an_os_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OSError):
        build_report(blocker / "out", progress=False)


# ----------------------------------------------------------------------------- bad input (issue 9, section 3)
@pytest.mark.parametrize(
    "options, field, fragment",
    [
        ({"fmax_hz": 20000.0}, "fmax_hz", "must be under 100 Hz"),
        ({"step_hz": 1e-300}, "step", "more than the 20000 computed at once"),
        ({"curve_step_hz": 1e-9}, "curve_step_hz", "more than the 20000 computed at once"),
    ],
)
def test_grids_that_would_take_terabytes_are_refused_before_any_work(tmp_path, options, field, fragment):
    with pytest.raises(BiodynError) as info:
        build_report(tmp_path / "r", progress=False, **options)
    assert info.value.field == field and fragment in info.value.reason
    assert not (tmp_path / "r").exists()  # refused before the directory is even made
