"""Planar n-R arm with closed-form batched kinematics (the paper's planar 3-DoF study).

The paper cites Lück et al. (1993) for its planar arm; their link lengths and limits could not be
found, so ``planar3`` uses unit links and symmetric limits of ±2.8 rad (our choice, configurable
through :func:`make_planar`). It has no collision model, as in the paper's planar study. Its
limits are our choice too: 2.175 rad/s (the Panda's joints 1–4), 10 rad/s² and a jerk limit of
500 s⁻¹ × the acceleration limit = 5000 rad/s³ (the ratio of Franka's published Panda limits).

The TCP is the end of the last link; with joint angles ``q`` and cumulative angles
``φ_k = q_1 + ... + q_k``, the TCP is ``p = Σ_k l_k (cos φ_k, sin φ_k)`` and column ``j`` of the
2×n Jacobian is ``Σ_{k≥j} l_k (−sin φ_k, cos φ_k)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError
from tango_planner.robots.robot import Robot, RobotSpec

__all__ = ["PlanarKinematics", "make_planar"]

FloatArray = NDArray[np.float64]


class PlanarKinematics:
    """Closed-form kinematics of a planar serial arm with revolute joints.

    Parameters
    ----------
    link_lengths : array_like of shape (dof,)
        Link lengths in m, all > 0.
    """

    def __init__(self, link_lengths: NDArray[np.float64]) -> None:
        self.link_lengths = np.asarray(link_lengths, dtype=np.float64)

    @property
    def n_task(self) -> int:
        """Two task rows (x, y)."""
        return 2

    def tcp_position(self, q: FloatArray) -> FloatArray:
        """TCP positions, shape ``(n, 2)`` for ``q`` of shape ``(n, dof)``."""
        phi = np.cumsum(q, axis=1)
        return np.stack(
            [np.cos(phi) @ self.link_lengths, np.sin(phi) @ self.link_lengths], axis=1
        )

    def joint_positions(self, q: FloatArray) -> FloatArray:
        """Positions of the base, every joint and the TCP, shape ``(n, dof + 1, 2)``."""
        phi = np.cumsum(q, axis=1)
        steps = np.stack([self.link_lengths * np.cos(phi), self.link_lengths * np.sin(phi)], -1)
        out = np.zeros((q.shape[0], q.shape[1] + 1, 2))
        out[:, 1:] = np.cumsum(steps, axis=1)
        return out

    def jacobian(self, q: FloatArray) -> FloatArray:
        """Jacobians, shape ``(n, 2, dof)`` for ``q`` of shape ``(n, dof)``."""
        phi = np.cumsum(q, axis=1)
        lx = self.link_lengths * np.cos(phi)
        ly = self.link_lengths * np.sin(phi)
        # reverse cumulative sums: column j sums links k >= j
        cx = np.cumsum(lx[:, ::-1], axis=1)[:, ::-1]
        cy = np.cumsum(ly[:, ::-1], axis=1)[:, ::-1]
        return np.stack([-cy, cx], axis=1)


def make_planar(
    dof: int = 3,
    *,
    link_lengths: tuple[float, ...] | None = None,
    limit: float = 2.8,
    velocity_limit: float = 2.175,
    acceleration_limit: float = 10.0,
    name: str | None = None,
) -> Robot:
    """Build a planar ``dof``-R arm.

    Parameters
    ----------
    dof : int
        Number of revolute joints (≥ 2).
    link_lengths : tuple of float, optional
        Link lengths in m; default unit links.
    limit : float
        Symmetric joint limit in rad, ``0 < limit <= π``.
    velocity_limit, acceleration_limit : float
        Per-joint limits in rad/s and rad/s² (our choice; the paper gives none).
    name : str, optional
        Robot name; default ``planar{dof}``.

    Returns
    -------
    Robot

    Raises
    ------
    ConfigError
        Invalid dof, lengths or limits.
    """
    if dof < 2:
        raise ConfigError(f"a planar arm needs at least 2 joints, got {dof}")
    lengths = np.ones(dof) if link_lengths is None else np.asarray(link_lengths, dtype=np.float64)
    if lengths.shape != (dof,) or np.any(lengths <= 0):
        raise ConfigError(f"link_lengths must be {dof} positive numbers, got {link_lengths}")
    if not 0 < limit <= np.pi:
        raise ConfigError(f"limit must be in (0, π], got {limit}")
    if velocity_limit <= 0 or acceleration_limit <= 0:
        raise ConfigError("velocity_limit and acceleration_limit must be > 0")
    name = name or f"planar{dof}"
    params = tuple(sorted(
        [(f"l{i + 1}", float(v)) for i, v in enumerate(lengths)]
        + [("limit", float(limit)), ("velocity_limit", float(velocity_limit)),
           ("acceleration_limit", float(acceleration_limit)), ("dof", float(dof))]
    ))
    return Robot(
        name=name,
        joint_names=tuple(f"joint{i + 1}" for i in range(dof)),
        lower=np.full(dof, -limit),
        upper=np.full(dof, limit),
        velocity_limits=np.full(dof, velocity_limit),
        acceleration_limits=np.full(dof, acceleration_limit),
        locked=(),
        tcp_frame="tip",
        kinematics=PlanarKinematics(lengths),
        collision=None,
        spec=RobotSpec(name=name, kind="planar", params=params),
    )
