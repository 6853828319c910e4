"""Helpers shared by the sub-commands: parsing joint vectors, printing JSON and tables."""

from __future__ import annotations

import numpy as np

from tango_planner._format import format_table, print_json, to_jsonable
from tango_planner.errors import InputError

__all__ = ["format_table", "parse_vector", "print_json", "to_jsonable"]


def parse_vector(text: str, what: str = "configuration") -> np.ndarray:
    """Parse ``"q1,q2,..."`` (commas and/or spaces) into a float vector.

    Raises
    ------
    InputError
        Empty or non-numeric entries.
    """
    parts = [p for p in text.replace(",", " ").split() if p]
    if not parts:
        raise InputError(f"{what} is empty; expected comma-separated numbers like '0.1,-0.5,1.2'")
    try:
        return np.array([float(p) for p in parts])
    except ValueError:
        raise InputError(f"{what} {text!r} is not a list of numbers") from None
