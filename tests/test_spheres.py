"""Sphere-first world collision: the covers contain the geometry, the grid bounds hold, and the
answers equal the exact coal checker's on random and near-contact configurations."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tango_planner.robots import get_robot
from tango_planner.robots.spheres import (
    DistanceGrid,
    RobotSpheres,
    SphereWorldFilter,
    cover_geometry,
    movable_spheres,
    signed_distance,
)
from tango_planner.scenes import (
    AttachedObject,
    Box,
    Cylinder,
    Mesh,
    Pose,
    Scene,
    Sphere,
    load_scene,
)

MBM = Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"
TETRA_V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
Q45Y = [0.0, 0.3826834323650898, 0.0, 0.9238795325112867]


@pytest.fixture(scope="module")
def panda7():
    return get_robot("panda7")


def _mixed() -> Scene:
    return Scene((
        Box("block", pose=Pose([0.5, 0.0, 0.3], Q45Y), size=[0.1, 0.4, 0.2]),
        Box("plate", pose=Pose([0.0, -0.45, 0.5]), size=[0.6, 0.02, 0.6]),  # thin
        Cylinder("post", pose=Pose([0.0, 0.5, 0.4], [0.7071067811865476, 0, 0,
                                                     0.7071067811865476]),
                 radius=0.05, length=0.5),
        Sphere("ball", pose=Pose([-0.4, -0.3, 0.6]), radius=0.12),
        Mesh("tetra", pose=Pose([0.3, -0.5, 0.2]), vertices=TETRA_V, faces=TETRA_F,
             scale=[0.3, 0.3, 0.3]),
    ), name="mixed")


def _surface_samples(geometry_object, rng, per_triangle=6):
    """Points on a geometry in its joint frame: random points of every triangle of a mesh, or
    random points of a box's solid (and its corners)."""
    import coal

    g = geometry_object.geometry
    rot = np.asarray(geometry_object.placement.rotation)
    trans = np.asarray(geometry_object.placement.translation)
    if isinstance(g, coal.BVHModelBase):
        v = np.asarray(g.vertices())
        t = np.array([[g.tri_indices(i)[j] for j in range(3)] for i in range(g.num_tris)])
        w = rng.dirichlet(np.ones(3), size=(len(t), per_triangle))  # (t, k, 3)
        pts = np.einsum("tkj,tjc->tkc", w, v[t]).reshape(-1, 3)
        pts = np.vstack([pts, v])
    else:
        h = np.asarray(g.halfSide)
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
        pts = np.vstack([corners, rng.uniform(-h, h, size=(200, 3))])
    return pts @ rot.T + trans


def test_covers_contain_every_link(panda7):
    """Each sphere cover holds the whole collision surface (triangles sampled inside, corners)."""
    import coal

    rng = np.random.default_rng(0)
    probe = coal.Sphere(1e-9)
    n_mesh = 0
    for go in panda7.collision.geom_model.geometryObjects:
        cover = cover_geometry(go)
        assert cover is not None
        pts = _surface_samples(go, rng)
        d = np.linalg.norm(pts[:, None, :] - cover.centres[None], axis=2) - cover.radii[None]
        assert np.all(d.min(axis=1) <= 1e-12), go.name
        # and it is a real cover, not one huge ball: every sphere is smaller than the link
        extent = np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))
        assert cover.radii.max() <= 0.75 * extent, go.name
        # the inner points are on the collision surface (coal's distance to it is ~0)
        assert len(cover.points) > 0
        place = coal.Transform3s(np.asarray(go.placement.rotation),
                                 np.asarray(go.placement.translation))
        for p in cover.points:
            res = coal.DistanceResult()
            d = coal.distance(probe, coal.Transform3s(np.eye(3), p), go.geometry, place,
                              coal.DistanceRequest(), res)
            assert abs(d) < 1e-7, go.name
        if len(cover.radii) > 1:
            n_mesh += 1
    assert n_mesh >= 5  # the link meshes get several spheres


