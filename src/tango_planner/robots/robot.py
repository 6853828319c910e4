"""The :class:`Robot` type: an immutable description of a (possibly reduced) serial manipulator.

A robot bundles its joint limits, velocity and acceleration limits, the joints locked at fixed
values, the tool-centre-point (TCP) frame, and two batched back ends:

* a :class:`Kinematics` back end giving translational TCP Jacobians for ``(n, dof)`` arrays;
* an optional :class:`CollisionModel` back end giving self-collision flags for ``(n, dof)`` arrays.

A robot is rebuilt from its :class:`RobotSpec` (what a map file stores) with
:func:`tango_planner.robots.load_robot`; pickling a robot (for a process pool) sends only the spec
(the pickle reducer is registered by :mod:`tango_planner.robots.registry`, which can import the
constructors without a cycle).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.scenes.scene import Scene

__all__ = ["BatchedCheck", "CollisionModel", "Kinematics", "Robot", "RobotSpec",
           "WorldCollisionModel"]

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
class BatchedCheck(Protocol):
    """Batched collision checking over a set of geometry pairs (what both back ends share)."""

    @property
    def n_pairs(self) -> int:
        """Number of geometry pairs that are checked."""
        ...

    def in_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Collision flags, shape ``(n,)`` for ``q`` of shape ``(n, dof)``."""
        ...


@runtime_checkable
class CollisionModel(BatchedCheck, Protocol):
    """Batched self-collision checking (pairs of the robot's own geometries)."""

    def colliding_pairs(self, q: FloatArray) -> list[tuple[str, str]]:
        """Names of the colliding geometry pairs at one configuration ``q`` of shape ``(dof,)``."""
        ...


@runtime_checkable
class WorldCollisionModel(BatchedCheck, Protocol):
    """Batched collision of the robot with the obstacles of a scene (pairs: robot geometry,
    scene object)."""

    def colliding_objects(self, q: FloatArray) -> list[tuple[str, str]]:
        """``(robot geometry, scene object)`` pairs in contact at one ``q`` of shape ``(dof,)``."""
        ...


def _spec_str(d: Mapping[str, Any], key: str, *, optional: bool) -> str | None:
    value = d.get(key)
    if value is None and optional:
        return None
    if not isinstance(value, str) or not value or len(value) > 4096:
        raise ConfigError(f"robot spec: {key!r} must be a non-empty string"
                          + (" or null" if optional else "") + f", got {value!r:.80}")
    return value


def _spec_pairs(d: Mapping[str, Any], key: str) -> tuple[tuple[str, float], ...]:
    value = d.get(key, [])
    if not isinstance(value, list):
        raise ConfigError(f"robot spec: {key!r} must be a list of [name, number] pairs")
    out: list[tuple[str, float]] = []
    for item in value:
        if (not isinstance(item, list) or len(item) != 2 or not isinstance(item[0], str)
                or isinstance(item[1], bool) or not isinstance(item[1], (int, float))
                or not np.isfinite(item[1])):
            raise ConfigError(
                f"robot spec: {key!r} must be a list of [name, finite number] pairs, got "
                f"{item!r:.80}"
            )
        out.append((item[0], float(item[1])))
    return tuple(out)


