"""A short EN 50318 loop file and an in-process rig for the loop's tests."""
from __future__ import annotations

import math
from collections import deque

from pantocat.realtime.loop import Loop, connect
from pantocat.realtime.model import LoopCatenary
from pantocat.realtime.protocol import DRIVE_CODES, HOLD
from pantocat.realtime.rig import LumpedRig, RigServer

from tests.conftest import MODELS


def loop_file(path, *, duration="1.2 s", realtime="", section="[20 m, 100 m]", files="statistics"):
    """The EN 50318 line at 300 km/h with the fast solver over a short stretch, a ``realtime:`` block."""
    path.write_text(f"""name: loop test
catenary: {MODELS / 'catenaries' / 'en50318-2002.yaml'}
pantographs:
  - {{name: pantograph, model: {MODELS / 'pantographs' / 'en50318-2mass.yaml'}, start: 10 m}}
speed: 300 km/h
duration: {duration}
solver: {{mode: fast, time_step: 1 ms}}
analysis: {{section: {section}}}
outputs: {{files: {files}}}
realtime: {{{realtime}}}
""", encoding="utf-8")
    return path


class InProcessRig:
    """A transport whose far end is a rig answering at once (the loop in lockstep, no clock)."""

    def __init__(self, server: RigServer):
        self.server, self.replies, self.sent = server, deque(), []

    def send(self, data: bytes) -> None:
        self.sent.append(data)
        reply, _ = self.server.answer(data)
        if reply is not None:
            self.replies.append(reply)

    def receive(self, timeout: float) -> bytes | None:
        return self.replies.popleft() if self.replies else None

    def close(self) -> None:
        pass


def lockstep(cfg, delay=0.0, silent_after=None, rig=None):
    """The loop of ``cfg`` slot by slot against an in-process rig (no deadline can pass); ``rig``:
    the pantograph on the actuators (default: ``LumpedRig`` of the file's pantograph)."""
    cat = LoopCatenary(cfg)
    rig = rig or LumpedRig(cfg.pantographs[0].model, cfg.contact, delay)
    rig = RigServer(rig, DRIVE_CODES[cat.cfg.realtime.drive])
    end = InProcessRig(rig)
    steps = int(round(cfg.duration / cat.h))
    loop = Loop(cat, end, "in-process", steps)
    loop.start(connect(end, "in-process", cat, 1.0))
    for n in range(1, steps + 1):
        if silent_after is not None and n > silent_after:
            end.server = None
            end.send = end.sent.append  # the rig has gone: nothing answers
        why = loop.slot(n, math.inf)
        if why:
            loop.out.stopped = why
            loop.finish(HOLD)
            break
    return cat, loop, end
