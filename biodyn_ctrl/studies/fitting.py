"""Fitting a model's parameters to a measured apparent mass, transmissibility or impedance.

:func:`fit` adjusts the named parameters of ``build(**values) -> LumpedModel`` so that the
model's response matches measured data, by bounded nonlinear least squares
(:func:`scipy.optimize.least_squares`, trust-region reflective) on *relative* residuals:

* complex data ``Y`` (magnitude and phase): ``r = (H − Y) / |Y|``, real and imaginary parts;
* magnitude-only data: ``r = (|H| − |Y|) / |Y|`` — only magnitudes are fitted;

times the optional ``weights``. A parameter whose bounds span a decade or more (both
positive) is fitted as ``log10`` of its value; the others as ``(p − lower)/(upper − lower)``,
so that every internal variable is of order one.

Uncertainties come from the Jacobian ``J`` of the residuals at the solution (in the internal
variables): ``cov = s² (JᵀJ)⁻¹`` with ``s² = Σr²/(m − p)`` (m residuals, p parameters), carried
to the parameters by the derivative of the scaling (the delta method). They assume the
relative errors are independent with equal spread; :attr:`FitResult.correlation` shows which
parameters the data cannot tell apart.

A fit that stops without meeting a convergence criterion, or ends on a bound, is returned
with :attr:`FitResult.success` False (or :attr:`FitResult.at_bounds` set) and a
:class:`FitWarning`; it is never reported as converged. Bad input — too few points, NaN or
negative magnitudes, frequencies that do not increase, bounds that do not contain the initial
value, a ``build`` that raises or returns something else than a model — raises
:class:`~biodyn_ctrl.errors.BiodynError` before the optimisation starts.

Each evaluation builds the model and computes the response at every frequency at once
(:mod:`biodyn_ctrl.dynamics.frequency_domain.biodynamic`, state space, no loop over frequencies);
``benchmarks/bench_fit.py`` measures it.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from biodyn_ctrl.body.elements import is_model
from biodyn_ctrl.dynamics.files.measured_files import QUANTITY_WORDS, quantity_key
from biodyn_ctrl.dynamics.frequency_domain.biodynamic import (
    apparent_mass,
    driving_point_impedance,
    segment_of,
    transmissibility,
)
from biodyn_ctrl.dynamics.frequency_domain.result import FrequencyResponse
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.studies.least_squares import LOG_SPAN, ParameterScaling, estimate, parameter_table, solve
from biodyn_ctrl.validation import is_whole_number

__all__ = ["FitWarning", "FitResult", "fit", "quantity_response", "check_parameters", "check_data", "LOG_SPAN"]


class FitWarning(UserWarning):
    """A fit that did not converge, ended on a bound, or cannot tell its parameters apart."""


def quantity_response(
    model, freqs_hz, quantity: str = "apparent_mass", output: str | None = None
) -> tuple[FrequencyResponse, str]:
    """A model's named biodynamic response and the name of its signal.

    Parameters
    ----------
    model : LumpedModel
        The model on a vibrating platform.
    freqs_hz : array_like
        Frequencies in Hz.
    quantity : str
        ``"apparent_mass"`` (kg), ``"normalised_apparent_mass"`` (1), ``"transmissibility"``
        (1, to ``output``) or ``"driving_point_impedance"`` (N·s/m).
    output : str, optional
        The segment of a transmissibility (default ``"head"``), or the signal of its
        acceleration (``"a_head"``); not for the other quantities.

    Returns
    -------
    tuple
        ``(FrequencyResponse, signal)``, e.g. ``(…, "F_base")`` or ``(…, "a_head")``.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 4.0)])
    >>> frf, signal = quantity_response(osc, [0.0], "apparent_mass")
    >>> signal, round(float(frf.amplitude(signal)[0]), 12), frf.unit(signal)
    ('F_base', 2.0, 'kg')
    """
    key = quantity_key(quantity)
    if key != "transmissibility" and output is not None:
        raise BiodynError("output", output, f"names the segment of a transmissibility; {key} has none")
    if key == "transmissibility":
        frf = transmissibility(model, freqs_hz, to=segment_of(model, "head" if output is None else output, "output"))
        return frf, frf.outputs[0]
    if key == "driving_point_impedance":
        return driving_point_impedance(model, freqs_hz), "F_base"
    return apparent_mass(model, freqs_hz, normalized=key == "normalised_apparent_mass"), "F_base"


@dataclass(frozen=True)
class FitResult:
    """The outcome of :func:`fit`: parameters, their uncertainties, the fitted model and curve.

    Attributes
    ----------
    parameters : dict
        The fitted value of each parameter (in the units ``build`` takes).
    standard_errors : dict
        One standard error per parameter, same units (inf where the data cannot fix it).
    correlation : pandas.DataFrame
        Correlation of the parameter estimates (1 on the diagonal).
    model : LumpedModel
        ``build(**parameters)``; its ``metadata["fit"]`` records the fit.
    curve : FrequencyResponse
        The fitted model's response at the measured frequencies.
    freqs_hz : numpy.ndarray
        The measured frequencies, Hz.
    measured : numpy.ndarray
        The measured values (complex, or real magnitudes), in the quantity's unit.
    quantity, output, signal : str
        What was fitted (``"apparent_mass"`` …), the transmissibility's segment (or None) and
        the response's signal (``"F_base"``, ``"a_head"``).
    residuals : numpy.ndarray
        Relative residual at each frequency: ``(H − Y)/|Y|`` (complex) or ``(|H| − |Y|)/|Y|``.
    residual_rms : float
        Root mean square of ``|residuals|`` (relative; 0.02 is 2 %).
    success : bool
        Whether the optimiser met a convergence criterion.
    status : int
        :func:`scipy.optimize.least_squares` status (0: evaluations exhausted; 1-4 converged).
    message : str
        Why the optimiser stopped, and any warning about the result.
    nfev : int
        Number of residual evaluations (each one model built and evaluated), Jacobians excluded.
    initial, bounds : dict
        The starting values and ``(lower, upper)`` of each parameter.
    scales : dict
        ``"log"`` or ``"linear"``: how each parameter was varied.
    at_bounds : tuple of str
        Parameters that ended on a bound (their standard errors mean little).
    """

    parameters: dict
    standard_errors: dict
    correlation: pd.DataFrame
    model: object
    curve: FrequencyResponse
    freqs_hz: np.ndarray
    measured: np.ndarray
    quantity: str
    output: str | None
    signal: str
    residuals: np.ndarray
    residual_rms: float
    success: bool
    status: int
    message: str
    nfev: int
    initial: dict = field(default_factory=dict)
    bounds: dict = field(default_factory=dict)
    scales: dict = field(default_factory=dict)
    at_bounds: tuple = ()

    @property
    def has_phase(self) -> bool:
        """True when complex data (magnitude and phase) were fitted."""
        return bool(np.iscomplexobj(self.measured))

    @property
    def unit(self) -> str:
        """The unit of the fitted quantity (``"kg"``, ``"1"``, ``"N s/m"``)."""
        return QUANTITY_WORDS[self.quantity][1]

    def fitted(self, freqs_hz) -> FrequencyResponse:
        """The fitted model's response at other frequencies (Hz), e.g. a fine grid for a plot."""
        return quantity_response(self.model, freqs_hz, self.quantity, self.output)[0]

    def table(self) -> pd.DataFrame:
        """One row per parameter: value, standard error (also in %), initial value, bounds, scale.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> build = lambda k: LumpedModel({"m": 1.0}, [("m", "ground", k)], [("m", "ground", 5.0)])
        >>> f = np.linspace(1, 5, 9)
        >>> data = quantity_response(build(400.0), f)[0].complex("F_base")
        >>> fit(build, f, data, {"k": (300.0, 100.0, 2000.0)}).table().columns.tolist()[:3]
        ['parameter', 'value', 'standard error']
        """
        return parameter_table(self)

    def summary(self) -> str:
        """A few lines for a reader: what was fitted, whether it converged, the parameters."""
        words, unit = QUANTITY_WORDS[self.quantity]
        what = f"{words}{'' if self.output is None else ' to the ' + self.output} ({unit})"
        data = "magnitude and phase" if self.has_phase else "magnitude only"
        state = "converged" if self.success else "DID NOT CONVERGE"
        lines = [
            f"Fit of {what} to {len(self.freqs_hz)} points ({data}): {state} after {self.nfev} evaluations",
            f"  {self.message}",
            self.table().to_string(index=False, float_format=lambda v: f"{v:.5g}"),
            f"residual r.m.s. {100 * self.residual_rms:.3g} % (relative)",
        ]
        if len(self.parameters) > 1:
            lines += ["correlation of the estimates:", self.correlation.to_string(float_format=lambda v: f"{v:.3f}")]
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.summary()

    def record(self) -> dict:
        """The fit in plain values, as kept in ``model.metadata["fit"]`` and model files."""
        return {
            "quantity": self.quantity,
            "output": self.output,
            "points": int(len(self.freqs_hz)),
            "phase": self.has_phase,
            "parameters": {k: float(v) for k, v in self.parameters.items()},
            "standard_errors": {k: float(v) for k, v in self.standard_errors.items()},
            "residual_rms": float(self.residual_rms),
            "success": bool(self.success),
            "evaluations": int(self.nfev),
            "message": self.message,
        }

    def to_file(self, path, *, data_source: str = "", force: bool = False):
        """Write the fitted model to a YAML or JSON model file, the fit recorded in its metadata.

        Parameters
        ----------
        path : str or Path
            ``.yaml``, ``.yml`` or ``.json``.
        data_source : str, optional
            Where the measured data came from (a file, a citation), kept in the record.
        force : bool
            Write even a fit that did not converge (otherwise refused).

        Returns
        -------
        Path

        Raises
        ------
        BiodynError
            For a fit that did not converge (unless ``force``), or a file that cannot be written.
        """
        if not self.success and not force:
            raise BiodynError("fit", self.message, "did not converge; the model is not written (force=True writes it)")
        record = self.record()
        if data_source:
            record["data"] = str(data_source)
        self.model.metadata = {**self.model.metadata, "fit": record}
        return self.model.to_file(path)

    def plot(self, path=None, **options):
        """Measured against fitted: magnitude, and phase where measured; see :func:`biodyn_ctrl.plots.fit_plots.plot_fit`."""
        from biodyn_ctrl.plots.fit_plots import plot_fit

        return plot_fit(self, path=path, **options)


