"""A map seen in a query scene: which regions the scene touches, and what is left of them.

A map's regions, graph and density do not depend on the scene (a robot-only map), or were built
for one scene (a map built with ``--scene``). A query may name another scene; this module makes
the *view* of the map in that scene, a value the planner plans on like a map:

1. **Index** (:class:`RegionSamples`, once per map, seeded): ``K`` uniform samples per region
   (rejection from the region's exact bounding box, :func:`~tango_planner.regions.certify.
   sample_uniform`).
2. **Touched regions**: the samples are checked against the scene with the batched world
   collision of the scene's robot (:meth:`Robot.with_scene <tango_planner.robots.Robot.
   with_scene>`: world objects and attached shapes). A region with a colliding sample is
   touched.
3. **Cut**: each touched region gets the IRIS separating planes of its colliding samples
   (:func:`~tango_planner.regions.iris.separating_hyperplanes`, closed form: the plane through
   the nearest colliding sample tangent to the region's ellipsoid level set, repeated until
   every colliding sample is excluded), so the ellipsoid's centre side is kept; the ellipsoid
   is scaled down to fit, the seed moves to the centre if it was cut off. A region whose
   ellipsoid centre collides is dropped (inactive, no edges).
4. **Edges** of cut regions only: an edge keeps its intersection's Chebyshev ball, shrunk to the
   new planes, when that ball still has radius ≥ ``min_edge_radius`` (closed form; the radius
   stored is then a lower bound of the intersection's Chebyshev radius); otherwise its
   edge is dropped (or, with ``edge_lps=True``, its Chebyshev LP is solved again,
   :func:`~tango_planner.graph.edges.edges_to`). The closed-form witnesses are the old centre and
   the free samples of both regions. Cutting only shrinks regions, so no new edge can appear.

**Certificates**: the untouched regions keep their certificate (no sample touched the scene,
and the scene only adds obstacles); the cut regions are **not certified** for the scene
(:attr:`SceneView.certified_regions` lists the others): ``K`` samples cannot prove a cut region
free. The planner therefore verifies every returned path densely against the query scene (as it
always does), repairs what fails, and the RRT-Connect fallback (with the scene's validity)
covers the rest.
"""

from __future__ import annotations

import threading
import time
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass, field
from dataclasses import replace as dc_replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import as_generator
from tango_planner.errors import ConfigError, SolverError
from tango_planner.graph.edges import edges_to
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.mapping.cspace_map import CSpaceMap, _check_options, _check_regions
from tango_planner.metrics.safety import SafeSet
from tango_planner.regions.certify import sample_uniform
from tango_planner.regions.iris import ObstacleData, Region, separating_hyperplanes
from tango_planner.regions.polytope import Ellipsoid, Polytope
from tango_planner.robots.robot import Robot
from tango_planner.scenes.scene import Scene

__all__ = ["DEFAULT_SAMPLES_PER_REGION", "RegionSamples", "SceneMap", "SceneView",
           "SceneViewCache", "cut_graph", "scene_view"]

FloatArray = NDArray[np.float64]
#: Samples per region of the scene index.
DEFAULT_SAMPLES_PER_REGION = 32
#: Views kept per session (least recently used dropped first).
DEFAULT_VIEW_CACHE = 8


