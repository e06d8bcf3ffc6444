"""Issues 12 and 19: the default frequency route against control.frequency_response.

Run as ``python benchmarks/bench_frequency.py [--points 10000] [--repeat 5] [--band 0.1 40]``.

The case of issue 19: the thesis's published 15-mass model (30 states) with its four force-group
inputs (F_feet, F_hands, F_right_hand, F_left_hand) and all 45 outputs (x_, v_, a_ of every
segment), on ``--points`` log-spaced frequencies from 0.1 to 40 Hz (``--band 0.1 1000``: far
above the modes too). Every route is timed in this run (best of ``--repeat``, wall and CPU time)
and compared with an independent complex solve of ``(K − ω²M + jωC) X = F`` (``v = jωX``,
``a = −ω²X``): normwise (each channel's largest error relative to its largest value, worst
channel) and pointwise (each value relative to itself). Goal of issue 19: the default route
(``algorithm="auto"``) at least 25x faster than control.frequency_response with every value
within 1e-8 of itself. Not a test: timings depend on the machine and its load; the ratios are
measured side by side.
"""

from __future__ import annotations

import argparse
import importlib.util
import time

import control
import numpy as np

from biodyn_ctrl.body.standing import thesis_model
from biodyn_ctrl.dynamics.frequency_domain.responses import matrix_inverse_response, statespace_response
from biodyn_ctrl.dynamics.systems import to_statespace

INPUTS = ["F_feet", "F_hands", "F_right_hand", "F_left_hand"]


def best_time(function, repeat: int) -> tuple[float, object]:
    """Best wall time in s over ``repeat`` calls, and the last result."""
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def interleaved_best(runs: dict, repeat: int, clock=time.perf_counter) -> tuple[dict, dict]:
    """Best time in s of each function over ``repeat`` rounds that call each once, in turn; and the results.

    Interleaving keeps a change of the machine's load from favouring one method. ``clock``:
    ``time.perf_counter`` (wall) or ``time.process_time`` (CPU of this process).
    """
    times = {name: float("inf") for name in runs}
    results = {}
    for _ in range(repeat):
        for name, function in runs.items():
            start = clock()
            results[name] = function()
            times[name] = min(times[name], clock() - start)
    return times, results


def best_cpu(function, repeat: int) -> float:
    """Best CPU time of this process in s over ``repeat`` calls (steadier than wall time on a busy machine)."""
    times = []
    for _ in range(repeat):
        start = time.process_time()
        function()
        times.append(time.process_time() - start)
    return min(times)


def complex_solve(model, omega: np.ndarray) -> np.ndarray:
    """The reference: (K - w^2 M + j w C) X = F at every frequency, then v = j w X, a = -w^2 X."""
    pencil = model.K[None] - omega[:, None, None] ** 2 * model.M[None] + 1j * omega[:, None, None] * model.C[None]
    forces = np.column_stack([model.force_vector(name) for name in INPUTS])
    x = np.linalg.solve(pencil, np.broadcast_to(forces, (len(omega),) + forces.shape))
    return np.concatenate([x, 1j * omega[:, None, None] * x, -(omega[:, None, None] ** 2) * x], axis=1)


def normwise(approx: np.ndarray, reference: np.ndarray) -> float:
    """Largest error of each channel relative to its largest value, worst channel."""
    return float((np.abs(approx - reference).max(axis=0) / np.abs(reference).max(axis=0)).max())


