"""``tango bench plan MAP``: the paper's TANGO-vs-RRT experiment (§VII-B, Fig. 9), made precise.

Protocol
--------
* **Pairs.** ``n_pairs`` random start/goal pairs, both safe under the map's safe set (limits,
  self-collision, ``p ≥ τ``) and at least ``0.45 · ‖upper − lower‖₂`` apart
  (:func:`tango_planner.studies.pairs.random_pairs`), drawn from the benchmark seed; the
  evaluation below is :mod:`tango_planner.studies.evaluation`'s.
* **Planners**, all on the same validity (the map's safe set) and the same checking resolution
  (0.01 rad, ∞-norm):

  - ``tango``: this project's planner on MAP (attach, GCS shortest path, dense verification);
  - ``rrt`` / ``rrt-simplify``: OMPL 2.0 RRT, raw (the paper's "standard RRT") and after
    ``PathSimplifier.simplifyMax``. Both get the *same* OMPL seed per pair, so the simplified path
    is the simplification of the raw one; when both run, RRT is solved once per pair and both
    are read from that solve (raw: path and time before the simplification; simplified: after
    it, time included), which is what two runs with the same seed give, at half the cost;
  - ``rrtconnect``: OMPL RRTConnect;
  - ``prm``: OMPL PRM with a roadmap grown once before the first query (multi-query, like the
    map); the roadmap time is reported separately and excluded from the query times;
  - ``ablation`` (``TANGO-uniform``): the same region pipeline on a map built with the same options
    and seed, but uniform random draws instead of TT draws at the same number of metric
    evaluations (``BuildOptions(sampler="uniform")``); the same TANGO planner runs on it. This
    tests the paper's hypothesis that TT-guided sampling finds better regions.

* **Trajectories.** Every planner's waypoints are time-parameterized by the same call,
  ``time_parameterize(waypoints, robot.velocity_limits, robot.acceleration_limits,
  TrajectoryOptions(method="stop", max_step=0.01))``: rest to rest, exactly along the polyline
  (the time-optimal TOPPRA profile of each straight segment, in closed form). TANGO is planned
  with ``time_parameterize=False`` and parameterized by this same call (its own default is the
  same setting; the benchmark does not rely on that).
* **Scores.** PDF score = minimum true ``p`` over the trajectory samples (≤ 0.01 rad apart),
  computed identically for every planner; the samples are also checked against the safe set and a
  trajectory that leaves it is flagged (``trajectory_safe``). Waypoints = vertices of the
  polyline, start and goal included. Path length = joint-space Euclidean length of the polyline.
  Planning time: TANGO's ``plan_time_s`` (attach + solve + verify; the map build is offline and
  reported separately when its provenance has timings), OMPL's query time (planning plus
  simplification).
* **Seeds.** The benchmark seed gives a root ``SeedSequence``; the pairs come from the root and
  each planner's per-query seed from ``SeedSequence(root_entropy, spawn_key=(pair, family))``, so
  a pair's result does not depend on ``n_pairs`` or on the other planners. Same seed → identical
  results for every planner except PRM, whose roadmap growth is time-based (OMPL grows it for a
  fixed wall time, and its query phase too) and therefore not bit-reproducible; TANGO is
  deterministic, RRT/RRTConnect are reproducible unless their time limit is hit.

Outputs: ``results.json``, ``results.md`` and ``figure.png`` (box plots of duration, PDF score,
waypoints and planning time, like the paper's Fig. 9) in ``--out`` (default
``bench-out/plan-<robot>``); the Markdown report is printed too.

Run: ``tango bench plan MAP --pairs 100 --seed 0`` or ``python -m tango_planner.bench.plan MAP``.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike
from tango_planner.errors import ConfigError
from tango_planner.io.atomic import write_text

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.mapping.options import BuildOptions
    from tango_planner.planning.trajectory import Trajectory
    from tango_planner.studies.evaluation import ScoredQuery
    from tango_planner.studies.planners import PlannerAdapter

__all__ = [
    "DESCRIPTION",
    "FAMILY",
    "LABELS",
    "METRICS",
    "PLANNERS",
    "BenchPlanOptions",
    "BenchmarkResult",
    "PairRecord",
    "Target",
    "ablation_obstacle_cap",
    "ablation_options",
    "add_arguments",
    "benchmark_map",
    "build_ablation_map",
    "main",
    "map_facts",
    "run",
    "run_benchmark",
    "write_results",
]

DESCRIPTION = ("TANGO vs OMPL RRT (raw, simplified), RRTConnect, PRM and the uniform-sampler "
               "ablation on random safe pairs (paper Fig. 9)")

FloatArray = NDArray[np.float64]

#: Planner keys in run order.
PLANNERS = ("tango", "rrt", "rrt-simplify", "rrtconnect", "prm", "ablation")
#: Display names.
LABELS = {"tango": "TANGO", "rrt": "RRT", "rrt-simplify": "RRT+simplify",
          "rrtconnect": "RRTConnect", "prm": "PRM", "ablation": "TANGO-uniform"}
#: Seed family per planner: planners of one family get the same per-pair seed.
FAMILY = {"tango": 0, "ablation": 0, "rrt": 1, "rrt-simplify": 1, "rrtconnect": 2, "prm": 3}
#: Per-pair metrics (key, label) summarised by median, mean, p10 and p90.
METRICS = (("plan_time_s", "planning time [s]"), ("duration_s", "trajectory duration [s]"),
           ("pdf_score", "PDF score (min p)"), ("n_waypoints", "waypoints"),
           ("path_length", "path length [rad]"))
#: Baselines TANGO's PDF score is compared against in the targets.
_RRT_KEYS = ("rrt", "rrt-simplify")
_OMPL_KEYS = ("rrt", "rrt-simplify", "rrtconnect", "prm")
#: Relative tolerance under which two PDF scores are a tie (the same endpoint sample can differ
#: in the last bits between two trajectories).
_TIE_RTOL = 1e-12
_OMPL_NAME: dict[str, Literal["rrt", "rrtconnect", "prm"]] = {
    "rrt": "rrt", "rrt-simplify": "rrt", "rrtconnect": "rrtconnect", "prm": "prm"}


@dataclass(frozen=True)
class BenchPlanOptions:
    """Options of :func:`run_benchmark`.

    Attributes
    ----------
    n_pairs : int
        Number of random start/goal pairs (≥ 1).
    planners : tuple of str
        Planner keys from :data:`PLANNERS`, run in that order for each pair.
    time_limit : float
        OMPL seconds per query (> 0); the issue's success target applies from 1 s.
    roadmap_time : float
        PRM roadmap growth before the first query, in s (> 0).
    resolution : float
        OMPL motion-checking spacing in rad (∞-norm), > 0 (TANGO verifies at 0.01).
    max_step : float
        Trajectory sample spacing for the PDF score and the safety check, in rad, > 0.
    keep_trajectories : bool
        Keep each :class:`~tango_planner.planning.trajectory.Trajectory` in the records
        (memory: ~10⁵ floats per trajectory on panda4); JSON output never contains them.
    progress : bool
        tqdm progress bar over the pairs on stderr.
    """

    n_pairs: int = 100
    planners: tuple[str, ...] = PLANNERS
    time_limit: float = 5.0
    roadmap_time: float = 5.0
    resolution: float = 0.01
    max_step: float = 0.01
    keep_trajectories: bool = False
    progress: bool = False

    def __post_init__(self) -> None:
        if self.n_pairs < 1:
            raise ConfigError(f"n_pairs must be >= 1, got {self.n_pairs}")
        bad = [p for p in self.planners if p not in PLANNERS]
        if bad or not self.planners or len(set(self.planners)) != len(self.planners):
            raise ConfigError(f"planners must be distinct names from {list(PLANNERS)}, got "
                              f"{list(self.planners)}")
        for name in ("time_limit", "roadmap_time", "resolution", "max_step"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ConfigError(f"{name} must be > 0, got {v}")


@dataclass(frozen=True, eq=False)
class PairRecord:
    """One planner on one pair.

    Attributes
    ----------
    planner : str
        Planner key.
    pair : int
        Pair index.
    seed : int
        The per-query seed given to the planner.
    success : bool
        The planner returned a path and it could be time-parameterized.
    status : str
    plan_time_s : float
    n_waypoints, path_length, duration_s, pdf_score : float
        NaN when unsuccessful (``n_waypoints`` is then 0).
    trajectory_safe : bool or None
        All trajectory samples safe (None when unsuccessful).
    n_unsafe_samples : int
    unsafe_reason : str or None
    waypoints : ndarray of shape (k, dof)
    info : dict
        Planner extras (TANGO: its own verified-polyline PDF score, repairs, attach modes).
    trajectory : Trajectory or None
        Only with ``keep_trajectories``.
    """

    planner: str
    pair: int
    seed: int
    success: bool
    status: str
    plan_time_s: float
    n_waypoints: float
    path_length: float
    duration_s: float
    pdf_score: float
    trajectory_safe: bool | None
    n_unsafe_samples: int
    unsafe_reason: str | None
    waypoints: FloatArray
    info: dict[str, Any] = field(default_factory=dict)
    trajectory: Trajectory | None = None

    def value(self, metric: str) -> float:
        """A metric by key (see :data:`METRICS`)."""
        return float(getattr(self, metric))

    def to_json(self) -> dict[str, Any]:
        """JSON object of the record (without the trajectory samples)."""
        return {"planner": self.planner, "label": LABELS[self.planner], "seed": self.seed,
                "success": self.success, "status": self.status,
                "plan_time_s": self.plan_time_s,
                "n_waypoints": int(self.n_waypoints) if self.success else 0,
                "path_length": self.path_length, "duration_s": self.duration_s,
                "pdf_score": self.pdf_score, "trajectory_safe": self.trajectory_safe,
                "n_unsafe_samples": self.n_unsafe_samples, "unsafe_reason": self.unsafe_reason,
                "waypoints": self.waypoints.tolist(), "info": self.info}


@dataclass(frozen=True)
class Target:
    """One of the issue's expected outcomes and whether the measurement meets it.

    Attributes
    ----------
    name : str
    measured : str
    met : bool or None
        None when it cannot be evaluated (a planner missing, or not applicable).
    """

    name: str
    measured: str
    met: bool | None


def _stats(v: FloatArray) -> dict[str, float]:
    v = v[np.isfinite(v)]
    if v.size == 0:
        nan = float("nan")
        return {"n": 0, "median": nan, "mean": nan, "p10": nan, "p90": nan}
    return {"n": int(v.size), "median": float(np.median(v)), "mean": float(np.mean(v)),
            "p10": float(np.percentile(v, 10)), "p90": float(np.percentile(v, 90))}


@dataclass(frozen=True, eq=False)
class BenchmarkResult:
    """Everything :func:`run_benchmark` measured.

    Attributes
    ----------
    robot : str
    dof : int
    seed_entropy : int
        Entropy of the root ``SeedSequence`` (the ``--seed`` for an int seed).
    options : BenchPlanOptions
    pairs : ndarray of shape (n_pairs, 2, dof)
    min_distance : float
        The pair distance rule's threshold ``0.45 · ‖upper − lower‖`` (rad).
    tau : float
        Safety threshold of the benchmark's safe set.
    endpoint_p : ndarray of shape (n_pairs,)
        ``min(p(q_s), p(q_g))``: an upper bound on every planner's PDF score for the pair
        (the trajectory contains both endpoints).
    direct_valid : ndarray of bool, shape (n_pairs,)
        The straight segment start → goal is safe at every sample (≤ ``max_step`` apart): a
        reference for how hard the pairs are (a simplifier can then return 2 waypoints).
    records : dict of str to tuple of PairRecord
        Per planner key, one record per pair.
    prepare_time_s : dict of str to float
        One-off preparation per planner (PRM roadmap; 0 otherwise).
    maps : dict
        ``"main"`` (and ``"ablation"``) map facts: sampler, regions, edges, coverage, build time.
    wall_time_s : float
    """

    robot: str
    dof: int
    seed_entropy: int
    options: BenchPlanOptions
    pairs: FloatArray
    min_distance: float
    tau: float
    endpoint_p: FloatArray
    direct_valid: NDArray[np.bool_]
    records: dict[str, tuple[PairRecord, ...]]
    prepare_time_s: dict[str, float]
    maps: dict[str, dict[str, Any]]
    wall_time_s: float

    @property
    def planners(self) -> tuple[str, ...]:
        """Planner keys in run order."""
        return tuple(self.records)

    def values(self, planner: str, metric: str) -> FloatArray:
        """Metric values of ``planner`` over its successful pairs, shape ``(n_success,)``."""
        return np.array([r.value(metric) for r in self.records[planner] if r.success],
                        dtype=np.float64)

    def success_rate(self, planner: str) -> float:
        """Fraction of pairs solved."""
        recs = self.records[planner]
        return sum(r.success for r in recs) / len(recs)

    def safe_rate(self, planner: str) -> float:
        """Fraction of pairs solved with an entirely safe trajectory."""
        recs = self.records[planner]
        return sum(bool(r.success and r.trajectory_safe) for r in recs) / len(recs)

    def endpoint_limited_rate(self, planner: str) -> float:
        """Fraction of the solved pairs whose PDF score is the endpoint bound ``endpoint_p``
        (the worst point of the trajectory is the start or the goal; no planner can do better).
        """
        hits = [r.pdf_score >= self.endpoint_p[r.pair] * (1.0 - _TIE_RTOL)
                for r in self.records[planner] if r.success]
        return sum(hits) / len(hits) if hits else float("nan")

    def summary(self) -> dict[str, dict[str, Any]]:
        """Per planner: success and safe rates, and median/mean/p10/p90 of every metric."""
        out: dict[str, dict[str, Any]] = {}
        for k in self.planners:
            out[k] = {"label": LABELS[k], "success_rate": self.success_rate(k),
                      "safe_trajectory_rate": self.safe_rate(k),
                      "endpoint_limited_rate": self.endpoint_limited_rate(k),
                      "n_success": int(sum(r.success for r in self.records[k])),
                      "prepare_time_s": self.prepare_time_s.get(k, 0.0),
                      **{m: _stats(self.values(k, m)) for m, _ in METRICS}}
        return out

    def compare_pdf(self, a: str, b: str) -> dict[str, Any]:
        """Paired PDF scores of ``a`` vs ``b`` over the pairs both solved.

        Returns
        -------
        dict
            ``n_both``, ``n_higher`` (a higher by more than a relative 1e-12), ``n_equal``
            (equal within that tolerance), ``n_lower``,
            ``n_both_endpoint_bound`` (both at the endpoint bound: a tie forced by the score),
            ``fraction_higher`` (of ``n_both``; NaN if 0), and the medians over those pairs.
        """
        from tango_planner.studies.evaluation import compare_scores

        both = [(x.pdf_score, y.pdf_score, self.endpoint_p[x.pair]) for x, y in
                zip(self.records[a], self.records[b], strict=True) if x.success and y.success]
        arr = np.array(both, dtype=np.float64).reshape(-1, 3)
        c = compare_scores(arr[:, 0], arr[:, 1], arr[:, 2], rtol=_TIE_RTOL)
        n = c.n_both
        return {"a": a, "b": b, "n_both": n, "n_higher": c.n_higher, "n_equal": c.n_equal,
                "n_both_endpoint_bound": c.n_at_bound, "n_lower": c.n_lower,
                "fraction_higher": c.n_higher / n if n else float("nan"),
                "median_a": c.median_a, "median_b": c.median_b}

    def comparisons(self) -> list[dict[str, Any]]:
        """TANGO's paired PDF comparison against every other planner (if TANGO ran)."""
        if "tango" not in self.records:
            return []
        return [self.compare_pdf("tango", k) for k in self.planners if k != "tango"]

    def targets(self) -> list[Target]:
        """The issue's targets, evaluated on this run (never adjusted to pass)."""
        out: list[Target] = []
        have = set(self.planners)
        med = {k: float(np.median(v)) if (v := self.values(k, "pdf_score")).size else np.nan
               for k in self.planners}
        for b in _RRT_KEYS:
            name = f"TANGO median PDF score ≥ {LABELS[b]}'s, higher on ≥ 80 % of pairs"
            if not {"tango", b} <= have:
                out.append(Target(name, "not run", None))
                continue
            c = self.compare_pdf("tango", b)
            ok = bool(med["tango"] >= med[b] and c["fraction_higher"] >= 0.8)
            out.append(Target(name, f"median {med['tango']:.4g} vs {med[b]:.4g}; higher on "
                                    f"{c['n_higher']}/{c['n_both']} pairs "
                                    f"({100 * c['fraction_higher']:.0f} %)", ok))
        if "tango" in have:
            w = self.values("tango", "n_waypoints")
            mw = float(np.median(w)) if w.size else np.nan
            out.append(Target("TANGO median waypoints ≤ 4", f"{mw:g}", bool(mw <= 4)))
        else:
            out.append(Target("TANGO median waypoints ≤ 4", "not run", None))
        name = "TANGO median duration ≤ 1.5 × RRT+simplify's"
        if {"tango", "rrt-simplify"} <= have:
            dt = self.values("tango", "duration_s")
            dr = self.values("rrt-simplify", "duration_s")
            if dt.size and dr.size:
                ratio = float(np.median(dt) / np.median(dr))
                out.append(Target(name, f"{np.median(dt):.3g} s vs {np.median(dr):.3g} s "
                                        f"(×{ratio:.2f})", bool(ratio <= 1.5)))
            else:
                out.append(Target(name, "no successes", False))
        else:
            out.append(Target(name, "not run", None))
        for k in self.planners:
            name = f"{LABELS[k]} success ≥ 95 %"
            sr, safe = self.success_rate(k), self.safe_rate(k)
            measured = f"{100 * sr:.0f} % (safe trajectory: {100 * safe:.0f} %)"
            if k in _OMPL_KEYS and self.options.time_limit < 1.0:
                out.append(Target(name + " (given ≥ 1 s)", measured + f"; time limit "
                                  f"{self.options.time_limit:g} s < 1 s: not applicable", None))
            else:
                out.append(Target(name, measured, bool(sr >= 0.95)))
        name = "TANGO (with its fallback) solves every pair a baseline solves"
        others = [k for k in self.planners if k not in ("tango", "ablation")]
        if "tango" in have and others:
            missed = self.missed_pairs(others)
            out.append(Target(name, "all" if not missed else f"missed pairs {missed}",
                              not missed))
        else:
            out.append(Target(name, "not run", None))
        return out

    def missed_pairs(self, others: list[str]) -> list[int]:
        """Pairs some planner of ``others`` solved and TANGO did not."""
        tango = {r.pair: r.success for r in self.records.get("tango", ())}
        return sorted({r.pair for k in others for r in self.records[k]
                       if r.success and not tango.get(r.pair, False)})

    def fallback_pairs(self) -> list[tuple[int, str, str, bool]]:
        """TANGO's pairs answered by a fallback: ``(pair, fallback, graph status, success)``."""
        return [(r.pair, str(r.info["fallback"]), str(r.info.get("graph_status")), r.success)
                for r in self.records.get("tango", ()) if r.info.get("fallback")]

    # ----------------------------------------------------------------------------- outputs
    def to_json(self, *, command: str = "", machine: dict[str, Any] | None = None
                ) -> dict[str, Any]:
        """The ``results.json`` object (per pair, per planner, summary, targets, maps)."""
        from dataclasses import asdict

        pairs = []
        for i in range(self.pairs.shape[0]):
            s, g = self.pairs[i]
            pairs.append({"index": i, "start": s.tolist(), "goal": g.tolist(),
                          "distance": float(np.linalg.norm(s - g)),
                          "endpoint_p": float(self.endpoint_p[i]),
                          "direct_valid": bool(self.direct_valid[i]),
                          "planners": {k: self.records[k][i].to_json() for k in self.planners}})
        return {
            "benchmark": "plan", "robot": self.robot, "dof": self.dof, "command": command,
            "seed": self.seed_entropy, "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
            "machine": machine or {}, "options": asdict(self.options),
            "protocol": {"n_pairs": int(self.pairs.shape[0]), "min_distance": self.min_distance,
                         "min_distance_rule": "||q_s - q_g|| >= 0.45 * ||upper - lower||",
                         "tau": self.tau,
                         "trajectory": "time_parameterize(method='stop', max_step="
                                       f"{self.options.max_step}) for every planner",
                         "pdf_score": "min true p over the trajectory samples"},
            "maps": self.maps, "prepare_time_s": self.prepare_time_s,
            "n_direct_valid": int(self.direct_valid.sum()),
            "summary": self.summary(), "comparisons": self.comparisons(),
            "targets": [asdict(t) for t in self.targets()],
            "wall_time_s": self.wall_time_s, "pairs": pairs,
        }

    def to_markdown(self, *, command: str = "", machine: str = "") -> str:
        """The ``results.md`` report: summary tables, paired comparison, targets, maps."""
        from tango_planner._format import format_table

        o = self.options
        summ = self.summary()
        lines = [f"## tango bench plan — {self.robot}, {self.pairs.shape[0]} pairs, seed "
                 f"{self.seed_entropy}", ""]
        if command:
            lines += [f"command: `{command}`", ""]
        lines += [f"Pairs: safe (τ = {self.tau:.4g}), ‖q_s − q_g‖ ≥ 0.45·‖upper − lower‖ = "
                  f"{self.min_distance:.3f} rad. Every path is time-parameterized by the same "
                  f"call (rest to rest, exact polyline, stop at vertices, robot velocity and "
                  f"acceleration limits); PDF score = min true p over its samples "
                  f"(≤ {o.max_step:g} rad apart). OMPL: {o.time_limit:g} s per query, motions "
                  f"checked at {o.resolution:g} rad."
                  + (f" PRM roadmap grown once for {self.prepare_time_s.get('prm', 0.0):.2f} s "
                     f"(excluded from planning time)." if "prm" in self.records else "")
                  + " Statistics over solved pairs."
                  + f" The straight segment q_s → q_g is itself safe on "
                  f"{int(self.direct_valid.sum())}/{self.direct_valid.size} pairs.", ""]
        rows = []
        for k in self.planners:
            s = summ[k]
            rows.append([LABELS[k], f"{100 * s['success_rate']:.0f} %",
                         f"{100 * s['safe_trajectory_rate']:.0f} %",
                         *[_fmt(s[m]["median"]) for m, _ in METRICS],
                         _pct(s["endpoint_limited_rate"])])
        lines += ["### Medians", "", format_table(
            ["planner", "success", "safe traj.", *[lab for _, lab in METRICS],
             "PDF = endpoint bound"], rows), "",
            "\"PDF = endpoint bound\": solved pairs whose PDF score is min(p(q_s), p(q_g)), "
            "i.e. the worst point is the start or the goal and no planner can score higher.",
            ""]
        rows = []
        for m, lab in METRICS:
            for k in self.planners:
                st = summ[k][m]
                rows.append([lab, LABELS[k], st["n"], _fmt(st["median"]), _fmt(st["mean"]),
                             _fmt(st["p10"]), _fmt(st["p90"])])
        lines += ["### Median / mean / p10 / p90", "",
                  format_table(["metric", "planner", "n", "median", "mean", "p10", "p90"], rows),
                  ""]
        comps = self.comparisons()
        if comps:
            rows = [[LABELS[c["b"]], c["n_both"],
                     f"{c['n_higher']} ({_pct(c['fraction_higher'])})", c["n_equal"],
                     c["n_both_endpoint_bound"], c["n_lower"], _fmt(c["median_a"]),
                     _fmt(c["median_b"])] for c in comps]
            lines += ["### TANGO's PDF score, paired per pair (pairs both solved)", "",
                      format_table(["vs", "pairs", "TANGO higher", "equal",
                                    "both at endpoint bound", "TANGO lower", "TANGO median",
                                    "other median"], rows), "",
                      "\"both at endpoint bound\": both scores equal min(p(q_s), p(q_g)), a tie "
                      "forced by the definition of the score (no path can be higher).", ""]
        rows = [[t.name, t.measured, {True: "met", False: "NOT met", None: "n/a"}[t.met]]
                for t in self.targets()]
        lines += ["### Targets", "", format_table(["target", "measured", "status"], rows), ""]
        if "tango" in self.records:
            fb = self.fallback_pairs()
            lines += ["### TANGO pairs answered by a fallback (the graph missed them)", "",
                      format_table(["pair", "fallback", "graph status", "solved"],
                                   [list(f) for f in fb]) if fb else "none", ""]
        if self.maps:
            rows = []
            for name, mp in self.maps.items():
                bt = mp.get("build_time_s")
                rows.append([name, mp.get("sampler", "?"), mp.get("n_regions", "?"),
                             mp.get("n_edges", "?"), _pct(mp.get("coverage", np.nan)),
                             _pct(mp.get("coverage_best_half", np.nan)),
                             mp.get("n_metric_evals", "?"),
                             f"{bt:.1f}" if isinstance(bt, float) else "offline (not recorded)"])
            lines += ["### Maps (TANGO on TT draws vs the uniform-draw ablation)", "",
                      format_table(["map", "sampler", "regions", "edges", "coverage",
                                    "coverage (best-p half)", "sampling metric evals",
                                    "build time [s]"], rows), ""]
            for name, mp in self.maps.items():
                if mp.get("option_mismatch"):
                    lines += [f"warning: {name} map options differ from the main map's: "
                              f"{mp['option_mismatch']}", ""]
        irreproducible = [LABELS[k] for k in self.planners if k == "prm"]
        if irreproducible:
            lines += [f"Not bit-reproducible: {', '.join(irreproducible)} (time-based roadmap "
                      f"growth); all other planners give identical results for the same seed "
                      f"(RRT/RRTConnect unless their time limit is hit).", ""]
        if machine:
            lines.append(machine)
        return "\n".join(lines)

    def figure(self, path: str) -> str:
        """Paper-style box plots (duration, PDF score, waypoints, planning time) to ``path``."""
        from tango_planner.viz import box_plots

        data = {LABELS[k]: {m: self.values(k, m).tolist() for m, _ in METRICS}
                for k in self.planners}
        metrics = [("duration_s", "trajectory duration [s]"), ("pdf_score", "PDF score (min p)"),
                   ("n_waypoints", "waypoints"), ("plan_time_s", "planning time [s]")]
        return box_plots(data, path, metrics=metrics,
                         title=f"{self.robot}: {self.pairs.shape[0]} random pairs, seed "
                               f"{self.seed_entropy}")


