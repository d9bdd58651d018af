"""A run's PNG figures drawn in a second process, so that importing matplotlib (0.3-0.5 s) runs
beside the simulation on the machine's other core instead of after it, and the drawing beside the
rest of the files.

``pantocat run`` forks the process before it simulates (:class:`FigureProcess`): a fork, not a new
interpreter, so it starts with pantocat and numpy already imported and costs a few milliseconds.
It imports matplotlib and the plot code, draws a small warm-up figure, then waits for one job on
its pipe: the run's result (its pictures' frames left out), its summary and the figures' paths.
The run waits for the figures before it writes the report (which embeds them) and
``summary.json``, so a folder is complete when the command returns, exactly as when the figures
are drawn in-process. If the process fails for any reason the figures are drawn in-process, so a
real error in the plot code is raised there. Where the platform cannot fork, they are drawn here.

Studies do not use it: their warm workers import matplotlib once for all their cases.
"""
from __future__ import annotations

import dataclasses
import multiprocessing as mp
import os
from pathlib import Path


def worth_figure_processes(cfg) -> bool:
    """Whether ``pantocat run`` of ``cfg`` draws its figures in a second process: whenever it
    writes them (the fork is cheap; measured in docs/performance.md)."""
    return cfg.output.files != "statistics"


class FigureProcess:
    """The second processes (``count``, each drawing its share of the figures: two draw a run's two
    planar figures at once, measured faster than one on the lumped and the multibody fast runs);
    ``submit`` hands them the job and returns what to wait on."""

    def __init__(self, count: int = 2) -> None:
        self._procs: list[tuple[mp.Process, object]] = []
        if "fork" not in mp.get_all_start_methods():
            return
        ctx = mp.get_context("fork")
        for _ in range(count):
            mine, theirs = ctx.Pipe()
            proc = ctx.Process(target=_serve, args=(theirs,), daemon=True)
            try:
                proc.start()
            except OSError:
                break
            theirs.close()
            self._procs.append((proc, mine))

    def submit(self, names: list[str], result, summary: dict, out: Path) -> "_Pending":
        """Send the figures ``names`` into ``out``, shared out between the processes."""
        procs, self._procs = self._procs, []
        light = dataclasses.replace(result, drawing=None)  # the frames are not drawn here: not sent
        jobs = []
        for i, (proc, conn) in enumerate(procs):
            job = (list(names[i::len(procs)]), light, summary, str(out))
            try:
                conn.send(job)
            except (OSError, ValueError):
                _stop(proc, conn)
                proc = conn = None
            jobs.append((proc, conn, job))
        return _Pending(jobs or [(None, None, (list(names), light, summary, str(out)))])

    def close(self) -> None:
        """Stop unused processes (a run that failed, or wrote statistics only)."""
        for proc, conn in self._procs:
            _stop(proc, conn)
        self._procs = []

    def __enter__(self) -> "FigureProcess":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _stop(proc: mp.Process, conn) -> None:
    conn.close()
    proc.kill()
    proc.join()


class _Pending:
    def __init__(self, jobs: list[tuple]) -> None:
        self.jobs = jobs

    def wait(self) -> list[Path]:
        """The figures' paths, drawn by the processes, or here where one failed."""
        files = []
        for proc, conn, (names, result, summary, out) in self.jobs:
            if proc is not None:
                try:
                    drawn = conn.recv()
                except (EOFError, OSError):
                    drawn = None
                conn.close()
                proc.join()
                if drawn == names:
                    files += [Path(out) / n for n in names]
                    continue
            files += draw_figures(names, result, summary, Path(out))
        return files


def figure_names(result) -> list[str]:
    """The PNG figures of a run's folder."""
    names = ["contact_force.png", "uplift.png"]
    return names + (["lateral.png", "strip_use.png"] if result.config.dimensions == 3 else [])


def figure(name: str, result, summary: dict):
    """The matplotlib figure ``name`` (one of :func:`figure_names`) of a run."""
    from .lateral import lateral_figure, strip_use_figure
    from .plots import contact_force_figure, uplift_figure
    draw = {"contact_force.png": lambda: contact_force_figure(result, summary),
            "uplift.png": lambda: uplift_figure(result, summary),
            "lateral.png": lambda: lateral_figure(result),
            "strip_use.png": lambda: strip_use_figure(summary)}
    return draw[name]()


def draw_figures(names: list[str], result, summary: dict, out: Path) -> list[Path]:
    """Draw and save the run figures ``names`` (written atomically) into ``out``."""
    from .output import save_figure
    return [save_figure(figure(n, result, summary), out / n) for n in names]


def _warm_up(plt) -> None:
    """Draw a small figure with text while the run simulates: loads the fonts and the renderer."""
    import io
    fig, ax = plt.subplots(figsize=(2, 1))
    ax.plot([0, 1], [0, 1], label="warm-up")
    ax.legend()
    ax.set_title("warm-up")
    fig.savefig(io.BytesIO(), format="png", dpi=60)
    plt.close(fig)


def _serve(conn) -> None:
    """The forked process: import the plot code beside the run, then draw the job it is sent."""
    os.nice(10)  # importing beside the run: the simulating process keeps its core
    from . import plots
    _warm_up(plots.plt)
    try:
        names, result, summary, out = conn.recv()
    except EOFError:
        return  # the run needed no figures
    try:
        draw_figures(names, result, summary, Path(out))
        conn.send(names)
    except Exception:  # noqa: BLE001  the run draws them again itself, and raises the real error there
        pass
    conn.close()
