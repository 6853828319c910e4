"""Planning queries on a C-space map (paper §V-C, Alg. 2): attach, solve, verify, time-parameterize.

:func:`plan` answers one start/goal query:

1. **validate** the input (wrong length, NaN, outside the limits → :class:`InputError`); an unsafe
   start or goal (self-colliding, or ``p < τ``) is a status, not an exception;
2. **attach** start and goal: a point inside a map region connects there; otherwise a region is
   grown at the point with the map's obstacles (IRIS, certified exactly as in the build) *for this
   query only* and joined to the overlapping map regions;
3. **solve** the shortest path through the graph of convex sets
   (:func:`~tango_planner.planning.gcs.solve_shortest_path`);
4. **verify** the polyline densely (≤ ``max_step`` rad, ∞-norm) with the true metric,
   self-collision and limits. A failing path is never returned as a success: each region of the
   path that contains a violating sample is regrown with the violating samples as extra point
   obstacles (query-local) and the query is solved again, up to ``max_repairs`` times;
5. **time-parameterize** (TOPPRA, rest to rest, the robot's velocity and acceleration limits) and
   re-check the trajectory samples; the PDF score is the minimum true ``p`` over them.

The map is never modified: all query-local regions live in a :class:`PlanningWorkspace`.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.planning.gcs import GcsOptions, PathSolution, solve_shortest_path
from tango_planner.planning.restriction import path_cost
from tango_planner.planning.smooth import SmoothOptions, smooth_trajectory
from tango_planner.planning.trajectory import Trajectory, TrajectoryOptions, time_parameterize
from tango_planner.planning.verify import densify, verify_path
from tango_planner.regions.certify import CertificateOptions
from tango_planner.regions.iris import IrisOptions, grow_regions
from tango_planner.regions.polytope import Polytope

__all__ = ["PlanOptions", "PlanResult", "PlanningWorkspace", "plan"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class PlanOptions:
    """Options of a planning query.

    Attributes
    ----------
    cost : {"length", "energy"}
        Edge cost: Euclidean length (default) or squared length.
    solver : {"restriction", "gcs-relaxation"}
        Fast restriction-based solver, or Drake's convex relaxation + rounding (small maps).
    smooth : bool
        Bézier trajectory through the chosen regions (Drake ``GcsTrajectoryOptimization``
        restriction, C¹), verified like the polyline; falls back to the polyline if it fails.
    time_parameterize : bool
        Compute the TOPPRA trajectory (the benchmark of query time turns it off).
    trajectory : TrajectoryOptions
        Time-parameterization options (``stop`` at vertices or ``blend`` inside regions).
    max_step : float
        Verification spacing in rad (∞-norm), > 0; DESIGN asks ≤ 0.01. The default 0.005 is
        finer because a self-collision sliver about 0.007 rad long was seen to slip between
        0.01-rad samples on panda4 (``tango bench plan``, pair 40).
    max_repairs : int
        Re-solves after a failed verification (≥ 0).
    attach : bool
        Grow a query-local region at a safe start/goal outside every map region.
    gcs : GcsOptions or None
        Low-level solver options; ``None`` derives them from ``cost`` and ``solver``.
    clearance : float
        In [0, 1): after the graph search, re-solve the chosen region sequence with every
        crossing point kept this fraction of its regions' Chebyshev radii away from their faces
        (segments between such points stay inside the shrunk regions, away from the safe set's
        boundary, which raises the PDF score at some cost in length). 0 = the exact shortest
        path of the chosen sequence. Default 0.5, measured with ``tango bench plan`` (50 planar3
        pairs: median PDF score 0.0062 → 0.014, duration +7 %; 40 panda4 pairs: 0.333 → 0.42,
        duration +0 %).
    """

    cost: Literal["length", "energy"] = "length"
    solver: Literal["restriction", "gcs-relaxation"] = "restriction"
    smooth: bool = False
    time_parameterize: bool = True
    trajectory: TrajectoryOptions = field(default_factory=TrajectoryOptions)
    max_step: float = 0.005
    max_repairs: int = 3
    attach: bool = True
    gcs: GcsOptions | None = None
    clearance: float = 0.5

    def __post_init__(self) -> None:
        if not 0.0 <= self.clearance < 1.0:
            raise ConfigError(f"clearance must be in [0, 1), got {self.clearance}")
        if self.cost not in ("length", "energy"):
            raise ConfigError(f"cost must be 'length' or 'energy', got {self.cost!r}")
        if self.solver not in ("restriction", "gcs-relaxation"):
            raise ConfigError(f"solver must be 'restriction' or 'gcs-relaxation', got "
                              f"{self.solver!r}")
        if not (np.isfinite(self.max_step) and self.max_step > 0):
            raise ConfigError(f"max_step must be > 0, got {self.max_step}")
        if self.max_repairs < 0:
            raise ConfigError(f"max_repairs must be >= 0, got {self.max_repairs}")

    def gcs_options(self) -> GcsOptions:
        """The solver options actually used."""
        if self.gcs is not None:
            return self.gcs
        return GcsOptions(cost=self.cost, solver=self.solver)


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Result of a query: a status, never an exception for "no path".

    Attributes
    ----------
    success : bool
        A path was found and passed the dense verification (and the trajectory its re-check).
    status : str
        ``solved``, ``start_unsafe``, ``goal_unsafe``, ``attach_failed``, ``no_path``,
        ``solver_failed``, ``verification_failed`` or ``trajectory_failed``.
    message : str
        One readable line (for unsafe endpoints: p and τ, or the colliding pair).
    start, goal : ndarray of shape (dof,)
    waypoints : ndarray of shape (k, dof)
        Vertices of the verified polyline (before smoothing), start first, goal last.
    regions : tuple of int
        Region sequence; indices ≥ the map's region count are query-local regions.
    cost : float
        Objective of the solution (length or energy); ``inf`` on failure.
    lower_bound : float or None
        A proven lower bound on the optimal cost, when known.
    path_length : float
        Joint-space length of the polyline (rad).
    trajectory : Trajectory or None
    pdf_score : float or None
        Minimum true p over the trajectory samples (over the verified path samples if no
        trajectory was computed).
    plan_time_s : float
        Attach + solve + verify (without time parameterization).
    timings : dict of str to float
        Per step, s.
    n_repairs : int
    attached : dict
        ``{"start": "region" | "grown", "goal": ...}``.
    n_verified : int
        Path samples checked by the final verification.
    smoothed : bool
        Whether the trajectory is the smooth (Bézier) one.
    """

    success: bool
    status: str
    message: str
    start: FloatArray
    goal: FloatArray
    waypoints: FloatArray
    regions: tuple[int, ...] = ()
    cost: float = float("inf")
    lower_bound: float | None = None
    path_length: float = float("nan")
    trajectory: Trajectory | None = None
    pdf_score: float | None = None
    plan_time_s: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)
    n_repairs: int = 0
    attached: dict[str, str] = field(default_factory=dict)
    n_verified: int = 0
    smoothed: bool = False

    def to_json(self, *, trajectory_samples: bool = True) -> dict[str, Any]:
        """The ``tango plan --json`` object (DESIGN §4)."""
        traj: dict[str, Any] | None = None
        if self.trajectory is not None:
            t = self.trajectory
            traj = {"duration_s": t.duration_s, "method": t.method, "n_samples": len(t.times),
                    "max_vel_ratio": t.max_vel_ratio, "max_acc_ratio": t.max_acc_ratio}
            if trajectory_samples:
                traj["times"] = t.times.tolist()
                traj["positions"] = t.positions.tolist()
        return {
            "success": self.success,
            "status": self.status,
            "message": self.message,
            "start": self.start.tolist(),
            "goal": self.goal.tolist(),
            "waypoints": self.waypoints.tolist(),
            "n_waypoints": int(self.waypoints.shape[0]),
            "trajectory": traj,
            "pdf_score": self.pdf_score,
            "path_length": self.path_length,
            "cost": self.cost,
            "lower_bound": self.lower_bound,
            "plan_time_s": self.plan_time_s,
            "timings_s": self.timings,
            "regions": list(self.regions),
            "n_repairs": self.n_repairs,
            "attached": self.attached,
            "n_verified_samples": self.n_verified,
            "smoothed": self.smoothed,
        }


