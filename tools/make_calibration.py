"""Re-run both calibrations from their set-ups and store the results in their ``fitted:`` sections.

Reads and writes ``biodyn_ctrl/data/calibrated_seated.yaml`` and
``biodyn_ctrl/data/calibrated_standing.yaml``; everything above ``fitted:`` is the set-up and is
not touched. The seated fit runs first (the standing one carries its values over). Checked by
``tests/studies/test_seated_calibration.py`` and ``tests/studies/test_calibration.py``, which
re-run the same fits and compare.

Run:  .venv/bin/python tools/make_calibration.py
"""

from __future__ import annotations

import warnings
from importlib import resources
from pathlib import Path

import yaml

from biodyn_ctrl.dynamics.modes.modal import damped_modes
from biodyn_ctrl.studies import calibration as standing
from biodyn_ctrl.studies import seated_calibration as seated

_MARK = "\n# The fit's result (tools/make_calibration.py)."


def _modes(model, count: int = 5) -> list[dict]:
    modes = damped_modes(model)
    rows = [
        {"natural_frequency_hz": float(f"{f:.5g}"), "damping_ratio": float(f"{z:.4g}")}
        for f, z, kind in zip(modes.natural_frequencies_hz, modes.damping_ratios, modes.kinds)
        if kind == "oscillatory"
    ]
    return rows[:count]


def _store(relative: str, block: dict, comment: str) -> None:
    path = Path(str(resources.files("biodyn_ctrl").joinpath(relative)))
    text = path.read_text(encoding="utf-8")
    head = text[: text.index(_MARK)]
    body = yaml.safe_dump({"fitted": block}, sort_keys=False, width=110, allow_unicode=True)
    path.write_text(head + _MARK + "\n" + comment + body, encoding="utf-8")
    print("wrote", path)


def seated_block(result) -> dict:
    units = seated.seated_calibration_data().units
    block = {
        name: {
            "value": float(f"{result.parameters[name]:.8g}"),
            "standard_error": float(f"{result.standard_errors[name]:.3g}"),
            "unit": units[name],
        }
        for name in seated.PARAMETERS
    }
    block["residual_rms"] = {t.name: float(f"{t.residual_rms:.4g}") for t in result.targets}
    block["residual_rms"]["all"] = float(f"{result.residual_rms:.4g}")
    block["condition_number"] = float(f"{result.condition_number:.3g}")
    block["correlation"] = {
        r: {c: float(f"{result.correlation.loc[r, c]:.3f}") for c in result.correlation.columns}
        for r in result.correlation.index
    }
    block["converged"] = bool(result.success)
    block["oscillatory_modes"] = _modes(result.model)
    return block


def standing_block(result) -> dict:
    carried = standing.standing_calibration_data().carried
    factor = result.stiffness_factor
    return {
        "stiffness_factor": {
            "value": float(f"{factor:.8g}"),
            "unit": "1",
            "band_for_5_to_6_hz": [float(f"{v:.6g}") for v in result.factor_band],
        },
        "moduli_pa": {k: float(f"{factor * carried[k]:.6g}") for k in ("elastic_modulus", "arm_modulus")},
        "apparent_mass_peak": {
            "frequency_hz": float(f"{result.peak_hz:.6g}"),
            "modulus_kg": float(f"{result.peak_kg:.6g}"),
        },
        "oscillatory_modes": _modes(result.model),
    }


def weight_study(weight: float) -> dict:
    """The seated fit at one apparent-mass weight: the misfits ``weighting.misfit_by_weight`` states."""
    from biodyn_ctrl.studies.calibration_targets import (
        curve_misfit,
        fairley_griffin_apparent_mass,
        iso5982_seat_to_head,
        seat_apparent_mass,
        seat_to_head,
    )

    study = seated.fit_seated_calibration(weight=weight)
    model, mu = study.model, study.parameters["sprung_fraction"]
    head = curve_misfit(lambda f: seat_to_head(model, f), iso5982_seat_to_head)
    seat = curve_misfit(lambda f: seat_apparent_mass(model, f), lambda f: fairley_griffin_apparent_mass(f, mu))
    return {
        "weight": weight,
        "seat_to_head_largest": round(head["magnitude_max"], 4),
        "seat_to_head_rms": round(head["magnitude_rms"], 4),
        "seat_apparent_mass_rms": round(seat["magnitude_rms"], 4),
    }


def main() -> None:
    warnings.simplefilter("error", category=UserWarning)  # a fit on a bound must not be stored
    fit = seated.fit_seated_calibration()
    print(fit.summary())
    for weight in (1.0, 0.9, 0.8):  # the weighting study the file quotes (misfit_by_weight)
        print(f"  - {weight_study(weight)}")
    comment = (
        "# Standard errors from the Jacobian with the misfit as the noise: how closely the body takes the\n"
        "# curves' shapes, not a measurement uncertainty. The modes: control.damp of the state space.\n"
    )
    _store(seated.CALIBRATION_FILE, seated_block(fit), comment)
    seated._cached.cache_clear()
    standing._cached.cache_clear()
    result = standing.fit_standing_calibration()
    print(result)
    _store(standing.CALIBRATION_FILE, standing_block(result), "# The modes: control.damp of the state space.\n")


if __name__ == "__main__":
    main()
