"""Scene values: rigid obstacles (box, cylinder, sphere, triangle mesh) in the robot's base frame.

Every object has a :class:`Pose` in the robot's base frame (for the built-in Pandas
``panda_link0``; for a URDF robot the frame of its root link): a position in m and a unit
quaternion ``(x, y, z, w)`` (the order of ROS/MoveIt messages and of the MotionBenchMaker files;
Drake and Eigen write ``w`` first). Geometry is given in the object's own frame, centred on its
origin, as in MoveIt's ``shape_msgs/SolidPrimitive``: a box by its full side lengths, a cylinder
by radius and full length along its local ``z`` axis, a sphere by its radius, a mesh by its
vertices (m, after ``scale``) and triangles.

Values are immutable (frozen dataclasses, read-only arrays) and checked on construction: every
error is an :class:`~tango_planner.errors.InputError` naming the object. A :class:`Scene` has a
canonical JSON-safe dictionary (:meth:`Scene.to_dict`, with mesh vertices and faces embedded, so
a map that stores it needs no file) and a SHA-256 fingerprint of that dictionary.

Semantics of meshes: a mesh is a *surface* (as in MoveIt/FCL and coal): a robot link strictly
inside a closed mesh, without touching its triangles, is not in collision with it. Boxes,
cylinders and spheres are solid.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import InputError

__all__ = [
    "DEFAULT_TOUCH_LINKS",
    "MAX_EXTENT",
    "MAX_PATH_CHARS",
    "MAX_SCENE_OBJECTS",
    "MESH_SUFFIXES",
    "QUATERNION_TOLERANCE",
    "SCENE_FORMAT",
    "AttachedObject",
    "Box",
    "Cylinder",
    "Mesh",
    "Pose",
    "Scene",
    "SceneObject",
    "Sphere",
]

FloatArray = NDArray[np.float64]
#: A quaternion whose norm differs from 1 by at most this is normalised; farther is an error.
QUATERNION_TOLERANCE = 1e-3
#: Norm deviations below this are left alone (so normalising is idempotent bit for bit).
_NORM_EXACT = 1e-12
#: Mesh file suffixes read by :class:`Mesh` (through coal's assimp loader).
MESH_SUFFIXES = (".stl", ".obj")
#: ``format`` tag of :meth:`Scene.to_dict` (and of the project scene YAML).
SCENE_FORMAT = "tango-scene"
#: Version of the scene dictionary.
SCENE_VERSION = 1
#: Most mesh vertices / triangles in one scene (all meshes together): a map embeds them in its
#: JSON manifest, which is capped at 4 MiB.
MAX_MESH_VERTICES = 20_000
MAX_MESH_FACES = 40_000
#: Most objects in one scene.
MAX_SCENE_OBJECTS = 10_000
#: Largest coordinate, size, radius or length accepted, in m (a robot's workspace is a few m;
#: beyond this the geometry's arithmetic loses its precision: a 1e300 box would give NaNs).
MAX_EXTENT = 1_000.0
#: Longest mesh path and scene name, in characters.
MAX_PATH_CHARS = 4096


def _coal() -> Any:
    """The coal module (imported when a collision geometry is first made)."""
    import coal

    return coal


def _readonly(a: ArrayLike, dtype: Any = np.float64) -> NDArray[Any]:
    arr = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


def _vector(value: Any, n: int, what: str, owner: str, bound: float = MAX_EXTENT
            ) -> FloatArray:
    """``value`` as ``n`` finite real numbers of magnitude at most ``bound``, else InputError
    naming ``owner``."""
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise InputError(f"{owner}: {what} must be {n} finite numbers, got {value!r:.80}")
    try:
        items = list(np.asarray(value, dtype=object).reshape(-1))
    except (TypeError, ValueError):
        raise InputError(f"{owner}: {what} must be {n} finite numbers, got {value!r:.80}"
                         ) from None
    if len(items) != n or any(
        isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer, np.floating))
        for x in items
    ):
        raise InputError(f"{owner}: {what} must be {n} finite numbers, got {value!r:.80}")
    arr = np.array([float(x) for x in items], dtype=np.float64)
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{owner}: {what} must be finite, got {arr.tolist()}")
    if np.any(np.abs(arr) > bound):
        raise InputError(f"{owner}: {what} must be at most {bound:g} in magnitude, got "
                         f"{arr.tolist()}")
    return arr


def _positive(value: Any, what: str, owner: str) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (int, float, np.integer, np.floating)
    ):
        raise InputError(f"{owner}: {what} must be a number > 0, got {value!r:.80}")
    v = float(value)
    if not (math.isfinite(v) and v > 0.0):
        raise InputError(f"{owner}: {what} must be finite and > 0, got {v}")
    if v > MAX_EXTENT:
        raise InputError(f"{owner}: {what} must be at most {MAX_EXTENT:g} m, got {v:g}")
    return v


def quaternion_matrix(quat: FloatArray) -> FloatArray:
    """Rotation matrix ``(3, 3)`` of a unit quaternion ``(x, y, z, w)``."""
    x, y, z, w = (float(v) for v in quat)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


@dataclass(frozen=True, eq=False)
class Pose:
    """A rigid placement in the robot's base frame.

    Attributes
    ----------
    position : ndarray of shape (3,)
        Origin of the object's frame, in m (read-only).
    quaternion : ndarray of shape (4,)
        Orientation as a unit quaternion ``(x, y, z, w)`` (read-only). A quaternion within
        :data:`QUATERNION_TOLERANCE` of unit norm is normalised on construction.
    owner : str
        Name used in error messages (not part of the value: ignored by equality).

    Raises
    ------
    InputError
        (Constructor) not 3 / 4 finite numbers, or a quaternion norm farther than
        :data:`QUATERNION_TOLERANCE` from 1.
    """

    position: FloatArray = field(default_factory=lambda: np.zeros(3))
    quaternion: FloatArray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0, 1.0]))
    owner: str = field(default="pose", compare=False, repr=False)

    def __post_init__(self) -> None:
        pos = _vector(self.position, 3, "position", self.owner)
        quat = _vector(self.quaternion, 4, "quaternion (x, y, z, w)", self.owner)
        norm = float(np.linalg.norm(quat))
        if abs(norm - 1.0) > QUATERNION_TOLERANCE:
            raise InputError(
                f"{self.owner}: quaternion (x, y, z, w) = {quat.tolist()} has norm {norm:.6g}, "
                f"not within {QUATERNION_TOLERANCE:g} of 1 (a rotation needs a unit quaternion)"
            )
        if abs(norm - 1.0) > _NORM_EXACT:
            quat = quat / norm
        object.__setattr__(self, "position", _readonly(pos))
        object.__setattr__(self, "quaternion", _readonly(quat))

    @property
    def rotation(self) -> FloatArray:
        """Rotation matrix, shape ``(3, 3)`` (object frame → base frame)."""
        return quaternion_matrix(self.quaternion)

    def transform(self, points: FloatArray) -> FloatArray:
        """Points ``(k, 3)`` in the object's frame → base frame, shape ``(k, 3)``."""
        return np.asarray(points, dtype=np.float64) @ self.rotation.T + self.position

    def compose(self, inner: Pose) -> Pose:
        """The pose ``self ∘ inner`` (``inner`` given in this pose's frame)."""
        x1, y1, z1, w1 = self.quaternion
        x2, y2, z2, w2 = inner.quaternion
        quat = np.array([
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        ])
        return Pose(self.position + self.rotation @ inner.position, quat, owner=inner.owner)

    def to_dict(self) -> dict[str, list[float]]:
        """``{"position": [x, y, z], "quaternion": [x, y, z, w]}``."""
        return {"position": [float(v) for v in self.position],
                "quaternion": [float(v) for v in self.quaternion]}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Pose) and self.to_dict() == other.to_dict()

    def __hash__(self) -> int:
        return hash(json.dumps(self.to_dict()))


