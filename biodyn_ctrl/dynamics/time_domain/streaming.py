"""Records of any length through the body in bounded memory: blocks in, blocks out.

:func:`simulate_blocks` checks everything first (:func:`~biodyn_ctrl.dynamics.time_domain.simulation.plan_simulation`)
and then yields the response block by block, the state of the recursion carried from one
block to the next, so that the blocks joined are the samples of one pass of
:func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate`. The input may be an array or a Signal
(cut into blocks here) or any iterable of arrays (a record read piece by piece). What
comes out goes to a file (:class:`ResponseWriter`: Parquet via pyarrow, or CSV, a block at a
time) or into exposure metrics (:class:`ExposureReducer`), or both in one pass
(:func:`stream`); memory is that of a few blocks whatever the length: an 8-hour record at
1 kHz with all 31 outputs of the body (7 GB of results) streams to Parquet in well under
1 GiB (``benchmarks/bench_streaming.py``).

Long runs show a progress bar (:mod:`tqdm`) when standard error is a terminal and stay
quiet otherwise (``progress=True``/``False`` forces either way).
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path

import numpy as np
import pandas as pd

from biodyn_ctrl.dynamics.time_domain import simulation
from biodyn_ctrl.errors import BiodynError, did_you_mean
from biodyn_ctrl.exposure.accumulation import MetricsAccumulator
from biodyn_ctrl.signals import Signal

__all__ = ["TABLE_SUFFIXES", "simulate_blocks", "ResponseWriter", "ExposureReducer", "stream", "write_response"]

#: File suffixes :class:`ResponseWriter` can write.
TABLE_SUFFIXES = (".parquet", ".csv")


def _block_size(value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value <= 0:
        raise BiodynError("block_size", value, "must be a positive whole number of samples, e.g. 65536")
    return int(value)


def _progress(progress, total: int | None):
    """A tqdm bar on a terminal (or when asked), else None."""
    if progress is None:
        progress = sys.stderr.isatty()
    if not progress:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit=" samples", unit_scale=True, file=sys.stderr, desc="simulate", leave=False)


def simulate_blocks(
    model_or_system,
    signal,
    fs=None,
    excitation: str | None = None,
    inputs=None,
    outputs=None,
    hold: str = "zoh",
    *,
    x0=None,
    columns=None,
    band_hz=None,
    block_size: int = simulation.BLOCK_SAMPLES,
    progress=None,
) -> Iterator[pd.DataFrame]:
    """The time response block by block, the state carried across blocks (bounded memory).

    Parameters
    ----------
    model_or_system, fs, excitation, inputs, outputs, hold, x0, columns, band_hz
        As in :func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate` (``excitation`` None:
        inferred from ``inputs``, ``"base"`` when none is named; any sample rate: modes ringing
        above ``fs/2`` are residualised, with one warning for the record).
    signal : array_like, Signal or iterable of array_like
        The whole record (samples × inputs, or a Signal), cut here into blocks of
        ``block_size``; or an iterable yielding consecutive blocks of samples (each of
        shape ``(n,)`` or ``(n, inputs)``, any lengths; ``fs`` required), e.g. read from a
        file piece by piece.
    block_size : int
        Samples per block for an array or Signal (default 65536: about 16 MB of outputs
        for the body's 31 outputs).
    progress : bool, optional
        Show a progress bar on standard error; default: only when it is a terminal.

    Returns
    -------
    iterator of pandas.DataFrame
        One frame per block, laid out as :func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate`
        returns the whole (index ``"time (s)"`` continuing across blocks, ``attrs`` with the
        units); every argument is checked when this function is called, before any block.

    Raises
    ------
    BiodynError
        As :func:`~biodyn_ctrl.dynamics.time_domain.simulation.simulate`, and for a ``block_size`` that
        is not a positive integer; a block of an iterable with the wrong shape or
        non-finite samples is refused when it arrives, naming the block.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> from biodyn_ctrl.dynamics.time_domain.simulation import simulate
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 40.0)])
    >>> u = np.sin(np.arange(1000) / 10.0)
    >>> frames = list(simulate_blocks(osc, u, fs=200.0, outputs=["a_m"], block_size=300))
    >>> [len(f) for f in frames], float(frames[1].index[0])
    ([300, 300, 300, 100], 1.5)
    >>> bool(np.array_equal(pd.concat(frames).to_numpy(), simulate(osc, u, fs=200.0, outputs=["a_m"]).to_numpy()))
    True
    """
    size = _block_size(block_size)
    given = isinstance(signal, (Signal, np.ndarray, list, tuple))
    plan = simulation.plan_simulation(
        model_or_system,
        signal if given else None,
        fs,
        excitation,
        inputs,
        outputs,
        hold,
        x0=x0,
        columns=columns,
        band_hz=band_hz,
    )
    if not given and not isinstance(signal, Iterable):
        raise BiodynError(
            "signal",
            type(signal).__name__,
            "must be numbers (samples × inputs), a Signal or an iterable of blocks of samples",
        )
    if given:
        samples = plan.samples
        pieces = (samples[start : start + size] for start in range(0, samples.shape[0], size))
        total = samples.shape[0]
    else:
        pieces, total = _checked_blocks(signal, plan), None
    return _run(plan, pieces, _progress(progress, total))


def _checked_blocks(blocks: Iterable, plan) -> Iterator[np.ndarray]:
    m = plan.system.ninputs
    for number, block in enumerate(blocks):
        try:
            u = np.asarray(block, dtype=float)
        except (TypeError, ValueError):
            raise BiodynError(f"signal block {number}", type(block).__name__, "must be numbers") from None
        if not (u.ndim == 1 and m == 1) and not (u.ndim == 2 and u.shape[1] == m):
            raise BiodynError(f"signal block {number}", f"shape {u.shape}", f"need (samples,) or (samples, {m})")
        if not np.all(np.isfinite(u)):
            raise BiodynError(f"signal block {number}", "non-finite samples", "every sample must be a finite number")
        yield u.reshape(u.shape[0], m)


def _run(plan, pieces: Iterator[np.ndarray], bar) -> Iterator[pd.DataFrame]:
    recursion, start = None, 0
    try:
        for piece in pieces:
            if piece.shape[0] == 0:
                continue
            if recursion is None:
                recursion = plan.recursion(piece[0])
            y = recursion.run(piece, simulation.BLOCK_SAMPLES)
            yield plan.frame(y, start, recursion.route)
            start += piece.shape[0]
            if bar is not None:
                bar.update(piece.shape[0])
    finally:
        if bar is not None:
            bar.close()
    if start < 2:
        raise BiodynError("signal", f"{start} samples", "need at least 2 samples")


def _table_columns(frame: pd.DataFrame) -> list[str]:
    units = frame.attrs.get("units", {})
    return [f"{name} ({units[name]})" if units.get(name) else name for name in frame.columns]


class ResponseWriter:
    """Writes a response block by block to Parquet (pyarrow) or CSV; the path is checked at once.

    Columns: ``time (s)`` and one per output with its SI unit (``a_head (m/s^2)``,
    ``F_base (N)``), as the CSV of ``biodyn-ctrl simulate``. A Parquet file also keeps the
    units, the sample rate, the hold and the system in its schema metadata
    (``b"biodyn_ctrl"``, JSON).

    Parameters
    ----------
    target : str, os.PathLike or text stream
        A ``.parquet`` or ``.csv`` path (its folder must exist and be writable), or an open
        text stream for CSV (e.g. ``sys.stdout``).

    Raises
    ------
    BiodynError
        For another suffix, a folder that does not exist or cannot be written, or a path
        that is a folder -- before any simulation.

    Examples
    --------
    >>> import tempfile
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 40.0)])
    >>> path = Path(tempfile.mkdtemp()) / "response.parquet"
    >>> with ResponseWriter(path) as out:
    ...     for frame in simulate_blocks(osc, np.ones(500), fs=200.0, outputs=["a_m"], block_size=128):
    ...         out.write(frame)
    >>> table = pd.read_parquet(path)
    >>> list(table.columns), len(table), out.rows
    (['time (s)', 'a_m (m/s^2)'], 500, 500)
    """

    def __init__(self, target):
        self.rows = 0
        self._writer = None
        self._stream = None
        if hasattr(target, "write") and not isinstance(target, (str, os.PathLike)):
            self.path, self.format, self._stream = None, "csv", target
            return
        try:
            path = Path(target)
        except TypeError:
            raise BiodynError("out", target, "must be a file path ending in .parquet or .csv") from None
        if path.is_dir():
            raise BiodynError("out", str(path), "is a folder; give a file name ending in .parquet or .csv")
        suffix = path.suffix.lower()
        if suffix not in TABLE_SUFFIXES:
            raise BiodynError("out", str(path), "must end in .parquet (compact, any length) or .csv")
        folder = path.parent if str(path.parent) else Path(".")
        if not folder.is_dir():
            raise BiodynError("out", str(path), f"its folder {folder} does not exist; create it first")
        if not os.access(folder, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
            raise BiodynError("out", str(path), "cannot be written (no permission); choose another place")
        self.path, self.format = path, suffix[1:]

    def __enter__(self) -> ResponseWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def write(self, frame: pd.DataFrame) -> None:
        """Append one block (a frame of :func:`simulate_blocks`)."""
        table = frame.set_axis(_table_columns(frame), axis=1)
        if self.format == "csv":
            first = self.rows == 0
            if self._stream is None:
                self._stream = open(self.path, "w", encoding="utf-8", newline="")
            table.to_csv(self._stream, header=first, float_format="%.10g", lineterminator="\n")
        else:
            import pyarrow as pa
            import pyarrow.parquet as pq

            arrow = pa.Table.from_pandas(table.reset_index(), preserve_index=False)
            if self._writer is None:
                meta = {key: value for key, value in frame.attrs.items() if key != "units"}
                meta["units"] = {**{"time (s)": "s"}, **dict(zip(table.columns, frame.attrs.get("units", {}).values()))}
                schema = arrow.schema.with_metadata({b"biodyn_ctrl": json.dumps(meta, default=str).encode()})
                self._writer = pq.ParquetWriter(self.path, schema, use_dictionary=False)  # 8x faster on floats
            self._writer.write_table(arrow.cast(self._writer.schema))
        self.rows += len(frame)

    def close(self) -> None:
        """Finish the file (an empty response leaves no Parquet file)."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        if self._stream is not None and self.path is not None:
            self._stream.close()
        self._stream = None if self.path is not None else self._stream


