"""Consistency checks of a loaded :class:`~tango_planner.mapping.cspace_map.CSpaceMap`.

The map file's checksums detect accidental damage only: whoever can edit a file can recompute
them. Loading therefore validates content in two levels (the trust model: docs/map-file.md):

:func:`check_integrity` (every load, milliseconds) refuses content whose *structure* no build
can produce:

* **regions**: bounded polytopes (Stiemke's lemma, one small LP each unless the joint-box faces
  are present) with at least dof + 1 faces, inside the joint limits, each containing its seed
  and its ellipsoid's centre; every edge's centre lies in both of its regions; region boxes and
  obstacles lie inside the joint limits (so no coordinate is absurdly large);
* **shapes**: every region, ellipsoid, seed, box, obstacle and edge array has the robot's number
  of joints; the TT cores are 3-D with chained ranks starting and ending at 1 and mode sizes whose
  product is ``bins ** dof``; certificate arrays have one entry per region;
* **values**: everything finite, boxes ordered, edge indices in range, 0 ≤ n_unsafe ≤ n_samples,
  upper bounds in [0, ε] and equal to the Clopper–Pearson bound of the counts at the recorded
  test level, ε and δ in (0, 1), ``bins ≥ 2``, a known reshape, τ ≤ τ_build ≤ 1 and
  τ_build = min(1, tau_margin·τ) when the options are recorded (the scalar ranges of γ, σ and τ
  are checked by the :class:`Density` and :class:`SafeSet` constructors themselves);
* **query options**: the recorded build options must be valid :class:`BuildOptions`, and those
  that queries use (:data:`QUERY_OPTIONS`) within bounds;
* **describable**: :meth:`CSpaceMap.info` and the ``tango info`` summary must be computable from
  the free-form provenance (wrong types there would otherwise fail only when printed).

:func:`check_derived` (``tango check``, the first load of a file's content, after a build)
re-derives what only the robot and the density determine, and so catches a map edited
*consistently* (values in range, checksums recomputed):

* σ ``"auto"`` and a quantile τ are deterministic functions of the robot and the density (fixed
  seeds), so they are recomputed and compared;
* the density must make every seed safe at τ_build and every collision-free point obstacle and
  hull vertex unsafe at τ_build, as the build made them. An edited γ or σ moves the boundary
  obstacles (which lie just below τ_build) or the seeds across τ_build, so it is refused.

:func:`check_map` runs both. Recomputations are memoised per (robot, density) in an explicit
bounded :class:`RecomputeCache` (:data:`RECOMPUTED` by default), so loading many maps of the same
robot in one process pays them once (about 0.15 s for planar3, 0.4 s for panda7); across
processes, :mod:`tango_planner.mapping.verified` remembers which contents passed.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import MapFormatError
from tango_planner.mapping.options import BuildOptions
from tango_planner.metrics.density import Density, auto_sigma
from tango_planner.metrics.safety import make_safe_set
from tango_planner.robots.robot import Robot, RobotSpec
from tango_planner.tt.grid import RESHAPES

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap

__all__ = ["CHECKS_VERSION", "RECOMPUTED", "RecomputeCache", "check_derived", "check_integrity",
           "check_map"]

#: Version of the checks below: a verdict recorded by other checks is not reused (bump it when
#: a check is added or made stricter; :mod:`tango_planner.mapping.verified`).
CHECKS_VERSION = 1

#: Relative tolerance of recomputed σ auto and quantile τ (they differ only in the last bits
#: between CPUs).
RECOMPUTE_RTOL = 1e-6


def _bad(field: str, what: str) -> MapFormatError:
    return MapFormatError(f"map field {field}: {what}")


def _shape(field: str, arr: NDArray[Any], shape: tuple[int | None, ...]) -> None:
    ok = arr.ndim == len(shape) and all(w is None or w == s for s, w in zip(arr.shape, shape,
                                                                              strict=True))
    if not ok:
        want = "(" + ", ".join("n" if w is None else str(w) for w in shape) + ")"
        raise _bad(field, f"expected shape {want}, got {arr.shape}")


def _finite(field: str, arr: NDArray[Any]) -> None:
    if arr.dtype.kind not in "iuf" or not np.all(np.isfinite(arr)):
        raise _bad(field, "must hold finite real numbers")


class RecomputeCache:
    """Bounded memo of the recomputed σ auto and quantile τ (least recently used out first).

    Loading many maps of one robot pays the recomputation once per (robot, density) while the
    same cache is passed to :func:`check_map` (:func:`~tango_planner.mapping.load_map` uses
    :data:`RECOMPUTED` unless given another one).

    Parameters
    ----------
    maxsize : int
        Most entries kept (≥ 1).
    """

    def __init__(self, maxsize: int = 64) -> None:
        if maxsize < 1:
            raise ValueError(f"maxsize must be >= 1, got {maxsize}")
        self.maxsize = maxsize
        self._values: OrderedDict[tuple[Any, ...], float] = OrderedDict()

    def __len__(self) -> int:
        return len(self._values)

    def clear(self) -> None:
        """Forget every entry."""
        self._values.clear()

    def get(self, key: tuple[Any, ...], compute: Callable[[], float]) -> float:
        """The value stored under ``key``, computed by ``compute()`` on a miss."""
        if key in self._values:
            self._values.move_to_end(key)
            return self._values[key]
        value = compute()
        self._values[key] = value
        if len(self._values) > self.maxsize:
            self._values.popitem(last=False)
        return value

    def auto_sigma(self, spec: RobotSpec, robot: Robot) -> float:
        """σ ``"auto"`` of the robot."""
        return self.get(("sigma", spec, robot), lambda: auto_sigma(robot))

    def quantile_tau(self, spec: RobotSpec, density: Density, quantile: float) -> float:
        """τ as the ``quantile`` of p under ``density`` (fixed seed)."""
        return self.get(("tau", spec, density, quantile),
                        lambda: make_safe_set(density, quantile=quantile).tau)


#: The cache :func:`check_map` uses by default (explicit and bounded; ``RECOMPUTED.clear()``).
RECOMPUTED = RecomputeCache(maxsize=64)


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=RECOMPUTE_RTOL, abs_tol=1e-300)


#: Recorded build options that queries use (attach growing), with their accepted ranges: a
#: hostile value must not make every query run for ever.
QUERY_OPTIONS: dict[str, tuple[type, float, float]] = {
    "iris_iterations": (int, 1, 100),
    "max_refinements": (int, 0, 100),
    "min_edge_radius": (float, 0.0, 1.0),
}


def _check_options(options: Any) -> None:
    if not isinstance(options, dict):
        raise _bad("options", f"must be an object, got {type(options).__name__}")
    try:
        BuildOptions(**options)
    except (TypeError, ValueError) as exc:  # ConfigError is a ValueError
        raise _bad("options", f"not valid build options ({exc})") from None
    for key, (kind, lo, hi) in QUERY_OPTIONS.items():
        if key not in options:
            continue
        v = options[key]
        ok_type = (type(v) is int) if kind is int else (
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v))
        if not ok_type or not lo <= v <= hi:
            what = "an integer" if kind is int else "a number"
            raise _bad(f"options.{key}", f"must be {what} in [{lo:g}, {hi:g}], got "
                       f"{v!r}")


def _bounded(A: NDArray[np.float64]) -> bool:
    """Whether ``{x : A x <= b}`` is bounded (for any b): by Stiemke's lemma, iff A has full
    column rank and some λ > 0 has Aᵀλ = 0 (one small LP)."""
    norms = np.linalg.norm(A, axis=1, keepdims=True)
    if np.all(norms > 0):
        An = A / norms  # fast path: the joint-box faces ±e_i are all present (IRIS keeps them)
        if np.all(np.any(An > 1 - 1e-12, axis=0) & np.any(An < -1 + 1e-12, axis=0)):
            return True
    if np.linalg.matrix_rank(A) < A.shape[1]:
        return False
    from scipy.optimize import linprog  # only off the fast path (loading a map stays light)

    res = linprog(np.zeros(A.shape[0]), A_eq=A.T, b_eq=np.zeros(A.shape[1]),
                  bounds=[(1.0, None)] * A.shape[0], method="highs")
    return bool(res.status == 0)


def _box_faces_within(A: NDArray[np.float64], b: NDArray[np.float64], lower: NDArray[np.float64],
                      upper: NDArray[np.float64], tol: float) -> bool:
    """If the region has faces ±e_i (IRIS keeps the joint box), whether they lie within the
    joint limits (so the region does); True when it has no such faces to check."""
    norms = np.linalg.norm(A, axis=1)
    if not np.all(norms > 0):
        return True
    An, bn = A / norms[:, None], (b / norms)[:, None]
    up, lo = An > 1 - 1e-12, An < -1 + 1e-12  # face i of row k is +e_i / -e_i
    top = np.where(up, bn, np.inf).min(axis=0)  # the tightest +e_i face per joint (inf: none)
    bottom = np.where(lo, bn, np.inf).min(axis=0)
    has_up, has_lo = up.any(axis=0), lo.any(axis=0)
    return not (np.any(has_up & (top > upper + tol)) or np.any(has_lo & (-bottom < lower - tol)))


def _view(m: CSpaceMap) -> SimpleNamespace:
    """The map's per-region values as stacked arrays (the names the checks use)."""
    regs = m.regions
    dof = m.robot.dof
    certs = [m.certificate_of(k) for k in range(len(regs))]

    def stack(values: list[Any], shape: tuple[int, ...]) -> NDArray[Any]:
        return np.array(values, dtype=np.float64).reshape(shape) if values else np.zeros(shape)

    return SimpleNamespace(
        regions=m.polytopes,
        ellipsoids=tuple(r.ellipsoid for r in regs),
        seeds=stack([np.asarray(r.seed, dtype=np.float64) for r in regs], (len(regs), dof)),
        box_lower=stack([np.asarray(r.box_lower) for r in regs], (len(regs), dof)),
        box_upper=stack([np.asarray(r.box_upper) for r in regs], (len(regs), dof)),
        certificate=SimpleNamespace(
            n_samples=np.array([c.n_samples for c in certs], dtype=np.int64),
            n_unsafe=np.array([c.n_unsafe for c in certs], dtype=np.int64),
            upper_bound=np.array([c.unsafe_upper_bound for c in certs], dtype=np.float64),
            epsilon=m.epsilon, delta=m.delta),
    )


