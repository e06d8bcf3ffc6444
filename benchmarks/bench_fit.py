"""Speed of one fit evaluation (build the standing model, compute its apparent mass) and of a whole fit.

Run as ``python benchmarks/bench_fit.py [--points 40] [--repeat 20]``. One evaluation of
:func:`biodyn_ctrl.fit` builds ``standing_model(subject, damping="modal", ...)`` and computes
its apparent mass at every measured frequency at once (one batched solve in absolute
coordinates, no loop over frequencies). The same evaluation is timed with the apparent mass by a Python loop of one
``np.linalg.solve`` per frequency and by ``control.frequency_response``; the script checks that
the three agree and prints the best time of each over ``repeat`` interleaved rounds and their ratios measured in this run, then
times a whole two-parameter fit to synthetic data. Not a test: timings depend on the machine.
"""

from __future__ import annotations

import argparse
import time

import control
import numpy as np
from bench_frequency import interleaved_best  # the shared timing helpers (the script's directory is on sys.path)

from biodyn_ctrl import Subject, fit, standing_model
from biodyn_ctrl.studies.fitting import quantity_response


def loop_apparent_mass(model, freqs):
    """Reference: F_base/a_base by one dynamic-stiffness solve per frequency in a Python loop."""
    ones = np.ones(model.n)
    out = np.empty(len(freqs), complex)
    for k, f in enumerate(freqs):  # deliberately a loop: this is the baseline
        w = 2 * np.pi * f
        z = np.linalg.solve(model.K - w * w * model.M + 1j * w * model.C, -model.M @ ones)
        out[k] = model.masses @ (-w * w * z + 1.0) + model.base_mass
    return out


def control_apparent_mass(model, freqs):
    """Reference: python-control's frequency_response of the base-excited system."""
    system = model.to_statespace("base", outputs=["F_base"])
    response = control.frequency_response(system, 2 * np.pi * np.asarray(freqs))
    return (response.magnitude * np.exp(1j * response.phase)).ravel()


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=40, help="measured frequencies, 0.5-20 Hz (default 40)")
    parser.add_argument("--repeat", type=int, default=20, help="repetitions, best time kept (default 20)")
    args = parser.parse_args(argv)

    subject = Subject.us_male_50th()
    freqs = np.linspace(0.5, 20.0, args.points)
    values = {"elastic_modulus": 3e6, "damping_ratio": 0.3}

    def build():
        return standing_model(subject, damping="modal", **values)

    runs = {
        "build + apparent mass, all frequencies at once (biodyn_ctrl)": lambda: (
            lambda m: quantity_response(m, freqs)[0].complex("F_base")
        )(build()),
        "build + control.frequency_response": lambda: control_apparent_mass(build(), freqs),
        "build + Python loop of np.linalg.solve": lambda: loop_apparent_mass(build(), freqs),
        "build only": lambda: build(),
    }
    times, results = interleaved_best(runs, args.repeat)
    ours_name = next(iter(runs))
    ours = times[ours_name]
    reference = results[ours_name]
    width = max(map(len, runs))
    print(
        f"one evaluation: 15-mass standing model, modal damping, {args.points} frequencies; "
        f"best of {args.repeat} interleaved rounds"
    )
    print(f"{'method':<{width}}  {'time (ms)':>10}  {'time / ours':>11}  {'max rel. diff':>13}")
    for name in runs:
        diff = (
            "" if name == "build only" else f"{np.abs(results[name] - reference).max() / np.abs(reference).max():13.1e}"
        )
        print(f"{name:<{width}}  {1e3 * times[name]:>10.3f}  {times[name] / ours:>11.2f}  {diff:>13}")

    rng = np.random.default_rng(0)
    measured = quantity_response(build(), freqs)[0].complex("F_base")
    measured = measured * (1 + 0.02 * rng.standard_normal(freqs.size))
    start = time.perf_counter()
    result = fit(
        lambda **p: standing_model(subject, damping="modal", **p),
        freqs,
        measured,
        {"elastic_modulus": (1e6, 1e5, 1e8), "damping_ratio": (0.1, 0.01, 0.9)},
    )
    elapsed = time.perf_counter() - start
    print(
        f"whole fit (2 parameters, 2 % noise): {elapsed:.3f} s, {result.nfev} evaluations "
        f"(+ Jacobians), converged: {result.success}"
    )


if __name__ == "__main__":
    main()