def test_signed_distances_against_coal():
    import coal

    rng = np.random.default_rng(1)
    objs = _mixed().objects
    probe = coal.Sphere(1e-9)
    pts = rng.uniform([-0.8, -0.8, -0.2], [0.8, 0.8, 1.0], size=(400, 3))
    for obj in objs:
        sd, solid = signed_distance(obj, pts)
        tf = coal.Transform3s(obj.pose.rotation, np.asarray(obj.pose.position))
        g = obj.coal_geometry()
        for p, d in zip(pts[:80], sd[:80], strict=True):
            req, res = coal.DistanceRequest(), coal.DistanceResult()
            true = coal.distance(probe, coal.Transform3s(np.eye(3), p), g, tf, req, res)
            if solid and true > 1e-6:
                assert d == pytest.approx(true, rel=1e-6, abs=1e-6), obj.name
            elif solid:
                assert d <= 1e-9, obj.name  # inside or on: not positive
            else:  # a mesh: the bounding box gives a lower bound of the surface distance
                assert d <= true + 1e-8, obj.name  # (coal subtracts the probe radius)
        assert solid == (not isinstance(obj, Mesh))


def test_grid_bounds_hold_at_random_points():
    scene = _mixed()
    rng = np.random.default_rng(2)
    grid = DistanceGrid(scene, reach=1.5, d_max=0.2, cell=0.02)
    pts = rng.uniform([-1.0, -1.0, -0.4], [1.0, 1.0, 1.2], size=(20_000, 3))
    true = np.min([signed_distance(o, pts)[0] for o in scene.objects], axis=0)
    solid = np.min([signed_distance(o, pts)[0] for o in scene.objects
                    if not isinstance(o, Mesh)], axis=0)
    x = pts.T[None]  # (1, 3, n)
    lower = grid.lower_bound(x)[0].astype(np.float64)
    upper = grid.upper_bound(x)[0].astype(np.float64)
    assert np.all(lower <= true + 1e-9)
    assert np.all(upper >= solid - 1e-9)
    near = true < 0.15
    assert np.median(true[near] - lower[near]) < 0.03  # and tight: about a cell
    # points far outside the grid land on the border (value d_max, still a lower bound)
    far = np.array([[[5.0], [5.0], [5.0]]])
    assert grid.lower_bound(far)[0, 0] == pytest.approx(0.2)


def _near_contact(world, lo, hi, rng, n_pairs=80, iters=16):
    """Configurations within ~5e-5 rad of a contact (bisection between free and colliding)."""
    q = rng.uniform(lo, hi, size=(1500, lo.size))
    hit = world.in_collision_exact(q)
    a = q[~hit][rng.integers(0, int((~hit).sum()), n_pairs)]
    b = q[hit][rng.integers(0, int(hit.sum()), n_pairs)]
    for _ in range(iters):
        m = 0.5 * (a + b)
        c = world.in_collision_exact(m)
        a = np.where(c[:, None], a, m)
        b = np.where(c[:, None], m, b)
    return np.vstack([a, b])


@pytest.mark.parametrize("name", ["mixed", "bookshelf_small", "cage", "table_pick"])
def test_sphere_first_equals_the_exact_check(panda7, name):
    scene = _mixed() if name == "mixed" else load_scene(MBM / name / "scene0001.yaml")
    world = panda7.with_scene(scene).world
    assert world.sphere_filter is not None
    rng = np.random.default_rng(3)
    q_rand = rng.uniform(panda7.lower, panda7.upper, size=(3000, 7))
    q_near = _near_contact(world, panda7.lower, panda7.upper, rng)
    for q in (q_rand, q_near):
        exact = world.in_collision_exact(q)
        assert exact.any() and (~exact).any()
        maybe, sure = world.sphere_filter.classify(q)
        assert not np.any(exact & ~maybe), "the spheres hid a collision"
        assert not np.any(sure & ~exact), "the spheres invented a collision"
        np.testing.assert_array_equal(world.in_collision(q), exact)
    np.testing.assert_array_equal(world.in_collision_loop(q_near[:120]),
                                  world.in_collision_exact(q_near[:120]))
    # the spheres decide most random configurations alone
    maybe, sure = world.sphere_filter.classify(q_rand)
    assert np.mean(~maybe | sure) > 0.5