@dataclass(frozen=True, eq=False)
class RegionSamples:
    """``K`` uniform samples in every region of a map (the scene index; read-only).

    Attributes
    ----------
    points : ndarray of shape (n_regions · K, dof)
        Samples, region by region.
    owner : ndarray of int64, shape (n_regions · K,)
        The region of each sample.
    k : int
        Samples per region.
    build_s : float
        Wall time to draw them, s.
    """

    points: FloatArray
    owner: NDArray[np.int64]
    k: int
    build_s: float = 0.0

    @classmethod
    def build(cls, cspace_map: CSpaceMap, k: int = DEFAULT_SAMPLES_PER_REGION,
              rng: Any = 0) -> RegionSamples:
        """Draw ``k`` samples in each region (seeded by ``rng``).

        Raises
        ------
        ConfigError
            ``k`` below 1.
        """
        if isinstance(k, bool) or not isinstance(k, int) or k < 1:
            raise ConfigError(f"scene index: samples per region must be an integer >= 1, got "
                              f"{k!r}")
        t0 = time.perf_counter()
        gen = as_generator(rng)
        dof = cspace_map.robot.dof
        pts = [sample_uniform(r.polytope, k, gen, box=(r.box_lower, r.box_upper))
               for r in cspace_map.regions]
        points = np.vstack(pts) if pts else np.zeros((0, dof))
        owner = np.repeat(np.arange(len(pts), dtype=np.int64), k)
        points.setflags(write=False)
        owner.setflags(write=False)
        return cls(points, owner, k, time.perf_counter() - t0)


@dataclass(frozen=True, eq=False)
class SceneMap(CSpaceMap):
    """A :class:`~tango_planner.mapping.cspace_map.CSpaceMap` seen in a query scene (what
    :func:`scene_view` returns inside its :class:`SceneView`): the scene's robot and safe set,
    the cut regions and their graph. Unlike a built map its graph may have dropped regions, and
    its cut regions carry their build certificate, which does not hold for the scene (see
    :attr:`SceneView.certified_regions`)."""

    def __post_init__(self) -> None:
        _check_options(self)
        _check_regions(self)
        if self.graph.n_regions != len(self.regions):
            raise ConfigError("scene map: the graph's regions are not the map's")


@dataclass(frozen=True, eq=False)
class SceneView:
    """The map in one scene.

    Attributes
    ----------
    scene : Scene or None
        The query scene (``None``: no scene).
    map : CSpaceMap
        What the planner plans on: the scene's robot and safe set, the cut regions, their graph
        (the map itself when the scene touches nothing and the robot is the map's).
    touched : tuple of int
        Regions with a colliding sample (cut or dropped).
    dropped : tuple of int
        Regions whose ellipsoid centre collides (inactive in the view's graph).
    certified_regions : tuple of int
        Regions whose build certificate still holds in the scene (the untouched ones).
    timings : dict of str to float
        ``robot_s`` (world model), ``check_s`` (samples against the scene), ``cut_s``
        (planes and edges), ``total_s``; as counts ``n_edge_lps`` (edges re-solved by LP),
        ``n_edge_lps_kept`` (of those, kept), ``n_edges_dropped``, ``derived`` (1: made from
        a base view) and ``n_recut`` (regions cut again).
    hit : ndarray of bool, shape (n_samples,) or None
        Which index samples collide with the scene (None: no scene check was needed).
    samples : RegionSamples or None
        The index the view was made on.
    """

    scene: Scene | None
    map: CSpaceMap
    touched: tuple[int, ...]
    dropped: tuple[int, ...]
    certified_regions: tuple[int, ...]
    timings: dict[str, float] = field(default_factory=dict)
    hit: NDArray[np.bool_] | None = field(default=None, repr=False)
    samples: RegionSamples | None = field(default=None, repr=False)

    def to_json(self, path_regions: tuple[int, ...] = ()) -> dict[str, Any] | None:
        """The answer's ``scene`` object (``None`` without a scene): ``sha256``, ``n_objects``,
        ``n_attached``, ``n_regions``, ``n_touched``, ``n_dropped``,
        ``n_certified_regions`` and ``regions_certified`` (every map region of
        ``path_regions`` is among :attr:`certified_regions`; query-local regions, index ≥
        ``n_regions``, are certified when grown; ``None`` for a path through no region, e.g.
        the direct RRT-Connect fallback's)."""
        s = self.scene
        if s is None:
            return None
        n = len(self.map.regions)
        ok = set(self.certified_regions)
        return {"sha256": s.fingerprint(), "n_objects": len(s.objects),
                "n_attached": sum(len(a.objects) for a in s.attached),
                "n_regions": n, "n_touched": len(self.touched), "n_dropped": len(self.dropped),
                "n_certified_regions": len(ok),
                "regions_certified": (all(k in ok or k >= n for k in path_regions)
                                      if path_regions else None)}


