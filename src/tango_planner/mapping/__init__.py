"""The C-space map: build it (offline pipeline), save and load it.

Names are imported lazily so that light users (the CLI's argument parser reads
:class:`BuildOptions`) do not pay for the whole pipeline's imports.
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = [
    "BuildOptions",
    "BuildReport",
    "CSpaceMap",
    "build_map",
    "coverage",
    "format_summary",
    "load_map",
    "paper_defaults",
    "save_map",
]

_WHERE = {
    "BuildOptions": "options", "paper_defaults": "options",
    "CSpaceMap": "cspace_map", "load_map": "loading", "BuildReport": "report",
    "save_map": "cspace_map",
    "build_map": "build", "coverage": "build", "format_summary": "build",
}


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        return getattr(importlib.import_module(f"tango_planner.mapping.{_WHERE[name]}"), name)
    raise AttributeError(f"module 'tango_planner.mapping' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)