def test_sure_collisions_are_found_on_deep_contacts(panda7):
    """A link deep inside a large box: the surface points prove it without coal."""
    scene = Scene((Box("slab", pose=Pose([0.0, 0.0, 0.9]), size=[1.2, 1.2, 0.3]),))
    world = panda7.with_scene(scene).world
    q = np.random.default_rng(4).uniform(panda7.lower, panda7.upper, size=(2000, 7))
    exact = world.in_collision_exact(q)
    _, sure = world.sphere_filter.classify(q)
    assert sure.sum() > 0.3 * exact.sum() and not np.any(sure & ~exact)


def test_large_scene_sphere_test_and_blocks_agree(panda7):
    """More objects than one geometry block: one grid for the whole scene, blocks exact."""
    from tango_planner.robots.world import WORLD_BLOCK

    rng = np.random.default_rng(6)
    centres = rng.uniform([-0.8, -0.8, 0.0], [0.8, 0.8, 1.0], size=(WORLD_BLOCK + 40, 3))
    scene = Scene(tuple(Sphere(f"s{i}", pose=Pose(c), radius=0.03)
                        for i, c in enumerate(centres)))
    world = panda7.with_scene(scene).world
    assert world._parts and world.sphere_filter is not None
    q = rng.uniform(panda7.lower, panda7.upper, size=(400, 7))
    exact = world.in_collision_exact(q)
    assert exact.any() and (~exact).any()
    np.testing.assert_array_equal(world.in_collision(q), exact)
    assert not np.any(exact & ~world.maybe_colliding(q))


def test_self_collision_pair_path_equals_the_pool(panda7):
    """One thread: only the capsules' candidate pairs go to coal; same answer as the pool."""
    from tango_planner.robots.collision import PinocchioCollision

    coll = panda7.collision
    rng = np.random.default_rng(7)
    q = rng.uniform(panda7.lower, panda7.upper, size=(3000, 7))
    pool = PinocchioCollision(coll.model, coll.geom_model, kinematics=coll.kinematics,
                              n_threads=2)
    exact = coll.in_collision_exact(q)
    a, b = q[~exact][:60], q[exact][:60]
    for _ in range(16):  # near-contact self configurations
        m = 0.5 * (a + b)
        c = coll.in_collision_exact(m)
        a = np.where(c[:, None], a, m)
        b = np.where(c[:, None], m, b)
    q = np.vstack([q, a, b])
    exact = coll.in_collision_exact(q)
    assert coll.n_threads == 1
    np.testing.assert_array_equal(coll.in_collision(q), exact)
    np.testing.assert_array_equal(pool.in_collision(q), exact)
    np.testing.assert_array_equal(coll.in_collision_loop(q[-120:]), exact[-120:])


def test_spheres_are_cached_and_off_with_attached_objects(panda7):
    coll = panda7.collision
    assert movable_spheres(coll) is movable_spheres(coll)
    rs = movable_spheres(coll)
    assert isinstance(rs, RobotSpheres) and rs.n_spheres >= 16 and np.isfinite(rs.reach)
    att = AttachedObject(link="panda_hand", objects=(Box("cup", size=[0.05, 0.05, 0.1],
                                                         pose=Pose([0, 0, 0.1])),),
                         touch_links=("panda_hand", "panda_leftfinger", "panda_rightfinger"))
    scene = Scene((Box("block", pose=Pose([0.5, 0.0, 0.3]), size=[0.1, 0.4, 0.2]),),
                  attached=(att,))
    world = panda7.with_scene(scene).world
    assert world.sphere_filter is None  # the spheres do not cover attached shapes
    q = np.random.default_rng(8).uniform(panda7.lower, panda7.upper, size=(300, 7))
    np.testing.assert_array_equal(world.in_collision(q), world.in_collision_exact(q))


def test_filter_of_an_empty_scene_and_bad_input(panda7):
    from tango_planner.errors import ConfigError

    rs = movable_spheres(panda7.collision)
    f = SphereWorldFilter(rs, Scene(), margin=1e-3)
    maybe, sure = f.classify(np.zeros((4, 7)))
    assert not maybe.any() and not sure.any()
    with pytest.raises(ConfigError, match="d_max"):
        DistanceGrid(_mixed(), reach=1.0, d_max=0.0)
    with pytest.raises(ConfigError, match="max_spheres"):
        cover_geometry(panda7.collision.geom_model.geometryObjects[1], max_spheres=0)


