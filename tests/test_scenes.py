"""Scene values and loaders: MotionBenchMaker files, the project YAML, meshes, every error path."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from tango_planner.errors import InputError
from tango_planner.scenes import Box, Cylinder, Mesh, Pose, Scene, Sphere, load_scene
from tango_planner.scenes.scene import quaternion_matrix

#: The MotionBenchMaker problems shipped with the repository (data/mbm, licences there).
MBM = Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"
SCENARIOS = ("bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage", "table_pick",
             "table_under_pick")

TETRA_V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def write_obj(path: Path) -> Path:
    lines = [f"v {x} {y} {z}" for x, y, z in TETRA_V]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in TETRA_F]
    path.write_text("\n".join(lines) + "\n")
    return path


def write_stl(path: Path) -> Path:
    out = ["solid tetra"]
    for f in TETRA_F:
        out += ["facet normal 0 0 0", "outer loop"]
        out += [f"vertex {x} {y} {z}" for x, y, z in TETRA_V[f]]
        out += ["endloop", "endfacet"]
    out.append("endsolid tetra")
    path.write_text("\n".join(out) + "\n")
    return path


# ------------------------------------------------------------------------------ MotionBenchMaker
@pytest.mark.parametrize("scenario", SCENARIOS)
def test_every_mbm_scene_parses(scenario):
    files = sorted((MBM / scenario).glob("scene*.yaml"))
    assert len(files) == 20
    for f in files:
        scene = load_scene(f)
        assert scene.name == f.stem and len(scene) >= 1
        assert set(scene.counts()) == {"box", "cylinder", "sphere", "mesh"}
        assert all(isinstance(o, (Box, Cylinder)) for o in scene.objects)
        for o in scene.objects:
            assert abs(np.linalg.norm(o.pose.quaternion) - 1.0) < 1e-12


def test_mbm_values_match_the_file():
    scene = load_scene(MBM / "box" / "scene0001.yaml")
    assert scene.names == ("Can1", "base", "side_back", "side_cap", "side_front", "side_left",
                           "side_right")
    can = scene["Can1"]
    assert isinstance(can, Cylinder)
    assert can.length == pytest.approx(0.14) and can.radius == pytest.approx(0.03)  # [h, r]
    np.testing.assert_allclose(can.pose.position, [0.5408380884576693, 0.3580155146897772,
                                                   -0.3762264457751537], rtol=1e-15)
    base = scene["base"]
    assert isinstance(base, Box)
    np.testing.assert_allclose(base.size, [0.7, 0.7, 0.04])
    # quaternion x, y, z, w: a rotation about z by 2·atan2(z, w)
    ang = 2 * math.atan2(0.07406844364750123, 0.9972531602635496)
    rz = np.array([[math.cos(ang), -math.sin(ang), 0], [math.sin(ang), math.cos(ang), 0],
                   [0, 0, 1]])
    np.testing.assert_allclose(base.pose.rotation, rz, atol=1e-12)


# ------------------------------------------------------------------------------ project YAML
def test_project_yaml_one_object_of_each_type(tmp_path):
    write_stl(tmp_path / "part.stl")
    write_obj(tmp_path / "tetra.obj")
    (tmp_path / "s.yaml").write_text("""
name: mixed
objects:
  - {name: table, type: box, size: [1.0, 0.8, 0.04], position: [0.5, 0.0, -0.02]}
  - {name: post, type: cylinder, radius: 0.03, length: 0.6, position: [0.45, 0.3, 0.3],
     quaternion: [0, 0, 0.7071067811865476, 0.7071067811865476]}
  - {name: ball, type: sphere, radius: 0.05, position: [0.4, -0.3, 0.5]}
  - {name: part, type: mesh, path: part.stl, scale: [0.1, 0.2, 0.3], position: [0.6, 0.0, 0.1]}
  - {name: tetra, type: mesh, path: tetra.obj}
