"""Tool-frame escape moves: how an endpoint in a pocket of the scene reaches the region graph.

A grasp inside a shelf or a box is a safe configuration that no map region reaches: the regions
are convex and the pocket is thin, and a straight joint-space segment to the nearest region
sweeps the hand through the shelf board. The way out is the way in, reversed: a straight
Cartesian motion of the TCP along the tool axis (a *retreat*, as MoveIt's pick pipeline does
after a grasp), or upwards, with the tool's orientation held. :func:`escape_path` walks such
motions with :func:`cartesian_path` — the planner's one straight Cartesian move, which also
makes the approach and retreat moves of pose goals — in small TCP steps, resolved with damped
least squares on the 6-D geometric Jacobian
(:meth:`~tango_planner.robots.kinematics.SerialChainKinematics.tool_frame`), checks every step
densely against the true safe set, and at regular distances asks the caller whether the current
configuration can enter the graph (it is in a region, or a straight connector reaches one).

The returned polyline is checked at ``max_step`` rad like every other piece of a returned path,
and the planner verifies the whole path again before reporting it. Robots whose kinematics has no
``tool_frame`` (the planar arms) have no escape moves.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.verify import densify

__all__ = ["ESCAPE_DIRECTIONS", "cartesian_path", "escape_directions", "escape_path"]

FloatArray = NDArray[np.float64]
#: ``q → (TCP position (3,), tool axis (3,), Jacobian (6, dof))``.
ToolFrame = Callable[[FloatArray], tuple[FloatArray, FloatArray, FloatArray]]

#: The directions tried, in this order (see :func:`escape_directions`).
ESCAPE_DIRECTIONS = ("retreat", "up", "retreat+up")

#: TCP travel per step (m), damping of the least-squares step, weight of the orientation rows
#: (m per rad: translation comes first where the arm cannot hold both), largest joint step (rad).
#: The orientation is held by feeding the rotation accumulated so far back into the next step.
_STEP_M = 0.01
_DAMPING = 0.02
_ROT_WEIGHT = 0.5
_MAX_JOINT_STEP = 0.1
#: Correction steps per line point when a ``line_tolerance`` is demanded.
_CORRECTIONS = 3
#: Ask for an entry after these many steps (cm of travel; the gaps grow, since each ask costs a
#: connector search), and at the end of the walk.
_CHECKPOINTS = frozenset((3, 6, 10, 15, 21, 28, 36, 45, 55, 66, 78, 91))
#: Cosine above which two escape directions count as one.
_SAME_DIRECTION = 0.9
#: No entry is asked for before this many steps (the endpoint's own connectors already failed).
_MIN_ASK_STEPS = 3


def escape_directions(axis: FloatArray) -> list[tuple[str, FloatArray]]:
    """The escape directions of a tool with unit ``axis`` (world frame), as unit 3-vectors.

    ``retreat`` is ``−axis`` (back along the approach), ``up`` the base frame's +z,
    ``retreat+up`` their normalised sum. A zero ``axis`` (no tool offset) gives ``up`` only;
    ``retreat+up`` is left out when the two nearly cancel, and a direction within about 25° of
    an earlier one is left out (a tool pointing down retreats upwards).

    Parameters
    ----------
    axis : ndarray of shape (3,)

    Returns
    -------
    list of (str, ndarray of shape (3,))
    """
    up = np.array([0.0, 0.0, 1.0])
    if not np.linalg.norm(axis) > 0.5:
        return [("up", up)]
    cands = [("retreat", -axis), ("up", up)]
    mix = up - axis
    if np.linalg.norm(mix) > 0.5:
        cands.append(("retreat+up", mix / np.linalg.norm(mix)))
    out: list[tuple[str, FloatArray]] = []
    for name, d in cands:  # a tool pointing down retreats upwards: walk that way once
        if all(float(np.dot(d, e)) < _SAME_DIRECTION for _, e in out):
            out.append((name, d))
    return out


def cartesian_path(x: FloatArray, tool_frame: ToolFrame, direction: FloatArray,
                   distance: float, lower: FloatArray, upper: FloatArray, safe_set: SafeSet, *,
                   max_step: float, step: float = _STEP_M,
                   visit: Callable[[int, FloatArray, bool, int], bool] | None = None,
                   line_tolerance: float | None = None) -> tuple[FloatArray, bool]:
    """Move the TCP of ``x`` straight along ``direction`` for ``distance`` m, orientation held.

    The one Cartesian move of the planner: escape moves (:func:`escape_path`) and the approach
    and retreat moves of grasps (:mod:`~tango_planner.planning.goals`), as MoveIt's
    ``computeCartesianPath``. The TCP is driven through the points ``p0 + k·h·direction``
    (``h ≤ step``, ``k = 1 … n``, ``n·h = distance``) by damped least squares on the 6-D
    geometric Jacobian, with the position error to the line point and the rotation accumulated
    so far fed back at each step (no drift along the line; translation weighted before
    orientation where the arm cannot hold both); each step is clipped to the joint limits and
    to 0.1 rad, and checked densely (``max_step`` rad, ∞-norm) against the true safe set.

    Parameters
    ----------
    x : ndarray of shape (dof,)
        A safe configuration.
    tool_frame : callable
        ``q → (position (3,), axis (3,), jacobian (6, dof))`` (world frame), as
        :meth:`~tango_planner.robots.kinematics.SerialChainKinematics.tool_frame`.
    direction : ndarray of shape (3,)
        Unit direction (world frame).
    distance : float
        TCP travel in m (> 0).
    lower, upper : ndarray of shape (dof,)
        Joint limits.
    safe_set : SafeSet
    max_step : float
        Check spacing in rad (> 0).
    step : float
        Largest TCP travel per step, m.
    visit : callable, optional
        ``visit(k, q, blocked, n_accepted) → stop``, called after step ``k`` (1-based) with the
        last accepted configuration; a True return ends the walk there (escape moves ask for a
        way into the graph this way).
    line_tolerance : float, optional
        Straightness demanded (m): up to three correction steps per line point, and the walk
        fails where a vertex is farther than this from the line or from its point along it
        (approach and retreat moves: 0.5 mm; escape moves: None, best effort).

    Returns
    -------
    (ndarray of shape (m, dof), bool)
        The polyline from ``x`` (first row) through every accepted step, and whether it went
        the whole ``distance`` (False: a step left the safe set or did not move, or a vertex
        left the ``line_tolerance``; without one, True only says that every step was taken).
    """
    n_steps = max(1, int(np.ceil(distance / step - 1e-9)))
    h = distance / n_steps
    d = np.asarray(direction, dtype=np.float64)
    q = np.array(x, dtype=np.float64)
    p0, _, _ = tool_frame(q)
    path = [q.copy()]
    turned = np.zeros(3)  # the tool's rotation so far (first order), corrected each step
    n_sub = 1 if line_tolerance is None else _CORRECTIONS
    for k in range(1, n_steps + 1):
        n_before = len(path)
        q, turned, blocked = _step_to(q, p0 + d * (k * h), turned, tool_frame, lower, upper,
                                      safe_set, max_step, n_sub, line_tolerance, path)
        if line_tolerance is not None and not _on_line(
                [tool_frame(v)[0] for v in path[n_before:]], p0, d, line_tolerance,
                (k - 1) * h, k * h, final=not blocked):
            return np.vstack(path[:n_before]), False  # the arm cannot follow the line here
        if visit is not None and visit(k, q, blocked, len(path) - 1):
            return np.vstack(path), False
        if blocked:
            return np.vstack(path), False
    return np.vstack(path), True


def _step_to(q: FloatArray, target: FloatArray, turned: FloatArray, tool_frame: ToolFrame,
             lower: FloatArray, upper: FloatArray, safe_set: SafeSet, max_step: float,
             n_sub: int, line_tolerance: float | None, path: list[FloatArray]
             ) -> tuple[FloatArray, FloatArray, bool]:
    """Up to ``n_sub`` damped least-squares steps of the TCP towards the line point ``target``
    (each checked densely, appended to ``path``): the last configuration, the rotation turned
    so far, and whether a step was blocked."""
    weights = np.array([1.0, 1.0, 1.0, _ROT_WEIGHT, _ROT_WEIGHT, _ROT_WEIGHT])
    for sub in range(n_sub):
        p, _, jac = tool_frame(q)
        if sub and line_tolerance is not None and \
                float(np.linalg.norm(target - p)) <= 0.25 * line_tolerance:
            break
        jw = jac * weights[:, None]
        twist = np.concatenate([target - p, -turned]) * weights
        dq = jw.T @ np.linalg.solve(jw @ jw.T + _DAMPING**2 * np.eye(6), twist)
        big = float(np.max(np.abs(dq)))
        if big > _MAX_JOINT_STEP:
            dq *= _MAX_JOINT_STEP / big
        qn = np.clip(q + dq, lower, upper)
        if np.array_equal(qn, q) or not safe_set.all_safe(
                densify(np.vstack([q, qn]), max_step)[1:]):
            return q, turned, True
        turned = turned + jac[3:] @ (qn - q)
        q = qn
        path.append(q.copy())
    return q, turned, False


def _on_line(points: list[FloatArray], p0: FloatArray, d: FloatArray, tol: float,
             a: float, b: float, *, final: bool) -> bool:
    """Whether every TCP position of ``points`` is within ``tol`` of the line ``p0 + t·d``,
    ``a − tol ≤ t ≤ b + tol``, and (``final``) the last is within ``tol`` of ``t = b``."""
    for i, p in enumerate(points):
        off = p - p0
        t = float(off @ d)
        if float(np.linalg.norm(off - t * d)) > tol or not a - tol <= t <= b + tol:
            return False
        if final and i == len(points) - 1 and abs(t - b) > tol:
            return False
    return True


def escape_path(x: FloatArray, tool_frame: ToolFrame,
                lower: FloatArray, upper: FloatArray, safe_set: SafeSet,
                entry: Callable[[FloatArray], FloatArray | None], *, distance: float,
                max_step: float) -> tuple[FloatArray, str] | None:
    """Walk the TCP out of a pocket until the graph can be entered.

    Each direction of :func:`escape_directions` is walked with :func:`cartesian_path`.

    Parameters
    ----------
    x : ndarray of shape (dof,)
        A safe endpoint.
    tool_frame : callable
        ``q → (position (3,), axis (3,), jacobian (6, dof))``, as
        :meth:`~tango_planner.robots.kinematics.SerialChainKinematics.tool_frame`.
    lower, upper : ndarray of shape (dof,)
        Joint limits (steps are clipped to them).
    safe_set : SafeSet
        Every step is checked against it at ``max_step`` rad (∞-norm).
    entry : callable
        ``q → e or None``: a point of a map region that ``q`` reaches safely (``q`` itself if it
        is in a region, or a connector's entry point), asked after 3, 6, 10, 15, 21, 28, 36,
        45, … cm of travel and where the walk ends (blocked, or at ``distance``).
    distance : float
        Largest TCP travel per direction in m (> 0).
    max_step : float
        Check spacing in rad (> 0).

    Returns
    -------
    (ndarray of shape (k, dof), str) or None
        The polyline from ``x`` (first row) through the steps to the entry point (last row) and
        the direction's name; None when no direction leads to an entry within ``distance``.
    """
    _, axis, _ = tool_frame(x)
    n_steps = int(np.floor(distance / _STEP_M + 1e-9))
    if n_steps < 1:
        return None
    for name, d in escape_directions(axis):
        found: list[FloatArray] = []

        def visit(k: int, q: FloatArray, blocked: bool, n_acc: int,
                  found: list[FloatArray] = found) -> bool:
            # ask at the checkpoints and where the walk ends, never twice for one q
            asked = ((k in _CHECKPOINTS or blocked or k == n_steps)
                     and n_acc >= _MIN_ASK_STEPS
                     and not (blocked and k - 1 in _CHECKPOINTS))
            if not asked:
                return False
            e = entry(q)
            if e is None:
                return False
            found.append(np.asarray(e, dtype=np.float64))
            return True

        path, _ = cartesian_path(x, tool_frame, d, n_steps * _STEP_M, lower, upper, safe_set,
                                 max_step=max_step, visit=visit)
        if found:
            e = found[0]
            if not np.array_equal(e, path[-1]):
                path = np.vstack([path, e])
            return path, name
    return None
