"""Command line: ``pantocat static|run|validate|sweep|bench|frf|static-force|modes|view``. User errors exit with code 2."""
from __future__ import annotations

import argparse
import sys
from contextlib import contextmanager
import time
from pathlib import Path

from .config.solvers import SOLVERS  # names only: no solver is imported before a command runs
from .errors import PantocatError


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
        report = static_analysis(model, probe_force=args.force, progress=bar.update)
    data = report.to_dict()
    data["wall_time_s"] = time.perf_counter() - t0
    save_figure(static_geometry_figure(report), out / "static_geometry.png")
    save_figure(elasticity_figure(report), out / "elasticity.png")
    write_json(out / "static.json", data)
    print(_static_table(data))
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


def _default_study() -> Path:
    from .config.registry import KINDS

    return KINDS["study"] / "en50318-300kmh.yaml"


def cmd_run(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .config.simulation import load_simulation
    from .studies.run import run_to_folder

    path = resolve(args.simulation, "study") if args.simulation else _default_study()
    cfg = load_simulation(path)
    out = Path(args.out or f"out/{path.stem}")
    print(f"{cfg.name}: {cfg.catenary.name}, {len(cfg.pantographs)} pantograph(s), {cfg.speed * 3.6:.0f} km/h, "
          f"{cfg.travel():.0f} m ({cfg.duration:.2f} s simulated), solver {cfg.solver.mode}", file=sys.stderr)
    with _progress(0, "simulating") as bar:
        bar.reset(total=round(cfg.duration, 3))
        bar.unit = "s"
        bar.bar_format = _SIMULATED

        def progress(t: float, x: float) -> None:
            bar.n = min(round(t, 3), bar.total)
            bar.set_postfix_str(f"x = {x:.0f} m", refresh=True)

        summary = run_to_folder(cfg, out, progress)
    print(_run_table(summary))
    print(f"wrote {out}/summary.json, timeseries.csv, contact_force.png, uplift.png"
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
    with _cases_progress("validating", [c.simulation.duration for c in study.cases]) as progress:
        result = run_validation(study, out, progress)
    write_json(out / "validation.json", result)
    print(validation_table(result))
    print(f"wrote {out / 'validation.json'} and one result folder per case")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .post.output import save_figure
    from .studies.sweep import load_sweep, run_sweep, sweep_figure, sweep_table

    sweep = load_sweep(resolve(args.study, "study"))
    out = Path(args.out or f"out/{Path(sweep.file).stem}")
    with _cases_progress("sweep", [c.duration for c in sweep.cases]) as progress:
        result = run_sweep(sweep, out, progress)
    save_figure(sweep_figure(result), out / "sweep.png")
    print(sweep_table(result))
    print(f"wrote {out / 'sweep.json'}, {out / 'sweep.png'} and one result folder per case")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from .post.output import write_json
    from .studies.benchmark import DEFAULT_SOLVERS, benchmark

    def progress(i: int, n: int, name: str) -> None:
        print(f"[{i + 1}/{n}] {name} ...", file=sys.stderr, flush=True)

    result = benchmark(quick=args.quick, progress=progress, solvers=tuple(args.solver or DEFAULT_SOLVERS))
    out = Path(args.out)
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
    for solver, e in result["cost_exponent_5_to_20_spans"].items():
        print(f"{solver}: cost exponent 5 -> 20 spans (dynamics per simulated second): {e:.2f}")
    print(f"wrote {out / 'bench.json'}")
    return 0


def cmd_frf(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .studies.impedance import frf_command

    path = resolve(args.pantograph, "pantograph")
    summary = frf_command(str(path), args.out, identify=not args.no_identify)
    fit = summary.get("fit_error_percent")
    print(f"FRF of {path.name} written to {args.out}" + (f"; equivalent 3-mass fit error {fit:.2f} %" if fit is not None else ""))
    return 0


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
    summary = modes_command(str(path), args.out)
    for b in summary["bodies"]:
        cached = "from the cache" if b["from_cache"] else f"built in {b['build_time_s']:.0f} s"
        print(f"{b['name']}: {b['tetrahedra']} tetrahedra, {b['mass_kg']:.3f} kg ({cached}); bending free-free "
              f"{', '.join(f'{f:.1f}' for f in b['free_free_bending_Hz'])} Hz, interfaces held "
              f"{', '.join(f'{f:.1f}' for f in b['interfaces_held_bending_Hz'])} Hz")
    print(f"pantograph modes: {summary['pantograph_modes']['reason']}")
    print(f"wrote {', '.join(Path(f).name for f in summary['files'])} to {args.out}")
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from .config.registry import resolve
    from .config.simulation import load_simulation
    from .studies.view import view

    view(load_simulation(resolve(args.simulation, "study")), Path(args.out) / "solution.sol")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pantocat", description="Pantograph-catenary interaction on Exudyn.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    s = sub.add_parser("static", help="form-finding, static equilibrium and elasticity of a catenary")
    s.add_argument("catenary", help="catenary YAML file, or the name of a shipped model (en50318-2002)")
    s.add_argument("--out", default="out/static", help="output folder (default: out/static)")
    s.add_argument("--force", type=float, default=100.0, help="probe force for the elasticity, N (default 100)")
    s.set_defaults(func=cmd_static)

    r = sub.add_parser("run", help="dynamic simulation from a simulation file (default: EN 50318, 300 km/h)")
    r.add_argument("simulation", nargs="?", help="simulation YAML file or shipped study name")
    r.add_argument("--out", help="output folder (default: out/<study name>)")
    r.set_defaults(func=cmd_run)

    v = sub.add_parser("validate", help="run a validation study and compare with its acceptance ranges")
    v.add_argument("study", help="en50318, or a validation study YAML file")
    v.add_argument("--out", default="out/validation", help="output folder (default: out/validation)")
    v.add_argument("--mode", choices=tuple(SOLVERS),
                   help="run every case with this solver (fast: the fast solver); default: as the study says")
    v.set_defaults(func=cmd_validate)

    sw = sub.add_parser("sweep", help="run a simulation at several speeds (resumes an interrupted sweep)")
    sw.add_argument("study", help="sweep study YAML file or shipped name")
    sw.add_argument("--out", default=None, help="output folder (default: out/<study name>)")
    sw.set_defaults(func=cmd_sweep)

    b = sub.add_parser("bench", help="performance benchmark: real-time factor, scaling, memory")
    b.add_argument("--out", default="out/bench", help="output folder (default: out/bench)")
    b.add_argument("--quick", action="store_true", help="short runs: a smoke test, not the figures")
    b.add_argument("--solver", action="append", choices=tuple(SOLVERS),
                   help="run only this solver's cases (repeatable; default: monolithic and fast)")
    b.set_defaults(func=cmd_bench)

    f = sub.add_parser("frf", help="dynamic impedance of a pantograph at its strips, 0-20 Hz, and a 3-mass fit")
    f.add_argument("pantograph", help="pantograph YAML file or shipped name")
    f.add_argument("--out", default="out/frf", help="output folder (default: out/frf)")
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
    md.set_defaults(func=cmd_modes)

    w = sub.add_parser("view", help="play a run's solution.sol in Exudyn's viewer (needs a display)")
    w.add_argument("simulation", help="the simulation file the run was made with")
    w.add_argument("out", help="the run's output folder")
    w.set_defaults(func=cmd_view)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except PantocatError as exc:
        print(f"pantocat: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pantocat: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