def test_colliding_pairs_from_the_candidates_equal_the_full_check(panda7):
    """colliding_pairs through the filter's candidates names what the full pinocchio check
    names (on random colliding configurations of a mixed scene)."""
    from tango_planner.robots.collision import BatchedCollisionCheck

    world = panda7.with_scene(_mixed()).world
    q = np.random.default_rng(9).uniform(panda7.lower, panda7.upper, size=(400, 7))
    hit = world.in_collision(q)
    assert hit.sum() >= 20
    for qi in q[hit][:40]:
        got = world.colliding_pairs(qi)
        assert got and got == BatchedCollisionCheck.colliding_pairs(world, qi)
    assert world.colliding_pairs(q[~hit][0]) == []


def test_the_grid_is_built_once_enough_configurations_were_checked(panda7):
    """Before ``grid_after`` configurations the capsule filter answers alone (a short query
    does not pay for the grid); after, the spheres; the same answers throughout."""
    world = panda7.with_scene(_mixed()).world
    filt = world.filter
    filt.grid_after = 2500
    q = np.random.default_rng(10).uniform(panda7.lower, panda7.upper, size=(2000, 7))
    exact = world.in_collision_exact(q)
    np.testing.assert_array_equal(world.in_collision(q), exact)
    assert not world.sphere_filter.has_grid
    np.testing.assert_array_equal(world.in_collision(q), exact)  # 4000 seen: grid now
    assert world.sphere_filter.has_grid
    np.testing.assert_array_equal(world.in_collision(q), exact)


def _self_near_contact(coll, lo, hi, rng, n=3000, n_pairs=60, iters=16):
    """Random configurations and self-collision near-contact ones (bisection to ~5e-5 rad)."""
    q = rng.uniform(lo, hi, size=(n, lo.size))
    hit = coll.in_collision_exact(q)
    a = q[~hit][rng.integers(0, int((~hit).sum()), n_pairs)]
    b = q[hit][rng.integers(0, int(hit.sum()), n_pairs)]
    for _ in range(iters):
        m = 0.5 * (a + b)
        c = coll.in_collision_exact(m)
        a = np.where(c[:, None], a, m)
        b = np.where(c[:, None], m, b)
    return q, np.vstack([a, b])


def _sphere_self(coll, **kw):
    """A self-collision model with the sphere test from the first call (covers shared)."""
    from tango_planner.robots.collision import PinocchioCollision
    from tango_planner.robots.spheres import geometry_covers

    new = PinocchioCollision(coll.model, coll.geom_model, kinematics=coll.kinematics,
                             spheres_after=0, **kw)
    new._geometry_covers = geometry_covers(coll)
    return new


@pytest.mark.parametrize("name", ["panda4", "panda7", "ur5"])
def test_self_spheres_never_hide_a_contact(name):
    """Every pair coal finds in contact is near by the spheres, and the sphere-first self
    check equals the exact one, on random and near-contact configurations."""
    robot = get_robot(name)
    coll = robot.collision
    new = _sphere_self(coll)
    assert new.sphere_filter is not None and new.sphere_filter.available
    rng = np.random.default_rng(11)
    q_rand, q_near = _self_near_contact(coll, robot.lower, robot.upper, rng)
    exact_rand = coll.in_collision_exact(q_rand)
    for q in (q_rand, q_near):
        exact = coll.in_collision_exact(q)
        assert exact.any() and (~exact).any()
        near = new.sphere_filter.near_pairs(q)  # (pairs, n)
        sure = new.sphere_filter.pair_candidates(q)[0]
        assert not np.any(sure & ~exact), "the self test invented a collision"
        for j in np.flatnonzero(exact & ~sure)[:150]:
            touching = [coll.pairs.index(p) for p in coll.colliding_pairs(q[j])]
            assert touching and near[touching, j].all(), "the spheres hid a contact"
        np.testing.assert_array_equal(new.in_collision(q), exact)
        assert not np.any(exact & ~new.sphere_filter.maybe_colliding(q))
    # and they prove most (configuration, pair) entries apart (panda7 ~2 %, ur5 ~10 %: 29 % of
    # its uniform configurations collide), and the Pandas' collisions mostly without coal (~80 %;
    # the UR5's meshes are not closed surfaces in one piece: no proof)
    assert new.sphere_filter.near_pairs(q_rand).mean() < 0.2
    proven = new.sphere_filter.pair_candidates(q_rand)[0].sum()
    assert proven > 0.6 * exact_rand.sum() if name != "ur5" else proven == 0


