"""Rendering a sweep's cells in worker processes, each with its own headless
renderer, progressively: finished cells come back one by one, in the order
they finish, and the run can be cancelled at any time.

Worker processes are started with "spawn": a forked child would inherit the
parent's GL state (a window's context, an EGL display) which it must not use.

    run = SweepRun(sweep, jobs=4)          # starts rendering at once
    for cell, image in run: ...            # blocking, as they finish (CLI, a thread)
    run.poll()                             # or: what finished since, never blocks (a UI frame)
    run.cancel()                           # from any thread
"""
from __future__ import annotations

import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

import numpy as np

from app.mesh.errors import MeshError
from app.quiet import quiet_numpy_for_good
from app.render.context import ContextError
from app.scene.errors import SceneError
from app.scene.model import Scene
from app.sweep.plan import Cell, Sweep, cells

_renderer = None  # the worker's HeadlessRenderer, made once per process
_startup_error: str | None = None  # why it could not be made (no EGL, a size above the GL's limit)
NO_MEMORY = "not enough memory to render the cell and hand it back"


def default_jobs() -> int:
    """One worker per core this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _start_worker(width: int, height: int, threads_each: int) -> None:
    global _renderer, _startup_error
    # A Ctrl+C reaches every process of the terminal's group: the parent ends
    # the run with one line, so a worker must not print a traceback of its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    quiet_numpy_for_good()  # as the command around it is (app.quiet)
    # llvmpipe starts one raster thread per core in every context: with a worker
    # per core that is cores² threads fighting over the cores.
    os.environ.setdefault("LP_NUM_THREADS", str(threads_each))
    import moderngl
    from app.render.headless import HeadlessRenderer
    try:
        _renderer = HeadlessRenderer(width, height)
    except (ContextError, SceneError) as exc:  # said once per cell, not as a broken pool
        _startup_error = str(exc)
    except (moderngl.Error, MemoryError) as exc:  # a framebuffer the memory left cannot hold
        _startup_error = f"cannot make a {width}x{height} renderer: {exc or 'not enough memory'}"


def _render_cell(scene: Scene) -> np.ndarray | str:
    """The cell's picture, or the one-line message of a user error (a bad mesh
    file): the errors' own types do not all survive pickling back."""
    if _startup_error is not None:
        return _startup_error
    try:
        return _renderer.render(scene)
    except (MeshError, SceneError, ContextError) as exc:
        return str(exc)
    except MemoryError:
        return NO_MEMORY


class SweepRun:
    """A sweep being rendered by `jobs` worker processes (default one per core)."""

    def __init__(self, sweep: Sweep, jobs: int | None = None):
        self.sweep = sweep
        self.cells = cells(sweep)
        self.total = len(self.cells)
        jobs = max(1, min(jobs or default_jobs(), self.total))
        threads_each = max(1, default_jobs() // jobs)
        self._pool = ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn"),
                                         initializer=_start_worker,
                                         initargs=(sweep.size.width, sweep.size.height, threads_each))
        self._pending: dict[Future, Cell] = {self._pool.submit(_render_cell, c.scene): c for c in self.cells}
        self._cancelled = threading.Event()
        self._lock = threading.Lock()
        self.finished = 0

    @property
    def done(self) -> bool:
        return self._cancelled.is_set() or not self._pending

    @property
    def dropped(self) -> int:
        """Cells a cancel stopped before they started."""
        return sum(f.cancelled() for f in self._pending)

    def _collect(self, timeout: float | None) -> list[tuple[Cell, np.ndarray]]:
        with self._lock:
            if self.done:
                return []
            ready, _ = wait(list(self._pending), timeout=timeout, return_when=FIRST_COMPLETED)
            out = [(self._pending.pop(f), f) for f in ready if not f.cancelled()]
        results = [(cell, self._result(cell, future)) for cell, future in out]
        self.finished += len(results)
        if not self._pending:
            self._pool.shutdown(wait=False)
        return results

    def _result(self, cell: Cell, future: Future) -> np.ndarray:
        try:
            result = future.result()
        except BrokenProcessPool as exc:  # a worker died (killed, out of memory)
            self.cancel()
            raise ContextError(f"a sweep worker process ended unexpectedly: {exc}") from None
        except MemoryError:  # the picture could not be handed back (pickled, or unpickled here)
            result = NO_MEMORY
        if isinstance(result, str):
            self.cancel()
            raise SceneError(f"sweep cell (row {cell.row + 1}, column {cell.column + 1})", "", result)
        return result

    def poll(self) -> list[tuple[Cell, np.ndarray]]:
        """The cells finished since the last call; never blocks."""
        return self._collect(timeout=0)

    def __iter__(self) -> Iterator[tuple[Cell, np.ndarray]]:
        """Blocks until each cell finishes; stops early once cancelled."""
        while not self.done:
            # A short wait, so a cancel from another thread is seen promptly.
            yield from self._collect(timeout=0.2)

    def cancel(self) -> None:
        """Stop: cells not started are dropped, workers end after their current one."""
        self._cancelled.set()
        self._pool.shutdown(wait=False, cancel_futures=True)

    def close(self) -> None:
        """Cancel, then wait for the workers to exit (at most their current cell)."""
        self.cancel()
        # The pool cancels the queued cells from its own thread, a moment later;
        # a cell a worker already holds ends with its render. Polled: wait()
        # never returns for a future the pool cancels without notifying.
        while not all(f.done() for f in self._pending):
            time.sleep(0.02)

    def __enter__(self) -> "SweepRun":
        return self

    def __exit__(self, kind, *exc) -> None:
        if kind is KeyboardInterrupt:
            self.stop_now()  # a Ctrl+C: not even the cells in hand are waited for
        else:
            self.close()

    def stop_now(self) -> None:
        """Cancel and end the workers at once, their current cells unfinished."""
        terminate = getattr(self._pool, "terminate_workers", None)  # Python 3.14+
        if terminate is not None:
            self._cancelled.set()
            terminate()
            return
        # Before Python 3.14 only the pool's own table knows its processes
        # (and shutdown() forgets it): taken first.
        processes = list((getattr(self._pool, "_processes", None) or {}).values())
        self.cancel()
        for process in processes:
            process.terminate()


def render_cells(sweep: Sweep, jobs: int | None = None) -> dict[tuple[int, int], np.ndarray]:
    """Every cell's picture by (row, column), blocking until all are done."""
    with SweepRun(sweep, jobs) as run:
        return {cell.index: image for cell, image in run}
