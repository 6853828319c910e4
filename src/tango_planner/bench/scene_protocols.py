"""``tango bench mbm DIR --protocol own-scene | cell``: one map per robot, the scene per query.

Both protocols plan with **one** TANGO map of the robot built without a scene (``panda7``,
fingers at ``--fingers`` m, or ``ur5``: ``--robot``; τ from ``--tau-quantile``), the scene
given with each query:

* **own-scene**: every MBM problem in its own scene (``sceneNNNN.yaml``): per problem the scene
  update (``Planner.set_scene``), then the plan;
* **cell**: per scenario, the scene of its first problem read is the *cell*; per query the
  clutter of :mod:`tango_planner.bench.scene_cell` (1–5 boxes and cylinders added, moved and
  removed on the cell's tables and shelves, never touching the robot at the query's start or
  goal) is sent as a diff, then the query (the starts/goals of the scenario's problems that are
  valid in the cell) is planned.

Against OMPL RRTConnect (``--time-limit`` s, ``simplifyMax`` unless ``--no-simplify``) on the
same safe set in the same scene (limits, self and world collision, ``p ≥ τ``, motions at
``--resolution``). Every returned path is scored alike
(:func:`tango_planner.studies.evaluation.score_query`: length, PDF score) and re-checked at
``--recheck`` rad (≤ 0.005) in its own scene
(:func:`tango_planner.bench.scene_checks.recheck_path`).

**What TANGO is measured as.** When ``Planner.plan`` has a ``scene`` keyword (the scene-aware
session of issue 23) the harness sends the scene (own-scene: ``set_scene(scene)``; cell:
``update_scene(diff)`` with the clutter's ops as a ``SceneDiff``) and asks for the session's
view of the map in it (timed together as the update), then ``plan(start, goal, scene=scene)``:
that is the library's answer. Without it (mode
``emulated``) the robot-only map's planner answers as today (regions, repair and fallback all
blind to the scene), the update is building the scene's collision model and safe set, and the
answer is verified densely (at ``--resolution``) in the scene: a colliding answer is a failure
(status ``scene_collision``). The mode is in every record and in the report's title.

Timing: wall and process-CPU seconds of the update and of the plan, each the median of
``--repeats`` runs for TANGO (one run for OMPL, whose time is bounded by its limit); in library
mode the update (``set_scene`` and the session's view of the map in the scene, which the
session caches per scene fingerprint) is the first, cold run's. The scene index a library
session draws once is built before the first query and reported apart. The load average is
recorded at the start and the end.
"""

from __future__ import annotations

import dataclasses
import inspect
import os
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.bench.mbm_common import check_run_options
from tango_planner.bench.scene_cell import CellOp, CellOptions, cell_updates, scene_diff
from tango_planner.bench.scene_checks import recheck_path
from tango_planner.errors import ConfigError, SolverError
from tango_planner.robots.registry import builtin_params

if TYPE_CHECKING:
    from tango_planner.bench.mbm_problems import MbmProblem
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.metrics.safety import SafeSet
    from tango_planner.robots.robot import Robot
    from tango_planner.scenes import Scene
    from tango_planner.studies.planners import QueryOutcome

__all__ = ["SCENE_PLANNERS", "SCENE_PROTOCOLS", "SceneBenchOptions", "SceneRecord",
           "SceneTango", "make_planners", "measure_query", "run_queries", "run_scene_protocols",
           "scene_safe_set", "tango_mode", "to_markdown"]

FloatArray = NDArray[np.float64]
#: The protocols of this module.
SCENE_PROTOCOLS = ("own-scene", "cell")
#: Planner keys of these protocols, in run order.
SCENE_PLANNERS = ("tango", "rrtconnect", "tango-short")
_LABELS = {"tango": "TANGO", "tango-short": "TANGO shortcut 0", "rrtconnect": "RRTConnect"}
#: The TANGO variants: their ``PlanOptions.shortcut`` (None: the graph path as it is; 0: the
#: length end of the trade, any valid shortcut; planning/shortcut.py).
_TANGO_SHORTCUT = {"tango": None, "tango-short": 0.0}
_FAMILY = {k: i for i, k in enumerate(SCENE_PLANNERS)}


