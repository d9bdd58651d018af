"""A short EN 50318 loop file and an in-process rig for the loop's tests."""
from __future__ import annotations

from collections import deque

from pantocat.realtime.rig import RigServer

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
