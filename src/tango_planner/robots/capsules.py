"""Bounding capsules of collision geometries, and the broadcast placement of points on a chain.

Shared by the capsule pre-filters (:mod:`tango_planner.robots.collision`,
:mod:`tango_planner.robots.world`) and the sphere covers (:mod:`tango_planner.robots.spheres`),
which is why it is a module of its own below both.

A capsule is fitted to a geometry's points along their principal axis, its half-length chosen
on a grid for the least volume; its radius is the exact largest distance of the points to the
segment, so it contains every point (and, being convex, their hull) whatever the fit's quality.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["CAPSULE_FITS", "Capsule", "bounding_capsule"]

FloatArray = NDArray[np.float64]
#: Capsule half-lengths tried per geometry, as fractions of its half-extent along its main axis.
_N_HALF_LENGTHS = 25


@dataclass(frozen=True)
class Capsule:
    """A capsule: points within ``radius`` of the segment ``a``–``b`` (m, in a joint frame).

    Attributes
    ----------
    a, b : ndarray of shape (3,)
        Segment end points (``a == b`` for a sphere).
    radius : float
        Radius in m (≥ 0).
    """

    a: FloatArray
    b: FloatArray
    radius: float


def _point_segment_radius(points: FloatArray, a: FloatArray, b: FloatArray) -> float:
    d = b - a
    length2 = float(d @ d)
    w = points - a
    t = np.clip(w @ d / length2, 0.0, 1.0) if length2 > 0 else np.zeros(len(points))
    return float(np.sqrt(np.max(np.sum((w - t[:, None] * d) ** 2, axis=1))))


def _fit_capsule(points: FloatArray) -> Capsule:
    """Small-volume capsule containing ``points`` (axis: principal axis; grid over half-length).

    The radius is the exact maximum distance of the points to the chosen segment, so the capsule
    contains every point whatever the quality of the fit.
    """
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    if len(points) < 2 or np.allclose(lo, hi):
        return Capsule(centre, centre.copy(), _point_segment_radius(points, centre, centre))
    _, _, vt = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)
    u = vt[0]
    s = (points - centre) @ u
    centre = centre + 0.5 * (s.max() + s.min()) * u
    half_extent = 0.5 * float(s.max() - s.min())
    best: tuple[float, Capsule] | None = None
    for h in np.linspace(0.0, half_extent, _N_HALF_LENGTHS):
        a, b = centre - h * u, centre + h * u
        r = _point_segment_radius(points, a, b)
        volume = np.pi * r * r * 2.0 * h + 4.0 / 3.0 * np.pi * r**3
        if best is None or volume < best[0]:
            best = (volume, Capsule(a, b, r))
    assert best is not None
    return best[1]


def _points_capsule(points: Any) -> Capsule | None:
    pts = np.asarray(points, dtype=np.float64)
    return _fit_capsule(pts.reshape(-1, 3)) if pts.size else None


def _box_capsule(g: Any) -> Capsule:
    h = np.asarray(g.halfSide, dtype=np.float64)
    return _fit_capsule(np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
                        * h)


def _axis_capsule(g: Any) -> Capsule:
    # a cylinder / cone of radius r lies inside the capsule of radius r on its axis segment
    e = np.array([0.0, 0.0, float(g.halfLength)])
    return Capsule(-e, e, float(g.radius))


def _ball_capsule(radius: float) -> Capsule:
    return Capsule(np.zeros(3), np.zeros(3), float(radius))


#: How each coal geometry kind is enclosed, in its own frame: (coal class name, fit), tried in
#: order (the first base class that matches wins); the one dispatch on coal geometry types.
CAPSULE_FITS: tuple[tuple[str, Callable[[Any], Capsule | None]], ...] = (
    ("BVHModelBase", lambda g: _points_capsule(g.vertices())),
    ("ConvexBase", lambda g: _points_capsule(g.points())),
    ("Box", _box_capsule),
    ("Sphere", lambda g: _ball_capsule(g.radius)),
    ("Capsule", _axis_capsule),
    ("Cylinder", _axis_capsule),
    ("Cone", _axis_capsule),
    ("Ellipsoid", lambda g: _ball_capsule(float(np.max(g.radii)))),
)


def bounding_capsule(geometry_object: Any) -> Capsule | None:
    """A capsule containing a pinocchio ``GeometryObject``, in its parent joint's frame.

    Supports the coal geometry kinds of :data:`CAPSULE_FITS` (meshes ``BVHModel*``, convex
    meshes, boxes, spheres, capsules, cylinders, cones and ellipsoids); returns ``None`` for
    anything else (such pairs are never skipped).
    """
    import coal

    g = geometry_object.geometry
    local: Capsule | None = None
    for kind, fit in CAPSULE_FITS:
        if isinstance(g, getattr(coal, kind)):
            local = fit(g)
            break
    if local is None:
        return None
    placement = geometry_object.placement
    rot = np.asarray(placement.rotation)
    trans = np.asarray(placement.translation)
    return Capsule(rot @ local.a + trans, rot @ local.b + trans, local.radius)



def _rotate_row(local: FloatArray, row: Sequence[Any], n: int) -> FloatArray:
    """``local @ row`` for the rows ``local`` ``(k, 3)`` and one rotation row ``row`` (three
    entries, each ``(n,)`` or a constant): shape ``(k, n)``."""
    out: FloatArray | None = None
    for c in range(3):
        coef = row[c]
        if isinstance(coef, float) and coef == 0.0:
            continue
        term = local[:, c, None] * (coef if isinstance(coef, float) else coef[None, :])
        if out is None:
            out = np.broadcast_to(term, (local.shape[0], n)).copy() if term.shape[1] != n \
                else term
        else:
            out += term
    return np.zeros((local.shape[0], n)) if out is None else out
