"""The :class:`Robot` type: an immutable description of a (possibly reduced) serial manipulator.

A robot bundles its joint limits, velocity and acceleration limits, the joints locked at fixed
values, the tool-centre-point (TCP) frame, and two batched back ends:

* a :class:`Kinematics` back end giving translational TCP Jacobians for ``(n, dof)`` arrays;
* an optional :class:`CollisionModel` back end giving self-collision flags for ``(n, dof)`` arrays.

A robot is rebuilt from its :class:`RobotSpec` (what a map file stores) with
:func:`tango_planner.robots.load_robot`; pickling a robot (for a process pool) sends only the spec.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import InputError

__all__ = ["CollisionModel", "Kinematics", "Robot", "RobotSpec"]

FloatArray = NDArray[np.float64]


@runtime_checkable
class Kinematics(Protocol):
    """Batched kinematics of the TCP frame (translational part only)."""

    @property
    def n_task(self) -> int:
        """Number of task-space rows of the translational Jacobian (2 planar, 3 spatial)."""
        ...

    def tcp_position(self, q: FloatArray) -> FloatArray:
        """TCP positions, shape ``(n, n_task)`` for ``q`` of shape ``(n, dof)``."""
        ...

    def jacobian(self, q: FloatArray) -> FloatArray:
        """Translational TCP Jacobians ``(n, n_task, dof)`` for ``q`` of shape ``(n, dof)``."""
        ...


@runtime_checkable
class CollisionModel(Protocol):
    """Batched self-collision checking."""

    @property
    def n_pairs(self) -> int:
        """Number of collision pairs that are checked."""
        ...

    def in_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Self-collision flags, shape ``(n,)`` for ``q`` of shape ``(n, dof)``."""
        ...

    def colliding_pairs(self, q: FloatArray) -> list[tuple[str, str]]:
        """Names of the colliding geometry pairs at one configuration ``q`` of shape ``(dof,)``."""
        ...


