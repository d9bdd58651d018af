"""Kinematics of the pantograph linkage as a one-degree-of-freedom mechanism (numpy only).

Each moving body has a pose (x, y, phi): its centre of mass and its rotation from the drawing
pose. Pin joints (revolute and bushing alike) make the points they name coincide; the rotation
of the actuated body (lower arm) is the input. Used to place the Exudyn model, to design the cam
and for the virtual-work statics; Exudyn does the dynamics.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..config.multibody import MultibodyPantograph

GRAVITY = 9.81  # m/s^2


def _rot(phi: float) -> np.ndarray:
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s], [s, c]])


@dataclass
class Pose:
    """Solved pose: one (x, y, phi) row per moving body, in the order of ``model.bodies``."""

    q: np.ndarray
    phi: float   # rotation of the actuated body from the drawing pose, rad


class Linkage:
    """The linkage of one model; ``pose(phi)`` solves the loop-closure equations by Newton."""

    def __init__(self, model: MultibodyPantograph):
        self.model = model
        self.names = [b.name for b in model.bodies]
        self.index = {n: i for i, n in enumerate(self.names)}
        self.c0 = np.array([b.centre_of_mass for b in model.bodies])
        pts = model.point_map
        self.points = pts
        self.joints = []
        for j in model.joints:
            p = pts[j.point]
            ends = []
            for b in j.bodies:
                i = self.index.get(b, -1)  # -1: the base frame, fixed in the drawing pose
                ends.append((i, p - (self.c0[i] if i >= 0 else 0.0)))
            self.joints.append(ends)
        self.driven = self.index[model.actuation.body]
        self._last = np.column_stack([self.c0, np.zeros(len(self.names))])
        # the joints as arrays (ends 0 and 1: body index, -1 the base, and local vector) for the
        # vectorised residual and Jacobian: poses are solved ~500 times per multibody build
        self._body_of = np.array([[e[0] for e in ends] for ends in self.joints], dtype=int).reshape(-1, 2)
        self._local_of = np.array([[e[1] for e in ends] for ends in self.joints], dtype=float).reshape(-1, 2, 2)

    # -- positions ------------------------------------------------------------------------
    def body_point(self, q: np.ndarray, body: str, p_draw: np.ndarray) -> np.ndarray:
        """Position (m, roof datum) of a point given in the drawing pose and fixed to ``body``."""
        if body == self.model.base_name:
            return np.asarray(p_draw, float)
        i = self.index[body]
        return q[i, :2] + _rot(q[i, 2]) @ (np.asarray(p_draw, float) - self.c0[i])

    def _joint_ends(self, q):
        """Per joint and end: the end's position, and the derivatives of its x and y by its body's rotation."""
        qe = np.vstack([q, np.zeros(3)])   # row -1: the base, at rest in the drawing pose
        b, loc = self._body_of, self._local_of
        c, s = np.cos(qe[b, 2]), np.sin(qe[b, 2])
        lx, ly = loc[..., 0], loc[..., 1]
        pos = qe[b, :2] + np.stack([c * lx - s * ly, s * lx + c * ly], axis=-1)
        return pos, np.stack([-s * lx - c * ly, c * lx - s * ly], axis=-1)

    def _residual(self, q, phi):
        pos, _ = self._joint_ends(q)
        return np.concatenate([[q[self.driven, 2] - phi], (pos[:, 0] - pos[:, 1]).ravel()])

    def _jacobian(self, q):
        n, nj = len(self.names), len(self.joints)
        jac = np.zeros((1 + 2 * nj, 3 * n))
        jac[0, 3 * self.driven + 2] = 1.0
        _, drot = self._joint_ends(q)
        rows = 1 + 2 * np.arange(nj)
        for end, sign in ((0, 1.0), (1, -1.0)):
            body = self._body_of[:, end]
            on = body >= 0
            r, col = rows[on], 3 * body[on]
            np.add.at(jac, (r, col), sign)
            np.add.at(jac, (r + 1, col + 1), sign)
            np.add.at(jac, (r, col + 2), sign * drot[on, end, 0])
            np.add.at(jac, (r + 1, col + 2), sign * drot[on, end, 1])
        return jac

    def pose(self, phi: float, guess: np.ndarray | None = None) -> Pose:
        """Solve the pose for an input rotation ``phi`` (rad from the drawing pose)."""
        q = (self._last if guess is None else guess).copy()
        for _ in range(50):
            r = self._residual(q, phi)
            if np.max(np.abs(r)) < 1e-12:
                break
            jac = self._jacobian(q)
            # square for a one-degree-of-freedom linkage (one input, two equations per pin): an
            # LU solve, 5x cheaper than the least-squares one kept for redundant joint sets
            dq = np.linalg.solve(jac, -r) if jac.shape[0] == jac.shape[1] else np.linalg.lstsq(jac, -r, rcond=None)[0]
            q += dq.reshape(q.shape)
        else:
            raise ValueError(f"linkage does not close at phi = {phi:.4f} rad (residual {np.max(np.abs(r)):.2e} m)")
        self._last = q
        return Pose(q.copy(), phi)

    # -- the head -------------------------------------------------------------------------
    def strip_heights(self, pose: Pose) -> np.ndarray:
        """Height (m above the roof datum) of each strip's contact surface at its static position."""
        m = self.model
        out = []
        for s in m.strip_bodies:
            p = self.body_point(pose.q, m.head_body, self.points[s.base_point])
            out.append(p[1] + s.height)
        return np.array(out)

    def phi_at_height(self, height: float) -> float:
        """Input rotation that puts the mean strip height at ``height`` (m above the roof datum).

        Scans outwards from the drawing pose, each pose seeded by its neighbour so the solution
        stays on the assembled branch of the linkage."""
        from scipy.optimize import brentq  # here, not at import: scipy.optimize costs 0.3-1.5 s to import

        def err(phi, guess):
            return float(np.mean(self.strip_heights(self.pose(phi, guess)))) - height

        start = np.column_stack([self.c0, np.zeros(len(self.names))])
        for direction in (1.0, -1.0):
            q, phi, f = start, 0.0, err(0.0, start)
            for _ in range(60):
                nxt = phi + direction * 0.02
                try:
                    f_next = err(nxt, q)
                except ValueError:
                    break
                q_next = self._last  # the pose just solved, seed for the next one
                if f * f_next <= 0:
                    lo, hi = sorted((phi, nxt))
                    phi_h = float(brentq(lambda x: err(x, q), lo, hi, xtol=1e-13))
                    self.pose(phi_h, q)
                    return phi_h
                q, phi, f = q_next, nxt, f_next
        raise ValueError(f"the linkage cannot reach a strip height of {height:.3f} m above the roof")

    # -- virtual work ---------------------------------------------------------------------
    def rates(self, phi: float, dphi: float = 1e-6) -> dict[str, np.ndarray]:
        """d(height)/d(phi) (m/rad) of each body's centre of mass and each strip, by central differences."""
        a, b = self.pose(phi - dphi), self.pose(phi + dphi)
        self.pose(phi)
        return {"bodies": (b.q[:, 1] - a.q[:, 1]) / (2 * dphi),
                "strips": (self.strip_heights(b) - self.strip_heights(a)) / (2 * dphi)}

    def gravity_torque(self, phi: float) -> float:
        """Torque (N m) on the actuated body that holds the linkage and strips against gravity."""
        d = self.rates(phi)
        masses = np.array([b.mass for b in self.model.bodies])
        strip_m = np.array([s.moving_mass for s in self.model.strip_bodies])   # a carrier rises with its strip
        return GRAVITY * (masses @ d["bodies"] + strip_m @ d["strips"])

    def torque_for_contact_force(self, phi: float, force: float) -> float:
        """Actuator torque (N m) for a total static contact force ``force`` shared equally by the strips."""
        d = self.rates(phi)
        return self.gravity_torque(phi) + force / len(d["strips"]) * float(np.sum(d["strips"]))

    def contact_force_for_torque(self, phi: float, torque: float) -> float:
        """Total static contact force (N) that an actuator torque holds, strips sharing it equally."""
        d = self.rates(phi)
        return (torque - self.gravity_torque(phi)) * len(d["strips"]) / float(np.sum(d["strips"]))