class SceneObject:
    """Base of the obstacle types: a unique ``name`` and a ``pose`` in the base frame.

    Equality and hashing are by :meth:`to_dict` (the canonical value).

    Every shape is dispatched once, through its own class (as Drake's ``ShapeReifier``, but
    with the shape knowing its back ends): the dictionary fields it reads
    (:attr:`dict_keys`, :attr:`required_keys`, :meth:`from_fields`), its coal collision
    geometry (:meth:`coal_geometry`, used by :mod:`tango_planner.robots.world`), how it is drawn
    (:meth:`primitive` or :meth:`triangles`, used by :mod:`tango_planner.viz.meshcat_view`) and
    its bounding box (:meth:`local_box`). A new shape is one subclass here plus its entry in
    :data:`OBJECT_TYPES`.
    """

    type_name: ClassVar[str] = ""
    #: Geometry keys of the shape's dictionary, and those it cannot do without.
    dict_keys: ClassVar[frozenset[str]] = frozenset()
    required_keys: ClassVar[tuple[str, ...]] = ()
    name: str
    pose: Pose

    @classmethod
    def from_fields(cls, name: str, pose: Pose, d: Mapping[str, Any],
                    base_dir: str | Path | None) -> SceneObject:
        """The object from its dictionary's geometry fields (keys already checked).

        By default each of :attr:`required_keys` is the constructor argument of that name.
        """
        make: Callable[..., SceneObject] = cls  # a dataclass subclass: (name, pose, fields)
        return make(name=name, pose=pose, **{k: d[k] for k in cls.required_keys})

    def coal_geometry(self) -> Any:
        """The coal collision geometry of the object, in its own frame."""
        raise NotImplementedError

    def primitive(self) -> tuple[str, tuple[float, ...]] | None:
        """The shape as a primitive ``(kind, dimensions)`` for a viewer, in Drake's constructor
        order (``("box", (x, y, z))``, ``("sphere", (r,))``, ``("cylinder", (r, length))``);
        ``None`` for a triangle mesh (see :meth:`triangles`)."""
        return None

    def triangles(self) -> tuple[FloatArray, NDArray[np.int64]]:
        """Vertices ``(k, 3)`` in m in the object's frame and triangles ``(f, 3)``, for a shape
        without a :meth:`primitive`."""
        raise NotImplementedError

    @property
    def embedded_size(self) -> tuple[int, int]:
        """``(vertices, triangles)`` the object embeds in a map (0, 0 for a primitive)."""
        return 0, 0

    def _check_base(self) -> None:
        if not isinstance(self.name, str) or not self.name or len(self.name) > 256:
            raise InputError(f"scene object name must be a non-empty string (at most 256 "
                             f"characters), got {self.name!r:.80}")
        if not isinstance(self.pose, Pose):
            raise InputError(f"{self.label}: pose must be a Pose, got {type(self.pose).__name__}")

    @property
    def label(self) -> str:
        """``"<type> <name>"`` for messages."""
        return f"{self.type_name} {self.name!r}"

    def local_box(self) -> tuple[FloatArray, FloatArray]:
        """Bounding box in the object's own frame: ``(centre (3,), half_extents (3,))`` in m."""
        raise NotImplementedError

    def aabb(self) -> FloatArray:
        """Axis-aligned bounding box in the base frame, shape ``(2, 3)`` (lower; upper), in m."""
        centre, half = self.local_box()
        rot = self.pose.rotation
        c = self.pose.position + rot @ centre
        h = np.abs(rot) @ half
        return np.array([c - h, c + h])

    def _geometry_dict(self) -> dict[str, Any]:
        raise NotImplementedError

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe canonical form: ``name``, ``type``, the geometry fields and the pose."""
        return {"name": self.name, "type": self.type_name, **self._geometry_dict(),
                **self.pose.to_dict()}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, SceneObject) and self.to_dict() == other.to_dict()

    def __hash__(self) -> int:
        return hash(json.dumps(self.to_dict(), sort_keys=True))


@dataclass(frozen=True, eq=False)
class Box(SceneObject):
    """A solid box centred on its frame's origin.

    Attributes
    ----------
    name : str
        Unique name within the scene (1–256 characters).
    size : ndarray of shape (3,)
        Full side lengths along the local x, y, z axes, in m (each > 0; read-only).
    pose : Pose
        Placement of the box's centre in the base frame (default: identity).

    Raises
    ------
    InputError
        (Constructor) a side not finite or ≤ 0, or a bad name/pose.
    """

    type_name: ClassVar[str] = "box"
    dict_keys: ClassVar[frozenset[str]] = frozenset({"size"})
    required_keys: ClassVar[tuple[str, ...]] = ("size",)
    name: str
    size: FloatArray
    pose: Pose = field(default_factory=Pose)

    def coal_geometry(self) -> Any:
        return _coal().Box(*(float(v) for v in self.size))

    def primitive(self) -> tuple[str, tuple[float, ...]]:
        return "box", tuple(float(v) for v in self.size)

    def __post_init__(self) -> None:
        self._check_base()
        size = _vector(self.size, 3, "size", self.label)
        if np.any(size <= 0):
            raise InputError(f"{self.label}: size must be > 0 on every axis, got {size.tolist()}")
        object.__setattr__(self, "size", _readonly(size))

    def local_box(self) -> tuple[FloatArray, FloatArray]:
        return np.zeros(3), 0.5 * self.size

    def _geometry_dict(self) -> dict[str, Any]:
        return {"size": [float(v) for v in self.size]}


@dataclass(frozen=True, eq=False)
class Cylinder(SceneObject):
    """A solid cylinder centred on its frame's origin, axis along the local ``z``.

    Attributes
    ----------
    name : str
        Unique name within the scene.
    radius : float
        Radius in m (> 0).
    length : float
        Full length along the local z axis, in m (> 0). (MoveIt's ``dimensions`` are
        ``[height, radius]``.)
    pose : Pose
        Placement of the cylinder's centre in the base frame (default: identity).

    Raises
    ------
    InputError
        (Constructor) a dimension not finite or ≤ 0, or a bad name/pose.
    """

    type_name: ClassVar[str] = "cylinder"
    dict_keys: ClassVar[frozenset[str]] = frozenset({"radius", "length"})
    required_keys: ClassVar[tuple[str, ...]] = ("radius", "length")
    name: str
    radius: float
    length: float
    pose: Pose = field(default_factory=Pose)

    def coal_geometry(self) -> Any:
        return _coal().Cylinder(self.radius, self.length)

    def primitive(self) -> tuple[str, tuple[float, ...]]:
        return "cylinder", (self.radius, self.length)

    def __post_init__(self) -> None:
        self._check_base()
        object.__setattr__(self, "radius", _positive(self.radius, "radius", self.label))
        object.__setattr__(self, "length", _positive(self.length, "length", self.label))

    def local_box(self) -> tuple[FloatArray, FloatArray]:
        return np.zeros(3), np.array([self.radius, self.radius, 0.5 * self.length])

    def aabb(self) -> FloatArray:
        # exact: extent along base axis i is |a_i| L/2 + r sqrt(1 - a_i²), a = the cylinder axis
        axis = self.pose.rotation[:, 2]
        h = np.abs(axis) * 0.5 * self.length + self.radius * np.sqrt(
            np.clip(1.0 - axis * axis, 0.0, 1.0))
        c = self.pose.position
        return np.array([c - h, c + h])

    def _geometry_dict(self) -> dict[str, Any]:
        return {"radius": self.radius, "length": self.length}


@dataclass(frozen=True, eq=False)
class Sphere(SceneObject):
    """A solid sphere centred on its frame's origin.

    Attributes
    ----------
    name : str
        Unique name within the scene.
    radius : float
        Radius in m (> 0).
    pose : Pose
        Placement of the centre in the base frame (default: identity).

    Raises
    ------
    InputError
        (Constructor) radius not finite or ≤ 0, or a bad name/pose.
    """

    type_name: ClassVar[str] = "sphere"
    dict_keys: ClassVar[frozenset[str]] = frozenset({"radius"})
    required_keys: ClassVar[tuple[str, ...]] = ("radius",)
    name: str
    radius: float
    pose: Pose = field(default_factory=Pose)

    def coal_geometry(self) -> Any:
        return _coal().Sphere(self.radius)

    def primitive(self) -> tuple[str, tuple[float, ...]]:
        return "sphere", (self.radius,)

    def __post_init__(self) -> None:
        self._check_base()
        object.__setattr__(self, "radius", _positive(self.radius, "radius", self.label))

    def local_box(self) -> tuple[FloatArray, FloatArray]:
        return np.zeros(3), np.full(3, self.radius)

    def aabb(self) -> FloatArray:
        c = self.pose.position
        return np.array([c - self.radius, c + self.radius])

    def _geometry_dict(self) -> dict[str, Any]:
        return {"radius": self.radius}


#: Largest mesh file read, in bytes (an ASCII STL of ``MAX_MESH_FACES`` triangles is ~10 MB).
MAX_MESH_FILE_BYTES = 32 * 1024**2


def _check_mesh_file_size(p: Path, owner: str) -> None:
    """Refuse a mesh file by its size, and a binary STL by the triangle count of its 84-byte
    header, before reading its body."""
    try:
        size = p.stat().st_size
        with p.open("rb") as fh:
            head = fh.read(84)
    except OSError as exc:
        raise InputError(f"{owner}: cannot read mesh file {str(p)!r}: {exc.strerror}") from None
    if size > MAX_MESH_FILE_BYTES:
        raise InputError(f"{owner}: mesh file {str(p)!r} has {size} bytes; at most "
                         f"{MAX_MESH_FILE_BYTES} are read (simplify the mesh)")
    if p.suffix.lower() == ".stl" and len(head) == 84:
        n_tris = int.from_bytes(head[80:84], "little")
        binary = not head.lstrip().startswith(b"solid") or size == 84 + 50 * n_tris
        if binary and n_tris > MAX_MESH_FACES:
            raise InputError(f"{owner}: mesh file {str(p)!r} declares {n_tris} triangles; at "
                             f"most {MAX_MESH_FACES} are accepted (simplify the mesh)")


def read_mesh_file(path: str | Path, owner: str) -> tuple[FloatArray, NDArray[np.int64]]:
    """Vertices ``(k, 3)`` (file units) and triangles ``(f, 3)`` of an STL or OBJ file.

    Read with coal's assimp loader (the one pinocchio uses for URDF meshes), unscaled.

    Raises
    ------
    InputError
        Not ``.stl``/``.obj``, missing or unreadable file, no triangles, too many vertices.
    """
    p = Path(path)
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise InputError(f"{owner}: mesh file {str(p)!r} must be STL or OBJ "
                         f"({', '.join(MESH_SUFFIXES)}), got suffix {p.suffix!r}")
    if not p.is_file():
        raise InputError(f"{owner}: mesh file not found: {str(p)!r}")
    _check_mesh_file_size(p, owner)
    import coal

    try:
        with p.open("rb"):
            pass
        model = coal.MeshLoader().load(str(p), np.ones(3))
    except (OSError, ValueError, RuntimeError) as exc:
        first = str(exc).strip().splitlines()
        why = next((ln for ln in first if "Unable" in ln or "Could not" in ln), first[-1]
                   if first else type(exc).__name__)
        raise InputError(f"{owner}: cannot read mesh file {str(p)!r}: {why.strip()}") from None
    n_tris = int(model.num_tris)
    verts = np.asarray(model.vertices(), dtype=np.float64).reshape(-1, 3)
    faces = np.array([[model.tri_indices(i)[j] for j in range(3)] for i in range(n_tris)],
                     dtype=np.int64).reshape(-1, 3)
    if n_tris == 0 or verts.shape[0] < 3:
        raise InputError(f"{owner}: mesh file {str(p)!r} has no triangles")
    return verts, faces


@dataclass(frozen=True, eq=False)
class Mesh(SceneObject):
    """A triangle mesh (a surface; see the module notes), loaded from an STL or OBJ file.

    Attributes
    ----------
    name : str
        Unique name within the scene.
    path : str
        The file it was read from (provenance; empty when built from vertices directly).
    scale : ndarray of shape (3,)
        Scale applied to the file's coordinates per local axis (each > 0; read-only). MoveIt and
        URDF meshes are in m with scale 1.
    pose : Pose
        Placement of the mesh's frame in the base frame (default: identity).
    vertices : ndarray of shape (k, 3) or None
        Unscaled vertices in the file's units (read-only). ``None`` (default) reads ``path``.
    faces : ndarray of shape (f, 3) or None
        Triangles as vertex indices (read-only); given together with ``vertices``.

    Raises
    ------
    InputError
        (Constructor) missing, unreadable or non-STL/OBJ file; vertices not finite, faces out of
        range, fewer than one triangle, more than ``MAX_MESH_VERTICES`` vertices; a scale not
        finite or ≤ 0; a bad name/pose.
    """

    type_name: ClassVar[str] = "mesh"
    dict_keys: ClassVar[frozenset[str]] = frozenset({"path", "scale", "vertices", "faces"})
    name: str
    path: str = ""
    scale: FloatArray = field(default_factory=lambda: np.ones(3))
    pose: Pose = field(default_factory=Pose)
    vertices: FloatArray | None = field(default=None, repr=False)
    faces: NDArray[np.int64] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self._check_base()
        if not isinstance(self.path, str) or len(self.path) > MAX_PATH_CHARS:
            raise InputError(f"{self.label}: path must be a string of at most {MAX_PATH_CHARS} "
                             f"characters, got {self.path!r:.80}")
        scale = _vector(self.scale, 3, "scale", self.label, bound=1e6)
        if np.any(scale <= 0):
            raise InputError(f"{self.label}: scale must be > 0 on every axis, got "
                             f"{scale.tolist()}")
        object.__setattr__(self, "scale", _readonly(scale))
        if self.vertices is None or self.faces is None:
            if self.vertices is not None or self.faces is not None:
                raise InputError(f"{self.label}: give both vertices and faces, or neither")
            if not self.path:
                raise InputError(f"{self.label}: a mesh needs a file path or vertices and faces")
            verts, faces = read_mesh_file(self.path, self.label)
        else:
            try:
                verts = np.asarray(self.vertices, dtype=np.float64)
                faces = np.asarray(self.faces)
            except (TypeError, ValueError):
                raise InputError(f"{self.label}: vertices and faces must be numeric arrays"
                                 ) from None
            if verts.ndim != 2 or verts.shape[1] != 3 or verts.shape[0] < 3:
                raise InputError(f"{self.label}: vertices must have shape (k >= 3, 3), got "
                                 f"{verts.shape}")
            if not np.all(np.isfinite(verts)):
                raise InputError(f"{self.label}: vertices must be finite")
            if (faces.ndim != 2 or faces.shape[1] != 3 or faces.shape[0] < 1
                    or faces.dtype.kind not in "iu"):
                raise InputError(f"{self.label}: faces must be integers of shape (f >= 1, 3), "
                                 f"got {faces.shape} {faces.dtype}")
            if faces.min() < 0 or faces.max() >= verts.shape[0]:
                raise InputError(f"{self.label}: face indices must be in [0, {verts.shape[0]})")
        if verts.shape[0] > MAX_MESH_VERTICES or faces.shape[0] > MAX_MESH_FACES:
            raise InputError(f"{self.label}: {verts.shape[0]} vertices and {faces.shape[0]} "
                             f"triangles; at most {MAX_MESH_VERTICES} and {MAX_MESH_FACES} are "
                             "accepted (a map embeds them; simplify the mesh)")
        if np.any(np.abs(verts * scale) > MAX_EXTENT):
            raise InputError(f"{self.label}: scaled vertices must be at most {MAX_EXTENT:g} m "
                             "from the mesh's origin")
        object.__setattr__(self, "vertices", _readonly(verts))
        object.__setattr__(self, "faces", _readonly(faces, np.int64))

    @classmethod
    def from_fields(cls, name: str, pose: Pose, d: Mapping[str, Any],
                    base_dir: str | Path | None) -> Mesh:
        path = d.get("path", "")
        if not isinstance(path, str):
            raise InputError(f"mesh {name!r}: path must be a string, got {path!r:.80}")
        scale = d.get("scale", [1.0, 1.0, 1.0])
        if "vertices" in d or "faces" in d:
            return cls(name=name, pose=pose, path=path, scale=scale,
                       vertices=d.get("vertices"), faces=d.get("faces"))
        if path and base_dir is not None and not Path(path).is_absolute():
            path = str(Path(base_dir) / path)
        return cls(name=name, pose=pose, path=path, scale=scale)

    def coal_geometry(self) -> Any:
        """An OBBRSS ``BVHModel`` of the triangles (a surface; see the module notes)."""
        verts, faces = self.triangles()
        bvh = _coal().BVHModelOBBRSS()
        bvh.beginModel(int(faces.shape[0]), int(verts.shape[0]))
        bvh.addVertices(np.ascontiguousarray(verts))
        bvh.addTriangles(np.ascontiguousarray(faces, dtype=np.int64))
        bvh.endModel()
        return bvh

    def triangles(self) -> tuple[FloatArray, NDArray[np.int64]]:
        assert self.faces is not None
        return self.scaled_vertices, self.faces

    @property
    def embedded_size(self) -> tuple[int, int]:
        assert self.vertices is not None and self.faces is not None
        return int(self.vertices.shape[0]), int(self.faces.shape[0])

    @property
    def scaled_vertices(self) -> FloatArray:
        """Vertices in m in the object's frame, ``(k, 3)``."""
        assert self.vertices is not None
        return self.vertices * self.scale

    def local_box(self) -> tuple[FloatArray, FloatArray]:
        v = self.scaled_vertices
        lo, hi = v.min(axis=0), v.max(axis=0)
        return 0.5 * (lo + hi), 0.5 * (hi - lo)

    def aabb(self) -> FloatArray:
        pts = self.pose.transform(self.scaled_vertices)
        return np.array([pts.min(axis=0), pts.max(axis=0)])

    def _geometry_dict(self) -> dict[str, Any]:
        assert self.vertices is not None and self.faces is not None
        return {"path": self.path, "scale": [float(v) for v in self.scale],
                "vertices": self.vertices.tolist(), "faces": self.faces.tolist()}


