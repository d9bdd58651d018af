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
from pathlib import Path
from typing import Any, Callable, Sequence

from ..errors import PantocatError

CONNECT_TIMEOUT_S = 5


class SchedulerError(PantocatError):
    """The Dask scheduler could not be reached (exit 2)."""


def run_case(cfg, folder: str) -> tuple[dict, bool]:
    """What a worker runs: one simulation into ``folder`` (or its finished result)."""
    os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
    os.environ.setdefault("MPLBACKEND", "Agg")
    from .run import run_or_resume

    return run_or_resume(cfg, folder)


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
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()

    @property
    def workers(self) -> int:
        return len(self.client.scheduler_info()["workers"]) if self.client is not None else 1

    def map(self, fn: Callable, items: Sequence[tuple], on_done: Callable[[int, Any], None] | None = None) -> list:
        """``fn(*item)`` for every item on the cluster; results in input order; ``on_done(i, result)``
        on the client as each finishes."""
        from dask.distributed import as_completed

        futures = {self.client.submit(fn, *item, retries=1, pure=False): i for i, item in enumerate(items)}
        out: list = [None] * len(items)
        for fut in as_completed(futures):
            i = futures[fut]
            out[i] = fut.result()
            if on_done is not None:
                on_done(i, out[i])
        return out


def map_cases(cases: Sequence[tuple[Any, Path]], engine: Engine | None = None,
              progress: Callable[[int, float, float], None] | None = None,
              on_done: Callable[[int, dict, bool], None] | None = None) -> list[tuple[dict, bool]]:
    """(summary, resumed) per case, in order. Without an engine: in this process, one after the
    other (``progress(i, t, x)`` within each); with one: on its cluster (one bar over cases)."""
    from .run import cached_summary, run_or_resume

    results: list = [None] * len(cases)
    todo = []
    for i, (cfg, folder) in enumerate(cases):
        cached = cached_summary(cfg, folder)
        if cached is not None:
            results[i] = (cached, True)
            if on_done is not None:
                on_done(i, cached, True)
        else:
            todo.append(i)
    if engine is None:
        for i in todo:
            cb = (lambda i: (lambda t, x: progress(i, t, x)))(i) if progress else None
            results[i] = run_or_resume(cases[i][0], cases[i][1], cb)
            if on_done is not None:
                on_done(i, *results[i])
        return results
    with _bar(len(cases), len(cases) - len(todo)) as bar:
        def done(k: int, res) -> None:
            results[todo[k]] = res
            bar.update(1)
            if on_done is not None:
                on_done(todo[k], *res)

        engine.map(run_case, [(cases[i][0], str(cases[i][1])) for i in todo], done)
    return results



def _bar(total: int, initial: int):
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc="cases", unit="case", file=sys.stderr, leave=False,
                disable=None, dynamic_ncols=True)
