"""Speed of exporting every channel of the body at once against one channel at a time.

Run as ``python benchmarks/bench_export.py [--repeat 1] [--outputs all|a]``. Both routes compute
the transfer functions of the same channels of the standing body (force excitation, its 19
inputs and 45 outputs by default: what ``bd.export(body, "all.mat", excitation="force")`` writes):

* one channel at a time, :func:`biodyn_ctrl.dynamics.frequency_domain.channels.channel_tf` in a loop, the obvious
  way: each call scales and balances the system, builds its check grid and solves for its
  reference response again;
* :func:`biodyn_ctrl.dynamics.frequency_domain.channels.channel_tfs`, what ``bd.export`` uses: those shared steps
  once, the reference of every channel in one batched solve, each channel's reduction checked on
  a quarter of the grid and at every mode.

The script checks that both give the same poles, orders and errors and prints the best-of-``repeat``
wall times and their ratio measured in this run. Not a test: timings depend on the machine and
its load.
"""

from __future__ import annotations

import argparse
import warnings

import numpy as np
from bench_frequency import best_time  # the same timing helper (the script's directory is on sys.path)

from biodyn_ctrl.body.standing import standing_model
from biodyn_ctrl.dynamics.frequency_domain.channels import CoefficientPrecisionWarning, channel_tf, channel_tfs


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="repetitions, best time kept (default 1)")
    parser.add_argument(
        "--outputs", choices=("all", "a"), default="all", help="all 45 outputs (default) or the 15 accelerations only"
    )
    args = parser.parse_args(argv)

    body = standing_model()
    system = body.to_statespace("force")
    outputs = list(system.output_labels) if args.outputs == "all" else [f"a_{d}" for d in body.dofs]
    inputs = list(system.input_labels)
    print(
        f"system: {system.nstates} states; {len(inputs)} inputs x {len(outputs)} outputs = "
        f"{len(inputs) * len(outputs)} channels; best of {args.repeat}"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CoefficientPrecisionWarning)
        one, singly = best_time(lambda: [channel_tf(system, i, o) for o in outputs for i in inputs], args.repeat)
        many, batched = best_time(lambda: channel_tfs(system, inputs, outputs), args.repeat)
    spread = 1.0
    for a, b in zip(singly, batched):
        assert (a.input, a.output, a.order) == (b.input, b.output, b.order)
        np.testing.assert_allclose(a.poles, b.poles, rtol=1e-9)
        np.testing.assert_allclose(a.zpk_error, b.zpk_error, rtol=0.1, atol=1e-13)
        # a degree-30 num/den evaluated where it cancels badly: its measured error is itself noisy
        spread = max(
            spread,
            *(
                x / y
                for x, y in ((a.coefficient_error, b.coefficient_error), (b.coefficient_error, a.coefficient_error))
                if y > 0
            ),
        )
    print(f"  same orders and poles; coefficient errors agree within a factor {spread:.2g}")
    print(f"  one channel at a time (channel_tf loop): {one:8.2f} s")
    print(f"  all at once (channel_tfs, bd.export):    {many:8.2f} s")
    print(f"  ratio: {one / many:.1f} times faster, same results")


if __name__ == "__main__":
    main()
