"""The cost of a flexible body's finite-element build, estimated before Netgen runs, and the refusal
of a mesh that would take hours or more memory than the machine has (``ConfigError``: exit 2,
nothing written; ``force=True``, ``pantocat run --force`` / ``pantocat modes --force``, insists).

Model (measured on the 1 m aluminium tube Ø60/52 mm of /work/shared/notes/exudyn.md, maxh 10 mm:
11 639 tetrahedra; mesh 2 s, second-order import 5 s, Craig-Bampton ~30 s): Netgen fills a solid
of volume V with about ``TETS_PER_VOLUME`` · V / h^3 tetrahedra (16.5 measured: its tetrahedra are
smaller than maxh), h the mesh size but at most 0.45 of a tube's outer radius (its curvature; fitted
to the shipped bodies of docs/flexible-bodies.md: 0.64-1.36x their tetrahedra, e.g. 5 080 estimated
for the lower arm's 7 910, 29 948 for the levelling rod's 23 325); the build costs ~3.2 ms per tetrahedron
(the reduction, about linear in the sparse matrices' size) and ~30 kB per tetrahedron of memory
(second-order nodes, the sparse K and M and their factor; a guess that errs high). A cached body
costs nothing and is not checked.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..config.flexible import FlexibleBody
from ..errors import ConfigError, Problem
from ..machine import MEMORY_SHARE, duration_text

TETS_PER_VOLUME = 16.5          # tetrahedra per (V / h^3), measured (above)
CURVATURE_SHARE = 0.45          # element size at most this share of a tube's outer radius (fitted below)
SECONDS_PER_TET = 37.0 / 11639  # mesh + import + reduction, measured (above)
BYTES_PER_TET = 30e3
MAX_TETS = 500_000              # ~27 min and ~15 GB by the model: beyond, refused unless forced
DOFS_PER_TET = 4.4              # second-order tetrahedra: ~1.45 nodes per tetrahedron, 3 coordinates each
MAX_MODES = 200                 # eigenmodes per body: beyond, the reduction's eigen solve and the step the
                                # highest mode needs cost more than the body is worth (the shipped use 8)


@dataclass(frozen=True)
class MeshEstimate:
    tetrahedra: int
    build_time_s: float
    memory_MiB: float

    def text(self) -> str:
        return (f"~{self.tetrahedra:,} tetrahedra, ~{duration_text(self.build_time_s)} to mesh and reduce, "
                f"~{self.memory_MiB / 1024:.1f} GiB of memory")


def estimate_mesh(flex: FlexibleBody) -> MeshEstimate:
    """Tetrahedra, build time and memory of a body's mesh and reduction (nothing is built)."""
    tubes = [(m.length, m.outer_diameter, m.inner_diameter) for m in flex.members] if flex.shape == "frame" \
        else [(flex.length, flex.outer_diameter, flex.inner_diameter)]
    tets = 0.0
    for length, do, di in tubes:
        h = min(flex.mesh_size, CURVATURE_SHARE * do / 2)  # Netgen resolves the tube's curvature too
        tets += TETS_PER_VOLUME * math.pi / 4 * (do ** 2 - di ** 2) * length / h ** 3
    tets = int(tets) + 1
    return MeshEstimate(tets, tets * SECONDS_PER_TET * (1.0 + flex.modes / 50.0), tets * BYTES_PER_TET / 2**20)


def is_cached(flex: FlexibleBody) -> bool:
    """Whether the body's reduced model is in the cache (not built again)."""
    from . import reduced_cache

    return reduced_cache.path_of(reduced_cache.cache_key(flex.fe_inputs())).exists()


def check_bodies(model, available_MiB: float | None = None, cached=is_cached) -> list[MeshEstimate]:
    """Refuse a pantograph whose flexible bodies' meshes would exceed :data:`MAX_TETS` tetrahedra or
    the memory available, naming the file and the body's ``flexible.mesh_size``. ``cached(flex)``:
    whether a body's reduced model is already in the cache (then it is not built, not checked)."""
    out, problems = [], []
    for body in getattr(model, "bodies", ()):
        flex = getattr(body, "flexible", None)
        if flex is None or cached(flex):
            continue
        est = estimate_mesh(flex)
        out.append(est)
        problems += _modes_problems(model.file, body.name, flex, est)
        too_big = est.tetrahedra > MAX_TETS or (available_MiB is not None and est.memory_MiB > MEMORY_SHARE * available_MiB)
        if too_big:
            problems.append(Problem(model.file, f"bodies[{body.name}].flexible.mesh_size",
                                    f"{flex.mesh_size * 1e3:g} mm would mesh body '{body.name}' into {est.text()} "
                                    f"(limit {MAX_TETS:,} tetrahedra). Use a coarser mesh_size (the shipped bodies "
                                    "use 15-25 mm); --force builds it anyway"))
    if problems:
        raise ConfigError(problems)
    return out


def _modes_problems(file: str, name: str, flex: FlexibleBody, est: MeshEstimate) -> list[Problem]:
    """A Craig-Bampton reduction asked for more eigenmodes than it can pay for, or than the mesh has
    coordinates to give (a reduced body must be much smaller than the body it reduces)."""
    dofs = int(DOFS_PER_TET * est.tetrahedra)
    if flex.modes <= MAX_MODES and flex.modes <= dofs // 20:
        return []
    return [Problem(file, f"bodies[{name}].flexible.modes",
                    f"{flex.modes} eigenmodes for body '{name}' (its mesh has ~{dofs:,} coordinates): at most "
                    f"{min(MAX_MODES, max(dofs // 20, 1))}. The shipped bodies keep 8; the first modes above the "
                    "pantograph's band (0-20 Hz) are what the contact force needs")]

