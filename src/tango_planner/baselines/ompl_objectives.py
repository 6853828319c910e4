"""OMPL asymptotically optimal planners (RRT*, BIT*, AORRTC) with the density as their cost.

TANGO's comparison in the paper is against RRT, which sees the density only through the validity
threshold ``p ≥ τ``. This module gives OMPL's optimising planners the density itself, through a
Python subclass of ``ompl.base.OptimizationObjective`` (checked in OMPL 2.0.1's nanobind
bindings: overriding ``stateCost``/``motionCost``/``combineCosts``/``identityCost``/
``infiniteCost`` of ``OptimizationObjective`` is dispatched from C++; overriding them on a
``StateCostIntegralObjective`` subclass is *not* — the planners keep calling the C++ methods, so
that class cannot carry a Python cost).

Two objectives, both evaluated on the points of each motion spaced ≤ ``resolution`` rad in the
∞-norm (the same points the motion validator checks, so the cost sees what validity sees):

* ``"neglogp"``: ``∫ −ln p(q(s)) ds`` along the path (Euclidean arc length ``s``, trapezoidal
  rule over those points), additive over segments. ``p ≤ 1`` so the integrand is ≥ 0 and the
  default zero cost-to-go heuristic is admissible. It trades length against density.
* ``"minp"``: ``−min p`` over the path (a minimax cost: segment cost ``−min p`` over the
  segment's points, combined by ``max``, identity ``−∞``). It targets exactly the benchmark's PDF
  score; it gives no preference between two paths with the same minimum.

Validity is the map's :class:`~tango_planner.metrics.SafeSet` with the batched motion validator of
:mod:`tango_planner.baselines.ompl_planners`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.baselines.ompl_planners import OMPL_PLANNERS, OPTIMIZING
from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.ompl_space import OmplSafeSpace, densify_segment_points

__all__ = ["OBJECTIVES", "OPTIMAL_PLANNERS", "DensityObjectivePlanner", "OptimalOptions",
           "OptimalResult", "path_min_p", "path_neglogp", "segment_min_p", "segment_neglogp"]

FloatArray = NDArray[np.float64]
ObjectiveName = Literal["neglogp", "minp"]
OptimalName = Literal["rrtstar", "bitstar", "aorrtc"]

#: Objective keys.
OBJECTIVES: tuple[ObjectiveName, ...] = ("neglogp", "minp")
#: Planner keys and OMPL class names: the optimising planners of
#: :data:`~tango_planner.baselines.ompl_planners.OMPL_PLANNERS`.
OPTIMAL_PLANNERS: dict[str, str] = {k: OMPL_PLANNERS[k].ompl_class for k in OPTIMIZING}
#: p below this is clamped before the logarithm (``p = 0`` would give an infinite cost).
_P_FLOOR = 1e-300


def _density_values(density: Any, pts: FloatArray) -> FloatArray:
    return np.asarray(density(pts), dtype=np.float64).reshape(-1)


def segment_neglogp(density: Any, a: FloatArray, b: FloatArray, resolution: float) -> float:
    """``∫ −ln p`` along the segment ``a → b`` (trapezoidal rule, points ≤ ``resolution`` apart).

    Parameters
    ----------
    density : callable
        ``density(points (n, dof)) -> p (n,)`` with ``0 ≤ p ≤ 1``.
    a, b : ndarray of shape (dof,)
    resolution : float
        ∞-norm spacing of the quadrature points, rad (> 0).

    Returns
    -------
    float
        The integral, ≥ 0 (0 for ``a == b``).
    """
    pts = densify_segment_points(np.asarray(a, dtype=np.float64),
                                 np.asarray(b, dtype=np.float64), resolution)
    v = -np.log(np.maximum(_density_values(density, pts), _P_FLOOR))
    h = float(np.linalg.norm(pts[-1] - pts[0])) / (pts.shape[0] - 1)
    return float(h * (np.sum(v) - 0.5 * (v[0] + v[-1])))


def segment_min_p(density: Any, a: FloatArray, b: FloatArray, resolution: float) -> float:
    """Minimum ``p`` over the points of ``a → b`` spaced ≤ ``resolution`` (ends included)."""
    pts = densify_segment_points(np.asarray(a, dtype=np.float64),
                                 np.asarray(b, dtype=np.float64), resolution)
    return float(np.min(_density_values(density, pts)))


def _check_path(waypoints: FloatArray) -> FloatArray:
    W = np.asarray(waypoints, dtype=np.float64)
    if W.ndim != 2 or W.shape[0] < 1 or not np.all(np.isfinite(W)):
        raise InputError(f"waypoints must be a finite (k >= 1, dof) array, got shape {W.shape}")
    return W


def path_neglogp(density: Any, waypoints: FloatArray, resolution: float = 0.01) -> float:
    """The ``"neglogp"`` cost of a polyline: the sum of :func:`segment_neglogp` over its segments.

    Parameters
    ----------
    density : callable
    waypoints : ndarray of shape (k, dof), k ≥ 1
    resolution : float

    Returns
    -------
    float
        ``∫ −ln p ds`` along the polyline, ≥ 0 (0 for a single waypoint).

    Raises
    ------
    InputError
        Waypoints that are not a finite ``(k, dof)`` array.
    """
    W = _check_path(waypoints)
    return float(sum(segment_neglogp(density, W[i], W[i + 1], resolution)
                     for i in range(W.shape[0] - 1)))


def path_min_p(density: Any, waypoints: FloatArray, resolution: float = 0.01) -> float:
    """Minimum ``p`` along a polyline (its points ≤ ``resolution`` apart); the ``"minp"`` cost is
    its negative.

    Raises
    ------
    InputError
        Waypoints that are not a finite ``(k, dof)`` array.
    """
    W = _check_path(waypoints)
    if W.shape[0] == 1:
        return float(_density_values(density, W)[0])
    return float(min(segment_min_p(density, W[i], W[i + 1], resolution)
                     for i in range(W.shape[0] - 1)))


@dataclass(frozen=True)
class OptimalOptions:
    """Options of :class:`DensityObjectivePlanner`.

    Attributes
    ----------
    planner : {"rrtstar", "bitstar", "aorrtc"}
        OMPL asymptotically optimal planner.
    objective : {"neglogp", "minp"}
        Cost on the density (see the module notes).
    time_limit : float
        Seconds per query (> 0); these planners use the whole budget.
    resolution : float
        Motion-checking and cost-quadrature spacing in rad (∞-norm), > 0.
    clock : {"wall", "cpu"}
        What ``time_limit`` measures: wall-clock seconds (OMPL's ``solve(seconds)``) or CPU
        seconds of this process (a termination condition on ``time.process_time``), which a
        busy machine does not shrink.
    """

    planner: OptimalName = "rrtstar"
    objective: ObjectiveName = "neglogp"
    time_limit: float = 1.0
    resolution: float = 0.01
    clock: Literal["wall", "cpu"] = "wall"

    def __post_init__(self) -> None:
        if self.planner not in OPTIMAL_PLANNERS:
            raise ConfigError(f"planner must be one of {list(OPTIMAL_PLANNERS)}, got "
                              f"{self.planner!r}")
        if self.objective not in OBJECTIVES:
            raise ConfigError(f"objective must be one of {list(OBJECTIVES)}, got "
                              f"{self.objective!r}")
        if not (math.isfinite(self.time_limit) and self.time_limit > 0
                and math.isfinite(self.resolution) and self.resolution > 0):
            raise ConfigError("time_limit and resolution must be finite and > 0")
        if self.clock not in ("wall", "cpu"):
            raise ConfigError(f"clock must be 'wall' or 'cpu', got {self.clock!r}")

    @property
    def label(self) -> str:
        """Display name, e.g. ``RRT*[-ln p]``."""
        name = OMPL_PLANNERS[self.planner].label
        return f"{name}[{'-ln p' if self.objective == 'neglogp' else 'min p'}]"


@dataclass(frozen=True)
class OptimalResult:
    """One query of :class:`DensityObjectivePlanner`.

    Attributes
    ----------
    success : bool
        OMPL reports an exact solution.
    status : str
        ``"solved"``, ``"timeout"``, ``"invalid_endpoint"`` or OMPL's status string.
    waypoints : ndarray of shape (k, dof)
        Vertices of the returned path (``k = 0`` on failure).
    plan_time_s : float
        Wall time of the query (s).
    cost : float
        The objective's cost of the returned path as OMPL computes it (NaN on failure).
    cpu_time_s : float
        CPU time of this process during the query (s; NaN when not measured). On a shared
        machine it is what the wall-clock budget actually bought.
    """

    success: bool
    status: str
    waypoints: FloatArray
    plan_time_s: float
    cost: float
    cpu_time_s: float = math.nan


class DensityObjectivePlanner:
    """An OMPL asymptotically optimal planner minimising a density cost on the safe set.

    Parameters
    ----------
    safe_set : SafeSet
        Validity (limits, self-collision, the robot's scene, ``p ≥ τ``); ``safe_set.density``
        is the cost's p.
    options : OptimalOptions, optional

    Raises
    ------
    DependencyMissingError
        OMPL is not importable.
    """

    def __init__(self, safe_set: SafeSet, options: OptimalOptions | None = None) -> None:
        self.safe_set = safe_set
        self.options = options or OptimalOptions()
        self._ompl = OmplSafeSpace(safe_set, self.options.resolution)  # imports OMPL or raises
        from ompl import base as ob

        self._si = self._ompl.si  # OMPL's space information (tests probe its validity)
        self.dof = self._ompl.dof
        self.n_cost_calls = 0
        outer = self
        res = self.options.resolution
        density = safe_set.density
        vec = self._ompl.vec

        class _NegLogP(ob.OptimizationObjective):
            def __init__(self, si: Any) -> None:
                super().__init__(si)

            def stateCost(self, s: Any) -> Any:
                outer.n_cost_calls += 1
                p = float(_density_values(density, vec(s)[None])[0])
                return ob.Cost(-math.log(max(p, _P_FLOOR)))

            def motionCost(self, s1: Any, s2: Any) -> Any:
                outer.n_cost_calls += 1
                return ob.Cost(segment_neglogp(density, vec(s1), vec(s2), res))

        class _MinP(ob.OptimizationObjective):
            def __init__(self, si: Any) -> None:
                super().__init__(si)

            def stateCost(self, s: Any) -> Any:
                outer.n_cost_calls += 1
                return ob.Cost(-float(_density_values(density, vec(s)[None])[0]))

            def motionCost(self, s1: Any, s2: Any) -> Any:
                outer.n_cost_calls += 1
                return ob.Cost(-segment_min_p(density, vec(s1), vec(s2), res))

            def combineCosts(self, c1: Any, c2: Any) -> Any:
                return ob.Cost(max(c1.value(), c2.value()))

            def identityCost(self) -> Any:
                return ob.Cost(-math.inf)

            def infiniteCost(self) -> Any:
                return ob.Cost(math.inf)

        self.objective = (_NegLogP if self.options.objective == "neglogp" else _MinP)(self._si)
        # OMPL's default cost threshold is 0 and a planner stops as soon as its solution is
        # "better" than it: every min-p cost (< 0) would stop RRT* at its first solution
        self.objective.setCostThreshold(ob.Cost(-math.inf))

    def path_cost(self, waypoints: FloatArray) -> float:
        """The objective's cost of a polyline, combined segment by segment as OMPL does.

        Parameters
        ----------
        waypoints : ndarray of shape (k, dof), k ≥ 2

        Returns
        -------
        float

        Raises
        ------
        InputError
            Fewer than two waypoints, or not a finite ``(k, dof)`` array.
        """
        W = _check_path(waypoints)
        if W.shape[0] < 2 or W.shape[1] != self.dof:
            raise InputError(f"need a (k >= 2, {self.dof}) array, got shape {W.shape}")
        obj = self.objective
        c = obj.identityCost()
        for i in range(W.shape[0] - 1):
            step = obj.motionCost(self._ompl.state(W[i]), self._ompl.state(W[i + 1]))
            c = obj.combineCosts(c, step)
        return float(c.value())

    def plan(self, start: FloatArray, goal: FloatArray, rng: RngLike = None) -> OptimalResult:
        """Plan from ``start`` to ``goal`` for the whole time budget.

        Parameters
        ----------
        start, goal : ndarray of shape (dof,)
        rng : Generator, int or None
            Seeds OMPL's global RNG for this query (the result is time-limited, hence not
            bit-reproducible).

        Returns
        -------
        OptimalResult
        """
        sp = self._ompl
        s = np.asarray(start, dtype=np.float64)
        g = np.asarray(goal, dtype=np.float64)
        empty = np.zeros((0, self.dof))
        if not sp.endpoints_valid(s, g):
            return OptimalResult(False, "invalid_endpoint", empty, 0.0, math.nan)
        make = getattr(sp.og, OPTIMAL_PLANNERS[self.options.planner])
        run = sp.solve(lambda: make(sp.si), s, g,
                       seed=int(as_generator(rng).integers(1, 2**31 - 1)),
                       time_limit=self.options.time_limit, stop_at_exact=False,
                       objective=self.objective, clock=self.options.clock, quiet=True)
        if not run.solved:
            # no exact solution within the budget (OMPL: "Timeout" or "Approximate solution")
            return OptimalResult(False, "timeout", empty, run.time_s, math.nan, run.cpu_s)
        wps = sp.waypoints(run.path)
        if wps.shape[0] < 2 or not (np.allclose(wps[0], s) and np.allclose(wps[-1], g)):
            # AORRTC with a Python objective can report a zero-length "solution"
            return OptimalResult(False, run.status, empty, run.time_s, math.nan, run.cpu_s)
        return OptimalResult(True, "solved", wps, run.time_s,
                             float(run.path.cost(self.objective).value()), run.cpu_s)
