"""Whether Exudyn's binary solution file was written to the end.

Exudyn writes the solution file from C++ and does not report a failed write: on a full disk the
run goes on and the file simply stops growing (measured on a 1 MiB tmpfs: a 3 MB file cut at
exactly 1 048 576 bytes, the run reported success). So the file is checked before it is kept: its
rows are hopped through by their own sizes (each row starts with its count of values), and it is
whole when it ends with Exudyn's end mark after whole rows (a cut file has no end mark).

The layout (``exudyn.basicUtilities.LoadBinarySolutionFile``): ``EXUBIN``, 10 bytes of sizes (the
second the index size, the third the real size), strings (an index count and its bytes) for the
version, mode, solver and date, two index arrays, two indices, one string, the string
``EndOfHeader``; then per row an index (the count of reals after it: the time and the values) and
those reals; at the end the index -1 and a footer that ends with ``EXUEND``.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class SolutionFileState:
    rows: int            # whole rows
    last_time: float     # s, time of the last whole row (nan: none)
    whole: bool          # whole rows, then the end mark
    row_bytes: int       # bytes of one row (0: no row)
    header_bytes: int

    def bytes_for(self, end_time: float, write_period: float) -> int:
        """What the complete file takes: its header and a row per write period."""
        rows = int(end_time / write_period) + 2
        return self.header_bytes + rows * self.row_bytes + 256  # the footer


def _header_end(data: bytes) -> tuple[int, np.dtype, np.dtype]:
    if data[:6] != b"EXUBIN":
        raise ValueError("no binary header")
    index = np.dtype(np.int32 if data[7] == 4 else np.int64)
    real = np.dtype(np.float32 if data[8] == 4 else np.float64)
    pos = 16

    def skip(item_bytes: int) -> None:  # an index count, then that many items
        nonlocal pos
        n = int(np.frombuffer(data, index, 1, pos)[0])
        pos += index.itemsize + n * item_bytes

    for _ in range(4):            # version, mode, solver, date
        skip(1)
    for _ in range(2):            # system sizes, written sizes
        skip(index.itemsize)
    pos += 2 * index.itemsize     # total coordinates, number of steps
    skip(1)                       # solution information
    skip(1)                       # "EndOfHeader"
    return pos, index, real


def inspect(path: str | Path) -> SolutionFileState:
    """Rows, last time and wholeness of a binary solution file (reads the header and a few bytes
    per row)."""
    size = os.path.getsize(path)
    with open(path, "rb") as fh:
        head = fh.read(min(size, 1 << 16))
        try:
            pos, index, real = _header_end(head)
        except (ValueError, IndexError):
            return SolutionFileState(0, float("nan"), False, 0, 0)
        rows, last, row_bytes, start, ended = 0, float("nan"), 0, pos, False
        while pos + index.itemsize <= size:
            fh.seek(pos)
            n = int(np.frombuffer(fh.read(index.itemsize), index)[0])
            if n == -1:  # the end mark; a footer (finishing time, statistics) ends with EXUEND
                fh.seek(size - 6)
                ended = fh.read(6) == b"EXUEND"
                break
            end = pos + index.itemsize + n * real.itemsize
            if n <= 0 or end > size:
                break
            last = float(np.frombuffer(fh.read(real.itemsize), real)[0])
            rows, row_bytes, pos = rows + 1, end - pos, end
    return SolutionFileState(rows, last, ended, row_bytes, start)
