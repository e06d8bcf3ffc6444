"""Speed of bd.population against the obvious loop over standing_model(), measured in the same run.

Run as ``python benchmarks/bench_population.py [--n 10000] [--loop 500] [--repeat 3] [--dask]``.
It first prints the time of ``population(n, model=...)`` for every named body (standing, calibrated,
seated, calibrated_seated) beside the standing (thesis's equations) one's, with each body's loop over
its one-by-one builder on ``--loop`` subjects scaled to ``n`` (models and modes only).
``population(n)`` draws ``n`` subjects and returns, for each, the 15 natural frequencies,
the 15 damping ratios and the apparent-mass and head-transmissibility peaks. The baseline does
the same one subject at a time, as a user would without :func:`biodyn_ctrl.population`:
``standing_model(subject)``, ``natural_frequencies``, ``damped_modes``, and ``apparent_mass`` /
``transmissibility`` on a 400-point log grid 0.5-80 Hz refined at the poles
(``refine_at_poles``, the library's grid for lightly damped peaks), maximum over the grid.
The loop runs on the first ``--loop`` subjects of the same table (all of them with
``--loop`` = ``--n``) and its time per subject is scaled to ``n``; the script prints both,
the ratio, the same for a lighter loop without the responses, and the largest differences between the two routes. With ``--dask`` it also runs
the same study on a 2-worker ``LocalCluster`` and checks the table is identical.
Not a test: timings depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import biodyn_ctrl as bd
from biodyn_ctrl.body.stacks.subject_batches import SubjectBatch
from biodyn_ctrl.dynamics.frequency_domain.solve import refine_at_poles
from biodyn_ctrl.dynamics.systems import to_statespace


def loop(table, count: int) -> dict:
    """The baseline: one model at a time for the first ``count`` rows of ``table``."""
    batch = SubjectBatch.from_frame(table.iloc[:count])
    base_grid = np.logspace(np.log10(0.5), np.log10(80.0), 400)
    results = {"frequencies": [], "ratios": [], "am": [], "head": []}
    for row in range(count):  # deliberately a loop: this is the baseline
        model = bd.standing_model(batch.subject(row))
        results["frequencies"].append(bd.natural_frequencies(model))
        results["ratios"].append(bd.damped_modes(model).damping_ratios)
        grid = refine_at_poles(to_statespace(model, "base").A, base_grid)
        results["am"].append(bd.apparent_mass(model, grid).amplitude("F_base").max())
        results["head"].append(bd.transmissibility(model, grid, to="head").amplitude("a_head").max())
    return {key: np.array(value) for key, value in results.items()}


def loop_modes(table, count: int) -> None:
    """A lighter baseline: models, natural frequencies and damping ratios only (no responses)."""
    batch = SubjectBatch.from_frame(table.iloc[:count])
    for row in range(count):  # deliberately a loop: this is the baseline
        model = bd.standing_model(batch.subject(row))
        bd.natural_frequencies(model)
        bd.damped_modes(model)


#: The named bodies and how a user builds each one by one.
BODIES = {
    "standing": bd.standing_model,
    "calibrated": bd.calibrated_model,
    "seated": bd.seated_model,
    "calibrated_seated": lambda subject: bd.calibrated_model(subject, posture="seated"),
}


def best_time(repeat: int, **options) -> tuple[float, object]:
    """The best of ``repeat`` runs of ``population(**options)``, in s, and its table."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        table = bd.population(**options)
        times.append(time.perf_counter() - start)
    return min(times), table


def compare_bodies(n: int, count: int, repeat: int) -> None:
    """Every named body's population time beside the standing one's, and its one-by-one loop."""
    reference = None
    for name, build in BODIES.items():
        bd.population(10, seed=0, model=name)  # calibration files read and cached out of the timing
        ours, table = best_time(repeat, n=n, seed=1, model=name)
        reference = ours if reference is None else reference
        batch = SubjectBatch.from_frame(table.iloc[:count])
        start = time.perf_counter()
        for row in range(count):  # deliberately a loop: this is the baseline
            model = build(batch.subject(row))
            bd.natural_frequencies(model)
            bd.damped_modes(model)
        loop_n = (time.perf_counter() - start) / count * n
        print(
            f"model {name:<18} {ours:6.2f} s for {n} subjects ({ours / reference:.2f}x the standing body's); "
            f"loop over its builder, models and modes only: {loop_n:.0f} s ({loop_n / ours:.0f}x)"
        )


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10000, help="subjects (default 10000)")
    parser.add_argument("--loop", type=int, default=500, help="subjects the baseline loop runs on (default 500)")
    parser.add_argument("--repeat", type=int, default=3, help="repetitions of population(), best kept (default 3)")
    parser.add_argument("--dask", action="store_true", help="also run on a 2-worker LocalCluster (processes=False)")
    parser.add_argument("--bodies-only", action="store_true", help="only the comparison of the named bodies")
    args = parser.parse_args(argv)

    count = min(args.loop, args.n)
    compare_bodies(args.n, min(count, 200), args.repeat)
    if args.bodies_only:
        return
    ours, table = best_time(args.repeat, n=args.n, seed=1)
    start = time.perf_counter()
    baseline = loop(table, count)
    loop_time = time.perf_counter() - start
    per_subject = loop_time / count
    loop_n = per_subject * args.n
    start = time.perf_counter()
    loop_modes(table, count)
    modes_n = (time.perf_counter() - start) / count * args.n

    frequencies = table[[f"natural frequency {r} (Hz)" for r in range(1, 16)]].to_numpy()[:count]
    ratios = table[[f"damping ratio {r}" for r in range(1, 16)]].to_numpy()[:count]
    am = table["apparent mass peak (kg)"].to_numpy()[:count]
    head = table["head transmissibility peak (1)"].to_numpy()[:count]
    print(
        f"population of {args.n} subjects: best of {args.repeat}: {ours:.2f} s ({1e6 * ours / args.n:.0f} µs per subject)"
    )
    label = "measured" if count == args.n else f"measured on {count}, scaled to {args.n}"
    print(f"loop over standing_model(): {per_subject * 1e3:.2f} ms per subject, {loop_n:.1f} s for {args.n} ({label})")
    print(f"ratio (loop / population): {loop_n / ours:.0f}x")
    print(
        f"lighter loop, models and modes only (no responses): {modes_n:.1f} s for {args.n}; ratio {modes_n / ours:.1f}x"
    )
    print(
        f"largest relative difference, natural frequencies: {np.max(np.abs(frequencies / baseline['frequencies'] - 1)):.1e}"
    )
    print(f"largest relative difference, damping ratios:      {np.max(np.abs(ratios / baseline['ratios'] - 1)):.1e}")
    print(
        f"apparent-mass peak, population / refined grid:    {np.min(am / baseline['am']):.6f} to {np.max(am / baseline['am']):.6f}"
        " (>= 1: the grid can only miss the top)"
    )
    print(
        f"head transmissibility peak, population / grid:    {np.min(head / baseline['head']):.6f} to {np.max(head / baseline['head']):.6f}"
    )
    if args.dask:
        from distributed import Client, LocalCluster

        with (
            LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster,
            Client(cluster) as client,
        ):
            start = time.perf_counter()
            remote = bd.population(args.n, seed=1, scheduler=client)
            dask_time = time.perf_counter() - start
        same = remote.equals(table)
        print(f"Dask LocalCluster, 2 workers: {dask_time:.2f} s; table identical to the in-process one: {same}")


if __name__ == "__main__":
    main()
