"""The solvers pantocat has, as data: their names (``solver: mode:`` in simulation files, ``--mode``
of ``pantocat validate``, ``--solver`` of ``pantocat bench``) and which configurations each accepts.

The implementation of a solver is the module named here (``pantocat.solver.registry`` imports it
when a run asks for it); it provides ``run(cfg, scaffold, static) -> RunResult``. Adding a solver
is that module plus one entry in :data:`SOLVERS`.
"""
from __future__ import annotations

from dataclasses import dataclass

WIRE_MODELS = ("ancf", "tensioned_beam")


@dataclass(frozen=True)
class SolverCost:
    """What a run of this solver costs, as measured (docs/performance.md, a shared 2-core machine;
    the constants err on the high side): read by ``pantocat.solver.cost`` before a run."""

    # coordinates per wire node, by dimensions: an ANCF cable node has 4 (planar) or 6 (3D); the
    # fast catenary keeps the vertical field only (value and slope: 2)
    coordinates_per_node: dict[int, int]
    base_MiB: float                     # memory of the process before the model
    bytes_per_coordinate: float         # memory per coordinate of the model
    s_per_coordinate_step: float        # run time per coordinate and time step
    s_per_pantograph_step: float = 0.0  # an Exudyn pantograph in a system of its own, per step
    # the fast catenary's memory: one S^-1 column per dropper (counted as if all went slack) and 6 per strip
    influence_columns: bool = False


@dataclass(frozen=True)
class SolverSpec:
    name: str
    module: str                                   # implementation: pantocat.solver.<name>
    summary: str
    cost: SolverCost
    dimensions: tuple[int, ...] = (2,)            # the dimensions it has a model for (2: planar, 3: 3D)
    pantograph_types: tuple[str, ...] | None = None   # None: every pantograph kind
    friction: bool = True                         # can it carry contact friction (along-track motion)?
    head_suspensions: bool = True                 # does it build a lumped model's head suspensions?
    wire_models: tuple[str, ...] = WIRE_MODELS    # dynamic wire models it integrates
    default_wire_model: str = "ancf"
    # Newton's relative tolerance with ANCF wires (1e-4: 36 % fewer iterations than 1e-5, sigma
    # -0.21 %, docs/performance.md); the linear wires keep 1e-5
    ancf_newton_tolerance: float = 1e-5
    # can it mesh its ANCF wires graded (solver.graded_mesh: true; fine where the pantographs run,
    # coarser outside: EN 50318 at 300 km/h CPU 0.80x, sigma +0.01 %, docs/performance.md)? The
    # solvers that mesh from the ANCF statics themselves; the fast solvers keep their uniform line
    ancf_graded_mesh: bool = False
    solution_file: bool = True                    # does it write Exudyn's solution file for the viewer?
    # does it build the pantographs in a system of their own, meeting the line at the strips only?
    # (then a flexible pantograph is built in 3D on a planar line: pantograph.own_system_dimensions)
    own_pantograph_system: bool = False

    def problems(self, pantographs, contact, wire_model: str) -> list[tuple[str, str]]:
        """Why this solver cannot run these pantographs (placements), this contact law and wire
        model, as (key under ``solver``, message); empty when it can."""
        out = []
        if self.pantograph_types is not None:
            allowed = ", ".join(self.pantograph_types)
            out += [("mode", f"mode '{self.name}' takes {allowed} pantographs only; pantograph '{pl.name}' is "
                             f"'{pl.model.type}' (use mode {_others(self, pl.model.type)})")
                    for pl in pantographs if pl.model is not None and pl.model.type not in self.pantograph_types]
        if not self.head_suspensions:
            out += [("mode", f"mode '{self.name}' integrates its own lumped chain without head suspensions; "
                             f"pantograph '{pl.name}' has a {pl.model.head_suspension.type} head suspension "
                             f"(use mode {_others(self, pl.model.type)})")
                    for pl in pantographs if getattr(pl.model, "head_suspension", None) is not None]
        if contact.friction and not self.friction:
            out.append(("mode", f"mode '{self.name}' has no along-track motion, so no contact friction; set "
                                f"contact.friction to 0 or use mode {_others(self, None)}"))
        if wire_model not in self.wire_models:
            out.append(("wire_model", f"mode '{self.name}' integrates the {' or '.join(self.wire_models)} wires; use "
                                      f"mode {_others(self, None, wire_model)} for '{wire_model}'"))
        return out

    def implementation(self, dimensions: int) -> str | None:
        """The module that runs this solver in ``dimensions`` (None: it has no such model)."""
        return self.module if dimensions in self.dimensions else None

    def dimension_problem(self, dimensions: int) -> str | None:
        """Why this solver cannot run a ``dimensions``-D model (None: it can)."""
        if dimensions in self.dimensions:
            return None
        with_it = " or ".join(f"the {s.name} solver" for s in SOLVERS.values() if dimensions in s.dimensions)
        return f"mode '{self.name}' has no {dimensions}D model (dimensions: {dimensions} runs with {with_it or 'none'})"

    def default_newton_tolerance(self, wire_model: str) -> float:
        """Newton's relative tolerance when the file names none."""
        return self.ancf_newton_tolerance if wire_model == "ancf" else 1e-5

    def settings_wire_model(self, wire_model: str) -> str:
        """The wire model a run with this solver uses when the settings name ``wire_model``."""
        return wire_model if wire_model in self.wire_models else self.default_wire_model


