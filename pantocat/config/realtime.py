"""The ``realtime:`` block of a simulation file: how ``pantocat realtime`` steps the fast catenary
against a pantograph test rig (docs/realtime.md). An offline ``pantocat run`` of the same file
ignores it, so the loop and the offline run of one file are the same model."""
from __future__ import annotations

from dataclasses import dataclass

from .fields import Reader

DRIVES = ("force", "displacement")


@dataclass(frozen=True)
class RealtimeSettings:
    rate: float = 1000.0            # Hz: one catenary step per period, time step 1 / rate
    drive: str = "force"            # what the rig measures: contact force per strip, or strip height
    wait: float | None = None       # s into a period to wait for the rig's message (None: half the period)
    bridge_steps: int = 5           # missing rig messages bridged by extrapolation before a safe stop
    compensation: float = 0.0       # s: the rig's known delay the wire motion is predicted over (0: off)
    connect_timeout: float = 5.0    # s: how long the rig may take to answer the first message

    @property
    def period(self) -> float:
        return 1.0 / self.rate

    @property
    def wait_time(self) -> float:
        return 0.5 * self.period if self.wait is None else self.wait


def read_realtime(r: Reader) -> RealtimeSettings | None:
    """The block, or None when the file has none (the defaults then apply in the loop)."""
    s = r.section("realtime", required=False)
    if s is None:
        return None
    settings = RealtimeSettings(
        rate=s.quantity("rate", "Hz", default=1000.0, positive=True),
        drive=s.choice("drive", DRIVES, default="force"),
        wait=s.quantity("wait", "s", default=None, positive=True),
        bridge_steps=s.integer("bridge_steps", default=5, minimum=0),
        compensation=s.quantity("compensation", "s", default=0.0, minimum=0.0, maximum=0.05),
        connect_timeout=s.quantity("connect_timeout", "s", default=5.0, positive=True))
    if settings.wait is not None and settings.rate == settings.rate and settings.wait >= settings.period:
        s.error("wait", f"{settings.wait * 1e3:g} ms is not shorter than the period "
                        f"({settings.period * 1e3:g} ms at {settings.rate:g} Hz)")
    s.finish()
    return settings