class PlanningWorkspace:
    """Per-query scratch on a read-only map (pinocchio's Model/Data split).

    A workspace holds the query-local regions (attached start/goal, repaired regions) and the
    graph built from them; the map itself is never modified. A workspace serves one thread at a
    time (a lock enforces it); use one workspace per thread for parallel queries.

    Parameters
    ----------
    cspace_map : CSpaceMap
    """

    def __init__(self, cspace_map: CSpaceMap) -> None:
        self.map = cspace_map
        self._lock = threading.Lock()
        opts = cspace_map.provenance.get("options", {})
        self.iris_options = IrisOptions(
            n_iterations=int(opts.get("iris_iterations", 2)), n_workers=1,
            certificate=CertificateOptions(epsilon=cspace_map.certificate.epsilon,
                                           delta=cspace_map.certificate.delta,
                                           max_refinements=int(opts.get("max_refinements", 3))))
        self.min_radius = float(opts.get("min_edge_radius", 1e-3))
        self._hulls = list(cspace_map.obstacle_hulls)
        regions = cspace_map.regions
        self._A = np.vstack([P.A for P in regions]) if regions else np.zeros((0, 1))
        self._b = np.concatenate([P.b for P in regions]) if regions else np.zeros(0)
        self._row_start = np.cumsum([0] + [P.n_faces for P in regions[:-1]]).astype(np.int64)
        g = cspace_map.graph
        self._base_edges: dict[tuple[int, int], tuple[FloatArray, float]] = {
            (int(a), int(b)): (c, float(r))
            for (a, b), c, r in zip(g.edges.tolist(), g.centers, g.radii, strict=True)}

    # ------------------------------------------------------------------------- helpers
    def _containing(self, polys: list[Polytope], lo: FloatArray, hi: FloatArray,
                    x: FloatArray, tol: float, changed: set[int] | None = None) -> list[int]:
        """Regions containing ``x``: one stacked product for the map's unchanged regions, a
        loop over the query-local (added or regrown) ones."""
        n_base = self.map.graph.n_regions
        out: list[int] = []
        if n_base:
            ok = (self._A @ x - self._b <= tol).astype(np.int64)
            full = np.add.reduceat(ok, self._row_start) == np.diff(
                np.append(self._row_start, self._A.shape[0]))
            out = [int(k) for k in np.flatnonzero(full) if not changed or k not in changed]
        extra = set(range(n_base, len(polys))) | (changed or set())
        for k in sorted(extra):
            in_box = np.all(lo[k] <= x + tol) and np.all(hi[k] >= x - tol)
            if in_box and polys[k].contains(x, tol)[0]:
                out.append(k)
        return sorted(out)

    def _grow(self, seed: FloatArray, extra: FloatArray, rng: int) -> Polytope | None:
        m = self.map
        points = m.obstacle_points if extra.size == 0 else np.vstack([m.obstacle_points, extra])
        # certify against the map's stricter build threshold when the seed allows it
        strict = m.build_safe_set
        oracle = strict if strict(seed[None])[0] else m.safe_set
        # a safe seed inside a hull obstacle (a hull that swallowed safe space) or on top of an
        # obstacle point cannot be separated from it: leave those out for this query only; the
        # certificate still checks the region against the true safe set
        hulls = [h for h in self._hulls if not _in_hull(h, seed)]
        near = np.max(np.abs(points - seed), axis=1) > 1e-6 if points.size else None
        if near is not None:
            points = points[near]
        grown = grow_regions(seed[None], points, hulls, m.robot.lower, m.robot.upper,
                             self.iris_options, safe_set=oracle, rng=rng)
        if not grown.regions:
            return None
        return grown.regions[0].polytope

    def _edges_for(self, k: int, polys: list[Polytope], lo: FloatArray, hi: FloatArray,
                   alive: NDArray[np.bool_]) -> list[tuple[int, int, FloatArray, float]]:
        out = []
        overlap = np.all((lo <= hi[k]) & (hi >= lo[k]), axis=1) & alive
        overlap[k] = False
        for j in np.flatnonzero(overlap):
            c, r = polys[k].intersect(polys[j]).chebyshev()
            if r > self.min_radius:
                i0, j0 = (int(j), k) if j < k else (k, int(j))
                out.append((i0, j0, c, float(r)))
        return out

    def _connector(self, x: FloatArray, max_step: float, n_try: int = 10) -> FloatArray | None:
        """Entry point of a verified straight segment from ``x`` into one of the nearest map
        regions (by distance to their inscribed-ellipsoid centre), or None."""
        m = self.map
        if not m.ellipsoids:
            return None
        centres = np.array([e.d for e in m.ellipsoids])
        for k in np.argsort(np.linalg.norm(centres - x, axis=1))[:n_try]:
            P, d = m.regions[int(k)], centres[int(k)]
            slack = P.A @ x - P.b                     # > 0 on the faces x violates
            rate = P.A @ (d - x)                      # < 0 where moving to d helps
            viol = slack > 0
            if np.any(viol & (rate >= 0)):
                continue
            t = float(np.max(slack[viol] / -rate[viol])) if viol.any() else 0.0
            entry = x + min(1.0, t + 1e-6) * (d - x)
            if not P.contains(entry, 1e-9)[0]:
                continue
            if verify_path(densify(np.vstack([x, entry]), max_step), m.safe_set).ok:
                return entry
        return None

    # ------------------------------------------------------------------------- the query
    def plan(self, start: ArrayLike, goal: ArrayLike, options: PlanOptions | None = None
             ) -> PlanResult:
        """Answer one query; see :func:`plan`."""
        with self._lock:
            return self._plan(start, goal, options or PlanOptions())

    def _plan(self, start: ArrayLike, goal: ArrayLike, opts: PlanOptions) -> PlanResult:
        t0 = time.perf_counter()
        m = self.map
        robot = m.robot
        s = robot.check_configs(start)[0]
        g = robot.check_configs(goal)[0]
        empty = np.zeros((0, robot.dof))
        timings: dict[str, float] = {}

        def fail(status: str, message: str, **kw: Any) -> PlanResult:
            return PlanResult(False, status, message, s, g, kw.pop("waypoints", empty),
                              plan_time_s=time.perf_counter() - t0, timings=timings, **kw)

        # 1. endpoints must be safe
        rep = m.safe_set.classify(np.vstack([s, g]))
        for name, i in (("start", 0), ("goal", 1)):
            if not rep.safe[i]:
                if rep.collides[i]:
                    pairs = robot.colliding_pairs((s, g)[i])
                    why = ", ".join(f"{a}–{b}" for a, b in pairs[:3]) or "self-collision"
                    msg = f"{name} configuration is in self-collision ({why})"
                else:
                    msg = (f"{name} configuration is not safe: p = {rep.p[i]:.4g} < τ = "
                           f"{m.safe_set.tau:.4g} (too close to a singularity)")
                return fail(f"{name}_unsafe", msg)

        # 2. attach
        ta = time.perf_counter()
        polys = list(m.regions)
        lo = np.array(m.box_lower).reshape(-1, robot.dof)
        hi = np.array(m.box_upper).reshape(-1, robot.dof)
        seeds = [np.array(x) for x in m.seeds]
        alive = np.ones(len(polys), dtype=bool)
        edges = dict(self._base_edges)  # shallow copy: query-local changes only
        tol = 1e-9
        attached: dict[str, str] = {}
        endpoint_regions: dict[str, list[int]] = {}
        connectors: dict[str, FloatArray] = {}
        for name, x in (("start", s), ("goal", g)):
            inside = self._containing(polys, lo, hi, x, tol)
            if inside:
                attached[name] = "region"
                endpoint_regions[name] = inside
                continue
            if not opts.attach:
                timings["attach"] = time.perf_counter() - ta
                return fail("attach_failed", f"{name} is in no map region (attach disabled)",
                            attached=attached)
            P = self._grow(x, empty, rng=0)
            if P is None or not P.contains(x, tol)[0]:
                # no certified region at the point: connect it by a straight, densely verified
                # segment to the nearest map region it can see
                entry = self._connector(x, opts.max_step)
                if entry is None:
                    timings["attach"] = time.perf_counter() - ta
                    return fail("attach_failed", f"could not grow a certified region at the "
                                f"{name} and no verified straight connection to a region exists",
                                attached=attached)
                connectors[name] = entry
                attached[name] = "connector"
                continue
            polys.append(P)
            blo, bhi = _box(P)
            lo, hi = np.vstack([lo, blo]), np.vstack([hi, bhi])
            seeds.append(x.copy())
            alive = np.append(alive, True)
            k = len(polys) - 1
            for i0, j0, c, r in self._edges_for(k, polys, lo, hi, alive):
                edges[(i0, j0)] = (c, r)
            attached[name] = "grown"
            endpoint_regions[name] = [k]
        # the points the graph search starts and ends at (a connector's entry point if any)
        s_eff = connectors.get("start", s)
        g_eff = connectors.get("goal", g)
        # a region grown for the start may also contain the goal (and vice versa)
        for name, x in (("start", s_eff), ("goal", g_eff)):
            endpoint_regions[name] = self._containing(polys, lo, hi, x, tol)
        regrown: set[int] = set()
        timings["attach"] = time.perf_counter() - ta

        # 3-4. solve, verify, repair
        extra: dict[int, list[FloatArray]] = {}
        n_repairs = 0
        sol: PathSolution | None = None
        gcs_opts = opts.gcs_options()
        timings["solve"] = 0.0
        timings["verify"] = 0.0
        while True:
            # an unchanged graph is the map's own, whose solver workspace is cached across queries
            changed = len(polys) > m.graph.n_regions or n_repairs > 0
            graph = _graph(polys, edges, alive) if changed else m.graph
            S = [k for k in endpoint_regions["start"] if alive[k]]
            T = [k for k in endpoint_regions["goal"] if alive[k]]
            if not S or not T:
                return fail("no_path", "an endpoint lost its region during repair",
                            attached=attached, n_repairs=n_repairs)
            t1 = time.perf_counter()
            sol = solve_shortest_path(graph, s_eff, g_eff, S, T, gcs_opts)
            timings["solve"] += time.perf_counter() - t1
            if not sol.success:
                return fail(sol.status, sol.message, attached=attached, n_repairs=n_repairs,
                            lower_bound=sol.lower_bound)
            if opts.clearance > 0.0:
                sol = _with_clearance(sol, polys, s_eff, g_eff, opts.clearance, gcs_opts.cost)
            t2 = time.perf_counter()
            wps = _with_connectors(np.array(sol.waypoints), s, g, connectors)
            pts = densify(wps, opts.max_step)
            check = verify_path(pts, m.safe_set)
            timings["verify"] += time.perf_counter() - t2
            if check.ok:
                break
            if n_repairs >= opts.max_repairs:
                return fail("verification_failed",
                            f"path still unsafe after {n_repairs} repairs: {check.message}",
                            waypoints=wps, regions=sol.regions,
                            attached=attached, n_repairs=n_repairs)
            # regrow each path region that contains an unsafe sample (query-local)
            t3 = time.perf_counter()
            bad = pts[~m.safe_set(pts)]
            for k in set(sol.regions):
                hit = bad[polys[k].contains(bad, 1e-9)]
                if hit.shape[0] == 0:
                    continue
                extra.setdefault(k, []).extend(hit)
                for key in [e for e in edges if k in e]:
                    del edges[key]
                if k in regrown:
                    # regrown once and still crossed by an unsafe stretch: drop it (query-local)
                    alive[k] = False
                    continue
                P = self._grow(seeds[k], np.array(extra[k]), rng=1 + n_repairs)
                if P is None or np.any(P.contains(np.array(extra[k]), 0.0)):
                    alive[k] = False
                    continue
                polys[k] = P
                regrown.add(k)
                lo[k], hi[k] = _box(P)
                for i0, j0, c, r in self._edges_for(k, polys, lo, hi, alive):
                    edges[(i0, j0)] = (c, r)
            for name, x in (("start", s_eff), ("goal", g_eff)):
                endpoint_regions[name] = self._containing(polys, lo, hi, x, tol, regrown)
            timings["repair"] = timings.get("repair", 0.0) + time.perf_counter() - t3
            n_repairs += 1
        plan_time = time.perf_counter() - t0
        length = path_cost(wps, "length")
        cost = sol.cost
        if "start" in connectors:
            cost += path_cost(np.vstack([s, connectors["start"]]), opts.cost)
        if "goal" in connectors:
            cost += path_cost(np.vstack([connectors["goal"], g]), opts.cost)
        pdf = check.min_p
        traj: Trajectory | None = None
        smoothed = False
        status, message = "solved", sol.message

        # 5. trajectory (optionally smooth), re-checked
        if opts.time_parameterize or opts.smooth:
            t4 = time.perf_counter()
            seq_polys = [polys[k] for k in sol.regions]
            if opts.smooth and connectors:
                message += "; smoothing skipped (an endpoint is attached by a connector segment)"
            elif opts.smooth:
                sm = smooth_trajectory(polys, sol.regions, s, g, robot.velocity_limits,
                                       robot.acceleration_limits, SmoothOptions(),
                                       opts.trajectory)
                if sm.success and sm.trajectory is not None:
                    tc = verify_path(sm.trajectory.positions, m.safe_set)
                    if tc.ok:
                        traj, smoothed = sm.trajectory, True
                        pdf = tc.min_p
                    else:
                        message += f"; smooth trajectory rejected ({tc.message})"
                else:
                    message += f"; smoothing failed ({sm.message})"
            if traj is None and opts.time_parameterize:
                traj = time_parameterize(wps, robot.velocity_limits, robot.acceleration_limits,
                                         opts.trajectory, regions=seq_polys)
                tc = verify_path(traj.positions, m.safe_set)
                if not tc.ok and opts.trajectory.method == "blend":
                    # a blended corner left the safe set: fall back to the exact polyline
                    traj = time_parameterize(wps, robot.velocity_limits,
                                             robot.acceleration_limits,
                                             TrajectoryOptions(method="stop",
                                                               max_step=opts.trajectory.max_step,
                                                               speed=opts.trajectory.speed))
                    tc = verify_path(traj.positions, m.safe_set)
                if not tc.ok:
                    status, message = "trajectory_failed", f"trajectory unsafe: {tc.message}"
                pdf = tc.min_p
            timings["trajectory"] = time.perf_counter() - t4
        return PlanResult(
            success=status == "solved", status=status, message=message, start=s, goal=g,
            waypoints=wps, regions=sol.regions, cost=cost, lower_bound=sol.lower_bound,
            path_length=length, trajectory=traj, pdf_score=pdf, plan_time_s=plan_time,
            timings=timings, n_repairs=n_repairs, attached=attached, n_verified=check.n_checked,
            smoothed=smoothed)


