"""Population studies: many subjects, the body of each, one table — in process or on a Dask cluster.

:func:`population` draws subjects (or takes a table of measured ones), builds the body
``model=`` names for each — the standing, calibrated, seated or calibrated seated body with
the batched formulas (:mod:`biodyn_ctrl.body.stacks`), or any ``build(subject)`` one by one
(:mod:`biodyn_ctrl.studies.population_bodies`) — solves all their eigenproblems as stacks
(:mod:`biodyn_ctrl.dynamics.modes.stacked_modes`) and returns one :class:`pandas.DataFrame`,
one row per subject, its ``"model"`` column and ``attrs["model"]`` naming the body. :func:`population_summary`
gives its percentiles; ``bd.plot_population`` draws them.

Work is split into chunks of ``chunk_size`` subjects. Chunk ``i`` draws its random numbers
from the ``i``-th child of ``numpy.random.SeedSequence(seed)``, so a chunk's rows depend only
on the seed, the chunk size and the options — not on where the chunk runs. With
``scheduler=`` a :class:`dask.distributed.Client` the chunks are mapped to its workers and
gathered in order: the table is the same as in process, to the last bit.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np

from biodyn_ctrl.body.anthropometry import Subject
from biodyn_ctrl.body.segments import SEGMENT_KINDS, SegmentParameters, segment_properties
from biodyn_ctrl.body.stacks.distributions import AnthropometricDistribution, LogNormal, Uniform, draw_parameter
from biodyn_ctrl.body.stacks.standing_stacks import checked_mirror_bases
from biodyn_ctrl.body.stacks.subject_batches import MASS_COLUMN, MEASUREMENT_COLUMNS, SubjectBatch
from biodyn_ctrl.body.standing import DOFS, STIFFNESS_RULES
from biodyn_ctrl.dynamics.modes.stacked_modes import StackedModes, stacked_modes
from biodyn_ctrl.dynamics.modes.stacked_responses import (
    apparent_mass_response,
    response_peaks,
    transmissibility_response,
)
from biodyn_ctrl.errors import BiodynError
from biodyn_ctrl.studies.population_bodies import PopulationBody, body_stack, built_model, population_body
from biodyn_ctrl.validation import frequencies_hz, is_number

__all__ = ["population", "population_summary", "population_model", "PARAMETER_UNITS", "FEATURE_COLUMNS"]

#: The model parameters that may be fixed or drawn, and the unit of each in column names.
PARAMETER_UNITS = {
    "truncation": "fraction of c",
    "bone_modulus": "Pa",
    "tissue_modulus": "Pa",
    "elastic_modulus": "Pa",
    "viscosity": "Pa·s",
    "clearance": "fraction of D",
    "piston_length": "fraction of L",
}
#: Frequency-response features of each row.
FEATURE_COLUMNS = (
    "apparent mass peak (kg)",
    "apparent mass peak frequency (Hz)",
    "head transmissibility peak (1)",
    "head transmissibility peak frequency (Hz)",
)
_DASK_HINT = "install the optional extra: pip install 'biodyn_ctrl[dask]'"


@dataclass(frozen=True)
class _Study:
    """Everything a chunk needs (picklable, for Dask workers)."""

    distribution: AnthropometricDistribution | None
    subjects: SubjectBatch | None
    parameters: dict
    geometry: str
    stiffness_rule: str
    band_hz: tuple
    body: PopulationBody


def _count(value: object) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise BiodynError("n", value, "must be a whole number of subjects ≥ 1 (e.g. 10000)")
    if int(value) <= 0:
        raise BiodynError("n", value, "must be ≥ 1 subject")
    return int(value)


def _seed_sequence(seed) -> np.random.SeedSequence:
    if isinstance(seed, np.random.SeedSequence):
        return seed
    if seed is None:
        return np.random.SeedSequence()
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or int(seed) < 0:
        raise BiodynError("seed", seed, "must be a whole number ≥ 0 (or None for a fresh one, kept in table.attrs)")
    return np.random.SeedSequence(int(seed))


def _extremes(value) -> list:
    """The extremes a parameter's draws can reach (a fixed value is its own), to check before any work."""
    if isinstance(value, Uniform):
        return [value.low, value.high]
    if isinstance(value, LogNormal):
        sigma = math.sqrt(math.log1p(value.cv**2))
        return [value.median * math.exp(-6 * sigma), value.median * math.exp(6 * sigma)]
    return [value]


