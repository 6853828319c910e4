"""Pose goals, goal sets and Cartesian approach/retreat moves of a planning query.

:meth:`Planner.plan <tango_planner.planning.session.Planner.plan>` takes exactly one of

* ``goal``: a joint configuration (the plain query; it comes here only with a Cartesian move);
* ``goal_pose``: a TCP pose (:class:`~tango_planner.planning.ik.Pose`); its safe IK solutions
  (:func:`~tango_planner.planning.ik.solve_ik`) are the candidate goals;
* ``goals``: several joint and/or pose goals ("any of these grasps"); the candidates of all.

The candidates form a *goal set*: one line-graph search from the start to a goal vertex joined
to every candidate's regions (:func:`~tango_planner.planning.gcs.goal_set_costs`) ranks them by
estimated cost (ties: higher p first); the best ``n_refine`` are planned without a trajectory
and the cheapest verified path wins (ties within 1e-9 relative: the higher PDF score). When
none of them verifies, the next candidates are planned one at a time until one does. The
search's favourite is planned with the query's options, the others without a trajectory (and planned
again in full only if one of them wins).

``approach = D`` makes the last D m of the path a straight TCP move along the tool axis (the
TCP frame's z axis; for the Panda the hand's approach direction) into the goal, ``retreat = D``
the first D m straight back along the start's tool axis, both made by
:func:`~tango_planner.planning.escape.cartesian_path` and verified with the rest of the path.
A candidate whose approach move leaves the safe set is dropped from the set.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import InputError
from tango_planner.planning.escape import cartesian_path
from tango_planner.planning.gcs import goal_set_costs
from tango_planner.planning.ik import IKOptions, IKResult, Pose, pose_kinematics, solve_ik
from tango_planner.planning.plan import PlanOptions, PlanResult, PlanStatus
from tango_planner.planning.restriction import path_cost
from tango_planner.planning.trajectory import Trajectory, TrajectoryOptions, time_parameterize
from tango_planner.planning.verify import densify, verify_path

__all__ = ["DEFAULT_REFINE", "GOAL_KEYS", "GoalCandidate", "goal_items", "json_goal", "plan_goals",
           "select_goal"]

FloatArray = NDArray[np.float64]

#: TCP travel per step (m) and straightness demanded (m) of approach and retreat moves.
CARTESIAN_STEP = 0.005
LINE_TOLERANCE = 5e-4
#: Candidates planned in full (best first by the goal-set search) before the cheapest is taken.
DEFAULT_REFINE = 3


class Planner(Protocol):
    """What this module needs of a :class:`~tango_planner.planning.session.Planner` (not
    imported: the session imports this module)."""

    @property
    def map(self) -> Any: ...

    def workspace(self) -> Any: ...

    def _plan_joint(self, start: ArrayLike, goal: ArrayLike, opts: PlanOptions
                    ) -> PlanResult: ...


@dataclass(frozen=True, eq=False)
class GoalCandidate:
    """One candidate goal configuration.

    Attributes
    ----------
    q : ndarray of shape (dof,)
    item : int
        Index of the goal it came from (in the query's ``goals``; 0 for ``goal``/``goal_pose``).
    p : float
        True density.
    source : str
        ``joint`` or the IK seed source (``regions``, ``tt``, ``uniform``).
    pre : ndarray of shape (dof,)
        Where the path to it ends before the approach move (``q`` itself without one).
    approach : ndarray of shape (m, dof) or None
        The approach polyline ``pre → q``.
    """

    q: FloatArray
    item: int
    p: float
    source: str
    pre: FloatArray
    approach: FloatArray | None = None


def goal_items(goal: Any, goal_pose: Any, goals: Any) -> list[Pose | ArrayLike]:
    """The query's goals as a list of Pose (pose goals) and arrays (joint goals).

    Raises
    ------
    InputError
        Not exactly one of the three given, an empty ``goals``, or a malformed pose.
    """
    given = [n for n, v in (("goal", goal), ("goal_pose", goal_pose), ("goals", goals))
             if v is not None]
    if len(given) != 1:
        raise InputError(f"give exactly one of goal, goal_pose and goals, got "
                         f"{', '.join(given) or 'none'}")
    if goal is not None:
        return [goal]
    if goal_pose is not None:
        return [Pose.parse(goal_pose)]
    if isinstance(goals, (str, bytes, Mapping)) or not isinstance(goals, Sequence) or \
            len(goals) == 0:
        raise InputError("goals must be a non-empty list of joint goals ([q1, …]) and pose "
                         "goals ({\"position\": [x, y, z], \"orientation\": [qx, qy, qz, qw]})")
    return [Pose.parse(g, f"goals[{i}]") if isinstance(g, (Mapping, Pose)) else g
            for i, g in enumerate(goals)]


def _fail(planner: Planner, s: FloatArray, status: PlanStatus, message: str,
          info: dict[str, Any], t0: float) -> PlanResult:
    robot = planner.map.robot
    dt = time.perf_counter() - t0
    return PlanResult(False, status, message, s, np.zeros(0), np.zeros((0, robot.dof)),
                      plan_time_s=dt, timings={"goals": dt}, robot=robot.name, goal_info=info)


def _candidates(planner: Planner, items: list[Pose | ArrayLike], ik: IKOptions,
                rng: Any) -> tuple[list[GoalCandidate], list[IKResult | None]]:
    """Safe candidates of every goal (joint goals: themselves if safe)."""
    m = planner.map
    out: list[GoalCandidate] = []
    iks: list[IKResult | None] = []
    for i, it in enumerate(items):
        if isinstance(it, Pose):
            r = solve_ik(m, it, ik, rng)
            iks.append(r)
            out.extend(GoalCandidate(q, i, float(p), src, q)
                       for q, p, src in zip(r.candidates, r.p, r.sources, strict=True))
            continue
        iks.append(None)
        q = m.robot.check_config(it, what="goal" if len(items) == 1 else f"goals[{i}]")
        rep = m.safe_set.classify(q[None])
        if rep.safe[0]:
            out.append(GoalCandidate(q, i, float(rep.p[0]), "joint", q))
    return out, iks


def _with_approach(planner: Planner, cands: list[GoalCandidate], distance: float,
                   opts: PlanOptions) -> list[GoalCandidate]:
    """The candidates whose approach move (``distance`` m along the tool axis) is safe."""
    m = planner.map
    kin = pose_kinematics(m.robot)
    out = []
    for c in cands:
        _, axis, _ = kin.tool_frame(c.q)
        path, ok = cartesian_path(c.q, kin.tool_frame, -axis, distance, m.robot.lower,
                                  m.robot.upper, m.safe_set, max_step=opts.max_step,
                                  step=CARTESIAN_STEP, line_tolerance=LINE_TOLERANCE)
        if ok:
            out.append(dataclasses.replace(c, pre=path[-1], approach=path[::-1].copy()))
    return out


def _better(r: PlanResult, b: PlanResult) -> bool:
    """Lower cost; within 1e-9 relative, the higher PDF score."""
    tol = 1e-9 * max(1.0, abs(b.cost))
    if r.cost < b.cost - tol:
        return True
    return abs(r.cost - b.cost) <= tol and (r.pdf_score or 0.0) > (b.pdf_score or 0.0)


def select_goal(planner: Planner, s: FloatArray, cands: list[GoalCandidate], opts: PlanOptions,
                n_refine: int = DEFAULT_REFINE) -> tuple[PlanResult, int, int, FloatArray]:
    """Plan to the goal set ``cands`` (their ``pre`` configurations) from ``s``.

    Returns
    -------
    (PlanResult, int, int, ndarray of shape (k,))
        The result, the chosen candidate's index, the number of plans run, and the goal-set
        search's cost estimates.
    """
    G = np.array([c.pre for c in cands])
    if len(cands) == 1:
        return planner._plan_joint(s, G[0], opts), 0, 1, np.array([np.nan])
    m = planner.map
    gws = planner.workspace().gcs_workspace(opts.gcs.k_nearest)
    est = goal_set_costs(gws, s, m.graph.containing(s), G,
                         [m.graph.containing(g) for g in G], opts.cost)
    order = sorted(range(len(cands)), key=lambda i: (est[i], -cands[i].p))
    # the search's favourite is planned with the query's options, the others without a
    # trajectory (planned again in full only if one of them wins); candidates in no region
    # (estimate inf, an attach each) only while nothing has verified
    quick = dataclasses.replace(opts, time_parameterize=False, smooth=False)
    best: tuple[int, PlanResult] | None = None
    first: PlanResult | None = None
    n = 0
    for rank, i in enumerate(order):
        if best is not None and (rank >= n_refine or not np.isfinite(est[i])):
            break
        r = planner._plan_joint(s, G[i], opts if rank == 0 else quick)
        n += 1
        first = first or r
        if r.success and (best is None or _better(r, best[1])):
            best = (i, r)
    if best is None:
        assert first is not None
        return first, order[0], n, est
    i, r = best
    if i != order[0] and (opts.time_parameterize or opts.smooth):
        r = planner._plan_joint(s, G[i], opts)
        n += 1
    return r, i, n, est


def _pose_json(planner: Planner, items: list[Pose | ArrayLike], iks: list[IKResult | None],
               chosen: GoalCandidate | None, ik: IKOptions) -> dict[str, Any] | None:
    """The ``goal_pose`` object: target, reached pose and errors, IK time and candidates."""
    item = chosen.item if chosen is not None else next(
        (i for i, r in enumerate(iks) if r is not None), None)
    if item is None:
        return None
    target = items[item]
    r = iks[item]
    if not isinstance(target, Pose) or r is None:
        return None
    out: dict[str, Any] = {
        **target.to_json(), "position_tolerance_m": ik.position_tolerance,
        "orientation_tolerance_deg": math.degrees(ik.orientation_tolerance),
        "ik_status": r.status, "ik_message": r.message,
        "ik_time_s": sum(x.time_s for x in iks if x is not None),
        "n_candidates": int(r.candidates.shape[0]), "n_starts": r.n_starts,
        "first_p": float(r.p[0]) if r.p.size else None,
        "reached": None, "position_error_m": None, "orientation_error_deg": None,
        "goal_p": None, "source": None}
    if chosen is not None:
        reached = pose_kinematics(planner.map.robot).pose(chosen.q)
        dp, da = target.error(reached)
        out.update(reached=reached.to_json(), position_error_m=dp,
                   orientation_error_deg=math.degrees(da), goal_p=chosen.p,
                   source=chosen.source)
    return out


def _retreat(planner: Planner, s: FloatArray, distance: float, opts: PlanOptions
             ) -> FloatArray | None:
    """The retreat polyline from ``s`` (``distance`` m back along its tool axis), or None."""
    m = planner.map
    kin = pose_kinematics(m.robot)
    _, axis, _ = kin.tool_frame(s)
    path, ok = cartesian_path(s, kin.tool_frame, -axis, distance, m.robot.lower,
                              m.robot.upper, m.safe_set, max_step=opts.max_step,
                                  step=CARTESIAN_STEP, line_tolerance=LINE_TOLERANCE)
    return path if ok else None


def _stitch(planner: Planner, res: PlanResult, s: FloatArray, c: GoalCandidate,
            head: FloatArray | None, opts: PlanOptions) -> tuple[PlanResult, dict[str, Any]]:
    """The path retreat + planned + approach, verified and re-timed as a whole."""
    m = planner.map
    tail = c.approach
    parts = [head if head is not None else s[None], res.waypoints[1:]]
    if tail is not None:
        parts.append(tail[1:])
    wps = np.vstack(parts)
    n = wps.shape[0]
    cart = {"approach": None if tail is None else {
                "distance_m": None, "waypoints": [n - tail.shape[0], n - 1]},
            "retreat": None if head is None else {
                "distance_m": None, "waypoints": [0, head.shape[0] - 1]}}
    check = verify_path(densify(wps, opts.max_step), m.safe_set)
    if not check.ok:
        return dataclasses.replace(res, success=False, status=PlanStatus.CARTESIAN_FAILED,
                                   message=f"path with the Cartesian moves failed the dense "
                                   f"re-check ({check.message})", start=s, goal=c.q,
                                   waypoints=wps, trajectory=None), cart
    traj: Trajectory | None = None
    pdf = check.min_p
    ok = True
    if opts.time_parameterize:
        robot = m.robot
        # straight moves end exactly at their vertices: stop at each (no region to blend in)
        traj = time_parameterize(wps, robot.velocity_limits, robot.acceleration_limits,
                                 TrajectoryOptions(method="stop", max_step=opts.timing.max_step,
                                                   speed=opts.timing.speed))
        tc = verify_path(traj.positions, m.safe_set)
        ok, pdf = tc.ok, tc.min_p
    extra = sum(path_cost(x, opts.cost) for x in (head, tail) if x is not None)
    return dataclasses.replace(
        res, success=ok, status=PlanStatus.SOLVED if ok else PlanStatus.TRAJECTORY_FAILED,
        message=res.message + ("" if ok else "; trajectory with the Cartesian moves unsafe"),
        start=s, goal=c.q, waypoints=wps, cost=res.cost + extra,
        path_length=path_cost(wps, "length"), trajectory=traj, pdf_score=pdf,
        n_verified=check.n_checked, smoothed=False), cart


def _check_distances(planner: Planner, approach: float, retreat: float) -> None:
    """InputError for a negative or non-finite distance; ConfigError (from
    :class:`~tango_planner.planning.ik.PoseKinematics`) for Cartesian moves on a robot
    without a pinocchio model."""
    for name, v in (("approach", approach), ("retreat", retreat)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (
                math.isfinite(v) and v >= 0):
            raise InputError(f"{name} must be a distance ≥ 0 in m, got {v!r}")
    if approach or retreat:
        pose_kinematics(planner.map.robot)


def _no_candidates(planner: Planner, s: FloatArray, items: list[Pose | ArrayLike],
                   iks: list[IKResult | None], iko: IKOptions, opts: PlanOptions,
                   t0: float) -> PlanResult:
    """The answer when no goal has a safe candidate: joint goals only → the usual
    ``goal_unsafe``; else ``no_ik_solution`` with the IK's causes."""
    if all(r is None for r in iks):
        first = items[0]
        assert not isinstance(first, Pose)
        return planner._plan_joint(s, first, opts)
    info = {"goal_pose": _pose_json(planner, items, iks, None, iko)}
    why = "; ".join(r.message for r in iks if r is not None)
    return _fail(planner, s, PlanStatus.NO_IK_SOLUTION, f"no safe goal: {why}", info, t0)


def plan_goals(planner: Planner, start: ArrayLike, opts: PlanOptions, *, goal: Any = None,
               goal_pose: Any = None, goals: Any = None, ik: IKOptions | None = None,
               approach: float = 0.0, retreat: float = 0.0, rng: Any = 0,
               n_refine: int = DEFAULT_REFINE) -> PlanResult:
    """Plan from ``start`` to a joint goal, a pose goal or a goal set, with optional Cartesian
    approach/retreat moves (see the module docstring).

    Parameters
    ----------
    planner : Planner
    start : array_like of shape (dof,)
    opts : PlanOptions
        Resolved.
    goal, goal_pose, goals
        Exactly one: joint goal (dof,); pose (:meth:`Pose.parse` input); list of either.
    ik : IKOptions, optional
    approach, retreat : float
        m (≥ 0).
    rng : Generator, int or None
        Of the IK's uniform starts.
    n_refine : int

    Returns
    -------
    PlanResult
        ``goal_info`` holds the ``goal_pose``, ``goal_set`` and ``cartesian`` JSON objects.
        ``no_ik_solution`` when no pose goal has a safe IK solution, ``cartesian_failed`` when
        every candidate's approach (or the start's retreat) move leaves the safe set.

    Raises
    ------
    InputError
        Not exactly one goal kind, a malformed pose or joint goal, a bad start, or a negative
        or non-finite approach/retreat distance.
    """
    t0 = time.perf_counter()
    _check_distances(planner, approach, retreat)
    items = goal_items(goal, goal_pose, goals)
    iko = ik or IKOptions()
    s = planner.map.robot.check_config(start, what="start")
    cands, iks = _candidates(planner, items, iko, rng)
    t_ik = time.perf_counter() - t0
    info: dict[str, Any] = {}
    if not cands:
        return _no_candidates(planner, s, items, iks, iko, opts, t0)
    head = None
    if retreat > 0:
        if not planner.map.safe_set(s[None])[0]:
            return planner._plan_joint(s, cands[0].q, opts)  # start_unsafe and its reason
        head = _retreat(planner, s, retreat, opts)
        if head is None:
            return _fail(planner, s, PlanStatus.CARTESIAN_FAILED, f"the retreat move "
                         f"({retreat:g} m back along the tool axis) leaves the safe set",
                         info, t0)
    n_all = len(cands)
    if approach > 0:
        cands = _with_approach(planner, cands, approach, opts)
        if not cands:
            return _fail(planner, s, PlanStatus.CARTESIAN_FAILED, f"the approach move "
                         f"({approach:g} m along the tool axis) leaves the safe set for every "
                         f"one of the {n_all} goal candidates", info, t0)
    s_eff = s if head is None else head[-1]
    res, i, n_planned, est = select_goal(planner, s_eff, cands, opts, n_refine)
    c = cands[i]
    info["goal_pose"] = _pose_json(planner, items, iks, c, iko)
    info["goal_set"] = {"n_goals": len(items), "n_candidates": n_all, "chosen": i,
                        "chosen_goal": c.item, "chosen_p": c.p, "n_planned": n_planned,
                        "estimated_costs": est.tolist(), "candidate_p": [x.p for x in cands]}
    timings = {**res.timings, "ik": t_ik}
    if head is not None or c.approach is not None:
        if res.success:
            res, cart = _stitch(planner, res, s, c, head, opts)
            for key, d in (("approach", approach), ("retreat", retreat)):
                if cart[key] is not None:
                    cart[key]["distance_m"] = d
            info["cartesian"] = cart
        else:
            res = dataclasses.replace(res, start=s, goal=c.q)
    return dataclasses.replace(res, goal_info=info, timings=timings,
                               plan_time_s=res.plan_time_s + t_ik)


#: The goal keys of a JSON query (batch line, ``POST /plan``): exactly one is given.
GOAL_KEYS = ("goal", "goal_pose", "goals")


def json_goal(obj: Mapping[str, Any]) -> dict[str, Any]:
    """The goal of a JSON query as keyword arguments of :meth:`Planner.plan
    <tango_planner.planning.session.Planner.plan>`: ``{"goal": [...]}`` (joint, rad),
    ``{"goal_pose": {"position": [x, y, z], "orientation": [qx, qy, qz, qw]}}`` or
    ``{"goals": [joint or pose, ...]}``.

    Raises
    ------
    InputError
        Not exactly one goal key, a malformed pose, a joint goal that is not a non-empty list
        of finite numbers.
    """
    given = [k for k in GOAL_KEYS if obj.get(k) is not None]
    if len(given) != 1:
        raise InputError(f"give exactly one of 'goal', 'goal_pose' and 'goals', got "
                         f"{', '.join(repr(k) for k in given) or 'none'}")
    key = given[0]
    val = obj[key]
    if key == "goal":
        return {"goal": _joint(val, "goal")}
    if key == "goal_pose":
        if not isinstance(val, Mapping):
            raise InputError("goal_pose must be an object {\"position\": [x, y, z], "
                             "\"orientation\": [qx, qy, qz, qw]}")
        return {"goal_pose": Pose.parse(val)}
    if not isinstance(val, list) or not val:
        raise InputError("goals must be a non-empty list of joint goals and pose objects")
    return {"goals": [Pose.parse(g, f"goals[{i}]") if isinstance(g, Mapping) else
                      _joint(g, f"goals[{i}]") for i, g in enumerate(val)]}


def _joint(value: Any, what: str) -> FloatArray:
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",")]
        try:
            value = [float(v) for v in value]
        except ValueError:
            raise InputError(f"{what}: expected comma-separated numbers (rad)") from None
    if not isinstance(value, list) or not value or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise InputError(f"{what} must be a non-empty list of numbers (rad), got {value!r}"[:200])
    x = np.array(value, dtype=np.float64)
    if not np.all(np.isfinite(x)):
        raise InputError(f"{what} has non-finite values: {value!r}"[:200])
    return x
