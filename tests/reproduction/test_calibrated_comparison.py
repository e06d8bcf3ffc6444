"""The calibrated bodies against their data: the table's numbers by a second route, and the docs quoting them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from biodyn_ctrl.reproduction import calibrated_comparison as cc
from biodyn_ctrl.studies.calibration_targets import iso5982_seat_to_head


@pytest.fixture(scope="module")
def table():
    return cc.calibrated_table().set_index("curve")


def test_one_row_per_body_and_curve(table):
    assert list(cc.calibrated_table().columns) == list(cc.CALIBRATED_COLUMNS)
    assert list(table.index) == [
        "seat-to-head transmissibility",
        "normalised seat apparent mass",
        "normalised apparent mass",
    ]
    assert table["body"].tolist() == ["seated", "seated", "standing"]
    assert np.isnan(table.loc["normalised apparent mass", "largest misfit (1)"])  # no measured curve to misfit


def test_the_misfits_by_a_dense_linear_grid(table):
    """The r.m.s. and largest misfits of the modulus again on a uniform 0.5-20 Hz grid of 4000 points."""
    bodies = cc.calibrated_bodies()
    curves = cc.calibrated_curves(bodies, points=4000)
    dm = np.abs(curves["seat_to_head"]) - np.abs(curves["iso5982"])
    head = table.loc["seat-to-head transmissibility"]
    assert np.abs(dm).max() == pytest.approx(head["largest misfit (1)"], abs=5e-4)
    assert head["largest misfit (1)"] <= 0.05  # the standard's own tolerance to its table
    seat = table.loc["normalised seat apparent mass"]
    dm = np.abs(curves["seat_apparent_mass"]) - np.abs(curves["fairley_griffin"])
    assert np.abs(dm).max() == pytest.approx(seat["largest misfit (1)"], abs=5e-4)
    f = curves["freqs_hz"]
    assert f[np.argmax(np.abs(curves["iso5982"]))] == pytest.approx(head["measured resonance (Hz)"], abs=0.01)
    assert head["measured phase at 5 Hz (deg)"] == pytest.approx(np.degrees(np.angle(iso5982_seat_to_head([5.0])[0])))


def test_the_section_and_the_docs_quote_the_table(table):
    lines = cc.calibrated_lines(table.reset_index(), "figures/x.png", "[a](a)")
    text = "\n".join(lines)
    assert "![the calibrated bodies over their data](figures/x.png)" in text and "Files: [a](a)" in text
    page = (Path(__file__).resolve().parents[2] / "docs" / "measurements.md").read_text(encoding="utf-8")
    head, seat = table.loc["seat-to-head transmissibility"], table.loc["normalised seat apparent mass"]
    standing = table.loc["normalised apparent mass"]
    quoted = [
        f"{head['resonance (Hz)']:.3f} Hz / {head['measured resonance (Hz)']:.3f} Hz",
        f"{seat['resonance (Hz)']:.3f} Hz / {seat['measured resonance (Hz)']:.3f} Hz",
        f"{standing['resonance (Hz)']:.3f} Hz / 5–6 Hz",
        f"{head['peak (1)']:.3f} / {head['measured peak (1)']:.3f}",
        f"{seat['peak (1)']:.3f} / {seat['measured peak (1)']:.3f}",
        f"{head['phase at 5 Hz (deg)']:.1f}° / {head['measured phase at 5 Hz (deg)']:.1f}°".replace("-", "−"),
        f"{seat['phase at 5 Hz (deg)']:.1f}° / {seat['measured phase at 5 Hz (deg)']:.1f}°".replace("-", "−"),
        f"{head['r.m.s. misfit (1)']:.3f} / {head['largest misfit (1)']:.3f}",
        f"{seat['r.m.s. misfit (1)']:.3f} / {seat['largest misfit (1)']:.3f}",
        f"{head['r.m.s. phase misfit (deg)']:.1f}° / {head['largest phase misfit (deg)']:.1f}°",
        f"{seat['r.m.s. phase misfit (deg)']:.1f}° / {seat['largest phase misfit (deg)']:.1f}°",
    ]
    missing = [q for q in quoted if q not in page]
    assert not missing, missing
