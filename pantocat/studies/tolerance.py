"""Tolerance Monte Carlo: installation errors drawn from distributions, N cases of one simulation
run as defects of its line (``catenary/defects.py``) through the sweep engine (in this process or
on Dask, resumable: a finished case folder is read back), percentiles of the EN 50317 quantities,
the probability of meeting acceptance limits and the rank correlation of each error with σ.

    name: ...
    simulation: en50318-300kmh-fast.yaml
    cases: 200
    seed: 1
    tolerances:                    # normal, zero mean, independent per dropper / support
      dropper_length: {value: 10 mm, provenance: assumed, source: "..."}     # σ of each dropper's length
      steady_arm_height: {value: 15 mm, provenance: assumed, source: "..."}  # σ of each arm's height
      stagger: {value: 30 mm, provenance: assumed, source: "..."}            # σ, 3D only
    limits: {std_N: 0.3 * mean, ...}   # optional acceptance: quantity -> at most (N, %), min_N at least
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..config.catenary import CatenaryModel, Defect
from ..config.fields import Reader, load_yaml_file
from ..config.registry import resolve
from ..config.simulation import SimulationConfig, load_simulation

TOLERANCES = {"dropper_length": "dropper_length", "steady_arm_height": "steady_arm", "stagger": "stagger_error"}
QUANTITIES = ("mean_N", "std_N", "max_N", "min_N", "contact_loss_pct", "uplift_max_mm")
LIMIT_UNITS = {"mean_N": "N", "std_N": "N", "max_N": "N", "min_N": "N", "contact_loss_pct": "1", "uplift_max_mm": "mm"}


@dataclass(frozen=True)
class ToleranceStudy:
    name: str
    file: str
    base: SimulationConfig
    cases: int
    seed: int
    sigma: dict[str, float]          # tolerance name -> σ (m)
    limits: dict[str, float]         # quantity -> limit (min_N: at least, the others: at most)


def load_tolerance(path: str | Path) -> ToleranceStudy:
    """Read and check a tolerance study file (every problem with its file and key)."""
    r = Reader(str(path), load_yaml_file(path))
    name = r.string("name", default=Path(path).stem)
    sim = r.string("simulation")
    cases = r.integer("cases", minimum=2)
    seed = r.integer("seed", default=0, minimum=0)
    t = r.section("tolerances")
    sigma = {}
    if t is not None:
        for key in TOLERANCES:
            if t.has(key):
                sigma[key] = t.parameter(key, "m", minimum=0.0)
        t.finish()
        if not sigma:
            t.error(None, f"give at least one of {', '.join(TOLERANCES)}")
    limits = {}
    lim = r.section("limits", required=False)
    if lim is not None:
        for q in QUANTITIES:
            if lim.has(q):
                limits[q] = lim.quantity(q, LIMIT_UNITS[q])
        lim.finish()
    r.finish()
    base = load_simulation(resolve(sim, "study", relative_to=path, file=str(path), key="simulation")) if sim else None
    r.raise_if_problems()
    return ToleranceStudy(name, str(path), base, cases, seed, sigma, limits)


def draw_defects(model: CatenaryModel, sigma: dict[str, float], rng: np.random.Generator
                 ) -> tuple[tuple[Defect, ...], dict[str, float]]:
    """One case's installation errors: (defects, variable name -> value in m)."""
    defects, variables = [], {}
    if "dropper_length" in sigma and model.has_messenger:
        for s, positions in enumerate(model.dropper_positions, start=1):
            for k in range(1, len(positions) + 1):
                e = float(rng.normal(0.0, sigma["dropper_length"]))
                defects.append(Defect("dropper_length", span=s, dropper=k, error=e))
                variables[f"dropper {s}.{k}"] = e
    for key in ("steady_arm_height", "stagger"):
        if key in sigma:
            for i in range(1, len(model.support_x) + 1):
                e = float(rng.normal(0.0, sigma[key]))
                defects.append(Defect(TOLERANCES[key], support=i, error=e))
                variables[f"{key} {i}"] = e
    return tuple(defects), variables