# ---------------------------------------------------------------------------- checks
def check_parameters(parameters) -> dict[str, tuple[float, float, float]]:
    """``{name: (initial, lower, upper)}`` as floats, checked as :func:`fit` checks them (raises BiodynError)."""
    if not isinstance(parameters, Mapping) or not parameters:
        raise BiodynError(
            "parameters",
            parameters,
            "give a mapping {name: (initial, lower, upper)}, e.g. {'elastic_modulus': (1e6, 1e5, 1e8)}",
        )
    checked = {}
    for name, spec in parameters.items():
        if not isinstance(name, str) or not name.isidentifier():
            raise BiodynError("parameters", name, "a parameter name must be a keyword of build, e.g. 'clearance'")
        if isinstance(spec, (str, bytes)) or not hasattr(spec, "__len__") or len(spec) != 3:
            raise BiodynError(
                f"parameters[{name!r}]", spec, "must be (initial, lower, upper): finite bounds around the initial value"
            )
        values = []
        for part, value in zip(("initial", "lower", "upper"), spec):
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, float, np.integer, np.floating))
                or not math.isfinite(float(value))
            ):
                raise BiodynError(
                    f"parameters[{name!r}] {part}", value, "must be a finite number (every parameter needs bounds)"
                )
            values.append(float(value))
        initial, lower, upper = values
        if not lower < upper:
            raise BiodynError(f"parameters[{name!r}]", tuple(spec), "the lower bound must be below the upper bound")
        if not lower <= initial <= upper:
            raise BiodynError(
                f"parameters[{name!r}]", tuple(spec), f"the initial value {initial:g} is outside [{lower:g}, {upper:g}]"
            )
        checked[name] = (initial, lower, upper)
    return checked


