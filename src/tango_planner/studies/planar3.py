"""The paper's planar 3-DoF study (§VII-A, Figs. 5–8): densities, draws, map, query, report.

Run by ``tango demo`` (one repetition) and ``tango bench planar3`` (with timings).

What it computes, on the built-in ``planar3`` arm (unit links, ±2.8 rad):

1. **Densities and their tensor trains.** For the Yoshikawa density (γ = 0.1, the paper's Fig. 5)
   and the Riemannian density (γ = 1.0, Figs. 7–8): TT-cross on the ``bins³`` grid (paper reshape,
   ``bins = 128`` → ``8⁷``), then the exact density and the TT on the (q2, q3) plane of bin
   centres at the middle q1 bin. The planar density does not depend on q1 (joint 1 rotates the
   whole arm; the study measures this as ``q1 variation``, the largest change of the exact p over
   q1 on the grid), so that plane shows the whole density. Errors: the relative Frobenius error of
   the TT on that plane and on the **whole grid** (every cell, exact vs TT), and the largest
   absolute error on the grid.
2. **Samples near singularities** (the comparison that made the paper keep the Riemannian
   metric). ``n_draws`` configurations are drawn from each TT (jittered inside their bins) and,
   as a baseline, uniformly in the joint box. Every draw is classified by criteria that do not
   depend on the metric that produced it:

   * **near-singular**: ``σ_min(J(q)) < smin_threshold`` (default 0.25 m, a quarter of a link),
     with ``J`` the 2×3 translational TCP Jacobian; this is the headline number, with a 95 %
     Wilson interval;
   * ``p_R < τ_R``: unsafe for the Riemannian safe set (τ_R = the 0.2 quantile of p_R over uniform
     samples, as in the map);
   * ``p_Y < τ_Y``: unsafe for the Yoshikawa safe set defined the same way (so neither metric is
     judged only by its own yardstick).

3. **Map, query, motion.** The default map, identical to ``tango build planar3 --seed S``; the
   query is chosen by a fixed rule (:func:`choose_query`): ``n_candidates`` seeded random safe
   pairs at ≥ 0.45 of the box diagonal (the paper's protocol, :func:`random_pairs`) are planned and
   the successful one with at least ``min_waypoints`` waypoints and the largest start–goal distance
   is kept. Figures: regions (blue), obstacle hulls (red) and the path (white) in joint space;
   the executed arm motion in the workspace from start (red) to goal (green).

Outputs in ``--out``: ``density.png``, ``singularity.png``, ``regions.png``,
``regions_projections.png``, ``motion.png``,
``summary.md``, ``summary.json``, ``plan.json``, ``planar3.tmap`` and a self-contained
``report.html``. Timings are medians over ``--runs`` repetitions (TT-cross, planning the chosen
query); ``tango demo`` runs the same code with one repetition.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner import __version__
from tango_planner._format import format_table, to_jsonable
from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, InputError
from tango_planner.io.atomic import write_text
from tango_planner.mapping import build_map, format_summary, save_map
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.mapping.options import BuildOptions
from tango_planner.metrics import DensityOptions, make_density, make_safe_set
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.fallback import FallbackOptions
from tango_planner.planning.plan import PlanOptions, PlanResult
from tango_planner.planning.session import plan
from tango_planner.robots import PLANAR_DEFAULTS, get_robot
from tango_planner.robots.planar import PlanarKinematics
from tango_planner.robots.robot import Robot
from tango_planner.studies.machine import machine_line
from tango_planner.studies.pairs import random_pairs
from tango_planner.tt import CrossOptions, JointGrid, cross_approximate, sample_configs
from tango_planner.tt.tensor_train import TensorTrain
from tango_planner.viz import planar_motion, regions_3d
from tango_planner.viz.planar import (
    DensityPanel,
    density_comparison,
    region_projections,
    singularity_histogram,
)
from tango_planner.viz.report import (
    Section,
    html_image,
    html_markdown,
    html_paragraph,
    html_pre,
    html_table,
    write_html_report,
)

__all__ = [
    "FIGURES",
    "DensityStudy",
    "Planar3Study",
    "QueryChoice",
    "SingularityStats",
    "StudyOptions",
    "choose_query",
    "density_study",
    "prepare_out_dir",
    "run_study",
    "singularity_stats",
    "summary_json",
    "summary_markdown",
    "wilson_interval",
    "write_outputs",
]

FloatArray = NDArray[np.float64]
Log = Callable[[str], None]

#: Figure file names written by :func:`write_outputs`.
FIGURES = {"density": "density.png", "singularity": "singularity.png", "regions": "regions.png",
           "projections": "regions_projections.png", "motion": "motion.png"}


def _quiet(_: str) -> None:
    return None


# --------------------------------------------------------------------------------- options
@dataclass(frozen=True)
class StudyOptions:
    """Options of the planar 3-DoF study (defaults: the paper's §VII-A values).

    Attributes
    ----------
    bins : int
        Grid bins per joint for the two density TTs (paper 128), ≥ 4.
    tt_rtol : float
        TT-cross relative validation error target, in (0, 1).
    yoshikawa_gamma : float
        γ of the Yoshikawa density (paper Fig. 5: 0.1), > 0.
    riemannian_gamma : float
        γ of the Riemannian density (paper: 1.0), > 0.
    tau_quantile : float
        τ_R and τ_Y are this quantile of p over uniform samples (the map's default 0.2), in (0, 1).
    n_draws : int
        Draws per sampler for the singularity comparison, ≥ 1.
    n_overlay : int
        Draws shown on the density figure, ≥ 0.
    smin_threshold : float
        Near-singular means σ_min(J) below this (m), > 0.
    full_grid_error : bool
        Compare exact and TT on every grid cell (``bins³`` metric evaluations).
    n_timing_runs : int
        Repetitions of the TT-cross and of the chosen query's planning for median times, ≥ 1.
    n_candidates : int
        Random start/goal pairs planned to choose the query, ≥ 1.
    min_waypoints : int
        A chosen query's path has at least this many waypoints when any candidate's has, ≥ 2.
    build : BuildOptions
        Options of the map (default: ``tango build planar3``'s).
    """

    bins: int = 128
    tt_rtol: float = 1e-3
    yoshikawa_gamma: float = PLANAR_DEFAULTS.gamma_yoshikawa
    riemannian_gamma: float = PLANAR_DEFAULTS.gamma_riemannian
    tau_quantile: float = 0.2
    n_draws: int = 10_000
    n_overlay: int = 2_000
    smin_threshold: float = 0.25
    full_grid_error: bool = True
    n_timing_runs: int = 1
    n_candidates: int = 8
    min_waypoints: int = 3
    build: BuildOptions = field(default_factory=BuildOptions)

    def __post_init__(self) -> None:
        checks = [
            (self.bins >= 4, f"bins must be >= 4, got {self.bins}"),
            (0.0 < self.tt_rtol < 1.0, f"tt_rtol must be in (0, 1), got {self.tt_rtol}"),
            (self.yoshikawa_gamma > 0 and self.riemannian_gamma > 0,
             f"gammas must be > 0, got {self.yoshikawa_gamma}, {self.riemannian_gamma}"),
            (0.0 < self.tau_quantile < 1.0,
             f"tau_quantile must be in (0, 1), got {self.tau_quantile}"),
            (self.n_draws >= 1, f"n_draws must be >= 1, got {self.n_draws}"),
            (self.n_overlay >= 0, f"n_overlay must be >= 0, got {self.n_overlay}"),
            (math.isfinite(self.smin_threshold) and self.smin_threshold > 0,
             f"smin_threshold must be > 0 (m), got {self.smin_threshold}"),
            (self.n_timing_runs >= 1, f"n_timing_runs must be >= 1, got {self.n_timing_runs}"),
            (self.n_candidates >= 1, f"n_candidates must be >= 1, got {self.n_candidates}"),
            (self.min_waypoints >= 2, f"min_waypoints must be >= 2, got {self.min_waypoints}"),
            (isinstance(self.build, BuildOptions),
             f"build must be BuildOptions, got {type(self.build).__name__}"),
        ]
        for ok, msg in checks:
            if not ok:
                raise ConfigError(msg)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable form."""
        out = {k: getattr(self, k) for k in self.__dataclass_fields__ if k != "build"}
        out["build"] = self.build.to_dict()
        return out


# --------------------------------------------------------------------------------- results
@dataclass(frozen=True, eq=False)
class DensityStudy:
    """One density, its TT and its draws (arrays read-only).

    Attributes
    ----------
    metric : str
    gamma, sigma, tau : float
        Density parameters; τ of this metric's safe set (``tau_quantile`` of p, uniform).
    q2_axis, q3_axis : ndarray of shape (bins,)
        Bin centres (rad).
    q1_slice : float
        q1 of the plane (the centre of the middle bin).
    exact_slice, tt_slice : ndarray of shape (bins, bins)
        Exact p and the TT on the plane, ``[i, j]`` at ``(q2_axis[i], q3_axis[j])``.
    slice_rel_error : float
        ``‖tt_slice − exact_slice‖_F / ‖exact_slice‖_F``.
    full_rel_error, full_max_abs_error, q1_variation : float or None
        Over every grid cell: relative Frobenius error, max ``|p_TT − p|``, and
        ``max |p(q1, q2, q3) − p(q1_slice, q2, q3)|`` of the exact density (None when skipped).
    tt_params, n_evals : int
    tt_ranks : tuple of int
    validation_error : float
        TT-cross's own held-out error.
    stop_reason : str
    cross_times_s : tuple of float
        Wall time of each TT-cross repetition (same seed, same result).
    draws : ndarray of shape (n_draws, 3)
        Configurations drawn from the TT, jittered inside their bins.
    draw_time_s : float
    tt : TensorTrain
        The train (paper reshape of the ``bins³`` grid).
    """

    metric: str
    gamma: float
    sigma: float
    tau: float
    q2_axis: FloatArray
    q3_axis: FloatArray
    q1_slice: float
    exact_slice: FloatArray
    tt_slice: FloatArray
    slice_rel_error: float
    full_rel_error: float | None
    full_max_abs_error: float | None
    q1_variation: float | None
    tt_params: int
    n_evals: int
    tt_ranks: tuple[int, ...]
    validation_error: float
    stop_reason: str
    cross_times_s: tuple[float, ...]
    draws: FloatArray
    draw_time_s: float
    tt: TensorTrain

    def __post_init__(self) -> None:
        for name in ("q2_axis", "q3_axis", "exact_slice", "tt_slice", "draws"):
            getattr(self, name).setflags(write=False)

    @property
    def label(self) -> str:
        """``"Yoshikawa, γ = 0.1"`` style label."""
        return f"{self.metric.capitalize()}, γ = {self.gamma:g}"


@dataclass(frozen=True)
class SingularityStats:
    """Metric-independent classification of one sampler's draws (see the module docstring).

    Attributes
    ----------
    sampler : str
    n : int
        Number of draws.
    smin_threshold : float
        Near-singular threshold on σ_min(J) (m).
    n_near_singular : int
        Draws with ``σ_min(J) < smin_threshold``.
    frac_near_singular : float
        ``n_near_singular / n``.
    near_singular_ci : tuple of float
        95 % Wilson score interval of that fraction.
    frac_below_tau_riemannian : float
        Fraction with ``p_R < τ_R``.
    frac_below_tau_yoshikawa : float
        Fraction with ``p_Y < τ_Y``.
    median_sigma_min, q05_sigma_min : float
        Median and 5 % quantile of σ_min(J) (m).
    """

    sampler: str
    n: int
    smin_threshold: float
    n_near_singular: int
    frac_near_singular: float
    near_singular_ci: tuple[float, float]
    frac_below_tau_riemannian: float
    frac_below_tau_yoshikawa: float
    median_sigma_min: float
    q05_sigma_min: float


@dataclass(frozen=True, eq=False)
class QueryChoice:
    """The query chosen by :func:`choose_query` and what was tried.

    Attributes
    ----------
    index : int
        Index of the chosen candidate.
    result : PlanResult
        Its plan (with trajectory).
    candidates : tuple of dict
        Per candidate: ``start``, ``goal``, ``distance``, ``status``, ``n_waypoints``,
        ``path_length``.
    rule : str
        The rule, in words.
    """

    index: int
    result: PlanResult
    candidates: tuple[dict[str, Any], ...]
    rule: str


@dataclass(frozen=True, eq=False)
class Planar3Study:
    """Everything the planar 3-DoF study computed.

    Attributes
    ----------
    options : StudyOptions
    seed : int
    robot : Robot
    densities : tuple of DensityStudy
        Yoshikawa first, Riemannian second.
    singularity : tuple of SingularityStats
        Uniform, Yoshikawa TT, Riemannian TT.
    sigma_min : dict of str to ndarray
        σ_min(J) of every draw per sampler (for the histogram).
    cspace_map : CSpaceMap
    query : QueryChoice
    plan_times_s : tuple of float
        ``plan_time_s`` of each planning repetition of the chosen query.
    timings_s : dict of str to float
        Wall time of the study's stages.
    """

    options: StudyOptions
    seed: int
    robot: Robot
    densities: tuple[DensityStudy, ...]
    singularity: tuple[SingularityStats, ...]
    sigma_min: dict[str, FloatArray]
    cspace_map: CSpaceMap
    query: QueryChoice
    plan_times_s: tuple[float, ...]
    timings_s: dict[str, float]


# --------------------------------------------------------------------------------- stages
def _timed_cross(density: Any, grid: JointGrid, cross: CrossOptions, seed: int, n_runs: int
                 ) -> tuple[TensorTrain, Any, list[float]]:
    """TT-cross of ``density`` on ``grid`` with ``seed``, run ``n_runs`` times (the same train
    each time: the same seed) for its timings; the train, its report and the times (s)."""
    times: list[float] = []
    t0 = time.perf_counter()
    tt, report = cross_approximate(density, grid, cross, rng=np.random.default_rng(seed))
    times.append(time.perf_counter() - t0)
    for _ in range(n_runs - 1):
        t0 = time.perf_counter()
        cross_approximate(density, grid, cross, rng=np.random.default_rng(seed))
        times.append(time.perf_counter() - t0)
    return tt, report, times


def _grid_errors(plane: Callable[[int], tuple[FloatArray, FloatArray]], n_bins: int, centre: int,
                 exact_c: FloatArray, tt_c: FloatArray) -> tuple[float, float, float]:
    """Over every q1 plane of the grid: the TT's relative Frobenius error, its max absolute
    error, and the exact density's max deviation from the centre plane ``centre``."""
    num = den = 0.0
    mx = var = 0.0
    for b1 in range(n_bins):
        ex, ap = (exact_c, tt_c) if b1 == centre else plane(b1)
        num += float(np.sum((ap - ex) ** 2))
        den += float(np.sum(ex**2))
        mx = max(mx, float(np.max(np.abs(ap - ex))))
        var = max(var, float(np.max(np.abs(ex - exact_c))))
    return math.sqrt(num / den), mx, var


def density_study(robot: Robot, metric: str, gamma: float, options: StudyOptions,
                  rng: RngLike = None) -> DensityStudy:
    """Exact density vs TT-cross approximation on the planar arm's (q2, q3) plane and grid.

    Parameters
    ----------
    robot : Robot
        A 3-DoF arm (``planar3``).
    metric : {"riemannian", "yoshikawa"}
    gamma : float
    options : StudyOptions
        ``bins``, ``tt_rtol``, ``tau_quantile``, ``n_draws``, ``full_grid_error``,
        ``n_timing_runs`` are used.
    rng : Generator, int or None
        Seeds the TT-cross (the same child seed for every timing repetition) and the draws.

    Returns
    -------
    DensityStudy

    Raises
    ------
    InputError
        The robot does not have 3 joints.
    ConfigError
        Invalid metric or γ.

    Notes
    -----
    The TT error numbers are exact over the stated point sets (no sampling): every cell of the
    plane, and of the whole grid when ``full_grid_error``. TT-cross itself gives no worst-case
    bound; ``validation_error`` is its held-out estimate.
    """

    if robot.dof != 3:
        raise InputError(f"the planar study needs a 3-DoF arm, got {robot.name!r} with "
                         f"{robot.dof} joints; hint: use 'planar3'")
    gen = as_generator(rng)
    cross_seed, draw_seed = (int(s) for s in gen.integers(0, 2**63 - 1, size=2))
    density = make_density(robot, DensityOptions(metric=metric,  # type: ignore[arg-type]
                                                 gamma=gamma))
    safe = make_safe_set(density, quantile=options.tau_quantile)
    grid = JointGrid.for_robot(robot, bins=options.bins, reshape="paper")
    tt, report, times = _timed_cross(density, grid, CrossOptions(rtol=options.tt_rtol),
                                     cross_seed, options.n_timing_runs)
    B = options.bins
    c = B // 2
    ar = np.arange(B)
    b2, b3 = (x.ravel() for x in np.meshgrid(ar, ar, indexing="ij"))

    def plane(b1: int) -> tuple[FloatArray, FloatArray]:
        b = np.stack([np.full(B * B, b1), b2, b3], axis=1)
        q = grid.bins_to_configs(b)
        return (np.asarray(density(q)).reshape(B, B),
                tt.evaluate(grid.bins_to_multi(b)).reshape(B, B))

    exact_c, tt_c = plane(c)
    full_rel = full_max = q1_var = None
    if options.full_grid_error:
        full_rel, full_max, q1_var = _grid_errors(plane, B, c, exact_c, tt_c)
    t0 = time.perf_counter()
    draws = sample_configs(tt, grid, options.n_draws, np.random.default_rng(draw_seed))
    draw_time = time.perf_counter() - t0
    axis = grid.lower + (ar + 0.5)[:, None] * grid.widths
    return DensityStudy(
        metric=metric, gamma=float(gamma), sigma=float(density.sigma), tau=float(safe.tau),
        q2_axis=np.array(axis[:, 1]), q3_axis=np.array(axis[:, 2]), q1_slice=float(axis[c, 0]),
        exact_slice=exact_c, tt_slice=tt_c,
        slice_rel_error=float(np.linalg.norm(tt_c - exact_c) / np.linalg.norm(exact_c)),
        full_rel_error=full_rel, full_max_abs_error=full_max, q1_variation=q1_var,
        tt_params=int(tt.n_params), n_evals=int(report.n_evals), tt_ranks=tuple(tt.ranks),
        validation_error=float(report.validation_error), stop_reason=str(report.stop_reason),
        cross_times_s=tuple(times), draws=draws, draw_time_s=draw_time, tt=tt)


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion ``k / n`` (95 % for the default ``z``).

    Parameters
    ----------
    k : int
        Successes, ``0 ≤ k ≤ n``.
    n : int
        Trials, ``n ≥ 1``.
    z : float
        Standard-normal quantile of the two-sided level.

    Returns
    -------
    (float, float)
        Lower and upper end, inside ``[0, 1]``; exactly 0 for ``k = 0`` and 1 for ``k = n``.

    Raises
    ------
    ConfigError
        ``n < 1`` or ``k`` outside ``[0, n]``.
    """
    if n < 1 or not 0 <= k <= n:
        raise ConfigError(f"need n >= 1 and 0 <= k <= n, got k = {k}, n = {n}")
    p = k / n
    den = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    lo = 0.0 if k == 0 else max(0.0, centre - half)  # exact ends (no round-off residue)
    hi = 1.0 if k == n else min(1.0, centre + half)
    return lo, hi


def singularity_stats(sampler: str, q: FloatArray, riemannian: SafeSet, yoshikawa: SafeSet,
                      smin_threshold: float) -> tuple[SingularityStats, FloatArray]:
    """Classify draws by metric-independent criteria (see the module docstring).

    Parameters
    ----------
    sampler : str
        Name shown in the table.
    q : ndarray of shape (n, dof)
        Draws, n ≥ 1.
    riemannian, yoshikawa : SafeSet
        The Riemannian and Yoshikawa safe sets (their τ are the thresholds).
    smin_threshold : float
        Near-singular threshold on σ_min(J) (m), > 0.

    Returns
    -------
    stats : SingularityStats
    sigma_min : ndarray of shape (n,)
        σ_min(J(q)) of every draw (m).

    Raises
    ------
    InputError
        ``q`` empty or of the wrong shape, or the two safe sets are of different robots.
    ConfigError
        ``smin_threshold`` not > 0.
    """
    qa = np.asarray(q, dtype=np.float64)
    robot = riemannian.density.robot
    if qa.ndim != 2 or qa.shape[0] == 0 or qa.shape[1] != robot.dof:
        raise InputError(f"draws must have shape (n >= 1, {robot.dof}), got {qa.shape}")
    if yoshikawa.density.robot is not robot and yoshikawa.density.robot.name != robot.name:
        raise InputError("the Riemannian and Yoshikawa safe sets belong to different robots")
    if not (math.isfinite(smin_threshold) and smin_threshold > 0):
        raise ConfigError(f"smin_threshold must be > 0 (m), got {smin_threshold}")
    vals = riemannian.density.evaluate(qa)
    smin = np.asarray(vals.singular_values[:, 0], dtype=np.float64)
    k = int(np.count_nonzero(smin < smin_threshold))
    n = int(qa.shape[0])
    stats = SingularityStats(
        sampler=sampler, n=n, smin_threshold=float(smin_threshold), n_near_singular=k,
        frac_near_singular=k / n, near_singular_ci=wilson_interval(k, n),
        frac_below_tau_riemannian=float(np.mean(vals.p < riemannian.tau)),
        frac_below_tau_yoshikawa=float(np.mean(yoshikawa.density(qa) < yoshikawa.tau)),
        median_sigma_min=float(np.median(smin)), q05_sigma_min=float(np.quantile(smin, 0.05)))
    return stats, smin


def choose_query(cspace_map: CSpaceMap, n_candidates: int = 8, min_waypoints: int = 3,
                 rng: RngLike = 0) -> QueryChoice:
    """Plan seeded random safe pairs and keep the most telling successful one.

    Rule: draw ``n_candidates`` pairs with :func:`~tango_planner.studies.pairs.random_pairs`
    (safe, ≥ 0.45 of the box diagonal apart), plan each with default options; among the
    successful plans with at least ``min_waypoints`` waypoints keep the one with the largest
    start–goal distance (the lowest index on ties); if none has that many waypoints, the
    successful one with the largest distance; if none succeeded, candidate 0 (its failure is
    reported, never hidden).

    Parameters
    ----------
    cspace_map : CSpaceMap
    n_candidates : int
        ≥ 1.
    min_waypoints : int
        ≥ 2.
    rng : Generator, int or None
        Seeds the pairs.

    Returns
    -------
    QueryChoice

    Raises
    ------
    ConfigError
        Invalid counts, or no safe pairs can be drawn.
    """

    if n_candidates < 1 or min_waypoints < 2:
        raise ConfigError(f"need n_candidates >= 1 and min_waypoints >= 2, got {n_candidates}, "
                          f"{min_waypoints}")
    pairs = random_pairs(cspace_map.safe_set, n_candidates, rng)
    graph_only = PlanOptions(fallback=FallbackOptions(enabled=False))  # the map's own answers
    results = [plan(cspace_map, s, g, graph_only) for s, g in pairs]
    dist = np.linalg.norm(pairs[:, 0] - pairs[:, 1], axis=1)
    cands = tuple({"start": s.tolist(), "goal": g.tolist(), "distance": float(d),
                   "status": r.status, "n_waypoints": int(r.waypoints.shape[0]),
                   "path_length": float(r.path_length)}
                  for (s, g), d, r in zip(pairs, dist, results, strict=True))
    ok = [i for i, r in enumerate(results) if r.success]
    rich = [i for i in ok if results[i].waypoints.shape[0] >= min_waypoints]
    pool = rich or ok
    index = max(pool, key=lambda i: (dist[i], -i)) if pool else 0
    rule = (f"{n_candidates} seeded random safe pairs (≥ 0.45 of the joint-box diagonal apart); "
            f"kept: the successful plan with ≥ {min_waypoints} waypoints and the largest "
            f"start–goal distance"
            + ("" if rich else " (none had that many waypoints: largest distance among the "
               "successful)" if ok else " (none succeeded: candidate 0, failure reported)"))
    return QueryChoice(index=index, result=results[index], candidates=cands, rule=rule)


def _singularity_comparison(robot: Robot, dens: tuple[DensityStudy, ...], opts: StudyOptions,
                            gen: np.random.Generator
                            ) -> tuple[list[SingularityStats], dict[str, FloatArray]]:
    """Near-singular fractions of uniform draws (from ``gen``) and of both TTs' draws, with
    every sample's smallest singular value per sampler name."""
    safe_y = make_safe_set(make_density(robot, DensityOptions(metric="yoshikawa",
                                                              gamma=opts.yoshikawa_gamma)),
                           quantile=opts.tau_quantile)
    safe_r = make_safe_set(make_density(robot, DensityOptions(metric="riemannian",
                                                              gamma=opts.riemannian_gamma)),
                           quantile=opts.tau_quantile)
    uniform = gen.uniform(robot.lower, robot.upper, size=(opts.n_draws, robot.dof))
    stats: list[SingularityStats] = []
    smins: dict[str, FloatArray] = {}
    for name, q in (("uniform", uniform), (f"TT {dens[0].label}", dens[0].draws),
                    (f"TT {dens[1].label}", dens[1].draws)):
        st, smin = singularity_stats(name, q, safe_r, safe_y, opts.smin_threshold)
        stats.append(st)
        smins[name] = smin
    return stats, smins


def run_study(options: StudyOptions | None = None, *, seed: int = 0, log: Log | None = None,
              progress: bool = False) -> Planar3Study:
    """Run the planar 3-DoF study: densities + TTs, singularity comparison, map, query.

    Parameters
    ----------
    options : StudyOptions, optional
    seed : int
        Master seed. The map is built with ``rng=seed`` (so it equals
        ``tango build planar3 --seed S`` with the same build options); the TTs, draws and
        pairs use children of ``SeedSequence(seed)``.
    log : callable, optional
        Receives one line per finished stage (the CLI writes them to stderr).
    progress : bool
        Show the map build's stage progress on stderr.

    Returns
    -------
    Planar3Study

    Raises
    ------
    ConfigError
        Invalid options.
    """

    opts = options or StudyOptions()
    say = log or _quiet
    robot = get_robot("planar3")
    kids = np.random.SeedSequence(int(seed)).spawn(5)
    timings: dict[str, float] = {}

    t0 = time.perf_counter()
    dens = tuple(
        density_study(robot, metric, gamma, opts, rng=np.random.default_rng(kid))
        for (metric, gamma), kid in zip(
            (("yoshikawa", opts.yoshikawa_gamma), ("riemannian", opts.riemannian_gamma)),
            kids[:2], strict=True))
    timings["densities_and_tt"] = time.perf_counter() - t0
    for d in dens:
        say(f"{d.label}: TT {d.tt_params} params, plane error {d.slice_rel_error:.2e}"
            + ("" if d.full_rel_error is None else f", grid error {d.full_rel_error:.2e}"))

    t0 = time.perf_counter()
    stats, smins = _singularity_comparison(robot, dens, opts, np.random.default_rng(kids[2]))
    timings["singularity"] = time.perf_counter() - t0
    say("near-singular draws: " + ", ".join(f"{s.sampler} {s.frac_near_singular:.2%}"
                                            for s in stats))

    t0 = time.perf_counter()
    m = build_map(robot, opts.build, rng=int(seed), progress=progress)
    timings["build"] = time.perf_counter() - t0
    say(f"map: {m.graph.n_regions} regions, {m.graph.n_edges} edges, {len(m.obstacle_hulls)} "
        f"obstacle hulls ({timings['build']:.1f} s)")

    t0 = time.perf_counter()
    query = choose_query(m, opts.n_candidates, opts.min_waypoints,
                         rng=np.random.default_rng(kids[3]))
    timings["query_choice"] = time.perf_counter() - t0
    res = query.result
    plan_times = [res.plan_time_s]
    for _ in range(opts.n_timing_runs - 1):
        plan_times.append(plan(m, res.start, res.goal,
                               PlanOptions(time_parameterize=False)).plan_time_s)
    say(f"query {query.index}: {res.status}, {res.waypoints.shape[0]} waypoints, "
        f"path length {res.path_length:.3f} rad")
    return Planar3Study(options=opts, seed=int(seed), robot=robot, densities=dens,
                        singularity=tuple(stats), sigma_min=smins, cspace_map=m, query=query,
                        plan_times_s=tuple(plan_times), timings_s=timings)


# --------------------------------------------------------------------------------- outputs
def prepare_out_dir(path: str | Path) -> Path:
    """Create the output folder (and parents) if needed.

    Raises
    ------
    ConfigError
        ``path`` exists and is not a folder, or it cannot be created or written.
    """
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ConfigError(f"--out {str(p)!r} exists and is not a folder; expected a folder "
                          "(it is created if missing)")
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(f"cannot create the output folder {str(p)!r}: {exc.strerror}"
                          ) from None
    probe = p / ".tango-write-test"
    try:
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"output folder {str(p)!r} is not writable: {exc.strerror}") from None
    return p


def _fmt(v: float | None, spec: str = ".2e") -> str:
    return "n/a" if v is None else format(v, spec)


def _med(x: tuple[float, ...] | list[float]) -> float:
    return float(np.median(np.asarray(x)))


def _density_rows(study: Planar3Study) -> tuple[list[str], list[list[Any]]]:
    headers = ["density", "σ [m]", "τ", "TT params", "max rank", "evals", "cross time [s]",
               "val. err", "plane err", "grid err", "grid max |Δp|", "q1 variation"]
    n = study.options.n_timing_runs
    rows = [[d.label, f"{d.sigma:.4g}" if d.metric == "riemannian" else "— (unused)",
             f"{d.tau:.4g}", d.tt_params, max(d.tt_ranks), d.n_evals,
             f"{_med(d.cross_times_s):.3f}" + (f" (median of {n})" if n > 1 else ""),
             f"{d.validation_error:.2e}", f"{d.slice_rel_error:.2e}", _fmt(d.full_rel_error),
             _fmt(d.full_max_abs_error), _fmt(d.q1_variation)]
            for d in study.densities]
    return headers, rows


def _singularity_rows(study: Planar3Study) -> tuple[list[str], list[list[Any]]]:
    thr = study.options.smin_threshold
    headers = ["sampler", "draws", f"σ_min < {thr:g} m", "95% interval", "p_R < τ_R",
               "p_Y < τ_Y", "median σ_min [m]", "5% σ_min [m]"]
    rows = [[s.sampler, s.n, f"{s.frac_near_singular:.2%} ({s.n_near_singular})",
             f"[{s.near_singular_ci[0]:.2%}, {s.near_singular_ci[1]:.2%}]",
             f"{s.frac_below_tau_riemannian:.2%}", f"{s.frac_below_tau_yoshikawa:.2%}",
             f"{s.median_sigma_min:.3f}", f"{s.q05_sigma_min:.3f}"] for s in study.singularity]
    return headers, rows


def _plan_rows(study: Planar3Study) -> list[list[Any]]:
    r = study.query.result
    tau = study.cspace_map.safe_set.tau
    dur = r.trajectory.duration_s if r.trajectory is not None else None
    n = len(study.plan_times_s)
    pdf = "n/a" if r.pdf_score is None else f"{r.pdf_score:.4g} (τ = {tau:.4g}, ratio " \
                                            f"{r.pdf_score / tau:.2f})"
    return [
        ["status", f"{r.status}: {r.message}"],
        ["start → goal [rad]", f"{np.round(r.start, 3).tolist()} → "
                               f"{np.round(r.goal, 3).tolist()}"],
        ["waypoints", int(r.waypoints.shape[0])],
        ["regions used", list(r.regions)],
        ["path length [rad]", f"{r.path_length:.4f}"],
        ["lower bound", "n/a" if r.lower_bound is None else f"{r.lower_bound:.4f}"],
        ["trajectory duration [s]", "n/a" if dur is None else f"{dur:.3f}"],
        ["PDF score (min p on trajectory)", pdf],
        ["plan time [s]", f"{_med(study.plan_times_s):.4f}"
                          + (f" (median of {n})" if n > 1 else "")],
        ["endpoints attached", "; ".join(f"{k}: {v}" for k, v in r.attached.items())],
        ["verified samples / repairs", f"{r.n_verified} / {r.n_repairs}"],
    ]


def singularity_conclusion(study: Planar3Study) -> str:
    """One sentence comparing the two metrics' near-singular fractions (from the numbers)."""
    u, y, r = study.singularity
    thr = study.options.smin_threshold
    if r.frac_near_singular < y.frac_near_singular:
        verdict = "less often"
    elif r.frac_near_singular > y.frac_near_singular:
        verdict = "more often"
    else:
        verdict = "as often"
    dy = study.densities[0]
    return (f"Draws from the Riemannian TT are {verdict} near-singular (σ_min < {thr:g} m: "
            f"{r.frac_near_singular:.2%}, 95% ≤ {r.near_singular_ci[1]:.2%}) than draws from the "
            f"Yoshikawa TT ({y.frac_near_singular:.2%}); uniform draws: "
            f"{u.frac_near_singular:.2%}. The Yoshikawa density at γ = {dy.gamma:g} is nearly "
            f"flat (p from {float(dy.exact_slice.min()):.2f} to "
            f"{float(dy.exact_slice.max()):.2f} on the plane), so its draws stay close to "
            f"uniform.")


def summary_markdown(study: Planar3Study) -> str:
    """The study's tables in Markdown (printed by the bench, written to ``summary.md``)."""

    dh, dr = _density_rows(study)
    sh, sr = _singularity_rows(study)
    r = study.query.result
    out = [
        f"## planar3 study (seed {study.seed}, {study.options.bins}³ grid, TT rtol "
        f"{study.options.tt_rtol:g})",
        "",
        "### Densities and tensor trains",
        format_table(dh, dr),
        "",
        f"### Draws near singularities ({study.options.n_draws} per sampler)",
        format_table(sh, sr),
        "",
        singularity_conclusion(study),
        "",
        f"### Planned query (candidate {study.query.index} of {len(study.query.candidates)})",
        format_table(["", ""], _plan_rows(study)),
        "",
        f"waypoints: {np.round(r.waypoints, 3).tolist()}",
        "",
        "### Stage times [s]",
        format_table(["stage", "time [s]"],
                     [[k, f"{v:.2f}"] for k, v in study.timings_s.items()]),
    ]
    return "\n".join(out)


def summary_json(study: Planar3Study) -> dict[str, Any]:
    """JSON-serialisable summary (numbers only; no arrays of the figures)."""

    dens = []
    for d in study.densities:
        dens.append({
            "metric": d.metric, "gamma": d.gamma, "sigma": d.sigma, "tau": d.tau,
            "q1_slice": d.q1_slice, "slice_rel_error": d.slice_rel_error,
            "full_rel_error": d.full_rel_error, "full_max_abs_error": d.full_max_abs_error,
            "q1_variation": d.q1_variation, "tt_params": d.tt_params, "tt_ranks": d.tt_ranks,
            "n_evals": d.n_evals, "validation_error": d.validation_error,
            "stop_reason": d.stop_reason, "cross_times_s": d.cross_times_s,
            "cross_time_median_s": _med(d.cross_times_s), "draw_time_s": d.draw_time_s})
    sing = [{
        "sampler": s.sampler, "n": s.n, "smin_threshold": s.smin_threshold,
        "n_near_singular": s.n_near_singular, "frac_near_singular": s.frac_near_singular,
        "near_singular_ci95": s.near_singular_ci,
        "frac_below_tau_riemannian": s.frac_below_tau_riemannian,
        "frac_below_tau_yoshikawa": s.frac_below_tau_yoshikawa,
        "median_sigma_min": s.median_sigma_min, "q05_sigma_min": s.q05_sigma_min}
        for s in study.singularity]
    plan_json = study.query.result.to_json(trajectory_samples=False)
    return to_jsonable({
        "seed": study.seed, "options": study.options.to_dict(), "densities": dens,
        "singularity": sing, "singularity_conclusion": singularity_conclusion(study),
        "map": study.cspace_map.info(),
        "query": {"index": study.query.index, "rule": study.query.rule,
                  "candidates": list(study.query.candidates),
                  "plan_times_s": study.plan_times_s, "plan": plan_json},
        "timings_s": study.timings_s,
    })


def write_figures(study: Planar3Study, out_dir: Path) -> dict[str, str]:
    """Write the study's PNG figures (:data:`FIGURES`) into ``out_dir``; returns name → path.

    Raises
    ------
    InputError
        As the figure functions (inconsistent arrays).
    """

    k = study.options.n_overlay
    d0 = study.densities[0]
    panels = [DensityPanel(label=d.label, exact=d.exact_slice, approx=d.tt_slice,
                           draws=d.draws[:k, 1:3]) for d in study.densities]
    paths = {"density": density_comparison(
        d0.q2_axis, d0.q3_axis, panels, out_dir / FIGURES["density"],
        title=f"planar3 density on the (q2, q3) plane (any q1; shown at q1 = {d0.q1_slice:.3f})")}
    paths["singularity"] = singularity_histogram(
        study.sigma_min, study.options.smin_threshold, out_dir / FIGURES["singularity"],
        title=f"σ_min(J) of {study.options.n_draws} draws per sampler")
    m = study.cspace_map
    r = study.query.result
    paths["regions"] = regions_3d(
        m.polytopes, out_dir / FIGURES["regions"], hulls=m.obstacle_hulls,
        waypoints=r.waypoints if r.success else None, lower=m.robot.lower, upper=m.robot.upper,
        title=f"{m.graph.n_regions} safe regions (blue), {len(m.obstacle_hulls)} obstacle hulls "
              f"(red), path (white)")
    paths["projections"] = region_projections(
        m.polytopes, out_dir / FIGURES["projections"], hulls=m.obstacle_hulls,
        waypoints=r.waypoints if r.success else None, lower=m.robot.lower, upper=m.robot.upper,
        title="the same regions, hulls and path projected on the joint-space coordinate planes")

    kin = study.robot.kinematics
    if not isinstance(kin, PlanarKinematics):
        raise InputError(f"the motion figure needs a planar arm, got {study.robot.name!r}")
    if r.trajectory is not None:
        positions = np.asarray(r.trajectory.positions)
    else:
        positions = np.asarray(r.waypoints)
    paths["motion"] = planar_motion(
        lambda q: kin.joint_positions(np.asarray(q, dtype=np.float64)[None])[0],
        positions, out_dir / FIGURES["motion"],
        title=f"executed motion, start (red) → goal (green), {r.status}")
    return {k2: str(v) for k2, v in paths.items()}


def _run_rows(study: Planar3Study, command: str, started_at: float | None
              ) -> list[list[Any]]:
    """The report's "Run" table: command, seed, version, machine, wall time, stage times."""
    rows: list[list[Any]] = [
        ["command", command], ["seed", study.seed], ["tango-planner", __version__],
        ["machine", machine_line().removeprefix("machine: ")],
    ]
    if started_at is not None:
        rows.append(["wall time up to this report [s]",
                     f"{time.perf_counter() - started_at:.1f}"])
    return rows + [[f"stage: {k}", f"{v:.2f} s"] for k, v in study.timings_s.items()]


def _plan_section(study: Planar3Study, figures: dict[str, str]) -> Section:
    """The report's "Planned query" section: choice, plan facts, figures, waypoints, candidates."""
    cand_rows = [[i, f"{c['distance']:.3f}", c["status"], c["n_waypoints"],
                  f"{c['path_length']:.3f}", "← chosen" if i == study.query.index else ""]
                 for i, c in enumerate(study.query.candidates)]
    wp_rows = [[i, *[f"{x:.4f}" for x in w]] for i, w in enumerate(study.query.result.waypoints)]
    return Section("Planned query", "".join([
        html_paragraph(f"Query choice: {study.query.rule}."),
        html_table(["", ""], _plan_rows(study)),
        html_image(figures["regions"], "Safe regions (blue), obstacle hulls (red) and the "
                                       "planned path (white) in joint space (q1, q2, q3)."),
        html_image(figures["projections"], "The same, projected on the coordinate planes "
                                           "(exact outlines of the convex sets)."),
        html_image(figures["motion"], "Executed arm motion in the workspace (TOPPRA "
                                      "trajectory), start (red) to goal (green)."),
        "<h3>Waypoints [rad]</h3>",
        html_table(["#", "q1", "q2", "q3"], wp_rows),
        "<h3>Candidate queries</h3>",
        html_table(["#", "distance [rad]", "status", "waypoints", "path length [rad]",
                    "chosen"], cand_rows),
    ]), "plan")


def write_report(study: Planar3Study, figures: dict[str, str], out_dir: Path, *,
                 command: str, started_at: float | None = None) -> str:
    """Write the self-contained ``report.html`` of the study into ``out_dir``.

    ``started_at`` is the ``time.perf_counter()`` value when the run began; the report then
    records the wall time up to its writing (figures included).

    Raises
    ------
    InputError
        A figure is missing or the folder cannot be written.
    """

    m = study.cspace_map
    r = study.query.result
    info = m.info()
    info_keys = ("robot", "dof", "metric", "gamma", "sigma", "tau", "bins", "reshape",
                 "tt_params", "n_regions", "n_edges", "seed")
    dh, dr = _density_rows(study)
    sh, sr = _singularity_rows(study)
    thr = study.options.smin_threshold
    sections = [
        Section("Run", html_table(["", ""], _run_rows(study, command, started_at)), "run"),
        _plan_section(study, figures),
        Section("C-space map", "".join([
            html_table(["", ""], [[k, info.get(k)] for k in info_keys]),  # floats: 4 digits
            html_markdown(format_summary(m)),
        ]), "map"),
        Section("Density and tensor train", "".join([
            html_paragraph(
                "p depends only on (q2, q3): joint 1 rotates the whole planar arm (the "
                "'q1 variation' column measures the largest change of the exact p over q1 on "
                "the grid). The plane is shown at the middle q1 bin; 'plane err' and 'grid err'"
                " are relative Frobenius errors of the TT over every cell of the plane and of "
                "the whole grid; 'val. err' is TT-cross's held-out estimate."),
            html_table(dh, dr),
            html_image(figures["density"], "Exact density (left), TT approximation with TT "
                                           "draws in red (middle), absolute error (right)."),
        ]), "density"),
        Section("Samples near singularities", "".join([
            html_paragraph(
                f"{study.options.n_draws} draws per sampler (TT draws jittered inside their "
                f"bins). Every draw is judged by criteria independent of the metric that "
                f"produced it: near-singular means σ_min(J) < {thr:g} m (J the 2×3 "
                f"translational TCP Jacobian; 95% Wilson interval); p_R < τ_R and p_Y < τ_Y are "
                f"the Riemannian and Yoshikawa safe sets' verdicts, both τ the "
                f"{study.options.tau_quantile:g} quantile of p over uniform samples."),
            html_table(sh, sr),
            html_paragraph(singularity_conclusion(study)),
            html_image(figures["singularity"], "Distribution of σ_min(J) of the draws."),
        ]), "singularity"),
        Section("Reproduce", html_pre("\n".join([
            command,
            f"tango build planar3 --seed {study.seed} -o planar3.tmap   # the same map",
            f"tango plan {out_dir / 'planar3.tmap'} --start "
            f"{','.join(f'{x:.6f}' for x in r.start)} --goal "
            f"{','.join(f'{x:.6f}' for x in r.goal)}",
            f"tango bench planar3 --out DIR --seed {study.seed}   # the study with timings",
        ])), "reproduce"),
    ]
    pre = html_paragraph(f"TANGO on the planar 3-DoF arm: seed {study.seed}, "
                         f"{machine_line().removeprefix('machine: ')}", css_class="meta")
    return write_html_report(out_dir / "report.html", "tango demo: planar 3-DoF", sections,
                             preamble=pre)


def write_outputs(study: Planar3Study, out_dir: Path, *, command: str,
                  started_at: float | None = None) -> dict[str, str]:
    """Write figures, ``summary.md``, ``summary.json``, ``plan.json``, the map and the report.

    Parameters
    ----------
    study : Planar3Study
    out_dir : Path
        An existing, writable folder (see :func:`prepare_out_dir`).
    command : str
        The command line, recorded in the report.
    started_at : float, optional
        ``time.perf_counter()`` at the start of the run (the report records the wall time).

    Returns
    -------
    dict of str to str
        Name → path of every file written (``report`` is the HTML report).

    Raises
    ------
    InputError
        A file cannot be written.
    """

    paths = write_figures(study, out_dir)
    files = {"summary_md": out_dir / "summary.md", "summary_json": out_dir / "summary.json",
             "plan_json": out_dir / "plan.json", "map": out_dir / "planar3.tmap"}
    try:
        write_text(files["summary_md"], summary_markdown(study) + "\n")
        write_text(files["summary_json"], json.dumps(summary_json(study), indent=2) + "\n")
        write_text(files["plan_json"],
                   json.dumps(to_jsonable(study.query.result.to_json()), indent=2) + "\n")
    except OSError as exc:
        raise InputError(f"cannot write into {out_dir}: {exc.strerror}") from None
    save_map(study.cspace_map, files["map"])
    paths.update({k: str(v) for k, v in files.items()})
    paths["report"] = write_report(study, paths, out_dir, command=command,
                                   started_at=started_at)
    return paths