def _check_parameters(parameters: dict, reference: Subject) -> tuple[dict, str]:
    """Fixed or drawn model parameters, each tried at its extremes on the reference subject."""
    known = {f.name for f in fields(SegmentParameters)}
    unknown = sorted(set(parameters) - known)
    if unknown:
        raise BiodynError("parameter", unknown[0], f"unknown; the parameters are {sorted(known)} and stiffness_rule")
    geometry = parameters.pop("geometry", "corrected")
    segment_properties(reference, SegmentParameters(geometry=geometry))

    def attempt(label: str, probe, trial: dict) -> None:
        try:
            segment_properties(reference, SegmentParameters(geometry=geometry, **trial))
        except BiodynError as exc:
            if is_number(probe):
                raise BiodynError(
                    label,
                    probe,
                    f"draws or values reach this, but the value {exc.reason}"
                    if exc.reason.startswith("must ")
                    else exc.reason,
                ) from None
            raise

    for name, value in parameters.items():
        if isinstance(value, Mapping):
            if name not in ("clearance", "piston_length"):
                raise BiodynError(name, value, "only clearance and piston_length take a mapping per segment kind")
            for kind, item in value.items():
                if kind not in SEGMENT_KINDS:
                    raise BiodynError(f"{name}[{kind!r}]", item, f"unknown segment kind; use {list(SEGMENT_KINDS)}")
                for probe in _extremes(item):
                    attempt(f"{name}[{kind!r}]", probe, {name: {kind: probe}})
        else:
            for probe in _extremes(value):
                attempt(name, probe, {name: probe})
    return parameters, geometry


def _parameter_columns(drawn: dict) -> dict[str, np.ndarray]:
    columns = {}
    for name, value in drawn.items():
        if isinstance(value, Mapping):
            for kind, item in value.items():
                if isinstance(item, np.ndarray):
                    columns[f"{name}[{kind}] ({PARAMETER_UNITS[name]})"] = item
        elif isinstance(value, np.ndarray):
            columns[f"{name} ({PARAMETER_UNITS[name]})"] = value
    return columns


def _chunk(study: _Study, rows: tuple[int, int], seed: np.random.SeedSequence):
    """The table rows ``rows[0] … rows[1] − 1`` of the study (runs in process or on a worker)."""
    import pandas as pd

    rng = np.random.default_rng(seed)
    start, stop = rows
    count = stop - start
    batch = study.distribution.draw(count, rng) if study.subjects is None else study.subjects.take(slice(start, stop))
    drawn = {name: draw_parameter(value, rng, count) for name, value in sorted(study.parameters.items())}
    stack = body_stack(study.body, batch, drawn, study.geometry, study.stiffness_rule, start)
    modes = _modes(stack, study.body.build is not None)
    _, ratios, overdamped = modes.damping()
    am_peak, am_freq = response_peaks(apparent_mass_response(modes, stack.base_mass), study.band_hz)
    head_peak, head_freq = response_peaks(transmissibility_response(modes, DOFS.index("head")), study.band_hz)
    columns = {name: batch.L(number) for number, name in enumerate(MEASUREMENT_COLUMNS, start=1)}
    columns[MASS_COLUMN] = batch.body_mass
    columns.update(_parameter_columns(drawn))
    columns.update({f"natural frequency {r + 1} (Hz)": modes.natural_frequencies_hz[:, r] for r in range(len(DOFS))})
    columns.update({f"damping ratio {r + 1}": ratios[:, r] for r in range(len(DOFS))})
    columns["overdamped poles"] = overdamped
    columns.update(zip(FEATURE_COLUMNS, (am_peak, am_freq, head_peak, head_freq)))
    columns["model"] = study.body.name
    table = pd.DataFrame(columns)
    table.index = pd.RangeIndex(start, stop, name="subject")
    return table