@dataclass(frozen=True)
class SceneBenchOptions:
    """Options of :func:`run_scene_protocols`.

    Attributes
    ----------
    protocols : tuple of str
        From :data:`SCENE_PROTOCOLS`.
    scenarios : tuple of str or None
        Scenario names (None: all in the folder).
    first : int
        Lowest problem number read (≥ 0; 11 for the held-out problems 0011–0020).
    problems : int
        Problems read per scenario (≥ 1).
    planners : tuple of str
        From :data:`SCENE_PLANNERS`.
    time_limit : float
        RRTConnect seconds per query (> 0).
    simplify : bool
        RRTConnect's path through ``simplifyMax``.
    resolution : float
        Motion-checking spacing of every planner, rad (> 0).
    recheck : float
        Re-check spacing, rad, in (0, 0.005].
    tau_quantile : float
        τ as this quantile of p over uniform samples, in (0, 1).
    fingers : float
        Finger opening, m (panda7 only).
    robot : str
        ``"panda7"`` or ``"ur5"`` (:func:`~tango_planner.bench.mbm_problems.bench_robot`).
    build : dict
        Extra build options of the robot's map.
    seed : int
        Map seed, root of the planners' seeds and of the cell clutter (≥ 0).
    repeats : int
        TANGO runs per query whose median times are reported (≥ 1).
    cell : CellOptions
    progress : bool
    """

    protocols: tuple[str, ...] = ("own-scene",)
    scenarios: tuple[str, ...] | None = None
    first: int = 1
    problems: int = 10
    planners: tuple[str, ...] = SCENE_PLANNERS
    time_limit: float = 5.0
    simplify: bool = True
    resolution: float = 0.01
    recheck: float = 0.005
    tau_quantile: float = 0.05
    fingers: float = 0.04
    build: dict[str, Any] = field(default_factory=dict)
    seed: int = 0
    repeats: int = 3
    cell: CellOptions = field(default_factory=CellOptions)
    progress: bool = False
    robot: str = "panda7"

    def __post_init__(self) -> None:
        if not self.protocols or any(p not in SCENE_PROTOCOLS for p in self.protocols):
            raise ConfigError(f"protocols must be from {list(SCENE_PROTOCOLS)}, got "
                              f"{list(self.protocols)}")
        if (not self.planners or any(p not in SCENE_PLANNERS for p in self.planners)
                or len(set(self.planners)) != len(self.planners)):
            raise ConfigError(f"planners of the scene protocols must be distinct names from "
                              f"{list(SCENE_PLANNERS)}, got {list(self.planners)}")
        if self.first < 0 or self.problems < 1 or self.seed < 0 or self.repeats < 1:
            raise ConfigError("first and seed must be >= 0, problems and repeats >= 1")
        check_run_options(self, ("time_limit", "resolution"))


