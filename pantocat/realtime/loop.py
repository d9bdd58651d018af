"""The real-time loop: the catenary stepped once per period on a fixed schedule (slot n starts at
T0 + (n - 1) / rate), exchanging with the rig each step (docs/realtime.md).

Slot n: take the rig's answer to output n-1 (its measurement at t_n-1), waiting for it up to
``wait`` into the slot; extrapolate the measurement to t_n (force: linear through the last two;
strip motion: the cubic Hermite through the last two states, ``coupling.extrapolate_motion``); step
the catenary t_n-1 -> t_n; send output n, the wire under each strip at t_n (with compensation: its
motion predicted ``compensation`` s further); then sleep to the next slot.

The prediction over the rig's delay d is the Taylor series y + y' d + y'' d^2 / 2 of the wire under
the strip, y'' the backward difference of the last two rates: on the EN 50318 run with a 2 ms
actuator delay (the rig answered in lockstep) it left 0.84 N RMS between the 20 Hz filtered force and the offline run's, against 3.41 N
uncompensated, 1.18 N linear (y + y' d) and 2.07 N for the cubic Hermite through the last two
states (its extrapolation overshoots at the elements' joints).

Nothing is skipped: a step that ends after its slot is counted as an overrun and the next starts
at once. A missing answer is bridged by the extrapolation, for ``bridge_steps`` steps in a row;
then the loop stops safely: the rig is told to hold the wire still (status hold, the last
heights, zero rates) and the reason is kept. An answer that comes after its slot is counted late
(its measurement still fills the record); a rig sequence number never seen is counted lost.
"""
from __future__ import annotations

import gc
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from ..errors import PantocatError
from ..solver.coupling import extrapolate_motion
from .model import LoopCatenary
from .protocol import (BRIDGED, DRIVE_CODES, END, HELLO, HOLD, MAX_STRIPS, RUN, ProtocolError, RigMessage,
                       WireMessage, pack_wire, unpack_rig)

DRY_STEPS = 300     # steps timed before the loop to estimate the step's cost
HOLD_FRACTION = 0.7  # the median step may take this share of the period, or the rate is refused
SPIN = 2e-4         # s before a slot spent polling the clock: a sleep overshoots by ~0.1 ms


class RigError(PantocatError):
    """The rig cannot be reached, or speaks another protocol (exit 2)."""


@dataclass
class Outcome:
    """What the loop recorded: per step n = 0..steps the rig's measurement, the kernel's contact force
    (a displacement-driven rig), the wire height under each strip, the uplift; per
    slot n = 1..steps its latency, compute and wait times (s), whether it was bridged or late."""

    steps: int
    strips: int
    supports: int
    measured: np.ndarray = field(init=False)
    force: np.ndarray = field(init=False)
    height: np.ndarray = field(init=False)
    uplift: np.ndarray = field(init=False)
    latency: np.ndarray = field(init=False)
    compute: np.ndarray = field(init=False)
    wait: np.ndarray = field(init=False)
    sent: np.ndarray = field(init=False)
    round_trip: np.ndarray = field(init=False)
    bridged: np.ndarray = field(init=False)
    overrun: np.ndarray = field(init=False)
    done: int = 0
    late: int = 0
    received: int = 0
    sequences: tuple[int, int] = (-1, -1)
    stopped: str = ""
    wall: float = 0.0

    def __post_init__(self):
        n = self.steps + 1
        self.measured, self.force, self.height = (np.full((n, self.strips), np.nan) for _ in range(3))
        self.uplift = np.zeros((n, self.supports))
        self.latency, self.compute, self.wait, self.sent = (np.zeros(n) for _ in range(4))
        self.round_trip = np.full(n, np.nan)  # output n sent -> the rig's answer to it received (s)
        self.bridged, self.overrun = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)

    def lost(self) -> int:
        first, last = self.sequences
        return 0 if first < 0 else (last - first + 1) - self.received


def estimate_step(cat: LoopCatenary, count: int = DRY_STEPS) -> np.ndarray:
    """Seconds per step (the step, the wire's evaluation, the message packed) of ``count`` dry steps
    under the start values; the catenary is put back to its start afterwards."""
    saved = cat.snapshot()
    rates = [0.0] * len(cat.x0)
    cost = np.empty(count)
    for n in range(1, count + 1):
        t0 = time.perf_counter()
        cat.step(n, cat.start_values, rates)
        _message(cat, RUN, n, cat.wire(n * cat.h))
        cost[n - 1] = time.perf_counter() - t0
    cat.restore(saved)
    return cost