def pointwise(approx: np.ndarray, reference: np.ndarray) -> float:
    """Largest error of any value relative to that value (where the reference is not 0)."""
    scale = np.abs(reference)
    return float((np.abs(approx - reference)[scale > 0] / scale[scale > 0]).max())


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10000, help="number of frequencies (default 10000)")
    parser.add_argument("--repeat", type=int, default=5, help="repetitions, best time kept (default 5)")
    parser.add_argument(
        "--band",
        type=float,
        nargs=2,
        default=(0.1, 40.0),
        metavar=("FMIN", "FMAX"),
        help="frequency band in Hz (default 0.1 40, the case of issue 19; 0.1 1000 reaches far above the modes)",
    )
    args = parser.parse_args(argv)

    model = thesis_model()
    system = to_statespace(model, "force", inputs=INPUTS)
    freqs = np.geomspace(args.band[0], args.band[1], args.points)
    omega = 2 * np.pi * freqs
    reference = complex_solve(model, omega)
    print(
        f"{model.name}: {system.nstates} states, {system.ninputs} inputs x {system.noutputs} outputs, "
        f"{args.points} frequencies {args.band[0]:g}-{args.band[1]:g} Hz; best of {args.repeat}"
    )
    threads = importlib.util.find_spec("threadpoolctl") is not None
    print(
        "the default route's matrix products on "
        + ("one BLAS thread (threadpoolctl)" if threads else "BLAS's default threads (threadpoolctl not installed)")
    )

    def python_control():
        result = control.frequency_response(system, omega)
        return np.moveaxis(result.magnitude * np.exp(1j * result.phase), -1, 0)

    outputs = [f"{q}_{d}" for q in ("x", "v", "a") for d in model.dofs]
    runs = {
        "statespace_response (auto)": lambda: statespace_response(system, freqs),
        "statespace_response, modal": lambda: statespace_response(system, freqs, algorithm="modal"),
        "statespace_response, batched solve": lambda: statespace_response(system, freqs, algorithm="solve"),
        "matrix inverse eq. 6.4, batched": lambda: matrix_inverse_response(model, freqs, INPUTS, outputs=outputs),
        "control.frequency_response": python_control,
    }
    times, cpu, errors, points, methods = {}, {}, {}, {}, {}
    for name, function in runs.items():
        times[name], result = best_time(function, 1 if name.startswith("control") else args.repeat)
        if name.startswith("control"):  # slow: fewer repetitions, but still the best of them
            times[name] = min(times[name], best_time(function, max(1, args.repeat // 2))[0])
        cpu[name] = best_cpu(function, max(1, args.repeat // 2) if name.startswith("control") else args.repeat)
        values = getattr(result, "response", result)
        methods[name] = getattr(result, "method", "")
        errors[name] = normwise(values, reference)
        points[name] = pointwise(values, reference)
    baseline, baseline_cpu = times["control.frequency_response"], cpu["control.frequency_response"]
    width = max(map(len, runs))
    print(
        f"{'route':<{width}}  {'wall (ms)':>10}  {'control / it':>12}  {'CPU (ms)':>9}  {'control / it':>12}"
        f"  {'normwise':>9}  {'pointwise':>9}"
    )
    for name in runs:
        print(
            f"{name:<{width}}  {1e3 * times[name]:>10.2f}  {baseline / times[name]:>12.1f}  {1e3 * cpu[name]:>9.2f}"
            f"  {baseline_cpu / cpu[name]:>12.1f}  {errors[name]:>9.1e}  {points[name]:>9.1e}"
        )
    print("normwise: error relative to each channel's largest value; pointwise: relative to each value")
    fast = "statespace_response, modal"
    print(
        f"goal 1 (modal route): {baseline / times[fast]:.1f}x faster than control.frequency_response (goal >= 25), "
        f"normwise error {errors[fast]:.1e} (goal <= 1e-8)"
    )
    ours = "statespace_response (auto)"
    # the goal's pair once more in interleaved rounds (ours, then python-control), so that both meet the same load
    pair = {"ours": runs[ours], "control": python_control}
    rounds = max(3, args.repeat // 2)
    wall, _ = interleaved_best(pair, rounds)
    cpu_pair, _ = interleaved_best(pair, rounds, clock=time.process_time)
    print(
        f"issue 19 goal 1 (default route): {baseline / times[ours]:.1f}x faster in wall time, "
        f"{baseline_cpu / cpu[ours]:.1f}x in CPU time; in {rounds} interleaved rounds "
        f"{wall['control'] / wall['ours']:.1f}x wall, {cpu_pair['control'] / cpu_pair['ours']:.1f}x CPU "
        f"(goal >= 25); every value within {points[ours]:.1e} of itself, normwise {errors[ours]:.1e} "
        f"(goal <= 1e-8); route {methods[ours]!r}"
    )


if __name__ == "__main__":
    main()