@dataclass(frozen=True)
class SceneRecord:
    """One planner on one query in its scene.

    Attributes
    ----------
    protocol, scenario, problem, planner : str
    mode : str
        TANGO: ``library`` (``plan(..., scene=)``) or ``emulated``; OMPL: ``ompl``.
    success : bool
        A path was returned (TANGO emulated: and it is free in the scene) and
        time-parameterized.
    status : str
    update_time_s, plan_time_s : float
        Wall s of the scene update and of the plan (medians over the runs).
    update_cpu_s, plan_cpu_s : float
        Process CPU s of the same (medians).
    n_runs : int
    path_length, duration_s, pdf_score : float
        NaN without a path.
    n_waypoints : int
    collision_free, safe : bool or None
        Re-check in the query's scene: free of limits, self and world collision; also
        ``p ≥ τ``.
    endpoint_p : float
    scene_sha256 : str
    n_objects : int
    diff : dict
        Cell protocol: ``add``/``move``/``remove`` counts of the update (empty otherwise).
    fallback : str or None
        TANGO: the fallback that answered.
    view : dict or None
        TANGO library mode: the answer's ``scene`` object (fingerprint, touched / dropped /
        certified regions).
    """

    protocol: str
    scenario: str
    problem: str
    planner: str
    mode: str
    success: bool
    status: str
    update_time_s: float
    plan_time_s: float
    update_cpu_s: float
    plan_cpu_s: float
    n_runs: int
    path_length: float
    duration_s: float
    pdf_score: float
    n_waypoints: int
    collision_free: bool | None
    safe: bool | None
    endpoint_p: float
    scene_sha256: str
    n_objects: int
    diff: dict[str, int] = field(default_factory=dict)
    fallback: str | None = None
    view: dict[str, Any] | None = None

    def to_json(self) -> dict[str, Any]:
        """JSON object of the record."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def scene_safe_set(robot: Robot, safe_set: SafeSet, scene: Scene) -> tuple[Robot, SafeSet]:
    """The robot and the safe set of ``safe_set`` (same density and τ) in ``scene``.

    Parameters
    ----------
    robot : Robot
        Without a scene (or with one, replaced).
    safe_set : SafeSet
        The map's (robot-only) safe set.
    scene : Scene

    Returns
    -------
    robot : Robot
        ``robot.with_scene(scene)``: collision is self or world.
    safe_set : SafeSet
    """
    from tango_planner.metrics.safety import SafeSet

    r = robot.with_scene(scene)
    return r, SafeSet(dataclasses.replace(safe_set.density, robot=r), tau=safe_set.tau,
                      tau_quantile=safe_set.tau_quantile)


def tango_mode() -> str:
    """``library`` when ``Planner.plan`` takes a ``scene`` keyword, else ``emulated``."""
    from tango_planner.planning.session import Planner

    return "library" if "scene" in inspect.signature(Planner.plan).parameters else "emulated"


class SceneTango:
    """TANGO's session on a robot-only map, planning in the scene last given to :meth:`update`.

    Parameters
    ----------
    cspace_map : CSpaceMap
        A map built without a scene.
    resolution : float
        Verification spacing, rad.

    Attributes
    ----------
    mode : str
        ``library`` when ``Planner.plan`` takes ``scene=``, else ``emulated`` (module notes).
    """

    label = "TANGO"

    def __init__(self, cspace_map: CSpaceMap, resolution: float,
                 shortcut: float | None = None) -> None:
        from tango_planner.planning.plan import PlanOptions
        from tango_planner.planning.session import Planner

        self.map = cspace_map
        self.planner = Planner(cspace_map, PlanOptions(max_step=resolution, smooth=False,
                                                       time_parameterize=False,
                                                       shortcut=shortcut))
        self.resolution = resolution
        self.mode = tango_mode()
        self._scene: Scene | None = None
        self._safe: SafeSet | None = None
        #: Library mode: the session caches its view of a scene (by fingerprint), so only the
        #: first update to a scene is cold; :func:`measure_query` reports that one.
        self.cached_updates = self.mode == "library"
        #: Library mode: seconds of the one-off scene index (drawn before the first query).
        self.index_time_s = 0.0
        view = getattr(self.planner, "scene_view", None)
        if self.mode == "library" and callable(view):
            from tango_planner.scenes import Scene

            t0 = time.perf_counter()
            view(Scene())  # draws the map's scene index once, outside every query
            self.index_time_s = time.perf_counter() - t0

    def update(self, scene: Scene, ops: Sequence[CellOp] = ()) -> None:
        """Make ``scene`` the session's scene: library: ``update_scene`` with ``ops`` as a
        diff (``set_scene`` without ops) and the session's view of the map in it; emulated:
        the scene's safe set.

        Raises
        ------
        SolverError
            Library mode: the session's scene after the diff is not ``scene``.
        """
        self._scene = scene
        set_scene = getattr(self.planner, "set_scene", None)
        update_scene = getattr(self.planner, "update_scene", None)
        diff = scene_diff(ops) if ops else None
        if self.mode == "library" and diff is not None and callable(update_scene):
            got = update_scene(diff)
            if got != scene:
                raise SolverError("the session scene after the diff is not the intended scene")
        elif self.mode == "library" and callable(set_scene):
            set_scene(scene)
        if self.mode == "library":
            view = getattr(self.planner, "scene_view", None)
            if callable(view):
                view(scene)
        if self.mode == "emulated":
            m = self.map
            self._safe = scene_safe_set(m.robot, m.safe_set, scene)[1]

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        """Plan in the current scene (``seed`` unused: TANGO is deterministic).

        Returns
        -------
        QueryOutcome
            Emulated: an answer that fails the dense check in the scene has status
            ``scene_collision`` and no path.
        """
        from tango_planner.planning.verify import densify, verify_path
        from tango_planner.studies.planners import QueryOutcome

        if self.mode == "library":
            res = self.planner.plan(start, goal, scene=self._scene)
        else:
            res = self.planner.plan(start, goal)
        info = {"fallback": res.fallback, "graph_status": res.graph_status,
                "message": res.message, "scene": getattr(res, "scene", None)}
        dof = self.map.robot.dof
        if not res.success:
            return QueryOutcome(False, str(getattr(res.status, "value", res.status)),
                                np.zeros((0, dof)), float(res.plan_time_s), info)
        wps = np.array(res.waypoints, dtype=np.float64)
        if self.mode == "emulated" and self._safe is not None:
            chk = verify_path(densify(wps, self.resolution), self._safe)
            if not chk.ok:
                info["message"] = f"answer collides with the scene: {chk.message}"
                return QueryOutcome(False, "scene_collision", np.zeros((0, dof)),
                                    float(res.plan_time_s), info)
        return QueryOutcome(True, "solved", wps, float(res.plan_time_s), info)


class _SceneOmpl:
    """OMPL RRTConnect on the safe set of the scene last given to :meth:`update`."""

    mode = "ompl"

    def __init__(self, cspace_map: CSpaceMap, opts: SceneBenchOptions) -> None:
        from tango_planner.baselines import OmplOptions

        self.map = cspace_map
        self.options = OmplOptions(planner="rrtconnect", time_limit=opts.time_limit,
                                   resolution=opts.resolution, simplify=opts.simplify)
        self._adapter: Any = None

    def update(self, scene: Scene, ops: Sequence[CellOp] = ()) -> None:
        from tango_planner.studies.planners import OmplAdapter

        safe = scene_safe_set(self.map.robot, self.map.safe_set, scene)[1]
        self._adapter = OmplAdapter(safe, self.options)

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        out: QueryOutcome = self._adapter.query(start, goal, seed)
        return out


def _timed(fn: Callable[[], Any]) -> tuple[Any, float, float]:
    """``fn()``, its wall and process-CPU seconds."""
    t0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - t0, time.process_time() - c0


def measure_query(planner: Any, key: str, scene: Scene, before: Scene, start: FloatArray,
                  goal: FloatArray, seed: int, runs: int, resolution: float, recheck: float,
                  common: dict[str, Any], ops: Sequence[CellOp] = ()) -> SceneRecord:
    """Update from ``before`` to ``scene`` and plan, ``runs`` times; score and re-check the
    first run's answer.

    Parameters
    ----------
    planner : object
        Has ``map`` (the robot-only map), ``mode``, ``update(scene)`` and
        ``query(start, goal, seed) -> QueryOutcome`` (:class:`SceneTango`, the OMPL one).
    key : str
        Planner key of the record.
    scene, before : Scene
        The query's scene and the one before the update (set untimed before each run, so
        every timed update is the same change).
    start, goal : ndarray of shape (dof,)
    seed : int
    runs : int
        Timed runs (≥ 1); the times are their medians.
    resolution : float
        Trajectory sample spacing of the scoring, rad.
    recheck : float
        Re-check spacing in ``scene``, rad.
    common : dict
        The record's ``protocol``, ``scenario``, ``problem``, ``endpoint_p``, ``diff``.
    ops : sequence of CellOp
        The update as a diff from ``before`` (empty: the whole scene is set).

    Returns
    -------
    SceneRecord
    """
    from tango_planner.studies.evaluation import score_query

    robot, safe = scene_safe_set(planner.map.robot, planner.map.safe_set, scene)
    tu, cu, tp, cp = [], [], [], []
    outs: list[QueryOutcome] = []
    for _ in range(runs):
        planner.update(before)
        _, t, c = _timed(lambda: planner.update(scene, ops))
        tu.append(t)
        cu.append(c)
        out, t, c = _timed(lambda: planner.query(start, goal, seed))
        tp.append(t)
        cp.append(c)
        outs.append(out)
    first = outs[0]
    if getattr(planner, "cached_updates", False):
        tu, cu = tu[:1], cu[:1]  # later runs would hit the session's cached view
    nan = float("nan")
    fields: dict[str, Any] = {
        **common, "planner": key, "mode": planner.mode, "update_time_s": float(np.median(tu)),
        "update_cpu_s": float(np.median(cu)), "plan_time_s": float(np.median(tp)),
        "plan_cpu_s": float(np.median(cp)), "n_runs": runs,
        "scene_sha256": scene.fingerprint(), "n_objects": len(scene),
        "fallback": first.info.get("fallback"), "view": first.info.get("scene")}
    ev = None
    if first.success and first.waypoints.shape[0] >= 1:
        sq = score_query(_Replay(first), safe, start, goal, seed, resolution)
        ev = sq.evaluation
    if ev is None:
        return SceneRecord(success=False, status=first.status if not first.success else
                           "trajectory_failed", path_length=nan, duration_s=nan,
                           pdf_score=nan, n_waypoints=0, collision_free=None, safe=None,
                           **fields)
    free, ok = recheck_path(first.waypoints, robot, safe, recheck)
    return SceneRecord(success=True, status=first.status, path_length=ev.path_length,
                       duration_s=ev.duration_s, pdf_score=ev.pdf_score,
                       n_waypoints=ev.n_waypoints, collision_free=free, safe=ok, **fields)


class _Replay:
    """An adapter that returns an outcome already computed (to score it with the protocol's
    :func:`~tango_planner.studies.evaluation.score_query`)."""

    label = "replay"
    reproducible = True

    def __init__(self, outcome: QueryOutcome) -> None:
        self.outcome = outcome

    def prepare(self) -> float:
        return 0.0

    def query(self, start: FloatArray, goal: FloatArray, seed: int) -> QueryOutcome:
        return self.outcome


def make_planners(cmap: CSpaceMap, opts: SceneBenchOptions) -> dict[str, Any]:
    """The planners of ``opts.planners`` on the robot-only map ``cmap``, by key."""
    return {k: SceneTango(cmap, opts.resolution, _TANGO_SHORTCUT[k]) if k in _TANGO_SHORTCUT
            else _SceneOmpl(cmap, opts) for k in opts.planners}


def run_queries(cmap: CSpaceMap, protocol: str, scenario: str,
                items: Sequence[tuple[MbmProblem, Scene, Scene, tuple[CellOp, ...]]],
                opts: SceneBenchOptions, index0: int, bar: Any = None,
                planners: dict[str, Any] | None = None) -> list[SceneRecord]:
    """Every planner on each ``(problem, scene, previous scene, diff counts)``, in order.

    Parameters
    ----------
    cmap : CSpaceMap
        The robot-only map.
    protocol, scenario : str
    items : sequence of tuple
        The problem (its start and goal), the scene it is planned in, the scene before the
        update (restored before each repeated run) and the update as ops from it (empty: the
        scene is set whole).
    opts : SceneBenchOptions
    index0 : int
        Index of the first item in the planners' seed stream.
    bar : tqdm or None
    planners : dict, optional
        From :func:`make_planners` (default: made here).

    Returns
    -------
    list of SceneRecord
    """
    from tango_planner.studies.evaluation import pair_seed

    planners = planners or make_planners(cmap, opts)
    out = []
    for j, (pr, scene, before, ops) in enumerate(items):
        pend = float(np.min(cmap.safe_set.density(np.stack([pr.start, pr.goal]))))
        diff = {k: sum(1 for o in ops if o.op == k) for k in ("add", "move", "remove")} \
            if ops else {}
        common = {"protocol": protocol, "scenario": scenario, "problem": pr.id,
                  "endpoint_p": pend, "diff": diff}
        for k, pl in planners.items():
            out.append(measure_query(pl, k, scene, before, pr.start, pr.goal,
                                pair_seed(opts.seed, index0 + j, _FAMILY[k]),
                                opts.repeats if k in _TANGO_SHORTCUT else 1, opts.resolution,
                                opts.recheck, common, ops))
        if bar is not None:
            bar.update(1)
    return out


def _own_scene_items(problems: Sequence[MbmProblem], scenes: Sequence[Scene],
                     usable: Sequence[bool]) -> list[tuple[MbmProblem, Scene, Scene,
                                                          tuple[CellOp, ...]]]:
    """own-scene: each usable problem in its scene, updated from the previous one's."""
    from tango_planner.scenes import Scene

    items: list[tuple[MbmProblem, Scene, Scene, tuple[CellOp, ...]]] = []
    before = Scene()
    for pr, sc, ok in zip(problems, scenes, usable, strict=True):
        if ok:
            items.append((pr, sc, before, ()))
            before = sc
    return items


