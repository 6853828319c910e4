"""The pair protocol's evaluation: seeds, one common time parameterization, scores.

Every planner compared on random start/goal pairs (:func:`tango_planner.studies.pairs.random_pairs`)
is treated alike:

* **Seeds.** A benchmark seed gives a root entropy (:func:`seed_entropy`); the pairs are drawn
  from ``SeedSequence(entropy)`` and each planner's per-query seed is
  :func:`pair_seed` ``(entropy, pair, family)`` = the first word of
  ``SeedSequence(entropy, spawn_key=(pair, family))``, so a pair's result depends neither on the
  number of pairs nor on the other planners (planners of one *family* share a seed).
* **One time parameterization.** The planner's geometric polyline is time-parameterized by
  :func:`evaluate_path`: ``time_parameterize(W, v_max, a_max, TrajectoryOptions(method="stop",
  max_step=max_step, speed=1.0))`` (rest to rest, exactly along the polyline, at the robot's
  full limits as in the paper, not the planner's default speed), so no planner's own trajectory
  code is measured.
* **Scores.** PDF score = minimum true ``p`` over the trajectory samples (≤ ``max_step`` apart);
  the samples are checked against the safe set (``safe``); path length = joint-space Euclidean
  length of the polyline; waypoints = its vertices, start and goal included. The endpoint bound
  ``min(p(q_s), p(q_g))`` (:func:`endpoint_bound`) is an upper bound of every planner's score,
  and two scores within a relative tolerance are a tie (:func:`compare_scores`).

:func:`score_query` runs one planner adapter (:mod:`tango_planner.studies.planners`) on one pair
and applies all of the above.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import TangoError

if TYPE_CHECKING:
    from tango_planner.metrics.safety import SafeSet
    from tango_planner.planning.trajectory import Trajectory
    from tango_planner.studies.planners import PlannerAdapter, QueryOutcome

__all__ = ["PathEvaluation", "ScoreComparison", "ScoredQuery", "compare_scores",
           "direct_valid", "endpoint_bound", "evaluate_path", "pair_seed", "score_query",
           "seed_entropy"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class PathEvaluation:
    """The common time parameterization and scores of one polyline.

    Attributes
    ----------
    trajectory : Trajectory
    duration_s : float
    pdf_score : float
        Minimum true p over ``trajectory.positions``.
    safe : bool
        Every trajectory sample is in the safe set.
    n_unsafe : int
        Unsafe trajectory samples.
    unsafe_reason : str or None
        Reason of the first unsafe sample (``limits``, ``density``, ``collision``).
    path_length : float
        Euclidean joint-space length of the polyline (rad).
    n_waypoints : int
    """

    trajectory: Trajectory
    duration_s: float
    pdf_score: float
    safe: bool
    n_unsafe: int
    unsafe_reason: str | None
    path_length: float
    n_waypoints: int


def evaluate_path(waypoints: FloatArray, safe_set: SafeSet, max_step: float = 0.01
                  ) -> PathEvaluation:
    """Time-parameterize a polyline with the protocol's settings and score it.

    Parameters
    ----------
    waypoints : ndarray of shape (k, dof), k ≥ 1
    safe_set : SafeSet
        The protocol's safe set; its robot's velocity and acceleration limits are used.
    max_step : float
        Trajectory sample spacing (rad, ∞- and 2-norm).

    Returns
    -------
    PathEvaluation

    Raises
    ------
    InputError
        Waypoints that are not a finite ``(k, dof)`` array.
    """
    from tango_planner.planning.trajectory import TrajectoryOptions, time_parameterize
    from tango_planner.planning.verify import verify_path

    robot = safe_set.density.robot
    W = np.asarray(waypoints, dtype=np.float64)
    traj = time_parameterize(W, robot.velocity_limits, robot.acceleration_limits,
                             TrajectoryOptions(method="stop", max_step=max_step,
                                               speed=1.0))
    check = verify_path(traj.positions, safe_set)
    length = float(np.sum(np.linalg.norm(np.diff(W, axis=0), axis=1))) if W.shape[0] > 1 else 0.0
    return PathEvaluation(traj, float(traj.duration_s), float(check.min_p), bool(check.ok),
                          int(check.n_unsafe), check.reason, length, int(W.shape[0]))


def seed_entropy(rng: RngLike) -> int:
    """Root entropy of a benchmark seed: a non-negative int as given, else drawn from ``rng``.

    Parameters
    ----------
    rng : int, Generator or None

    Returns
    -------
    int
        In ``[0, 2**63 - 1)``.
    """
    if isinstance(rng, (int, np.integer)) and int(rng) >= 0:
        return int(rng)
    return int(as_generator(rng).integers(0, 2**63 - 1))


def pair_seed(entropy: int, pair: int, family: int) -> int:
    """Per-query seed of planner ``family`` on pair ``pair``.

    Parameters
    ----------
    entropy : int
        Root entropy (:func:`seed_entropy`).
    pair : int
        Pair (or problem) index, ≥ 0.
    family : int
        Seed family of the planner, ≥ 0 (planners of one family get the same seed).

    Returns
    -------
    int
        First 32-bit word of ``SeedSequence(entropy, spawn_key=(pair, family))``.
    """
    ss = np.random.SeedSequence(entropy, spawn_key=(pair, family))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


@dataclass(frozen=True, eq=False)
class ScoredQuery:
    """One planner's answer to one pair, scored by :func:`evaluate_path`.

    Attributes
    ----------
    outcome : QueryOutcome
        The planner's geometric answer.
    evaluation : PathEvaluation or None
        None when the planner failed or its path could not be time-parameterized.
    error : str or None
        The time parameterization's error message, if it failed.
    cpu_time_s : float
        Process CPU time of the query (planning only, scoring excluded).
    """

    outcome: QueryOutcome
    evaluation: PathEvaluation | None
    error: str | None
    cpu_time_s: float

    @property
    def success(self) -> bool:
        """The planner returned a path and it was time-parameterized."""
        return self.evaluation is not None

    @property
    def status(self) -> str:
        """The planner's status, or ``trajectory_failed``."""
        return "trajectory_failed" if self.error is not None else self.outcome.status