def _fmt(v: float) -> str:
    if v is None or not np.isfinite(v):
        return "–"
    return f"{v:.4g}"


def _pct(v: float) -> str:
    if v is None or not np.isfinite(v):
        return "–"
    return f"{100 * v:.1f} %"


def map_facts(cspace_map: CSpaceMap) -> dict[str, Any]:
    """Sampler, regions, edges, coverage and build time of a map (from its build report)."""
    rep = cspace_map.report
    cov = rep.coverage
    total = rep.timings_s.get("total")  # timings are kept only with --record-timings
    sampler = cspace_map.options.sampler
    draws = rep.samples.n_good_draws + rep.samples.n_bad_draws
    # the sampling budget: TT-cross evaluations + draws (tt), or the uniform draws alone
    # (the uniform build still runs the TT-cross, only to size its budget; not counted)
    budget = draws + (rep.tt.n_evals if sampler == "tt" else 0)
    return {"sampler": sampler,
            "seed": cspace_map.seed, "n_regions": int(cspace_map.graph.n_regions),
            "n_edges": int(cspace_map.graph.n_edges),
            "coverage": float(cov.coverage),
            "coverage_best_half": float(cov.coverage_best_half),
            "safe_fraction": float(cov.safe_fraction),
            "n_metric_evals": budget,
            "tau": float(cspace_map.safe_set.tau),
            "build_time_s": float(total) if total is not None else None}


