"""Command line: ``pantocat static|run|validate|sweep|tolerance|locate|optimise|head-curve|switch|switch-map|bench|frf|
static-force|modes|view|render|export|check|schema|new|realtime|rig-sim``. User errors exit with code 2, a full disk
with code 3."""
from __future__ import annotations

import argparse
import gc
import sys
from contextlib import contextmanager, nullcontext
import time
from pathlib import Path

from .config.solvers import SOLVERS  # names only: no solver is imported before a command runs
from .errors import DiskFullError, PantocatError


def _progress(total: int, desc: str, unit: str = "it"):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                disable=None, dynamic_ncols=True)


_SIMULATED = "{desc}: {percentage:3.0f}%|{bar}| {n:.2f}/{total:.2f} s simulated [{elapsed}<{remaining}] {postfix}"


@contextmanager
def _cases_progress(desc: str, durations: list[float]):
    """One bar over several simulations run one after the other: yields ``progress(i, t, x)``."""
    done = [sum(durations[:i]) for i in range(len(durations))]
    with _progress(0, desc) as bar:
        bar.reset(total=round(sum(durations), 3))
        bar.bar_format = _SIMULATED

        def progress(i: int, t: float, x: float) -> None:
            bar.n = min(round(done[i] + t, 3), bar.total)
            bar.set_postfix_str(f"case {i + 1}/{len(durations)}, x = {x:.0f} m", refresh=True)

        yield progress


def cmd_static(args: argparse.Namespace) -> int:
    from .config.catenary import load_catenary
    from .config.registry import resolve
    from .post.output import save_figure, write_json
    from .post.plots import elasticity_figure, static_geometry_figure
    from .post.tables import static_table
    from .studies.static import elasticity_points, static_analysis

    model = load_catenary(resolve(args.catenary, "catenary"))
    out = Path(args.out)
    t0 = time.perf_counter()
    span = len(model.span_lengths) // 2
    with _progress(len(elasticity_points(model, span)), "elasticity", "point") as bar:
        report = static_analysis(model, probe_force=args.force, progress=bar.update, dimensions=args.dimensions)
    data = report.to_dict()
    data["wall_time_s"] = time.perf_counter() - t0
    save_figure(static_geometry_figure(report), out / "static_geometry.png")
    save_figure(elasticity_figure(report), out / "elasticity.png")
    write_json(out / "static.json", data)
    print(static_table(data))
    print(f"wrote {out / 'static.json'}, static_geometry.png, elasticity.png ({data['wall_time_s']:.1f} s)")
    return 0


def _default_study() -> Path:
    from .config.registry import KINDS

    return KINDS["study"] / "en50318-300kmh.yaml"


def cmd_run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from .config.registry import resolve
    from .config.simulation import load_simulation
    from .post.figure_process import FigureProcess, worth_figure_processes
    from .post.tables import run_table
    from .studies.run import run_to_folder

    path = resolve(args.simulation, "study") if args.simulation else _default_study()
    cfg = load_simulation(path)
    if args.statistics_only:
        cfg = replace(cfg, output=replace(cfg.output, files="statistics"))
    out = Path(args.out or f"out/{path.stem}")
    print(f"{cfg.name}: {cfg.catenary.name}, {len(cfg.pantographs)} pantograph(s), {cfg.speed * 3.6:.0f} km/h, "
          f"{cfg.travel():.0f} m ({cfg.duration:.2f} s simulated), solver {cfg.solver.mode}", file=sys.stderr)
    # the figures' process imports matplotlib on the other core while this one simulates
    # (forked before the progress bar starts its monitor thread)
    with FigureProcess() if worth_figure_processes(cfg) else nullcontext() as figures, \
            _progress(0, "simulating") as bar:
        bar.reset(total=round(cfg.duration, 3))
        bar.unit = "s"
        bar.bar_format = _SIMULATED

        def progress(t: float, x: float) -> None:
            bar.n = min(round(t, 3), bar.total)
            bar.set_postfix_str(f"x = {x:.0f} m", refresh=True)

        summary = run_to_folder(cfg, out, progress, force=args.force, figures=figures)
    print(run_table(summary))
    if cfg.output.files == "statistics":
        print(f"wrote {out}/summary.json")
    else:
        print(f"wrote {out}/summary.json, report.html, timeseries.csv, contact_force.png, uplift.png"
              + (", lateral.png, strip_use.png" if cfg.dimensions == 3 else "")
              + (", solution.sol" if (out / "solution.sol").exists() else ""))
    return 0


VALIDATIONS = {"en50318": "validation-en50318"}


