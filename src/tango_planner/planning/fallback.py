"""A bounded, verified sampling-based fallback for queries the region graph misses.

The graph of convex regions covers most, not all, of the safe set: an endpoint can sit in a
pocket no certified region reaches (``attach_failed``), start and goal can lie in different
components of the region graph (``no_path``), or repairs can run out (``verification_failed``).
:func:`rrt_connect` answers such a query directly, start to goal, with OMPL's RRT-Connect on the
**same validity as the map's safe set** (inside the joint limits, free of self-collision, true
``p ≥ τ``, through :class:`~tango_planner.metrics.safety.SafeSet`), and returns a path only after
it has passed the same dense verification as a graph path
(:func:`~tango_planner.planning.verify.verify_path` at ``max_step`` rad).

Guarantees and bounds:

* **bounded**: the OMPL solve stops after ``time_limit_s`` seconds (or at the first exact
  solution), the simplification after ``simplify_time_s``;
* **verified**: motions are checked at ``resolution`` rad (∞-norm, the verification's spacing
  rule; default 0.005 rad, the planner's ``max_step``), and the returned polyline is re-checked
  densely before it is reported; a path that fails is never returned;
* **seeded**: OMPL draws its random numbers from one global seed, so every call seeds it from
  ``seed`` and the query itself (a hash of start and goal) and creates its planner afterwards.
  Results therefore do not depend on the order of queries or on the thread that runs them (as
  long as the time limit is not hit). OMPL's global seed is process-wide: calls are serialised
  by a module lock (the fallback is rare; graph queries in other threads are not blocked).

The OMPL set-up and run are :class:`~tango_planner.planning.ompl_space.OmplSafeSpace`'s (shared
with the baselines). A caller that plans many queries on one safe set passes an
:class:`~tango_planner.planning.ompl_space.OmplSpaceCache` it owns (the
:class:`~tango_planner.planning.session.Planner` does), so the space is set up once.
"""

from __future__ import annotations

import threading
import time
import zlib
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.ompl_space import OmplSafeSpace, OmplSpaceCache
from tango_planner.planning.verify import densify, verify_path

__all__ = ["VARIANTS", "FallbackOptions", "FallbackPath", "rrt_connect"]

FloatArray = NDArray[np.float64]

#: The fallback variants (:attr:`FallbackOptions.variants`).
VARIANTS = ("patch", "endpoint", "bridge", "direct")

#: OMPL's random seed is global to the process: one fallback solve at a time.
_OMPL_LOCK = threading.Lock()


