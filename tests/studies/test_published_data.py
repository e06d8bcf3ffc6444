"""Tests of biodyn_ctrl.studies.published_data: the measured data sets, their files and their listing."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError, InputFileError
from biodyn_ctrl.studies import published_data
from biodyn_ctrl.studies.published_data import (
    MEASURED_COLUMNS,
    MEASURED_DIR,
    curve_header,
    measured_data,
    measured_path,
    measured_summary,
    read_summary,
)

DIRECTORY = Path(bd.__file__).parent / MEASURED_DIR
SUMMARIES = sorted(DIRECTORY.glob("*.yaml"))
CURVES = sorted(DIRECTORY.glob("*.csv"))


@pytest.mark.parametrize("path", SUMMARIES, ids=[p.stem for p in SUMMARIES])
def test_summary_files_parse_and_validate(path):
    data = read_summary(path)
    assert data["name"] == path.stem and data["kind"] in ("summary", "transfer_function")
    assert all(address.startswith(("https://", "http://", "the thesis")) for address in data["read_at"])
    for entry in data["summary"]:
        assert math.isfinite(entry["value"]) and entry["stated"]


def test_listing_is_complete():
    table = measured_data()
    assert list(table.columns) == list(MEASURED_COLUMNS)
    assert set(table["name"]) == {p.stem for p in SUMMARIES + CURVES}
    for row in table.itertuples(index=False):
        assert row.source and row.subjects and row.excitation and row.posture and row[-1]  # read at
    for path in CURVES:  # every curve shipped reads as bd.read_measured will read it
        header = curve_header(path)
        curve = pd.read_csv(path, comment="#")
        assert list(curve.columns) == header["columns"] and (curve["frequency (Hz)"].diff().dropna() > 0).all()
    standing = table.set_index("name").loc["garg_ross_1976_standing"]
    assert standing["posture"] == "standing" and standing["kind"] == "summary" and "12" in standing["subjects"]


def test_summaries_state_the_numbers_read():
    garg = measured_summary("garg_ross_1976_standing")
    assert garg["value"].tolist() == [2.0, 6.0, 20.0] and set(garg["unit"]) == {"Hz"}
    fairley = measured_summary("fairley_griffin_1989_seated").set_index("unit")["value"]
    # the source's two statements of one number agree: 31.4 rad/s "i.e." 5 Hz (to the 3 digits stated)
    assert fairley["rad/s"] / (2 * math.pi) == pytest.approx(fairley["Hz"], rel=1e-3)
    assert fairley["1"] == 0.475


@pytest.mark.parametrize("path", SUMMARIES, ids=[p.stem for p in SUMMARIES])
def test_every_summary_number_is_in_the_words_of_its_source(path):
    """A typo in a value cannot pass: each value, as written, is a whole number in its quoted words."""
    for entry in read_summary(path)["summary"]:
        text = f"{entry['value']:g}"
        zeros = "0*" if "." in text else ""  # 1.5 is written 1.50 where the source does
        assert re.search(rf"(?<![\d.]){re.escape(text)}{zeros}(?![\d])", entry["stated"]), (path.name, entry["value"])


def test_standing_frequency_bands_read_in_abstracts():
    """Matsumoto & Griffin (2002): apparent mass of standing (and seated) people peaks at 5-6 Hz;
    Nawayseh & Hamdan (2020): absorbed power of 12 standing people peaks at 20-24 Hz."""
    table = measured_data().set_index("name")
    bands = {}
    for name, unit in (("matsumoto_griffin_2002_standing", "kg"), ("nawayseh_hamdan_2020_standing", "W")):
        row = table.loc[name]
        assert row["kind"] == "summary" and row["posture"].startswith("standing") and row["unit"].startswith(unit)
        summary = measured_summary(name)
        assert set(summary["unit"]) == {"Hz"} and summary["quantity"].str.startswith(("lower end", "upper end")).all()
        bands[name] = tuple(summary["value"])
    assert bands == {"matsumoto_griffin_2002_standing": (5.0, 6.0), "nawayseh_hamdan_2020_standing": (20.0, 24.0)}
    assert "12" in table.loc["nawayseh_hamdan_2020_standing", "subjects"]
    assert "not stated" in table.loc["matsumoto_griffin_2002_standing", "subjects"]


def test_where_the_thesis_models_put_the_apparent_mass_peak_against_the_measured_band():
    """What docs/models.md states: the model computed from Table 4.1 peaks at 2.09 Hz, below the
    5-6 Hz measured on standing people; the thesis's published matrices peak inside the band."""
    low, high = measured_summary("matsumoto_griffin_2002_standing")["value"]
    freqs = np.linspace(0.5, 20.0, 3901)  # 0.005 Hz steps
    peaks = {}
    for name in ("standing", "thesis"):
        magnitude = np.abs(bd.apparent_mass(bd.published_model(name), freqs).response).ravel()
        peaks[name] = freqs[np.argmax(magnitude)]
    assert peaks["standing"] == pytest.approx(2.09, abs=0.01) and peaks["standing"] < low
    assert low < peaks["thesis"] < high