def ablation_options(cspace_map: CSpaceMap, workers: int | None,
                     obstacle_safe_samples: int | None = None) -> BuildOptions:
    """The build options of the uniform-sampler ablation of ``cspace_map``.

    Parameters
    ----------
    cspace_map : CSpaceMap
        A TT-sampler map.
    workers : int or None
        Region-growing workers (None: the map's own).
    obstacle_safe_samples : int, optional
        The ablation's obstacle-stage safe-draw cap (None: the map's own).

    Returns
    -------
    BuildOptions
        The map's options with ``sampler="uniform"``.

    Raises
    ------
    ConfigError
        The map is itself a uniform-sampler map.
    """
    if cspace_map.options.sampler == "uniform":
        raise ConfigError("MAP was built with sampler='uniform' (it is an ablation map); "
                          "expected a TT-sampler map")
    opts = cspace_map.options.with_flat(sampler="uniform")
    if obstacle_safe_samples is not None:
        opts = opts.with_flat(obstacle_safe_samples=int(obstacle_safe_samples))
    return opts if workers is None else replace(opts, workers=int(workers))


def ablation_obstacle_cap(cspace_map: CSpaceMap) -> int:
    """The obstacle stage's safe-draw cap ``tango bench plan`` gives the ablation map.

    ``max(200 000, 2 (n_good + n_bad))``: above every safe-draw count of the TT maps and of the
    planar3 / panda4 ablations (at most ≈ 150 000), so those are unchanged, while the panda7
    ablation (the TT-cross's 9.5 M evaluations become ≈ 7 M safe uniform draws, whose one-cluster
    hull needs a QP per swallowed point) finishes: docs/results.md §11.
    """
    o = cspace_map.options
    return max(200_000, 2 * (int(o.n_good or 0) + int(o.n_bad or 0)))


