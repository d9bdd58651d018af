"""Throughput of an optimisation on the Dask engine, one worker against two, side by side
(docs/head-suspension.md, issue #13's figure: evaluations per hour on 2 workers >= 1.8x one).

    python docs/scripts/optimise_throughput.py [STUDY] [--out DIR] [--quick]

Runs ``pantocat optimise STUDY --workers 1`` and then ``--workers 2`` as separate processes into
fresh folders, timed from outside (cluster start-up included), with the CPU time of the process
tree beside the wall time (on a shared machine the wall time follows the other users' load). The
same seed gives the same designs: the two runs' evaluations are compared. Writes
``optimise-throughput.json`` into ``--out`` (default docs/img). ``--quick``: the same problem on a
20 m stretch with a budget of 4.
"""
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _quick import quick_requested  # noqa: E402


def _option(name: str, default: str) -> str:
    args = sys.argv[1:]
    return args[args.index(name) + 1] if name in args[:-1] else default


def _study() -> str:
    args = sys.argv[1:]
    given = [a for i, a in enumerate(args) if not a.startswith("--") and (i == 0 or args[i - 1] != "--out")]
    return given[0] if given else str(ROOT / "studies" / "head-suspension-optimise-quick.yaml")


def _quick_study(folder: Path) -> Path:
    """The quick optimisation on a 20 m stretch, budget 4 (a test runs it end to end)."""
    studies = ROOT / "studies"
    sim = (studies / "head-suspension-pneumatic-300kmh.yaml").read_text().replace("../models", str(ROOT / "models"))
    sim += "distance: 20 m\nanalysis:\n  filter: 20 Hz\n  section: [15 m, 30 m]\n"
    sim = sim.replace("analysis:\n  filter: 20 Hz\noutputs", "outputs", 1)
    (folder / "sim.yaml").write_text(sim)
    opt = (studies / "head-suspension-optimise-quick.yaml").read_text()
    opt = opt.replace("simulation: head-suspension-pneumatic-300kmh.yaml", "simulation: sim.yaml")
    opt = opt.replace("budget: 12", "budget: 4").replace("population: 6", "population: 4")
    (folder / "opt.yaml").write_text(opt)
    return folder / "opt.yaml"


def _run(study: Path, out: Path, workers: int) -> dict:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "pantocat", "optimise", str(study), "--out", str(out),
                           "--workers", str(workers)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"pantocat optimise --workers {workers} failed ({done.returncode}):\n{done.stderr[-2000:]}")
    record = json.loads((out / "optimisation.json").read_text())
    n = len(record["evaluations"])
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"workers": workers, "evaluations": n, "wall_s": wall, "cpu_s": cpu,
            "evaluations_per_hour": 3600.0 * n / wall, "objectives": [e["objective"] for e in record["evaluations"]]}


def main() -> None:
    out_dir = Path(_option("--out", str(ROOT / "docs" / "img")))
    with tempfile.TemporaryDirectory(prefix="pantocat-throughput-") as tmp:
        tmp = Path(tmp)
        study = _quick_study(tmp) if quick_requested() else Path(_study()).resolve()
        load = os.getloadavg()[0]
        runs = [_run(study, tmp / f"w{w}", w) for w in (1, 2)]
    ratio = runs[1]["evaluations_per_hour"] / runs[0]["evaluations_per_hour"]
    same = runs[0]["objectives"] == runs[1]["objectives"]
    for r in runs:
        print(f"{r['workers']} worker(s): {r['evaluations']} evaluations in {r['wall_s']:.1f} s wall, "
              f"{r['cpu_s']:.1f} s CPU -> {r['evaluations_per_hour']:.1f} evaluations/hour")
    print(f"ratio 2 workers / 1 worker: {ratio:.2f} (same evaluations: {same}; load average at start {load:.2f})")
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "optimise-throughput.json").write_text(json.dumps(
        {"study": str(study.name), "quick": quick_requested(), "load_average_at_start": load, "runs": runs,
         "ratio": ratio, "same_evaluations": same}, indent=1))


if __name__ == "__main__":
    main()
