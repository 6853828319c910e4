"""``tango bench study``: what the tensor train buys — the paper's claims tested where they could.

Two questions (issue 16), each a subcommand writing JSON; ``report`` merges the JSON files into
Markdown and figures.

``q1`` — **TT-guided vs uniform draws at equal metric-evaluation budgets.**
For every γ, draw budget and build seed, a TT map is built (``build_map`` with
``n_good = n_bad = draws``) and its uniform ablation (:func:`tango_planner.bench.plan.
build_ablation_map`: the same options and seed, ``sampler="uniform"``, which spends the TT-cross's
metric evaluations on extra uniform draws, so both arms evaluate the metric equally often; the
count is recorded per map as ``n_metric_evals``). Both maps answer the same ``n_pairs`` random
safe pairs (drawn from the seed's safe set, :func:`tango_planner.studies.pairs.random_pairs`); each
path is scored by :func:`tango_planner.studies.evaluation.evaluate_path` (the pair protocol). Per
map: coverage, regions, query success (a path whose trajectory is entirely safe) and the median
PDF score. Per seed the TT − uniform differences are formed (PDF: mean over the pairs both arms
solved of the per-pair difference), and the **95 % t-interval over seeds** of each arm's mean and
of the paired difference is reported (``mean ± t₀.₉₇₅,ₙ₋₁ · s/√n``).

``q2`` — **against planners that also know the density.** On one map, OMPL's RRT*/BIT*/AORRTC
with a density objective (:mod:`tango_planner.baselines.ompl_objectives`: ``−ln p`` integrated,
or ``−min p``) at several time budgets, next to TANGO on the same pairs; identical validity (the
map's safe set), checking resolution (0.01 rad) and scoring (``evaluate_path``). Per
planner/objective/budget: success, median PDF score with a **95 % percentile-bootstrap interval
over pairs** (2000 resamples), the paired PDF difference TANGO − planner over pairs both solved
(bootstrap interval of its median), the objective's cost of both paths, and the query time; TANGO's
build time is amortised over N queries.

Run: ``tango bench study q1 --robot planar3 --out DIR``, ``tango bench study q2 MAP --out DIR``,
``tango bench study report DIR/*.json --out DIR``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.io.atomic import save_figure, write_text
from tango_planner.mapping.options import BuildOptions

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.metrics.safety import SafeSet
    from tango_planner.studies.evaluation import ScoredQuery

__all__ = ["DESCRIPTION", "Q1_METRICS", "add_arguments", "bootstrap_ci", "equal_budget",
           "parse_budgets", "q1_summary", "render_markdown", "run", "run_q1", "run_q2",
           "t_interval"]

DESCRIPTION = ("issue 16 study: TT vs uniform draws at equal metric budgets (q1); OMPL "
               "RRT*/BIT*/AORRTC with a density objective vs TANGO (q2); report")

FloatArray = NDArray[np.float64]

#: Per-map metrics of q1 (key, label).
Q1_METRICS = (("coverage", "coverage"), ("n_regions", "regions"),
              ("success_rate", "query success"), ("pdf_median", "median PDF score"))
#: Amortisation horizons (queries per map).
AMORTISE_N = (1, 10, 100, 1000)


# ------------------------------------------------------------------------------ statistics
def t_interval(values: Sequence[float] | FloatArray, level: float = 0.95
               ) -> tuple[float, float, float]:
    """Mean and two-sided Student-t confidence interval of the mean.

    Parameters
    ----------
    values : sequence of float, length n
        Non-finite values are dropped.
    level : float
        Confidence level in (0, 1).

    Returns
    -------
    (mean, low, high) : tuple of float
        NaN interval when fewer than 2 finite values (NaN mean when none).

    Raises
    ------
    ConfigError
        ``level`` outside (0, 1).
    """
    from scipy import stats

    if not 0.0 < level < 1.0:
        raise ConfigError(f"level must be in (0, 1), got {level}")
    v = np.asarray(values, dtype=np.float64)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (math.nan, math.nan, math.nan)
    m = float(np.mean(v))
    if v.size < 2:
        return (m, math.nan, math.nan)
    h = float(stats.t.ppf(0.5 + level / 2, v.size - 1) * np.std(v, ddof=1) / math.sqrt(v.size))
    return (m, m - h, m + h)


def bootstrap_ci(values: Sequence[float] | FloatArray, stat: str = "median",
                 n_boot: int = 2000, level: float = 0.95, rng: int = 0
                 ) -> tuple[float, float, float]:
    """Statistic and percentile-bootstrap confidence interval.

    Parameters
    ----------
    values : sequence of float, length n
        Non-finite values are dropped.
    stat : {"median", "mean"}
    n_boot : int
        Resamples (≥ 100).
    level : float
        Confidence level in (0, 1).
    rng : int
        Seed of the resampling.

    Returns
    -------
    (estimate, low, high) : tuple of float
        NaN when no finite values.

    Raises
    ------
    ConfigError
        Unknown ``stat``, ``n_boot < 100`` or ``level`` outside (0, 1).
    """
    if stat not in ("median", "mean") or n_boot < 100 or not 0.0 < level < 1.0:
        raise ConfigError(f"need stat in (median, mean), n_boot >= 100, 0 < level < 1; got "
                          f"{stat!r}, {n_boot}, {level}")
    fn = np.median if stat == "median" else np.mean
    v = np.asarray(values, dtype=np.float64)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (math.nan, math.nan, math.nan)
    idx = np.random.default_rng(rng).integers(0, v.size, size=(n_boot, v.size))
    boots = fn(v[idx], axis=1)
    a = (1.0 - level) / 2
    return (float(fn(v)), float(np.quantile(boots, a)), float(np.quantile(boots, 1 - a)))


def equal_budget(tt_facts: dict[str, Any], uniform_facts: dict[str, Any]) -> bool:
    """Whether the uniform arm evaluated the metric exactly as often as the TT arm.

    Parameters
    ----------
    tt_facts, uniform_facts : dict
        :func:`tango_planner.bench.plan.map_facts` of the two maps (``n_metric_evals``).
    """
    return int(tt_facts["n_metric_evals"]) == int(uniform_facts["n_metric_evals"])


# ------------------------------------------------------------------------------ helpers
def _git() -> dict[str, Any] | None:
    from tango_planner.bench.plan import _git_revision

    return _git_revision()


def _header(command: str) -> dict[str, Any]:
    from tango_planner.studies.machine import machine_info, machine_line

    return {"command": command, "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
            "machine": {**machine_info(), "line": machine_line()}, "git": _git()}


def _score(adapter: Any, safe_set: SafeSet, s: FloatArray, g: FloatArray, seed: int
           ) -> dict[str, Any]:
    """One query scored by the pair protocol (:func:`~tango_planner.studies.evaluation.
    score_query`); success means an entirely safe trajectory."""
    from tango_planner.studies.evaluation import score_query

    sq = score_query(adapter, safe_set, s, g, seed)
    out, ev = sq.outcome, sq.evaluation
    rec: dict[str, Any] = {"status": out.status, "plan_time_s": float(out.plan_time_s),
                           "cpu_time_s": sq.cpu_time_s, "success": False,
                           "pdf_score": math.nan, "n_waypoints": 0, "duration_s": math.nan}
    if sq.error is not None:
        rec["status"] = f"trajectory_failed: {sq.error}"
    if ev is None:
        return rec
    rec.update(success=bool(ev.safe), pdf_score=float(ev.pdf_score),
               n_waypoints=int(ev.n_waypoints), duration_s=float(ev.duration_s),
               trajectory_safe=bool(ev.safe))
    rec["waypoints"] = out.waypoints.tolist()
    return rec


def _pairs(safe_set: SafeSet, n: int, *key: int) -> FloatArray:
    from tango_planner.studies.pairs import random_pairs

    return random_pairs(safe_set, n, np.random.default_rng(np.random.SeedSequence(list(key))))


# ------------------------------------------------------------------------------ q1
def _map_record(cmap: CSpaceMap, pairs: FloatArray, label: str) -> dict[str, Any]:
    from tango_planner.bench.plan import map_facts
    from tango_planner.studies.planners import TangoAdapter

    adapter = TangoAdapter(cmap, label)
    recs = [_score(adapter, cmap.safe_set, p[0], p[1], 0) for p in pairs]
    for r in recs:
        r.pop("waypoints", None)
    ok = [r["pdf_score"] for r in recs if r["success"]]
    rep = cmap.report
    n_draws = int(rep.samples.n_good_draws) + int(rep.samples.n_bad_draws)
    return {**map_facts(cmap), "n_draws": n_draws, "n_tt_evals": int(rep.tt.n_evals),
            "success_rate": sum(r["success"] for r in recs) / len(recs),
            "pdf_median": float(np.median(ok)) if ok else math.nan, "queries": recs}


def _changed_options(opts: BuildOptions) -> dict[str, Any]:
    """The fields of ``opts`` that differ from ``BuildOptions()`` (γ, draws, workers aside)."""
    ref = BuildOptions().to_dict()
    return {k: v for k, v in opts.to_dict().items()
            if ref[k] != v and k not in ("gamma", "n_good", "n_bad", "workers")}


def parse_option(spec: str) -> tuple[str, Any]:
    """``NAME=VALUE`` of a :class:`BuildOptions` field (``-`` or ``_``); VALUE a number or text.

    Parameters
    ----------
    spec : str
        For example ``max_regions=30``, ``reshape=paper``, ``tt-max-rank=64``.

    Returns
    -------
    tuple of (str, object)
        The field name and its value: an int if VALUE parses as one, else a float, else the
        text (``BuildOptions`` validates it).

    Raises
    ------
    InputError
        No ``=``, an unknown field, or one the study sets itself (γ, draws, workers).
    """
    name, sep, text = spec.partition("=")
    name = name.strip().replace("-", "_")
    known = set(BuildOptions().to_dict())
    if not sep or name not in known:
        raise InputError(f"--option {spec!r}: expected NAME=VALUE with NAME a build option "
                         f"({', '.join(sorted(known))})")
    if name in ("gamma", "n_good", "n_bad", "workers"):
        raise InputError(f"--option {name}: set by the study itself (--gammas, --draws, "
                         f"--workers)")
    value: Any = text
    for conv in (int, float):
        try:
            value = conv(text)
            break
        except ValueError:
            continue
    return name, value


def _base_options(fields: dict[str, Any]) -> BuildOptions:
    try:
        return BuildOptions(**fields)
    except TypeError as exc:  # a text where a number is compared against its range
        raise InputError(f"--option: a value has the wrong type ({exc})") from None


def run_q1(robot_name: str, gammas: Sequence[float], seeds: Sequence[int],
           draws: Sequence[int | None], n_pairs: int = 30, pair_seed: int = 0,
           workers: int = 2, progress: bool = False, checkpoint: str | None = None,
           base_options: BuildOptions | None = None, scene: str | None = None
           ) -> dict[str, Any]:
    """Run question 1 for one robot.

    Parameters
    ----------
    robot_name : str
        Built-in robot (``planar3``, ``panda4``, ...).
    gammas : sequence of float
        Density scales γ (> 0).
    seeds : sequence of int
        Build seeds (the pairs of a seed are shared by its two arms).
    draws : sequence of int or None
        Draw budgets ``n_good = n_bad`` (None = the paper's default for the robot).
    n_pairs : int
        Query pairs per map (≥ 1).
    pair_seed : int
        Root seed of the pairs (pairs of seed ``s`` at γ index ``i``: ``[pair_seed, i, s]``).
    workers : int
        Region-growing workers (results do not depend on it).
    progress : bool
        One line per map on stderr.
    checkpoint : str, optional
        JSON file rewritten after every map (partial results survive an interrupted run).
    base_options : BuildOptions, optional
        Build options other than γ, draws and workers (default: the paper's for the robot).
    scene : str, optional
        Scene file (MoveIt planning-scene or project YAML) checked by both arms' safe sets
        (robots with collision geometry only).

    Returns
    -------
    dict
        ``{"question": "q1", "robot", "gammas", "seeds", "draws", "n_pairs", "runs": [...]}``;
        one run per (γ, draws, seed) with ``"tt"`` and ``"uniform"`` map records.

    Raises
    ------
    ConfigError
        Empty grids, non-positive γ or budgets, ``n_pairs < 1``.
    """
    from tango_planner.bench.plan import build_ablation_map
    from tango_planner.mapping import build_map
    from tango_planner.robots import get_robot

    if not gammas or not seeds or not draws or n_pairs < 1:
        raise ConfigError("need at least one γ, seed and draw budget, and n_pairs >= 1")
    if any(not g > 0 for g in gammas) or any(d is not None and d < 1 for d in draws):
        raise ConfigError(f"γ must be > 0 and draws >= 1, got {list(gammas)}, {list(draws)}")
    robot = get_robot(robot_name)
    if scene is not None:
        from tango_planner.scenes import load_scene

        robot = robot.with_scene(load_scene(scene, base_frame=robot.base_frame))
    base = base_options or BuildOptions()
    out: dict[str, Any] = {"question": "q1", "robot": robot_name, "dof": int(robot.dof),
                           "tau_margin": base.tau_margin,
                           "build_options": _changed_options(base),
                           "scene": os.path.basename(scene) if scene is not None else None,
                           "gammas": list(gammas), "seeds": list(seeds),
                           "draws": list(draws), "n_pairs": n_pairs, "pair_seed": pair_seed,
                           "ci": "95 % Student-t interval over seeds", "runs": []}
    for gi, gamma in enumerate(gammas):
        for d in draws:
            for seed in seeds:
                t0 = time.perf_counter()
                opts = base.with_flat(gamma=float(gamma), n_good=d, n_bad=d, workers=workers)
                tt_map = build_map(robot, opts, rng=int(seed))
                uni_map = build_ablation_map(tt_map, workers=workers)
                pairs = _pairs(tt_map.safe_set, n_pairs, pair_seed, gi, int(seed))
                run: dict[str, Any] = {"gamma": float(gamma), "draws": d if d is not None else
                       int(tt_map.options.n_good), "seed": int(seed),
                       "tau": float(tt_map.safe_set.tau),
                       "tt": _map_record(tt_map, pairs, "TANGO"),
                       "uniform": _map_record(uni_map, pairs, "TANGO-uniform")}
                run["equal_budget"] = equal_budget(run["tt"], run["uniform"])
                run["wall_time_s"] = time.perf_counter() - t0
                out["runs"].append(run)
                if progress:
                    print(f"q1 {robot_name} γ={gamma:g} draws={run['draws']} seed={seed}: "
                          f"cov {run['tt']['coverage']:.3f}/{run['uniform']['coverage']:.3f} "
                          f"pdf {run['tt']['pdf_median']:.4g}/{run['uniform']['pdf_median']:.4g}"
                          f" ({run['wall_time_s']:.0f} s)", file=sys.stderr, flush=True)
                if checkpoint:
                    _write_json(checkpoint, out)
    return out


def _num(x: Any) -> float:
    """A JSON number (``null``, written for NaN, read back as NaN)."""
    return math.nan if x is None else float(x)


def _paired_pdf(run: dict[str, Any]) -> tuple[float, int, int, int, int, float]:
    """Mean per-pair PDF difference TT − uniform over pairs both solved, counts
    (n_both, n_higher, n_equal, n_lower) with a relative tie tolerance of 1e-9, and the mean
    per-pair log ratio ``ln(pdf_TT / pdf_uniform)`` (scale-free across γ)."""
    a = run["tt"]["queries"]
    b = run["uniform"]["queries"]
    d = [(_num(x["pdf_score"]), _num(y["pdf_score"])) for x, y in zip(a, b, strict=True)
         if x["success"] and y["success"]]
    if not d:
        return (math.nan, 0, 0, 0, 0, math.nan)
    from tango_planner.studies.evaluation import compare_scores

    arr = np.array(d)
    c = compare_scores(arr[:, 0], arr[:, 1], rtol=1e-9)
    hi, eq = c.n_higher, c.n_equal
    with np.errstate(divide="ignore", invalid="ignore"):
        lr = np.log(arr[:, 0] / arr[:, 1])
    return (float(np.mean(arr[:, 0] - arr[:, 1])), arr.shape[0], hi, eq, arr.shape[0] - hi - eq,
            float(np.mean(lr)))


def q1_summary(result: dict[str, Any]) -> list[dict[str, Any]]:
    """Per (γ, draws): per-arm mean and t-interval of each metric over seeds, the paired TT −
    uniform difference with its interval, and the pooled per-pair PDF comparison.

    Returns
    -------
    list of dict
        One row per (γ, draws) in run order.
    """
    groups: dict[tuple[float, int], list[dict[str, Any]]] = {}
    for r in result["runs"]:
        groups.setdefault((r["gamma"], r["draws"]), []).append(r)
    rows = []
    for (gamma, d), runs in groups.items():
        row: dict[str, Any] = {"robot": result["robot"], "gamma": gamma, "draws": d,
                               "n_seeds": len(runs),
                               "tau": float(np.mean([r.get("tau", math.nan) for r in runs])),
                               "equal_budget": all(r["equal_budget"] for r in runs),
                               "n_metric_evals": t_interval([r["tt"]["n_metric_evals"]
                                                             for r in runs])[0],
                               "build_time_s": {a: t_interval([r[a]["build_time_s"] or math.nan
                                                               for r in runs])[0]
                                                for a in ("tt", "uniform")}}
        for key, _ in Q1_METRICS:
            tt = [_num(r["tt"][key]) for r in runs]
            un = [_num(r["uniform"][key]) for r in runs]
            row[key] = {"tt": t_interval(tt), "uniform": t_interval(un),
                        "diff": t_interval(np.array(tt) - np.array(un))}
        paired = [_paired_pdf(r) for r in runs]
        row["pdf_paired_diff"] = t_interval([p[0] for p in paired])
        row["pdf_paired_logratio"] = t_interval([p[5] for p in paired])
        row["pdf_pairs"] = {"n_both": sum(p[1] for p in paired),
                            "tt_higher": sum(p[2] for p in paired),
                            "equal": sum(p[3] for p in paired),
                            "uniform_higher": sum(p[4] for p in paired)}
        rows.append(row)
    return rows


# ------------------------------------------------------------------------------ q2
def _objective_record(sq: ScoredQuery) -> dict[str, Any]:
    """One density-objective query's record (success: an entirely safe trajectory)."""
    out, ev = sq.outcome, sq.evaluation
    status = f"trajectory_failed: {sq.error}" if sq.error is not None else out.status
    rec: dict[str, Any] = {"status": status, "plan_time_s": out.plan_time_s,
                           "cpu_time_s": out.info["cpu_time_s"], "success": False,
                           "pdf_score": math.nan, "cost": out.info["cost"], "n_waypoints": 0}
    if ev is not None:
        rec.update(success=bool(ev.safe), pdf_score=float(ev.pdf_score),
                   n_waypoints=int(ev.n_waypoints), duration_s=float(ev.duration_s))
    return rec


def run_q2(cmap: CSpaceMap, budgets: Sequence[tuple[float, int]],
           planners: Sequence[str] = ("rrtstar", "bitstar"),
           objectives: Sequence[str] = ("neglogp", "minp"), pair_seed: int = 0,
           map_path: str = "", progress: bool = False, checkpoint: str | None = None,
           clock: str = "wall") -> dict[str, Any]:
    """Run question 2 on one map.

    Parameters
    ----------
    cmap : CSpaceMap
    budgets : sequence of (seconds, n_pairs)
        Time budgets and how many of the pairs (the first ones) each gets.
    planners : sequence of str
        Keys of :data:`tango_planner.baselines.ompl_objectives.OPTIMAL_PLANNERS`.
    objectives : sequence of str
        Keys of :data:`tango_planner.baselines.ompl_objectives.OBJECTIVES`.
    pair_seed : int
    map_path : str
        Recorded in the result.
    progress : bool
    checkpoint : str, optional
        JSON file rewritten after every (planner, objective, budget).
    clock : {"wall", "cpu"}
        What the budgets measure (see :class:`OptimalOptions`).

    Returns
    -------
    dict
        ``{"question": "q2", "tango": {...}, "runs": [...]}`` with per-pair records.

    Raises
    ------
    ConfigError
        Empty budgets, a non-positive time or pair count, unknown planner or objective.
    """
    from tango_planner.baselines.ompl_objectives import DensityObjectivePlanner, OptimalOptions
    from tango_planner.bench.plan import map_facts
    from tango_planner.studies.evaluation import score_query
    from tango_planner.studies.planners import DensityObjectiveAdapter, TangoAdapter

    if not budgets or any(not (t > 0 and n >= 1) for t, n in budgets):
        raise ConfigError(f"budgets must be (seconds > 0, n_pairs >= 1) pairs, got {budgets}")
    n_max = max(n for _, n in budgets)
    safe_set = cmap.safe_set
    pairs = _pairs(safe_set, n_max, pair_seed, 2)
    tango = TangoAdapter(cmap)
    facts = map_facts(cmap)
    t_recs = [_score(tango, safe_set, p[0], p[1], 0) for p in pairs]
    cost_eval = {o: DensityObjectivePlanner(safe_set, OptimalOptions(objective=o))  # type: ignore[arg-type]
                 for o in objectives}
    for r in t_recs:
        r["cost"] = {o: cost_eval[o].path_cost(np.array(r["waypoints"]))
                     if r["success"] and len(r["waypoints"]) >= 2 else math.nan
                     for o in objectives}
        r.pop("waypoints", None)
    out: dict[str, Any] = {"question": "q2", "robot": cmap.robot.name, "dof": int(cmap.robot.dof),
                           "map": map_path, "map_facts": facts, "n_pairs": n_max,
                           "pair_seed": pair_seed, "budgets": [list(b) for b in budgets],
                           "clock": clock,
                           "ci": "95 % percentile bootstrap over pairs (2000 resamples)",
                           "tango": {"queries": t_recs}, "runs": []}
    for pl in planners:
        for obj in objectives:
            for tl, n in budgets:
                adapter = DensityObjectiveAdapter(safe_set, OptimalOptions(
                    planner=pl, objective=obj, time_limit=float(tl),  # type: ignore[arg-type]
                    clock=clock))  # type: ignore[arg-type]
                recs = []
                for i in range(n):
                    seed = int(np.random.SeedSequence([pair_seed, i, 7]).generate_state(1)[0])
                    recs.append(_objective_record(score_query(adapter, safe_set, pairs[i, 0],
                                                              pairs[i, 1], seed)))
                run = {"planner": pl, "objective": obj, "label": adapter.label,
                       "time_limit": float(tl), "n_pairs": n, "queries": recs}
                out["runs"].append(run)
                if progress:
                    sr = sum(r["success"] for r in recs) / n
                    print(f"q2 {cmap.robot.name} {run['label']} {tl:g} s: success {sr:.0%}",
                          file=sys.stderr, flush=True)
                if checkpoint:
                    _write_json(checkpoint, out)
    return out


def _q1_key(res: dict[str, Any]) -> str:
    keys = ("robot", "tau_margin", "build_options", "scene", "n_pairs", "pair_seed", "gammas",
            "draws")
    return json.dumps([res.get(k) for k in keys], sort_keys=True)


def _run_seeds(res: dict[str, Any]) -> set[int]:
    """Seeds with at least one finished run (a checkpoint of a stopped run lists fewer runs
    than seeds asked for)."""
    return {int(r["seed"]) for r in res["runs"]}


def merge_q1(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Merge q1 results of one configuration run over disjoint seeds (``--seed-list``).

    Results with the same robot, margin, build options, scene, pairs, γ and draws become one
    (runs concatenated, sorted by γ, draws and seed, in the order of first appearance); q2
    results and other q1 configurations pass through unchanged.

    Parameters
    ----------
    results : sequence of dict

    Returns
    -------
    list of dict

    Raises
    ------
    InputError
        Two results of one configuration share a seed.
    """
    out: list[dict[str, Any]] = []
    index: dict[str, int] = {}
    for res in results:
        if res.get("question") != "q1":
            out.append(res)
            continue
        k = _q1_key(res)
        if k not in index:
            index[k] = len(out)
            out.append({**res, "runs": list(res["runs"]), "seeds": sorted(_run_seeds(res))})
            continue
        into = out[index[k]]
        common = _run_seeds(into) & _run_seeds(res)
        if common:
            raise InputError(f"q1 results of one configuration ({res['robot']}) share seeds "
                             f"{sorted(common)}")
        into["seeds"] = sorted(_run_seeds(into) | _run_seeds(res))
        order = {g: i for i, g in enumerate(into["gammas"])}
        into["runs"] = sorted(into["runs"] + list(res["runs"]),
                              key=lambda r: (order.get(r["gamma"], 0), int(r["draws"]),
                                             r["seed"]))
    return out


def _median_cpu(queries: Sequence[dict[str, Any]]) -> float:
    """Median CPU seconds of the queries (NaN if not recorded: results of older versions)."""
    v = [_num(r["cpu_time_s"]) for r in queries if r.get("cpu_time_s") is not None]
    v = [x for x in v if math.isfinite(x)]
    return float(np.median(v)) if v else math.nan


def q2_summary(result: dict[str, Any]) -> dict[str, Any]:
    """TANGO's row, one row per (planner, objective, budget), and the amortised TANGO times."""
    tq = result["tango"]["queries"]
    t_ok = [_num(r["pdf_score"]) for r in tq if r["success"]]
    t_time = [r["plan_time_s"] for r in tq]
    build = result["map_facts"].get("build_time_s")
    tango = {"n_pairs": len(tq), "success_rate": sum(r["success"] for r in tq) / len(tq),
             "pdf": bootstrap_ci(t_ok), "query_time_s": float(np.median(t_time)),
             "cpu_time_s": _median_cpu(tq),
             "build_time_s": build,
             "amortised_s": {str(n): (float(build) / n + float(np.median(t_time)))
                             if build is not None else None for n in AMORTISE_N}}
    rows = []
    for run in result["runs"]:
        q = run["queries"]
        n = len(q)
        ok = [_num(r["pdf_score"]) for r in q if r["success"]]
        both = [(_num(tq[i]["pdf_score"]), _num(q[i]["pdf_score"])) for i in range(n)
                if q[i]["success"] and tq[i]["success"]]
        diff = [a - b for a, b in both]
        tie = [abs(a - b) <= 1e-9 * max(abs(a), abs(b)) for a, b in both]
        costs = [(_num(tq[i]["cost"][run["objective"]]), _num(q[i]["cost"])) for i in range(n)
                 if q[i]["success"] and tq[i]["success"]]
        rows.append({"label": run["label"], "planner": run["planner"],
                     "objective": run["objective"], "time_limit": run["time_limit"],
                     "n_pairs": n, "success_rate": sum(r["success"] for r in q) / n,
                     "pdf": bootstrap_ci(ok),
                     "tango_minus_pdf": bootstrap_ci(diff),
                     "tango_pdf_same_pairs": float(np.median([a for a, _ in both]))
                     if both else math.nan,
                     "n_both": len(both),
                     "tango_higher": sum(d > 0 and not t for d, t in zip(diff, tie, strict=True)),
                     "equal": sum(tie),
                     "planner_higher": sum(d < 0 and not t for d, t in
                                           zip(diff, tie, strict=True)),
                     "median_cost": float(np.median([c for _, c in costs])) if costs
                     else math.nan,
                     "median_tango_cost": float(np.median([c for c, _ in costs])) if costs
                     else math.nan,
                     "median_waypoints": float(np.median([r["n_waypoints"] for r in q
                                                          if r["success"]])) if ok else math.nan,
                     "query_time_s": float(np.median([r["plan_time_s"] for r in q])),
                     "cpu_time_s": _median_cpu(q)})
    return {"tango": tango, "rows": rows}


# ------------------------------------------------------------------------------ report
def _ci(v: Sequence[float], digits: int = 3) -> str:
    m, lo, hi = v
    if not math.isfinite(m):
        return "–"
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return f"{m:.{digits}g}"
    return f"{m:.{digits}g} [{lo:.{digits}g}, {hi:.{digits}g}]"


def _table(headers: Sequence[str], rows: Sequence[Sequence[Any]]) -> list[str]:
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def render_markdown(results: Sequence[dict[str, Any]]) -> str:
    """The study report from q1/q2 result objects (as written by ``q1``/``q2``).

    Parameters
    ----------
    results : sequence of dict

    Returns
    -------
    str
        Markdown with one q1 table per robot and one q2 table per map.

    Raises
    ------
    InputError
        An object that is neither a q1 nor a q2 result.
    """
    lines: list[str] = []
    for res in results:
        q = res.get("question")
        if q == "q1":
            rows = q1_summary(res)
            margin = res.get("tau_margin")
            extra = "".join(f", {k} {v}" for k, v in res.get("build_options", {}).items()
                            if k != "tau_margin")
            if res.get("scene"):
                extra += f", scene {res['scene']}"
            lines += [f"#### Q1 — {res['robot']}: TT vs uniform draws at equal metric "
                      f"evaluations ({len(_run_seeds(res))} seeds × {res['n_pairs']} pairs"
                      + (f", tau_margin {margin:g}" if margin is not None else "") + extra
                      + "; mean [95 % t-interval over seeds])", ""]
            table = []
            for r in rows:
                pp = r["pdf_pairs"]
                table.append([f"{r['gamma']:g}", f"{r['tau']:.3g}", r["draws"],
                              f"{r['n_metric_evals']:.0f}",
                              r["n_seeds"], _ci(r["coverage"]["tt"]),
                              _ci(r["coverage"]["uniform"]), _ci(r["coverage"]["diff"], 2),
                              _ci(r["n_regions"]["tt"]), _ci(r["n_regions"]["uniform"]),
                              _ci(r["success_rate"]["tt"], 2),
                              _ci(r["success_rate"]["uniform"], 2),
                              _ci(r["success_rate"]["diff"], 2),
                              _ci(r["pdf_median"]["tt"]), _ci(r["pdf_median"]["uniform"]),
                              _ci(r["pdf_paired_diff"], 2),
                              _ci(r["pdf_paired_logratio"], 2),
                              f"{pp['tt_higher']}/{pp['equal']}/{pp['uniform_higher']}",
                              "yes" if r["equal_budget"] else "NO"])
            lines += _table(["γ", "τ", "draws/set", "metric evals", "seeds", "coverage TT",
                             "coverage unif.", "Δ cov.", "regions TT", "regions unif.",
                             "success TT", "success unif.", "Δ success", "med. PDF TT",
                             "med. PDF unif.", "paired Δ PDF", "paired ln(PDF TT/unif.)",
                             "pairs TT>/=/< unif.",
                             "equal budget"], table)
            lines.append("")
        elif q == "q2":
            s = q2_summary(res)
            t = s["tango"]
            clock = res.get("clock", "wall")
            lines += [f"#### Q2 — {res['robot']}: density-objective planners vs TANGO on "
                      f"`{os.path.basename(res['map'])}`, {clock}-clock budgets "
                      f"(median [95 % bootstrap over pairs])", ""]
            lines += [f"TANGO on {t['n_pairs']} pairs: success {t['success_rate']:.0%}, PDF "
                      f"{_ci(t['pdf'])}, median query {1e3 * t['query_time_s']:.1f} ms "
                      f"({1e3 * t.get('cpu_time_s', math.nan):.1f} ms CPU), build "
                      + (f"{t['build_time_s']:.1f} s" if t["build_time_s"] is not None
                         else "not recorded") + ".", ""]
            if t["build_time_s"] is not None:
                lines += _table(["queries per map N"] + [str(n) for n in AMORTISE_N],
                                [["TANGO time per query (build/N + query) [s]"]
                                 + [f"{t['amortised_s'][str(n)]:.3g}" for n in AMORTISE_N]])
                lines.append("")
            table = []
            for r in s["rows"]:
                table.append([r["label"], f"{r['time_limit']:g}", r["n_pairs"],
                              f"{r['success_rate']:.0%}", _ci(r["pdf"]),
                              f"{r['tango_pdf_same_pairs']:.3g}", _ci(r["tango_minus_pdf"], 2),
                              f"{r['tango_higher']}/{r['equal']}/{r['planner_higher']}",
                              f"{r['median_cost']:.3g} / {r['median_tango_cost']:.3g}",
                              f"{r['median_waypoints']:g}", f"{r['query_time_s']:.2f}",
                              f"{r.get('cpu_time_s', math.nan):.2f}"])
            lines += _table(["planner[objective]", f"budget [s {clock}]", "pairs", "success",
                             "PDF score", "TANGO PDF (same pairs)", "TANGO − planner PDF",
                             "pairs TANGO>/=/<", "cost planner / TANGO", "waypoints",
                             "query [s]", "CPU [s]"], table)
            lines.append("")
        else:
            raise InputError(f"not a study result (question {q!r})")
    return "\n".join(lines)


def figures(results: Sequence[dict[str, Any]], out_dir: str) -> list[str]:
    """Q1: paired TT − uniform differences vs γ with intervals; Q2: PDF score vs time budget.

    Returns
    -------
    list of str
        The PNG files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    q1 = [r for r in results if r.get("question") == "q1"]
    if q1:
        fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
        for res in q1:
            rows = q1_summary(res)
            for d in sorted({r["draws"] for r in rows}):
                sel = [r for r in rows if r["draws"] == d]
                x = [r["gamma"] for r in sel]
                for ax, key in zip(axes, ("coverage", "success_rate", "pdf_paired_logratio"),
                                   strict=True):
                    v = [r[key]["diff"] if key != "pdf_paired_logratio" else r[key]
                         for r in sel]
                    m = np.array([a[0] for a in v])
                    err = np.array([[a[0] - a[1], a[2] - a[0]] for a in v]).T
                    ax.errorbar(x, m, yerr=np.nan_to_num(err), marker="o", capsize=3,
                                label=f"{res['robot']}, {d} draws" + (
                                    f", tau_margin {res['tau_margin']:g}"
                                    if res.get("tau_margin") not in (None, 1.5) else "")
                                + (f", scene {res['scene']}" if res.get("scene") else ""))
        for ax, title in zip(axes, ("Δ coverage (TT − uniform)", "Δ query success",
                                    "paired ln(PDF TT / PDF uniform)"), strict=True):
            ax.axhline(0.0, color="k", lw=0.8)
            ax.set_xscale("log")
            ax.set_xlabel("γ")
            ax.set_title(title)
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        p = os.path.join(out_dir, "study_q1.png")
        save_figure(fig, p, dpi=110)
        plt.close(fig)
        written.append(p)
    q2 = [r for r in results if r.get("question") == "q2"]
    if q2:
        fig, axes = plt.subplots(1, len(q2), figsize=(5.5 * len(q2), 3.8), squeeze=False)
        for ax, res in zip(axes[0], q2, strict=True):
            s = q2_summary(res)
            for lab in dict.fromkeys(r["label"] for r in s["rows"]):
                sel = [r for r in s["rows"] if r["label"] == lab]
                ax.errorbar([r["time_limit"] for r in sel], [r["pdf"][0] for r in sel],
                            yerr=np.nan_to_num(np.array([[r["pdf"][0] - r["pdf"][1],
                                                          r["pdf"][2] - r["pdf"][0]]
                                                         for r in sel]).T),
                            marker="o", capsize=3, label=lab)
            tq = res["tango"]["queries"]
            same = {r["time_limit"]: float(np.median([_num(q["pdf_score"]) for q in
                                                       tq[: r["n_pairs"]] if q["success"]]))
                    for r in s["rows"]}
            clock = res.get("clock", "wall")
            q_ms = 1e3 * s["tango"]["cpu_time_s" if clock == "cpu" else "query_time_s"]
            ax.plot(list(same), list(same.values()), "kx--", ms=9,
                    label=f"TANGO, same attempted pairs ({q_ms:.0f} ms {clock}/query)")
            ax.set_yscale("log")
            ax.set_xscale("log")
            ax.set_xlabel(f"planner time budget [s {clock}]")
            ax.set_ylabel("median PDF score (solved pairs)")
            ax.set_title(f"{res['robot']}, {res.get('clock', 'wall')}-clock budgets")
            ax.legend(fontsize=7)
        fig.tight_layout()
        p = os.path.join(out_dir, "study_q2.png")
        save_figure(fig, p, dpi=110)
        plt.close(fig)
        written.append(p)
    return written


# ------------------------------------------------------------------------------ CLI
def _write_json(path: str, obj: dict[str, Any]) -> None:
    from tango_planner._format import to_jsonable

    write_text(path, json.dumps(to_jsonable(obj), indent=1))


def _draws(v: str) -> int | None:
    return None if v == "paper" else int(v)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Subcommands ``q1``, ``q2`` and ``report``."""
    sub = parser.add_subparsers(dest="study", metavar="{q1,q2,report}", parser_class=type(parser))
    p1 = sub.add_parser("q1", help="TT vs uniform draws at equal metric-evaluation budgets")
    p1.add_argument("--robot", default="planar3", help="built-in robot")
    p1.add_argument("--gammas", type=float, nargs="+", default=[0.1, 0.3, 1.0],
                    help="density scales γ (a flat density, e.g. γ = 0.03 on planar3, puts "
                         "tau_margin·τ above 1: lower --tau-margin, the build says how far)")
    p1.add_argument("--seeds", type=int, default=5, help="build seeds 0..N-1")
    p1.add_argument("--seed-list", type=int, nargs="+", default=None, metavar="SEED",
                    help="these build seeds instead of 0..N-1 (split a run over processes; "
                         "'report' merges the JSON files of one configuration)")
    p1.add_argument("--draws", type=_draws, nargs="+", default=[None],
                    help="draws per set (n_good = n_bad), or 'paper' for the robot's default")
    p1.add_argument("--pairs", type=int, default=30, help="query pairs per map")
    p1.add_argument("--workers", type=int, default=2,
                    help="build worker processes; results do not depend on it (default 2)")
    p1.add_argument("--tau-margin", type=float, default=None,
                    help="BuildOptions.tau_margin (default: the library's, per robot)")
    p1.add_argument("--scene", metavar="FILE", default=None,
                    help="obstacles in the workspace (MoveIt planning-scene or tango scene YAML) "
                         "on both arms (panda4, panda7)")
    p1.add_argument("--option", action="append", default=[], metavar="NAME=VALUE",
                    help="any other build option on both arms, e.g. max_regions=30 (repeatable)")
    p1.add_argument("--out", default="bench-out/study", help="output directory")
    p1.add_argument("--json", action="store_true", help="print the result JSON on stdout")
    p2 = sub.add_parser("q2", help="OMPL optimal planners with a density objective vs TANGO")
    p2.add_argument("map", help="TANGO map (built with --record-timings for amortisation)")
    p2.add_argument("--budgets", nargs="+", default=["0.1:20", "1:20", "5:10"],
                    help="SECONDS:PAIRS per time budget")
    p2.add_argument("--planners", nargs="+", default=["rrtstar", "bitstar"],
                    choices=["rrtstar", "bitstar", "aorrtc"],
                    help="OMPL planners given the density as their cost (default: rrtstar bitstar)")
    p2.add_argument("--objectives", nargs="+", default=["neglogp", "minp"],
                    choices=["neglogp", "minp"],
                    help="path objectives: integral of −ln p, or −min p (default: both)")
    p2.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                    help="budgets in wall-clock or in CPU seconds of the planner's process")
    p2.add_argument("--out", default="bench-out/study", help="output directory")
    p2.add_argument("--json", action="store_true", help="print the result JSON on stdout")
    p3 = sub.add_parser("report", help="Markdown and figures from q1/q2 JSON files")
    p3.add_argument("files", nargs="+", help="q1_*.json / q2_*.json")
    p3.add_argument("--out", default="bench-out/study", help="output directory")
    for p in (p1, p2, p3):
        p.add_argument("--quiet", action="store_true", help="no progress lines")


def parse_budgets(specs: Sequence[str]) -> list[tuple[float, int]]:
    """``SECONDS:PAIRS`` budgets of ``tango bench study q2``.

    Parameters
    ----------
    specs : sequence of str
        For example ``["0.1:20", "5:10"]``.

    Returns
    -------
    list of (float, int)

    Raises
    ------
    InputError
        A spec that is not ``SECONDS:PAIRS``.
    """
    out = []
    for s in specs:
        try:
            t, n = s.split(":")
            out.append((float(t), int(n)))
        except ValueError:
            raise InputError(f"budget {s!r} is not SECONDS:PAIRS") from None
    return out


def run(args: argparse.Namespace) -> int:
    """Entry point of ``tango bench study``."""
    import shlex

    command = "tango bench study " + " ".join(shlex.quote(a) for a in sys.argv[3:])
    cmd = getattr(args, "study", None)
    if cmd is None:
        raise InputError("choose a subcommand: tango bench study {q1,q2,report}")
    os.makedirs(args.out, exist_ok=True)
    if cmd == "q1":
        base = dict(parse_option(o) for o in args.option)
        if args.tau_margin is not None:
            base["tau_margin"] = args.tau_margin
        tag = "" if args.tau_margin is None else f"_margin{args.tau_margin:g}"
        tag += "".join(f"_{k}{v}" for k, v in base.items() if k != "tau_margin")
        if args.scene is not None:
            tag += "_" + os.path.splitext(os.path.basename(args.scene))[0]
        seeds = list(range(args.seeds)) if args.seed_list is None else list(args.seed_list)
        if args.seed_list is not None:  # one file per process: they may run at the same time
            tag += "_seeds" + "-".join(str(x) for x in seeds)
        path = os.path.join(args.out, f"q1_{args.robot}{tag}.json")
        res = run_q1(args.robot, args.gammas, seeds, args.draws,
                     n_pairs=args.pairs, workers=args.workers, progress=not args.quiet,
                     checkpoint=path, base_options=_base_options(base), scene=args.scene)
    elif cmd == "q2":
        from tango_planner.mapping import load_map

        budgets = parse_budgets(args.budgets)
        cmap = load_map(args.map)
        tag = "" if args.clock == "wall" else "_cpu"
        path = os.path.join(args.out, f"q2_{cmap.robot.name}{tag}.json")
        res = run_q2(cmap, budgets, args.planners, args.objectives,
                     map_path=args.map, progress=not args.quiet, checkpoint=path,
                     clock=args.clock)
    else:
        results = []
        for f in args.files:
            try:
                with open(f) as fh:
                    results.append(json.load(fh))
            except (OSError, json.JSONDecodeError) as exc:
                raise InputError(f"cannot read {f}: {exc}") from None
        results = merge_q1(results)
        md = render_markdown(results)
        write_text(os.path.join(args.out, "study.md"), md + "\n")
        figs = figures(results, args.out)
        print(md)
        print(f"\nwritten: {os.path.join(args.out, 'study.md')}, " + ", ".join(figs))
        return 0
    res.update(_header(command))
    _write_json(path, res)
    if args.json:
        with open(path) as fh:
            print(fh.read())
    else:
        print(render_markdown([res]))
        print(f"\nwritten: {path}")
    return 0
