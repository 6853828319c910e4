"""MotionBenchMaker (MBM) problems (Panda, UR5): reading them, and which ones a benchmark can use.

The dataset (Chamzas et al., RA-L 2022; the Panda subset as redistributed by VAMP) has one folder
per scenario (``bookshelf_small``, ``cage``, ``table_pick``, ...) with two MoveIt YAML files per
problem: ``sceneNNNN.yaml`` (the planning scene, read by :func:`tango_planner.scenes.load_scene`)
and ``requestNNNN.yaml`` (the motion plan request). From the request this module takes

* **start**: ``start_state.joint_state``, the arm joints *by name* (``panda_joint1..7`` by
  default, :data:`ARM_JOINTS`; any robot's joints with ``joints=``, e.g. the UR5's
  ``shoulder_pan_joint`` … ``wrist_3_joint``: :func:`bench_robot`); the other joints of the
  file (the Panda's fingers come last) are kept in :attr:`MbmProblem.fingers` when their name
  says ``finger``;
* **goal**: ``goal_constraints[0].joint_constraints``, one ``joint_name``/``position`` pair per
  arm joint in any order.

Usability (:func:`classify_endpoints`, :func:`usability`): a problem is usable when both its
endpoints are in TANGO's safe set. The reasons a problem is not usable are counted apart, checked
in this order (the first failing test names the reason, every flag is kept):

1. ``outside_limits``: an endpoint outside the URDF's joint limits (MBM's own Panda model has
   slightly different limits: table_under_pick 0003's goal has joint 4 0.027 rad above
   example-robot-data's upper limit);
2. ``self_collision`` / ``world_collision``: an endpoint in collision (the cage goals are grasps
   that collide unless the fingers are open; the dataset's own hand opens wider than the URDF's
   0.04 m);
3. ``low_density``: an endpoint with ``p < τ``. TANGO's safe set excludes it *by definition*
   (the planner refuses near-singular endpoints), so it is not a failure of a planner; the
   baselines plan on the same safe set, so the same problems are left out for them.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import InputError

__all__ = [
    "ARM_JOINTS",
    "BENCH_ROBOTS",
    "REASONS",
    "EndpointStatus",
    "MbmProblem",
    "ProblemUsability",
    "bench_robot",
    "classify_endpoints",
    "count_reasons",
    "find_problems",
    "read_request",
    "scenario_dirs",
    "usability",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: The Panda arm joints, in the order of a panda7 configuration.
ARM_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
#: Robots the MBM benchmarks run on (the dataset has problems for these).
BENCH_ROBOTS = ("panda7", "ur5", "fetch")
#: The Fetch's robot file (torso + arm, VAMP's model; robots/data/fetch/README.md).
FETCH_ROBOT_FILE = Path(__file__).resolve().parents[1] / "robots" / "data" / "fetch" / "fetch.yaml"
#: Reasons a problem is not usable, in the order they are checked.
REASONS = ("outside_limits", "self_collision", "world_collision", "low_density")
_REQUEST = re.compile(r"^request(\d+)\.yaml$")


@dataclass(frozen=True, eq=False)
class MbmProblem:
    """One MBM problem: its files, start and goal of the seven arm joints, and the fingers.

    Attributes
    ----------
    scenario : str
        Scenario folder name, e.g. ``"table_pick"``.
    number : int
        Problem number (the ``NNNN`` of the file names, ≥ 0).
    scene_file : Path
        ``sceneNNNN.yaml`` (the planning scene).
    request_file : Path
        ``requestNNNN.yaml``.
    start : ndarray of shape (7,)
        Start configuration of ``panda_joint1..7`` (rad).
    goal : ndarray of shape (7,)
        Goal configuration of ``panda_joint1..7`` (rad).
    fingers : tuple of float
        Finger joint positions of the start state (m; MBM uses 0.065, beyond the URDF's 0.04).
    """

    scenario: str
    number: int
    scene_file: Path
    request_file: Path
    start: FloatArray
    goal: FloatArray
    fingers: tuple[float, ...]

    @property
    def id(self) -> str:
        """``"<scenario>/<NNNN>"``, e.g. ``"cage/0003"``."""
        return f"{self.scenario}/{self.number:04d}"


def _load_yaml(path: Path) -> Any:
    import yaml

    try:
        with open(path, encoding="utf-8") as fh:
            return yaml.safe_load(fh)
    except OSError as exc:
        raise InputError(f"{path}: cannot read it ({exc.strerror or exc})") from None
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: not valid YAML ({str(exc).splitlines()[0]})") from None


def _number(v: Any, what: str, path: Path) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise InputError(f"{path}: {what} must be a finite number, got {v!r}")
    return float(v)


def bench_robot(name: str, fingers: float = 0.04) -> Any:
    """The robot of an MBM benchmark: ``panda7`` with both fingers at ``fingers`` m, the
    built-in ``ur5`` (its Robotiq gripper is fixed in its URDF: ``fingers`` does not apply), or
    ``fetch``, from its shipped robot file (:data:`FETCH_ROBOT_FILE`; torso + arm, eight
    joints; its fingers are fixed in VAMP's URDF).

    Raises
    ------
    InputError
        A robot the benchmark has no problems for.
    """
    if name == "panda7":
        from tango_planner.bench.scene_checks import panda7

        return panda7(fingers)
    if name == "ur5":
        from tango_planner.robots import get_robot

        return get_robot("ur5")
    if name == "fetch":
        from tango_planner.robots.robot_file import load_robot_file

        return load_robot_file(FETCH_ROBOT_FILE)
    raise InputError(f"MBM benchmarks run on {', '.join(BENCH_ROBOTS)}, not {name!r}")


def read_request(path: str | os.PathLike[str], joints: Sequence[str] = ARM_JOINTS
                 ) -> tuple[FloatArray, FloatArray, tuple[float, ...]]:
    """Start, goal and finger positions of a MoveIt motion plan request (MBM ``requestNNNN.yaml``).

    Parameters
    ----------
    path : path
    joints : sequence of str
        The arm joints, in ``q`` order (default the Panda's).

    Returns
    -------
    start : ndarray of shape (len(joints),)
        ``joints`` of ``start_state.joint_state``, taken by name.
    goal : ndarray of shape (len(joints),)
        ``joints`` of ``goal_constraints[0].joint_constraints``, taken by name.
    fingers : tuple of float
        The start state's ``panda_finger_joint*`` positions, in file order (may be empty).

    Raises
    ------
    InputError
        Unreadable file or YAML, a missing section, names and positions of different lengths, an
        arm joint missing or given twice, or a value that is not a finite number (the message
        names the file).
    """
    p = Path(path)
    d = _load_yaml(p)
    try:
        js = d["start_state"]["joint_state"]
        names, pos = list(js["name"]), list(js["position"])
        cons = list(d["goal_constraints"][0]["joint_constraints"])
    except (KeyError, IndexError, TypeError):
        raise InputError(f"{p}: expected start_state.joint_state.name/position and "
                         "goal_constraints[0].joint_constraints (a MoveIt motion plan "
                         "request)") from None
    if len(names) != len(pos):
        raise InputError(f"{p}: start_state has {len(names)} joint names but {len(pos)} "
                         "positions")
    start_map: dict[str, float] = {}
    for n, v in zip(names, pos, strict=True):
        if str(n) in start_map:
            raise InputError(f"{p}: joint {n!r} appears twice in start_state")
        start_map[str(n)] = _number(v, f"start position of {n}", p)
    goal_map: dict[str, float] = {}
    for c in cons:
        if not isinstance(c, dict) or "joint_name" not in c or "position" not in c:
            raise InputError(f"{p}: every joint constraint needs joint_name and position")
        n = str(c["joint_name"])
        if n in goal_map:
            raise InputError(f"{p}: joint {n!r} is constrained twice in the goal")
        goal_map[n] = _number(c["position"], f"goal position of {n}", p)
    for what, m in (("start_state", start_map), ("goal_constraints", goal_map)):
        missing = [j for j in joints if j not in m]
        if missing:
            raise InputError(f"{p}: {what} lacks {', '.join(missing)}")
    start = np.array([start_map[j] for j in joints])
    goal = np.array([goal_map[j] for j in joints])
    fingers = tuple(v for n, v in start_map.items() if "finger" in n)
    return start, goal, fingers


def scenario_dirs(root: str | os.PathLike[str]) -> dict[str, Path]:
    """Scenario folders under ``root`` (a folder of scenarios, or one level above: ``panda/``).

    Returns
    -------
    dict of str to Path
        Scenario name → folder, sorted by name; a scenario is a folder holding at least one
        ``requestNNNN.yaml``.

    Raises
    ------
    InputError
        ``root`` is not a folder, or holds no scenario.
    """
    base = Path(root)
    if not base.is_dir():
        raise InputError(f"MBM folder not found: {base}")
    for cand in (base, base / "panda"):
        if not cand.is_dir():
            continue
        found = {d.name: d for d in sorted(cand.iterdir())
                 if d.is_dir() and any(_REQUEST.match(f.name) for f in d.iterdir())}
        if found:
            return found
    raise InputError(f"{base}: no MotionBenchMaker scenario folder (one with requestNNNN.yaml "
                     "files) in it or in its panda/ folder")


def find_problems(root: str | os.PathLike[str], scenarios: Sequence[str] | None = None, *,
                  limit: int | None = None, first: int = 1,
                  joints: Sequence[str] = ARM_JOINTS) -> tuple[MbmProblem, ...]:
    """Read the problems of the MBM folder ``root``.

    Parameters
    ----------
    root : path
        The dataset folder (``.../mbm`` or ``.../mbm/panda``).
    scenarios : sequence of str, optional
        Scenario names to read (default: all, sorted).
    limit : int, optional
        At most this many problems per scenario (≥ 1), lowest numbers first.
    first : int
        Skip problems numbered below this (≥ 0).
    joints : sequence of str
        The robot's arm joints in ``q`` order (default the Panda's; ``robot.joint_names``).

    Returns
    -------
    tuple of MbmProblem
        Sorted by scenario, then number.

    Raises
    ------
    InputError
        No such folder or scenario, a request without its scene file, a malformed request, or
        ``limit < 1``.
    """
    if limit is not None and limit < 1:
        raise InputError(f"limit must be >= 1, got {limit}")
    dirs = scenario_dirs(root)
    names = list(dirs) if scenarios is None else list(scenarios)
    unknown = [s for s in names if s not in dirs]
    if unknown:
        raise InputError(f"unknown MBM scenario(s) {', '.join(unknown)}; found "
                         f"{', '.join(dirs)}")
    out: list[MbmProblem] = []
    for name in names:
        reqs = sorted((int(m.group(1)), f) for f in dirs[name].iterdir()
                      if (m := _REQUEST.match(f.name)))
        reqs = [(n, f) for n, f in reqs if n >= first]
        if limit is not None:
            reqs = reqs[:limit]
        for n, f in reqs:
            scene = f.with_name(f.name.replace("request", "scene", 1))
            if not scene.is_file():
                raise InputError(f"{f}: its scene file {scene.name} is missing")
            start, goal, fingers = read_request(f, joints)
            out.append(MbmProblem(name, n, scene, f, start, goal, fingers))
    return tuple(out)


@dataclass(frozen=True)
class EndpointStatus:
    """Safety flags of one endpoint (what :func:`classify_endpoints` found).

    Attributes
    ----------
    in_limits : bool
    self_collision : bool
    world_collision : bool
    p : float
        True density at the endpoint.
    low_density : bool
        ``p < τ`` (or p not a number).
    reason : str or None
        First failing test in :data:`REASONS` order (None: the endpoint is safe).
    """

    in_limits: bool
    self_collision: bool
    world_collision: bool
    p: float
    low_density: bool
    reason: str | None

    def to_json(self) -> dict[str, Any]:
        """JSON object of the flags."""
        return {"in_limits": self.in_limits, "self_collision": self.self_collision,
                "world_collision": self.world_collision, "p": self.p,
                "low_density": self.low_density, "reason": self.reason}


def classify_endpoints(q: FloatArray, *, within_limits: Callable[[FloatArray], BoolArray],
                       self_collision: Callable[[FloatArray], BoolArray],
                       world_collision: Callable[[FloatArray], BoolArray],
                       density: Callable[[FloatArray], FloatArray], tau: float
                       ) -> list[EndpointStatus]:
    """Safety flags of configurations ``q`` of shape ``(n, 7)``, every test run on every row.

    Parameters
    ----------
    q : ndarray of shape (n, dof)
    within_limits, self_collision, world_collision : callable
        ``(n, dof) -> (n,)`` bool (e.g. ``robot.within_limits``, the robot without scene's
        ``in_collision``, the scene robot's ``world_collision``).
    density : callable
        ``(n, dof) -> (n,)`` true p (e.g. ``safe_set.density``).
    tau : float
        Safety threshold on p.

    Returns
    -------
    list of EndpointStatus
        One per row, reason by :data:`REASONS` order.

    Raises
    ------
    InputError
        ``q`` not a finite ``(n, dof)`` array.
    """
    qa = np.asarray(q, dtype=np.float64)
    if qa.ndim != 2 or not np.all(np.isfinite(qa)):
        raise InputError(f"endpoints must be a finite (n, dof) array, got shape {qa.shape}")
    lim = np.asarray(within_limits(qa), dtype=bool)
    sc = np.asarray(self_collision(qa), dtype=bool)
    wc = np.asarray(world_collision(qa), dtype=bool)
    p = np.asarray(density(qa), dtype=np.float64)
    out = []
    for i in range(qa.shape[0]):
        flags = (not lim[i], bool(sc[i]), bool(wc[i]), not p[i] >= tau)
        reason = next((r for r, bad in zip(REASONS, flags, strict=True) if bad), None)
        out.append(EndpointStatus(bool(lim[i]), bool(sc[i]), bool(wc[i]), float(p[i]),
                                  flags[3], reason))
    return out


@dataclass(frozen=True)
class ProblemUsability:
    """Whether a problem can be used, and why not.

    Attributes
    ----------
    problem : str
        :attr:`MbmProblem.id`.
    start, goal : EndpointStatus
    reason : str or None
        The first reason in :data:`REASONS` order that either endpoint has (None: usable).
    """

    problem: str
    start: EndpointStatus
    goal: EndpointStatus

    @property
    def reason(self) -> str | None:
        """First reason in :data:`REASONS` order of either endpoint; None when both are safe."""
        found = {self.start.reason, self.goal.reason}
        return next((r for r in REASONS if r in found), None)

    @property
    def usable(self) -> bool:
        """Both endpoints safe."""
        return self.reason is None

    def to_json(self) -> dict[str, Any]:
        """JSON object (problem, usable, reason, both endpoints' flags)."""
        return {"problem": self.problem, "usable": self.usable, "reason": self.reason,
                "start": self.start.to_json(), "goal": self.goal.to_json()}


def usability(problems: Sequence[MbmProblem], *, within_limits: Callable[[FloatArray], BoolArray],
              self_collision: Callable[[FloatArray], BoolArray],
              world_collision: Callable[[FloatArray], BoolArray],
              density: Callable[[FloatArray], FloatArray], tau: float
              ) -> list[ProblemUsability]:
    """Classify the start and goal of each problem (see :func:`classify_endpoints`).

    ``world_collision`` is called once for all endpoints: give it the scene the endpoints are
    to be planned in (a problem's own scene, or the scenario's shared scene).

    Returns
    -------
    list of ProblemUsability
        In the order of ``problems``.

    Raises
    ------
    InputError
        Problems of different joint counts.
    """
    if not problems:
        return []
    q = np.concatenate([np.stack([pr.start, pr.goal]) for pr in problems])
    st = classify_endpoints(q, within_limits=within_limits, self_collision=self_collision,
                            world_collision=world_collision, density=density, tau=tau)
    return [ProblemUsability(pr.id, st[2 * i], st[2 * i + 1]) for i, pr in enumerate(problems)]


def count_reasons(items: Sequence[ProblemUsability]) -> dict[str, int]:
    """``usable`` and one count per reason in :data:`REASONS` (zeros included), plus
    ``low_density_any``: problems with an endpoint of ``p < τ`` whatever their first reason."""
    out = {"usable": 0, **{r: 0 for r in REASONS}, "low_density_any": 0}
    for u in items:
        out["usable" if u.reason is None else u.reason] += 1
        out["low_density_any"] += int(u.start.low_density or u.goal.low_density)
    return out
