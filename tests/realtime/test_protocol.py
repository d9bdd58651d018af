"""The rig protocol and its transports: each message survives its struct and each transport, a
message of another version or kind is refused with a reason, addresses are parsed or refused."""
import socket
import struct
import uuid

import pytest

from pantocat.errors import ConfigError
from pantocat.realtime.protocol import (HOLD, MAX_STRIPS, RIG, RUN, VERSION, WIRE, ProtocolError, RigMessage,
                                        WireMessage, pack_rig, pack_wire, unpack_rig, unpack_wire)
from pantocat.realtime.transport import open_end, parse_address

WIRE_MSG = WireMessage(RUN, 7, 0.007, 12.5, 10.58, 83.33, [5.5, 5.51], [0.01, -0.02], [0.001, 0.002])
RIG_MSG = RigMessage(1, 9, 7, 0.007, 13.0, [5.49, 5.5], [0.1, 0.2])


def test_both_messages_come_back_unchanged_from_their_structs():
    assert unpack_wire(pack_wire(WIRE_MSG)) == WIRE_MSG
    assert unpack_rig(pack_rig(RIG_MSG)) == RIG_MSG
    assert len(pack_wire(WIRE_MSG)) == WIRE.size and len(pack_rig(RIG_MSG)) == RIG.size


def test_the_layout_is_the_documented_one():
    """docs/realtime.md gives the byte offsets: the header and the first strip's slots here."""
    data = pack_wire(WIRE_MSG)
    assert data[:4] == b"PCW1" and struct.unpack_from("<HBBI", data, 4) == (VERSION, RUN, 2, 7)
    assert struct.unpack_from("<3d", data, 44) == (5.5, 0.01, 0.001)
    rig = pack_rig(RIG_MSG)
    assert rig[:4] == b"PCR1" and struct.unpack_from("<HBBII", rig, 4) == (VERSION, 1, 2, 9, 7)
    assert struct.unpack_from("<2d", rig, 32) == (5.49, 0.1)
    assert WIRE.size == 44 + 24 * MAX_STRIPS and RIG.size == 32 + 16 * MAX_STRIPS


def test_a_message_of_another_version_is_refused_naming_both_versions():
    data = bytearray(pack_rig(RIG_MSG))
    struct.pack_into("<H", data, 4, VERSION + 1)
    with pytest.raises(ProtocolError, match=f"version {VERSION + 1}.*speaks version {VERSION}"):
        unpack_rig(bytes(data))


def test_a_message_of_the_other_direction_or_cut_short_is_refused():
    with pytest.raises(ProtocolError, match="not a rig message"):
        unpack_rig(pack_wire(WIRE_MSG))
    with pytest.raises(ProtocolError, match="bytes"):
        unpack_wire(pack_wire(WIRE_MSG)[:-8])


@pytest.mark.parametrize("text", ["tcp://host:1", "udp://host", "udp://:5", "udp://h:0", "shm://", "shm://a/b", "x"])
def test_a_bad_rig_address_names_the_option(text):
    with pytest.raises(ConfigError, match="--rig"):
        parse_address(text, "--rig")


def test_udp_carries_a_message_both_ways_on_loopback():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = parse_address(f"udp://127.0.0.1:{port}", "--rig")
    rig, cat = open_end(address, listen=True), open_end(address, listen=False)
    try:
        cat.send(pack_wire(WIRE_MSG))
        assert unpack_wire(rig.receive(2.0)) == WIRE_MSG
        rig.send(pack_rig(RIG_MSG))  # to whoever sent
        assert unpack_rig(cat.receive(2.0)) == RIG_MSG
        assert cat.receive(0.0) is None
    finally:
        rig.close()
        cat.close()


def test_shared_memory_carries_the_newest_message_once():
    address = parse_address(f"shm://pantocat-test-{uuid.uuid4().hex[:8]}", "--rig")
    rig = open_end(address, listen=True)
    cat = open_end(address, listen=False)
    try:
        assert cat.receive(0.0) is None and rig.receive(0.0) is None
        cat.send(pack_wire(WIRE_MSG))
        assert unpack_wire(rig.receive(1.0)) == WIRE_MSG
        assert rig.receive(0.0) is None  # taken once
        rig.send(pack_rig(RIG_MSG))
        rig.send(pack_rig(RigMessage(1, 10, 8, 0.008, 14.0, [5.0, 5.0], [0.0, 0.0])))
        assert unpack_rig(cat.receive(1.0)).sequence == 10  # a slot holds the newest
        held = WireMessage(HOLD, 8, 0.008, 15.0, 10.6, 83.33, [5.5], [0.0], [0.0])
        cat.send(pack_wire(held))
        assert unpack_wire(rig.receive(1.0)) == held
    finally:
        cat.close()
        rig.close()


def test_attaching_to_a_shared_block_nobody_created_says_so():
    with pytest.raises(OSError, match="no shared block named"):
        open_end(parse_address(f"shm://pantocat-none-{uuid.uuid4().hex[:8]}", "--rig"), listen=False)