def scene_robot(robot: Robot, scene: Scene | None) -> Robot:
    """The map's robot checked against ``scene`` (an empty scene or ``None``: no scene)."""
    return robot.with_scene(None if scene is None or scene.is_empty else scene)


def _cut_region(reg: Region, bad: FloatArray, lower: FloatArray, upper: FloatArray,
                margin: float, keep: FloatArray | None = None) -> Region | None:
    """``reg`` cut by the separating planes of the colliding samples ``bad`` (None: the
    ellipsoid centre is not separable, the region is dropped).

    With ``keep`` (a point of the region that must stay in it, e.g. where a query enters it)
    the planes are those of the region's ellipsoid moved to ``keep``, so ``keep`` stays on the
    inner side of each (by at least the margin)."""
    E = reg.ellipsoid
    centre = E if keep is None else Ellipsoid(E.C, np.asarray(keep, dtype=np.float64))
    try:
        A_new, b_new = separating_hyperplanes(centre, ObstacleData.build(bad, [], lower, upper),
                                              margin)
    except SolverError:
        return None
    if A_new.shape[0] == 0:
        return reg
    # the ellipsoid fits a·x ≤ b iff a·d + ‖Cᵀa‖ ≤ b: scale it down to fit every new plane
    # (the moved one when the old centre was cut off)
    ell = E if np.all(A_new @ E.d < b_new) else centre
    slack = b_new - A_new @ ell.d
    reach = np.linalg.norm(A_new @ ell.C, axis=1)
    scale = float(np.min(np.where(reach > 0, slack / np.maximum(reach, 1e-300), np.inf)))
    if not scale > 1e-9:
        return None
    ell = ell if scale >= 1.0 else Ellipsoid(ell.C * scale, ell.d)
    P = Polytope(np.vstack([reg.polytope.A, A_new]), np.concatenate([reg.polytope.b, b_new]))
    seed = reg.seed if np.all(A_new @ reg.seed <= b_new) else ell.d
    return dc_replace(reg, polytope=P, ellipsoid=ell, seed=seed)


def _inner_radius(P: Polytope, x: FloatArray) -> FloatArray:
    """Radius of the largest ball around each row of ``x`` ``(k, n)`` inside ``P`` (unit rows;
    negative outside), shape ``(k,)``."""
    return np.min(P.b[None, :] - x @ P.A.T, axis=1)


