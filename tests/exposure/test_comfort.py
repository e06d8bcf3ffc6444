"""Tests of biodyn_ctrl.exposure.comfort (BS 6841 action level, thesis Fig. 2.3) and biodyn_ctrl.plots.comfort_chart."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy.optimize import brentq

from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.exposure.comfort import (
    ACTION_LEVEL_VDV,
    FIG_2_3_DURATIONS,
    action_level_curves,
    action_level_rms,
    comfort_assessment,
    duration_label,
    wb_magnitude,
)
from biodyn_ctrl.exposure.criteria import estimated_vdv
from biodyn_ctrl.plots.comfort_chart import plot_comfort_chart

ONE_HOUR_BY_HAND = 15.0 / (1.4 * 3600.0**0.25)  # = 15 / (1.4 * 7.7460) = 1.38321 m/s^2


def wb_by_hand(f_hz):
    """|Wb| written out from BS 6841 / ISO 8041-1 Wb: band limits 0.4 / 100 Hz (Butterworth),
    a-v transition f3 = f4 = 16 Hz, Q4 = 0.55, upward step f5 = 2.5 Hz (Q5 0.9), f6 = 4 Hz (Q6 0.95),
    0.4 at low frequency."""
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 16.0, 16.0, 2.5, 4.0))
    q = 1 / np.sqrt(2)
    high = s**2 / (s**2 + w1 * s / q + w1**2)
    low = w2**2 / (s**2 + w2 * s / q + w2**2)
    transition = (1 + s / w3) / (1 + s / (0.55 * w4) + (s / w4) ** 2)
    step = (1 + s / (0.9 * w5) + (s / w5) ** 2) / (1 + s / (0.95 * w6) + (s / w6) ** 2)
    return 0.4 * np.abs(high * low * transition * step)


def test_action_level_at_unit_weighting_is_worked_by_hand():
    assert ONE_HOUR_BY_HAND == pytest.approx(1.38321, abs=1e-5)
    assert action_level_rms(3600.0) == pytest.approx(ONE_HOUR_BY_HAND, rel=1e-12)
    # the realisable Wb equals 1 at two frequencies (about 4.70 and 9.02 Hz), either side of its 1.054 peak
    for bracket in ((3.0, 6.0), (7.0, 20.0)):
        f_unit = brentq(lambda f: float(wb_magnitude(f)) - 1.0, *bracket, xtol=1e-12)
        level = action_level_curves([f_unit], {"1 h": 3600.0})
        assert level.loc[f_unit, "1 h"] == pytest.approx(ONE_HOUR_BY_HAND, rel=1e-9)
    # the asymptotic Wb is 1 from 5 to 16 Hz: a flat stretch of every curve
    flat = action_level_curves([5.0, 8.0, 16.0], {"1 h": 3600.0}, method="asymptotic")["1 h"]
    np.testing.assert_allclose(flat.to_numpy(), ONE_HOUR_BY_HAND, rtol=1e-12)


def test_action_level_scales_as_minus_one_quarter_power_of_duration():
    durations = np.array([1.0, 60.0, 3600.0, 8 * 3600.0, 24 * 3600.0])
    levels = action_level_rms(durations)
    np.testing.assert_allclose(levels * durations**0.25, 15.0 / 1.4, rtol=1e-12)
    # 1.5 dB less per doubling of the duration (thesis section 2.4.2)
    assert 20 * np.log10(action_level_rms(100.0) / action_level_rms(200.0)) == pytest.approx(1.505, abs=1e-3)
    curves = action_level_curves(np.geomspace(0.5, 80, 7))
    assert list(curves.columns) == list(FIG_2_3_DURATIONS)
    ratio = curves["1 s"] / curves["24 h"]
    np.testing.assert_allclose(ratio.to_numpy(), 86400.0**0.25, rtol=1e-12)  # same ratio at every frequency
    # and the eVDV of the action-level magnitude is the action level itself
    assert estimated_vdv(action_level_rms(28800.0), 28800.0) == pytest.approx(ACTION_LEVEL_VDV, rel=1e-12)


def test_unweighted_curve_is_weighted_level_over_wb():
    f = np.geomspace(0.5, 80.0, 50)
    curves = action_level_curves(f, {"8 h": 28800.0})
    np.testing.assert_allclose(curves["8 h"].to_numpy() * wb_by_hand(f), action_level_rms(28800.0), rtol=1e-9)
    assert curves.index.name == "freq_hz"


def test_wb_magnitude_against_independent_values():
    f = np.geomspace(0.5, 80.0, 41)
    np.testing.assert_allclose(wb_magnitude(f), wb_by_hand(f), rtol=1e-9)
    # ISO 8041 reference value of Wb at 100 rad/s
    assert float(wb_magnitude(100 / (2 * np.pi))) == pytest.approx(0.8126, abs=5e-5)
    # the realisable filter follows the BS 6841 asymptotes within 1.5 dB away from the corners
    for f_mid in (1.0, 3.2, 8.0, 40.0):
        ratio = float(wb_magnitude(f_mid)) / float(wb_magnitude(f_mid, method="asymptotic"))
        assert abs(20 * np.log10(ratio)) < 1.5
    np.testing.assert_allclose(
        wb_magnitude([0.5, 2.0, 2.5, 5.0, 16.0, 80.0], method="asymptotic"), [0.4, 0.4, 0.5, 1.0, 1.0, 0.2]
    )


def test_comfort_assessment_columns_and_verdict():
    f = np.array([2.0, 10.0, 40.0])
    a = np.array([0.1, 2.0, 1.0])
    table = comfort_assessment(f, a, 3600.0, method="asymptotic")
    expected_limit = ONE_HOUR_BY_HAND / np.array([0.4, 1.0, 0.4])
    np.testing.assert_allclose(table["action_level_rms"].to_numpy(), expected_limit)
    np.testing.assert_allclose(table["evdv"].to_numpy(), 1.4 * a * np.array([0.4, 1.0, 0.4]) * 3600**0.25)
    np.testing.assert_allclose(table["ratio"].to_numpy(), table["evdv"].to_numpy() / 15.0)
    assert table["below_action_level"].tolist() == [True, False, True]
    amplitude = comfort_assessment(f, a * np.sqrt(2), 3600.0, method="asymptotic", kind="amplitude")
    np.testing.assert_allclose(amplitude["a_rms"].to_numpy(), a)
    phasors = comfort_assessment(f, 1j * a, 3600.0)
    np.testing.assert_allclose(phasors["a_rms"].to_numpy(), a)


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: action_level_rms(0.0), "duration_s"),
        (lambda: action_level_rms(-5.0), "duration_s"),
        (lambda: action_level_rms(60.0, vdv=0.0), "vdv"),
        (lambda: action_level_rms(60.0, vdv=[15.0, 16.0]), "vdv"),
        (lambda: wb_magnitude([0.0, 1.0]), "freqs_hz"),
        (lambda: wb_magnitude([1.0], method="table"), "method"),
        (lambda: action_level_curves([1.0], {"bad": np.nan}), "durations_s['bad']"),
        (lambda: estimated_vdv(-1.0, 60.0), "a_rms"),
        (lambda: comfort_assessment([1.0, 2.0], [1.0], 60.0), "acceleration"),
        (lambda: comfort_assessment([1.0], [-1.0], 60.0), "acceleration"),
        (lambda: comfort_assessment([1.0], [1.0], [60.0, 120.0]), "duration_s"),
        (lambda: comfort_assessment([1.0], [1.0], 60.0, kind="peak"), "kind"),
    ],
)
def test_bad_input_names_the_field(call, field):
    with pytest.raises(BiodynError) as info:
        call()
    assert info.value.field == field


def test_duration_labels():
    assert [duration_label(t) for t in FIG_2_3_DURATIONS.values()] == list(FIG_2_3_DURATIONS)
    assert list(action_level_curves([10.0], [30.0, 7200.0]).columns) == ["30 s", "2 h"]


@pytest.mark.parametrize("suffix, magic", [(".png", b"\x89PNG"), (".svg", b"<?xml"), (".pdf", b"%PDF")])
def test_plot_file_written(tmp_path, suffix, magic):
    f = np.arange(0.0, 42.0, 2.0)  # includes 0 Hz, which a log axis cannot show
    model = pd.DataFrame({"force at feet": 1e-3 * (1 + f), "force at hands": 1e-2 * (1 + f)}, index=f)
    out = tmp_path / f"comfort{suffix}"
    fig = plot_comfort_chart(model, path=out)
    assert out.stat().st_size > 1000
    assert out.read_bytes()[:5].startswith(magic)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    labels = [line.get_label() for line in ax.get_lines()]
    assert labels == ["1 s", "1 min", "1 h", "8 h", "24 h", "force at feet", "force at hands"]
    assert "Hz" in ax.get_xlabel() and "m/s²" in ax.get_ylabel()
    feet = ax.get_lines()[5]
    assert feet.get_xdata()[0] == 2.0  # the 0 Hz point is left out of the drawing
    one_hour = ax.get_lines()[2]
    assert one_hour.get_xdata()[0] == pytest.approx(0.5) and one_hour.get_xdata()[-1] == pytest.approx(80.0)


def test_plot_rejects_bad_arguments(tmp_path):
    with pytest.raises(BiodynError, match="suffix"):
        plot_comfort_chart(path=tmp_path / "chart.jpg")
    with pytest.raises(BiodynError, match="freq_range_hz"):
        plot_comfort_chart(freq_range_hz=(80.0, 0.5))
    with pytest.raises(BiodynError, match="one acceleration per frequency"):
        plot_comfort_chart({"m": ([1.0, 2.0], [1.0])})
    with pytest.raises(BiodynError, match="curves"):
        plot_comfort_chart([1.0, 2.0])
    assert not (tmp_path / "chart.jpg").exists()


def test_plot_does_not_touch_global_state():
    import matplotlib

    before = dict(matplotlib.rcParams)
    plot_comfort_chart(pd.Series([0.1, 0.2], index=[2.0, 4.0], name="model"))
    assert dict(matplotlib.rcParams) == before


def test_evdv_against_the_vdv_of_a_sampled_sinusoid():
    """For a sinusoid the true VDV is (3/8)^(1/4) sqrt(2) a_rms T^(1/4) = 1.1067 a_rms T^(1/4)."""
    from biodyn_ctrl.exposure.metrics import vdv

    fs, duration, amplitude = 1000.0, 60.0, 2.0
    t = np.arange(int(fs * duration)) / fs
    a_w = amplitude * np.sin(2 * np.pi * 5.0 * t)
    true_vdv = vdv(a_w, fs)
    a_rms = amplitude / np.sqrt(2)
    assert true_vdv == pytest.approx((3 / 8) ** 0.25 * np.sqrt(2) * a_rms * duration**0.25, rel=1e-3)
    # BS 6841's estimate (factor 1.4) is conservative for a sinusoid by 1.4 / 1.1067 = 1.265
    assert estimated_vdv(a_rms, duration) / true_vdv == pytest.approx(1.4 / ((3 / 8) ** 0.25 * np.sqrt(2)), rel=1e-3)
