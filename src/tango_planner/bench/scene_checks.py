"""Checks shared by the scene benchmarks (``tango bench mbm``, ``tango bench iriszo``).

The Panda of the MotionBenchMaker problems (seven free joints, fingers at a fixed opening), the
classification of configurations into collision-free and safe with one collision pass, the
re-check of a returned path at a fine spacing, safe uniform samples by rejection, and the
independent check of regions on i.i.d. points inside them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.robots.robot import Robot

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
#: An H-polytope as ``(A, b)``: ``{x : A x ≤ b}``.
HPoly = tuple[FloatArray, FloatArray]

__all__ = ["check_regions", "free_and_safe", "panda7", "recheck_path", "sample_safe",
           "union_contains"]


def panda7(fingers: float) -> Robot:
    """The built-in 7-joint Panda with both fingers locked at ``fingers`` m (0: closed).

    Raises
    ------
    InputError
        ``fingers`` outside the finger's range.
    """
    from tango_planner.robots import load_robot
    from tango_planner.robots.robot import RobotSpec
    from tango_planner.robots.urdf import FINGER_PARAM

    params = ((FINGER_PARAM, float(fingers)),) if fingers else ()
    return load_robot(RobotSpec(name="panda7", params=params))


def free_and_safe(q: FloatArray, robot: Robot, safe_set: Any) -> tuple[BoolArray, BoolArray]:
    """Classify configurations with one collision pass.

    Parameters
    ----------
    q : ndarray of shape (n, dof)
    robot : Robot
        Its ``in_collision`` covers self-collision and, for a scene robot, the world.
    safe_set : SafeSet
        Supplies ``p ≥ τ`` (its own collision check is not repeated).

    Returns
    -------
    free : ndarray of bool, shape (n,)
        Within the limits and free of collision.
    safe : ndarray of bool, shape (n,)
        ``free`` and ``p ≥ τ``.
    """
    free = np.asarray(robot.within_limits(q), dtype=bool)
    if free.any():
        free[free] = ~np.asarray(robot.in_collision(q[free]), dtype=bool)
    safe = free.copy()
    if safe.any():
        safe[safe] = np.asarray(safe_set.classify(q[safe], check_collision=False).safe,
                                dtype=bool)
    return free, safe


def recheck_path(waypoints: FloatArray, robot: Robot, safe_set: Any, step: float
                 ) -> tuple[bool, bool]:
    """Re-check a polyline at ``step`` rad (∞-norm) against the robot's scene.

    Returns
    -------
    collision_free : bool
        Every sample within the limits and free of self and world collision.
    safe : bool
        Every sample also has ``p ≥ τ``.
    """
    from tango_planner.planning.verify import densify

    free, safe = free_and_safe(densify(waypoints, step), robot, safe_set)
    return bool(free.all()), bool(safe.all())


def sample_safe(robot: Robot, safe_set: Callable[[FloatArray], Any], n: int,
                rng: np.random.Generator, batch: int = 64) -> FloatArray:
    """``n`` uniform joint configurations in the safe set, by rejection (in draw order).

    Parameters
    ----------
    robot : Robot
        The joint box.
    safe_set : callable
        ``(m, dof) → (m,) bool`` (e.g. a ``SafeSet``).
    n : int
        Samples wanted (≥ 0).
    rng : Generator
    batch : int
        Draws per round (at least ``4 n``).

    Returns
    -------
    ndarray of shape (n, dof)

    Raises
    ------
    SolverError
        No safe draw among the first 1000 rounds.
    """
    from tango_planner.errors import SolverError

    out: list[FloatArray] = []
    got = 0
    for _ in range(1000):
        if got >= n:
            break
        q = rng.uniform(robot.lower, robot.upper, size=(max(batch, 4 * n), robot.dof))
        keep = q[np.asarray(safe_set(q), dtype=bool)]
        out.append(keep)
        got += keep.shape[0]
    if got < n:
        raise SolverError(f"sample_safe: {got} of {n} safe samples after 1000 rounds")
    return np.concatenate(out)[:n] if out else np.empty((0, robot.dof))


def union_contains(polys: list[HPoly], q: FloatArray, tol: float = 1e-9) -> BoolArray:
    """Flags of the rows of ``q`` inside at least one of the H-polytopes (within ``tol``)."""
    inside = np.zeros(q.shape[0], dtype=bool)
    for A, b in polys:
        todo = ~inside
        if not todo.any():
            break
        inside[todo] = np.all(q[todo] @ A.T <= b + tol, axis=1)
    return inside


def check_regions(polys: list[HPoly], n: int, rng: np.random.Generator, robot: Robot,
                  safe_set: Any, drake_free: Callable[[FloatArray], BoolArray] | None = None
                  ) -> list[dict[str, float]]:
    """Per region, the share of ``n`` i.i.d. uniform points inside it that collide (TANGO's
    model), that are unsafe, and (with ``drake_free``) that Drake's checker finds colliding.

    A region that cannot be sampled (empty or too thin) gets NaN shares.
    """
    from tango_planner.errors import SolverError
    from tango_planner.regions.certify import sample_uniform
    from tango_planner.regions.polytope import Polytope

    nan = float("nan")
    out = []
    for A, b in polys:
        try:
            x = sample_uniform(Polytope(A, b), n, rng)
        except SolverError:
            out.append({"collision": nan, "unsafe": nan, "drake_collision": nan})
            continue
        free, safe = free_and_safe(x, robot, safe_set)
        out.append({"collision": float(np.mean(~free)), "unsafe": float(np.mean(~safe)),
                    "drake_collision": (float(np.mean(~drake_free(x))) if drake_free
                                        else nan)})
    return out