""")
    scene = load_scene(tmp_path / "s.yaml")
    assert scene.name == "mixed"
    assert scene.counts() == {"box": 1, "cylinder": 1, "sphere": 1, "mesh": 2}
    part = scene["part"]
    assert isinstance(part, Mesh) and part.faces is not None
    assert part.faces.shape == (4, 3)
    # the loader may reorder vertices: compare the vertex sets
    got = sorted(map(tuple, np.round(part.scaled_vertices, 12)))
    want = sorted(map(tuple, np.round(TETRA_V * [0.1, 0.2, 0.3], 12)))
    assert got == want
    np.testing.assert_allclose(scene["tetra"].aabb(), [[0, 0, 0], [1, 1, 1]], atol=1e-12)
    np.testing.assert_allclose(part.aabb(), [[0.6, 0.0, 0.1], [0.7, 0.2, 0.4]], atol=1e-12)


def test_dict_round_trip_is_self_contained_and_fingerprinted(tmp_path):
    write_obj(tmp_path / "tetra.obj")
    scene = Scene((Box("b", pose=Pose([0.1, 0.2, 0.3], [0, 0, 0.38268343236508984,
                                                     0.9238795325112867]), size=[1, 2, 3]),
                   Cylinder("c", pose=Pose([0, 0, 1]), radius=0.1, length=0.5),
                   Sphere("s", pose=Pose([1, 0, 0]), radius=0.2),
                   Mesh("m", pose=Pose(), path=str(tmp_path / "tetra.obj"))), name="round")
    d = json.loads(json.dumps(scene.to_dict(), allow_nan=False))
    (tmp_path / "tetra.obj").unlink()  # the dictionary embeds the mesh: no file needed
    back = Scene.from_dict(d)
    assert back == scene and back.fingerprint() == scene.fingerprint() == d["fingerprint"]
    assert back.to_dict() == scene.to_dict()
    assert len(scene.fingerprint()) == 64
    moved = Scene((Box("b", pose=Pose([0.1, 0.2, 0.30001]), size=[1, 2, 3]),), name="round")
    assert moved.fingerprint() != Scene((Box("b", pose=Pose([0.1, 0.2, 0.3]), size=[1, 2, 3]),),
                                        name="round").fingerprint()
    d["objects"][0]["size"][0] = 1.5  # edited content with the old fingerprint
    with pytest.raises(InputError, match="fingerprint mismatch"):
        Scene.from_dict(d)


def test_aabbs_contain_the_objects_and_are_tight():
    rng = np.random.default_rng(3)
    for _ in range(20):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        pose = Pose(rng.normal(size=3), quat)
        for obj in (Box("b", pose=pose, size=rng.uniform(0.1, 1, 3)),
                    Cylinder("c", pose=pose, radius=float(rng.uniform(0.05, 0.5)),
                             length=float(rng.uniform(0.1, 1))),
                    Sphere("s", pose=pose, radius=0.3)):
            # dense surface samples of the object, in the base frame
            u = rng.uniform(-1, 1, size=(20000, 3))
            if isinstance(obj, Box):
                k = rng.integers(0, 3, len(u))
                u[np.arange(len(u)), k] = np.sign(u[np.arange(len(u)), k])
                pts = u * (0.5 * obj.size)
            elif isinstance(obj, Cylinder):
                th = rng.uniform(0, 2 * np.pi, len(u))
                pts = np.column_stack([obj.radius * np.cos(th), obj.radius * np.sin(th),
                                       0.5 * obj.length * u[:, 2]])
            else:
                pts = 0.3 * u / np.linalg.norm(u, axis=1, keepdims=True)
            world = pose.transform(pts)
            box = obj.aabb()
            assert np.all(world >= box[0] - 1e-12) and np.all(world <= box[1] + 1e-12)
            # tight: the samples come within 1 % of the box's extent on every face
            tol = 0.01 * (box[1] - box[0]).max()
            assert np.all(world.min(axis=0) <= box[0] + tol)
            assert np.all(world.max(axis=0) >= box[1] - tol)
    scene = Scene((Sphere("a", pose=Pose([1, 2, 3]), radius=0.5),))
    np.testing.assert_allclose(scene.aabbs(), [[[0.5, 1.5, 2.5], [1.5, 2.5, 3.5]]])
    assert Scene().aabbs().shape == (0, 2, 3)


def test_quaternion_rules():
    near = Pose([0, 0, 0], [0, 0, 0, 1.0005])  # within 1e-3 of unit norm: normalised
    assert np.linalg.norm(near.quaternion) == pytest.approx(1.0, abs=1e-15)
    again = Pose(near.position, near.quaternion)
    assert np.array_equal(again.quaternion, near.quaternion)  # idempotent, bit for bit
    with pytest.raises(InputError, match="norm"):
        Pose([0, 0, 0], [0, 0, 0, 1.01])
    with pytest.raises(InputError, match="norm"):
        Pose([0, 0, 0], [0, 0, 0, 0])
    q = np.array([0.1, -0.2, 0.3, 0.9])
    q /= np.linalg.norm(q)
    r = quaternion_matrix(q)
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0)
    # composition matches matrix products
    a, b = Pose([1, 2, 3], q), Pose([0.5, 0, 0], [0, 0, 1, 0])
    c = a.compose(b)
    np.testing.assert_allclose(c.rotation, a.rotation @ b.rotation, atol=1e-12)
    np.testing.assert_allclose(c.position, a.position + a.rotation @ b.position, atol=1e-12)


# ------------------------------------------------------------------------------ errors
def _yaml(tmp_path, text, name="bad.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize(("text", "match"), [
    ("objects:\n  - {name: cone1, type: cone, radius: 1}\n", "'cone1'.*unknown type 'cone'"),
    ("objects:\n  - {name: b1, type: box, size: [1, 0, 1]}\n", "box 'b1'.*size must be > 0"),
    ("objects:\n  - {name: b2, type: box, size: [1, -2, 1]}\n", "box 'b2'.*> 0"),
    ("objects:\n  - {name: b3, type: box, size: [1, .nan, 1]}\n", "box 'b3'.*finite"),
    ("objects:\n  - {name: b4, type: box, size: [1, 1]}\n", "box 'b4'.*3 finite numbers"),
    ("objects:\n  - {name: c1, type: cylinder, radius: .inf, length: 1}\n",
     "cylinder 'c1'.*radius must be finite"),
    ("objects:\n  - {name: c2, type: cylinder, radius: 1}\n", "cylinder 'c2'.*missing length"),
    ("objects:\n  - {name: s1, type: sphere, radius: 0}\n", "sphere 's1'.*radius"),
    ("objects:\n  - {name: s2, type: sphere, radius: 1, colour: red}\n",
     "sphere 's2'.*unknown key"),
    ("objects:\n  - {name: s3, type: sphere, radius: 1, quaternion: [0, 0, 0, 2]}\n",
     "sphere 's3'.*norm 2"),
    ("objects:\n  - {name: s4, type: sphere, radius: 1}\n  - {name: s4, type: sphere, "
     "radius: 2}\n", "two objects are named 's4'"),
    ("objects:\n  - {name: m1, type: mesh, path: nowhere.stl}\n",
     "mesh 'm1'.*mesh file not found"),
    ("objects:\n  - {name: m2, type: mesh, path: part.ply}\n", "mesh 'm2'.*STL or OBJ"),
    ("objects:\n  - {type: box, size: [1, 1, 1]}\n", "object 0.*name"),
    ("objects: [1, 2\n", "YAML syntax error at line"),
    ("just a string\n", "mapping at the top level"),
    ("robots: []\n", "neither a MoveIt planning scene"),
])
def test_project_yaml_errors_name_the_object(tmp_path, text, match):
    with pytest.raises(InputError, match=match):
        load_scene(_yaml(tmp_path, text))


def test_unreadable_mesh_file(tmp_path):
    (tmp_path / "broken.stl").write_bytes(b"\x00\x01 this is not an STL file")
    p = _yaml(tmp_path, "objects:\n  - {name: junk, type: mesh, path: broken.stl}\n")
    with pytest.raises(InputError, match=r"mesh 'junk'.*cannot read mesh file"):
        load_scene(p)


@pytest.mark.parametrize(("obj", "match"), [
    ("{id: a, primitives: [{type: cone, dimensions: [1, 1]}], primitive_poses: "
     "[{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}", "'a'.*unknown primitive type 'cone'"),
    ("{id: b, primitives: [{type: cylinder, dimensions: [1]}], primitive_poses: "
     "[{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}", "cylinder 'b'.*2 values"),
    ("{id: c, primitives: [{type: box, dimensions: [1, 1, 1]}], primitive_poses: "
     "[{position: [0, 0, 0], orientation: [0.5, 0, 0, 1]}]}", "'c'.*norm"),
    ("{id: d, primitives: [{type: box, dimensions: [1, 1, 1]}], primitive_poses: []}",
     "'d'.*1 primitives but 0 primitive_poses"),
    ("{id: e, primitives: [{type: sphere, dimensions: [-1]}], primitive_poses: "
     "[{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}", "sphere 'e'.*radius"),
    ("{id: f, header: {frame_id: camera}, primitives: [{type: sphere, dimensions: [1]}], "
     "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]}",
     "'f'.*frame_id 'camera'"),
])
def test_moveit_errors_name_the_object(tmp_path, obj, match):
    p = _yaml(tmp_path, f"world:\n  collision_objects:\n    - {obj}\n")
    with pytest.raises(InputError, match=match):
        load_scene(p)


def test_moveit_forms(tmp_path):
    """Mapping positions, an object pose composed with shape poses, an inline mesh, REMOVE."""
    p = _yaml(tmp_path, """
