"""The fast solver (``solver: {mode: fast}``): the tensioned-beam catenary and lumped pantographs,
integrated by pantocat's own sparse generalized-alpha, compiled by numba, for parametric studies.

Same equations as Exudyn's monolithic solver with ``wire_model: tensioned_beam`` (the wire
matrices are the very same, catenary/linearised.py; the static state is Exudyn's ANCF statics),
but with the wires' transverse coordinates only (vertical planar; vertical and lateral in 3D,
``model3d``) and without a general solver's per-coordinate work: the
system is linear except for a few dozen one-sided springs (slack droppers, bump stops) and the
moving contacts. So the Newton matrix S = M + gamma' D + beta' K (x = the accelerations at
t_n+1) is factorised once; the tangent of the contacts and slack droppers enters Newton as a
low-rank update of S (Woodbury), so a step costs about one sparse back-substitution plus the
non-linear forces of those few coordinates.

One job per module:

- ``catenary``: the wires' tensioned-beam matrices about the ANCF statics, cached;
- ``model``: the assembly of one simulation (catenary, lumped chains, supports, droppers, stops),
  its start state, the banded numbering; ``model3d``: the same on the 3D linear line
  (``catenary.linear_line``), the strips with their heads across the track;
- ``integrator``: generalized-alpha's coefficients, S's factor, the start accelerations;
- ``records``: the compiled step's data as named records, built from the model;
- ``banded``, ``elements``, ``step``: the compiled step (banded solves and products; slack
  droppers, bump stops and contacts with their laws from ``pantocat.laws``; predictor, Newton with
  the low-rank correction, update);
- ``case``: the case driver, ``run(cfg, scaffold, static)``.
- ``precompile``: the compiled step built ahead of the first run (by hand:
  ``python -m pantocat.solver.fast.precompile``), from tiny records of a run's types.

tests/solver/test_fast_kernel.py checks the compiled step against a numpy stepper of the same
algorithm (tests/solver/fast_reference.py); tests/solver/test_fast.py the solver against the
Exudyn run of the same model.
"""