@dataclass(frozen=True)
class RobotSpec:
    """How to rebuild a robot: a built-in name or a URDF/SRDF pair, plus the reduction choices.

    Attributes
    ----------
    name : str
        Built-in name (``planar3``, ``panda4``, ``panda7``) or a user label for a URDF robot.
    kind : str
        ``"builtin"``, ``"planar"`` or ``"urdf"``.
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
    fingerprints : tuple of (str, str)
        SHA-256 (hex) of the files the robot was built from, by role: ``"urdf"``, ``"srdf"``
        and ``"collision_meshes"`` (one digest over the collision mesh files in model order).
        Set by :func:`~tango_planner.robots.load_urdf_robot` (also for the built-in Pandas,
        which come from example-robot-data) and checked by
        :func:`~tango_planner.robots.load_robot`: a robot whose files changed since the
        fingerprint was taken is refused. Empty = not checked (a hand-written spec).
    scene : Scene or None
        Obstacles in the robot's base frame (:meth:`Robot.with_scene`); ``None`` = none. Stored
        whole (meshes embedded) by :meth:`to_dict`, so a map or a pickled robot carries it.

    Notes
    -----
    Fingerprint, not embed: a URDF references its meshes (``package://`` URIs) and the SRDF, so
    embedding the URDF text alone would not make a map self-contained, and embedding every
    mesh would make small maps megabytes large and still depend on pinocchio resolving paths.
    Fingerprinting records exactly which bytes the map was built from and refuses to pair the
    map with other bytes (e.g. an edited URDF or another example-robot-data version).
    """

    name: str
    kind: str = "builtin"
    urdf: str | None = None
    srdf: str | None = None
    tcp_frame: str | None = None
    locked: tuple[tuple[str, float], ...] = ()
    params: tuple[tuple[str, float], ...] = ()
    fingerprints: tuple[tuple[str, str], ...] = ()
    scene: Scene | None = None

    @property
    def without_scene(self) -> RobotSpec:
        """This spec without its scene (the robot the scene is added to)."""
        return replace(self, scene=None) if self.scene is not None else self

    @property
    def unchecked(self) -> RobotSpec:
        """This spec without fingerprints (what identifies the robot's construction)."""
        return replace(self, fingerprints=()) if self.fingerprints else self

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable form (used by the map file); ``"scene"`` only when there is one."""
        out: dict[str, Any] = {
            "name": self.name,
            "kind": self.kind,
            "urdf": self.urdf,
            "srdf": self.srdf,
            "tcp_frame": self.tcp_frame,
            "locked": [[k, float(v)] for k, v in self.locked],
            "params": [[k, float(v)] for k, v in self.params],
            "fingerprints": dict(self.fingerprints),
        }
        if self.scene is not None:
            out["scene"] = self.scene.to_dict()
        return out

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> RobotSpec:
        """Inverse of :meth:`to_dict`, with every field's type checked (the input is untrusted).

        Raises
        ------
        ConfigError
            A field is missing or of the wrong type, or a bad scene (e.g. its recorded
            fingerprint does not match its content).
        """
        if not isinstance(d, Mapping):
            raise ConfigError(f"robot spec must be an object, got {type(d).__name__}")
        unknown = set(d) - {"name", "kind", "urdf", "srdf", "tcp_frame", "locked", "params",
                            "fingerprints", "scene"}
        if unknown:
            raise ConfigError(f"robot spec has unknown key(s) {', '.join(sorted(unknown))}")
        fps = d.get("fingerprints", {})
        if not isinstance(fps, Mapping) or not all(
            isinstance(k, str) and isinstance(v, str) and len(v) == 64
            and all(c in "0123456789abcdef" for c in v)
            for k, v in fps.items()
        ):
            raise ConfigError("robot spec: 'fingerprints' must map file roles to SHA-256 hex")
        name = _spec_str(d, "name", optional=False)
        kind = _spec_str(d, "kind", optional=True) or "builtin"
        assert name is not None
        scene = None
        if d.get("scene") is not None:
            raw = d["scene"]
            if not isinstance(raw, Mapping) or "fingerprint" not in raw:
                raise ConfigError("robot spec: 'scene' must be a scene object with its "
                                  "fingerprint")
            try:
                scene = Scene.from_dict(raw)
            except InputError as exc:
                raise ConfigError(f"robot spec: {exc}") from None
        return cls(
            name=name,
            kind=kind,
            urdf=_spec_str(d, "urdf", optional=True),
            srdf=_spec_str(d, "srdf", optional=True),
            tcp_frame=_spec_str(d, "tcp_frame", optional=True),
            locked=_spec_pairs(d, "locked"),
            params=_spec_pairs(d, "params"),
            fingerprints=tuple(sorted((str(k), str(v)) for k, v in fps.items())),
            scene=scene,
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
    world : WorldCollisionModel or None
        Batched collision with the obstacles of ``spec.scene`` (set by :meth:`with_scene`);
        ``None`` without a scene.

    Notes
    -----
    :meth:`in_collision` is *any* collision: self-collision or collision with the scene.

    A robot is shareable (across threads, sessions and maps;
    :func:`~tango_planner.robots.load_robot` hands out one robot per spec): as pinocchio's
    ``Model``, it holds no per-call state. The
    scratch of a check (pinocchio ``Data``/``GeometryData``, the parallel ``GeometryPool``) is
    made per thread by the collision back ends
    (:class:`~tango_planner.robots.collision.BatchedCollisionCheck`).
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
    world: WorldCollisionModel | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        dof = len(self.joint_names)
        if (self.world is None) != (self.spec.scene is None):
            raise InputError(f"robot {self.name!r}: a world collision model goes with a scene "
                             "in the spec (use Robot.with_scene)")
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
    def _as_real_array(self, q: ArrayLike, what: str) -> FloatArray:
        """``q`` as a float64 array, refusing bool, complex, object and string data."""
        if isinstance(q, (bool, np.bool_)):
            raise InputError(f"robot {self.name!r}: {what} is not numeric: got a boolean")
        if isinstance(q, (list, tuple)):
            try:
                items = np.asarray(q, dtype=object).reshape(-1)
            except (TypeError, ValueError):
                items = np.zeros(0, dtype=object)
            if any(isinstance(x, (bool, np.bool_)) for x in items):
                raise InputError(
                    f"robot {self.name!r}: {what} is not numeric: real numbers expected, got "
                    "booleans"
                )
        try:
            raw = np.asarray(q)
        except (TypeError, ValueError) as exc:
            raise InputError(
                f"robot {self.name!r}: {what} is not a numeric array ({exc})"
            ) from None
        if raw.dtype.kind not in "iuf":
            kind = {"b": "booleans", "c": "complex numbers", "O": "Python objects",
                    "U": "strings", "S": "bytes", "M": "datetimes", "m": "timedeltas",
                    "V": "structured values"}.get(raw.dtype.kind, f"dtype {raw.dtype}")
            raise InputError(
                f"robot {self.name!r}: {what} is not numeric: real numbers (int or float) "
                f"expected, got {kind} (dtype {raw.dtype})"
            )
        return np.asarray(raw, dtype=np.float64)

    def _check_values(self, arr: FloatArray, what: str, check_limits: bool, atol: float) -> None:
        if not np.all(np.isfinite(arr)):
            bad = int(np.argmax(~np.all(np.isfinite(arr), axis=1)))
            raise InputError(
                f"robot {self.name!r}: {what}"
                + (f" {bad}" if arr.shape[0] > 1 else "")
                + f" contains NaN or inf: {arr[bad].tolist()}"
            )
        if check_limits:
            below = arr < self.lower - atol
            above = arr > self.upper + atol
            if np.any(below | above):
                i, j = map(int, np.argwhere(below | above)[0])
                raise InputError(
                    f"robot {self.name!r}: joint {self.joint_names[j]} = {arr[i, j]:.6g} rad is "
                    f"outside its limits [{self.lower[j]:.6g}, {self.upper[j]:.6g}]"
                    + (f" ({what} {i})" if arr.shape[0] > 1 else f" ({what})")
                )

    def check_configs(
        self, q: ArrayLike, *, check_limits: bool = True, atol: float = 1e-9
    ) -> FloatArray:
        """Validate configurations and return them as a float array of shape ``(n, dof)``.

        Parameters
        ----------
        q : array_like of shape (dof,) or (n, dof)
            Joint configurations in rad: real numbers (int or float; not bool, complex, object
            or string), finite.
        check_limits : bool
            Also require ``lower - atol <= q <= upper + atol``.
        atol : float
            Tolerance on the limits.

        Returns
        -------
        ndarray of shape (n, dof)
            A new float64 array (``n = 1`` for a single configuration).

        Raises
        ------
        InputError
            Wrong shape, non-real dtype (bool, complex, object, string), NaN/inf, or outside
            the joint limits; the message names the robot, the expected shape and what came.
        """
        arr = self._as_real_array(q, "configuration")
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
        arr = np.array(arr, dtype=np.float64)
        self._check_values(arr, "configuration", check_limits, atol)
        return arr

    def check_config(
        self, q: ArrayLike, *, what: str = "configuration", check_limits: bool = True,
        atol: float = 1e-9,
    ) -> FloatArray:
        """Validate ONE configuration and return it as a float array of shape ``(dof,)``.

        Parameters
        ----------
        q : array_like of shape (dof,)
            One joint configuration in rad (real, finite). A batch ``(n, dof)`` is refused,
            also for ``n = 1``: a single configuration is expected.
        what : str
            Name used in messages (e.g. ``"start"``).
        check_limits : bool
            Also require ``lower - atol <= q <= upper + atol``.
        atol : float
            Tolerance on the limits.

        Returns
        -------
        ndarray of shape (dof,)

        Raises
        ------
        InputError
            Not of shape ``(dof,)``, non-real dtype, NaN/inf, or outside the joint limits.
        """
        arr = self._as_real_array(q, what)
        if arr.shape != (self.dof,):
            raise InputError(
                f"robot {self.name!r} has {self.dof} joints ({', '.join(self.joint_names)}): "
                f"{what}: expected shape ({self.dof},) (one configuration), got shape "
                f"{arr.shape}"
            )
        out = np.array(arr, dtype=np.float64)
        self._check_values(out[None, :], what, check_limits, atol)
        return out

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

    @property
    def scene(self) -> Scene | None:
        """The obstacles this robot is checked against (``None``: none)."""
        return self.spec.scene

    @property
    def base_frame(self) -> str | None:
        """The frame scene poses are given in (the root link, e.g. ``panda_link0``); ``None``
        for a robot without collision geometry."""
        frame = getattr(self.collision, "base_frame", None)
        return frame if isinstance(frame, str) else None

    @property
    def has_collision_checks(self) -> bool:
        """Whether :meth:`in_collision` can ever be ``True`` (self or world model present)."""
        return self.collision is not None or self.world is not None

    def with_scene(self, scene: Scene | None) -> Robot:
        """This robot checked against ``scene`` (replacing any scene it had).

        The new robot's :meth:`in_collision` is self-collision OR collision of the robot's
        collision geometry with the scene's objects (exact, coal; see
        :mod:`tango_planner.robots.world`), its spec carries the scene (so it pickles to
        workers and the map fingerprint changes with it). ``None`` removes the scene.

        Parameters
        ----------
        scene : Scene or None
            Obstacles in the robot's base frame.

        Returns
        -------
        Robot

        Raises
        ------
        ConfigError
            The robot has no collision geometry (the planar arms: their links are lines in a
            plane, without a 3-D body to check against obstacles).
        InputError
            ``scene`` is not a Scene.

        Notes
        -----
        Every movable collision geometry of the robot is checked against every object
        (MoveIt's allowed-collision matrix in a planning-scene file is not read). Geometries
        fixed to the base are not checked: their contact with the scene is the same for every
        configuration (a table the robot stands on touches its base); such contacts are listed
        in ``robot.world.base_contacts``. The built-in ``panda4``
        and ``panda7`` lock both finger joints at 0 m (fingers closed, touching): a grasp pose
        whose object sits between open fingers (MotionBenchMaker's ``cage`` goals) collides
        with the closed fingers. For another opening, load the arm with
        :func:`~tango_planner.robots.urdf.load_urdf_robot` and lock ``panda_finger_joint1`` /
        ``panda_finger_joint2`` at the wanted value (0.04 m = fully open).
        """
        if scene is None:
            if self.spec.scene is None:
                return self
            return replace(self, world=None, spec=self.spec.without_scene)
        if not isinstance(scene, Scene):
            raise InputError(f"with_scene expects a Scene, got {type(scene).__name__}")
        from tango_planner.robots.collision import PinocchioCollision
        from tango_planner.robots.world import WorldCollision

        coll = self.collision
        if not isinstance(coll, PinocchioCollision):
            raise ConfigError(
                f"robot {self.name!r} has no collision geometry, so it cannot be checked "
                "against a scene; scenes need a robot with collision meshes (panda4, panda7, "
                "ur5 or a URDF robot)"
            )
        world = WorldCollision(coll, scene, n_threads=coll.n_threads)
        return replace(self, world=world, spec=replace(self.spec, scene=scene))

    def self_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Self-collision flags, shape ``(n,)``; all ``False`` without a collision model."""
        q = np.atleast_2d(q)
        if self.collision is None:
            return np.zeros(q.shape[0], dtype=bool)
        return self.collision.in_collision(q)

    def world_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Collision with the scene, shape ``(n,)``; all ``False`` without a scene."""
        q = np.atleast_2d(q)
        if self.world is None:
            return np.zeros(q.shape[0], dtype=bool)
        return self.world.in_collision(q)

    def in_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Any collision (self or with the scene), shape ``(n,)``; no validation (hot path).

        The scene is checked only for configurations free of self-collision.
        """
        q = np.atleast_2d(q)
        out = self.self_collision(q)
        if self.world is not None:
            free = np.flatnonzero(~out)
            if free.size:
                out[free] = self.world.in_collision(q[free])
        return out

    def colliding_pairs(self, q: FloatArray) -> list[tuple[str, str]]:
        """Colliding pairs at one configuration of shape ``(dof,)``.

        Self-collision pairs ``(geometry, geometry)`` first, then world pairs
        ``(robot geometry, "scene:<object name>")``.
        """
        qv = np.asarray(q, dtype=np.float64).reshape(-1)
        out = [] if self.collision is None else self.collision.colliding_pairs(qv)
        if self.world is not None:
            out += [(g, f"scene:{o}") for g, o in self.world.colliding_objects(qv)]
        return out

    def colliding_objects(self, q: FloatArray) -> list[str]:
        """Names of the scene objects the robot touches at one ``q`` of shape ``(dof,)``."""
        if self.world is None:
            return []
        hits = self.world.colliding_objects(np.asarray(q, dtype=np.float64).reshape(-1))
        return list(dict.fromkeys(o for _, o in hits))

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
            "scene": None if self.scene is None else self.scene.summary(),
        }