@dataclass(frozen=True)
class FallbackOptions:
    """Options of the RRT-Connect fallback.

    Attributes
    ----------
    enabled : bool
        Run the fallback at all (``Planner`` only).
    statuses : tuple of str
        Graph-planner statuses that trigger the fallback (``Planner`` only); unsafe endpoints
        never do (they have no valid path).
    time_limit_s : float
        Seconds for the OMPL solve, > 0 (it stops earlier at the first exact solution).
    direct_time_limit_s : float
        Seconds for the last resort, RRT-Connect start → goal (``"direct"``), > 0; default 5,
        the budget of the RRT-Connect baseline of the benchmarks (on held-out UR5
        MotionBenchMaker problems a 5-s last resort solved 20 of 30 hard queries where 2 s
        solved 15; docs/results.md §16).
    simplify_time_s : float
        Seconds for OMPL's path simplification, ≥ 0 (0 = no simplification).
    resolution : float
        Motion-check spacing in rad (∞-norm), in (0, 0.01]; default 0.005, the planner's
        verification spacing.
    range : float or None
        RRT-Connect's maximum extension in rad, > 0 (None = OMPL's default, 0.2 of the extent).
    seed : int
        Base seed; each query's OMPL seed is derived from it and the query's start and goal.
    variants : tuple of str
        Which fallbacks ``Planner`` tries, in this order, each only where it applies (the
        result's ``fallback`` names the one that answered): ``"patch"`` — the graph's last
        path failed the dense verification: each unsafe stretch of it is replaced by an
        RRT-Connect path between the safe samples just before and after it, the rest of the
        graph path is kept; ``"endpoint"`` — an endpoint in no
        map region is joined by RRT-Connect to a nearby region's seed, then the graph plans the
        rest; ``"bridge"`` — start and goal lie in different components of the region graph:
        RRT-Connect joins a region of one to a region of the other, the graph plans both ends;
        ``"direct"`` — RRT-Connect start → goal (the last resort).
    max_targets : int
        Target regions (endpoint) or region pairs (bridge) tried per variant, ≥ 1 (the
        nearest ones first); bounds the fallback's time to about
        ``max_targets × time_limit_s`` per variant.
    """

    enabled: bool = True
    statuses: tuple[str, ...] = ("no_path", "attach_failed", "verification_failed",
                                 "solver_failed")
    time_limit_s: float = 2.0
    direct_time_limit_s: float = 5.0
    simplify_time_s: float = 0.5
    resolution: float = 0.005
    range: float | None = None
    seed: int = 0
    variants: tuple[str, ...] = ("patch", "endpoint", "bridge", "direct")
    max_targets: int = 3

    def __post_init__(self) -> None:
        bad = [v for v in self.variants if v not in VARIANTS]
        if bad or not self.variants or len(set(self.variants)) != len(self.variants):
            raise ConfigError(f"fallback variants must be distinct values of {VARIANTS}, got "
                              f"{self.variants!r}")
        if not (isinstance(self.max_targets, int) and self.max_targets >= 1):
            raise ConfigError(f"fallback max_targets must be an integer >= 1, got "
                              f"{self.max_targets!r}")
        if not (np.isfinite(self.time_limit_s) and self.time_limit_s > 0):
            raise ConfigError(f"fallback time_limit_s must be > 0, got {self.time_limit_s}")
        if not (np.isfinite(self.direct_time_limit_s) and self.direct_time_limit_s > 0):
            raise ConfigError(f"fallback direct_time_limit_s must be > 0, got "
                              f"{self.direct_time_limit_s}")
        if not (np.isfinite(self.simplify_time_s) and self.simplify_time_s >= 0):
            raise ConfigError(f"fallback simplify_time_s must be >= 0, got "
                              f"{self.simplify_time_s}")
        if not (np.isfinite(self.resolution) and 0 < self.resolution <= 0.01):
            raise ConfigError(f"fallback resolution must be in (0, 0.01] rad, got "
                              f"{self.resolution}")
        if self.range is not None and not (np.isfinite(self.range) and self.range > 0):
            raise ConfigError(f"fallback range must be > 0, got {self.range}")
        if self.seed < 0:
            raise ConfigError(f"fallback seed must be >= 0, got {self.seed}")


@dataclass(frozen=True, eq=False)
class FallbackPath:
    """Outcome of :func:`rrt_connect`.

    Attributes
    ----------
    success : bool
        A path was found and passed the dense verification.
    status : str
        ``"solved"``, ``"timeout"`` (no path within the time limit) or ``"verification_failed"``
        (OMPL's path failed the dense re-check; never returned as a success).
    message : str
        One readable line.
    waypoints : ndarray of shape (k, dof)
        Vertices of the verified polyline, start first, goal last (empty on failure).
    time_s : float
        Wall time of the call (solve, simplification, verification).
    n_verified : int
        Samples checked by the final verification.
    min_p : float or None
        Minimum true p over the verified samples.
    seed : int
        The OMPL seed used.
    """

    success: bool
    status: str
    message: str
    waypoints: FloatArray
    time_s: float
    n_verified: int = 0
    min_p: float | None = None
    seed: int = 0


def query_seed(seed: int, start: FloatArray, goal: FloatArray) -> int:
    """OMPL seed of one query: from ``seed`` and the bytes of ``start`` and ``goal``."""
    h = zlib.crc32(np.ascontiguousarray(start, dtype=np.float64).tobytes())
    h = zlib.crc32(np.ascontiguousarray(goal, dtype=np.float64).tobytes(), h)
    ss = np.random.SeedSequence([int(seed), int(h)])
    return int(ss.generate_state(1, dtype=np.uint32)[0] % (2**31 - 2)) + 1