def _with_clearance(sol: PathSolution, polys: list[Polytope], s: FloatArray, g: FloatArray,
                    clearance: float, cost: Literal["length", "energy"]) -> PathSolution:
    """Re-solve ``sol``'s region sequence with crossing points away from region faces.

    Each region of the sequence is shrunk by ``clearance`` times its Chebyshev radius (its
    inequalities tightened, ``b − r``); the endpoints stay where they are (the first and last
    segments lie in the unshrunk end regions by convexity). Falls back to ``sol`` when the shrunk
    program is infeasible even at a quarter of the clearance.
    """
    from dataclasses import replace as dc_replace

    from tango_planner.planning.gcs import clean_waypoints
    from tango_planner.planning.restriction import solve_restriction

    seq = list(sol.regions)
    if len(seq) < 2:
        return sol
    radius = {k: max(polys[k].chebyshev()[1], 0.0) for k in set(seq)}
    # the full clearance can empty an intersection: halve it until the program is feasible
    for c in (clearance, clearance / 2, clearance / 4):
        local = [Polytope(polys[k].A, polys[k].b - c * radius[k]) for k in seq]
        res = solve_restriction(local, list(range(len(seq))), s, g, cost)
        if res.success and np.all(np.isfinite(res.points)):
            return dc_replace(sol, points=res.points, waypoints=clean_waypoints(res.points),
                              cost=res.cost)
    return sol


