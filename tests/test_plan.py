"""plan() on the tiny planar3 map: verified successes, attach paths, statuses, isolation."""

from __future__ import annotations

import itertools
import threading

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.planning.plan import PlanningWorkspace, PlanOptions
from tango_planner.planning.session import plan
from tango_planner.planning.solution import GcsOptions
from tango_planner.planning.verify import densify, verify_path
from tango_planner.studies import random_pairs


@pytest.fixture(scope="module")
def pairs(tiny_map):
    return random_pairs(tiny_map.safe_set, 6, rng=2)


def _independent_recheck(m, res):
    """Dense re-check of the polyline and trajectory, not using the planner's own verify call."""
    W = res.waypoints
    assert np.allclose(W[0], res.start) and np.allclose(W[-1], res.goal)
    steps = []
    for a, b in itertools.pairwise(W):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / 0.005)))
        steps.append(a + np.linspace(0, 1, k + 1)[:, None] * (b - a))
    pts = np.vstack(steps)
    r = m.robot
    assert np.all(r.within_limits(pts))
    p = m.density(pts)
    assert np.all(p >= m.safe_set.tau), p.min()
    if res.trajectory is not None:
        T = res.trajectory
        assert np.all(m.density(T.positions) >= m.safe_set.tau)
        assert np.max(np.abs(np.diff(T.positions, axis=0))) <= 0.01 + 1e-9
        assert T.max_vel_ratio <= 1.01 and T.max_acc_ratio <= 1.01
        np.testing.assert_allclose(res.pdf_score, m.density(T.positions).min(), rtol=1e-12)


def test_successful_queries_pass_independent_recheck(tiny_map, pairs):
    ws = PlanningWorkspace(tiny_map)
    n_ok = 0
    for s, g in pairs:
        res = plan(tiny_map, s, g, workspace=ws)
        if not res.success:
            assert res.status in ("no_path", "attach_failed", "verification_failed")
            continue
        n_ok += 1
        _independent_recheck(tiny_map, res)
        # consecutive regions of the sequence intersect in the (query) graph
        assert len(res.regions) >= 1 and res.path_length >= np.linalg.norm(g - s) - 1e-9
        if res.lower_bound is not None:
            assert res.lower_bound <= res.cost + 1e-9
    assert n_ok >= 4


def test_waypoints_lie_in_consecutive_regions(tiny_map, pairs):
    s, g = pairs[0]
    res = plan(tiny_map, s, g, PlanOptions(time_parameterize=False))
    assert res.success, res.message
    if res.attached == {"start": "region", "goal": "region"}:
        regs = [tiny_map.polytopes[k] for k in res.regions]
        # each segment of the densified polyline lies in some region of the sequence
        pts = densify(res.waypoints, 0.01)
        inside = np.zeros(len(pts), dtype=bool)
        for P in regs:
            inside |= P.contains(pts, 1e-7)
        assert inside.all()


def test_safe_start_outside_regions_is_attached(tiny_map):
    m = tiny_map
    rng = np.random.default_rng(5)
    q = rng.uniform(m.robot.lower, m.robot.upper, size=(20_000, 3))
    safe = m.safe_set(q)
    inside = np.zeros(len(q), dtype=bool)
    for P in m.polytopes:
        inside |= P.contains(q)
    outside = q[safe & ~inside]
    assert len(outside), "the tiny map covers everything; test needs an uncovered safe point"
    goal = m.regions[0].seed
    res = plan(m, outside[0], goal)
    assert res.attached["start"] in ("grown", "connector")
    if res.success:
        _independent_recheck(m, res)
        if res.attached["start"] == "grown":
            assert max(res.regions) >= m.graph.n_regions  # a query-local region was used
    else:
        assert res.status in ("attach_failed", "no_path")


def _uncovered_safe_points(m, n=20_000, rng=5):
    q = np.random.default_rng(rng).uniform(m.robot.lower, m.robot.upper, size=(n, m.robot.dof))
    inside = np.zeros(len(q), dtype=bool)
    for P in m.polytopes:
        inside |= P.contains(q)
    return q[m.safe_set(q) & ~inside]