#: The registered shapes, by ``type_name`` (the dictionary's ``type``): the one table of them.
OBJECT_TYPES: dict[str, type[SceneObject]] = {
    cls.type_name: cls for cls in (Box, Cylinder, Sphere, Mesh)
}


@dataclass(frozen=True, eq=False)
class Scene:
    """A set of rigid obstacles fixed in the robot's base frame.

    Attributes
    ----------
    objects : tuple of SceneObject
        The obstacles (:class:`Box`, :class:`Cylinder`, :class:`Sphere`, :class:`Mesh`), names
        unique. May be empty.
    name : str
        A label (e.g. the file it came from); part of the value.
    attached : tuple of AttachedObject
        Shapes fixed to robot links (:mod:`tango_planner.scenes.attached`; MoveIt's
        ``AttachedCollisionObject``); part of the value (the fingerprint covers them). Default
        none.

    Raises
    ------
    InputError
        (Constructor) an element that is not a scene object, or two objects with one name
        (world and attached shapes share one name space).

    Notes
    -----
    Equality and hashing are by :meth:`fingerprint` (the canonical value), so a scene can be a
    cache key and part of a :class:`~tango_planner.robots.RobotSpec`.
    """

    objects: tuple[SceneObject, ...] = ()
    name: str = ""
    attached: tuple[AttachedObject, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or len(self.name) > MAX_PATH_CHARS:
            raise InputError(f"scene name must be a string of at most {MAX_PATH_CHARS} "
                             f"characters, got {self.name!r:.80}")
        objs = tuple(self.objects)
        att = tuple(self.attached)
        if any(not isinstance(a, AttachedObject) for a in att):
            raise InputError(f"scene {self.name!r}: attached must be AttachedObject values")
        if len(objs) > MAX_SCENE_OBJECTS:
            raise InputError(f"scene {self.name!r:.80}: {len(objs)} objects; at most "
                             f"{MAX_SCENE_OBJECTS} are accepted")
        seen: set[str] = set()
        for obj in (*objs, *(o for a in att for o in a.objects)):
            if not isinstance(obj, SceneObject) or type(obj) not in OBJECT_TYPES.values():
                kinds = [c.__name__ for c in OBJECT_TYPES.values()]
                raise InputError(f"scene {self.name!r}: objects must be "
                                 f"{', '.join(kinds[:-1])} or {kinds[-1]}, "
                                 f"got {type(obj).__name__}")
            if obj.name in seen:
                raise InputError(f"scene {self.name!r}: two objects are named {obj.name!r} "
                                 "(names must be unique)")
            seen.add(obj.name)
        everything = (*objs, *(o for a in att for o in a.objects))
        n_v = sum(o.embedded_size[0] for o in everything)
        n_f = sum(o.embedded_size[1] for o in everything)
        if n_v > MAX_MESH_VERTICES or n_f > MAX_MESH_FACES:
            raise InputError(f"scene {self.name!r}: its meshes have {n_v} vertices and {n_f} "
                             f"triangles in all; at most {MAX_MESH_VERTICES} and "
                             f"{MAX_MESH_FACES} are accepted (a map embeds them; simplify the "
                             "meshes)")
        object.__setattr__(self, "objects", objs)
        object.__setattr__(self, "attached", att)

    def __len__(self) -> int:
        return len(self.objects)

    def __getitem__(self, name: str) -> SceneObject:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)

    @property
    def names(self) -> tuple[str, ...]:
        """Object names, in order."""
        return tuple(o.name for o in self.objects)

    def counts(self) -> dict[str, int]:
        """Number of objects per type (``box``, ``cylinder``, ``sphere``, ``mesh``)."""
        return {t: sum(1 for o in self.objects if o.type_name == t) for t in OBJECT_TYPES}

    def aabbs(self) -> FloatArray:
        """Axis-aligned bounding boxes in the base frame, shape ``(m, 2, 3)`` (lower; upper)."""
        if not self.objects:
            return np.zeros((0, 2, 3))
        return np.stack([o.aabb() for o in self.objects])

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe canonical form (meshes embedded), with its ``fingerprint``.

        ``{"format": "tango-scene", "version": 1, "name": ..., "objects": [...],
        "fingerprint": "<sha256 hex>"}``; :meth:`from_dict` is the inverse.
        """
        return {**self._canonical(), "fingerprint": self.fingerprint()}

    def _canonical(self) -> dict[str, Any]:
        out: dict[str, Any] = {"format": SCENE_FORMAT, "version": SCENE_VERSION,
                               "name": self.name, "objects": [o.to_dict() for o in self.objects]}
        if self.attached:  # only when present: scenes without any keep their fingerprint
            out["attached"] = [a.to_dict() for a in self.attached]
        return out

    @property
    def is_empty(self) -> bool:
        """No world objects and no attached objects."""
        return not self.objects and not self.attached

    @cached_property
    def _fingerprint(self) -> str:
        text = json.dumps(self._canonical(), sort_keys=True, separators=(",", ":"),
                          allow_nan=False)
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def fingerprint(self) -> str:
        """SHA-256 (hex) of the canonical dictionary (sorted keys, compact JSON)."""
        return self._fingerprint

    def summary(self) -> dict[str, Any]:
        """Short JSON-safe description (what ``tango info --json`` shows as ``scene``).

        Keys: ``name``, ``n_objects``, ``counts`` (per type), ``objects`` (names),
        ``sha256`` (the :meth:`fingerprint`); ``attached`` (link, shape names, touch links of
        each) only when the scene has attached objects.
        """
        out: dict[str, Any] = {"name": self.name, "n_objects": len(self.objects),
                               "counts": self.counts(), "objects": list(self.names),
                               "sha256": self.fingerprint()}
        if self.attached:
            out["attached"] = [{"link": a.link, "objects": list(a.names),
                                "touch_links": list(a.touch_links or ())}
                               for a in self.attached]
        return out

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scene) and self.fingerprint() == other.fingerprint()

    def __hash__(self) -> int:
        return hash(self.fingerprint())

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, base_dir: str | Path | None = None) -> Scene:
        """Build a scene from its dictionary (:meth:`to_dict`, or the project scene YAML).

        Parameters
        ----------
        d : mapping
            ``{"name": str, "objects": [...]}``; ``format``/``version`` and ``fingerprint``
            optional (a given fingerprint must match the content). Each object has ``name``,
            ``type`` (``box``: ``size``; ``cylinder``: ``radius``, ``length``; ``sphere``:
            ``radius``; ``mesh``: ``path`` and/or ``vertices`` + ``faces``, optional ``scale``),
            ``position`` (default origin) and ``quaternion`` ``[x, y, z, w]`` (default identity).
        base_dir : path, optional
            Folder that relative mesh paths are resolved against (the YAML file's folder).

        Raises
        ------
        InputError
            Not a mapping, unknown keys, wrong format or version, an object of unknown type or
            with bad fields (the message names it), or a fingerprint that does not match.
        """
        if not isinstance(d, Mapping):
            raise InputError(f"scene must be a mapping, got {type(d).__name__}")
        unknown = set(d) - {"format", "version", "name", "objects", "attached", "fingerprint"}
        if unknown:
            raise InputError(f"scene has unknown key(s) {', '.join(sorted(map(str, unknown)))} "
                             "(expected format, version, name, objects, attached, fingerprint)")
        if d.get("format", SCENE_FORMAT) != SCENE_FORMAT:
            raise InputError(f"scene format must be {SCENE_FORMAT!r}, got {d.get('format')!r:.40}")
        version = d.get("version", SCENE_VERSION)
        if isinstance(version, bool) or version != SCENE_VERSION:
            raise InputError(f"scene version {version!r:.20} is not supported (this "
                             f"tango-planner reads version {SCENE_VERSION})")
        name = d.get("name", "")
        if not isinstance(name, str):
            raise InputError(f"scene name must be a string, got {name!r:.80}")
        raw = d.get("objects", [])
        if not isinstance(raw, Sequence) or isinstance(raw, (str, bytes)):
            raise InputError(f"scene {name!r:.80}: 'objects' must be a list")
        if len(raw) > MAX_SCENE_OBJECTS:
            raise InputError(f"scene {name!r:.80}: {len(raw)} objects; at most "
                             f"{MAX_SCENE_OBJECTS} are accepted")
        objects = tuple(object_from_dict(o, i, base_dir) for i, o in enumerate(raw))
        raw_att = d.get("attached", [])
        if not isinstance(raw_att, Sequence) or isinstance(raw_att, (str, bytes)):
            raise InputError(f"scene {name!r}: 'attached' must be a list")
        attached = tuple(attached_from_dict(a, i, base_dir) for i, a in enumerate(raw_att))
        scene = cls(objects=objects, name=name, attached=attached)
        fp = d.get("fingerprint")
        if fp is not None and fp != scene.fingerprint():
            raise InputError(f"scene {name!r}: fingerprint mismatch (recorded {fp!s:.16}…, "
                             f"content gives {scene.fingerprint()[:16]}…): the scene was edited")
        return scene


def object_from_dict(d: Any, index: int, base_dir: str | Path | None = None) -> SceneObject:
    """One scene object from its dictionary (see :meth:`Scene.from_dict`).

    Raises
    ------
    InputError
        Not a mapping, missing name, unknown type or keys, missing or bad fields.
    """
    if not isinstance(d, Mapping):
        raise InputError(f"scene object {index}: must be a mapping, got {type(d).__name__}")
    name = d.get("name")
    if not isinstance(name, str) or not name:
        raise InputError(f"scene object {index}: needs a non-empty string 'name', got "
                         f"{name!r:.80}")
    kind = d.get("type")
    if not isinstance(kind, str) or kind not in OBJECT_TYPES:
        raise InputError(f"scene object {name!r}: unknown type {kind!r:.40} (expected one of "
                         f"{', '.join(OBJECT_TYPES)})")
    label = f"{kind} {name!r}"
    cls = OBJECT_TYPES[kind]
    allowed = cls.dict_keys | {"name", "type", "position", "quaternion"}
    unknown = set(d) - allowed
    if unknown:
        raise InputError(f"{label}: unknown key(s) {', '.join(sorted(map(str, unknown)))} "
                         f"(a {kind} has {', '.join(sorted(allowed))})")
    missing = [k for k in cls.required_keys if k not in d]
    if missing:
        raise InputError(f"{label}: missing {', '.join(missing)}")
    pose = Pose(d.get("position", [0.0, 0.0, 0.0]), d.get("quaternion", [0.0, 0.0, 0.0, 1.0]),
                owner=label)
    return cls.from_fields(name, pose, d, base_dir)


# ------------------------------------------------------------------------- attached objects
#: Links an object attached to the key link may touch when ``touch_links`` is not given (the
#: link itself is always allowed).
DEFAULT_TOUCH_LINKS: dict[str, tuple[str, ...]] = {
    "panda_hand": ("panda_hand", "panda_leftfinger", "panda_rightfinger"),
}


@dataclass(frozen=True, eq=False)
class AttachedObject:
    """Shapes fixed to a robot link.

    Attributes
    ----------
    link : str
        The link (a frame of the robot model, e.g. ``panda_hand``) the shapes move with.
    objects : tuple of SceneObject
        The shapes, their poses in the link's frame (m, quaternion ``(x, y, z, w)``); at
        least one; names unique within the scene (world and attached together).
    touch_links : tuple of str or None
        Robot links the shapes may touch (not checked against them). ``None``: the link
        itself plus :data:`DEFAULT_TOUCH_LINKS` of the link. Stored sorted, the link included.

    Raises
    ------
    InputError
        (Constructor) an empty link name, no shapes, a shape that is not a scene object, or a
        touch link that is not a non-empty string.
    """

    link: str
    objects: tuple[SceneObject, ...]
    touch_links: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.link, str) or not self.link:
            raise InputError(f"attached object: link must be a non-empty string, got "
                             f"{self.link!r:.80}")
        objs = tuple(self.objects) if isinstance(self.objects, Sequence) else ()
        if not objs:
            raise InputError(f"object attached to {self.link!r}: needs at least one shape")
        for o in objs:
            if not isinstance(o, SceneObject) or type(o) not in OBJECT_TYPES.values():
                raise InputError(f"object attached to {self.link!r}: shapes must be scene "
                                 f"objects (box, cylinder, sphere, mesh), got "
                                 f"{type(o).__name__}")
        touch = self.touch_links
        if touch is None:
            touch = DEFAULT_TOUCH_LINKS.get(self.link, ())
        if isinstance(touch, (str, bytes)) or not isinstance(touch, Sequence) or any(
                not isinstance(t, str) or not t for t in touch):
            raise InputError(f"object attached to {self.link!r}: touch_links must be a list of "
                             f"link names, got {touch!r:.80}")
        object.__setattr__(self, "objects", objs)
        object.__setattr__(self, "touch_links", tuple(sorted({self.link, *touch})))

    @property
    def names(self) -> tuple[str, ...]:
        """Names of the shapes, in order."""
        return tuple(o.name for o in self.objects)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe canonical form ``{"link", "objects", "touch_links"}``."""
        return {"link": self.link, "objects": [o.to_dict() for o in self.objects],
                "touch_links": list(self.touch_links or ())}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, AttachedObject) and self.to_dict() == other.to_dict()

    def __hash__(self) -> int:
        return hash((self.link, self.names, self.touch_links))


