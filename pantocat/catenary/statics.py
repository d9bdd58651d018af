"""Static equilibrium of a catenary in Exudyn: form-finding corrections and elasticity, for the
planar line and the 3D one alike (the cable element of ``dimensions`` decides).

In 3D the form-finding is the planar one (the same first estimate and the same dropper corrections
until the CW sits at its design height at every dropper) plus the lateral equilibrium, in which the
registration arms carry the pull-off force of the zig-zag (closed form:
:func:`~pantocat.catenary.lateral.pull_off_closed_form`)."""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable

import exudyn as exu
import numpy as np

from ..config.catenary import CatenaryModel
from ..errors import SolverError
from ..exudyn_settings import quiet_settings
from .builder import build_catenary
from .cable3d import cable_element
from .dropper_lengths import refuse_non_positive
from .defects import defect_form, healthy
from .handles import CatenaryHandles, WireHandles
from .form_finding import FormFinding, initial_form, string_sag_under_point_loads
from .geometry import LineGeometry, line_geometry
from .lateral import inclined_form, pull_off_closed_form

HEIGHT_TOLERANCE = 1e-4  # m: form-finding stops when every dropper point is this close


def static_settings(load_steps: int = 1) -> exu.SimulationSettings:
    ss = quiet_settings()
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    ss.staticSolver.newton.relativeTolerance = 1e-7  # 1e-8 is below round-off with EA ~1e7 N
    ss.staticSolver.newton.absoluteTolerance = 1e-6
    ss.staticSolver.newton.maxIterations = 40
    ss.staticSolver.newton.adaptInitialResidual = False  # else a diverged step can pass as converged
    ss.staticSolver.numberOfLoadSteps = load_steps
    ss.solution.file.writeInitialValues = False
    return ss


def solve_static(mbs: exu.MainSystem, ss: exu.SimulationSettings, what: str) -> None:
    """Run Exudyn's static solver and check its convergence ourselves."""
    solver = exu.MainSolverStatic()
    try:
        ok = solver.SolveSystem(mbs, ss)
    except Exception as exc:  # Exudyn raises RuntimeError with its own text
        raise SolverError(f"static solve of {what} failed: {exc}. Try more load steps or check the model "
                          "(a wire without tension, a dropper longer than the encumbrance).") from None
    if not ok or solver.conv.stopNewton or not np.isfinite(solver.conv.residual):
        raise SolverError(f"static solve of {what} did not converge (residual {solver.conv.residual:.3g}). "
                          "Check tensions, encumbrance and dropper positions, or use a shorter element length.")


def hold_point_profile(geo: LineGeometry, w: float, tension: float) -> np.ndarray:
    """CW vertical offset at every node: parabolas between the design heights at hold points."""
    hx = np.concatenate([geo.support_x, geo.dropper_x])
    hy = np.concatenate([np.zeros(len(geo.support_x)), geo.design_height_at_droppers])
    order = np.argsort(hx)
    hx, hy = hx[order], hy[order]
    i = np.clip(np.searchsorted(hx, geo.node_x, side="right") - 1, 0, len(hx) - 2)
    s, l = geo.node_x - hx[i], hx[i + 1] - hx[i]
    return hy[i] + (hy[i + 1] - hy[i]) * s / l - w * s * (l - s) / (2 * tension)


def messenger_profile(model: CatenaryModel, geo: LineGeometry, form: FormFinding) -> np.ndarray:
    mw, d, g = model.messenger_wire, model.droppers, model.gravity
    loads = form.dropper_forces + (d.clamp_mass_messenger_wire + form.dropper_mass / 2) * g
    dy = np.zeros_like(geo.node_x)
    for j, (x0, span) in enumerate(zip(geo.support_x[:-1], model.span_lengths)):
        on = (geo.node_x >= x0) & (geo.node_x <= x0 + span)
        sel = geo.dropper_span == j
        dy[on] = -string_sag_under_point_loads(geo.node_x[on] - x0, span, mw.mass_per_length * g, mw.tension,
                                               geo.dropper_x[sel] - x0, loads[sel])
    return dy


