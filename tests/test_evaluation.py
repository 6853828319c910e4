"""The pair protocol's evaluation (``tango_planner.studies.evaluation``) against ground truth."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.planning.verify import densify
from tango_planner.studies.evaluation import (
    compare_scores,
    direct_valid,
    endpoint_bound,
    pair_seed,
    score_query,
    seed_entropy,
)
from tango_planner.studies.pairs import random_pairs
from tango_planner.studies.planners import QueryOutcome


class _Fixed:
    """An adapter that returns a fixed outcome."""

    label = "fixed"
    reproducible = True

    def __init__(self, outcome: QueryOutcome) -> None:
        self.outcome = outcome
        self.seeds: list[int] = []

    def prepare(self) -> float:
        return 0.0

    def query(self, start, goal, seed):
        self.seeds.append(seed)
        return self.outcome


def test_pair_seed_is_the_first_word_of_the_spawned_sequence():
    ss = np.random.SeedSequence(7, spawn_key=(3, 1))
    assert pair_seed(7, 3, 1) == int(ss.generate_state(1, dtype=np.uint32)[0])
    assert pair_seed(7, 3, 1) != pair_seed(7, 3, 2) and pair_seed(7, 3, 1) != pair_seed(7, 4, 1)


def test_seed_entropy_keeps_an_int_and_draws_otherwise():
    assert seed_entropy(5) == 5 and seed_entropy(np.int64(9)) == 9
    g = np.random.default_rng(1)
    assert seed_entropy(np.random.default_rng(1)) == int(g.integers(0, 2**63 - 1))


def test_compare_scores_counts_ties_and_the_endpoint_bound():
    a = np.array([0.5, 0.4, 0.3, 0.2, 0.9])
    b = np.array([0.4, 0.4 * (1 + 1e-14), 0.35, 0.1, 0.8])
    bound = np.array([1.0, 1.0, 1.0, 1.0, 0.8])  # last pair: both at the bound, a tie
    c = compare_scores(a, b, bound)
    assert (c.n_both, c.n_higher, c.n_equal, c.n_lower, c.n_at_bound) == (5, 2, 2, 1, 1)
    assert c.median_a == pytest.approx(0.4) and c.median_b == pytest.approx(0.4)
    assert compare_scores(a, b).n_higher == 3  # without the bound the last pair is a win
    empty = compare_scores(np.zeros(0), np.zeros(0))
    assert empty.n_both == 0 and np.isnan(empty.median_a)


def test_endpoint_bound_and_direct_segment(tiny_map):
    ss = tiny_map.safe_set
    pairs = random_pairs(ss, 4, rng=3)
    p = ss.density(pairs.reshape(-1, pairs.shape[-1])).reshape(-1, 2)
    np.testing.assert_array_equal(endpoint_bound(ss, pairs), p.min(axis=1))
    truth = [bool(np.all(ss(densify(P, 0.01)))) for P in pairs]
    assert direct_valid(ss, pairs).tolist() == truth


def test_score_query_scores_a_path_and_reports_failures(tiny_map):
    ss = tiny_map.safe_set
    s, g = random_pairs(ss, 1, rng=4)[0]
    W = np.stack([s, g])
    ok = score_query(_Fixed(QueryOutcome(True, "solved", W, 0.1)), ss, s, g, 11)
    assert ok.success and ok.status == "solved" and ok.error is None
    ev = ok.evaluation
    assert ev is not None and ev.n_waypoints == 2
    assert ev.path_length == pytest.approx(float(np.linalg.norm(g - s)))
    X = np.asarray(ev.trajectory.positions)
    assert ev.pdf_score == pytest.approx(float(ss.density(X).min()), rel=1e-12)
    assert ev.safe == bool(np.all(ss(X)))
    failed = score_query(_Fixed(QueryOutcome(False, "timeout", np.zeros((0, 3)), 1.0)), ss, s,
                         g, 11)
    assert not failed.success and failed.status == "timeout" and failed.evaluation is None
    bad = score_query(_Fixed(QueryOutcome(True, "solved", np.full((2, 3), np.nan), 0.1)), ss,
                      s, g, 11)
    assert not bad.success and bad.status == "trajectory_failed" and bad.error
