"""Pose goals: the TCP pose of a configuration, and inverse kinematics seeded from the map.

A pose is the TCP frame (the robot's ``tcp_frame``, ``panda_hand_tcp`` for the Panda) in the
robot's base frame: a position in m and a unit quaternion in the order x, y, z, w (as MoveIt's
``geometry_msgs/Pose`` and the MBM problem files write it). :func:`solve_ik` finds joint
configurations that reach it by multi-start damped least squares on the 6-D pose error, with
pinocchio's forward kinematics and frame Jacobian (``LOCAL_WORLD_ALIGNED``), started from

1. ``regions``: the seeds of the map regions whose TCP pose is nearest to the goal pose (the
   regions are where the planner already knows its way);
2. ``tt``: draws of the map's density ``p_TT`` (a pool drawn once per map, as the build draws
   from it) whose TCP pose is nearest to the goal (TTGO's idea: the density's modes are the
   well-conditioned configurations);
3. ``uniform``: uniform draws inside the joint limits (``rng``).

A converged start becomes a *candidate* only if it is inside the joint limits, free of self- and
world collision and has ``p ≥ τ`` (the map's ``safe_set``, the check every path passes).
When none is, the status names the cause, as a MoveIt user expects: ``unreachable`` (no start
converged to the pose within the tolerances), ``in_collision`` (every pose-reaching
configuration found collides), ``below_tau`` (every collision-free one has ``p < τ``).
"""

from __future__ import annotations

import math
import threading
import time
import weakref
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.robots.robot import Robot
from tango_planner.tt.grid import JointGrid, ReshapeName
from tango_planner.tt.sampling import sample_configs
from tango_planner.tt.tensor_train import TensorTrain

__all__ = ["IK_SOURCES", "IKOptions", "IKResult", "Pose", "PoseKinematics", "pose_kinematics",
           "solve_ik", "warm_ik"]

FloatArray = NDArray[np.float64]

#: The seed sources, in the order they are tried.
IK_SOURCES = ("regions", "tt", "uniform")
#: Weight of the orientation error against the position error when ranking seeds (m per rad).
_RANK_ROT_WEIGHT = 0.2
#: Joints closer than this (∞-norm, rad) are one candidate.
_SAME_CANDIDATE = 1e-3


@dataclass(frozen=True, eq=False)
class Pose:
    """A TCP pose in the robot's base frame.

    Attributes
    ----------
    position : ndarray of shape (3,)
        m.
    quaternion : ndarray of shape (4,)
        Unit quaternion x, y, z, w (normalised on construction; the sign is kept).
    """

    position: FloatArray
    quaternion: FloatArray

    @classmethod
    def parse(cls, value: Any, what: str = "goal_pose") -> Pose:
        """A pose from 7 numbers ``x, y, z, qx, qy, qz, qw`` (a sequence or a comma-separated
        string) or a mapping ``{"position": [x, y, z], "orientation": [qx, qy, qz, qw]}``.

        Raises
        ------
        InputError
            Not 3 + 4 real finite numbers, or a quaternion of zero norm.
        """
        if isinstance(value, Pose):
            return value
        if isinstance(value, Mapping):
            extra = set(value) - {"position", "orientation"}
            if extra or "position" not in value or "orientation" not in value:
                raise InputError(f"{what}: expected an object with the keys 'position' "
                                 f"([x, y, z], m) and 'orientation' ([qx, qy, qz, qw]), got "
                                 f"the keys {sorted(map(str, value))}")
            pos = _reals(value["position"], 3, f"{what}.position", "[x, y, z] in m")
            quat = _reals(value["orientation"], 4, f"{what}.orientation", "[qx, qy, qz, qw]")
        else:
            if isinstance(value, str):
                value = [v.strip() for v in value.split(",")]
            vals = _reals(value, 7, what, "x,y,z,qx,qy,qz,qw (m; quaternion x, y, z, w)")
            pos, quat = vals[:3], vals[3:]
        norm = float(np.linalg.norm(quat))
        if not norm > 1e-9:
            raise InputError(f"{what}: the quaternion [qx, qy, qz, qw] has zero norm; "
                             "hint: the identity orientation is 0,0,0,1")
        return cls(pos, quat / norm)

    @classmethod
    def from_rotation(cls, position: FloatArray, rotation: FloatArray) -> Pose:
        """The pose of a position (3,) and a rotation matrix (3, 3)."""
        import pinocchio as pin

        q = np.array(pin.Quaternion(np.asarray(rotation, dtype=np.float64)).coeffs())
        return cls(np.array(position, dtype=np.float64), q / np.linalg.norm(q))

    @property
    def rotation(self) -> FloatArray:
        """The rotation matrix, shape (3, 3)."""
        x, y, z, w = self.quaternion
        return np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])

    def error(self, other: Pose) -> tuple[float, float]:
        """Position error (m) and orientation error (rad, the angle of ``R_self^T R_other``)."""
        dp = float(np.linalg.norm(other.position - self.position))
        c = abs(float(np.dot(self.quaternion, other.quaternion)))
        return dp, 2.0 * math.acos(min(1.0, c))

    def to_json(self) -> dict[str, list[float]]:
        """``{"position": [x, y, z], "orientation": [qx, qy, qz, qw]}``."""
        return {"position": self.position.tolist(), "orientation": self.quaternion.tolist()}