@dataclass
class StaticSolution:
    """A catenary in static equilibrium, kept alive in its Exudyn system for further static work."""

    model: CatenaryModel
    geometry: LineGeometry
    form: FormFinding
    system: exu.SystemContainer
    mbs: exu.MainSystem
    handles: CatenaryHandles
    iterations: int
    cw_profile: np.ndarray          # reference shapes the wires were laid on: a dynamic model
    mw_profile: np.ndarray | None   # must be built on the same ones to reuse this state
    healthy_cw_dy: np.ndarray | None = None  # CW height per node of the line without its defects

    @property
    def dimensions(self) -> int:
        return self.handles.dimensions

    # -- state access ---------------------------------------------------------------------
    def _y_index(self, wire: WireHandles) -> np.ndarray:
        return np.array([self.mbs.GetNodeODE2Index(n) + wire.cable.Y for n in wire.nodes])

    def node_state(self) -> dict[int, np.ndarray]:
        """ODE2 coordinates per catenary node: the initial state for a dynamic model."""
        q = self.mbs.systemData.GetODE2Coordinates()
        out = {}
        for wire in (self.handles.contact_wire, self.handles.messenger_wire):
            if wire is None:
                continue
            for n in wire.nodes:
                i = self.mbs.GetNodeODE2Index(n)
                out[n] = np.array(q[i:i + wire.cable.per_node])
        return out

    def wire_dy(self, which: str = "contact_wire") -> np.ndarray:
        """Vertical displacement (m) of every node of a wire from its support level."""
        wire = getattr(self.handles, which)
        q = self.mbs.systemData.GetODE2Coordinates()
        return np.asarray(q)[self._y_index(wire)] + wire.reference_y - wire.height

    def wire_z(self, which: str = "contact_wire") -> np.ndarray:
        """Lateral position (m) of every node of a wire (zero on a wire without a lateral field)."""
        wire = getattr(self.handles, which)
        if wire.cable.lateral is None:
            return np.zeros(len(wire.nodes))
        q = np.asarray(self.mbs.systemData.GetODE2Coordinates())
        return q[[self.mbs.GetNodeODE2Index(n) + wire.cable.Z for n in wire.nodes]] + wire.reference_z

    def pull_off_forces(self, which: str = "registration_arms") -> np.ndarray:
        """Lateral force (N) each hold exerts on its wire (+: towards +z), per support (none in 2D)."""
        return np.array([-float(np.ravel(self.mbs.GetObjectOutput(h.spring, exu.OutputVariableType.Force))[0])
                         for h in getattr(self.handles, which)])

    def dropper_inclination_deg(self) -> np.ndarray:
        geo = self.geometry
        if not len(geo.dropper_x):
            return np.zeros(0)
        dz = self.wire_z("messenger_wire")[geo.dropper_nodes] - self.wire_z("contact_wire")[geo.dropper_nodes]
        dy = (self.wire_dy("messenger_wire") - self.wire_dy("contact_wire"))[geo.dropper_nodes] + self.model.encumbrance
        return np.degrees(np.arctan2(dz, dy))

    def cw_height_at_droppers(self) -> np.ndarray:
        return self.wire_dy("contact_wire")[self.geometry.dropper_nodes]

    def dropper_forces(self) -> np.ndarray:
        return np.array([np.linalg.norm(self.mbs.GetObjectOutput(d.connector, exu.OutputVariableType.Force))
                         for d in self.handles.droppers], dtype=float)

    def max_height_error(self) -> float:
        if not len(self.geometry.dropper_x):
            return 0.0
        return float(np.max(np.abs(self.cw_height_at_droppers() - self.geometry.design_height_at_droppers)))

    def contact_wire_tension(self, x: float) -> float:
        e, s = self.handles.contact_wire.element_at(x)
        return float(self.mbs.GetObjectOutputBody(e, exu.OutputVariableType.ForceLocal, localPosition=[s, 0, 0]))

    # -- loads ----------------------------------------------------------------------------
    def commit_state(self) -> None:
        """Make the current static state the start of the next solve."""
        sd = self.mbs.systemData
        sd.SetODE2Coordinates(sd.GetODE2Coordinates(), configuration=exu.ConfigurationType.Initial)

    def uplift_under_force(self, x: float, force: float) -> float:
        """Static uplift (m) of the contact wire at x under an upward force (N) applied there."""
        y0 = self.contact_wire_height(x)
        with self.point_loads([(x, force)], f"elasticity at x = {x:g} m"):
            return self.contact_wire_height(x) - y0

    @contextmanager
    def point_loads(self, loads: list[tuple[float, float]], what: str):
        """Statically apply upward point loads [(x m, F N)] on the CW; restores the state on exit."""
        h = self.handles
        if len(loads) > len(h.probe_loads):
            raise ValueError(f"{len(loads)} point loads, but the catenary was built with {len(h.probe_loads)} probes")
        q0 = self.mbs.systemData.GetODE2Coordinates()
        for (x, f), marker, load in zip(loads, h.probe_markers, h.probe_loads):
            e, s = h.contact_wire.element_at(x)
            self.mbs.SetMarkerParameter(marker, 'bodyNumber', e)
            self.mbs.SetMarkerParameter(marker, 'localPosition', [s, 0.0, 0.0])
            self.mbs.SetLoadParameter(load, 'loadVector', [0.0, float(f), 0.0])
        try:
            solve_static(self.mbs, static_settings(load_steps=2), what)
            yield self
        finally:
            for load in h.probe_loads:
                self.mbs.SetLoadParameter(load, 'loadVector', [0.0, 0.0, 0.0])
            self.mbs.systemData.SetODE2Coordinates(q0, configuration=exu.ConfigurationType.Current)

    def contact_wire_height(self, x: float) -> float:
        """Height (m) of the contact wire at x in the current static state."""
        element, s = self.handles.contact_wire.element_at(x)
        return float(self.mbs.GetObjectOutputBody(element, exu.OutputVariableType.Position, localPosition=[s, 0, 0],
                                                  configuration=exu.ConfigurationType.Current)[self.handles.contact_wire.cable.Y])