def check_data(freqs_hz, measured, weights, n_parameters: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frequencies, values and weights as arrays, checked as :func:`fit` checks them (raises BiodynError)."""
    freqs = np.asarray(freqs_hz, dtype=float) if not isinstance(freqs_hz, (str, bytes)) else np.array([np.nan])
    if freqs.ndim != 1 or freqs.size == 0:
        raise BiodynError("freqs_hz", freqs_hz, "must be a 1-D sequence of frequencies in Hz")
    if not np.all(np.isfinite(freqs)) or np.any(freqs < 0):
        raise BiodynError("freqs_hz", freqs_hz, "frequencies must be finite and not negative (Hz)")
    if np.any(np.diff(freqs) <= 0):
        i = int(np.argmax(np.diff(freqs) <= 0)) + 1
        raise BiodynError("freqs_hz", float(freqs[i]), f"frequencies must increase strictly; point {i} does not")
    try:
        values = np.asarray(measured)
        values = values.astype(complex if np.iscomplexobj(values) else float)
    except (TypeError, ValueError):
        raise BiodynError("measured", measured, "must be numbers: complex values, or positive magnitudes") from None
    if values.shape != freqs.shape:
        raise BiodynError("measured", f"{values.size} values", f"give one value per frequency ({freqs.size})")
    if not np.all(np.isfinite(values)):
        i = int(np.argmax(~np.isfinite(values)))
        raise BiodynError("measured", f"point {i}: {values[i]}", "every value must be finite (no NaN or inf)")
    if np.iscomplexobj(values):
        if np.any(values == 0):
            raise BiodynError(
                "measured",
                f"point {int(np.argmax(values == 0))}: 0",
                "a zero value has no relative error; leave it out",
            )
    elif np.any(values <= 0):
        i = int(np.argmax(values <= 0))
        raise BiodynError(
            "measured",
            f"point {i}: {values[i]}",
            "magnitude-only data must be positive; give complex values to fit a phase",
        )
    if weights is None:
        w = np.ones_like(freqs)
    else:
        w = np.asarray(weights, dtype=float)
        if w.shape != freqs.shape or not np.all(np.isfinite(w)) or np.any(w < 0):
            raise BiodynError("weights", weights, f"give one finite, non-negative weight per frequency ({freqs.size})")
    points = int(np.count_nonzero(w))
    if points <= n_parameters:
        raise BiodynError(
            "measured",
            f"{points} points",
            f"fewer points than needed: {n_parameters} parameters need at "
            f"least {n_parameters + 1} points (with non-zero weight)",
        )
    return freqs, values, w


# ---------------------------------------------------------------------------- the fit
class _Problem:
    """The residuals of one evaluation: the model built, its response, relative to the data."""

    def __init__(self, build, freqs, measured, weights, specs, quantity, output):
        self.build, self.freqs, self.measured, self.weights = build, freqs, measured, weights
        self.quantity, self.output = quantity, output
        self.scaling = ParameterScaling(specs)
        self.scale = np.abs(measured)

    def model(self, values: dict):
        try:
            model = self.build(**values)
        except Exception as exc:  # the user's build: report what it was given and what it said
            raise BiodynError("build", values, f"raised {type(exc).__name__}: {exc}") from exc
        if not is_model(model):
            raise BiodynError("build", values, f"returned {type(model).__name__}, not a LumpedModel")
        return model

    def response(self, values: dict):
        model = self.model(values)
        frf, signal = quantity_response(model, self.freqs, self.quantity, self.output)
        h = frf.complex(signal)
        if not np.all(np.isfinite(h)):
            raise BiodynError("build", values, "gives a model whose response is not finite at the measured frequencies")
        return model, frf, signal, h

    def relative(self, h: np.ndarray) -> np.ndarray:
        if np.iscomplexobj(self.measured):
            return (h - self.measured) / self.scale
        return (np.abs(h) - self.measured) / self.scale

    def residuals(self, values: dict) -> np.ndarray:
        r = self.relative(self.response(values)[3]) * self.weights
        return np.concatenate([r.real, r.imag]) if np.iscomplexobj(r) else r


def fit(
    build: Callable,
    freqs_hz,
    measured,
    parameters: Mapping,
    *,
    quantity: str = "apparent_mass",
    output: str | None = None,
    weights=None,
    max_evaluations: int | None = None,
) -> FitResult:
    """Fit the named parameters of ``build`` to a measured biodynamic response.

    Parameters
    ----------
    build : callable
        ``build(**values)`` returns a :class:`~biodyn_ctrl.LumpedModel`, e.g.
        :func:`biodyn_ctrl.standing_model` (its parameters ``elastic_modulus``,
        ``clearance``, ``damping_ratio`` …) or ``functools.partial(bd.scaled_model, model)``.
    freqs_hz : array_like
        The measured frequencies in Hz, strictly increasing.
    measured : array_like
        Complex values (magnitude and phase), or positive magnitudes (then only the
        magnitude is fitted), in the quantity's unit: kg, 1 or N·s/m.
    parameters : mapping
        ``{name: (initial, lower, upper)}``, finite bounds containing the initial value.
    quantity : str
        ``"apparent_mass"`` (``F_base/a_base``, kg), ``"normalised_apparent_mass"`` (1),
        ``"transmissibility"`` (absolute acceleration of ``output`` over ``a_base``, 1) or
        ``"driving_point_impedance"`` (N·s/m); hyphens for underscores are accepted.
    output : str, optional
        The segment of a transmissibility (``"head"``, the default) or the signal of its
        acceleration (``"a_head"``); the result names the segment.
    weights : array_like, optional
        One non-negative weight per frequency multiplying its relative residual (0 leaves
        the point out); default 1.
    max_evaluations : int, optional
        Stop after this many evaluations (default: scipy's, 100 per parameter).

    Returns
    -------
    FitResult

    Raises
    ------
    BiodynError
        Before any optimisation: bad or too few data, bad parameters or bounds, an unknown
        quantity or segment, a ``build`` that raises or returns something else.

    Warns
    -----
    FitWarning
        When the fit did not converge, ends on a bound, or cannot determine a parameter.

    Examples
    --------
    A 1-dof body on a spring and dashpot, its stiffness and damping recovered from its
    own apparent mass:

    >>> from biodyn_ctrl import LumpedModel
    >>> def body(k, c):
    ...     return LumpedModel({"m": 60.0}, [("m", "ground", k)], [("m", "ground", c)])
    >>> f = np.linspace(1.0, 15.0, 30)
    >>> data = quantity_response(body(5e4, 1200.0), f)[0].complex("F_base")
    >>> result = fit(body, f, data, {"k": (2e4, 1e3, 1e6), "c": (500.0, 10.0, 1e4)})
    >>> result.success, round(result.parameters["k"]), round(result.parameters["c"], 3)
    (True, 50000, 1200.0)
    """
    specs = check_parameters(parameters)
    key = quantity_key(quantity)
    freqs, values, w = check_data(freqs_hz, measured, weights, len(specs))
    if not callable(build):
        raise BiodynError("build", build, "must be a function build(**values) returning a LumpedModel")
    if max_evaluations is not None and (not is_whole_number(max_evaluations) or max_evaluations < 1):
        raise BiodynError("max_evaluations", max_evaluations, "must be a positive whole number")
    if key == "transmissibility" and output is None:
        output = "head"
    problem = _Problem(build, freqs, values, w, specs, key, output)
    signal = problem.response({name: spec[0] for name, spec in specs.items()})[2]  # the initial model must build
    if key == "transmissibility":
        problem.output = signal[2:]  # the segment, also for output="a_head"
    solution = solve(problem.residuals, problem.scaling, max_evaluations)
    return _result(problem, solution, specs)


def _result(problem: _Problem, solution, specs) -> FitResult:
    found = estimate(solution, problem.scaling)
    model, curve, signal, h = problem.response(found.values)
    relative = problem.relative(h)
    if not found.clean:
        warnings.warn("fit: " + "; ".join(found.notes), FitWarning, stacklevel=3)
    result = FitResult(
        parameters=found.values,
        standard_errors=found.standard_errors,
        correlation=found.correlation,
        model=model,
        curve=curve,
        freqs_hz=problem.freqs,
        measured=problem.measured,
        quantity=problem.quantity,
        output=problem.output,
        signal=signal,
        residuals=relative,
        residual_rms=float(np.sqrt(np.mean(np.abs(relative[problem.weights > 0]) ** 2))),
        success=bool(solution.success),
        status=int(solution.status),
        message="; ".join(found.notes),
        nfev=int(solution.nfev),
        initial={k: s[0] for k, s in specs.items()},
        bounds={k: (s[1], s[2]) for k, s in specs.items()},
        scales=problem.scaling.scales,
        at_bounds=found.at_bounds,
    )
    model.metadata = {**model.metadata, "fit": result.record()}
    return result
