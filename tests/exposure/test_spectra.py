"""A stated floor spectrum as a sampled record: bd.record_from_psd (issue 21 item 4)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal

import biodyn_ctrl as bd
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure.spectra import record_from_psd

#: A table: a ramp up to a plateau at 4-8 Hz, falling to zero at 40 Hz ((m/s^2)^2/Hz over Hz).
TABLE = ([1.0, 4.0, 8.0, 40.0], [0.01, 0.05, 0.05, 0.0])


def _table_mean_square():
    """The table's integral by hand: trapezoids of a linear PSD, (m/s^2)^2."""
    f, s = TABLE
    return sum((f[i + 1] - f[i]) * (s[i] + s[i + 1]) / 2 for i in range(len(f) - 1))


@pytest.mark.parametrize(
    "psd, mean_square, band",
    [
        (bd.flat_psd(1.0, (0.5, 80.0)), 1.0, (0.5, 80.0)),
        (TABLE, _table_mean_square(), (1.0, 40.0)),
    ],
)
def test_rms_and_welch_psd_are_the_stated_spectrum(psd, mean_square, band):
    fs, duration = 400.0, 200.0
    record = record_from_psd(psd, fs, duration, seed=3)
    x = record.column("a_base")
    assert record.fs == fs and x.size == 80_000 and record.units == {"a_base": "m/s^2"}
    # the mean square is the spectrum's integral: 0.9 % for the table's midpoint rule on 0.005 Hz lines at most
    assert np.mean(x**2) == pytest.approx(mean_square, rel=1e-3)
    assert abs(x.mean()) < 1e-12
    f, welch = scipy.signal.welch(x, fs, nperseg=2000)  # 0.2 Hz bins, 79 averages of a 50 % overlap
    inside = (f > band[0] + 1.0) & (f < band[1] - 1.0)
    stated = np.interp(f[inside], *psd)
    # averaged over about 80 segments, each Welch bin scatters by about 1/sqrt(80) = 11 %: within 40 % each,
    # within 3 % on average
    assert np.all(np.abs(welch[inside] / stated - 1) < 0.4)
    assert np.mean(welch[inside] / stated) == pytest.approx(1.0, abs=0.03)
    outside = f > band[1] + 2.0
    assert np.all(welch[outside] < 1e-6 * stated.max())  # nothing above the band (window leakage only)


def test_the_seed_repeats_the_record_and_another_seed_changes_it():
    psd = bd.flat_psd(0.5, (1.0, 20.0))
    first = record_from_psd(psd, 100.0, 10.0, seed=7).column("a_base")
    np.testing.assert_array_equal(first, record_from_psd(psd, 100.0, 10.0, seed=7).column("a_base"))
    other = record_from_psd(psd, 100.0, 10.0, seed=8).column("a_base")
    assert np.corrcoef(first, other)[0, 1] < 0.5
    assert np.sqrt(np.mean(other**2)) == pytest.approx(0.5, rel=1e-9)  # a flat band holds its r.m.s. exactly


def test_the_record_is_periodic_so_tiling_has_no_seam():
    record = record_from_psd(bd.flat_psd(1.0, (0.5, 80.0)), 400.0, 8.0, seed=1).column("a_base")
    lines = np.fft.rfftfreq(record.size, 1 / 400.0)
    tiled = np.fft.rfft(np.tile(record, 2))[::2]  # a seam would spread power between the even bins
    np.testing.assert_allclose(np.abs(tiled), 2 * np.abs(np.fft.rfft(record)), atol=1e-9)
    assert lines[1] == pytest.approx(1 / 8.0)


def test_the_record_feeds_evaluate_and_seat_value_as_the_spectrum_does():
    """Two routes agree: SEAT from the record (time domain) and from the stated PSD (frequency domain)."""
    psd = bd.flat_psd(1.0, (0.5, 80.0))
    fs, period = 1000.0, 10.0
    record = record_from_psd(psd, fs, period, seed=10326)
    a_w = bd.evaluate(record.column("a_base"), record.fs, "Wk").a_w
    assert 0.3 < a_w < 1.0  # Wk passes less than the unweighted 1 m/s^2 of the band
    passive = bd.mount(bd.calibrated_model(), bd.isolator(20.0, 3e4, 600.0))
    by_psd = bd.seat_value(passive, psd=psd).percent
    by_time = bd.seat_value(passive, np.tile(record.column("a_base"), 2), fs, settle_s=period).percent
    assert by_time == pytest.approx(by_psd, rel=0.03)


@pytest.mark.parametrize(
    "psd, fs, duration, kwargs, message",
    [
        (([1.0, 10.0], [0.1, -0.1]), 100.0, 10.0, {}, "psd = 'values': must be finite and non-negative"),
        (([1.0, 10.0], [0.1, np.nan]), 100.0, 10.0, {}, "psd = 'values': must be finite and non-negative"),
        (([1.0, np.nan], [0.1, 0.1]), 100.0, 10.0, {}, "psd = 'frequencies': must be finite"),
        (([10.0, 1.0], [0.1, 0.1]), 100.0, 10.0, {}, "strictly increasing"),
        (([1.0, 10.0], [0.0, 0.0]), 100.0, 10.0, {}, "zero everywhere"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 150.0, 10.0, {}, "fs = 150.0: must exceed twice the spectrum's highest"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 160.0, 10.0, {}, "(fs > 160 Hz)"),
        (bd.flat_psd(1.0, (0.5, 80.0)), np.nan, 10.0, {}, "fs = nan"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 400.0, -1.0, {}, "duration_s = -1.0"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 400.0, np.nan, {}, "duration_s = nan"),
        (bd.flat_psd(1.0, (10.2, 10.3)), 400.0, 1.0, {}, "too short: its lines are 1 Hz apart"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 400.0, 1e6, {}, "over 100000000"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 400.0, 8.0, {"seed": -1}, "seed = -1"),
        (bd.flat_psd(1.0, (0.5, 80.0)), 400.0, 8.0, {"name": "a.z"}, "name = 'a.z'"),
        ("flat", 400.0, 8.0, {}, "psd = 'str'"),
    ],
)
def test_bad_input_is_refused_with_a_biodyn_error(psd, fs, duration, kwargs, message):
    with pytest.raises(BiodynError) as info:
        record_from_psd(psd, fs, duration, **kwargs)
    assert message in str(info.value)


def test_zero_psd_above_the_band_does_not_raise_the_needed_rate():
    """A table that is zero from 20 Hz up needs fs > 40 Hz, not twice its last frequency."""
    psd = ([1.0, 10.0, 20.0, 100.0], [0.1, 0.1, 0.0, 0.0])
    assert record_from_psd(psd, 50.0, 20.0, seed=0).fs == 50.0
