"""Where study cases run: in this process one after the other, or on a Dask cluster.

A study hands the engine a list of (configuration, result folder) cases. Cases whose folder
already holds the complete result of the same configuration (``run.cached_summary``) are read
back on the client and never submitted; the rest are submitted to Dask (``retries=1``: a task
whose worker died is re-run), each worker writes its case's folder atomically (``summary.json``
last) and the client collects the summaries as they arrive. A study killed at any moment
(``kill -9`` too) loses at most the cases that were running; the rerun skips the finished ones.

``Engine()`` starts a ``LocalCluster`` (one single-threaded worker process per core, or
``n_workers``); ``Engine(scheduler="tcp://host:port")`` connects to an existing cluster whose
workers see the same file system (the result folders are written by the workers).
"""
from __future__ import annotations

import logging
import os
import sys
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from ..errors import DiskFullError, PantocatError

CONNECT_TIMEOUT_S = 5
QUIET_LOGGERS = ("distributed.client", "distributed.core", "distributed.comm", "distributed.batched", "distributed.utils")


class SchedulerError(PantocatError):
    """The Dask scheduler could not be reached (exit 2)."""


def run_case(cfg, folder: str) -> tuple[dict, bool] | DiskFullError:
    """What a worker runs: one simulation into ``folder`` (or its finished result)."""
    os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
    os.environ.setdefault("MPLBACKEND", "Agg")
    from .run import run_or_resume

    try:
        return run_or_resume(cfg, folder)
    except DiskFullError as exc:  # returned, not raised: Dask would retry the task on the same full disk
        return exc


@dataclass(frozen=True)
class CaseKind:
    """How the engine reads back and runs cases of one kind (default: simulation files,
    ``studies/run.py``). ``cached(case, folder)``: the finished summary or None;
    ``run(case, folder, progress)``: (summary, resumed) in this process; ``worker(case, folder)``:
    what a Dask worker runs (a module-level function: it is pickled by name)."""

    cached: Callable[[Any, Path], dict | None]
    run: Callable[..., tuple[dict, bool]]
    worker: Callable[[Any, str], Any]


