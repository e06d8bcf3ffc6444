"""The result of a steady-state frequency response: :class:`FrequencyResponse`.

Complex amplitudes per output and input over a grid in Hz, with accessors
(amplitude, phase in degrees, unit), :meth:`FrequencyResponse.table`, the layout
of the thesis's Tables 7.2/7.3 (rows = frequencies, columns per output, units in
the column names), and :meth:`FrequencyResponse.to_control`, the same values as a
python-control :class:`~control.FrequencyResponseData` (frequencies in rad/s, as
python-control expects). Computed by :func:`biodyn_ctrl.frequency_response`
(:mod:`biodyn_ctrl.dynamics.frequency_domain.responses`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from biodyn_ctrl.dynamics.frequency_domain.channels import channel_unit
from biodyn_ctrl.dynamics.systems import signal_units
from biodyn_ctrl.errors import BiodynError, did_you_mean

__all__ = ["FrequencyResponse", "QUANTITIES"]

#: The quantities :meth:`FrequencyResponse.table` can tabulate.
QUANTITIES = ("amplitude", "phase", "real", "imag")


@dataclass(frozen=True)
class FrequencyResponse:
    """Complex steady-state response of several outputs to several inputs.

    Attributes
    ----------
    freqs_hz : numpy.ndarray
        Frequencies in Hz, shape ``(nf,)``.
    response : numpy.ndarray
        Complex amplitudes, shape ``(nf, len(outputs), len(inputs))``: per unit
        input (e.g. m/N) when :attr:`amplitudes` is None, else the response to
        each input at its amplitude (e.g. m).
    outputs, inputs : tuple of str
        Signal names (see :mod:`biodyn_ctrl.dynamics.systems`).
    amplitudes : numpy.ndarray or None
        Input amplitudes in the inputs' units (N or m/s²), shape ``(len(inputs),)``.
    method : str
        ``"matrix-inverse"``, ``"matrix-inverse (as printed)"``, ``"state-space"`` or
        ``"state-space (modal)"``.
    quantity : str
        What the values are, in words (``"apparent mass"``, ``"transmissibility"``); empty
        for a plain response of signals to signals.
    units : mapping of str to str, optional
        The unit of each named output's values where the ratio of signal units would not
        say what the quantity is (a normalised apparent mass in ``"1"``, absorbed power in
        ``"W/(m/s^2)^2"``); see :mod:`biodyn_ctrl.dynamics.frequency_domain.biodynamic`. Without one, the unit
        is the ratio of the signals' units in words (:func:`~biodyn_ctrl.dynamics.frequency_domain.channels.channel_unit`:
        ``"kg"`` for force per acceleration, ``"1"`` for acceleration per acceleration).
    name : str
        The system's name (python-control's identifier of the model), empty when unknown.
    """

    freqs_hz: np.ndarray
    response: np.ndarray
    outputs: tuple
    inputs: tuple
    amplitudes: np.ndarray | None = None
    method: str = ""
    quantity: str = ""
    units: Mapping[str, str] | None = None
    name: str = ""

    def __post_init__(self):
        expected = (len(self.freqs_hz), len(self.outputs), len(self.inputs))
        if self.response.shape != expected:
            raise BiodynError("response", self.response.shape, f"shape must be {expected} (freqs, outputs, inputs)")
        # one sum is finite exactly when every value is (an inf or NaN makes it inf or NaN; only an
        # overflow of the sum itself is a false alarm, which the test per frequency then clears)
        finite = np.ones(len(self.freqs_hz), bool)
        if not np.isfinite(self.response.sum()):
            finite = np.isfinite(self.response).reshape(len(self.freqs_hz), -1).all(axis=1)
        if not finite.all():  # an overflow, never a value: refuse it rather than hand on NaN
            raise BiodynError(
                "freqs_hz",
                float(np.asarray(self.freqs_hz)[~finite][0]),
                "the response overflows at this frequency (it is not finite); use frequencies nearer the model's "
                "modes, or a smaller amplitude",
            )
        for output in self.units or {}:
            if output not in self.outputs:
                raise BiodynError("units", output, f"names no output of this response; use one of {list(self.outputs)}")

    def _pick(self, output: str, input: str | None) -> tuple[int, int]:
        if output not in self.outputs:
            raise BiodynError(
                "output",
                output,
                f"not in this response; {did_you_mean(output, self.outputs)}use one of {list(self.outputs)}",
            )
        if input is None:
            if len(self.inputs) != 1:
                raise BiodynError("input", None, f"several inputs; name one of {list(self.inputs)}")
            input = self.inputs[0]
        if input not in self.inputs:
            raise BiodynError(
                "input",
                input,
                f"not in this response; {did_you_mean(input, self.inputs)}use one of {list(self.inputs)}",
            )
        return self.outputs.index(output), self.inputs.index(input)

    def complex(self, output: str, input: str | None = None) -> np.ndarray:
        """Complex amplitude ``X = A + jB`` of ``output`` for ``input``, in :meth:`unit`.

        Parameters
        ----------
        output : str
            One of :attr:`outputs`.
        input : str, optional
            One of :attr:`inputs`; may be omitted when there is only one.

        Returns
        -------
        numpy.ndarray
            Complex, shape ``(nf,)``; the time response to ``sin ωt`` is
            ``Re X sin ωt + Im X cos ωt``.

        Raises
        ------
        BiodynError
            For a name not in the response, or no input named among several.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response, matrix_inverse_response
        >>> damper = LumpedModel({"m": 1.0}, [("m", "ground", 1.0)], [("m", "ground", 1.0)])
        >>> complex(matrix_inverse_response(damper, [1 / (2 * np.pi)]).complex("x_m", "F_m")[0])
        -1j
        """
        i, j = self._pick(output, input)
        return self.response[:, i, j]

    def amplitude(self, output: str, input: str | None = None) -> np.ndarray:
        """Amplitude ``|X|`` in :meth:`unit` (e.g. m or m/N), shape ``(nf,)``.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response, matrix_inverse_response
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)])
        >>> frf = matrix_inverse_response(osc, [0.0], amplitude=5.0)
        >>> float(frf.amplitude("x_m")[0]), frf.unit("x_m")
        (0.05, 'm')
        """
        return np.abs(self.complex(output, input))

    def phase_deg(self, output: str, input: str | None = None) -> np.ndarray:
        """Phase ``angle(X)`` in degrees, in (−180, 180], shape ``(nf,)``.

        An input ``F sin ωt`` gives ``|X| F sin(ωt + phase)``; arguments as for
        :meth:`complex`.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response, matrix_inverse_response
        >>> damper = LumpedModel({"m": 1.0}, [("m", "ground", 1.0)], [("m", "ground", 1.0)])
        >>> float(matrix_inverse_response(damper, [1 / (2 * np.pi)]).phase_deg("x_m")[0])
        -90.0
        """
        return np.degrees(np.angle(self.complex(output, input)))

    def unit(self, output: str, input: str | None = None) -> str:
        """Unit of the response values: the output's unit, or output/input per unit input.

        Arguments as for :meth:`complex`; units as from
        :func:`biodyn_ctrl.dynamics.systems.signal_units` (``"1"`` for a dimensionless ratio),
        or the unit in words a named quantity declares (:attr:`units`: ``"kg"`` for an
        apparent mass).

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response, matrix_inverse_response
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)])
        >>> frequency_response(osc, [1.0], outputs=["z_m"]).unit("z_m")
        'm/(m/s^2)'
        """
        _, j = self._pick(output, input)
        if self.units and output in self.units:
            return self.units[output]
        if self.amplitudes is not None:
            return signal_units(output)
        return channel_unit(signal_units(output, "1"), signal_units(self.inputs[j], "1"))

    def to_control(self):
        """The response as a python-control :class:`~control.FrequencyResponseData`, frequencies in rad/s.

        The values are :attr:`response` (at :attr:`amplitudes` when they were given), laid out
        as python-control does, ``(outputs, inputs, frequencies)``, with the signal names and
        ``omega = 2π freqs_hz`` sorted ascending; so its own methods work on it
        (``.magnitude``, ``.phase``, ``.eval(omega)``, ``control.bode_plot``, arithmetic with
        other responses on the same frequencies).

        Returns
        -------
        control.FrequencyResponseData

        Raises
        ------
        BiodynError
            For a frequency listed twice (python-control needs distinct frequencies).

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
        >>> frd = frequency_response(osc, [1.0, 2.0], inputs="F_m", outputs="x_m").to_control()
        >>> frd.input_labels, frd.output_labels, (frd.omega / (2 * np.pi)).tolist()
        (['F_m'], ['x_m'], [1.0, 2.0])
        """
        import control

        freqs = np.asarray(self.freqs_hz, dtype=float)
        order = np.argsort(freqs, kind="stable")
        if freqs.size > 1 and np.any(np.diff(freqs[order]) == 0):
            repeated = float(freqs[order][np.flatnonzero(np.diff(freqs[order]) == 0)[0]])
            raise BiodynError(
                "freqs_hz", repeated, "is listed twice; python-control needs distinct frequencies (drop the repeat)"
            )
        return control.frd(
            np.moveaxis(np.asarray(self.response)[order], 0, -1),
            2 * np.pi * freqs[order],
            inputs=list(self.inputs),
            outputs=list(self.outputs),
            name=self.name or None,
        )

    def plot(self, path=None, **options):
        """Draw the response: amplitude (and phase) against frequency, unit in words.

        See :func:`biodyn_ctrl.plots.response_plots.plot_response` for the options.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel, transmissibility
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)], [("m", "ground", 2.0)])
        >>> transmissibility(osc, np.linspace(0.5, 5, 20), to="m").plot().axes[0].get_ylabel()
        'transmissibility (1)'
        """
        from biodyn_ctrl.plots.response_plots import plot_response

        return plot_response(self, path=path, **options)

    def table(self, inputs=None, outputs=None, quantities: Sequence[str] = QUANTITIES) -> pd.DataFrame:
        """Rows per frequency, columns per output (the layout of thesis Tables 7.2/7.3).

        Parameters
        ----------
        inputs : str or sequence of str, optional
            Inputs to include (default all); with more than one, column names carry
            ``[input]``.
        outputs : sequence of str, optional
            Outputs to include (default all), in this order.
        quantities : sequence of str
            Any of ``"amplitude"``, ``"phase"`` (deg), ``"real"``, ``"imag"``.

        Returns
        -------
        pandas.DataFrame
            First column ``"frequency (Hz)"``, then e.g. ``"x_head amplitude (m)"``,
            ``"x_head phase (deg)"``, ``"x_head real (m)"``, ``"x_head imag (m)"``.

        Examples
        --------
        >>> from biodyn_ctrl import LumpedModel
        >>> from biodyn_ctrl.dynamics.frequency_domain.responses import frequency_response, matrix_inverse_response
        >>> osc = LumpedModel({"m": 1.0}, [("m", "ground", 100.0)])
        >>> matrix_inverse_response(osc, [0.0, 1.0]).table(quantities=["amplitude"]).columns.tolist()
        ['frequency (Hz)', 'x_m amplitude (m/N)']
        """
        inputs = list(self.inputs) if inputs is None else ([inputs] if isinstance(inputs, str) else list(inputs))
        outputs = list(self.outputs) if outputs is None else list(outputs)
        for q in quantities:
            if q not in QUANTITIES:
                raise BiodynError("quantities", q, f"use any of {list(QUANTITIES)}")
        columns: dict[str, np.ndarray] = {"frequency (Hz)": self.freqs_hz}
        for inp in inputs:
            for out in outputs:
                value = self.complex(out, inp)
                unit = self.unit(out, inp)
                label = out if len(inputs) == 1 else f"{out} [{inp}]"
                parts = {
                    "amplitude": (f"{label} amplitude ({unit})", np.abs(value)),
                    "phase": (f"{label} phase (deg)", np.degrees(np.angle(value))),
                    "real": (f"{label} real ({unit})", value.real),
                    "imag": (f"{label} imag ({unit})", value.imag),
                }
                for q in quantities:
                    name, data = parts[q]
                    columns[name] = data
        return pd.DataFrame(columns)