def build_ablation_map(cspace_map: CSpaceMap, *, workers: int | None = None,
                       progress: bool = False,
                       obstacle_safe_samples: int | None = None) -> CSpaceMap:
    """Build the uniform-sampler ablation of ``cspace_map``: same options and seed,
    ``sampler="uniform"``.

    Parameters
    ----------
    cspace_map : CSpaceMap
        A TT-sampler map with build options in its provenance and an integer seed.
    workers : int, optional
        Region-growing workers (results do not depend on it); default: the stored value or 2.
    progress : bool
        Stage progress bar on stderr.
    obstacle_safe_samples : int, optional
        ``BuildOptions.obstacle_safe_samples`` of the ablation (default: the map's own, 0 = all
        safe draws); ``tango bench plan`` passes :func:`ablation_obstacle_cap`.

    Returns
    -------
    CSpaceMap
        The ablation map: uniform draws, otherwise built as ``cspace_map`` was.

    Raises
    ------
    ConfigError
        No stored options, no integer seed, or the map is itself a uniform-sampler map.
    """
    from tango_planner.mapping.build import build_map

    opts = ablation_options(cspace_map, workers, obstacle_safe_samples)
    if cspace_map.seed is None:
        raise ConfigError("the map has no integer build seed, so the ablation map cannot be "
                          "rebuilt with the same seed; hint: pass --ablation-map PATH")
    return build_map(cspace_map.robot, opts, rng=int(cspace_map.seed), progress=progress)


