"""A folder of reduced flexible-body models, keyed by what they depend on.

The key is the sha256 of a canonical JSON (sorted keys, ``repr`` floats) of the body's FE inputs
(geometry, material, mesh size, modes, interface positions — ``FlexibleBody.fe_inputs()``) plus the
versions of pantocat, Exudyn and NGSolve, the file format and a hash of the builder's source
(``reduced_body.py`` and the frame geometry ``config/frame.py``: a changed pipeline rebuilds). A file is one ``.npz`` of plain arrays
(no pickle), written to a temporary name and renamed, so a reader never sees half a file. A file
that cannot be read, lacks an array or carries another key is rebuilt, never trusted.

Folder: ``$PANTOCAT_CACHE`` if set, else ``~/.cache/pantocat/reduced/``.
"""
from __future__ import annotations

import hashlib
import json
import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np

FORMAT = 2   # 2: with the floating-frame terms


def cache_dir() -> Path:
    env = os.environ.get("PANTOCAT_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "pantocat" / "reduced"


def versions() -> dict[str, str]:
    import exudyn
    import ngsolve

    from .. import __version__

    here = Path(__file__).parent
    # the builder's source and the frame geometry's (config/frame.py): a changed pipeline rebuilds
    builder = hashlib.sha256(b"".join((p.read_bytes() for p in (here / "reduced_body.py",
                                                                 here.parent / "config" / "frame.py")))).hexdigest()
    return {"pantocat": __version__, "exudyn": exudyn.__version__, "ngsolve": ngsolve.__version__,
            "builder": builder}


def cache_key(inputs: dict) -> str:
    """sha256 (hex) of everything a reduced model depends on."""
    text = json.dumps({"inputs": inputs, "versions": versions(), "format": FORMAT}, sort_keys=True,
                      separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def path_of(key: str) -> Path:
    return cache_dir() / f"{key}.npz"


def load(key: str, required: tuple[str, ...]) -> dict[str, np.ndarray] | None:
    """The arrays stored under ``key``, or None when there is no usable file (missing, truncated,
    corrupt, another key inside, an array missing)."""
    path = path_of(key)
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {name: np.array(data[name]) for name in data.files}
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile):
        return None
    if str(arrays.get("key", "")) != key or any(name not in arrays for name in required):
        return None
    return arrays


def store(key: str, arrays: dict[str, np.ndarray]) -> Path:
    """Write atomically (temporary file in the same folder, then rename)."""
    path = path_of(key)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".part.npz", dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o644)   # mkstemp makes 0600 files
    try:
        with open(tmp, "wb") as f:
            np.savez(f, key=np.array(key), **arrays)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
