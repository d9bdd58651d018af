"""Which defect explains a contact-force record: a search over candidate defects of one line.

Given a force record along the line (position, force: measured, or the ``timeseries.csv`` of a
run) and the healthy line, pantograph and speed, the search runs candidate defects (each one run of
the simulation, the fast solver by default) and ranks them by the misfit of the filtered force
(RMS of the 20 Hz filtered difference over the window, N):

1. speed: the healthy line at the given speed ±2 % (the record's speed is a nuisance parameter:
   an odometer's or a train's speed is known to a few percent); the misfit's minimum over the
   five, refined by a parabola, is the speed of the scan;
2. where: the difference record − healthy, its energy over one dropper interval; the candidates
   sit at the droppers, mid-intervals and supports around the shortest stretch holding half of it,
   one interval added either side (3 to 7 intervals in all);
3. coarse scan: one run per (type, slot) at a reference size; the force's change is nearly linear
   in the size, so each candidate's best size is the least-squares scale of its change onto the
   record's (within the size range), and a defect not tied to a dropper or support (a mass, a
   kink, a worn range: scanned at the mid-intervals) is also shifted along the line by up to
   ±3.3 m; its misfit is the remainder's;
4. refine: the best four (type, slot) run at their fitted sizes and positions; the best two of
   them are run at ±1 % of the scan's speed as well (their own best speed: a strong defect pulls
   the healthy line's), their size fitted once more there, and ranked by their own misfit.

Each run is written into its own folder under the output folder (``force.npz`` and the resolved
configuration); a folder holding the run of the same configuration is read back, so an interrupted
search resumes. The runs of a stage go to Dask through :class:`studies.engine.Engine` (or run in
this process). A too-long dropper hangs slack in the static state (its stretch under load is under
1 mm here): that line is a broken dropper's, and the search reports it as ``dropper_missing``.
"""
from __future__ import annotations

import csv
import json
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from ..config.catenary import CatenaryModel, Defect
from ..config.simulation import SimulationConfig, read_simulation
from ..errors import ConfigError, Problem, SolverError
from ..post.output import atomic_path, plain, write_json
from ..post.statistics import lowpass

SPEED_STEPS = (-0.02, -0.01, 0.0, 0.01, 0.02)   # relative, the healthy runs of stage 1
GRID_STEP_M = 0.1                               # the common position grid of the misfit
REFINE = 4                                      # (type, slot) pairs run at their fitted size
WEAR_LENGTH_M = 10.0                            # a candidate worn range's length


@dataclass(frozen=True)
class SizeRange:
    """A defect type's size: the Defect field, its range as the search and the benchmark draw it
    (|size| for signed types), the reference size of the coarse scan, the unit of reports."""

    field: str
    low: float
    high: float
    reference: float
    signed: bool
    unit: str
    scale: float        # SI -> unit


# The shipped ranges: assumed, typical of installation faults on a 20 kN contact wire (not from a
# standard): a dropper cut 10-40 mm short, a 2-10 kg clamp or splice, 10-30 % of the section worn
# away, an arm 10-40 mm off, a 5-20 mrad kink. stagger_error is 3D only (a planar run ignores it).
SIZES = {
    "dropper_length": SizeRange("error", 0.010, 0.040, -0.020, False, "mm", 1e3),
    "dropper_missing": SizeRange("", 0.0, 0.0, 0.0, False, "", 1.0),
    "point_mass": SizeRange("mass", 2.0, 10.0, 5.0, False, "kg", 1.0),
    "wear": SizeRange("loss", 0.10, 0.30, 0.20, False, "of the section", 1.0),
    "steady_arm": SizeRange("error", 0.010, 0.040, 0.020, True, "mm", 1e3),
    "height_step": SizeRange("angle", 0.005, 0.020, 0.010, True, "mrad", 1e3),
}
# A defect not tied to a dropper or support is scanned at the mid-intervals and shifted along the
# line from there (``fitted``): half an interval either way reaches the droppers too.
SLOT_TYPES = {"dropper": ("dropper_missing", "dropper_length"),
              "mid": ("point_mass", "wear", "height_step"),
              "support": ("steady_arm",)}


@dataclass(frozen=True)
class Slot:
    """A place a defect may sit: a dropper (span, dropper: 1-based), a mid-interval or a support."""

    kind: str
    x: float
    span: int = 0
    dropper: int = 0
    support: int = 0


