"""Sample good and bad configurations from the TT density and classify them with the truth.

Stage (paper Alg. 1, lines 3–6):

1. draw ``n_good`` configurations from ``p_TT`` and ``n_bad`` from ``1 ⊖ p_TT`` (grid indices drawn
   exactly from the TTs, then jittered uniformly inside their bins);
2. evaluate every draw with the **true** metric and collision (self-collision, and collision
   with the robot's scene if it has one; never the TT);
3. seeds = the ``n_seeds`` safe draws with the highest true p (from either set);
4. obstacle points = every colliding draw (self or scene; reclassified as an obstacle whatever
   its p), then
   the remaining unsafe draws up to ``n_obstacles`` in total, chosen by ``selection``:
   ``"boundary"`` (default) keeps those with the highest true p, i.e. nearest the threshold τ,
   which are the ones that shape IRIS regions (a deep obstacle point is shadowed by a nearer
   one); ``"worst"`` keeps the lowest p (a literal reading of the paper's "best obstacles").
   Measured on panda4 (``tango bench build``): "worst" leaves the band just below τ without
   obstacles, so regions grow into it and most fail their certificate;
5. the other safe draws are kept as ``safe_points``: the convex-obstacle stage uses them to measure
   how much safe space a hull swallows.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner._parallel import SharedPayload, map_tasks
from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics.safety import SafeSet, SafetyReport

if TYPE_CHECKING:  # annotations only: concurrent.futures loads with an executor
    from concurrent.futures import Executor

__all__ = ["DrawOptions", "SampleSet", "add_uniform_draws", "classify_draws"]

FloatArray = NDArray[np.float64]

#: Draws per classification task. Fixed (never derived from the worker count), and used inline
#: too, so the true p values are computed on the same row blocks whatever the executor.
CLASSIFY_CHUNK = 8192


@dataclass(frozen=True)
class DrawOptions:
    """Options of the sampling stage (the counts' paper defaults are per robot, see
    :class:`tango_planner.mapping.BuildOptions`).

    Attributes
    ----------
    n_good : int
        k_c, draws from p_TT (≥ 1).
    n_bad : int
        n_o, draws from 1 ⊖ p_TT (≥ 1).
    n_seeds : int
        k'_c, best safe draws kept as IRIS seeds (≥ 1).
    n_obstacles : int
        n'_o, unsafe draws kept as obstacle points (≥ 1).
    selection : {"boundary", "worst"}
        Which unsafe draws fill the obstacle budget: nearest τ (highest p) or lowest p.
    sampler : {"tt", "uniform"}
        Where the map build draws from (``uniform``: the ablation).
    world_draws : int
        Scenes: extra uniform draws the map build checks against the scene (≥ 0).
    obstacle_safe_samples : int
        At most this many safe draws are tested against the hulls (≥ 0; 0 = all).
    """

    n_good: int = field(default=50_000, metadata={"help": "k_c: draws from p_TT (≥ 1)"})
    n_bad: int = field(default=50_000, metadata={"help": "n_o: draws from 1 ⊖ p_TT (≥ 1)"})
    n_seeds: int = field(default=1000, metadata={
        "help": "k'_c: best safe draws used as IRIS seeds (≥ 1)"})
    n_obstacles: int = field(default=10_000, metadata={
        "help": "n'_o: worst unsafe draws kept as obstacles (≥ 1)"})
    selection: Literal["boundary", "worst"] = field(default="boundary", metadata={
        "help": "which unsafe draws fill n'_o: nearest τ (boundary) or lowest p (worst)"})
    sampler: Literal["tt", "uniform"] = field(default="tt", metadata={
        "help": "tt: draws from p_TT and 1 ⊖ p_TT (TANGO); uniform: ablation with uniform draws "
                "at the same number of metric evaluations (TT-cross evaluations included)"})
    world_draws: int = field(default=0, metadata={
        "help": "scenes: extra uniform draws checked against the scene; the ones in world "
                "collision become obstacle points on top of n'_o, the safe ones seed "
                "candidates (0 = off: only the TT draws that collide are reclassified as "
                "obstacles)"})
    obstacle_safe_samples: int = field(default=0, metadata={
        "help": "at most this many safe draws (a seeded uniform subset) are tested against the "
                "hull obstacles and offered as coverage seeds (0 = all; the balanced safe "
                "weight makes the hulls insensitive to it; for uniform-draw maps with millions "
                "of safe draws, e.g. the panda7 ablation)"})

    def __post_init__(self) -> None:
        if self.selection not in ("boundary", "worst"):
            raise ConfigError(f"selection must be 'boundary' or 'worst', got {self.selection!r}")
        if self.sampler not in ("tt", "uniform"):
            raise ConfigError(f"sampler must be 'tt' or 'uniform', got {self.sampler!r}")
        if min(self.world_draws, self.obstacle_safe_samples) < 0:
            raise ConfigError(f"world_draws and obstacle_safe_samples must be >= 0, got "
                              f"{self.world_draws}, {self.obstacle_safe_samples}")
        for name in ("n_good", "n_bad", "n_seeds", "n_obstacles"):
            v = getattr(self, name)
            if not isinstance(v, (int, np.integer)) or v < 1:
                raise ConfigError(f"{name} must be an integer >= 1, got {v!r}")


@dataclass(frozen=True, eq=False)
class SampleSet:
    """Classified draws.

    Attributes
    ----------
    seeds : ndarray of shape (k, dof)
        Safe configurations sorted by true p, best first (k ≤ n_seeds).
    seed_p : ndarray of shape (k,)
    obstacle_points : ndarray of shape (m, dof)
        Unsafe configurations (colliding first, then by p as ``selection`` says).
    obstacle_p : ndarray of shape (m,)
    safe_points : ndarray of shape (s, dof)
        All safe draws (including the seeds), sorted by true p, best first.
    safe_p : ndarray of shape (s,)
    n_good, n_bad : int
        Numbers of draws from p_TT and from 1 ⊖ p_TT.
    n_good_safe, n_bad_unsafe, n_colliding : int
        Safe draws among the p_TT draws, unsafe draws among the 1 ⊖ p_TT draws, and draws with
        p ≥ τ that collide (with the robot itself or with its scene).
    n_self_colliding, n_world_colliding : int
        ``n_colliding`` split: self-collision, and collision with the scene only (a draw in
        both counts as self-colliding: the scene is checked on self-collision-free draws).
        ``n_self_colliding + n_world_colliding == n_colliding``.
    time_s : float
        Wall time of classification.
    """

    seeds: FloatArray
    seed_p: FloatArray
    obstacle_points: FloatArray
    obstacle_p: FloatArray
    safe_points: FloatArray
    safe_p: FloatArray
    n_good: int
    n_bad: int
    n_good_safe: int
    n_bad_unsafe: int
    n_colliding: int
    time_s: float
    n_self_colliding: int = 0
    n_world_colliding: int = 0

    def __post_init__(self) -> None:
        if self.n_self_colliding + self.n_world_colliding != self.n_colliding:
            raise InputError(f"draws: {self.n_self_colliding} self- + {self.n_world_colliding} "
                             f"world-colliding draws != {self.n_colliding} colliding")
        for name in ("seeds", "seed_p", "obstacle_points", "obstacle_p", "safe_points", "safe_p"):
            getattr(self, name).setflags(write=False)

    def stats(self) -> dict[str, float | int]:
        """Counts and fractions (for the build summary)."""
        return {
            "n_good_draws": self.n_good,
            "n_bad_draws": self.n_bad,
            "good_draws_safe_fraction": self.n_good_safe / max(self.n_good, 1),
            "bad_draws_unsafe_fraction": self.n_bad_unsafe / max(self.n_bad, 1),
            "n_colliding": self.n_colliding,
            "n_self_colliding": self.n_self_colliding,
            "n_world_colliding": self.n_world_colliding,
            "n_seeds": int(self.seeds.shape[0]),
            "n_obstacle_points": int(self.obstacle_points.shape[0]),
            "n_safe_points": int(self.safe_points.shape[0]),
        }


def _classify_task(shared: SharedPayload, q: FloatArray) -> SafetyReport:
    safe_set: SafeSet = shared.payload
    return safe_set.classify(q)


def _classify(q: FloatArray, safe_set: SafeSet, executor: Executor | None) -> SafetyReport:
    """``safe_set.classify(q)`` in blocks of :data:`CLASSIFY_CHUNK` rows, on ``executor``."""
    blocks = [q[i:i + CLASSIFY_CHUNK] for i in range(0, q.shape[0], CLASSIFY_CHUNK)]
    shared = SharedPayload(safe_set)
    if executor is None or len(blocks) <= 1:
        reps = [_classify_task(shared, b) for b in blocks]
    else:
        reps = list(map_tasks(executor, _classify_task, [shared] * len(blocks), blocks))
    if not reps:
        return safe_set.classify(q)
    return SafetyReport(**{name: np.concatenate([getattr(r, name) for r in reps])
                           for name in ("safe", "p", "cost", "in_limits", "collides",
                                        "world_collides")})


def classify_draws(good: FloatArray, bad: FloatArray, safe_set: SafeSet,
                   options: DrawOptions, rng: RngLike = None, *,
                   executor: Executor | None = None) -> SampleSet:
    """Classify draws with the true safe set and select seeds and obstacle points.

    Parameters
    ----------
    good : ndarray of shape (n_good, dof)
        Draws from p_TT.
    bad : ndarray of shape (n_bad, dof)
        Draws from 1 ⊖ p_TT.
    safe_set : SafeSet
        True metric, τ, self-collision and the robot's scene.
    options : DrawOptions
    rng : Generator, int or None
        Breaks ties between equal p values (deterministic given the seed).
    executor : concurrent.futures.Executor, optional
        Runs the classification in blocks of :data:`CLASSIFY_CHUNK` draws (default inline);
        the result does not depend on it.

    Returns
    -------
    SampleSet
    """
    t0 = time.perf_counter()
    gen = as_generator(rng)
    q = np.vstack([good, bad])
    n_good = good.shape[0]
    rep = _classify(q, safe_set, executor)
    # SafeSet checks collision only where limits and p already pass (the expensive test); a
    # draw failing p is an obstacle point either way, so `collides` marks exactly the draws that
    # p alone would have kept ("self-colliding candidates reclassified as obstacles")
    tie = np.asarray(gen.random(q.shape[0]))
    safe_idx = np.flatnonzero(rep.safe)
    order = np.lexsort((tie[safe_idx], -rep.p[safe_idx]))
    safe_sorted = safe_idx[order]
    seeds_idx = safe_sorted[: options.n_seeds]
    unsafe = ~rep.safe
    coll_idx = np.flatnonzero(rep.collides)
    other_idx = np.flatnonzero(unsafe & ~rep.collides)
    sign = -1.0 if options.selection == "boundary" else 1.0
    other_idx = other_idx[np.lexsort((tie[other_idx], sign * rep.p[other_idx]))]
    obst_idx = np.concatenate([coll_idx, other_idx])[: options.n_obstacles]
    return SampleSet(
        seeds=q[seeds_idx].copy(),
        seed_p=rep.p[seeds_idx].copy(),
        obstacle_points=q[obst_idx].copy(),
        obstacle_p=rep.p[obst_idx].copy(),
        safe_points=q[safe_sorted].copy(),
        safe_p=rep.p[safe_sorted].copy(),
        n_good=n_good,
        n_bad=int(bad.shape[0]),
        n_good_safe=int(np.sum(rep.safe[:n_good])),
        n_bad_unsafe=int(np.sum(unsafe[n_good:])),
        n_colliding=int(coll_idx.size),
        time_s=time.perf_counter() - t0,
        n_self_colliding=int(np.sum(rep.collides & ~rep.world_collides)),
        n_world_colliding=int(np.sum(rep.collides & rep.world_collides)),
    )


def add_uniform_draws(draws: SampleSet, q: FloatArray, safe_set: SafeSet, *,
                      executor: Executor | None = None) -> SampleSet:
    """Add extra draws (e.g. uniform ones, to represent large world obstacles) to a sample set.

    The extra draws are classified like the others; the colliding ones (self or world, among
    those with ``p ≥ τ`` inside the limits) become obstacle points *on top of* the ``n'_o``
    budget, the safe ones join ``safe_points`` (merged by true p, best first; the existing
    draws come first among equal p). Seeds are unchanged. Unsafe extra draws that do not collide
    (``p < τ``) are dropped: the TT draws from ``1 ⊖ p_TT`` already represent low density.

    Parameters
    ----------
    draws : SampleSet
    q : ndarray of shape (n, dof)
    safe_set : SafeSet
    executor : concurrent.futures.Executor, optional

    Returns
    -------
    SampleSet
        With ``n_colliding`` (and its self/world split) counting the added obstacle points too.

    Raises
    ------
    InputError
        ``q`` of the wrong shape or not finite.
    """
    from dataclasses import replace

    t0 = time.perf_counter()
    rep = _classify(np.asarray(q, dtype=np.float64), safe_set, executor)
    coll = np.flatnonzero(rep.collides)
    safe = np.flatnonzero(rep.safe)
    sp = np.concatenate([draws.safe_points, q[safe]])
    spp = np.concatenate([draws.safe_p, rep.p[safe]])
    order = np.lexsort((np.arange(spp.size), -spp))
    return replace(
        draws,
        obstacle_points=np.concatenate([draws.obstacle_points, q[coll]]),
        obstacle_p=np.concatenate([draws.obstacle_p, rep.p[coll]]),
        safe_points=sp[order], safe_p=spp[order],
        n_colliding=draws.n_colliding + int(coll.size),
        n_self_colliding=draws.n_self_colliding + int(np.sum(rep.collides & ~rep.world_collides)),
        n_world_colliding=draws.n_world_colliding + int(np.sum(rep.collides
                                                              & rep.world_collides)),
        time_s=draws.time_s + time.perf_counter() - t0,
    )
