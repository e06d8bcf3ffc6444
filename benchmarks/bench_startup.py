"""Issues 12 and 19: start-up time of the command line, of ``import biodyn_ctrl`` and of each light entry point.

Run as ``python benchmarks/bench_startup.py [--repeat 7]``.

Each command runs in a fresh interpreter (best wall time of ``--repeat``): ``biodyn-ctrl
--help``, three argument errors (an unknown option value, an invalid choice, a bad block
size), and for comparison a bare ``python -c pass``; then ``import biodyn_ctrl`` against
``import control``. Goals: help and argument errors under 0.3 s; ``import biodyn_ctrl`` no
slower than ``import control`` plus 10 %. Issue 19: building a model, modal analysis and exposure
evaluation against ``python -c "import numpy, scipy.linalg"`` (goal: models within +0.4 s), CLI file
errors against ``python -c pass`` (goal: within +0.3 s), and ``biodyn-ctrl exposure seat.csv`` (2 min
at 500 Hz, three axes, written to a temporary folder) split into imports and evaluation. Not a test:
timings depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

CLI = [sys.executable, "-m", "biodyn_ctrl"]


def best_time(command: list[str], repeat: int) -> tuple[float, int]:
    """Best wall time in s of a command in a new process, and its exit status."""
    times, status = [], 0
    for _ in range(repeat):
        start = time.perf_counter()
        status = subprocess.run(command, capture_output=True, check=False).returncode
        times.append(time.perf_counter() - start)
    return min(times), status


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="repetitions, best time kept (default 7)")
    args = parser.parse_args(argv)

    runs = {
        "python -c pass": [sys.executable, "-c", "pass"],
        "biodyn-ctrl --help": CLI + ["--help"],
        "biodyn-ctrl frf --step abc (usage error)": CLI + ["frf", "--step", "abc"],
        "biodyn-ctrl tables --table 9.9 (bad choice)": CLI + ["tables", "--table", "9.9"],
        "biodyn-ctrl simulate x.csv --block-size 0": CLI + ["simulate", "x.csv", "--block-size", "0"],
        "import biodyn_ctrl": [sys.executable, "-c", "import biodyn_ctrl"],
        "import control": [sys.executable, "-c", "import control"],
    }
    times = {}
    width = max(map(len, runs))
    for name, command in runs.items():
        times[name], status = best_time(command, args.repeat)
        print(f"{name:<{width}}  {1e3 * times[name]:8.1f} ms  (exit {status})")
    cli = [name for name in runs if name.startswith("biodyn-ctrl")]
    slowest = max(times[name] for name in cli)
    print(
        f"issue 12 goal 5: help and argument errors at most {1e3 * slowest:.0f} ms (goal < 300 ms); "
        f"import biodyn_ctrl {1e3 * times['import biodyn_ctrl']:.0f} ms vs import control "
        f"{1e3 * times['import control']:.0f} ms (goal <= +10 %)"
    )

    goal_19(args.repeat)


def seat_record(folder: Path) -> Path:
    """2 minutes at 500 Hz, three axes (m/s^2), random vibration: the record of issue 19."""
    t = np.arange(0.0, 120.0, 1 / 500)
    rng = np.random.default_rng(19)
    path = folder / "seat.csv"
    with path.open("w") as handle:
        handle.write("time (s),a_x (m/s^2),a_y (m/s^2),a_z (m/s^2)\n")
        np.savetxt(handle, np.column_stack([t, rng.normal(0.0, [0.3, 0.3, 0.5], (t.size, 3))]), delimiter=",")
    return path


def goal_19(repeat: int) -> None:
    """Each light entry point against its baseline, fresh processes, best of ``repeat``."""
    python = [sys.executable, "-c"]
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        seat = seat_record(folder)
        (folder / "bad.csv").write_text("time (s),a_z (m/s^2)\n0,1\nfoo,bar\n")
        models = {
            "python -c 'import numpy, scipy.linalg'": "import numpy, scipy.linalg",
            "bd.standing_model()": "import biodyn_ctrl as bd; bd.standing_model()",
            "bd.calibrated_model()": "import biodyn_ctrl as bd; bd.calibrated_model()",
            "bd.LumpedModel(...)": "import biodyn_ctrl as bd; bd.LumpedModel({'m': 1.0}, [('m', 'ground', 1e2)])",
            "bd.natural_frequencies(standing)": "import biodyn_ctrl as bd; bd.natural_frequencies(bd.standing_model())",
            "bd.evaluate_axes (10 s record)": "import numpy as np, biodyn_ctrl as bd; s = np.sin(np.arange(5000) / 9.0); "
            "bd.evaluate_axes({'x': s, 'y': s, 'z': s}, 500.0)",
        }
        cli = [sys.executable, "-m", "biodyn_ctrl", "exposure"]
        files = {
            "python -c pass": python + ["pass"],
            "biodyn-ctrl exposure nosuch.csv": cli + [str(folder / "nosuch.csv"), "--duration", "1h"],
            "biodyn-ctrl exposure bad.csv (malformed)": cli + [str(folder / "bad.csv"), "--duration", "1h"],
            "biodyn-ctrl modes --model nosuch.yaml": [
                sys.executable,
                "-m",
                "biodyn_ctrl",
                "modes",
                "--model",
                "x.yaml",
            ],
        }
        width = 44
        print("issue 19: light entry points (fresh process, best of", repeat, "runs)")
        times = {name: best_time(python + [code], repeat)[0] for name, code in models.items()}
        base = times["python -c 'import numpy, scipy.linalg'"]
        for name, value in times.items():
            print(f"  {name:<{width}} {1e3 * value:8.1f} ms  baseline {1e3 * (value - base):+7.1f} ms")
        print("  goal: models within +400 ms of numpy + scipy.linalg")
        times = {name: best_time(command, repeat)[0] for name, command in files.items()}
        base = times["python -c pass"]
        for name, value in times.items():
            print(f"  {name:<{width}} {1e3 * value:8.1f} ms  baseline {1e3 * (value - base):+7.1f} ms")
        print("  goal: CLI file errors within +300 ms of python -c pass")
        whole, status = best_time(cli + [str(seat), "--duration", "4h"], repeat)
        imports, evaluation = import_split([str(seat), "--duration", "4h"], repeat)
        print(
            f"  biodyn-ctrl exposure seat.csv (2 min, 500 Hz, 3 axes): {1e3 * whole:.0f} ms (exit {status}); "
            f"in one process: imports {1e3 * imports:.0f} ms, reading and evaluation {1e3 * evaluation:.0f} ms"
        )


SPLIT = """
import importlib, io, json, sys, time
from contextlib import redirect_stdout
argv, modules = json.loads(sys.argv[1]), json.loads(sys.argv[2])
start = time.perf_counter()
for name in modules:
    try:
        importlib.import_module(name)
    except Exception:  # a module that is only importable as part of its package's start-up
        pass
middle = time.perf_counter()
from biodyn_ctrl.cli import main
with redirect_stdout(io.StringIO()):
    main(["exposure"] + argv)
end = time.perf_counter()
print(json.dumps([middle - start, end - middle, sorted(sys.modules)]))
"""


def import_split(argv: list[str], repeat: int) -> tuple[float, float]:
    """Best ``(imports, evaluation)`` in s of ``biodyn-ctrl exposure argv`` in a fresh process: first every module
    the command ends up with (learnt from a first run) is imported, then the command runs."""
    import json

    def run(modules):
        out = subprocess.run(
            [sys.executable, "-c", SPLIT, json.dumps(argv), json.dumps(modules)], capture_output=True, text=True
        )
        return json.loads(out.stdout.strip().splitlines()[-1])

    modules = [m for m in run([])[2] if not m.startswith(("__main__", "_frozen"))]
    runs = [run(modules) for _ in range(repeat)]
    best = min(runs, key=lambda r: r[0] + r[1])
    return best[0], best[1]


if __name__ == "__main__":
    main()
