"""Issue 12 goal 2: one hour at 1 kHz through the body against control.forced_response.

Run as ``python benchmarks/bench_simulate.py [--seconds 3600] [--fs 1000] [--repeat 1]``.

The case: the thesis's published 15-mass model (30 states) on a vibrating platform, a random
platform acceleration of ``--seconds`` at ``--fs``, all 31 base-excitation outputs
(a_ and z_ of every segment, F_base). ``simulate`` (exact ZOH discretisation, modal
recursion) is timed against :func:`control.forced_response` on the same system discretised
by :func:`control.sample_system` (ZOH) in the same run, and the two results compared: the
error printed is the largest difference relative to the largest output. Goal: at least 10x
faster, equal within 1e-8. The two are run in turn ``--repeat`` times and the best time of
each kept. Not a test: timings depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import time

import control
import numpy as np

from biodyn_ctrl.body.standing import thesis_model
from biodyn_ctrl.dynamics.systems import to_statespace
from biodyn_ctrl.dynamics.time_domain.simulation import simulate


def best_time(function, repeat: int) -> tuple[float, object]:
    """Best wall time in s over ``repeat`` calls, and the last result."""
    times, result = [], None
    for _ in range(repeat):
        result = None  # free the previous result before the next run
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3600.0, help="record length in s (default 3600)")
    parser.add_argument(
        "--fs", type=float, default=1000.0, help="sample rate in Hz (default 1000: above 999.1 nothing is residualised)"
    )
    parser.add_argument("--repeat", type=int, default=2, help="repetitions of both, best times kept (default 2)")
    args = parser.parse_args(argv)

    model = thesis_model()
    u = np.random.default_rng(0).standard_normal(int(round(args.seconds * args.fs)))
    system = to_statespace(model, "base")
    print(
        f"{model.name}: {system.nstates} states, 1 input, {system.noutputs} outputs; "
        f"{u.size} samples ({args.seconds:g} s at {args.fs:g} Hz)"
    )

    zoh = control.sample_system(system, 1.0 / args.fs, method="zoh")
    ours = theirs = float("inf")
    for _ in range(args.repeat):  # interleaved, so that both meet the same load
        seconds, frame = best_time(lambda: simulate(model, u, args.fs), 1)
        ours = min(ours, seconds)
        route, mine = frame.attrs["route"], frame.to_numpy()
        del frame
        seconds, result = best_time(lambda: control.forced_response(zoh, U=u), 1)
        theirs = min(theirs, seconds)
        reference = result.outputs.T
        del result
    error = float(np.abs(mine - reference).max() / np.abs(reference).max())
    print(f"simulate (ZOH, {route} recursion)      {ours:8.2f} s")
    print(f"control.forced_response (ZOH)         {theirs:8.2f} s")
    print(
        f"goal 2: {theirs / ours:.1f}x faster than control.forced_response (goal >= 10), "
        f"difference {error:.1e} of the largest output (goal <= 1e-8)"
    )


if __name__ == "__main__":
    main()
