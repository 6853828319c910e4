"""A planning session: load a map once, answer many queries, from many threads.

:class:`Planner` is what a robot's control stack, the batch mode (``tango plan --queries``) and
the HTTP service (``tango serve``) hold:

* the map is loaded once and is read-only (shared by every thread);
* the one-off work of a query — the solver workspace of the map's region graph
  (:meth:`GcsWorkspace.for_graph <tango_planner.planning.gcs.GcsWorkspace.for_graph>`, cached on
  the graph, which the session keeps alive) and the lazily imported solver modules — is done
  when the session starts (``warm=True``), not inside the first query's timings;
* each thread gets its own :class:`~tango_planner.planning.plan.PlanningWorkspace` (query-local
  regions, repairs) through :class:`threading.local`, so concurrent queries never share scratch;
  the map, the solver workspace and the robot's collision model (which has its own lock) are
  shared. Results do not depend on the thread or on the order of queries;
* a query the region graph misses (``no_path``, ``attach_failed``, ``verification_failed``,
  ``solver_failed``) is answered by the bounded, verified RRT-Connect fallback
  (:mod:`~tango_planner.planning.fallback`); the result says so (``fallback = "rrtconnect"``).
"""

from __future__ import annotations

import dataclasses
import os
import threading
import time
from dataclasses import dataclass, fields
from enum import Enum
from pathlib import Path
from typing import Any

from numpy.typing import ArrayLike

from tango_planner._format import to_jsonable
from tango_planner.errors import ConfigError
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.mapping.loading import load_map
from tango_planner.planning.fallback import FallbackOptions, FallbackPath, rrt_connect
from tango_planner.planning.gcs import GcsWorkspace
from tango_planner.planning.plan import PlanningWorkspace, PlanOptions, PlanResult, plan
from tango_planner.planning.restriction import path_cost
from tango_planner.planning.trajectory import Trajectory, TrajectoryOptions, time_parameterize
from tango_planner.planning.verify import verify_path

__all__ = ["Planner", "SessionResult", "jsonable"]

#: Name of the fallback in results.
RRTCONNECT = "rrtconnect"


@dataclass(frozen=True, eq=False)
class SessionResult(PlanResult):
    """A :class:`~tango_planner.planning.plan.PlanResult` with the fallback that produced it.

    Attributes
    ----------
    fallback : str or None
        ``None``: the graph planner's own answer; ``"rrtconnect"``: the graph missed the query
        and the verified RRT-Connect fallback answered it (successfully or not).
    graph_status : str or None
        The graph planner's status when the fallback ran (e.g. ``"no_path"``).
    """

    fallback: str | None = None
    graph_status: str | None = None

    def to_json(self, *, trajectory_samples: bool = True) -> dict[str, Any]:
        """The ``tango plan --json`` object plus ``fallback`` (and ``graph_status``)."""
        out = super().to_json(trajectory_samples=trajectory_samples)
        out["fallback"] = self.fallback
        if self.graph_status is not None:
            out["graph_status"] = self.graph_status
        return out


#: Plain JSON values (numpy converted, non-finite floats → ``None``): the shared helper.
jsonable = to_jsonable


def _status(res: PlanResult) -> str:
    """The status as a plain string (also if it is an Enum)."""
    st = res.status
    return str(getattr(st, "value", st))


def _wrap(res: PlanResult, **extra: Any) -> SessionResult:
    values = {f.name: getattr(res, f.name) for f in fields(PlanResult)}
    if "status" in extra and isinstance(res.status, Enum):
        extra["status"] = type(res.status)(extra["status"])  # keep the planner's status type
    values.update(extra)
    return SessionResult(**values)