def _check_regions(m: CSpaceMap, view: SimpleNamespace, dof: int) -> None:
    """Every region is a bounded polytope with at least dof + 1 faces, inside the joint limits
    (checked on its box faces), containing its seed and its ellipsoid's centre; every edge's
    centre lies in both of its regions."""
    regions = view.regions
    robot = m.robot
    tol_box = 1e-6 * float(robot.extent.max()) + 1e-9
    for i, P in enumerate(regions):
        if P.A.ndim != 2 or P.A.shape[1] != dof:
            raise _bad(f"regions[{i}]", f"has dimension {P.A.shape[1:]} but the robot "
                       f"{m.robot.name!r} has {dof} joints")
        if P.A.shape[0] < dof + 1:
            raise _bad(f"regions[{i}]", f"has {P.A.shape[0]} faces; a bounded region in "
                       f"{dof} dimensions needs at least {dof + 1}")
        if not _bounded(P.A):
            raise _bad(f"regions[{i}]", "is unbounded")
        if not _box_faces_within(P.A, P.b, robot.lower, robot.upper, tol_box):
            raise _bad(f"regions[{i}]", "reaches outside the joint limits")
    tol = 1e-6
    if view.seeds.shape == (len(regions), dof):
        for i, (P, x) in enumerate(zip(regions, view.seeds, strict=True)):
            if np.any(P.A @ x - P.b > tol * (1.0 + np.abs(P.b))):
                raise _bad(f"seeds[{i}]", "is not inside its region")
    if len(view.ellipsoids) == len(regions):
        for i, (P, e) in enumerate(zip(regions, view.ellipsoids, strict=True)):
            if e.d.shape == (dof,) and np.any(P.A @ e.d - P.b > tol * (1.0 + np.abs(P.b))):
                raise _bad(f"ellipsoids[{i}]", "centre is not inside its region")
            if e.C.shape == (dof, dof) and np.abs(e.C).max(initial=0.0) > robot.extent.max():
                raise _bad(f"ellipsoids[{i}]", "is larger than the joint box")
    g = m.graph
    if g.edges.ndim == 2 and g.edges.shape[1] == 2 and g.centers.shape == (len(g.edges), dof):
        _check_edge_centres(regions, g.edges, g.centers, tol)


