"""Force-displacement curve of one head suspension under slow loading and unloading.

A test rig in Exudyn: the support is fixed, the strip's stroke is imposed (a coordinate
constraint with a time-dependent offset) along 0 -> +A -> -A -> 0 at constant speed, and the
suspension built by :func:`pantocat.pantograph.head_suspension.add_head_suspension` (the same
items a pantograph uses) pushes back. Slopes are fitted per zone on the mean of the loading and
unloading branches; the hysteresis is the area of the loop. A second, sealed run (valve shut,
no friction, no damping) is compared with the polytropic closed form p = p0 (V0 / V)^n.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.head_suspension import MechanicalHead, PneumaticHead
from ..errors import PantocatError
from ..pantograph import kind_of
from ..pantograph.head_suspension import ATMOSPHERE, add_head_suspension, volumes

_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


def _path(amplitude: float, speed: float):
    """Triangle 0 -> +A -> -A -> 0 (m) at ``speed`` (m/s): returns (u(t), total time)."""
    t1 = amplitude / speed
    total = 4 * t1

    def u(t: float) -> float:
        if t <= t1:
            return speed * t
        if t <= 3 * t1:
            return amplitude - speed * (t - t1)
        return -amplitude + speed * (min(t, total) - 3 * t1)

    return u, total


def run_rig(model: MechanicalHead | PneumaticHead, static_force: float, amplitude: float,
            speed: float = 2e-3, time_step: float = 5e-3) -> dict[str, np.ndarray]:
    """Impose the stroke cycle on one suspension; return time, stroke u (m, from the zone centre
    for a pneumatic head, from the static position for a mechanical one), force (N, up on the
    strip) and, for a pneumatic head, both chamber pressures (Pa, absolute)."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    ground = mbs.AddNode(eii.NodePointGround(visualization=_HIDDEN))
    g = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    node = mbs.AddNode(eii.NodeGenericODE2(referenceCoordinates=[0.0], initialCoordinates=[0.0],
                                           initialCoordinates_t=[0.0], numberOfODE2Coordinates=1))
    mbs.AddObject(eii.ObjectMass1D(nodeNumber=node, mass=1.0, visualization={'show': False, 'graphicsData': []}))
    strip = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=0))

    def relative(mbs_):
        return (float(mbs_.GetNodeOutput(node, exu.OutputVariableType.Coordinates)),
                float(mbs_.GetNodeOutput(node, exu.OutputVariableType.Coordinates_t)))

    head = add_head_suspension(mbs, model, (g, strip), relative=relative, static_force=static_force, keep=keep)
    path, total = _path(amplitude, speed)

    def offset(mbs_, t, itemNumber, lOffset):
        return path(t)

    keep.append(offset)
    mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[g, strip], offsetUserFunction=offset,
                                                visualization=_HIDDEN))
    rows: list[tuple] = []

    def record(mbs_, t):
        p = head.pressures(mbs_) if head.pressures is not None else (np.nan, np.nan)
        rows.append((mbs_.systemData.GetTime(), head.stroke(mbs_), head.force(mbs_), p[0], p[1]))
        return True

    mbs.SetPreStepUserFunction(record)
    mbs.Assemble()
    ss = exu.SimulationSettings()
    ss.timeIntegration.endTime = total
    ss.timeIntegration.numberOfSteps = int(round(total / time_step))
    ss.timeIntegration.verboseMode = 0
    ss.timeIntegration.newton.relativeTolerance = 1e-9
    ss.timeIntegration.generalizedAlpha.spectralRadius = 0.8
    ss.solution.file.write = False
    ss.show.statistics = False
    ss.show.computationTime = False
    if not mbs.SolveDynamic(ss):
        raise PantocatError("the head-suspension test rig did not converge")
    record(mbs, total)
    a = np.array(rows)
    return {"time_s": a[:, 0], "stroke_m": a[:, 1], "force_N": a[:, 2], "p_cap_Pa": a[:, 3], "p_rod_Pa": a[:, 4],
            "u0_m": np.array([head.u0])}


def zones(model: MechanicalHead | PneumaticHead) -> dict[str, tuple[float, float]]:
    """Stroke intervals (m) of the curve's slopes, shrunk by 10 % of their width at each end."""
    raw = model.curve_zones()
    return {k: (a + 0.1 * (b - a), b - 0.1 * (b - a)) for k, (a, b) in raw.items() if b - a > 1e-6}


def analyse(model, curve: dict) -> dict:
    """Slopes (N/m, as stiffness: -dF/du) per zone from the mean of both branches; loop area (J)."""
    u, f = curve["stroke_m"], curve["force_N"]
    i_top, i_bottom = int(np.argmax(u)), int(np.argmin(u))
    # branch going up (u increasing): bottom -> end and start -> top; going down: top -> bottom
    up_u = np.r_[u[i_bottom:], u[:i_top + 1]]
    up_f = np.r_[f[i_bottom:], f[:i_top + 1]]
    order = np.argsort(up_u)
    up_u, up_f = up_u[order], up_f[order]
    dn_u, dn_f = u[i_top:i_bottom + 1][::-1], f[i_top:i_bottom + 1][::-1]
    slopes = {}
    for name, (a, b) in zones(model).items():
        grid = np.linspace(a, b, 50)
        mean = 0.5 * (np.interp(grid, up_u, up_f) + np.interp(grid, dn_u, dn_f))
        slopes[name] = float(-np.polyfit(grid, mean, 1)[0])
    area = float(abs(np.trapezoid(f, u)))
    return {"stiffness_N_per_m": slopes, "hysteresis_J": area}