def _cell_items(problems: Sequence[MbmProblem], cell: Scene, base: Robot,
                opts: SceneBenchOptions, rng: int
                ) -> tuple[list[tuple[MbmProblem, Scene, Scene, tuple[CellOp, ...]]], int, int]:
    """cell: the clutter updates of the problems usable in the cell, the rejected placements
    and the objects left unplaced."""
    ups = cell_updates(cell, [(p.start, p.goal) for p in problems], base, rng, opts.cell)
    items = []
    before = cell
    for pr, u in zip(problems, ups, strict=True):
        items.append((pr, u.scene, before, u.ops))
        before = u.scene
    return items, sum(u.n_rejected for u in ups), sum(u.n_unplaced for u in ups)


def run_scene_protocols(root: str, opts: SceneBenchOptions, *, cache_dir: str | None = None,
                        on_partial: Callable[[dict[str, Any]], object] | None = None
                        ) -> dict[str, Any]:
    """Run the own-scene and/or cell protocols (module notes).

    Parameters
    ----------
    root : str
        MBM folder.
    opts : SceneBenchOptions
    cache_dir : str, optional
        Folder where the robot's map is saved and reused.
    on_partial : callable, optional
        Called with the result so far after every scenario.

    Returns
    -------
    dict
        JSON-ready: ``setup``, ``usability``, ``maps``, ``cells``, ``records``, ``load``,
        ``wall_time_s``.

    Raises
    ------
    InputError
        Bad MBM folder or scenario names, or a cell without a support surface.
    ConfigError
        Bad build options.
    """
    from tango_planner.bench.mbm_common import (
        build_options,
        cached_map,
        map_facts,
        usability_of,
    )
    from tango_planner.bench.mbm_problems import (
        bench_robot,
        count_reasons,
        find_problems,
        scenario_dirs,
    )
    from tango_planner.scenes import load_scene

    t_start = time.perf_counter()
    load0 = os.getloadavg()
    base = bench_robot(opts.robot, opts.fingers)
    names = list(opts.scenarios) if opts.scenarios else list(scenario_dirs(root))
    problems = {sc: list(find_problems(root, [sc], limit=opts.problems, first=opts.first,
                                       joints=base.joint_names))
                for sc in names}
    bopts = build_options(opts.tau_quantile, opts.build)
    cmap, bt, cached, bc = cached_map(base, bopts, opts.seed, cache_dir, f"{opts.robot}-robot",
                                      opts.progress, [])
    map_key = f"{opts.robot} (no scene)"
    maps = {map_key: map_facts(cmap, bt, cached, bc)}
    planners = make_planners(cmap, opts)
    if "tango" in planners:
        maps[map_key]["scene_index_s"] = planners["tango"].index_time_s
    usab: dict[str, Any] = {}
    cells: dict[str, Any] = {}
    records: list[SceneRecord] = []

    def result() -> dict[str, Any]:
        return {"setup": {"root": os.path.abspath(root), "robot": opts.robot,
                          "fingers_m": opts.fingers if "finger_opening" in builtin_params(base)
                          else None,
                          "tau": cmap.safe_set.tau,
                          "tau_quantile": opts.tau_quantile,
                          "options": {k: (list(v) if isinstance(v, tuple) else v)
                                      for k, v in dataclasses.asdict(opts).items()},
                          "build_options": bopts.to_dict(),
                          "tango_mode": tango_mode()},
                "usability": usab, "maps": maps, "cells": cells,
                "records": [r.to_json() for r in records],
                "load": {"start": list(load0), "end": list(os.getloadavg())},
                "wall_time_s": time.perf_counter() - t_start}

    bar = None
    if opts.progress:
        from tqdm import tqdm

        n = sum(len(v) for v in problems.values()) * len(opts.protocols)
        bar = tqdm(total=n, desc="bench mbm scenes", unit="query", file=sys.stderr)
    try:
        for si, sc in enumerate(names):
            probs = problems[sc]
            scenes = [load_scene(p.scene_file) for p in probs]
            own = [usability_of([p], base, base.with_scene(s), cmap.safe_set)[0]
                   for p, s in zip(probs, scenes, strict=True)]
            usab[sc] = {"own_scene": count_reasons(own),
                        "problems": [u.to_json() for u in own]}
            if "own-scene" in opts.protocols:
                items = _own_scene_items(probs, scenes, [u.usable for u in own])
                if bar is not None:
                    bar.update(len(probs) - len(items))
                records += run_queries(cmap, "own-scene", sc, items, opts, 1000 * si, bar,
                                       planners)
            if "cell" in opts.protocols:
                cell = scenes[0]
                shared = usability_of(probs, base, base.with_scene(cell), cmap.safe_set)
                usab[sc]["cell_scene"] = count_reasons(shared)
                ok = [p for p, u in zip(probs, shared, strict=True) if u.usable]
                if bar is not None:
                    bar.update(len(probs) - len(ok))
                items, rejected, unplaced = _cell_items(ok, cell, base, opts, opts.seed + si)
                cells[sc] = {"scene_file": str(probs[0].scene_file),
                             "n_objects": len(cell), "n_queries": len(items),
                             "n_rejected_placements": rejected, "n_unplaced": unplaced}
                records += run_queries(cmap, "cell", sc, items, opts, 1000 * si + 500, bar,
                                       planners)
            if on_partial is not None:
                on_partial(result())
    finally:
        if bar is not None:
            bar.close()
    return result()


