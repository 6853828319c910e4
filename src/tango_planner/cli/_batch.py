"""``tango plan MAP --queries FILE.jsonl``: many queries in one process, one result per line.

Input: one JSON object per line, ``{"start": [...], "goal": [...], "id": ...}`` (``id`` is
optional and echoed back; ``start``/``goal`` may also be ``"q1,q2,..."`` strings; an optional
``"scene"``, a scene file path or an inline scene object, plans that line in that scene,
:mod:`tango_planner.cli._scene`); blank lines
are skipped; ``-`` reads standard input. Output: one compact JSON object per query line, in input
order, flushed as it is answered: the ``tango plan --json`` object
(:meth:`PlanResult.to_json <tango_planner.planning.plan.PlanResult.to_json>`) plus ``id`` and
``line`` (the 1-based input line number). A line that is not such an object, or whose
configuration has the wrong length, is not finite or is outside the joint limits, gives a
result with
``"status": "invalid_input"`` and the message (an internal failure such as a solver error:
``"status": "error"``); the other lines go on.

Exit code: 0 when every query was solved, 1 when some were not (invalid lines included), 2 only
for bad arguments or an unreadable input file.
"""

from __future__ import annotations

import io
import json
import sys
import time
from collections.abc import Iterator
from typing import IO, Any

import numpy as np

from tango_planner.errors import ConfigError, InputError, TangoError

__all__ = ["parse_query", "run_batch"]


#: A result for an invalid line: the keys of ``PlanResult.to_json()`` (a ``tango plan --json``
#: object), with what is known (``robot``, ``status``, ``message`` and ``plan_time_s`` are set
#: per line).
_INVALID: dict[str, Any] = {
    "robot": "", "success": False, "status": "invalid_input", "message": "", "start": None,
    "goal": None, "waypoints": [], "n_waypoints": 0, "trajectory": None, "pdf_score": None,
    "path_length": None, "cost": None, "lower_bound": None, "plan_time_s": 0.0,
    "timings_s": {}, "regions": [], "n_repairs": 0, "attached": {}, "n_verified_samples": 0,
    "smoothed": False, "fallback": None, "graph_status": None, "scene": None,
    "goal_pose": None, "goal_set": None, "cartesian": None}


def _vector(value: Any, what: str) -> np.ndarray:
    if isinstance(value, str):
        from tango_planner.cli._common import parse_vector

        return parse_vector(value, what)
    if not isinstance(value, list) or not value:
        raise InputError(f"{what} must be a non-empty list of numbers, got {value!r}"[:200])
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise InputError(f"{what} must contain only numbers, got {value!r}"[:200])
    x = np.array(value, dtype=np.float64)
    if not np.all(np.isfinite(x)):
        raise InputError(f"{what} has non-finite values: {value!r}"[:200])
    return x


def parse_query(line: str) -> tuple[Any, np.ndarray, Any]:
    """Parse one input line into ``(id, start, goal)``: ``goal`` is the joint goal (an array),
    or for ``goal_pose`` / ``goals`` lines the keyword arguments of ``Planner.plan`` (a dict,
    :func:`~tango_planner.planning.goals.json_goal`).

    Raises
    ------
    InputError
        Not JSON, not an object, or missing/invalid ``start``/``goal``.
    """
    try:
        obj = json.loads(line)
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON ({exc.msg} at column {exc.colno})") from None
    if not isinstance(obj, dict):
        raise InputError(f"expected a JSON object with 'start' and 'goal', got "
                         f"{type(obj).__name__}")
    qid = obj.get("id")
    if not (qid is None or isinstance(qid, (str, int, float))) or isinstance(qid, bool):
        raise InputError("'id' must be a string or a number")
    unknown = sorted(set(obj) - {"start", "goal", "id", "scene", "goal_pose", "goals"})
    if unknown:
        raise InputError(f"unknown keys {unknown}; expected 'start', 'goal' (or 'goal_pose' "
                         "or 'goals') and optional 'id', 'scene'")
    if "goal" not in obj and ("goal_pose" in obj or "goals" in obj):
        from tango_planner.planning.goals import json_goal

        if "start" not in obj:
            raise InputError("missing 'start'")
        return qid, _vector(obj["start"], "start"), json_goal(obj)
    for key in ("start", "goal"):
        if key not in obj:
            raise InputError(f"missing '{key}'")
    return qid, _vector(obj["start"], "start"), _vector(obj["goal"], "goal")


def _lines(path: str) -> Iterator[tuple[int, str]]:
    try:
        fh: IO[str] = (io.TextIOWrapper(sys.stdin.buffer, encoding="utf-8") if path == "-"
                       else open(path, encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"cannot read queries file {path!r}: {exc.strerror}") from None
    try:
        for i, line in enumerate(fh, start=1):
            if line.strip():
                yield i, line
    except UnicodeDecodeError as exc:
        raise InputError(f"queries file {path!r} is not UTF-8 text ({exc.reason})") from None
    finally:
        if path != "-":
            fh.close()


def run_batch(planner: Any, path: str, out: IO[str], options: Any = None,
              goal_options: dict[str, Any] | None = None) -> tuple[int, int, int]:
    """Answer every query of ``path`` with ``planner``, writing one JSON line each to ``out``.

    ``goal_options`` (``ik``, ``approach``, ``retreat``) go to every ``Planner.plan`` call.

    Returns
    -------
    (n_queries, n_solved, n_invalid)

    Raises
    ------
    InputError
        The file cannot be read (before any result is written, if it does not exist).
    """
    from tango_planner.cli._scene import SceneFiles, line_scene
    from tango_planner.planning.session import jsonable

    robot = planner.map.robot.name
    scenes = SceneFiles(planner.map.robot)  # a line's "scene": a file (read once) or an object
    n = solved = invalid = 0
    lines = _lines(path)
    for i, line in lines:
        n += 1
        qid: Any = None
        t0 = time.perf_counter()
        try:
            qid, s, g = parse_query(line)
            sc = line_scene(line, scenes)
            extra = dict(goal_options or {}, **({} if sc is None else {"scene": sc}))
            res = (planner.plan(s, g, options, **extra) if isinstance(g, np.ndarray) else
                   planner.plan(s, None, options, **g, **extra))
            obj = {"id": qid, "line": i, **res.to_json()}
            solved += bool(res.success)
        except (InputError, ConfigError) as exc:
            invalid += 1
            obj = {"id": qid, "line": i, **_INVALID, "robot": robot, "message": str(exc),
                   "plan_time_s": time.perf_counter() - t0}
        except TangoError as exc:  # e.g. a solver failure: reported, the batch goes on
            obj = {"id": qid, "line": i, **_INVALID, "robot": robot, "status": "error",
                   "message": f"{type(exc).__name__}: {exc}",
                   "plan_time_s": time.perf_counter() - t0}
        out.write(json.dumps(jsonable(obj), separators=(",", ":")) + "\n")
        out.flush()
    return n, solved, invalid
