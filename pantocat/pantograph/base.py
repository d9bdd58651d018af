"""What every pantograph builder returns, whatever its fidelity (lumped or multibody); a builder
may return a subclass with typed extras of its kind (:class:`~pantocat.pantograph.multibody.MultibodyHandles`).

The contact element and post-processing only see :class:`PantographHandles`: each contact strip
is one Exudyn node coordinate (its vertical displacement) with a marker on it, so a strip can be
a lumped mass, a point on a multibody head or an interface body in a co-simulation alike.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import exudyn as exu


@dataclass
class StripHandles:
    """One contact strip in an Exudyn system."""

    name: str
    x_offset: float        # m along the track from the pantograph position
    node: int              # node whose coordinate ``coordinate`` is the strip's vertical displacement
    coordinate: int        # index of that coordinate in the node
    marker: int            # MarkerNodeCoordinate on it: the contact force acts here (LoadCoordinate)
    reference_y: float     # m, strip height when that coordinate is zero

    def height(self, mbs: exu.MainSystem) -> tuple[float, float]:
        """Current strip height (m) and vertical velocity (m/s)."""
        q = mbs.GetNodeOutput(self.node, exu.OutputVariableType.Coordinates)
        v = mbs.GetNodeOutput(self.node, exu.OutputVariableType.Coordinates_t)
        if isinstance(q, float):  # a node with a single coordinate returns a float
            return self.reference_y + q, v
        return self.reference_y + q[self.coordinate], v[self.coordinate]


@dataclass
class PantographHandles:
    """A pantograph built into a system: its strips, and hooks the solver calls."""

    name: str
    x0: float                         # m, position along the line at t = 0
    strips: list[StripHandles]
    mean_force: float                 # N, static uplift + aerodynamic force (force balance)
    nodes: list[int] = field(default_factory=list)
    # called once per time step, before it, with (mbs, t): controllers, base excitation
    pre_step: list[Callable[[exu.MainSystem, float], None]] = field(default_factory=list)
    # scalar signals to record per step: name -> f(mbs) (pressure, piston stroke, ...)
    signals: dict[str, Callable[[exu.MainSystem], float]] = field(default_factory=dict)
    # named points a study may measure (knee, upper arm): (body object, local position m)
    probes: dict[str, tuple[int, list[float]]] = field(default_factory=dict)
    # put controllers back into their state at build time (an FRF starts every frequency alike)
    reset: list[Callable[[exu.MainSystem], None]] = field(default_factory=list)
    # the head suspension of each strip where the model has them (pantograph/head_suspension.HeadItems)
    head_suspensions: list = field(default_factory=list)