# ------------------------------------------------------------------------------- reporting
def _stat(v: Sequence[float], q: float) -> float:
    a = np.array([x for x in v if x is not None and np.isfinite(x)], dtype=float)
    return float(np.quantile(a, q)) if a.size else float("nan")


def _ms(v: float) -> str:
    return "–" if not np.isfinite(v) else f"{1e3 * v:.3g}"


def _g(v: float) -> str:
    return "–" if not np.isfinite(v) else f"{v:.3g}"


_TITLES = {"own-scene": "own-scene: one map per robot, every problem in its own scene",
           "cell": "cell: one scenario scene as the cell, 1–5 objects added, moved, removed "
                   "per query"}


def _protocol_lines(recs: list[dict[str, Any]], protocol: str) -> list[str]:
    from tango_planner.bench.mbm_common import pdf_comparison

    lines = ["", f"## {_TITLES[protocol]}", "",
             "Times: wall ms (process CPU ms in brackets), medians over the queries of each "
             "query's median run; total = update + plan (p95: over the queries).", "",
             "| scenario | planner | solved | re-checked free | re-checked safe | update ms "
             "| plan ms | total ms median / p95 | total CPU ms median / p95 | path length "
             "[rad] | PDF score | fallback |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    scen = list(dict.fromkeys(r["scenario"] for r in recs))
    for sc in [*scen, "all"]:
        rs = [r for r in recs if sc in ("all", r["scenario"])]
        for pl in dict.fromkeys(r["planner"] for r in rs):
            q = [r for r in rs if r["planner"] == pl]
            ok = [r for r in q if r["success"]]
            tot = [r["update_time_s"] + r["plan_time_s"] for r in q]
            cpu = [r["update_cpu_s"] + r["plan_cpu_s"] for r in q]
            upd = (f"{_ms(_stat([r['update_time_s'] for r in q], 0.5))} "
                   f"({_ms(_stat([r['update_cpu_s'] for r in q], 0.5))})")
            pln = (f"{_ms(_stat([r['plan_time_s'] for r in q], 0.5))} "
                   f"({_ms(_stat([r['plan_cpu_s'] for r in q], 0.5))})")
            fb = sum(1 for r in ok if r.get("fallback"))
            lines.append(
                f"| {sc} | {_LABELS.get(pl, pl)} | {len(ok)}/{len(q)} | "
                f"{sum(1 for r in ok if r['collision_free'])}/{len(ok)} | "
                f"{sum(1 for r in ok if r['safe'])}/{len(ok)} | {upd} | {pln} | "
                f"{_ms(_stat(tot, 0.5))} / {_ms(_stat(tot, 0.95))} | "
                f"{_ms(_stat(cpu, 0.5))} / {_ms(_stat(cpu, 0.95))} | "
                f"{_g(_stat([r['path_length'] for r in ok], 0.5))} | "
                f"{_g(_stat([r['pdf_score'] for r in ok], 0.5))} | "
                f"{fb if pl in _TANGO_SHORTCUT else '–'} |")
    for pl in _TANGO_SHORTCUT:
        failed: dict[str, int] = {}
        for r in recs:
            if r["planner"] == pl and not r["success"]:
                failed[r["status"]] = failed.get(r["status"], 0) + 1
        if failed:
            lines += ["", f"{_LABELS[pl]} failures by status: " + ", ".join(
                f"{k} {n}" for k, n in sorted(failed.items()))]
    present = {r["planner"] for r in recs}
    for pl in _TANGO_SHORTCUT:
        if {pl, "rrtconnect"} <= present:
            c = pdf_comparison(recs, pl, "rrtconnect", protocol)
            share = f"{100 * c['wins'] / c['non_tied']:.0f} %" if c["non_tied"] else "–"
            lines += ["", f"PDF score, {_LABELS[pl]} vs RRTConnect (both solved): "
                      f"{_LABELS[pl]} higher on {c['wins']} of {c['non_tied']} non-tied "
                      f"({share}), {c['ties']} ties"]
    return lines


def to_markdown(res: dict[str, Any], command: str = "", machine: str = "") -> str:
    """Markdown report of :func:`run_scene_protocols`'s result."""
    s = res["setup"]
    from tango_planner.bench.mbm_common import robot_title

    lines = [f"# tango bench mbm, scene protocols: {robot_title(s)}, "
             f"τ = {s['tau']:.4g} (quantile {s['tau_quantile']}), TANGO mode "
             f"{s.get('tango_mode')}", ""]
    if command:
        lines += [f"`{command}`", ""]
    lines += ["## Usable problems", "", "Own scene: each problem in its own scene; cell: in "
              "its scenario's cell (the first problem's scene, before clutter).", "",
              "| scenario | problems | usable (own) | outside limits | self-coll. | world coll. "
              "| p < τ | usable (cell) |", "|---|---|---|---|---|---|---|---|"]
    for sc, u in res["usability"].items():
        o = u["own_scene"]
        n = sum(o[k] for k in ("usable", "outside_limits", "self_collision",
                               "world_collision", "low_density"))
        cs = u.get("cell_scene")
        lines.append(f"| {sc} | {n} | {o['usable']} | {o['outside_limits']} | "
                     f"{o['self_collision']} | {o['world_collision']} | {o['low_density']} | "
                     f"{cs['usable'] if cs else '–'} |")
    for protocol in SCENE_PROTOCOLS:
        pr = [r for r in res["records"] if r["protocol"] == protocol]
        if pr:
            lines += _protocol_lines(pr, protocol)
    if res.get("cells"):
        lines += ["", "Cells: " + "; ".join(
            f"{sc}: {c['n_objects']} objects, {c['n_queries']} queries, "
            f"{c['n_rejected_placements']} placements rejected, {c.get('n_unplaced', 0)} "
            f"objects unplaced" for sc, c in
            res["cells"].items())]
    lines += ["", "## Map", "", "| map | regions | edges | coverage | τ | build wall [s] | "
              "build CPU [s] | cached |", "|---|---|---|---|---|---|---|---|"]
    for k, m in res["maps"].items():
        lines.append(f"| {k} | {m['n_regions']} | {m['n_edges']} | "
                     f"{100 * m['coverage']:.1f} % | {m['tau']:.4g} | "
                     f"{_g(m['build_time_s'] if m['build_time_s'] is not None else np.nan)} | "
                     f"{_g(m['build_cpu_s'] if m.get('build_cpu_s') is not None else np.nan)}"
                     f" | {m['cached']} |")
    ld = res.get("load", {})
    lines += ["", f"wall time {res['wall_time_s']:.0f} s; load average (1, 5, 15 min) "
              f"{' '.join(f'{x:.2f}' for x in ld.get('start', []))} at the start, "
              f"{' '.join(f'{x:.2f}' for x in ld.get('end', []))} at the end"]
    if machine:
        lines.append(machine)
    return "\n".join(lines)


# --------------------------------------------------------------------------------------- CLI
def run(args: Any) -> int:
    """``tango bench mbm --protocol own-scene|cell``: run, print the report (or JSON), write
    ``results.json`` / ``results.md`` into ``--out`` (default ``bench-out/mbm-scenes``).

    Raises
    ------
    ConfigError
        Scene protocols mixed with multi/single, or planners they do not take.
    """
    from tango_planner.bench.mbm_common import parse_build_options, run_and_report

    other = [p for p in args.protocols if p not in SCENE_PROTOCOLS]
    if other:
        raise ConfigError(f"own-scene/cell run apart from {other}: give them in separate runs")
    opts = SceneBenchOptions(
        protocols=tuple(dict.fromkeys(args.protocols)),
        scenarios=tuple(args.scenarios) if args.scenarios else None, first=args.first,
        problems=args.problems, planners=tuple(args.planners or SCENE_PLANNERS),
        time_limit=args.time_limit, simplify=not args.no_simplify, resolution=args.resolution,
        recheck=args.recheck, tau_quantile=args.tau_quantile, fingers=args.fingers,
        build=parse_build_options(args.build_option, args.max_regions), seed=args.seed,
        repeats=args.repeats, progress=not args.quiet, robot=args.robot)
    out = "mbm-scenes" if args.robot == "panda7" else f"mbm-scenes-{args.robot}"
    return run_and_report(args, out,
                          lambda d, **kw: run_scene_protocols(d, opts, **kw), to_markdown)
