"""Build a C-space map: the whole offline TANGO pipeline (paper Alg. 1 plus pruning and graph).

Stages, each a function of (upstream value, options) returning a new value::

    density, τ ─► TT-cross p_TT ─► 1 ⊖ p_TT ─► draws (TT sampling) ─► classification (truth)
      ─► RNN-DBSCAN ─► convex obstacles ─► certified IRIS regions ─► pruning ─► region graph

Randomness: one :class:`numpy.random.SeedSequence` from ``rng`` is split into one child stream
per stage, so a change in one stage's options never changes another stage's random numbers, and
the region stage derives per-seed streams (results do not depend on the worker count).
"""

from __future__ import annotations

import json
import time
from concurrent.futures import Executor
from dataclasses import dataclass, replace
from importlib.metadata import PackageNotFoundError, version
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from tango_planner._parallel import executor_failure, local_executor, terminate_executor
from tango_planner._rng import RngLike, as_generator
from tango_planner.clustering import cluster
from tango_planner.errors import ConfigError
from tango_planner.graph.build import build_graph
from tango_planner.mapping._progress import BuildProgress
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.mapping.options import BuildOptions, GrowthOptions
from tango_planner.mapping.report import (
    STAGES,
    BuildReport,
    ClusterSummary,
    CoverageSummary,
    ObstacleSummary,
    RegionSummary,
    SampleSummary,
    TTSummary,
)
from tango_planner.metrics.density import make_density
from tango_planner.metrics.safety import SafeSet, make_safe_set
from tango_planner.regions.iris import IrisOptions, Region, grow_regions
from tango_planner.regions.obstacles import make_obstacles
from tango_planner.regions.prune import prune_regions
from tango_planner.robots.robot import Robot
from tango_planner.sampling.draws import add_uniform_draws, classify_draws
from tango_planner.tt import (
    RESHAPES,
    JointGrid,
    TensorTrain,
    cross_approximate,
    inverse_density,
    sample_configs,
)
from tango_planner.tt._blas import one_blas_thread
from tango_planner.tt.grid import ReshapeName
from tango_planner.tt.structure import cross_approximate_invariant, find_invariant_joints

__all__ = ["STAGES", "PrebuiltTT", "build_map", "build_tt", "coverage", "format_summary",
           "package_versions"]

FloatArray = NDArray[np.float64]
#: Regions over which coverage seeding measures the growth of the covered fraction
#: (``BuildOptions.coverage_stall``).
STALL_WINDOW = 40
#: Uniform samples used for the coverage estimate in the build summary.
N_COVERAGE = 20_000


