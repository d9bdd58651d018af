"""How the messages travel: UDP (``udp://HOST:PORT``, the protocol most rig controllers speak) or
shared memory (``shm://NAME``, a rig controller on the same machine: ``multiprocessing.shared_memory``).

The rig owns the address: it listens on the UDP port, or creates the shared block; the catenary
(``pantocat realtime --rig``) sends to it and the rig answers to whoever sent. Both ends use the
same calls: ``send(bytes)``, ``receive(timeout) -> bytes | None``, ``close()``. Either end may run
under Linux's FIFO real-time scheduler (``real_time_priority``).

The shared block holds two slots, rig -> catenary first, each a sequence counter (u64) and the
message: the writer makes the counter odd, writes the message, makes it even (a seqlock); the
reader takes a message whose even counter is new and unchanged across the copy.
"""
from __future__ import annotations

import os
import select
import socket
import struct
import time
from dataclasses import dataclass
from multiprocessing import resource_tracker, shared_memory

from ..errors import ConfigError, Problem
from .protocol import RIG, WIRE

_COUNTER = struct.Struct("<Q")
SLOT = _COUNTER.size + max(RIG.size, WIRE.size) + 4  # + the message length (u32)
_LENGTH = struct.Struct("<I")
_CREATED: set[str] = set()  # shared blocks this process created
POLL = 20e-6  # s between two looks at a shared slot: a sleep, not a spin, on a shared machine


@dataclass(frozen=True)
class Address:
    scheme: str   # udp | shm
    host: str
    port: int
    name: str

    def __str__(self) -> str:
        return f"udp://{self.host}:{self.port}" if self.scheme == "udp" else f"shm://{self.name}"


def parse_address(text: str, key: str) -> Address:
    """``udp://HOST:PORT`` or ``shm://NAME``; bad input names the option ``key``."""
    def bad(why: str) -> ConfigError:
        return ConfigError([Problem("command line", key, f"{text!r}: {why}; give udp://HOST:PORT or shm://NAME")])

    scheme, sep, rest = text.partition("://")
    if not sep or scheme not in ("udp", "shm") or not rest:
        raise bad("not a rig address")
    if scheme == "shm":
        if "/" in rest:
            raise bad("a shared-memory name has no '/'")
        return Address("shm", "", 0, rest)
    host, colon, port = rest.rpartition(":")
    if not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise bad("no port (1-65535) after the host")
    return Address("udp", host.strip("[]"), int(port), "")


class UdpEnd:
    """One end of the UDP link; ``listen``: the rig's end (bound to the address), else the catenary's
    (connected to it: an ICMP 'port unreachable' then surfaces as ConnectionRefusedError)."""

    def __init__(self, address: Address, listen: bool):
        try:
            info = socket.getaddrinfo(address.host, address.port, type=socket.SOCK_DGRAM)[0]
        except socket.gaierror as exc:
            raise OSError(f"cannot resolve host {address.host!r} ({exc.strerror})") from None
        self.sock = socket.socket(info[0], socket.SOCK_DGRAM)
        self.sock.setblocking(False)
        self.peer = None
        if listen:
            self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self.sock.bind(info[4])
        else:
            self.sock.connect(info[4])

    def send(self, data: bytes) -> None:
        if self.peer is None:
            self.sock.send(data)
        else:
            self.sock.sendto(data, self.peer)

    def receive(self, timeout: float) -> bytes | None:
        """One datagram, waiting up to ``timeout`` s (0: only what is there)."""
        try:
            data, peer = self.sock.recvfrom(4096)
        except BlockingIOError:
            if timeout <= 0 or not select.select([self.sock], [], [], timeout)[0]:
                return None
            data, peer = self.sock.recvfrom(4096)
        if self._listening():
            self.peer = peer  # the rig answers whoever sent
        return data

    def _listening(self) -> bool:
        try:
            self.sock.getpeername()
            return False
        except OSError:
            return True

    def close(self) -> None:
        self.sock.close()


class ShmEnd:
    """One end of the shared block; ``listen``: the rig's (creates it), else the catenary's (attaches)."""

    def __init__(self, address: Address, listen: bool):
        self.owner = listen
        if listen:
            self.block = shared_memory.SharedMemory(address.name, create=True, size=2 * SLOT)
            _CREATED.add(address.name)
            self.block.buf[:2 * SLOT] = bytes(2 * SLOT)
        else:
            try:
                self.block = shared_memory.SharedMemory(address.name)
            except FileNotFoundError:
                raise OSError(f"no shared block named {address.name!r} (is the rig controller running?)") from None
            # Python < 3.13 registers an attached block with its resource tracker, which unlinks it
            # when this process ends: the rig's block, still in use. The
            # tracker holds a name once: a block this process created stays registered for its owner
            if address.name not in _CREATED and os.name == "posix":  # registered as "/" + name there
                resource_tracker.unregister("/" + self.block.name, "shared_memory")
        rig_slot, wire_slot = 0, SLOT
        self.out, self.inp = (rig_slot, wire_slot) if listen else (wire_slot, rig_slot)
        self.seen = _COUNTER.unpack_from(self.block.buf, self.inp)[0]
        self.count = _COUNTER.unpack_from(self.block.buf, self.out)[0]

    def send(self, data: bytes) -> None:
        buf, o = self.block.buf, self.out
        self.count += 1
        _COUNTER.pack_into(buf, o, self.count)  # odd: being written
        _LENGTH.pack_into(buf, o + _COUNTER.size, len(data))
        start = o + _COUNTER.size + _LENGTH.size
        buf[start:start + len(data)] = data
        self.count += 1
        _COUNTER.pack_into(buf, o, self.count)

    def _take(self) -> bytes | None:
        buf, i = self.block.buf, self.inp
        c = _COUNTER.unpack_from(buf, i)[0]
        if c == self.seen or c % 2:
            return None
        n = _LENGTH.unpack_from(buf, i + _COUNTER.size)[0]
        start = i + _COUNTER.size + _LENGTH.size
        data = bytes(buf[start:start + min(n, SLOT)])
        if _COUNTER.unpack_from(buf, i)[0] != c:
            return None  # overwritten while copied: the next look takes the newer one
        self.seen = c
        return data

    def receive(self, timeout: float) -> bytes | None:
        end = time.perf_counter() + timeout
        while True:
            data = self._take()
            if data is not None or time.perf_counter() >= end:
                return data
            time.sleep(POLL)

    def close(self) -> None:
        self.block.close()
        if self.owner:
            self.block.unlink()


def real_time_priority(priority: int | None, key: str) -> None:
    """Run this process under the FIFO real-time scheduler at ``priority`` (1-99; None: leave it):
    what a loop on a rig's own machine wants, the kernel's scheduler no longer preempting it for
    ordinary processes. Needs root or CAP_SYS_NICE; refused with the option's name otherwise."""
    if priority is None:
        return
    if not 1 <= priority <= 99:
        raise ConfigError([Problem("command line", key, f"a FIFO priority is 1-99, got {priority}")])
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except (PermissionError, AttributeError, OSError) as exc:
        raise ConfigError([Problem("command line", key, f"cannot run under the FIFO scheduler here ({exc}); "
                                   "it needs root or CAP_SYS_NICE on Linux")]) from None


def open_end(address: Address, listen: bool) -> UdpEnd | ShmEnd:
    """The transport of ``address``; OSError (with the reason) if it cannot be opened."""
    return UdpEnd(address, listen) if address.scheme == "udp" else ShmEnd(address, listen)
