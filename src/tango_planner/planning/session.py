"""A planning session: load a map once, answer many queries, from many threads.

:class:`Planner` is what a robot's control stack, the batch mode (``tango plan --queries``) and
the HTTP service (``tango serve``) hold, and :func:`plan` is one query of a fresh session
(scikit-learn's ``k_means(X)`` is ``KMeans().fit(X)``), so every entry point gives the same
answer:

* the map is loaded once and is read-only (shared by every thread);
* the options are resolved once for the map's robot
  (:meth:`PlanOptions.resolved <tango_planner.planning.plan.PlanOptions.resolved>`);
* the one-off work of a query — the solver workspace of the map's region graph
  (:class:`~tango_planner.planning.gcs.GcsWorkspace`, held by the session, not by the map) and
  the lazily imported solver modules — is done when the session starts (``warm=True``), not
  inside the first query's timings;
* each thread gets its own :class:`~tango_planner.planning.plan.PlanningWorkspace` (query-local
  regions, repairs) through :class:`threading.local`, so concurrent queries never share scratch;
  the map, the solver workspace and the robot's collision model (which has its own lock) are
  shared. Results do not depend on the thread or on the order of queries;
* a query the region graph misses (``no_path``, ``attach_failed``, ``verification_failed``,
  ``solver_failed``) is answered by a bounded, verified RRT-Connect fallback
  (:mod:`~tango_planner.planning.fallback`), in up to four variants tried in this order, each
  only where it applies; the result's ``fallback`` names the one that answered:

  - ``"rrtconnect-patch"``: the graph's last path failed the dense verification (typically a
    query scene's object across it): each unsafe stretch is replaced by RRT-Connect between
    the safe samples just before and after it; the rest of the graph path is kept;
  - ``"rrtconnect-endpoint"``: an endpoint lies in no map region; RRT-Connect joins it to the
    seed of a nearby region (regions of the other endpoint's graph component first), and the
    graph plans the rest;
  - ``"rrtconnect-bridge"``: start and goal lie in regions of different components of the
    region graph; RRT-Connect joins the seeds of the nearest region pair of the two components
    and the graph plans start → bridge and bridge → goal;
  - ``"rrtconnect"``: RRT-Connect start → goal (the last resort, and with the patch the only
    variant for ``verification_failed`` / ``solver_failed``).

  Every fallback path is the polyline of its pieces, re-verified densely as a whole before it
  is returned; its trajectory stops at each vertex (``stop`` timing at the query's speed).
  ``PlanOptions.fallback`` (``FallbackOptions(enabled=False)``) turns it off.
"""

from __future__ import annotations

import dataclasses
import os
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._format import to_jsonable
from tango_planner.errors import ConfigError, InputError
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.mapping.loading import load_map
from tango_planner.planning.fallback import FallbackOptions, FallbackPath, rrt_connect
from tango_planner.planning.gcs import GcsWorkspace, solver_entry
from tango_planner.planning.goals import plan_goals
from tango_planner.planning.ik import IKOptions, warm_ik
from tango_planner.planning.ompl_space import OmplSpaceCache
from tango_planner.planning.plan import PlanningWorkspace, PlanOptions, PlanResult, PlanStatus
from tango_planner.planning.restriction import path_cost
from tango_planner.planning.scene_view import SceneView
from tango_planner.planning.session_scenes import SessionScenes
from tango_planner.planning.shortcut import shortcut_path
from tango_planner.planning.solution import clean_waypoints
from tango_planner.planning.trajectory import Trajectory, TrajectoryOptions, time_parameterize
from tango_planner.planning.verify import PathCheck, densify, verify_path
from tango_planner.scenes.diff import SceneDiff
from tango_planner.scenes.scene import Scene

__all__ = ["Planner", "SessionResult", "jsonable", "plan"]