def tolerance_cases(study: ToleranceStudy) -> list[tuple[SimulationConfig, dict[str, float]]]:
    """The N cases, reproducible from the seed: each the base simulation on its drawn line."""
    rng = np.random.default_rng(study.seed)
    out = []
    for i in range(study.cases):
        defects, variables = draw_defects(study.base.catenary, study.sigma, rng)
        cat = replace(study.base.catenary, defects=study.base.catenary.defects + defects)
        out.append((replace(study.base, catenary=cat, name=f"{study.base.name} (case {i + 1})"), variables))
    return out


def spearman(x: np.ndarray, y: np.ndarray) -> float:
    """Spearman's rank correlation (scipy.stats.spearmanr; 0 when either does not vary)."""
    from scipy.stats import spearmanr

    if np.ptp(x) == 0 or np.ptp(y) == 0:
        return 0.0
    return float(spearmanr(x, y).statistic)


def tolerance_summary(study: ToleranceStudy, rows: list[dict], variables: list[dict[str, float]]) -> dict:
    """Percentiles (5/50/95 %) per quantity, the share of cases meeting every limit, and the
    rank correlation of each drawn error with σ (largest first)."""
    values = {q: np.array([r[q] for r in rows], dtype=float) for q in QUANTITIES}
    values = {q: v for q, v in values.items() if not np.all(np.isnan(v))}
    ok = np.ones(len(rows), dtype=bool)
    for q, limit in study.limits.items():
        if q not in values:
            continue
        ok &= values[q] >= limit if q == "min_N" else values[q] <= limit
    names = list(variables[0]) if variables else []
    rho = {n: spearman(np.array([v[n] for v in variables]), values["std_N"]) for n in names}
    half = len(rows) // 2
    return {
        "study": study.name, "cases": len(rows), "seed": study.seed,
        "tolerances_m": study.sigma, "limits": study.limits,
        "percentiles": {q: dict(zip(("p5", "p50", "p95"), np.percentile(v, [5, 50, 95]).tolist()))
                        for q, v in values.items()},
        # stability of the tail: the 95 % quantile of σ from each half of the sample
        "std_N_p95_halves": [float(np.percentile(values["std_N"][:half], 95)),
                             float(np.percentile(values["std_N"][half:], 95))],
        "probability_meeting_limits": float(ok.mean()) if study.limits else None,
        "rank_correlation_with_std": dict(sorted(rho.items(), key=lambda kv: -abs(kv[1]))),
        "rows": rows,
    }


def run_tolerance(study: ToleranceStudy, out: str | Path, engine=None, progress=None) -> dict:
    """Run every case into ``out/case-NNN`` (resumable) and write ``tolerance.json``."""
    from ..post.output import write_json
    from .engine import map_cases

    out = Path(out)
    cases = tolerance_cases(study)
    results = map_cases([(cfg, out / f"case-{i + 1:03d}") for i, (cfg, _) in enumerate(cases)], engine, progress)
    rows = []
    for summary, _ in results:
        stats = summary["pantographs"][0]["stats"]
        row = {**{q: stats[q] for q in QUANTITIES if q in stats}, "uplift_max_mm": summary["uplift_max_mm"]}
        # no support in the section: no uplift (None once read back from JSON)
        rows.append({q: float("nan") if v is None else float(v) for q, v in row.items()})
    result = tolerance_summary(study, rows, [v for _, v in cases])
    write_json(out / "tolerance.json", result)
    return result


def tolerance_figure(result: dict, top: int = 10):
    """Histograms of σ and F_max, and a tornado chart of the errors that drive σ most."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for ax, q, label in ((axes[0], "std_N", "σ of the contact force [N]"), (axes[1], "max_N", "F_max [N]")):
        ax.hist([r[q] for r in result["rows"]], bins=20, color="tab:blue", alpha=0.8)
        for p in result["percentiles"][q].values():
            ax.axvline(p, color="0.3", ls=":")
        ax.set_xlabel(label)
        ax.set_ylabel("cases")
    rho = list(result["rank_correlation_with_std"].items())[:top][::-1]
    axes[2].barh([n for n, _ in rho], [v for _, v in rho], color=["tab:red" if v > 0 else "tab:blue" for _, v in rho])
    axes[2].set_xlabel("rank correlation with σ")
    axes[2].axvline(0, color="0.3", lw=0.8)
    fig.suptitle(f"{result['study']}: {result['cases']} cases")
    fig.tight_layout()
    return fig