def score_query(adapter: PlannerAdapter, safe_set: SafeSet, start: FloatArray,
                goal: FloatArray, seed: int, max_step: float = 0.01) -> ScoredQuery:
    """Plan one pair with ``adapter`` and score its path.

    Parameters
    ----------
    adapter : PlannerAdapter
    safe_set : SafeSet
        The protocol's safe set (scores and safety check).
    start, goal : ndarray of shape (dof,)
    seed : int
        The per-query seed (:func:`pair_seed`).
    max_step : float
        Trajectory sample spacing (rad).

    Returns
    -------
    ScoredQuery
        A time parameterization that raises a :class:`~tango_planner.errors.TangoError` is
        reported in ``error``, not raised.
    """
    c0 = time.process_time()
    out = adapter.query(start, goal, seed)
    cpu = time.process_time() - c0
    if not out.success or out.waypoints.shape[0] < 1:
        return ScoredQuery(out, None, None, cpu)
    try:
        ev = evaluate_path(out.waypoints, safe_set, max_step)
    except TangoError as exc:
        return ScoredQuery(out, None, str(exc), cpu)
    return ScoredQuery(out, ev, None, cpu)


def endpoint_bound(safe_set: SafeSet, pairs: FloatArray) -> FloatArray:
    """``min(p(q_s), p(q_g))`` per pair: an upper bound of every path's PDF score.

    Parameters
    ----------
    safe_set : SafeSet
    pairs : ndarray of shape (n, 2, dof)

    Returns
    -------
    ndarray of shape (n,)
    """
    P = np.asarray(pairs, dtype=np.float64)
    dof = P.shape[-1]
    return np.asarray(np.min(safe_set.density(P.reshape(-1, dof)).reshape(-1, 2), axis=1))


def direct_valid(safe_set: SafeSet, pairs: FloatArray, max_step: float = 0.01
                 ) -> NDArray[np.bool_]:
    """Whether the straight segment start → goal of each pair is safe at every sample.

    Parameters
    ----------
    safe_set : SafeSet
    pairs : ndarray of shape (n, 2, dof)
    max_step : float
        Sample spacing (rad).

    Returns
    -------
    ndarray of bool, shape (n,)
    """
    from tango_planner.planning.verify import densify, verify_path

    return np.array([verify_path(densify(P, max_step), safe_set).ok for P in pairs], dtype=bool)


@dataclass(frozen=True)
class ScoreComparison:
    """Paired PDF scores of planner a vs planner b over the pairs both solved.

    Attributes
    ----------
    n_both : int
    n_higher, n_equal, n_lower : int
        a higher / tied / lower (a tie: within the relative tolerance, or both at the bound).
    n_at_bound : int
        Both at the endpoint bound (a tie forced by the score's definition).
    median_a, median_b : float
        NaN when ``n_both`` is 0.
    """

    n_both: int
    n_higher: int
    n_equal: int
    n_lower: int
    n_at_bound: int
    median_a: float
    median_b: float


def compare_scores(a: FloatArray, b: FloatArray, bound: FloatArray | None = None, *,
                   rtol: float = 1e-12) -> ScoreComparison:
    """Compare paired PDF scores (both solved) with a relative tie tolerance.

    Parameters
    ----------
    a, b : ndarray of shape (n,)
        Non-negative scores of the two planners on the same pairs.
    bound : ndarray of shape (n,), optional
        The pairs' endpoint bounds; both scores at ``bound · (1 − rtol)`` or above are a tie.
    rtol : float
        Relative tolerance of a tie, ``|a − b| ≤ rtol · max(a, b)``.

    Returns
    -------
    ScoreComparison
    """
    x = np.asarray(a, dtype=np.float64).reshape(-1)
    y = np.asarray(b, dtype=np.float64).reshape(-1)
    n = x.shape[0]
    at_bound = np.zeros(n, dtype=bool)
    if bound is not None:
        lim = np.asarray(bound, dtype=np.float64).reshape(-1) * (1.0 - rtol)
        at_bound = (x >= lim) & (y >= lim)
    tie = at_bound | (np.abs(x - y) <= rtol * np.maximum(x, y))
    hi = int(np.sum((x > y) & ~tie))
    eq = int(np.sum(tie))
    nan = float("nan")
    return ScoreComparison(n, hi, eq, n - hi - eq, int(np.sum(at_bound)),
                           float(np.median(x)) if n else nan, float(np.median(y)) if n else nan)