def _modes(stack, may_be_asymmetric: bool) -> StackedModes:
    """The stack's modes, split into symmetric and antisymmetric motions (the named bodies are mirror-symmetric).

    A callable's bodies may not be: where the split does not hold, the chunk is solved whole.
    Either way no result depends on which vectors LAPACK picks inside a degenerate pair.
    """
    symmetric, antisymmetric = checked_mirror_bases(DOFS)
    try:
        return stacked_modes(stack.masses, stack.K, stack.C, blocks=[symmetric, antisymmetric], vectors=[True, False])
    except BiodynError as exc:
        if not may_be_asymmetric or exc.field != "blocks":
            raise
    return stacked_modes(stack.masses, stack.K, stack.C)


def _client(scheduler):
    """``(client, close)`` for a scheduler option; refuses anything that is not a Dask client."""
    if scheduler is None:
        return None, False
    try:
        import distributed
    except ImportError:
        raise BiodynError("scheduler", type(scheduler).__name__, f"Dask is not installed; {_DASK_HINT}") from None
    if isinstance(scheduler, distributed.Client):
        return scheduler, False
    if isinstance(scheduler, str) and scheduler == "local":
        return distributed.Client(distributed.LocalCluster(processes=True, dashboard_address=None)), True
    if isinstance(scheduler, str) and "://" in scheduler:
        return distributed.Client(scheduler), True
    raise BiodynError(
        "scheduler",
        scheduler if isinstance(scheduler, str) else type(scheduler).__name__,
        "must be None (in process), a dask.distributed.Client, 'local' or a scheduler address 'tcp://host:port'",
    )


def _progress(total: int, enabled):
    if enabled is None:
        enabled = total > 1 and sys.stderr.isatty()
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return None
    return tqdm(total=total, unit="subject", desc="population", file=sys.stderr)


