"""How the default frequency route splits its frequencies: blocks, and the threads that run them (issue 19).

The route (:mod:`~biodyn_ctrl.dynamics.frequency_domain.refinement`) works on contiguous blocks of at
most :data:`BLOCK` frequencies, so that its work arrays stay in cache, and runs the blocks side by side
on :func:`route_workers` threads (numpy and BLAS release the GIL), each matrix product on one BLAS
thread (:func:`single_thread`): threads that each run whole blocks do not wait for each other, while
two BLAS threads inside each of the route's some 40 small products per block were up to 7× slower on a
busy machine, where the idle BLAS worker spins between them (``docs/theory.md``, frequency routes).
"""

from __future__ import annotations

import contextlib
import functools
import math
import os
import threading

import numpy as np

__all__ = [
    "BLOCK",
    "MIN_BLOCK",
    "MIN_VALUES_FOR_THREADS",
    "MAX_WORKERS",
    "single_thread",
    "route_workers",
    "block_edges",
    "Workspace",
    "work_array",
    "thread_workspaces",
]

#: Frequencies per block of the refinement at most (its work arrays, ~10 kB per frequency, stay in cache).
BLOCK = 2048

#: Frequencies per block at least when the blocks are shared between threads.
MIN_BLOCK = 512

#: Threads the blocks run on at most (:func:`route_workers`).
MAX_WORKERS = 4


@functools.cache
def _thread_controller():
    """threadpoolctl's controller of the loaded BLAS libraries, made once (``None`` without threadpoolctl)."""
    try:
        import threadpoolctl
    except ImportError:  # an optional speed-up: without it BLAS runs on its default threads
        return None
    return threadpoolctl.ThreadpoolController()


def single_thread():
    """A context in which BLAS runs on one thread (threadpoolctl), or a no-op without threadpoolctl.

    The route makes some 40 small matrix products per block; with more than one BLAS thread the idle
    workers spin between them and, on a busy machine, take the core (measured 7× slower on 2 loaded cores).

    Examples
    --------
    >>> with single_thread():
    ...     float(np.ones((2, 2)) @ np.ones(2) @ np.ones(2))
    4.0
    """
    controller = _thread_controller()
    if controller is None:
        return contextlib.nullcontext()
    return controller.limit(limits=1, user_api="blas")


#: Values per frequency (states and outputs, times inputs) below which the blocks stay on one thread.
MIN_VALUES_FOR_THREADS = 100


