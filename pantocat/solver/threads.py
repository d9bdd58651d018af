"""Exudyn's threaded residual (``parallel.numberOfThreads``) and the one order it is correct in.

Exudyn 1.13 (``CSystem::ComputeSystemODE2RHS``, checked in its source and on a 40-mass chain) runs
its threaded loop over the first N entries of the list of ALL bodies and connectors, N being the
number of those WITHOUT a user function, and then evaluates the ones WITH a user function again,
serially. That is right only when every item with a user function comes after every item without:
otherwise the threads evaluate user-function items too (counted twice, a Python one called off the
main thread) and skip the last plain items (on the EN line: the droppers' symbolic law sat before
the clamp masses and the pantograph, whose springs were never evaluated - the contact was lost).
The builders therefore add the items with user functions last (the catenary's droppers after the
pantographs), and :func:`threads_for` checks the assembled system before it uses threads."""
from __future__ import annotations

import exudyn as exu

_NOT_EVALUATED = {"graphicsDataUserFunction"}  # drawing only: not a user function of the residual


def _has_user_function(item: dict) -> bool:
    return any(k.endswith("UserFunction") and k not in _NOT_EVALUATED and v not in (0, None)
               for k, v in item.items())


def order_problem(mbs: exu.MainSystem) -> str:
    """Why threads would give wrong results in this assembled system ('' if they would not): the
    first body or connector with a user function that precedes one without. Constraints (items with
    algebraic equations) and ground are not in Exudyn's residual list and do not count."""
    first_uf = None
    for i in range(mbs.systemData.NumberOfObjects()):
        if not mbs.systemData.GetObjectLTGODE2(i) or mbs.systemData.GetObjectLTGAE(i):
            continue
        item = mbs.GetObject(i)
        if _has_user_function(item):
            first_uf = first_uf if first_uf is not None else (i, item)
        elif first_uf is not None:
            j, uf = first_uf
            return (f"object {j} ({uf['objectType']} '{uf.get('name', '')}') has a user function and comes before "
                    f"object {i} ({item['objectType']} '{item.get('name', '')}'), which has none")
    return ""


def threads_for(mbs: exu.MainSystem, wanted: int) -> tuple[int, str]:
    """The number of threads to step the assembled ``mbs`` on: ``wanted``, or 1 and the reason
    when its items are not in the order Exudyn's threaded residual needs."""
    if wanted <= 1:
        return 1, ""
    why = order_problem(mbs)
    return (1, why) if why else (wanted, "")
