"""Planning queries on a C-space map (paper §V-C, Alg. 2): attach, solve, verify, time-parameterize.

:meth:`PlanningWorkspace.plan` answers one start/goal query from the region graph in three steps,
each returning a small typed value (the public :func:`~tango_planner.planning.session.plan` and
:meth:`Planner.plan <tango_planner.planning.session.Planner.plan>` add the fallback for queries the
graph misses):

1. **attach** (:meth:`PlanningWorkspace.attach` → :class:`Attachment`): the input is validated
   (wrong length, NaN, outside the limits → :class:`InputError`); an unsafe start or goal
   (self-colliding, or ``p < τ``) is a status, not an exception. A point inside a map region
   connects there. Otherwise (``attach_order="connector"``, the default) a straight connector
   segment from the point to the closest point of one of the 8 nearest map regions is verified
   densely (≤ ``max_step`` rad) against the safe set and joins the path; if none is free,
   connectors to the 9th–32nd nearest regions come next, then, if the robot has a scene,
   *escape moves* (:mod:`~tango_planner.planning.escape`: the TCP retreats along the tool axis
   or moves up, in Cartesian steps, until a region or a connector is reached); last, a region
   is grown at the point with the map's obstacles (IRIS, certified as in the build) *for this
   query only* and added to a query-local copy of the region graph
   (:meth:`RegionGraph.add_region <tango_planner.graph.region_graph.RegionGraph.add_region>`).
   A grown region that intersects no other region is discarded (it would leave the endpoint cut
   off). ``attach_order="grow"`` tries the region first and the connectors (32) second;
2. **solve and repair** (:meth:`PlanningWorkspace.solve_and_repair` → :class:`VerifiedPath`):
   the shortest path through the graph of convex sets
   (:func:`~tango_planner.planning.gcs.solve_shortest_path`), optionally pushed away from region
   faces (``clearance``), is verified densely (≤ ``max_step`` rad, ∞-norm) with the true metric,
   self-collision and limits. A failing path is never returned as a success: each region of the
   path that contains a violating sample is regrown with the violating samples as extra point
   obstacles (query-local, :meth:`RegionGraph.replace_region`; dropped with
   :meth:`RegionGraph.drop_region` if that fails) and the query is solved again, up to
   ``max_repairs`` times;
3. **parameterize** (:meth:`PlanningWorkspace.parameterize` → :class:`TimedPath`): by default
   jerk-limited (Ruckig), rest to rest, within the robot's velocity, acceleration and jerk
   limits (``stop``/``blend``: TOPPRA; optionally the smooth Bézier trajectory), re-checked; the
   PDF score is the minimum true ``p`` over the samples.

Options are resolved once per robot (:meth:`PlanOptions.resolved`: the default timing, the
robot's jerk limits, one sample spacing ``max_step``), so every entry point (the function, the
session, ``tango plan``, its batch mode and ``tango serve``) answers with the same options.

The map is never modified: the query-local graph lives in the step values, and the solver
workspace of the map's graph (:class:`~tango_planner.planning.gcs.GcsWorkspace`) is scratch held
by the :class:`PlanningWorkspace` (shared read-only between a session's threads), not by the map.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from dataclasses import replace as dc_replace
from enum import StrEnum
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._format import to_jsonable
from tango_planner.errors import ConfigError, SolverError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.planning.escape import escape_path
from tango_planner.planning.fallback import FallbackOptions
from tango_planner.planning.gcs import GcsWorkspace, solve_shortest_path, solver_entry
from tango_planner.planning.restriction import path_cost, solve_restriction
from tango_planner.planning.scene_view import SceneMap, cut_graph
from tango_planner.planning.shortcut import shortcut_path
from tango_planner.planning.smooth import SmoothOptions, smooth_trajectory
from tango_planner.planning.solution import GcsOptions, PathSolution, clean_waypoints
from tango_planner.planning.trajectory import Trajectory, TrajectoryOptions, time_parameterize
from tango_planner.planning.verify import PathCheck, densify, verify_path
from tango_planner.regions.certify import sample_uniform
from tango_planner.regions.iris import Region, grow_regions
from tango_planner.regions.polytope import Polytope
from tango_planner.tt._blas import one_blas_thread

if TYPE_CHECKING:
    from tango_planner.robots.robot import Robot

__all__ = ["DEFAULT_TIMING", "Attachment", "PlanOptions", "PlanResult", "PlanStatus",
           "PlanningWorkspace", "TimedPath", "VerifiedPath"]

FloatArray = NDArray[np.float64]
#: Containment tolerance of the attach step (on ``A x ≤ b``).
_ATTACH_TOL = 1e-9
#: Regions the first connector tries, and all connectors together (the second try looks at the
#: 9th to 32nd nearest).
_CONNECTOR_TRY = 8
_WIDE_CONNECTOR_TRY = 32
#: :attr:`PlanOptions.max_cuts` resolved on maps of at most :data:`CUTS_MAX_EDGES` edges (0 on
#: larger ones, where a cut round's line-graph rebuild costs ~0.5 CPU s; see the option).
CUTS_SMALL_GRAPH = 12
CUTS_MAX_EDGES = 4000
#: Uniform samples of a region cut during repair whose colliding ones join the cut.
_CUT_SAMPLES = 48
#: Refinements of a region grown during a query (an endpoint's, a repair's) at most: the build
#: may refine more (panda7: 8), but a query pays for each in latency (a refinement adds the
#: unsafe samples and grows again; in a 10 000-object scene one grow with 8 refinements took
#: ~86 CPU s). The certificate keeps its ε and δ (its per-test δ is δ / (refinements + 1), so
#: each test needs fewer samples); a region that does not certify within them is not used.
QUERY_MAX_REFINEMENTS = 2
#: The time parameterization of every entry point unless asked otherwise: jerk-limited (Ruckig),
#: what a controller can follow (``smooth`` queries default to ``stop``, see
#: :meth:`PlanOptions.resolved`).
DEFAULT_TIMING: Literal["jerk"] = "jerk"


class PlanStatus(StrEnum):
    """Every status a query can end with (the values are the JSON strings of ``tango plan``)."""

    #: A path was found, passed the dense verification, and its trajectory the re-check.
    SOLVED = "solved"
    #: The start is in self-collision or has ``p < τ``.
    START_UNSAFE = "start_unsafe"
    #: The goal is in self-collision or has ``p < τ``.
    GOAL_UNSAFE = "goal_unsafe"
    #: An endpoint is in no map region and neither a certified region nor a verified connector
    #: segment could attach it (or ``attach=False``).
    ATTACH_FAILED = "attach_failed"
    #: Start and goal are not connected in the region graph (also: an endpoint lost its last
    #: region during repair, or Drake's rounding found no path).
    NO_PATH = "no_path"
    #: Every convex program of the solver failed.
    SOLVER_FAILED = "solver_failed"
    #: ``solver="gcs-relaxation"`` only: the relaxation hit ``relaxation_time_limit_s``.
    TIMEOUT = "timeout"
    #: The path still failed the dense verification after ``max_repairs`` repairs.
    VERIFICATION_FAILED = "verification_failed"
    #: The path was verified but its time-parameterized trajectory left the safe set.
    TRAJECTORY_FAILED = "trajectory_failed"
    #: A goal pose has no safe IK solution: the message names the cause (unreachable, in
    #: collision, below τ; see :mod:`~tango_planner.planning.ik`).
    NO_IK_SOLUTION = "no_ik_solution"
    #: An approach or retreat move (straight along the tool axis) left the safe set.
    CARTESIAN_FAILED = "cartesian_failed"


@dataclass(frozen=True)
class PlanOptions:
    """Options of a planning query.

    Attributes
    ----------
    gcs : GcsOptions
        The shortest-path solver: which cost (``length``/``energy``) and which solver
        (``restriction``/``gcs-relaxation``), and its tuning. The only place that says so;
        :attr:`cost` and :attr:`solver` read it.
    smooth : bool
        Bézier trajectory through the chosen regions (Drake ``GcsTrajectoryOptimization``
        restriction, C¹, timed by TOPPRA), verified like the polyline; falls back to the
        polyline if it fails.
    time_parameterize : bool
        Compute the trajectory (the benchmark of query time turns it off).
    trajectory : TrajectoryOptions or None
        Time-parameterization options: ``jerk`` (Ruckig, jerk-limited, rest at each vertex),
        ``stop`` (TOPPRA-equivalent trapezoids, rest at each vertex) or ``blend`` (corners
        blended inside the regions, TOPPRA), and the ``speed`` fraction of the limits. None
        (default): what :meth:`resolved` makes of it, ``jerk`` at full speed with the robot's
        jerk limits (``stop`` with ``smooth``: the polyline's timing when smoothing fails).
        ``method="jerk"`` without ``jerk_limits`` gets the robot's; the samples' spacing is
        always :attr:`max_step` (the ``max_step`` of these options is replaced).
    max_step : float
        Verification spacing in rad (∞-norm), > 0 (at most 0.01 is sensible), of the path, of
        the trajectory's samples (which are re-checked) and of connectors and escape moves. The
        default 0.005 is finer because a self-collision sliver about 0.007 rad long was seen to
        slip between 0.01-rad samples on panda4 (``tango bench plan``, pair 40).
    max_repairs : int
        Re-solves after a failed verification whose repair regrew or dropped a region (≥ 0).
    max_cuts : int or None
        Re-solves after a failed verification whose repair only cut regions (≥ 0): on the map's
        view in a query scene, a path through regions that the scene's objects block has those
        regions cut by the separating planes of its colliding samples (closed form;
        :mod:`~tango_planner.planning.scene_view`) and is solved again. Each round builds the
        solver's line graph of the cut graph again, which costs about as much as the graph is
        large. None (default): :meth:`resolved` makes it :data:`CUTS_SMALL_GRAPH` on a map of
        at most :data:`CUTS_MAX_EDGES` edges and 0 on larger ones — measured on panda4
        (2 316 edges, 30 queries blocked by a box, graph only: 1 → 20 solved with 12 rounds,
        0.16 CPU s each) and panda7 (11 219 edges, 11 MotionBenchMaker problems: 9 solved with
        0 rounds at 2.0 CPU s median, 10 with 4 at 4.8 CPU s, the extra one by the fallback).
    attach : bool
        Attach a safe start/goal outside every map region (by a connector segment or a
        query-local region); False stops such a query with ``attach_failed``.
    attach_order : {"connector", "grow"}
        What is tried first for an endpoint outside every region. ``"connector"``: a straight,
        densely verified segment to the closest point of a nearby region (about 1 ms; the
        segment is checked, not certified, like every returned path), then a grown region.
        ``"grow"``: a certified query-local region first (IRIS and its certificate: ~0.1 s per
        endpoint on panda4 and ~0.8 s on panda7, the solver may then use the whole region),
        then the connector. Measured with ``tango bench query`` (docs/results.md §13).
    escape_distance : float
        Largest TCP travel in m, ≥ 0, of the escape moves that attach an endpoint in a pocket of
        the scene (:mod:`~tango_planner.planning.escape`; robots with a scene and a serial-chain
        TCP only; 0 = none). Default 0.5 m (a grasp deep in a MotionBenchMaker box needs
        ≈ 0.4 m), measured with ``tango bench mbm`` (docs/results.md §12).
    clearance : float
        In [0, 1): after the graph search, re-solve the chosen region sequence with every
        crossing point kept this fraction of its regions' Chebyshev radii away from their faces
        (segments between such points stay inside the shrunk regions, away from the safe set's
        boundary, which raises the PDF score at some cost in length). 0 = the exact shortest
        path of the chosen sequence. Default 0.5, measured with ``tango bench plan`` (50 planar3
        pairs: median PDF score 0.0062 → 0.014, duration +7 %; 40 panda4 pairs: 0.333 → 0.42,
        duration +0 %).
    shortcut : float or None
        Length against quality (:mod:`~tango_planner.planning.shortcut`): shortcut the verified
        graph path greedily (the direct start–goal segment first) where every sample of a new
        segment keeps ``p ≥ τ + shortcut · (score − τ)``, ``score`` being the graph path's PDF
        score; in [0, 1]. 1 = shorter only where the PDF score does not fall; 0 = any segment
        in the safe set (the answer of RRT-Connect + simplification, shortest). None (default):
        the graph path as it is (quality first). Not with ``smooth``. The fallback's paths
        (:meth:`Planner.plan <tango_planner.planning.session.Planner.plan>`) are shortcut
        alike, from their own PDF score. A shortcut path leaves the regions, so the answer names
        none (``regions`` empty).
    fallback : FallbackOptions
        The verified RRT-Connect fallback for queries the region graph misses
        (:mod:`~tango_planner.planning.session`); ``FallbackOptions(enabled=False)`` answers
        from the graph alone (:meth:`PlanningWorkspace.plan` never runs it).
    """

    gcs: GcsOptions = field(default_factory=GcsOptions)
    smooth: bool = False
    time_parameterize: bool = True
    trajectory: TrajectoryOptions | None = None
    max_step: float = 0.005
    max_repairs: int = 3
    max_cuts: int | None = None
    attach: bool = True
    attach_order: Literal["connector", "grow"] = "connector"
    clearance: float = 0.5
    escape_distance: float = 0.5
    shortcut: float | None = None
    fallback: FallbackOptions = field(default_factory=FallbackOptions)

    def __post_init__(self) -> None:
        if not isinstance(self.gcs, GcsOptions):
            raise ConfigError(f"gcs must be a GcsOptions, got {type(self.gcs).__name__}")
        solver_entry(self.gcs.solver)
        if not isinstance(self.fallback, FallbackOptions):
            raise ConfigError(f"fallback must be a FallbackOptions, got "
                              f"{type(self.fallback).__name__}")
        if self.trajectory is not None and not isinstance(self.trajectory, TrajectoryOptions):
            raise ConfigError(f"trajectory must be a TrajectoryOptions or None, got "
                              f"{type(self.trajectory).__name__}")
        if not 0.0 <= self.clearance < 1.0:
            raise ConfigError(f"clearance must be in [0, 1), got {self.clearance}")
        if self.attach_order not in ("connector", "grow"):
            raise ConfigError(f"attach_order must be 'connector' or 'grow', got "
                              f"{self.attach_order!r}")
        if not (np.isfinite(self.max_step) and self.max_step > 0):
            raise ConfigError(f"max_step must be > 0, got {self.max_step}")
        if self.max_repairs < 0:
            raise ConfigError(f"max_repairs must be >= 0, got {self.max_repairs}")
        if self.shortcut is not None and not (
                isinstance(self.shortcut, (int, float)) and not isinstance(self.shortcut, bool)
                and 0.0 <= self.shortcut <= 1.0):
            raise ConfigError(f"shortcut must be None or in [0, 1], got {self.shortcut!r}")
        if self.max_cuts is not None and not (
                isinstance(self.max_cuts, int) and not isinstance(self.max_cuts, bool)
                and self.max_cuts >= 0):
            raise ConfigError(f"max_cuts must be None or an integer >= 0, got "
                              f"{self.max_cuts!r}")
        if not (np.isfinite(self.escape_distance) and self.escape_distance >= 0):
            raise ConfigError(f"escape_distance must be >= 0 (m), got {self.escape_distance}")

    @property
    def cost(self) -> Literal["length", "energy"]:
        """The path cost (``gcs.cost``)."""
        return self.gcs.cost

    @property
    def solver(self) -> str:
        """The shortest-path solver (``gcs.solver``)."""
        return self.gcs.solver

    def resolved(self, robot_or_map: Robot | CSpaceMap) -> PlanOptions:
        """These options with every per-robot default filled in (idempotent).

        The trajectory options become concrete: None → ``jerk`` (``stop`` with ``smooth``) at
        full speed; ``jerk`` without limits → the robot's jerk limits; the sample spacing →
        :attr:`max_step`. Every entry point plans with the resolved options, so they answer
        alike (``tango plan`` only parses its flags into a ``PlanOptions``).

        Parameters
        ----------
        robot_or_map : Robot or CSpaceMap
            The robot (or the map whose robot) the query runs on.

        Returns
        -------
        PlanOptions
        """
        robot = robot_or_map.robot if isinstance(robot_or_map, CSpaceMap) else robot_or_map
        out = self
        if self.max_cuts is None and isinstance(robot_or_map, CSpaceMap):
            small = robot_or_map.graph.n_edges <= CUTS_MAX_EDGES
            out = dc_replace(self, max_cuts=CUTS_SMALL_GRAPH if small else 0)
        traj = out.trajectory or TrajectoryOptions(
            method="stop" if out.smooth else DEFAULT_TIMING)
        jerk = traj.jerk_limits
        if traj.method == "jerk" and jerk is None:
            jerk = tuple(float(j) for j in robot.jerk_limits)
        traj = dc_replace(traj, jerk_limits=jerk, max_step=self.max_step)
        return out if traj == out.trajectory else dc_replace(out, trajectory=traj)

    @property
    def timing(self) -> TrajectoryOptions:
        """The resolved trajectory options (after :meth:`resolved`).

        Raises
        ------
        ConfigError
            The options were not resolved.
        """
        if self.trajectory is None:
            raise ConfigError("PlanOptions.trajectory is None; hint: plan with "
                              "options.resolved(robot) (Planner and plan() do)")
        return self.trajectory


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Result of a query: a status, never an exception for "no path".

    Attributes
    ----------
    success : bool
        ``status == "solved"``: a path was found and passed the dense verification (and the
        trajectory its re-check).
    status : PlanStatus
        One of (see :class:`PlanStatus`): ``solved``; ``start_unsafe`` / ``goal_unsafe`` (the
        endpoint collides or has ``p < τ``); ``attach_failed`` (an endpoint outside every region
        could not be attached); ``no_path`` (not connected, or an endpoint lost its region in a
        repair, or the relaxation's rounding found no path); ``solver_failed`` (every convex
        program failed); ``timeout`` (``gcs-relaxation`` hit its time limit);
        ``verification_failed`` (still unsafe after ``max_repairs`` repairs);
        ``trajectory_failed`` (the verified path's trajectory left the safe set);
        ``no_ik_solution`` (a goal pose without a safe IK solution); ``cartesian_failed`` (an
        approach or retreat move left the safe set).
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
        ``{"start": "region" | "grown" | "connector", "goal": ...}``.
    n_verified : int
        Path samples checked by the final verification.
    smoothed : bool
        Whether the trajectory is the smooth (Bézier) one.
    robot : str
        The map's robot.
    fallback : str or None
        ``None``: the region graph's own answer; otherwise the graph missed the query and this
        fallback answered it (successfully or not): ``"rrtconnect-endpoint"``,
        ``"rrtconnect-bridge"`` or ``"rrtconnect"`` (see :mod:`~tango_planner.planning.session`).
    graph_status : str or None
        The graph planner's status when the fallback ran (e.g. ``"no_path"``), else None.
    scene : dict or None
        The scene the answer was planned and verified in (set by the session, see
        :meth:`SceneView.to_json <tango_planner.planning.scene_view.SceneView.to_json>`):
        ``sha256`` (its fingerprint), ``n_objects``, ``n_attached``, region counts and
        ``regions_certified`` (every map region of the path is certified for the scene);
        ``None``: planned without a scene.
    goal_info : dict
        Pose goals, goal sets and Cartesian moves (:mod:`~tango_planner.planning.goals`): the
        JSON objects ``goal_pose``, ``goal_set`` and ``cartesian`` (absent keys are null).
    """

    success: bool
    status: PlanStatus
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
    robot: str = ""
    fallback: str | None = None
    graph_status: str | None = None
    scene: dict[str, Any] | None = None
    goal_info: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", PlanStatus(self.status))

    def to_json(self, *, trajectory_samples: bool = True) -> dict[str, Any]:
        """The ``tango plan --json`` object: every field of docs/json.md, as plain JSON values
        (numpy converted, a non-finite float as None). The entry points only add their envelope
        (``written``; ``id`` and ``line``; ``id``).

        Parameters
        ----------
        trajectory_samples : bool
            Include the trajectory's ``times`` and ``positions`` (``POST
            /plan?trajectory_samples=false`` leaves them out).

        Returns
        -------
        dict
        """
        traj: dict[str, Any] | None = None
        if self.trajectory is not None:
            t = self.trajectory
            traj = {"duration_s": t.duration_s, "method": t.method, "n_samples": len(t.times),
                    "max_vel_ratio": t.max_vel_ratio, "max_acc_ratio": t.max_acc_ratio,
                    "max_jerk_ratio": t.max_jerk_ratio, "speed": t.speed}
            if trajectory_samples:
                traj["times"] = t.times.tolist()
                traj["positions"] = t.positions.tolist()
        return to_jsonable({
            "robot": self.robot,
            "success": self.success,
            "status": self.status.value,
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
            "fallback": self.fallback,
            "graph_status": self.graph_status,
            "scene": self.scene,
            "goal_pose": self.goal_info.get("goal_pose"),
            "goal_set": self.goal_info.get("goal_set"),
            "cartesian": self.goal_info.get("cartesian"),
        })


@dataclass(frozen=True, eq=False)
class Stop:
    """A query that ends before success: its status, message and what is known so far."""

    status: PlanStatus
    message: str
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class Attachment:
    """Result of the attach step.

    Attributes
    ----------
    q_start, q_goal : ndarray of shape (dof,)
        The query's start and goal configurations.
    graph : RegionGraph
        The map's graph, or a query-local copy with the regions grown at the endpoints.
    seeds : tuple of ndarray
        Seed of every region of ``graph`` (for regrowth during repair).
    start, goal : ndarray of shape (dof,)
        Where the graph search starts and ends (a connector's entry point, if any).
    start_regions, goal_regions : ndarray of int64
        Regions of ``graph`` containing them.
    connectors : dict of str to ndarray
        ``"start"``/``"goal"`` → the verified polyline of shape ``(k, dof)`` from the endpoint
        (first row) to its entry point in a region (last row): one straight segment for a
        connector, the steps of an escape move and its connector for an escape.
    attached : dict of str to str
        ``"region"``, ``"grown"``, ``"connector"`` or ``"escape"`` per endpoint.
    solver_workspace : GcsWorkspace or None
        The solver workspace of ``graph`` when it is a query-local graph (the map's, extended
        by the grown regions; no rebuild), else None (the planning workspace holds the map
        graph's).
    """

    q_start: FloatArray
    q_goal: FloatArray
    graph: RegionGraph
    seeds: tuple[FloatArray, ...]
    start: FloatArray
    goal: FloatArray
    start_regions: NDArray[np.int64]
    goal_regions: NDArray[np.int64]
    connectors: dict[str, FloatArray]
    attached: dict[str, str]
    solver_workspace: GcsWorkspace | None = None


@dataclass(frozen=True, eq=False)
class VerifiedPath:
    """Result of the solve-and-repair step: a solution whose polyline passed verification.

    Attributes
    ----------
    solution : PathSolution
        The (clearance-adjusted) solution on ``graph``.
    graph : RegionGraph
        The graph it was solved on (query-local regions and repairs included).
    waypoints : ndarray of shape (k, dof)
        The verified polyline (connector segments included).
    check : PathCheck
        Its dense verification.
    n_repairs : int
    shortcut : (float, float) or None
        When :attr:`PlanOptions.shortcut` shortened the graph path: its length (rad) and PDF
        score before (``waypoints`` and ``check`` are the shortcut's; it may leave the
        solution's regions).
    """

    solution: PathSolution
    graph: RegionGraph
    waypoints: FloatArray
    check: PathCheck
    n_repairs: int
    shortcut: tuple[float, float] | None = None


@dataclass(frozen=True, eq=False)
class TimedPath:
    """Result of the parameterize step.

    Attributes
    ----------
    trajectory : Trajectory or None
        None when neither time parameterization nor smoothing was asked for.
    pdf_score : float
        Minimum true p over the trajectory samples (the path samples without a trajectory).
    smoothed : bool
    ok : bool
        The trajectory passed its re-check.
    message : str
        Notes to append to the solver's message (or the failure, when not ``ok``).
    """

    trajectory: Trajectory | None
    pdf_score: float
    smoothed: bool
    ok: bool
    message: str


@dataclass(eq=False)
class _RepairState:
    """Query-local state carried across repairs."""

    graph: RegionGraph
    seeds: tuple[FloatArray, ...]
    extra: dict[int, list[FloatArray]] = field(default_factory=dict)
    regrown: set[int] = field(default_factory=set)
    #: Map regions cut by scene collisions, as they are now.
    cut: dict[int, Region] = field(default_factory=dict)
    #: The solver workspace of the last repaired graph (derived from the one before).
    workspace: GcsWorkspace | None = None


class PlanningWorkspace:
    """Per-query scratch on a read-only map (pinocchio's Model/Data split).

    A workspace holds the options derived from the map for query-local region growth and the
    solver workspace of the map's region graph (built on first use, or given: a
    :class:`~tango_planner.planning.session.Planner` builds one and shares it, read-only,
    between the workspaces of its threads); the query-local graph lives in the step values. The
    map itself is never modified and carries no scratch. A workspace serves one thread at a time
    (a lock enforces it); use one workspace per thread for parallel queries.

    Parameters
    ----------
    cspace_map : CSpaceMap
    gcs_workspace : GcsWorkspace, optional
        The solver workspace of ``cspace_map.graph`` (e.g. shared by a session).

    Raises
    ------
    ConfigError
        ``gcs_workspace`` belongs to another graph.
    """

    def __init__(self, cspace_map: CSpaceMap, *,
                 gcs_workspace: GcsWorkspace | None = None) -> None:
        self.map = cspace_map
        self._lock = threading.Lock()
        # certified as in the build (the map's own resolved IRIS options, the same ε and δ),
        # grown inline, with at most QUERY_MAX_REFINEMENTS refinements
        iris = cspace_map.options.iris
        cert = dc_replace(iris.certificate, max_refinements=min(
            iris.certificate.max_refinements, QUERY_MAX_REFINEMENTS))
        self.iris_options = dc_replace(iris, n_workers=1, certificate=cert)
        self._hulls = list(cspace_map.obstacle_hulls)
        # all regions' faces stacked, for the connector's distance lower bounds
        polys = cspace_map.polytopes
        if polys:
            self._faces_A = np.vstack([P.A for P in polys])
            self._faces_b = np.concatenate([P.b for P in polys])
            self._face_start = np.cumsum([0] + [P.n_faces for P in polys[:-1]])
        if gcs_workspace is not None and gcs_workspace.graph is not cspace_map.graph:
            raise ConfigError("gcs_workspace belongs to another region graph than the map's")
        self._gcs_workspace = gcs_workspace

    def gcs_workspace(self, k_nearest: int) -> GcsWorkspace:
        """The solver workspace of the map's graph for this line-graph sparsification (kept
        for the next queries; rebuilt when ``k_nearest`` differs).

        Raises
        ------
        InputError
            The map has no regions.
        """
        ws = self._gcs_workspace
        if ws is None or ws.k_nearest != k_nearest:
            ws = GcsWorkspace.build(self.map.graph, k_nearest)
            self._gcs_workspace = ws
        return ws

    def _solver_workspace(self, graph: RegionGraph, att: Attachment, opts: PlanOptions
                          ) -> GcsWorkspace | None:
        """The solver workspace of ``graph`` if the solver uses one and it is known (a graph
        changed by a repair gets None: the solver builds its own)."""
        if not solver_entry(opts.solver).uses_workspace:
            return None
        if graph is self.map.graph:
            return self.gcs_workspace(opts.gcs.k_nearest)
        return att.solver_workspace if graph is att.graph else None

    def _repaired_workspace(self, st: _RepairState, att: Attachment, opts: PlanOptions
                            ) -> GcsWorkspace | None:
        """The solver workspace of the repair state's graph: the known one, else derived
        (:meth:`GcsWorkspace.derive`) from the workspace of the graph it was repaired from, so
        a repair round recomputes the line graph of the changed regions only."""
        ws = self._solver_workspace(st.graph, att, opts)
        if ws is not None or not solver_entry(opts.solver).uses_workspace:
            return ws
        if st.workspace is not None and st.workspace.graph is st.graph:
            return st.workspace
        base = st.workspace or att.solver_workspace or self.gcs_workspace(opts.gcs.k_nearest)
        st.workspace = base.derive(st.graph)
        return st.workspace

    # ------------------------------------------------------------------------- helpers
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

    def _connector(self, x: FloatArray, max_step: float, n_try: int = _CONNECTOR_TRY,
                   skip: int = 0) -> FloatArray | None:
        """Entry point of a verified straight segment from ``x`` into a nearby map region, or None.

        The regions ranked ``skip`` to ``n_try − 1`` by the smallest lower bound on their
        distance to ``x`` (the largest violation of a face; rows have unit length) give two
        candidate segments each: to the region's closest point (moved 0.1 % of the way to its
        inscribed-ellipsoid centre, so strictly inside) and towards that centre (entering at the
        first face crossed). They are tried PDF first: segments along which p does not fall
        below ``p(x)`` (sampled at ``2 max_step``), shortest first, then the others, highest
        minimum p first. The first segment whose samples, ≤ ``max_step`` apart, are all in the
        safe set wins.
        """
        m = self.map
        if not m.regions:
            return None
        lb = np.maximum.reduceat(self._faces_A @ x - self._faces_b, self._face_start)
        cand = [int(k) for k in np.argsort(lb, kind="stable")[skip:n_try]]
        entries: list[tuple[float, int, FloatArray]] = []
        for k in cand:
            P, d = m.polytopes[k], np.asarray(m.regions[k].ellipsoid.d, dtype=float)
            y = _closest_point(P, x)
            if y is not None:
                e = y + 1e-3 * (d - y)
                if P.contains(e, _ATTACH_TOL)[0]:
                    entries.append((float(np.linalg.norm(e - x)), 0, e))
            slack = P.A @ x - P.b                     # > 0 on the faces x violates
            rate = P.A @ (d - x)                      # < 0 where moving to d helps
            viol = slack > 0
            if np.any(viol & (rate >= 0)):
                continue
            t = float(np.max(slack[viol] / -rate[viol])) if viol.any() else 0.0
            e = x + min(1.0, t + 1e-6) * (d - x)
            if P.contains(e, _ATTACH_TOL)[0]:
                entries.append((float(np.linalg.norm(e - x)), 1, e))
        # PDF first: segments along which p stays at least p(x) come first, shortest first;
        # then the others, the highest minimum p first (p alone is cheap: about 1.5 µs per
        # configuration on panda7 against 26 µs for the collision checks)
        if not entries:
            return None
        density = m.safe_set.density
        p_x = float(density(x[None])[0]) * (1.0 - 1e-6)
        # p along every candidate in one batched call (small batches are slow per sample)
        samples = [densify(np.vstack([x, e]), 2.0 * max_step) for _, _, e in entries]
        p_all = density(np.vstack(samples))
        cuts = np.cumsum([len(v) for v in samples])[:-1]
        lows = [float(np.min(v)) for v in np.split(p_all, cuts)]
        ranked = []
        for (dist, kind, e), low in zip(entries, lows, strict=True):
            ranked.append(((low < p_x, -low if low < p_x else 0.0, dist, kind), e))
        ranked.sort(key=lambda r: r[0])
        # every candidate's coarse samples in one batched call (most candidates near objects
        # fail there), then the survivors in order, each checked in full
        segs = [densify(np.vstack([x, e]), max_step) for _, e in ranked]
        first = m.safe_set.first_all_safe(segs)
        return None if first is None else ranked[first][1]

    def _escape(self, x: FloatArray, opts: PlanOptions) -> FloatArray | None:
        """The polyline of an escape move from ``x`` to a region (see
        :mod:`~tango_planner.planning.escape`), or None (no scene, no tool frame, or no way
        out within ``opts.escape_distance``)."""
        if not self._can_escape(opts):
            return None
        robot = self.map.robot
        graph = self.map.graph
        tool_frame = robot.kinematics.tool_frame  # type: ignore[attr-defined]

        def entry(q: FloatArray) -> FloatArray | None:
            if graph.containing(q, _ATTACH_TOL).size:
                return q
            return self._connector(q, opts.max_step)

        out = escape_path(x, tool_frame, robot.lower, robot.upper, self.map.safe_set, entry,
                          distance=opts.escape_distance, max_step=opts.max_step)
        return None if out is None else out[0]

    # ------------------------------------------------------------------------- the steps
    def check_endpoints(self, s: FloatArray, g: FloatArray) -> Stop | None:
        """``start_unsafe`` / ``goal_unsafe`` with the reason, or None when both are safe.

        Parameters
        ----------
        s, g : ndarray of shape (dof,)
            Validated start and goal.

        Returns
        -------
        Stop or None
        """
        m = self.map
        rep = m.safe_set.classify(np.vstack([s, g]))
        for name, i in (("start", 0), ("goal", 1)):
            if rep.safe[i]:
                continue
            if rep.world_collides[i]:
                objs = m.robot.colliding_objects((s, g)[i])
                msg = (f"{name} configuration collides with the scene (object"
                       f"{'s' if len(objs) > 1 else ''} {', '.join(objs[:3]) or '?'})")
            elif rep.collides[i]:
                pairs = m.robot.colliding_pairs((s, g)[i])
                why = ", ".join(f"{a}–{b}" for a, b in pairs[:3]) or "self-collision"
                msg = f"{name} configuration is in self-collision ({why})"
            else:
                msg = _below_tau_message(name, float(rep.p[i]), m.safe_set)
            return Stop(PlanStatus(f"{name}_unsafe"), msg)
        return None

    def attach(self, s: FloatArray, g: FloatArray, opts: PlanOptions) -> Attachment | Stop:
        """Connect start and goal to the graph (see the module docstring, step 1).

        Parameters
        ----------
        s, g : ndarray of shape (dof,)
            Safe start and goal.
        opts : PlanOptions

        Returns
        -------
        Attachment or Stop
            ``attach_failed`` when an endpoint outside every region cannot be attached.

        Raises
        ------
        SolverError
            An LP of the region growth or of the edge builder failed.
        """
        graph = self.map.graph
        seeds = tuple(np.array(r.seed) for r in self.map.regions)
        attached: dict[str, str] = {}
        connectors: dict[str, FloatArray] = {}
        for name, x in (("start", s), ("goal", g)):
            if graph.containing(x, _ATTACH_TOL).size:
                attached[name] = "region"
                continue
            if not opts.attach:
                return Stop(PlanStatus.ATTACH_FAILED,
                            f"{name} is in no map region (attach disabled)", {"attached": attached})
            leg, how, grown = self._attach_one(x, graph, opts)
            if leg is not None:
                connectors[name] = leg
                attached[name] = how
                continue
            if grown is None:
                return Stop(PlanStatus.ATTACH_FAILED,
                            f"no verified connection from the {name} to a map region exists "
                            f"(straight connectors{', escape moves' * self._can_escape(opts)}) "
                            f"and no certified region connected to the map could be grown "
                            f"there", {"attached": attached})
            graph = grown
            seeds = (*seeds, x.copy())
            attached[name] = "grown"
        ext = None
        if graph is not self.map.graph and solver_entry(opts.solver).uses_workspace:
            # the query-local graph's solver workspace extends the map's (no rebuild)
            ext = self.gcs_workspace(opts.gcs.k_nearest).extend(graph)
        # the points the graph search starts and ends at (a connector's entry point if any);
        # a region grown for the start may also contain the goal (and vice versa)
        s_eff = connectors["start"][-1] if "start" in connectors else s
        g_eff = connectors["goal"][-1] if "goal" in connectors else g
        return Attachment(q_start=s, q_goal=g, graph=graph, seeds=seeds, start=s_eff, goal=g_eff,
                          start_regions=graph.containing(s_eff, _ATTACH_TOL),
                          goal_regions=graph.containing(g_eff, _ATTACH_TOL),
                          connectors=connectors, attached=attached, solver_workspace=ext)

    def _can_escape(self, opts: PlanOptions) -> bool:
        robot = self.map.robot
        return (robot.world is not None and opts.escape_distance > 0
                and hasattr(robot.kinematics, "tool_frame"))

    def _attach_one(self, x: FloatArray, graph: RegionGraph, opts: PlanOptions
                    ) -> tuple[FloatArray | None, str, RegionGraph | None]:
        """Attach one endpoint outside every region: ``(polyline, how, None)`` for a connector
        or an escape move, ``(None, "grown", graph with the grown region)``, or
        ``(None, "", None)`` when nothing attaches it."""
        step = opts.max_step

        def grow() -> RegionGraph | None:
            P = self._grow(x, np.zeros((0, x.shape[0])), rng=0)
            if P is None or not P.contains(x, _ATTACH_TOL)[0]:
                return None
            g2 = graph.add_region(P)
            # a region touching no other would leave the endpoint cut off
            return g2 if np.any(g2.edges == g2.n_regions - 1) else None

        def seg(e: FloatArray | None) -> FloatArray | None:
            return None if e is None else np.vstack([x, e])

        if opts.attach_order == "grow":
            grown = grow()
            if grown is not None:
                return None, "grown", grown
            leg = seg(self._connector(x, step, n_try=_WIDE_CONNECTOR_TRY))
            return (leg, "connector", None) if leg is not None else (None, "", None)
        leg = seg(self._connector(x, step))
        if leg is not None:
            return leg, "connector", None
        leg = seg(self._connector(x, step, n_try=_WIDE_CONNECTOR_TRY, skip=_CONNECTOR_TRY))
        if leg is not None:
            return leg, "connector", None
        leg = self._escape(x, opts)
        if leg is not None:
            return leg, "escape", None
        grown = grow()
        return (None, "grown", grown) if grown is not None else (None, "", None)

    def _violations(self, st: _RepairState, sol: PathSolution, pts: FloatArray
                    ) -> tuple[dict[int, FloatArray], dict[int, FloatArray]]:
        """The unsafe samples of ``pts`` per path region: ``(cuts, regrows)``.

        A map region whose violating samples all collide with the scene's objects (on the
        map's view in a query scene, whose regions are not certified for the scene) is to be
        **cut**; any other region containing an unsafe sample is to be regrown."""
        m = self.map
        bad = pts[~m.safe_set(pts)]
        world = (m.safe_set.classify(bad).world_collides if isinstance(m, SceneMap)
                 else np.zeros(bad.shape[0], dtype=bool))
        cuts: dict[int, FloatArray] = {}
        regrows: dict[int, FloatArray] = {}
        for k in sorted(set(sol.regions)):
            inside = st.graph.regions[k].contains(bad, 1e-9)
            if not inside.any():
                continue
            cuttable = k < len(m.regions) and k not in st.regrown
            (cuts if cuttable and np.all(world[inside]) else regrows)[k] = bad[inside]
        return cuts, regrows

    def _repair(self, st: _RepairState, cuts: dict[int, FloatArray],
                regrows: dict[int, FloatArray], n_repairs: int,
                ends: tuple[FloatArray, FloatArray]) -> None:
        """Repair the path regions of :meth:`_violations` (query-local).

        A region to cut gets the separating planes of its colliding samples (and of the
        colliding ones among :data:`_CUT_SAMPLES` samples of it), in closed form
        (:func:`~tango_planner.planning.scene_view.cut_graph`, the scene view's own cut; a
        region where the query enters or leaves the graph keeps that point, ``ends``). A
        region to regrow is grown again with the violating samples as extra obstacles (IRIS and
        its certificate), and dropped when it was regrown once already or the growth fails."""
        m = self.map
        for k, hit in regrows.items():
            st.extra.setdefault(k, []).extend(hit)
            if k in st.regrown or not st.graph.is_active[k]:
                # regrown once and still crossed by an unsafe stretch: drop it (query-local)
                st.graph = st.graph.drop_region(k)
                continue
            obstacles = np.array(st.extra[k])
            P = self._grow(st.seeds[k], obstacles, rng=1 + n_repairs)
            if P is None or np.any(P.contains(obstacles, 0.0)):
                st.graph = st.graph.drop_region(k)
                continue
            st.graph = st.graph.replace_region(k, P)
            st.regrown.add(k)
        if cuts:
            self._more_colliding(st, cuts, n_repairs)
            current = {k: st.cut.get(k, m.regions[k]) for k in cuts}
            # where the query enters a region, the cut keeps it there (planes from that point)
            keep = {k: e for k in cuts for e in ends
                    if st.graph.regions[k].contains(e, _ATTACH_TOL)[0]}
            st.graph, done, _, _, _ = cut_graph(st.graph, current, cuts, m.robot.lower,
                                                m.robot.upper, m.options.iris.margin,
                                                keep=keep, edge_lps=True)
            st.cut.update(done)

    def _more_colliding(self, st: _RepairState, cuts: dict[int, FloatArray], n_repairs: int
                        ) -> None:
        """Add to each region's colliding path samples in ``cuts`` the colliding ones of
        :data:`_CUT_SAMPLES` uniform samples of the region (seeded by the region and the
        repair round), so that one cut removes more of the obstacle than the path crossed."""
        m = self.map
        for k in list(cuts):
            rng = np.random.default_rng([k, n_repairs])
            try:
                extra = sample_uniform(st.graph.regions[k], _CUT_SAMPLES, rng,
                                       box=(st.graph.lower[k], st.graph.upper[k]),
                                       max_draws=200 * _CUT_SAMPLES)
            except SolverError:  # a thin cut region: the path's samples alone
                continue
            hit = m.robot.world.in_collision(extra)  # type: ignore[union-attr]
            if hit.any():
                cuts[k] = np.vstack([cuts[k], extra[hit]])

    def solve_and_repair(self, att: Attachment, opts: PlanOptions,
                         timings: dict[str, float]) -> VerifiedPath | Stop:
        """Solve, verify, repair until the path verifies (see the module docstring, step 2).

        Parameters
        ----------
        att : Attachment
        opts : PlanOptions
        timings : dict of str to float
            ``solve``, ``verify`` and ``repair`` times (s) are added to it.

        Returns
        -------
        VerifiedPath or Stop
            ``no_path``, ``solver_failed``, ``timeout`` or ``verification_failed``.
        """
        m = self.map
        st = _RepairState(graph=att.graph, seeds=att.seeds)
        S, T = att.start_regions, att.goal_regions
        n_repairs = n_cuts = 0
        timings["solve"] = 0.0
        timings["verify"] = 0.0
        while True:
            info: dict[str, Any] = {"attached": att.attached, "n_repairs": n_repairs}
            if not S.size or not T.size:
                return Stop(PlanStatus.NO_PATH, "an endpoint lost its region during repair", info)
            t1 = time.perf_counter()
            sol = solve_shortest_path(st.graph, att.start, att.goal, S, T, opts.gcs,
                                      workspace=self._repaired_workspace(st, att, opts))
            timings["solve"] += time.perf_counter() - t1
            if not sol.success:
                return Stop(PlanStatus(sol.status.value), sol.message,
                            {**info, "lower_bound": sol.lower_bound})
            if opts.clearance > 0.0:
                sol = _with_clearance(sol, list(st.graph.regions), att.start, att.goal,
                                      opts.clearance, opts.cost)
            t2 = time.perf_counter()
            wps = _with_connectors(np.array(sol.waypoints), att, m.robot.dof)
            pts = densify(wps, opts.max_step)
            check = verify_path(pts, m.safe_set)
            timings["verify"] += time.perf_counter() - t2
            if check.ok:
                return VerifiedPath(sol, st.graph, wps, check, n_repairs)
            t3 = time.perf_counter()
            cuts, regrows = self._violations(st, sol, pts)
            only_cuts = bool(cuts) and not regrows
            if (n_cuts >= (opts.max_cuts or 0) if only_cuts
                    else n_repairs - n_cuts >= opts.max_repairs):
                return Stop(PlanStatus.VERIFICATION_FAILED,
                            f"path still unsafe after {n_repairs} repairs: {check.message}",
                            {**info, "waypoints": wps, "regions": sol.regions})
            self._repair(st, cuts, regrows, n_repairs, (att.start, att.goal))
            n_cuts += only_cuts
            S = st.graph.containing(att.start, _ATTACH_TOL)
            T = st.graph.containing(att.goal, _ATTACH_TOL)
            timings["repair"] = timings.get("repair", 0.0) + time.perf_counter() - t3
            n_repairs += 1

    def _smooth(self, vp: VerifiedPath, att: Attachment, opts: PlanOptions
                ) -> tuple[Trajectory | None, float | None, str]:
        """The verified smooth trajectory, its PDF score and a note (trajectory None if not)."""
        robot = self.map.robot
        sm = smooth_trajectory(list(vp.graph.regions), vp.solution.regions, att.q_start,
                               att.q_goal, robot.velocity_limits, robot.acceleration_limits,
                               SmoothOptions(), opts.timing)
        if not (sm.success and sm.trajectory is not None):
            return None, None, f"; smoothing failed ({sm.message})"
        tc = verify_path(sm.trajectory.positions, self.map.safe_set)
        if not tc.ok:
            return None, None, f"; smooth trajectory rejected ({tc.message})"
        return sm.trajectory, tc.min_p, ""

    def _timed(self, vp: VerifiedPath, opts: PlanOptions) -> tuple[Trajectory, PathCheck]:
        """TOPPRA trajectory of the verified polyline, re-checked (blend falls back to stop)."""
        robot, safe_set = self.map.robot, self.map.safe_set
        seq_polys = [vp.graph.regions[k] for k in vp.solution.regions]
        timing = opts.timing
        traj = time_parameterize(vp.waypoints, robot.velocity_limits, robot.acceleration_limits,
                                 timing, regions=seq_polys)
        tc = verify_path(traj.positions, safe_set)
        if not tc.ok and timing.method == "blend":
            # a blended corner left the safe set: fall back to the exact polyline (jerk and stop
            # follow the polyline exactly; their failure is reported, not re-timed)
            traj = time_parameterize(vp.waypoints, robot.velocity_limits,
                                     robot.acceleration_limits,
                                     TrajectoryOptions(method="stop", max_step=timing.max_step,
                                                       speed=timing.speed))
            tc = verify_path(traj.positions, safe_set)
        return traj, tc

    def _shortcut(self, vp: VerifiedPath, keep: float, max_step: float) -> VerifiedPath:
        """``vp`` shortcut with the PDF-score floor ``keep`` (:mod:`~tango_planner.planning.
        shortcut`); ``vp`` itself when nothing shortens it."""
        sc = shortcut_path(vp.waypoints, vp.check, self.map.safe_set, keep, max_step)
        if not sc.changed:
            return vp
        return dc_replace(vp, waypoints=sc.waypoints, check=sc.check,
                          shortcut=(path_cost(vp.waypoints, "length"), vp.check.min_p))

    def parameterize(self, vp: VerifiedPath, att: Attachment, opts: PlanOptions) -> TimedPath:
        """Time-parameterize (optionally smooth) and re-check (module docstring, step 3).

        Parameters
        ----------
        vp : VerifiedPath
        att : Attachment
        opts : PlanOptions

        Returns
        -------
        TimedPath
            ``ok`` False (status ``trajectory_failed``) when the trajectory left the safe set.
        """
        pdf = vp.check.min_p
        if not (opts.time_parameterize or opts.smooth):
            return TimedPath(None, pdf, False, True, "")
        traj: Trajectory | None = None
        note = ""
        if opts.smooth and att.connectors:
            note = "; smoothing skipped (an endpoint is attached by a connector segment)"
        elif opts.smooth:
            traj, p_smooth, note = self._smooth(vp, att, opts)
            if traj is not None and p_smooth is not None:
                return TimedPath(traj, p_smooth, True, True, note)
        if not opts.time_parameterize:
            return TimedPath(None, pdf, False, True, note)
        traj, tc = self._timed(vp, opts)
        if not tc.ok:
            return TimedPath(traj, tc.min_p, False, False, f"trajectory unsafe: {tc.message}")
        return TimedPath(traj, tc.min_p, False, True, note)

    # ------------------------------------------------------------------------- the query
    def plan(self, start: ArrayLike, goal: ArrayLike, options: PlanOptions | None = None
             ) -> PlanResult:
        """Answer one query from the region graph alone (no fallback; the session's
        :meth:`Planner.plan <tango_planner.planning.session.Planner.plan>` and
        :func:`~tango_planner.planning.session.plan` add it).

        Parameters
        ----------
        start, goal : array_like of shape (dof,)
            Joint configurations in rad.
        options : PlanOptions, optional
            Resolved here for the map's robot (:meth:`PlanOptions.resolved`).

        Returns
        -------
        PlanResult

        Raises
        ------
        InputError
            Start or goal not of shape (dof,), not finite, or outside the joint limits.
        ConfigError
            Invalid options.
        """
        opts = (options or PlanOptions()).resolved(self.map)
        # one BLAS thread: a query's products are small, where OpenBLAS's threads cost more
        # CPU than they save (the same results)
        with self._lock, one_blas_thread():
            return self._plan(start, goal, opts)

    def _plan(self, start: ArrayLike, goal: ArrayLike, opts: PlanOptions) -> PlanResult:
        t0 = time.perf_counter()
        robot = self.map.robot
        s = robot.check_config(start, what="start")
        g = robot.check_config(goal, what="goal")
        timings: dict[str, float] = {}

        def fail(stop: Stop) -> PlanResult:
            kw = dict(stop.extra)
            wps = kw.pop("waypoints", np.zeros((0, robot.dof)))
            return PlanResult(False, stop.status, stop.message, s, g, wps,
                              plan_time_s=time.perf_counter() - t0, timings=timings,
                              robot=robot.name, **kw)

        stop = self.check_endpoints(s, g)
        if stop is not None:
            return fail(stop)
        ta = time.perf_counter()
        att = self.attach(s, g, opts)
        timings["attach"] = time.perf_counter() - ta
        if isinstance(att, Stop):
            return fail(att)
        vp = self.solve_and_repair(att, opts, timings)
        if isinstance(vp, Stop):
            return fail(vp)
        if opts.shortcut is not None and not opts.smooth:
            t5 = time.perf_counter()
            vp = self._shortcut(vp, opts.shortcut, opts.max_step)
            timings["shortcut"] = time.perf_counter() - t5
        plan_time = time.perf_counter() - t0
        t4 = time.perf_counter()
        timed = self.parameterize(vp, att, opts)
        if opts.time_parameterize or opts.smooth:
            timings["trajectory"] = time.perf_counter() - t4
        return _result(vp, att, timed, opts, plan_time, timings, robot.name)


def _result(vp: VerifiedPath, att: Attachment, timed: TimedPath, opts: PlanOptions,
            plan_time: float, timings: dict[str, float], robot: str) -> PlanResult:
    """The PlanResult of a verified path."""
    s, g = att.q_start, att.q_goal
    sol = vp.solution
    length = path_cost(vp.waypoints, "length")
    regions = sol.regions
    if vp.shortcut is None:
        cost = sol.cost
        for leg in att.connectors.values():
            cost += path_cost(leg, opts.cost)
        text = _path_message(sol, cost)
    else:
        # the shortcut leaves the solution's regions: the path claims none of them
        cost, regions = path_cost(vp.waypoints, opts.cost), ()
        before_len, before_p = vp.shortcut
        text = (f"path through {len(sol.regions)} region{'' if len(sol.regions) == 1 else 's'}"
                f", shortcut (keep {opts.shortcut:g}): length {before_len:.4g} -> {length:.4g}"
                f" rad, PDF score {before_p:.4g} -> {vp.check.min_p:.4g}, cost {cost:.6g}")
    status = PlanStatus.SOLVED if timed.ok else PlanStatus.TRAJECTORY_FAILED
    message = text + timed.message if timed.ok else timed.message
    return PlanResult(
        success=timed.ok, status=status, message=message, start=s, goal=g,
        waypoints=vp.waypoints, regions=regions, cost=cost, lower_bound=sol.lower_bound,
        path_length=length, trajectory=timed.trajectory,
        pdf_score=timed.pdf_score, plan_time_s=plan_time, timings=timings,
        n_repairs=vp.n_repairs, attached=att.attached, n_verified=vp.check.n_checked,
        smoothed=timed.smoothed, robot=robot)


def _below_tau_message(name: str, p: float, safe_set: Any) -> str:
    """Why a collision-free endpoint is unsafe (``p < τ``), and how to fix it: a map built with a
    lower ``--tau-quantile`` (MotionBenchMaker grasp goals need 0.05, as ``tango bench mbm``)."""
    tq = safe_set.tau_quantile
    built = f" (the {tq:g} quantile)" if tq else ""
    lower = "0.05" if tq is None or tq > 0.05 else f"{tq / 2:g}"
    return (f"the {name} is below the map's safety threshold τ (p = {p:.4g} < τ = "
            f"{safe_set.tau:.4g}{built}: too close to a singularity); build the map with a "
            f"lower --tau-quantile, e.g. {lower}, for grasp goals")


def _path_message(sol: PathSolution, cost: float) -> str:
    """The message of a solved query, with the cost the result reports (after the clearance
    re-solve and with the connectors: the solver's own message has the cost before them)."""
    n = len(sol.regions)
    text = f"path through {n} region{'' if n == 1 else 's'}, cost {cost:.6g}"
    if sol.solver == "gcs-relaxation" and sol.lower_bound is not None:
        text += f" (relaxation lower bound {sol.lower_bound:.6g})"
    return text


def _with_clearance(sol: PathSolution, polys: list[Polytope], s: FloatArray, g: FloatArray,
                    clearance: float, cost: Literal["length", "energy"]) -> PathSolution:
    """Re-solve ``sol``'s region sequence with crossing points away from region faces.

    Each region of the sequence is shrunk by ``clearance`` times its Chebyshev radius (its
    inequalities tightened, ``b − r``); the endpoints stay where they are (the first and last
    segments lie in the unshrunk end regions by convexity). Falls back to ``sol`` when the shrunk
    program is infeasible even at a quarter of the clearance.
    """
    seq = list(sol.regions)
    if len(seq) < 2:
        return sol
    radius = {k: max(_chebyshev_radius(polys[k]), 0.0) for k in set(seq)}
    # the full clearance can empty an intersection: halve it until the program is feasible
    for c in (clearance, clearance / 2, clearance / 4):
        local = [Polytope(polys[k].A, polys[k].b - c * radius[k]) for k in seq]
        res = solve_restriction(local, list(range(len(seq))), s, g, cost)
        if res.success and np.all(np.isfinite(res.points)):
            return dc_replace(sol, points=res.points, waypoints=clean_waypoints(res.points),
                              cost=res.cost)
    return sol


def _chebyshev_radius(P: Polytope) -> float:
    """Chebyshev radius of ``P`` (``-inf`` if empty; ``≤ 0`` if flat).

    The LP of :meth:`Polytope.chebyshev <tango_planner.regions.polytope.Polytope.chebyshev>`,
    solved with CLP through ``pydrake.solvers``, which the query has loaded already (the
    polytope method goes through ``pydrake.geometry.optimization``, ~0.2 s more to import in a
    fresh ``tango plan``); the same radius to ~1e-15 on the panda4 map's regions.
    """
    from pydrake.solvers import ClpSolver, MathematicalProgram

    norms = np.linalg.norm(P.A, axis=1)
    An, bn = P.A / norms[:, None], P.b / norms
    prog: Any = MathematicalProgram()
    x = prog.NewContinuousVariables(P.n_dim, "x")
    r = prog.NewContinuousVariables(1, "r")
    prog.AddLinearConstraint(np.hstack([An, np.ones((An.shape[0], 1))]),
                             np.full(bn.size, -np.inf), bn, np.concatenate([x, r]))
    prog.AddLinearCost(np.array([-1.0]), 0.0, r)
    res = ClpSolver().Solve(prog)
    if not res.is_success():  # empty or degenerate: the polytope's own method decides
        return P.chebyshev()[1]
    return float(np.min(bn - An @ np.asarray(res.GetSolution(x))))


def _closest_point(P: Polytope, x: FloatArray) -> FloatArray | None:
    """Euclidean projection of ``x`` onto ``P`` (a small QP, Clarabel), or None if it fails."""
    from pydrake.solvers import ClarabelSolver, MathematicalProgram

    n = x.shape[0]
    prog: Any = MathematicalProgram()
    y = prog.NewContinuousVariables(n, "y")
    prog.AddLinearConstraint(P.A, np.full(P.n_faces, -np.inf), P.b, y)
    prog.AddQuadraticErrorCost(np.eye(n), x, y)
    res = ClarabelSolver().Solve(prog)
    if not res.is_success():
        return None
    return np.asarray(res.GetSolution(y), dtype=float)


def _with_connectors(wps: FloatArray, att: Attachment, dof: int) -> FloatArray:
    """Prepend/append the connector polylines (endpoint → entry) of endpoints attached by a
    connector or an escape move; ``wps`` runs from the start's entry to the goal's."""
    parts = []
    if "start" in att.connectors:
        parts.append(att.connectors["start"][:-1])
    parts.append(wps.reshape(-1, dof))
    if "goal" in att.connectors:
        parts.append(att.connectors["goal"][::-1][1:])
    return np.vstack(parts)


def _in_hull(vertices: FloatArray, x: FloatArray) -> bool:
    """Whether ``x`` lies in the convex hull of ``vertices`` (one small LP; box test first)."""
    if np.any(x < vertices.min(axis=0)) or np.any(x > vertices.max(axis=0)):
        return False
    from scipy.optimize import linprog  # SciPy loads lazily (only queries with hulls need it)

    k = vertices.shape[0]
    res = linprog(np.zeros(k), A_eq=np.vstack([vertices.T, np.ones((1, k))]),
                  b_eq=np.concatenate([x, [1.0]]), bounds=[(0, None)] * k, method="highs")
    return bool(res.status == 0)

