"""Measurements quoted in docs/cosimulation.md: monolithic vs co-simulation on the two-pantograph
55 m case, error against the FE step, linear vs Hermite interpolation, cost.

Run from a scratch directory (takes ~30 min on one core):
    PYTHONPATH=<repo> python <repo>/docs/scripts/cosim_measurements.py [IMG_DIR] [--quick]
Writes IMG_DIR (default docs/img)/cosim-vs-monolithic.png and cosim-measurements.json; ``--quick``
runs every part on a short stretch with the leading pantograph only (a smoke test, not the figures).
"""
from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.simulation import load_simulation
from pantocat.post.compare import force_difference_rms, overlay_figure, statistics_table
from pantocat.post.output import save_figure
from pantocat.post.summary import summarize
from pantocat.solver import cosim as cosim_solver
from pantocat.solver.registry import simulate
from pantocat.solver.scaffold import RunScaffold
from _quick import positional, quick_requested, shorten

ROOT = Path(__file__).resolve().parents[2]
IMG = ROOT / "docs" / "img"


def run_monolithic(cfg, static):
    return simulate(cfg, static=static)


def run_cosim(cfg, static, coupling: str = "strip"):
    return cosim_solver.run(cfg, RunScaffold(cfg), static, coupling=coupling)


def no_files(cfg):
    return replace(cfg, output=replace(cfg.output, solution_file=False))


def with_solver(cfg, **kw):
    return replace(cfg, solver=replace(cfg.solver, **kw))