#: ``fallback`` value of each variant in results (``None``: the graph's own answer).
FALLBACK_NAMES = {"patch": "rrtconnect-patch", "endpoint": "rrtconnect-endpoint",
                  "bridge": "rrtconnect-bridge", "direct": "rrtconnect"}
#: Safe samples kept between an unsafe stretch of the graph path and the ends of its patch:
#: stretches closer than twice this are patched as one.
_PATCH_MARGIN = 3
#: Name of the direct (start → goal) fallback in results.
RRTCONNECT = FALLBACK_NAMES["direct"]


@dataclass(frozen=True, eq=False)
class _Attempt:
    """One fallback variant's outcome: a polyline start → goal (not yet re-verified) or why
    not."""

    success: bool
    message: str
    waypoints: NDArray[np.float64] | None = None
    regions: tuple[int, ...] = ()


#: The session's result: a :class:`~tango_planner.planning.plan.PlanResult` (its ``fallback`` and
#: ``graph_status`` name the fallback that answered, if any). Kept as a name for callers.
SessionResult = PlanResult


#: Plain JSON values (numpy converted, non-finite floats → ``None``): the shared helper.
jsonable = to_jsonable


def _status(res: PlanResult) -> str:
    """The status as a plain string (also if it is an Enum)."""
    st = res.status
    return str(getattr(st, "value", st))