def _cut_edges(g: RegionGraph, polys: list[Polytope], new_rows: dict[int, tuple[FloatArray,
               FloatArray]], dropped: set[int], free: dict[int, FloatArray], edge_lps: bool,
               reuse: tuple[RegionGraph, NDArray[np.bool_]] | None = None
               ) -> tuple[RegionGraph, int, int]:
    """The graph of ``polys`` (cut regions' planes in ``new_rows``), edges of cut regions
    kept in closed form or (``edge_lps``) re-solved, else dropped; returns the graph, the
    number of LPs solved and of edges they kept.

    ``reuse = (graph, same)``: a cut graph of ``g`` in which every region with ``same[k]``
    has the polytope it has here, made by this function with the same inputs for those regions
    (a derived scene view's base): an edge between two such regions is taken from it (kept
    with its centre and radius, or dropped) instead of being computed again.

    Closed form, vectorised: the old Chebyshev ball shrunk to the new planes (its radius is the
    smallest slack of the centre); where that is below ``min_radius``, the best of the old
    centre and the free samples of both regions (``free``) by the radius of the ball around it
    inside both polytopes."""
    E, C, R = np.array(g.edges), np.array(g.centers), np.array(g.radii)
    rho = R.copy()
    touched = np.zeros(E.shape[0], dtype=bool)
    cut = np.zeros(g.n_regions, dtype=bool)
    cut[list(new_rows)] = True
    touched[cut[E[:, 0]] | cut[E[:, 1]]] = True
    keep = np.ones(E.shape[0], dtype=bool)
    if reuse is not None:  # edges between regions cut as in the base: the base's values
        base, same = reuse
        copied = touched & same[E[:, 0]] & same[E[:, 1]]
        nr = max(g.n_regions, 1)
        bkey = base.edges[:, 0] * nr + base.edges[:, 1]
        idx = np.flatnonzero(copied)
        key = E[idx, 0] * nr + E[idx, 1]
        pos = np.minimum(np.searchsorted(bkey, key), max(bkey.size - 1, 0))
        found = bkey[pos] == key if bkey.size else np.zeros(idx.size, dtype=bool)
        keep[idx[~found]] = False
        C[idx[found]] = base.centers[pos[found]]
        R[idx[found]] = base.radii[pos[found]]
        touched &= ~copied
    # the edges of each region (one sort instead of a scan of every edge per cut region)
    ends = E.T.reshape(-1)
    order = np.argsort(ends, kind="stable")
    by_region = np.tile(np.arange(E.shape[0]), 2)[order]
    start = np.searchsorted(ends[order], np.arange(g.n_regions + 1))
    for k, (A, b) in new_rows.items():
        sel = by_region[start[k]:start[k + 1]]
        sel = sel[touched[sel]]
        if sel.size and A.shape[0]:
            rho[sel] = np.minimum(rho[sel], np.min(b[None, :] - C[sel] @ A.T, axis=1))
    if dropped:
        keep &= ~np.isin(E, list(dropped)).any(axis=1)
    ok = touched & keep & (rho >= g.min_radius)
    R[ok] = rho[ok]
    lo, hi = g.lower, g.upper
    n_lp = n_lp_kept = 0
    for e in np.flatnonzero(touched & keep & ~ok).tolist():
        i, j = int(E[e, 0]), int(E[e, 1])
        cand = np.vstack([C[e][None], free.get(i, C[e][None]), free.get(j, C[e][None])])
        rad = np.minimum(_inner_radius(polys[i], cand), _inner_radius(polys[j], cand))
        best = int(np.argmax(rad))
        if rad[best] >= g.min_radius:
            C[e], R[e] = cand[best], rad[best]
            continue
        if not edge_lps:
            keep[e] = False
            continue
        n_lp += 1
        nb, cs, rs = edges_to(i, polys, lo, hi, np.array([j], dtype=np.int64), g.min_radius)
        if nb.size:
            C[e], R[e] = cs[0], rs[0]
            n_lp_kept += 1
        else:
            keep[e] = False
    active = np.array(g.is_active)
    active[list(dropped)] = False
    graph = RegionGraph(regions=tuple(polys), edges=E[keep], centers=C[keep], radii=R[keep],
                        box_lower=lo, box_upper=hi, min_radius=g.min_radius, active=active)
    return graph, n_lp, n_lp_kept


