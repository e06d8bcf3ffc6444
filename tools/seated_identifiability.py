"""Why the seated calibration fits five parameters: the same joint fit with eleven free.

Reads the set-up of ``biodyn_ctrl/data/calibrated_seated.yaml`` (its targets and weights) and
fits eleven candidate parameters at once: the moduli of the torso, neck, arms, legs and seat
contact, the damping ratios of the neck, spine, pelvis, arms and legs, and the sprung fraction.
Prints each parameter with its standard error over its value, the Jacobian's condition number
and the largest seat-to-head deviation. Writes nothing; the numbers are quoted in the file's
``fit.fixed_because`` (no test re-runs this study: it is the evidence for a choice, not a result).

Run:  .venv/bin/python tools/seated_identifiability.py
"""

from __future__ import annotations

import warnings

from biodyn_ctrl.body.seated import seated_model
from biodyn_ctrl.studies.calibration_targets import curve_misfit, iso5982_seat_to_head, seat_to_head
from biodyn_ctrl.studies.joint_fit import fit_targets
from biodyn_ctrl.studies.seated_calibration import seated_calibration_data, seated_targets

E = 1.0832873e6
CANDIDATES = {
    "E_torso": (1.4e6, 1e5, 1e8),
    "E_arms": (0.7e6, 1e5, 1e8),
    "E_neck": (1.4e6, 1e5, 1e8),
    "E_legs": (1.4e6, 1e5, 1e9),
    "E_contact": (1.4e6, 1e4, 1e9),
    "zeta_neck": (0.3, 0.0, 2.0),
    "zeta_spine": (0.3, 0.0, 2.0),
    "zeta_pelvis": (0.3, 0.0, 2.0),
    "zeta_arms": (0.3, 0.0, 2.0),
    "zeta_legs": (0.3, 0.0, 2.0),
    "sprung_fraction": (0.8, 0.3, 1.0),
}


def build(E_torso, E_arms, E_neck, E_legs, E_contact, zeta_neck, zeta_spine, zeta_pelvis, zeta_arms, zeta_legs):
    moduli = {"upper_arm": E_arms, "lower_arm": E_arms, "head": E_neck, "neck": E_neck}
    moduli |= {"upper_leg": E_legs, "lower_leg": E_legs, "foot": E_legs}
    ratios = {"neck": zeta_neck, "spine": zeta_spine, "pelvis": zeta_pelvis, "arms": zeta_arms, "legs": zeta_legs}
    return seated_model(
        damping="group", damping_ratio=ratios, elastic_modulus=E_torso, moduli=moduli, contact_modulus=E_contact
    )


def main() -> None:
    warnings.simplefilter("ignore")  # the point is that some parameters are not determined
    result = fit_targets(build, seated_targets(seated_calibration_data()), CANDIDATES)
    table = result.table()
    table["SE / value"] = table["standard error"] / table["value"].abs()
    print(table[["parameter", "value", "standard error", "SE / value", "at bound"]].to_string(index=False))
    misfit = curve_misfit(lambda f: seat_to_head(result.model, f), iso5982_seat_to_head)
    print(
        f"condition number {result.condition_number:.3g}; largest seat-to-head deviation {misfit['magnitude_max']:.4f}"
    )


if __name__ == "__main__":
    main()
