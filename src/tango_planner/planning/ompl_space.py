"""OMPL on a safe set: one set-up and one run helper for every OMPL planner of the project.

:class:`OmplSafeSpace` is OMPL's space information on a safe set (the joint box, the safe set as
state validity, motions checked densely, as OMPL's one validity checker) and runs a planner on
it (:meth:`OmplSafeSpace.solve`: seed OMPL, create the planner, one problem definition, the
termination condition, solve). It serves the baselines (:mod:`tango_planner.baselines`: the RRT
family and PRM, the density-objective planners) and the planning fallback
(:mod:`tango_planner.planning.fallback`). :class:`OmplSpaceCache` is a bounded cache of spaces
owned by its caller (the fallback's :class:`~tango_planner.planning.session.Planner`).
"""

from __future__ import annotations

import threading
import time
import weakref
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, DependencyMissingError
from tango_planner.metrics.safety import SafeSet

__all__ = ["OmplSafeSpace", "OmplSolve", "OmplSpaceCache", "densify_segment_points"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class OmplSolve:
    """One run of :meth:`OmplSafeSpace.solve`.

    Attributes
    ----------
    solved : bool
        OMPL reports an exact solution.
    status : str
        OMPL's planner status (e.g. ``"Exact solution"``, ``"Timeout"``).
    path : ompl.geometric.PathGeometric or None
        The solution path (None unless ``solved``); the caller may simplify it in place.
    planner : ompl.base.Planner
        The planner that ran.
    t0 : float
        ``time.perf_counter()`` just before the planner was created (the caller's clock start).
    time_s, cpu_s : float
        Wall and process CPU seconds from ``t0`` to the end of the solve.
    """

    solved: bool
    status: str
    path: Any
    planner: Any
    t0: float
    time_s: float
    cpu_s: float


def densify_segment_points(a: FloatArray, b: FloatArray, resolution: float) -> FloatArray:
    """Points on segment ``a → b`` spaced ≤ ``resolution`` in the ∞-norm, both ends included.

    Returns
    -------
    ndarray of shape (k, dof), k ≥ 2
    """
    n = max(1, int(np.ceil(np.max(np.abs(b - a)) / resolution)))
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    return a + t * (b - a)


def _alive(ref: weakref.ReferenceType[OmplSafeSpace]) -> OmplSafeSpace:
    """The space a checker belongs to (alive while OMPL calls its checkers)."""
    owner = ref()
    if owner is None:  # pragma: no cover - OMPL outliving its space's Python object
        raise RuntimeError("OMPL called a checker of a space that no longer exists")
    return owner


class OmplSafeSpace:
    """OMPL space information on a safe set, shared by the baselines and the planning fallback.

    The state space is the robot's joint box; a state is valid when ``safe_set`` says so (joint
    limits, self- and scene collision, ``p ≥ τ``); a motion is valid when every point of
    :func:`densify_segment_points` at ``resolution`` after its start is (one batched call).

    Parameters
    ----------
    safe_set : SafeSet
    resolution : float
        Motion-checking spacing in rad (∞-norm), > 0.

    Attributes
    ----------
    ob, og, ou : module
        OMPL's ``base``, ``geometric`` and ``util``.
    space : ompl.base.RealVectorStateSpace
    si : ompl.base.SpaceInformation
        Set up, with the validity checker and the motion validator.
    dof : int
    n_state_checks, n_motion_checks : int
        Calls of the validity checker and of the motion validator so far.

    Raises
    ------
    DependencyMissingError
        OMPL is not importable.
    """

    def __init__(self, safe_set: SafeSet, resolution: float) -> None:
        try:
            from ompl import base as ob
            from ompl import geometric as og
            from ompl import util as ou
        except ImportError as exc:  # pragma: no cover - ompl is a pinned dependency
            raise DependencyMissingError(f"OMPL is required for the baselines and the planning "
                                         f"fallback: {exc}") from None
        self.ob, self.og, self.ou = ob, og, ou
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)
        self.safe_set = safe_set
        robot = safe_set.density.robot
        self.dof = dof = int(robot.dof)
        space = ob.RealVectorStateSpace(dof)
        bounds = ob.RealVectorBounds(dof)
        for i in range(dof):
            bounds.setLow(i, float(robot.lower[i]))
            bounds.setHigh(i, float(robot.upper[i]))
        space.setBounds(bounds)
        self.space = space
        self.si = ob.SpaceInformation(space)
        self.n_state_checks = 0
        self.n_motion_checks = 0
        # OMPL's space information holds the checkers (C++ shared pointers to these Python
        # objects); a strong reference back to this object would close a cycle through C++
        # that Python's collector cannot see, kept alive to the end (nanobind then reports
        # "leaked instances" at exit). The checkers reach this object through a weak reference.
        owner_ref = weakref.ref(self)

        class _Validity(ob.StateValidityChecker):
            def __init__(self, si: Any) -> None:
                super().__init__(si)

            def isValid(self, s: Any) -> bool:
                owner = _alive(owner_ref)
                owner.n_state_checks += 1
                return bool(safe_set(owner.vec(s)[None])[0])

        class _Motion(ob.MotionValidator):
            def __init__(self, si: Any) -> None:
                super().__init__(si)

            def checkMotion(self, s1: Any, s2: Any) -> bool:
                owner = _alive(owner_ref)
                owner.n_motion_checks += 1
                pts = densify_segment_points(owner.vec(s1), owner.vec(s2), resolution)[1:]
                return safe_set.all_safe(pts)

        # kept referenced: OMPL holds them through the space information only
        self._validity = _Validity(self.si)
        self._motion = _Motion(self.si)
        self.si.setStateValidityChecker(self._validity)
        self.si.setMotionValidator(self._motion)
        self.si.setup()

    def vec(self, s: Any) -> FloatArray:
        """The configuration of an OMPL state, shape ``(dof,)``."""
        return np.array(s[0 : self.dof], dtype=np.float64)

    def state(self, q: FloatArray) -> Any:
        """A new OMPL state holding ``q`` (shape ``(dof,)``)."""
        s = self.si.allocState()
        s[0 : self.dof] = [float(v) for v in q]
        return s

    def endpoints_valid(self, start: FloatArray, goal: FloatArray) -> bool:
        """Both endpoints (shape ``(dof,)`` each) are in the safe set."""
        return bool(self.safe_set(np.asarray(start, dtype=np.float64)[None])[0]
                    and self.safe_set(np.asarray(goal, dtype=np.float64)[None])[0])

    def seed(self, seed: int, *, quiet: bool = False) -> None:
        """Set OMPL's process-wide random seed (planners created afterwards draw from it).

        OMPL logs an error when the global seed is changed after first use; the new seed does
        take effect for planners created afterwards (equal seeds give equal paths), so the
        message is silenced. ``quiet`` leaves OMPL's log off (the caller turns it back on).
        """
        ou = self.ou
        ou.setLogLevel(ou.LogLevel.LOG_NONE)
        ou.RNG.setSeed(int(seed))
        if not quiet:
            ou.setLogLevel(ou.LogLevel.LOG_ERROR)

    def waypoints(self, path: Any) -> FloatArray:
        """The vertices of an OMPL geometric path, shape ``(k, dof)``."""
        return np.array([path.getState(i)[0 : self.dof] for i in range(path.getStateCount())],
                        dtype=np.float64).reshape(-1, self.dof)

    def solve(self, make_planner: Callable[[], Any], start: FloatArray, goal: FloatArray, *,
              seed: int, time_limit: float, stop_at_exact: bool = True, objective: Any = None,
              clock: Literal["wall", "cpu"] = "wall", setup: bool = True,
              quiet: bool = False) -> OmplSolve:
        """Seed OMPL, create a planner and solve start → goal on this space.

        Parameters
        ----------
        make_planner : callable
            ``make_planner() -> ompl.base.Planner`` on :attr:`si`, called after seeding (so that
            the planner draws from the seed).
        start, goal : ndarray of shape (dof,)
        seed : int
            OMPL's global seed for this run, in ``[1, 2**31 - 1)``.
        time_limit : float
            Seconds (> 0) of the solve.
        stop_at_exact : bool
            Also stop at the first exact solution (RRT family, PRM); off for planners that
            refine their path over the whole time limit.
        objective : ompl.base.OptimizationObjective, optional
            The problem's objective (None: OMPL's default, path length).
        clock : {"wall", "cpu"}
            What ``time_limit`` measures: wall-clock seconds or this process's CPU seconds.
        setup : bool
            Call the planner's ``setup()`` (off for a roadmap planner already set up).
        quiet : bool
            Keep OMPL's log off during the solve.

        Returns
        -------
        OmplSolve
        """
        ob = self.ob
        self.seed(seed, quiet=quiet)
        t0, c0 = time.perf_counter(), time.process_time()
        planner = make_planner()
        pdef = ob.ProblemDefinition(self.si)
        pdef.setStartAndGoalStates(self.state(start), self.state(goal))
        if objective is not None:
            pdef.setOptimizationObjective(objective)
        planner.setProblemDefinition(pdef)
        if setup:
            planner.setup()
        limit = float(time_limit)
        ptc = (ob.PlannerTerminationCondition(lambda: time.process_time() - c0 >= limit)
               if clock == "cpu" else ob.timedPlannerTerminationCondition(limit))
        if stop_at_exact:
            ptc = ob.plannerOrTerminationCondition(ptc,
                                                   ob.exactSolnPlannerTerminationCondition(pdef))
        status = str(planner.solve(ptc))
        dt, cpu = time.perf_counter() - t0, time.process_time() - c0
        if quiet:
            self.ou.setLogLevel(self.ou.LogLevel.LOG_ERROR)
        solved = bool(pdef.hasExactSolution())
        return OmplSolve(solved, status, pdef.getSolutionPath() if solved else None, planner,
                         t0, dt, cpu)


