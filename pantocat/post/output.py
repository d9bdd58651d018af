"""Writing results atomically: a reader never sees a half-written file. A write that finds its
file system full (ENOSPC, or a quota: EDQUOT) removes its temporary file and raises
:class:`~pantocat.errors.DiskFullError` naming the file (the CLI's exit code 3)."""
from __future__ import annotations

import errno
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..errors import DiskFullError
from ..machine import free_bytes

FULL = (errno.ENOSPC, errno.EDQUOT)


def _atomic(path: Path, write: Callable[[Path], None], size: float | None = None) -> Path:
    """``write`` fills a temporary ``.part`` file beside ``path``, which is then renamed to it.
    ``size``: bytes it will take, if known (named when the disk is full)."""
    path = Path(path)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
        os.close(fd)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600 files; results are for everyone to read
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException as exc:
        written = _size_of(tmp)
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        if isinstance(exc, OSError) and exc.errno in FULL:
            raise DiskFullError(str(path), size or written or None, free_bytes(path.parent)) from None
        raise
    return path


def _size_of(file: str | None) -> int:
    try:
        return os.path.getsize(file) if file else 0
    except OSError:
        return 0


def plain(obj: Any) -> Any:
    """numpy scalars/arrays → JSON types; NaN → None (JSON has no NaN)."""
    if isinstance(obj, dict):
        return {str(k): plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return plain(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if np.isfinite(v) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def write_json(path: str | Path, data: Any) -> Path:
    text = json.dumps(plain(data), indent=2)
    return _atomic(Path(path), lambda p: p.write_text(text + "\n", encoding="utf-8"), len(text) + 1)


def write_text(path: str | Path, text: str) -> Path:
    return _atomic(Path(path), lambda p: p.write_text(text, encoding="utf-8"), len(text.encode()))


def write_csv(path: str | Path, columns: dict[str, np.ndarray], precision: int = 6) -> Path:
    names = list(columns)
    data = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    return _atomic(Path(path), lambda p: np.savetxt(p, data, delimiter=",", header=",".join(names),
                                                    comments="", fmt=f"%.{precision}g"),
                   data.size * (precision + 7))  # a value, its sign, exponent and comma


def save_figure(fig, path: str | Path, dpi: int = 120) -> Path:
    import matplotlib.pyplot as plt

    try:
        return _atomic(Path(path), lambda p: fig.savefig(p, dpi=dpi, format=Path(path).suffix.lstrip(".") or "png"))
    finally:
        plt.close(fig)


def atomic_path(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Let ``write`` fill a temporary file, then move it to ``path``."""
    return _atomic(Path(path), write)
