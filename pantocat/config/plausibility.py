"""Plausibility of a line's and a pantograph's geometry, checked when the file is read (every
command that reads it): values each valid alone that no real line has together.

- Stagger: a registration arm holds the contact wire at most a few decimetres off the track
  centre (±0.2–0.3 m on straight track, up to ~0.4 m in curves; EN 50119 practice, secondary),
  so a stagger beyond ``largest_stagger`` (default 0.6 m) is a typo (20 m for 20 cm) unless the
  file says the line is special by raising ``largest_stagger`` with its provenance.
- System height: the messenger sags between its supports about w L^2 / (8 T) (a parabola under
  its own weight and the contact wire's, which the droppers carry); where that sag exceeds the
  encumbrance plus the contact wire's pre-sag, a dropper would need a negative length. This
  estimate only refuses a line that surely cannot be hung; form-finding checks the real lengths.
(A lumped head's horns, beyond its strips and falling away from them, are checked by their reader,
``pantograph_base.read_horns``.)
"""
from __future__ import annotations

from .fields import Reader

DEFAULT_LARGEST_STAGGER = 0.6  # m


def _stagger_key(raw, wire: str) -> str:
    if isinstance(raw, dict) and "value" in raw:  # the old form: one value, both wires
        return "stagger"
    form = raw.get(wire) if isinstance(raw, dict) else None
    if isinstance(form, dict) and "alternating" in form:
        return f"stagger.{wire}.alternating"
    return f"stagger.{wire}.at_supports"


def check_stagger(r: Reader, raw, lateral) -> None:
    """Every support's stagger within ``largest_stagger`` (read here, so the key is known)."""
    limit = r.parameter("largest_stagger", "m", default=DEFAULT_LARGEST_STAGGER, positive=True)
    if not lateral.given or not limit == limit:
        return
    wires = [("contact_wire", lateral.contact_wire)]
    if lateral.messenger_wire is not None and isinstance(raw, dict) and "messenger_wire" in raw:
        wires.append(("messenger_wire", lateral.messenger_wire))
    for wire, zs in wires:
        worst = max(range(len(zs)), key=lambda i: abs(zs[i]), default=None)
        if worst is not None and abs(zs[worst]) > limit:
            r.error(_stagger_key(raw, wire),
                    f"{abs(zs[worst]):g} m at support {worst + 1} is beyond the reach of a registration arm: a line "
                    f"staggers its wires by at most {limit:g} m (largest_stagger). For a special line, raise "
                    "largest_stagger: {value: ..., provenance: ..., source: ...}")


def check_system_height(r: Reader, span_lengths, encumbrance: float, cw, mw, dropper_positions, presag) -> None:
    """The messenger's estimated sag leaves every dropper a positive length (simple lines)."""
    if mw is None or cw is None or not dropper_positions or not encumbrance > 0:
        return  # (a missing or negative encumbrance is reported by its reader)
    g = 9.81
    if not (mw.tension > 0 and cw.mass_per_length == cw.mass_per_length and mw.mass_per_length == mw.mass_per_length):
        return
    worst = None
    for j, (length, xs, sags) in enumerate(zip(span_lengths, dropper_positions, presag)):
        w = g * (mw.mass_per_length + cw.mass_per_length)
        for x, s in zip(xs, sags):
            drop = encumbrance - w * x * (length - x) / (2.0 * mw.tension) + abs(s)
            if worst is None or drop < worst[0]:
                worst = (drop, j, x, encumbrance - drop + abs(s))
    if worst is not None and worst[0] <= 0.0:
        drop, j, x, sag = worst
        r.error("encumbrance", f"{encumbrance:g} m is less than the messenger wire's sag: at the dropper {x:g} m into "
                               f"span {j + 1} the messenger hangs ~{sag:.2f} m below its supports (w L^2/8T with the "
                               "contact wire's weight), so the dropper would need a negative length. Give a larger "
                               "encumbrance, a higher messenger tension, or shorter spans")