def test_bad_names_are_refused():
    with pytest.raises(BiodynError, match="garg_ross_1976_standing"):
        measured_summary("matsumoto_griffin_1998")
    with pytest.raises(BiodynError):
        measured_path(7)
    assert measured_path("fairley_griffin_1989_seated").is_file()


def test_top_level_names():
    assert bd.measured_data is measured_data and bd.measured_summary is measured_summary


# ---------------------------------------------------------------------------- broken files
GOOD = yaml.safe_load((DIRECTORY / "garg_ross_1976_standing.yaml").read_text(encoding="utf-8"))


def _write(tmp_path, data, name="garg_ross_1976_standing") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    "change, field",
    [
        ({"biodyn_ctrl_measured": 2}, "biodyn_ctrl_measured"),
        ({"colour": "red"}, "key"),
        ({"source": ""}, "source"),
        ({"subjects": 12}, "subjects"),
        ({"kind": "curve"}, "kind"),
        ({"name": "other"}, "name"),
        ({"read_at": []}, "read_at"),
        ({"summary": []}, "summary"),
        ({"summary": [{"quantity": "f", "value": "2", "unit": "Hz", "stated": "s"}]}, "summary[0].value"),
        ({"summary": [{"quantity": "f", "value": 2, "unit": "Hz"}]}, "summary[0]"),
        ({"summary": [{"quantity": "f", "value": True, "unit": "Hz", "stated": "s"}]}, "summary[0].value"),
        ({"notes": ["a list"]}, "notes"),
    ],
)
def test_broken_summary_files_are_refused_naming_the_file(tmp_path, change, field):
    path = _write(tmp_path, {**GOOD, **change})
    with pytest.raises(InputFileError) as info:
        read_summary(path)
    assert info.value.field == field and path.name in str(info.value)


def test_missing_key_is_refused(tmp_path):
    data = dict(GOOD)
    del data["excitation"]
    with pytest.raises(InputFileError, match="excitation"):
        read_summary(_write(tmp_path, data))


@pytest.mark.parametrize(
    "text, field",
    [
        ("# source: s\n# read at: https://x\nfreq,apparent mass (kg)\n1,2\n", "columns"),
        ("# source: s\n# read at: https://x\nfrequency (Hz),apparent mass\n1,2\n", "columns"),
        ("# read at: https://x\nfrequency (Hz),apparent mass (kg)\n1,2\n", "source"),
        ("# source: s\nfrequency (Hz),apparent mass (kg)\n1,2\n", "read at"),
        ("# source: s\n# read at: https://x\n", "columns"),
    ],
)
def test_broken_curve_headers_are_refused(tmp_path, text, field):
    path = tmp_path / "curve.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputFileError) as info:
        curve_header(path)
    assert info.value.field == field


