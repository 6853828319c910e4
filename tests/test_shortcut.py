"""Length against quality (issue 23, deliverable 5): shortcuts of the graph path above a p floor.

Ground truth: every answer is re-checked independently (dense samples ≤ 0.005 rad, the true
density, limits, collisions); the floor is recomputed from the graph path's own PDF score; the
direct segment is checked by brute force.
"""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import ConfigError
from tango_planner.planning.plan import PlanOptions
from tango_planner.planning.session import plan
from tango_planner.planning.shortcut import shortcut_path
from tango_planner.planning.verify import densify, verify_path
from tango_planner.studies import random_pairs


@pytest.fixture(scope="module")
def answers(tiny_map):
    """(pair, graph answer, keep=1 answer, keep=0 answer) for solved pairs of the tiny map."""
    out = []
    for s, g in random_pairs(tiny_map.safe_set, 12, rng=5):
        base = plan(tiny_map, s, g)
        if not base.success or base.fallback is not None:
            continue
        out.append(((s, g), base, plan(tiny_map, s, g, PlanOptions(shortcut=1.0)),
                    plan(tiny_map, s, g, PlanOptions(shortcut=0.0))))
    assert len(out) >= 6
    return out


def _samples(w: np.ndarray) -> np.ndarray:
    """Independent dense samples of a polyline, ≤ 0.005 rad apart (∞-norm)."""
    parts = [w[:1]]
    for a, b in itertools.pairwise(w):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / 0.005)))
        parts.append(a + np.linspace(0, 1, k + 1)[1:, None] * (b - a))
    return np.vstack(parts)


def _min_p(m, w: np.ndarray) -> float:
    pts = _samples(w)
    assert np.all(m.robot.within_limits(pts))
    assert not np.any(m.robot.in_collision(pts))
    return float(m.density(pts).min())


def test_shortcuts_are_valid_shorter_and_keep_their_floor(tiny_map, answers):
    tau = tiny_map.safe_set.tau
    n_changed = 0
    for (s, g), base, keep1, keep0 in answers:
        L = base.path_length
        score = _min_p(tiny_map, base.waypoints)  # the graph polyline's PDF score
        for res, keep in ((keep1, 1.0), (keep0, 0.0)):
            assert res.success, res.message
            np.testing.assert_allclose(res.waypoints[0], s, rtol=0, atol=1e-12)
            np.testing.assert_allclose(res.waypoints[-1], g, rtol=0, atol=1e-12)
            assert res.path_length <= L * (1 + 1e-9)
            low = _min_p(tiny_map, res.waypoints)
            floor = tau + keep * (score - tau)
            # every new segment keeps the floor (up to where the samples fall: the planner's
            # are not these)
            assert low >= floor * (1 - 1e-4), (low, floor)
            assert low >= tau
            if res.path_length < L * (1 - 1e-6):
                n_changed += 1
                assert res.regions == () and "shortcut" in res.message
            else:
                assert res.regions == base.regions
        # the length end is at most as long as the quality end
        assert keep0.path_length <= keep1.path_length * (1 + 1e-9)
        # keep = 1 never lowers the PDF score of the graph path
        assert _min_p(tiny_map, keep1.waypoints) >= score * (1 - 1e-4)
    assert n_changed >= 2, "no answer was shortened: the test shows nothing"


def test_a_valid_direct_segment_is_what_keep_0_returns(tiny_map, answers):
    seen = 0
    for (s, g), _base, _, keep0 in answers:
        seg = _samples(np.vstack([s, g]))
        direct_ok = (np.all(tiny_map.robot.within_limits(seg))
                     and not np.any(tiny_map.robot.in_collision(seg))
                     and tiny_map.density(seg).min() >= tiny_map.safe_set.tau * (1 + 1e-6))
        if direct_ok:
            seen += 1
            assert keep0.waypoints.shape[0] == 2
            np.testing.assert_allclose(keep0.path_length, np.linalg.norm(g - s), rtol=1e-12)
    assert seen >= 1, "no pair with a valid direct segment: the test shows nothing"


def test_default_is_the_graph_path_unchanged(tiny_map, answers):
    (s, g), base, _, _ = answers[0]
    again = plan(tiny_map, s, g, PlanOptions(shortcut=None))
    np.testing.assert_array_equal(again.waypoints, base.waypoints)
    assert "shortcut" not in base.message and "shortcut" not in base.timings


def test_shortcut_path_keeps_an_unshortenable_path(tiny_map, answers):
    (_s, _g), base, _, _ = answers[0]
    w = base.waypoints[:2]
    chk = verify_path(densify(w, 0.005), tiny_map.safe_set)
    out = shortcut_path(w, chk, tiny_map.safe_set, 0.0, 0.005)
    assert not out.changed and out.waypoints is w


@pytest.mark.parametrize("bad", [-0.1, 1.5, float("nan"), True, "1"])
def test_bad_keep_is_refused(bad):
    with pytest.raises(ConfigError):
        PlanOptions(shortcut=bad)


def test_shortcut_path_argument_errors(tiny_map, answers):
    (_s, _g), base, _, _ = answers[0]
    chk = verify_path(densify(base.waypoints, 0.005), tiny_map.safe_set)
    with pytest.raises(ConfigError):
        shortcut_path(base.waypoints, chk, tiny_map.safe_set, 2.0, 0.005)
    with pytest.raises(ConfigError):
        shortcut_path(base.waypoints, chk, tiny_map.safe_set, 0.5, 0.0)


def test_cli_shortcut_flag(tiny_map_path, tiny_map, answers, capsys):
    (s, g), _base, _, keep0 = answers[0]
    vec = lambda x: ",".join(f"{v:.17g}" for v in x)  # noqa: E731
    assert main(["plan", str(tiny_map_path), "--start", vec(s), "--goal", vec(g), "--json",
                 "--no-samples", "--shortcut", "0"]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(out["path_length"], keep0.path_length, rtol=1e-9)
    with pytest.raises(SystemExit) as exc:
        main(["plan", str(tiny_map_path), "--start", vec(s), "--goal", vec(g), "--shortcut",
              "1.5"])
    assert exc.value.code == 2
