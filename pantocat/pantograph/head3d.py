"""The head of a pantograph across the track (3D): each strip's working length and profile, and the
horns beyond it.

On a strip of working length L the surface height (m, from the strip's centre, at lateral position
u on the strip, + right) is the profile h(u) = -crown (2u/L)^2. Beyond |u| = L/2 the horn falls
linearly by ``drop`` to the horn tip at |u| = W/2 (W: the bow across the horns); beyond it the wire
has left the bow. Without horns the bow ends with the strip.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..config.pantograph import HornModel, StripModel

ON_STRIP, ON_HORN, OFF_BOW = 0, 1, 2
ZONES = {ON_STRIP: "strip", ON_HORN: "horn", OFF_BOW: "off_bow"}


@dataclass(frozen=True)
class HeadProfile:
    """The contact surface of one strip and its horns, across the track."""

    length: float              # m, working length of the strip
    crown: float = 0.0         # m, fall of the strip surface at its ends
    bow_width: float | None = None  # m, across the horn tips (None: no horns)
    horn_drop: float = 0.0     # m

    @classmethod
    def of(cls, strip: StripModel, horns: HornModel | None) -> "HeadProfile":
        if horns is None:
            return cls(strip.length, strip.crown)
        return cls(strip.length, strip.crown, horns.bow_width, horns.drop)

    @property
    def half_width(self) -> float:
        """m, from the centre line to where the wire leaves the bow."""
        return self.bow_width / 2 if self.bow_width is not None else self.length / 2

    def surface(self, u: float) -> tuple[float, float, int]:
        """(height m, slope dh/du, zone) of the head surface at lateral position ``u`` (m)."""
        half = self.length / 2
        a = abs(u)
        if a <= half:
            if not self.crown:
                return 0.0, 0.0, ON_STRIP
            r = u / half
            return -self.crown * r * r, -2.0 * self.crown * r / half, ON_STRIP
        if self.bow_width is None or a > self.bow_width / 2:
            return -self.crown, 0.0, OFF_BOW
        slope = self.horn_drop / (self.bow_width / 2 - half)
        return -self.crown - slope * (a - half), (-slope if u > 0 else slope), ON_HORN

    def edges(self) -> dict[str, float]:
        """m from the centre line: strip end and horn tip (for plots)."""
        return {"strip_half_length_m": self.length / 2, "bow_half_width_m": self.half_width}


def head_graphics(profile: HeadProfile, x_offset: float = 0.0) -> list:
    """Exudyn graphics of a strip and its horns in the frame of a lumped head (``ObjectMass1D``
    whose local x is global y, local y is global -x, local z is global z), for the viewer."""
    import exudyn.graphics as graphics  # noqa: PLC0415 - only the viewer needs it

    half = profile.length / 2
    out = [graphics.Brick(centerPoint=[-0.015, -x_offset, 0.0], size=[0.03, 0.06, profile.length],
                          color=graphics.color.grey)]
    if profile.bow_width is not None:
        tip = profile.bow_width / 2
        for side in (-1.0, 1.0):
            out.append(graphics.Lines([[-profile.crown, -x_offset, side * half],
                                       [-profile.crown - profile.horn_drop, -x_offset, side * tip]],
                                      color=graphics.color.darkgrey))
    return out
