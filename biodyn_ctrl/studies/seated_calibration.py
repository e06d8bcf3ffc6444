"""The calibrated seated body: the thesis's segments, sitting, fitted to two published curves at once.

:func:`calibrated_seated_model` is :func:`~biodyn_ctrl.body.seated.seated_model` with a
dashpot beside every spring (:mod:`biodyn_ctrl.body.tissue_damping`) and the values stored in
``biodyn_ctrl/data/calibrated_seated.yaml`` (:data:`CALIBRATION_FILE`), fitted by
:func:`fit_seated_calibration` — :func:`~biodyn_ctrl.studies.joint_fit.fit_targets` of

* the **ISO 5982:2001 mean seat-to-head transmissibility** (magnitude and phase, 0.5–20 Hz;
  :func:`~biodyn_ctrl.studies.calibration_targets.iso5982_seat_to_head`) against the model's
  ``a_head / a_base``, and
* the **normalised seat apparent mass of Fairley & Griffin (1989)**
  (:func:`~biodyn_ctrl.studies.calibration_targets.fairley_griffin_apparent_mass`,
  ω0 = 31.4 rad/s, ζ = 0.475, its unstated sprung fraction a nuisance parameter) against the
  model's ``F_seat / a_base`` over its modulus at 0.5 Hz, with the weight the file states and
  justifies.

Five parameters are fitted (the file says why these and not more): the elastic modulus of the
segments and the seat contact, that of the arms, one damping ratio of the trunk's tissues (the
groups neck, spine, pelvis with the seat contact, and legs), one of the arms, and the nuisance.
For another subject the stored values are applied to that subject's segments.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache, partial
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from biodyn_ctrl.body.seated import SeatedModel, seated_model
from biodyn_ctrl.errors import InputFileError
from biodyn_ctrl.mapping_files import number, read_mapping
from biodyn_ctrl.validation import is_whole_number

if TYPE_CHECKING:  # the targets and the fit (python-control, scipy.optimize) only where a fit runs
    from biodyn_ctrl.studies.joint_fit import FitTarget, JointFitResult

__all__ = [
    "CALIBRATION_FILE",
    "PARAMETERS",
    "TARGETS",
    "SeatedCalibration",
    "read_seated_calibration",
    "seated_calibration_data",
    "calibration_body",
    "seated_targets",
    "fit_seated_calibration",
    "calibrated_seated_model",
    "body_settings",
]

#: The calibration's data file, relative to the package.
CALIBRATION_FILE = "data/calibrated_seated.yaml"
#: The fitted parameters, in the order of the file; the last is the apparent-mass target's nuisance.
PARAMETERS = ("elastic_modulus", "arm_modulus", "tissue_damping_ratio", "arm_damping_ratio", "sprung_fraction")
#: The two targets, in the order of the file.
TARGETS = ("seat_to_head_transmissibility", "seat_apparent_mass")
_FORMAT = 2
_ARMS = ("upper_arm", "lower_arm")


@dataclass(frozen=True)
class SeatedCalibration:
    """The contents of :data:`CALIBRATION_FILE`.

    Attributes
    ----------
    freqs_hz, weights, data_sets : dict
        Per target (:data:`TARGETS`): the frequencies (Hz), the weight of its residuals and
        the data set it comes from.
    normalised_at_hz : float
        The apparent mass's normalising frequency, Hz (0.5).
    parameters : dict
        ``{name: (initial, lower, upper)}``; units in :attr:`units`.
    units : dict
    fitted, standard_errors : dict
        The stored fit (empty before the first).
    residual_rms : dict
        Relative r.m.s. misfit per target and ``"all"``.
    misfit_by_weight : list of dict
        The weighting study the file states (``weight``, ``seat_to_head_largest`` …).
    path : Path
    """

    freqs_hz: dict
    weights: dict
    data_sets: dict
    normalised_at_hz: float
    parameters: dict
    units: dict
    fitted: dict
    standard_errors: dict
    residual_rms: dict
    misfit_by_weight: list
    path: Path


def setting(path, data, *keys):
    """``data[keys[0]][keys[1]]…`` of a calibration file, or an InputFileError naming the missing key."""
    value = data
    for i, key in enumerate(keys):
        if not isinstance(value, dict) or key not in value:
            raise InputFileError(path, ".".join(keys[: i + 1]), None, "missing from the calibration file")
        value = value[key]
    return value


def frequencies_of(path, spec, where: str) -> np.ndarray:
    """The logarithmic grid ``{from, to, points, spacing: logarithmic}`` of a calibration file, Hz."""
    points = spec.get("points") if isinstance(spec, dict) else None
    if not is_whole_number(points) or points < 3:
        raise InputFileError(path, f"{where}.points", points, "must be a whole number of at least 3")
    if spec.get("spacing") != "logarithmic":
        raise InputFileError(path, f"{where}.spacing", spec.get("spacing"), "must be 'logarithmic'")
    low, high = (number(path, f"{where}.{k}", spec.get(k), "Hz") for k in ("from", "to"))
    if not 0.0 < low < high:
        raise InputFileError(path, where, (low, high), "'from' and 'to' must be increasing positive frequencies in Hz")
    return np.geomspace(low, high, int(points))


def read_seated_calibration(path) -> SeatedCalibration:
    """Read and check a seated calibration file (the format of :data:`CALIBRATION_FILE`).

    Raises
    ------
    InputFileError
        Naming the file and the field: a wrong format marker, a missing entry, text where a
        number belongs, too few frequencies, a weight that is not positive.

    Examples
    --------
    >>> data = seated_calibration_data()
    >>> data.weights, data.normalised_at_hz
    ({'seat_to_head_transmissibility': 1.0, 'seat_apparent_mass': 0.8}, 0.5)
    """
    path = Path(path)
    data = read_mapping(path, what="calibration file")
    if data.get("biodyn_ctrl_calibration") != _FORMAT:
        raise InputFileError(path, "biodyn_ctrl_calibration", data.get("biodyn_ctrl_calibration"), f"must be {_FORMAT}")
    freqs, weights, sets = {}, {}, {}
    for target in TARGETS:
        where = f"targets.{target}"
        freqs[target] = frequencies_of(
            path, setting(path, data, "targets", target, "frequencies"), f"{where}.frequencies"
        )
        weights[target] = number(path, f"{where}.weight", setting(path, data, "targets", target, "weight"), "")
        if not weights[target] > 0.0:
            raise InputFileError(path, f"{where}.weight", weights[target], "must be positive")
        sets[target] = str(setting(path, data, "targets", target, "data_set"))
    specs, units = {}, {}
    for name in PARAMETERS:
        entry = setting(path, data, "fit", "parameters", name)
        units[name] = str(setting(path, data, "fit", "parameters", name, "unit"))
        specs[name] = tuple(
            number(path, f"fit.parameters.{name}.{k}", entry.get(k), units[name]) for k in ("initial", "lower", "upper")
        )
    block = setting(path, data, "fitted")
    fitted, errors, rms = {}, {}, {}
    if block:
        for name in PARAMETERS:
            fitted[name] = number(
                path, f"fitted.{name}.value", setting(path, data, "fitted", name, "value"), units[name]
            )
            errors[name] = number(
                path,
                f"fitted.{name}.standard_error",
                setting(path, data, "fitted", name, "standard_error"),
                units[name],
            )
        for key, value in setting(path, data, "fitted", "residual_rms").items():
            rms[key] = number(path, f"fitted.residual_rms.{key}", value, "")
    at = number(
        path,
        "targets.seat_apparent_mass.normalised_at.value",
        setting(path, data, "targets", "seat_apparent_mass", "normalised_at", "value"),
        "Hz",
    )
    study = setting(path, data, "weighting", "misfit_by_weight")
    if not isinstance(study, list) or not all(isinstance(row, dict) and "weight" in row for row in study):
        raise InputFileError(path, "weighting.misfit_by_weight", study, "must list {weight, ...} rows")
    return SeatedCalibration(freqs, weights, sets, at, specs, units, fitted, errors, rms, study, path)


@lru_cache(maxsize=1)
def _cached() -> SeatedCalibration:
    return read_seated_calibration(Path(str(resources.files("biodyn_ctrl").joinpath(CALIBRATION_FILE))))


def seated_calibration_data() -> SeatedCalibration:
    """The seated calibration as stored in :data:`CALIBRATION_FILE`."""
    return _cached()


def calibration_body(
    elastic_modulus: float,
    arm_modulus: float,
    tissue_damping_ratio: float,
    arm_damping_ratio: float,
    subject=None,
    *,
    footrest: str = "base",
    backrest: bool = False,
) -> SeatedModel:
    """The seated body the calibration varies.

    Parameters
    ----------
    elastic_modulus : float
        ``E`` in Pa of every segment but the arms, and of the seat contact.
    arm_modulus : float
        ``E`` in Pa of the upper and lower arms.
    tissue_damping_ratio : float
        ζ at 5 Hz of the groups neck, spine, pelvis (hips and seat contact) and legs (and of an
        uncalibrated backrest).
    arm_damping_ratio : float
        ζ at 5 Hz of the arms.
    subject : Subject, optional
    footrest, backrest
        As :func:`~biodyn_ctrl.body.seated.seated_model`.

    Examples
    --------
    >>> body = calibration_body(1.4e6, 0.7e6, 0.35, 0.3)
    >>> body.metadata["damping"]["damping_ratio"]["arms"]
    0.3
    """
    parameters, groups = body_settings(elastic_modulus, arm_modulus, tissue_damping_ratio, arm_damping_ratio)
    if backrest:
        groups["backrest"] = tissue_damping_ratio
    return seated_model(
        subject, damping="group", damping_ratio=groups, footrest=footrest, backrest=backrest, **parameters
    )


def body_settings(
    elastic_modulus: float, arm_modulus: float, tissue_damping_ratio: float, arm_damping_ratio: float
) -> tuple[dict, dict]:
    """The segment parameters and the damping ratio of each tissue group of a calibrated body.

    The one place the four calibrated values become model settings, for the seated body,
    the standing one (:func:`~biodyn_ctrl.studies.calibration.standing_body`) and populations.

    Returns
    -------
    parameters : dict
        ``{"elastic_modulus": E, "moduli": {"upper_arm": E_arm, "lower_arm": E_arm}}`` in Pa.
    ratios : dict
        ζ at 5 Hz of the groups neck, spine, pelvis, legs (the tissue's) and arms.

    Examples
    --------
    >>> body_settings(1.4e6, 7e5, 0.35, 0.3)[1]
    {'neck': 0.35, 'spine': 0.35, 'pelvis': 0.35, 'legs': 0.35, 'arms': 0.3}
    """
    parameters = {"elastic_modulus": elastic_modulus, "moduli": dict.fromkeys(_ARMS, arm_modulus)}
    ratios = dict.fromkeys(("neck", "spine", "pelvis", "legs"), tissue_damping_ratio) | {"arms": arm_damping_ratio}
    return parameters, ratios


def seated_targets(calibration: SeatedCalibration | None = None, weight: float | None = None) -> list[FitTarget]:
    """The two targets of the fit; ``weight`` replaces the apparent mass's stored weight (a study)."""
    from biodyn_ctrl.studies.calibration_targets import (
        fairley_griffin_apparent_mass,
        iso5982_seat_to_head,
        seat_apparent_mass,
        seat_to_head,
    )
    from biodyn_ctrl.studies.joint_fit import FitTarget

    data = seated_calibration_data() if calibration is None else calibration
    f_head, f_seat = data.freqs_hz[TARGETS[0]], data.freqs_hz[TARGETS[1]]
    at = data.normalised_at_hz
    return [
        FitTarget(
            f_head,
            iso5982_seat_to_head(f_head),
            response=seat_to_head,
            unit="1",
            name=TARGETS[0],
            description="seat-to-head transmissibility",
            weight=data.weights[TARGETS[0]],
        ),
        FitTarget(
            f_seat,
            lambda sprung_fraction: fairley_griffin_apparent_mass(f_seat, sprung_fraction, at),
            response=partial(seat_apparent_mass, normalised_at_hz=at),
            unit="1",
            name=TARGETS[1],
            description="normalised apparent mass at the seat",
            nuisance=("sprung_fraction",),
            weight=data.weights[TARGETS[1]] if weight is None else weight,
        ),
    ]


def fit_seated_calibration(
    *, calibration: SeatedCalibration | None = None, weight: float | None = None
) -> JointFitResult:
    """Re-run the seated calibration from its stored set-up (about a second).

    Parameters
    ----------
    calibration : SeatedCalibration, optional
        Default :func:`seated_calibration_data`.
    weight : float, optional
        The apparent-mass target's weight instead of the stored one (the weighting study).

    Returns
    -------
    JointFitResult
        Its standard errors come from the Jacobian with the misfit as the noise: how closely
        the 15-mass body can take the two curves' shapes, not a measurement uncertainty.
    """
    data = seated_calibration_data() if calibration is None else calibration
    from biodyn_ctrl.studies.joint_fit import fit_targets

    return fit_targets(calibration_body, seated_targets(data, weight), data.parameters)


def calibrated_seated_model(subject=None, *, footrest: str = "base", backrest: bool = False) -> SeatedModel:
    """The seated body to design with: the stored calibration applied to a subject's segments.

    Parameters
    ----------
    subject : Subject, optional
        Default: the 50th-percentile preset (68.44 kg).
    footrest : {"base", "separate", "none"}
        As :func:`~biodyn_ctrl.body.seated.seated_model` (``"base"`` is the calibrated condition).
    backrest : bool
        Add the backrest contact (not calibrated: its damping takes the tissue ratio).

    Returns
    -------
    SeatedModel
        ``metadata["calibration"]`` holds the fitted values, their standard errors and the file.

    Raises
    ------
    InputFileError
        For a calibration file without a fit.

    Examples
    --------
    >>> body = calibrated_seated_model()
    >>> body.metadata["calibration"]["file"], body.metadata["calibration"]["calibrated"]
    ('data/calibrated_seated.yaml', True)
    """
    data = seated_calibration_data()
    values = {k: v for k, v in data.fitted.items() if k != "sprung_fraction"}
    if not values:
        raise InputFileError(data.path, "fitted", None, "holds no fit yet; run tools/make_calibration.py")
    model = calibration_body(**values, subject=subject, footrest=footrest, backrest=backrest)
    model.name = f"calibrated seated model ({model.subject.name})"
    model.metadata = {
        **model.metadata,
        "calibration": {
            "file": CALIBRATION_FILE,
            "parameters": dict(data.fitted),
            "standard_errors": dict(data.standard_errors),
            "targets": dict(data.data_sets),
            "calibrated": footrest == "base" and not backrest,
        },
    }
    return model