class ExposureReducer:
    """ISO 2631-1 metrics of the acceleration outputs of a streamed response, as it goes.

    Parameters
    ----------
    weighting : str
        The weighting (``"Wk"``, ``"Wd"``, …).
    outputs : sequence of str, optional
        The outputs to evaluate (accelerations ``a_<segment>``); default every ``a_`` output
        of the first block.
    tau : float
        Running r.m.s. integration time for the MTVV, s.

    Examples
    --------
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 40.0)])
    >>> u = np.sin(2 * np.pi * 4.0 * np.arange(0, 20, 1 / 500))
    >>> reducer = ExposureReducer("Wk")
    >>> stream(simulate_blocks(osc, u, fs=500.0, outputs=["a_m", "F_base"], block_size=1000), reducer)
    10000
    >>> list(reducer.metrics()), round(reducer.metrics()["a_m"].a_w, 3) > 0
    (['a_m'], True)
    """

    def __init__(self, weighting: str, outputs=None, tau: float = 1.0):
        self.weighting, self.tau = weighting, tau
        self._outputs = None if outputs is None else ([outputs] if isinstance(outputs, str) else list(outputs))
        self._accumulators: dict[str, MetricsAccumulator] = {}

    def write(self, frame: pd.DataFrame) -> None:
        """Add one block (a frame of :func:`simulate_blocks`)."""
        if not self._accumulators:
            names = self._outputs or [name for name in frame.columns if name.startswith("a_")]
            unknown = [name for name in names if name not in frame.columns]
            if unknown or not names:
                hint = did_you_mean(unknown[0], frame.columns) if unknown else ""
                raise BiodynError(
                    "outputs",
                    unknown or names,
                    f"need acceleration outputs a_<segment>; {hint}the response has {list(frame.columns)}",
                )
            self._accumulators = {
                name: MetricsAccumulator(frame.attrs["fs"], self.weighting, self.tau) for name in names
            }
        for name, accumulator in self._accumulators.items():
            accumulator.update(frame[name].to_numpy())

    def metrics(self) -> dict:
        """``{output: SignalMetrics}`` of everything written so far."""
        return {name: accumulator.metrics() for name, accumulator in self._accumulators.items()}

    def close(self) -> None:
        """Nothing to release (for :func:`stream`)."""


