"""The calibrated bodies to design with: ``calibrated_model(subject, posture="standing" | "seated")``.

Both are the thesis's 15 segments damped by **dashpots where the springs are**, a damping ratio
per tissue group (:mod:`biodyn_ctrl.body.tissue_damping`), so that their damping matrices have
an entry only where an element joins two masses. Their values are read from data files; nothing
is fitted at run time, and :func:`fit_calibration` re-runs either fit from its stored set-up.

* ``"seated"`` (:mod:`biodyn_ctrl.studies.seated_calibration`): fitted to two measured curves,
  the ISO 5982:2001 mean seat-to-head transmissibility (magnitude and phase) and the normalised
  seat apparent mass of Fairley & Griffin (1989).
* ``"standing"`` (this module, ``biodyn_ctrl/data/calibrated_standing.yaml``): no measured
  curve of the standing body could be read (``docs/models.md``), only the band of its principal
  resonance, 5–6 Hz (Matsumoto & Griffin 2002). So this calibration fits **one** number to that
  **one** claim and takes the rest from the seated calibration:

  - the damping ratios of the trunk's tissues and of the arms, and the ratio of the arms'
    modulus to the body's, are **carried over** from ``calibrated_seated.yaml`` — an assumption
    (the same tissues in both postures), stated, not checked;
  - **one stiffness factor** λ multiplies both moduli (the thesis says the fractions of bone and
    tissue behind E change "from one posture to another", section 4.3.1), found by root-finding
    so that the apparent mass ``F_base / a_base`` peaks at 5.5 Hz, the centre of the band; the
    file also gives the λ that keep the peak inside 5–6 Hz.

  It **cannot claim** the height or width of the peak, the damping of any mode, any
  transmissibility, or anything above about 10 Hz.

``calibrated_model()`` with no arguments is the standing body, as before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from biodyn_ctrl.body.standing import THESIS_CITATION, StandingModel, standing_model
from biodyn_ctrl.body.tissue_damping import with_group_damping
from biodyn_ctrl.errors import BiodynError, InputFileError
from biodyn_ctrl.mapping_files import number, read_mapping
from biodyn_ctrl.studies.seated_calibration import (
    body_settings,
    calibrated_seated_model,
    fit_seated_calibration,
    frequencies_of,
    seated_calibration_data,
    setting,
)

__all__ = [
    "POSTURES",
    "CALIBRATION_FILE",
    "StandingCalibration",
    "StandingFit",
    "read_standing_calibration",
    "standing_calibration_data",
    "standing_body",
    "apparent_mass_peak",
    "fit_standing_calibration",
    "calibrated_standing_model",
    "calibrated_model",
    "calibrated_settings",
    "fit_calibration",
    "calibration_read_at",
]

#: The postures with a calibrated body.
POSTURES = ("standing", "seated")
#: The standing calibration's data file, relative to the package.
CALIBRATION_FILE = "data/calibrated_standing.yaml"
_CARRIED = ("elastic_modulus", "arm_modulus", "tissue_damping_ratio", "arm_damping_ratio")
#: What the standing body is calibrated to, in the words its metadata and docs use.
CLAIM = "apparent-mass peak at 5.5 Hz (the stated band 5-6 Hz) only"


@dataclass(frozen=True)
class StandingCalibration:
    """The contents of :data:`CALIBRATION_FILE`, with what it carries over from the seated one.

    Attributes
    ----------
    peak_hz : float
        The target peak frequency of the apparent mass, Hz (5.5).
    band_hz : tuple of float
        The stated band, Hz (5, 6).
    data_set : str
        The data set stating it.
    bounds : tuple of float
        Of the stiffness factor λ.
    search_hz : numpy.ndarray
        The grid on which the peak is located, Hz.
    carried : dict
        The seated calibration's values used here.
    fitted : dict
        ``{"stiffness_factor": λ, "factor_band": (low, high)}`` (empty before a fit).
    path : Path
    """

    peak_hz: float
    band_hz: tuple
    data_set: str
    bounds: tuple
    search_hz: np.ndarray
    carried: dict
    fitted: dict
    path: Path


def _pair(path, field, value, unit) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise InputFileError(path, field, value, f"must be [low, high] in {unit}")
    low, high = (number(path, f"{field}[{i}]", v, unit) for i, v in enumerate(value))
    if not low < high:
        raise InputFileError(path, field, value, "must be [low, high] with low below high")
    return low, high


def read_standing_calibration(path) -> StandingCalibration:
    """Read and check a standing calibration file (format 2, dashpots by tissue group).

    Raises
    ------
    InputFileError
        Naming the file and the field: a wrong format marker (format 1 was the modal-damping
        calibration this one replaced), a missing entry, text where a number belongs.

    Examples
    --------
    >>> standing_calibration_data().band_hz
    (5.0, 6.0)
    """
    path = Path(path)
    data = read_mapping(path, what="calibration file")
    if data.get("biodyn_ctrl_calibration") != 2:
        raise InputFileError(
            path,
            "biodyn_ctrl_calibration",
            data.get("biodyn_ctrl_calibration"),
            "must be 2 (format 1, the modal-damping calibration, was replaced)",
        )
    band = _pair(path, "targets.peak_frequency.band", setting(path, data, "targets", "peak_frequency", "band"), "Hz")
    peak = number(path, "targets.peak_frequency.value", setting(path, data, "targets", "peak_frequency", "value"), "Hz")
    if not band[0] <= peak <= band[1]:
        raise InputFileError(path, "targets.peak_frequency.value", peak, f"must lie in the band {list(band)} Hz")
    spec = setting(path, data, "fit", "parameters", "stiffness_factor")
    bounds = tuple(number(path, f"fit.parameters.stiffness_factor.{k}", spec.get(k), "") for k in ("lower", "upper"))
    if not 0.0 < bounds[0] < bounds[1]:
        raise InputFileError(path, "fit.parameters.stiffness_factor", bounds, "must be 0 < lower < upper")
    grid = frequencies_of(path, setting(path, data, "fit", "search"), "fit.search")
    names = setting(path, data, "carried_over", "parameters")
    seated = seated_calibration_data()
    if not isinstance(names, list) or sorted(names) != sorted(_CARRIED):
        raise InputFileError(path, "carried_over.parameters", names, f"must be {list(_CARRIED)}")
    fitted = {}
    if setting(path, data, "fitted"):
        factor = setting(path, data, "fitted", "stiffness_factor")
        fitted = {
            "stiffness_factor": number(path, "fitted.stiffness_factor.value", factor.get("value"), ""),
            "factor_band": _pair(
                path, "fitted.stiffness_factor.band_for_5_to_6_hz", factor.get("band_for_5_to_6_hz"), ""
            ),
        }
    data_set = str(setting(path, data, "targets", "peak_frequency", "data_set"))
    carried = {name: seated.fitted[name] for name in _CARRIED} if seated.fitted else {}
    return StandingCalibration(peak, band, data_set, bounds, grid, carried, fitted, path)


@lru_cache(maxsize=1)
def _cached() -> StandingCalibration:
    return read_standing_calibration(Path(str(resources.files("biodyn_ctrl").joinpath(CALIBRATION_FILE))))


def standing_calibration_data() -> StandingCalibration:
    """The standing calibration as stored (with the seated values it carries over)."""
    return _cached()


def standing_body(
    stiffness_factor: float,
    *,
    elastic_modulus: float,
    arm_modulus: float,
    tissue_damping_ratio: float,
    arm_damping_ratio: float,
    subject=None,
) -> StandingModel:
    """The standing body with a dashpot beside every spring and two moduli, both times ``stiffness_factor``.

    Parameters
    ----------
    stiffness_factor : float
        λ, dimensionless, multiplying both moduli.
    elastic_modulus, arm_modulus : float
        ``E`` in Pa of every segment but the arms, and of the upper and lower arms (before λ).
    tissue_damping_ratio, arm_damping_ratio : float
        ζ at 5 Hz of the groups neck, spine, pelvis and legs, and of the arms.
    subject : Subject, optional

    Raises
    ------
    BiodynError
        For a stiffness factor that is not a positive number.

    Examples
    --------
    >>> body = standing_body(5.0, elastic_modulus=1.4e6, arm_modulus=7e5, tissue_damping_ratio=0.3,
    ...                      arm_damping_ratio=0.3)
    >>> body.metadata["damping"]["kind"], len(body.dampers)
    ('group', 16)
    """
    if (
        isinstance(stiffness_factor, bool)
        or not isinstance(stiffness_factor, (int, float))
        or not (math.isfinite(stiffness_factor) and stiffness_factor > 0)
    ):
        raise BiodynError("stiffness_factor", stiffness_factor, "must be a positive number (1 keeps the seated moduli)")
    parameters, ratios = body_settings(
        stiffness_factor * elastic_modulus, stiffness_factor * arm_modulus, tissue_damping_ratio, arm_damping_ratio
    )
    damped = with_group_damping(standing_model(subject, **parameters), ratios)
    damped.metadata = {**damped.metadata, "posture": "standing", "stiffness_factor": float(stiffness_factor)}
    return damped


def apparent_mass_peak(model, search_hz) -> tuple[float, float]:
    """``(frequency in Hz, modulus in kg)`` of the largest apparent mass on a grid, refined.

    The grid's maximum is refined by bounded golden-section search between its neighbours.
    """
    grid = np.asarray(search_hz, dtype=float)
    import scipy.optimize  # the fit's machinery only where a peak is searched, not to build the body

    from biodyn_ctrl.dynamics.frequency_domain.biodynamic import apparent_mass

    values = apparent_mass(model, grid).amplitude("F_base")
    i = int(np.argmax(values))
    low, high = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    best = scipy.optimize.minimize_scalar(
        lambda f: -apparent_mass(model, [f]).amplitude("F_base")[0],
        bounds=(low, high),
        method="bounded",
        options={"xatol": 1e-6},
    )
    return float(best.x), float(-best.fun)


@dataclass(frozen=True)
class StandingFit:
    """The standing calibration's result: the stiffness factor and what it gives.

    Attributes
    ----------
    parameters : dict
        ``{"stiffness_factor": λ}``.
    factor_band : tuple of float
        The λ that put the peak at the band's two ends.
    peak_hz, peak_kg : float
        Where the apparent mass peaks and its modulus there.
    model : StandingModel
    band_hz : tuple of float
        The stated band, Hz.
    """

    parameters: dict
    factor_band: tuple
    peak_hz: float
    peak_kg: float
    model: StandingModel

    @property
    def stiffness_factor(self) -> float:
        return self.parameters["stiffness_factor"]

    def __str__(self) -> str:
        return (
            f"standing: stiffness factor {self.stiffness_factor:.5g} (peak in 5-6 Hz for "
            f"{self.factor_band[0]:.4g}-{self.factor_band[1]:.4g}); apparent-mass peak "
            f"{self.peak_kg:.2f} kg = {self.peak_kg / self.model.total_mass:.3f} x static at {self.peak_hz:.3f} Hz"
        )

    band_hz: tuple = (5.0, 6.0)

    def plot(self, path=None, **options):
        """The apparent mass over the stated band; see :func:`biodyn_ctrl.plots.fit_plots.plot_peak_fit`."""
        from biodyn_ctrl.plots.fit_plots import plot_peak_fit

        return plot_peak_fit(self, self.band_hz, path=path, **options)


def fit_standing_calibration(*, calibration: StandingCalibration | None = None) -> StandingFit:
    """Re-run the standing calibration: the stiffness factor that puts the apparent-mass peak at 5.5 Hz.

    Raises
    ------
    BiodynError
        When no factor within the bounds places the peak there.
    """
    data = standing_calibration_data() if calibration is None else calibration

    def peak_at(log_factor: float) -> float:
        return apparent_mass_peak(standing_body(10.0**log_factor, **data.carried), data.search_hz)[0]

    low, high = (math.log10(b) for b in data.bounds)

    import scipy.optimize

    def root(target: float) -> float:
        try:
            return 10.0 ** scipy.optimize.brentq(lambda u: peak_at(u) - target, low, high, xtol=1e-10)
        except ValueError:
            raise BiodynError(
                "stiffness_factor", data.bounds, f"no factor in these bounds puts the peak at {target} Hz"
            ) from None

    factor = root(data.peak_hz)
    band = (root(data.band_hz[0]), root(data.band_hz[1]))
    model = standing_body(factor, **data.carried)
    frequency, height = apparent_mass_peak(model, data.search_hz)
    return StandingFit({"stiffness_factor": factor}, band, frequency, height, model, data.band_hz)


def calibrated_standing_model(subject=None) -> StandingModel:
    """The standing body to design with: dashpots by tissue group, the stored moduli and ratios.

    Examples
    --------
    >>> body = calibrated_standing_model()
    >>> body.metadata["calibration"]["claims"]
    'apparent-mass peak at 5.5 Hz (the stated band 5-6 Hz) only'
    """
    data = standing_calibration_data()
    if not data.fitted or not data.carried:
        raise InputFileError(data.path, "fitted", None, "holds no fit yet; run tools/make_calibration.py")
    model = standing_body(data.fitted["stiffness_factor"], **data.carried, subject=subject)
    model.name = f"calibrated standing model ({model.subject.name})"
    model.source = (
        f"{THESIS_CITATION}. Stiffness fitted to the apparent-mass peak band of standing people "
        "(Matsumoto & Griffin 2002); damping carried over from the seated calibration (ISO 5982:2001 "
        "seat-to-head transmissibility, Fairley & Griffin 1989 apparent mass)"
    )
    model.metadata = {
        **model.metadata,
        "calibration": {
            "file": CALIBRATION_FILE,
            "stiffness_factor": data.fitted["stiffness_factor"],
            "carried_over": dict(data.carried),
            "claims": CLAIM,
        },
    }
    return model


def _check_posture(posture) -> str:
    if not isinstance(posture, str) or posture not in POSTURES:
        raise BiodynError("posture", posture, f"unknown; the postures with a calibrated body are {list(POSTURES)}")
    return posture


def calibrated_model(subject=None, *, posture: str = "standing"):
    """The calibrated body to design with, in a posture.

    Parameters
    ----------
    subject : Subject, optional
        Default: the 50th-percentile US male preset (68.44 kg); another subject gets the stored
        moduli and damping ratios applied to its own segments.
    posture : {"standing", "seated"}
        ``"standing"`` (default): the apparent mass peaks at 5.5 Hz, the centre of the stated
        5–6 Hz, and nothing else is claimed; ``"seated"``: fitted to the ISO 5982 mean
        seat-to-head transmissibility and Fairley & Griffin's apparent mass, on a rigid seat
        with the feet on a footrest moving with it, no backrest.

    Returns
    -------
    StandingModel or SeatedModel
        A new model each call, damped by dashpots beside its springs;
        ``metadata["calibration"]`` says what it is calibrated to and where the values are.

    Raises
    ------
    BiodynError
        For an unknown posture (the message lists them) or a bad subject.

    Examples
    --------
    >>> calibrated_model(posture="seated").metadata["posture"]
    'seated'
    >>> calibrated_model(posture="lying")
    Traceback (most recent call last):
    ...
    biodyn_ctrl.errors.BiodynError: posture = 'lying': unknown; the postures with a calibrated body are ['standing', 'seated']
    """
    if _check_posture(posture) == "seated":
        return calibrated_seated_model(subject)
    return calibrated_standing_model(subject)


def calibrated_settings(posture: str = "standing") -> tuple[dict, dict]:
    """What :func:`calibrated_model` applies to every subject's segments: segment parameters and group ratios.

    The same for every subject, so a population builds many calibrated bodies from one pair
    (:mod:`biodyn_ctrl.studies.population_bodies`).

    Returns
    -------
    parameters : dict
        Fields of :class:`~biodyn_ctrl.body.segments.SegmentParameters` (moduli in Pa).
    ratios : dict
        ζ at 5 Hz of each tissue group (:mod:`biodyn_ctrl.body.tissue_damping`).

    Raises
    ------
    BiodynError
        For an unknown posture; :class:`InputFileError` for a calibration file without a fit.

    Examples
    --------
    >>> parameters, ratios = calibrated_settings("seated")
    >>> sorted(parameters), sorted(ratios)
    (['elastic_modulus', 'moduli'], ['arms', 'legs', 'neck', 'pelvis', 'spine'])
    """
    if _check_posture(posture) == "seated":
        data = seated_calibration_data()
        values = {k: v for k, v in data.fitted.items() if k != "sprung_fraction"}
        if not values:
            raise InputFileError(data.path, "fitted", None, "holds no fit yet; run tools/make_calibration.py")
        return body_settings(**values)
    data = standing_calibration_data()
    if not data.fitted or not data.carried:
        raise InputFileError(data.path, "fitted", None, "holds no fit yet; run tools/make_calibration.py")
    factor = data.fitted["stiffness_factor"]
    carried = data.carried
    return body_settings(
        factor * carried["elastic_modulus"],
        factor * carried["arm_modulus"],
        carried["tissue_damping_ratio"],
        carried["arm_damping_ratio"],
    )


def fit_calibration(posture: str = "standing"):
    """Re-run a posture's calibration from its stored set-up (about a second each).

    Returns
    -------
    StandingFit or JointFitResult
        ``"standing"``: the stiffness factor and the peak it gives; ``"seated"``: the joint fit
        of the two curves (:func:`~biodyn_ctrl.fit_targets`).

    Raises
    ------
    BiodynError
        For an unknown posture.
    """
    if _check_posture(posture) == "seated":
        return fit_seated_calibration()
    return fit_standing_calibration()


def calibration_read_at(posture: str = "standing") -> list[str]:
    """Where a calibrated body's values were read: the thesis, then its targets' data sets' addresses.

    Examples
    --------
    >>> calibration_read_at()[0]
    'the thesis (the seed text of this project)'
    """
    from biodyn_ctrl.studies.published_data import measured_data

    sets = list(seated_calibration_data().data_sets.values())
    if _check_posture(posture) == "standing":
        sets = [standing_calibration_data().data_set, *sets]
    table = measured_data().set_index("name")
    addresses = ["the thesis (the seed text of this project)"]
    for name in sets:
        addresses += [a.strip() for a in table.loc[name, "read at"].split(";") if a.strip() not in addresses]
    return addresses