def _check_edge_centres(regions: tuple[Any, ...], edges: NDArray[Any],
                        centers: NDArray[np.float64], tol: float) -> None:
    """Every edge's centre lies in both of its regions (one product per region over the centres
    of its edges; the first bad edge in edge order is named)."""
    n = len(regions)
    if edges.size == 0:
        return
    bad_index = (edges < 0) | (edges >= n)
    if bad_index.any():
        k = int(np.flatnonzero(bad_index.any(axis=1))[0])
        raise _bad("edges", f"edge {k} has a region index out of range")
    ends = edges.astype(np.int64).ravel()  # edge k's ends at 2k (i) and 2k + 1 (j)
    order = np.argsort(ends, kind="stable")
    starts = np.searchsorted(ends[order], np.arange(n + 1))
    worst: tuple[int, int] | None = None  # (2k + side, region) of the first violation
    for r in range(n):
        slots = order[starts[r] : starts[r + 1]]
        if slots.size == 0:
            continue
        P = regions[r]
        C = centers[slots // 2]
        viol = (C @ P.A.T - P.b > tol * (1.0 + np.abs(P.b))).any(axis=1)
        if viol.any():
            first = int(slots[np.flatnonzero(viol)].min())
            if worst is None or first < worst[0]:
                worst = (first, r)
    if worst is not None:
        raise _bad("edge_centers", f"centre of edge {worst[0] // 2} is not inside region "
                   f"{worst[1]}")


def _check_arrays(m: CSpaceMap, view: SimpleNamespace) -> None:
    """Shapes and finiteness of regions, ellipsoids, seeds, boxes, obstacles and graph."""
    robot, dof, n = m.robot, m.robot.dof, m.graph.n_regions
    for i, P in enumerate(view.regions):
        if P.A.ndim != 2 or P.A.shape[1] != dof:
            raise _bad(f"regions[{i}]", f"has dimension {P.A.shape[1:]} but the robot "
                       f"{robot.name!r} has {dof} joints")
    for i, e in enumerate(view.ellipsoids):
        _shape(f"ellipsoids[{i}].C", e.C, (dof, dof))
        _finite(f"ellipsoids[{i}]", e.C)
        _finite(f"ellipsoids[{i}]", e.d)
    for field, arr in (("seeds", view.seeds), ("box_lower", view.box_lower),
                       ("box_upper", view.box_upper)):
        _shape(field, arr, (n, dof))
        _finite(field, arr)
    if np.any(view.box_lower > view.box_upper):
        raise _bad("box_lower/box_upper", "a lower bound is above its upper bound")
    tol_box = 1e-6 * float(robot.extent.max()) + 1e-9
    if n and (np.any(view.box_lower < robot.lower - tol_box)
              or np.any(view.box_upper > robot.upper + tol_box)):
        raise _bad("box_lower/box_upper", "a region box reaches outside the joint limits")
    _shape("obstacle_points", m.obstacle_points, (None, dof))
    _finite("obstacle_points", m.obstacle_points)
    for i, H in enumerate(m.obstacle_hulls):
        _shape(f"obstacle_hulls[{i}]", H, (None, dof))
        _finite(f"obstacle_hulls[{i}]", H)
    for field, pts in (("obstacle_points", m.obstacle_points),
                       ("obstacle_hulls", np.vstack([np.zeros((0, dof)), *m.obstacle_hulls]))):
        if pts.shape[0] and not np.all(robot.within_limits(pts, atol=tol_box)):
            raise _bad(field, "a point lies outside the joint limits (obstacles are draws "
                       "inside them)")
    g = m.graph
    _shape("edges", g.edges, (None, 2))
    _shape("edge_centers", g.centers, (g.edges.shape[0], dof))
    _shape("edge_radii", g.radii, (g.edges.shape[0],))
    _finite("edge_centers", g.centers)
    _finite("edge_radii", g.radii)
    if g.edges.size and (g.edges.min() < 0 or g.edges.max() >= n):
        raise _bad("edges", f"region index out of range [0, {n})")


def _check_tt(m: CSpaceMap, dof: int) -> None:
    """The grid and the TT cores: chained ranks from 1 to 1, modes multiplying to bins**dof."""
    if not (isinstance(m.bins, int) and m.bins >= 2):
        raise _bad("bins", f"must be an integer >= 2, got {m.bins!r}")
    if m.reshape not in RESHAPES:
        raise _bad("reshape", f"unknown reshape {m.reshape!r} (known: {', '.join(RESHAPES)})")
    if not m.tt_cores:
        return
    rank = 1
    for k, core in enumerate(m.tt_cores):
        if core.ndim != 3 or core.shape[0] != rank or core.shape[1] < 1:
            raise _bad(f"tt_cores[{k}]", f"expected shape ({rank}, n_k, r_k), got "
                       f"{core.shape}")
        _finite(f"tt_cores[{k}]", core)
        rank = core.shape[2]
    if rank != 1:
        raise _bad(f"tt_cores[{len(m.tt_cores) - 1}]", f"last rank must be 1, got {rank}")
    modes = math.prod(int(c.shape[1]) for c in m.tt_cores)
    if modes != m.bins**dof:
        raise _bad("tt_cores", f"mode sizes multiply to {modes}, but the grid has "
                   f"bins**dof = {m.bins}**{dof} = {m.bins**dof} cells")


def _check_certificates(m: CSpaceMap, view: SimpleNamespace) -> None:
    """ε, δ in (0, 1); per region 0 ≤ n_unsafe ≤ n_samples and an upper bound in [0, ε]."""
    c, n = view.certificate, m.graph.n_regions
    for field, v in (("certificate.epsilon", c.epsilon), ("certificate.delta", c.delta)):
        if not (math.isfinite(v) and 0.0 < v < 1.0):
            raise _bad(field, f"must be in (0, 1), got {v!r}")
    cert_arrays: tuple[tuple[str, NDArray[Any]], ...] = (
        ("certificate.n_samples", c.n_samples), ("certificate.n_unsafe", c.n_unsafe),
        ("certificate.upper_bound", c.upper_bound))
    for field, arr in cert_arrays:
        _shape(field, arr, (n,))
        _finite(field, arr)
    if np.any(c.n_unsafe < 0) or np.any(c.n_unsafe > c.n_samples):
        raise _bad("certificate.n_unsafe", "must be in [0, n_samples]")
    if np.any(c.upper_bound < 0) or np.any(c.upper_bound > c.epsilon * (1 + 1e-9)):
        raise _bad("certificate.upper_bound", f"must be in [0, epsilon = {c.epsilon}] for "
                   "certified regions")
    _check_certificate_claims(m, c)
    if m.seed is not None and not (isinstance(m.seed, int) and not isinstance(m.seed, bool)
                                   and m.seed >= 0):
        raise _bad("seed", f"must be null or an integer >= 0, got {m.seed!r}")


def _check_certificate_claims(m: CSpaceMap, c: SimpleNamespace) -> None:
    """Each region's test matches the recorded certificate options: its per-test error
    probability is ``δ / (max_refinements + 1)``, its sample count the one those options draw,
    and its upper bound the Clopper–Pearson bound of its counts. An edited ε or δ (hashes
    recomputed) would otherwise claim a guarantee the samples never gave."""
    from tango_planner.regions.certify import clopper_pearson_upper

    copts = m.options.iris.certificate
    want_delta, want_n = copts.test_delta, copts.samples
    for k in range(m.graph.n_regions):
        cert = m.certificate_of(k)
        if not math.isclose(cert.test_delta, want_delta, rel_tol=1e-9):
            raise _bad(f"certificate.test_delta[{k}]", f"is {cert.test_delta:g}, but the "
                       f"recorded options (δ = {copts.delta:g}, max_refinements = "
                       f"{copts.max_refinements}) give {want_delta:g}: δ was edited")
        if int(c.n_samples[k]) != want_n:
            raise _bad(f"certificate.n_samples[{k}]", f"is {int(c.n_samples[k])}, but the "
                       f"recorded options (ε = {copts.epsilon:g}, δ = {copts.delta:g}) draw "
                       f"{want_n} per test")
        bound = clopper_pearson_upper(int(c.n_unsafe[k]), want_n, want_delta)
        if not math.isclose(float(c.upper_bound[k]), bound, rel_tol=1e-6, abs_tol=1e-12):
            raise _bad(f"certificate.upper_bound[{k}]", f"is {float(c.upper_bound[k]):g}, but "
                       f"{int(c.n_unsafe[k])} unsafe of {want_n} samples at level "
                       f"{want_delta:g} give {bound:g}")


def _check_thresholds(m: CSpaceMap) -> None:
    """τ ≤ τ_build ≤ 1, valid options, and τ_build = min(1, tau_margin·τ)."""
    tau, tau_build = m.safe_set.tau, m.tau_build
    if (isinstance(tau_build, bool) or not isinstance(tau_build, int | float)
            or not (tau <= tau_build <= 1.0)):
        raise _bad("tau_build", f"must be in [tau = {tau}, 1], got {tau_build!r}")
    options = m.options.to_dict()
    _check_options(options)
    margin = options.get("tau_margin")
    if margin is not None:
        if isinstance(margin, bool) or not isinstance(margin, int | float) or not margin >= 1:
            raise _bad("options.tau_margin", f"must be a number >= 1, got {margin!r}")
        if not _close(float(tau_build), min(1.0, margin * tau)):
            raise _bad("tau_build", f"tau_build = {tau_build!r} is not min(1, "
                       f"tau_margin * tau) = {min(1.0, margin * tau)!r}")


def _check_density(m: CSpaceMap, view: SimpleNamespace, cache: RecomputeCache) -> None:
    """Seeds safe and collision-free obstacles unsafe at τ_build; σ auto and a quantile τ
    recomputed."""
    robot, d, tau, tau_build = m.robot, m.density, m.safe_set.tau, m.tau_build
    if m.graph.n_regions:
        rep = m.build_safe_set.classify(view.seeds, check_collision=False)
        if not np.all(rep.in_limits & (rep.p >= tau_build * (1 - 1e-9))):
            raise _bad("density", "some region seeds are not safe at tau_build under the recorded "
                       "density (gamma, sigma or tau changed?)")
    pts = np.vstack([m.obstacle_points, *m.obstacle_hulls]) if m.obstacle_hulls else \
        m.obstacle_points
    if pts.shape[0]:
        p = d(pts)
        suspicious = np.flatnonzero(robot.within_limits(pts) & (p >= tau_build * (1 + 1e-9)))
        if suspicious.size and not np.all(robot.in_collision(pts[suspicious])):
            raise _bad("density", "some collision-free obstacles are safe at tau_build under the "
                       "recorded density (gamma, sigma or tau changed?)")
    if d.sigma_auto:
        sigma = cache.auto_sigma(robot.spec, robot)
        if not _close(d.sigma, sigma):
            raise _bad("density.sigma", f"sigma = {d.sigma!r} is recorded as 'auto' but the "
                       f"robot's auto sigma is {sigma!r}")
    tq = m.safe_set.tau_quantile
    if tq is not None:
        want = cache.quantile_tau(robot.spec, d, tq)
        if not _close(tau, want):
            raise _bad("tau", f"tau = {tau!r} is recorded as the {tq} quantile of p, which is "
                       f"{want!r} for this density")


def check_integrity(m: CSpaceMap) -> None:
    """Refuse a map whose structure is inconsistent: shapes, values, ranges, region geometry,
    certificates, thresholds and options (see the module notes). Milliseconds; runs on every
    load.

    Parameters
    ----------
    m : CSpaceMap

    Raises
    ------
    MapFormatError
        The first inconsistency found, naming the field.
    """
    if m.density.robot is not m.robot:
        raise _bad("density.robot", "is not the map's robot")
    view = _view(m)
    _check_arrays(m, view)
    with np.errstate(all="ignore"):  # hostile magnitudes must not print numpy warnings
        _check_regions(m, view, m.robot.dof)
    _check_tt(m, m.robot.dof)
    _check_certificates(m, view)
    _check_thresholds(m)
    # what `tango info` prints must be computable from the (free-form) provenance
    try:
        m.info()
        m.summary()
    except (TypeError, ValueError, KeyError, AttributeError, IndexError) as exc:
        raise _bad("report", f"cannot be summarised ({type(exc).__name__}: {exc})") from None


def check_derived(m: CSpaceMap, *, cache: RecomputeCache | None = None) -> None:
    """Refuse a map whose density does not re-derive: σ ``"auto"`` and a quantile τ recomputed,
    seeds safe and collision-free obstacles unsafe at τ_build (see the module notes). Call it on
    a map that passed :func:`check_integrity`; about 0.5–2 CPU s (density and collision checks of
    every seed and obstacle point).

    Parameters
    ----------
    m : CSpaceMap
    cache : RecomputeCache, optional
        Memo of the recomputed σ auto and quantile τ (default :data:`RECOMPUTED`).

    Raises
    ------
    MapFormatError
        The first inconsistency found, naming the field.
    """
    _check_density(m, _view(m), RECOMPUTED if cache is None else cache)


def check_map(m: CSpaceMap, *, cache: RecomputeCache | None = None) -> None:
    """Refuse a map whose content is inconsistent: :func:`check_integrity`, then
    :func:`check_derived`.

    Parameters
    ----------
    m : CSpaceMap
    cache : RecomputeCache, optional
        Memo of the recomputed σ auto and quantile τ (default :data:`RECOMPUTED`).

    Raises
    ------
    MapFormatError
        The first inconsistency found, naming the field.
    """
    check_integrity(m)
    check_derived(m, cache=cache)