class Planner:
    """A planning session on one map; safe to share between threads.

    Parameters
    ----------
    cspace_map : CSpaceMap
        Read-only; never modified.
    options : PlanOptions, optional
        Default query options (a query may pass its own).
    fallback : FallbackOptions, optional
        The RRT-Connect fallback (``FallbackOptions(enabled=False)`` turns it off).
    warm : bool
        Build the solver workspace and import the solver modules now (default), so that the
        first query's timings contain only its own work.

    Attributes
    ----------
    map : CSpaceMap
    options : PlanOptions
    fallback_options : FallbackOptions
    timings : dict of str to float
        ``warmup_s`` (and ``load_s`` for :meth:`from_file`), seconds.

    Notes
    -----
    Thread safety: each thread lazily gets its own ``PlanningWorkspace`` (a
    :class:`threading.local`); the map, the cached solver workspace and the collision model are
    shared read-only (the collision model locks its scratch data). The fallback serialises its
    OMPL calls (OMPL's seed is process-wide). ``n_queries`` is counted under a lock.
    """

    def __init__(self, cspace_map: CSpaceMap, options: PlanOptions | None = None,
                 fallback: FallbackOptions | None = None, *, warm: bool = True) -> None:
        if not isinstance(cspace_map, CSpaceMap):
            raise ConfigError(f"Planner needs a CSpaceMap, got {type(cspace_map).__name__}; "
                              "hint: Planner.from_file(path) loads one")
        self.map = cspace_map
        self.options = options or PlanOptions()
        self.fallback_options = fallback or FallbackOptions()
        self.timings: dict[str, float] = {}
        self._local = threading.local()
        self._count_lock = threading.Lock()
        self._n_queries = 0
        self._n_fallbacks = 0
        self._started = time.time()
        self._gcs_workspace: Any = None
        if warm:
            self.warm_up()

    @classmethod
    def from_file(cls, path: str | os.PathLike[str], options: PlanOptions | None = None,
                  fallback: FallbackOptions | None = None, *, warm: bool = True) -> Planner:
        """Load the map at ``path`` and start a session on it.

        Raises
        ------
        MapFormatError
            Not a valid map file (see :func:`~tango_planner.mapping.cspace_map.load_map`).
        """
        t0 = time.perf_counter()
        m = load_map(Path(path))
        load_s = time.perf_counter() - t0
        planner = cls(m, options, fallback, warm=warm)
        planner.timings["load_s"] = load_s
        return planner

    # ------------------------------------------------------------------------------ state
    def warm_up(self) -> None:
        """Build the map graph's solver workspace and import the solver modules (idempotent)."""
        t0 = time.perf_counter()
        if self._gcs_workspace is None and self.map.graph.n_regions > 0:
            # cached weakly on the graph; the session also holds it
            self._gcs_workspace = GcsWorkspace.for_graph(self.map.graph)
        # modules the query path imports lazily (line-graph search, convex restriction)
        import pydrake.solvers  # noqa: F401
        import scipy.sparse.csgraph  # noqa: F401

        self.timings["warmup_s"] = self.timings.get("warmup_s", 0.0) + time.perf_counter() - t0

    def warm_query(self) -> float:
        """Answer one throw-away query between two region seeds, and import what growing a
        query-local region needs, so that first-call costs (Clarabel's set-up, SciPy's LP
        module) are paid before real queries (the service and the batch mode call it). Returns
        the wall time in s; never raises for a planning failure."""
        t0 = time.perf_counter()
        # growing a query-local region imports SciPy's LP solver on first use (≈0.1–0.3 s)
        import scipy.optimize  # noqa: F401

        if self.map.graph.n_regions == 0:
            return time.perf_counter() - t0
        opts = dataclasses.replace(self.options, time_parameterize=False, smooth=False)
        plan(self.map, self.map.regions[0].seed, self.map.regions[-1].seed, opts,
             workspace=self.workspace())
        dt = time.perf_counter() - t0
        self.timings["warm_query_s"] = dt
        return dt

    def workspace(self) -> PlanningWorkspace:
        """The calling thread's planning workspace (created on first use)."""
        ws: PlanningWorkspace | None = getattr(self._local, "workspace", None)
        if ws is None:
            ws = PlanningWorkspace(self.map)
            self._local.workspace = ws
        return ws

    @property
    def n_queries(self) -> int:
        """Queries answered so far (all threads)."""
        return self._n_queries

    @property
    def n_fallbacks(self) -> int:
        """Queries answered by the fallback so far (all threads)."""
        return self._n_fallbacks

    def info(self) -> dict[str, Any]:
        """The map's description (the ``tango info --json`` object)."""
        return dict(self.map.info())

    def health(self) -> dict[str, Any]:
        """A small status object: robot, map size, queries answered, uptime."""
        return {"status": "ok", "robot": self.map.robot.name, "dof": self.map.robot.dof,
                "n_regions": self.map.graph.n_regions, "n_queries": self._n_queries,
                "n_fallbacks": self._n_fallbacks,
                "uptime_s": time.time() - self._started}

    # ------------------------------------------------------------------------------ queries
    def plan(self, start: ArrayLike, goal: ArrayLike, options: PlanOptions | None = None
             ) -> SessionResult:
        """Answer one query: the graph planner, then the fallback if the graph misses it.

        Parameters
        ----------
        start, goal : array_like of shape (dof,)
            Joint configurations in rad.
        options : PlanOptions, optional
            Defaults to the session's options.

        Returns
        -------
        SessionResult
            ``success`` only for a densely verified path (graph or fallback). An unsafe start or
            goal is a status (``start_unsafe`` / ``goal_unsafe``), never sent to the fallback.

        Raises
        ------
        InputError
            Start or goal of the wrong length, not finite, or outside the joint limits.
        ConfigError
            Invalid options.
        """
        opts = options or self.options
        res = plan(self.map, start, goal, opts, workspace=self.workspace())
        status = _status(res)
        fb = self.fallback_options
        out: SessionResult
        if res.success or not fb.enabled or status not in fb.statuses:
            out = _wrap(res)
        else:
            out = self._fallback(res, status, opts)
        with self._count_lock:
            self._n_queries += 1
            self._n_fallbacks += out.fallback is not None
        return out

    def _fallback(self, res: PlanResult, status: str, opts: PlanOptions) -> SessionResult:
        m = self.map
        robot = m.robot
        t0 = time.perf_counter()
        path: FallbackPath = rrt_connect(m.safe_set, res.start, res.goal, self.fallback_options,
                                         max_step=opts.max_step)
        timings = dict(res.timings)
        timings["fallback"] = time.perf_counter() - t0
        plan_time = res.plan_time_s + timings["fallback"]
        note = f"graph: {status} ({res.message}); fallback: {path.message}"
        if not path.success:
            return _wrap(res, message=note, timings=timings, plan_time_s=plan_time,
                         fallback=RRTCONNECT, graph_status=status)
        wps = path.waypoints
        traj: Trajectory | None = None
        pdf = path.min_p
        new_status, message = "solved", note
        if opts.time_parameterize:
            t1 = time.perf_counter()
            # the exact polyline, stopping at each vertex (no regions to blend corners in)
            traj = time_parameterize(wps, robot.velocity_limits, robot.acceleration_limits,
                                     TrajectoryOptions(method="stop",
                                                       max_step=opts.trajectory.max_step))
            tc = verify_path(traj.positions, m.safe_set)
            if not tc.ok:
                new_status = "trajectory_failed"
                message = f"{note}; trajectory unsafe: {tc.message}"
            pdf = tc.min_p
            timings["trajectory"] = time.perf_counter() - t1
        return _wrap(res, success=new_status == "solved", status=new_status, message=message,
                     waypoints=wps, regions=(), cost=path_cost(wps, opts.cost),
                     path_length=path_cost(wps, "length"), trajectory=traj, pdf_score=pdf,
                     plan_time_s=plan_time, timings=timings, n_verified=path.n_verified,
                     smoothed=False, fallback=RRTCONNECT, graph_status=status)
