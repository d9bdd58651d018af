"""The loop's numerics and its deadline machinery, without a clock or a second process: the rig's
static start, the actuator's delay, the loop in lockstep against the offline run of the same file
(a short stretch here; the whole EN 50318 run is in test_loop_figures.py), the dry run leaving the
catenary as it was, bridging and the safe stop."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pantocat.config.simulation import load_simulation
from pantocat.post.summary import summarize
from pantocat.realtime.commands import run_result
from pantocat.realtime.loop import estimate_step
from pantocat.realtime.model import LoopCatenary, loop_config
from pantocat.realtime.protocol import HELLO, HOLD, RUN, WireMessage, unpack_wire
from pantocat.realtime.rig import Actuator, LumpedRig
from pantocat.solver.registry import simulate

from .conftest import lockstep, loop_file


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    return load_simulation(loop_file(tmp_path_factory.mktemp("loop") / "sim.yaml"))


@pytest.fixture(scope="module")
def offline(short):
    return summarize(simulate(short))["pantographs"][0]["stats"]


def _stats(cat, loop):
    return summarize(run_result(cat, loop.out, np.zeros(1)))["pantographs"][0]["stats"]


def test_the_rig_starts_in_equilibrium_under_a_still_wire(short):
    p = short.pantographs[0].model
    rig = LumpedRig(p, short.contact)
    rig.start(WireMessage(HELLO, 0, 0.0, 0.0, 10.0, short.speed, [5.5], [0.0], [0.0]))
    for n in range(1, 200):
        rig.advance(WireMessage(RUN, n, n * 1e-3, 0.0, 10.0, short.speed, [5.5], [0.0], [0.0]))
    assert rig.measured(0)[0][0] == pytest.approx(p.static_uplift, abs=1e-6)


def test_the_actuator_realises_a_command_its_delay_later():
    a = Actuator(0.002)
    for n in range(10):
        a.command(n * 1e-3, 0.01 * n, 10.0)  # a ramp of 10 m/s
    assert a.at(0.007) == pytest.approx((0.05, 10.0))
    assert a.at(0.0065)[0] == pytest.approx(0.045)  # between commands: the ramp itself (Hermite)


@pytest.mark.parametrize("drive", ["force", pytest.param("displacement", marks=pytest.mark.extended)])
def test_the_loop_in_lockstep_reproduces_the_offline_run(short, offline, drive):
    from dataclasses import replace

    cfg = replace(short, realtime=replace(loop_config(short).realtime, drive=drive))
    cat, loop, _ = lockstep(cfg)
    assert loop.out.done == loop.out.steps and not loop.out.bridged.any()
    got = _stats(cat, loop)
    assert got["mean_N"] == pytest.approx(offline["mean_N"], rel=0.01)
    assert got["std_N"] == pytest.approx(offline["std_N"], rel=0.03)


def test_the_dry_run_before_the_loop_leaves_the_catenary_at_its_start(short):
    cat = LoopCatenary(short)
    before = cat.snapshot()
    estimate_step(cat, 50)
    assert all(np.array_equal(a, b, equal_nan=True) for a, b in zip(cat.snapshot(), before))  # NaN: no horns


def test_a_silent_rig_is_bridged_then_the_wire_is_held_still(short):
    cat, loop, end = lockstep(loop_config(short), silent_after=100)
    out, bridge = loop.out, cat.cfg.realtime.bridge_steps
    # slot 101 still had the answer to output 100; the bridged steps ran, the next did not
    assert out.done == 101 + bridge
    assert out.bridged[102:102 + bridge].all() and not out.bridged[1:102].any()
    assert "no message from the rig for" in out.stopped
    last = [unpack_wire(d) for d in end.sent[-3:]]
    assert all(m.status == HOLD and m.velocity == [0.0] for m in last)
    assert last[0].height[0] == pytest.approx(out.height[out.done, 0])


def test_an_answer_held_back_a_slot_is_bridged_then_counted_late_and_recorded(short):
    """Every 50th answer comes one slot late: its slot is bridged, the answer is late when it
    comes and still fills the record; nothing is lost."""
    from pantocat.realtime.loop import Loop, connect
    from pantocat.realtime.protocol import DRIVE_CODES
    from pantocat.realtime.rig import RigServer

    from .conftest import InProcessRig

    cfg = loop_config(short)
    cat = LoopCatenary(cfg)
    end = InProcessRig(RigServer(LumpedRig(cfg.pantographs[0].model, cfg.contact), DRIVE_CODES["force"]))
    held = []
    send = end.send

    def late_every_50th(data):
        ready = len(end.replies)
        send(data)
        if held:
            end.replies.append(held.pop())
        if unpack_wire(data).step % 50 == 0 < unpack_wire(data).step and len(end.replies) > ready:
            held.append(end.replies.pop())  # this answer waits for the next message

    end.send = late_every_50th
    loop = Loop(cat, end, "in-process", 500)
    loop.start(connect(end, "in-process", cat, 1.0))
    for n in range(1, 501):
        assert loop.slot(n, math.inf) == ""
    out = loop.out
    assert list(np.flatnonzero(out.bridged)) == list(range(51, 501, 50))
    assert out.late == 9 and out.lost() == 0
    assert not np.isnan(out.measured[:500]).any()