class OmplSpaceCache:
    """A bounded cache of :class:`OmplSafeSpace` per ``(safe set, resolution)``, owned by its
    caller (no module-level state).

    Entries are found by the safe set's identity (``is``) and hold the safe set, so a cached
    entry can never answer for another safe set; the least recently used entry is dropped beyond
    ``max_size``. Thread-safe.

    Parameters
    ----------
    max_size : int
        Spaces kept, ≥ 1.

    Raises
    ------
    ConfigError
        ``max_size < 1``.
    """

    def __init__(self, max_size: int = 4) -> None:
        if not (isinstance(max_size, int) and max_size >= 1):
            raise ConfigError(f"OmplSpaceCache max_size must be an integer >= 1, got "
                              f"{max_size!r}")
        self.max_size = max_size
        self._entries: OrderedDict[int, tuple[SafeSet, float, OmplSafeSpace]] = OrderedDict()
        self._lock = threading.Lock()
        self._next = 0

    def __len__(self) -> int:
        return len(self._entries)

    def get(self, safe_set: SafeSet, resolution: float) -> OmplSafeSpace:
        """The space of ``safe_set`` at ``resolution``: the cached one, or a new one (cached).

        Raises
        ------
        DependencyMissingError
            OMPL is not importable.
        """
        with self._lock:
            for key, (ss, res, space) in self._entries.items():
                if ss is safe_set and res == float(resolution):
                    self._entries.move_to_end(key)
                    return space
            space = OmplSafeSpace(safe_set, resolution)
            self._entries[self._next] = (safe_set, float(resolution), space)
            self._next += 1
            while len(self._entries) > self.max_size:
                self._entries.popitem(last=False)
            return space