def _message(cat: LoopCatenary, status: int, n: int, wire: list[tuple[float, float, float]]) -> bytes:
    t = n * cat.h
    return pack_wire(WireMessage(status, n, t, time.perf_counter(), cat.x0[0] + cat.speed * t, cat.speed,
                                 [w[0] for w in wire], [w[1] for w in wire], [w[2] for w in wire]))


def connect(end, address: str, cat: LoopCatenary, timeout: float) -> RigMessage:
    """The first exchange: the start state out, the rig's answer (its start measurement) back."""
    if len(cat.x0) > MAX_STRIPS:
        raise RigError(f"{len(cat.x0)} strips; the rig protocol carries {MAX_STRIPS} at most")
    hello = _message(cat, HELLO, 0, cat.wire(0.0))
    deadline, why = time.perf_counter() + timeout, "no answer"
    while time.perf_counter() < deadline:
        try:
            end.send(hello)
            data = end.receive(0.05)
        except OSError as exc:  # nobody listening there yet (ICMP port unreachable), no route
            why = exc.strerror or str(exc)
            time.sleep(0.05)
            continue
        if data is not None:
            return _check_answer(data, cat, address)
    raise RigError(f"the rig at {address} did not answer within {timeout:g} s ({why}); is the rig controller "
                   f"running and listening there? (realtime.connect_timeout sets the wait)")


def _check_answer(data: bytes, cat: LoopCatenary, address: str) -> RigMessage:
    try:
        m = unpack_rig(data)
    except ProtocolError as exc:
        raise RigError(f"the rig at {address} sent a message pantocat cannot read: {exc}") from None
    if m.drive != DRIVE_CODES[cat.drive]:
        raise RigError(f"the rig at {address} measures {'force' if m.drive == 0 else 'displacement'}, the "
                       f"simulation's realtime.drive is {cat.drive}")
    if len(m.value) != len(cat.x0):
        raise RigError(f"the rig at {address} has {len(m.value)} strips, the simulation {len(cat.x0)}")
    return m


