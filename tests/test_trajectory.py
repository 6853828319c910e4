"""Time parameterization: on the polyline, within limits, TOPPRA agreement, blending."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.planning.trajectory import TrajectoryOptions, time_parameterize
from tango_planner.regions.polytope import Polytope

VEL = np.array([2.175, 2.175, 2.175, 2.175])
ACC = np.array([15.0, 7.5, 10.0, 12.5])
W = np.array([[0.0, 0.0, 0.0, 0.0], [1.0, 0.2, 0.0, 0.0], [1.2, 1.5, 0.3, -0.2],
              [1.25, 1.52, 0.31, -0.2], [2.0, 2.0, 2.0, 2.0]])


def _dist_to_polyline(P: np.ndarray, W: np.ndarray) -> np.ndarray:
    a, ab = W[:-1], np.diff(W, axis=0)
    u = np.clip(np.einsum("nkj,kj->nk", P[:, None] - a[None], ab) / np.sum(ab * ab, 1), 0, 1)
    return np.min(np.linalg.norm(a[None] + u[..., None] * ab[None] - P[:, None], axis=2), axis=1)


def _check_common(tr, vel=VEL, acc=ACC):
    assert tr.times[0] == 0.0 and np.all(np.diff(tr.times) > 0)
    assert tr.duration_s == pytest.approx(tr.times[-1])
    assert np.max(np.abs(np.diff(tr.positions, axis=0))) <= 0.01 + 1e-12
    assert np.max(np.linalg.norm(np.diff(tr.positions, axis=0), axis=1)) <= 0.01 + 1e-12
    assert np.all(np.abs(tr.velocities) <= 1.01 * vel)
    assert np.all(np.abs(tr.accelerations) <= 1.01 * acc)
    np.testing.assert_allclose(tr.velocities[[0, -1]], 0.0, atol=1e-9)
    # velocities integrate to positions: (q[i+1]-q[i])/dt equals the mean velocity on each
    # constant-acceleration interval (exact for straight pieces)
    dq = np.diff(tr.positions, axis=0) / np.diff(tr.times)[:, None]
    vm = 0.5 * (tr.velocities[1:] + tr.velocities[:-1])
    assert np.max(np.abs(dq - vm)) < 0.02


def test_stop_follows_polyline_exactly_and_matches_toppra():
    import toppra as ta
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    tr = time_parameterize(W, VEL, ACC, TrajectoryOptions(speed=1.0))  # TOPPRA at the limits
    _check_common(tr)
    assert np.max(_dist_to_polyline(tr.positions, W)) < 1e-12
    assert tr.n_stops == W.shape[0] - 2 and tr.time_scale == 1.0
    for w in W:  # comes to rest at every vertex
        i = int(np.argmin(np.linalg.norm(tr.positions - w, axis=1)))
        assert np.linalg.norm(tr.positions[i] - w) < 1e-12
        np.testing.assert_allclose(tr.velocities[i], 0.0, atol=1e-9)
    # per-segment TOPPRA (a straight natural spline is exactly linear) gives the same duration
    total = 0.0
    for k in range(W.shape[0] - 1):
        path = ta.SplineInterpolator([0.0, 1.0], W[k:k + 2], bc_type="natural")
        inst = algo.TOPPRA([constraint.JointVelocityConstraint(np.stack([-VEL, VEL], 1)),
                            constraint.JointAccelerationConstraint(np.stack([-ACC, ACC], 1))],
                           path, gridpoints=np.linspace(0, 1, 1000), solver_wrapper="seidel")
        total += inst.compute_trajectory(0, 0).duration
    assert tr.duration_s == pytest.approx(total, rel=2e-3)
    assert tr.duration_s <= total + 1e-9  # the closed form has no grid error
    assert tr.path_length == pytest.approx(np.sum(np.linalg.norm(np.diff(W, axis=0), axis=1)))


def test_trapezoid_closed_form_single_segment():
    # 1-D: v = 2, a = 4, length 3: accelerate 0.5 s (0.5 rad), cruise 1 s (2 rad), brake 0.5 s
    tr = time_parameterize([[0.0], [3.0]], [2.0], [4.0], TrajectoryOptions(speed=1.0))
    assert tr.duration_s == pytest.approx(2.0, abs=1e-12)
    assert tr.max_vel_ratio == pytest.approx(1.0) and tr.max_acc_ratio == pytest.approx(1.0)
    # short segment: triangle, peak at the middle, T = 2 sqrt(L/a)
    tr = time_parameterize([[0.0], [0.25]], [2.0], [4.0], TrajectoryOptions(speed=1.0))
    assert tr.duration_s == pytest.approx(0.5, abs=1e-12)


def test_blend_is_faster_stays_in_region_and_within_limits():
    region = Polytope.from_box(W.min(0) - 0.05, W.max(0) + 0.05)
    tb = time_parameterize(W, VEL, ACC, TrajectoryOptions(method="blend", blend_max=0.2),
                           regions=[region])
    ts = time_parameterize(W, VEL, ACC)
    _check_common(tb)
    assert tb.duration_s < 0.95 * ts.duration_s
    assert region.contains(tb.positions, 1e-9).all()
    assert tb.n_stops == 0
    # C1: no velocity jumps larger than the acceleration limit allows between samples
    dv = np.abs(np.diff(tb.velocities, axis=0)) / np.diff(tb.times)[:, None]
    assert np.all(dv <= 1.05 * ACC)
    # the blend leaves the polyline by at most blend_max near the corners
    assert np.max(_dist_to_polyline(tb.positions, W)) <= 0.2


def test_blend_without_room_stops():
    # the corner lies on the region's boundary with the outgoing segment leaving it
    W2 = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    only_first = Polytope.from_box([-1.0, -1.0], [1.0, 0.0])
    tb = time_parameterize(W2, [1.0, 1.0], [2.0, 2.0], TrajectoryOptions(method="blend"),
                           regions=[only_first])
    ts = time_parameterize(W2, [1.0, 1.0], [2.0, 2.0])
    assert tb.n_stops == 1
    assert tb.duration_s == pytest.approx(ts.duration_s)
    assert np.max(_dist_to_polyline(tb.positions, W2)) < 1e-12


def test_degenerate_and_errors():
    tr = time_parameterize([[1.0, 2.0], [1.0, 2.0]], [1.0, 1.0], [1.0, 1.0])
    assert tr.duration_s == 0.0 and tr.positions.shape == (1, 2)
    with pytest.raises(InputError):
        time_parameterize(np.zeros((0, 2)), [1.0, 1.0], [1.0, 1.0])
    with pytest.raises(InputError, match="vel_limits"):
        time_parameterize([[0.0, 0.0], [1.0, 1.0]], [1.0, 0.0], [1.0, 1.0])
    with pytest.raises(InputError, match="acc_limits"):
        time_parameterize([[0.0, 0.0], [1.0, 1.0]], [1.0, 1.0], [1.0])
    with pytest.raises(ConfigError):
        TrajectoryOptions(method="spline")  # type: ignore[arg-type]
    with pytest.raises(ConfigError):
        TrajectoryOptions(max_step=0.0)


def test_smooth_l_corridor_inside_regions_and_within_limits():
    from tango_planner.planning.smooth import SmoothOptions, smooth_trajectory

    regions = [Polytope.from_box([0, 0], [2, 1]), Polytope.from_box([1, 0], [2, 3])]
    vel, acc = np.array([2.0, 2.0]), np.array([5.0, 5.0])
    res = smooth_trajectory(regions, [0, 1], [0.0, 0.5], [1.5, 3.0], vel, acc)
    assert res.success and res.trajectory is not None
    tr = res.trajectory
    _check_common(tr, vel, acc)
    np.testing.assert_allclose(tr.positions[0], [0.0, 0.5], atol=1e-6)
    np.testing.assert_allclose(tr.positions[-1], [1.5, 3.0], atol=1e-6)
    inside = regions[0].contains(tr.positions, 1e-6) | regions[1].contains(tr.positions, 1e-6)
    assert inside.all()
    assert len(res.control_points) == 2
    # every Bézier segment's control points lie in its region (convex-hull safety)
    for P, R in zip(res.control_points, regions, strict=True):
        assert R.contains(P, 1e-6).all()
    # C1 in time: no velocity jump beyond what the acceleration limit allows
    dv = np.abs(np.diff(tr.velocities, axis=0)) / np.diff(tr.times)[:, None]
    assert np.all(dv <= 1.05 * acc)
    # faster than stopping at the polyline corner
    stop = time_parameterize([[0.0, 0.5], [1.0, 1.0], [1.5, 3.0]], vel, acc)
    assert tr.duration_s < stop.duration_s
    with pytest.raises(ConfigError):
        SmoothOptions(order=1)
    with pytest.raises(InputError):
        smooth_trajectory(regions, [], [0.0, 0.5], [1.5, 3.0], vel, acc)
