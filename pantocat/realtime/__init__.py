"""The fast catenary in a real-time loop against a pantograph test rig (hardware in the loop):
``pantocat realtime`` and the simulated rig ``pantocat rig-sim`` (docs/realtime.md).

One job per module:

- ``protocol``: the two versioned messages (one ``struct`` per direction);
- ``transport``: UDP and shared memory, the same calls for both;
- ``model``: the fast catenary stepped one period at a time, the rig's measurement as its input;
- ``loop``: the fixed-rate schedule, deadlines, bridging, the safe stop, the step-cost estimate;
- ``report``: ``realtime.json``;
- ``rig``: the simulated rig (a lumped pantograph on delayed actuators, with noise), its side of the
  protocol; ``rig_exudyn``: any pantograph kind on the rig, in Exudyn;
- ``commands``: ``pantocat realtime``, the result folder; ``serve``: ``pantocat rig-sim``.

It sits beside ``studies`` (it writes a run's folder with ``studies.run``) and uses the fast solver
through its model and one-step call only (``model`` says which names).
"""