def cmd_validate_cosim(args: argparse.Namespace) -> int:
    """The co-simulation's three-step validation (studies/cosim_validation.py)."""
    from .config.registry import resolve
    from .studies.cosim_validation import run_validation, setup, validation_table
    from .studies.identify_points import GENERATIONS, STARTS

    if not args.pantograph:
        raise PantocatError("validate cosim needs a pantograph file (with --line LINE.yaml) or a simulation file")
    kind = "study" if args.line is None else "pantograph"
    v = setup(str(resolve(args.pantograph, kind)), str(resolve(args.line, "catenary")) if args.line else None,
              dimensions=args.dimensions)
    cfg = v.simulation
    print(f"{v.pantograph.name} on {cfg.catenary.name}: {cfg.speed * 3.6:.0f} km/h, section "
          f"{cfg.section()[0]:g}-{cfg.section()[1]:g} m, {cfg.dimensions}D", file=sys.stderr)
    with _progress(len(v.points) * len(v.frequencies), "FRFs", "frequency") as bar, \
            _progress(GENERATIONS * STARTS, "3-mass fit", "generation") as fit, _cases_progress("runs", [0.0, cfg.duration]) as runs:
        def frf_progress(point: str, f: float) -> None:
            bar.set_postfix_str(f"{point}, {f:.2f} Hz", refresh=False)
            bar.update()

        result = run_validation(v, args.out, lambda text: print(text, file=sys.stderr), frf_progress, runs,
                                lambda g: fit.update(g - fit.n))
    print(validation_table(result))
    print(f"wrote {Path(args.out) / 'cosim-validation.json'}, cosim-validation.png, frf-<point>.csv/.png")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from .config.registry import resolve

    if args.study == "cosim":
        return cmd_validate_cosim(args)
    from .post.output import write_json
    from .studies.validation import load_validation, run_validation, validation_table, with_solver_mode

    study = load_validation(resolve(VALIDATIONS.get(args.study, args.study), "study"))
    if args.mode:
        study = with_solver_mode(study, args.mode)
    out = Path(args.out)
    with _engine(args) as engine, _cases_progress("validating", [c.simulation.duration for c in study.cases]) as bar:
        result = run_validation(study, out, None if engine else bar, engine=engine)
    write_json(out / "validation.json", result)
    _study_report(out, "validation", ["validate", args.study] + (["--mode", args.mode] if args.mode else []))
    print(validation_table(result))
    print(f"wrote {out / 'validation.json'}, {out / 'report.html'} and one result folder per case")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from .config.registry import resolve
    from .post.output import save_figure
    from .studies.sweep import load_sweep, run_sweep, sweep_figure, sweep_table

    sweep = load_sweep(resolve(args.study, "study"))
    if args.statistics_only:
        sweep = replace(sweep, cases_=tuple(replace(c, config=replace(c.config, output=replace(c.config.output, files="statistics")))
                                            for c in sweep.cases_))
    out = Path(args.out or f"out/{Path(sweep.file).stem}")
    t0 = time.perf_counter()
    with _engine(args) as engine, _cases_progress("sweep", [c.duration for c in sweep.cases]) as bar:
        result = run_sweep(sweep, out, None if engine else bar, engine=engine)
    wall = time.perf_counter() - t0
    ran = sum(1 for c in result["cases"] if not c["resumed"])
    if ran:
        print(f"{ran} case(s) run in {wall:.1f} s: {3600 * ran / wall:.0f} cases per hour", file=sys.stderr)
    save_figure(sweep_figure(result), out / "sweep.png")
    _study_report(out, "sweep", ["sweep", args.study])
    print(sweep_table(result))
    print(f"wrote {out / 'sweep.json'}, {out / 'sweep.png'}, {out / 'report.html'} and one result folder per case")
    return 0