def closed_form_check(model: PneumaticHead, static_force: float, amplitude: float) -> dict:
    """Sealed chambers, no friction or damping: simulated chamber forces (p - p_atm) A against
    the polytropic closed form with p0 = supply at the static stroke. Max relative error (%)."""
    sealed = replace(model, orifice=0.0, friction_force=0.0, damping=0.0)
    c = run_rig(sealed, static_force, amplitude)
    u0 = float(c["u0_m"][0])
    p0, n = model.supply_pressure + ATMOSPHERE, model.polytropic_index
    v10, v20 = volumes(model, u0)
    errors = []
    for p_sim, v_0, area, i in ((c["p_cap_Pa"], v10, model.piston_area, 0), (c["p_rod_Pa"], v20, model.annulus_area, 1)):
        v = np.array([volumes(model, x)[i] for x in c["stroke_m"]])
        f_cf = (p0 * (v_0 / v) ** n - ATMOSPHERE) * area
        f_sim = (p_sim - ATMOSPHERE) * area
        errors.append(float(np.max(np.abs(f_sim - f_cf) / np.abs(f_cf))) * 100)
    return {"max_error_cap_pct": errors[0], "max_error_rod_pct": errors[1], "amplitude_m": amplitude}


def head_of(model) -> tuple[MechanicalHead | PneumaticHead, float, str]:
    """The (first strip's) head suspension of a pantograph model and its static force (N)."""
    seats = kind_of(model).head_suspensions(model)
    if not seats:
        raise PantocatError(f"{model.file}: no head_suspension section (a {model.type} pantograph needs one for "
                            "head-curve)")
    return seats[0].suspension, seats[0].static_force, seats[0].strip


def head_curve(model) -> tuple[dict, dict]:
    """(curve arrays, report) for a pantograph model's head suspension. A pneumatic curve is
    centred on its working zone: loaded by p_s A_rod, whatever the pantograph's static load
    (which depends on the speed through the aerodynamic force)."""
    head, f0, strip = head_of(model)
    f0 = head.rig_force(f0)
    amplitude = head.travel + 0.005
    curve = run_rig(head, f0, amplitude)
    report = {"pantograph": model.name, "file": model.file, "strip": strip, "type": head.type,
              "static_force_N": f0, "amplitude_m": amplitude, **analyse(head, curve)}
    extra = _REPORT_EXTRAS.get(head.type)
    if extra is not None:
        report.update(extra(head, f0, curve))
    return curve, report


def _pneumatic_extras(head: PneumaticHead, f0: float, curve: dict) -> dict:
    """A pneumatic head's working zone, static stroke and the chambers against the polytropic closed form."""
    return {"working_zone_m": head.working_zone, "static_stroke_m": float(curve["u0_m"][0]),
            "polytropic_check": closed_form_check(head, f0, min(head.stroke, 0.5 * head.working_zone + 0.02))}


# what a head-suspension type adds to the curve's report (by its ``type``)
_REPORT_EXTRAS = {"pneumatic": _pneumatic_extras}


def head_curve_figure(curves: list[tuple[str, dict]]):
    """Whole curve (stops included) and a zoom on the working range, where the slopes differ."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11, 4.5))
    centre = []
    for label, c in curves:
        for a in (ax, zoom):
            a.plot(1e3 * c["stroke_m"], c["force_N"], lw=1.0, label=label)
        centre.append(float(np.interp(0.0, np.sort(c["stroke_m"]), c["force_N"][np.argsort(c["stroke_m"])])))
    f0 = float(np.median(centre))
    zoom.set_xlim(-36, 36)
    zoom.set_ylim(f0 - 60, f0 + 60)
    zoom.set_title("working range (loading and unloading: the loop is the hysteresis)", fontsize=9)
    ax.set_title("whole stroke, hard stops included", fontsize=9)
    for a in (ax, zoom):
        a.set_xlabel("stroke u of the strip relative to its support [mm]")
        a.grid(alpha=0.3)
    ax.set_ylabel("head suspension force on the strip (up +) [N]")
    zoom.legend(fontsize=8)
    fig.tight_layout()
    return fig


def head_curve_command(pantograph: str, out: str | Path) -> dict:
    from ..config.pantograph import load_pantograph
    from ..post.output import save_figure, write_csv, write_json

    model = load_pantograph(pantograph)
    curve, report = head_curve(model)
    out = Path(out)
    write_csv(out / "head_curve.csv", {k: v for k, v in curve.items() if k != "u0_m" and np.isfinite(v).all()})
    save_figure(head_curve_figure([(f"{model.name} ({report['type']})", curve)]), out / "head_curve.png")
    write_json(out / "head_curve.json", report)
    return report