def _others(spec: SolverSpec, pantograph_type: str | None, wire_model: str | None = None) -> str:
    names = [s.name for s in SOLVERS.values() if s is not spec
             and (pantograph_type is None or s.pantograph_types is None or pantograph_type in s.pantograph_types)
             and (wire_model is None or wire_model in s.wire_models)]
    return " or ".join(f"'{n}'" for n in names) or "(none)"


SOLVERS: dict[str, SolverSpec] = {
    "monolithic": SolverSpec(
        "monolithic", "pantocat.solver.monolithic",
        "Exudyn, catenary, pantographs and contacts in one system; ANCF or tensioned-beam wires, any pantograph",
        SolverCost({2: 4, 3: 6}, 160.0, 5.0e3, 2.0e-6), dimensions=(2, 3), ancf_newton_tolerance=1e-4,
        ancf_graded_mesh=True),
    "cosim": SolverSpec(
        "cosim", "pantocat.solver.cosim",
        "FE-MB co-simulation: catenary and pantographs in two Exudyn systems (docs/cosimulation.md)",
        SolverCost({2: 4, 3: 6}, 170.0, 5.5e3, 2.5e-6, s_per_pantograph_step=6e-4), dimensions=(2, 3),
        wire_models=("ancf",), own_pantograph_system=True, ancf_newton_tolerance=1e-4, ancf_graded_mesh=True),
    "fast": SolverSpec(
        "fast", "pantocat.solver.fast.case",
        "the fast solver: tensioned-beam wires linearised about the ANCF statics, lumped pantographs, on scipy",
        SolverCost({2: 2, 3: 4}, 150.0, 5.0e3, 1.5e-7, influence_columns=True), dimensions=(2, 3),
        pantograph_types=("lumped",), friction=False, head_suspensions=False, wire_models=("tensioned_beam",),
        default_wire_model="tensioned_beam", solution_file=False),
    "fast_cosim": SolverSpec(
        "fast_cosim", "pantocat.solver.fast_cosim",
        "any pantograph (Exudyn, its own system) co-simulated with the fast solver's linearised catenary",
        SolverCost({2: 2, 3: 4}, 160.0, 5.0e3, 3.0e-7, s_per_pantograph_step=6e-4, influence_columns=True),
        dimensions=(2, 3), friction=False, wire_models=("tensioned_beam",), default_wire_model="tensioned_beam", solution_file=False,
        own_pantograph_system=True),
}
# names files written before a solver was renamed may still use
ALIASES = {"linear": "fast"}