@dataclass(frozen=True)
class Candidate:
    type: str
    slot: Slot
    size: float          # SI, in the SizeRange's field (dropper_length: the error, negative = short)

    def defect(self) -> Defect:
        s = self.slot
        if self.type in ("dropper_missing", "dropper_length"):
            return Defect(self.type, span=s.span, dropper=s.dropper, error=self.size)
        if self.type == "steady_arm":
            return Defect(self.type, support=s.support, error=self.size)
        if self.type == "point_mass":
            return Defect(self.type, position=s.x, mass=self.size)
        if self.type == "wear":
            return Defect(self.type, position=s.x - WEAR_LENGTH_M / 2, end=s.x + WEAR_LENGTH_M / 2,
                          remaining_section=1.0 - self.size)
        return Defect(self.type, position=s.x, angle=self.size)

    def label(self) -> str:
        r = SIZES[self.type]
        size = f" {self.size * r.scale:+.3g} {r.unit}" if r.field else ""
        return f"{self.type} at {self.slot.x:.2f} m{size}"

    def as_dict(self) -> dict:
        r = SIZES[self.type]
        out = {"type": self.type, "position_m": self.slot.x}
        if self.type in ("dropper_missing", "dropper_length"):
            out.update(span=self.slot.span, dropper=self.slot.dropper)
        elif self.type == "steady_arm":
            out["support"] = self.slot.support
        if r.field:
            key = f"{r.field}_{r.unit}" if r.unit in ("mm", "kg", "mrad") else f"{r.field}_fraction"
            out[key] = self.size * (r.scale if r.unit in ("mm", "kg", "mrad") else 1.0)
        return out


# --- the record -----------------------------------------------------------------------------

POSITION_COLUMNS = ("position", "position_m")
FORCE_COLUMNS = ("force", "force_N")


def _column(header: list[str], names: tuple[str, ...], suffix: str) -> int | None:
    for n in names:
        if n in header:
            return header.index(n)
    hits = [i for i, h in enumerate(header) if h.endswith(suffix) and "filtered" not in h]
    return hits[0] if hits else None


