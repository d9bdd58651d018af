"""``pantocat rig-sim``: the simulated rig (``rig.LumpedRig``) served at an address until the loop
ends. Imports neither the solver nor the post-processing: it starts in a fraction of the loop's
warm-up."""
from __future__ import annotations

import gc
import sys

from ..config.pantograph import load_pantograph
from ..config.registry import resolve
from ..config.simulation import ContactLaw
from ..errors import ConfigError, Problem, SolverError
from .protocol import DRIVE_CODES, ProtocolError
from .rig import LumpedRig, RigServer, plain_chain
from .transport import Address, open_end, parse_address, real_time_priority


def rig_sim_command(pantograph: str, connect_to: str, delay: float, noise: float, drive: str, seed: int,
                    contact_stiffness: float | None, idle_timeout: float, exudyn: bool = False,
                    contact_wire_height: float = 5.3, priority: int | None = None) -> int:
    """Serve one loop as the simulated rig at ``connect_to``: ``rig.LumpedRig`` for a plain lumped
    chain, else (or with ``exudyn``) ``rig_exudyn.ExudynRig``."""
    address = parse_address(connect_to, "--connect")
    real_time_priority(priority, "--fifo-priority")
    for key, value in (("--delay-ms", delay), ("--noise", noise), ("--idle-timeout", idle_timeout - 1e-300)):
        if not value >= 0.0:
            raise ConfigError([Problem("command line", key, f"must be >= 0, got {value:g}")])
    if contact_stiffness is not None and not contact_stiffness > 0:
        raise ConfigError([Problem("command line", "--contact-stiffness", f"must be > 0, got {contact_stiffness:g}")])
    file = str(resolve(pantograph, "pantograph"))
    if not contact_wire_height > 0:
        raise ConfigError([Problem("command line", "--contact-wire-height", f"must be > 0, got {contact_wire_height:g}")])
    model = load_pantograph(file)
    law = ContactLaw() if contact_stiffness is None else ContactLaw(stiffness=contact_stiffness)
    if plain_chain(model) and not exudyn:
        rig = LumpedRig(model, law, delay, noise, seed)
    else:
        from .rig_exudyn import ExudynRig  # Exudyn's system and solver: imported only for this rig

        rig = ExudynRig(model, law, delay, noise, seed, contact_wire_height)
    try:
        end = open_end(address, listen=True)
    except OSError as exc:
        raise ConfigError([Problem("command line", "--connect", f"cannot listen at {address}: {exc}")]) from None
    print(f"rig-sim: {model.name} ({type(rig).__name__}) at {address} ({drive}-driven, delay {delay * 1e3:g} ms, "
          f"noise {noise:g} N); ready",
          file=sys.stderr, flush=True)
    gc.disable()  # a collection is a pause of milliseconds: the loop would bridge it
    try:
        return _serve(end, RigServer(rig, DRIVE_CODES[drive]), address, idle_timeout)
    finally:
        gc.enable()
        end.close()


def _serve(end, server: RigServer, address: Address, idle_timeout: float) -> int:
    """Answer every catenary message until its end (0), a hold (0, said), silence (1) or an
    unreadable message (2)."""
    while True:
        data = end.receive(idle_timeout)
        if data is None:
            print(f"rig-sim: no message from the catenary for {idle_timeout:g} s; stopping", file=sys.stderr)
            return 1
        try:
            reply, over = server.answer(data)
        except ProtocolError as exc:
            print(f"pantocat: error: rig-sim at {address}: {exc}", file=sys.stderr)
            return 2
        except SolverError as exc:  # the Exudyn pantograph failed: the loop then bridges and holds
            print(f"rig-sim: stopping: {exc}", file=sys.stderr)
            return 1
        if reply is not None:
            end.send(reply)
        if over:
            print(f"rig-sim: {over}", file=sys.stderr)
            return 0