def cut_graph(graph: RegionGraph, regions: Mapping[int, Region],
              bad: Mapping[int, FloatArray], lower: FloatArray, upper: FloatArray,
              margin: float, *, free: Mapping[int, FloatArray] | None = None,
              keep: Mapping[int, FloatArray] | None = None, edge_lps: bool = False,
              precut: Mapping[int, Region | None] | None = None,
              reuse: tuple[RegionGraph, NDArray[np.bool_]] | None = None
              ) -> tuple[RegionGraph, dict[int, Region], set[int], int, int]:
    """``graph`` with regions cut by the separating planes of their colliding points.

    The one cut of the scene view (module notes, steps 3–4), also used by the planner's repair
    of a path that a query scene's objects block (:meth:`PlanningWorkspace.solve_and_repair
    <tango_planner.planning.plan.PlanningWorkspace.solve_and_repair>`).

    Parameters
    ----------
    graph : RegionGraph
        Never modified.
    regions : mapping of int to Region
        The current region (polytope, ellipsoid, seed) of every index in ``bad``; its polytope
        is the graph's.
    bad : mapping of int to ndarray of shape (k, dof)
        Colliding points inside each region to cut.
    lower, upper : ndarray of shape (dof,)
        Joint limits.
    margin : float
        The IRIS margin: each point ends at least this far beyond its plane.
    free : mapping of int to ndarray of shape (m, dof), optional
        Free points of the cut regions, extra witnesses of their edges.
    keep : mapping of int to ndarray of shape (dof,), optional
        A point that must stay in the cut region (the planes are taken from the region's
        ellipsoid moved there), e.g. where a query's start or goal enters it.
    precut : mapping of int to Region or None, optional
        Regions of ``bad`` whose cut is known already (None: dropped), e.g. from the view of a
        scene that differs elsewhere: used as they are.
    edge_lps : bool
        Re-solve the Chebyshev LP of an edge that no closed-form witness keeps.
    reuse : tuple of RegionGraph and ndarray of bool, optional
        ``(base, same)``: a graph this function made from ``graph`` with the same ``edge_lps``,
        and the regions (shape ``(n_regions,)``) whose polytope, colliding and free points are
        the same there (e.g. the base of a derived scene view): the edges between two such
        regions are taken from ``base``.

    Returns
    -------
    graph : RegionGraph
        The graph with the cut polytopes (dropped regions inactive, without edges).
    cut : dict of int to Region
        The cut regions (the dropped ones left out).
    dropped : set of int
        Regions whose ellipsoid centre could not be separated from a colliding point.
    n_lp, n_lp_kept : int
        Edge LPs solved, and the edges they kept.
    """
    polys = list(graph.regions)
    new_rows: dict[int, tuple[FloatArray, FloatArray]] = {}
    cut: dict[int, Region] = {}
    dropped: set[int] = set()
    known = precut or {}
    for k, pts in bad.items():
        reg = (known[k] if k in known
               else _cut_region(regions[k], pts, lower, upper, margin, (keep or {}).get(k)))
        if reg is None:
            dropped.add(k)
            continue
        old = regions[k].polytope.n_faces
        new_rows[k] = (reg.polytope.A[old:], reg.polytope.b[old:])
        cut[k] = reg
        polys[k] = reg.polytope
    g, n_lp, n_kept = _cut_edges(graph, polys, new_rows, dropped, dict(free or {}), edge_lps,
                                 reuse)
    return g, cut, dropped, n_lp, n_kept