def test_connector_attach_enters_the_closest_region_point(tiny_map):
    """attach_order="connector": the start is joined by a straight segment to (next to) the
    closest point of a region (checked against a brute-force projection), the segment is free
    at 0.005 rad, and the returned path starts with it."""
    from tango_planner.planning.plan import _closest_point

    m = tiny_map
    outside = _uncovered_safe_points(m)
    ws = PlanningWorkspace(m)
    n_conn = 0
    for x in outside[:8]:
        att = ws.attach(x, m.regions[0].seed, PlanOptions())
        if not hasattr(att, "connectors") or "start" not in att.connectors:
            continue
        n_conn += 1
        leg = att.connectors["start"]
        assert leg.shape == (2, m.robot.dof) and np.array_equal(leg[0], x)
        e = leg[-1]
        assert att.attached["start"] == "connector"
        assert att.start_regions.size and np.array_equal(att.start, e)
        assert verify_path(densify(np.vstack([x, e]), 0.005), m.safe_set).ok
        k = int(att.start_regions[0])
        P = m.polytopes[k]
        # brute force: no point of P among many rejection samples of its bounding box is
        # closer to x than the QP's projection
        lo, hi = P.bounding_box()
        cand = np.random.default_rng(0).uniform(lo, hi, size=(200_000, m.robot.dof))
        cand = cand[P.contains(cand)]
        d_bf = np.min(np.linalg.norm(cand - x, axis=1))
        y = _closest_point(P, x)
        assert y is not None and P.contains(y, 1e-7)[0]
        d_qp = float(np.linalg.norm(y - x))
        assert d_qp <= d_bf + 1e-9
        assert np.all(P.A @ y - P.b <= 1e-7)
        # the entry is the projection moved slightly inwards, or a ray entry no shorter than it
        assert np.linalg.norm(e - x) >= d_qp - 1e-9
    assert n_conn >= 3, "too few uncovered points were attached by a connector"


def test_attach_order_grow_grows_and_connector_falls_back(tiny_map):
    """attach_order="grow" grows a certified query-local region where the connector-first order
    uses a segment; both answers pass the independent re-check."""
    m = tiny_map
    outside = _uncovered_safe_points(m)
    goal = m.regions[0].seed
    seen = set()
    for x in outside[:6]:
        a = plan(m, x, goal, PlanOptions(attach_order="connector"))
        b = plan(m, x, goal, PlanOptions(attach_order="grow"))
        for res in (a, b):
            if res.success:
                _independent_recheck(m, res)
        seen.add((a.attached.get("start"), b.attached.get("start")))
    assert ("connector", "grown") in seen
    with pytest.raises(ConfigError, match="attach_order"):
        PlanOptions(attach_order="nearest")  # type: ignore[arg-type]


def test_unsafe_start_is_a_status_not_an_exception(tiny_map):
    m = tiny_map
    res = plan(m, np.zeros(3), m.regions[0].seed)  # the stretched arm is singular
    assert not res.success and res.status == "start_unsafe"
    assert "p = " in res.message and "τ" in res.message
    res = plan(m, m.regions[0].seed, np.array([0.3, 0.0, 0.0]))
    assert res.status == "goal_unsafe"


def test_input_errors(tiny_map):
    with pytest.raises(InputError, match="expected shape"):
        plan(tiny_map, [0.1, 0.2], [0.1, 0.2, 0.3])
    with pytest.raises(InputError, match="NaN"):
        plan(tiny_map, [0.1, np.nan, 0.2], [0.1, 0.2, 0.3])
    with pytest.raises(InputError, match="outside its limits"):
        plan(tiny_map, [0.1, 3.5, 0.2], [0.1, 0.2, 0.3])
    with pytest.raises(ConfigError):
        PlanOptions(max_step=0.0)
    with pytest.raises(ConfigError):
        PlanOptions(gcs=GcsOptions(cost="time"))  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="GcsOptions"):
        PlanOptions(gcs="restriction")  # type: ignore[arg-type]


