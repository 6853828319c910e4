"""Jerk-limited, rest-to-rest time parameterization of a verified polyline (Ruckig).

A controller such as Franka's needs bounded jerk as well as bounded velocity and acceleration.
:func:`jerk_limited_profile` times each straight segment of the verified polyline with
`Ruckig <https://github.com/pantor/ruckig>`_'s time-optimal third-order profile, rest to rest,
and stops at every vertex. On one segment ``q(t) = a + s(t) u`` (``u`` the unit direction) and
every joint moves in proportion to ``s(t)``: this is exactly Ruckig's **phase synchronization**
(``Synchronization.Phase``) of the ``n`` joints, computed here as a single degree of freedom in
the arc length ``s`` with the limits of the limiting joint,

    ``ṡ ≤ min_i S v_i / |u_i|``,  ``|s̈| ≤ min_i S a_i / |u_i|``,  ``|s⃛| ≤ min_i S j_i / |u_i|``,

so that ``|q̇_i| = |u_i| |ṡ| ≤ S v_i`` and likewise for acceleration and jerk (``S`` the speed
factor in (0, 1], which scales the three limits together, as MoveIt's velocity and acceleration
scaling factors do). The test suite checks that the n-joint ``Synchronization.Phase`` solution
has the same duration and positions. The motion never leaves the straight segment, so it stays
inside the verified tube of the polyline; the caller still re-checks the samples (the planner
verifies :attr:`Trajectory.positions <tango_planner.planning.trajectory.Trajectory.positions>`
with the true metric and collision, and :func:`sample_uniform` output is checked again by the
exporter).

No corner blending is offered for the jerk-limited timing: Ruckig's community edition has no
intermediate waypoints, and a blended corner leaves the verified polyline (the TOPPRA ``blend``
method re-checks and falls back for the same reason).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import DependencyMissingError, InputError, SolverError

if TYPE_CHECKING:
    pass

__all__ = ["JERK_PER_ACCELERATION", "JerkLimitedProfile", "jerk_limited_profile",
           "min_duration", "sample_uniform"]

FloatArray = NDArray[np.float64]

#: Default jerk limit per unit acceleration limit (1/s) for robots without published jerk limits:
#: Franka's published Panda limits have exactly this ratio on every joint (7500/15 = 3750/7.5 =
#: ... = 10000/20 = 500).
JERK_PER_ACCELERATION = 500.0


@dataclass(frozen=True, eq=False)
class JerkLimitedProfile:
    """A chain of rest-to-rest, jerk-limited straight-segment motions (arrays read-only).

    Each segment ``k`` runs from ``starts[k]`` along ``directions[k]`` for ``lengths[k]`` (rad)
    during ``[t_breaks[k], t_breaks[k+1]]``. Its arc length is a 7-phase constant-jerk profile:
    phase ``i`` starts at ``t_breaks[k] + phase_start[k, i]`` with state ``s0, v0, a0`` and jerk
    ``jerk``.

    Attributes
    ----------
    starts, directions : ndarray of shape (m, n)
    lengths : ndarray of shape (m,)
    t_breaks : ndarray of shape (m + 1,)
        Segment start times, ``t_breaks[0] = 0``, ``t_breaks[-1] = duration``.
    phase_start : ndarray of shape (m, 7)
        Phase start times relative to the segment start.
    s0, v0, a0, jerk : ndarray of shape (m, 7)
        Arc length (rad), its first and second derivative, and the constant third derivative at
        the start of each phase.
    vel_limits, acc_limits, jerk_limits : ndarray of shape (n,)
        The limits the profile respects (already multiplied by ``speed``).
    speed : float
        Speed factor in (0, 1] applied to the robot's limits.
    """

    starts: FloatArray
    directions: FloatArray
    lengths: FloatArray
    t_breaks: FloatArray
    phase_start: FloatArray
    s0: FloatArray
    v0: FloatArray
    a0: FloatArray
    jerk: FloatArray
    vel_limits: FloatArray
    acc_limits: FloatArray
    jerk_limits: FloatArray
    speed: float

    def __post_init__(self) -> None:
        for name in ("starts", "directions", "lengths", "t_breaks", "phase_start", "s0", "v0",
                     "a0", "jerk", "vel_limits", "acc_limits", "jerk_limits"):
            arr = np.array(getattr(self, name), dtype=np.float64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def duration(self) -> float:
        """Total duration (s)."""
        return float(self.t_breaks[-1])

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.starts.shape[1])

    @property
    def n_segments(self) -> int:
        """Number of straight segments (the trajectory is at rest between them)."""
        return int(self.lengths.size)

    def max_path_speed(self) -> FloatArray:
        """Largest ``ṡ`` on each segment, shape ``(m,)`` (rad/s, 2-norm joint speed)."""
        return np.max(np.abs(self.v0), axis=1) if self.n_segments else np.zeros(0)

    def evaluate(self, times: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray,
                                                  FloatArray]:
        """Exact positions, velocities, accelerations and jerks at ``times``.

        Parameters
        ----------
        times : array_like of shape (T,)
            Times in s; values before 0 give the start, after the duration the goal (at rest).

        Returns
        -------
        q, qd, qdd, qddd : ndarray of shape (T, n)

        Raises
        ------
        InputError
            Non-finite times.
        """
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        if not np.all(np.isfinite(t)):
            raise InputError("JerkLimitedProfile.evaluate: times must be finite")
        n = self.dof
        if self.n_segments == 0:
            q = np.broadcast_to(self.starts[:1] if self.starts.size else np.zeros((1, n)),
                                (t.size, n)).copy()
            z = np.zeros((t.size, n))
            return q, z, z.copy(), z.copy()
        tc = np.clip(t, 0.0, self.duration)
        k = np.clip(np.searchsorted(self.t_breaks, tc, side="right") - 1, 0, self.n_segments - 1)
        tau = tc - self.t_breaks[k]
        i = np.clip(np.sum(tau[:, None] >= self.phase_start[k], axis=1) - 1, 0, 6)
        dt = tau - self.phase_start[k, i]
        j = self.jerk[k, i]
        a0, v0, s0 = self.a0[k, i], self.v0[k, i], self.s0[k, i]
        sddd = np.where((t < 0) | (t > self.duration), 0.0, j)
        sdd = a0 + j * dt
        sd = v0 + a0 * dt + 0.5 * j * dt * dt
        s = s0 + v0 * dt + 0.5 * a0 * dt * dt + j * dt * dt * dt / 6.0
        s = np.clip(s, 0.0, self.lengths[k])
        outside = (t <= 0) | (t >= self.duration)
        sd = np.where(outside, 0.0, sd)
        sdd = np.where(outside, 0.0, sdd)
        u = self.directions[k]
        q = self.starts[k] + s[:, None] * u
        return q, sd[:, None] * u, sdd[:, None] * u, sddd[:, None] * u


def _ruckig() -> object:
    try:
        import ruckig
    except ImportError:  # pragma: no cover - ruckig is a hard dependency
        raise DependencyMissingError("jerk-limited trajectories need ruckig; install it with "
                                     "'pip install ruckig'") from None
    return ruckig


def _segment_profile(length: float, v: float, a: float, j: float) -> tuple[FloatArray, ...]:
    """Ruckig's time-optimal rest-to-rest 1-D profile from 0 to ``length``."""
    rk: object = _ruckig()
    inp = rk.InputParameter(1)  # type: ignore[attr-defined]
    inp.current_position = [0.0]
    inp.current_velocity = [0.0]
    inp.current_acceleration = [0.0]
    inp.target_position = [float(length)]
    inp.target_velocity = [0.0]
    inp.target_acceleration = [0.0]
    inp.max_velocity = [float(v)]
    inp.max_acceleration = [float(a)]
    inp.max_jerk = [float(j)]
    traj = rk.Trajectory(1)  # type: ignore[attr-defined]
    res = rk.Ruckig(1).calculate(inp, traj)  # type: ignore[attr-defined]
    if res != rk.Result.Working:  # type: ignore[attr-defined]
        raise SolverError(f"Ruckig failed on a segment of length {length:.6g} rad "
                          f"(v {v:.6g}, a {a:.6g}, j {j:.6g}): {res}")
    pr = traj.profiles[0][0]
    durations = np.asarray(pr.t, dtype=np.float64)
    phase_start = np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    return (phase_start, np.asarray(pr.p, dtype=np.float64)[:7],
            np.asarray(pr.v, dtype=np.float64)[:7], np.asarray(pr.a, dtype=np.float64)[:7],
            np.asarray(pr.j, dtype=np.float64)[:7], np.array([float(traj.duration)]))


