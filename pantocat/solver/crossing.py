"""A crossed switch on a full catenary: the turnout wire crossing the main line's contact wire, a
pantograph on the main line at line speed lifting both at the crossing (the hard spot).

The main line is the monolithic 3D model of its catenary (``solver/monolithic.py``: wires on their
stagger, the static start with the pantograph pressing, the moving contact on the strips' width
and horns); the turnout wire is added to the same Exudyn system as at a switch
(``solver/switch.py::turnout_wire``: a pre-tensioned ANCF cable between two fixed anchors on its
chord, its weight carried by its own droppers, not modelled), its chord measured from the main
contact wire's static height and lateral position at the crossing. Each strip meets it as at a
switch (capsule and, on a lumped head, horn tubes: ``contact/switch.py``), beside its contact with
the main wire. The same run without the turnout wire is the reference of the hard spot.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import exudyn as exu
import numpy as np

from ..config.simulation import ContactLaw, OutputSettings, PantographPlacement, SimulationConfig, SolverSettings
from ..config.switch import SwitchStudy
from .monolithic import build_monolithic, run_system
from .result import RunResult
from .scaffold import RunScaffold
from .switch import SwitchSystem, strip_contacts, turnout_wire


def main_line_config(study: SwitchStudy) -> SimulationConfig:
    """The main line's run: its catenary in 3D, the study's pantograph from ``start`` to ``end``,
    the strips' law of the study on the main wire too (the same strip meets both wires)."""
    law = study.strip_contact
    return SimulationConfig(
        name=study.name, file=study.file, catenary=study.line.main_wire.model,
        pantographs=(PantographPlacement("pantograph", study.pantograph, study.start),),
        speed=study.speed, distance=study.end - study.start,
        contact=ContactLaw(stiffness=law.stiffness, exponent=law.exponent, damping=law.damping),
        solver=SolverSettings(time_step=study.time_step), output=OutputSettings(solution_file=False), dimensions=3)


@dataclass
class CrossingProbe:
    """The heights of the main contact wire (its nodes either side) and of the turnout wire at the
    crossing's x, each step."""

    x: float
    main_nodes: tuple[int, int]
    main_weight: float             # of the second node in the linear interpolation
    wire: object = None            # CableWire of the turnout, or None (the reference run)
    rows: dict = field(default_factory=lambda: {"t": [], "main_y": [], "turnout_y": []})

    def __call__(self, mbs, t: float) -> None:
        a, b = (np.asarray(mbs.GetNodeOutput(n, exu.OutputVariableType.Position)) for n in self.main_nodes)
        self.rows["t"].append(t)
        self.rows["main_y"].append(float(a[1] + self.main_weight * (b[1] - a[1])))
        if self.wire is not None:
            q = self.wire.state(mbs)[0]
            self.rows["turnout_y"].append(float(np.interp(self.x, q[:, 0], q[:, 1])))

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v, float) for k, v in self.rows.items()}


def _probe(m, x: float) -> CrossingProbe:
    cw = m.catenary.contact_wire
    i = int(np.clip(np.searchsorted(cw.node_x, x) - 1, 0, len(cw.nodes) - 2))
    return CrossingProbe(x, (cw.nodes[i], cw.nodes[i + 1]), float((x - cw.node_x[i]) / (cw.node_x[i + 1] - cw.node_x[i])))


def main_wire_at(m, x: float) -> tuple[float, float]:
    """(height, lateral position) of the main contact wire at x in the line's static state without
    the pantograph (its load at the start lifts the wire some metres around it)."""
    static = m.static
    return static.contact_wire_height(x), float(np.interp(x, static.geometry.node_x, static.wire_z("contact_wire")))


def _add_turnout(m, study: SwitchStudy, record) -> tuple[SwitchSystem, tuple[float, float]]:
    """The turnout wire and its contacts on every strip, placed and recorded each step."""
    line = study.line
    x_c = line.main_wire.crossing_at
    y_c, z_c = main_wire_at(m, x_c)
    wire = turnout_wire(m.mbs, study, (x_c - line.crossing, y_c, z_c))
    handles = m.pantographs[0]
    contacts, frames = strip_contacts(m.mbs, study, wire, handles, None, with_horns=True)  # a lumped head
    system = SwitchSystem(m.SC, m.mbs, wire, contacts, frames, y_c, pantograph=handles)
    m.mbs.Assemble()   # the wire's coordinates are read by its loads from the first residual on
    wire.bind(m.mbs)

    def hook(mbs, t):
        for c in contacts:
            c.place(mbs, t)
        record(system, t)
    handles.pre_step.append(hook)
    return system, (y_c, z_c)


def run(study: SwitchStudy, record=None) -> tuple[RunResult, dict]:
    """The pass on the main line, with the turnout wire (``record(system, t)`` each step, as a
    switch's) or without it (``record`` None: the reference). Returns the main line's result and
    the crossing's: the probe's series, the main wire's static height and lateral position there."""
    cfg = main_line_config(study)
    m = build_monolithic(cfg)
    probe = _probe(m, study.line.main_wire.crossing_at)
    where = main_wire_at(m, probe.x)
    if record is not None:
        system, where = _add_turnout(m, study, record)
        probe.wire = system.wire
    m.pantographs[0].pre_step.append(probe)
    result = run_system(cfg, RunScaffold(cfg), m, info={"dimensions": 3})
    return result, {"probe": probe.arrays(), "main_height_m": where[0], "main_lateral_m": where[1]}

