"""The shape table: every registered scene shape dispatches to the right coal geometry, draws,
reads back from its dictionary, and is enclosed by its pre-filter capsule."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.scenes.scene import (
    OBJECT_TYPES,
    Box,
    Cylinder,
    Mesh,
    Pose,
    Scene,
    Sphere,
    object_from_dict,
)

TETRA_V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
POSE = Pose([0.2, -0.1, 0.3], [0.0, 0.3826834323650898, 0.0, 0.9238795325112867])


def _examples():
    return {
        "box": Box("b", pose=POSE, size=[0.3, 0.2, 0.1]),
        "cylinder": Cylinder("c", pose=POSE, radius=0.05, length=0.4),
        "sphere": Sphere("s", pose=POSE, radius=0.12),
        "mesh": Mesh("m", pose=POSE, vertices=TETRA_V, faces=TETRA_F, scale=[0.3, 0.2, 0.4]),
    }


def _direct(obj):
    """The coal object built by hand from the shape's fields (the ground truth)."""
    import coal

    if obj.type_name == "box":
        return coal.Box(*obj.size)
    if obj.type_name == "cylinder":
        return coal.Cylinder(obj.radius, obj.length)
    if obj.type_name == "sphere":
        return coal.Sphere(obj.radius)
    bvh = coal.BVHModelOBBRSS()
    v = TETRA_V * obj.scale
    bvh.beginModel(len(TETRA_F), len(v))
    bvh.addVertices(v)
    bvh.addTriangles(TETRA_F)
    bvh.endModel()
    return bvh


def test_examples_cover_every_registered_shape():
    assert set(_examples()) == set(OBJECT_TYPES)
    for kind, cls in OBJECT_TYPES.items():
        assert cls.type_name == kind


@pytest.mark.parametrize("kind", sorted(OBJECT_TYPES))
def test_coal_geometry_equals_the_directly_built_one(kind):
    import coal

    obj = _examples()[kind]
    got, want = obj.coal_geometry(), _direct(obj)
    assert type(got) is type(want)
    rng = np.random.default_rng(3)
    probe = coal.Sphere(0.02)
    for _ in range(25):
        x = rng.uniform(-0.6, 0.6, 3)
        tf = coal.Transform3s(np.eye(3), x)
        d = []
        for g in (got, want):
            res = coal.DistanceResult()
            d.append(coal.distance(g, coal.Transform3s(), probe, tf, coal.DistanceRequest(), res))
        assert d[0] == d[1]


@pytest.mark.parametrize("kind", sorted(OBJECT_TYPES))
def test_dictionary_round_trip_and_drawing(kind):
    from tango_planner.viz.meshcat_view import VIEW_PRIMITIVES, scene_obstacles

    obj = _examples()[kind]
    back = object_from_dict(obj.to_dict(), 0)
    assert type(back) is type(obj) and back == obj
    prim = obj.primitive()
    drawn = scene_obstacles(Scene((obj,)))
    if prim is None:  # drawn as triangles
        verts, faces = obj.triangles()
        assert verts.shape[1] == 3 and faces.shape[1] == 3 and faces.max() < len(verts)
        assert drawn == []
    else:
        assert prim[0] in VIEW_PRIMITIVES and len(prim[1]) == VIEW_PRIMITIVES[prim[0]]
        assert [(o.shape, o.size) for o in drawn] == [prim]
        np.testing.assert_allclose(np.reshape(drawn[0].pose, (4, 4))[:3, 3], POSE.position)


@pytest.mark.parametrize("kind", sorted(OBJECT_TYPES))
def test_bounding_capsule_encloses_the_coal_geometry(kind):
    """Points sampled on the object (coal's own nearest points) lie in its capsule."""
    import coal
    import pinocchio as pin

    from tango_planner.robots.collision import bounding_capsule

    obj = _examples()[kind]
    g = obj.coal_geometry()
    go = pin.GeometryObject("x", 0, 0, pin.SE3.Identity(), g)
    cap = bounding_capsule(go)
    assert cap is not None
    rng = np.random.default_rng(5)
    probe = coal.Sphere(1e-3)
    for _ in range(60):
        x = rng.normal(size=3)
        x *= 2.0 / np.linalg.norm(x)
        res = coal.DistanceResult()
        coal.distance(g, coal.Transform3s(), probe, coal.Transform3s(np.eye(3), x),
                      coal.DistanceRequest(True), res)
        p = np.asarray(res.getNearestPoint1())  # a point of the object's surface
        d = cap.b - cap.a
        t = np.clip((p - cap.a) @ d / (d @ d), 0.0, 1.0) if d @ d > 0 else 0.0
        assert np.linalg.norm(p - (cap.a + t * d)) <= cap.radius + 1e-9


def test_scene_counts_embedded_mesh_size():
    ex = _examples()
    assert ex["mesh"].embedded_size == (4, 4)
    assert all(ex[k].embedded_size == (0, 0) for k in ("box", "cylinder", "sphere"))


@pytest.mark.parametrize("kind", [k for k in sorted(OBJECT_TYPES)
                                  if _examples()[k].primitive() is not None])
def test_primitive_names_a_drake_shape_of_those_dimensions(kind):
    """The viewer and the Drake benchmark build ``pydrake.geometry.<Kind>(*dimensions)``."""
    geometry = pytest.importorskip("pydrake.geometry")

    obj = _examples()[kind]
    prim = obj.primitive()
    assert prim is not None
    shape = getattr(geometry, prim[0].capitalize())(*prim[1])
    if kind == "box":
        assert (shape.width(), shape.depth(), shape.height()) == tuple(obj.size)
    elif kind == "cylinder":
        assert (shape.radius(), shape.length()) == (obj.radius, obj.length)
    elif kind == "sphere":
        assert shape.radius() == obj.radius
    else:  # a new primitive: add its check here
        pytest.fail(f"no check for primitive {prim[0]!r}")
