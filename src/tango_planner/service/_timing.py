"""The timing options of one ``POST /plan`` query (``timing``, ``speed``), as ``tango plan``'s
``--timing`` and ``--speed``: the session's resolved options with the query's method and speed.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from tango_planner.errors import InputError

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.planning.plan import PlanOptions

__all__ = ["TIMINGS", "with_timing"]

#: The accepted ``timing`` values (``tango plan --timing``).
TIMINGS = ("jerk", "stop", "blend")


def with_timing(options: PlanOptions, cspace_map: CSpaceMap, timing: str | None,
                speed: float | None) -> PlanOptions | None:
    """The session's ``options`` with a query's time parameterization and speed.

    Parameters
    ----------
    options : PlanOptions
        The session's resolved options (``Planner.options``).
    cspace_map : CSpaceMap
        The served map (its robot's jerk limits fill in ``jerk``).
    timing : {"jerk", "stop", "blend"} or None
        None: the session's method.
    speed : float or None
        Fraction in (0, 1] of the velocity, acceleration and jerk limits; None: the session's
        (the library's default, :data:`~tango_planner.planning.trajectory.DEFAULT_SPEED`,
        unless the server was started with other options).

    Returns
    -------
    PlanOptions or None
        None when neither is given (the session's options apply unchanged).

    Raises
    ------
    InputError
        An unknown timing, a speed outside (0, 1], or ``jerk`` on a session that smooths.
    """
    if timing is None and speed is None:
        return None
    if timing is not None and timing not in TIMINGS:
        raise InputError(f"timing must be one of {', '.join(TIMINGS)}, got {timing!r}")
    if speed is not None and not 0.0 < speed <= 1.0:
        raise InputError(f"speed must be in (0, 1] (a fraction of the limits), got {speed}")
    if timing == "jerk" and options.smooth:
        raise InputError("timing 'jerk' does not apply to this server's smoothed trajectories "
                         "(timed by TOPPRA); use 'stop' or leave timing out")
    base = options.timing
    traj = replace(base, method=timing or base.method,  # type: ignore[arg-type]
                   speed=base.speed if speed is None else float(speed))
    return replace(options, trajectory=traj).resolved(cspace_map)