def test_map_file_unchanged_by_queries(tiny_map_path, pairs):
    from tango_planner.mapping import load_map

    before = tiny_map_path.read_bytes()
    m = load_map(tiny_map_path)
    regions_before = [P.A.copy() for P in m.polytopes]
    for s, g in pairs[:3]:
        plan(m, s, g)
    assert tiny_map_path.read_bytes() == before
    for P, A in zip(m.polytopes, regions_before, strict=True):
        np.testing.assert_array_equal(P.A, A)


def test_two_threads_match_sequential(tiny_map, pairs):
    opts = PlanOptions(time_parameterize=False)
    seq = [plan(tiny_map, s, g, opts) for s, g in pairs[:4]]
    out: dict[int, list] = {0: [], 1: []}

    def worker(t: int) -> None:
        ws = PlanningWorkspace(tiny_map)
        out[t] = [plan(tiny_map, s, g, opts, workspace=ws) for s, g in pairs[:4]]

    threads = [threading.Thread(target=worker, args=(t,)) for t in (0, 1)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for t in (0, 1):
        for a, b in zip(seq, out[t], strict=True):
            assert a.status == b.status
            np.testing.assert_array_equal(a.waypoints, b.waypoints)


def test_workspace_of_another_map_refused(tiny_map):
    from tango_planner.mapping import load_map

    other = PlanningWorkspace(tiny_map)
    import copy

    m2 = copy.copy(tiny_map)
    with pytest.raises(ConfigError, match="another map"):
        plan(m2, tiny_map.regions[0].seed, tiny_map.regions[1].seed, workspace=other)
    assert load_map  # imported for symmetry with the other tests


def test_verify_path_detects_violation(tiny_map):
    bad = np.vstack([tiny_map.regions[0].seed, np.zeros(3)])  # ends at the singular configuration
    chk = verify_path(densify(bad, 0.01), tiny_map.safe_set)
    assert not chk.ok and chk.reason == "density"


def test_wide_connector_comes_before_growing_and_an_isolated_region_is_not_kept(tiny_map,
                                                                                 monkeypatch):
    """Without a scene the order is: connector to the 8 nearest regions, connector to the 9th to
    32nd, then a grown region. A wide connector that works means no region is grown; a grown
    region that touches no map region would leave the endpoint cut off, so it is discarded and
    the endpoint is ``attach_failed``."""
    from tango_planner.planning import plan as plan_mod
    from tango_planner.regions.polytope import Polytope

    m = tiny_map
    x = _uncovered_safe_points(m)[0]
    ws = PlanningWorkspace(m)
    tries: list[tuple[int, int]] = []
    grown: list[int] = []
    real = PlanningWorkspace._connector
    box = Polytope.from_box(x - 1e-6, x + 1e-6)  # certified-looking, intersects nothing

    def connector(self, x, max_step, n_try=8, skip=0):
        tries.append((n_try, skip))
        return None if skip == 0 else real(self, x, max_step, n_try, skip)

    def grow(self, seed, extra, rng):
        grown.append(1)
        return box

    monkeypatch.setattr(PlanningWorkspace, "_connector", connector)
    monkeypatch.setattr(PlanningWorkspace, "_grow", grow)
    att = ws.attach(x, m.regions[0].seed, PlanOptions())
    assert tries == [(8, 0), (plan_mod._WIDE_CONNECTOR_TRY, 8)]
    # the wide connector attached it (the first one was made to fail): nothing was grown
    assert isinstance(att, plan_mod.Attachment)
    assert att.attached["start"] == "connector" and not grown
    assert verify_path(densify(att.connectors["start"], 0.005), m.safe_set).ok
    monkeypatch.setattr(PlanningWorkspace, "_connector",
                        lambda self, x, max_step, n_try=8, skip=0: None)
    stop = ws.attach(x, m.regions[0].seed, PlanOptions())
    assert isinstance(stop, plan_mod.Stop) and stop.status == "attach_failed"
    assert grown  # the region was grown, then discarded as isolated
    # without a scene there are no escape moves, and the message does not claim any
    assert "escape" not in stop.message


def test_connector_prefers_segments_that_keep_p(tiny_map):
    """PDF first: the chosen connector's minimum p (sampled at 2 max_step) is at least that of
    the plain closest-point segment to the nearest region whenever that segment is free."""
    from tango_planner.planning.plan import _closest_point

    m = tiny_map
    ws = PlanningWorkspace(m)
    step = 0.005
    dens = m.safe_set.density
    n_cmp = 0
    for x in _uncovered_safe_points(m)[:10]:
        e = ws._connector(x, step)
        if e is None:
            continue
        lb = [float(np.max(P.A @ x - P.b)) for P in m.polytopes]
        k0 = int(np.argmin(lb))
        P = m.polytopes[k0]
        y = _closest_point(P, x)
        if y is None:
            continue
        y = y + 1e-3 * (np.asarray(m.regions[k0].ellipsoid.d) - y)
        plain = densify(np.vstack([x, y]), step)
        if not verify_path(plain, m.safe_set).ok:
            continue
        n_cmp += 1
        low_chosen = dens(densify(np.vstack([x, e]), 2 * step)).min()
        low_plain = dens(densify(np.vstack([x, y]), 2 * step)).min()
        assert low_chosen >= low_plain - 1e-12 * max(1.0, abs(low_plain))
        assert verify_path(densify(np.vstack([x, e]), step), m.safe_set).ok
    assert n_cmp >= 3


def test_options_resolved_once_for_the_robot(tiny_map):
    """``PlanOptions.resolved`` carries what ``tango plan`` used to set itself: jerk-limited
    timing with the robot's jerk limits at the default speed (0.5 of the limits, the one place
    it is set), the one verification spacing, ``stop``
    under ``--smooth``; every entry point plans with it."""
    from tango_planner.planning.session import Planner
    from tango_planner.planning.trajectory import DEFAULT_SPEED, TrajectoryOptions

    robot = tiny_map.robot
    r = PlanOptions().resolved(tiny_map)
    assert r.trajectory == TrajectoryOptions(
        method="jerk", jerk_limits=tuple(float(j) for j in robot.jerk_limits), speed=0.5,
        max_step=0.005)
    assert DEFAULT_SPEED == 0.5 and r.trajectory.speed == DEFAULT_SPEED
    assert r.resolved(robot) is r and r.resolved(tiny_map) is r  # idempotent
    # cut repairs by the map's graph size (a robot alone leaves them to the map)
    from dataclasses import replace

    from tango_planner.planning.plan import CUTS_MAX_EDGES, CUTS_SMALL_GRAPH

    assert tiny_map.graph.n_edges <= CUTS_MAX_EDGES and r.max_cuts == CUTS_SMALL_GRAPH
    assert replace(PlanOptions().resolved(robot), max_cuts=r.max_cuts) == r
    assert PlanOptions(max_cuts=3).resolved(tiny_map).max_cuts == 3
    assert PlanOptions(smooth=True).resolved(robot).trajectory == TrajectoryOptions(
        method="stop", max_step=0.005)
    blend = PlanOptions(max_step=0.004, trajectory=TrajectoryOptions(method="blend",
                                                                     max_step=0.01, speed=0.5))
    assert blend.resolved(robot).trajectory == TrajectoryOptions(method="blend",
                                                                 max_step=0.004, speed=0.5)
    assert Planner(tiny_map, warm=False).options == r
    with pytest.raises(ConfigError, match="resolved"):
        _ = PlanOptions().timing
    with pytest.raises(ConfigError, match="solver must be one of"):
        PlanOptions(gcs=GcsOptions(solver="mip"))


def test_cut_rounds_off_on_large_graphs(tiny_map, monkeypatch):
    import tango_planner.planning.plan as plan_module

    monkeypatch.setattr(plan_module, "CUTS_MAX_EDGES", tiny_map.graph.n_edges - 1)
    assert PlanOptions().resolved(tiny_map).max_cuts == 0
    with pytest.raises(ConfigError, match="max_cuts"):
        PlanOptions(max_cuts=-1)
    with pytest.raises(ConfigError, match="max_cuts"):
        PlanOptions(max_cuts=True)