def _option_mismatch(main: CSpaceMap, other: CSpaceMap) -> dict[str, Any]:
    a = main.options.to_dict()
    b = other.options.to_dict()
    skip = {"sampler", "workers"}
    return {k: [a.get(k), b.get(k)] for k in sorted(set(a) | set(b))
            if k not in skip and a.get(k) != b.get(k)}


def _record(planner: str, pair: int, seed: int, sq: ScoredQuery, keep_trajectory: bool,
            dof: int) -> PairRecord:
    """The record of one scored query (NaN metrics when it failed)."""
    out, ev = sq.outcome, sq.evaluation
    info = dict(out.info)
    nan = float("nan")
    if ev is None:
        if sq.error is not None:
            info["trajectory_error"] = sq.error
        wps = out.waypoints if sq.error is not None else np.zeros((0, dof))
        return PairRecord(planner, pair, seed, False, sq.status, out.plan_time_s, 0.0, nan, nan,
                          nan, None, 0, None, wps, info)
    return PairRecord(planner, pair, seed, True, out.status, out.plan_time_s,
                      float(ev.n_waypoints), ev.path_length, ev.duration_s, ev.pdf_score,
                      ev.safe, ev.n_unsafe, ev.unsafe_reason, out.waypoints, info,
                      ev.trajectory if keep_trajectory else None)