class Planner:
    """A planning session on one map; safe to share between threads.

    Parameters
    ----------
    cspace_map : CSpaceMap
        Read-only; never modified.
    options : PlanOptions, optional
        Default query options (a query may pass its own); resolved for the map's robot.
    fallback : FallbackOptions, optional
        Shorthand for ``options.fallback`` (replaces it when given).
    warm : bool
        Build the solver workspace and import the solver modules now (default), so that the
        first query's timings contain only its own work.
    workspace : PlanningWorkspace, optional
        The calling thread's planning workspace, reused (what :func:`plan` passes on); it must
        belong to ``cspace_map``.
    gcs_workspace : GcsWorkspace, optional
        The solver workspace of the map's graph, when it is known already (a scene view's,
        derived from its map's: :meth:`GcsWorkspace.derive`); it must belong to the map's
        graph.

    Attributes
    ----------
    map : CSpaceMap
    options : PlanOptions
        The resolved default options.
    timings : dict of str to float
        ``warmup_s`` (and ``load_s`` for :meth:`from_file`), seconds.

    Raises
    ------
    ConfigError
        Not a map, invalid options, or a workspace of another map.

    Notes
    -----
    Thread safety: each thread lazily gets its own ``PlanningWorkspace`` (a
    :class:`threading.local`); the map, the session's solver workspace of the map graph and the
    collision model are shared read-only (the collision model locks its scratch data). The
    fallback serialises its OMPL calls (OMPL's seed is process-wide). ``n_queries`` is counted
    under a lock.
    """

    def __init__(self, cspace_map: CSpaceMap, options: PlanOptions | None = None,
                 fallback: FallbackOptions | None = None, *, warm: bool = True,
                 workspace: PlanningWorkspace | None = None,
                 gcs_workspace: GcsWorkspace | None = None) -> None:
        if not isinstance(cspace_map, CSpaceMap):
            raise ConfigError(f"Planner needs a CSpaceMap, got {type(cspace_map).__name__}; "
                              "hint: Planner.from_file(path) loads one")
        if workspace is not None and workspace.map is not cspace_map:
            raise ConfigError("the workspace belongs to another map")
        if gcs_workspace is not None and gcs_workspace.graph is not cspace_map.graph:
            raise ConfigError("gcs_workspace belongs to another region graph than the map's")
        self.map = cspace_map
        opts = options or PlanOptions()
        if fallback is not None:
            opts = dataclasses.replace(opts, fallback=fallback)
        self.options = opts.resolved(cspace_map)
        self.timings: dict[str, float] = {}
        self._local = threading.local()
        if workspace is not None:
            self._local.workspace = workspace
        self._count_lock = threading.Lock()
        self._n_queries = 0
        self._n_fallbacks = 0
        self._started = time.time()
        #: The map graph's solver workspace, shared by the threads' planning workspaces.
        self._gcs_workspace: GcsWorkspace | None = gcs_workspace
        #: The solver workspace of the last scene view planned on (the base of the next).
        self._last_view_workspace: GcsWorkspace | None = None
        self._labels: NDArray[np.int64] | None = None
        self._ompl_spaces = OmplSpaceCache(max_size=1)  # the fallback's OMPL space, set up once
        self._scenes = SessionScenes(cspace_map)  # the session scene and the scene views
        if warm:
            self.warm_up()

    @property
    def fallback_options(self) -> FallbackOptions:
        """The default options' fallback (``options.fallback``)."""
        return self.options.fallback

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
            # held by the session (never by the map), shared by every thread's workspace
            ws = self.workspace().gcs_workspace(self.options.gcs.k_nearest)
            ws.node_inequalities  # noqa: B018  (the point updates' ray casts)
            self._gcs_workspace = ws
        # modules the query path imports lazily (line-graph search, convex restriction)
        import pydrake.solvers  # noqa: F401
        import scipy.sparse.csgraph  # noqa: F401

        self.timings["warmup_s"] = self.timings.get("warmup_s", 0.0) + time.perf_counter() - t0

    def warm_query(self) -> float:
        """Answer one throw-away query between two region seeds, and import what growing a
        query-local region needs, so that first-call costs (Clarabel's set-up, SciPy's LP
        module, the pose goals' IK seed pools) are paid before real queries (the service and
        the batch mode call it). Returns
        the wall time in s; never raises for a planning failure."""
        t0 = time.perf_counter()
        # growing a query-local region imports SciPy's LP solver on first use (≈0.1–0.3 s)
        import scipy.optimize  # noqa: F401

        warm_ik(self.map)  # pose goals: the IK seeds' TCP poses (URDF robots only)
        if self.map.graph.n_regions == 0:
            return time.perf_counter() - t0
        opts = dataclasses.replace(self.options, time_parameterize=False, smooth=False)
        self.workspace().plan(self.map.regions[0].seed, self.map.regions[-1].seed, opts)
        dt = time.perf_counter() - t0
        self.timings["warm_query_s"] = dt
        return dt

    def workspace(self) -> PlanningWorkspace:
        """The calling thread's planning workspace (created on first use)."""
        ws: PlanningWorkspace | None = getattr(self._local, "workspace", None)
        if ws is None:
            ws = PlanningWorkspace(self.map, gcs_workspace=self._gcs_workspace)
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

    # ------------------------------------------------------------------------------ scene
    @property
    def scene(self) -> Scene | None:
        """The session's current scene (initially the map's own scene, if it has one)."""
        return self._scenes.scene

    def set_scene(self, scene: Scene | None) -> Scene | None:
        """Replace the session scene (``None``: the map's own scene); returns it.

        Raises
        ------
        InputError
            Not a Scene (or None).
        """
        return self._scenes.set(scene)

    def update_scene(self, diff: SceneDiff | Mapping[str, Any]) -> Scene | None:
        """Apply a planning-scene diff (:class:`~tango_planner.scenes.diff.SceneDiff`, or its
        mapping / a MoveIt ``PlanningScene`` diff) to the session scene; returns the new scene.

        Raises
        ------
        InputError
            A malformed diff, or one naming objects the scene does not have.
        """
        return self._scenes.update(diff)

    def scene_view(self, scene: Scene | None = None) -> SceneView:
        """The map seen in ``scene`` (default: the session scene), cached per fingerprint."""
        return self._scenes.view(self._scenes.scene if scene is None else scene)

    # ------------------------------------------------------------------------------ queries
    def plan(self, start: ArrayLike, goal: ArrayLike | None = None,
             options: PlanOptions | None = None, *, goal_pose: Any = None, goals: Any = None,
             ik: IKOptions | None = None, approach: float = 0.0, retreat: float = 0.0,
             scene: Scene | None = None) -> PlanResult:
        """Answer one query: the graph planner, then the fallback if the graph misses it.

        Parameters
        ----------
        start : array_like of shape (dof,)
            Joint configuration in rad.
        goal : array_like of shape (dof,), optional
            Joint goal in rad. Exactly one of ``goal``, ``goal_pose`` and ``goals``.
        options : PlanOptions, optional
            Defaults to the session's options (resolved for the map's robot; ``fallback``
            included).
        goal_pose : Pose, sequence of 7 floats or mapping, optional
            TCP pose goal ``x, y, z, qx, qy, qz, qw`` in the base frame, or ``{"position":
            [...], "orientation": [...]}``; planned to the goal set of its safe IK solutions
            (:mod:`~tango_planner.planning.goals`).
        goals : sequence, optional
            Several joint and/or pose goals: the path goes to the best of them.
        ik : IKOptions, optional
            IK tolerances (default 1 mm and 0.5°) and seeds.
        approach, retreat : float
            Straight TCP moves along the tool axis (m) at the end / start of the path.
        scene : Scene, optional
            Plan and verify in this scene (default: the session scene, :attr:`scene`). Another
            scene than the map's own is planned on the map's view in it
            (:mod:`~tango_planner.planning.scene_view`, cached per fingerprint); the answer's
            ``scene`` names it.

        Returns
        -------
        PlanResult
            ``success`` only for a densely verified path (graph or fallback). An unsafe start or
            goal is a status (``start_unsafe`` / ``goal_unsafe``), never sent to the fallback;
            a pose without a safe IK solution is ``no_ik_solution``.

        Raises
        ------
        InputError
            Start or goal of the wrong length, not finite, or outside the joint limits; not
            exactly one goal; a malformed pose.
        ConfigError
            Invalid options; a pose goal on a robot without a pinocchio model.
        """
        sc = self._scenes.scene if scene is None else scene
        if not self._scenes.is_own(sc):
            view = self._scenes.view(sc)
            inner: Planner = self._scenes.planner(view, lambda: Planner(
                view.map, self.options, warm=True, gcs_workspace=self._view_workspace(view)))
            out = inner.plan(start, goal, options, goal_pose=goal_pose, goals=goals, ik=ik,
                             approach=approach, retreat=retreat)
            with self._count_lock:
                self._n_queries += 1
                self._n_fallbacks += out.fallback is not None
            return dataclasses.replace(out, scene=view.to_json(tuple(out.regions)))
        opts = self.options if options is None else options.resolved(self.map)
        if goal_pose is None and goals is None and not approach and not retreat:
            if goal is None:
                raise InputError("give a goal: goal (joint), goal_pose or goals")
            out = self._plan_joint(start, goal, opts)
        else:
            out = plan_goals(self, start, opts, goal=goal, goal_pose=goal_pose, goals=goals,
                             ik=ik, approach=approach, retreat=retreat)
        with self._count_lock:
            self._n_queries += 1
            self._n_fallbacks += out.fallback is not None
        if sc is not None:
            out = dataclasses.replace(out, scene=self._scenes.own_json(sc, tuple(out.regions)))
        return out

    def _view_workspace(self, view: SceneView) -> GcsWorkspace | None:
        """The solver workspace of ``view``'s graph, derived from the map graph's (only the
        line graph of the regions the scene cut is recomputed)."""
        if view.map.graph.n_regions == 0 or not solver_entry(self.options.solver).uses_workspace:
            return None
        # the last view's workspace differs from this view's in the regions a scene diff
        # touched only (the map's: in every region either view cut); the map's own is the
        # warm session's, or built here without a warm-up's every-node rows (a one-off query)
        k = self.options.gcs.k_nearest
        last = self._last_view_workspace
        base = last if last is not None and last.k_nearest == k else (
            self._gcs_workspace if self._gcs_workspace is not None
            and self._gcs_workspace.k_nearest == k else self.workspace().gcs_workspace(k))
        ws = base.derive(view.map.graph)
        self._last_view_workspace = ws
        return ws

    def _plan_joint(self, start: ArrayLike, goal: ArrayLike, opts: PlanOptions) -> PlanResult:
        """One joint-goal query with resolved options: the graph, then the fallback."""
        res = self.workspace().plan(start, goal, opts)
        status = _status(res)
        fb = opts.fallback
        if not (res.success or not fb.enabled or status not in fb.statuses):
            return self._fallback(res, status, opts)
        return res

    # ---------------------------------------------------------------------------- fallback
    def _components(self) -> NDArray[np.int64]:
        """Connected-component label of every map region (inactive regions: their own)."""
        labels = self._labels
        if labels is None:
            from scipy.sparse import coo_matrix
            from scipy.sparse.csgraph import connected_components

            g = self.map.graph
            n = g.n_regions
            e = g.edges
            adj = coo_matrix((np.ones(e.shape[0]), (e[:, 0], e[:, 1])), shape=(n, n))
            labels = np.asarray(connected_components(adj, directed=False)[1], dtype=np.int64)
            self._labels = labels  # idempotent: a race computes the same array
        return labels

    def _seeds(self, regions: NDArray[np.int64], x: NDArray[np.float64]) -> list[int]:
        """Active map regions of ``regions`` with a safe seed, nearest seed to ``x`` first."""
        m = self.map
        regions = regions[m.graph.is_active[regions]]
        if regions.size == 0:
            return []
        seeds = np.array([m.regions[int(k)].seed for k in regions])
        order = np.argsort(np.linalg.norm(seeds - x, axis=1), kind="stable")
        safe = m.safe_set(seeds[order])
        return [int(regions[j]) for j, ok in zip(order, safe, strict=True) if ok]

    def _graph_piece(self, a: NDArray[np.float64], b: NDArray[np.float64], opts: PlanOptions
                     ) -> PlanResult | None:
        """The graph's verified polyline a → b (None if it has none; a == b is one point)."""
        if np.array_equal(a, b):
            return None
        sub = dataclasses.replace(opts, time_parameterize=False, smooth=False)
        return self.workspace().plan(a, b, sub)

    def _rrt(self, a: NDArray[np.float64], b: NDArray[np.float64], opts: PlanOptions
             ) -> FallbackPath:
        return rrt_connect(self.map.safe_set, a, b, opts.fallback, max_step=opts.max_step,
                           cache=self._ompl_spaces)

    def _via_endpoints(self, res: PlanResult, opts: PlanOptions) -> _Attempt | None:
        """Variant ``endpoint``: each endpoint in no map region → RRT-Connect to a nearby
        region's seed; the graph plans between the two (None: both are in regions)."""
        m = self.map
        s, g = res.start, res.goal
        inside = [m.graph.containing(x).size > 0 for x in (s, g)]
        if all(inside):
            return None
        labels = self._components()
        ends: list[NDArray[np.float64]] = [s, g]
        legs: list[NDArray[np.float64] | None] = [None, None]
        for i, x in enumerate((s, g)):
            if inside[i]:
                continue
            cand = np.flatnonzero(m.graph.is_active).astype(np.int64)
            other = m.graph.containing((s, g)[1 - i])
            if other.size:  # regions of the other endpoint's component first
                same = np.isin(labels[cand], labels[other])
                cand = np.concatenate([cand[same], cand[~same]])
                ranked = self._seeds(cand[: int(same.sum())], x) + self._seeds(
                    cand[int(same.sum()):], x)
            else:
                ranked = self._seeds(cand, x)
            name = ("start", "goal")[i]
            for k in ranked[: opts.fallback.max_targets]:
                path = self._rrt(x, m.regions[k].seed, opts)
                if path.success:
                    legs[i] = path.waypoints if i == 0 else path.waypoints[::-1]
                    ends[i] = np.array(m.regions[k].seed, dtype=np.float64)
                    break
            else:
                return _Attempt(False, f"no RRT-Connect path from the {name} to the "
                                f"{min(len(ranked), opts.fallback.max_targets)} "
                                f"nearest regions")
        mid = self._graph_piece(ends[0], ends[1], opts)
        if mid is not None and not mid.success:
            return _Attempt(False, f"graph between the connected endpoints: {_status(mid)} "
                            f"({mid.message})")
        parts = [legs[0]] if legs[0] is not None else [s[None]]
        if mid is not None:
            parts.append(mid.waypoints[1:])
        if legs[1] is not None:
            parts.append(legs[1][1:])
        wps = np.vstack(parts)
        joined = " and ".join(n for n, ok in zip(("start", "goal"), inside, strict=True)
                              if not ok)
        return _Attempt(True, f"RRT-Connect joined the {joined} to a region, the graph planned "
                        "the rest", wps, tuple(mid.regions) if mid is not None else ())

    def _bridge(self, res: PlanResult, opts: PlanOptions) -> _Attempt | None:
        """Variant ``bridge``: start and goal in different graph components → RRT-Connect
        between the nearest region pair of the two components (None: not that case)."""
        m = self.map
        s, g = res.start, res.goal
        S, T = m.graph.containing(s), m.graph.containing(g)
        if not S.size or not T.size:
            return None
        labels = self._components()
        if set(labels[S].tolist()) & set(labels[T].tolist()):
            return None
        act = m.graph.is_active
        A = np.flatnonzero(np.isin(labels, labels[S]) & act)
        B = np.flatnonzero(np.isin(labels, labels[T]) & act)
        seeds = np.array([r.seed for r in m.regions])
        D = np.linalg.norm(seeds[A][:, None, :] - seeds[B][None, :, :], axis=2)
        ok_a, ok_b = m.safe_set(seeds[A]), m.safe_set(seeds[B])
        D[~ok_a, :] = np.inf
        D[:, ~ok_b] = np.inf
        order = np.argsort(D, axis=None, kind="stable")
        tried = 0
        for flat in order[: opts.fallback.max_targets]:
            ia, ib = np.unravel_index(int(flat), D.shape)
            if not np.isfinite(D[ia, ib]):
                break
            tried += 1
            a, b = seeds[A[ia]], seeds[B[ib]]
            path = self._rrt(a, b, opts)
            if not path.success:
                continue
            head = self._graph_piece(s, a, opts)
            tail = self._graph_piece(b, g, opts)
            if (head is not None and not head.success) or (tail is not None and
                                                           not tail.success):
                continue
            parts = [head.waypoints if head is not None else s[None], path.waypoints[1:]]
            if tail is not None:
                parts.append(tail.waypoints[1:])
            regions = (tuple(head.regions) if head is not None else ()) + (
                tuple(tail.regions) if tail is not None else ())
            return _Attempt(True, f"RRT-Connect bridged regions {int(A[ia])} and {int(B[ib])} "
                            "of two graph components", np.vstack(parts), regions)
        return _Attempt(False, f"no bridge between the graph components ({tried} region "
                        "pairs tried)")

    def _patch(self, res: PlanResult, opts: PlanOptions) -> _Attempt | None:
        """Variant ``patch``: the unsafe stretches of the graph's failed path (``res``'s
        waypoints) replaced by RRT-Connect between the safe samples around them (None: no
        failed path to patch)."""
        W = np.asarray(res.waypoints, dtype=np.float64)
        if W.ndim != 2 or W.shape[0] < 2:
            return None
        pts = densify(W, opts.max_step)
        ok = self.map.safe_set(pts)
        if ok.all() or not (ok[0] and ok[-1]):
            return None
        n = pts.shape[0]
        # unsafe stretches, _PATCH_MARGIN samples wider on each side, moved outwards to safe
        # samples (the patch's ends), merged where they meet
        spans: list[list[int]] = []
        for i in np.flatnonzero(~ok).tolist():
            lo, hi = max(i - _PATCH_MARGIN, 0), min(i + _PATCH_MARGIN, n - 1)
            while not ok[lo]:
                lo -= 1
            while not ok[hi]:
                hi += 1
            if spans and lo <= spans[-1][1]:
                spans[-1][1] = max(spans[-1][1], hi)
            else:
                spans.append([lo, hi])
        parts: list[NDArray[np.float64]] = []
        last = 0
        for lo, hi in spans:
            path = self._rrt(pts[lo], pts[hi], opts)
            if not path.success:
                return _Attempt(False, f"no RRT-Connect patch of samples {lo}–{hi} of the "
                                f"graph path ({path.message})")
            parts += [pts[last:lo], path.waypoints[:-1]]
            last = hi
        parts.append(pts[last:])
        wps = clean_waypoints(np.vstack(parts))
        return _Attempt(True, f"RRT-Connect patched {len(spans)} unsafe stretch"
                        f"{'es' if len(spans) > 1 else ''} of the graph path", wps,
                        tuple(res.regions))

    def _direct(self, res: PlanResult, opts: PlanOptions) -> _Attempt:
        """Variant ``direct``: RRT-Connect start → goal, with the last resort's budget
        (``FallbackOptions.direct_time_limit_s``)."""
        fb = opts.fallback
        last = dataclasses.replace(opts, fallback=dataclasses.replace(
            fb, time_limit_s=fb.direct_time_limit_s))
        path = self._rrt(res.start, res.goal, last)
        return _Attempt(path.success, path.message,
                        path.waypoints if path.success else None)

    def _try_variants(self, res: PlanResult, status: str, opts: PlanOptions
                      ) -> tuple[str, _Attempt | None, PathCheck | None, list[str]]:
        """Run the fallback variants in order: the name of the last one tried, the attempt
        whose polyline passed the dense re-check (None if none did), that check, and a note
        per variant."""
        notes: list[str] = []
        name = RRTCONNECT
        for variant in opts.fallback.variants:
            if variant == "patch" and status != "verification_failed":
                continue
            if variant in ("endpoint", "bridge") and status not in ("no_path", "attach_failed"):
                continue  # repairs or the solver failed: the patch and the direct variant
            att = (self._patch(res, opts) if variant == "patch" else
                   self._via_endpoints(res, opts) if variant == "endpoint" else
                   self._bridge(res, opts) if variant == "bridge" else self._direct(res, opts))
            if att is None:
                continue
            name = FALLBACK_NAMES[variant]
            if not (att.success and att.waypoints is not None):
                notes.append(f"{name}: {att.message}")
                continue
            # the whole polyline, pieces and joints, is verified again before it is used
            check = verify_path(densify(att.waypoints, opts.max_step), self.map.safe_set)
            if check.ok:
                notes.append(f"{name}: {att.message}")
                return name, att, check, notes
            notes.append(f"{name}: path failed the dense re-check ({check.message})")
        return name, None, None, notes

    def _fallback(self, res: PlanResult, status: str, opts: PlanOptions) -> PlanResult:
        t0 = time.perf_counter()
        name, found, check, notes = self._try_variants(res, status, opts)
        timings = dict(res.timings)
        timings["fallback"] = time.perf_counter() - t0
        plan_time = res.plan_time_s + timings["fallback"]
        note = f"graph: {status} ({res.message}); fallback: {'; '.join(notes) or 'none applied'}"
        if found is None or found.waypoints is None or check is None:
            return dataclasses.replace(res, message=note, timings=timings,
                                       plan_time_s=plan_time, fallback=name,
                                       graph_status=status)
        wps = found.waypoints  # start and goal exactly (every piece keeps its ends)
        regions = found.regions
        if opts.shortcut is not None:
            t2 = time.perf_counter()
            sc = shortcut_path(wps, check, self.map.safe_set, opts.shortcut, opts.max_step)
            timings["shortcut"] = time.perf_counter() - t2
            if sc.changed:
                note += (f"; shortcut (keep {opts.shortcut:g}): length "
                         f"{path_cost(wps, 'length'):.4g} -> "
                         f"{path_cost(sc.waypoints, 'length'):.4g} rad")
                wps, check, regions = sc.waypoints, sc.check, ()
        traj: Trajectory | None = None
        pdf = check.min_p
        new_status, message = "solved", note
        if opts.time_parameterize:
            t1 = time.perf_counter()
            robot = self.map.robot
            # the exact polyline, stopping at each vertex (no regions to blend corners in)
            traj = time_parameterize(wps, robot.velocity_limits, robot.acceleration_limits,
                                     TrajectoryOptions(method="stop",
                                                       max_step=opts.timing.max_step,
                                                       speed=opts.timing.speed))
            tc = verify_path(traj.positions, self.map.safe_set)
            if not tc.ok:
                new_status = "trajectory_failed"
                message = f"{note}; trajectory unsafe: {tc.message}"
            pdf = tc.min_p
            timings["trajectory"] = time.perf_counter() - t1
        return dataclasses.replace(
            res, success=new_status == "solved", status=PlanStatus(new_status),
            message=message, waypoints=wps, regions=regions,
            cost=path_cost(wps, opts.cost), path_length=path_cost(wps, "length"),
            trajectory=traj, pdf_score=pdf, plan_time_s=plan_time, timings=timings,
            n_verified=check.n_checked, smoothed=False, fallback=name, graph_status=status)


