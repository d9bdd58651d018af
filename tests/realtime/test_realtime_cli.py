"""``pantocat realtime`` and ``pantocat rig-sim`` end to end: a second of loop at 1 kHz against the
simulated rig in its own process over UDP, one over shared memory (the rig in a thread), and the
bad input each refuses with exit 2 and a message: an address nobody answers at, a rate the
measured step cannot hold, a rig speaking another protocol version."""
from __future__ import annotations

import json
import os
import socket
import struct
import subprocess
import sys
import threading
import uuid

import pytest


from pantocat.cli import main
from pantocat.config.pantograph import load_pantograph
from pantocat.config.simulation import ContactLaw
from pantocat.realtime.serve import _serve
from pantocat.realtime.protocol import VERSION, RigMessage, pack_rig
from pantocat.realtime.rig import LumpedRig, RigServer
from pantocat.realtime.transport import open_end, parse_address

from tests.conftest import MODELS, ROOT
from .conftest import loop_file

PANTOGRAPH = MODELS / "pantographs" / "en50318-2mass.yaml"


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _check_record(folder, steps):
    """The loop's record is whole and consistent (its numbers depend on the machine's load: the
    figures are benchmarks/realtime_loop.py's; the numerics are test_loop.py's, in lockstep)."""
    rt = json.loads((folder / "realtime.json").read_text())
    assert rt["steps_done"] == steps and rt["stopped"] is None
    assert sum(rt["latency"]["histogram"]["counts"]) + rt["latency"]["histogram"]["above_ms"] == steps
    lat = rt["latency"]
    assert 0 < lat["median_ms"] <= lat["p99_ms"] <= lat["p99_9_ms"] <= lat["max_ms"]
    assert 0 <= rt["overruns"] <= steps and 0 <= rt["bridged_steps"] <= steps and rt["measured_rate_Hz"] > 0
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["pantographs"][0]["stats"]["mean_N"] > 0
    return rt


def test_a_second_of_loop_against_the_simulated_rig_over_udp(tmp_path):
    port = _free_port()
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    rig = subprocess.Popen([sys.executable, "-m", "pantocat", "rig-sim", str(PANTOGRAPH), "--connect",
                            f"udp://127.0.0.1:{port}", "--noise", "1", "--idle-timeout", "60"],
                           stderr=subprocess.PIPE, text=True, env=env)
    try:
        sim = loop_file(tmp_path / "sim.yaml", duration="1 s", section="[20 m, 90 m]",
                        realtime="connect_timeout: 60 s, bridge_steps: 1000")
        assert main(["realtime", str(sim), "--rig", f"udp://127.0.0.1:{port}", "--out", str(tmp_path / "out")]) == 0
        assert rig.wait(timeout=30) == 0
    finally:
        rig.kill()
    assert "end of the run at t = 1.000 s" in rig.stderr.read()
    rt = _check_record(tmp_path / "out", 1000)
    # loopback loses nothing: every answer was received (the last ones after the schedule, late, if
    # the rig fell behind), and any repeated answer to a first message sent again while it started
    assert rt["lost_messages"] == 0 and rt["received_messages"] >= 1001


@pytest.mark.extended
def test_a_second_of_loop_over_shared_memory(tmp_path):
    address = parse_address(f"shm://pantocat-test-{uuid.uuid4().hex[:8]}", "--connect")
    end = open_end(address, listen=True)
    server = RigServer(LumpedRig(load_pantograph(PANTOGRAPH), ContactLaw()), 0)
    served = []
    thread = threading.Thread(target=lambda: served.append(_serve(end, server, address, 30.0)))
    thread.start()
    try:
        sim = loop_file(tmp_path / "sim.yaml", duration="1 s", section="[20 m, 90 m]", realtime="bridge_steps: 1000")
        assert main(["realtime", str(sim), "--rig", str(address), "--out", str(tmp_path / "out")]) == 0
        thread.join(30)
    finally:
        end.close()
    assert served == [0]
    rt = _check_record(tmp_path / "out", 1000)
    # a slot holds the newest message: one overwritten before it was read is lost, and counted
    assert rt["received_messages"] + rt["lost_messages"] == server.sequence


def test_an_address_nobody_answers_at_is_refused(tmp_path, capsys):
    sim = loop_file(tmp_path / "sim.yaml", realtime="connect_timeout: 0.3 s")
    assert main(["realtime", str(sim), "--rig", f"udp://127.0.0.1:{_free_port()}"]) == 2
    err = capsys.readouterr().err
    assert "did not answer within 0.3 s" in err and "Traceback" not in err


def test_a_host_that_does_not_resolve_is_refused(tmp_path, capsys):
    sim = loop_file(tmp_path / "sim.yaml")
    assert main(["realtime", str(sim), "--rig", "udp://no-such-rig.invalid:4000"]) == 2
    assert "cannot resolve host 'no-such-rig.invalid'" in capsys.readouterr().err


def test_a_rate_the_step_cannot_hold_is_refused_before_the_loop(tmp_path, capsys):
    sim = loop_file(tmp_path / "sim.yaml", realtime="rate: 200 kHz")
    assert main(["realtime", str(sim), "--rig", f"udp://127.0.0.1:{_free_port()}"]) == 2
    err = capsys.readouterr().err
    assert "realtime.rate: 200000 Hz leaves 0.005 ms a step" in err and "can be held" in err


def test_a_rig_speaking_another_version_is_refused(tmp_path, capsys):
    rig = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rig.bind(("127.0.0.1", 0))
    rig.settimeout(30)

    def answer_in_version_2():
        data, peer = rig.recvfrom(4096)
        reply = bytearray(pack_rig(RigMessage(0, 0, 0, 0.0, 0.0, [120.0], [0.0])))
        struct.pack_into("<H", reply, 4, VERSION + 1)
        rig.sendto(bytes(reply), peer)

    thread = threading.Thread(target=answer_in_version_2)
    thread.start()
    sim = loop_file(tmp_path / "sim.yaml", realtime="connect_timeout: 30 s")
    try:
        assert main(["realtime", str(sim), "--rig", f"udp://127.0.0.1:{rig.getsockname()[1]}"]) == 2
    finally:
        thread.join(30)
        rig.close()
    assert f"rig message of protocol version {VERSION + 1}; this pantocat speaks version {VERSION}" in \
        capsys.readouterr().err


def test_the_simulated_rig_refuses_a_contact_wire_below_the_rail(capsys):
    assert main(["rig-sim", str(PANTOGRAPH), "--connect", "udp://127.0.0.1:4000", "--contact-wire-height", "-1"]) == 2
    assert "--contact-wire-height: must be > 0" in capsys.readouterr().err


def test_a_fifo_priority_out_of_range_is_refused(tmp_path, capsys):
    sim = loop_file(tmp_path / "sim.yaml")
    assert main(["realtime", str(sim), "--rig", "udp://127.0.0.1:4000", "--fifo-priority", "120"]) == 2
    assert "--fifo-priority: a FIFO priority is 1-99, got 120" in capsys.readouterr().err