def _check_ablation_map(main: CSpaceMap, ablation_map: CSpaceMap | None) -> None:
    """Raise ConfigError unless ``ablation_map`` is given, of the same robot and safe set."""
    robot, tau = main.robot, main.safe_set.tau
    if ablation_map is None:
        raise ConfigError("planner 'ablation' needs the uniform-sampler map; build it with "
                          "build_ablation_map(map) or drop 'ablation' from planners")
    if ablation_map.robot.name != robot.name or ablation_map.robot.dof != robot.dof:
        raise ConfigError(f"ablation map is for {ablation_map.robot.name!r} "
                          f"({ablation_map.robot.dof} DoF), expected {robot.name!r}")
    if not np.isclose(ablation_map.safe_set.tau, tau, rtol=1e-9, atol=0.0):
        raise ConfigError(f"ablation map has τ = {ablation_map.safe_set.tau:.6g}, the main "
                          f"map τ = {tau:.6g}; expected the same safe set")


def _adapters(cspace_map: CSpaceMap, ablation_map: CSpaceMap | None, opts: BenchPlanOptions
              ) -> dict[str, PlannerAdapter]:
    """One adapter per planner key of ``opts``, in run order (RRT's two views share a solve)."""
    from tango_planner.baselines import OmplOptions
    from tango_planner.studies.planners import OmplAdapter, TangoAdapter, shared_rrt_adapters

    safe_set = cspace_map.safe_set
    adapters: dict[str, PlannerAdapter] = {}
    shared: dict[str, PlannerAdapter] = {}
    if set(_RRT_KEYS) <= set(opts.planners):
        # one RRT solve per pair for both views (same seed: FAMILY puts them together)
        raw, simplified = shared_rrt_adapters(safe_set, OmplOptions(
            planner="rrt", time_limit=opts.time_limit, resolution=opts.resolution))
        shared = {"rrt": raw, "rrt-simplify": simplified}
    for k in opts.planners:
        if k in shared:
            adapters[k] = shared[k]
        elif k == "tango":
            adapters[k] = TangoAdapter(cspace_map, LABELS[k])
        elif k == "ablation" and ablation_map is not None:
            adapters[k] = TangoAdapter(ablation_map, LABELS[k])
        else:
            adapters[k] = OmplAdapter(safe_set, OmplOptions(
                planner=_OMPL_NAME[k], time_limit=opts.time_limit, resolution=opts.resolution,
                simplify=k == "rrt-simplify", roadmap_time=opts.roadmap_time))
    return adapters


