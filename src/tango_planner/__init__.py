"""tango-planner: TANGO (Tensor ANd Graph Optimization) motion planning for manipulators.

Pipeline (each stage returns a new immutable value)::

    Robot -> Density -> TensorTrain (TT-cross) -> samples -> obstacles (RNN-DBSCAN)
          -> IRIS regions -> RegionGraph -> CSpaceMap -> plan(start, goal) -> PlanResult
"""

from __future__ import annotations

from typing import Any

__all__ = ["__version__"]


def __getattr__(name: str) -> Any:
    # the installed version is read on first use: importlib.metadata costs ~30 ms of imports,
    # which every command (`tango --help`, a cold `tango plan`) would otherwise pay
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            value = version("tango-planner")
        except PackageNotFoundError:  # pragma: no cover - source tree without install
            value = "0.0.0"
        globals()["__version__"] = value
        return value
    raise AttributeError(f"module 'tango_planner' has no attribute {name!r}")
