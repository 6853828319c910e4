"""``tango plan MAP --queries FILE.jsonl``: many queries in one process, one result per line.

Input: one JSON object per line, ``{"start": [...], "goal": [...], "id": ...}`` (``id`` is
optional and echoed back; ``start``/``goal`` may also be ``"q1,q2,..."`` strings; instead of
``goal``, a ``goal_pose`` or a ``goals`` list (docs/pose-goals.md); an optional ``"scene"``, a
scene file path or an inline scene object, plans that line in that scene,
:mod:`tango_planner.cli._scene`); blank lines are skipped; ``-`` reads standard input.
Output: one compact JSON object per query line, in input order, flushed as it is answered:
the ``tango plan --json`` object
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

import json
import re
import sys
import time
from collections.abc import Iterator
from typing import IO, Any

import numpy as np

from tango_planner.errors import ConfigError, InputError, TangoError
from tango_planner.io.query_json import (
    _bounded_int,
    _vector,
    decode_json,
    joint_vector,
)

__all__ = ["MAX_LINE_BYTES", "QUERY_KEYS", "decode_json", "joint_vector", "parse_fields",
           "parse_query", "run_batch"]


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


#: Most bytes of one input line (a query is ~200 bytes); a longer line is answered
#: ``invalid_input`` and skipped without being held in memory.
MAX_LINE_BYTES = 1024**2
#: The keys of a query line: key -> (required, check). ``check(value, key)`` returns the parsed
#: value or raises InputError. The goal is one of ``goal``, ``goal_pose`` and ``goals``
#: (checked together by :func:`parse_query`); ``scene`` is read by
#: :class:`~tango_planner.cli._scene.SceneFiles`.
QUERY_KEYS: dict[str, tuple[bool, Any]] = {
    "start": (True, lambda v, k: _vector(v, k)),
    "goal": (False, lambda v, k: _vector(v, k)),
    "goal_pose": (False, lambda v, k: v),
    "goals": (False, lambda v, k: v),
    "id": (False, lambda v, k: v),
    "scene": (False, lambda v, k: v),
}
_ID_RE = re.compile(r'"id"\s*:\s*("(?:[^"\\]|\\.){0,256}"|-?[0-9]{1,40}(?:\.[0-9]+)?)\s*[,}]')


def read_query_object(line: str) -> dict[str, Any]:
    """One line as a JSON object: bounded depth and integer size, else InputError."""
    obj = decode_json(line)
    if not isinstance(obj, dict):
        raise InputError(f"expected a JSON object with 'start' and 'goal', got "
                         f"{type(obj).__name__}")
    return obj


def salvage_id(line: str) -> Any:
    """The ``id`` of a line that cannot be parsed, when it can be read on its own, else None."""
    m = _ID_RE.search(line[:MAX_LINE_BYTES])
    if m is None:
        return None
    try:
        qid = json.loads(m.group(1), parse_int=_bounded_int)
    except (ValueError, RecursionError):
        return None
    return qid if isinstance(qid, (str, int, float)) else None


def _check_id(qid: Any) -> Any:
    if not (qid is None or isinstance(qid, (str, int, float))) or isinstance(qid, bool):
        raise InputError("'id' must be a string or a number")
    return qid


def parse_query(line: str) -> tuple[Any, np.ndarray, Any]:
    """Parse one input line into ``(id, start, goal)``: ``goal`` is the joint goal (an array),
    or for ``goal_pose`` / ``goals`` lines the keyword arguments of ``Planner.plan`` (a dict,
    :func:`~tango_planner.planning.goals.json_goal`).

    Raises
    ------
    InputError
        Not JSON, not an object, too deep or with too large integers, missing/invalid
        ``start``, or not exactly one valid goal.
    """
    obj = read_query_object(line)
    fields = parse_fields(obj)
    return fields.get("id"), fields["start"], _goal(obj, fields)


def _goal(obj: dict[str, Any], fields: dict[str, Any]) -> Any:
    """The joint goal array, or the pose / goal-set keyword arguments of a query object."""
    if "goal" in fields and "goal_pose" not in obj and "goals" not in obj:
        return fields["goal"]
    if not any(k in obj for k in ("goal", "goal_pose", "goals")):
        raise InputError("missing 'goal' (or 'goal_pose' or 'goals')")
    from tango_planner.planning.goals import json_goal

    return json_goal(obj)


def parse_fields(obj: dict[str, Any]) -> dict[str, Any]:
    """The checked fields of a query object, by :data:`QUERY_KEYS`.

    Raises
    ------
    InputError
        Unknown or missing keys, or a value its check refuses.
    """
    _check_id(obj.get("id"))
    unknown = sorted(set(obj) - set(QUERY_KEYS))
    if unknown:
        raise InputError(f"unknown keys {unknown}; expected "
                         f"{', '.join(repr(k) for k in QUERY_KEYS)}")
    for key, (required, _) in QUERY_KEYS.items():
        if required and key not in obj:
            raise InputError(f"missing '{key}'")
    return {key: QUERY_KEYS[key][1](value, key) for key, value in obj.items()}


def _lines(path: str) -> Iterator[tuple[int, str | InputError]]:
    """(line number, text) of the non-blank lines; an over-long or non-UTF-8 line gives an
    InputError in place of its text (the others go on)."""
    try:
        fh: IO[bytes] = sys.stdin.buffer if path == "-" else open(path, "rb")
    except OSError as exc:
        raise InputError(f"cannot read queries file {path!r}: {exc.strerror}") from None
    try:
        i = 0
        while True:
            raw = fh.readline(MAX_LINE_BYTES + 1)
            if not raw:
                return
            i += 1
            if len(raw) > MAX_LINE_BYTES and not raw.endswith(b"\n"):
                while raw and not raw.endswith(b"\n"):  # skip the rest, a chunk at a time
                    raw = fh.readline(MAX_LINE_BYTES)
                yield i, InputError(f"line longer than {MAX_LINE_BYTES} bytes")
                continue
            try:
                line = raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                yield i, InputError(f"the line is not UTF-8 text ({exc.reason} at byte "
                                    f"{exc.start})")
                continue
            if line.strip():
                yield i, line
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
    from tango_planner.cli._scene import SceneFiles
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
            if isinstance(line, InputError):
                raise line
            try:
                obj = read_query_object(line)
            except InputError:
                qid = salvage_id(line)
                raise
            qid = obj.get("id")
            qid = qid if isinstance(qid, (str, int, float)) and not isinstance(qid, bool) else None
            fields = parse_fields(obj)
            s, g = fields["start"], _goal(obj, fields)
            sc = scenes.get(obj.get("scene"))  # the line, parsed once above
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