def run_benchmark(cspace_map: CSpaceMap, options: BenchPlanOptions | None = None, *,
                  rng: RngLike = 0, ablation_map: CSpaceMap | None = None) -> BenchmarkResult:
    """Run the TANGO-vs-baselines protocol on ``cspace_map``.

    Parameters
    ----------
    cspace_map : CSpaceMap
        The TANGO map; its safe set is the validity of every planner and of the scores.
    options : BenchPlanOptions, optional
    rng : int, Generator or None
        Benchmark seed (pairs and every per-query seed derive from it; see the module notes).
    ablation_map : CSpaceMap, optional
        The uniform-sampler map (required when ``"ablation"`` is among the planners; see
        :func:`build_ablation_map`).

    Returns
    -------
    BenchmarkResult

    Raises
    ------
    ConfigError
        ``"ablation"`` requested without an ablation map, or an ablation map of another robot
        or safety threshold; no pairs satisfying the distance rule found.
    """
    from tango_planner.studies.evaluation import (
        direct_valid,
        endpoint_bound,
        pair_seed,
        score_query,
        seed_entropy,
    )
    from tango_planner.studies.pairs import MIN_DISTANCE_FRACTION, random_pairs

    opts = options or BenchPlanOptions()
    t_start = time.perf_counter()
    robot = cspace_map.robot
    safe_set = cspace_map.safe_set
    if "ablation" in opts.planners:
        _check_ablation_map(cspace_map, ablation_map)
    entropy = seed_entropy(rng)
    pairs = random_pairs(safe_set, opts.n_pairs, np.random.default_rng(
        np.random.SeedSequence(entropy)))
    min_distance = MIN_DISTANCE_FRACTION * float(np.linalg.norm(robot.extent))

    adapters = _adapters(cspace_map, ablation_map, opts)
    prepare = {k: a.prepare() for k, a in adapters.items()}

    recs: dict[str, list[PairRecord]] = {k: [] for k in opts.planners}
    it: Any = range(opts.n_pairs)
    if opts.progress:
        from tqdm import tqdm

        it = tqdm(it, desc=f"bench plan {robot.name}", unit="pair", file=sys.stderr)
    for i in it:
        s, g = pairs[i]
        for k, a in adapters.items():
            seed = pair_seed(entropy, i, FAMILY[k])
            sq = score_query(a, safe_set, s, g, seed, opts.max_step)
            recs[k].append(_record(k, i, seed, sq, opts.keep_trajectories, robot.dof))
    maps = {"main": map_facts(cspace_map)}
    if "ablation" in opts.planners and ablation_map is not None:
        maps["ablation"] = {**map_facts(ablation_map),
                            "option_mismatch": _option_mismatch(cspace_map, ablation_map)}
    return BenchmarkResult(
        robot=robot.name, dof=robot.dof, seed_entropy=entropy, options=opts, pairs=pairs,
        min_distance=min_distance, tau=float(safe_set.tau),
        direct_valid=direct_valid(safe_set, pairs, opts.max_step),
        endpoint_p=endpoint_bound(safe_set, pairs),
        records={k: tuple(v) for k, v in recs.items()}, prepare_time_s=prepare, maps=maps,
        wall_time_s=time.perf_counter() - t_start)


