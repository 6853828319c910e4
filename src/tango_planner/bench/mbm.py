"""``tango bench mbm DIR --robot panda7|ur5|fetch``: TANGO and OMPL on MotionBenchMaker problems.

Problems: the MBM problems in DIR (:mod:`tango_planner.bench.mbm_problems`: per scenario
``sceneNNNN.yaml`` + ``requestNNNN.yaml``; start and goal of the robot's joints by name:
``panda_joint1..7``, or the UR5's ``shoulder_pan_joint`` … ``wrist_3_joint``).

Robot ``ur5``: the built-in UR5 with its Robotiq 2F-85 (fixed in its URDF; ``--fingers`` does
not apply), same protocols, same validity, same re-check.

Robot: ``panda7`` (all seven arm joints) with each finger locked at ``--finger-opening`` m (default
0.04, the URDF's upper limit; MBM's start states say 0.065, beyond it). With the fingers closed
every MBM goal collides with the object it grasps, so the benchmark opens them.

Safe set (the validity of every planner and of every check): joint limits, no self-collision,
no collision with the scene (exact, coal on the URDF's meshes), and ``p ≥ τ``. **How τ is
chosen**: as a quantile of p over uniform joint samples (the project's definition), by
default ``--tau-quantile 0.05``, not the build default 0.2: at 0.2 (τ = 0.389 for panda7) the
safe set excludes 76 of the 140 MBM endpoints pairs (grasp poses near the wrist singularity:
box 18 of 20, table_pick 17, table_under_pick 18), which are therefore counted apart
(``low_density``), not as failures; at 0.05 (τ ≈ 0.150) it excludes 6. The usability table
reports the counts at both.

Protocols
---------
* **multi-query** (TANGO's purpose): per scenario, one scene (the scene of its first problem
  read), one map built in it, and as queries the starts/goals of the scenario's problems that
  are valid *in that scene* (objects move between problems, so some endpoints collide there).
* **single-query**: for the first ``--single`` problems of each scenario, a map built in the
  problem's own scene, then its one query; build time and query time are reported apart.
* **own-scene** and **cell** (``--protocol own-scene cell``, run apart from the two above):
  one map of the robot built without a scene, the scene given per query (each problem's own,
  or a cell with clutter diffs per query), against RRTConnect in the same scenes; see
  :mod:`tango_planner.bench.scene_protocols`.

Planners: TANGO (the map; attach, GCS shortest path, verification at ``--resolution``), OMPL
RRTConnect and RRT (stop at the first solution, at most ``--time-limit`` s), and the
asymptotically optimal RRT* / BIT* (path length, refining for ``--ao-time`` s), all on the same
safe set with motions checked at the same ``--resolution`` (∞-norm).

Every returned path is then treated alike (:func:`tango_planner.studies.evaluation.evaluate_path`):
time-parameterized rest to rest along the polyline (TOPPRA per segment, Panda limits),
PDF score = min true p over the trajectory samples, path length in joint space, and **re-checked
at** ``--recheck`` **rad** (≤ 0.005, ∞-norm) against the scene: collision-free (limits + self +
world) and safe (also ``p ≥ τ``). Planning time: TANGO's ``plan_time_s`` (the map build is
offline, reported apart); OMPL's query time. "Warm" TANGO times exclude each map's first query.

Outputs: ``results.json`` and ``results.md`` in ``--out`` (default ``bench-out/mbm-panda7``);
maps in ``--out``/maps, reused on a rerun with the same scene, options and seed.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.bench.mbm_common import (
    build_options,
    cached_map,
    check_run_options,
    map_facts,
    parse_build_options,
    pdf_comparison,
    robot_title,
    usability_of,
)
from tango_planner.bench.mbm_problems import bench_robot
from tango_planner.bench.scene_checks import recheck_path
from tango_planner.bench.scene_protocols import SCENE_PLANNERS, SCENE_PROTOCOLS
from tango_planner.errors import ConfigError
from tango_planner.robots.registry import builtin_params

if TYPE_CHECKING:
    from tango_planner.bench.mbm_problems import MbmProblem
    from tango_planner.mapping.build import PrebuiltTT
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.mapping.options import BuildOptions

__all__ = ["DESCRIPTION", "PLANNERS", "BenchMbmOptions", "QueryRecord", "add_arguments",
           "cached_map", "parse_build_options", "recheck_path", "run", "run_mbm"]

DESCRIPTION = ("MotionBenchMaker problems: TANGO (multi- and single-query) vs OMPL RRTConnect, "
               "RRT, RRT*/BIT* in the problems' scenes")

FloatArray = NDArray[np.float64]
#: Planner keys in run order.
PLANNERS = ("tango", "rrtconnect", "rrt", "rrtstar", "bitstar")
LABELS = {"tango": "TANGO", "rrtconnect": "RRTConnect", "rrt": "RRT", "rrtstar": "RRT*",
          "bitstar": "BIT*"}
_FAMILY = {k: i for i, k in enumerate(PLANNERS)}


@dataclass(frozen=True)
class BenchMbmOptions:
    """Options of :func:`run_mbm`.

    Attributes
    ----------
    scenarios : tuple of str or None
        Scenario names (None: all in the folder).
    problems : int
        Problems per scenario read for the multi-query protocol (≥ 1), lowest numbers first.
    single : int
        Problems per scenario for the single-query protocol (≥ 0; 0 skips it).
    protocols : tuple of str
        ``"multi"`` and/or ``"single"``.
    planners : tuple of str
        Keys from :data:`PLANNERS`.
    time_limit : float
        RRT / RRTConnect seconds per query (> 0).
    ao_time : float
        RRT* / BIT* seconds per query (> 0).
    resolution : float
        Motion-checking spacing of every planner, rad (∞-norm), > 0.
    recheck : float
        Re-check spacing, rad, in (0, 0.005].
    tau_quantile : float
        τ as this quantile of p over uniform samples, in (0, 1).
    fingers : float
        Finger opening in m, in [0, 0.04] (panda7 only).
    robot : str
        ``"panda7"`` or ``"ur5"``.
    build : dict
        Extra :class:`~tango_planner.mapping.options.BuildOptions` fields for every map.
    seed : int
        Build seed of the maps and root of the planners' per-query seeds (≥ 0).
    progress : bool
        Progress bars on stderr.
    """

    scenarios: tuple[str, ...] | None = None
    problems: int = 5
    single: int = 1
    protocols: tuple[str, ...] = ("multi", "single")
    planners: tuple[str, ...] = ("tango", "rrtconnect", "rrt", "bitstar")
    time_limit: float = 5.0
    ao_time: float = 1.0
    resolution: float = 0.01
    recheck: float = 0.005
    tau_quantile: float = 0.05
    fingers: float = 0.04
    build: dict[str, Any] = field(default_factory=dict)
    seed: int = 0
    progress: bool = False
    robot: str = "panda7"

    def __post_init__(self) -> None:
        from tango_planner.bench.mbm_problems import BENCH_ROBOTS

        if self.robot not in BENCH_ROBOTS:
            raise ConfigError(f"robot must be one of {list(BENCH_ROBOTS)}, got {self.robot!r}")
        bad = [p for p in self.planners if p not in PLANNERS]
        if bad or not self.planners or len(set(self.planners)) != len(self.planners):
            raise ConfigError(f"planners must be distinct names from {list(PLANNERS)}, got "
                              f"{list(self.planners)}")
        if not self.protocols or any(p not in ("multi", "single") for p in self.protocols):
            raise ConfigError(f"protocols must be 'multi' and/or 'single', got "
                              f"{list(self.protocols)}")
        if self.problems < 1 or self.single < 0 or self.seed < 0:
            raise ConfigError("problems must be >= 1, single and seed >= 0")
        check_run_options(self, ("time_limit", "ao_time", "resolution"))


@dataclass(frozen=True)
class QueryRecord:
    """One planner on one problem.

    Attributes
    ----------
    protocol, scenario, problem, planner : str
    success : bool
        A path was returned and time-parameterized.
    status : str
    plan_time_s : float
    path_length, duration_s, pdf_score : float
        NaN without a path.
    n_waypoints : int
    collision_free : bool or None
        Re-check at ``recheck`` rad: no limit violation, no self or world collision.
    safe : bool or None
        Re-check: also ``p ≥ τ`` everywhere.
    endpoint_p : float
        ``min(p(start), p(goal))``: the bound every PDF score is under.
    build_time_s : float or None
        Single-query: the map build of this problem (TANGO only).
    warm : bool
        TANGO: not the first query on its map.
    """

    protocol: str
    scenario: str
    problem: str
    planner: str
    success: bool
    status: str
    plan_time_s: float
    path_length: float
    duration_s: float
    pdf_score: float
    n_waypoints: int
    collision_free: bool | None
    safe: bool | None
    endpoint_p: float
    build_time_s: float | None = None
    warm: bool = True

    def to_json(self) -> dict[str, Any]:
        """JSON object of the record."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def _build_options(opts: BenchMbmOptions) -> BuildOptions:
    return build_options(opts.tau_quantile, opts.build)