class Engine:
    """Context manager around a Dask client. ``map_cases`` runs cases and returns their summaries."""

    def __init__(self, scheduler: str | None = None, n_workers: int | None = None):
        self.scheduler = scheduler
        self.n_workers = n_workers or os.cpu_count() or 1
        self.client = None
        self.cluster = None

    def __enter__(self) -> "Engine":
        from dask.distributed import Client, LocalCluster

        if self.scheduler:
            for name in QUIET_LOGGERS:  # a lost scheduler is reported once, by map(), not by Dask's tracebacks
                logging.getLogger(name).setLevel(logging.CRITICAL)
            try:
                self.client = Client(self.scheduler, timeout=CONNECT_TIMEOUT_S)
            except (OSError, TimeoutError, ValueError) as exc:
                raise SchedulerError(f"--scheduler {self.scheduler}: cannot reach the Dask scheduler "
                                     f"({type(exc).__name__}: {' '.join(str(exc).split())[:200]})") from None
        else:
            self.cluster = LocalCluster(n_workers=self.n_workers, threads_per_worker=1, processes=True,
                                        dashboard_address=":0", silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
        return self

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            try:
                self.client.close(timeout=CONNECT_TIMEOUT_S)
            except Exception:  # noqa: BLE001  a lost scheduler: the client has nothing to close
                pass
        if self.cluster is not None:
            self.cluster.close()

    @property
    def workers(self) -> int:
        return len(self.client.scheduler_info()["workers"]) if self.client is not None else 1

    def map(self, fn: Callable, items: Sequence[tuple], on_done: Callable[[int, Any], None] | None = None) -> list:
        """``fn(*item)`` for every item on the cluster; results in input order; ``on_done(i, result)``
        on the client as each finishes. A task's error stops the map (no new task starts); a lost
        scheduler is a :class:`SchedulerError` saying how many finished and that a rerun resumes."""
        from concurrent.futures import CancelledError

        from dask.distributed import as_completed
        from distributed.comm.core import CommClosedError

        futures = {self.client.submit(fn, *item, retries=1, pure=False): i for i, item in enumerate(items)}
        out: list = [None] * len(items)
        done = 0
        try:
            for fut in as_completed(futures):
                i = futures[fut]
                out[i] = fut.result()
                done += 1
                if on_done is not None:
                    on_done(i, out[i])
        except (CommClosedError, CancelledError) as exc:
            raise SchedulerError(f"lost the Dask scheduler {self.scheduler or '(local cluster)'} "
                                 f"({type(exc).__name__}) after {done} of {len(items)} tasks finished; start it "
                                 "again and run the same command: it resumes with the cases not finished") from None
        except BaseException:
            self._cancel([f for f in futures if not f.done()])  # no new case starts
            raise
        return out

    def _cancel(self, futures: list) -> None:
        try:
            self.client.cancel(futures)
        except Exception:  # noqa: BLE001  the scheduler may be gone too: nothing left to cancel
            pass


def map_cases(cases: Sequence[tuple[Any, Path]], engine: Engine | None = None,
              progress: Callable[[int, float, float], None] | None = None,
              on_done: Callable[[int, dict, bool], None] | None = None,
              kind: CaseKind | None = None) -> list[tuple[dict, bool]]:
    """(summary, resumed) per case, in order. Without an engine: in this process, one after the
    other (``progress(i, t, x)`` within each); with one: on its cluster (one bar over cases).

    Before the first case: the files of the cases to run are checked against the free space
    (``post.disk.check_disk``), then the folder's study lock is taken (``studies.lock``: a second
    study on the same folder is refused) and the finished cases are looked up again under it, so
    no case another study finished meanwhile is run twice. A case whose files do not fit stops
    the study (:func:`_stopped_by_full_disk`). ``kind``: cases other than simulation files (their
    disk check is the caller's)."""
    from ..post.disk import check_disk
    from .lock import study_lock

    kind = kind or _simulations()
    results: list = [None] * len(cases)
    todo = _finished(cases, range(len(cases)), results, on_done, kind)
    if not todo:
        return results
    if kind.worker is run_case:
        check_disk([cases[i] for i in todo])
    with study_lock(Path(cases[todo[0]][1]).parent), _stopped_by_full_disk(cases, results):
        todo = _finished(cases, todo, results, on_done, kind)
        _map_todo(cases, engine, progress, on_done, todo, results, kind)
    return results


def _simulations() -> CaseKind:
    from .run import cached_summary, run_or_resume

    return CaseKind(cached_summary, run_or_resume, run_case)


def _finished(cases: Sequence[tuple[Any, Path]], which, results: list, on_done, kind: CaseKind) -> list[int]:
    """Read back the finished cases among ``which`` into ``results``; the others' indices."""
    todo = []
    for i in which:
        cached = kind.cached(*cases[i])
        if cached is None:
            todo.append(i)
            continue
        results[i] = (cached, True)
        if on_done is not None:
            on_done(i, cached, True)
    return todo


@contextmanager
def _stopped_by_full_disk(cases: Sequence[tuple[Any, Path]], results: list) -> Iterator[None]:
    """A case whose files did not fit stops the study (no new case starts; its folder is left
    marked incomplete, or without summary.json): the error says which case, how many finished,
    and that the same command resumes once space is freed."""
    try:
        yield
    except DiskFullError as exc:
        done = sum(r is not None for r in results)
        failed = Path(exc.file).parent.name
        raise DiskFullError(exc.file, exc.needed_bytes, exc.free_bytes,
                            f"{exc.detail + '; ' if exc.detail else ''}case {failed} failed and the study stopped "
                            f"with {done} of {len(cases)} cases finished. Free space and run the same command "
                            "again: it resumes with the cases not finished") from None


def _map_todo(cases, engine, progress, on_done, todo: list[int], results: list, kind: CaseKind) -> list:
    """Run the cases ``todo``, each one's result recorded when it ends."""
    def finished(i: int, res) -> None:
        results[i] = res
        if on_done is not None:
            on_done(i, *res)

    if engine is None:
        for i in todo:
            cb = (lambda i: (lambda t, x: progress(i, t, x)))(i) if progress else None
            finished(i, kind.run(cases[i][0], cases[i][1], cb))
        return results
    with _bar(len(cases), len(cases) - len(todo)) as bar:
        def done(k: int, res) -> None:
            if isinstance(res, DiskFullError):
                raise res
            finished(todo[k], res)
            bar.update(1)

        engine.map(kind.worker, [(cases[i][0], str(cases[i][1])) for i in todo], done)
    return results


def _bar(total: int, initial: int):
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc="cases", unit="case", file=sys.stderr, leave=False,
                disable=None, dynamic_ncols=True)