# --------------------------------------------------------------------------------------- CLI
def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Command-line arguments of the benchmark."""
    parser.add_argument("map", help="TANGO map file (tango build ROBOT -o MAP)")
    parser.add_argument("--pairs", type=int, default=100, help="random start/goal pairs")
    parser.add_argument("--seed", type=int, default=0, help="benchmark seed (pairs, OMPL seeds)")
    parser.add_argument("--json", action="store_true",
                        help="print results.json to stdout instead of the Markdown report")
    parser.add_argument("--out", default=None,
                        help="output directory (default bench-out/plan-<robot>)")
    parser.add_argument("--time-limit", type=float, default=5.0,
                        help="OMPL seconds per query (default 5)")
    parser.add_argument("--roadmap-time", type=float, default=5.0,
                        help="PRM roadmap growth before the first query, s (default 5)")
    parser.add_argument("--planners", nargs="+", choices=PLANNERS, default=list(PLANNERS),
                        help="planners to run (default: all)")
    parser.add_argument("--ablation-map", default=None,
                        help="uniform-sampler map (default: build it from MAP's options and "
                             "seed, and save it in the output directory)")
    parser.add_argument("--workers", type=int, default=None,
                        help="workers for building the ablation map (results do not depend "
                             "on it)")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


def benchmark_map(cmap: CSpaceMap, options: BenchPlanOptions, *, seed: int, out_dir: str,
                  ablation_map: CSpaceMap | None = None, workers: int | None = None
                  ) -> BenchmarkResult:
    """:func:`run_benchmark` on ``cmap``, building the ablation map when it is needed.

    Parameters
    ----------
    cmap : CSpaceMap
    options : BenchPlanOptions
    seed : int
        Benchmark seed.
    out_dir : str
        Where a built ablation map is saved (``ablation-uniform.tmap``, with timings).
    ablation_map : CSpaceMap, optional
        A prebuilt uniform-sampler map (default: built from ``cmap``'s options and seed with
        :func:`ablation_obstacle_cap`, when ``"ablation"`` is among the planners).
    workers : int, optional
        Workers of the ablation build.

    Returns
    -------
    BenchmarkResult
        With the ablation's build time and file in ``maps["ablation"]`` when built here.
    """
    import os

    from tango_planner.mapping import save_map

    build_time = None
    path = os.path.join(out_dir, "ablation-uniform.tmap")
    if "ablation" in options.planners and ablation_map is None:
        t0 = time.perf_counter()
        ablation_map = build_ablation_map(cmap, workers=workers, progress=options.progress,
                                          obstacle_safe_samples=ablation_obstacle_cap(cmap))
        build_time = time.perf_counter() - t0
        save_map(ablation_map, path, include_timings=True)
    res = run_benchmark(cmap, options, rng=seed, ablation_map=ablation_map)
    if build_time is not None and "ablation" in res.maps:
        res.maps["ablation"]["build_time_s"] = build_time
        res.maps["ablation"]["file"] = path
    return res


def write_results(res: BenchmarkResult, out_dir: str, command: str) -> tuple[dict[str, Any], str]:
    """Write ``results.json``, ``results.md`` and ``figure.png`` of ``res`` to ``out_dir``.

    Returns
    -------
    obj : dict
        The JSON object written (plain JSON types).
    markdown : str
        The report written.
    """
    import json
    import os

    from tango_planner._format import to_jsonable
    from tango_planner.studies.machine import machine_info, machine_line

    rev = _git_revision()
    mline = machine_line() + (f"; tango-planner git {rev['commit'][:10]}"
                              f"{' (uncommitted changes in src/)' if rev['dirty'] else ''}"
                              if rev else "")
    obj = to_jsonable(res.to_json(command=command, machine={**machine_info(), "line": mline,
                                                            "git": rev}))
    write_text(os.path.join(out_dir, "results.json"), json.dumps(obj, indent=1))
    md = res.to_markdown(command=command, machine=mline)
    write_text(os.path.join(out_dir, "results.md"), md + "\n")
    res.figure(os.path.join(out_dir, "figure.png"))
    return obj, md


def run(args: argparse.Namespace) -> int:
    """Run the benchmark, write results.json / results.md / figure.png, print the report."""
    import json
    import os
    import shlex

    from tango_planner.mapping import load_map

    cmap = load_map(args.map)
    out_dir = args.out or os.path.join("bench-out", f"plan-{cmap.robot.name}")
    os.makedirs(out_dir, exist_ok=True)
    opts = BenchPlanOptions(n_pairs=args.pairs, planners=tuple(args.planners),
                            time_limit=args.time_limit, roadmap_time=args.roadmap_time,
                            progress=not args.quiet)
    ablation = None
    if "ablation" in opts.planners and args.ablation_map:
        ablation = load_map(args.ablation_map)
    res = benchmark_map(cmap, opts, seed=args.seed, out_dir=out_dir, ablation_map=ablation,
                        workers=args.workers)
    command = " ".join(["tango bench plan", *map(shlex.quote, sys.argv[3:])]) \
        if sys.argv[1:3] == ["bench", "plan"] else " ".join(map(shlex.quote, sys.argv))
    obj, md = write_results(res, out_dir, command)
    if args.json:
        print(json.dumps(obj))
    else:
        print(md)
        print(f"\nwritten: {out_dir}/results.json, results.md, figure.png")
    return 0


def _git_revision() -> dict[str, Any] | None:
    """Commit of the source tree the package runs from, and whether ``src/`` has changes."""
    import os
    import subprocess

    here = os.path.dirname(os.path.abspath(__file__))
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                                text=True, timeout=10, check=True).stdout.strip()
        status = subprocess.run(["git", "status", "--porcelain", "--", "."],
                                cwd=os.path.dirname(os.path.dirname(here)),
                                capture_output=True, text=True, timeout=10,
                                check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return {"commit": commit, "dirty": bool(status.strip())} if commit else None


def main() -> int:
    """``python -m tango_planner.bench.plan``."""
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.plan",
                                     description=DESCRIPTION)
    add_arguments(parser)
    return run(parser.parse_args())


if __name__ == "__main__":
    raise SystemExit(main())
