"""Accuracy study of the fast solver (mode: linear) against element length and time step, beside
the ANCF reference; prints the markdown table of docs/performance.md.

    python docs/scripts/fast_solver_accuracy.py
"""
from dataclasses import replace

from pantocat.config.registry import resolve
from pantocat.config.simulation import fast_solver, load_simulation
from pantocat.post.summary import summarize
from pantocat.studies.run import simulate

SETTINGS = [(1.0, 1e-3), (0.5, 1e-3), (0.25, 1e-3), (0.5, 0.5e-3), (0.5, 0.25e-3), (0.5, 2e-3)]


def main() -> None:
    base = load_simulation(resolve("en50318-300kmh", "study"))
    base = replace(base, output=replace(base.output, solution_file=False))
    print("| h [m] | dt [ms] | sigma [N] | mean [N] | max [N] | min [N] | uplift [mm] |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for h, dt in SETTINGS:
        cfg = replace(base, solver=replace(fast_solver(base.solver), element_length=h, time_step=dt))
        r = simulate(cfg)
        s = summarize(r)
        st = s["pantographs"][0]["stats"]
        print(f"| {h:g} | {dt * 1e3:g} | {st['std_N']:.2f} | {st['mean_N']:.2f} | {st['max_N']:.1f} | "
              f"{st['min_N']:.1f} | {s['uplift_max_mm']:.1f} |", flush=True)


if __name__ == "__main__":
    main()
