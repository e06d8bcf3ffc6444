"""The calibrated standing model: the thesis's 15 masses, stiffness and damping fitted to stated numbers.

:func:`calibrated_model` is the model to design with. It is the thesis's 15-mass standing
model (:func:`~biodyn_ctrl.body.standing.standing_model`: the same segment masses, the same
springs between the same segments) with two numbers changed, both fitted by
:func:`biodyn_ctrl.fit`:

* the **elastic modulus** ``E`` of eq. 4.6, which scales every spring alike (so every natural
  frequency by ``√E``, the mode shapes unchanged);
* one **modal damping ratio** ``ζ`` for every mode (``damping="modal"``), in place of the
  thesis's blood-viscosity dashpots (ζ ≈ 0.001).

What it is fitted to is **not measured data**: no measured apparent-mass curve of the standing
body could be read (``docs/models.md``). It is a *target curve built from two stated numbers*:

* the apparent mass of standing people peaks at 5–6 Hz (Matsumoto & Griffin 2002, the data
  set ``matsumoto_griffin_2002_standing``): the target peaks at the band's centre, 5.5 Hz;
* the principal whole-body resonance is damped with ζ = 0.475 — a value stated for **seated**
  people (Fairley & Griffin 1989, ``fairley_griffin_1989_seated``), because no standing value
  was found.

The target has the structure of Fairley and Griffin's one-degree-of-freedom model, a sprung mass
plus a mass moving with the support (``(1 − μ) + μ T(f)``, see :func:`calibration_target`),
with the sprung fraction μ computed from the thesis's model (its fundamental's effective modal
mass, 89.4 %). It is fitted over 0.5–10 Hz, magnitude and phase, where the fundamental makes
the apparent mass; above 10 Hz nothing stated constrains the body.

The set-up, the targets with their sources and the fitted values with their standard errors
live in ``biodyn_ctrl/data/calibrated_standing.yaml`` (:data:`CALIBRATION_FILE`);
:func:`calibrated_model` reads them and fits nothing. :func:`fit_calibration` re-runs the fit
from the same set-up (about a second). For another subject the stored ``E`` and ``ζ`` are
applied to that subject's segments: its masses and so its resonance differ.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from biodyn_ctrl.body.anthropometry import Subject
from biodyn_ctrl.body.standing import THESIS_CITATION, StandingModel, standing_model
from biodyn_ctrl.errors import InputFileError
from biodyn_ctrl.mapping_files import number, read_mapping
from biodyn_ctrl.validation import is_whole_number

if TYPE_CHECKING:  # the fit's machinery (scipy.optimize, the responses, python-control) only where a fit runs
    from biodyn_ctrl.studies.fitting import FitResult

__all__ = [
    "CALIBRATION_FILE",
    "Calibration",
    "calibration_data",
    "read_calibration",
    "calibration_target",
    "target_natural_frequency",
    "calibration_build",
    "fit_calibration",
    "calibrated_model",
    "calibration_read_at",
]

#: The calibration's data file, relative to the package.
CALIBRATION_FILE = "data/calibrated_standing.yaml"

_FORMAT_KEY = "biodyn_ctrl_calibration"
_PARAMETERS = ("elastic_modulus", "damping_ratio")


@dataclass(frozen=True)
class Calibration:
    """The contents of :data:`CALIBRATION_FILE`: targets, target curve, fit set-up, fitted values.

    Attributes
    ----------
    peak_hz : float
        Where the target's apparent mass peaks, Hz (5.5, the centre of :attr:`band_hz`).
    band_hz : tuple of float
        The stated band of the standing body's principal resonance, Hz (5, 6).
    damping_ratio : float
        The stated damping ratio of the principal resonance (0.475, a seated value).
    sprung_fraction : float
        μ of the target (computed from the thesis's model, not stated).
    natural_frequency_hz : float
        f0 of the target, Hz (computed from the three above).
    freqs_hz : numpy.ndarray
        The fit's frequencies, Hz.
    phase : bool
        Whether magnitude and phase (True) or the magnitude only are fitted.
    parameters : dict
        ``{name: (initial, lower, upper)}`` of :func:`biodyn_ctrl.fit`.
    fitted, standard_errors : dict
        The fitted ``elastic_modulus`` (Pa) and ``damping_ratio`` (1), and their standard errors.
    residual_rms : float
        Relative r.m.s. misfit of the fit (0.002 is 0.2 %).
    evaluations : int
        Residual evaluations the fit took.
    data_sets : dict
        ``{"peak_frequency": name, "damping_ratio": name}``: the data sets of
        :func:`biodyn_ctrl.measured_data` that state the targets.
    path : pathlib.Path
        The file read.
    """

    peak_hz: float
    band_hz: tuple
    damping_ratio: float
    sprung_fraction: float
    natural_frequency_hz: float
    freqs_hz: np.ndarray
    phase: bool
    parameters: dict
    fitted: dict
    standard_errors: dict
    residual_rms: float
    evaluations: int
    data_sets: dict
    path: Path


def _calibration_path() -> Path:
    return Path(str(resources.files("biodyn_ctrl").joinpath(CALIBRATION_FILE)))


def _get(path, data, *keys):
    value = data
    for i, key in enumerate(keys):
        if not isinstance(value, dict) or key not in value:
            raise InputFileError(path, ".".join(keys[: i + 1]), None, "missing from the calibration file")
        value = value[key]
    return value


def read_calibration(path) -> Calibration:
    """Read a calibration file in the format of :data:`CALIBRATION_FILE` (checked as it is read).

    Raises
    ------
    InputFileError
        Naming the file and the field: a missing entry, text where a number belongs, a wrong
        format marker, a band that is not two numbers, too few frequencies.

    Examples
    --------
    >>> read_calibration(calibration_data().path).fitted["damping_ratio"]
    0.47440867
    """
    path = Path(path)
    data = read_mapping(path, what="calibration file")
    if data.get(_FORMAT_KEY) != 1:
        raise InputFileError(path, _FORMAT_KEY, data.get(_FORMAT_KEY), "must be 1 (the calibration format)")

    def value(*keys, unit):
        return number(path, ".".join(keys), _get(path, data, *keys), unit)

    band = _get(path, data, "targets", "peak_frequency", "band")
    if not isinstance(band, list) or len(band) != 2:
        raise InputFileError(path, "targets.peak_frequency.band", band, "must be [low, high] in Hz")
    spacing = _get(path, data, "target_curve", "frequencies")
    points = _get(path, data, "target_curve", "frequencies", "points")
    if not is_whole_number(points) or points < 3:
        raise InputFileError(path, "target_curve.frequencies.points", points, "must be a whole number of at least 3")
    if spacing.get("spacing") != "logarithmic":
        raise InputFileError(path, "target_curve.frequencies.spacing", spacing.get("spacing"), "must be 'logarithmic'")
    freqs = np.geomspace(
        value("target_curve", "frequencies", "from", unit="Hz"),
        value("target_curve", "frequencies", "to", unit="Hz"),
        points,
    )
    specs, fitted, errors = {}, {}, {}
    for name in _PARAMETERS:
        unit = str(_get(path, data, "fit", "parameters", name, "unit"))
        specs[name] = tuple(value("fit", "parameters", name, part, unit=unit) for part in ("initial", "lower", "upper"))
        fitted[name] = value("fitted", name, "value", unit=unit)
        errors[name] = value("fitted", name, "standard_error", unit=unit)
    phase = _get(path, data, "fit", "phase")
    if not isinstance(phase, bool):
        raise InputFileError(path, "fit.phase", phase, "must be true or false")
    return Calibration(
        peak_hz=value("targets", "peak_frequency", "value", unit="Hz"),
        band_hz=tuple(number(path, f"targets.peak_frequency.band[{i}]", v, "Hz") for i, v in enumerate(band)),
        damping_ratio=value("targets", "damping_ratio", "value", unit="1"),
        sprung_fraction=value("target_curve", "sprung_mass_fraction", "value", unit="1"),
        natural_frequency_hz=value("target_curve", "natural_frequency", "value", unit="Hz"),
        freqs_hz=freqs,
        phase=phase,
        parameters=specs,
        fitted=fitted,
        standard_errors=errors,
        residual_rms=value("fitted", "residual_rms", unit="1"),
        evaluations=int(value("fitted", "evaluations", unit="evaluations")),
        data_sets={
            key: str(_get(path, data, "targets", key, "data_set")) for key in ("peak_frequency", "damping_ratio")
        },
        path=path,
    )


@lru_cache(maxsize=1)
def _cached() -> Calibration:
    return read_calibration(_calibration_path())


def calibration_data() -> Calibration:
    """The calibration as stored in :data:`CALIBRATION_FILE` (targets, set-up, fitted values).

    Examples
    --------
    >>> data = calibration_data()
    >>> data.peak_hz, data.band_hz, data.damping_ratio
    (5.5, (5.0, 6.0), 0.475)
    >>> data.data_sets["damping_ratio"]
    'fairley_griffin_1989_seated'
    """
    return _cached()


def _shape(r, zeta: float, mu: float):
    """``(1 − μ) + μ (1 + 2jζr)/(1 − r² + 2jζr)``: Fairley and Griffin's structure, normalised."""
    r = np.asarray(r, dtype=float)
    return (1.0 - mu) + mu * (1.0 + 2j * zeta * r) / (1.0 - r * r + 2j * zeta * r)


def target_natural_frequency(peak_hz: float, damping_ratio: float, sprung_fraction: float) -> float:
    """f0 (Hz) of the target whose apparent-mass magnitude peaks at ``peak_hz``.

    A heavily damped apparent mass peaks below its natural frequency: for ζ = 0.475 and a
    sprung fraction of 1, at 0.865 f0.

    Parameters
    ----------
    peak_hz : float
        Where ``|M(f)|`` is to peak, Hz.
    damping_ratio : float
        ζ of the sprung mass, ``0 < ζ < 0.7`` (a larger ζ leaves no peak below f0 to place).
    sprung_fraction : float
        μ, ``0 < μ ≤ 1``.

    Returns
    -------
    float
        f0 in Hz.

    Examples
    --------
    >>> round(5.5 / target_natural_frequency(5.5, 0.475, 1.0), 4)   # r of the peak, one dof
    0.8647
    """
    import scipy.optimize  # only for the target, not for building the calibrated model

    result = scipy.optimize.minimize_scalar(
        lambda r: -abs(_shape(r, damping_ratio, sprung_fraction)),
        bounds=(0.05, 1.0),
        method="bounded",
        options={"xatol": 1e-12},
    )
    return float(peak_hz / result.x)


def calibration_target(freqs_hz, *, calibration: Calibration | None = None) -> np.ndarray:
    """The target curve of the calibration: a normalised apparent mass built from stated numbers.

    **Not measured data.** ``(1 − μ) + μ (1 + 2jζr)/(1 − r² + 2jζr)`` with ``r = f/f0``: a
    sprung mass fraction μ on a spring and dashpot of damping ratio ζ (0.475, stated for
    seated people), the rest moving with the support, f0 placed so that ``|M|`` peaks at 5.5 Hz
    (the centre of the stated 5–6 Hz band of standing people).

    Parameters
    ----------
    freqs_hz : array_like
        Frequencies in Hz.
    calibration : Calibration, optional
        Default :func:`calibration_data`.

    Returns
    -------
    numpy.ndarray
        Complex normalised apparent mass (1; 1 at 0 Hz), one value per frequency.

    Examples
    --------
    >>> target = calibration_target([0.0, 5.5])
    >>> float(target[0].real), round(float(abs(target[1])), 4)
    (1.0, 1.4365)
    """
    data = calibration_data() if calibration is None else calibration
    return _shape(
        np.asarray(freqs_hz, dtype=float) / data.natural_frequency_hz, data.damping_ratio, data.sprung_fraction
    )


def calibration_build(elastic_modulus: float, damping_ratio: float, subject: Subject | None = None) -> StandingModel:
    """The model the calibration varies: ``standing_model(subject, elastic_modulus=E, damping="modal", damping_ratio=ζ)``.

    Parameters
    ----------
    elastic_modulus : float
        ``E`` of eq. 4.6 in Pa (the thesis's: 1.08 MPa).
    damping_ratio : float
        ζ of every mode, ``0 ≤ ζ < 1``.
    subject : Subject, optional
        Default: the 50th-percentile preset.

    Examples
    --------
    >>> model = calibration_build(1.0e7, 0.4)
    >>> model.metadata["damping"]
    {'kind': 'modal', 'damping_ratio': 0.4}
    """
    return standing_model(subject, elastic_modulus=elastic_modulus, damping="modal", damping_ratio=damping_ratio)


def fit_calibration(*, calibration: Calibration | None = None) -> FitResult:
    """Re-run the calibration's fit from its stored set-up (about a second).

    :func:`biodyn_ctrl.fit` of :func:`calibration_build` (preset subject) to
    :func:`calibration_target` at the stored frequencies, magnitude and phase, from the stored
    initial values within the stored bounds. Its standard errors come from the Jacobian with
    the misfit as the noise: they say how closely the 15-mass body can take the target's
    shape, not how well anyone has measured the body.

    Returns
    -------
    FitResult

    Examples
    --------
    >>> result = fit_calibration()
    >>> result.success, round(result.parameters["damping_ratio"], 4), round(result.parameters["elastic_modulus"] / 1e6, 2)
    (True, 0.4744, 10.41)
    """
    from biodyn_ctrl.studies.fitting import fit  # the fit's machinery only where a fit runs

    data = calibration_data() if calibration is None else calibration
    target = calibration_target(data.freqs_hz, calibration=data)
    return fit(
        calibration_build,
        data.freqs_hz,
        target if data.phase else np.abs(target),
        data.parameters,
        quantity="normalised_apparent_mass",
    )


def _data_sets(data: Calibration) -> dict:
    from biodyn_ctrl.studies.published_data import _entry  # the catalogue's entries, without pandas

    return {key: _entry(name) for key, name in data.data_sets.items()}


def _citation(data: Calibration) -> str:
    rows = _data_sets(data)
    return (
        f"{THESIS_CITATION}. Calibrated to the apparent-mass peak band of standing people stated in [1] and to "
        f"the damping ratio of seated people stated in [2]. [1] {rows['peak_frequency']['source']} "
        f"[2] {rows['damping_ratio']['source']}"
    )


def calibration_read_at() -> list[str]:
    """Where the calibrated model's values were read: the thesis, then the targets' data sets' addresses.

    Examples
    --------
    >>> calibration_read_at()[0]
    'the thesis (the seed text of this project)'
    """
    addresses = ["the thesis (the seed text of this project)"]
    for row in _data_sets(calibration_data()).values():
        addresses += [a.strip() for a in row["read at"].split(";") if a.strip() not in addresses]
    return addresses


def calibrated_model(subject: Subject | None = None) -> StandingModel:
    """The standing model to design with: the thesis's 15 masses, stiffness and damping calibrated.

    ``standing_model(subject, elastic_modulus=E, damping="modal", damping_ratio=ζ)`` with the
    fitted ``E`` and ``ζ`` read from :data:`CALIBRATION_FILE` (no fit at run time). For the
    default subject its apparent mass peaks at 5.5 Hz — the centre of the 5–6 Hz stated for
    standing people (Matsumoto & Griffin 2002) — and its fundamental is damped with ζ ≈ 0.475,
    the value stated for **seated** people (Fairley & Griffin 1989; no standing value was
    found). It is calibrated to those two numbers only, through a target curve built from them
    (:func:`calibration_target`), not to a measured curve; above about 10 Hz, and for the
    transmissibility to any segment, nothing was calibrated.

    Parameters
    ----------
    subject : Subject, optional
        Default: the 50th-percentile US male preset (68.44 kg). Another subject gets the stored
        ``E`` and ``ζ`` applied to its own segments, so its resonance follows its masses.

    Returns
    -------
    StandingModel
        A new model each call; ``metadata["calibration"]`` holds the fitted values, their
        standard errors and the file they came from.

    Raises
    ------
    BiodynError
        For a subject that is not a :class:`~biodyn_ctrl.Subject`.

    Examples
    --------
    >>> model = calibrated_model()
    >>> round(model.total_mass, 6), model.n
    (68.44, 15)
    >>> from biodyn_ctrl.dynamics.modes.modal import damped_modes
    >>> round(float(damped_modes(model).damping_ratios[0]), 3)
    0.474
    """
    data = calibration_data()
    model = calibration_build(data.fitted["elastic_modulus"], data.fitted["damping_ratio"], subject)
    model.name = f"calibrated standing model ({model.subject.name})"
    model.source = _citation(data)
    model.metadata = {
        **model.metadata,
        "calibration": {
            "file": CALIBRATION_FILE,
            "parameters": dict(data.fitted),
            "standard_errors": dict(data.standard_errors),
            "targets": {"peak_frequency_hz": data.peak_hz, "damping_ratio": data.damping_ratio},
            "target_is": "a curve built from stated summary numbers, not measured data",
        },
    }
    return model
