"""Sphere-first collision: conservative sphere covers of the robot against a distance grid of
the scene (world) and against each other (self).

The first test of :class:`~tango_planner.robots.world.WorldCollision` and of the self check
of :class:`~tango_planner.robots.collision.PinocchioCollision`, before the capsule pre-filters
and the exact coal narrow phase. It decides a configuration in both directions, and only where
that is certain; the rest goes on to the exact check, so the answer is the exact checker's.

Robot side (computed once per robot from its collision geometry, cached):

* **Outer cover**: each movable collision geometry is covered by a few spheres in its joint's
  frame. For a triangle mesh (coal ``BVHModel``, a surface) every triangle is assigned to one
  sphere and the sphere's radius is the largest distance of the assigned triangles' vertices to
  its centre: a ball is convex, so it contains each of its triangles, and the union contains the
  whole surface *by construction* (no sampling, no trust in an external cover such as VAMP's
  spherized URDFs, whose spheres do not all contain the meshes). Centres are spread along the
  mesh's principal axis and refined by a few Lloyd steps on the triangle centroids; the count
  (1 to ``max_spheres``) is the one of least total volume. A solid primitive (the Panda's finger
  boxes) is covered through its bounding capsule: ``k`` spheres on the capsule's segment, each of
  radius ``r + L / (2 k)``, contain the capsule and so the solid.
* **Inner points**: up to ``max_points`` vertices of each mesh (farthest-point sampled) and the
  corners of each box geometry. They lie on the robot's collision surface, so one of them strictly
  inside a solid scene primitive means that the triangle (or the box) meets the primitive: coal
  reports a collision.

Scene side (computed once per scene, lazily: :class:`SphereFirstFilter` builds it, and the
robot's cover, once a scene has been checked on :data:`GRID_AFTER` configurations): a grid
of cells of side ``h`` over the region where the robot's spheres can be, storing per cell

* ``lower``: a lower bound, valid at every point of the cell, of the distance to the nearest
  obstacle: ``min_i sd_i(c) - h √3 / 2`` with ``c`` the cell centre and ``sd_i`` the signed
  distance of a box, sphere or cylinder (exact formulas), or, for a mesh (a surface), the signed
  distance of its bounding box (a lower bound of the distance to its triangles). A signed distance
  is 1-Lipschitz, so ``sd(x) ≥ sd(c) - |x - c|``. Values are capped at ``d_max`` (cells farther
  than ``d_max`` from every object's bounding box are never evaluated), which is still a lower
  bound. Every sphere centre the robot can reach lies inside the grid (a bound on the chain's
  reach), and the grid extends ``d_max`` beyond every object, so points that fall outside (a
  prismatic chain) land in a border layer of value ``d_max``, a valid bound there.
* ``upper``: an upper bound of the signed distance to the union of the *solid* primitives
  (meshes excluded: they are surfaces), ``min_i sd_i(c) + h √3 / 2``.

* ``nearest``: per cell, the solid primitive of least signed distance at the cell centre.

A configuration is **free** when every outer sphere ``(x, r)`` has ``lower(x) > r + margin``
(the ball, hence the geometry it covers, is apart from every obstacle), and **in collision** when
some inner point ``p`` has ``upper(p) < -margin`` or an exact signed distance below ``-margin``
to its cell's ``nearest`` solid (``p`` lies inside a solid primitive by more than the margin;
the exact distance catches points inside boards thinner than the cell). Neither the float32
storage of the grid (errors ~1e-7 m, covered by an extra 1e-6 m of slack) nor the round-off of
the batched kinematics (~1e-15 m) comes near the 1 mm margin. Otherwise it is undecided and
goes to the next stage.

With the compiled kernels (below), an undecided configuration gets a (geometry, object) pass:
geometry ``g`` is apart from object ``w`` when the ball containing ``g``'s spheres is farther
than its radius + margin from ``w`` (exact signed distance; a mesh object: its box), or when a
plane separates ``g``'s vertices (their hull contains ``g``) from ``w`` (support function of the
box, sphere or cylinder; a mesh: of its box) by more than the margin, its normal found by three
alternating projections between ``g``'s capsule segment and ``w``. A configuration whose every
pair is apart is free; the others' near pairs are the candidates for coal (the capsule/box
filter is then skipped: it pruned none of them in the MotionBenchMaker scenes).

Self-collision (:class:`SphereSelfFilter`), for each checked pair ``(a, b)`` (SRDF-disabled and
rigid pairs are not checked), in order:

* **apart** when every sphere of ``a``'s cover is farther than ``r_i + r_j + margin`` from every
  sphere of ``b``'s (after a cull on the balls containing each cover);
* (kernels) **apart** when a plane separates the two geometries' vertex sets by more than the
  margin (normal: between the closest points of their capsule segments; any normal gives a
  certificate);
* (kernels) **in contact** when a surface point of ``b`` (its cover's points) lies inside
  ``a``'s solid by more than the margin: every face plane of ``a`` (a closed, consistently
  oriented, one-piece mesh, whose face half-spaces meet inside the solid; a box's six faces)
  has it on its inner side by the margin; ``a`` a box (solid for coal): that is a contact; ``a``
  a mesh (a surface): another point of ``b``, whose surface is one piece, must lie outside
  ``a`` (outside the ball containing ``a``'s cover, or beyond a plane bounding ``a``'s
  vertices), so ``b``'s surface crosses ``a``'s: two triangles meet;
* otherwise coal decides (on the numpy path, after the pair's capsules,
  :meth:`CapsuleFilter.entries_near
  <tango_planner.robots.collision.CapsuleFilter.entries_near>`; after the kernels' planes the
  capsules pruned no entry on panda7, so they are skipped).

**Compiled kernels** (:mod:`tango_planner.robots._sphere_kernels`, numba, imported lazily when
a cover is built; :data:`USE_KERNELS`): per configuration, the chain's forward kinematics, the
sphere placements and the tests above with early exits, nothing of size ``(spheres, n)``
materialised. Without numba the numpy path runs (spheres and grid only: no separating planes,
no self contacts, no (geometry, object) pass); same answers, slower.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError
from tango_planner.robots.capsules import _fit_capsule, _rotate_row, bounding_capsule
from tango_planner.scenes.scene import Box, Cylinder, Mesh, Scene, SceneObject, Sphere

if TYPE_CHECKING:
    from tango_planner.robots.kinematics import SerialChainKinematics

__all__ = [
    "DEFAULT_CELL",
    "DistanceGrid",
    "RobotSpheres",
    "SphereCover",
    "SphereSelfFilter",
    "SphereWorldFilter",
    "cover_geometry",
    "geometry_covers",
    "movable_spheres",
    "signed_distance",
]

FloatArray = NDArray[np.float64]
#: Side of a distance-grid cell in m.
DEFAULT_CELL = 0.015
#: Configurations a world check answers with the capsule/box filter alone before it builds the
#: scene's grid (0.1–0.4 CPU s for a MotionBenchMaker scene, plus the robot's cover once per
#: process, 0.4 CPU s for panda7; the sphere test saves ~5–30 µs per configuration).
GRID_AFTER = 20_000
#: Most cells of one distance grid (the cell side grows beyond it: coarser, still conservative).
MAX_CELLS = 4_000_000
#: Slack added to the grid's bounds in m (float32 storage, cell-assignment round-off).
_GRID_SLACK = 1e-6
#: Lloyd refinements of a mesh's sphere centres.
_LLOYD_STEPS = 8
#: The cover kept is the smallest whose union's volume is within this fraction of the least.
VOLUME_GAIN = 0.8
#: Lattice points per axis counting a cover's union volume.
_VOLUME_LATTICE = 24


@dataclass(frozen=True)
class SphereCover:
    """Spheres containing one collision geometry, and points on its surface (joint frame, m).

    Attributes
    ----------
    centres : ndarray of shape (k, 3)
        Sphere centres in the parent joint's frame.
    radii : ndarray of shape (k,)
        Radii in m; the union of the balls contains the geometry.
    points : ndarray of shape (p, 3)
        Points on the geometry's collision surface (may be empty).
    """

    centres: FloatArray
    radii: FloatArray
    points: FloatArray


def _mesh_arrays(g: Any) -> tuple[FloatArray, NDArray[np.intp]]:
    verts = np.asarray(g.vertices(), dtype=np.float64).reshape(-1, 3)
    tris = np.array([[t[0], t[1], t[2]] for t in (g.tri_indices(i) for i in range(g.num_tris))],
                    dtype=np.intp).reshape(-1, 3)
    return verts, tris


def _subdivide(tri_v: FloatArray, max_edge: float) -> FloatArray:
    """Triangles ``(t, 3, 3)`` split at their longest edge's midpoint until every edge is at most
    ``max_edge`` long (the same surface, as smaller triangles)."""
    done = []
    todo = tri_v
    for _ in range(40):
        e = np.linalg.norm(todo - np.roll(todo, -1, axis=1), axis=2)  # edge k: vertex k -> k+1
        long = e.max(axis=1) > max_edge
        done.append(todo[~long])
        todo = todo[long]
        if not len(todo):
            break
        k = np.argmax(e[long], axis=1)
        a = todo[np.arange(len(todo)), k]
        b = todo[np.arange(len(todo)), (k + 1) % 3]
        c = todo[np.arange(len(todo)), (k + 2) % 3]
        m = 0.5 * (a + b)
        todo = np.concatenate([np.stack([a, m, c], axis=1), np.stack([m, b, c], axis=1)])
    done.append(todo)
    return np.concatenate(done)


def _farthest_points(points: FloatArray, k: int) -> FloatArray:
    """Up to ``k`` of ``points`` spread by farthest-point sampling (deterministic)."""
    if len(points) <= k:
        return points.copy()
    chosen = [int(np.argmax(np.linalg.norm(points - points.mean(axis=0), axis=1)))]
    d = np.linalg.norm(points - points[chosen[0]], axis=1)
    for _ in range(k - 1):
        i = int(np.argmax(d))
        chosen.append(i)
        d = np.minimum(d, np.linalg.norm(points - points[i], axis=1))
    return points[chosen]


def _triangle_cover(tri_v: FloatArray, k: int) -> tuple[FloatArray, FloatArray]:
    """At most ``k`` balls whose union contains every triangle of ``tri_v`` ``(t, 3, 3)``: each
    triangle lies in one ball (a ball is convex, so it holds a triangle with its vertices)."""
    used = tri_v.reshape(-1, 3)
    cent = tri_v.mean(axis=1)
    if k == 1:
        centres = 0.5 * (used.min(axis=0) + used.max(axis=0))[None, :]
    else:
        # k-means-like on the triangle centroids (farthest-point start), centres moved to the
        # middle of their triangles' bounding box (a small enclosing ball's centre)
        centres = _farthest_points(cent, k)
        flat = tri_v.reshape(-1, 3)
        for _ in range(_LLOYD_STEPS):
            d2 = np.zeros((len(cent), len(centres)))
            for a in range(3):
                d2 += (cent[:, a, None] - centres[None, :, a]) ** 2
            lab = np.repeat(np.argmin(d2, axis=1), 3)  # the label of each triangle's vertices
            order = np.argsort(lab, kind="stable")
            used_lab, start = np.unique(lab[order], return_index=True)
            srt = flat[order]
            lo = np.minimum.reduceat(srt, start, axis=0)
            hi = np.maximum.reduceat(srt, start, axis=0)
            centres[used_lab] = 0.5 * (lo + hi)
    # each triangle goes to the ball needing the least radius for it; radius = max over them
    need = np.zeros((len(tri_v), len(centres)))
    for v in range(3):  # largest distance of a triangle's vertices to each centre
        d2 = np.zeros((len(tri_v), len(centres)))
        for a in range(3):
            d2 += (tri_v[:, v, a, None] - centres[None, :, a]) ** 2
        np.maximum(need, d2, out=need)
    np.sqrt(need, out=need)
    lab = np.argmin(need, axis=1)
    radii = np.zeros(len(centres))
    np.maximum.at(radii, lab, need[np.arange(len(lab)), lab])
    keep = np.bincount(lab, minlength=len(centres)) > 0
    return centres[keep], radii[keep]


def _capsule_spheres(a: FloatArray, b: FloatArray, r: float, k: int
                     ) -> tuple[FloatArray, FloatArray]:
    """``k`` balls on the segment ``a``–``b`` containing the capsule of radius ``r``."""
    s = (np.arange(k) + 0.5) / k
    centres = a[None, :] + s[:, None] * (b - a)[None, :]
    return centres, np.full(k, r + 0.5 * float(np.linalg.norm(b - a)) / k)


def cover_geometry(geometry_object: Any, *, max_spheres: int = 6, max_points: int = 12
                   ) -> SphereCover | None:
    """The conservative :class:`SphereCover` of a pinocchio ``GeometryObject``.

    Parameters
    ----------
    geometry_object : pinocchio.GeometryObject
        A triangle mesh (``BVHModel*``) or a primitive with a bounding capsule.
    max_spheres : int
        Most spheres of the cover (≥ 1); the count of least total volume is kept.
    max_points : int
        Most surface points of a mesh (its vertices, farthest-point sampled).

    Returns
    -------
    SphereCover or None
        In the parent joint's frame; ``None`` for a geometry without a bounding capsule.

    Raises
    ------
    ConfigError
        ``max_spheres`` below 1.
    """
    import coal

    if max_spheres < 1:
        raise ConfigError(f"max_spheres must be >= 1, got {max_spheres}")
    g = geometry_object.geometry
    placement = geometry_object.placement
    rot = np.asarray(placement.rotation, dtype=np.float64)
    trans = np.asarray(placement.translation, dtype=np.float64)
    covers: list[tuple[FloatArray, FloatArray]] = []
    points = np.zeros((0, 3))
    if isinstance(g, coal.BVHModelBase) and g.num_tris > 0:
        verts, tris = _mesh_arrays(g)
        verts = verts @ rot.T + trans
        cap = _fit_capsule(verts[np.unique(tris)])
        tri_v = verts[tris]
        extent = float(np.linalg.norm(cap.b - cap.a)) + 2.0 * cap.radius
        # long triangles split (same surface) so that small balls can each hold some
        tri_v = _subdivide(tri_v, max(extent / (2.0 * max_spheres), 1e-3))
        covers = [_triangle_cover(tri_v, k) for k in range(1, max_spheres + 1)]
        points = _farthest_points(np.unique(tri_v.reshape(-1, 3), axis=0), max_points)
    else:
        bound = bounding_capsule(geometry_object)
        if bound is None:
            return None
        covers = [_capsule_spheres(bound.a, bound.b, bound.radius, k)
                  for k in range(1, max_spheres + 1)]
        if isinstance(g, coal.Box):
            h = np.asarray(g.halfSide, dtype=np.float64)
            corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
            points = corners @ rot.T + trans
    best = _least_cover(covers)
    return SphereCover(best[0], best[1], points)


def _least_cover(covers: Sequence[tuple[FloatArray, FloatArray]]
                 ) -> tuple[FloatArray, FloatArray]:
    """The cover with the fewest spheres whose union's volume is within
    :data:`VOLUME_GAIN` of the least (volumes counted on one lattice of points, each radius
    grown by the default grid cell's half-diagonal: what the grid test effectively sees, so
    that balls far below the grid's resolution do not pay for themselves)."""
    grow = 0.5 * np.sqrt(3.0) * DEFAULT_CELL
    covers_in = covers
    covers = [(c, r + grow) for c, r in covers]
    lo = np.min([(c - r[:, None]).min(axis=0) for c, r in covers], axis=0)
    hi = np.max([(c + r[:, None]).max(axis=0) for c, r in covers], axis=0)
    axes = [np.linspace(lo[a], hi[a], _VOLUME_LATTICE) for a in range(3)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    vols = []
    for c, r in covers:
        inside = np.zeros(len(pts), dtype=bool)
        for ci, ri in zip(c, r, strict=True):
            inside |= np.sum((pts - ci) ** 2, axis=1) <= ri * ri
        vols.append(int(inside.sum()))
    least = min(vols)
    return next(cv for cv, v in zip(covers_in, vols, strict=True) if v <= least / VOLUME_GAIN)


class _ChainPoints:
    """Points fixed in the chain's joint frames, placed for batches of configurations."""

    def __init__(self, kinematics: SerialChainKinematics, frame: NDArray[np.intp],
                 local: FloatArray) -> None:
        # rows grouped by frame (the caller sorts them); local points in the rotated frame F_i
        self.kinematics = kinematics
        self.n = len(frame)
        self._groups: list[tuple[int, slice, FloatArray]] = []
        for f in sorted(set(frame.tolist())):
            idx = np.flatnonzero(frame == f)
            self._groups.append((int(f), slice(int(idx[0]), int(idx[-1]) + 1), local[idx]))

    def place(self, frames: list[Any], n: int) -> FloatArray:
        """World positions ``(P, 3, n)`` from the chain's frames of one chunk."""
        out = np.empty((self.n, 3, n))
        for f, sl, local in self._groups:
            if f == 0:
                out[sl] = local[:, :, None]
                continue
            fr, fo = frames[f - 1]
            for r in range(3):  # no BLAS product (see ChainCapsules.place)
                out[sl, r] = _rotate_row(local, fr[r], n)
                out[sl, r] += fo[r]
        return out


class RobotSpheres:
    """The sphere covers and surface points of a robot's movable geometries, on its chain.

    Parameters
    ----------
    kinematics : SerialChainKinematics
        Chain of the reduced model.
    model : pinocchio.Model
        Reduced model (joint names).
    geometry_objects : sequence of pinocchio.GeometryObject
        The movable collision geometries.
    max_spheres, max_points : int
        See :func:`cover_geometry`.
    covers : sequence of SphereCover or None, optional
        The geometries' covers, already computed (:func:`geometry_covers`); otherwise they are
        computed here with ``max_spheres`` and ``max_points``.

    Attributes
    ----------
    ok : bool
        Whether every geometry has a cover on the chain (otherwise the filter is not used).
    radii : ndarray of shape (S,)
        Outer sphere radii in m.
    reach : float
        Upper bound of the distance of any sphere centre to the base origin, in m (``inf``
        with a prismatic joint).
    """

    def __init__(self, kinematics: SerialChainKinematics, model: Any,
                 geometry_objects: Sequence[Any], *, max_spheres: int = 6,
                 max_points: int = 12, covers: Sequence[SphereCover | None] | None = None
                 ) -> None:
        self.kinematics = kinematics
        chain_index = {j.name: i for i, j in enumerate(kinematics.joints)}
        self.ok = True
        s_frame: list[int] = []
        s_local: list[FloatArray] = []
        s_rad: list[float] = []
        s_geom: list[int] = []
        p_frame: list[int] = []
        p_local: list[FloatArray] = []
        if covers is None:
            covers = [cover_geometry(obj, max_spheres=max_spheres, max_points=max_points)
                      for obj in geometry_objects]
        for gi, (obj, cover) in enumerate(zip(geometry_objects, covers, strict=True)):
            joint = int(obj.parentJoint)
            if cover is None or (joint != 0 and model.names[joint] not in chain_index):
                self.ok = False
                continue
            if joint == 0:
                f, r0 = 0, np.eye(3)
            else:
                ci = chain_index[model.names[joint]]
                f = ci + 1
                axis = kinematics.joints[ci].axis_frame
                r0 = np.eye(3) if axis is None else axis
            for c, r in zip(cover.centres, cover.radii, strict=True):
                s_frame.append(f)
                s_local.append(r0.T @ c)
                s_rad.append(float(r))
                s_geom.append(gi)
            for p in cover.points:
                p_frame.append(f)
                p_local.append(r0.T @ p)
        so = np.argsort(np.array(s_frame, dtype=np.intp), kind="stable")
        po = np.argsort(np.array(p_frame, dtype=np.intp), kind="stable")
        sf = np.array(s_frame, dtype=np.intp)[so]
        self.local = np.array(s_local).reshape(-1, 3)[so]
        self.radii = np.array(s_rad, dtype=np.float64)[so]
        self.geometry = np.array(s_geom, dtype=np.intp)[so]
        pf = np.array(p_frame, dtype=np.intp)[po]
        self.points_local = np.array(p_local).reshape(-1, 3)[po]
        self.n_geometries = len(geometry_objects)
        #: rows of each geometry's spheres
        self.spheres_of = [np.flatnonzero(self.geometry == g) for g in range(self.n_geometries)]
        #: frame of each sphere and of each surface point (0: base, i + 1: chain joint i)
        self.frame = sf
        self.points_frame = pf
        self._spheres = _ChainPoints(kinematics, sf, self.local)
        self._points = _ChainPoints(kinematics, pf, self.points_local)
        # reach: |F_i origin| <= sum of |C_j translation| for revolute chains
        if any(j.kind != "revolute" for j in kinematics.joints):
            self.reach = float("inf")
        else:
            acc = np.concatenate([[0.0], np.cumsum([np.linalg.norm(j.translation)
                                                    for j in kinematics.joints])])
            ext = acc[sf] + np.linalg.norm(self.local, axis=1) + self.radii
            pext = acc[pf] + np.linalg.norm(self.points_local, axis=1)
            self.reach = float(max(ext.max(initial=0.0), pext.max(initial=0.0)))

    @property
    def n_spheres(self) -> int:
        """Number of outer spheres."""
        return len(self.radii)

    @property
    def n_points(self) -> int:
        """Number of inner (surface) points."""
        return len(self.points_local)

    @property
    def chain_arrays(self) -> tuple[FloatArray, FloatArray, NDArray[np.bool_], NDArray[np.intp]]:
        """The chain's constants for the compiled kernels: ``C_i`` rotations ``(J, 3, 3)``,
        translations ``(J, 3)``, revolute flags ``(J,)`` and configuration columns ``(J,)``."""
        joints = self.kinematics.joints
        return (np.ascontiguousarray([j.rotation for j in joints], dtype=np.float64),
                np.ascontiguousarray([j.translation for j in joints], dtype=np.float64),
                np.array([j.kind == "revolute" for j in joints], dtype=np.bool_),
                np.array([j.q_index for j in joints], dtype=np.intp))

    def place(self, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Sphere centres ``(S, 3, n)`` and surface points ``(P, 3, n)`` in the base frame."""
        n = q.shape[0]
        frames = self.kinematics.frames(np.ascontiguousarray(q.T))
        return self._spheres.place(frames, n), self._points.place(frames, n)

    def place_spheres(self, q: FloatArray) -> FloatArray:
        """Sphere centres ``(S, 3, n)`` in the base frame."""
        frames = self.kinematics.frames(np.ascontiguousarray(q.T))
        return self._spheres.place(frames, q.shape[0])

    def place_points(self, q: FloatArray) -> FloatArray:
        """Surface points ``(P, 3, n)`` in the base frame."""
        frames = self.kinematics.frames(np.ascontiguousarray(q.T))
        return self._points.place(frames, q.shape[0])


#: Most vertices of a mesh used for the self test's separating planes (larger meshes: none).
MAX_SUPPORT_POINTS = 512
#: Most (configuration, geometry, object) flags of one (geometry, object) kernel pass.
MAX_PAIR_CELLS = 1 << 24
#: Whether the sphere tests run in the compiled kernels when numba is importable (``False``:
#: the numpy path; same answers).
USE_KERNELS = True


def sphere_kernels() -> Any:
    """The compiled kernels (:mod:`tango_planner.robots._sphere_kernels`, numba imported on
    this first call), or ``None`` when :data:`USE_KERNELS` is off or numba is missing."""
    if not USE_KERNELS:
        return None
    try:
        from tango_planner.robots import _sphere_kernels
    except ImportError:
        return None
    return _sphere_kernels


def _trig(q: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``q`` ``(n, dof)`` C-contiguous and writable with its cosines and sines (the kernels'
    inputs: a read-only array would be another numba signature, compiled once more)."""
    qc = np.ascontiguousarray(q, dtype=np.float64)
    if not qc.flags.writeable:
        qc = qc.copy()
    return qc, np.cos(qc), np.sin(qc)


def geometry_covers(robot_collision: Any) -> list[SphereCover | None]:
    """The default :func:`cover_geometry` of every geometry of a collision model's
    ``geom_model`` (in its order), computed once per model and cached on it (shared by the
    world's and the self-collision sphere tests: ~0.4 CPU s for panda7)."""
    cached: list[SphereCover | None] | None = getattr(robot_collision, "_geometry_covers", None)
    if cached is None:
        cached = [cover_geometry(g) for g in robot_collision.geom_model.geometryObjects]
        robot_collision._geometry_covers = cached
    return cached


def _chain_spheres(robot_collision: Any, ids: Sequence[int]) -> RobotSpheres | None:
    """The :class:`RobotSpheres` of geometries ``ids`` of a collision model (``None`` without
    a chain, or when one of them has no cover on it)."""
    kin = robot_collision.kinematics
    if kin is None:
        return None
    objs = robot_collision.geom_model.geometryObjects
    covers = geometry_covers(robot_collision)
    spheres = RobotSpheres(kin, robot_collision.model, [objs[i] for i in ids],
                           covers=[covers[i] for i in ids])
    return spheres if spheres.ok and spheres.n_spheres else None


def movable_spheres(robot_collision: Any) -> RobotSpheres | None:
    """The :class:`RobotSpheres` of a robot's movable geometries, computed once per collision
    model (cached on it); ``None`` without a kinematic chain or when a geometry has no cover."""
    if hasattr(robot_collision, "_movable_spheres"):
        cached: RobotSpheres | None = robot_collision._movable_spheres
        return cached
    ids = [i for i, g in enumerate(robot_collision.geom_model.geometryObjects)
           if int(g.parentJoint) != 0]
    out = _chain_spheres(robot_collision, ids)
    robot_collision._movable_spheres = out
    return out


def support_sets(robot_collision: Any, ids: Sequence[int], frame: NDArray[np.intp]
                 ) -> tuple[FloatArray, FloatArray, NDArray[np.intp], FloatArray]:
    """Per geometry ``ids[g]`` of a collision model, hung on chain frame ``frame[g]`` (0: the
    base, ``i + 1``: chain joint ``i``), in that frame: its bounding capsule's segment (start,
    direction; zero without a capsule) and points whose convex hull contains the geometry (a
    mesh's vertices when at most :data:`MAX_SUPPORT_POINTS`, a box's corners; none otherwise,
    and none without a capsule), stacked with offsets ``v_start`` ``(G + 1,)``. The kernels'
    separating-plane tests use them."""
    import coal

    objs = robot_collision.geom_model.geometryObjects
    joints = robot_collision.kinematics.joints
    seg_start = np.zeros((len(ids), 3))
    seg_dir = np.zeros((len(ids), 3))
    points: list[FloatArray] = []
    for g, gid in enumerate(ids):
        obj = objs[gid]
        f = int(frame[g])
        axis = None if f == 0 else joints[f - 1].axis_frame
        r0 = np.eye(3) if axis is None else np.asarray(axis)
        cap = bounding_capsule(obj)
        if cap is not None:
            seg_start[g] = r0.T @ cap.a
            seg_dir[g] = r0.T @ (cap.b - cap.a)
        geo = obj.geometry
        pts = np.zeros((0, 3))
        if isinstance(geo, coal.BVHModelBase) and 0 < geo.num_vertices <= MAX_SUPPORT_POINTS:
            pts = np.asarray(geo.vertices(), dtype=np.float64).reshape(-1, 3)
        elif isinstance(geo, coal.Box):
            h = np.asarray(geo.halfSide, dtype=np.float64)
            pts = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
        if cap is None:
            pts = np.zeros((0, 3))  # no direction to try
        rot = np.asarray(obj.placement.rotation, dtype=np.float64)
        trans = np.asarray(obj.placement.translation, dtype=np.float64)
        points.append((pts @ rot.T + trans) @ r0)  # rows r0^T (R p + t)
    v_start = np.r_[0, np.cumsum([len(p) for p in points])].astype(np.intp)
    return seg_start, seg_dir, v_start, np.ascontiguousarray(np.vstack(points))


def _connected(n_vertices: int, tris: NDArray[np.intp]) -> bool:
    """Whether the triangles form one piece (union-find over shared vertices)."""
    parent = np.arange(n_vertices)

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = int(parent[i])
        return i

    for a, b, c in tris.tolist():
        ra, rb, rc = find(a), find(b), find(c)
        parent[rb] = ra
        parent[find(rc)] = ra
    return len({find(int(v)) for v in np.unique(tris)}) == 1


def _kernel_planes(verts: FloatArray, tris: NDArray[np.intp]) -> FloatArray | None:
    """Outward face planes ``(F, 4)`` (unit normal ``n``, offset ``o``) of a closed, consistently
    oriented, one-piece triangle mesh, or ``None`` when it is not one (or has a degenerate
    face).

    Their half-spaces ``n·x <= o`` meet in the mesh's *kernel*, which lies inside the solid
    the mesh bounds (the nearest surface point ``y`` of an outside point ``x`` has ``x - y``
    in the cone of the outward normals there, so some face sees ``x`` on its outer side): a
    point with ``n·x < o - m`` for every face is inside the solid by more than ``m``. The mesh
    need not be convex (a concave one only has a smaller kernel)."""
    if len(tris) < 4:
        return None
    directed = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    _, dcounts = np.unique(directed, axis=0, return_counts=True)
    _, ucounts = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    if np.any(dcounts != 1) or np.any(ucounts != 2) or not _connected(len(verts), tris):
        return None
    v = verts[tris]
    normal = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    length = np.linalg.norm(normal, axis=1)
    if np.any(length < 1e-12):
        return None
    volume = float(np.einsum("ij,ij->", v[:, 0], normal)) / 6.0  # > 0: outward winding
    if abs(volume) < 1e-15:
        return None
    normal /= (length * np.sign(volume))[:, None]
    return np.column_stack([normal, np.einsum("ij,ij->i", normal, v[:, 0])])


def containment_sets(robot_collision: Any, ids: Sequence[int], frame: NDArray[np.intp],
                     covers: Sequence[SphereCover | None]
                     ) -> tuple[NDArray[np.intp], FloatArray, NDArray[np.bool_],
                                NDArray[np.bool_], NDArray[np.intp], FloatArray]:
    """What the self kernel's collision proof needs, per geometry ``ids[g]`` in chain frame
    ``frame[g]``: face planes ``(n, o)`` whose half-spaces meet inside its solid (a closed
    oriented mesh: its triangles' planes, :func:`_kernel_planes`; a box: its six faces; none
    otherwise), whether that solid is coal's (a box: a point strictly inside is a contact)
    or only bounded by triangles (a mesh), whether its surface is one piece, and points on
    its surface (its cover's), stacked with offsets ``h_start``, ``p_start``."""
    import coal

    objs = robot_collision.geom_model.geometryObjects
    joints = robot_collision.kinematics.joints
    planes: list[FloatArray] = []
    points: list[FloatArray] = []
    solid = np.zeros(len(ids), dtype=np.bool_)
    one_piece = np.zeros(len(ids), dtype=np.bool_)
    for g, gid in enumerate(ids):
        obj = objs[gid]
        f = int(frame[g])
        axis = None if f == 0 else joints[f - 1].axis_frame
        r0 = np.eye(3) if axis is None else np.asarray(axis)
        rot = np.asarray(obj.placement.rotation, dtype=np.float64)
        trans = np.asarray(obj.placement.translation, dtype=np.float64)
        geo = obj.geometry
        pl: FloatArray | None = None
        if isinstance(geo, coal.BVHModelBase) and geo.num_tris > 0:
            verts, tris = _mesh_arrays(geo)
            pl = _kernel_planes(verts, tris)
            one_piece[g] = _connected(len(verts), tris)
        elif isinstance(geo, coal.Box):
            h = np.asarray(geo.halfSide, dtype=np.float64)
            eye = np.eye(3)
            pl = np.vstack([np.column_stack([eye, h]), np.column_stack([-eye, h])])
            solid[g] = one_piece[g] = True
        if pl is None:
            planes.append(np.zeros((0, 4)))
        else:  # to the chain frame: n' = r0^T R n, o' = o + n·(R^T t)
            n_f = pl[:, :3] @ rot.T @ r0
            o_f = pl[:, 3] + pl[:, :3] @ (rot.T @ trans)
            planes.append(np.column_stack([n_f, o_f]))
        cover = covers[gid]
        pts = np.zeros((0, 3)) if cover is None else cover.points
        points.append(pts @ r0)  # cover points are in the joint frame: rows r0^T p
    h_start = np.r_[0, np.cumsum([len(p) for p in planes])].astype(np.intp)
    p_start = np.r_[0, np.cumsum([len(p) for p in points])].astype(np.intp)
    return (h_start, np.ascontiguousarray(np.vstack(planes)), solid, one_piece, p_start,
            np.ascontiguousarray(np.vstack(points)))


def geometry_balls(spheres: RobotSpheres) -> tuple[NDArray[np.intp], FloatArray, FloatArray]:
    """Per geometry of ``spheres``: its frame, and a ball (centre in that frame, radius) about
    the midpoint of its spheres' centres containing them all."""
    n_g = spheres.n_geometries
    b_frame = np.zeros(n_g, dtype=np.intp)
    b_local = np.zeros((n_g, 3))
    b_radius = np.zeros(n_g)
    for g, rows in enumerate(spheres.spheres_of):
        if not rows.size:
            continue
        c = spheres.local[rows]
        mid = 0.5 * (c.min(axis=0) + c.max(axis=0))
        b_frame[g] = spheres.frame[rows[0]]  # one geometry: one frame
        b_local[g] = mid
        b_radius[g] = float(np.max(np.linalg.norm(c - mid, axis=1) + spheres.radii[rows]))
    return b_frame, b_local, b_radius


def signed_distance(obj: SceneObject, points: FloatArray) -> tuple[FloatArray, bool]:
    """Signed distance (or a lower bound of it) of base-frame ``points`` ``(m, 3)`` to ``obj``.

    Returns
    -------
    distance : ndarray of shape (m,)
        Exact signed distance of a solid box, sphere or cylinder (negative inside); for a mesh,
        the signed distance of its bounding box (≤ the distance to its triangles).
    solid : bool
        Whether the value is the exact signed distance of a solid (usable as an upper bound).

    Raises
    ------
    ConfigError
        An object type without a distance here.
    """
    d = points - obj.pose.position
    rot = obj.pose.rotation
    # R^T (p - t) row-wise, by broadcasting (a BLAS product would spin OpenBLAS threads)
    local = d[:, 0, None] * rot[0][None, :]
    local += d[:, 1, None] * rot[1][None, :]
    local += d[:, 2, None] * rot[2][None, :]
    if isinstance(obj, Sphere):
        return np.sqrt(np.einsum("ij,ij->i", local, local)) - obj.radius, True
    if isinstance(obj, Cylinder):
        dr = np.hypot(local[:, 0], local[:, 1]) - obj.radius
        dz = np.abs(local[:, 2]) - 0.5 * obj.length
        return (np.minimum(np.maximum(dr, dz), 0.0)
                + np.hypot(np.maximum(dr, 0.0), np.maximum(dz, 0.0))), True
    if isinstance(obj, (Box, Mesh)):
        centre, half = obj.local_box()
        e = np.abs(local - centre) - half
        out = np.sqrt(np.einsum("ij,ij->i", pos := np.maximum(e, 0.0), pos))
        out += np.minimum(e.max(axis=1), 0.0)
        return out, isinstance(obj, Box)
    raise ConfigError(f"{obj.label}: no signed distance for {type(obj).__name__}")


class DistanceGrid:
    """Cell-wise bounds of the distance to a scene's obstacles (see the module notes).

    Parameters
    ----------
    scene : Scene
        The obstacles (base frame).
    reach : float
        Radius about the base origin that contains every query point (``inf``: no bound).
    d_max : float
        Cap of the stored distances in m (> 0): the largest lower bound the grid can certify.
    cell : float
        Side of a cell in m (> 0); grown when the grid would exceed :data:`MAX_CELLS`.

    Attributes
    ----------
    lower : ndarray of float32 of shape (nx + 2, ny + 2, nz + 2)
        Lower bounds of the distance to the obstacles over each cell (border layer included).
    upper : ndarray of float32, same shape, or None
        Upper bounds of the signed distance to the solid primitives (``None``: no solid).
    """

    def __init__(self, scene: Scene, *, reach: float, d_max: float,
                 cell: float = DEFAULT_CELL) -> None:
        if not (d_max > 0.0 and cell > 0.0):
            raise ConfigError(f"d_max and cell must be > 0, got {d_max}, {cell}")
        boxes = np.array([o.aabb() for o in scene.objects]).reshape(-1, 2, 3)
        lo = boxes[:, 0].min(axis=0) - d_max - cell
        hi = boxes[:, 1].max(axis=0) + d_max + cell
        if np.isfinite(reach):
            lo = np.maximum(lo, -reach - cell)
            hi = np.minimum(hi, reach + cell)
        hi = np.maximum(hi, lo + cell)
        ext = hi - lo
        if float(np.prod(np.ceil(ext / cell))) > MAX_CELLS:
            cell = float((np.prod(ext) / MAX_CELLS) ** (1.0 / 3.0)) * 1.01
        dims = np.maximum(np.ceil(ext / cell).astype(np.intp), 1)
        self.cell = float(cell)
        self.origin = lo
        self.dims = dims
        self.d_max = float(d_max)
        half_diag = 0.5 * np.sqrt(3.0) * self.cell
        # distances at the cell centres, capped at d_max (cells beyond every object's box + d_max
        # keep the cap, a valid lower bound there), accumulated in float32 inside the border
        # layer (the rounding, < 1e-7 m, is covered by the slack)
        shape = tuple(dims + 2)
        self.lower = np.full(shape, self.d_max, dtype=np.float32)  # border: beyond every box
        solid = np.full(shape, np.inf, dtype=np.float32)
        # per cell, the solid primitive of least signed distance at its centre (-1: none)
        index_type = np.int16 if len(scene.objects) < 2**15 else np.int32
        nearest = np.full(shape, -1, dtype=index_type)
        inner_lower = self.lower[1:-1, 1:-1, 1:-1]
        inner_solid = solid[1:-1, 1:-1, 1:-1]
        inner_nearest = nearest[1:-1, 1:-1, 1:-1]
        any_solid = False
        axes = [lo[a] + (np.arange(dims[a]) + 0.5) * self.cell for a in range(3)]
        for k, (obj, bb) in enumerate(zip(scene.objects, boxes, strict=True)):
            i0 = np.clip(np.floor((bb[0] - d_max - lo) / self.cell).astype(np.intp), 0, dims)
            i1 = np.clip(np.ceil((bb[1] + d_max - lo) / self.cell).astype(np.intp) + 1, 0, dims)
            if np.any(i1 <= i0):
                continue
            sub = [axes[a][i0[a]:i1[a]] for a in range(3)]
            pts = np.stack(np.meshgrid(*sub, indexing="ij"), axis=-1).reshape(-1, 3)
            d, is_solid = signed_distance(obj, pts)
            d32 = d.reshape(tuple(i1 - i0)).astype(np.float32)
            sl = tuple(slice(int(i0[a]), int(i1[a])) for a in range(3))
            np.minimum(inner_lower[sl], d32, out=inner_lower[sl])
            if is_solid:
                any_solid = True
                view, nview = inner_solid[sl], inner_nearest[sl]
                closer = d32 < view
                view[closer] = d32[closer]
                nview[closer] = k
        inner_lower -= np.float32(half_diag + _GRID_SLACK)
        self.upper: NDArray[np.float32] | None = None
        self.nearest: NDArray[np.integer[Any]] | None = None
        if any_solid:
            inner_solid += np.float32(half_diag + _GRID_SLACK)
            self.upper = solid
            self.nearest = nearest
        self.objects = scene.objects
        self.half_diag = half_diag
        self._strides = np.array([shape[1] * shape[2], shape[2], 1], dtype=np.intp)
        self._inv = 1.0 / self.cell
        self._shift = 1.0 - self.origin * self._inv  # index = floor(x / h - lo / h + 1)
        self._top = (dims + 1).astype(np.float64)

    @property
    def nbytes(self) -> int:
        """Memory of the grids in bytes."""
        return int(self.lower.nbytes + sum(0 if a is None else a.nbytes
                                           for a in (self.upper, self.nearest)))

    def inside(self, x: FloatArray, margin: float) -> NDArray[np.bool_]:
        """Flags ``(P, n)``: ``True`` only where point ``x[i, :, j]`` of ``x`` ``(P, 3, n)``
        lies more than ``margin`` inside a solid primitive.

        Proven either by the cell's upper bound, or by the exact signed distance to the cell's
        nearest solid (points whose cell cannot hold an inside point are not evaluated).
        """
        out = np.zeros((x.shape[0], x.shape[2]), dtype=bool)
        if self.upper is None or self.nearest is None or out.size == 0:
            return out
        flat = self._flat(x)
        up = self.upper.ravel()[flat]
        out = up < -margin
        # a point inside a solid has sd < 0, so its cell centre sd < half_diag: upper < 2 hd
        maybe = ~out & (up < 2.0 * self.half_diag + 2.0 * _GRID_SLACK)
        ii, jj = np.nonzero(maybe)
        if ii.size == 0:
            return out
        obj = self.nearest.ravel()[flat[ii, jj]].astype(np.intp)
        pts = x[ii, :, jj]  # (m, 3)
        sd = np.full(ii.size, np.inf)
        for k in np.unique(obj).tolist():
            if k < 0:
                continue
            sel = obj == k
            sd[sel] = signed_distance(self.objects[k], pts[sel])[0]
        out[ii[sd < -margin], jj[sd < -margin]] = True
        return out

    def _flat(self, x: FloatArray) -> NDArray[np.intp]:
        """Flat cell indices of points ``x`` ``(P, 3, n)`` (clipped into the border)."""
        idx = np.zeros((x.shape[0], x.shape[2]), dtype=np.intp)
        for a in range(3):
            f = x[:, a] * self._inv
            f += self._shift[a]
            np.clip(f, 0.0, self._top[a], out=f)
            ia = f.astype(np.intp)
            if self._strides[a] != 1:
                ia *= self._strides[a]
            idx += ia
        return idx

    def lower_bound(self, x: FloatArray) -> NDArray[np.float32]:
        """Lower bounds ``(P, n)`` of the distance to the obstacles at points ``(P, 3, n)``."""
        return self.lower.ravel()[self._flat(x)]

    def upper_bound(self, x: FloatArray) -> NDArray[np.float32]:
        """Upper bounds ``(P, n)`` of the signed distance to the solids (``inf``: none)."""
        if self.upper is None:
            return np.full((x.shape[0], x.shape[2]), np.inf, dtype=np.float32)
        return self.upper.ravel()[self._flat(x)]


class SphereWorldFilter:
    """Three-way sphere test of configurations against a scene (see the module notes).

    Parameters
    ----------
    spheres : RobotSpheres or callable returning RobotSpheres or None
        The robot's movable covers, or a function computing them (called once, on first use:
        :func:`movable_spheres` costs ~1 CPU s for panda7, which a short query should not pay).
        ``None`` from it: no sphere test (:attr:`available` is ``False``).
    scene : Scene
        The obstacles (base frame); every object type needs a :func:`signed_distance`.
    margin : float
        Clearance in m (≥ 0) both tests keep from the bounds.
    cell : float
        Grid cell side in m.
    robot_collision : PinocchioCollision, optional
        The collision model the covers are of (movable geometries, in order): with the
        compiled kernels, the undecided configurations get a (geometry, object) test
        (balls, separating planes) that can prove them free.

    The grid is built on the first call (a scene that is never checked costs nothing).
    """

    def __init__(self, spheres: RobotSpheres | Callable[[], RobotSpheres | None], scene: Scene,
                 *, margin: float, cell: float = DEFAULT_CELL,
                 robot_collision: Any = None) -> None:
        for obj in scene.objects:
            if not isinstance(obj, (Box, Sphere, Cylinder, Mesh)):
                raise ConfigError(f"{obj.label}: no signed distance for {type(obj).__name__}")
        self._provider = spheres
        self._spheres: RobotSpheres | None = None
        self._resolved = False
        self.scene = scene
        self.margin = float(margin)
        self.cell = float(cell)
        self._grid: DistanceGrid | None = None
        self._collision = robot_collision

    @property
    def available(self) -> bool:
        """Whether the robot has a sphere cover (computes it on first use)."""
        return self._cover() is not None

    def _cover(self) -> RobotSpheres | None:
        if not self._resolved:
            prov = self._provider
            self._spheres = prov if isinstance(prov, RobotSpheres) else prov()
            if self._spheres is not None:
                self._need = (self._spheres.radii + self.margin).astype(np.float32)[:, None]
            self._resolved = True
        return self._spheres

    @property
    def spheres(self) -> RobotSpheres:
        """The robot's movable covers.

        Raises
        ------
        ConfigError
            The robot has none (see :attr:`available`).
        """
        cover = self._cover()
        if cover is None:
            raise ConfigError("this robot has no sphere cover (a geometry without one)")
        return cover

    @property
    def has_grid(self) -> bool:
        """Whether the scene's grid has been built."""
        return self._grid is not None

    @property
    def grid(self) -> DistanceGrid:
        """The scene's distance grid (built on first use)."""
        if self._grid is None:
            d_max = float(self.spheres.radii.max(initial=0.0)) + self.margin + 2.0 * self.cell
            self._grid = DistanceGrid(self.scene, reach=self.spheres.reach, d_max=d_max,
                                      cell=self.cell)
        return self._grid

    def _kernel_args(self) -> tuple[Any, ...] | None:
        """The compiled world kernel and its arguments after ``q`` (``None``: no kernel)."""
        if not hasattr(self, "_kargs"):
            kern = sphere_kernels()
            self._kargs: tuple[Any, ...] | None = None
            if kern is not None:
                sp, grid = self.spheres, self.grid
                kinds, rots, poss, pars = [], [], [], []
                for obj in self.scene.objects:
                    par = np.zeros(6)
                    if isinstance(obj, Sphere):
                        kind = kern.KIND_SPHERE
                        par[0] = obj.radius
                    elif isinstance(obj, Cylinder):
                        kind = kern.KIND_CYLINDER
                        par[:2] = obj.radius, 0.5 * obj.length
                    else:  # a box (a mesh is never a cell's nearest solid)
                        kind = kern.KIND_BOX
                        centre, half = obj.local_box()
                        par[:3], par[3:] = centre, half
                    kinds.append(kind)
                    rots.append(obj.pose.rotation)
                    poss.append(obj.pose.position)
                    pars.append(par)
                no_upper = grid.upper is None or grid.nearest is None
                f32, i16 = np.zeros(0, dtype=np.float32), np.zeros(0, dtype=np.int16)
                self._kargs = (
                    kern.world_classify, *sp.chain_arrays, sp.frame,
                    np.ascontiguousarray(sp.local), sp.radii + self.margin, sp.geometry,
                    sp.points_frame, np.ascontiguousarray(sp.points_local).reshape(-1, 3),
                    grid.lower.ravel(), f32 if no_upper else grid.upper.ravel(),  # type: ignore[union-attr]
                    i16 if no_upper else grid.nearest.ravel(),  # type: ignore[union-attr]
                    grid._inv, grid._shift, grid._top, grid._strides, self.margin,
                    2.0 * grid.half_diag + 2.0 * _GRID_SLACK,
                    np.array(kinds, dtype=np.intp),
                    np.ascontiguousarray(np.array(rots, dtype=np.float64).reshape(-1, 3, 3)),
                    np.ascontiguousarray(np.array(poss, dtype=np.float64).reshape(-1, 3)),
                    np.array(pars, dtype=np.float64).reshape(-1, 6))
        return self._kargs

    def _pair_kernel_args(self) -> tuple[Any, ...]:
        """The compiled (geometry, object) kernel and its arguments (after the grid's)."""
        if not hasattr(self, "_pkargs"):
            kern = sphere_kernels()
            sp = self.spheres
            collision = self._collision
            assert kern is not None and collision is not None
            b_frame, b_local, b_radius = geometry_balls(sp)
            ids = [i for i, g in enumerate(collision.geom_model.geometryObjects)
                   if int(g.parentJoint) != 0]
            args = self._kernel_args()
            assert args is not None
            self._pkargs = (kern.world_pairs, *sp.chain_arrays, b_frame, b_local, b_radius,
                            *support_sets(collision, ids, b_frame), self.margin, *args[-4:])
        return self._pkargs

    def _kernel_classify(self, q: FloatArray) -> tuple[NDArray[np.int8], NDArray[np.bool_],
                                                       NDArray[np.bool_] | None] | None:
        """From the compiled kernels (``None``: no kernel): codes ``(n,)`` (0 free, 1 surely
        colliding, 2 undecided), per-geometry near flags ``(n, G)``, and for the undecided
        rows (in order) the (geometry, object) near flags ``(m, G, W)`` (``None``: not
        computed, too large or no robot collision model given); an undecided row whose every
        (geometry, object) pair is proven apart is free (code 0)."""
        args = self._kernel_args()
        if args is None:
            return None
        qc, cq, sq = _trig(q)
        near = np.zeros((q.shape[0], self.spheres.n_geometries), dtype=np.bool_)
        code = args[0](qc, cq, sq, *args[1:], near)
        if self._collision is None:
            return code, near, None
        idx = np.flatnonzero(code == 2)
        n_w = len(self.scene.objects)
        if idx.size * near.shape[1] * n_w > MAX_PAIR_CELLS:
            return code, near, None
        pargs = self._pair_kernel_args()
        pair_near = np.empty((idx.size, near.shape[1], n_w), dtype=np.bool_)
        some = pargs[0](qc[idx], cq[idx], sq[idx], *pargs[1:], np.ascontiguousarray(near[idx]),
                        pair_near)
        code[idx[~some]] = 0
        return code, near, pair_near[some]

    def classify(self, q: FloatArray) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """``(maybe, sure)`` flags ``(n,)`` for one chunk ``q`` of shape ``(n, dof)``.

        ``maybe`` is ``False`` only where the configuration is certainly free; ``sure`` is
        ``True`` only where it is certainly in collision (``sure`` implies ``maybe``).
        """
        n = q.shape[0]
        sure = np.zeros(n, dtype=bool)
        if n == 0 or not self.scene.objects:
            return np.zeros(n, dtype=bool), sure
        if not self.available:
            return np.ones(n, dtype=bool), sure
        got = self._kernel_classify(q)
        if got is not None:
            return got[0] != 0, got[0] == 1
        grid = self.grid
        x = self.spheres.place_spheres(q)
        maybe: NDArray[np.bool_] = np.any(grid.lower_bound(x) <= self._need, axis=0)
        if grid.upper is not None and self.spheres.n_points and maybe.any():
            idx = np.flatnonzero(maybe)
            p = self.spheres.place_points(q[idx])
            sure[idx] = np.any(grid.inside(p, self.margin), axis=0)
        return maybe, sure

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n,)``: ``False`` only where certainly free."""
        return self.classify(q)[0]

    def classify_geometries(self, q: FloatArray
                            ) -> tuple[NDArray[np.intp], NDArray[np.bool_], NDArray[np.bool_]]:
        """``(undecided, near, sure)`` of one chunk ``q`` ``(n, dof)``.

        ``sure`` ``(n,)`` as in :meth:`classify`; ``undecided`` the rows neither proven free nor
        proven in collision, and ``near[g, j]`` ``(G, len(undecided))`` is ``False`` only where
        movable geometry ``g`` (in the order given to :class:`RobotSpheres`) is certainly apart
        from every object at configuration ``undecided[j]``.
        """
        n = q.shape[0]
        sp = self.spheres
        sure = np.zeros(n, dtype=bool)
        if n == 0 or not self.scene.objects:
            return np.zeros(0, dtype=np.intp), np.zeros((sp.n_geometries, 0), dtype=bool), sure
        got = self._kernel_classify(q)
        if got is not None:
            code, near_k, _ = got
            idx = np.flatnonzero(code == 2)
            return idx, np.ascontiguousarray(near_k[idx].T), code == 1
        return self._numpy_geometries(q)

    def classify_entries(self, q: FloatArray
                         ) -> tuple[NDArray[np.intp], NDArray[np.bool_], NDArray[np.bool_] | None,
                                    NDArray[np.bool_]]:
        """``(undecided, near, pair_near, sure)``: :meth:`classify_geometries`, and when the
        compiled kernels run, ``pair_near[j, g, w]`` ``(len(undecided), G, W)``, ``False``
        only where geometry ``g`` is certainly apart from object ``w`` at configuration
        ``undecided[j]`` (``None`` otherwise)."""
        n = q.shape[0]
        if n and self.scene.objects and self.available:
            got = self._kernel_classify(q)
            if got is not None:
                code, near_k, pair_near = got
                idx = np.flatnonzero(code == 2)
                return idx, np.ascontiguousarray(near_k[idx].T), pair_near, code == 1
        idx, near, sure = self.classify_geometries(q)
        return idx, near, None, sure

    def _numpy_geometries(self, q: FloatArray
                          ) -> tuple[NDArray[np.intp], NDArray[np.bool_], NDArray[np.bool_]]:
        """:meth:`classify_geometries` by numpy."""
        n = q.shape[0]
        sp = self.spheres
        sure = np.zeros(n, dtype=bool)
        grid = self.grid
        near_s = grid.lower_bound(sp.place_spheres(q)) <= self._need
        idx = np.flatnonzero(near_s.any(axis=0))
        if grid.upper is not None and sp.n_points and idx.size:
            p = sp.place_points(q[idx])
            hit = np.any(grid.inside(p, self.margin), axis=0)
            sure[idx[hit]] = True
            idx = idx[~hit]
        sub = near_s[:, idx]
        near = np.zeros((sp.n_geometries, idx.size), dtype=bool)
        for g, rows in enumerate(sp.spheres_of):
            if rows.size:
                np.any(sub[rows], axis=0, out=near[g])
        return idx, near, sure


class SphereFirstFilter:
    """The sphere test, then an optional conservative filter on what it leaves undecided.

    Parameters
    ----------
    spheres : SphereWorldFilter
        The first, three-way test.
    then : object with ``maybe_colliding(q)``, optional
        A second conservative filter (the world's capsule/box filter), run only on the
        configurations the spheres leave undecided.
    """

    def __init__(self, spheres: SphereWorldFilter, then: Any = None, *,
                 grid_after: int = GRID_AFTER) -> None:
        self.spheres = spheres
        self.then = then
        self.grid_after = int(grid_after)
        self._seen = 0

    def _spheres_due(self, n: int) -> bool:
        """Whether the sphere test runs on this chunk of ``n`` configurations: once the grid
        exists, or once :attr:`grid_after` configurations have been checked (before that the
        second filter alone answers: a query that checks a few thousand configurations does
        not pay for the scene's grid)."""
        if self.then is None:
            return True
        if not self.spheres.has_grid:
            self._seen += n
            if self._seen <= self.grid_after:
                return False
        return self.spheres.available

    def classify(self, q: FloatArray) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """``(maybe, sure)`` flags ``(n,)`` (see :meth:`SphereWorldFilter.classify`)."""
        if not self._spheres_due(q.shape[0]):
            return self.then.maybe_colliding(q), np.zeros(q.shape[0], dtype=bool)
        maybe, sure = self.spheres.classify(q)
        if self.then is not None:
            idx = np.flatnonzero(maybe & ~sure)
            if idx.size:
                maybe[idx] = self.then.maybe_colliding(q[idx])
        return maybe, sure

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n,)``: ``False`` only where certainly free."""
        maybe, sure = self.classify(q)
        return maybe | sure

    def pair_candidates(self, q: FloatArray
                        ) -> tuple[NDArray[np.bool_], NDArray[np.intp], NDArray[np.intp]] | None:
        """``(sure, rows, pairs)`` of one chunk: the configurations the spheres prove in
        collision, and for the undecided ones the (configuration, pair) entries of the second
        filter whose robot geometry the spheres do not prove apart (``None`` without a second
        filter that names pairs)."""
        names = getattr(self.then, "pair_candidates", None)
        if names is None:
            return None
        if not self._spheres_due(q.shape[0]):
            got: tuple[NDArray[np.bool_], NDArray[np.intp], NDArray[np.intp]] | None = names(q)
            return got
        idx, near, pair_near, sure = self.spheres.classify_entries(q)
        empty = np.zeros(0, dtype=np.intp)
        if idx.size == 0:
            return sure, empty, empty
        n_w = len(self.spheres.scene.objects)
        if pair_near is not None:  # the kernels' pairs (the capsules prune nothing after them)
            jj, gg, ww = np.nonzero(pair_near)
            return sure, idx[jj], gg * n_w + ww
        got = names(q[idx])
        if got is None:
            return None
        _, rows, pairs = got
        keep = near[pairs // n_w, rows]
        return sure, idx[rows[keep]], pairs[keep]


class SphereSelfFilter:
    """Sphere-first self-collision: the checked pairs' sphere covers (then, compiled, planes and
    contact proofs) before coal.

    For every checked pair ``(a, b)`` of a collision model, pair ``k`` is *apart* at a
    configuration when every sphere ``(x_i, r_i)`` of ``a``'s cover and ``(x_j, r_j)`` of
    ``b``'s satisfy ``|x_i - x_j| > r_i + r_j + margin`` (the unions, hence the geometries they
    contain, are apart). With the compiled kernel, separating planes then prove more pairs
    apart and surface points prove configurations in contact (see the module notes). The
    (configuration, pair) entries left near go to coal (on the numpy path after the capsule
    filter's segment test, :meth:`~tango_planner.robots.collision.CapsuleFilter.entries_near`);
    a pair in contact is never dropped and a contact is never invented, so the answer is the
    exact checker's.

    Parameters
    ----------
    robot_collision : PinocchioCollision
        The self-collision model (its chain, geometry and pairs); its covers are computed on
        the first sphere test (:func:`geometry_covers`, cached on it).
    then : CapsuleFilter or None
        The capsule filter: answers alone until :attr:`spheres_after` configurations have been
        checked, then tests the entries the spheres leave near.
    margin : float
        Clearance in m (≥ 0).
    spheres_after : int
        Configurations answered by ``then`` alone before the covers are computed (a short
        query does not pay ~0.4 CPU s for them); 0: from the first call.
    """

    def __init__(self, robot_collision: Any, then: Any, *, margin: float,
                 spheres_after: int = GRID_AFTER) -> None:
        self._collision = robot_collision
        self.then = then
        self.margin = float(margin)
        self.spheres_after = int(spheres_after)
        self._seen = 0
        self._resolved = False
        self._spheres: RobotSpheres | None = None
        self._pair_ids = [(int(p.first), int(p.second))
                          for p in robot_collision.geom_model.collisionPairs]
        self._ids = list(dict.fromkeys(g for ids in self._pair_ids for g in ids))
        self.n_pairs = len(self._pair_ids)

    def _cover(self) -> RobotSpheres | None:
        """The covers of the paired geometries and the sphere-pair tables (once)."""
        if not self._resolved:
            self._resolved = True
            sp = _chain_spheres(self._collision, self._ids)
            if sp is not None:
                pos = {g: i for i, g in enumerate(self._ids)}
                si, sj, kk = [], [], []
                for k, (a, b) in enumerate(self._pair_ids):
                    for i in sp.spheres_of[pos[a]].tolist():
                        for j in sp.spheres_of[pos[b]].tolist():
                            si.append(i)
                            sj.append(j)
                            kk.append(k)
                #: sphere rows of each sphere pair, and its checked pair (sorted by pair)
                self.sphere_i = np.array(si, dtype=np.intp)
                self.sphere_j = np.array(sj, dtype=np.intp)
                self.sphere_pair = np.array(kk, dtype=np.intp)
                need = sp.radii[self.sphere_i] + sp.radii[self.sphere_j] + self.margin
                self._need2 = need * need
                self._starts = np.flatnonzero(np.r_[True, self.sphere_pair[1:]
                                                    != self.sphere_pair[:-1]])
                # every pair has spheres on both sides (covers are non-empty)
                self._spheres = sp
                self._kargs = self._kernel_args(sp, pos)
        return self._spheres

    def _kernel_args(self, sp: RobotSpheres, pos: dict[int, int]) -> tuple[Any, ...] | None:
        """The compiled self kernel and its arguments after ``q`` (``None``: no kernel): per
        geometry a ball about the midpoint of its spheres' centres containing them all (a
        cull before the pair's sphere pairs)."""
        kern = sphere_kernels()
        if kern is None:
            return None
        b_frame, b_local, b_radius = geometry_balls(sp)
        pair_a = np.array([pos[a] for a, _ in self._pair_ids], dtype=np.intp)
        pair_b = np.array([pos[b] for _, b in self._pair_ids], dtype=np.intp)
        bound = b_radius[pair_a] + b_radius[pair_b] + self.margin
        start = np.r_[self._starts, self.sphere_pair.size].astype(np.intp)
        seg_start, seg_dir, v_start, v_local = support_sets(self._collision, self._ids,
                                                            b_frame)
        contain = containment_sets(self._collision, self._ids, b_frame,
                                   geometry_covers(self._collision))
        return (kern.self_near, *sp.chain_arrays, sp.frame, np.ascontiguousarray(sp.local),
                b_frame, b_local, pair_a, pair_b, bound * bound, start,
                self.sphere_i, self.sphere_j, self._need2, seg_start, seg_dir, v_start,
                v_local, self.margin, b_radius, *contain)

    def _kernel_near(self, q: FloatArray) -> NDArray[np.bool_] | None:
        """Near flags ``(n, n_pairs)`` from the compiled kernel (``None``: no kernel)."""
        got = self._kernel_classify(q)
        return None if got is None else got[0]

    def _kernel_classify(self, q: FloatArray
                         ) -> tuple[NDArray[np.bool_], NDArray[np.bool_]] | None:
        """Near flags ``(n, n_pairs)`` and surely-colliding rows ``(n,)`` from the compiled
        kernel (``None``: no kernel); a sure row's flags are all ``False``."""
        args = getattr(self, "_kargs", None)
        if args is None:
            return None
        near = np.empty((q.shape[0], self.n_pairs), dtype=np.bool_)
        sure = np.zeros(q.shape[0], dtype=np.bool_)
        args[0](*_trig(q), *args[1:], near, sure)
        return near, sure


    @property
    def available(self) -> bool:
        """Whether every paired geometry has a cover (computes them on first use)."""
        return self._cover() is not None

    @property
    def spheres(self) -> RobotSpheres:
        """The covers of the paired geometries (in order of first appearance in the pairs).

        Raises
        ------
        ConfigError
            Some geometry has none (see :attr:`available`).
        """
        cover = self._cover()
        if cover is None:
            raise ConfigError("this robot has no sphere cover (a geometry without one)")
        return cover

    def _due(self, n: int) -> bool:
        if not self._resolved and self.then is not None:
            self._seen += n
            if self._seen <= self.spheres_after:
                return False
        return self.available

    def near_pairs(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n_pairs, n)``: ``False`` only where pair ``k`` is certainly apart at
        configuration ``q[j]`` by the spheres (``q`` of shape ``(n, dof)``).

        Raises
        ------
        ConfigError
            No cover (see :attr:`available`).
        """
        sp = self.spheres
        near_k = self._kernel_near(q)
        if near_k is not None:
            return near_k.T
        x = sp.place_spheres(q)
        xi, xj = x[self.sphere_i], x[self.sphere_j]
        d2 = (xi[:, 0] - xj[:, 0]) ** 2
        d2 += (xi[:, 1] - xj[:, 1]) ** 2
        d2 += (xi[:, 2] - xj[:, 2]) ** 2
        near = d2 <= self._need2[:, None]
        out: NDArray[np.bool_] = np.logical_or.reduceat(near, self._starts, axis=0)
        return out

    def pair_candidates(self, q: FloatArray
                        ) -> tuple[NDArray[np.bool_], NDArray[np.intp], NDArray[np.intp]] | None:
        """``(sure, rows, pairs)`` of one chunk ``q`` ``(n, dof)``: the configurations proven
        in collision (by the compiled kernel's surface points; none on the numpy path), and the
        (configuration, pair index in ``geom_model.collisionPairs``) entries that neither the
        spheres, the separating planes nor the capsules prove apart (``None``: no filter can
        name pairs for this batch)."""
        n = q.shape[0]
        if not self._due(n):
            got: tuple[NDArray[np.bool_], NDArray[np.intp], NDArray[np.intp]] | None = (
                None if self.then is None else self.then.pair_candidates(q))
            return got
        got_k = self._kernel_classify(q)
        if got_k is not None:  # the capsules prune nothing after the separating planes
            bb, kk = np.nonzero(got_k[0])
            return got_k[1], bb, kk
        kk, bb = np.nonzero(self.near_pairs(q))
        if self.then is not None and kk.size:
            keep = self.then.entries_near(q, bb, kk)
            kk, bb = kk[keep], bb[keep]
        return np.zeros(n, dtype=bool), bb, kk

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n,)``: ``False`` only where every checked pair is certainly apart (a
        configuration proven in collision is ``True``)."""
        got = self.pair_candidates(q)
        if got is None:
            return np.ones(q.shape[0], dtype=bool)
        out = got[0].copy()
        out[got[1]] = True
        return out