def population(
    n: int | None = None,
    *,
    seed=None,
    subjects=None,
    distribution: AnthropometricDistribution | None = None,
    reference: Subject | None = None,
    spread: float = 1.0,
    cv: Mapping[str, float] | None = None,
    model="standing",
    stiffness_rule: str = "series",
    band_hz=(0.5, 80.0),
    chunk_size: int = 2000,
    scheduler=None,
    progress: bool | None = None,
    **parameters,
):
    """Build the body of every subject of a population; one table row per subject.

    Parameters
    ----------
    n : int, optional
        How many subjects to draw (≥ 1). Leave out when ``subjects`` are given.
    seed : int or numpy.random.SeedSequence, optional
        Makes the draw reproducible; None draws a fresh seed (its entropy is kept in
        ``table.attrs["seed"]``). The same seed and ``chunk_size`` give the same table.
    subjects : pandas.DataFrame or sequence of Subject, optional
        Measured subjects instead of drawn ones: a table whose column names declare units
        (``"standing_height (m)"`` or ``"L1 (cm)"`` …, ``"body_mass (kg)"``), as this function
        writes them, or :class:`Subject` objects.
    distribution : AnthropometricDistribution, optional
        Default: :meth:`AnthropometricDistribution.ansur_ii_men` around ``reference``.
    reference : Subject, optional
        The median subject of the default distribution (default: the thesis's 50th-percentile
        US male, Table 4.1, 68.44 kg).
    spread : float
        Factor on every spread of the distribution (≥ 0; 0 gives the reference n times).
    cv : mapping of str to float, optional
        Coefficients of variation of single variables (≥ 0), e.g. ``{"body_mass": 0.1}``.
    model : str or callable
        The body of each subject (:mod:`biodyn_ctrl.studies.population_bodies`):
        ``"standing"`` (default; ``"thesis"`` is the same, the thesis's equations),
        ``"calibrated"`` (``calibrated_model(subject)``), ``"seated"`` (``seated_model(subject)``)
        or ``"calibrated_seated"`` (``calibrated_model(subject, posture="seated")``), built as
        stacks of matrices; or a callable ``build(subject) -> LumpedModel`` with the 15 dofs
        of these bodies, **called once per subject** (a Python loop: as fast as it is; every
        support is driven by the base). The calibrated bodies and a callable take no
        ``**parameters`` nor ``stiffness_rule``: they set their own.
    stiffness_rule : str
        As :func:`standing_model` (the standing bodies only).
    band_hz : tuple of float
        Where the response peaks are sought, Hz (default 0.5-80 Hz, the band of ISO 2631-1).
    chunk_size : int
        Subjects per chunk (≥ 1): the unit of work, of progress and of random streams.
    scheduler : dask.distributed.Client or str, optional
        None: in this process. A Client: its workers compute the chunks. ``"local"``: a
        :class:`dask.distributed.LocalCluster` on this machine for this call; an address
        (``"tcp://host:8786"``): a Client connected to it. Needs ``biodyn_ctrl[dask]``.
    progress : bool, optional
        A progress bar on stderr; default: when stderr is a terminal and there are several chunks.
    **parameters
        Fields of :class:`~biodyn_ctrl.body.segments.SegmentParameters` (``clearance``,
        ``elastic_modulus``, ``viscosity`` …): each a number (fixed), a :class:`LogNormal` or
        :class:`Uniform` (drawn per subject, shown as a column), or for ``clearance`` and
        ``piston_length`` a mapping per segment kind of either.

    Returns
    -------
    pandas.DataFrame
        One row per subject (index ``subject``): the 31 measurements (``"… (m)"``),
        ``"body_mass (kg)"`` (the model's total mass), drawn parameters, ``"natural frequency
        r (Hz)"`` (undamped, ascending, as :func:`natural_frequencies`), ``"damping ratio r"``
        (oscillatory modes by natural frequency, as :func:`damped_modes`), ``"overdamped
        poles"``, and the features :data:`FEATURE_COLUMNS` (peaks of the apparent mass and
        of the head transmissibility in ``band_hz``). ``attrs`` records how it was made.

    Raises
    ------
    BiodynError
        Before any work: for ``n`` not a whole number ≥ 1, a negative spread or CV, a
        parameter outside its range, a scheduler that is not a Dask client (or Dask not
        installed), a bad ``chunk_size`` or band, an unknown ``model`` (the names listed), or
        a ``build`` that fails or returns no 15-dof model for the reference subject; during
        the work, for a ``build`` that does so for a subject (naming its row).

    Examples
    --------
    >>> table = population(3, seed=1)
    >>> len(table), table["body_mass (kg)"].round(1).tolist()
    (3, [63.1, 65.6, 61.6])
    >>> int(table["overdamped poles"].sum()), bool((table["apparent mass peak frequency (Hz)"] > 1).all())
    (0, True)
    >>> seated = population(3, seed=1, model="calibrated_seated")
    >>> seated.attrs["model"], bool(seated["apparent mass peak frequency (Hz)"].between(3, 7).all())
    ('calibrated_seated', True)
    """
    import pandas as pd

    if subjects is None:
        count = _count(n)
        if distribution is None:
            distribution = AnthropometricDistribution.ansur_ii_men(reference)
        elif not isinstance(distribution, AnthropometricDistribution):
            raise BiodynError("distribution", type(distribution).__name__, "must be an AnthropometricDistribution")
        distribution = distribution.with_spread(spread, cv)
        batch = None
        ref = distribution.reference
    else:
        if n is not None:
            raise BiodynError("n", n, "give either n (to draw subjects) or subjects (a table), not both")
        batch = SubjectBatch.from_subjects(subjects) if isinstance(subjects, (list, tuple)) else None
        if batch is None:
            if not isinstance(subjects, pd.DataFrame):
                raise BiodynError(
                    "subjects",
                    type(subjects).__name__,
                    "must be a DataFrame with unit-named columns or a list of Subject",
                )
            batch = SubjectBatch.from_frame(subjects)
        batch.check()
        count = len(batch)
        distribution = None
        ref = batch.subject(0)
    if isinstance(chunk_size, (bool, np.bool_)) or not isinstance(chunk_size, (int, np.integer)) or chunk_size < 1:
        raise BiodynError("chunk_size", chunk_size, "must be a whole number of subjects ≥ 1")
    size = int(chunk_size)
    if stiffness_rule not in STIFFNESS_RULES:
        raise BiodynError("stiffness_rule", stiffness_rule, f"use one of {list(STIFFNESS_RULES)}")
    band = tuple(band_hz) if isinstance(band_hz, (tuple, list)) and len(band_hz) == 2 else None
    if band is None or not all(is_number(v) and math.isfinite(v) for v in band) or not 0 <= band[0] < band[1]:
        raise BiodynError("band_hz", band_hz, "must be (low, high) in Hz with 0 ≤ low < high")
    frequencies_hz("band_hz", band)  # not where w^2 overflows
    checked, geometry = _check_parameters(dict(parameters), ref)
    body = population_body(model, dict(parameters), stiffness_rule)
    if body.build is not None:  # fail on the first subject rather than after the first chunk
        built_model(body.build, ref, "0" if batch is not None else "reference of the distribution")
    root = _seed_sequence(seed)
    client, close = _client(scheduler)

    study = _Study(distribution, batch, checked, geometry, stiffness_rule, (float(band[0]), float(band[1])), body)
    bounds = [(start, min(start + size, count)) for start in range(0, count, size)]
    seeds = root.spawn(len(bounds))
    bar = _progress(count, progress)
    try:
        if client is None:
            parts = []
            for rows, child in zip(bounds, seeds):
                parts.append(_chunk(study, rows, child))
                if bar is not None:
                    bar.update(rows[1] - rows[0])
        else:
            parts = _on_dask(client, study, bounds, seeds, bar)
    finally:
        if bar is not None:
            bar.close()
        if close:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None:
                cluster.close()
    table = pd.concat(parts) if len(parts) > 1 else parts[0]
    table.attrs = {
        "seed": root.entropy,
        "chunk_size": size,
        "subjects": "given" if batch is not None else (distribution.name if distribution else ""),
        "distribution source": distribution.source if distribution else "",
        "parameters": {k: repr(v) for k, v in checked.items()}
        | {"geometry": geometry, "stiffness_rule": stiffness_rule},
        "band (Hz)": list(study.band_hz),
        "model": body.name,
        "model description": body.description,
    }
    return table


