"""The simulated rig with any pantograph kind (the multibody linkage too) in its own Exudyn system:
the fast co-simulation's pantograph side (``solver.coupling.PantographSide``: the system window by
window, DOPRI5 for a chain, generalized-alpha for a linkage, at most a quarter of the period a step)
whose strips meet the rig's actuators (``rig.Actuator``: the command after the delay) through the
interface element the co-simulation uses for the wire, with the penalty law.

Same calls as ``rig.LumpedRig``: ``start(hello)``, ``advance(message)``, ``measured(drive)``, ``t``.
"""
from __future__ import annotations

import exudyn as exu
import numpy as np

from ..config.simulation import ContactLaw, SolverSettings
from ..contact.moving_contact import static_penetration
from ..errors import SolverError
from ..pantograph import build_pantograph, mean_contact_force, own_system_dimensions
from ..solver.coupling import PantographSide, PantographStrip
from .protocol import DISPLACEMENT, WireMessage
from .rig import Actuator

PERIOD = 1e-3  # s: the pantograph side's largest step is a quarter of it


class ExudynRig:
    """A pantograph of any kind on the rig's actuators (module docstring)."""

    def __init__(self, model, contact: ContactLaw, delay: float = 0.0, noise: float = 0.0, seed: int = 0,
                 contact_wire_height: float = 5.3):
        self.model, self.contact, self.noise, self.cw_height = model, contact, noise, contact_wire_height
        self.strips = len(model.strips)
        self.actuators = [Actuator(delay) for _ in range(self.strips)]
        self.rng = np.random.default_rng(seed)
        self.t, self.side = 0.0, None

    def start(self, hello: WireMessage) -> None:
        """The pantograph built in static equilibrium under its mean force, pressed into the wire."""
        if self.side is not None:
            self.side.finish()
        model, speed = self.model, hello.speed
        mean = mean_contact_force(model, speed) / self.strips
        head = float(np.mean(hello.height)) + static_penetration(self.contact, mean)
        self.sc = exu.SystemContainer()
        mb = self.sc.AddSystem()
        self.keep: list = []
        ph = build_pantograph(mb, model, name="rig", x0=hello.position, speed=speed, head_height=head, keep=self.keep,
                              rail_level=-self.cw_height, dimensions=own_system_dimensions(model))
        strips = [PantographStrip(mb, self.contact, ph, sh, hello.position + sh.x_offset, speed, "hermite")
                  for sh in ph.strips]
        mb.Assemble()
        settings = SolverSettings(mode="fast_cosim", time_step=PERIOD)
        # the interface elements hold the first message's wire before the MB solver starts (its
        # initial accelerations see the contact force against it), then restart at its time
        self.side = PantographSide(mb, [ph], strips, settings, 1e5,
                                   [(y, v, v) for y, v in zip(hello.height, hello.velocity)])
        for a, st, y, v in zip(self.actuators, strips, hello.height, hello.velocity):
            a.command(hello.time, y, v)
            st.interface.start(hello.time, y, v, v)
        self.t = hello.time
        self.side.record(hello.time)

    def advance(self, message: WireMessage) -> None:
        """The commands of this message, then the pantograph up to its time against the actuators."""
        for a, st, y, v in zip(self.actuators, self.side.strips, message.height, message.velocity):
            a.command(message.time, y, v)
            ya, va = a.at(message.time)
            st.interface.advance(message.time, ya, va, va)
        why = self.side.window(self.t, message.time, [st.force for st in self.side.strips])
        if why:
            raise SolverError(f"the rig's pantograph at t = {message.time:.4f} s: {why}")
        self.t = message.time

    @property
    def forces(self) -> list[float]:
        return [st.force for st in self.side.strips]

    def measured(self, drive: int) -> tuple[list[float], list[float]]:
        if drive == DISPLACEMENT:
            states = [st.strip_state(self.side.mb) for st in self.side.strips]
            return [y for y, _ in states], [v for _, v in states]
        noise = self.rng.normal(0.0, self.noise, self.strips) if self.noise > 0 else np.zeros(self.strips)
        return [f + float(e) for f, e in zip(self.forces, noise)], [0.0] * self.strips
