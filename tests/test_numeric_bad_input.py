"""Finite input that used to give NaN, inf or a dependency's error (issue 17, section 3).

Each kind: a finite answer where one exists in double precision, else a BiodynError naming the field.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import biodyn_ctrl as bd
from biodyn_ctrl import BiodynError
from biodyn_ctrl.exposure.accumulation import MetricsAccumulator
from biodyn_ctrl.exposure.metrics import evaluate, vdv
from biodyn_ctrl.exposure.weightings import WEIGHTING_NAMES, weighting_factor, weighting_response

FS = 1000.0
T = np.arange(0.0, 20.0, 1.0 / FS)
RECORD = 0.2 + np.sin(2 * np.pi * 5.0 * T) * (1.0 + 0.5 * np.sin(2 * np.pi * 0.3 * T))


# ------------------------------------------------------------------- a weighting factor at 1e308 Hz
@pytest.mark.parametrize("name", WEIGHTING_NAMES)
def test_weighting_factors_at_extreme_frequencies_are_finite(name):
    f = np.array([0.0, 1e-300, 0.1, 0.5 / np.pi, 1.0, 80.0, 1e6, 1e200, 1e308])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow on the way
        h = weighting_response(name, f)
    assert np.all(np.isfinite(h))
    assert np.all(np.abs(h[-3:]) < 1e-6)  # every weighting has a low-pass: nothing passes at 1e6 Hz and up
    # in the band, the same numbers as the direct polynomial form (both forms are exact)
    s = 2j * np.pi * f[2:6]
    direct = np.prod(
        [np.polyval(b, s) / np.polyval(a, s) for _, b, a in bd.exposure.weightings.analog_sections(name)], axis=0
    )
    np.testing.assert_allclose(h[2:6], direct, rtol=1e-12)
    assert weighting_factor(name, 1e308) == 0.0


# ------------------------------------------------------------------- a VDV whose fourth powers overflow
@pytest.mark.parametrize("scale", [1e-100, 1e100, 1e150])
def test_vdv_of_a_very_large_or_small_record_scales(scale):
    reference = evaluate(RECORD, FS, "Wk")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        scaled = evaluate(RECORD * scale, FS, "Wk")
    # VDV and a_w are homogeneous of degree 1 in the record
    assert scaled.vdv / scale == pytest.approx(reference.vdv, rel=1e-12)
    assert scaled.a_w / scale == pytest.approx(reference.a_w, rel=1e-12)
    assert scaled.basic.sufficient == reference.basic.sufficient
    assert scaled.basic.vdv_ratio == pytest.approx(reference.basic.vdv_ratio, rel=1e-12)
    assert vdv(RECORD * scale, FS) / scale == pytest.approx(vdv(RECORD, FS), rel=1e-12)
    streamed = MetricsAccumulator(FS, "Wk")
    for block in np.array_split(RECORD * scale, 7):
        streamed.update(block)
    assert streamed.metrics().vdv / scale == pytest.approx(reference.vdv, rel=1e-12)


@pytest.mark.parametrize("scale", [1e160, 1e300])
def test_a_record_whose_squares_overflow_is_refused_by_name(scale):
    with pytest.raises(BiodynError) as info:
        evaluate(RECORD * scale, FS, "Wk")
    assert info.value.field == "a" and "too large" in info.value.reason
    streamed = MetricsAccumulator(FS, "Wk")
    streamed.update(RECORD * scale)
    with pytest.raises(BiodynError) as info:
        streamed.metrics()
    assert info.value.field == "a" and "too large" in info.value.reason


# ------------------------------------------------------------------- NumPy scalars where Python numbers go
@pytest.mark.parametrize("number", [np.int64(1), np.float32(1.0), np.float64(1.0), 1, 1.0])
def test_numpy_scalars_are_numbers(number):
    record = np.sin(2 * np.pi * 5.0 * T)
    from biodyn_ctrl.exposure.metrics import mtvv

    expected = mtvv(record, FS, tau=1.0)
    assert mtvv(record, FS, tau=number) == pytest.approx(expected, rel=1e-12)
    assert MetricsAccumulator(FS, "Wk", tau=number).tau == 1.0
    assert evaluate(record, FS, "Wk", tau=number).mtvv == pytest.approx(evaluate(record, FS, "Wk").mtvv, rel=1e-12)
    assert bd.LogNormal(70 * number, 0.1 * number).median == pytest.approx(70.0, rel=1e-6)
    assert bd.Uniform(number, 2 * number).high == 2
    from biodyn_ctrl.exposure.records.recorder_files import parse_calibration

    assert parse_calibration(0.001 * number)[0] == pytest.approx(0.001, rel=1e-6)


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda v: MetricsAccumulator(FS, "Wk", tau=v), "tau"),
        (lambda v: bd.LogNormal(v, 0.1), "LogNormal.median"),
    ],
)
@pytest.mark.parametrize("bad", [np.float32(-1.0), np.True_, True, np.float64("nan")])
def test_bad_numpy_scalars_are_still_refused_by_name(call, field, bad):
    with pytest.raises(BiodynError) as info:
        call(bad)
    assert info.value.field == field


# ------------------------------------------------------------------- a NaN system to export
@pytest.mark.parametrize("suffix", ["json", "mat", "csv"])
def test_a_system_with_nan_entries_is_refused_by_export(tmp_path, suffix):
    import control

    bad = control.ss([[np.nan]], [[1.0]], [[1.0]], [[0.0]], inputs=["F_m"], outputs=["x_m"], name="broken")
    with pytest.raises(BiodynError) as info:
        bd.export(bad, tmp_path / f"tf.{suffix}")
    assert info.value.field == "model_or_system" and info.value.value == "broken" and "A matrix" in info.value.reason
    assert not (tmp_path / f"tf.{suffix}").exists()


# ------------------------------------------------------------------- python-control's '.' in a signal name
@pytest.mark.parametrize(
    "make, field",
    [
        (lambda: bd.LumpedModel({"a.b": 1.0}, [("a.b", "ground", 1.0)]), "masses"),
        (
            lambda: bd.LumpedModel({"a": 1.0}, [("a", "ground", 1.0)], input_groups={"F_a.x": {"a": 1.0}}),
            "input_groups",
        ),
    ],
)
@pytest.mark.parametrize("excitation", ["force", "base"])
def test_a_dot_in_a_name_is_refused_naming_the_field(make, field, excitation):
    with pytest.raises(BiodynError) as info:
        make().to_statespace(excitation)
    assert info.value.field == field and "'.'" in info.value.reason


def test_an_input_name_with_a_dot_is_an_unknown_signal():
    with pytest.raises(BiodynError) as info:
        bd.standing_model().to_statespace(inputs=["F.x"])
    assert info.value.field == "inputs" and info.value.value == "F.x"