def _limits(name: str, value: ArrayLike, n: int) -> FloatArray:
    arr = np.asarray(value, dtype=np.float64).reshape(-1)
    if arr.shape != (n,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise InputError(f"jerk_limited_profile: {name} must be {n} positive finite values, "
                         f"got {arr.tolist()}")
    return arr


def jerk_limited_profile(waypoints: ArrayLike, vel_limits: ArrayLike, acc_limits: ArrayLike,
                         jerk_limits: ArrayLike, *, speed: float = 1.0) -> JerkLimitedProfile:
    """Time-optimal jerk-limited rest-to-rest motion along each segment of a polyline.

    Parameters
    ----------
    waypoints : array_like of shape (k, n)
        Polyline vertices; consecutive duplicates (≤ 1e-12 rad apart) are removed.
    vel_limits, acc_limits, jerk_limits : array_like of shape (n,)
        Symmetric joint limits in rad/s, rad/s², rad/s³, > 0.
    speed : float
        In (0, 1]: the three limits are multiplied by it.

    Returns
    -------
    JerkLimitedProfile
        Exactly on the polyline, at rest at every vertex.

    Raises
    ------
    InputError
        Bad shapes, non-finite values, non-positive limits, ``speed`` outside (0, 1].
    SolverError
        Ruckig reports an error on a segment.
    """
    W0 = np.asarray(waypoints, dtype=np.float64)
    if W0.ndim != 2 or W0.shape[0] < 1 or not np.all(np.isfinite(W0)):
        raise InputError(f"jerk_limited_profile: waypoints must be a finite (k, n) array, got "
                         f"shape {W0.shape}")
    if not (np.isfinite(speed) and 0.0 < speed <= 1.0):
        raise InputError(f"speed must be in (0, 1], got {speed}")
    n = W0.shape[1]
    vel = _limits("vel_limits", vel_limits, n) * speed
    acc = _limits("acc_limits", acc_limits, n) * speed
    jerk = _limits("jerk_limits", jerk_limits, n) * speed
    keep = np.concatenate([[True], np.linalg.norm(np.diff(W0, axis=0), axis=1) > 1e-12])
    W = W0[keep]
    D = np.diff(W, axis=0)
    lens = np.linalg.norm(D, axis=1)
    U = D / lens[:, None] if lens.size else np.zeros((0, n))
    cols: list[list[FloatArray]] = [[] for _ in range(6)]
    for u, L in zip(U, lens, strict=True):
        au = np.abs(u)
        nz = au > 1e-15
        out = _segment_profile(float(L), float(np.min(vel[nz] / au[nz])),
                               float(np.min(acc[nz] / au[nz])),
                               float(np.min(jerk[nz] / au[nz])))
        for c, x in zip(cols, out, strict=True):
            c.append(x)
    m = lens.size
    seg_t = np.concatenate(cols[5]) if m else np.zeros(0)

    def stack(c: list[FloatArray]) -> FloatArray:
        return np.vstack(c) if c else np.zeros((0, 7))

    return JerkLimitedProfile(
        starts=W[:-1] if m else W[:1], directions=U, lengths=lens,
        t_breaks=np.concatenate([[0.0], np.cumsum(seg_t)]), phase_start=stack(cols[0]),
        s0=stack(cols[1]), v0=stack(cols[2]), a0=stack(cols[3]), jerk=stack(cols[4]),
        vel_limits=vel, acc_limits=acc, jerk_limits=jerk, speed=float(speed))


def min_duration(start: ArrayLike, goal: ArrayLike, vel_limits: ArrayLike, acc_limits: ArrayLike,
                 jerk_limits: ArrayLike, *, speed: float = 1.0) -> float:
    """A lower bound on the duration of any rest-to-rest motion from ``start`` to ``goal``.

    Every joint must travel at least ``|goal_i − start_i|`` within its own (scaled) limits, so
    the longest of the joints' independent time-optimal profiles bounds every path's duration
    from below (used to reject an export rate before planning).

    Returns
    -------
    float
        Seconds.

    Raises
    ------
    InputError
        Bad shapes or limits, ``speed`` outside (0, 1].
    """
    s = np.asarray(start, dtype=np.float64).reshape(-1)
    g = np.asarray(goal, dtype=np.float64).reshape(-1)
    if s.shape != g.shape or not np.all(np.isfinite(s)) or not np.all(np.isfinite(g)):
        raise InputError("min_duration: start and goal must be finite vectors of one length")
    if not (np.isfinite(speed) and 0.0 < speed <= 1.0):
        raise InputError(f"speed must be in (0, 1], got {speed}")
    n = s.size
    v = _limits("vel_limits", vel_limits, n) * speed
    a = _limits("acc_limits", acc_limits, n) * speed
    j = _limits("jerk_limits", jerk_limits, n) * speed
    d = np.abs(g - s)
    return max((float(_segment_profile(float(d[i]), v[i], a[i], j[i])[5][0])
                for i in range(n) if d[i] > 1e-12), default=0.0)


def sample_uniform(profile: JerkLimitedProfile, rate: float
                   ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Samples at ``t_k = k / rate``, ``k = 0..N``, ``N = ceil(duration · rate)``.

    The last tick is at or after the end of the motion; there the robot rests at the goal, so
    the first sample is the start and the last the goal, both at rest.

    Parameters
    ----------
    profile : JerkLimitedProfile
    rate : float
        Samples per second, > 0.

    Returns
    -------
    times : ndarray of shape (N + 1,)
    q, qd, qdd, qddd : ndarray of shape (N + 1, n)

    Raises
    ------
    InputError
        ``rate`` not a positive finite number.
    """
    if not (np.isfinite(rate) and rate > 0):
        raise InputError(f"rate must be a positive number of samples per second, got {rate}")
    n_ticks = int(np.ceil(profile.duration * rate - 1e-9))
    times = np.arange(n_ticks + 1, dtype=np.float64) / rate
    q, qd, qdd, qddd = profile.evaluate(times)
    return times, q, qd, qdd, qddd