def route_workers(frequencies: int, values: int | None = None) -> int:
    """Threads for the blocks of a route over ``frequencies``: as many as BLAS may use, at most the cores.

    The blocks run side by side (numpy and BLAS release the GIL), each product on one BLAS thread, so
    the route uses the cores BLAS would have used -- no more: ``OMP_NUM_THREADS=1`` (or
    ``threadpoolctl.threadpool_limits(1)``, e.g. in a Dask worker) keeps it on one thread. Without
    threadpoolctl it runs on one thread and leaves the products to BLAS. ``values``: the values each
    frequency makes (``(states + outputs) × inputs``); below :data:`MIN_VALUES_FOR_THREADS` a block's
    products are too small for a second thread to gain what it costs (measured interleaved on 2 cores:
    the standing body's apparent mass 7.6 ms on one thread against 10.8 ms on two, its transmissibility
    13.5 against 17.4 ms, the thesis body's 4 inputs × 45 outputs 21.8 against 19.7 ms).
    """
    controller = _thread_controller()
    small = values is not None and values < MIN_VALUES_FOR_THREADS
    if controller is None or small or frequencies < 2 * MIN_BLOCK:
        return 1
    blas = [lib["num_threads"] for lib in controller.info() if lib.get("user_api") == "blas"]
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return int(max(1, min(max(blas, default=1), cores, MAX_WORKERS, frequencies // MIN_BLOCK)))


def block_edges(nf: int, workers: int = 1) -> list[int]:
    """Edges of contiguous blocks of at most :data:`BLOCK` frequencies, as many as a multiple of ``workers``.

    >>> block_edges(10000, 2)
    [0, 1667, 3334, 5001, 6668, 8335, 10000]
    >>> block_edges(100)
    [0, 100]
    """
    count = -(-nf // BLOCK)
    count = max(1, -(-count // workers) * workers if nf >= workers * MIN_BLOCK else count)
    size = -(-nf // count)
    return list(range(0, nf, size)) + [nf]


class Workspace:
    """Work arrays that the blocks of one thread reuse, by name.

    Fresh memory is paid for in page faults: glibc hands freed arrays of a few MB back to the system,
    so a block that allocates its ~10 MB of work arrays anew touches new pages every time -- measured as
    half the route's time on the standing body's apparent mass (27 ms against 13 ms with the arrays
    kept). A buffer grows to the largest block and is handed out as a view of its first elements.

    Examples
    --------
    >>> ws = Workspace()
    >>> a = ws.take("u", (2, 3), complex)
    >>> b = ws.take("u", (2, 2), complex)   # a smaller block: the same memory
    >>> bool(np.shares_memory(a, b)), b.shape
    (True, (2, 2))
    """

    def __init__(self):
        self._flat: dict[str, np.ndarray] = {}

    def take(self, name: str, shape: tuple, dtype=float) -> np.ndarray:
        """An uninitialised array of ``shape`` and ``dtype``, the memory of the last one of that name if it fits."""
        size, dtype = math.prod(shape), np.dtype(dtype)
        flat = self._flat.get(name)
        if flat is None or flat.size < size or flat.dtype != dtype:
            flat = self._flat[name] = np.empty(max(size, 1), dtype)
        return flat[:size].reshape(shape)

    def nbytes(self) -> int:
        """The memory this workspace holds, in bytes."""
        return sum(flat.nbytes for flat in self._flat.values())


def work_array(ws: Workspace | None, name: str, shape: tuple, dtype=float) -> np.ndarray:
    """An uninitialised array from ``ws`` (:meth:`Workspace.take`), or a new one without a workspace."""
    return np.empty(shape, dtype) if ws is None else ws.take(name, shape, dtype)


#: Idle workspaces kept between calls at most (one per thread of a route), and the bytes each may keep:
#: a block's work arrays are ~10 kB per frequency of the standing body (~20 MB at :data:`BLOCK`).
KEEP_WORKSPACES = MAX_WORKERS
KEEP_BYTES = 64 * 2**20

_idle: list[Workspace] = []
_idle_lock = threading.Lock()


@contextlib.contextmanager
def thread_workspaces():
    """A function returning the calling thread's :class:`Workspace`, for the duration of one route call.

    The workspaces come from a small pool kept between calls (at most :data:`KEEP_WORKSPACES`, each up to
    :data:`KEEP_BYTES`), so that a call touches no fresh pages either: on the 2-core VM of the benchmarks
    a page fault costs ~2 µs, and a call's first block took 3× the time of the others (the standing body's
    apparent mass, 10⁴ frequencies: ~1000 page faults per call). Nothing a call returns is a view of a
    workspace (tested), so reusing them is safe; each is used by one thread at a time.

    Examples
    --------
    >>> with thread_workspaces() as workspace:
    ...     a = workspace().take("u", (2, 3))
    >>> with thread_workspaces() as workspace:   # the next call gets the same memory
    ...     bool(np.shares_memory(a, workspace().take("u", (2, 3))))
    True
    """
    local = threading.local()
    taken: list[Workspace] = []

    def workspace() -> Workspace:
        ws = getattr(local, "ws", None)
        if ws is None:
            with _idle_lock:
                ws = _idle.pop() if _idle else Workspace()
                taken.append(ws)
            local.ws = ws
        return ws

    try:
        yield workspace
    finally:
        with _idle_lock:
            for ws in taken:
                if len(_idle) < KEEP_WORKSPACES and ws.nbytes() <= KEEP_BYTES:
                    _idle.append(ws)
