"""The measured-profile figure of docs/defects.md: a CSV recorded from the EN 50318 line with three
droppers cut wrong is fitted by the form-finding of the healthy line's file; the fit's residual at
every dropper and the fitted dropper lengths against the defective line's.

    python docs/scripts/measured_profile_fit.py [OUT_FOLDER]
"""
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.catenary import Defect, load_catenary, read_catenary
from pantocat.config.registry import resolve
from pantocat.studies.static import measured_dict
from _quick import positional

ERRORS = {(5, 7): -0.025, (6, 3): 0.015, (7, 2): 0.010}  # (span, dropper): length error, m


def main(out: Path) -> None:
    path = resolve("en50318-2002", "catenary")
    line = load_catenary(path)
    defective = find_static_equilibrium(replace(line, defects=tuple(
        Defect("dropper_length", span=s, dropper=k, error=e) for (s, k), e in ERRORS.items())))
    x, dy = defective.geometry.node_x, defective.wire_dy("contact_wire")
    out.mkdir(parents=True, exist_ok=True)
    rows = "\n".join(f"{a:.6f},{line.contact_wire_height + b:.6f},0" for a, b in zip(x, dy))
    (out / "profile.csv").write_text("position,height,stagger\n" + rows + "\n")
    data = yaml.safe_load(Path(path).read_text())
    data.pop("presag")
    data["measured_profile"] = {"file": "profile.csv", "provenance": "assumed", "source": "made from a defective line"}
    fitted = find_static_equilibrium(read_catenary(data, str(out / "measured.yaml")))
    report = measured_dict(fitted)["measured_profile"]
    diff = np.abs(fitted.form.dropper_lengths - defective.form.dropper_lengths)
    print(f"max residual at the droppers: {report['max_residual_at_droppers_mm']:.3f} mm; "
          f"fitted dropper lengths against the defective line's: max {diff.max() * 1e3:.3f} mm")


if __name__ == "__main__":
    main(Path(positional(tempfile.mkdtemp(prefix="measured-profile-"))))