def main(img: Path = IMG, quick: bool = False) -> None:
    out: dict = {}
    mono_cfg = no_files(load_simulation(ROOT / "studies" / "benchmark55-two-pantographs.yaml"))
    cosim_cfg = no_files(load_simulation(ROOT / "studies" / "benchmark55-two-pantographs-cosim.yaml"))
    if quick:
        mono_cfg, cosim_cfg = shorten(mono_cfg, 15.0), shorten(cosim_cfg, 15.0)
    static = find_static_equilibrium(mono_cfg.catenary, mono_cfg.solver.element_length, n_probes=2)

    mono = run_monolithic(mono_cfg, static=static)
    cos = run_cosim(cosim_cfg, static=static)
    # the earlier couplings (a force fixed over the FE step: extrapolated, lagged) for comparison
    for name in ("force", "lagged"):
        r = run_cosim(cosim_cfg, static=static, coupling=name)
        out[f"full_{name}"] = {"table": statistics_table(r, mono), "rms_filtered_diff_N": force_difference_rms(r, mono),
                               "cost_ratio": r.wall_time["dynamics"] / mono.wall_time["dynamics"], "cosim_info": r.info}
    out["full"] = {"table": statistics_table(cos, mono),
                   "wall_dynamics_s": {"monolithic": mono.wall_time["dynamics"], "cosim": cos.wall_time["dynamics"]},
                   "cost_ratio": cos.wall_time["dynamics"] / mono.wall_time["dynamics"],
                   "cosim_info": cos.info, "steps": {"monolithic": mono.steps, "cosim": cos.steps},
                   "newton": {"monolithic": mono.newton_iterations, "cosim": cos.newton_iterations},
                   "rms_filtered_diff_N": force_difference_rms(cos, mono)}
    # the co-simulation's FE side uses a laxer modified-Newton refresh test; time the monolithic
    # solver with the same one too, so the cost ratio does not credit the split for it
    import pantocat.solver.monolithic as mono_module

    original = mono_module.dynamic_settings

    def same_newton(*a, **k):
        ss = original(*a, **k)
        ss.timeIntegration.newton.modifiedNewtonContractivity = 0.9
        ss.timeIntegration.newton.maxModifiedNewtonIterations = 12
        return ss

    mono_module.dynamic_settings = same_newton
    try:
        mono_same = run_monolithic(mono_cfg, static=static)
    finally:
        mono_module.dynamic_settings = original
    out["full"]["wall_dynamics_s"]["monolithic_same_newton"] = mono_same.wall_time["dynamics"]
    out["full"]["cost_ratio_same_newton"] = cos.wall_time["dynamics"] / mono_same.wall_time["dynamics"]
    out["full"]["monolithic_same_newton_vs_monolithic_N"] = force_difference_rms(mono_same, mono)
    img.mkdir(parents=True, exist_ok=True)
    save_figure(overlay_figure({"monolithic": mono, "co-simulation (contact law in the FE step)": cos}, 20.0,
                               "55 m line, two 3-mass pantographs 200 m apart, 300 km/h: 20 Hz filtered force"),
                img / "cosim-vs-monolithic.png")
    print(json.dumps({k: out[k] for k in ("full", "full_force", "full_lagged")}, indent=1), flush=True)
    save(out, img)

    # the full case's statistics against the FE step: is the monolithic reference itself converged?
    # (the trailing minimum sits at the edge of contact loss)
    h = mono_cfg.solver.time_step
    runs = {("monolithic", 1): mono, ("strip", 1): cos}
    for k, names in ((2, ("monolithic", "strip", "force")), (4, ("monolithic", "strip"))):
        for name in names:
            if name == "monolithic":
                runs[name, k] = run_monolithic(with_solver(mono_cfg, time_step=h / k), static=static)
            else:
                runs[name, k] = run_cosim(with_solver(cosim_cfg, time_step=h / k), static=static, coupling=name)
    out["full_vs_h"] = [{"coupling": name, "h_ms": h / k * 1e3, "dyn_s": r.wall_time["dynamics"],
                         "stats": {p["name"]: p["stats"] for p in summarize(r)["pantographs"]},
                         "vs_mono_same_h": statistics_table(r, runs["monolithic", k]) if name != "monolithic" else None,
                         "rms_vs_mono_same_h_N": force_difference_rms(r, runs["monolithic", k])}
                        for (name, k), r in runs.items()]
    print(json.dumps(out["full_vs_h"], indent=1), flush=True)
    del runs
    save(out, img)

    # error against the FE step on a short case; reference: monolithic at h/4
    short = mono_cfg if quick else replace(mono_cfg, distance=80.0)
    h = short.solver.time_step
    ref = run_monolithic(with_solver(short, time_step=h / 4), static=static)
    conv = []
    for k in (1, 2, 4):
        hk = h / k
        m = run_monolithic(with_solver(short, time_step=hk), static=static) if k < 4 else ref
        row = {"h_ms": hk * 1e3, "mono_err_N": force_difference_rms(m, ref), "mono_dyn_s": m.wall_time["dynamics"]}
        for name, key in (("strip", "cosim"), ("force", "force"), ("lagged", "lagged")):
            c = run_cosim(with_solver(short, mode="cosim", time_step=hk), static=static, coupling=name)
            row[f"{key}_err_N"] = force_difference_rms(c, ref)
            row[f"{key}_vs_mono_same_h_N"] = force_difference_rms(c, m)
            row[f"{key}_dyn_s"] = c.wall_time["dynamics"]
        conv.append(row)
        print(conv[-1], flush=True)
    for a, b in zip(conv, conv[1:]):
        for q in ("cosim", "force", "lagged"):
            b[f"{q}_vs_mono_rate"] = math.log2(a[f"{q}_vs_mono_same_h_N"] / b[f"{q}_vs_mono_same_h_N"])
    out["convergence"] = conv

    lin = run_cosim(with_solver(short, mode="cosim", interpolation="linear"), static=static)
    her = run_cosim(with_solver(short, mode="cosim", interpolation="hermite"), static=static)
    out["interpolation"] = {"linear_vs_hermite_N": force_difference_rms(lin, her),
                            "linear_err_N": force_difference_rms(lin, ref),
                            "hermite_err_N": force_difference_rms(her, ref)}
    print(out["interpolation"], flush=True)
    save(out, img)


def save(out: dict, img: Path) -> None:
    """Written after every part: a long run that stops late keeps what it measured."""
    (img / "cosim-measurements.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main(Path(positional(str(IMG))), quick_requested())