def design_start(model: CatenaryModel, element_length: float | None = None):
    """(mesh, first form, CW and MW profiles) the form-finding starts from: the string statics of
    the design, shared by the planar and the 3D line."""
    geo = line_geometry(model, element_length)
    form = initial_form(model, geo)
    if model.has_messenger:
        refuse_non_positive(model, geo.dropper_x, form.dropper_lengths, "hung from the design heights")
    cw = model.contact_wire
    cw_dy = hold_point_profile(geo, cw.mass_per_length * model.gravity, cw.tension)
    mw_dy = messenger_profile(model, geo, form) if model.has_messenger else None
    return geo, form, cw_dy, mw_dy


def find_static_equilibrium(model: CatenaryModel, element_length: float | None = None,
                            max_iterations: int = 12, tolerance: float = HEIGHT_TOLERANCE,
                            n_probes: int = 4, dimensions: int = 2) -> StaticSolution:
    """Form-finding: dropper lengths and support preloads that put the CW at its design heights
    (``dimensions: 3``: with the wires on their stagger, the droppers inclined where they are offset)."""
    geo, form, cw_dy, mw_dy = design_start(model, element_length)  # the mesh has the defects' nodes
    cable = cable_element(dimensions)
    if cable.lateral is not None:  # the planar design's dropper lengths, made inclined
        form = inclined_form(model, geo, form)

    design = healthy(model)  # the line is form-found as designed; its defects came later
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    handles = build_catenary(mbs, design, geo, form, cw_dy, mw_dy, n_probes=n_probes, cable=cable)
    mbs.Assemble()
    sol = StaticSolution(design, geo, form, SC, mbs, handles, 0, cw_dy, mw_dy)
    if cable.lateral is None:
        sol = form_find(sol, f"catenary '{model.name}'", max_iterations, tolerance)
    else:  # an inclined dropper changes the height by cos(angle) of its length
        sol = form_find(sol, f"3D catenary '{model.name}'", max_iterations, tolerance,
                        dropper_gain=lambda s: np.cos(np.radians(s.dropper_inclination_deg())))
    return with_defects(sol, model, n_probes) if model.defects else sol


def with_defects(design: StaticSolution, model: CatenaryModel, n_probes: int) -> StaticSolution:
    """The static state of the line with its defects: the form-found design's system built again
    with them (``catenary/defects.py``) and solved from the design's state."""
    form = defect_form(model, design.form)
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    handles = build_catenary(mbs, model, design.geometry, form, design.cw_profile, design.mw_profile,
                             n_probes=n_probes, cable=design.handles.contact_wire.cable)
    mbs.Assemble()
    q = design.mbs.systemData.GetODE2Coordinates()
    for configuration in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
        mbs.systemData.SetODE2Coordinates(q, configuration=configuration)
    sol = StaticSolution(model, design.geometry, form, SC, mbs, handles, design.iterations, design.cw_profile,
                         design.mw_profile, healthy_cw_dy=design.wire_dy("contact_wire"))
    what = f"catenary '{model.name}' with its defects"
    try:
        solve_static(mbs, static_settings(load_steps=1), what)
    except SolverError:  # a broken dropper drops the wire by centimetres: in steps
        mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Current)
        solve_static(mbs, static_settings(load_steps=5), what)
    sol.commit_state()
    if model.has_messenger:
        sol.form = form.with_changes(dropper_forces=sol.dropper_forces())
    return sol