def _adapters(cmap: CSpaceMap, opts: BenchMbmOptions) -> dict[str, Any]:
    from tango_planner.baselines import OmplOptions
    from tango_planner.planning.plan import PlanOptions
    from tango_planner.studies.planners import OmplAdapter, TangoAdapter

    out: dict[str, Any] = {}
    for k in opts.planners:
        if k == "tango":
            out[k] = TangoAdapter(cmap, LABELS[k], PlanOptions(max_step=opts.resolution))
        else:
            limit = opts.ao_time if k in ("rrtstar", "bitstar") else opts.time_limit
            out[k] = OmplAdapter(cmap.safe_set, OmplOptions(
                planner=k, time_limit=limit, resolution=opts.resolution))  # type: ignore[arg-type]
    return out


def _run_queries(protocol: str, scenario: str, problems: list[MbmProblem], cmap: CSpaceMap,
                 opts: BenchMbmOptions, index0: int, bar: Any,
                 build_time: float | None = None) -> list[QueryRecord]:
    from tango_planner.studies.evaluation import pair_seed, score_query

    robot = cmap.robot
    safe_set = cmap.safe_set
    adapters = _adapters(cmap, opts)
    recs: list[QueryRecord] = []
    nan = float("nan")
    for j, pr in enumerate(problems):
        pend = float(np.min(safe_set.density(np.stack([pr.start, pr.goal]))))
        for k, a in adapters.items():
            sq = score_query(a, safe_set, pr.start, pr.goal,
                             pair_seed(opts.seed, index0 + j, _FAMILY[k]), 0.01)
            out, ev = sq.outcome, sq.evaluation
            common: dict[str, Any] = {"protocol": protocol, "scenario": scenario, "problem": pr.id,
                      "planner": k, "endpoint_p": pend, "warm": j > 0 or k != "tango",
                      "build_time_s": build_time if k == "tango" else None}
            if ev is None:
                recs.append(QueryRecord(success=False, status=sq.status,
                                        plan_time_s=out.plan_time_s, path_length=nan,
                                        duration_s=nan, pdf_score=nan, n_waypoints=0,
                                        collision_free=None, safe=None, **common))
                continue
            free, safe = recheck_path(out.waypoints, robot, safe_set, opts.recheck)
            recs.append(QueryRecord(success=True, status=out.status,
                                    plan_time_s=out.plan_time_s, path_length=ev.path_length,
                                    duration_s=ev.duration_s, pdf_score=ev.pdf_score,
                                    n_waypoints=ev.n_waypoints, collision_free=free, safe=safe,
                                    **common))
        if bar is not None:
            bar.update(1)
    return recs


