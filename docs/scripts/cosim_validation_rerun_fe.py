"""Step 3's FE-only run of a co-simulation validation again, with the chain the whole fit gives
from the FRF files in DIR, against the co-simulation statistics in DIR/cosim-validation.json (the
flexible validation's first run had its fit cut short: docs/cosimulation.md).

    PYTHONPATH=. python docs/scripts/cosim_validation_rerun_fe.py DIR [STUDY.yaml]
"""
import json
import sys
import time
from pathlib import Path

from pantocat.post.summary import summarize
from pantocat.solver.registry import simulate
from pantocat.studies.cosim_validation import identified_case, setup, step_frfs
from pantocat.studies.identify_points import identify_from_points


def main() -> None:
    out = Path(sys.argv[1])
    study = sys.argv[2] if len(sys.argv) > 2 else "studies/highspeed-multibody-flexible-cosim-validation.yaml"
    v = setup(study)
    ident = identify_from_points(step_frfs(v, out), v.pantograph, speed=v.simulation.speed)
    t = time.time()
    fe = summarize(simulate(identified_case(v, ident)))["pantographs"][0]["stats"]
    val = json.loads((out / "cosim-validation.json").read_text())
    res = {"identified": {"parameters": ident.parameters, "ratios": ident.ratios, "fit_residual": ident.residual,
                          "static_uplift_N": ident.model.static_uplift, "errors": ident.errors},
           "fe_only_wall_s": time.time() - t, "statistics": {}}
    for q in ("mean_N", "std_N", "max_N", "min_N"):
        c = val["statistics"][q]["cosim_full"]
        res["statistics"][q] = {"fe_only_identified": fe[q], "cosim_full": c, "difference": c - fe[q],
                                "difference_percent": 100 * (c - fe[q]) / abs(fe[q])}
    print(json.dumps(res, indent=1, default=float))


if __name__ == "__main__":
    main()