def read_record(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """(position m, force N) of a record CSV: ``position,force`` or a run's ``timeseries.csv``
    (``position_m`` and the first ``*_force_N``). A missing column, a cell that is not a number or
    a position that does not increase is a :class:`ConfigError` naming the file, key and CSV line."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError([Problem(str(path), "", "record file not found")])
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header = [h.strip() for h in rows[0]] if rows else []
    cols = (_column(header, POSITION_COLUMNS, "_position_m"), _column(header, FORCE_COLUMNS, "_force_N"))
    for key, col, names in (("position", cols[0], POSITION_COLUMNS), ("force", cols[1], FORCE_COLUMNS)):
        if col is None:
            raise ConfigError([Problem(str(path), key, f"CSV line 1: missing column {' or '.join(names)}; expected a "
                                       f"header position,force (m, N) or a run's timeseries.csv, got {header}")])
    x, force = [], []
    for n, row in enumerate(rows[1:], start=2):
        for key, col, out in (("position", cols[0], x), ("force", cols[1], force)):
            try:
                out.append(float(row[col]))
            except (ValueError, IndexError):
                raise ConfigError([Problem(str(path), key, f"CSV line {n}: expected a number, got {row}")]) from None
        if len(x) > 1 and not x[-1] > x[-2]:
            raise ConfigError([Problem(str(path), "position", f"CSV line {n}: positions must increase, "
                                       f"{x[-1]:g} m after {x[-2]:g} m")])
    if len(x) < 10:
        raise ConfigError([Problem(str(path), "position", f"needs at least 10 rows, got {len(x)}")])
    return np.array(x), np.array(force)


def filtered_on(grid: np.ndarray, x: np.ndarray, force: np.ndarray, speed: float, cutoff_hz: float) -> np.ndarray:
    """The force low-passed at ``cutoff_hz`` (EN 50317's filter, in time at ``speed``) on ``grid``:
    filtered on a uniform grid of the series' own spacing first, so nothing aliases."""
    if not np.all(np.isfinite(force)):
        return np.full(grid.shape, np.nan)
    dx = float(np.median(np.diff(x)))
    uniform = np.arange(x[0], x[-1], dx)
    f = lowpass(np.interp(uniform, x, force), dx / speed, cutoff_hz)
    return np.interp(grid, uniform, f)


def misfit(a: np.ndarray, b: np.ndarray) -> float:
    """RMS difference (N) of two filtered forces on the same grid (inf for a run that failed)."""
    m = float(np.sqrt(np.mean((a - b) ** 2)))
    return m if np.isfinite(m) else float("inf")


# --- the simulations ------------------------------------------------------------------------

def base_simulation(line: str | Path, pantograph: str | Path, speed: str, start: float = 10.0,
                    solver: str = "fast") -> SimulationConfig:
    """The healthy line's simulation the candidates vary (statistics only: the force is kept)."""
    data = {"name": "locate", "catenary": str(Path(line).resolve()), "speed": speed,
            "pantographs": [{"name": "pantograph", "model": str(Path(pantograph).resolve()), "start": f"{start} m"}],
            "solver": {"mode": solver}, "outputs": {"files": "statistics"}}
    return read_simulation(data, "command line")


def with_candidate(base: SimulationConfig, cand: Candidate | None, speed: float) -> SimulationConfig:
    defects = () if cand is None else (cand.defect(),)
    return replace(base, speed=speed, catenary=replace(base.catenary, defects=base.catenary.defects + defects))


def _resolved(cfg: SimulationConfig) -> dict:
    from .run import resolved_configuration

    return json.loads(json.dumps(plain(resolved_configuration(cfg))))


def run_candidate(cfg: SimulationConfig, folder: str) -> str:
    """What a worker runs: one simulation, its force along the line into ``folder/force.npz`` (the
    folder's run of the same configuration is kept)."""
    import os

    os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
    from .run import simulate

    out = Path(folder)
    if _cached(cfg, out):
        return folder
    out.mkdir(parents=True, exist_ok=True)
    name = cfg.pantographs[0].name
    try:
        result = simulate(cfg)
        x, force = result.positions[name], result.total_force(name)
    except SolverError as exc:  # a candidate that does not run is no explanation: recorded, not fatal
        (out / "failed.txt").write_text(str(exc))
        x, force = np.array([0.0, cfg.catenary.length]), np.full(2, np.nan)
    atomic_path(out / "force.npz", lambda p: _save(p, x, force))
    write_json(out / "resolved_config.json", _resolved(cfg))  # written last: the run is complete
    return folder


def _save(path: Path, x: np.ndarray, force: np.ndarray) -> None:
    with open(path, "wb") as f:
        np.savez(f, position=x, force=force)


def _cached(cfg: SimulationConfig, out: Path) -> bool:
    try:
        return json.loads((out / "resolved_config.json").read_text()) == _resolved(cfg) and (out / "force.npz").is_file()
    except (OSError, ValueError):
        return False


def load_force(folder: str | Path) -> tuple[np.ndarray, np.ndarray]:
    with np.load(Path(folder) / "force.npz") as z:
        return z["position"], z["force"]


class Runner:
    """Runs batches of candidate simulations into folders, on an engine or in this process."""

    def __init__(self, out: Path, engine=None, log: Callable[[str], None] | None = None):
        self.out, self.engine, self.log = out, engine, log or (lambda m: None)
        self.runs = 0

    def run(self, cases: list[tuple[SimulationConfig, str]]) -> list[tuple[np.ndarray, np.ndarray]]:
        todo = [(cfg, str(self.out / name)) for cfg, name in cases if not _cached(cfg, self.out / name)]
        t0 = time.perf_counter()
        if self.engine is None:
            for cfg, folder in todo:
                run_candidate(cfg, folder)
        elif todo:
            self.engine.map(run_candidate, todo)
        self.runs += len(todo)
        if todo:
            self.log(f"{len(todo)} run(s) in {time.perf_counter() - t0:.0f} s ({len(cases) - len(todo)} resumed)")
        return [load_force(self.out / name) for _, name in cases]


# --- the search -----------------------------------------------------------------------------

def slots(model: CatenaryModel, lo: float, hi: float) -> list[Slot]:
    """The droppers, supports and mid-points between them (a hard spot between droppers) in [lo, hi]."""
    points = []
    for i, xs in enumerate(model.support_x, start=1):
        points.append(Slot("support", xs, support=i))
    for s, positions in enumerate(model.dropper_positions, start=1):
        for k, p in enumerate(positions, start=1):
            points.append(Slot("dropper", model.support_x[s - 1] + p, span=s, dropper=k))
    points.sort(key=lambda p: p.x)
    mids = [Slot("mid", 0.5 * (a.x + b.x)) for a, b in zip(points, points[1:])]
    return [p for p in sorted(points + mids, key=lambda p: p.x) if lo <= p.x <= hi]


def dropper_interval(model: CatenaryModel, x: float) -> float:
    """The dropper interval (m) at ``x``: between the droppers (or supports) either side of it."""
    pts = sorted([p.x for p in slots(model, -np.inf, np.inf) if p.kind != "mid"])
    i = int(np.clip(np.searchsorted(pts, x), 1, len(pts) - 1))
    return pts[i] - pts[i - 1]


def where(grid: np.ndarray, residual: np.ndarray, model: CatenaryModel) -> tuple[float, float]:
    """The range (m) the defect is looked for in: around the shortest stretch holding half of the
    residual's energy (its square, averaged over one dropper interval), 1.5 intervals added before
    and one after, 3 to 8 intervals long. A heavy defect acts well before the pantograph reaches it (the
    wire's waves run ahead of it), so the residual's peak alone may lie 25 m before the defect."""
    interval = float(np.median(np.diff([p.x for p in slots(model, grid[0], grid[-1]) if p.kind != "mid"])))
    n = max(int(round(interval / GRID_STEP_M)), 1)
    energy = np.convolve(residual ** 2, np.ones(n) / n, mode="same")
    c = np.concatenate([[0.0], np.cumsum(energy)]) / max(float(np.sum(energy)), 1e-300)
    ends = np.searchsorted(c, c[:-1] + 0.5)            # for each start, where half the energy is reached
    ok = ends < len(c)
    starts = np.flatnonzero(ok)
    i = int(starts[np.argmin(ends[ok] - starts)])
    a, b = grid[i], grid[min(int(ends[i]), len(grid) - 1)]
    # a dropper's or an arm's change follows the pantograph past it: more margin before than after
    a, b = a - 1.5 * interval, b + interval
    extra = max(3.0 * interval - (b - a), 0.0) - max((b - a) - 8.0 * interval, 0.0)
    return float(a - extra / 2), float(b + extra / 2)


FREE_POSITION = ("point_mass", "wear", "height_step")   # not tied to a dropper or support
SHIFT_M = 3.3                                           # ± shift scanned: half the longest interval


def _scale(cand: Candidate, signature: np.ndarray, residual: np.ndarray) -> tuple[float, float]:
    """(size, predicted misfit) of the signature scaled by least squares within the size range."""
    r = SIZES[cand.type]
    ss = float(signature @ signature)
    a = float(signature @ residual) / ss if ss > 0 else 0.0
    hi = r.high / abs(r.reference)
    a = float(np.clip(a, -hi if r.signed else 0.0, hi))
    return a * r.reference, misfit(residual, a * signature)


def fitted(cand: Candidate, signature: np.ndarray, residual: np.ndarray) -> tuple[Candidate, float]:
    """The candidate at the size (and, for a defect not tied to a dropper or support, the position
    within ±SHIFT_M) whose force change, scaled linearly and shifted along the line, best matches the
    residual; and its predicted misfit. ``signature``: the change at the reference size."""
    if not SIZES[cand.type].field:
        return cand, misfit(residual, signature)
    n = int(round(SHIFT_M / GRID_STEP_M)) if cand.type in FREE_POSITION else 0
    best = (np.inf, 0.0, 0)
    for k in range(-n, n + 1):
        shifted = np.zeros_like(signature)
        if k >= 0:
            shifted[k:] = signature[:len(signature) - k]
        else:
            shifted[:k] = signature[-k:]
        size, m = _scale(cand, shifted, residual)
        best = min(best, (m, size, k))
    m, size, k = best
    slot = replace(cand.slot, x=cand.slot.x + k * GRID_STEP_M) if k else cand.slot
    return replace(cand, size=size, slot=slot), m


def _name(stage: str, cand: Candidate | None, speed: float) -> str:
    what = "healthy" if cand is None else f"{cand.type}-{cand.slot.x:.2f}m-{cand.size:+.5g}"
    return f"{stage}/{what}-{speed * 3.6:.2f}kmh"


@dataclass
class Search:
    """One search's inputs and what it has found so far."""

    base: SimulationConfig
    grid: np.ndarray
    record: np.ndarray        # filtered record on the grid
    runner: Runner

    def forces(self, stage: str, runs: list[tuple[Candidate | None, float]]) -> list[np.ndarray]:
        """The filtered force on the grid of each (candidate or healthy, speed m/s), one batch."""
        cases = [(with_candidate(self.base, c, v), _name(stage, c, v)) for c, v in runs]
        fc = self.base.analysis.filter_hz
        return [filtered_on(self.grid, x, f, v, fc) for (x, f), (_, v) in zip(self.runner.run(cases), runs)]

    def speeds(self, cands: list[Candidate | None], given: float, steps=SPEED_STEPS,
               known: list[np.ndarray] | None = None) -> list[tuple[float, list[dict]]]:
        """The speed (m/s) at which each candidate fits the record best, ``given`` × (1 + steps): a
        parabola through the misfits' minimum; and the scan, per candidate (one batch of runs).
        ``known``: each candidate's force at ``given`` already run (step 0 is then not run again)."""
        speeds = [given * (1 + e) for e in steps]
        todo = [(c, v) for k, c in enumerate(cands) for e, v in zip(steps, speeds) if not (known and e == 0.0)]
        forces = iter(self.forces("speed", todo))
        out = []
        for k in range(len(cands)):
            m = np.array([misfit(self.record, known[k] if known and e == 0.0 else next(forces)) for e in steps])
            i = int(np.clip(np.argmin(m), 1, len(m) - 2))
            c = np.polyfit(speeds[i - 1:i + 2], m[i - 1:i + 2], 2)
            best = float(-c[1] / (2 * c[0])) if c[0] > 0 else speeds[int(np.argmin(m))]
            out.append((float(np.clip(best, speeds[0], speeds[-1])),
                        [{"speed_kmh": v * 3.6, "misfit_N": float(e)} for v, e in zip(speeds, m)]))
        return out

    def final(self, ranking: list[tuple], speed: float, keep: int = 2) -> list[tuple]:
        """The best ``keep`` candidates of ``refine`` at their own best speed (``speed`` ± 1 %),
        their size fitted again there: (misfit, candidate, speed m/s, the speed scan), best first."""
        cands = [c for _, c, _ in ranking[:keep]]
        found = self.speeds(cands, speed, (-0.01, 0.0, 0.01), known=[f for _, _, f in ranking[:keep]])
        pairs = self.forces("final", [run for c, (v, _) in zip(cands, found) for run in ((None, v), (c, v))])
        fits = []
        for k, cand in enumerate(cands):
            healthy, change = pairs[2 * k], pairs[2 * k + 1]
            scale = SIZES[cand.type].reference / cand.size if cand.size else 1.0
            fit, _ = fitted(cand, (change - healthy) * scale, self.record - healthy)
            fits.append(fit if fit.size != 0.0 else cand)
        forces = self.forces("final", [(f, v) for f, (v, _) in zip(fits, found)])
        out = [(misfit(self.record, f), c, v, scan) for f, c, (v, scan) in zip(forces, fits, found)]
        return sorted(out, key=lambda r: r[0])

    def coarse(self, model: CatenaryModel, lo: float, hi: float, speed: float, healthy: np.ndarray) -> list[tuple]:
        """Every (type, slot) in [lo, hi] at its reference size, fitted in size: (misfit, candidate,
        force change at the reference size), best first."""
        # every support of the window, not only of the range: an arm changes the force by a few
        # newtons, so the residual a speed error leaves may not point at it (three runs here)
        places = slots(model, lo, hi) + [s for s in slots(model, self.grid[0], self.grid[-1])
                                          if s.kind == "support" and not lo <= s.x <= hi]
        cands = [Candidate(t, s, SIZES[t].reference) for s in places for t in SLOT_TYPES[s.kind]
                 if t != "wear" or WEAR_LENGTH_M / 2 <= s.x <= model.length - WEAR_LENGTH_M / 2]
        residual = self.record - healthy
        rows = []
        for c, f in zip(cands, self.forces("coarse", [(c, speed) for c in cands])):
            fit, m = fitted(c, f - healthy, residual)
            rows.append((m, fit, f - healthy))
        return sorted(rows, key=lambda r: r[0])

    def refine(self, coarse: list[tuple], speed: float) -> list[tuple[float, Candidate, np.ndarray]]:
        """The best (type, slot) pairs run at their fitted sizes: (misfit, candidate, force), best first."""
        runs = [c for _, c, _ in coarse[:REFINE] if c.size != 0.0 or not SIZES[c.type].field]
        out = [(misfit(self.record, f), c, f) for c, f in zip(runs, self.forces("refine", [(c, speed) for c in runs]))]
        return sorted(out, key=lambda r: r[0])


def locate(record: str | Path, base: SimulationConfig, out: str | Path, engine=None,
           log: Callable[[str], None] | None = None) -> dict:
    """Search the defect that best explains ``record`` on ``base``'s line; writes ``locate.json``
    (and returns it, with the arrays of the figure under ``_figure``)."""
    from .lock import study_lock

    out, log = Path(out), log or (lambda m: None)
    t0 = time.perf_counter()
    x, force = read_record(record)
    lo, hi = base.section()
    lo, hi = max(lo, x[0] + 5.0), min(hi, x[-1] - 5.0)
    if hi - lo < 10.0:
        raise ConfigError([Problem(str(record), "position", f"covers {x[0]:g} to {x[-1]:g} m: less than 10 m of "
                                   f"the analysis section {base.section()[0]:g} to {base.section()[1]:g} m")])
    grid = np.arange(lo, hi, GRID_STEP_M)
    model = base.catenary
    with study_lock(out):
        search = Search(base, grid, None, Runner(out, engine, log))
        search.record = filtered_on(grid, x, force, base.speed, base.analysis.filter_hz)
        (speed, scan), = search.speeds([None], base.speed)
        healthy = search.forces("healthy", [(None, speed)])[0]
        region = where(grid, search.record - healthy, model)
        log(f"healthy line fits best at {speed * 3.6:.2f} km/h; looking between {region[0]:.1f} and {region[1]:.1f} m")
        coarse = search.coarse(model, *region, speed, healthy)
        final = search.final(search.refine(coarse, speed), speed)
        log(f"best: {final[0][1].label()} at {final[0][2] * 3.6:.2f} km/h" if final else "no candidate")
        best = search.forces("final", [(final[0][1], final[0][2])])[0] if final else healthy
    result = _result(record, base, region, coarse, final, misfit(search.record, healthy))
    result["healthy_speed_kmh"], result["healthy_speed_scan"] = speed * 3.6, scan
    result["runs"], result["wall_time_s"] = search.runner.runs, time.perf_counter() - t0
    write_json(out / "locate.json", result)
    result["_figure"] = {"grid": grid, "record": search.record, "healthy": healthy, "coarse": coarse,
                         "best": best}
    return result


def _result(record, base: SimulationConfig, region, coarse, final, healthy_misfit: float) -> dict:
    model = base.catenary
    ranking = [{**c.as_dict(), "misfit_N": m, "speed_kmh": v * 3.6, "label": c.label(), "speed_scan": scan}
               for m, c, v, scan in final]
    best = dict(ranking[0], dropper_interval_m=dropper_interval(model, final[0][1].slot.x)) if final else None
    return {
        "record": str(record), "line": model.file, "pantograph": base.pantographs[0].model.file,
        "speed_given_kmh": base.speed * 3.6, "speed_found_kmh": best["speed_kmh"] if best else None,
        "window_m": [float(base.section()[0]), float(base.section()[1])], "searched_m": list(region),
        "filter_hz": base.analysis.filter_hz, "misfit_healthy_N": healthy_misfit,
        "best": best, "ranking": ranking,
        "coarse": [{**c.as_dict(), "misfit_N": m, "label": c.label()} for m, c, _ in coarse],
        "sizes": {t: {"field": r.field, "range": [r.low * r.scale, r.high * r.scale], "unit": r.unit,
                      "signed": r.signed} for t, r in SIZES.items()},
    }


def locate_figure(result: dict):
    """The misfit map of the coarse scan (type × position, the fitted size's misfit) and the record
    against the healthy line and the best candidate."""
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(2, 1, figsize=(11, 7), sharex=True, layout="constrained")
    types = list(SIZES)
    rows = result["coarse"]
    sc = ax.scatter([r["position_m"] for r in rows], [types.index(r["type"]) for r in rows],
                    c=[r["misfit_N"] for r in rows], cmap="viridis_r", s=60, marker="s")
    fig.colorbar(sc, ax=[ax, bx], label="misfit of the filtered force [N]")  # both panels the same width
    if result["best"]:
        ax.plot(result["best"]["position_m"], types.index(result["best"]["type"]), "r*", ms=16, label="best")
        ax.legend(loc="upper right")
    ax.set_yticks(range(len(types)), types)
    ax.set_title(f"coarse scan at the given {result['speed_given_kmh']:.1f} km/h; the best candidate fits at "
                 f"{result['speed_found_kmh'] or 0:.1f} km/h")
    f = result["_figure"]
    bx.plot(f["grid"], f["record"], color="k", lw=1.2, label="record (filtered)")
    bx.plot(f["grid"], f["healthy"], color="tab:blue", lw=0.9, label="healthy line")
    bx.plot(f["grid"], f["best"], color="tab:red", lw=0.9, ls="--",
            label=result["best"]["label"] if result["best"] else "best")
    bx.set_xlabel("position along the line [m]")
    bx.set_ylabel("contact force [N]")
    bx.legend(loc="upper right", fontsize=8)
    return fig


# --- records made by a run (the recognition example and its benchmark) -----------------------

def draw_defect(model: CatenaryModel, rng: np.random.Generator, lo: float, hi: float) -> Defect:
    """One defect drawn from the shipped ranges in [lo, hi]: a type (planar ones), then a dropper or
    support there, or a position (uniform), and a size (uniform in the range, a random sign where
    the type is signed; a dropper too long or too short alike, a worn range 5-15 m long)."""
    kind = str(rng.choice(list(SIZES)))
    r = SIZES[kind]
    size = float(rng.uniform(r.low, r.high)) * (float(rng.choice([-1.0, 1.0])) if r.signed or kind == "dropper_length"
                                                 else 1.0)
    kind_of_slot = {"steady_arm": "support"}.get(kind, "dropper")
    places = [s for s in slots(model, lo, hi) if s.kind == kind_of_slot] or [
        min((s for s in slots(model, -np.inf, np.inf) if s.kind == kind_of_slot), key=lambda s: abs(s.x - (lo + hi) / 2))]
    slot = places[int(rng.integers(len(places)))]
    x = float(rng.uniform(lo, hi))
    if kind == "wear":
        half = float(rng.uniform(2.5, 7.5))
        return Defect(kind, position=x - half, end=x + half, remaining_section=1.0 - size)
    if kind in ("point_mass", "height_step"):
        return replace(Candidate(kind, Slot("mid", x), size).defect())
    return Candidate(kind, slot, size).defect()


def defect_position(model: CatenaryModel, d: Defect) -> float:
    """Where a defect is along the line (m): its dropper, support, position or the worn range's middle."""
    if d.type in ("dropper_length", "dropper_missing"):
        return model.support_x[d.span - 1] + model.dropper_positions[d.span - 1][d.dropper - 1]
    if d.type in ("steady_arm", "stagger_error"):
        return model.support_x[d.support - 1]
    return 0.5 * (d.position + d.end) if d.type == "wear" else d.position


def make_record(base: SimulationConfig, defect: Defect, speed: float, noise: float, rng: np.random.Generator,
                path: str | Path, every: int = 1) -> Path:
    """A record as a recording car gives it: a run of ``base`` with ``defect`` at ``speed`` (m/s),
    Gaussian noise of ``noise`` × the mean force on every sample, every ``every``-th sample kept;
    written as ``position,force``."""
    from ..post.output import write_csv
    from .run import simulate

    cfg = replace(base, speed=speed, catenary=replace(base.catenary, defects=base.catenary.defects + (defect,)))
    result = simulate(cfg)
    name = cfg.pantographs[0].name
    x, f = result.positions[name], result.total_force(name)
    f = f + rng.normal(0.0, noise * float(np.mean(f)), size=f.shape)
    return write_csv(path, {"position": x[::every], "force": f[::every]}, precision=7)