class Loop:
    """The loop of one run (module docstring)."""

    def __init__(self, cat: LoopCatenary, end, address: str, steps: int):
        self.cat, self.end, self.address = cat, end, address
        rt = cat.cfg.realtime
        self.h, self.wait, self.bridge, self.ahead = cat.h, rt.wait_time, rt.bridge_steps, rt.compensation
        self.out = Outcome(steps, len(cat.x0), len(cat.model.uplift_dofs))
        self.inputs = [deque(maxlen=2) for _ in cat.x0]   # per strip (t, value, rate) measured
        self.motion = [deque(maxlen=2) for _ in cat.x0]   # per strip (t, dy/dt) of the wire
        self.last_answer, self.misses, self.wire_now = -1, 0, cat.wire(0.0)

    def start(self, first: RigMessage) -> None:
        self._take(first, 1)
        self.out.height[0] = [w[0] for w in self.wire_now]
        self.out.force[0] = self.cat.contact_forces()
        self.out.uplift[0] = self.cat.uplift()

    def _take(self, m: RigMessage, n: int) -> bool:
        """Keep a rig message in slot n; True if it is the answer the slot waits for (or a newer one)."""
        out = self.out
        out.received += 1
        first = m.sequence if out.sequences[0] < 0 else min(out.sequences[0], m.sequence)
        out.sequences = (first, max(out.sequences[1], m.sequence))
        if 0 <= m.answers <= out.steps and np.isnan(out.measured[m.answers, 0]):
            out.measured[m.answers] = m.value  # a late measurement still fills the record
            if out.sent[m.answers] > 0:
                out.round_trip[m.answers] = time.perf_counter() - out.sent[m.answers]
        late = m.answers < n - 1  # its slot has passed
        out.late += late
        if m.answers <= self.last_answer:
            return False
        self.last_answer = m.answers
        for hist, v, r in zip(self.inputs, m.value, m.rate):
            hist.append((m.time, v, r))
        return not late

    def _await(self, n: int, until: float) -> bool:
        """The rig's answer to output n-1, waiting up to ``until``; later answers are counted late."""
        got = self.last_answer >= n - 1  # slot 1: the first exchange's answer is in hand
        while True:
            try:
                data = self.end.receive(0.0 if got else max(0.0, until - time.perf_counter()))
            except OSError:  # the rig's port closed (ICMP port unreachable): as silence, bridged
                return got
            if data is None:
                return got
            try:
                m = unpack_rig(data)
            except ProtocolError as exc:
                raise RigError(f"the rig at {self.address} sent a message pantocat cannot read: {exc}") from None
            got = self._take(m, n) or got

    def _input(self, t: float) -> tuple[list[float], list[float]]:
        """The measurement extrapolated to t (module docstring)."""
        values, rates = [], []
        for hist in self.inputs:
            if self.cat.drive == "displacement":
                y, v = extrapolate_motion(list(hist), t)
            elif len(hist) == 2:
                (ta, fa, _), (tb, fb, _) = hist
                y, v = fb + (fb - fa) / (tb - ta) * (t - tb), 0.0
            else:
                y, v = hist[-1][1], 0.0
            values.append(y)
            rates.append(v)
        return values, rates

    def _output(self, n: int) -> list[tuple[float, float, float]]:
        """The wire under each strip at t_n, predicted ``compensation`` s ahead when asked."""
        t, wire = n * self.h, self.cat.wire(n * self.h)
        self.wire_now = wire
        if self.ahead <= 0.0:
            return wire
        out, d = [], self.ahead
        for hist, (y, v, slope) in zip(self.motion, wire):
            hist.append((t, v))
            a = (v - hist[0][1]) / (t - hist[0][0]) if len(hist) == 2 else 0.0
            out.append((y + v * d + 0.5 * a * d * d, v + a * d, slope))
        return out

    def slot(self, n: int, slot: float) -> str:
        """One slot; '' or why the loop must stop."""
        out = self.out
        got = self._await(n, slot + self.wait)
        t_in = time.perf_counter()
        self.misses = 0 if got else self.misses + 1
        if self.misses > self.bridge:
            return (f"no message from the rig for {self.misses} steps (bridged {self.bridge}, "
                    "realtime.bridge_steps)")
        values, rates = self._input(n * self.h)
        why = self.cat.step(n, values, rates)
        if why:
            return f"the catenary step failed: {why}"
        wire = self._output(n)
        t_c = time.perf_counter()
        try:
            self.end.send(_message(self.cat, RUN if got else BRIDGED, n, wire))
        except OSError:
            pass  # the rig's port closed: its silence ends the loop safely
        t_out = out.sent[n] = time.perf_counter()
        out.latency[n], out.compute[n], out.wait[n] = t_out - t_in, t_c - t_in, t_in - slot
        out.bridged[n], out.overrun[n] = not got, t_out > slot + self.h
        out.height[n] = [w[0] for w in self.wire_now]
        out.uplift[n] = self.cat.uplift()
        if self.cat.drive == "displacement":
            out.force[n] = self.cat.contact_forces()
        out.done = n
        return ""

    def run(self) -> Outcome:
        """Every slot on the schedule, then the end (or hold) sent; the garbage collector is off
        meanwhile (a collection is a pause of milliseconds)."""
        out, h = self.out, self.h
        gc.disable()
        t0 = time.perf_counter() + h
        try:
            _sleep_until(t0)
            for n in range(1, out.steps + 1):
                why = self.slot(n, t0 + (n - 1) * h)
                if why:
                    out.stopped = why
                    break
                _sleep_until(t0 + n * h)
        except (RigError, KeyboardInterrupt) as exc:
            out.stopped = str(exc) or "interrupted"
            self.finish(HOLD)
            raise
        finally:
            gc.enable()
            out.wall = time.perf_counter() - t0
        self._drain()
        self.finish(HOLD if out.stopped else END)
        return out

    def _drain(self, quiet: float = 1.0) -> None:
        """The rig's answers still on their way when the schedule ended (a rig behind the loop):
        counted (late) and recorded until the answer to the last output is in, or ``quiet`` s of
        silence (a rig process starved of the CPU by a loaded machine can be silent for 0.2 s)."""
        while self.last_answer < self.out.done:
            try:
                data = self.end.receive(quiet)
                if data is None:
                    return
                self._take(unpack_rig(data), self.out.done + 1)
            except (OSError, ProtocolError):
                return

    def finish(self, status: int) -> None:
        """Hold (the last heights, zero rates) or end, sent a few times: a datagram may be lost."""
        wire = [(y, 0.0, s) for y, _, s in self.wire_now] if status == HOLD else self.wire_now
        for _ in range(3):
            try:
                self.end.send(_message(self.cat, status, self.out.done, wire))
            except OSError:
                break


def _sleep_until(t: float) -> None:
    while True:
        left = t - time.perf_counter()
        if left <= 0:
            return
        if left > SPIN:
            time.sleep(left - SPIN)