def scene_view(cspace_map: CSpaceMap, scene: Scene | None, samples: RegionSamples, *,
               edge_lps: bool = False, base: SceneView | None = None) -> SceneView:
    """The map in ``scene``: its regions checked on ``samples`` and cut (module notes).

    Parameters
    ----------
    cspace_map : CSpaceMap
        Never modified.
    scene : Scene or None
        The query scene (replaces the map's own scene, if it has one).
    samples : RegionSamples
        The map's scene index (:meth:`RegionSamples.build`).
    edge_lps : bool
        Re-solve the Chebyshev LP of an edge of a cut region that no closed-form witness keeps
        (default False: such an edge is dropped; the fallback covers lost connections).
    base : SceneView, optional
        The view of another scene on the same map and samples (e.g. the session scene before
        a diff): only what differs is checked again (:func:`_derived_hits`) and only regions
        whose colliding samples changed are cut again. The view is the one made from scratch
        (same hits, cuts and graph), cheaper when few objects changed.

    Returns
    -------
    SceneView

    Raises
    ------
    ConfigError
        The robot has no collision geometry (planar robots) while the scene is not empty, or
        samples of another map.
    """
    t0 = time.perf_counter()
    m = cspace_map
    n = len(m.regions)
    if samples.owner.shape[0] != n * samples.k:
        raise ConfigError("scene index: the samples belong to another map")
    robot = scene_robot(m.robot, scene)
    timings: dict[str, float] = {"robot_s": time.perf_counter() - t0}
    if robot is m.robot:
        timings["total_s"] = timings["robot_s"]
        return SceneView(scene, m, (), (), tuple(range(n)), timings)
    t1 = time.perf_counter()
    derived = (_derived_hits(m, scene, samples, base) if base is not None and scene is not None
               and robot.world is not None else None)
    if derived is not None:
        hit = derived
    else:
        hit = (robot.world.in_collision(samples.points) if robot.world is not None and n
               else np.zeros(samples.owner.shape[0], dtype=bool))
    hit.setflags(write=False)
    timings["check_s"] = time.perf_counter() - t1
    timings["derived"] = float(derived is not None)
    t2 = time.perf_counter()
    touched = np.unique(samples.owner[hit]).astype(int)
    bad, free = _split_samples(samples, hit, touched)
    precut = _known_cuts(touched, hit, samples, base) if derived is not None else {}
    reuse = (_reusable(base, touched, precut, n) if derived is not None and base is not None
             and not edge_lps and not base.timings.get("edge_lps") else None)
    graph, cut, dropped, n_lp, n_kept = cut_graph(
        m.graph, dict(enumerate(m.regions)), bad, m.robot.lower, m.robot.upper,
        m.options.iris.margin, free=free, edge_lps=edge_lps, precut=precut, reuse=reuse)
    timings["edge_lps"] = float(edge_lps)
    timings["reused"] = float(reuse is not None)  # edges between unchanged regions: the base's
    timings["n_recut"] = float(len(touched) - len(precut))
    regions = [cut.get(k, r) for k, r in enumerate(m.regions)]
    timings["cut_s"] = time.perf_counter() - t2
    timings["n_edge_lps"] = float(n_lp)
    timings["n_edge_lps_kept"] = float(n_kept)
    timings["n_edges_dropped"] = float(m.graph.n_edges - graph.n_edges)
    density = dc_replace(m.density, robot=robot)
    safe = SafeSet(density=density, tau=m.safe_set.tau, tau_quantile=m.safe_set.tau_quantile)
    view_map = SceneMap(robot=robot, safe_set=safe, options=m.options, tau_build=m.tau_build,
                        tt_cores=m.tt_cores, obstacle_points=m.obstacle_points,
                        obstacle_hulls=m.obstacle_hulls, regions=tuple(regions), graph=graph,
                        report=m.report, seed=m.seed)
    certified = tuple(k for k in range(n) if k not in set(touched.tolist()))
    timings["total_s"] = time.perf_counter() - t0
    return SceneView(scene, view_map, tuple(touched.tolist()), tuple(sorted(dropped)),
                     certified, timings, hit=hit, samples=samples)


def _split_samples(samples: RegionSamples, hit: NDArray[np.bool_], touched: NDArray[np.int64]
                   ) -> tuple[dict[int, FloatArray], dict[int, FloatArray]]:
    """The colliding and the free samples of each touched region (the samples are stored
    region by region, ``K`` each)."""
    K = samples.k
    blocks = {k: (samples.points[k * K:(k + 1) * K], hit[k * K:(k + 1) * K])
              for k in touched.tolist()}
    return ({k: P[h] for k, (P, h) in blocks.items()},
            {k: P[~h] for k, (P, h) in blocks.items()})