def form_find(sol: StaticSolution, name: str, max_iterations: int = 12, tolerance: float = HEIGHT_TOLERANCE,
              dropper_gain: Callable[[StaticSolution], np.ndarray] | None = None) -> StaticSolution:
    """The first static solve of an assembled catenary, then dropper-length corrections until the
    CW is at its design height at every dropper. ``dropper_gain(sol)``: the height change per unit
    length change of each dropper (1 for vertical droppers, the default; cos of its inclination)."""
    model, geo, mbs, form = sol.model, sol.geometry, sol.mbs, sol.form
    try:  # the wires start on their expected shape: one load step usually does
        solve_static(mbs, static_settings(load_steps=1), name)
    except SolverError:
        mbs.systemData.SetODE2Coordinates(mbs.systemData.GetODE2Coordinates(exu.ConfigurationType.Initial),
                                          configuration=exu.ConfigurationType.Current)
        solve_static(mbs, static_settings(load_steps=3), name)
    sol.commit_state()

    for it in range(max_iterations + 1):
        e_drop = sol.cw_height_at_droppers() - geo.design_height_at_droppers
        sol.iterations = it
        if not model.has_messenger or np.max(np.abs(e_drop)) < tolerance:
            break
        if it == max_iterations:
            raise SolverError(f"form-finding of {name} did not reach the design height: "
                              f"{np.max(np.abs(e_drop)) * 1e3:.2f} mm off after {it} corrections. "
                              "Check that the pre-sag is compatible with the tensions and encumbrance.")
        # CW too high at a dropper → lengthen that dropper by the error. Support preloads are the
        # exact hold forces of the CW, so supports follow once the droppers are right.
        step = e_drop if dropper_gain is None else e_drop * dropper_gain(sol)
        form = form.with_changes(dropper_lengths=form.dropper_lengths + step)
        refuse_non_positive(model, geo.dropper_x, form.dropper_lengths, f"in form-finding (correction {it + 1})")
        for dh, length in zip(sol.handles.droppers, form.dropper_lengths):
            mbs.SetObjectParameter(dh.connector, 'referenceLength', float(length))
        solve_static(mbs, static_settings(load_steps=1), f"{name} (form-finding {it + 1})")
        sol.commit_state()
    sol.form = form.with_changes(dropper_forces=sol.dropper_forces()) if model.has_messenger else form
    return sol


def lateral_static_dict(sol: StaticSolution) -> dict:
    """The lateral part of ``static.json`` (empty for a planar line): wire positions at the supports
    against their stagger, the registration-arm pull-off forces against the closed form T·Δθ,
    messenger holds, droppers."""
    model, geo = sol.model, sol.geometry
    if sol.dimensions == 2:
        return {}
    xs, zs = np.asarray(model.support_x), np.asarray(model.lateral.contact_wire)
    T = model.contact_wire.tension
    closed = [pull_off_closed_form(T, zs[i - 1] if i else zs[i], zs[i], zs[i + 1] if i + 1 < len(zs) else zs[i],
                                   xs[i] - xs[i - 1] if i else 1.0, xs[i + 1] - xs[i] if i + 1 < len(zs) else 1.0)
              for i in range(len(zs))]
    z_cw = sol.wire_z("contact_wire")[geo.support_nodes]
    out = {
        "dimensions": 3,
        "cw_stagger_m": zs,
        "cw_lateral_at_supports_m": z_cw,
        "max_cw_lateral_error_mm": float(np.max(np.abs(z_cw - zs)) * 1e3),
        "registration_arm_pull_off_N": sol.pull_off_forces("registration_arms"),
        "registration_arm_pull_off_closed_form_N": closed,
        "pull_off_closed_form": "T (sin θ_left - sin θ_right), θ: plan-view angle of each span (≈ T·Δθ)",
    }
    if model.has_messenger:
        out.update({
            "mw_stagger_m": model.lateral.messenger_wire,
            "mw_lateral_at_supports_m": sol.wire_z("messenger_wire")[geo.support_nodes],
            "messenger_hold_lateral_force_N": sol.pull_off_forces("messenger_holds"),
            "dropper_inclination_deg": [list(sol.dropper_inclination_deg()[geo.dropper_span == j])
                                        for j in range(len(model.span_lengths))],
        })
    return out