def test_kernels_equal_the_numpy_path(panda7, monkeypatch):
    """The compiled kernels and the numpy path give the same world flags (a scene with solids
    and one with only a mesh) and sphere placements; the self kernel is tighter."""
    import tango_planner.robots.spheres as spheres_mod

    kern = spheres_mod.sphere_kernels()
    assert kern is not None
    coll = panda7.collision
    rng = np.random.default_rng(12)
    q_rand, q_near = _self_near_contact(coll, panda7.lower, panda7.upper, rng, n_pairs=40)
    q = np.vstack([q_rand, q_near])
    fast = _sphere_self(coll)
    assert fast.sphere_filter.available  # covers and kernel arguments made now
    monkeypatch.setattr(spheres_mod, "USE_KERNELS", False)
    slow = _sphere_self(coll)
    # the kernel adds separating planes after the spheres: near only where numpy is near
    near_slow, near_fast = slow.sphere_filter.near_pairs(q), fast.sphere_filter.near_pairs(q)
    assert not np.any(near_fast & ~near_slow)
    assert near_fast.sum() < 0.6 * near_slow.sum()
    assert slow.sphere_filter._kargs is None and fast.sphere_filter._kargs is not None
    mesh_only = Scene((Mesh("tetra", pose=Pose([0.3, -0.3, 0.3]), vertices=TETRA_V,
                            faces=TETRA_F, scale=[0.4, 0.4, 0.4]),))
    for scene in (_mixed(), mesh_only):
        monkeypatch.setattr(spheres_mod, "USE_KERNELS", True)
        wf = SphereWorldFilter(movable_spheres(coll), scene, margin=1e-3)
        maybe_k, sure_k = wf.classify(q)
        idx_k, near_k, _ = wf.classify_geometries(q)
        monkeypatch.setattr(spheres_mod, "USE_KERNELS", False)
        wn = SphereWorldFilter(movable_spheres(coll), scene, margin=1e-3)
        maybe_n, sure_n = wn.classify(q)
        idx_n, near_n, _ = wn.classify_geometries(q)
        assert wf._kargs is not None and wn._kargs is None
        assert maybe_n.any() and (~maybe_n).any()
        np.testing.assert_array_equal(maybe_k, maybe_n)
        np.testing.assert_array_equal(sure_k, sure_n)
        np.testing.assert_array_equal(idx_k, idx_n)
        np.testing.assert_array_equal(near_k, near_n)
    assert sure_n.sum() == 0  # a mesh is a surface: the spheres never prove a collision
    sp = movable_spheres(coll)
    placed = kern.place_spheres(q, np.cos(q), np.sin(q), *sp.chain_arrays, sp.frame,
                                np.ascontiguousarray(sp.local))
    np.testing.assert_allclose(placed, sp.place_spheres(q).transpose(2, 0, 1), atol=1e-12)


def test_self_sphere_switch_and_threshold(panda7):
    """``sphere_first=False`` turns the self sphere test off; by default it starts once
    ``spheres_after`` configurations have been checked; the answers never change."""
    from tango_planner.robots.collision import PinocchioCollision

    coll = panda7.collision
    assert coll.sphere_filter is not None  # on by default
    off = PinocchioCollision(coll.model, coll.geom_model, kinematics=coll.kinematics,
                             sphere_first=False)
    assert off.sphere_filter is None
    late = PinocchioCollision(coll.model, coll.geom_model, kinematics=coll.kinematics,
                              spheres_after=2500)
    pool = _sphere_self(coll, n_threads=2)  # the C++ pool path: capsules, every pair
    q = np.random.default_rng(13).uniform(panda7.lower, panda7.upper, size=(2000, 7))
    exact = coll.in_collision_exact(q)
    np.testing.assert_array_equal(off.in_collision(q), exact)
    np.testing.assert_array_equal(late.in_collision(q), exact)
    assert not late.sphere_filter._resolved  # covers not computed yet
    np.testing.assert_array_equal(late.in_collision(q), exact)  # 4000 seen: spheres now
    assert late.sphere_filter._resolved and late.sphere_filter.available
    np.testing.assert_array_equal(late.in_collision(q), exact)
    np.testing.assert_array_equal(pool.in_collision(q), exact)


