"""Equivalent 3-mass pantograph: fit the masses, stiffnesses and dampings of a lumped chain to the
magnitude of a measured or simulated dynamic stiffness, by a non-gradient search (differential
evolution in log-parameters, polished by Nelder-Mead)."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from scipy.optimize import differential_evolution, minimize

from ..config.pantograph import LumpedMass, LumpedPantograph, StripModel, load_pantograph
from .frf import FRFResult, frf_lumped
from ..post.output import write_text
from ..pantograph import mean_contact_force

MASS_NAMES = ("head", "frame", "base")
# search box (log10): masses 0.3-100 kg, stiffnesses 1-1e6 N/m, dampings 0.1-3000 N s/m
_BOUNDS = [(np.log10(0.3), 2.0)] * 3 + [(0.0, 6.0)] * 3 + [(-1.0, np.log10(3000.0))] * 3


@dataclass
class Identification:
    model: LumpedPantograph
    parameters: dict[str, dict[str, float]]   # per mass: mass kg, stiffness N/m, damping N s/m
    max_error_percent: float                  # max relative |K| error over the fitted band
    rms_error_percent: float
    max_phase_error_deg: float                # not fitted: reported so the user sees it
    source_file: str


def _chain(x: np.ndarray, static_uplift: float, aero_v2: float, aero_v1: float,
           strips: tuple[StripModel, ...], name: str = "equivalent 3-mass", file: str = "") -> LumpedPantograph:
    p = 10.0 ** np.asarray(x)
    masses = tuple(LumpedMass(n, float(p[i]), float(p[3 + i]), float(p[6 + i])) for i, n in enumerate(MASS_NAMES))
    return LumpedPantograph(name, file, masses, static_uplift, aero_v2, aero_v1, strips)


def _errors(x, target: FRFResult, ctx) -> np.ndarray:
    k = frf_lumped(_chain(x, *ctx), target.frequencies).dynamic_stiffness
    return np.abs(k) / np.abs(target.dynamic_stiffness) - 1.0


def identify_three_mass(target: FRFResult, source_model, *, seed: int = 1, maxiter: int = 300) -> Identification:
    """Fit a head / frame / base chain to ``|target.dynamic_stiffness|``. ``source_model`` gives
    the static uplift (at the nominal working height, speed 0), aerodynamic coefficients and strips."""
    uplift = float(mean_contact_force(source_model, 0.0))
    ctx = (uplift, source_model.aero_v2, source_model.aero_v1, tuple(source_model.strips))

    def cost(x):
        e = _errors(x, target, ctx)
        # log-magnitude least squares plus a push on the worst point: the acceptance is a max error
        le = np.log1p(np.clip(e, -0.999, None))
        return float(np.mean(le ** 2) + 0.5 * np.max(np.abs(le)) ** 2)

    de = differential_evolution(cost, _BOUNDS, seed=seed, maxiter=maxiter, tol=1e-10, polish=False)
    nm = minimize(cost, de.x, method="Nelder-Mead", options={"maxiter": 20000, "xatol": 1e-8, "fatol": 1e-12})
    x = nm.x if nm.fun < de.fun else de.x
    e = _errors(x, target, ctx)
    model = _chain(x, *ctx)
    dphase = np.angle(frf_lumped(model, target.frequencies).dynamic_stiffness / target.dynamic_stiffness, deg=True)
    params = {m.name: {"mass": m.mass, "stiffness": m.stiffness, "damping": m.damping} for m in model.masses}
    return Identification(model, params, float(np.max(np.abs(e)) * 100), float(np.sqrt(np.mean(e ** 2)) * 100),
                          float(np.max(np.abs(dphase))), str(target.file))


def write_lumped_yaml(ident: Identification, path: str | Path) -> Path:
    """Write the identified chain as a ``type: lumped`` model file (schema of benchmark-3mass.yaml)
    and check that it loads back."""
    src = f"identified from {Path(ident.source_file).name} FRF, fit error {ident.max_error_percent:.1f} %"

    def par(value: float, unit: str) -> dict:
        return {"value": f"{value:.6g} {unit}", "provenance": "assumed", "source": src}

    m = ident.model
    data = {
        "name": f"Equivalent 3-mass of {Path(ident.source_file).stem}",
        "type": "lumped",
        "masses": [{"name": x.name, "mass": par(x.mass, "kg"), "stiffness": par(x.stiffness, "N/m"),
                    "damping": par(x.damping, "N*s/m")} for x in m.masses],
        "static_uplift": par(m.static_uplift, "N"),
        "aerodynamic": {"v2_coefficient": par(m.aero_v2, "N*s**2/m**2")},
        "strips": [{"name": s.name, "x_offset": f"{s.x_offset:.6g} m"} for s in m.strips],
    }
    if m.aero_v1:
        data["aerodynamic"]["v1_coefficient"] = par(m.aero_v1, "N*s/m")
    header = (f"# Equivalent 3-mass pantograph: {src} (max relative |F/U| error over "
              f"the fitted band; rms {ident.rms_error_percent:.1f} %;\n# phase not fitted, "
              f"max phase difference {ident.max_phase_error_deg:.0f} deg).\n"
              "# Static uplift: the multibody static force at its nominal working height and the\n"
              "# set-point at rest; a lumped chain does not follow the speed-dependent set-point table.\n")
    target = write_text(path, header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    load_pantograph(target)  # refuse to leave a file the reader would not accept
    return target


# the chain and its search box, shared by the fit to several points (identify_points)
SEARCH_BOUNDS = _BOUNDS
chain_of = _chain
