"""The text a command prints about its results: tables of the summaries the studies write (the
same dictionaries as their JSON files), one function per command, returning the text."""
from __future__ import annotations

from pathlib import Path
from typing import Callable


def static_table(d: dict) -> str:
    """``pantocat static``: the droppers of the elasticity span, the height error, the elasticity."""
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
    if "registration_arm_pull_off_N" in d:  # the 3D line
        lines.append(lateral_table(d))
    return "\n".join(lines)


def lateral_table(d: dict) -> str:
    """``pantocat static --dimensions 3``: stagger and registration arm pull-off per support."""
    lines = ["  support   stagger [m]   CW z [m]   arm pull-off [N]   T·Δθ [N]"]
    for i, (s, z, f, c) in enumerate(zip(d["cw_stagger_m"], d["cw_lateral_at_supports_m"],
                                         d["registration_arm_pull_off_N"], d["registration_arm_pull_off_closed_form_N"])):
        lines.append(f"  {i + 1:7d}   {s:11.3f}   {z:8.4f}   {f:16.1f}   {c:8.1f}")
    lines.append(f"  max CW lateral error at supports: {d['max_cw_lateral_error_mm']:.3f} mm")
    return "\n".join(lines)


def run_table(s: dict) -> str:
    """``pantocat run``: the EN 50317 statistics per pantograph and strip, the uplift, the lateral
    contact position of a 3D run."""
    lines = [f"{s['name']}: {s['speed_kmh']:.0f} km/h, section {s['analysis_section_m'][0]:g}-"
             f"{s['analysis_section_m'][1]:g} m, {s['simulated_time_s']:.2f} s simulated in "
             f"{s['wall_time_s']:.1f} s (RTF {s['real_time_factor']:.2f})",
             f"  {'pantograph':<20} {'mean':>7} {'sigma':>7} {'m+3s':>7} {'m-3s':>7} {'max':>7} {'min':>7} {'loss %':>7}"]
    for p in s["pantographs"]:
        rows = [(p["name"], p["stats"])] + [(f"  {q['name']}", q["stats"]) for q in p.get("strips", [])]
        for name, st in rows:
            lines.append(f"  {name:<20} {st['mean_N']:7.1f} {st['std_N']:7.1f} {st['stat_max_N']:7.1f} "
                         f"{st['stat_min_N']:7.1f} {st['max_N']:7.1f} {st['min_N']:7.1f} {st['contact_loss_pct']:7.2f}")
    up = s["uplift_max_mm"]
    lines.append(f"  max uplift at supports: {up:.1f} mm" if up is not None else "  max uplift at supports: none (the section holds no support)")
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


def _row(label: str, case: dict, row: Callable[[dict], str]) -> str:
    """A measured case's row, or ``<label> failed: <why>`` where it failed."""
    return f"{label} failed: {case['error']}" if "error" in case else row(case)


def bench_table(result: dict) -> str:
    """``pantocat bench``: one row per case, the processes timed from outside, the cost exponents
    and the figures against their targets."""
    lines = [f"{'case':<26} {'spans':>5} {'wall s':>8} {'dyn s':>8} {'sim s':>7} {'RTF':>6} {'RTF dyn':>8} "
             f"{'steps':>6} {'Newton/step':>11} {'peak MiB':>9}"]
    for name, c in result["cases"].items():
        lines.append(_row(f"{name:<26}", c, lambda c: (
            f"{name:<26} {c['spans']:5d} {c['wall_s']:8.2f} {c['dynamics_s']:8.2f} {c['simulated_s']:7.2f} "
            f"{c['rtf']:6.2f} {c['rtf_dynamics']:8.2f} {c['steps']:6d} {c['newton_per_step']:11.2f} "
            f"{c['peak_memory_MiB']:9.0f}")))
    for name, c in result.get("processes", {}).items():
        lines.append(_row(f"process {name}", c, lambda c: (
            f"process {name}: median {c['process_wall_s']:.2f} s of {len(c['process_wall_all_s'])} for "
            f"{c['simulated_s']:.2f} s simulated, RTF {c['process_rtf']:.2f} "
            f"(min {c['process_rtf_min']:.2f}; timed from outside)")))
    for solver, e in result["cost_exponent_5_to_20_spans"].items():
        lines.append(f"{solver}: cost exponent 5 -> 20 spans (dynamics per simulated second): {e:.2f}")
    if result["cost_3d_over_planar"]:
        c = result["cost_3d_over_planar"]
        cpu = f", CPU {c['cpu_s']:.2f}x" if "cpu_s" in c else ""
        lines.append(f"exudyn: 3D / planar EN 50318 run: wall {c['wall_s']:.2f}x, dynamics {c['dynamics_s']:.2f}x{cpu}")
    lines += target_lines(result.get("targets", {}))
    return "\n".join(lines)