@pytest.mark.parametrize("name", ["mixed", "cage", "bookshelf_thin"])
def test_world_pair_kernel_never_hides_a_contact(panda7, name):
    """The (geometry, object) pass of the world kernel keeps near every pair coal finds in
    contact (random and near-contact configurations), and proves undecided rows free."""
    scene = _mixed() if name == "mixed" else load_scene(MBM / name / "scene0001.yaml")
    world = panda7.with_scene(scene).world
    sf = world.sphere_filter
    n_w = len(scene.objects)
    rng = np.random.default_rng(14)
    q_rand = rng.uniform(panda7.lower, panda7.upper, size=(3000, 7))
    q_near = _near_contact(world, panda7.lower, panda7.upper, rng)
    for q in (q_rand, q_near):
        idx, _, pair_near, sure = sf.classify_entries(q)
        assert pair_near is not None and pair_near.shape == (idx.size, sf.spheres.n_geometries,
                                                              n_w)
        exact = world.in_collision_exact(q)
        assert not np.any(sure & ~exact)
        todo = np.flatnonzero(exact & ~sure)
        assert np.isin(todo, idx).all(), "a colliding configuration was declared free"
        row = {int(j): i for i, j in enumerate(idx)}
        for j in todo[:100]:
            hits = world.colliding_pairs(q[j])
            assert hits
            for pair in hits:
                g, w = divmod(world.pairs.index(pair), n_w)
                assert pair_near[row[int(j)], g, w], "the pair test hid a contact"
        np.testing.assert_array_equal(world.in_collision(q), exact)
    # without the collision model (no pair pass) more rows stay undecided
    plain = SphereWorldFilter(movable_spheres(panda7.collision), scene, margin=1e-3)
    assert plain.classify(q_rand)[0].sum() > sf.classify(q_rand)[0].sum()


def test_kernel_planes_of_closed_meshes_only():
    """The face planes of a closed, oriented, one-piece mesh bound points inside its solid;
    an open, inconsistently wound or two-piece mesh has none."""
    from tango_planner.robots.spheres import _kernel_planes

    planes = _kernel_planes(TETRA_V, TETRA_F)
    assert planes is not None and planes.shape == (4, 4)
    rng = np.random.default_rng(15)
    w = rng.dirichlet(np.ones(4), size=500)
    inside = w @ TETRA_V  # convex combinations: in the solid
    outside = inside + np.array([1.0, 1.0, 1.0])  # beyond the face x + y + z = 1
    margin = planes[:, :3] @ inside.T - planes[:, 3:]
    assert np.all(margin <= 1e-12)
    assert np.all((planes[:, :3] @ outside.T - planes[:, 3:]).max(axis=0) > 0.0)
    assert np.allclose(np.linalg.norm(planes[:, :3], axis=1), 1.0)
    assert _kernel_planes(TETRA_V, TETRA_F[:3]) is None  # open
    flipped = TETRA_F.copy()
    flipped[0] = flipped[0, ::-1]
    assert _kernel_planes(TETRA_V, flipped) is None  # inconsistent winding
    two = np.vstack([TETRA_V, TETRA_V + 5.0])
    assert _kernel_planes(two, np.vstack([TETRA_F, TETRA_F + 4])) is None  # two pieces
    inward = _kernel_planes(TETRA_V, TETRA_F[:, ::-1])  # wound inwards: normals still out
    assert inward is not None and np.allclose(np.sort(inward[:, 3]), np.sort(planes[:, 3]))
