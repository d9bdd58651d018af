"""A run's PNG figures drawn in a second Python process, so that importing matplotlib (0.5-1 s)
and drawing run beside the simulation on the machine's other core instead of after it.

``pantocat run`` starts the process before it simulates (:class:`FigureProcess`); the process
imports matplotlib and the plot code, then waits for one job on its stdin: the run's result (its
pictures' frames left out), its summary and the figures' paths. The run waits for the figures
before it writes the report (which embeds them) and ``summary.json``, so a folder is complete when
the command returns, exactly as when the figures are drawn in-process. If the process fails for
any reason the figures are drawn in-process, so a real error in the plot code is raised there.

Studies do not use it: their warm workers import matplotlib once for all their cases.
The job travels as a pickle between two processes of the same run; nothing user-written is
unpickled (``python -m pantocat.post.figure_process`` reads only its parent's pipe).
"""
from __future__ import annotations

import dataclasses
import os
import pickle
import subprocess
import sys
from pathlib import Path


# Below this estimated run time (solver/cost.py) the figures are drawn in-process: the processes'
# imports (~0.6 s of a core each) then compete with a short run instead of hiding behind it
# (measured, whole `pantocat run` from outside, median of 5: fast lumped run, estimate 3.3 s, 2.11 s
# in-process against 2.31 s; multibody on the fast catenary, estimate 9.2 s, 4.64 s against 4.73 s).
MIN_ESTIMATED_RUN_S = 5.0


def worth_figure_processes(cfg) -> bool:
    """Whether ``pantocat run`` of ``cfg`` draws its figures in second processes."""
    from ..solver.cost import estimate_cost
    return cfg.output.files != "statistics" and estimate_cost(cfg).run_time_s >= MIN_ESTIMATED_RUN_S


class FigureProcess:
    """The second processes (``count``, one per figure drawn at once); ``submit`` hands them
    the job and returns what to wait on."""

    def __init__(self, count: int = 2) -> None:
        self._procs: list[subprocess.Popen] = []
        for _ in range(count):
            try:
                self._procs.append(subprocess.Popen(
                    [sys.executable, "-m", "pantocat.post.figure_process"], stdin=subprocess.PIPE,
                    stdout=subprocess.PIPE, stderr=subprocess.DEVNULL))
            except OSError:
                break

    def submit(self, names: list[str], result, summary: dict, out: Path) -> "_Pending":
        """Send the figures ``names`` into ``out``, shared out between the processes."""
        procs, self._procs = self._procs, []
        light = dataclasses.replace(result, drawing=None)  # the frames are not drawn here: not sent
        jobs = []
        for i, proc in enumerate(procs):
            job = (list(names[i::len(procs)]), light, summary, str(out))
            try:
                proc.stdin.write(pickle.dumps(job, protocol=pickle.HIGHEST_PROTOCOL) if job[0] else b"")
                proc.stdin.close()
            except OSError:
                proc.kill()
                proc.wait()
                proc = None
            jobs.append((proc, job))
        return _Pending(jobs or [(None, (list(names), light, summary, str(out)))])

    def close(self) -> None:
        """Stop unused processes (a run that failed)."""
        for proc in self._procs:
            proc.kill()
            proc.wait()
        self._procs = []

    def __enter__(self) -> "FigureProcess":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class _Pending:
    def __init__(self, jobs: list[tuple[subprocess.Popen | None, tuple]]) -> None:
        self.jobs = jobs

    def wait(self) -> list[Path]:
        """The figures' paths, drawn by the processes, or here where one failed."""
        files = []
        for proc, (names, result, summary, out) in self.jobs:
            if proc is not None:
                # EOF when the process has drawn them (it closes its end before its interpreter's
                # teardown, 0.1-0.5 s, which is not waited for); communicate() would flush the closed stdin
                stdout = proc.stdout.read()
                proc.stdout.close()
                if stdout.decode().split() == names:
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


def _serve() -> int:
    os.nice(10)  # importing beside the run: the simulating process keeps its core (drawing comes after it)
    from . import plots  # noqa: F401  (matplotlib: the import this process exists for)
    from ..solver import result as _result  # noqa: F401  (what unpickling a planar run's result needs;
    # post.lateral, for the 3D figures, imports the pantograph package: only when a job asks for it)
    _warm_up(plots.plt)
    data = sys.stdin.buffer.read()
    if not data:
        return 0  # the run needed no figures
    names, result, summary, out = pickle.loads(data)
    draw_figures(names, result, summary, Path(out))
    sys.stdout.write(" ".join(names) + "\n")
    sys.stdout.flush()
    os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # the parent reads EOF now
    return 0


if __name__ == "__main__":
    sys.exit(_serve())
