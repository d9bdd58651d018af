"""The fast solver's catenary: the whole line linearised about its ANCF static state, planar or 3D
(``catenary.linear_line``: the wires' tensioned beams, lumped masses, supports, lateral holds and
droppers, the one home of the line's linearisation), kept in the cache folder beside the static
state."""
from __future__ import annotations

import pickle
from pathlib import Path

from ...cache import cache_folder
from ...catenary.linear_line import LinearLine, linear_line
from ...catenary.static_cache import atomic_write, cached_static_equilibrium, static_key
from ...config.simulation import SimulationConfig

# bump when catenary.linear_line.LinearLine or linear_line changes (3: the planar fast solver's line
# too; a dropper slack at rest keeps its slack)
LINE_LAYOUT = 3
_LIVE_LINE: dict[str, LinearLine] = {}  # this process's last ones: a warm sweep worker reuses them


def _kept(live: dict, key: str, file_name: str, kind: type, build):
    """``build()``'s result kept in this process (its last two) and in the cache folder under
    ``file_name`` (a file that does not load, or holds something else, is rebuilt and rewritten)."""
    if key in live:
        return live[key]
    path = cache_folder() / file_name
    try:
        obj = pickle.loads(path.read_bytes())
        if not isinstance(obj, kind):
            raise TypeError(type(obj).__name__)
    except Exception:  # missing, truncated, from another layout: build it again
        obj = build()
        try:
            atomic_write(path, lambda tmp: Path(tmp).write_bytes(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)))
        except OSError:
            pass
    if len(live) >= 2:
        live.pop(next(iter(live)))
    live[key] = obj
    return obj


def cached_linear_line(cfg: SimulationConfig) -> LinearLine:
    """``linear_line`` of the static state (in the run's dimensions) ``cached_static_equilibrium``
    gives, kept beside it in the cache folder (same key, so a changed model, mesh or dimension
    rebuilds it): a run that finds it neither rebuilds the Exudyn statics nor assembles the line."""
    el, dims = cfg.solver.element_length, cfg.dimensions
    build = lambda: linear_line(cached_static_equilibrium(cfg.catenary, el, n_probes=1, dimensions=dims))  # noqa: E731
    if cache_folder() is None:
        return build()
    key = static_key(cfg.catenary, el, dimensions=dims)[0]
    return _kept(_LIVE_LINE, key, f"{key}.line-v{LINE_LAYOUT}.pkl", LinearLine, build)
