"""``pantocat validate cosim``: the three-step numerical validation of an FE-MB co-simulation.

1. The dynamic impedance of the full pantograph by imposed displacement at three points: the
   strips (``frf.frf``), the upper arm and the knee (``frf_points.frf_at``), 0.5-20 Hz.
2. An equivalent 3-mass chain identified from the three FRFs by a non-gradient optimiser
   (``identify_points``: Nelder-Mead from the strips-only differential-evolution fit), the fit
   residual reported per point.
3. The co-simulation (``solver: mode: cosim``) of the full pantograph against the FE-only
   (monolithic) run of the identified chain over a 400 m section of a long line at 300 km/h:
   mean, sigma, F_max, F_min of both, their differences, one table, one figure (both force
   traces filtered at 20 Hz) and ``cosim-validation.json``.

Acceptance (the procedure's figures): sigma of the co-simulation within 5 % of the identified
chain's FE-only run, mean within 2 %, the identified FRF within 10 % of the full model's over
0.5-20 Hz at the strips.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np

from ..config.catenary import CatenaryModel, load_catenary
from ..config.fields import load_yaml_file
from ..config.pantograph import PantographModel, load_pantograph
from ..config.simulation import SimulationConfig, load_simulation, read_simulation, with_mode
from ..errors import ConfigError, Problem

if TYPE_CHECKING:   # Exudyn behind these: imported where the steps run, after the input is checked
    from ..solver.result import RunResult
    from .identify_points import PointIdentification

FRF_POINTS = ("strips", "upper_arm", "knee")
FREQUENCIES = np.geomspace(0.5, 20.0, 24)   # Hz
ENTRY_SPANS = EXIT_SPANS = 2                 # spans before and after the section: run-in, end anchors
LIMITS = {"std_percent": 5.0, "mean_percent": 2.0, "frf_strips_percent": 10.0}
# where a point's name lives in a multibody file (the knee is the joint of that name)
_POINT_KEYS = {"knee": "joints", "upper_arm": "bodies"}


@dataclass(frozen=True)
class CosimValidation:
    """What the three steps run on: the full pantograph and the simulation of step 3 (cosim)."""

    pantograph: PantographModel
    simulation: SimulationConfig
    points: tuple[str, ...]
    frequencies: np.ndarray


def _check_points(model: PantographModel, points: tuple[str, ...]) -> None:
    """Every asked point is one the pantograph file names (else its file and key, exit 2)."""
    # the names pantograph.multibody.response_points measures, read off the file (no Exudyn import)
    have = set()
    if model.type == "multibody":
        have |= {"knee"} if any(j.name == "knee" for j in model.joints) else set()
        have |= {"upper_arm"} if any(b.name == "upper_arm" for b in model.bodies) else set()
    problems = []
    for p in points:
        if p == "strips" or p in have:
            continue
        key = _POINT_KEYS.get(p, model.strips_key)
        what = {"knee": "a joint named 'knee'", "upper_arm": "a body named 'upper_arm'"}.get(p, f"a point '{p}'")
        problems.append(Problem(model.file, key, f"the FRF point '{p}' needs {what}; this file has none "
                                                 f"(FRF points it has: {', '.join(['strips', *sorted(have)])})"))
    if problems:
        raise ConfigError(problems)


def _section(line: CatenaryModel, length: float) -> tuple[float, float]:
    """The analysis section after the entry spans, refused (file and key) if the exit spans do not fit."""
    spans = np.cumsum([0.0, *line.span_lengths])
    lo = float(spans[ENTRY_SPANS])
    need = lo + length + float(sum(line.span_lengths[-EXIT_SPANS:]))
    if need > line.length + 1e-9:
        raise ConfigError([Problem(line.file, "spans", f"{len(line.span_lengths)} spans ({line.length:g} m) are too short "
                                   f"for a {length:g} m analysis section with {ENTRY_SPANS} entry and {EXIT_SPANS} exit "
                                   f"spans: {need:g} m needed")])
    return lo, lo + length


def _simulation(pantograph: str, line: str, speed_kmh: float, dimensions: int, section: tuple[float, float],
                file: str) -> SimulationConfig:
    data = {"name": f"cosim validation: {Path(pantograph).stem} on {Path(line).stem}", "dimensions": dimensions,
            "catenary": str(Path(line).resolve()),
            "pantographs": [{"name": "pantograph", "model": str(Path(pantograph).resolve()), "start": "10 m"}],
            "speed": f"{speed_kmh:g} km/h",
            "contact": {"stiffness": {"value": "50 kN/m", "provenance": "assumed",
                                      "source": "penalty stiffness commonly used (EN 50318 secondary)"}},
            "solver": {"mode": "cosim", "time_step": "1 ms", "spectral_radius": 0.5},
            "analysis": {"section": [f"{section[0]:g} m", f"{section[1]:g} m"], "filter": "20 Hz"}}
    return read_simulation(data, file)


def setup(path: str, line: str | None = None, *, section_length: float = 400.0, speed_kmh: float = 300.0,
          dimensions: int = 3, points: tuple[str, ...] = FRF_POINTS) -> CosimValidation:
    """From a pantograph file and ``line`` (a catenary file), or from a simulation file with one
    pantograph (its line, speed, dimensions, contact and solver step kept; its section and the
    pantograph's start set here). Everything is checked before anything long runs."""
    data = load_yaml_file(path)
    if isinstance(data, dict) and "catenary" in data:
        cfg = load_simulation(path)
        model, cat = cfg.pantographs[0].model, cfg.catenary
        sec = _section(cat, section_length)
        cfg = replace(cfg, solver=with_mode(cfg.solver, "cosim"), distance=None,
                      pantographs=(replace(cfg.pantographs[0], start=10.0),),
                      analysis=replace(cfg.analysis, section=sec))
    else:
        if line is None:
            raise ConfigError([Problem(path, "", "a pantograph file needs the line: --line LINE.yaml")])
        model, cat = load_pantograph(path), load_catenary(line)
        sec = _section(cat, section_length)
        cfg = _simulation(path, line, speed_kmh, dimensions, sec, str(path))
    _check_points(model, points)
    _check_buildable(cfg)
    return CosimValidation(model, cfg, tuple(points), FREQUENCIES)


def _check_buildable(cfg: SimulationConfig) -> None:
    """Build the pantograph as the co-simulation's MB side will, in a scratch system, so that a
    pantograph it cannot build is refused (its file and key) before the FRFs run."""
    p = cfg.pantographs[0]
    reach = getattr(getattr(p.model, "actuation", None), "working_range", None)
    if reach is not None:  # the linkage's reach, before Exudyn is imported (seconds on a busy machine)
        h = cfg.catenary.contact_wire_height - p.model.roof_height
        if not reach[0] - 0.05 <= h <= reach[1] + 0.05:
            raise ConfigError([Problem(p.model.file, "actuation.working_range",
                                       f"the contact wire is {h:.3f} m above the roof datum (contact_wire_height "
                                       f"{cfg.catenary.contact_wire_height:g} m, base.roof_height {p.model.roof_height:g} m), "
                                       f"outside the working range {reach[0]:.2f}-{reach[1]:.2f} m: the pantograph "
                                       "cannot reach the contact wire")])
    import exudyn as exu

    from ..pantograph import build_pantograph, own_system_dimensions

    sc = exu.SystemContainer()
    dims = 3 if cfg.dimensions == 3 else own_system_dimensions(p.model)
    build_pantograph(sc.AddSystem(), p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=0.0, keep=[],
                     rail_level=-cfg.catenary.contact_wire_height, dimensions=dims)


def point_frfs(v: CosimValidation, progress: Callable[[str, float], None] | None = None) -> dict:
    """Step 1: the FRF at each point, ``progress(point, f)`` after each frequency."""
    from .frf import frf
    from .frf_points import frf_at

    out = {}
    for p in v.points:
        cb = (lambda f, p=p: progress(p, f)) if progress else None
        out[p] = (frf(v.pantograph, v.frequencies, progress=cb) if p == "strips"
                  else frf_at(v.pantograph, p, v.frequencies, drive_stiffness=2e7, progress=cb))
    return out


def source_static_stiffness(v: CosimValidation) -> float:
    """The full pantograph's quasi-static stiffness at the strips (N/m) at the line's contact wire
    height and the run's speed: a linkage's from its static force against height, a chain's from its
    springs."""
    from ..pantograph import kind_of, own_system_dimensions
    from .identify_points import chain_point_stiffness

    model = v.pantograph
    if kind_of(model).linkage:
        from .static_force import static_stiffness

        dims = 3 if v.simulation.dimensions == 3 else own_system_dimensions(model)
        return static_stiffness(model, v.simulation.catenary.contact_wire_height, v.simulation.speed, dims)
    return float(chain_point_stiffness(model, np.zeros(1), 0)[0].real)


def identified_case(v: CosimValidation, ident: PointIdentification) -> SimulationConfig:
    """The FE-only (monolithic) run of the identified chain: the same simulation, the chain in place
    of the full pantograph."""
    p = v.simulation.pantographs[0]
    return replace(v.simulation, solver=with_mode(v.simulation.solver, "monolithic"),
                   pantographs=(replace(p, model=ident.model),))


def compare_runs(cosim: RunResult, fe_only: RunResult) -> dict:
    """Mean, sigma, F_max, F_min (20 Hz filtered, over the section) of both runs and their differences."""
    from ..post.compare import COMPARED, statistics_table

    rows = statistics_table(cosim, fe_only)
    return {r["quantity"]: {"fe_only_identified": r["reference"], "cosim_full": r["value"],
                            "difference": r["value"] - r["reference"], "difference_percent": 100.0 * r["rel_diff"]}
            for r in rows if r["quantity"] in COMPARED}


def verdict(stats: dict, ident: PointIdentification) -> dict:
    """The procedure's three figures against their limits."""
    checks = {"std_percent": abs(stats["std_N"]["difference_percent"]),
              "mean_percent": abs(stats["mean_N"]["difference_percent"]),
              "frf_strips_percent": ident.errors["strips"]["max_percent"]}
    return {k: {"value": float(x), "limit": LIMITS[k], "met": bool(x <= LIMITS[k])} for k, x in checks.items()}


def validation_figure(cosim: RunResult, fe_only: RunResult, title: str):
    """Both force traces, filtered at 20 Hz, over the run (the section shaded)."""
    from ..post.compare import overlay_figure

    return overlay_figure({"co-simulation, full pantograph": cosim, "FE-only, identified 3-mass": fe_only},
                          cosim.config.analysis.filter_hz, title)


def frf_summary(frfs: dict, ident: PointIdentification) -> dict:
    from .identify_points import POINT_MASS, chain_point_stiffness

    out = {}
    for p, r in frfs.items():
        k = chain_point_stiffness(ident.model, r.frequencies, POINT_MASS[p]) / ident.ratios.get(p, 1.0) ** 2
        out[p] = {"frequency_Hz": r.frequencies.tolist(), "K_abs_N_per_m": np.abs(r.dynamic_stiffness).tolist(),
                  "K_phase_deg": np.degrees(np.angle(r.dynamic_stiffness)).tolist(),
                  "identified_K_abs_N_per_m": np.abs(k).tolist(), **ident.errors[p]}
    return out


def _frf_key(v: CosimValidation) -> str:
    """What step 1 depends on: the model's values as read (not the path it was reached by), the
    points, the frequencies."""
    import hashlib

    model = replace(v.pantograph, file="")
    return hashlib.sha256(repr((model, v.points, v.frequencies.tolist())).encode()).hexdigest()


def _read_frf_csv(path: Path, name: str, file: str):
    from .frf import FRFResult   # Exudyn: not imported before the input is checked

    rows = np.genfromtxt(path, delimiter=",", names=True)
    return FRFResult(name, file, np.atleast_1d(rows["frequency_Hz"]),
                     np.atleast_1d(rows["K_re_N_per_m"]) + 1j * np.atleast_1d(rows["K_im_N_per_m"]))


def step_frfs(v: CosimValidation, out: Path, progress: Callable[[str, float], None] | None = None) -> dict:
    """Step 1, or its files from an earlier run of the same model, points and frequencies (the
    FRFs of a flexible pantograph take tens of minutes: an interrupted validation resumes)."""
    from ..post.output import write_json
    from .frf import write_frf

    key_file = out / "frf-key.json"
    files = {p: out / f"frf-{p}.csv" for p in v.points}
    if key_file.is_file() and all(f.is_file() for f in files.values()):
        import json

        if json.loads(key_file.read_text()).get("key") == _frf_key(v):
            return {p: _read_frf_csv(f, p, v.pantograph.file) for p, f in files.items()}
    frfs = point_frfs(v, progress)
    for p, r in frfs.items():
        write_frf(r, out, stem=f"frf-{p}")
    write_json(key_file, {"key": _frf_key(v)})
    return frfs


def _simulate_apart(cfg: SimulationConfig):
    """The FE-only run in a forked process, beside the co-simulation in this one (two cores)."""
    import multiprocessing

    from ..solver.registry import simulate

    pool = multiprocessing.get_context("fork").Pool(1)
    job = pool.apply_async(simulate, (cfg,))
    pool.close()
    return job, pool


def run_validation(v: CosimValidation, out: str | Path, stage: Callable[[str], None] = lambda s: None,
                   frf_progress: Callable[[str, float], None] | None = None,
                   run_progress: Callable[[int, float, float], None] | None = None,
                   fit_progress: Callable[[int], None] | None = None) -> dict:
    """The three steps; writes ``cosim-validation.json``, ``cosim-validation.png`` and
    ``frf-<point>.csv``/``.png`` into ``out``. ``stage(text)`` announces each step,
    ``frf_progress(point, f)``, ``fit_progress(generation)`` and ``run_progress(i, t, x)`` (the
    co-simulation) follow the long ones."""
    from ..post.output import save_figure, write_json
    from ..solver.registry import simulate
    from .identify_points import identify_from_points

    out = Path(out)
    stage(f"step 1: FRFs at {', '.join(v.points)} ({len(v.frequencies)} frequencies each)")
    frfs = step_frfs(v, out, frf_progress)
    stage("step 2: identifying the 3-mass chain (differential evolution and Nelder-Mead on all FRFs; "
          "the base spring from the pantograph's static force against height)")
    ident = identify_from_points(frfs, v.pantograph, speed=v.simulation.speed,
                                 static_stiffness=source_static_stiffness(v), progress=fit_progress)
    stage("step 3: FE-only run of the identified chain (forked) beside the co-simulation of the full pantograph")
    job, pool = _simulate_apart(identified_case(v, ident))
    cosim = simulate(v.simulation, (lambda t, x: run_progress(1, t, x)) if run_progress else None)
    fe_only = job.get()
    pool.join()
    stats = compare_runs(cosim, fe_only)
    result = {"pantograph": v.pantograph.name, "file": v.pantograph.file, "line": v.simulation.catenary.file,
              "speed_kmh": v.simulation.speed * 3.6, "dimensions": v.simulation.dimensions,
              "section_m": list(v.simulation.section()), "frf": frf_summary(frfs, ident),
              "identified": {"parameters": ident.parameters, "ratios": ident.ratios, "fit_residual": ident.residual,
                             "static_uplift_N": ident.model.static_uplift,
                             "static_stiffness_N_per_m": ident.static_stiffness},
              "statistics": stats, "acceptance": verdict(stats, ident),
              "force_mismatch_rms_N": cosim.info.get("force_mismatch_rms_N"),
              "wall_time_s": {"fe_only": fe_only.wall_time, "cosim": cosim.wall_time}}
    save_figure(validation_figure(cosim, fe_only, f"{v.pantograph.name}: co-simulation against its identified "
                                                  "3-mass chain (FE-only)"), out / "cosim-validation.png")
    write_json(out / "cosim-validation.json", result)
    return result


def validation_table(result: dict) -> str:
    """The one table: both runs, their differences, the acceptance figures."""
    lines = [f"{'quantity':10s} {'FE-only 3-mass':>15s} {'cosim full':>12s} {'difference':>12s}"]
    for q, s in result["statistics"].items():
        lines.append(f"{q:10s} {s['fe_only_identified']:13.2f} N {s['cosim_full']:10.2f} N "
                     f"{s['difference']:+8.2f} N ({s['difference_percent']:+.2f} %)")
    for p, f in result["frf"].items():
        lines.append(f"FRF fit at {p:9s}: max {f['max_percent']:.1f} %, rms {f['rms_percent']:.1f} %, "
                     f"phase {f['max_phase_deg']:.0f} deg")
    for k, a in result["acceptance"].items():
        lines.append(f"{k:20s} {a['value']:7.2f} (limit {a['limit']:g}) {'met' if a['met'] else 'NOT met'}")
    return "\n".join(lines)
