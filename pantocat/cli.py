"""Command line: ``pantocat static|run|validate|sweep|optimise|head-curve|bench|frf|static-force|modes|view|render|
export``. User errors exit with code 2, a full disk with code 3."""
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
    print(_static_table(data))
    if "registration_arm_pull_off_N" in data:
        print(_lateral_table(data))
    print(f"wrote {out / 'static.json'}, static_geometry.png, elasticity.png ({data['wall_time_s']:.1f} s)")
    return 0


def _static_table(d: dict) -> str:
    lines = [f"{d['catenary']} ({d['type']}, {d['spans']} spans, {d['length_m']:g} m)"]
    if d["dropper_lengths_m"] and d["dropper_lengths_m"][0]:
        j = d["elasticity_span"] - 1
        lines.append(f"  span {j + 1}:  x [m]   dropper length [m]   force [N]   CW height [mm]   design [mm]")
        for x, length, f, h, hd in zip(d["dropper_x_m"][j], d["dropper_lengths_m"][j], d["dropper_forces_N"][j],
                                       d["cw_height_at_droppers_m"][j], d["design_height_at_droppers_m"][j]):
            lines.append(f"          {x:7.2f}   {length:12.4f}   {f:14.1f}   {1e3 * h:12.2f}   {1e3 * hd:10.2f}")
        lines.append(f"  max CW height error at droppers: {d['max_height_error_mm']:.3f} mm")
    e = [p["value"] for p in d["elasticity_mm_per_N"]]
    lines.append(f"  elasticity in span {d['elasticity_span']}: min {min(e):.3f}, max {max(e):.3f} mm/N, "
                 f"non-uniformity {100 * d['elasticity_nonuniformity']:.1f} %")
    return "\n".join(lines)


def _lateral_table(d: dict) -> str:
    lines = ["  support   stagger [m]   CW z [m]   arm pull-off [N]   T·Δθ [N]"]
    for i, (s, z, f, c) in enumerate(zip(d["cw_stagger_m"], d["cw_lateral_at_supports_m"],
                                         d["registration_arm_pull_off_N"], d["registration_arm_pull_off_closed_form_N"])):
        lines.append(f"  {i + 1:7d}   {s:11.3f}   {z:8.4f}   {f:16.1f}   {c:8.1f}")
    lines.append(f"  max CW lateral error at supports: {d['max_cw_lateral_error_mm']:.3f} mm")
    return "\n".join(lines)


def _default_study() -> Path:
    from .config.registry import KINDS

    return KINDS["study"] / "en50318-300kmh.yaml"


def cmd_run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from .config.registry import resolve
    from .config.simulation import load_simulation
    from .post.figure_process import FigureProcess, worth_figure_processes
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
    print(_run_table(summary))
    if cfg.output.files == "statistics":
        print(f"wrote {out}/summary.json")
    else:
        print(f"wrote {out}/summary.json, report.html, timeseries.csv, contact_force.png, uplift.png"
              + (", lateral.png, strip_use.png" if cfg.dimensions == 3 else "")
              + (", solution.sol" if (out / "solution.sol").exists() else ""))
    return 0


