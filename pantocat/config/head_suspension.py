"""Head suspensions (one per contact strip): the ``head_suspension:`` section of a pantograph file.

``type: mechanical`` is a spring box: stiffness k0 in its working zone, stops beyond a free travel.
``type: pneumatic`` is a passive double-acting cylinder whose two chambers are fed by one air
source through an excess-flow valve, plus two compression springs without preload that engage
only outside the working zone L_pneum, and a hard stop at the end of the stroke. Equations in
:mod:`pantocat.pantograph.head_suspension`.
"""
from __future__ import annotations

from dataclasses import dataclass

from .fields import Reader

HEAD_TYPES = ("mechanical", "pneumatic")


@dataclass(frozen=True)
class MechanicalHead:
    """Spring box: working zone of stiffness k0 between two stops (strokes from the static position)."""

    stiffness: float        # N/m, working zone (k0)
    damping: float          # N s/m
    travel_up: float        # m, free stroke up from the static position to the upper stop
    travel_down: float      # m, free stroke down to the lower stop
    stop_stiffness: float   # N/m, added beyond either stop
    type: str = "mechanical"
    # N, the spring box's force at mid stroke beyond the strip's weight (None: the strip's static
    # contact share, so the strip sits at mid stroke at the static force); a study may vary it
    preload: float | None = None

    # what studies ask of a head suspension of any type (the pneumatic head answers the same)
    @property
    def travel(self) -> float:
        """m: the farther stop from the static position."""
        return max(self.travel_up, self.travel_down)

    @property
    def hard_stop(self) -> float | None:
        """m, |u| of a hard stop the strip must not reach (None: its stops are springs)."""
        return None

    def rig_force(self, static_force: float) -> float:
        """The static force (N) a test rig loads it with: the pantograph's."""
        return static_force

    def curve_zones(self) -> dict[str, tuple[float, float]]:
        """Stroke intervals (m) of its force-displacement curve's slopes, by name."""
        return {"lower_stop": (-self.travel_down - 0.005, -self.travel_down),
                "working_zone": (-self.travel_down, self.travel_up),
                "upper_stop": (self.travel_up, self.travel_up + 0.005)}

    def check(self, r: Reader, prefix: str = "") -> None:
        """Problems of a changed value, as the reader would name them (a spring box has none across fields)."""


@dataclass(frozen=True)
class PneumaticHead:
    """Double-acting cylinder + two unpreloaded springs + hard stop. u: strip displacement relative
    to its support (up +) from the centre of the working zone."""

    piston_area: float            # m^2, cap side: its pressure pushes the strip up
    rod_area: float               # m^2, rod section; the rod-side annulus is piston_area - rod_area
    dead_volume_cap: float        # m^3, cap chamber at u = 0
    dead_volume_rod: float        # m^3, rod chamber at u = 0
    polytropic_index: float       # 1 (isothermal) .. 1.4 (adiabatic)
    supply_pressure: float        # Pa, gauge, feeding both chambers
    orifice: float                # m^3/(s Pa), conductance of each chamber's feed at small flow
    valve_closing_pressure: float  # Pa: the excess-flow valve closes when the pressure drop exceeds this
    valve_leakage: float          # 1, conductance left when the valve is closed (fraction of orifice)
    stiffness: float              # N/m, each of the two springs
    working_zone: float           # m, L_pneum: free travel between the two springs (the "clearance")
    stroke: float                 # m, |u| at which the hard stop is met
    stop_stiffness: float         # N/m
    friction_force: float         # N, Coulomb friction of the piston seals
    friction_velocity: float      # m/s, regularisation of the Coulomb friction (tanh)
    damping: float                # N s/m, viscous (piston clearance)
    type: str = "pneumatic"

    @property
    def annulus_area(self) -> float:
        return self.piston_area - self.rod_area

    @property
    def supply_force(self) -> float:
        """Net pneumatic force (N, up) with both chambers at the supply pressure: p_s * A_rod."""
        return self.supply_pressure * self.rod_area

    @property
    def travel(self) -> float:
        return self.stroke

    @property
    def hard_stop(self) -> float | None:
        return self.stroke

    def rig_force(self, static_force: float) -> float:
        # centred on its working zone: loaded by p_s A_rod, whatever the pantograph's static load
        return self.supply_force

    def curve_zones(self) -> dict[str, tuple[float, float]]:
        half, s = 0.5 * self.working_zone, self.stroke
        return {"lower_stop": (-s - 0.005, -s), "lower_spring": (-s, -half), "working_zone": (-half, half),
                "upper_spring": (half, s), "upper_stop": (s, s + 0.005)}

    def check(self, r: Reader, prefix: str = "") -> None:
        problems_of_pneumatic(self, r, prefix)


