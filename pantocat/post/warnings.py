"""Doubtful results: what a finished run reports when its numbers should not be trusted as they are,
as ``warnings: [{code, message, where}]`` in ``summary.json`` and on screen; the run does not fail.

- ``step_reductions``: the solver took more steps than the time step gives: Newton failed and the
  step was cut (Exudyn's adaptive step), so the run was at the edge of convergence.
- ``deep_penetration``: the penalty contact's largest penetration (F / k)^(1/e) beyond
  :data:`PENETRATION_SHARE` of the head suspension's stroke: the contact is too soft for the strip.
- ``short_section``: an analysis section shorter than two spans: EN 50318 takes its statistics over
  (at least) two central spans, fewer span periods make σ and the extremes a sample of one.
- ``filter_above_sampling``: a filter cut-off above a tenth of the sampling rate of the recorded
  force: the low-pass filter barely filters what was sampled.
- ``coarse_mesh``: ANCF wires with elements longer than the accuracy study's :data:`ACCURATE_ELEMENT_M`
  (docs/performance.md: 1 m elements give σ +1.7 % against 0.5 m).
"""
from __future__ import annotations

import numpy as np

from ..solver.result import RunResult

PENETRATION_SHARE = 0.25
ACCURATE_ELEMENT_M = 0.5
STEP_MARGIN = 1.02  # steps beyond the planned number (times this) mean step reductions


def _warning(code: str, message: str, where: str) -> dict:
    return {"code": code, "message": message, "where": where}


def _steps(result: RunResult) -> list[dict]:
    cfg = result.config
    planned = round(cfg.duration / cfg.solver.time_step)
    if result.steps > STEP_MARGIN * planned + 1:
        return [_warning("step_reductions", f"{result.steps} steps for the {planned} of solver.time_step "
                                            f"{cfg.solver.time_step * 1e3:g} ms: Newton needed step reductions; try "
                                            "a smaller solver.time_step or more numerical damping", "solver.time_step")]
    return []


def _penetration(result: RunResult) -> list[dict]:
    cfg, out = result.config, []
    k, e = cfg.contact.stiffness, cfg.contact.exponent
    for p in cfg.pantographs:
        stroke = getattr(getattr(p.model, "head_suspension", None), "stroke", None)
        forces = [s.force for s in result.strips_of(p.name) if len(s.force)]
        if not stroke or not forces or not k > 0:
            continue
        depth = (max(float(np.max(f)) for f in forces) / k) ** (1.0 / e)
        if depth > PENETRATION_SHARE * stroke:
            out.append(_warning("deep_penetration", f"the contact penetrates up to {depth * 1e3:.1f} mm, more than "
                                                    f"{PENETRATION_SHARE:.0%} of the head suspension's {stroke * 1e3:g} mm "
                                                    "stroke: a stiffer contact.stiffness", f"pantograph '{p.name}'"))
    return out


def _section(result: RunResult) -> list[dict]:
    cfg = result.config
    lo, hi = cfg.section()
    spans = np.asarray(cfg.catenary.span_lengths, dtype=float)
    if len(spans) and hi - lo < 2 * float(np.mean(spans)) - 1e-9:
        return [_warning("short_section", f"the analysis section {lo:g}-{hi:g} m is shorter than two spans "
                                          f"({2 * float(np.mean(spans)):g} m): its statistics rest on few span "
                                          "periods", "analysis.section")]
    return []


def _filter(result: RunResult) -> list[dict]:
    cfg = result.config
    if len(result.time) < 2:
        return []
    rate = 1.0 / float(np.median(np.diff(result.time)))
    if cfg.analysis.filter_hz > 0.1 * rate:
        return [_warning("filter_above_sampling", f"the {cfg.analysis.filter_hz:g} Hz filter is above a tenth of the "
                                                  f"{rate:g} Hz sampling rate of the force", "analysis.filter")]
    return []


def _mesh(result: RunResult) -> list[dict]:
    cfg = result.config
    h = cfg.solver.element_length or cfg.catenary.element_length
    if cfg.solver.wire_model == "ancf" and h > ACCURATE_ELEMENT_M + 1e-12:
        return [_warning("coarse_mesh", f"{h:g} m ANCF elements are coarser than the accuracy study's "
                                        f"{ACCURATE_ELEMENT_M:g} m (1 m: sigma +1.7 %)", "solver.element_length")]
    return []


def run_warnings(result: RunResult) -> list[dict]:
    """Every doubt about a finished run's results, in a fixed order."""
    return [w for check in (_steps, _penetration, _section, _filter, _mesh) for w in check(result)]