def _with_connectors(wps: FloatArray, s: FloatArray, g: FloatArray,
                     connectors: dict[str, FloatArray]) -> FloatArray:
    """Prepend/append the straight connector segments of endpoints attached by connector."""
    parts = []
    if "start" in connectors:
        parts.append(s[None])
    parts.append(wps)
    if "goal" in connectors:
        parts.append(g[None])
    return np.vstack(parts)


def _in_hull(vertices: FloatArray, x: FloatArray) -> bool:
    """Whether ``x`` lies in the convex hull of ``vertices`` (one small LP; box test first)."""
    if np.any(x < vertices.min(axis=0)) or np.any(x > vertices.max(axis=0)):
        return False
    from scipy.optimize import linprog

    k = vertices.shape[0]
    res = linprog(np.zeros(k), A_eq=np.vstack([vertices.T, np.ones((1, k))]),
                  b_eq=np.concatenate([x, [1.0]]), bounds=[(0, None)] * k, method="highs")
    return bool(res.status == 0)


def _box(P: Polytope) -> tuple[FloatArray, FloatArray]:
    from tango_planner.regions.polytope import bounding_box

    lo, hi = bounding_box(P.A, P.b)
    return np.asarray(lo), np.asarray(hi)


def _graph(polys: list[Polytope], edges: dict[tuple[int, int], tuple[FloatArray, float]],
           alive: NDArray[np.bool_]) -> RegionGraph:
    keys = sorted(k for k in edges if alive[k[0]] and alive[k[1]])
    n = polys[0].n_dim
    return RegionGraph(regions=tuple(polys), edges=np.array(keys, dtype=np.int64).reshape(-1, 2),
                       centers=np.array([edges[k][0] for k in keys]).reshape(-1, n),
                       radii=np.array([edges[k][1] for k in keys]))


def plan(cspace_map: CSpaceMap, start: ArrayLike, goal: ArrayLike,
         options: PlanOptions | None = None, *, workspace: PlanningWorkspace | None = None
         ) -> PlanResult:
    """Plan a verified, time-parameterized path from ``start`` to ``goal`` on a map.

    Parameters
    ----------
    cspace_map : CSpaceMap
        Read-only; never modified.
    start, goal : array_like of shape (dof,)
        Joint configurations in rad.
    options : PlanOptions, optional
    workspace : PlanningWorkspace, optional
        Reuse a workspace across queries (one per thread).

    Returns
    -------
    PlanResult
        ``success`` only if the returned polyline passed the dense verification with the true
        metric, self-collision and limits (and the trajectory its re-check).

    Raises
    ------
    InputError
        Start or goal of the wrong length, not finite, or outside the joint limits.
    ConfigError
        Invalid options.
    """
    ws = workspace if workspace is not None else PlanningWorkspace(cspace_map)
    if ws.map is not cspace_map:
        raise ConfigError("the workspace belongs to another map")
    return ws.plan(start, goal, options)