def run_mbm(root: str, opts: BenchMbmOptions, *, cache_dir: str | None = None,
            on_partial: Callable[[dict[str, Any]], object] | None = None) -> dict[str, Any]:
    """Run the benchmark (see the module notes).

    Parameters
    ----------
    root : str
        MBM folder.
    opts : BenchMbmOptions
    cache_dir : str, optional
        Folder where maps are saved and reused (None: neither).
    on_partial : callable, optional
        Called with the result so far after every map's queries (e.g. to write it, so that an
        interrupted run keeps what it measured).

    Returns
    -------
    dict
        JSON-ready: ``setup``, ``usability`` (per scenario: counts, per-problem flags),
        ``maps``, ``records`` (list of :class:`QueryRecord` objects as JSON).

    Raises
    ------
    InputError
        Bad MBM folder or scenario names.
    ConfigError
        Bad build options.
    """
    from tango_planner.bench.mbm_problems import count_reasons, find_problems, scenario_dirs
    from tango_planner.metrics.density import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set
    from tango_planner.scenes import load_scene

    t_start = time.perf_counter()
    names = list(opts.scenarios) if opts.scenarios else list(scenario_dirs(root))
    n_read = max(opts.problems if "multi" in opts.protocols else 0,
                 opts.single if "single" in opts.protocols else 0)
    base = bench_robot(opts.robot, opts.fingers)
    problems = {sc: list(find_problems(root, [sc], limit=max(1, n_read),
                                       joints=base.joint_names)) for sc in names}
    bopts = _build_options(opts)
    gamma = bopts.resolved(base).gamma
    density = make_density(base, DensityOptions(metric=bopts.metric, gamma=float(gamma or 0.1),
                                                sigma=bopts.sigma))
    tau_default = make_safe_set(density, quantile=0.2).tau
    safe_base = make_safe_set(density, quantile=opts.tau_quantile)
    usab: dict[str, Any] = {}
    maps: dict[str, Any] = {}
    records: list[QueryRecord] = []
    tt_slot: list[PrebuiltTT] = []  # the TT-cross shared by the maps of every scene

    def result() -> dict[str, Any]:
        return {"setup": {"root": os.path.abspath(root), "robot": opts.robot,
                          "fingers_m": opts.fingers if "finger_opening" in builtin_params(base)
                          else None,
                          "tau": safe_base.tau,
                          "tau_quantile": opts.tau_quantile, "tau_at_quantile_0.2": tau_default,
                          "options": {k: (list(v) if isinstance(v, tuple) else v)
                                      for k, v in opts.__dict__.items()},
                          "build_options": bopts.to_dict()},
                "usability": usab, "maps": maps, "records": [r.to_json() for r in records],
                "wall_time_s": time.perf_counter() - t_start}

    n_multi = sum(len(v[:opts.problems]) for v in problems.values()) \
        if "multi" in opts.protocols else 0
    n_single = sum(len(v[:opts.single]) for v in problems.values()) \
        if "single" in opts.protocols else 0
    bar = None
    if opts.progress:
        from tqdm import tqdm

        bar = tqdm(total=n_multi + n_single, desc="bench mbm", unit="problem", file=sys.stderr)
    try:
        for si, sc in enumerate(names):
            probs = problems[sc]
            # usability in each problem's own scene (the dataset's protocol)
            own = []
            for pr in probs:
                r = base.with_scene(load_scene(pr.scene_file))
                own.extend(usability_of([pr], base, r, safe_base))
            own_default = [u for u in own if u.reason is None
                           and u.start.p >= tau_default and u.goal.p >= tau_default]
            usab[sc] = {"own_scene": count_reasons(own),
                        "own_scene_usable_at_tau_0.2": len(own_default),
                        "problems": [u.to_json() for u in own]}
            if "multi" in opts.protocols:
                mp = probs[:opts.problems]
                scene = load_scene(mp[0].scene_file)
                robot = base.with_scene(scene)
                cmap, bt, cached, bc = cached_map(robot, bopts, opts.seed, cache_dir,
                                                f"{sc}-{mp[0].number:04d}", opts.progress,
                                                tt_slot)
                shared = usability_of(mp, base, robot, cmap.safe_set)
                usab[sc]["shared_scene"] = count_reasons(shared)
                usab[sc]["shared_scene_file"] = str(mp[0].scene_file)
                maps[f"multi/{sc}"] = map_facts(cmap, bt, cached, bc)
                ok = [pr for pr, u in zip(mp, shared, strict=True) if u.usable]
                if bar is not None:
                    bar.update(len(mp) - len(ok))
                records += _run_queries("multi", sc, ok, cmap, opts, 1000 * si, bar)
                if on_partial is not None:
                    on_partial(result())
            if "single" in opts.protocols:
                for j, pr in enumerate(probs[:opts.single]):
                    u = next(x for x in own if x.problem == pr.id)
                    if not u.usable:
                        if bar is not None:
                            bar.update(1)
                        continue
                    robot = base.with_scene(load_scene(pr.scene_file))
                    cmap, bt, cached, bc = cached_map(robot, bopts, opts.seed, cache_dir,
                                                    f"{sc}-{pr.number:04d}", opts.progress,
                                                    tt_slot)
                    maps[f"single/{pr.id}"] = map_facts(cmap, bt, cached, bc)
                    records += _run_queries("single", sc, [pr], cmap, opts,
                                            1000 * si + 500 + j, bar, build_time=bt)
                    if on_partial is not None:
                        on_partial(result())
    finally:
        if bar is not None:
            bar.close()
    return result()


