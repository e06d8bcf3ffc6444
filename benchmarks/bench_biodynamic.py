"""Speed and accuracy of the named biodynamic responses (transmissibility, apparent mass).

Run as ``python benchmarks/bench_biodynamic.py [--repeat 7]``. ``bd.transmissibility`` solves
``(K − ω²M + jωC) x = (k_g + jωc_g) x_base`` in absolute coordinates at every frequency at
once. The alternatives, measured in the same run on the same frequencies: the package's
state-space route (``statespace_response``, relative coordinates, modal form where it is
accurate) and ``control.frequency_response``. Printed: the best time of each, their ratios,
and how far the state-space route is from the absolute solve pointwise (relative to each
value) and normwise (relative to the curve's largest value), on the standing body from 0.5 Hz
to 80 Hz and to 1 kHz. Then the named responses' two routes on the same calls (the tree elimination,
which they take up to ``MAX_FREQUENCIES``, and the modal route), and the issue-19 goal. Not a test:
timings depend on the machine.
"""

from __future__ import annotations

import argparse
import contextlib
import time

import control
import numpy as np

# the shared timing helpers (the script's directory is on sys.path)
from bench_frequency import best_time, interleaved_best

from biodyn_ctrl import apparent_mass, seated_model, standing_model, transmissibility
from biodyn_ctrl.dynamics.frequency_domain import biodynamic
from biodyn_ctrl.dynamics.frequency_domain.responses import statespace_response
from biodyn_ctrl.dynamics.systems import to_statespace


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=7, help="calls per method; the best is kept (default 7)")
    args = parser.parse_args(argv)
    body = standing_model()
    print("transmissibility a/a_base of the standing body (15 masses); best of", args.repeat, "calls")
    print(
        f"{'band (Hz)':>10} {'points':>6} {'dofs':>4}  {'ours (ms)':>9} {'state space':>11} {'control':>8}"
        f"  {'pointwise diff':>14} {'normwise diff':>13}"
    )
    for top in (80.0, 1000.0):
        for points in (300, 2000, 10000):
            f = np.geomspace(0.5, top, points)
            for segments in (["head"], list(body.dofs)):
                outputs = [f"a_{s}" for s in segments]
                ours, ref = best_time(lambda: transmissibility(body, f, to=segments), args.repeat)
                state, alt = best_time(
                    lambda: statespace_response(to_statespace(body, "base", outputs=outputs), f), args.repeat
                )
                ctrl, _ = best_time(
                    lambda: control.frequency_response(to_statespace(body, "base", outputs=outputs), 2 * np.pi * f),
                    args.repeat,
                )
                exact, other = ref.response[:, :, 0], alt.response[:, :, 0]
                pointwise = np.max(np.abs(other - exact) / np.abs(exact))
                normwise = np.max(np.abs(other - exact).max(axis=0) / np.abs(exact).max(axis=0))
                print(
                    f"{f'0.5-{top:g}':>10} {points:>6} {len(segments):>4}  {ours * 1e3:>9.1f} "
                    f"{state / ours:>10.2f}x {ctrl / ours:>7.2f}x  {pointwise:>14.1e} {normwise:>13.1e}"
                )
    print("ratios: the alternative's time over ours (above 1: ours is faster)")
    tree_against_modal(args.repeat)
    goal_19(body, args.repeat)


@contextlib.contextmanager
def _tree_up_to(frequencies: int):
    """The named responses take the tree route up to ``frequencies`` (0: always the modal route)."""
    kept = biodynamic.MAX_FREQUENCIES
    biodynamic.MAX_FREQUENCIES = frequencies
    try:
        yield
    finally:
        biodynamic.MAX_FREQUENCIES = kept


def tree_against_modal(repeat: int) -> None:
    """The tree route against the modal route on the same named-response calls, in interleaved rounds."""
    print(f"the named responses' routes on the same calls, 0.5-80 Hz, best of {repeat} interleaved rounds")
    print(
        f"{'body':>9} {'points':>6} {'response':>17}  {'tree (ms)':>9} {'modal (ms)':>10} {'modal/tree':>10}  {'diff':>8}"
    )
    for name, body in (("standing", standing_model()), ("seated", seated_model())):
        for points in (100, 300, 1000, 2048, 4096, 10000):
            f = np.geomspace(0.5, 80.0, points)
            for label, call in (
                ("apparent mass", lambda f=f, body=body: apparent_mass(body, f).response),
                ("transmissibility", lambda f=f, body=body: transmissibility(body, f, to=list(body.dofs)).response),
            ):

                def tree(call=call):
                    with _tree_up_to(10**9):
                        return call()

                def modal(call=call):
                    with _tree_up_to(0):
                        return call()

                times, results = interleaved_best({"tree": tree, "modal": modal}, repeat)
                diff = np.max(np.abs(results["tree"] - results["modal"]) / np.abs(results["modal"]))
                print(
                    f"{name:>9} {points:>6} {label:>17}  {times['tree'] * 1e3:>9.2f} {times['modal'] * 1e3:>10.2f} "
                    f"{times['modal'] / times['tree']:>9.2f}x  {diff:>8.1e}"
                )
    print(f"  (the default: the tree up to {biodynamic.MAX_FREQUENCIES} frequencies; diff: pointwise, relative)")


def goal_19(body, repeat: int) -> None:
    """Issue 19: the named responses at 10^4 points against control.frequency_response (goal >= 10).

    Each pair is timed in interleaved rounds (ours, then python-control, in turn), in wall and in CPU
    time, so that a change of the machine's load favours neither.
    """
    f = np.geomspace(0.5, 80.0, 10000)
    cases = {
        "apparent_mass (F_base)": (lambda: apparent_mass(body, f), ["F_base"]),
        "transmissibility, every segment": (
            lambda: transmissibility(body, f, to=list(body.dofs)),
            [f"a_{s}" for s in body.dofs],
        ),
    }
    print(f"issue 19 goal: named responses, 10^4 points 0.5-80 Hz, best of {repeat} interleaved rounds")
    for name, (ours, outputs) in cases.items():
        system = to_statespace(body, "base", outputs=outputs)
        runs = {"ours": ours, "control": lambda system=system: control.frequency_response(system, 2 * np.pi * f)}
        wall, _ = interleaved_best(runs, repeat)
        cpu, _ = interleaved_best(runs, repeat, clock=time.process_time)
        print(
            f"  {name:<32} {wall['ours'] * 1e3:6.1f} ms wall, {cpu['ours'] * 1e3:6.1f} ms CPU; "
            f"control.frequency_response {wall['control'] * 1e3:6.1f} ms, {cpu['control'] * 1e3:6.1f} ms: "
            f"{wall['control'] / wall['ours']:5.1f}x wall, {cpu['control'] / cpu['ours']:5.1f}x CPU (goal >= 10)"
        )


if __name__ == "__main__":
    main()
