"""What this machine has to spare — memory, disk — and the words a refusal uses for sizes and
durations. One home for the resource facts every cost guard (the run, the flexible bodies' meshes,
the studies) and the atomic writer check against."""
from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

MEMORY_SHARE = 0.8  # of the memory available now: what a guard lets one build or run take


def available_memory_MiB() -> float:
    """Memory available to a new process now (MemAvailable), else the machine's total."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) / 1024.0
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**20


def free_bytes(folder: str | Path) -> int:
    """Free bytes (for this user) on the file system that holds ``folder`` (or its nearest
    existing parent: a folder not made yet)."""
    p = Path(folder).absolute()
    while not p.exists() and p != p.parent:
        p = p.parent
    try:
        return shutil.disk_usage(p).free
    except OSError:
        return sys.maxsize  # unknown: nothing is refused for want of space


def size_text(mib: float) -> str:
    return f"{mib / 1024:.1f} GiB" if mib >= 1024 else f"{mib:.0f} MiB"


def duration_text(s: float) -> str:
    if s >= 2 * 86400:
        return f"{s / 86400:.0f} days"
    if s >= 3600:
        return f"{s / 3600:.1f} h"
    return f"{s / 60:.1f} min" if s >= 60 else f"{s:.1f} s"