def plan(cspace_map: CSpaceMap, start: ArrayLike, goal: ArrayLike | None = None,
         options: PlanOptions | None = None, *, workspace: PlanningWorkspace | None = None,
         goal_pose: Any = None, goals: Any = None, ik: IKOptions | None = None,
         approach: float = 0.0, retreat: float = 0.0, scene: Scene | None = None) -> PlanResult:
    """Plan a verified, time-parameterized path from ``start`` to ``goal`` on a map.

    One query of a fresh :class:`Planner`: ``plan(m, s, g, opts)`` is
    ``Planner(m, opts, warm=False).plan(s, g)`` (the fallback included unless
    ``opts.fallback.enabled`` is False), the answer ``tango plan --json``, its batch mode and
    ``POST /plan`` give. For many queries hold a :class:`Planner` (or pass the same
    ``workspace``): the solver workspace of the map graph is then built once.

    Parameters
    ----------
    cspace_map : CSpaceMap
        Read-only; never modified.
    start, goal : array_like of shape (dof,)
        Joint configurations in rad (``goal`` optional: exactly one of ``goal``,
        ``goal_pose`` and ``goals``).
    options : PlanOptions, optional
        Resolved for the map's robot (:meth:`PlanOptions.resolved
        <tango_planner.planning.plan.PlanOptions.resolved>`).
    workspace : PlanningWorkspace, optional
        Reuse a planning workspace across queries (one per thread).
    goal_pose, goals, ik, approach, retreat
        Pose goals, goal sets and Cartesian moves, as :meth:`Planner.plan`.
    scene : Scene, optional
        Plan in this scene (default: the map's own scene, if any; see :meth:`Planner.plan`).

    Returns
    -------
    PlanResult
        ``success`` only if the returned polyline passed the dense verification with the true
        metric, self-collision and limits (and the trajectory its re-check).

    Raises
    ------
    InputError
        Start or goal not of shape (dof,), not real numbers (bool, complex, object), not
        finite, or outside the joint limits.
    ConfigError
        Invalid options, or a workspace of another map.
    """
    return Planner(cspace_map, options, warm=False, workspace=workspace).plan(
        start, goal, goal_pose=goal_pose, goals=goals, ik=ik, approach=approach,
        retreat=retreat, scene=scene)