def _reusable(base: SceneView, touched: NDArray[np.int64], precut: Mapping[int, Region | None],
              n: int) -> tuple[RegionGraph, NDArray[np.bool_]]:
    """``(base graph, same)`` for :func:`cut_graph`'s ``reuse``: a region is the same in both
    views when neither touches it or its cut is known from the base (``precut``)."""
    same = np.ones(n, dtype=bool)
    same[list(base.touched)] = False
    same[touched] = False
    same[list(precut)] = True
    return base.map.graph, same


def _known_cuts(touched: NDArray[np.int64], hit: NDArray[np.bool_], samples: RegionSamples,
                base: SceneView | None) -> dict[int, Region | None]:
    """The base view's cut of each touched region whose samples collide exactly as in the
    base scene (None: dropped there)."""
    out: dict[int, Region | None] = {}
    if base is None or base.hit is None:
        return out
    base_dropped = set(base.dropped)
    for k in touched.tolist():
        sel = samples.owner == k
        if np.array_equal(hit[sel], base.hit[sel]):
            out[k] = None if k in base_dropped else base.map.regions[k]
    return out


def _derived_hits(m: CSpaceMap, scene: Scene, samples: RegionSamples, base: SceneView
                  ) -> NDArray[np.bool_] | None:
    """The index samples colliding with ``scene``, from ``base``'s: samples that hit in the
    base scene are checked again against the objects the two scenes share (when an object was
    removed or changed), and every sample against the new or changed objects. None when the
    base cannot serve (other samples or map, other attached shapes, no hits recorded)."""
    b = base.scene
    if (b is None or base.hit is None or base.samples is not samples
            or base.map.graph.n_regions != m.graph.n_regions
            or tuple(a.to_dict() for a in b.attached)
            != tuple(a.to_dict() for a in scene.attached)):
        return None
    old = {o.name: o for o in b.objects}
    new = {o.name: o for o in scene.objects}

    def same(a: Any, b: Any) -> bool:
        return bool(a.to_dict() == b.to_dict())

    kept = [o for o in scene.objects if o.name in old and same(old[o.name], o)]
    added = [o for o in scene.objects if not (o.name in old and same(old[o.name], o))]
    gone = any(name not in new or not same(new[name], o) for name, o in old.items())

    def check(objs: list[Any], pts: FloatArray) -> NDArray[np.bool_]:
        if not objs or pts.shape[0] == 0:
            return np.zeros(pts.shape[0], dtype=bool)
        world = m.robot.with_scene(Scene(tuple(objs), attached=scene.attached)).world
        return np.asarray(world.in_collision(pts), dtype=bool)  # type: ignore[union-attr]

    hit = np.array(base.hit, dtype=bool)
    if gone:
        idx = np.flatnonzero(hit)
        hit[idx] = check(kept, samples.points[idx])
    if added:
        hit |= check(added, samples.points)
    return hit


class SceneViewCache:
    """A bounded, thread-safe least-recently-used cache of values per scene fingerprint
    (a session keeps its scene views, and the planners on them, here).

    Parameters
    ----------
    max_size : int
        Most entries kept (≥ 1).

    Raises
    ------
    ConfigError
        ``max_size`` below 1.
    """

    def __init__(self, max_size: int = DEFAULT_VIEW_CACHE) -> None:
        if isinstance(max_size, bool) or not isinstance(max_size, int) or max_size < 1:
            raise ConfigError(f"scene view cache: max_size must be an integer >= 1, got "
                              f"{max_size!r}")
        self.max_size = max_size
        self._items: OrderedDict[str, Any] = OrderedDict()
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._items)

    def get(self, key: str, make: Any) -> Any:
        """The value for ``key``, made by ``make()`` on a miss (made outside the lock; a race
        keeps the first value stored)."""
        with self._lock:
            if key in self._items:
                self._items.move_to_end(key)
                return self._items[key]
        value = make()
        with self._lock:
            value = self._items.setdefault(key, value)
            self._items.move_to_end(key)
            while len(self._items) > self.max_size:
                self._items.popitem(last=False)
        return value
