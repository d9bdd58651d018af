"""Figures and tables of docs/head-suspension.md.

    python docs/scripts/head_suspension_figures.py curves            # docs/img/head-curves.png + slopes
    python docs/scripts/head_suspension_figures.py table SWEEP.json  # the case table (Markdown)
"""
import json
import sys
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def curves() -> None:
    from pantocat.config.pantograph import load_pantograph
    from pantocat.post.output import save_figure, write_json
    from pantocat.studies.head_curve import head_curve, head_curve_figure

    pants = ROOT / "models" / "pantographs"
    mech = load_pantograph(pants / "benchmark-3mass-two-strips-mechanical.yaml")
    p = load_pantograph(pants / "benchmark-3mass-two-strips-pneumatic.yaml")
    h = p.head_suspension
    models = [("1 mechanical (k0 = 3500 N/m per strip)", mech),
              ("2 pneumatic, nominal springs, no clearance", p),
              ("3 pneumatic, springs x0.1", replace(p, head_suspension=replace(h, stiffness=350.0))),
              ("4 pneumatic, springs x0.1, L_pneum = 2 cm",
               replace(p, head_suspension=replace(h, stiffness=350.0, working_zone=0.02)))]
    out, reports = [], {}
    for label, m in models:
        c, r = head_curve(m)
        out.append((label, c))
        reports[label] = r
        print(label, {k: round(v, 1) for k, v in r["stiffness_N_per_m"].items()},
              f"hysteresis {r['hysteresis_J']:.3f} J", r.get("polytropic_check", ""))
    save_figure(head_curve_figure(out), ROOT / "docs" / "img" / "head-curves.png")
    write_json(ROOT / "docs" / "img" / "head-curves.json", reports)


def table(path: str, target: float = 169.0) -> None:
    d = json.loads(Path(path).read_text())
    ref = d["cases"][0]["pantographs"][0]["stats"]
    print(f"| case | F_mean [N] | vs {target:g} N | σ [N] | Δσ vs 1 | F_max [N] | ΔF_max vs 1 | contact loss [%] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for c in d["cases"]:
        s = c["pantographs"][0]["stats"]
        print(f"| {c['name']} | {s['mean_N']:.1f} | {100 * (s['mean_N'] / target - 1):+.2f} % | {s['std_N']:.1f} | "
              f"{100 * (s['std_N'] / ref['std_N'] - 1):+.1f} % | {s['max_N']:.1f} | "
              f"{100 * (s['max_N'] / ref['max_N'] - 1):+.1f} % | {s['contact_loss_pct']:.2f} |")


if __name__ == "__main__":
    if sys.argv[1] == "curves":
        curves()
    else:
        table(sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else 169.0)
