"""``--smooth``: a C¹ Bézier trajectory through a chosen region sequence (Drake GCS restriction).

Given the region sequence ``R_0 … R_K`` of a shortest-path solution, Drake's
``GcsTrajectoryOptimization`` builds one Bézier segment of order ``order`` per region (its control
points constrained to the region, so by the convex-hull property the whole segment lies in the
region), joined C⁰ and C¹ in the path parameter (``AddPathContinuityConstraints``), with a time
cost plus a path-length cost and linear velocity bounds, and solves the **convex restriction**
on exactly that sequence (Clarabel; ≈1 ms for a few regions).

Drake's own timing is only a shaping device here: its velocity continuity holds in the
normalized path parameter, not in time, and accelerations are not bounded. The geometric curve
(segment times normalized, which makes it C¹) is therefore retimed rest to rest with TOPPRA under
the robot's velocity and acceleration limits (same post-check as
:func:`~tango_planner.planning.trajectory.time_parameterize`), and sampled with ≤ ``max_step``
spacing. The caller must verify ``trajectory.positions`` with
:func:`~tango_planner.planning.verify.verify_path`, as for any path.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.planning.trajectory import (
    Trajectory,
    TrajectoryOptions,
    _Bezier,
    _retime,
)
from tango_planner.regions.polytope import Polytope

__all__ = ["SmoothOptions", "SmoothResult", "smooth_trajectory"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SmoothOptions:
    """Options of :func:`smooth_trajectory`.

    Attributes
    ----------
    order : int
        Bézier order per region (≥ 2, needed for C¹ with free interior control points).
    continuity : int
        Path-parameter continuity order (0 or 1; C¹ by default).
    time_weight : float
        Weight of the total-time cost (≥ 0).
    length_weight : float
        Weight of the path-length cost (Drake's control-point upper bound; ≥ 0).
    h_min, h_max : float
        Bounds on each segment's duration in Drake's problem (s), ``0 < h_min < h_max``.
    """

    order: int = 3
    continuity: int = 1
    time_weight: float = 1.0
    length_weight: float = 1.0
    h_min: float = 1e-3
    h_max: float = 20.0

    def __post_init__(self) -> None:
        if self.order < 2:
            raise ConfigError(f"order must be >= 2, got {self.order}")
        if self.continuity not in (0, 1):
            raise ConfigError(f"continuity must be 0 or 1, got {self.continuity}")
        if self.time_weight < 0 or self.length_weight < 0 or \
                self.time_weight + self.length_weight == 0:
            raise ConfigError("time_weight and length_weight must be >= 0, not both 0")
        if not 0 < self.h_min < self.h_max:
            raise ConfigError(f"need 0 < h_min < h_max, got {self.h_min}, {self.h_max}")


@dataclass(frozen=True, eq=False)
class SmoothResult:
    """Outcome of :func:`smooth_trajectory`.

    Attributes
    ----------
    success : bool
    status : str
        ``"solved"`` or ``"solver_failed"``.
    message : str
    trajectory : Trajectory or None
        Retimed with TOPPRA (``method="smooth"``); positions on the Bézier curve.
    control_points : tuple of ndarray
        Control points ``(order+1, n)`` of each region's Bézier segment.
    regions : tuple of int
        The region sequence used.
    drake_duration_s : float
        Duration of Drake's (velocity-bounded, acceleration-free) solution, for reference.
    solve_time_s : float
        Wall time of the Drake solve plus retiming.
    """

    success: bool
    status: str
    message: str
    trajectory: Trajectory | None
    control_points: tuple[FloatArray, ...]
    regions: tuple[int, ...]
    drake_duration_s: float
    solve_time_s: float


def _check_inputs(n: int, start: ArrayLike, goal: ArrayLike, vel_limits: ArrayLike,
                  acc_limits: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Start, goal and limits as arrays of shape ``(n,)`` (InputError otherwise)."""
    s = np.asarray(start, dtype=np.float64)
    t = np.asarray(goal, dtype=np.float64)
    vel = np.asarray(vel_limits, dtype=np.float64).reshape(-1)
    acc = np.asarray(acc_limits, dtype=np.float64).reshape(-1)
    for name, arr in (("start", s), ("goal", t)):
        if arr.shape != (n,) or not np.all(np.isfinite(arr)):
            raise InputError(f"smooth: {name} must be a finite vector of shape ({n},)")
    for name, lim in (("vel_limits", vel), ("acc_limits", acc)):
        if lim.shape != (n,) or not np.all(np.isfinite(lim)) or np.any(lim <= 0):
            raise InputError(f"smooth: {name} must be {n} positive finite values")
    return s, t, vel, acc


def _control_points(normalized: Any, s: FloatArray, t: FloatArray) -> list[FloatArray]:
    """Control points ``(order+1, n)`` of the non-degenerate segments of Drake's trajectory."""
    cps: list[FloatArray] = []
    for i in range(normalized.get_number_of_segments()):
        seg = normalized.segment(i)
        P = np.asarray(seg.control_points(), dtype=np.float64).T  # (order+1, n)
        if P.shape[0] > 1 and np.max(np.linalg.norm(P - P[0], axis=1)) > 1e-12:
            cps.append(P)
    if not cps:  # start == goal
        cps.append(np.stack([s, t]))
    return cps


def _restriction_program(regions: Sequence[Polytope], seq: list[int], s: FloatArray,
                         t: FloatArray, vel: FloatArray, opts: SmoothOptions
                         ) -> tuple[Any, Any, Any, Any]:
    """Drake ``GcsTrajectoryOptimization`` through ``seq``: (program, source, main, target)."""
    import pydrake.geometry.optimization as _opt
    import pydrake.planning as _planning

    do: Any = _opt  # pydrake's stubs reject plain float arrays
    dp: Any = _planning
    sets = [do.HPolyhedron(regions[r].A, regions[r].b) for r in seq]
    gto = dp.GcsTrajectoryOptimization(s.shape[0])
    main = gto.AddRegions(sets, [(k, k + 1) for k in range(len(seq) - 1)], opts.order,
                          opts.h_min, opts.h_max, "main")
    src = gto.AddRegions([do.Point(s)], 0, 0.0, opts.h_max, "source")
    dst = gto.AddRegions([do.Point(t)], 0, 0.0, opts.h_max, "target")
    gto.AddEdges(src, main)
    gto.AddEdges(main, dst)
    if opts.time_weight > 0:
        gto.AddTimeCost(opts.time_weight)
    if opts.length_weight > 0:
        gto.AddPathLengthCost(opts.length_weight)
    gto.AddVelocityBounds(-vel, vel)
    if opts.continuity >= 1:
        gto.AddPathContinuityConstraints(1)
    return gto, src, main, dst


def smooth_trajectory(regions: Sequence[Polytope], sequence: Sequence[int], start: ArrayLike,
                      goal: ArrayLike, vel_limits: ArrayLike, acc_limits: ArrayLike,
                      options: SmoothOptions | None = None,
                      trajectory_options: TrajectoryOptions | None = None) -> SmoothResult:
    """Smooth trajectory through ``sequence`` by Drake's GCS convex restriction, then TOPPRA.

    Parameters
    ----------
    regions : sequence of Polytope
        All regions; ``sequence`` indexes into it.
    sequence : sequence of int
        Region sequence ``R_0 ∋ start, …, R_K ∋ goal`` (consecutive regions intersecting).
    start, goal : array_like of shape (n,)
    vel_limits, acc_limits : array_like of shape (n,)
        Joint velocity (rad/s) and acceleration (rad/s²) limits, > 0.
    options : SmoothOptions, optional
    trajectory_options : TrajectoryOptions, optional
        ``max_step``, ``n_gridpoints`` and ``speed`` (the fraction of the limits) of the
        retiming.

    Returns
    -------
    SmoothResult
        ``success`` False with ``status="solver_failed"`` when Drake's restriction fails.

    Raises
    ------
    InputError
        Empty sequence, bad indices or shapes, non-positive limits.
    """
    import pydrake.geometry.optimization as _opt
    import pydrake.planning as _planning
    import pydrake.solvers as _solvers

    do: Any = _opt  # pydrake's stubs reject plain float arrays
    dp: Any = _planning
    ds: Any = _solvers
    t0 = time.perf_counter()
    opts = options or SmoothOptions()
    topts = trajectory_options or TrajectoryOptions()
    seq = [int(r) for r in sequence]
    if not seq or min(seq) < 0 or max(seq) >= len(regions):
        raise InputError(f"smooth: sequence must be non-empty indices into {len(regions)} "
                         f"regions, got {seq}")
    n = regions[seq[0]].n_dim
    s, t, vel, acc = _check_inputs(n, start, goal, vel_limits, acc_limits)
    gto, src, main, dst = _restriction_program(regions, seq, s, t, vel, opts)
    gopts = do.GraphOfConvexSetsOptions()
    gopts.solver = ds.ClarabelSolver()
    gopts.restriction_solver = ds.ClarabelSolver()
    active = [src.Vertices()[0], *main.Vertices(), dst.Vertices()[0]]
    traj, result = gto.SolveConvexRestriction(active, gopts)
    if not result.is_success():
        return SmoothResult(False, "solver_failed",
                            f"Drake GCS restriction failed: {result.get_solution_result()}",
                            None, (), tuple(seq), float("nan"), time.perf_counter() - t0)
    drake_T = float(traj.end_time() - traj.start_time())
    cps = _control_points(dp.GcsTrajectoryOptimization.NormalizeSegmentTimes(traj), s, t)
    # one common parameter scale (keeps the normalized C¹ continuity) making |q'(s)| ≈ 1 on
    # average: TOPPRA is badly conditioned on slow parameterizations (huge ṡ²)
    chord = sum(float(np.sum(np.linalg.norm(np.diff(P, axis=0), axis=1))) for P in cps)
    scale = max(chord / len(cps), 1e-9)
    pieces = [_Bezier(P, scale) for P in cps]
    try:
        trj = _retime([pieces], vel * topts.speed, acc * topts.speed, topts, "smooth")
        # ratios relative to the robot's limits, as time_parameterize reports them
        trj = replace(trj, max_vel_ratio=trj.max_vel_ratio * topts.speed,
                      max_acc_ratio=trj.max_acc_ratio * topts.speed, speed=topts.speed)
    except (SolverError, ValueError, RuntimeError) as exc:  # TOPPRA numerical failure
        return SmoothResult(False, "solver_failed", f"retiming failed: {exc}", None,
                            tuple(cps), tuple(seq), drake_T, time.perf_counter() - t0)
    return SmoothResult(True, "solved",
                        f"smooth trajectory through {len(seq)} "
                        f"region{'' if len(seq) == 1 else 's'}, "
                        f"{trj.duration_s:.3f} s",
                        trj, tuple(cps), tuple(seq), drake_T, time.perf_counter() - t0)