def package_versions() -> dict[str, str]:
    """Versions of tango-planner and the packages it builds on (recorded in every map)."""
    out = {}
    for name in ("tango-planner", "numpy", "scipy", "pin", "drake", "ompl", "toppra"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "not installed"
    return out


#: The build's progress line (stderr): :class:`~tango_planner.mapping._progress.BuildProgress`.
_Progress = BuildProgress


def _in_any(regions: tuple[Any, ...], q: FloatArray) -> NDArray[np.bool_]:
    inside = np.zeros(q.shape[0], dtype=bool)
    for P in regions:
        todo = ~inside
        if not todo.any():
            break
        inside[todo] = P.contains(q[todo])
    return inside


@dataclass(frozen=True)
class PrebuiltTT:
    """A TT-cross stage run on its own (:func:`build_tt`), for ``build_map(..., tt=...)``.

    Attributes
    ----------
    tt : TensorTrain
        The approximation of p (of ``p·1[no world collision]`` with ``tt_world="indicator"``
        and a scene).
    report : CrossReport or TTSummary
        What the TT-cross did (recorded in every map built from it).
    inputs : dict
        Everything the TT-cross depended on: the robot without its scene (with it under
        ``tt_world="indicator"``), density, grid, TT options and the build seed's TT stream.
    time_s : float
        Wall time of the TT-cross, s.
    """

    tt: Any
    report: Any
    inputs: dict[str, Any]
    time_s: float

    @classmethod
    def from_map(cls, m: CSpaceMap) -> PrebuiltTT:
        """The TT-cross of a built map, for more maps of its robot (other scenes), its options
        and its seed.

        Raises
        ------
        ConfigError
            The map records no integer seed (built from a Generator).
        """
        if m.seed is None:
            raise ConfigError("the map records no integer build seed: its TT-cross cannot be "
                              "matched to another build")
        opts = m.options.resolved(m.robot)
        grid = _grid_of(m.robot, opts)
        return cls(tt=TensorTrain(m.tt_cores), report=m.report.tt,
                   inputs=_tt_inputs(m.robot, m.safe_set.density, grid, opts,
                                     _streams(m.seed)[1]["tt"]),
                   time_s=float(m.report.timings_s.get("TT-cross", float("nan"))))

    def mismatch(self, robot: Robot, options: BuildOptions | None = None, *,
                 rng: RngLike = 0) -> list[str]:
        """The names of the inputs that differ from a build of ``robot`` with ``options`` and
        ``rng`` (empty: ``build_map`` accepts this TT for it).

        Raises
        ------
        ConfigError
            Invalid options (as :func:`build_map`).
        """
        want = _tt_inputs_for(robot, options, rng)
        return [k for k in want if self.inputs.get(k) != want[k]]

    def fits(self, robot: Robot, options: BuildOptions | None = None, *,
             rng: RngLike = 0) -> bool:
        """Whether ``build_map(robot, options, rng=rng, tt=self)`` accepts this TT.

        Raises
        ------
        ConfigError
            Invalid options (as :func:`build_map`).
        """
        return not self.mismatch(robot, options, rng=rng)


def _tt_inputs(robot: Robot, density: Any, grid: JointGrid, opts: BuildOptions,
               stream: np.random.SeedSequence) -> dict[str, Any]:
    """Everything the TT-cross depends on; the scene only when it is compressed with p."""
    masked = opts.tt.world == "indicator" and getattr(robot, "world", None) is not None
    spec = robot.spec.to_dict()
    return {
        "robot": json.dumps({k: v for k, v in spec.items() if masked or k != "scene"},
                            sort_keys=True),
        "density": (density.metric, float(density.gamma), float(density.sigma), density.w_max),
        "grid": (tuple(map(float, grid.lower)), tuple(map(float, grid.upper)), grid.bins,
                 str(opts.tt.reshape)),
        "tt options": (repr(opts.tt.cross), str(opts.tt.drop_joints), masked),
        "seed": (repr(stream.entropy), tuple(stream.spawn_key)),
    }


def _streams(rng: RngLike) -> tuple[np.random.SeedSequence, dict[str, np.random.SeedSequence]]:
    """The build's root seed sequence and its per-stage child streams."""
    root = np.random.SeedSequence(int(as_generator(rng).integers(0, 2**63 - 1)))
    streams = dict(zip(("tt", "draw_good", "draw_bad", "classify", "iris", "prune", "cover"),
                       root.spawn(7), strict=True))
    return root, streams


def _density_of(robot: Robot, opts: BuildOptions) -> Any:
    return make_density(robot, opts.density)


def _grid_of(robot: Robot, opts: BuildOptions) -> JointGrid:
    return JointGrid(robot.lower, robot.upper, bins=opts.tt.bins,
                     reshape=_reshape(str(opts.tt.reshape)))


def _tt_inputs_for(robot: Robot, options: BuildOptions | None, rng: RngLike) -> dict[str, Any]:
    opts = (options or BuildOptions()).resolved(robot)
    return _tt_inputs(robot, _density_of(robot, opts), _grid_of(robot, opts), opts,
                      _streams(rng)[1]["tt"])


def _cross(robot: Robot, density: Any, grid: JointGrid, opts: BuildOptions,
           gen: np.random.Generator, on_sweep: Any) -> tuple[Any, Any]:
    """The TT-cross stage: the approximation of p (or of the world-masked p) and its report."""
    if opts.tt.world == "indicator" and getattr(robot, "world", None) is not None:
        # scenes: compress p·1[no world collision] instead of p (the scene breaks the
        # invariance in q1, so no joint is dropped); the draws from 1 ⊖ p_TT then fall into
        # the world obstacles as well as the low-density set
        return cross_approximate(WorldMaskedDensity(density), grid, opts.tt.cross,
                                 rng=gen, on_sweep=on_sweep)
    if opts.tt.drop_joints in (None, "none"):
        return cross_approximate(density, grid, opts.tt.cross, rng=gen,
                                 on_sweep=on_sweep)
    dropped = _drop_joints(str(opts.tt.drop_joints), density, grid, gen)
    return cross_approximate_invariant(density, grid, dropped, opts.tt.cross, rng=gen,
                                       on_sweep=on_sweep)


def build_tt(robot: Robot, options: BuildOptions | None = None, *,
             rng: RngLike = 0) -> PrebuiltTT:
    """Run the TT-cross stage of ``build_map(robot, options, rng=rng)`` alone.

    p does not depend on the robot's scene (unless ``tt_world="indicator"``), so maps of one
    robot in several scenes can share one TT-cross: pass the result as ``build_map(...,
    tt=...)``; the maps are the same as without it, only their TT-cross time is ≈ 0.

    Parameters
    ----------
    robot : Robot
    options : BuildOptions, optional
    rng : int, Generator or None
        The build seed of the maps it is for (an int; a generator is consumed as by
        :func:`build_map`).

    Returns
    -------
    PrebuiltTT

    Raises
    ------
    ConfigError
        Invalid options.
    """
    opts = (options or BuildOptions()).resolved(robot)
    stream = _streams(rng)[1]["tt"]
    density = _density_of(robot, opts)
    grid = _grid_of(robot, opts)
    t0 = time.perf_counter()
    tt, report = _cross(robot, density, grid, opts, np.random.default_rng(stream), None)
    return PrebuiltTT(tt=tt, report=report,
                      inputs=_tt_inputs(robot, density, grid, opts, stream),
                      time_s=time.perf_counter() - t0)


class WorldMaskedDensity:
    """``q ↦ p(q) · 1[q free of collision with the robot's scene]`` (``BuildOptions.tt_world``).

    Parameters
    ----------
    density : Density
        The true density; its robot carries the scene.
    """

    def __init__(self, density: Any) -> None:
        self.density = density
        self.robot = density.robot

    def __call__(self, q: FloatArray) -> FloatArray:
        """Masked density, shape ``(m,)`` for bin centres ``q`` of shape ``(m, dof)``."""
        p = np.asarray(self.density(q), dtype=np.float64)
        return np.where(self.robot.world_collision(q), 0.0, p)


def build_safe_set(safe_set: SafeSet, margin: float) -> SafeSet:
    """The stricter safe set ``p ≥ min(1, margin·τ)`` used to build and certify regions.

    Raises
    ------
    ConfigError
        ``margin < 1``.
    """
    if not margin >= 1.0:
        raise ConfigError(f"tau_margin must be >= 1, got {margin}")
    return SafeSet(density=safe_set.density, tau=min(1.0, margin * safe_set.tau),
                   tau_quantile=None)


def check_build_threshold(tau: float, margin: float, gamma: float) -> None:
    """Refuse a build whose regions would have to certify at ``p ≥ 1``.

    ``p = exp(−γ·C) ≤ 1`` reaches 1 only where the cost ``C`` is 0 (a set of measure zero), so
    with ``margin·τ ≥ 1`` every region fails its certificate and the build would spend its
    whole budget to return a map without regions.

    Parameters
    ----------
    tau : float
        Safety threshold τ on p (after the quantile was resolved), in [0, 1].
    margin : float
        ``tau_margin`` (≥ 1).
    gamma : float
        Density scale γ (named in the message only).

    Raises
    ------
    ConfigError
        ``margin·τ ≥ 1``; the message names the values, the largest admissible margin ``1/τ``
        and the alternatives (a lower τ, or a larger γ, which lowers the τ quantile).
    """
    if margin * tau >= 1.0:
        fix = (f"--tau-margin in [1, {1.0 / tau:.3g}) (below 1/τ), " if tau < 1.0 else "")
        raise ConfigError(
            f"tau_margin·τ = {margin:g}·{tau:.3g} = {margin * tau:.3g} >= 1 at γ = {gamma:g}: "
            f"regions would have to certify at p >= 1, so none can be built; use {fix}a lower "
            f"--tau / --tau-quantile, or a larger --gamma (a sharper density lowers the τ "
            f"quantile)")


def coverage(regions: tuple[Any, ...], safe_set: SafeSet, n: int = N_COVERAGE,
             rng: RngLike = 0) -> dict[str, float]:
    """Fraction of uniform safe configurations inside some region.

    Parameters
    ----------
    regions : tuple of Polytope
    safe_set : SafeSet
    n : int
        Uniform samples in the joint box.
    rng : Generator, int or None

    Returns
    -------
    dict
        ``safe_fraction`` (of the box that is safe), ``coverage`` (of the safe samples inside a
        region), ``coverage_best_half`` (of the safe samples with p above the median safe p),
        ``n_safe_samples``.
    """
    robot = safe_set.density.robot
    q = as_generator(rng).uniform(robot.lower, robot.upper, size=(n, robot.dof))
    rep = safe_set.classify(q)
    qs, ps = q[rep.safe], rep.p[rep.safe]
    if qs.shape[0] == 0:
        return {"safe_fraction": 0.0, "coverage": 0.0, "coverage_best_half": 0.0,
                "n_safe_samples": 0}
    inside = _in_any(regions, qs)
    best = ps >= np.median(ps)
    return {"safe_fraction": float(rep.safe.mean()), "coverage": float(inside.mean()),
            "coverage_best_half": float(inside[best].mean()), "n_safe_samples": int(qs.shape[0])}


def _need(v: float | None) -> float:
    if v is None:  # resolved() fills every None
        raise ConfigError("internal: unresolved build option")
    return float(v)


def _reshape(v: str) -> ReshapeName:
    if v not in RESHAPES:
        raise ConfigError(f"unknown reshape {v!r}; expected one of {', '.join(RESHAPES)}")
    return cast(ReshapeName, v)


def _drop_joints(spec: str, density: Any, grid: JointGrid,
                 gen: np.random.Generator) -> tuple[int, ...]:
    """0-based joints to drop from the TT-cross: detected (``auto``) or listed (1-based)."""
    if spec == "auto":
        return find_invariant_joints(density, grid, rng=gen)[0]
    joints = tuple(sorted({int(t) - 1 for t in spec.split(",")}))
    if max(joints) >= grid.dof:
        raise ConfigError(f"tt_drop_joints: joint {max(joints) + 1} does not exist "
                          f"({grid.dof} joints)")
    return joints


def _reasons(dropped: Any) -> dict[str, int]:
    out: dict[str, int] = {}
    for d in dropped:
        out[d.reason] = out.get(d.reason, 0) + 1
    return out


@dataclass(frozen=True)
class CoverageGrowth:
    """What coverage seeding grew (:func:`_grow_for_coverage`).

    Attributes
    ----------
    regions : list of Region
        Certified regions, in growth order.
    n_dropped : int
        Seeds that gave no certified region (failed seeds).
    dropped_reasons : dict of str to int
        ``n_dropped`` by :attr:`~tango_planner.regions.iris.DroppedSeed.reason`.
    n_covered : int
        Candidates inside some grown region.
    stop_reason : str
        ``max_regions``, ``max_failed_seeds``, ``coverage_stall`` or ``candidates``.
    max_failed_seeds : int
        The cap that applied (0: none).
    failed_seeds_s : float
        Wall time the failed seeds took in their workers (summed), s.
    """

    regions: list[Region]
    n_dropped: int
    dropped_reasons: dict[str, int]
    n_covered: int
    stop_reason: str
    max_failed_seeds: int
    failed_seeds_s: float


def _next_chunk(candidates: FloatArray, covered: NDArray[np.bool_], ptr: int, room: int,
                sep: float) -> tuple[list[int], int]:
    """The next round's seeds: up to ``room`` uncovered candidates from ``ptr`` on, at least
    ``sep`` apart; and the new ``ptr``."""
    chunk: list[int] = []
    while len(chunk) < room and ptr < candidates.shape[0]:
        c = ptr
        ptr += 1
        if covered[c]:
            continue
        gaps = np.linalg.norm(candidates[chunk] - candidates[c], axis=1) if chunk else None
        if gaps is not None and gaps.min() < sep:
            continue
        chunk.append(c)
    return chunk, ptr


def _stalled(history: list[tuple[int, float]], n_regions: int, frac: float,
             stall: float) -> bool:
    """Whether the regions of the last :data:`STALL_WINDOW` regions' worth of rounds covered on
    average fewer than ``stall`` of the candidates each."""
    back = [h for h in history if h[0] <= n_regions - STALL_WINDOW]
    return bool(back) and (frac - back[-1][1]) / (n_regions - back[-1][0]) < stall


def _cap_reached(n_regions: int, max_regions: int, n_dropped: int, max_failed: int) -> str:
    """``max_regions`` or ``max_failed_seeds`` when that budget is spent, else ``""``."""
    if n_regions >= max_regions:
        return "max_regions"
    if max_failed and n_dropped >= max_failed:
        return "max_failed_seeds"
    return ""


def _add_round(grown: Any, regions: list[Region], covered: NDArray[np.bool_],
               candidates: FloatArray, dropped: dict[str, int]) -> float:
    """Append a round's regions, mark the candidates they contain and count its dropped seeds
    by reason (in place); returns the failed seeds' worker time, s."""
    for k, v in _reasons(grown.dropped).items():
        dropped[k] = dropped.get(k, 0) + v
    for reg in grown.regions:
        regions.append(reg)
        rest = np.flatnonzero(~covered)
        covered[rest] = reg.polytope.contains(candidates[rest])
    return float(sum(d.time_s for d in grown.dropped))


def _grow_for_coverage(candidates: FloatArray, point_obstacles: FloatArray,
                       hull_vertices: list[FloatArray], robot: Robot, iris_opts: IrisOptions,
                       safe_set: SafeSet, growth: GrowthOptions, stream: np.random.SeedSequence,
                       prog: _Progress, executor: Executor | None,
                       trace: list[list[float]] | None = None
                       ) -> CoverageGrowth:
    """Coverage seeding: walk the safe draws best-p first, grow regions at uncovered ones.

    Each round takes the next ``growth.chunk`` candidates that no region grown so far contains
    and that are at least ``growth.separation`` (fraction of the box diagonal) apart, grows them
    (in parallel), and marks the candidates the new regions contain. Rounds have a fixed size
    and a fixed child seed each, so the result does not depend on the number of workers.

    Saturation stop (``growth.coverage_stall`` > 0): growth stops when the regions of the last
    :data:`STALL_WINDOW` regions' worth of rounds covered on average fewer than
    ``coverage_stall`` of the candidates each. ``trace`` receives ``[regions, covered
    fraction of candidates, seconds]`` per round.

    Failed seeds (no certified region: :class:`~tango_planner.regions.iris.DroppedSeed`) are
    counted; once ``growth.max_failed_seeds`` (> 0) have failed, growth stops (a round grows at
    most as many seeds as may still fail: the cap is exact). Each costs up to
    ``max_refinements + 1`` IRIS runs and certificates.
    """
    max_regions = int(growth.max_regions or 1)
    max_failed = int(growth.max_failed_seeds if growth.max_failed_seeds is not None
                     else 2 * max_regions)
    sep = growth.separation * float(np.linalg.norm(robot.extent))
    covered = np.zeros(candidates.shape[0], dtype=bool)
    regions: list[Region] = []
    dropped: dict[str, int] = {}
    n_dropped, ptr, failed_s, stop, n_failed = 0, 0, 0.0, "candidates", [0]
    bar = prog.counter("  regions grown", max_regions, "region")

    def tick(part: Any) -> None:  # per finished chunk of seeds
        ok = sum(1 for r in part if isinstance(r, Region))
        n_failed[0] += len(part) - ok
        if bar is not None:
            bar.update(ok)
            bar.set_postfix_str(f"{n_failed[0]} dropped", refresh=True)

    history: list[tuple[int, float]] = [(0, 0.0)]
    t0 = time.perf_counter()
    try:
        while True:
            cap = _cap_reached(len(regions), max_regions, n_dropped, max_failed)
            if cap:
                stop = cap
                break
            # a round never grows more seeds than may still fail (the cap is exact)
            room = min(growth.chunk, max_regions - len(regions),
                       max_failed - n_dropped if max_failed else growth.chunk)
            chunk, ptr = _next_chunk(candidates, covered, ptr, room, sep)
            if not chunk:
                break
            grown = grow_regions(candidates[chunk], point_obstacles, hull_vertices, robot.lower,
                                 robot.upper, iris_opts, safe_set=safe_set, executor=executor,
                                 rng=np.random.default_rng(stream.spawn(1)[0]), on_chunk=tick)
            if growth.refinement_points == "shared" and grown.unsafe_points.shape[0]:
                # verified-unsafe points near the boundary, found where regions grow: later
                # rounds start from the denser obstacle set (in seed order: worker-independent)
                point_obstacles = np.concatenate([point_obstacles, grown.unsafe_points])
            n_dropped += grown.n_dropped
            failed_s += _add_round(grown, regions, covered, candidates, dropped)
            frac = float(covered.mean())
            history.append((len(regions), frac))
            if trace is not None:
                trace.append([len(regions), frac, time.perf_counter() - t0])
            if growth.coverage_stall > 0 and _stalled(history, len(regions), frac,
                                                      growth.coverage_stall):
                stop = "coverage_stall"
                break
            if prog.bar is not None:
                prog.bar.set_postfix_str(f"{len(regions)} regions, {covered.mean():.0%} of safe "
                                         f"draws covered", refresh=True)
    finally:
        if bar is not None:
            bar.close()
    return CoverageGrowth(regions=regions, n_dropped=n_dropped, dropped_reasons=dropped,
                          n_covered=int(covered.sum()), stop_reason=stop,
                          max_failed_seeds=max_failed, failed_seeds_s=failed_s)


@dataclass
class _Run:
    """What one build has computed so far (the stages below fill it in pipeline order)."""

    robot: Robot
    opts: BuildOptions
    root: np.random.SeedSequence
    streams: dict[str, np.random.SeedSequence]
    prog: _Progress
    pool: Executor | None
    density: Any = None
    safe_set: Any = None
    build_set: Any = None
    grid: Any = None
    train: Any = None
    tt_report: Any = None
    inv: Any = None
    draws: Any = None
    clusters: Any = None
    obstacles: Any = None
    safe_pts: Any = None
    growth: Any = None
    pruned: Any = None
    graph: Any = None
    cov: Any = None


@dataclass(frozen=True)
class _Growth:
    """The region stage's outcome, whichever the seeding."""

    regions: list[Region]
    n_dropped: int
    dropped_reasons: dict[str, int]
    n_skipped: int
    stop_reason: str
    max_failed_seeds: int
    failed_seeds_s: float


def _threshold_stage(run: _Run) -> None:
    """The density, τ and the stricter build threshold ``tau_margin·τ``."""
    opts, density = run.opts, _density_of(run.robot, run.opts)
    safe_set = make_safe_set(density, opts.safety.tau, quantile=opts.safety.tau_quantile)
    if opts.safety.tau is None and not safe_set.tau > 0.0:
        raise ConfigError(f"τ = {safe_set.tau:g}: p = exp(−γ·C) is 0 on the τ quantile at "
                          f"γ = {density.gamma:g} (it underflows); lower --gamma")
    margin = _need(opts.safety.tau_margin)
    check_build_threshold(safe_set.tau, margin, density.gamma)
    # regions are built and certified against the stricter p ≥ tau_margin·τ; queries verify
    # against τ, so a path that runs along a region face keeps a buffer (see SafetyOptions)
    run.density, run.safe_set = density, safe_set
    run.build_set = build_safe_set(safe_set, margin)
    run.grid = _grid_of(run.robot, opts)


def _tt_stage(run: _Run, tt: PrebuiltTT | None) -> None:
    """TT-cross (or the prebuilt one, checked against this build's inputs) and 1 ⊖ p_TT."""
    if tt is not None:
        want = _tt_inputs(run.robot, run.density, run.grid, run.opts, run.streams["tt"])
        differ = [k for k in want if tt.inputs.get(k) != want[k]]
        if differ:
            raise ConfigError(f"tt: the prebuilt TT-cross was built for other inputs "
                              f"({', '.join(differ)} differ); build it with build_tt for "
                              f"this robot, these options and this seed")
    with run.prog.stage("TT-cross"):
        tt_gen = np.random.default_rng(run.streams["tt"])
        sweeps = run.prog.counter("  TT-cross sweeps", run.opts.tt.cross.max_sweeps, "sweep")

        def on_sweep(rec: Any) -> None:
            if sweeps is not None:
                sweeps.update(1)
                sweeps.set_postfix_str(f"{rec.n_evals / 1e6:.2f} M evals, rank "
                                       f"{rec.max_rank}, error {rec.validation_error:.2g}",
                                       refresh=True)

        try:
            run.train, run.tt_report = ((tt.tt, tt.report) if tt is not None else
                                        _cross(run.robot, run.density, run.grid, run.opts,
                                               tt_gen, on_sweep))
        finally:
            if sweeps is not None:
                sweeps.close()
    with run.prog.stage("inverse TT"):
        run.inv = inverse_density(run.train)


def _draw_stage(run: _Run) -> None:
    """Draws from p_TT and 1 ⊖ p_TT (or uniform ones: the ablation), classified by the truth."""
    robot, d, streams = run.robot, run.opts.draws, run.streams
    with run.prog.stage("TT sampling"):
        if d.sampler == "tt":
            good = sample_configs(run.train, run.grid, d.n_good,
                                  np.random.default_rng(streams["draw_good"]))
            bad = sample_configs(run.inv, run.grid, d.n_bad,
                                 np.random.default_rng(streams["draw_bad"]))
        else:
            # ablation: spend the TT-cross's metric evaluations on more uniform draws
            # instead, split between the two sets like the TT draws
            extra = run.tt_report.n_evals
            n_g = d.n_good + extra * d.n_good // (d.n_good + d.n_bad)
            n_b = d.n_good + d.n_bad + extra - n_g
            good = np.random.default_rng(streams["draw_good"]).uniform(
                robot.lower, robot.upper, size=(n_g, robot.dof))
            bad = np.random.default_rng(streams["draw_bad"]).uniform(
                robot.lower, robot.upper, size=(n_b, robot.dof))
    with run.prog.stage("classification"):
        draws = classify_draws(good, bad, run.build_set, d,
                               rng=np.random.default_rng(streams["classify"]), executor=run.pool)
        if d.world_draws > 0:
            # scenes: uniform draws so that large world obstacles get obstacle points where
            # the TT draws are sparse (their own stream: the other stages are unchanged)
            world_q = np.random.default_rng(run.root.spawn(1)[0]).uniform(
                robot.lower, robot.upper, size=(int(d.world_draws), robot.dof))
            draws = add_uniform_draws(draws, world_q, run.build_set, executor=run.pool)
        run.draws = draws


def _scaled(opts: Any, robot: Robot) -> Any:
    """Options whose split geometry is scaled by the joint ranges (unless given a scale)."""
    if opts.scale is not None:
        return opts
    return replace(opts, scale=tuple(float(x) for x in robot.extent))


def _obstacle_stage(run: _Run) -> None:
    """RNN-DBSCAN of the unsafe draws and the convex hull obstacles."""
    prog = run.prog
    with prog.stage("clustering"):
        run.clusters = cluster(run.draws.obstacle_points, _scaled(run.opts.clustering, run.robot))
    with prog.stage("convex obstacles"):
        levels = prog.counter("  hull split levels", None, "level")

        def on_level(depth: int, parts: int, hulls: int) -> None:
            if levels is not None:
                levels.update(1)
                levels.set_postfix_str(f"{parts} parts tested, {hulls} hulls kept",
                                       refresh=True)

        safe_pts = run.draws.safe_points
        cap = int(run.opts.draws.obstacle_safe_samples)
        if 0 < cap < safe_pts.shape[0]:
            # a seeded uniform subset for the hull stage and the coverage seeding's
            # candidates (its own stream: the other stages are unchanged)
            pick = np.random.default_rng(run.root.spawn(1)[0]).choice(
                safe_pts.shape[0], size=cap, replace=False)
            safe_pts = safe_pts[np.sort(pick)]
        run.safe_pts = safe_pts
        try:
            run.obstacles = make_obstacles(
                run.draws.obstacle_points, run.clusters.labels, safe_pts,
                _scaled(run.opts.obstacles, run.robot), executor=run.pool, on_level=on_level)
        finally:
            if levels is not None:
                levels.close()


def _region_stage(run: _Run) -> None:
    """Certified IRIS regions (paper or coverage seeding), pruning, graph and coverage."""
    opts, obstacles, robot = run.opts, run.obstacles, run.robot
    with run.prog.stage("IRIS regions"):
        hull_vertices = [h.vertices for h in obstacles.hulls]
        if opts.growth.mode == "paper":
            grown = grow_regions(run.draws.seeds, obstacles.points, hull_vertices, robot.lower,
                                 robot.upper, opts.iris, safe_set=run.build_set,
                                 executor=run.pool,
                                 rng=np.random.default_rng(run.streams["iris"]))
            run.growth = _Growth(list(grown.regions), grown.n_dropped, _reasons(grown.dropped),
                                 int(grown.skipped_covered.size), "seeds", 0,
                                 sum(d.time_s for d in grown.dropped))
        else:
            # a safe draw inside a hull obstacle (a hull that swallowed some safe space)
            # cannot seed IRIS: the seed must be separable from every obstacle
            seedable = ~(obstacles.safe_inside if obstacles.safe_inside is not None
                         else obstacles.contains(run.safe_pts))
            cg = _grow_for_coverage(
                run.safe_pts[seedable], obstacles.points, hull_vertices, robot, opts.iris,
                run.build_set, opts.growth, run.streams["iris"], run.prog, run.pool)
            run.growth = _Growth(cg.regions, cg.n_dropped, cg.dropped_reasons, cg.n_covered,
                                 cg.stop_reason, cg.max_failed_seeds, cg.failed_seeds_s)
    with run.prog.stage("pruning"):
        run.pruned = prune_regions(run.growth.regions, opts.prune,
                                   rng=np.random.default_rng(run.streams["prune"]))
    with run.prog.stage("region graph"):
        run.graph = build_graph(run.pruned.regions, min_radius=opts.graph.min_edge_radius,
                                executor=run.pool)
    with run.prog.stage("coverage"):
        run.cov = coverage(run.graph.regions, run.safe_set,
                           rng=np.random.default_rng(run.streams["cover"]))


def _build_report(run: _Run, total_s: float, cpu_s: float) -> BuildReport:
    """What the build did (recorded in the map)."""
    g, report, pruned = run.growth, run.tt_report, run.pruned
    iris_times = (np.array([r.iris_time_s for r in g.regions]) if g.regions
                  else np.full(1, np.nan))
    cert_times = (np.array([r.certify_time_s for r in g.regions]) if g.regions
                  else np.full(1, np.nan))
    return BuildReport(
        tt=TTSummary(n_evals=report.n_evals, n_sweeps=report.n_sweeps, ranks=report.ranks,
                     n_params=report.n_params, validation_error=report.validation_error,
                     stop_reason=report.stop_reason, inverse_params=run.inv.n_params,
                     shape=tuple(run.grid.shape)),
        samples=SampleSummary(**run.draws.stats()),
        clusters=ClusterSummary(n_clusters=int(run.clusters.n_clusters),
                                n_noise=int(run.clusters.n_noise)),
        obstacles=ObstacleSummary(n_hulls=len(run.obstacles.hulls),
                                  n_points=int(run.obstacles.points.shape[0])),
        regions=RegionSummary(
            n_grown=len(g.regions), seeding=run.opts.growth.mode, n_skipped_covered=g.n_skipped,
            n_dropped=g.n_dropped, dropped_reasons=g.dropped_reasons,
            n_pruned_contained=int(pruned.dropped_contained.size),
            n_pruned_covered=int(pruned.dropped_covered.size),
            n_refined=int(sum(1 for r in g.regions
                              if r.certificate and r.certificate.n_refinements)),
            stop_reason=g.stop_reason, max_failed_seeds=g.max_failed_seeds),
        coverage=CoverageSummary(**run.cov),
        versions=package_versions(),
        timings_s={**run.prog.times, "total": total_s,
                   **{f"cpu:{k}": v for k, v in run.prog.cpu_times.items()},
                   "cpu:total": cpu_s,
                   "median_iris_region": float(np.median(iris_times)),
                   "median_certify_region": float(np.median(cert_times)),
                   "failed_seeds_worker_s": float(g.failed_seeds_s)},
    )


def build_map(robot: Robot, options: BuildOptions | None = None, *, rng: RngLike = 0,
              progress: bool = False, executor: Executor | None = None,
              tt: PrebuiltTT | None = None) -> CSpaceMap:
    """Run the offline pipeline and return the map.

    Parameters
    ----------
    robot : Robot
    options : BuildOptions, optional
        Per-robot fields left unset take the paper's defaults for the robot
        (:meth:`BuildOptions.resolved`); the map stores the resolved options.
    rng : int, Generator or None
        Build seed (an int is recorded in the map; default 0).
    progress : bool
        Say on stderr where the build is: one updating line on a terminal, a line a minute
        otherwise (:mod:`~tango_planner.mapping._progress`).
    executor : concurrent.futures.Executor, optional
        Runs the parallel stages (classification of the draws, the hull swallowing tests, IRIS
        growth + certification per seed chunk): any ``concurrent.futures``-style executor, e.g.
        a Dask ``Client.get_executor()``; the caller owns it. Default: a local pool of
        ``options.workers`` processes that die with this process (inline for 1 worker). The map
        does not depend on the executor or the worker count.
    tt : PrebuiltTT, optional
        A TT-cross run by :func:`build_tt` for the same inputs (robot up to its scene,
        density, grid, TT options, seed), used instead of running the stage: maps of one robot
        in several scenes share it (the benchmark of scenes does); the map is the same as
        without it, only its TT-cross time is ≈ 0.

    Returns
    -------
    CSpaceMap

    Raises
    ------
    ConfigError
        Invalid options (e.g. bins that do not factor into the reshape's modes), or ``tt`` was
        built for other inputs (the message names them).
    ExecutorError
        A worker process (or the Dask cluster) was lost; no map is returned.

    Notes
    -----
    Guarantee: every region in the map passed the sampling certificate
    (``Pr[unsafe fraction > ε] ≤ δ`` per region); uncertified regions are dropped and counted.
    """
    opts = (options or BuildOptions()).resolved(robot)
    seed_int = int(rng) if isinstance(rng, (int, np.integer)) else None
    root, streams = _streams(rng)
    t_total, c_total = time.perf_counter(), time.process_time()
    # one BLAS thread: the build's products are small (points × faces), where OpenBLAS's
    # threads cost more CPU than they save (the same results; forked workers inherit it)
    with one_blas_thread():
        own_pool = local_executor(opts.workers) if executor is None and opts.workers > 1 else None
        run = _Run(robot=robot, opts=opts, root=root, streams=streams,
                   prog=_Progress(progress, len(STAGES)),
                   pool=executor if executor is not None else own_pool)
        try:
            _threshold_stage(run)
            _tt_stage(run, tt)
            _draw_stage(run)
            _obstacle_stage(run)
            _region_stage(run)
        except BaseException as exc:
            # Ctrl-C, SIGTERM (the CLI raises on it) or an error: stop the workers now
            terminate_executor(own_pool)
            own_pool = None
            failure = executor_failure(exc)
            if failure is not None:
                raise failure from None
            raise
        finally:
            if own_pool is not None:
                own_pool.shutdown()
            run.prog.close()
    build_report = _build_report(run, time.perf_counter() - t_total, time.process_time() - c_total)
    return CSpaceMap(
        robot=robot, safe_set=run.safe_set, options=opts, tau_build=run.build_set.tau,
        tt_cores=tuple(np.array(c) for c in run.train.cores),
        obstacle_points=np.array(run.obstacles.points),
        obstacle_hulls=tuple(np.array(h.vertices) for h in run.obstacles.hulls),
        regions=run.pruned.regions, graph=run.graph, report=build_report, seed=seed_int,
    )


def format_summary(m: CSpaceMap) -> str:
    """The build summary table of ``m`` (:meth:`CSpaceMap.summary`)."""
    return m.summary()
