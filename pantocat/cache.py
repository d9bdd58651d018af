"""Where pantocat keeps what it computed once and reuses (static states, parsed quantities):
``$PANTOCAT_CACHE`` (default ``~/.cache/pantocat``); ``PANTOCAT_CACHE=off`` turns caching off."""
from __future__ import annotations

import os
from pathlib import Path


def cache_folder() -> Path | None:
    """Where cached results live, None when the cache is off."""
    value = os.environ.get("PANTOCAT_CACHE", "")
    if value.lower() in ("off", "0", "none", "false"):
        return None
    return Path(value).expanduser() if value else Path.home() / ".cache" / "pantocat"