@dataclass(frozen=True)
class RobotSpec:
    """How to rebuild a robot: a built-in name or a URDF/SRDF pair, plus the reduction choices.

    Attributes
    ----------
    name : str
        Built-in name (``planar3``, ``panda4``, ``panda7``) or a user label for a URDF robot.
    kind : str
        ``"builtin"`` or ``"urdf"``.
    urdf : str or None
        Path to the URDF file (``kind == "urdf"`` only).
    srdf : str or None
        Path to the SRDF file giving disabled collision pairs and the default pose.
    tcp_frame : str or None
        TCP frame name; ``None`` means the built-in default.
    locked : tuple of (str, float)
        Joints locked at fixed values, in the URDF's joint order. Empty means the default.
    params : tuple of (str, float)
        Extra numeric parameters of a built-in (e.g. planar link lengths), sorted by name.
    """

    name: str
    kind: str = "builtin"
    urdf: str | None = None
    srdf: str | None = None
    tcp_frame: str | None = None
    locked: tuple[tuple[str, float], ...] = ()
    params: tuple[tuple[str, float], ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable form (used by the map file)."""
        return {
            "name": self.name,
            "kind": self.kind,
            "urdf": self.urdf,
            "srdf": self.srdf,
            "tcp_frame": self.tcp_frame,
            "locked": [[k, float(v)] for k, v in self.locked],
            "params": [[k, float(v)] for k, v in self.params],
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> RobotSpec:
        """Inverse of :meth:`to_dict`."""
        return cls(
            name=str(d["name"]),
            kind=str(d.get("kind", "builtin")),
            urdf=d.get("urdf"),
            srdf=d.get("srdf"),
            tcp_frame=d.get("tcp_frame"),
            locked=tuple((str(k), float(v)) for k, v in d.get("locked", [])),
            params=tuple((str(k), float(v)) for k, v in d.get("params", [])),
        )


def _readonly(a: ArrayLike) -> FloatArray:
    arr = np.array(a, dtype=np.float64)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Robot:
    """An immutable manipulator model with batched kinematics and self-collision.

    Attributes
    ----------
    name : str
        Robot name, e.g. ``"panda4"``.
    joint_names : tuple of str
        Names of the active (planned) joints, length ``dof``.
    lower, upper : ndarray of shape (dof,)
        Joint limits in rad (read-only).
    velocity_limits, acceleration_limits : ndarray of shape (dof,)
        Symmetric limits in rad/s and rad/s² used for time parameterization (read-only).
    locked : tuple of (str, float)
        Joints removed from the model and the values they are locked at.
    tcp_frame : str
        Frame whose translational Jacobian defines the manipulability metrics.
    kinematics : Kinematics
        Batched TCP Jacobian back end.
    collision : CollisionModel or None
        Batched self-collision back end; ``None`` means the robot has no collision model (the
        planar arm, as in the paper's planar study) and every configuration is collision-free.
    spec : RobotSpec
        How to rebuild this robot.
    jerk_limits : ndarray of shape (dof,)
        Symmetric jerk limits in rad/s³ (read-only) for jerk-limited trajectories. ``None``
        (default) derives them as ``500 s⁻¹ × acceleration_limits``, the ratio of Franka's
        published Panda limits on every joint.
    """

    name: str
    joint_names: tuple[str, ...]
    lower: FloatArray
    upper: FloatArray
    velocity_limits: FloatArray
    acceleration_limits: FloatArray
    locked: tuple[tuple[str, float], ...]
    tcp_frame: str
    kinematics: Kinematics = field(repr=False)
    collision: CollisionModel | None = field(repr=False)
    spec: RobotSpec = field(repr=False)
    jerk_limits: FloatArray = field(default=None, repr=False)  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        dof = len(self.joint_names)
        if self.jerk_limits is None:
            object.__setattr__(self, "jerk_limits",
                               500.0 * np.asarray(self.acceleration_limits, dtype=np.float64))
        jerk = _readonly(self.jerk_limits)
        if jerk.shape != (dof,) or not np.all(np.isfinite(jerk)) or np.any(jerk <= 0):
            raise InputError(f"robot {self.name!r}: jerk_limits must be {dof} positive values, "
                             f"got {jerk.tolist()}")
        object.__setattr__(self, "jerk_limits", jerk)
        for attr in ("lower", "upper", "velocity_limits", "acceleration_limits"):
            arr = _readonly(getattr(self, attr))
            if arr.shape != (dof,):
                raise InputError(
                    f"robot {self.name!r}: {attr} must have shape ({dof},), got {arr.shape}"
                )
            object.__setattr__(self, attr, arr)
        if not np.all(self.lower < self.upper):
            raise InputError(
                f"robot {self.name!r}: every lower limit must be below its upper limit"
            )
        if np.any(self.velocity_limits <= 0) or np.any(self.acceleration_limits <= 0):
            raise InputError(f"robot {self.name!r}: velocity/acceleration limits must be > 0")

    def __reduce__(self) -> tuple[Any, ...]:
        from tango_planner.robots.registry import load_robot

        return (load_robot, (self.spec,))

    # ------------------------------------------------------------------ basic facts
    @property
    def dof(self) -> int:
        """Number of active joints."""
        return len(self.joint_names)

    @property
    def locked_dict(self) -> dict[str, float]:
        """Locked joints as a ``name -> value`` dict (a fresh copy)."""
        return dict(self.locked)

    @property
    def extent(self) -> FloatArray:
        """``upper - lower``, shape ``(dof,)``."""
        return self.upper - self.lower

    # ------------------------------------------------------------------ validation
    def check_configs(
        self, q: ArrayLike, *, check_limits: bool = True, atol: float = 1e-9
    ) -> FloatArray:
        """Validate configurations and return them as a float array of shape ``(n, dof)``.

        Parameters
        ----------
        q : array_like of shape (dof,) or (n, dof)
            Joint configurations in rad.
        check_limits : bool
            Also require ``lower - atol <= q <= upper + atol``.
        atol : float
            Tolerance on the limits.

        Returns
        -------
        ndarray of shape (n, dof)

        Raises
        ------
        InputError
            Wrong shape, NaN/inf, or outside the joint limits.
        """
        try:
            arr = np.asarray(q, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise InputError(f"robot {self.name!r}: configuration is not numeric ({exc})") from None
        given = arr.shape
        if arr.ndim == 1:
            arr = arr[None, :]
        if arr.ndim != 2 or arr.shape[1] != self.dof:
            got = given[-1] if len(given) >= 1 else 0
            raise InputError(
                f"robot {self.name!r} has {self.dof} joints ({', '.join(self.joint_names)}): "
                f"expected shape ({self.dof},) or (n, {self.dof}), got shape {given} "
                f"({got} value{'s' if got != 1 else ''} per configuration)"
            )
        if not np.all(np.isfinite(arr)):
            bad = int(np.argmax(~np.all(np.isfinite(arr), axis=1)))
            raise InputError(
                f"robot {self.name!r}: configuration {bad} contains NaN or inf: {arr[bad].tolist()}"
            )
        if check_limits:
            below = arr < self.lower - atol
            above = arr > self.upper + atol
            if np.any(below | above):
                i, j = map(int, np.argwhere(below | above)[0])
                raise InputError(
                    f"robot {self.name!r}: joint {self.joint_names[j]} = {arr[i, j]:.6g} rad is "
                    f"outside its limits [{self.lower[j]:.6g}, {self.upper[j]:.6g}]"
                    + (f" (configuration {i})" if arr.shape[0] > 1 else "")
                )
        return arr

    def within_limits(self, q: FloatArray, atol: float = 1e-9) -> NDArray[np.bool_]:
        """Flags ``(n,)``: which configurations of ``q`` ``(n, dof)`` are inside the limits."""
        q = np.atleast_2d(q)
        return np.all((q >= self.lower - atol) & (q <= self.upper + atol), axis=1)

    # ------------------------------------------------------------------ batched back ends
    def jacobian(self, q: FloatArray) -> FloatArray:
        """Translational TCP Jacobians, shape ``(n, n_task, dof)``; no validation (hot path)."""
        return self.kinematics.jacobian(np.atleast_2d(q))

    def tcp_position(self, q: FloatArray) -> FloatArray:
        """TCP positions, shape ``(n, n_task)``; no validation (hot path)."""
        return self.kinematics.tcp_position(np.atleast_2d(q))

    def in_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Self-collision flags, shape ``(n,)``; all ``False`` without a collision model."""
        q = np.atleast_2d(q)
        if self.collision is None:
            return np.zeros(q.shape[0], dtype=bool)
        return self.collision.in_collision(q)

    def colliding_pairs(self, q: FloatArray) -> list[tuple[str, str]]:
        """Colliding geometry pairs at one configuration of shape ``(dof,)``."""
        if self.collision is None:
            return []
        return self.collision.colliding_pairs(np.asarray(q, dtype=np.float64).reshape(-1))

    def describe(self) -> dict[str, Any]:
        """A JSON-serialisable summary (what ``tango robots`` prints)."""
        return {
            "name": self.name,
            "dof": self.dof,
            "joint_names": list(self.joint_names),
            "lower": self.lower.tolist(),
            "upper": self.upper.tolist(),
            "velocity_limits": self.velocity_limits.tolist(),
            "acceleration_limits": self.acceleration_limits.tolist(),
            "jerk_limits": self.jerk_limits.tolist(),
            "locked": dict(self.locked),
            "tcp_frame": self.tcp_frame,
            "self_collision": self.collision is not None,
            "collision_pairs": 0 if self.collision is None else self.collision.n_pairs,
        }
