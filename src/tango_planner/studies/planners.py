"""Uniform adapters over the planners compared by the pair protocol (``tango bench plan``).

Every adapter answers ``query(start, goal, seed) -> QueryOutcome`` with the **geometric** path
only (waypoints of a piecewise-linear path, start first, goal last) and its planning time; the
protocol then time-parameterizes and scores every path in exactly the same way
(:func:`tango_planner.studies.evaluation.score_query`), so no planner's own trajectory code is
used.

* :class:`TangoAdapter`: the :class:`~tango_planner.planning.session.Planner` session on a C-space
  map (graph planner, then its fallback) with ``time_parameterize=False``; planning time is the
  result's ``plan_time_s`` (attach + solve + verify; the offline map build is excluded).
* :class:`OmplAdapter`: :class:`tango_planner.baselines.OmplPlanner` on the *benchmark's* safe set
  (limits, self-collision, ``p ≥ τ``, motions checked at the same resolution as TANGO's
  verification). For PRM the roadmap is grown once by :meth:`OmplAdapter.prepare` and its time is
  reported separately; each query's time excludes it.
* :class:`DensityObjectiveAdapter`: an OMPL asymptotically optimal planner with a density cost
  (:class:`tango_planner.baselines.ompl_objectives.DensityObjectivePlanner`); its path's cost and
  the solve's CPU time are in ``info``.
* :func:`shared_rrt_adapters`: RRT raw and RRT+simplify from **one** RRT solve per query (the
  raw view reports the path and time before ``simplifyMax``, the simplified view the path after
  it and the time including it). This is exactly what two separate runs with the same seed give
  (OMPL draws the same random numbers up to the simplification), at half the RRT cost.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from tango_planner.baselines import BaselineResult, OmplOptions, OmplPlanner
from tango_planner.baselines.ompl_objectives import DensityObjectivePlanner, OptimalOptions
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.fallback import FallbackOptions
from tango_planner.planning.plan import PlanOptions
from tango_planner.planning.session import Planner

__all__ = ["DensityObjectiveAdapter", "OmplAdapter", "PlannerAdapter", "QueryOutcome",
           "SharedRrtAdapter", "SharedRrtRun", "SingleQueryAdapter", "TangoAdapter",
           "shared_rrt_adapters"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class QueryOutcome:
    """Geometric result of one query, before the common time parameterization.

    Attributes
    ----------
    success : bool
        The planner reports a path (TANGO: verified; OMPL: exact solution).
    status : str
        The planner's status string (``solved``, ``timeout``, ``no_path``, ...).
    waypoints : ndarray of shape (k, dof)
        Path vertices, start first, goal last (``k = 0`` on failure).
    plan_time_s : float
        Planning wall time of this query (s).
    info : dict
        Planner-specific extras (JSON-serialisable), e.g. TANGO's own PDF score of the
        verified polyline, its repairs and attach modes.
    """

    success: bool
    status: str
    waypoints: FloatArray
    plan_time_s: float
    info: dict[str, Any] = field(default_factory=dict)


class PlannerAdapter(Protocol):
    """What the benchmark needs from a planner."""

    label: str
    #: Whether results are bit-reproducible for a given seed (PRM's timed roadmap is not).
    reproducible: bool

    def prepare(self) -> float:
        """One-off preparation before the first query; returns its wall time (s)."""
        ...

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        """Plan one query with a per-query integer seed."""
        ...


class SingleQueryAdapter:
    """Base of the adapters of single-query planners: nothing to prepare."""

    def prepare(self) -> float:
        """Nothing to prepare (single-query planner); returns 0."""
        return 0.0


class TangoAdapter:
    """TANGO's planner on a map (the main map, or the uniform-sampler ablation map).

    Parameters
    ----------
    cspace_map : CSpaceMap
    label : str
    options : PlanOptions, optional
        ``time_parameterize`` is forced off (the benchmark parameterizes every path itself).
    fallback : FallbackOptions, optional
        The session's fallback (default: on, as ``tango plan`` runs it), so the benchmark
        measures what a user gets; ``FallbackOptions(enabled=False)`` measures the graph alone.
    """

    reproducible = True

    def __init__(self, cspace_map: CSpaceMap, label: str = "TANGO",
                 options: PlanOptions | None = None,
                 fallback: FallbackOptions | None = None) -> None:
        self.options = replace(options or PlanOptions(), smooth=False, time_parameterize=False)
        self.map = cspace_map
        self.label = label
        # the session of `tango plan` / `tango serve`: graph planner, then the fallback
        self._planner = Planner(cspace_map, self.options, fallback)

    def prepare(self) -> float:
        """Nothing to prepare online (the map is built offline); returns 0."""
        return 0.0

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        """Plan with the :class:`~tango_planner.planning.session.Planner` session, fallback
        included (deterministic; ``seed`` unused: the fallback seeds itself from the query).

        Returns
        -------
        QueryOutcome
            ``info["fallback"]``: ``None`` or the fallback that answered (with
            ``info["graph_status"]``, the graph planner's own status).
        """
        res = self._planner.plan(start, goal)
        info = {"message": res.message, "planner_pdf_score": res.pdf_score,
                "n_repairs": res.n_repairs, "attached": dict(res.attached),
                "regions": list(res.regions), "timings_s": dict(res.timings),
                "fallback": res.fallback, "graph_status": res.graph_status}
        wps = np.array(res.waypoints, dtype=np.float64) if res.success else np.zeros(
            (0, self.map.robot.dof))
        return QueryOutcome(res.success, res.status, wps, float(res.plan_time_s), info)


class OmplAdapter:
    """An OMPL baseline on the benchmark's safe set.

    Parameters
    ----------
    safe_set : SafeSet
    options : OmplOptions
    """

    def __init__(self, safe_set: SafeSet, options: OmplOptions) -> None:
        self.options = options
        self.label = options.label
        self.reproducible = options.planner in ("rrt", "rrtconnect")
        self._planner = OmplPlanner(safe_set, options)

    def prepare(self) -> float:
        """PRM: grow the roadmap once (``roadmap_time`` s), outside any query's timer; others:
        nothing. Returns the time."""
        return self._planner.prepare()["roadmap_time_s"]

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        """Plan with OMPL seeded by ``seed`` (its global RNG is set before the query).

        Returns
        -------
        QueryOutcome
        """
        res = self._planner.plan(start, goal, rng=seed)
        wps = np.array(res.waypoints, dtype=np.float64).reshape(-1, self._planner.dof)
        return QueryOutcome(res.success, res.status, wps, float(res.plan_time_s), {})


class DensityObjectiveAdapter(SingleQueryAdapter):
    """An OMPL optimising planner with a density objective on the protocol's safe set.

    Parameters
    ----------
    safe_set : SafeSet
    options : OptimalOptions
    """

    #: Time-limited refinement: not bit-reproducible.
    reproducible = False

    def __init__(self, safe_set: SafeSet, options: OptimalOptions) -> None:
        self.options = options
        self.label = options.label
        self.planner = DensityObjectivePlanner(safe_set, options)

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        """Plan for the whole time budget, OMPL seeded by ``seed``.

        Returns
        -------
        QueryOutcome
            ``info["cost"]``: the objective's cost of the path (NaN on failure);
            ``info["cpu_time_s"]``: CPU seconds of the solve.
        """
        res = self.planner.plan(start, goal, rng=seed)
        return QueryOutcome(res.success, res.status, res.waypoints, float(res.plan_time_s),
                            {"cost": res.cost, "cpu_time_s": res.cpu_time_s})


class SharedRrtRun:
    """One OMPL RRT solve (with simplification) per query, kept for the query's second view.

    Parameters
    ----------
    safe_set : SafeSet
    options : OmplOptions
        ``planner`` and ``simplify`` are set to ``"rrt"`` and True.
    """

    def __init__(self, safe_set: SafeSet, options: OmplOptions) -> None:
        self.planner = OmplPlanner(safe_set, replace(options, planner="rrt", simplify=True))
        self._key: tuple[bytes, bytes, int] | None = None
        self._result: BaselineResult | None = None

    def result(self, start: FloatArray, goal: FloatArray, seed: int) -> BaselineResult:
        """The solve of ``(start, goal, seed)``: run once, then returned again for that key."""
        s = np.ascontiguousarray(start, dtype=np.float64)
        g = np.ascontiguousarray(goal, dtype=np.float64)
        key = (s.tobytes(), g.tobytes(), int(seed))
        if self._result is None or key != self._key:
            self._result = self.planner.plan(s, g, rng=int(seed))
            self._key = key
        return self._result


class SharedRrtAdapter(SingleQueryAdapter):
    """RRT raw (``simplified=False``) or RRT+simplify, one view of a shared solve.

    Build the pair with :func:`shared_rrt_adapters`; whichever view is queried first for a
    ``(start, goal, seed)`` runs RRT and ``simplifyMax`` once, the other view reuses the result.

    Parameters
    ----------
    run : SharedRrtRun
    simplified : bool
    """

    reproducible = True

    def __init__(self, run: SharedRrtRun, simplified: bool) -> None:
        self.run = run
        self.simplified = simplified
        self.label = "RRT+simplify" if simplified else "RRT"

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        """The shared solve's raw or simplified path and its time.

        Returns
        -------
        QueryOutcome
            Raw view: time up to the raw path; simplified view: time including the
            simplification (as a separate RRT+simplify run reports it).
        """
        res = self.run.result(start, goal, seed)
        dof = self.run.planner.dof
        if not res.success:
            return QueryOutcome(False, res.status, np.zeros((0, dof)), float(res.plan_time_s),
                                {})
        if self.simplified:
            return QueryOutcome(True, res.status, res.waypoints, float(res.plan_time_s), {})
        raw = res.raw_waypoints if res.raw_waypoints is not None else res.waypoints
        return QueryOutcome(True, res.status, raw, float(res.raw_time_s), {})


def shared_rrt_adapters(safe_set: SafeSet, options: OmplOptions
                        ) -> tuple[SharedRrtAdapter, SharedRrtAdapter]:
    """RRT raw and RRT+simplify adapters that share one RRT solve per query.

    Parameters
    ----------
    safe_set : SafeSet
    options : OmplOptions
        Time limit, resolution and range of the RRT (``planner`` and ``simplify`` are set).

    Returns
    -------
    (SharedRrtAdapter, SharedRrtAdapter)
        The raw view and the simplified view.
    """
    run = SharedRrtRun(safe_set, options)
    return SharedRrtAdapter(run, False), SharedRrtAdapter(run, True)
