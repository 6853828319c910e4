"""The one reader of untrusted query JSON (a ``tango plan --queries`` line, a ``POST /plan``
body) and the one joint-vector validator, shared by the batch and the service.

Bounded: nesting at most :data:`MAX_LINE_DEPTH`, integers of at most :data:`MAX_INT_DIGITS`
digits; a joint vector is a non-empty list of finite numbers (no booleans, no numeric strings)
or a ``"q1,q2,..."`` string.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from tango_planner.errors import InputError

__all__ = ["MAX_INT_DIGITS", "MAX_LINE_DEPTH", "decode_json", "joint_vector"]

#: Deepest JSON nesting of a line (a query nests 2 deep).
MAX_LINE_DEPTH = 16
#: Most digits of an integer in a line (Python's own limit is 4300; a query needs ~20).
MAX_INT_DIGITS = 100

def joint_vector(value: Any, what: str) -> np.ndarray:
    """A joint vector of a query: a non-empty list of finite numbers (not booleans, not
    strings) or a ``"q1,q2,..."`` string; the one validator of the batch and the API.

    Returns
    -------
    ndarray of shape (n,)

    Raises
    ------
    InputError
        Anything else (the message shows the value, cut to 200 characters).
    """
    return _vector(value, what)


def _vector(value: Any, what: str) -> np.ndarray:
    if isinstance(value, str):
        return _parse_text(value, what)
    if not isinstance(value, list) or not value:
        raise InputError(f"{what} must be a non-empty list of numbers, got {value!r}"[:200])
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise InputError(f"{what} must contain only numbers, got {value!r}"[:200])
    x = np.array(value, dtype=np.float64)
    if not np.all(np.isfinite(x)):
        raise InputError(f"{what} has non-finite values: {value!r}"[:200])
    return x


def _parse_text(text: str, what: str) -> np.ndarray:
    """``"q1,q2,..."`` (commas and/or spaces) as a float vector (as ``tango plan --start``)."""
    parts = [p for p in text.replace(",", " ").split() if p]
    if not parts:
        raise InputError(f"{what} is empty; expected comma-separated numbers like '0.1,-0.5,1.2'")
    try:
        x = np.array([float(p) for p in parts])
    except ValueError:
        raise InputError(f"{what} {text!r:.200} is not a list of numbers") from None
    return x


def _bounded_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise ValueError(f"an integer of {len(text.lstrip('-'))} digits (at most "
                         f"{MAX_INT_DIGITS})")
    return int(text)


def _depth_ok(line: str) -> bool:
    """Whether the brackets of ``line`` (outside strings) nest at most MAX_LINE_DEPTH deep."""
    depth = 0
    in_str = esc = False
    for ch in line:
        if in_str:
            esc, in_str = (False, True) if esc else (ch == "\\", ch != '"')
        elif ch == '"':
            in_str = True
        elif ch in "[{":
            depth += 1
            if depth > MAX_LINE_DEPTH:
                return False
        elif ch in "]}":
            depth -= 1
    return True


def decode_json(text: str | bytes) -> Any:
    """A query's JSON text (a batch line, a request body) parsed with bounded depth and integer
    size: the one reader of untrusted query JSON.

    Raises
    ------
    InputError
        Not UTF-8, not JSON, nested deeper than :data:`MAX_LINE_DEPTH` or with an integer of
        more than :data:`MAX_INT_DIGITS` digits (one line saying which).
    """
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InputError(f"not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    if not _depth_ok(text):
        raise InputError(f"JSON nests deeper than {MAX_LINE_DEPTH} levels")
    try:
        return json.loads(text, parse_int=_bounded_int)
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON ({exc.msg} at column {exc.colno})") from None
    except (ValueError, RecursionError) as exc:
        raise InputError(f"not valid query JSON ({str(exc)[:120]})") from None