def test_catalogue_lists_curves_and_summaries(tmp_path):
    """A directory holding a curve and a summary: both listed, sorted, curves marked as such."""
    _write(tmp_path, GOOD)
    (tmp_path / "a_curve.csv").write_text(
        "# source: a paper\n# subjects: 3\n# excitation: random\n# posture: standing\n# read at: https://x\n"
        "frequency (Hz),normalised apparent mass (1),phase (deg)\n1,1.0,0\n2,1.1,-5\n4,1.5,-30\n",
        encoding="utf-8",
    )
    entries = published_data._read_catalogue(tmp_path)
    assert [e["name"] for e in entries] == ["a_curve", "garg_ross_1976_standing"]
    curve = entries[0]
    assert (curve["kind"], curve["quantity"], curve["unit"], curve["subjects"]) == (
        "curve",
        "normalised apparent mass",
        "1",
        "3",
    )


def test_two_sets_with_one_name_are_refused(tmp_path):
    _write(tmp_path, GOOD)
    (tmp_path / "garg_ross_1976_standing.csv").write_text(
        "# source: s\n# read at: https://x\nfrequency (Hz),apparent mass (kg)\n1,2\n", encoding="utf-8"
    )
    with pytest.raises(BiodynError, match="share a name"):
        published_data._read_catalogue(tmp_path)


# ---------------------------------------------------------------------------- transfer functions
def test_iso5982_transfer_function_reproduces_its_table_3():
    """The transcribed Annex C coefficients give 1.45 at 4 Hz and 1.47 at 5 Hz within the stated 0.05,
    start at 1 (a transmissibility), and are refused outside 0.5-20 Hz, where the standard defines them."""
    from biodyn_ctrl.studies.published_data import measured_transfer_function

    h = measured_transfer_function("iso5982_2001_seat_to_head")
    stated = measured_summary("iso5982_2001_seat_to_head").set_index("quantity")["value"]
    tolerance = stated[[q for q in stated.index if q.startswith("largest deviation")][0]]
    at = {f: stated[[q for q in stated.index if f"at {f} Hz" in q][0]] for f in (4, 5)}
    assert tolerance == 0.05 and at == {4: 1.45, 5: 1.47}
    modulus = np.abs(h([4.0, 5.0]))
    assert abs(modulus[0] - at[4]) <= tolerance and abs(modulus[1] - at[5]) <= tolerance
    assert modulus == pytest.approx([1.4719, 1.4652], abs=1e-4)  # by hand from the factors, s = j f in Hz
    assert abs(h([0.5])[0]) == pytest.approx(1.0, abs=0.005)
    # a lag that grows through the resonance (4.48 Hz): about -17 deg at 4 Hz, -35 at 5 Hz
    assert np.degrees(np.angle(h([4.0, 5.0]))) == pytest.approx([-17.29, -34.62], abs=0.01)
    with pytest.raises(BiodynError, match="0.5-20 Hz"):
        h([0.2])
    with pytest.raises(BiodynError, match="not a transfer function"):
        measured_transfer_function("garg_ross_1976_standing")


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d["transfer_function"].update(variable="s = j omega"), "transfer_function.variable"),
        (lambda d: d["transfer_function"].update(numerator=[[1.0, 2.0, 3.0]]), "transfer_function.numerator"),
        (lambda d: d["transfer_function"].update(gain="big"), "transfer_function.gain"),
        (lambda d: d["transfer_function"].update(frequency_range_hz=[20.0, 0.5]), "transfer_function.frequency_range"),
        (lambda d: d.pop("transfer_function"), "transfer_function"),
        (lambda d: d.update(kind="curve"), "kind"),
    ],
)
def test_a_broken_transfer_function_file_names_its_field(tmp_path, change, field):
    data = yaml.safe_load((DIRECTORY / "iso5982_2001_seat_to_head.yaml").read_text(encoding="utf-8"))
    change(data)
    path = tmp_path / "iso5982_2001_seat_to_head.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(InputFileError, match=field):
        read_summary(path)