def rrt_connect(safe_set: SafeSet, start: ArrayLike, goal: ArrayLike,
                options: FallbackOptions | None = None, *, max_step: float = 0.005,
                cache: OmplSpaceCache | None = None) -> FallbackPath:
    """Plan start → goal with OMPL RRT-Connect on the safe set, verified densely.

    Parameters
    ----------
    safe_set : SafeSet
        The map's safe set (limits, self-collision, ``p ≥ τ``): the validity of every state
        and of every motion sample.
    start, goal : array_like of shape (dof,)
        Safe configurations (rad).
    options : FallbackOptions, optional
    max_step : float
        Spacing (rad, ∞-norm) of the final verification, > 0.
    cache : OmplSpaceCache, optional
        The caller's cache of OMPL spaces (None: the space is set up for this call only).

    Returns
    -------
    FallbackPath
        ``success`` only if the returned polyline passed :func:`verify_path` at ``max_step``.

    Raises
    ------
    InputError
        Start or goal of the wrong shape, not finite, or not safe.
    ConfigError
        ``max_step ≤ 0``.
    DependencyMissingError
        OMPL is not importable.
    """
    opts = options or FallbackOptions()
    if not (np.isfinite(max_step) and max_step > 0):
        raise ConfigError(f"max_step must be > 0, got {max_step}")
    robot = safe_set.density.robot
    s = np.asarray(start, dtype=np.float64).reshape(-1)
    g = np.asarray(goal, dtype=np.float64).reshape(-1)
    for name, x in (("start", s), ("goal", g)):
        if x.shape != (robot.dof,) or not np.all(np.isfinite(x)):
            raise InputError(f"fallback {name}: expected {robot.dof} finite values, got shape "
                             f"{x.shape}")
    ok = safe_set(np.vstack([s, g]))
    if not ok.all():
        which = "start" if not ok[0] else "goal"
        raise InputError(f"fallback {which} is not safe; hint: check it with 'tango density'")
    t0 = time.perf_counter()
    seed = query_seed(opts.seed, s, g)
    empty = np.zeros((0, robot.dof))
    wps = _solve(safe_set, s, g, opts, seed, cache)
    if wps is None:
        return FallbackPath(False, "timeout", f"RRT-Connect found no path within "
                            f"{opts.time_limit_s:g} s", empty, time.perf_counter() - t0,
                            seed=seed)
    # the path is exactly start → … → goal (OMPL copies the states)
    wps[0], wps[-1] = s, g
    check = verify_path(densify(wps, max_step), safe_set)
    dt = time.perf_counter() - t0
    if not check.ok:
        return FallbackPath(False, "verification_failed",
                            f"RRT-Connect path failed the dense re-check: {check.message}",
                            empty, dt, check.n_checked, check.min_p, seed)
    return FallbackPath(True, "solved", f"RRT-Connect path with {wps.shape[0]} waypoints, "
                        f"verified at {max_step:g} rad ({check.n_checked} samples)", wps, dt,
                        check.n_checked, check.min_p, seed)


def _solve(safe_set: SafeSet, s: FloatArray, g: FloatArray, opts: FallbackOptions,
           seed: int, cache: OmplSpaceCache | None) -> FloatArray | None:
    """OMPL RRT-Connect (+ simplification) under the OMPL lock; the waypoints or None."""
    with _OMPL_LOCK:
        sp = (cache.get(safe_set, opts.resolution) if cache is not None
              else OmplSafeSpace(safe_set, opts.resolution))

        def make() -> object:
            planner = sp.og.RRTConnect(sp.si)
            if opts.range is not None:
                planner.setRange(float(opts.range))
            return planner

        run = sp.solve(make, s, g, seed=seed, time_limit=opts.time_limit_s)
        if not run.solved:
            return None
        if opts.simplify_time_s > 0:
            sp.og.PathSimplifier(sp.si).simplify(run.path, float(opts.simplify_time_s))
        return sp.waypoints(run.path)