# ------------------------------------------------------------------------------- reporting
def _med(v: list[float]) -> float:
    a = np.array([x for x in v if x is not None and np.isfinite(x)], dtype=float)
    return float(np.median(a)) if a.size else float("nan")


def _f(v: float | None, nd: int = 3) -> str:
    if v is None or not np.isfinite(v):
        return "–"
    return f"{v:.{nd}g}"


def to_markdown(res: dict[str, Any], command: str = "", machine: str = "") -> str:
    """Markdown report of :func:`run_mbm`'s result."""
    s = res["setup"]
    lines = [f"# tango bench mbm: {robot_title(s)}, τ = {s['tau']:.4g} "
             f"(quantile {s['tau_quantile']} of p; the build default 0.2 gives "
             f"{s['tau_at_quantile_0.2']:.4g})", ""]
    if command:
        lines += [f"`{command}`", ""]
    lines += ["## Usable problems", "",
              "Own scene: each problem in its own scene. Shared: the multi-query scene "
              "(the scenario's first problem's). Reasons are counted by the first failing test "
              "(limits, self-collision, world collision, p < τ).", "",
              "| scenario | problems | usable (own) | outside limits | self-coll. | "
              "world coll. | p < τ | usable at τ(0.2) | usable (shared scene) | "
              "world coll. (shared) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for sc, u in res["usability"].items():
        o = u["own_scene"]
        n = sum(o[k] for k in ("usable", "outside_limits", "self_collision",
                               "world_collision", "low_density"))
        sh = u.get("shared_scene")
        lines.append(f"| {sc} | {n} | {o['usable']} | {o['outside_limits']} | "
                     f"{o['self_collision']} | {o['world_collision']} | {o['low_density']} | "
                     f"{u['own_scene_usable_at_tau_0.2']} | "
                     f"{sh['usable'] if sh else '–'} | {sh['world_collision'] if sh else '–'} |")
    recs = res["records"]
    for protocol in ("multi", "single"):
        pr = [r for r in recs if r["protocol"] == protocol]
        if not pr:
            continue
        title = "Multi-query (one map per scenario)" if protocol == "multi" else \
            "Single-query (one map per problem)"
        lines += ["", f"## {title}", "",
                  "| scenario | planner | solved | re-checked collision-free | re-checked "
                  "safe | planning time [s] median (warm) | path length [rad] | duration [s] "
                  "| PDF score | build [s] |", "|---|---|---|---|---|---|---|---|---|---|"]
        scen = list(dict.fromkeys(r["scenario"] for r in pr))
        for sc in [*scen, "all"]:
            rs = [r for r in pr if sc in ("all", r["scenario"])]
            for pl in dict.fromkeys(r["planner"] for r in rs):
                q = [r for r in rs if r["planner"] == pl]
                ok = [r for r in q if r["success"]]
                warm = [r["plan_time_s"] for r in q if r["warm"]]
                bt = [r["build_time_s"] for r in q if r["build_time_s"] is not None]
                t_all = _f(_med([r["plan_time_s"] for r in q]))
                t_warm = f" ({_f(_med(warm))})" if pl == "tango" else ""
                lines.append(
                    f"| {sc} | {LABELS[pl]} | {len(ok)}/{len(q)} | "
                    f"{sum(1 for r in ok if r['collision_free'])}/{len(ok)} | "
                    f"{sum(1 for r in ok if r['safe'])}/{len(ok)} | {t_all}{t_warm} | "
                    f"{_f(_med([r['path_length'] for r in ok]))} | "
                    f"{_f(_med([r['duration_s'] for r in ok]))} | "
                    f"{_f(_med([r['pdf_score'] for r in ok]))} | "
                    f"{_f(_med(bt)) if bt else '–'} |")
        planners = list(dict.fromkeys(r["planner"] for r in pr))
        if "tango" in planners:
            lines += ["", "PDF score, TANGO vs each baseline (both solved; ties apart):", ""]
            for b in planners:
                if b == "tango":
                    continue
                c = pdf_comparison(pr, "tango", b, protocol)
                share = f"{100 * c['wins'] / c['non_tied']:.0f} %" if c["non_tied"] else "–"
                lines.append(f"- vs {LABELS[b]}: TANGO higher on {c['wins']} of "
                             f"{c['non_tied']} non-tied ({share}), {c['ties']} ties")
    lines += ["", "## Maps", "", "| map | regions | edges | coverage | safe fraction | τ | "
              "build [s] | build CPU [s] | failed seeds | stopped on | cached |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for k, m in res["maps"].items():
        why = m.get("failed_seed_reasons") or {}
        failed = (f"{m['failed_seeds']} ({', '.join(f'{n} {r}' for r, n in why.items())})"
                  if m.get("failed_seeds") else str(m.get("failed_seeds", "–")))
        lines.append(f"| {k} | {m['n_regions']} | {m['n_edges']} | "
                     f"{100 * m['coverage']:.1f} % | {100 * m['safe_fraction']:.1f} % | "
                     f"{m['tau']:.4g} | {_f(m['build_time_s'])} | "
                     f"{_f(m.get('build_cpu_s'))} | {failed} | "
                     f"{m.get('region_stop_reason') or '–'} | {m['cached']} |")
    lines += ["", f"wall time {res['wall_time_s']:.0f} s"]
    if machine:
        lines.append(machine)
    return "\n".join(lines)


# --------------------------------------------------------------------------------------- CLI
def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Command-line arguments of ``tango bench mbm``."""
    parser.description = (
        "MotionBenchMaker problems of the Panda or the UR5 (DIR/<scenario>/sceneNNNN.yaml + "
        "requestNNNN.yaml). "
        "multi-query: per scenario one scene (its first problem's), one TANGO map, the "
        "scenario's valid starts/goals as queries; single-query: a map per problem's own "
        "scene, build and query time apart. Baselines (OMPL) plan on the same safe set (limits, "
        "self and world collision, p >= tau) at the same --resolution; every returned path is "
        "re-checked at --recheck rad. Problems left out are counted by reason (outside the "
        "URDF limits, self/world collision, p < tau). Maps are cached in OUT/maps.")
    parser.add_argument("dir", help="MotionBenchMaker folder (e.g. data/mbm)")
    parser.add_argument("--robot", choices=("panda7", "ur5", "fetch"), default="panda7",
                        help="robot the problems are for: panda7 (default; fingers at "
                             "--finger-opening), ur5 (its gripper fixed in its URDF) or fetch "
                             "(torso + arm, robots/data/fetch/fetch.yaml; data/mbm/fetch)")
    parser.add_argument("--scenarios", nargs="+", default=None,
                        help="scenario names (default: all in DIR)")
    parser.add_argument("--problems", type=int, default=5,
                        help="problems per scenario for the multi-query protocol (default 5)")
    parser.add_argument("--single", type=int, default=1,
                        help="problems per scenario for the single-query protocol (default 1)")
    parser.add_argument("--protocols", "--protocol", nargs="+",
                        choices=("multi", "single", *SCENE_PROTOCOLS), default=["multi", "single"],
                        help="protocols to run (default multi single); own-scene and cell "
                             "(one robot-only map, the scene per query: bench/scene_protocols) "
                             "run apart from multi/single")
    parser.add_argument("--planners", nargs="+", default=None,
                        choices=list(dict.fromkeys((*PLANNERS, *SCENE_PLANNERS))),
                        help="planners (default tango rrtconnect rrt bitstar; own-scene/cell: "
                             "tango rrtconnect tango-short, the only ones they take; "
                             "tango-short: TANGO with --shortcut 0, the length end)")
    parser.add_argument("--first", type=int, default=1,
                        help="own-scene/cell: lowest problem number read (default 1; 11 for "
                             "the held-out 0011-0020)")
    parser.add_argument("--repeats", type=int, default=3,
                        help="own-scene/cell: TANGO runs per query, median times (default 3)")
    parser.add_argument("--no-simplify", action="store_true",
                        help="own-scene/cell: RRTConnect without simplifyMax")
    parser.add_argument("--time-limit", type=float, default=5.0,
                        help="RRT/RRTConnect seconds per query (default 5)")
    parser.add_argument("--ao-time", type=float, default=1.0,
                        help="RRT*/BIT* seconds per query (default 1)")
    parser.add_argument("--resolution", type=float, default=0.01,
                        help="motion-checking spacing of every planner, rad (default 0.01)")
    parser.add_argument("--recheck", type=float, default=0.005,
                        help="re-check spacing of every returned path, rad, <= 0.005")
    parser.add_argument("--tau-quantile", type=float, default=0.05,
                        help="τ as this quantile of p over uniform samples (default 0.05; see "
                             "the module notes for why not 0.2)")
    parser.add_argument("--finger-opening", "--fingers", dest="fingers", type=float,
                        default=0.04, metavar="M",
                        help="panda7: finger opening in m (default 0.04)")
    parser.add_argument("--max-regions", type=int, default=None,
                        help="map build: regions grown at most (default: the robot's)")
    parser.add_argument("--build-option", action="append", default=[], metavar="NAME=VALUE",
                        help="any other build option (tango build --help), repeatable; VALUE is "
                             "JSON or a string")
    parser.add_argument("--seed", type=int, default=0, help="build and planner seed")
    parser.add_argument("--out", default=None,
                        help="output folder (default bench-out/mbm-ROBOT)")
    parser.add_argument("--no-cache", action="store_true",
                        help="do not reuse or save maps in OUT/maps")
    parser.add_argument("--json", action="store_true", help="print results.json to stdout")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


def run(args: argparse.Namespace) -> int:
    """Run the benchmark; print the Markdown report (or JSON) and write results.json/.md."""
    from tango_planner.bench.mbm_common import run_and_report

    if set(args.protocols) & set(SCENE_PROTOCOLS):
        from tango_planner.bench.scene_protocols import run as run_scenes

        return run_scenes(args)
    opts = BenchMbmOptions(
        scenarios=tuple(args.scenarios) if args.scenarios else None, problems=args.problems,
        single=args.single, protocols=tuple(args.protocols),
        planners=tuple(args.planners or ("tango", "rrtconnect", "rrt", "bitstar")),
        time_limit=args.time_limit, ao_time=args.ao_time, resolution=args.resolution,
        recheck=args.recheck, tau_quantile=args.tau_quantile, fingers=args.fingers,
        build=parse_build_options(args.build_option, args.max_regions), seed=args.seed,
        progress=not args.quiet, robot=args.robot)
    return run_and_report(args, f"mbm-{args.robot}", lambda d, **kw: run_mbm(d, opts, **kw),
                          to_markdown)
