"""One study at a time in an output folder: a second ``pantocat sweep`` (or validate, optimise) on
the same folder is refused instead of running the same cases again beside the first.

The lock is ``flock`` on ``<folder>/.pantocat.lock``: the kernel releases it when its process ends,
``kill -9`` too, so a killed study never leaves a stale lock. The file holds the holder's pid and
host for the refusal's message; it is removed when the study ends (after checking, under the lock,
that the name still is the locked file: a process that opened the old file meanwhile retries).
"""
from __future__ import annotations

import fcntl
import os
import socket
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from ..errors import PantocatError

LOCK_NAME = ".pantocat.lock"


class FolderLockedError(PantocatError):
    """Another study writes into this folder (exit 2)."""


def _holder(path: Path) -> str:
    try:
        text = path.read_text().strip()
    except OSError:
        return ""
    return f" ({text})" if text else ""


def _acquire(path: Path) -> int:
    for _ in range(20):  # each retry: the holder removed the file between our open and our lock
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise FolderLockedError(f"{path.parent}: another pantocat study is writing into this folder{_holder(path)}; "
                                    "wait for it to finish, or give another --out") from None
        try:
            same = os.fstat(fd).st_ino == os.stat(path).st_ino
        except FileNotFoundError:
            same = False
        if same:
            return fd
        os.close(fd)
        time.sleep(0.01)
    raise FolderLockedError(f"{path}: could not take the study lock")


@contextmanager
def study_lock(folder: str | Path) -> Iterator[None]:
    """Hold the study lock of ``folder`` (made if needed) while the block runs."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / LOCK_NAME
    fd = _acquire(path)
    try:
        try:
            os.ftruncate(fd, 0)
            os.write(fd, f"pid {os.getpid()} on {socket.gethostname()}, since {time.strftime('%H:%M:%S')}".encode())
        except OSError:
            pass  # only the message's detail (a full disk)
        yield
    finally:
        path.unlink(missing_ok=True)
        os.close(fd)
