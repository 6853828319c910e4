"""Time parameterization of a verified polyline within velocity, acceleration (and jerk) limits.

Three choices, all rest to rest, all time-optimal for their geometric path:

* ``method="jerk"`` (what a controller needs): the polyline **exactly**, at rest at every vertex,
  each segment timed by Ruckig's jerk-limited profile (:mod:`tango_planner.planning.execution`);
  needs ``TrajectoryOptions.jerk_limits``. The result carries its analytic
  :class:`~tango_planner.planning.execution.JerkLimitedProfile` (``Trajectory.profile``), which
  :meth:`Trajectory.sample` evaluates at any times (e.g. uniformly at a controller's rate).

* ``method="stop"`` (default, exact): the trajectory follows the polyline **exactly** and stops
  at every vertex (a polyline corner cannot be passed at non-zero speed with finite
  acceleration). On one straight segment the time-optimal profile under box limits is a
  trapezoid (or triangle) in the arc length ``s`` with ``ṡ ≤ min_i v_i/|u_i|`` and
  ``|s̈| ≤ min_i a_i/|u_i|`` (``u`` the unit direction); this is exactly what TOPPRA computes on
  a straight line (checked in the tests), in closed form and with no grid error.
* ``method="blend"`` (optional, faster): each corner is replaced by a quadratic Bézier arc
  inside one convex region that contains the corner (the arc lies in the triangle
  ``(x − δ u_in, x, x + δ u_out)``, and ``δ`` is the largest value for which both ends are in that
  region, found by exact ray casts, capped at half of each adjacent segment and at
  ``blend_max``). Safety is inherited from the region, *not* from the verified polyline, so the
  trajectory samples must be verified again (:func:`~tango_planner.planning.verify.verify_path`
  on ``Trajectory.positions``). Corners with no room (``δ`` below ``min_blend``) are stops.
  The path is C¹ (unit-speed parameterization across pieces) and is retimed with TOPPRA
  (``n_gridpoints`` grid, piece boundaries added to the grid).

TOPPRA enforces the acceleration limits only at its grid points (they can be exceeded between
them), so the result is post-checked at every output sample and the time axis is stretched
uniformly by
``c = max(1, max v/v_max, √(max a/a_max))`` when a limit is exceeded; the reported
``max_vel_ratio`` / ``max_acc_ratio`` are the sampled maxima after that scaling (≤ 1 + 1e-9).

Speed: ``TrajectoryOptions.speed`` in (0, 1] multiplies the velocity, acceleration and jerk
limits together for every method. The default, :data:`DEFAULT_SPEED` = 0.5, is the one place
every entry point (``plan()``, ``Planner``, ``tango plan``, batches, the server) takes its speed
from: Franka's published limits (e.g. 15 rad/s² and 7500 rad/s³ on joint 1) are the largest the
controller accepts, and a motion planned exactly at them faults a real arm on the first tracking
error, so half of them is the default (MoveIt's default scaling factors are 0.1, its users
raise them; ``speed=1.0`` is still allowed). The studies that compare timings at the robot's
limits pass ``speed=1.0`` explicitly.

Samples: the output is sampled in path position with at most ``max_step`` (rad, ∞-norm and
2-norm) between consecutive positions; each position is exactly on the geometric path.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.execution import JerkLimitedProfile, jerk_limited_profile
from tango_planner.planning.verify import PathCheck, verify_path
from tango_planner.regions.polytope import Polytope

__all__ = ["DEFAULT_SPEED", "Trajectory", "TrajectoryOptions", "time_parameterize",
           "verify_executed"]

FloatArray = NDArray[np.float64]
#: Default fraction of the velocity, acceleration and jerk limits (module docstring, "Speed").
DEFAULT_SPEED = 0.5
#: Relative tolerance under which a limit counts as respected after the post-check.
_LIMIT_RTOL = 1e-9


@dataclass(frozen=True)
class TrajectoryOptions:
    """Options of :func:`time_parameterize`.

    Attributes
    ----------
    method : {"stop", "blend", "jerk"}
        ``stop``: exact polyline, rest at each vertex. ``blend``: corners blended inside a
        convex region (needs ``regions``), TOPPRA along the blended path. ``jerk``: exact
        polyline, rest at each vertex, jerk-limited (Ruckig; needs ``jerk_limits``).
    max_step : float
        Largest spacing between consecutive output positions (rad), > 0.
    n_gridpoints : int
        TOPPRA grid size per blended sub-path (≥ 10).
    blend_max : float
        Largest blend distance ``δ`` along each segment (rad), > 0.
    min_blend : float
        Corners whose feasible ``δ`` is below this are stops (rad), ≥ 0.
    containment_tol : float
        Tolerance for "the corner lies in a region" (``A x ≤ b + tol``), ≥ 0.
    jerk_limits : tuple of float or None
        Joint jerk limits (rad/s³, > 0, one per joint) for ``method="jerk"``, e.g.
        ``tuple(robot.jerk_limits)``; ignored by the other methods. None with ``"jerk"``: the
        robot's, filled in by :meth:`PlanOptions.resolved
        <tango_planner.planning.plan.PlanOptions.resolved>` (:func:`time_parameterize` itself
        needs them).
    speed : float
        In (0, 1]: velocity, acceleration and jerk limits are multiplied by it. Default
        :data:`DEFAULT_SPEED` (0.5: a real arm accepts it; 1.0 runs at the published limits).
    """

    method: Literal["stop", "blend", "jerk"] = "stop"
    max_step: float = 0.01
    n_gridpoints: int = 1000
    blend_max: float = 0.3
    min_blend: float = 1e-3
    containment_tol: float = 1e-7
    jerk_limits: tuple[float, ...] | None = None
    speed: float = DEFAULT_SPEED

    def __post_init__(self) -> None:
        if self.method not in ("stop", "blend", "jerk"):
            raise ConfigError(f"method must be 'stop', 'blend' or 'jerk', got {self.method!r}")
        if not (np.isfinite(self.speed) and 0.0 < self.speed <= 1.0):
            raise ConfigError(f"speed must be in (0, 1], got {self.speed}")
        if self.jerk_limits is not None and not all(
                np.isfinite(j) and j > 0 for j in self.jerk_limits):
            raise ConfigError(f"jerk_limits must be positive, got {self.jerk_limits}")
        if not self.max_step > 0:
            raise ConfigError(f"max_step must be > 0, got {self.max_step}")
        if self.n_gridpoints < 10:
            raise ConfigError(f"n_gridpoints must be >= 10, got {self.n_gridpoints}")
        if not self.blend_max > 0:
            raise ConfigError(f"blend_max must be > 0, got {self.blend_max}")
        if not self.min_blend >= 0 or not self.containment_tol >= 0:
            raise ConfigError("min_blend and containment_tol must be >= 0")


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A sampled rest-to-rest trajectory (arrays read-only).

    Attributes
    ----------
    times : ndarray of shape (T,)
        Increasing, ``times[0] = 0``, ``times[-1] = duration_s``.
    positions, velocities, accelerations : ndarray of shape (T, n)
        Exact values of the parameterized path at ``times`` (velocity zero at both ends).
    duration_s : float
    method : str
        ``"stop"`` or ``"blend"``.
    path_length : float
        Euclidean length of the geometric path that is followed.
    max_vel_ratio, max_acc_ratio : float
        ``max |q̇_i| / v_i`` and ``max |q̈_i| / a_i`` over the samples.
    n_stops : int
        Number of interior vertices where the trajectory comes to rest.
    time_scale : float
        Uniform time stretch applied by the post-check (1.0 when none was needed).
    jerks : ndarray of shape (T, n) or None
        Exact jerk at ``times`` (``method="jerk"`` only).
    max_jerk_ratio : float or None
        ``max |q⃛_i| / j_i`` over the samples (``method="jerk"`` only, robot limits, not scaled).
    speed : float
        The speed factor the limits were scaled by.
    profile : JerkLimitedProfile or None
        The analytic motion (``method="jerk"``), for :meth:`sample`.
    """

    times: FloatArray
    positions: FloatArray
    velocities: FloatArray
    accelerations: FloatArray
    duration_s: float
    method: str
    path_length: float
    max_vel_ratio: float
    max_acc_ratio: float
    n_stops: int
    time_scale: float
    jerks: FloatArray | None = None
    max_jerk_ratio: float | None = None
    speed: float = 1.0
    profile: JerkLimitedProfile | None = None

    def __post_init__(self) -> None:
        for name in ("times", "positions", "velocities", "accelerations", "jerks"):
            if getattr(self, name) is None:
                continue
            arr = np.array(getattr(self, name), dtype=np.float64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    def sample(self, times: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Positions, velocities and accelerations at arbitrary ``times``.

        Exact for ``jerk`` (the analytic profile) and for ``stop`` (constant acceleration
        between consecutive samples, which holds on a straight segment); for ``blend`` the same
        constant-acceleration extrapolation from the preceding sample is an approximation.
        Times outside ``[0, duration_s]`` give the start or the goal at rest.

        Parameters
        ----------
        times : array_like of shape (T,)

        Returns
        -------
        q, qd, qdd : ndarray of shape (T, n)

        Raises
        ------
        InputError
            Non-finite times.
        """
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        if not np.all(np.isfinite(t)):
            raise InputError("Trajectory.sample: times must be finite")
        if self.profile is not None:
            q, qd, qdd, _ = self.profile.evaluate(t)
            return q, qd, qdd
        if len(self.times) < 2:
            return (np.broadcast_to(self.positions[0], (t.size, self.positions.shape[1])).copy(),
                    np.zeros((t.size, self.positions.shape[1])),
                    np.zeros((t.size, self.positions.shape[1])))
        tc = np.clip(t, 0.0, self.duration_s)
        i = np.clip(np.searchsorted(self.times, tc, side="right") - 1, 0, len(self.times) - 2)
        dt = (tc - self.times[i])[:, None]
        # the acceleration of cell i from its end velocities (the stored one is the left limit at
        # a vertex where the motion stops and turns)
        h = np.maximum(self.times[i + 1] - self.times[i], 1e-300)[:, None]
        acc = (self.velocities[i + 1] - self.velocities[i]) / h
        qd = self.velocities[i] + acc * dt
        q = self.positions[i] + self.velocities[i] * dt + 0.5 * acc * dt * dt
        qdd = acc
        rest = (t <= 0) | (t >= self.duration_s)
        q[t >= self.duration_s] = self.positions[-1]
        q[t <= 0] = self.positions[0]
        qd[rest] = 0.0
        qdd[rest] = 0.0
        return q, qd, qdd


# ----------------------------------------------------------------------------------------------
# geometric pieces, parameterized by s with |q'(s)| = 1 at the piece ends (C¹ across pieces)


@dataclass(frozen=True)
class _Line:
    a: FloatArray
    u: FloatArray  # unit direction
    length: float

    def max_speed(self) -> float:
        return 1.0

    def eval(self, s: FloatArray, order: int) -> FloatArray:
        if order == 0:
            return self.a + s[:, None] * self.u
        if order == 1:
            return np.broadcast_to(self.u, (s.size, self.u.size)).copy()
        return np.zeros((s.size, self.u.size))


@dataclass(frozen=True)
class _Blend:
    p0: FloatArray
    p1: FloatArray
    p2: FloatArray
    delta: float

    @property
    def length(self) -> float:
        return 2.0 * self.delta

    def max_speed(self) -> float:
        return 1.0

    def eval(self, s: FloatArray, order: int) -> FloatArray:
        L = self.length
        w = (s / L)[:, None]
        if order == 0:
            return (1 - w) ** 2 * self.p0 + 2 * (1 - w) * w * self.p1 + w * w * self.p2
        if order == 1:
            return (2 * (1 - w) * (self.p1 - self.p0) + 2 * w * (self.p2 - self.p1)) / L
        acc = 2 * (self.p0 - 2 * self.p1 + self.p2) / (L * L)
        return np.broadcast_to(acc, (s.size, acc.size)).copy()


@dataclass(frozen=True)
class _Bezier:
    """Bézier curve with control points ``P`` (order+1, n) over ``s ∈ [0, length]``."""

    P: FloatArray
    length: float = 1.0

    def max_speed(self) -> float:
        """Bound on ``‖q'(s)‖₂`` (hodograph control points, convex-hull property)."""
        d = self.P.shape[0] - 1
        if d == 0:
            return 0.0
        return float(d * np.max(np.linalg.norm(np.diff(self.P, axis=0), axis=1)) / self.length)

    def eval(self, s: FloatArray, order: int) -> FloatArray:
        from math import comb

        P = self.P
        for _ in range(order):  # hodograph
            P = (P.shape[0] - 1) * np.diff(P, axis=0) / self.length
        d = P.shape[0] - 1
        if d < 0:
            return np.zeros((s.size, self.P.shape[1]))
        u = np.clip(s / self.length, 0.0, 1.0)[:, None]
        basis = np.hstack([comb(d, i) * u**i * (1 - u) ** (d - i) for i in range(d + 1)])
        return basis @ P


class _PiecewisePath:
    """A C¹ chain of pieces; also a toppra ``AbstractGeometricPath``-compatible callable."""

    def __init__(self, pieces: Sequence[_Line | _Blend | _Bezier]) -> None:
        self.pieces = list(pieces)
        self.breaks = np.concatenate([[0.0], np.cumsum([p.length for p in self.pieces])])
        self._dof = int(self.pieces[0].eval(np.zeros(1), 0).shape[1])

    @property
    def dof(self) -> int:
        return self._dof

    @property
    def path_interval(self) -> FloatArray:
        return np.array([0.0, self.breaks[-1]])

    @property
    def waypoints(self) -> None:
        return None

    def __call__(self, ss: ArrayLike, order: int = 0) -> FloatArray:
        s = np.atleast_1d(np.asarray(ss, dtype=np.float64))
        idx = np.clip(np.searchsorted(self.breaks, s, side="right") - 1, 0, len(self.pieces) - 1)
        out = np.empty((s.size, self._dof))
        for k in np.unique(idx):
            m = idx == k
            out[m] = self.pieces[k].eval(s[m] - self.breaks[k], order)
        return out if np.ndim(ss) else out[0]

    def eval(self, ss: ArrayLike) -> FloatArray:
        return self(ss, 0)

    def evald(self, ss: ArrayLike) -> FloatArray:
        return self(ss, 1)

    def evaldd(self, ss: ArrayLike) -> FloatArray:
        return self(ss, 2)


# ----------------------------------------------------------------------------------------------
# profiles: squared path speed x = ṡ² on a grid, constant s̈ in between ("ConstAccel")


def _trapezoid_grid(length: float, u: FloatArray, vel: FloatArray,
                    acc: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Time-optimal rest-to-rest profile along a straight segment (grid, x = ṡ²)."""
    au = np.abs(u)
    nz = au > 1e-15
    vs = float(np.min(vel[nz] / au[nz]))
    as_ = float(np.min(acc[nz] / au[nz]))
    s_acc = vs * vs / (2 * as_)
    if 2 * s_acc < length:
        return (np.array([0.0, s_acc, length - s_acc, length]),
                np.array([0.0, vs * vs, vs * vs, 0.0]))
    return np.array([0.0, length / 2, length]), np.array([0.0, as_ * length, 0.0])


def _toppra_grid(path: _PiecewisePath, vel: FloatArray, acc: FloatArray,
                 n_grid: int) -> tuple[FloatArray, FloatArray]:
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    L = float(path.breaks[-1])
    grid = np.unique(np.concatenate([np.linspace(0.0, L, n_grid), path.breaks]))
    grid = grid[np.concatenate([[True], np.diff(grid) > 1e-12])]
    grid[-1] = L
    pc_vel = constraint.JointVelocityConstraint(np.stack([-vel, vel], axis=1))
    pc_acc = constraint.JointAccelerationConstraint(np.stack([-acc, acc], axis=1))
    # the seidel solver occasionally reports an uncontrollable path on fine grids (numerical);
    # coarser grids are retried (the post-check rescales time if limits are exceeded between
    # grid points)
    for n_try in (n_grid, max(n_grid // 2, 10), max(n_grid // 4, 10)):
        g = grid if n_try == n_grid else np.unique(np.concatenate(
            [np.linspace(0.0, L, n_try), path.breaks]))
        g = g[np.concatenate([[True], np.diff(g) > 1e-12])]
        g[-1] = L
        inst = algo.TOPPRA([pc_vel, pc_acc], path, gridpoints=g, solver_wrapper="seidel")
        logger = logging.getLogger("toppra")
        level = logger.level
        logger.setLevel(logging.ERROR)  # failures are handled here, not logged
        try:
            out = inst.compute_parameterization(0.0, 0.0)
        finally:
            logger.setLevel(level)
        sd = np.asarray(out[1], dtype=np.float64)
        if sd.shape == g.shape and np.all(np.isfinite(sd)):
            x = np.maximum(sd * sd, 0.0)
            x[0] = x[-1] = 0.0
            return g, x
    raise SolverError("TOPPRA failed to parameterize the path (grids of "
                      f"{n_grid}, {n_grid // 2}, {n_grid // 4} points); hint: use method='stop'")


def _sample_profile(path: _PiecewisePath, grid: FloatArray, x: FloatArray,
                    max_step: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Sample a profile in s (spacing ≤ max_step): times, positions, velocities, accels."""
    L = float(grid[-1])
    parts = [grid, path.breaks]
    for k, piece in enumerate(path.pieces):
        a, b = float(path.breaks[k]), float(path.breaks[k + 1])
        n = max(int(np.ceil((b - a) * piece.max_speed() / max_step - 1e-12)), 1)
        parts.append(np.linspace(a, b, n + 1))
    s = np.clip(np.unique(np.concatenate(parts)), 0.0, L)
    dg = np.diff(grid)
    v = np.sqrt(x)
    seg_t = np.where(dg > 0, 2 * dg / np.maximum(v[:-1] + v[1:], 1e-300), 0.0)
    t_grid = np.concatenate([[0.0], np.cumsum(seg_t)])
    i = np.clip(np.searchsorted(grid, s, side="right") - 1, 0, grid.size - 2)
    ds = s - grid[i]
    sdd = (x[i + 1] - x[i]) / (2 * np.maximum(dg[i], 1e-300))
    xs = np.maximum(x[i] + 2 * sdd * ds, 0.0)
    sd = np.sqrt(xs)
    t = t_grid[i] + np.where(ds > 0, 2 * ds / np.maximum(v[i] + sd, 1e-300), 0.0)
    q = path(s, 0)
    q1 = path(s, 1)
    q2 = path(s, 2)
    qd = q1 * sd[:, None]
    qdd = q2 * xs[:, None] + q1 * sdd[:, None]
    qdd[-1] = q1[-1] * ((x[-1] - x[-2]) / (2 * max(dg[-1], 1e-300)))
    return t, q, qd, qdd


# ----------------------------------------------------------------------------------------------
# blending


def _ray(P: Polytope, x: FloatArray, d: FloatArray) -> float:
    """Largest τ ≥ 0 with ``x + τ d`` in ``P`` (x assumed inside up to a tolerance)."""
    ad = P.A @ d
    slack = np.maximum(P.b - P.A @ x, 0.0)
    pos = ad > 1e-15
    return float(np.min(slack[pos] / ad[pos])) if np.any(pos) else float("inf")


def _build_pieces(W: FloatArray, regions: Sequence[Polytope] | None,
                  opts: TrajectoryOptions) -> list[list[_Line | _Blend]]:
    """Split the polyline into sub-paths (stops between them) of lines and blends."""
    D = np.diff(W, axis=0)
    lens = np.linalg.norm(D, axis=1)
    U = D / lens[:, None]
    k = W.shape[0] - 1
    delta = np.zeros(k + 1)  # blend distance at each vertex (0 at the ends)
    if opts.method == "blend" and regions:
        for j in range(1, k):
            best = 0.0
            for P in regions:
                if not P.contains(W[j], opts.containment_tol)[0]:
                    continue
                best = max(best, min(_ray(P, W[j], -U[j - 1]), _ray(P, W[j], U[j])))
            dj = min(0.999 * best, 0.5 * lens[j - 1], 0.5 * lens[j], opts.blend_max)
            delta[j] = dj if dj >= opts.min_blend else 0.0
    subpaths: list[list[_Line | _Blend]] = []
    cur: list[_Line | _Blend] = []
    for j in range(k):
        a = W[j] + delta[j] * U[j]
        seg_len = lens[j] - delta[j] - delta[j + 1]
        if seg_len > 1e-12:
            cur.append(_Line(a, U[j], float(seg_len)))
        if j + 1 < k:
            if delta[j + 1] > 0:
                cur.append(_Blend(W[j + 1] - delta[j + 1] * U[j], W[j + 1].copy(),
                                  W[j + 1] + delta[j + 1] * U[j + 1], float(delta[j + 1])))
            else:
                subpaths.append(cur)
                cur = []
    subpaths.append(cur)
    return [p for p in subpaths if p]


def time_parameterize(waypoints: ArrayLike, vel_limits: ArrayLike, acc_limits: ArrayLike,
                      options: TrajectoryOptions | None = None, *,
                      regions: Sequence[Polytope] | None = None) -> Trajectory:
    """Rest-to-rest, time-optimal parameterization of a polyline.

    Parameters
    ----------
    waypoints : array_like of shape (k, n)
        Polyline vertices (consecutive duplicates are removed), ``k ≥ 1``.
    vel_limits, acc_limits : array_like of shape (n,)
        Symmetric joint velocity (rad/s) and acceleration (rad/s²) limits, > 0.
    options : TrajectoryOptions, optional
    regions : sequence of Polytope, optional
        Convex safe regions in which corners may be blended (``method="blend"``); typically the
        solution's region sequence. Without it every corner is a stop.

    Returns
    -------
    Trajectory
        Positions exactly on the polyline for ``stop`` (on the blended path for ``blend``),
        spaced ≤ ``max_step``; velocity and acceleration within the limits at every sample.

    Raises
    ------
    InputError
        Bad shapes, non-finite values, non-positive limits.
    ConfigError
        ``method="jerk"`` without ``jerk_limits``.
    SolverError
        Not raised for ``blend``: if TOPPRA fails on a blended sub-path the exact ``stop``
        profile is returned instead (``Trajectory.method == "stop"``).
    """
    opts = options or TrajectoryOptions()
    W0 = np.asarray(waypoints, dtype=np.float64)
    if W0.ndim != 2 or W0.shape[0] < 1 or not np.all(np.isfinite(W0)):
        raise InputError(f"time_parameterize: waypoints must be a finite (k, n) array, got "
                         f"shape {W0.shape}")
    n = W0.shape[1]
    vel = np.asarray(vel_limits, dtype=np.float64).reshape(-1)
    acc = np.asarray(acc_limits, dtype=np.float64).reshape(-1)
    for name, lim in (("vel_limits", vel), ("acc_limits", acc)):
        if lim.shape != (n,) or not np.all(np.isfinite(lim)) or np.any(lim <= 0):
            raise InputError(f"time_parameterize: {name} must be {n} positive finite values, "
                             f"got {lim.tolist()}")
    keep = np.concatenate([[True], np.linalg.norm(np.diff(W0, axis=0), axis=1) > 1e-12])
    W = W0[keep]
    if opts.method == "jerk":
        return _jerk_trajectory(W, vel, acc, opts)
    if W.shape[0] == 1:
        z = np.zeros((1, n))
        return Trajectory(np.zeros(1), W.copy(), z, z.copy(), 0.0, opts.method, 0.0, 0.0, 0.0,
                          0, 1.0, speed=opts.speed)
    # speed scales the limits; the reported ratios stay relative to the robot's limits
    vel_s, acc_s = vel * opts.speed, acc * opts.speed
    subpaths = _build_pieces(W, regions, opts)
    try:
        tr = _retime(subpaths, vel_s, acc_s, opts, opts.method)
    except SolverError:
        if opts.method != "blend":
            raise
        # TOPPRA failed on a blended sub-path: fall back to the exact stop-at-vertex profile
        tr = _retime(_build_pieces(W, None, opts), vel_s, acc_s, opts, "stop")
    if opts.speed == 1.0:
        return tr
    from dataclasses import replace

    return replace(tr, max_vel_ratio=tr.max_vel_ratio * opts.speed,
                   max_acc_ratio=tr.max_acc_ratio * opts.speed, speed=opts.speed)


def _jerk_trajectory(W: FloatArray, vel: FloatArray, acc: FloatArray,
                     opts: TrajectoryOptions) -> Trajectory:
    """``method="jerk"``: Ruckig per segment; samples ≤ ``max_step`` apart (2-norm) in time."""
    n = W.shape[1]
    if opts.jerk_limits is None:
        raise ConfigError("method='jerk' needs jerk_limits (e.g. tuple(robot.jerk_limits), or "
                          "PlanOptions(trajectory=...).resolved(robot) fills in the robot's)")
    jl = np.asarray(opts.jerk_limits, dtype=np.float64)
    if jl.shape != (n,):
        raise InputError(f"time_parameterize: jerk_limits must have {n} values, got "
                         f"{jl.size}")
    prof = jerk_limited_profile(W, vel, acc, jl, speed=opts.speed)
    parts = [np.zeros(1)]
    for k in range(prof.n_segments):
        t0, t1 = float(prof.t_breaks[k]), float(prof.t_breaks[k + 1])
        vmax = float(np.max(np.abs(prof.v0[k]))) if prof.v0.size else 0.0
        # ‖q(t) − q(t')‖₂ ≤ ṡ_max |t − t'|: uniform time samples of this spacing are ≤ max_step
        # apart; the peak speed is reached inside a phase, so bound it by v_lim of the segment
        au = np.abs(prof.directions[k])
        nz = au > 1e-15
        vbound = max(vmax, float(np.min(prof.vel_limits[nz] / au[nz])))
        m = max(int(np.ceil((t1 - t0) * vbound / opts.max_step - 1e-12)), 1)
        parts.append(np.linspace(t0, t1, m + 1)[1:])
    times = np.concatenate(parts)
    q, qd, qdd, qddd = prof.evaluate(times)
    q[-1] = W[-1]
    plen = float(np.sum(prof.lengths))
    return Trajectory(times=times, positions=q, velocities=qd, accelerations=qdd,
                      duration_s=prof.duration, method="jerk", path_length=plen,
                      max_vel_ratio=float(np.max(np.abs(qd) / vel)),
                      max_acc_ratio=float(np.max(np.abs(qdd) / acc)),
                      n_stops=max(prof.n_segments - 1, 0), time_scale=1.0, jerks=qddd,
                      max_jerk_ratio=float(np.max(np.abs(qddd) / jl)), speed=opts.speed,
                      profile=prof)


def _retime(subpaths: Sequence[Sequence[_Line | _Blend | _Bezier]], vel: FloatArray,
            acc: FloatArray, opts: TrajectoryOptions, method: str) -> Trajectory:
    """Time-optimal rest-to-rest profiles of C¹ sub-paths (stops between them), post-checked."""
    T_l: list[FloatArray] = []
    Q_l: list[FloatArray] = []
    V_l: list[FloatArray] = []
    A_l: list[FloatArray] = []
    t_off = 0.0
    for pieces in subpaths:
        path = _PiecewisePath(pieces)
        first = pieces[0]
        if len(pieces) == 1 and isinstance(first, _Line):
            grid, x = _trapezoid_grid(first.length, first.u, vel, acc)
        else:
            grid, x = _toppra_grid(path, vel, acc, opts.n_gridpoints)
        t, q, qd, qdd = _sample_profile(path, grid, x, opts.max_step)
        if T_l:  # the previous sub-path ended at rest at this point
            t, q, qd, qdd = t[1:], q[1:], qd[1:], qdd[1:]
        T_l.append(t + t_off)
        Q_l.append(q)
        V_l.append(qd)
        A_l.append(qdd)
        t_off = float(T_l[-1][-1])
    times = np.concatenate(T_l)
    pos = np.vstack(Q_l)
    vels = np.vstack(V_l)
    accs = np.vstack(A_l)
    vr = float(np.max(np.abs(vels) / vel))
    ar = float(np.max(np.abs(accs) / acc))
    scale = max(1.0, vr, float(np.sqrt(ar)))
    if scale > 1.0 + _LIMIT_RTOL:
        times = times * scale
        vels = vels / scale
        accs = accs / (scale * scale)
        vr, ar = vr / scale, ar / (scale * scale)
    else:
        scale = 1.0
    plen = float(np.sum(np.linalg.norm(np.diff(pos, axis=0), axis=1)))
    return Trajectory(times=times, positions=pos, velocities=vels, accelerations=accs,
                      duration_s=float(times[-1]), method=method, path_length=plen,
                      max_vel_ratio=vr, max_acc_ratio=ar, n_stops=len(subpaths) - 1,
                      time_scale=scale)


def verify_executed(traj: Trajectory, safe_set: SafeSet, times: ArrayLike, *,
                    max_step: float = 0.005) -> PathCheck:
    """Check the configurations a controller will be sent, densely, with the true safe set.

    The trajectory is evaluated at ``times`` (e.g. the exported ticks); when consecutive
    samples can be more than ``max_step`` apart (2-norm), a denser uniform time grid of the same
    trajectory is checked as well, with spacing ``max_step / ‖S v‖₂`` (``S v`` the scaled
    velocity limits bound the joint speed), so no two checked configurations are more than
    ``max_step`` apart.

    Parameters
    ----------
    traj : Trajectory
    safe_set : SafeSet
        Limits, self-collision, ``p ≥ τ``.
    times : array_like of shape (T,)
    max_step : float
        Largest spacing of the checked configurations (rad, 2-norm), > 0.

    Returns
    -------
    PathCheck
        Of the given samples and, if needed, the denser ones (the first failure of either).

    Raises
    ------
    InputError
        Non-finite times or ``max_step ≤ 0``.
    """
    if not (np.isfinite(max_step) and max_step > 0):
        raise InputError(f"max_step must be > 0, got {max_step}")
    t = np.asarray(times, dtype=np.float64).reshape(-1)
    q, _, _ = traj.sample(t)
    check = verify_path(q, safe_set)
    if not check.ok or q.shape[0] < 2:
        return check
    spacing = float(np.max(np.linalg.norm(np.diff(q, axis=0), axis=1)))
    if spacing <= max_step:
        return check
    robot = safe_set.density.robot
    vbound = float(np.linalg.norm(robot.velocity_limits * traj.speed))
    n = int(np.ceil(traj.duration_s * vbound / max_step)) + 1
    q_dense, _, _ = traj.sample(np.linspace(0.0, traj.duration_s, max(n, 2)))
    return verify_path(q_dense, safe_set)