def cmd_tolerance(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from .config.registry import resolve
    from .post.output import save_figure
    from .studies.tolerance import load_tolerance, run_tolerance, tolerance_figure

    study = load_tolerance(resolve(args.study, "study"))
    if args.cases is not None:
        study = replace(study, cases=args.cases)
    study = replace(study, base=replace(study.base, output=replace(study.base.output, files="statistics")))
    out = Path(args.out or f"out/{Path(study.file).stem}")
    with _engine(args) as engine, _cases_progress("tolerance", [study.base.duration] * study.cases) as bar:
        result = run_tolerance(study, out, engine=engine, progress=None if engine else bar)
    save_figure(tolerance_figure(result), out / "tolerance.png")
    for q, p in result["percentiles"].items():
        print(f"{q:18s} 5 % {p['p5']:9.2f}   50 % {p['p50']:9.2f}   95 % {p['p95']:9.2f}")
    if result["probability_meeting_limits"] is not None:
        print(f"meeting the limits: {100 * result['probability_meeting_limits']:.1f} % of the cases")
    print(f"wrote {out / 'tolerance.json'}, {out / 'tolerance.png'} and one result folder per case")
    return 0




def _study_report(out: Path, kind: str, argv: list[str]) -> None:
    import shlex

    from .post.report import write_study_report

    write_study_report(out, kind, " ".join(shlex.quote(a) for a in ["pantocat", *argv, "--out", str(out)]))


@contextmanager
def _engine(args: argparse.Namespace):
    """The Dask engine of a study command: a local cluster, an existing one (--scheduler), or none
    (--workers 0: in this process, one case after the other)."""
    from .studies.engine import Engine

    if args.workers == 0 and not args.scheduler:
        yield None
        return
    with Engine(args.scheduler, args.workers) as engine:
        yield engine


def cmd_locate(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .post.output import save_figure
    from .studies.locate import base_simulation, locate, locate_figure, read_record

    read_record(args.record)  # a bad record is refused before the line is built
    base = base_simulation(resolve(args.line, "catenary"), resolve(args.pantograph, "pantograph"), args.speed,
                           solver=args.mode)
    out = Path(args.out or f"out/locate-{Path(args.record).stem}")
    with _engine(args) as engine:
        result = locate(args.record, base, out, engine, log=lambda m: print(m, file=sys.stderr, flush=True))
    save_figure(locate_figure(result), out / "locate.png")
    for i, r in enumerate(result["ranking"], start=1):
        print(f"{i}. {r['label']} at {r['speed_kmh']:.1f} km/h: misfit {r['misfit_N']:.2f} N")
    print(f"healthy line: misfit {result['misfit_healthy_N']:.2f} N; {result['runs']} runs in "
          f"{result['wall_time_s']:.0f} s")
    print(f"wrote {out / 'locate.json'}, {out / 'locate.png'} and one folder per run")
    return 0


def cmd_optimise(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .post.output import save_figure, write_text
    from .post.tables import optimisation_table
    from .studies.optimise import best_pantograph_yaml, figures, load_optimisation, optimise

    opt = load_optimisation(resolve(args.study, "study"))
    out = Path(args.out or f"out/{Path(opt.file).stem}")
    with _engine(args) as engine:
        result = optimise(opt, out, engine, log=lambda m: print(m, file=sys.stderr, flush=True))
    text = best_pantograph_yaml(opt, result)
    write_text(out / "best-pantograph.yaml", text)
    conv, scatter = figures(result)
    save_figure(conv, out / "convergence.png")
    save_figure(scatter, out / "sigma-fmax.png")
    print(optimisation_table(opt.name, result))
    print(f"wrote {out / 'optimisation.json'}, best-pantograph.yaml, convergence.png, sigma-fmax.png")
    return 0


def cmd_head_curve(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .post.tables import head_curve_table
    from .studies.head_curve import head_curve_command

    report = head_curve_command(str(resolve(args.pantograph, "pantograph")), args.out)
    print(head_curve_table(report))
    print(f"wrote {Path(args.out) / 'head_curve.csv'}, head_curve.png, head_curve.json")
    return 0


def cmd_switch(args: argparse.Namespace) -> int:
    from .config.switch import load_switch_study

    study = load_switch_study(args.study)   # bad input refused before the solver is imported
    from .studies.switch import run_switch
    out = Path(args.out or f"out/{Path(args.study).stem}")
    s = run_switch(study, out, mirror=args.mirror)
    w = s["switch"]
    print(f"{s['name']}: {w['outcome']}; min horn clearance "
          + ("-" if w["min_horn_clearance_mm"] is None else f"{w['min_horn_clearance_mm']:.1f} mm")
          + f"; peak horn force {w['peak_horn_normal_N']:.1f} N normal, {w['peak_horn_lateral_N']:.1f} N lateral; "
          f"dynamics {s['wall_time']['dynamics_s']:.1f} s")
    c = s.get("crossing")
    if c is not None:
        print(f"  crossing at {c['crossing_at_m']:g} m: peak contact force {c['peak_contact_force_N']:.1f} N, without "
              f"the turnout wire {c['peak_without_turnout_N']:.1f} N; uplift at the crossing: main wire "
              f"{c['main_wire_uplift_at_crossing']['max_mm']:.1f} mm, turnout wire "
              f"{c['turnout_wire_uplift_at_crossing']['max_mm']:.1f} mm")
    for text in w["warnings"]:
        print(f"  warning: {text}")
    print(f"wrote {out / 'summary.json'}, series.npz")
    if args.pictures:
        from .post.switch_plots import pass_pictures

        print("wrote " + ", ".join(p.name for p in pass_pictures(out)))
    return 0


def cmd_switch_map(args: argparse.Namespace) -> int:
    from .config.switch import load_switch_map
    from .post.output import save_figure
    from .post.switch_plots import map_figure
    from .studies.switch_map import run_map

    m = load_switch_map(args.map)
    out = Path(args.out or f"out/{Path(args.map).stem}")
    with _engine(args) as engine:
        result = run_map(m, out, engine)
    save_figure(map_figure(result), out / "map.png")
    for lim in result["limits"]:
        where = "-" if lim["limit_deg"] is None else f"{lim['limit_deg']:.2f} deg"
        print(f"{lim['pantograph']}, preload {lim['preload_N'] or 'static share'}, vertical {lim['vertical_deg']:g} deg, "
              f"landing {lim['landing_height_m']:g} m: limit {where} (geometric {lim['geometric_limit_deg']:.2f} deg)")
    for row in result["cases"]:
        if row["outcome"] == "failed":
            print(f"  case {row['name']} failed: {row['error']}")
    print(f"wrote {out / 'map.json'}, map.png and one folder per case")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from .post.output import write_json
    from .post.tables import bench_table
    from .studies.benchmark import DEFAULT_SOLVERS, benchmark

    def progress(i: int, n: int, name: str) -> None:
        print(f"[{i + 1}/{n}] {name} ...", file=sys.stderr, flush=True)

    out = Path(args.out)
    if args.flexible:
        return _bench_flexible(args, out, progress)
    result = benchmark(quick=args.quick, progress=progress, solvers=tuple(args.solver or DEFAULT_SOLVERS),
                       only=tuple(args.case) if args.case else None)
    write_json(out / "bench.json", result)
    print(bench_table(result))
    from .post.tables import timer_table  # Exudyn's timer shares per case, the first fast run
    for line in timer_table(result):
        print(line)
    print(f"wrote {out / 'bench.json'}")
    return 0


def cmd_frf(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .studies.impedance import frf_command

    path = resolve(args.pantograph, "pantograph")
    frequencies = _frf_frequencies(args)
    with _progress(len(frequencies), "FRF", "frequency") as bar:
        def progress(f: float) -> None:
            bar.set_postfix_str(f"{f:.3g} Hz done", refresh=False)
            bar.update()

        summary = frf_command(str(path), args.out, identify=not args.no_identify, frequencies=frequencies,
                              progress=progress, point=args.point)
    fit = summary.get("fit_error_percent")
    print(f"FRF of {path.name} written to {args.out}" + (f"; equivalent 3-mass fit error {fit:.2f} %" if fit is not None else ""))
    return 0


def _frf_frequencies(args: argparse.Namespace):
    """The log-spaced frequencies of ``pantocat frf`` (Hz) from its options; bad ones exit 2."""
    import numpy as np

    from .errors import ConfigError, Problem
    from .units import UnitError, parse_quantity

    bounds = []
    for key, text in (("--min-frequency", args.min_frequency), ("--max-frequency", args.max_frequency)):
        try:
            value = parse_quantity(text, "Hz")
        except UnitError as exc:
            raise ConfigError([Problem("command line", key, str(exc))]) from None
        if not value > 0:
            raise ConfigError([Problem("command line", key, f"must be > 0 Hz, got {text!r}")])
        bounds.append(value)
    if bounds[1] <= bounds[0]:
        raise ConfigError([Problem("command line", "--max-frequency",
                                   f"must be above --min-frequency ({args.min_frequency}), got {args.max_frequency!r}")])
    if args.points < 2:
        raise ConfigError([Problem("command line", "--points", f"needs at least 2 frequencies, got {args.points}")])
    return np.geomspace(bounds[0], bounds[1], args.points)


def cmd_static_force(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .errors import ConfigError, Problem
    from .studies.static_force import static_force_command
    from .units import UnitError, parse_quantity

    path = resolve(args.pantograph, "pantograph")
    try:
        speed = parse_quantity(args.speed, "m/s") if args.speed else 0.0
    except UnitError as exc:
        raise ConfigError([Problem("command line", "--speed", str(exc))]) from None
    summary = static_force_command(str(path), args.out, speed=speed)
    print(f"static contact force of {path.name} over its working range: mean {summary['mean_N']:.1f} N, "
          f"flatness {summary['flatness_percent']:.2f} %; wrote "
          f"{', '.join(Path(f).name for f in summary['files'])} to {args.out}")
    return 0


def cmd_modes(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .post.tables import modes_table
    from .studies.modes import modes_command

    path = resolve(args.pantograph, "pantograph")
    summary = modes_command(str(path), args.out, force=args.force)
    print(modes_table(summary, args.out))
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .config.simulation import load_simulation
    from .studies.view import view

    view(load_simulation(resolve(args.simulation, "study")), Path(args.out) / "solution.sol")
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    from .post.render import Exaggeration, RenderOptions, render_run

    run = Path(args.run)
    for flag, value, low in (("--every", args.every, 1), ("--width", args.width, 16), ("--height", args.height, 16)):
        if value < low:
            raise PantocatError(f"{flag} {value}: must be at least {low}")
    for flag, value in (("--exaggerate", args.exaggerate), ("--height-scale", args.height_scale),
                        ("--view-width", args.view_width), ("--fps", args.fps)):
        if not value > 0:
            raise PantocatError(f"{flag} {value:g}: must be positive")
    opt = RenderOptions(width_px=args.width, height_px=args.height, view_width_m=args.view_width,
                        pantograph=args.pantograph, every=args.every, start_s=args.start, end_s=args.end,
                        exaggeration=Exaggeration(args.height_scale, args.exaggerate), animation=args.animation,
                        fps=args.fps, keep_frames=args.frames)
    out = Path(args.out) if args.out else run / "render"
    from .post.render import check_render_inputs, frames_to_render

    geo, _, _ = check_render_inputs(run, opt)  # bad input: one message, nothing written
    with _progress(len(frames_to_render(geo, opt)), "rendering", "frame") as bar:
        meta = render_run(run, out, opt, progress=lambda n, total: bar.update(1))
    if out.resolve() == (run / "render").resolve() and (run / "report.html").is_file():
        from .post.report import write_run_report

        write_run_report(run)  # the report shows the still
    anim = {"mp4": "animation.mp4, ", "gif": "animation.gif, "}.get(opt.animation, "")
    print(f"{len(meta['frames'])} frames of '{meta['pantograph']}' at {opt.width_px}x{opt.height_px}, "
          f"{meta['seconds_per_frame']:.2f} s per frame in {meta['renderer']}, "
          f"{meta['wall_seconds_per_frame']:.2f} s with scene, caption and encoding")
    print(f"wrote {out}/{anim}still_max_force.png (t = {meta['still']['time_s']:.3f} s), render.json"
          + (", frames/" if opt.keep_frames else ""))
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    from .post.vtk import export_run

    run = Path(args.run)
    out = Path(args.out) if args.out else run / "vtk"
    with _progress(0, "exporting", "step") as bar:
        def progress(n: int, total: int) -> None:
            bar.total = total
            bar.update(1)

        pvd = export_run(run, out, args.format, progress)
    print(f"wrote {pvd} and one .vtu per output time (open {pvd.name} in ParaView)")
    return 0
def _engine_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run the cases on an existing Dask cluster (tcp://host:port); default: a local cluster")
    p.add_argument("--workers", type=int, default=None,
                   help="worker processes of the local cluster (default: one per core; 0: no Dask, in this process)")


def _simulation_commands(sub) -> None:
    """static, run, validate: one catenary or one simulation, and the validation."""
    s = sub.add_parser("static", help="form-finding, static equilibrium and elasticity of a catenary")
    s.add_argument("catenary", help="catenary YAML file, or the name of a shipped model (en50318-2002)")
    s.add_argument("--out", default="out/static", help="output folder (default: out/static)")
    s.add_argument("--force", type=float, default=100.0, help="probe force for the elasticity, N (default 100)")
    s.add_argument("--dimensions", type=int, choices=(2, 3), default=2,
                   help="3: the 3D line with its stagger and the registration arms' pull-off forces (default 2)")
    s.set_defaults(func=cmd_static)

    r = sub.add_parser("run", help="dynamic simulation from a simulation file (default: EN 50318, 300 km/h)")
    r.add_argument("simulation", nargs="?", help="simulation YAML file or shipped study name")
    r.add_argument("--out", help="output folder (default: out/<study name>)")
    r.add_argument("--statistics-only", action="store_true",
                   help="write summary.json (and the resolved configuration) only: no time series, plots or solution file")
    r.add_argument("--force", action="store_true",
                   help="run even if the cost estimate says the model would not fit in memory or would run for days")
    r.set_defaults(func=cmd_run)

    v = sub.add_parser("validate", help="run a validation study and compare with its acceptance ranges")
    v.add_argument("study", help="en50318, a validation study YAML file, or cosim (the co-simulation's three-step "
                                 "validation: FRFs at strips, upper arm and knee, an identified 3-mass chain, "
                                 "co-simulation against its FE-only run)")
    v.add_argument("pantograph", nargs="?", help="with cosim: the pantograph file (and --line), or a simulation file")
    v.add_argument("--line", help="with cosim: the catenary file (at least 400 m and four spans long)")
    v.add_argument("--dimensions", type=int, choices=(2, 3), default=3,
                   help="with cosim and --line: planar or 3D runs (default 3)")
    v.add_argument("--out", default="out/validation", help="output folder (default: out/validation)")
    v.add_argument("--mode", choices=tuple(SOLVERS),
                   help="run every case with this solver (fast: the fast solver); default: as the study says")
    _engine_options(v)
    v.set_defaults(func=cmd_validate)


def _study_commands(sub) -> None:
    """sweep, optimise, head-curve: studies over many runs and head suspensions."""
    sw = sub.add_parser("sweep", help="parametric study: cases by parameter path, a grid or named cases "
                                      "(resumes an interrupted study)")
    sw.add_argument("study", help="sweep study YAML file or shipped name")
    sw.add_argument("--out", default=None, help="output folder (default: out/<study name>)")
    _engine_options(sw)
    sw.add_argument("--statistics-only", action="store_true", help="per case summary.json only (no time series, plots)")
    sw.set_defaults(func=cmd_sweep)

    tl = sub.add_parser("tolerance", help="tolerance Monte Carlo: installation errors drawn from the study's "
                                          "distributions, N cases (resumes an interrupted study)")
    tl.add_argument("study", help="tolerance study YAML file or shipped name")
    tl.add_argument("--out", default=None, help="output folder (default: out/<study name>)")
    tl.add_argument("--cases", type=int, default=None, help="number of cases (default: the study's)")
    _engine_options(tl)
    tl.set_defaults(func=cmd_tolerance)

    lc = sub.add_parser("locate", help="which defect (type, position, size) best explains a contact-force record: "
                                       "a search over candidate defects of the healthy line (resumes)")
    lc.add_argument("record", help="CSV with position,force (m, N), or a run's timeseries.csv")
    lc.add_argument("--line", required=True, help="the healthy line: catenary YAML file or shipped name")
    lc.add_argument("--pantograph", required=True, help="pantograph YAML file or shipped name")
    lc.add_argument("--speed", required=True, help="the record's speed with its unit, e.g. '300 km/h' "
                                                  "(searched within +-2 %%)")
    lc.add_argument("--mode", default="fast", choices=tuple(SOLVERS), help="solver of the runs (default: fast)")
    lc.add_argument("--out", default=None, help="output folder (default: out/locate-<record name>)")
    _engine_options(lc)
    lc.set_defaults(func=cmd_locate)

    o = sub.add_parser("optimise", help="design optimisation (differential evolution) of parameters by path")
    o.add_argument("study", help="optimisation study YAML file or shipped name")
    o.add_argument("--out", default=None, help="output folder (default: out/<study name>)")
    _engine_options(o)
    o.set_defaults(func=cmd_optimise)

    hc = sub.add_parser("head-curve", help="force-displacement curve of a head suspension (slow loading/unloading)")
    hc.add_argument("pantograph", help="pantograph YAML file or shipped name")
    hc.add_argument("--out", default="out/head-curve", help="output folder (default: out/head-curve)")
    hc.set_defaults(func=cmd_head_curve)

    sw = sub.add_parser("switch", help="a pantograph under a railway switch: does the turnout wire land on the "
                                       "strips (guided), pass under a horn (straddled) or miss the bow")
    sw.add_argument("study", help="switch study YAML file (study: switch)")
    sw.add_argument("--out", default=None, help="output folder (default: out/<study file name>)")
    sw.add_argument("--mirror", action="store_true", help="the mirrored switch: the turnout wire from the other side")
    sw.add_argument("--pictures", action="store_true", help="also switch.png (the wire across the bow in plan and "
                                                            "side view, forces per part, clearance) and ray-traced "
                                                            "stills at first contact and landing or straddling")
    sw.set_defaults(func=cmd_switch)
    sm = sub.add_parser("switch-map", help="a switch study over incidence angles and landing heights: guided or "
                                           "straddled per case, the limit angles (resumable, on Dask)")
    sm.add_argument("map", help="switch map YAML file (study: switch-map)")
    sm.add_argument("--out", default=None, help="output folder (default: out/<map file name>)")
    _engine_options(sm)
    sm.set_defaults(func=cmd_switch_map)


def _bench_flexible(args: argparse.Namespace, out: Path, progress) -> int:
    """The flexible pantograph's cost figure alone: fully flexible against rigid, side by side
    (bench-flexible.json)."""
    from .post.output import write_json
    from .post.tables import flexible_bench_table
    from .studies.benchmark import flexible_figure

    progress(0, 1, "fully flexible against rigid multibody pantograph, 3D")
    result = flexible_figure(quick=args.quick)
    write_json(out / "bench-flexible.json", result)
    print(flexible_bench_table(result))
    print(f"wrote {out / 'bench-flexible.json'}")
    return 0


def _tool_commands(sub) -> None:
    """bench, frf, static-force, view: performance, pantograph analyses, the viewer."""
    b = sub.add_parser("bench", help="performance benchmark: real-time factor, scaling, memory")
    b.add_argument("--out", default="out/bench", help="output folder (default: out/bench)")
    b.add_argument("--quick", action="store_true", help="short runs: a smoke test, not the figures")
    b.add_argument("--solver", action="append", choices=tuple(SOLVERS),
                   help="run only this solver's cases (repeatable; default: monolithic and fast); with fast "
                        "and fast_cosim also their figures against the targets (multibody pair, 100-case sweep)")
    b.add_argument("--case", action="append",
                   help="run only this case (repeatable), e.g. --case en50318_300kmh --case en50318_300kmh_3d")
    b.add_argument("--flexible", action="store_true",
                   help="only the flexible pantograph's cost figure: the fully flexible pantograph's run against "
                        "the rigid multibody run, 3D, alternately twice each")
    b.set_defaults(func=cmd_bench)

    f = sub.add_parser("frf", help="dynamic impedance of a pantograph at its strips (0.5-20 Hz unless asked) "
                                   "and a 3-mass fit")
    f.add_argument("pantograph", help="pantograph YAML file or shipped name")
    f.add_argument("--out", default="out/frf", help="output folder (default: out/frf)")
    f.add_argument("--min-frequency", default="0.5 Hz", help="lowest frequency (default: 0.5 Hz)")
    f.add_argument("--max-frequency", default="20 Hz", help="highest frequency (default: 20 Hz; e.g. 40 Hz)")
    f.add_argument("--points", type=int, default=40, help="frequencies, log-spaced (default: 40)")
    f.add_argument("--no-identify", action="store_true", help="skip the equivalent 3-mass identification")
    f.add_argument("--point", default="strips",
                   help="where the pantograph is driven: strips (default), knee, upper_arm, a point of the "
                        "pantograph file's points, or a lumped chain's mass; elsewhere than the strips writes "
                        "frf-POINT.csv/png")
    f.set_defaults(func=cmd_frf)

    sf = sub.add_parser("static-force", help="static contact force of a multibody pantograph over its working range")
    sf.add_argument("pantograph", help="multibody pantograph YAML file or shipped name")
    sf.add_argument("--out", default="out/static-force", help="output folder (default: out/static-force)")
    sf.add_argument("--speed", help="train speed for the pressure set-point and aerodynamic force, e.g. '300 km/h' "
                                    "(default: at rest)")
    sf.set_defaults(func=cmd_static_force)

    md = sub.add_parser("modes", help="reduced models of a pantograph's flexible bodies: their frequencies, mode shapes")
    md.add_argument("pantograph", help="multibody pantograph YAML file with flexible bodies, or shipped name")
    md.add_argument("--out", default="out/modes", help="output folder (default: out/modes)")
    md.add_argument("--force", action="store_true",
                    help="build meshes even if the estimate says they would take hours or too much memory")
    md.set_defaults(func=cmd_modes)

    w = sub.add_parser("view", help="play a run's solution.sol in Exudyn's viewer (needs a display)")
    w.add_argument("simulation", help="the simulation file the run was made with")
    w.add_argument("out", help="the run's output folder")
    w.set_defaults(func=cmd_view)


def _picture_commands(sub) -> None:
    """render, export: pictures and ParaView files of a run, without a display."""
    rd = sub.add_parser("render", help="frames, animation and a still of a run without a display (Exudyn ray tracer)")
    rd.add_argument("run", help="the run's output folder (made by pantocat run with the solution file on)")
    rd.add_argument("--out", help="output folder (default: RUN/render)")
    rd.add_argument("--pantograph", help="the pantograph the camera follows (default: the leading one)")
    rd.add_argument("--exaggerate", type=float, default=20.0,
                    help="factor on the vertical motion from the start state (default 20)")
    rd.add_argument("--height-scale", type=float, default=6.0, help="factor on the line's heights (default 6)")
    rd.add_argument("--view-width", type=float, default=40.0, help="width of the view along the line, m (default 40)")
    rd.add_argument("--every", type=int, default=1, help="render every n-th output time (default 1)")
    rd.add_argument("--from", dest="start", type=float, help="first time to render, s")
    rd.add_argument("--to", dest="end", type=float, help="last time to render, s")
    rd.add_argument("--width", type=int, default=1280, help="image width, px (default 1280)")
    rd.add_argument("--height", type=int, default=720, help="image height, px (default 720)")
    rd.add_argument("--animation", default="mp4", help="mp4, gif or none (default mp4)")
    rd.add_argument("--fps", type=float, default=25.0, help="frames per second of the animation (default 25)")
    rd.add_argument("--frames", action="store_true", help="also write every frame as PNG into OUT/frames/")
    rd.set_defaults(func=cmd_render)

    ex = sub.add_parser("export", help="a run as a ParaView time series (.pvd + .vtu)")
    ex.add_argument("run", help="the run's output folder")
    ex.add_argument("--format", default="vtk", help="vtk (the only one so far)")
    ex.add_argument("--out", help="output folder (default: RUN/vtk)")
    ex.set_defaults(func=cmd_export)


def cmd_check(args: argparse.Namespace) -> int:
    from .studies.check import check_command

    return check_command(args.files)


def cmd_schema(args: argparse.Namespace) -> int:
    from .studies.formats import schema_command

    return schema_command(args.kind, args.markdown)


def cmd_new(args: argparse.Namespace) -> int:
    from .studies.template import new_command

    return new_command(args.kind, args.origin, args.out)


def cmd_realtime(args: argparse.Namespace) -> int:
    from .realtime.commands import realtime_command

    return realtime_command(args.simulation, args.rig, args.out, args.fifo_priority)


def cmd_rig_sim(args: argparse.Namespace) -> int:
    from .realtime.serve import rig_sim_command

    return rig_sim_command(args.pantograph, args.connect, args.delay_ms * 1e-3, args.noise, args.drive, args.seed,
                           args.contact_stiffness, args.idle_timeout, args.exudyn, args.contact_wire_height,
                           args.fifo_priority)


_FIFO = "run under Linux's FIFO real-time scheduler at priority N (1-99; needs root or CAP_SYS_NICE)"


def _realtime_commands(sub) -> None:
    """realtime, rig-sim: the fast catenary against a test rig, and a simulated rig (docs/realtime.md)."""
    rt = sub.add_parser("realtime", help="the fast catenary in a real-time loop against a pantograph test rig "
                                         "(the file's realtime: block; docs/realtime.md)")
    rt.add_argument("simulation", help="simulation YAML file or shipped study name")
    rt.add_argument("--rig", required=True, metavar="ADDRESS",
                    help="the rig controller: udp://HOST:PORT, or shm://NAME (shared memory, same machine)")
    rt.add_argument("--out", help="output folder (default: out/<study name>-realtime)")
    rt.add_argument("--fifo-priority", type=int, metavar="N", help=_FIFO)
    rt.set_defaults(func=cmd_realtime)
    rs = sub.add_parser("rig-sim", help="a simulated test rig: a pantograph on a delayed, noisy actuator, "
                                        "answering a realtime loop")
    rs.add_argument("pantograph", help="pantograph YAML file (a lumped chain runs in plain Python, any other kind "
                                       "in Exudyn), or the name of a shipped model")
    rs.add_argument("--connect", required=True, metavar="ADDRESS",
                    help="where the loop's --rig points: udp://HOST:PORT (listened on) or shm://NAME (created)")
    rs.add_argument("--drive", choices=("force", "displacement"), default="force",
                    help="what the rig measures and sends: contact force (default) or strip height")
    rs.add_argument("--delay-ms", type=float, default=0.0, help="actuator delay, ms (default 0)")
    rs.add_argument("--noise", type=float, default=0.0, help="standard deviation of the force measurement, N (default 0)")
    rs.add_argument("--seed", type=int, default=0, help="seed of the noise (default 0)")
    rs.add_argument("--contact-stiffness", type=float, help="penalty stiffness of actuator and strip, N/m "
                                                            "(default: the contact law's default, 50 kN/m)")
    rs.add_argument("--exudyn", action="store_true", help="run a lumped chain in Exudyn too (as any other kind)")
    rs.add_argument("--contact-wire-height", type=float, default=5.3,
                    help="contact wire height above the rail, m: a linkage's working height (default 5.3)")
    rs.add_argument("--idle-timeout", type=float, default=30.0,
                    help="stop after this long without a message, s (default 30)")
    rs.add_argument("--fifo-priority", type=int, metavar="N", help=_FIFO)
    rs.set_defaults(func=cmd_rig_sim)


def _file_commands(sub) -> None:
    """check, schema, new: the files themselves."""
    c = sub.add_parser("check", help="read model, simulation or study files and report every problem at once "
                                     "(nothing is built or run)")
    c.add_argument("files", nargs="+", metavar="FILE", help="any pantocat YAML file")
    c.set_defaults(func=cmd_check)
    sc = sub.add_parser("schema", help="the JSON Schema of a file kind (for editors), or the file reference")
    sc.add_argument("kind", nargs="?", choices=("catenary", "pantograph", "simulation", "sweep", "optimisation",
                                                "validation"), help="file kind")
    sc.add_argument("--markdown", action="store_true", help="print docs/file-reference.md instead")
    sc.set_defaults(func=cmd_schema)
    n = sub.add_parser("new", help="a commented file of your own from a shipped catenary or pantograph")
    n.add_argument("kind", choices=("catenary", "pantograph"))
    n.add_argument("--from", dest="origin", required=True, metavar="SHIPPED",
                   help="a shipped model's name (en50318-2002) or a file")
    n.add_argument("--out", required=True, metavar="FILE", help="the new file (not overwritten)")
    n.set_defaults(func=cmd_new)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pantocat", description="Pantograph-catenary interaction on Exudyn.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for add in (_simulation_commands, _study_commands, _tool_commands, _picture_commands, _file_commands,
                _realtime_commands):
        add(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except DiskFullError as exc:  # a result that did not fit: exit 3, nothing half-written
        print(f"pantocat: error: {exc}", file=sys.stderr)
        return 3
    except PantocatError as exc:
        print(f"pantocat: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pantocat: interrupted", file=sys.stderr)
        return 130


def entry() -> None:
    """The ``pantocat`` command: :func:`main`, then a quick exit. Every object left is frozen out
    of the garbage collector first: the interpreter's teardown otherwise traverses all of numba's,
    scipy's, pint's and matplotlib's objects (0.16-0.26 s of every run here, 0.03 s frozen)."""
    rc = main()
    gc.freeze()
    sys.exit(rc)


if __name__ == "__main__":
    entry()
