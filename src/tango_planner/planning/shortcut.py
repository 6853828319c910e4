"""Length against quality: shortcut a verified path while its PDF score stays above a floor.

TANGO's graph path runs through certified regions, away from low-``p`` configurations; a
sampling planner's answer, simplified, is often the straight start–goal segment (on the held-out
MotionBenchMaker pairs the straight segment was valid for 19 of 26, and TANGO's paths were
1.03–1.29× longer). Which one a user wants is a choice: :func:`shortcut_path` makes it one
number, ``keep`` in [0, 1], the share of the graph path's PDF score (its minimum true ``p``)
that a shortcut must keep:

* ``keep = 1``: shorten only where the PDF score does not fall (quality first, never worse);
* ``keep = 0``: any segment in the safe set (limits, collisions, ``p ≥ τ``) is taken, as
  RRT-Connect + simplification would (length first);
* in between: the floor is ``τ + keep · (score − τ)``.

Greedy and deterministic: from the start, the farthest later waypoint whose straight segment
is safe with every sample's ``p`` at or above the floor is joined (the goal first: the direct
segment), then from there, until the goal. Candidates are ranked by ``p`` (about 1.5 µs per
sample on panda7) before any collision check, and the collision checks of one step run in one
batched call (:meth:`SafeSet.first_all_safe <tango_planner.metrics.safety.SafeSet.
first_all_safe>`). The result is re-verified densely as a whole.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.verify import PathCheck, densify, verify_path

__all__ = ["Shortcut", "shortcut_path"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Shortcut:
    """Outcome of :func:`shortcut_path`.

    Attributes
    ----------
    waypoints : ndarray of shape (k, dof)
        The shortcut polyline (the input's when nothing was shortened).
    check : PathCheck
        Its dense verification.
    changed : bool
        The polyline is shorter by more than 1e-6 of its length (skipping collinear vertices
        does not count).
    floor : float
        The ``p`` floor every sample of a new segment kept.
    """

    waypoints: FloatArray
    check: PathCheck
    changed: bool
    floor: float


def shortcut_path(waypoints: FloatArray, check: PathCheck, safe_set: SafeSet, keep: float,
                  max_step: float) -> Shortcut:
    """Shortcut a verified polyline (module notes).

    Parameters
    ----------
    waypoints : ndarray of shape (k, dof)
        A polyline that passed :func:`~tango_planner.planning.verify.verify_path`.
    check : PathCheck
        Its verification (its ``min_p`` is the PDF score the floor is measured from).
    safe_set : SafeSet
        The validity of every sample.
    keep : float
        In [0, 1]: the share of the PDF score above τ that every new segment keeps.
    max_step : float
        Sample spacing (rad, ∞-norm), > 0.

    Returns
    -------
    Shortcut
        ``changed`` False (and the input returned) when no waypoint could be skipped, or when
        the shortcut polyline failed its dense re-verification (it cannot, up to the floating
        point of the segment samples; the check is kept so that a failure is never returned).

    Raises
    ------
    ConfigError
        ``keep`` outside [0, 1] or ``max_step`` not > 0.
    """
    if not (np.isfinite(keep) and 0.0 <= keep <= 1.0):
        raise ConfigError(f"shortcut keep must be in [0, 1], got {keep}")
    if not (np.isfinite(max_step) and max_step > 0):
        raise ConfigError(f"max_step must be > 0, got {max_step}")
    tau = float(safe_set.tau)
    floor = tau + keep * max(float(check.min_p) - tau, 0.0)
    W = np.asarray(waypoints, dtype=np.float64)
    if W.shape[0] < 3:
        return Shortcut(W, check, False, floor)
    density = safe_set.density
    out = [0]
    i, last = 0, W.shape[0] - 1
    while i < last:
        cands = list(range(last, i + 1, -1))  # farthest first; i + 1 always works
        if not cands:
            i += 1
            out.append(i)
            continue
        segs = [densify(np.vstack([W[i], W[j]]), max_step) for j in cands]
        p_all = density(np.vstack(segs))
        cuts = np.cumsum([s.shape[0] for s in segs])[:-1]
        ok_p = [bool(np.min(p) >= floor) for p in np.split(p_all, cuts)]
        pool = [(j, s) for j, s, ok in zip(cands, segs, ok_p, strict=True) if ok]
        first = safe_set.first_all_safe([s for _, s in pool]) if pool else None
        i = pool[first][0] if first is not None else i + 1
        out.append(i)
    short = W[out]
    # only a shorter path counts (by 1e-6 of its length: skipping a collinear vertex does not)
    if _length(short) >= _length(W) * (1.0 - 1e-6):
        return Shortcut(W, check, False, floor)
    new_check = verify_path(densify(short, max_step), safe_set)
    if not new_check.ok:
        return Shortcut(W, check, False, floor)
    return Shortcut(short, new_check, True, floor)


def _length(w: FloatArray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(w, axis=0), axis=1)))