def _reals(value: Any, n: int, what: str, form: str) -> FloatArray:
    """``value`` as ``n`` finite reals, or an InputError naming what came."""
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence | np.ndarray):
        raise InputError(f"{what}: expected {n} numbers {form}, got {type(value).__name__}")
    items = list(value)
    if len(items) != n:
        raise InputError(f"{what}: expected {n} numbers {form}, got {len(items)}")
    out = np.empty(n)
    for i, v in enumerate(items):
        if isinstance(v, bool) or not isinstance(v, (int, float, str, np.number)):
            raise InputError(f"{what}: entry {i} is {v!r}, not a number")
        try:
            out[i] = float(v)
        except ValueError:
            raise InputError(f"{what}: entry {i} is {v!r}, not a number") from None
    if not np.all(np.isfinite(out)):
        raise InputError(f"{what}: every entry must be finite, got {out.tolist()}")
    return out


class PoseKinematics:
    """The TCP pose and frame Jacobian of a URDF robot (pinocchio, the robot's reduced model).

    Thread-safe: each call uses its own pinocchio ``Data``.

    Raises
    ------
    ConfigError
        The robot has no pinocchio model (the planar arms): pose goals need a URDF robot.
    """

    def __init__(self, robot: Robot) -> None:
        model = getattr(robot.collision, "model", None)
        if model is None or not hasattr(model, "existFrame") or \
                not model.existFrame(robot.tcp_frame) or int(model.nq) != robot.dof:
            raise ConfigError(f"robot {robot.name!r} has no pinocchio model with the TCP frame "
                              f"{robot.tcp_frame!r}; pose goals need a robot built from a URDF "
                              "(not the planar arms; see tango robots) — give a joint goal "
                              "instead")
        import pinocchio as pin

        self._pin = pin
        self.model = model
        self.frame = int(model.getFrameId(robot.tcp_frame))
        self.dof = robot.dof

    def data(self) -> Any:
        """A fresh pinocchio Data (one per thread or query)."""
        return self.model.createData()

    def frame_pose(self, q: FloatArray, data: Any = None) -> tuple[FloatArray, FloatArray]:
        """TCP position (3,) and rotation (3, 3) of ``q`` (dof,)."""
        pin = self._pin
        d = self.data() if data is None else data
        pin.forwardKinematics(self.model, d, q)
        M = pin.updateFramePlacement(self.model, d, self.frame)
        return np.array(M.translation), np.array(M.rotation)

    def pose(self, q: FloatArray) -> Pose:
        """The TCP :class:`Pose` of ``q`` (dof,)."""
        return Pose.from_rotation(*self.frame_pose(np.asarray(q, dtype=np.float64)))

    def poses(self, Q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Positions (n, 3) and rotations (n, 3, 3) of configurations ``Q`` (n, dof)."""
        d = self.data()
        P = np.empty((Q.shape[0], 3))
        R = np.empty((Q.shape[0], 3, 3))
        for i, q in enumerate(Q):
            P[i], R[i] = self.frame_pose(q, d)
        return P, R

    def tool_frame(self, q: FloatArray, data: Any = None
                   ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(position (3,), tool z axis (3,), Jacobian (6, dof))`` (world-aligned), the
        signature of :meth:`SerialChainKinematics.tool_frame
        <tango_planner.robots.kinematics.SerialChainKinematics.tool_frame>` with the TCP
        frame's own z axis."""
        pin = self._pin
        d = self.data() if data is None else data
        J = pin.computeFrameJacobian(self.model, d, q, self.frame, pin.LOCAL_WORLD_ALIGNED)
        M = d.oMf[self.frame]
        return np.array(M.translation), np.array(M.rotation[:, 2]), np.array(J)

    def pose_error(self, q: FloatArray, target: Pose, data: Any) -> FloatArray:
        """The 6-D error ``[p* − p, log(R* Rᵀ)]`` (world frame) of ``q`` (dof,)."""
        p, R = self.frame_pose(q, data)
        return np.concatenate([target.position - p,
                               np.array(self._pin.log3(target.rotation @ R.T))])


_KIN_CACHE: weakref.WeakKeyDictionary[Any, PoseKinematics] = weakref.WeakKeyDictionary()
_MAP_CACHE: weakref.WeakKeyDictionary[CSpaceMap, dict[Any, Any]] = weakref.WeakKeyDictionary()
_CACHE_LOCK = threading.Lock()


def pose_kinematics(robot: Robot) -> PoseKinematics:
    """The robot's :class:`PoseKinematics` (made once per collision model)."""
    key = robot.collision if robot.collision is not None else robot
    with _CACHE_LOCK:
        kin = _KIN_CACHE.get(key)
        if kin is None:
            kin = PoseKinematics(robot)
            _KIN_CACHE[key] = kin
    return kin


@dataclass(frozen=True)
class IKOptions:
    """Options of :func:`solve_ik`.

    Attributes
    ----------
    position_tolerance : float
        m (default 1 mm).
    orientation_tolerance : float
        rad (default 0.5°).
    sources : tuple of str
        Seed sources in the order tried (:data:`IK_SOURCES`).
    n_region_seeds, n_tt_seeds, n_uniform : int
        Starts per source.
    tt_pool : int
        Draws of ``p_TT`` per map (drawn once, with ``pool_seed``), from which the ones nearest
        in TCP pose are the ``tt`` starts.
    pool_seed : int
    max_candidates : int
        Stop after this many distinct safe candidates.
    max_iterations : int
        Damped least-squares iterations per start.
    damping : float
        λ of the step ``Jᵀ (J Jᵀ + λ² I)⁻¹ e``.
    """

    position_tolerance: float = 1e-3
    orientation_tolerance: float = math.radians(0.5)
    sources: tuple[str, ...] = IK_SOURCES
    n_region_seeds: int = 8
    n_tt_seeds: int = 8
    n_uniform: int = 24
    tt_pool: int = 20000
    pool_seed: int = 0
    max_candidates: int = 6
    max_iterations: int = 60
    damping: float = 0.01

    def __post_init__(self) -> None:
        for name in ("position_tolerance", "orientation_tolerance", "damping"):
            v = getattr(self, name)
            if isinstance(v, bool) or not (isinstance(v, (int, float)) and v > 0 and
                                           math.isfinite(v)):
                raise ConfigError(f"IKOptions.{name} must be a finite number > 0, got {v!r}")
        for name in ("n_region_seeds", "n_tt_seeds", "n_uniform", "tt_pool", "max_candidates",
                     "max_iterations"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < (1 if name in (
                    "max_candidates", "max_iterations") else 0):
                raise ConfigError(f"IKOptions.{name} must be an int ≥ 0 (≥ 1 for "
                                  f"max_candidates, max_iterations), got {v!r}")
        bad = [s for s in self.sources if s not in IK_SOURCES]
        if bad or not self.sources:
            raise ConfigError(f"IKOptions.sources must be a non-empty subset of {IK_SOURCES}, "
                              f"got {self.sources!r}")


@dataclass(frozen=True, eq=False)
class IKResult:
    """The candidates of :func:`solve_ik`.

    Attributes
    ----------
    success : bool
        At least one candidate.
    status : str
        ``solved``, ``unreachable``, ``in_collision`` or ``below_tau``.
    message : str
    candidates : ndarray of shape (k, dof)
        Distinct safe configurations reaching the pose, in the order found (``[0]`` is the
        first IK solution).
    p : ndarray of shape (k,)
        True density of each candidate.
    sources : tuple of str
        The seed source of each candidate.
    position_errors, orientation_errors : ndarray of shape (k,)
        m and rad.
    n_starts, n_converged : int
        Starts tried; starts that reached the pose (safe or not).
    time_s : float
    """

    success: bool
    status: str
    message: str
    candidates: FloatArray
    p: FloatArray
    sources: tuple[str, ...]
    position_errors: FloatArray
    orientation_errors: FloatArray
    n_starts: int
    n_converged: int
    time_s: float
    counts: dict[str, int] = field(default_factory=dict)


def _map_cache(m: CSpaceMap, kin: PoseKinematics, opts: IKOptions) -> dict[Any, Any]:
    """Per map: the region seeds and their TCP poses; the ``p_TT`` pool and its TCP poses
    (drawn on first use)."""
    with _CACHE_LOCK:
        c = _MAP_CACHE.get(m)
        if c is None:
            c = {}
            _MAP_CACHE[m] = c
    if "seeds" not in c:
        seeds = np.array([r.seed for r in m.regions], dtype=np.float64).reshape(-1, m.robot.dof)
        c["seeds"] = (seeds, *kin.poses(seeds))
    key = ("tt", opts.tt_pool, opts.pool_seed)
    if "tt" in opts.sources and key not in c:
        # the map's grid (its options are resolved and its reshape checked on load)
        grid = JointGrid(m.robot.lower, m.robot.upper, bins=m.bins,
                         reshape=cast(ReshapeName, m.reshape))
        pool = sample_configs(TensorTrain(m.tt_cores), grid, opts.tt_pool,
                              np.random.default_rng(opts.pool_seed))
        c[key] = (pool, *kin.poses(pool))
    return c


def _nearest(pool: tuple[FloatArray, FloatArray, FloatArray], target: Pose, k: int
             ) -> FloatArray:
    """The ``k`` configurations of ``pool = (Q, P, R)`` (configurations, TCP positions and
    rotations) whose TCP pose is nearest to ``target``."""
    Q, P, R = pool
    if k == 0 or Q.shape[0] == 0:
        return Q[:0]
    dp = np.linalg.norm(P - target.position, axis=1)
    tr = np.einsum("nij,ij->n", R, target.rotation)
    ang = np.arccos(np.clip((tr - 1.0) / 2.0, -1.0, 1.0))
    score = dp + _RANK_ROT_WEIGHT * ang
    if k < score.size:
        part = np.argpartition(score, k - 1)[:k]
        return Q[part[np.argsort(score[part], kind="stable")]]
    return Q[np.argsort(score, kind="stable")]


#: A start still this far from the pose (m, rad) after ``_GIVE_UP_AT`` iterations is abandoned.
_GIVE_UP = (0.02, 0.2)
_GIVE_UP_AT = 20


def _dls(kin: PoseKinematics, q0: FloatArray, target: Pose, lower: FloatArray,
         upper: FloatArray, opts: IKOptions, data: Any) -> tuple[FloatArray, float, float]:
    """Damped least squares from ``q0``: the last iterate and its position (m) and
    orientation (rad) errors. One pinocchio call per iteration (the frame Jacobian also
    places the frame)."""
    pin = kin._pin
    model, fid = kin.model, kin.frame
    world = pin.LOCAL_WORLD_ALIGNED
    q = np.clip(np.array(q0, dtype=np.float64), lower, upper)
    lam2 = opts.damping**2 * np.eye(6)
    p_t, R_t = target.position, target.rotation
    tol_p, tol_r = 0.1 * opts.position_tolerance, 0.1 * opts.orientation_tolerance
    e = np.empty(6)
    ep = er = math.inf
    for it in range(opts.max_iterations + 1):
        J = pin.computeFrameJacobian(model, data, q, fid, world)
        M = data.oMf[fid]
        e[:3] = p_t - M.translation
        e[3:] = pin.log3(R_t @ M.rotation.T)
        ep, er = math.sqrt(float(e[:3] @ e[:3])), math.sqrt(float(e[3:] @ e[3:]))
        if (ep < tol_p and er < tol_r) or it == opts.max_iterations or (
                it == _GIVE_UP_AT and (ep > _GIVE_UP[0] or er > _GIVE_UP[1])):
            break
        dq = J.T @ np.linalg.solve(J @ J.T + lam2, e)
        # joints at a limit that the step pushes outwards are frozen and the step solved again
        # without them (a clipped step would otherwise stall against the limit)
        out = ((q <= lower) & (dq < 0)) | ((q >= upper) & (dq > 0))
        if out.any():
            J = J * ~out
            dq = J.T @ np.linalg.solve(J @ J.T + lam2, e)
        big = float(np.max(np.abs(dq)))
        if big > 0.5:
            dq *= 0.5 / big
        q = np.minimum(np.maximum(q + dq, lower), upper)
    return q, ep, er


def _starts(m: CSpaceMap, kin: PoseKinematics, target: Pose, opts: IKOptions,
            rng: np.random.Generator) -> list[tuple[str, FloatArray]]:
    """The starts of every source, in order."""
    cache = _map_cache(m, kin, opts)
    robot = m.robot
    out: list[tuple[str, FloatArray]] = []
    for src in opts.sources:
        if src == "regions":
            Q = _nearest(cache["seeds"], target, opts.n_region_seeds)
        elif src == "tt":
            Q = _nearest(cache[("tt", opts.tt_pool, opts.pool_seed)], target, opts.n_tt_seeds)
        else:
            Q = rng.uniform(robot.lower, robot.upper, size=(opts.n_uniform, robot.dof))
        out.extend((src, q) for q in Q)
    return out


def solve_ik(cspace_map: CSpaceMap, pose: Pose | Any, options: IKOptions | None = None,
             rng: np.random.Generator | int | None = 0) -> IKResult:
    """Safe joint configurations of the map's robot whose TCP reaches ``pose``.

    Parameters
    ----------
    cspace_map : CSpaceMap
        Its robot (with its scene) and safe set decide which candidates are kept.
    pose : Pose or value accepted by :meth:`Pose.parse`
    options : IKOptions, optional
    rng : Generator, int or None
        Of the uniform starts.

    Returns
    -------
    IKResult
        Never raises for an unreachable pose (a status).

    Raises
    ------
    InputError
        A malformed pose.
    ConfigError
        The robot has no pinocchio model.
    """
    t0 = time.perf_counter()
    opts = options or IKOptions()
    target = Pose.parse(pose)
    m = cspace_map
    robot = m.robot
    kin = pose_kinematics(robot)
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    data = kin.data()
    kept: list[FloatArray] = []
    info: list[tuple[str, float, float, float]] = []
    counts = {"converged": 0, "in_collision": 0, "below_tau": 0, "duplicate": 0}
    starts = _starts(m, kin, target, opts, gen)
    n_tried = 0
    for src, q0 in starts:
        if len(kept) >= opts.max_candidates:
            break
        n_tried += 1
        q, ep, er = _dls(kin, q0, target, robot.lower, robot.upper, opts, data)
        if not (ep <= opts.position_tolerance and er <= opts.orientation_tolerance):
            continue
        counts["converged"] += 1
        if any(float(np.max(np.abs(q - k))) < _SAME_CANDIDATE for k in kept):
            counts["duplicate"] += 1
            continue
        rep = m.safe_set.classify(q[None])
        if rep.collides[0] or rep.world_collides[0]:
            counts["in_collision"] += 1
        elif not rep.safe[0]:
            counts["below_tau"] += 1
        else:
            kept.append(q)
            info.append((src, float(rep.p[0]), ep, er))
    return _ik_result(kept, info, counts, n_tried, m.safe_set.tau, opts,
                      time.perf_counter() - t0, robot.dof)


def _ik_result(kept: list[FloatArray], info: list[tuple[str, float, float, float]],
               counts: dict[str, int], n_tried: int, tau: float, opts: IKOptions,
               time_s: float, dof: int) -> IKResult:
    """The IKResult and its status and message."""
    n_conv = counts["converged"]
    tol = (f"{opts.position_tolerance * 1e3:.3g} mm and "
           f"{math.degrees(opts.orientation_tolerance):.3g}°")
    if kept:
        status = "solved"
        msg = f"{len(kept)} IK candidates ({n_tried} starts, {n_conv} converged)"
    elif n_conv == 0:
        status = "unreachable"
        msg = (f"goal pose unreachable: none of {n_tried} IK starts reached it within {tol} "
               "(outside the workspace, or beyond the joint limits)")
    elif counts["in_collision"] >= counts["below_tau"]:
        status = "in_collision"
        msg = (f"goal pose in collision: every one of the {n_conv - counts['duplicate']} "
               f"distinct configurations reaching it collides (self or scene) or has p < τ "
               f"({counts['in_collision']} collide)")
    else:
        status = "below_tau"
        msg = (f"goal pose below τ: the {n_conv - counts['duplicate']} distinct "
               f"configurations reaching it have p < τ = {tau:.4g} or collide "
               f"({counts['below_tau']} below τ): too close to a singularity or a limit")
    return IKResult(
        success=bool(kept), status=status, message=msg,
        candidates=np.array(kept, dtype=np.float64).reshape(-1, dof),
        p=np.array([i[1] for i in info]), sources=tuple(i[0] for i in info),
        position_errors=np.array([i[2] for i in info]),
        orientation_errors=np.array([i[3] for i in info]), n_starts=n_tried,
        n_converged=n_conv, time_s=time_s, counts=counts)


def warm_ik(cspace_map: CSpaceMap, options: IKOptions | None = None) -> bool:
    """Make the map's IK caches (region seeds' TCP poses, the ``p_TT`` pool and its poses) now,
    so that the first pose query does not pay for them; False for a robot without a pinocchio
    model (no pose goals)."""
    try:
        kin = pose_kinematics(cspace_map.robot)
    except ConfigError:
        return False
    _map_cache(cspace_map, kin, options or IKOptions())
    return True