def target_lines(figures: dict) -> list[str]:
    """The bench's figures against their targets (at least the target for the sweep's ratio, at
    most for the others), the multibody comparison and the sweeps."""
    lines = []
    for name, f in figures.items():
        if isinstance(f, dict) and "value" in f:
            at_least = name == "sweep_vs_one_process_per_case"
            met = f["value"] >= f["target"] if at_least else f["value"] <= f["target"]
            lines.append(f"target {name}: {f['value']:.3f} (target {'>=' if at_least else '<='} {f['target']}): "
                         f"{'met' if met else 'missed'}")
    step = figures.get("fast_3d_dynamics_ms_per_step", {})
    if "ratio" in step:
        lines.append(f"fast 3D / planar dynamics per step: {step['ms_3d']:.3f} / {step['planar']:.3f} ms = "
                     f"{step['ratio']:.2f}x (same run)")
    mb = figures.get("multibody", {})
    if "rel_diff" in mb:
        diffs = ", ".join(f"{k} {100 * v:+.2f} %" for k, v in mb["rel_diff"].items())
        lines.append(f"multibody on the fast catenary vs monolithic: {diffs} (limits 1/3/5/5 %): "
                     f"{'met' if mb['within_limits'] else 'missed'}; dynamics {mb['dynamics_speed_up']:.1f}x faster")
    if "cases_per_hour" in figures.get("sweep", {}):
        sw = figures["sweep"]
        lines.append(f"sweep of {sw['cases']} cases on {sw['workers']} workers: {sw['wall_s']:.1f} s "
                     f"({sw['cpu_s']:.1f} s CPU), {sw['cases_per_hour']:.0f} cases per hour")
    for b, runs in figures.get("sweep_batches", {}).get("runs", {}).items():
        times = ", ".join(f"{r['wall_s']:.1f} s ({r['cpu_s']:.1f} s CPU)" for r in runs if "wall_s" in r)
        lines.append(f"sweep --batch {b}: {times}")
    return lines


# Exudyn's timers as printed: the residual of the elements and the loads (ODE2RHS), the
# back-substitution (newtonIncrement), the LU factorization, the Jacobian, the Python user functions
TIMER_KEYS = {"ODE2RHS": "ode2_rhs", "newtonIncrement": "newton_increment", "factorization": "factorization",
              "jacobianODE2": "jacobian", "python": "python"}


def timer_table(result: dict) -> list[str]:
    """The printed lines of Exudyn's timer shares per case, and the first fast run's kernel load."""
    lines = []
    rows = {n: c["exudyn_timer_shares"] for n, c in result["cases"].items() if "exudyn_timer_shares" in c}
    if rows:
        lines.append(f"{'Exudyn timers (% of total)':<34}" + "".join(f"{k:>17}" for k in TIMER_KEYS))
        for name, sh in rows.items():
            lines.append(f"{name:<34}" + "".join(f"{100 * sh[k]:17.1f}" for k in TIMER_KEYS.values()))
    w = result.get("warm_up", {})
    if "kernel_load_s" in w:
        lines.append(f"first fast run (warm-up, {w['wall_s']:.1f} s): kernel load {w['kernel_load_s']:.1f} s "
                     f"(the numba compile when its cache was empty, else the load from the cache)")
    return lines


def flexible_bench_table(result: dict) -> str:
    """``pantocat bench --flexible``: each run of the fully flexible and the rigid pantograph, the ratio."""
    lines = []
    for kind, runs in result["runs"].items():
        lines += [_row(f"{kind}:", r, lambda r: (
            f"{kind:<9} dynamics {r['dynamics_s']:7.2f} s  CPU {r['cpu_s']:7.2f} s  "
            f"Newton/step {r['newton_per_step']:.2f}  mean {r['mean_force_N']:.2f} N  load {r['load_average']:.1f}"))
            for r in runs]
    d = result["dynamics_ratio"]
    lines.append(f"flexible / rigid dynamics, best of each over {result['distance_m']:g} m: {d['value']:.2f}x "
                 f"(target <= {d['target']:g}x); CPU {result['cpu_ratio']:.2f}x")
    return "\n".join(lines)


def optimisation_table(name: str, result: dict) -> str:
    """``pantocat optimise``: the best design's objective, statistics and parameters."""
    b = result["best"]
    lines = [f"{name}: {len(result['evaluations'])} evaluations, best objective {b['objective']:.3f} "
             f"(sigma {b['stats']['std_N']:.2f} N, Fmax {b['stats']['max_N']:.1f} N, mean {b['stats']['mean_N']:.1f} N)"]
    lines += [f"  {k} = {v}" for k, v in b["parameters"].items()]
    return "\n".join(lines)


def head_curve_table(report: dict) -> str:
    """``pantocat head-curve``: the stiffness per zone, the hysteresis, the closed-form check."""
    k = report["stiffness_N_per_m"]
    lines = [f"{report['pantograph']} ({report['type']}), strip {report['strip']}: stiffness per zone "
             + ", ".join(f"{z} {v:.0f} N/m" for z, v in k.items()) + f"; hysteresis {report['hysteresis_J']:.3f} J"]
    if "polytropic_check" in report:
        pc = report["polytropic_check"]
        lines.append(f"  sealed chambers vs polytropic closed form: {pc['max_error_cap_pct']:.4f} % (cap), "
                     f"{pc['max_error_rod_pct']:.4f} % (rod)")
    return "\n".join(lines)


def modes_table(summary: dict, out: str) -> str:
    """``pantocat modes``: each flexible body's reduced model and the pantograph's modes."""
    lines = []
    for b in summary["bodies"]:
        cached = "from the cache" if b["from_cache"] else f"built in {b['build_time_s']:.0f} s"
        lines.append(f"{b['name']}: {b['tetrahedra']} tetrahedra, {b['mass_kg']:.3f} kg ({cached}); bending "
                     f"free-free {', '.join(f'{f:.1f}' for f in b['free_free_bending_Hz'])} Hz, interfaces held "
                     f"{', '.join(f'{f:.1f}' for f in b['interfaces_held_bending_Hz'])} Hz")
    pm = summary["pantograph_modes"]
    lines.append(f"pantograph modes at {pm['working_height_m']:.2f} m: "
                 f"{', '.join(f'{f:.2f}' for f in pm['flexible_Hz'][:8])} Hz "
                 f"(rigid twin {', '.join(f'{f:.2f}' for f in pm['rigid_twin_Hz'][:4])} Hz)")
    lines.append(f"wrote {', '.join(Path(f).name for f in summary['files'])} to {out}")
    return "\n".join(lines)
