"""Random start/goal pairs of the paper's protocol (§VII-B), made precise.

A pair is two configurations drawn uniformly in the joint box, both safe under the map's safe set
(limits, self-collision, ``p ≥ τ``), with ``‖q_s − q_g‖₂ ≥ min_fraction · ‖upper − lower‖₂``
(default 0.45). Pairs depend only on the safe set and ``rng``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError
from tango_planner.metrics.safety import SafeSet

__all__ = ["MIN_DISTANCE_FRACTION", "random_pairs"]

MIN_DISTANCE_FRACTION = 0.45


def random_pairs(safe_set: SafeSet, n_pairs: int, rng: RngLike = 0, *,
                 min_fraction: float = MIN_DISTANCE_FRACTION, max_tries: int = 1000
                 ) -> NDArray[np.float64]:
    """Draw ``n_pairs`` safe start/goal pairs at least ``min_fraction`` of the box diagonal apart.

    Parameters
    ----------
    safe_set : SafeSet
    n_pairs : int
        Number of pairs (≥ 1).
    rng : Generator, int or None
    min_fraction : float
        Minimum distance as a fraction of ``‖upper − lower‖`` in ``[0, 1)``.
    max_tries : int
        Batches of candidates tried before giving up.

    Returns
    -------
    ndarray of shape (n_pairs, 2, dof)
        ``pairs[i, 0]`` is the start, ``pairs[i, 1]`` the goal.

    Raises
    ------
    ConfigError
        Invalid arguments, or no such pairs found within ``max_tries`` batches.
    """
    if n_pairs < 1 or not 0.0 <= min_fraction < 1.0:
        raise ConfigError(f"need n_pairs >= 1 and 0 <= min_fraction < 1, got {n_pairs}, "
                          f"{min_fraction}")
    gen = as_generator(rng)
    robot = safe_set.density.robot
    dmin = min_fraction * float(np.linalg.norm(robot.extent))
    out: list[NDArray[np.float64]] = []
    for _ in range(max_tries):
        a = gen.uniform(robot.lower, robot.upper, size=(256, robot.dof))
        b = gen.uniform(robot.lower, robot.upper, size=(256, robot.dof))
        ok = np.linalg.norm(a - b, axis=1) >= dmin
        a, b = a[ok], b[ok]
        if a.shape[0] == 0:
            continue
        ok = safe_set(a) & safe_set(b)
        for s, g in zip(a[ok], b[ok], strict=True):
            out.append(np.stack([s, g]))
            if len(out) == n_pairs:
                return np.array(out)
    raise ConfigError(f"found only {len(out)} of {n_pairs} safe pairs at distance >= {dmin:.3g}"
                      f" after {max_tries} batches; lower min_fraction")