def _run_table(s: dict) -> str:
    lines = [f"{s['name']}: {s['speed_kmh']:.0f} km/h, section {s['analysis_section_m'][0]:g}-"
             f"{s['analysis_section_m'][1]:g} m, {s['simulated_time_s']:.2f} s simulated in "
             f"{s['wall_time_s']:.1f} s (RTF {s['real_time_factor']:.2f})",
             f"  {'pantograph':<20} {'mean':>7} {'sigma':>7} {'m+3s':>7} {'m-3s':>7} {'max':>7} {'min':>7} {'loss %':>7}"]
    for p in s["pantographs"]:
        rows = [(p["name"], p["stats"])] + [(f"  {q['name']}", q["stats"]) for q in p.get("strips", [])]
        for name, st in rows:
            lines.append(f"  {name:<20} {st['mean_N']:7.1f} {st['std_N']:7.1f} {st['stat_max_N']:7.1f} "
                         f"{st['stat_min_N']:7.1f} {st['max_N']:7.1f} {st['min_N']:7.1f} {st['contact_loss_pct']:7.2f}")
    lines.append(f"  max uplift at supports: {s['uplift_max_mm']:.1f} mm")
    for p in s["pantographs"]:
        lat = p.get("lateral")
        if lat:  # a 3D run
            lines.append(f"  {p['name']}: lateral contact position {1e3 * lat['min_m']:.0f} to {1e3 * lat['max_m']:.0f} mm "
                         f"(strip ends +-{1e3 * lat['strip_half_length_m']:.0f} mm), off the working length "
                         f"{lat['off_strip_pct']:.1f} % of the time")
            if "warning" in lat:
                lines.append(f"  WARNING: {lat['warning']}")
    lines += [f"  WARNING ({w['code']}, {w['where']}): {w['message']}" for w in s.get("warnings", [])]
    return "\n".join(lines)


VALIDATIONS = {"en50318": "validation-en50318"}


def cmd_validate(args: argparse.Namespace) -> int:
    from .config.registry import resolve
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


def _study_report(out: Path, kind: str, argv: list[str]) -> None:
    import shlex

    from .post.report import write_study_report

    write_study_report(out, kind, " ".join(shlex.quote(a) for a in ["pantocat", *argv, "--out", str(out)]))
    return 0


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