def stream(frames: Iterable[pd.DataFrame], *sinks) -> int:
    """Feed every block to every sink (:class:`ResponseWriter`, :class:`ExposureReducer`), then close them.

    Parameters
    ----------
    frames : iterable of pandas.DataFrame
        From :func:`simulate_blocks`.
    *sinks
        Objects with ``write(frame)`` and ``close()``.

    Returns
    -------
    int
        The number of samples that went through.
    """
    rows = 0
    try:
        for frame in frames:
            for sink in sinks:
                sink.write(frame)
            rows += len(frame)
    finally:
        for sink in sinks:
            sink.close()
    return rows


def write_response(frames: Iterable[pd.DataFrame], path) -> int:
    """Write a streamed response to a Parquet or CSV file, block by block.

    Parameters
    ----------
    frames : iterable of pandas.DataFrame
        From :func:`simulate_blocks`.
    path : str or os.PathLike
        Ending in ``.parquet`` or ``.csv`` (see :class:`ResponseWriter`).

    Returns
    -------
    int
        Samples written.

    Examples
    --------
    >>> import tempfile
    >>> from biodyn_ctrl import LumpedModel
    >>> osc = LumpedModel({"m": 2.0}, [("m", "ground", 800.0)], [("m", "ground", 40.0)])
    >>> path = Path(tempfile.mkdtemp()) / "r.csv"
    >>> write_response(simulate_blocks(osc, np.ones(50), fs=200.0, outputs=["a_m"]), path)
    50
    >>> path.read_text().splitlines()[0]
    'time (s),a_m (m/s^2)'
    """
    return stream(frames, ResponseWriter(path))
