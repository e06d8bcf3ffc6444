"""biodyn_ctrl: the standing and seated human body as a vibrating spring-mass-damper system.

The public API is deliberately narrow: the names below, at the top level. Everything else
lives in the subpackages, which a reader meets in the order data flows through them:

* :mod:`biodyn_ctrl.body` -- the body as a mechanical network (subjects, segments,
  :class:`LumpedModel`, the standing model);
* :mod:`biodyn_ctrl.dynamics` -- the network as python-control systems: state space,
  frequency responses, modes, transfer-function files, time responses;
* :mod:`biodyn_ctrl.exposure` -- vibration as the standards judge it (weightings, metrics,
  verdicts), knowing nothing of the body;
* :mod:`biodyn_ctrl.reproduction` -- the thesis's tables and its Chapter 7 report;
* :mod:`biodyn_ctrl.plots` -- every figure; :mod:`biodyn_ctrl.cli` -- the command line.

Frequencies are in Hz at this level; python-control works in rad/s inside. The names are
imported on first use, so ``import biodyn_ctrl`` is cheap and loads python-control, SciPy
and Matplotlib only when a function needs them.

Examples
--------
>>> import biodyn_ctrl as bd
>>> body = bd.standing_model()
>>> body.dofs[:3]
('head', 'neck', 'upper_torso')
>>> system = body.to_statespace(inputs=["F_feet"], outputs=["a_head"])
>>> system.input_labels, system.output_labels
(['F_feet'], ['a_head'])
>>> bd.frequency_response(body, [2.0], outputs="a_head").inputs  # no inputs named: the platform
('a_base',)
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

__version__ = "0.1.0"

#: Each public name and the module (relative to the package) that defines it.
_API = {
    # errors
    "BiodynError": "errors",
    "InputFileError": "errors",
    "SubjectFileError": "errors",  # the former name of InputFileError, the same class
    # the model
    "Subject": "body.anthropometry",
    "SegmentParameters": "body.segments",
    "body_segments": "body.segments",
    "LumpedModel": "body.network",
    "standing_model": "body.standing",
    "thesis_model": "body.standing",
    "seated_model": "body.seated",
    "model_library": "studies.library",
    "published_model": "studies.library",
    "measured_data": "studies.published_data",
    "measured_summary": "studies.published_data",
    "scaled_model": "body.scaling",
    "calibrated_model": "studies.calibration",
    "fit_calibration": "studies.calibration",
    "compare_tables": "reproduction.model_tables",
    # populations
    "population": "studies.populations",
    "population_summary": "studies.populations",
    "AnthropometricDistribution": "body.stacks.distributions",
    "LogNormal": "body.stacks.distributions",
    "Uniform": "body.stacks.distributions",
    "plot_population": "plots.population_plots",
    # control systems
    "to_statespace": "dynamics.systems",
    "signal_units": "dynamics.systems",
    "natural_frequencies": "body.normal_modes",
    "normal_modes": "body.normal_modes",
    "damped_modes": "dynamics.modes.modal",
    "effective_modal_mass": "body.normal_modes",
    "frequency_response": "dynamics.frequency_domain.responses",
    "frequency_grid": "dynamics.frequency_domain.grids",
    "matrix_inverse_response": "dynamics.frequency_domain.responses",
    "statespace_response": "dynamics.frequency_domain.responses",
    "force_response": "dynamics.frequency_domain.responses",
    "FrequencyResponse": "dynamics.frequency_domain.result",
    "apparent_mass": "dynamics.frequency_domain.biodynamic",
    "transmissibility": "dynamics.frequency_domain.biodynamic",
    "driving_point_impedance": "dynamics.frequency_domain.biodynamic",
    "absorbed_power": "dynamics.frequency_domain.biodynamic",
    "fit": "studies.fitting",
    "FitResult": "studies.fitting",
    "FitWarning": "studies.fitting",
    "fit_targets": "studies.joint_fit",
    "FitTarget": "studies.joint_fit",
    "JointFitResult": "studies.joint_fit",
    "read_measured": "dynamics.files.measured_files",
    "MeasuredData": "dynamics.files.measured_files",
    "bode": "plots.frequency_plots",
    "channel_tf": "dynamics.frequency_domain.channels",
    "ChannelTF": "dynamics.frequency_domain.channels",
    "CoefficientPrecisionWarning": "dynamics.frequency_domain.channels",
    "export": "dynamics.files.tf_files",
    "read_json": "dynamics.files.tf_files",
    "read_mat": "dynamics.files.tf_files",
    # Chapter 7
    "HalfPower": "dynamics.frequency_domain.half_power",
    "half_power_damping": "dynamics.frequency_domain.half_power",
    "whole_body_rms": "reproduction.whole_body",
    "build_report": "reproduction.report",
    # exposure
    "weighting": "exposure.weightings",
    "digital_weighting": "exposure.weightings",
    "apply_weighting": "exposure.weightings",
    "evaluate": "exposure.metrics",
    "evaluate_axes": "exposure.axes",
    "daily_exposure": "exposure.daily",
    "read_signal": "exposure.records.signal_files",
    "write_exposure_report": "plots.exposure_report",
    "simulate": "dynamics.time_domain.simulation",
    "minimum_sample_rate": "dynamics.time_domain.residualisation",
    "ResidualisationWarning": "dynamics.time_domain.residualisation",
    "simulate_blocks": "dynamics.time_domain.streaming",
    "write_response": "dynamics.time_domain.streaming",
    # block diagrams, isolation, reduced models, mode shapes
    "isolator": "design.blocks",
    "seat": "design.blocks",
    "actuator": "design.blocks",
    "sensor": "design.blocks",
    "connect": "design.wiring",
    "mount": "design.mounting",
    "seat_value": "design.seat_rating",
    "flat_psd": "design.seat_rating",
    "record_from_psd": "exposure.spectra",
    "active_isolation": "design.isolation_design",
    "reduce": "design.reduction",
    "sagittal_model": "body.sagittal",
    "plot_modes": "plots.mode_plots",
    "animate_mode": "plots.mode_plots",
}

__all__ = list(_API)

#: The subpackages, reachable as attributes (``bd.dynamics.modal``) once imported.
_SUBPACKAGES = (
    "body",
    "dynamics",
    "design",
    "studies",
    "signals",
    "mapping_files",
    "exposure",
    "reproduction",
    "plots",
    "cli",
    "errors",
    "validation",
)


def __getattr__(name: str):
    """Import a public name (or a subpackage) on first use (PEP 562)."""
    if name in _API:
        value = getattr(importlib.import_module(f".{_API[name]}", __name__), name)
        globals()[name] = value  # later look-ups skip this function
        return value
    if name in _SUBPACKAGES:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'biodyn_ctrl' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*__all__, *_SUBPACKAGES, "__version__"])


if TYPE_CHECKING:  # static analysers and IDEs see ordinary imports
    from biodyn_ctrl.body.anthropometry import Subject
    from biodyn_ctrl.body.network import LumpedModel
    from biodyn_ctrl.body.normal_modes import effective_modal_mass, natural_frequencies, normal_modes
    from biodyn_ctrl.body.sagittal import sagittal_model
    from biodyn_ctrl.body.scaling import scaled_model
    from biodyn_ctrl.body.seated import seated_model
    from biodyn_ctrl.body.segments import SegmentParameters, body_segments
    from biodyn_ctrl.body.stacks.distributions import AnthropometricDistribution, LogNormal, Uniform
    from biodyn_ctrl.body.standing import standing_model, thesis_model
    from biodyn_ctrl.design.blocks import actuator, isolator, seat, sensor
    from biodyn_ctrl.design.isolation_design import active_isolation
    from biodyn_ctrl.design.mounting import mount
    from biodyn_ctrl.design.reduction import reduce
    from biodyn_ctrl.design.seat_rating import flat_psd, seat_value
    from biodyn_ctrl.design.wiring import connect
    from biodyn_ctrl.dynamics.files.measured_files import MeasuredData, read_measured
    from biodyn_ctrl.dynamics.files.tf_files import export, read_json, read_mat
    from biodyn_ctrl.dynamics.frequency_domain.biodynamic import (
        absorbed_power,
        apparent_mass,
        driving_point_impedance,
        transmissibility,
    )
    from biodyn_ctrl.dynamics.frequency_domain.channels import ChannelTF, CoefficientPrecisionWarning, channel_tf
    from biodyn_ctrl.dynamics.frequency_domain.grids import frequency_grid
    from biodyn_ctrl.dynamics.frequency_domain.half_power import HalfPower, half_power_damping
    from biodyn_ctrl.dynamics.frequency_domain.responses import (
        force_response,
        frequency_response,
        matrix_inverse_response,
        statespace_response,
    )
    from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse
    from biodyn_ctrl.dynamics.modes.modal import damped_modes
    from biodyn_ctrl.dynamics.systems import signal_units, to_statespace
    from biodyn_ctrl.dynamics.time_domain.residualisation import ResidualisationWarning, minimum_sample_rate
    from biodyn_ctrl.dynamics.time_domain.simulation import simulate
    from biodyn_ctrl.dynamics.time_domain.streaming import simulate_blocks, write_response
    from biodyn_ctrl.errors import BiodynError, InputFileError, SubjectFileError
    from biodyn_ctrl.exposure.axes import evaluate_axes
    from biodyn_ctrl.exposure.daily import daily_exposure
    from biodyn_ctrl.exposure.metrics import evaluate
    from biodyn_ctrl.exposure.records.signal_files import read_signal
    from biodyn_ctrl.exposure.spectra import record_from_psd
    from biodyn_ctrl.exposure.weightings import apply_weighting, digital_weighting, weighting
    from biodyn_ctrl.plots.exposure_report import write_exposure_report
    from biodyn_ctrl.plots.frequency_plots import bode
    from biodyn_ctrl.plots.mode_plots import animate_mode, plot_modes
    from biodyn_ctrl.plots.population_plots import plot_population
    from biodyn_ctrl.reproduction.model_tables import compare_tables
    from biodyn_ctrl.reproduction.report import build_report
    from biodyn_ctrl.reproduction.whole_body import whole_body_rms
    from biodyn_ctrl.studies.calibration import calibrated_model, fit_calibration
    from biodyn_ctrl.studies.fitting import FitResult, FitWarning, fit
    from biodyn_ctrl.studies.joint_fit import FitTarget, JointFitResult, fit_targets
    from biodyn_ctrl.studies.library import model_library, published_model
    from biodyn_ctrl.studies.populations import population, population_summary
    from biodyn_ctrl.studies.published_data import measured_data, measured_summary