def read_head_suspension(r: Reader) -> MechanicalHead | PneumaticHead:
    """Read one ``head_suspension`` mapping (``type`` defaults to mechanical)."""
    kind = r.choice("type", HEAD_TYPES, default="mechanical")
    if kind == "mechanical":
        h = MechanicalHead(
            stiffness=r.parameter("stiffness", "N/m", positive=True),
            damping=r.parameter("damping", "N*s/m", minimum=0.0),
            travel_up=r.parameter("travel_up", "m", positive=True),
            travel_down=r.parameter("travel_down", "m", positive=True),
            stop_stiffness=r.parameter("stop_stiffness", "N/m", positive=True))
        r.finish()
        return h
    h = PneumaticHead(
        piston_area=r.parameter("piston_area", "m**2", positive=True),
        rod_area=r.parameter("rod_area", "m**2", positive=True),
        dead_volume_cap=r.parameter("dead_volume_cap", "m**3", positive=True),
        dead_volume_rod=r.parameter("dead_volume_rod", "m**3", positive=True),
        polytropic_index=r.parameter("polytropic_index", "1", minimum=1.0, maximum=1.4),
        supply_pressure=r.parameter("supply_pressure", "Pa", positive=True),
        orifice=r.parameter("orifice", "m**3/(s*Pa)", minimum=0.0),
        valve_closing_pressure=r.parameter("valve_closing_pressure", "Pa", positive=True),
        valve_leakage=r.parameter("valve_leakage", "1", minimum=0.0, maximum=1.0),
        stiffness=r.parameter("stiffness", "N/m", minimum=0.0),
        working_zone=r.parameter("working_zone", "m", minimum=0.0),
        stroke=r.parameter("stroke", "m", positive=True),
        stop_stiffness=r.parameter("stop_stiffness", "N/m", positive=True),
        friction_force=r.parameter("friction_force", "N", default=0.0, minimum=0.0),
        friction_velocity=r.parameter("friction_velocity", "m/s", default=1e-3, positive=True),
        damping=r.parameter("damping", "N*s/m", default=0.0, minimum=0.0))
    r.finish()
    problems_of_pneumatic(h, r)
    return h


def problems_of_pneumatic(h: PneumaticHead, r: Reader, prefix: str = "") -> None:
    """Consistency checks that need several values (also run on parameters changed by a study)."""
    if h.rod_area == h.rod_area and h.piston_area == h.piston_area and not h.rod_area < h.piston_area:
        r.error(prefix + "rod_area", f"must be smaller than piston_area ({h.piston_area:g} m^2), "
                                     f"got {h.rod_area:g} m^2")
    if h.working_zone == h.working_zone and h.stroke == h.stroke and not h.working_zone / 2 < h.stroke:
        r.error(prefix + "working_zone", f"half the working zone ({h.working_zone / 2:g} m) must be inside the "
                                         f"stroke ({h.stroke:g} m)")
    for name, v0, a in (("dead_volume_rod", h.dead_volume_rod, h.annulus_area),
                        ("dead_volume_cap", h.dead_volume_cap, h.piston_area)):
        if v0 == v0 and a == a and h.stroke == h.stroke and not v0 > a * h.stroke:
            r.error(prefix + name, f"{v0:g} m^3 is emptied before the end of the stroke "
                                   f"({a:g} m^2 x {h.stroke:g} m = {a * h.stroke:g} m^3)")
