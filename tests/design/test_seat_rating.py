"""SEAT values (ISO 10326-1): by time record and by PSD, 100 % on a rigid platform, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from biodyn_ctrl import BiodynError, LumpedModel, standing_model
from biodyn_ctrl.design.blocks import isolator
from biodyn_ctrl.design.mounting import mount
from biodyn_ctrl.design.seat_rating import flat_psd, psd_rms, psd_weighted_rms, seat_value
from biodyn_ctrl.exposure.weightings import weighting_factor


@pytest.fixture(scope="module")
def on_isolator():
    return mount(standing_model(clearance=0.01), isolator(20.0, 3e4, 600.0))


def _multisine(fs: float, period_s: float, band=(1.0, 80.0), level=0.01, seed=1):
    """One period of a random-phase multisine with the flat PSD `level` ((m/s^2)^2/Hz) on FFT lines in `band`."""
    n = int(fs * period_s)
    freqs = np.fft.rfftfreq(n, 1 / fs)
    inside = (freqs >= band[0]) & (freqs <= band[1])
    amplitude = np.where(inside, np.sqrt(2 * level * freqs[1]), 0.0)
    phases = np.exp(2j * np.pi * np.random.default_rng(seed).random(freqs.size))
    return np.fft.irfft(amplitude * phases * n / 2, n), freqs[inside], np.full(inside.sum(), level)


def test_time_record_and_psd_agree(on_isolator):
    fs, period = 1000.0, 10.0
    record, freqs, levels = _multisine(fs, period)
    for output in ("a_base", "a_head"):
        by_time = seat_value(on_isolator, np.tile(record, 2), fs, settle_s=period, output=output)  # steady state
        by_psd = seat_value(on_isolator, psd=(freqs, levels), output=output)
        assert by_time.method == "time record" and by_psd.method == "PSD"
        assert by_time.percent == pytest.approx(by_psd.percent, rel=3e-3), output
        assert by_time.floor_rms == pytest.approx(by_psd.floor_rms, rel=3e-3)
        assert by_time.vdv_percent is not None and by_psd.vdv_percent is None
    assert 0 < seat_value(on_isolator, psd=(freqs, levels)).percent < 100


def test_a_500_hz_record_rates_the_calibrated_body():
    """At 500 Hz nothing of the calibrated body rings above fs/2 (its modes ring below 16 Hz, so no
    residualisation): the SEAT value of the record is that of its PSD weighted by the FOH hold's
    power response sinc⁴(f/fs) (which alone moves it by 0.7 % at 500 Hz), within 3e-3 as at 1 kHz."""
    import warnings

    from biodyn_ctrl.dynamics.time_domain.residualisation import ResidualisationWarning
    from biodyn_ctrl.studies.calibration import calibrated_model

    system = mount(calibrated_model(), isolator(20.0, 3e4, 600.0))
    fs, period = 500.0, 10.0
    record, freqs, levels = _multisine(fs, period)
    for output in ("a_base", "a_head"):
        with warnings.catch_warnings():
            warnings.simplefilter("error", ResidualisationWarning)
            by_time = seat_value(system, np.tile(record, 2), fs, settle_s=period, output=output)
        by_psd = seat_value(system, psd=(freqs, levels * np.sinc(freqs / fs) ** 4), output=output)
        assert by_time.percent == pytest.approx(by_psd.percent, rel=3e-3), output


def test_rigid_platform_is_100_percent_both_ways():
    body = LumpedModel({"m": 60.0}, [("m", "ground", 3e4)], [("m", "ground", 300.0)])
    rigid = mount(body, isolator(10.0, None))
    assert seat_value(rigid, psd=flat_psd(1.0)).percent == pytest.approx(100.0, abs=1e-9)
    record = np.random.default_rng(0).standard_normal(4000)
    by_time = seat_value(rigid, record, 500.0)
    assert by_time.percent == pytest.approx(100.0, abs=1e-9) and by_time.vdv_percent == pytest.approx(100.0, abs=1e-9)


def test_psd_rms_by_hand():
    """A flat PSD S over [f1, f2] through a unit gain: a_w^2 = S * integral of |W|^2 (trapezoid on a fine grid)."""
    import control

    same = control.ss([], [], [], [[1.0]], inputs=["a_floor"], outputs=["a_base"])
    psd = flat_psd(2.0, (1.0, 80.0))
    out, inp = psd_weighted_rms(same, psd, output="a_base")
    f = np.linspace(1.0, 80.0, 200001)
    expected = np.sqrt(psd[1][0] * np.trapezoid(weighting_factor("Wk", f) ** 2, f))
    assert out == pytest.approx(expected, rel=1e-5) and inp == pytest.approx(expected, rel=1e-5)
    assert psd_rms(same, psd, output="a_base") == pytest.approx(2.0, rel=1e-12)


def test_seat_value_bad_input(on_isolator):
    psd = flat_psd(1.0)
    with pytest.raises(BiodynError, match="either a floor record"):
        seat_value(on_isolator)
    with pytest.raises(BiodynError, match="either a floor record"):
        seat_value(on_isolator, np.zeros(100), 1000.0, psd=psd)
    with pytest.raises(BiodynError, match="sample rate"):
        seat_value(on_isolator, np.zeros(100))
    # at 100 Hz the band-limiting pole pair of Wk (100 Hz, ringing at 70.7 Hz) would be residualised,
    # changing the weighted floor signal by 5 % at 39 Hz: fs must exceed 141.4 Hz
    with pytest.raises(BiodynError, match=r"fs = 100.0: sample rate too low .* above 141.4 Hz"):
        seat_value(on_isolator, np.ones(1000), 100.0)
    with pytest.raises(BiodynError, match=r"band_hz = 150.0: is above fs/2 = 125 Hz"):
        seat_value(on_isolator, np.ones(1000), 250.0, band_hz=150.0)
    with pytest.raises(BiodynError, match="band_hz = 80.0: applies to a time record"):
        seat_value(on_isolator, psd=psd, band_hz=80.0)
    with pytest.raises(BiodynError, match="weights acceleration"):
        seat_value(on_isolator, psd=psd, output="F_floor")
    with pytest.raises(BiodynError, match="rotational"):
        seat_value(on_isolator, psd=psd, weighting="We")
    with pytest.raises(BiodynError, match="use one of"):
        seat_value(on_isolator, psd=psd, weighting="Wz")
    with pytest.raises(BiodynError, match="not a signal"):
        seat_value(on_isolator, psd=psd, output="a_nose")
    with pytest.raises(BiodynError, match="strictly increasing"):
        seat_value(on_isolator, psd=([2.0, 1.0], [1.0, 1.0]))
    with pytest.raises(BiodynError, match="non-negative"):
        seat_value(on_isolator, psd=([1.0, 2.0], [1.0, -1.0]))
    with pytest.raises(BiodynError, match="applies to a time record"):
        seat_value(on_isolator, psd=psd, fs=1000.0)
    with pytest.raises(BiodynError, match="settle_s"):
        seat_value(on_isolator, np.ones(1000), 1000.0, settle_s=5.0)


def test_flat_psd_is_public_and_has_the_asked_rms():
    import biodyn_ctrl as bd

    f, s = bd.flat_psd(2.0, (1.0, 81.0), points=5)
    assert bd.flat_psd is flat_psd and "flat_psd" in bd.__all__
    assert f.tolist() == [1.0, 21.0, 41.0, 61.0, 81.0]
    assert np.all(s == s[0]) and np.sqrt(s[0] * (f[-1] - f[0])) == pytest.approx(2.0, rel=1e-12)  # the band r.m.s.


@pytest.mark.parametrize(
    "args, message",
    [
        ((-1.0,), "rms = -1.0: must be positive"),
        (("1",), "rms = '1': must be a number in m/s^2, not text"),
        ((True,), "not a boolean"),
        ((1e200,), "its square overflows"),
        ((1.0, (80.0, 1.0)), "band_hz = (80.0, 1.0): must be (f1, f2)"),
        ((1.0, (1.0,)), "band_hz = (1.0,)"),
        ((1.0, (1.0, 80.0), 1), "points = 1: must be a whole number of at least 2"),
        ((1.0, (1.0, 80.0), 2.5), "points = 2.5"),
    ],
)
def test_flat_psd_refuses_bad_input_by_name(args, message):
    with pytest.raises(BiodynError) as caught:
        flat_psd(*args)
    assert message in str(caught.value)
