"""The multibody pantograph in 3D as Exudyn draws it (docs/multibody-pantograph.md): the linkage of
3D rigid bodies at its working height (strips at 5.3 m), strips of their working length, horns,
arm frames of their drawing width, through Exudyn's software ray tracer (no display needed).

    python docs/scripts/multibody_3d_figure.py docs/img/multibody-3d-pantograph.png
"""
from __future__ import annotations

import sys
from pathlib import Path

import exudyn as exu
import matplotlib.pyplot as plt
import numpy as np
from exudyn.rigidBodyUtilities import RotationMatrixX, RotationMatrixY

from pantocat.config.pantograph import load_pantograph
from pantocat.pantograph import build_pantograph

MODEL = Path(__file__).resolve().parents[2] / "models" / "pantographs" / "generic-highspeed-multibody.yaml"


def main(out: Path) -> None:
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    build_pantograph(mbs, load_pantograph(MODEL), name="p", x0=0.0, speed=300 / 3.6, head_height=5.3, keep=[],
                     rail_level=0.0, dimensions=3)
    mbs.Assemble()
    vs = SC.visualizationSettings
    vs.view0.window.renderWindowSize = [1000, 700]
    vs.general.backgroundColor = [1.0, 1.0, 1.0, 1.0]
    for key in ("showSolutionInformation", "showSolverInformation", "showSolverTime"):
        setattr(vs.general, key, False)
    vs.view0.window.showComputationInfo = False
    vs.view0.scene.drawCoordinateSystem = vs.view0.scene.drawWorldBasis = False
    vs.nodes.show = vs.connectors.show = vs.markers.show = vs.loads.show = False
    view = RotationMatrixY(0.6) @ RotationMatrixX(0.3)   # from ahead-right, slightly above
    SC.renderer.SetState({"centerPoint": [0.8, 4.6, 0.0], "zoom": 1.5, "maxSceneSize": 1.0,
                          "modelRotation": np.asarray(view).tolist()})
    img = SC.renderer.RedrawAndGetImage(useRaytracer=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    plt.imsave(out, np.ascontiguousarray(img[:, :, :3]))
    print(f"wrote {out}")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--quick"]   # one picture: --quick is the same
    main(Path(args[0]) if args else Path("multibody-3d-pantograph.png"))