def cmd_optimise(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .post.output import save_figure, write_text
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
    b = result["best"]
    print(f"{opt.name}: {len(result['evaluations'])} evaluations, best objective {b['objective']:.3f} "
          f"(sigma {b['stats']['std_N']:.2f} N, Fmax {b['stats']['max_N']:.1f} N, mean {b['stats']['mean_N']:.1f} N)")
    for k, v in b["parameters"].items():
        print(f"  {k} = {v}")
    print(f"wrote {out / 'optimisation.json'}, best-pantograph.yaml, convergence.png, sigma-fmax.png")
    return 0


def cmd_head_curve(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .studies.head_curve import head_curve_command

    report = head_curve_command(str(resolve(args.pantograph, "pantograph")), args.out)
    k = report["stiffness_N_per_m"]
    print(f"{report['pantograph']} ({report['type']}), strip {report['strip']}: stiffness per zone "
          + ", ".join(f"{z} {v:.0f} N/m" for z, v in k.items()) + f"; hysteresis {report['hysteresis_J']:.3f} J")
    if "polytropic_check" in report:
        pc = report["polytropic_check"]
        print(f"  sealed chambers vs polytropic closed form: {pc['max_error_cap_pct']:.4f} % (cap), "
              f"{pc['max_error_rod_pct']:.4f} % (rod)")
    print(f"wrote {Path(args.out) / 'head_curve.csv'}, head_curve.png, head_curve.json")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from .post.output import write_json
    from .studies.benchmark import DEFAULT_SOLVERS, benchmark

    def progress(i: int, n: int, name: str) -> None:
        print(f"[{i + 1}/{n}] {name} ...", file=sys.stderr, flush=True)

    out = Path(args.out)
    if args.flexible:
        return _bench_flexible(args, out, progress)
    result = benchmark(quick=args.quick, progress=progress, solvers=tuple(args.solver or DEFAULT_SOLVERS),
                       only=tuple(args.case) if args.case else None)
    write_json(out / "bench.json", result)
    print(f"{'case':<26} {'spans':>5} {'wall s':>8} {'dyn s':>8} {'sim s':>7} {'RTF':>6} {'RTF dyn':>8} "
          f"{'steps':>6} {'Newton/step':>11} {'peak MiB':>9}")
    for name, c in result["cases"].items():
        if "error" in c:
            print(f"{name:<26} failed: {c['error']}")
            continue
        print(f"{name:<26} {c['spans']:5d} {c['wall_s']:8.2f} {c['dynamics_s']:8.2f} {c['simulated_s']:7.2f} "
              f"{c['rtf']:6.2f} {c['rtf_dynamics']:8.2f} {c['steps']:6d} {c['newton_per_step']:11.2f} "
              f"{c['peak_memory_MiB']:9.0f}")
    for name, c in result.get("processes", {}).items():
        if "error" in c:
            print(f"process {name} failed: {c['error']}")
        else:
            print(f"process {name}: median {c['process_wall_s']:.2f} s of {len(c['process_wall_all_s'])} for "
                  f"{c['simulated_s']:.2f} s simulated, RTF {c['process_rtf']:.2f} (min {c['process_rtf_min']:.2f}; "
                  f"timed from outside)")
    for solver, e in result["cost_exponent_5_to_20_spans"].items():
        print(f"{solver}: cost exponent 5 -> 20 spans (dynamics per simulated second): {e:.2f}")
    if result["cost_3d_over_planar"]:
        c = result["cost_3d_over_planar"]
        print(f"exudyn: 3D / planar EN 50318 run: wall {c['wall_s']:.2f}x, dynamics {c['dynamics_s']:.2f}x")
    _print_issue14(result.get("issue14", {}))
    from .studies.benchmark import timer_table  # Exudyn's timer shares per case, the first fast run
    for line in timer_table(result):
        print(line)
    print(f"wrote {out / 'bench.json'}")
    return 0


def _print_issue14(figures: dict) -> None:
    """The figures of issue 14 against their targets (at least the target for the sweep's ratio,
    at most for the others)."""
    for name, f in figures.items():
        if isinstance(f, dict) and "value" in f:
            at_least = name == "sweep_vs_one_process_per_case"
            met = f["value"] >= f["target"] if at_least else f["value"] <= f["target"]
            print(f"issue 14: {name}: {f['value']:.3f} (target {'>=' if at_least else '<='} {f['target']}): "
                  f"{'met' if met else 'missed'}")
    mb = figures.get("multibody", {})
    if "rel_diff" in mb:
        diffs = ", ".join(f"{k} {100 * v:+.2f} %" for k, v in mb["rel_diff"].items())
        print(f"issue 14: multibody on the fast catenary vs monolithic: {diffs} (limits 1/3/5/5 %): "
              f"{'met' if mb['within_limits'] else 'missed'}; dynamics {mb['dynamics_speed_up']:.1f}x faster")
    if "cases_per_hour" in figures.get("sweep", {}):
        sw = figures["sweep"]
        print(f"issue 14: sweep of {sw['cases']} cases on {sw['workers']} workers: {sw['wall_s']:.1f} s "
              f"({sw['cpu_s']:.1f} s CPU), {sw['cases_per_hour']:.0f} cases per hour")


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
                              progress=progress)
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
    from .studies.modes import modes_command

    path = resolve(args.pantograph, "pantograph")
    summary = modes_command(str(path), args.out, force=args.force)
    for b in summary["bodies"]:
        cached = "from the cache" if b["from_cache"] else f"built in {b['build_time_s']:.0f} s"
        print(f"{b['name']}: {b['tetrahedra']} tetrahedra, {b['mass_kg']:.3f} kg ({cached}); bending free-free "
              f"{', '.join(f'{f:.1f}' for f in b['free_free_bending_Hz'])} Hz, interfaces held "
              f"{', '.join(f'{f:.1f}' for f in b['interfaces_held_bending_Hz'])} Hz")
    pm = summary["pantograph_modes"]
    print(f"pantograph modes at {pm['working_height_m']:.2f} m: {', '.join(f'{f:.2f}' for f in pm['flexible_Hz'][:8])} Hz "
          f"(rigid twin {', '.join(f'{f:.2f}' for f in pm['rigid_twin_Hz'][:4])} Hz)")
    print(f"wrote {', '.join(Path(f).name for f in summary['files'])} to {args.out}")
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
    v.add_argument("study", help="en50318, or a validation study YAML file")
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

    o = sub.add_parser("optimise", help="design optimisation (differential evolution) of parameters by path")
    o.add_argument("study", help="optimisation study YAML file or shipped name")
    o.add_argument("--out", default=None, help="output folder (default: out/<study name>)")
    _engine_options(o)
    o.set_defaults(func=cmd_optimise)

    hc = sub.add_parser("head-curve", help="force-displacement curve of a head suspension (slow loading/unloading)")
    hc.add_argument("pantograph", help="pantograph YAML file or shipped name")
    hc.add_argument("--out", default="out/head-curve", help="output folder (default: out/head-curve)")
    hc.set_defaults(func=cmd_head_curve)


def _bench_flexible(args: argparse.Namespace, out: Path, progress) -> int:
    """Issue 12's cost figure alone: fully flexible against rigid, side by side (bench-flexible.json)."""
    from .post.output import write_json
    from .studies.benchmark import flexible_figure

    progress(0, 1, "issue 12: fully flexible against rigid multibody pantograph, 3D")
    result = flexible_figure(quick=args.quick)
    write_json(out / "bench-flexible.json", result)
    for kind, runs in result["runs"].items():
        for r in runs:
            if "error" in r:
                print(f"{kind}: failed: {r['error']}")
            else:
                print(f"{kind:<9} dynamics {r['dynamics_s']:7.2f} s  CPU {r['cpu_s']:7.2f} s  "
                      f"Newton/step {r['newton_per_step']:.2f}  mean {r['mean_force_N']:.2f} N  "
                      f"load {r['load_average']:.1f}")
    d = result["dynamics_ratio"]
    print(f"flexible / rigid dynamics, best of each over {result['distance_m']:g} m: {d['value']:.2f}x "
          f"(target <= {d['target']:g}x); CPU {result['cpu_ratio']:.2f}x")
    print(f"wrote {out / 'bench-flexible.json'}")
    return 0


def _tool_commands(sub) -> None:
    """bench, frf, static-force, view: performance, pantograph analyses, the viewer."""
    b = sub.add_parser("bench", help="performance benchmark: real-time factor, scaling, memory")
    b.add_argument("--out", default="out/bench", help="output folder (default: out/bench)")
    b.add_argument("--quick", action="store_true", help="short runs: a smoke test, not the figures")
    b.add_argument("--solver", action="append", choices=tuple(SOLVERS),
                   help="run only this solver's cases (repeatable; default: monolithic and fast); with fast "
                        "and fast_cosim also issue 14's figures (multibody pair, 100-case sweep)")
    b.add_argument("--case", action="append",
                   help="run only this case (repeatable), e.g. --case en50318_300kmh --case en50318_300kmh_3d")
    b.add_argument("--flexible", action="store_true",
                   help="only issue 12's cost figure: the fully flexible pantograph's run against the rigid "
                        "multibody run, 3D, alternately twice each")
    b.set_defaults(func=cmd_bench)

    f = sub.add_parser("frf", help="dynamic impedance of a pantograph at its strips (0.5-20 Hz unless asked) "
                                   "and a 3-mass fit")
    f.add_argument("pantograph", help="pantograph YAML file or shipped name")
    f.add_argument("--out", default="out/frf", help="output folder (default: out/frf)")
    f.add_argument("--min-frequency", default="0.5 Hz", help="lowest frequency (default: 0.5 Hz)")
    f.add_argument("--max-frequency", default="20 Hz", help="highest frequency (default: 20 Hz; e.g. 40 Hz)")
    f.add_argument("--points", type=int, default=40, help="frequencies, log-spaced (default: 40)")
    f.add_argument("--no-identify", action="store_true", help="skip the equivalent 3-mass identification")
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


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pantocat", description="Pantograph-catenary interaction on Exudyn.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for add in (_simulation_commands, _study_commands, _tool_commands, _picture_commands):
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