def attached_from_dict(d: Any, index: int, base_dir: str | Path | None = None
                       ) -> AttachedObject:
    """One attached object from ``{"link", "objects", "touch_links"?}`` (shapes as in
    :meth:`Scene.from_dict <tango_planner.scenes.scene.Scene.from_dict>`, poses in the link
    frame).

    Raises
    ------
    InputError
        Not a mapping, unknown keys, or bad fields (the message names the object).
    """
    if not isinstance(d, Mapping):
        raise InputError(f"attached object {index}: must be a mapping, got {type(d).__name__}")
    unknown = set(d) - {"link", "objects", "touch_links"}
    if unknown:
        raise InputError(f"attached object {index}: unknown key(s) "
                         f"{', '.join(sorted(map(str, unknown)))} (expected link, objects, "
                         "touch_links)")
    raw = d.get("objects")
    if not isinstance(raw, Sequence) or isinstance(raw, (str, bytes)):
        raise InputError(f"attached object {index}: 'objects' must be a list of shapes")
    objs = tuple(object_from_dict(o, i, base_dir) for i, o in enumerate(raw))
    touch = d.get("touch_links")
    return AttachedObject(link=d.get("link", ""), objects=objs,
                          touch_links=None if touch is None else tuple(touch)
                          if isinstance(touch, Sequence) and not isinstance(touch, str)
                          else touch)
