"""OMPL 2.0 planners (RRT, RRTConnect, PRM) on TANGO's safe set, for side-by-side comparison.

Validity is exactly TANGO's: inside the joint limits, free of self-collision and of collision with
the robot's scene (if it has one), and true ``p ≥ τ`` (a :class:`~tango_planner.metrics.SafeSet`).
Motions are checked by a batched ``ob.MotionValidator`` that samples each segment at
``resolution`` rad (∞-norm spacing, the same as TANGO's path verification) and classifies all
samples in one call; this is equivalent to OMPL's discrete motion validator at that resolution,
only batched.

OMPL's random numbers come from its global seed (``ou.RNG.setSeed``); :class:`OmplPlanner` sets it
from ``rng`` before each query and uses exact-solution termination for RRT/RRTConnect, so results
are reproducible for a given seed (within one process) as long as the time limit is not hit.

The asymptotically optimal planners (``rrtstar``: RRT*, ``bitstar``: BIT*) minimise path length
(``PathLengthOptimizationObjective``) and, as they are meant to, use the whole ``time_limit``
refining their path; their result is the best exact solution found by then (not reproducible:
how far they get depends on the machine's speed).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.ompl_space import OmplSafeSpace, densify_segment_points

__all__ = ["BaselineResult", "OmplOptions", "OmplPlanner", "OmplSafeSpace",
           "densify_segment_points"]

FloatArray = NDArray[np.float64]
PlannerName = Literal["rrt", "rrtconnect", "prm", "rrtstar", "bitstar"]
#: Planners that optimise path length over the whole time limit.
OPTIMIZING = ("rrtstar", "bitstar")


@dataclass(frozen=True)
class OmplOptions:
    """Options of an OMPL baseline.

    Attributes
    ----------
    planner : {"rrt", "rrtconnect", "prm", "rrtstar", "bitstar"}
        OMPL planner (PRM keeps its roadmap across queries: multi-query, like TANGO's map;
        RRT* and BIT* minimise path length).
    time_limit : float
        Seconds per query (> 0): the most RRT/RRTConnect/PRM may take (they stop at the first
        solution), the time RRT*/BIT* spend refining.
    resolution : float
        Motion-checking spacing in rad (∞-norm), > 0.
    simplify : bool
        Apply ``PathSimplifier.simplifyMax`` to the raw path.
    roadmap_time : float
        PRM only: seconds spent growing the roadmap once before the first query.
    range : float or None
        RRT/RRTConnect maximum extension length in rad (None = OMPL default).
    """

    planner: PlannerName = "rrt"
    time_limit: float = 5.0
    resolution: float = 0.01
    simplify: bool = False
    roadmap_time: float = 5.0
    range: float | None = None

    def __post_init__(self) -> None:
        if self.planner not in ("rrt", "rrtconnect", "prm", *OPTIMIZING):
            raise ConfigError(f"planner must be rrt, rrtconnect, prm, rrtstar or bitstar, got "
                              f"{self.planner!r}")
        if not self.time_limit > 0 or not self.resolution > 0 or not self.roadmap_time > 0:
            raise ConfigError("time_limit, resolution and roadmap_time must be > 0")

    @property
    def label(self) -> str:
        """Display name, e.g. ``RRT+simplify``."""
        base = {"rrt": "RRT", "rrtconnect": "RRTConnect", "prm": "PRM", "rrtstar": "RRT*",
                "bitstar": "BIT*"}[self.planner]
        return base + ("+simplify" if self.simplify else "")


@dataclass(frozen=True)
class BaselineResult:
    """Result of one baseline query.

    Attributes
    ----------
    success : bool
    status : str
        ``"solved"``, ``"timeout"`` or ``"invalid_endpoint"``.
    waypoints : ndarray of shape (k, dof)
        Vertices of the returned piecewise-linear path (empty when unsuccessful).
    plan_time_s : float
        Wall time of the query (planning plus simplification; PRM excludes the roadmap).
    raw_waypoints : ndarray of shape (k, dof) or None
        The path as the planner returned it, before simplification (with ``simplify`` off:
        ``waypoints``; None when unsuccessful).
    raw_time_s : float
        Wall time up to the raw path, without the simplification (NaN when unsuccessful).
    """

    success: bool
    status: str
    waypoints: FloatArray
    plan_time_s: float
    raw_waypoints: FloatArray | None = None
    raw_time_s: float = float("nan")


class OmplPlanner:
    """An OMPL planner on the safe set ``safe_set``.

    Parameters
    ----------
    safe_set : SafeSet
    options : OmplOptions

    Raises
    ------
    DependencyMissingError
        OMPL is not importable.
    """

    def __init__(self, safe_set: SafeSet, options: OmplOptions | None = None) -> None:
        self.safe_set = safe_set
        self.options = options or OmplOptions()
        self._ompl = OmplSafeSpace(safe_set, self.options.resolution)
        self._ob, self._og, self._ou = self._ompl.ob, self._ompl.og, self._ompl.ou
        self._space, self._si = self._ompl.space, self._ompl.si
        self.dof = self._ompl.dof
        self._prm: Any = None

    @property
    def n_state_checks(self) -> int:
        """Validity-checker calls so far."""
        return self._ompl.n_state_checks

    @property
    def n_motion_checks(self) -> int:
        """Motion-validator calls so far."""
        return self._ompl.n_motion_checks

    def prepare(self) -> dict[str, float]:
        """Do the one-off work before the first query (PRM: grow the roadmap once).

        Returns
        -------
        dict
            ``roadmap_time_s``, ``milestones`` and ``edges`` (zeros for single-query planners).
        """
        if self.options.planner != "prm":
            return {"roadmap_time_s": 0.0, "milestones": 0.0, "edges": 0.0}
        t0 = time.perf_counter()
        prm = self._make_planner()
        return {"roadmap_time_s": time.perf_counter() - t0,
                "milestones": float(prm.milestoneCount()), "edges": float(prm.edgeCount())}

    def _make_planner(self) -> Any:
        og = self._og
        name = self.options.planner
        if name == "prm":
            if self._prm is None:
                self._prm = og.PRM(self._si)
                pdef = self._ob.ProblemDefinition(self._si)
                self._prm.setProblemDefinition(pdef)
                self._prm.setup()
                self._prm.growRoadmap(self.options.roadmap_time)
            else:
                self._prm.clearQuery()
            return self._prm
        if name == "rrtstar":
            return og.RRTstar(self._si)
        if name == "bitstar":
            return og.BITstar(self._si)
        p = og.RRT(self._si) if name == "rrt" else og.RRTConnect(self._si)
        if self.options.range is not None:
            p.setRange(float(self.options.range))
        return p

    def plan(self, start: FloatArray, goal: FloatArray, rng: RngLike = None) -> BaselineResult:
        """Plan from ``start`` to ``goal`` (shape ``(dof,)`` each).

        Parameters
        ----------
        start, goal : ndarray of shape (dof,)
        rng : Generator, int or None
            Seeds OMPL's global RNG for this query.

        Returns
        -------
        BaselineResult
        """
        ob, og, ou = self._ob, self._og, self._ou
        s = np.asarray(start, dtype=np.float64)
        g = np.asarray(goal, dtype=np.float64)
        if not (self.safe_set(s[None])[0] and self.safe_set(g[None])[0]):
            return BaselineResult(False, "invalid_endpoint", np.empty((0, self.dof)), 0.0)
        # OMPL logs an error when the global seed is changed after first use; the new seed does
        # take effect for planners created afterwards (checked: equal seeds give equal paths)
        ou.setLogLevel(ou.LogLevel.LOG_NONE)
        ou.RNG.setSeed(int(as_generator(rng).integers(1, 2**31 - 1)))
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)
        t0 = time.perf_counter()
        planner = self._make_planner()
        pdef = ob.ProblemDefinition(self._si)
        pdef.setStartAndGoalStates(self._ompl.state(s), self._ompl.state(g))
        optimizing = self.options.planner in OPTIMIZING
        if optimizing:
            pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(self._si))
        planner.setProblemDefinition(pdef)
        if self.options.planner != "prm":
            planner.setup()
        ptc = (ob.timedPlannerTerminationCondition(self.options.time_limit) if optimizing
               else ob.plannerOrTerminationCondition(
                   ob.timedPlannerTerminationCondition(self.options.time_limit),
                   ob.exactSolnPlannerTerminationCondition(pdef)))
        planner.solve(ptc)
        if not pdef.hasExactSolution():
            return BaselineResult(False, "timeout", np.empty((0, self.dof)),
                                  time.perf_counter() - t0)
        path = pdef.getSolutionPath()
        raw = self._waypoints(path)
        t_raw = time.perf_counter() - t0
        if not self.options.simplify:
            return BaselineResult(True, "solved", raw, t_raw, raw, t_raw)
        og.PathSimplifier(self._si).simplifyMax(path)
        wps = self._waypoints(path)
        return BaselineResult(True, "solved", wps, time.perf_counter() - t0, raw, t_raw)

    def _waypoints(self, path: Any) -> FloatArray:
        return np.array([path.getState(i)[0 : self.dof] for i in range(path.getStateCount())],
                        dtype=np.float64).reshape(-1, self.dof)
