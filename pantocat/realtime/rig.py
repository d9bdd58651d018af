"""A simulated pantograph test rig (``pantocat rig-sim``): a lumped pantograph whose head is pushed
by an actuator that follows the catenary's commanded wire height after a pure delay, the contact
between the actuator's wire piece and each strip the simulation's penalty law, the measured force
with Gaussian noise. It answers each catenary message at once, in simulated time: the loop's
real-time side is the catenary's.

The chain (masses head first, spring-dampers, the static uplift at the lowest, the aerodynamic
force at the head: ``pantograph.lumped.chain_matrices``) is integrated by semi-implicit Euler in
``SUBSTEPS`` sub-steps per message (omega dt < 0.01 for the EN 50318 pantograph on a 50 kN/m
contact at 1 kHz); it starts in its static state under its mean force, pressed into the wire by
the static penetration of that force, as the fast solver's strips start.
"""
from __future__ import annotations

import bisect
import time

import numpy as np

from .. import laws
from ..config.pantograph import LumpedPantograph
from ..config.simulation import ContactLaw
from ..contact.moving_contact import static_penetration
from ..pantograph.lumped import chain_matrices, mean_contact_force, static_deflections
from .protocol import DISPLACEMENT, END, HELLO, HOLD, RigMessage, WireMessage, pack_rig, unpack_wire

SUBSTEPS = 10


def plain_chain(model) -> bool:
    """Whether ``LumpedRig`` runs this pantograph: a lumped chain without head suspension (any other
    kind runs in Exudyn, ``rig_exudyn.ExudynRig``)."""
    return isinstance(model, LumpedPantograph) and model.head_suspension is None


class Actuator:
    """The commanded wire height of one strip, realised ``delay`` s later (cubic Hermite between
    the commands, as the wire moved between them)."""

    def __init__(self, delay: float):
        self.delay = delay
        self.t: list[float] = []
        self.cmd: list[tuple[float, float]] = []

    def command(self, t: float, height: float, rate: float) -> None:
        self.t.append(t)
        self.cmd.append((height, rate))
        if len(self.t) > 4096:  # the delay reaches back a few commands only
            del self.t[:2048], self.cmd[:2048]

    def at(self, t: float) -> tuple[float, float]:
        """(height, rate) of the actuator's wire piece at t."""
        tau = t - self.delay
        i = bisect.bisect_right(self.t, tau)
        if i == 0:
            return self.cmd[0][0], 0.0
        if i == len(self.t):
            return self.cmd[-1]
        t0, t1 = self.t[i - 1], self.t[i]
        (y0, v0), (y1, v1) = self.cmd[i - 1], self.cmd[i]
        h = t1 - t0
        s = (tau - t0) / h
        s2, s3 = s * s, s * s * s
        y = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * v0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * h * v1
        v = (6 * s2 - 6 * s) * (y0 - y1) / h + (3 * s2 - 4 * s + 1) * v0 + (3 * s2 - 2 * s) * v1
        return y, v


class LumpedRig:
    """The pantograph on its actuators (module docstring)."""

    def __init__(self, model: LumpedPantograph, contact: ContactLaw, delay: float = 0.0, noise: float = 0.0,
                 seed: int = 0):
        self.model, self.contact, self.noise = model, contact, noise
        m, c, k = chain_matrices(model)
        self.m = [float(x) for x in np.diag(m)]
        self.c, self.k = c.tolist(), k.tolist()
        self.strips = len(model.strips)
        self.actuators = [Actuator(delay) for _ in range(self.strips)]
        self.rng = np.random.default_rng(seed)
        self.t, self.forces = 0.0, [0.0] * self.strips

    def start(self, hello: WireMessage) -> None:
        """The static state on the catenary's first message (its speed, the wire under each strip)."""
        model, speed = self.model, hello.speed
        mean = mean_contact_force(model, speed)
        self.load = [0.0] * len(self.m)
        self.load[0] += model.aerodynamic_force(speed)
        self.load[-1] += model.static_uplift
        self.u = [float(x) for x in static_deflections(model, mean, speed)]
        self.v = [0.0] * len(self.m)
        wire = float(np.mean(hello.height))
        self.head_reference = wire + static_penetration(self.contact, mean / self.strips) - self.u[0]
        self.t = hello.time
        for a, y, v in zip(self.actuators, hello.height, hello.velocity):
            a.command(hello.time, y, v)
        self.forces = [mean / self.strips] * self.strips

    def _contact(self, t: float) -> float:
        """Total force on the head at t; keeps each strip's."""
        y_head, v_head = self.head_reference + self.u[0], self.v[0]
        law, total = self.contact, 0.0
        for j, a in enumerate(self.actuators):
            y_w, v_w = a.at(t)
            f, _ = laws.penalty_contact(law.stiffness, law.exponent, law.damping, y_head - y_w, v_head - v_w)
            self.forces[j] = f
            total += f
        return total

    def advance(self, message: WireMessage) -> None:
        """The commands of this message, then the chain up to its time."""
        for a, y, v in zip(self.actuators, message.height, message.velocity):
            a.command(message.time, y, v)
        n = len(self.m)
        dt = (message.time - self.t) / SUBSTEPS
        for i in range(1, SUBSTEPS + 1):
            f = list(self.load)
            f[0] -= self._contact(self.t + (i - 1) * dt)
            for r in range(n):
                acc = f[r]
                for col in range(n):
                    acc -= self.c[r][col] * self.v[col] + self.k[r][col] * self.u[col]
                self.v[r] += dt * acc / self.m[r]
            for r in range(n):
                self.u[r] += dt * self.v[r]
        self.t = message.time
        self._contact(self.t)

    def measured(self, drive: int) -> tuple[list[float], list[float]]:
        """(values, rates) the rig sends: forces with noise, or the strip's height and rate."""
        if drive == DISPLACEMENT:
            y = self.head_reference + self.u[0]
            return [y] * self.strips, [self.v[0]] * self.strips
        noise = self.rng.normal(0.0, self.noise, self.strips) if self.noise > 0 else np.zeros(self.strips)
        return [f + float(e) for f, e in zip(self.forces, noise)], [0.0] * self.strips


class RigServer:
    """The rig's side of the protocol: each catenary message answered at once."""

    def __init__(self, rig: LumpedRig, drive: int):
        self.rig, self.drive, self.sequence, self.started = rig, drive, 0, False

    def answer(self, data: bytes) -> tuple[bytes | None, str]:
        """(the reply or None, '' or why the run is over); ProtocolError for an unreadable message."""
        m, rig = unpack_wire(data), self.rig
        if m.status in (END, HOLD) and self.started:
            return None, ("end of the run" if m.status == END else "hold: the catenary stopped safely") + \
                f" at t = {m.time:.3f} s"
        if m.status == HELLO:
            rig.start(m)
            self.started = True
        elif not self.started or m.time <= rig.t:
            return None, ""  # a repeated message, or one before the start
        else:
            rig.advance(m)
        values, rates = rig.measured(self.drive)
        reply = pack_rig(RigMessage(self.drive, self.sequence, m.step, m.time, time.perf_counter(), values, rates))
        self.sequence += 1
        return reply, ""
