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

__all__ = ["OMPL_PLANNERS", "OPTIMIZING", "BaselineResult", "OmplOptions", "OmplPlanner",
           "OmplPlannerSpec", "OmplSafeSpace", "densify_segment_points"]

FloatArray = NDArray[np.float64]
PlannerName = Literal["rrt", "rrtconnect", "prm", "rrtstar", "bitstar", "aorrtc"]


@dataclass(frozen=True)
class OmplPlannerSpec:
    """One OMPL planner of the baselines (a row of :data:`OMPL_PLANNERS`).

    Attributes
    ----------
    ompl_class : str
        Class name in ``ompl.geometric``.
    label : str
        Display name.
    optimizing : bool
        Minimises its objective over the whole time limit (no stop at the first solution).
    has_range : bool
        Takes a maximum extension length (:attr:`OmplOptions.range`).
    roadmap : bool
        Multi-query roadmap planner: grown once by :meth:`OmplPlanner.prepare` and kept
        across queries (``growRoadmap``, ``clearQuery``, ``milestoneCount``, ``edgeCount``).
    """

    ompl_class: str
    label: str
    optimizing: bool = False
    has_range: bool = False
    roadmap: bool = False


#: The OMPL planners of the baselines: adding one is one row here (and its name in
#: :data:`PlannerName`).
OMPL_PLANNERS: dict[str, OmplPlannerSpec] = {
    "rrt": OmplPlannerSpec("RRT", "RRT", has_range=True),
    "rrtconnect": OmplPlannerSpec("RRTConnect", "RRTConnect", has_range=True),
    "prm": OmplPlannerSpec("PRM", "PRM", roadmap=True),
    "rrtstar": OmplPlannerSpec("RRTstar", "RRT*", optimizing=True),
    "bitstar": OmplPlannerSpec("BITstar", "BIT*", optimizing=True),
    "aorrtc": OmplPlannerSpec("AORRTC", "AORRTC", optimizing=True),
}
#: Planners that optimise their objective over the whole time limit.
OPTIMIZING = tuple(k for k, v in OMPL_PLANNERS.items() if v.optimizing)


@dataclass(frozen=True)
class OmplOptions:
    """Options of an OMPL baseline.

    Attributes
    ----------
    planner : {"rrt", "rrtconnect", "prm", "rrtstar", "bitstar", "aorrtc"}
        OMPL planner, a key of :data:`OMPL_PLANNERS` (PRM keeps its roadmap across queries:
        multi-query, like TANGO's map; RRT*, BIT* and AORRTC minimise path length).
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
        if self.planner not in OMPL_PLANNERS:
            raise ConfigError(f"planner must be one of {list(OMPL_PLANNERS)}, got "
                              f"{self.planner!r}")
        if not self.time_limit > 0 or not self.resolution > 0 or not self.roadmap_time > 0:
            raise ConfigError("time_limit, resolution and roadmap_time must be > 0")

    @property
    def label(self) -> str:
        """Display name, e.g. ``RRT+simplify``."""
        return OMPL_PLANNERS[self.planner].label + ("+simplify" if self.simplify else "")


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
        self._si = self._ompl.si  # OMPL's space information (tests probe its validity)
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
        """Do the one-off work before the first query (a roadmap planner: grow it once).

        Returns
        -------
        dict
            ``roadmap_time_s``, ``milestones`` and ``edges`` (zeros for single-query planners).
        """
        if not OMPL_PLANNERS[self.options.planner].roadmap:
            return {"roadmap_time_s": 0.0, "milestones": 0.0, "edges": 0.0}
        t0 = time.perf_counter()
        prm = self._make_planner()
        return {"roadmap_time_s": time.perf_counter() - t0,
                "milestones": float(prm.milestoneCount()), "edges": float(prm.edgeCount())}

    def _make_planner(self) -> Any:
        spec = OMPL_PLANNERS[self.options.planner]
        make = getattr(self._ompl.og, spec.ompl_class)
        if spec.roadmap:
            if self._prm is None:
                self._prm = make(self._ompl.si)
                self._prm.setProblemDefinition(self._ompl.ob.ProblemDefinition(self._ompl.si))
                self._prm.setup()
                self._prm.growRoadmap(self.options.roadmap_time)
            else:
                self._prm.clearQuery()
            return self._prm
        p = make(self._ompl.si)
        if spec.has_range and self.options.range is not None:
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
        sp = self._ompl
        s = np.asarray(start, dtype=np.float64)
        g = np.asarray(goal, dtype=np.float64)
        if not sp.endpoints_valid(s, g):
            return BaselineResult(False, "invalid_endpoint", np.empty((0, self.dof)), 0.0)
        spec = OMPL_PLANNERS[self.options.planner]
        run = sp.solve(self._make_planner, s, g, seed=int(as_generator(rng).integers(1, 2**31 - 1)),
                       time_limit=self.options.time_limit, stop_at_exact=not spec.optimizing,
                       objective=(sp.ob.PathLengthOptimizationObjective(sp.si)
                                  if spec.optimizing else None), setup=not spec.roadmap)
        if not run.solved:
            return BaselineResult(False, "timeout", np.empty((0, self.dof)),
                                  time.perf_counter() - run.t0)
        raw = sp.waypoints(run.path)
        t_raw = time.perf_counter() - run.t0
        if not self.options.simplify:
            return BaselineResult(True, "solved", raw, t_raw, raw, t_raw)
        sp.og.PathSimplifier(sp.si).simplifyMax(run.path)
        return BaselineResult(True, "solved", sp.waypoints(run.path),
                              time.perf_counter() - run.t0, raw, t_raw)
