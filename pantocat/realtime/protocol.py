"""The rig protocol: one fixed-size little-endian ``struct`` per direction, versioned (docs/realtime.md
is its reference; a change of layout changes ``VERSION``).

catenary -> rig (``WIRE``, 236 bytes): what the actuator must do at the next step
    magic ``PCW1``, version u16, status u8, strips u8, step u32 (the sequence number), time f64
    (s, simulated: when the values hold), sent f64 (s, the sender's monotonic clock), train position
    f64 (m), speed f64 (m/s), then per strip (MAX_STRIPS slots) height f64 (m), velocity f64 (m/s,
    the total rate d/dt of the wire under the moving strip) and slope f64 (-).
rig -> catenary (``RIG``, 160 bytes): what the rig measured
    magic ``PCR1``, version u16, drive u8 (0 force, 1 displacement), strips u8, sequence u32 (the
    rig's own counter), answers u32 (the catenary step it answers), time f64 (s, simulated), sent f64
    (s, the rig's clock), then per strip value f64 (contact force N, or strip height m in the
    catenary's frame) and rate f64 (its time derivative; 0 if unknown).
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field

VERSION = 1
MAX_STRIPS = 8
WIRE_MAGIC, RIG_MAGIC = b"PCW1", b"PCR1"
# status of a catenary message: the first message (the rig answers with its start state), a normal
# step, a bridged step (no rig message arrived: the force was extrapolated), hold (safe stop: the
# wire held still), end (the run is over)
HELLO, RUN, BRIDGED, HOLD, END = range(5)
STATUS_NAMES = ("hello", "run", "bridged", "hold", "end")
FORCE, DISPLACEMENT = 0, 1
DRIVE_CODES = {"force": FORCE, "displacement": DISPLACEMENT}

WIRE = struct.Struct(f"<4sHBBIdddd{3 * MAX_STRIPS}d")
RIG = struct.Struct(f"<4sHBBIIdd{2 * MAX_STRIPS}d")
_HEADER = struct.Struct("<4sH")


class ProtocolError(Exception):
    """A message that is not of this protocol or not of its version."""


@dataclass
class WireMessage:
    status: int
    step: int
    time: float
    sent: float
    position: float
    speed: float
    height: list[float]
    velocity: list[float]
    slope: list[float]


@dataclass
class RigMessage:
    drive: int
    sequence: int
    answers: int
    time: float
    sent: float
    value: list[float]
    rate: list[float] = field(default_factory=list)


def _pad(values: list[float]) -> list[float]:
    return list(values) + [0.0] * (MAX_STRIPS - len(values))


def pack_wire(m: WireMessage) -> bytes:
    n = len(m.height)
    cols = [v for a, b, c in zip(_pad(m.height), _pad(m.velocity), _pad(m.slope)) for v in (a, b, c)]
    return WIRE.pack(WIRE_MAGIC, VERSION, m.status, n, m.step, m.time, m.sent, m.position, m.speed, *cols)


def pack_rig(m: RigMessage) -> bytes:
    n = len(m.value)
    rate = m.rate or [0.0] * n
    cols = [v for a, b in zip(_pad(m.value), _pad(rate)) for v in (a, b)]
    return RIG.pack(RIG_MAGIC, VERSION, m.drive, n, m.sequence, m.answers, m.time, m.sent, *cols)


def _check(data: bytes, magic: bytes, layout: struct.Struct, what: str) -> None:
    if len(data) < _HEADER.size:
        raise ProtocolError(f"a {len(data)}-byte datagram is no {what} message")
    got, version = _HEADER.unpack_from(data)
    if got != magic:
        raise ProtocolError(f"not a {what} message (magic {got!r}, expected {magic!r})")
    if version != VERSION:
        raise ProtocolError(f"{what} message of protocol version {version}; this pantocat speaks version "
                            f"{VERSION} (docs/realtime.md)")
    if len(data) != layout.size:
        raise ProtocolError(f"{what} message of {len(data)} bytes, version {VERSION} has {layout.size}")


def unpack_wire(data: bytes) -> WireMessage:
    _check(data, WIRE_MAGIC, WIRE, "catenary")
    _, _, status, n, step, t, sent, pos, speed, *cols = WIRE.unpack(data)
    return WireMessage(status, step, t, sent, pos, speed, list(cols[0:3 * n:3]), list(cols[1:3 * n:3]),
                       list(cols[2:3 * n:3]))


def unpack_rig(data: bytes) -> RigMessage:
    _check(data, RIG_MAGIC, RIG, "rig")
    _, _, drive, n, seq, answers, t, sent, *cols = RIG.unpack(data)
    return RigMessage(drive, seq, answers, t, sent, list(cols[0:2 * n:2]), list(cols[1:2 * n:2]))
