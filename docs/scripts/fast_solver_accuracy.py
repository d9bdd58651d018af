"""Accuracy study of the fast solver (mode: fast) against element length and time step, beside
the ANCF reference; prints the markdown table of docs/performance.md.

    python docs/scripts/fast_solver_accuracy.py   [--quick: two settings on a short stretch]
"""
from dataclasses import replace

from pantocat.config.registry import resolve
from pantocat.config.simulation import load_simulation, with_mode
from pantocat.post.summary import summarize
from pantocat.studies.run import simulate
from _quick import quick_requested, shorten

SETTINGS = [(1.0, 1e-3), (0.5, 1e-3), (0.25, 1e-3), (0.5, 0.5e-3), (0.5, 0.25e-3), (0.5, 2e-3)]


def main(quick: bool = False) -> None:
    base = load_simulation(resolve("en50318-300kmh", "study"))
    base = replace(base, output=replace(base.output, solution_file=False))
    settings = SETTINGS[:2] if quick else SETTINGS
    if quick:
        base = shorten(base)
    print("| h [m] | dt [ms] | sigma [N] | mean [N] | max [N] | min [N] | uplift [mm] |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for h, dt in settings:
        cfg = replace(base, solver=replace(with_mode(base.solver, "fast"), element_length=h, time_step=dt))
        r = simulate(cfg)
        s = summarize(r)
        st = s["pantographs"][0]["stats"]
        print(f"| {h:g} | {dt * 1e3:g} | {st['std_N']:.2f} | {st['mean_N']:.2f} | {st['max_N']:.1f} | "
              f"{st['min_N']:.1f} | {'-' if s['uplift_max_mm'] is None else format(s['uplift_max_mm'], '.1f')} |", flush=True)


if __name__ == "__main__":
    main(quick_requested())