fixed_frame_transforms:
  - {child_frame_id: world, transform: {translation: [0, 0, 0], rotation: [0, 0, 0, 1]}}
world:
  collision_objects:
    - id: shelf
      header: {frame_id: panda_link0}
      pose: {position: {x: 1, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 1, w: 0}}
      primitives: [{type: box, dimensions: [0.1, 0.2, 0.3]}, {type: sphere, dimensions: [0.1]}]
      primitive_poses:
        - {position: [0.5, 0, 0], orientation: [0, 0, 0, 1]}
        - {position: {x: 0, y: 0, z: 1}, orientation: {x: 0, y: 0, z: 0, w: 1}}
    - id: tri
      meshes:
        - vertices: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, {x: 0, y: 1, z: 0}]
          triangles: [{vertex_indices: [0, 1, 2]}]
      mesh_poses: [{position: [0, 0, 2], orientation: [0, 0, 0, 1]}]
    - {id: gone, operation: remove}
""")
    scene = load_scene(p, base_frame="panda_link0")
    assert scene.names == ("shelf/0", "shelf/1", "tri")
    # object pose: x = 1, rotated by π about z; the box is 0.5 along the object's x → x = 0.5
    np.testing.assert_allclose(scene["shelf/0"].pose.position, [0.5, 0, 0], atol=1e-12)
    np.testing.assert_allclose(scene["shelf/1"].pose.position, [1, 0, 1], atol=1e-12)
    np.testing.assert_allclose(scene["tri"].aabb(), [[0, 0, 2], [1, 1, 2]], atol=1e-12)
    bad = _yaml(tmp_path, "fixed_frame_transforms:\n  - {transform: {translation: [1, 0, 0], "
                "rotation: [0, 0, 0, 1]}}\nworld: {collision_objects: []}\n", "tf.yaml")
    with pytest.raises(InputError, match="fixed_frame_transforms must be identities"):
        load_scene(bad)


def test_value_errors():
    with pytest.raises(InputError, match="name"):
        Box("", pose=Pose(), size=[1, 1, 1])
    with pytest.raises(InputError, match="must be Box"):
        Scene(("not an object",))  # type: ignore[arg-type]
    with pytest.raises(InputError, match="vertices"):
        Mesh("m", pose=Pose(), vertices=np.zeros((2, 3)), faces=np.array([[0, 1, 1]]))
    with pytest.raises(InputError, match="face indices"):
        Mesh("m", pose=Pose(), vertices=TETRA_V, faces=np.array([[0, 1, 4]]))
    with pytest.raises(InputError, match="both vertices and faces"):
        Mesh("m", pose=Pose(), vertices=TETRA_V)
    with pytest.raises(InputError, match="scale"):
        Mesh("m", pose=Pose(), vertices=TETRA_V, faces=TETRA_F, scale=[1, 0, 1])
    with pytest.raises(InputError, match="unknown key"):
        Scene.from_dict({"objects": [], "colour": 1})
    with pytest.raises(InputError, match="version"):
        Scene.from_dict({"objects": [], "version": 7})
    with pytest.raises(InputError, match="not found"):
        load_scene("/nonexistent/scene.yaml")
    # equal values are equal and hash alike (scenes are cache keys)
    a = Scene((Sphere("s", pose=Pose([1, 0, 0]), radius=0.2),), name="x")
    b = Scene((Sphere("s", pose=Pose([1.0, 0.0, 0.0]), radius=0.2),), name="x")
    assert a == b and hash(a) == hash(b) and a != Scene(a.objects, name="y")


def test_mesh_size_caps_keep_maps_readable():
    from tango_planner.scenes.scene import MAX_MESH_FACES, MAX_MESH_VERTICES

    k = MAX_MESH_VERTICES // 2 + 1
    verts = np.random.default_rng(0).uniform(size=(k, 3))
    faces = np.array([[0, 1, 2]])
    a = Mesh("a", vertices=verts, faces=faces)
    with pytest.raises(InputError, match=r"meshes have .* vertices"):
        Scene((a, Mesh("b", vertices=verts, faces=faces)))
    with pytest.raises(InputError, match=r"mesh 'c'.*triangles"):
        Mesh("c", vertices=verts, faces=np.zeros((MAX_MESH_FACES + 1, 3), dtype=int))
    # the largest accepted scene fits the map manifest (4 MiB) as JSON
    big = Scene((Mesh("m", vertices=np.random.default_rng(1).uniform(-1, 1, (MAX_MESH_VERTICES, 3)),
                      faces=np.random.default_rng(2).integers(0, MAX_MESH_VERTICES,
                                                              (MAX_MESH_FACES, 3))),))
    assert len(json.dumps(big.to_dict())) < 4 * 1024**2 * 0.9