def _on_dask(client, study: _Study, bounds, seeds, bar) -> list:
    """Map the chunks to the client's workers and gather them in order."""
    from distributed import as_completed

    futures = client.map(_chunk, [study] * len(bounds), bounds, seeds, pure=False)
    order = {future.key: index for index, future in enumerate(futures)}
    parts = [None] * len(futures)
    for future in as_completed(futures):
        parts[order[future.key]] = future.result()
        if bar is not None:
            start, stop = bounds[order[future.key]]
            bar.update(stop - start)
    return parts


def population_summary(table, percentiles=(5, 25, 50, 75, 95)):
    """Percentiles, mean and standard deviation of every numeric column of a population table.

    Parameters
    ----------
    table : pandas.DataFrame
        From :func:`population`.
    percentiles : sequence of float
        In 0-100.

    Returns
    -------
    pandas.DataFrame
        One row per column of ``table`` (its name, with its unit), columns ``"P5"`` …, ``"mean"``,
        ``"std"``; ``attrs["model"]`` the body the table was built with.

    Examples
    --------
    >>> summary = population_summary(population(200, seed=2))
    >>> list(summary.columns)
    ['P5', 'P25', 'P50', 'P75', 'P95', 'mean', 'std']
    >>> bool(summary.loc["body_mass (kg)", "P5"] < summary.loc["body_mass (kg)", "P95"])
    True
    """
    import pandas as pd

    values = list(percentiles)
    if not values or not all(is_number(p) and 0 <= p <= 100 for p in values):
        raise BiodynError("percentiles", percentiles, "must be numbers between 0 and 100")
    numeric = table.select_dtypes("number")
    result = pd.DataFrame({f"P{p:g}": numeric.quantile(p / 100.0) for p in values})
    result["mean"] = numeric.mean()
    result["std"] = numeric.std()
    result.attrs = {"model": population_model(table), "subjects": len(table)}
    return result


def population_model(table) -> str:
    """The body a population table was built with: its attrs, else its ``"model"`` column (a CSV read back)."""
    if table.attrs.get("model"):
        return str(table.attrs["model"])
    if "model" in table and len(table):
        return ", ".join(map(str, dict.fromkeys(table["model"])))
    return "unknown"
