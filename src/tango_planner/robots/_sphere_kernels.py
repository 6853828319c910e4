"""Compiled (numba) kernels of the sphere tests of :mod:`tango_planner.robots.spheres`.

Imported lazily, by :func:`tango_planner.robots.spheres.sphere_kernels`, when a sphere cover is
built (``tango --help`` and a cold ``tango plan`` never import numba). Each kernel loops over
configurations and, per configuration, runs the chain's forward kinematics, places the spheres
(and surface points) and tests them, with early exits; nothing of size ``(spheres, n)`` is
materialised. ``cache=True``: compiled once per machine (numba's on-disk cache), then loaded.

The arithmetic is the numpy path's (same formulas, float64; no ``fastmath``), so the bounds
are as conservative: round-off of the kinematics is ~1e-15 m, far below the 1 mm margin.

Chain (see :mod:`tango_planner.robots.kinematics`): ``F_0 = I`` (the fixed base) and
``F_i = F_{i-1} · C_i · Z(q_i)`` with ``C_i = (c_rot[i-1], c_trans[i-1])``; a point fixed in
frame ``f`` at local ``p`` is at ``R_f p + o_f``.
"""

from __future__ import annotations

import math
from typing import Any

import numba as nb
import numpy as np

#: Scene-object kinds of :func:`_object_sd` (``obj_kind``).
KIND_BOX, KIND_SPHERE, KIND_CYLINDER = 0, 1, 2


@nb.njit(cache=True, nogil=True)
def _frames(q: Any, cos_q: Any, sin_q: Any, c_rot: Any, c_trans: Any, revolute: Any,
            q_index: Any, rot: Any, org: Any, a: Any) -> None:  # pragma: no cover - compiled
    """Frames ``rot (J+1, 3, 3)`` and ``org (J+1, 3)`` of one configuration ``q (dof,)``
    whose cosines and sines are ``cos_q``, ``sin_q`` (computed by numpy for the whole batch:
    vectorised, several times faster than per-element calls); ``a``: a ``(3, 3)`` scratch."""
    n_j = c_rot.shape[0]
    for r in range(3):
        org[0, r] = 0.0
        for c in range(3):
            rot[0, r, c] = 1.0 if r == c else 0.0
    for i in range(n_j):
        for r in range(3):
            acc = org[i, r]
            for k in range(3):
                acc += rot[i, r, k] * c_trans[i, k]
            org[i + 1, r] = acc
        for r in range(3):
            for c in range(3):
                acc = 0.0
                for k in range(3):
                    acc += rot[i, r, k] * c_rot[i, k, c]
                a[r, c] = acc
        v = q[q_index[i]]
        if revolute[i]:
            cq, sq = cos_q[q_index[i]], sin_q[q_index[i]]
            for r in range(3):
                rot[i + 1, r, 0] = a[r, 0] * cq + a[r, 1] * sq
                rot[i + 1, r, 1] = a[r, 1] * cq - a[r, 0] * sq
                rot[i + 1, r, 2] = a[r, 2]
        else:
            for r in range(3):
                for c in range(3):
                    rot[i + 1, r, c] = a[r, c]
                org[i + 1, r] += a[r, 2] * v


@nb.njit(cache=True, nogil=True)
def _place(rot: Any, org: Any, frame: Any, local: Any, out: Any) -> None:  # pragma: no cover
    """World positions ``out (m, 3)`` of points ``local (m, 3)`` fixed in frames ``frame``."""
    for s in range(local.shape[0]):
        f = frame[s]
        for r in range(3):
            out[s, r] = (org[f, r] + rot[f, r, 0] * local[s, 0] + rot[f, r, 1] * local[s, 1]
                         + rot[f, r, 2] * local[s, 2])


@nb.njit(cache=True, nogil=True)
def place_spheres(q: Any, cos_q: Any, sin_q: Any, c_rot: Any, c_trans: Any, revolute: Any,
                  q_index: Any, frame: Any, local: Any) -> Any:  # pragma: no cover - compiled
    """Positions ``(n, m, 3)`` of points fixed in the chain's frames (tests, debugging)."""
    n_j = c_rot.shape[0]
    rot = np.empty((n_j + 1, 3, 3))
    org = np.empty((n_j + 1, 3))
    scratch = np.empty((3, 3))
    out = np.empty((q.shape[0], local.shape[0], 3))
    for j in range(q.shape[0]):
        _frames(q[j], cos_q[j], sin_q[j], c_rot, c_trans, revolute, q_index, rot, org,
                scratch)
        _place(rot, org, frame, local, out[j])
    return out


@nb.njit(cache=True, nogil=True)
def self_near(q: Any, cos_q: Any, sin_q: Any, c_rot: Any, c_trans: Any, revolute: Any,
              q_index: Any, s_frame: Any, s_local: Any, b_frame: Any, b_local: Any, pair_a: Any,
              pair_b: Any, pair_bound2: Any, sp_start: Any, sp_i: Any, sp_j: Any,
              sp_need2: Any, near: Any) -> Any:  # pragma: no cover - compiled
    """Self-collision sphere test of configurations ``q (n, dof)``.

    ``near[j, k]`` is set ``False`` only where pair ``k`` is certainly apart at ``q[j]``:
    the bounding balls of its two covers (centres ``b_local`` in frames ``b_frame``, per
    geometry) are apart by more than ``sqrt(pair_bound2[k])``, or every sphere pair
    ``sp_start[k] <= e < sp_start[k + 1]`` (rows ``sp_i[e]``, ``sp_j[e]``) is farther than
    ``sqrt(sp_need2[e])``. Returns the rows with some near pair, ``(n,)`` bool.
    """
    n_j = c_rot.shape[0]
    rot = np.empty((n_j + 1, 3, 3))
    org = np.empty((n_j + 1, 3))
    scratch = np.empty((3, 3))
    x = np.empty((s_local.shape[0], 3))
    bc = np.empty((b_local.shape[0], 3))
    placed = np.zeros(s_local.shape[0], dtype=np.bool_)
    out = np.zeros(q.shape[0], dtype=np.bool_)
    for j in range(q.shape[0]):
        _frames(q[j], cos_q[j], sin_q[j], c_rot, c_trans, revolute, q_index, rot, org,
                scratch)
        _place(rot, org, b_frame, b_local, bc)
        placed[:] = False
        for k in range(pair_a.shape[0]):
            a, b = pair_a[k], pair_b[k]
            d2 = ((bc[a, 0] - bc[b, 0]) ** 2 + (bc[a, 1] - bc[b, 1]) ** 2
                  + (bc[a, 2] - bc[b, 2]) ** 2)
            hit = False
            if d2 <= pair_bound2[k]:
                for e in range(sp_start[k], sp_start[k + 1]):
                    si, sj = sp_i[e], sp_j[e]
                    for s in (si, sj):
                        if not placed[s]:
                            f = s_frame[s]
                            for r in range(3):
                                x[s, r] = (org[f, r] + rot[f, r, 0] * s_local[s, 0]
                                           + rot[f, r, 1] * s_local[s, 1]
                                           + rot[f, r, 2] * s_local[s, 2])
                            placed[s] = True
                    d2 = ((x[si, 0] - x[sj, 0]) ** 2 + (x[si, 1] - x[sj, 1]) ** 2
                          + (x[si, 2] - x[sj, 2]) ** 2)
                    if d2 <= sp_need2[e]:
                        hit = True
                        break
            near[j, k] = hit
            if hit:
                out[j] = True
    return out


@nb.njit(cache=True, nogil=True)
def _cell(p: Any, inv: float, shift: Any, top: Any, strides: Any) -> int:  # pragma: no cover
    """Flat index of the grid cell of point ``p (3,)`` (clipped into the border layer)."""
    idx = 0
    for a in range(3):
        f = p[a] * inv + shift[a]
        if f < 0.0:
            f = 0.0
        elif f > top[a]:
            f = top[a]
        idx += int(f) * strides[a]
    return idx


@nb.njit(cache=True, nogil=True)
def _object_sd(k: int, p: Any, obj_kind: Any, obj_rot: Any, obj_pos: Any,
               obj_par: Any) -> float:  # pragma: no cover - compiled
    """Exact signed distance of point ``p`` to solid object ``k`` (box, sphere, cylinder)."""
    loc = np.empty(3)
    for c in range(3):
        loc[c] = ((p[0] - obj_pos[k, 0]) * obj_rot[k, 0, c]
                  + (p[1] - obj_pos[k, 1]) * obj_rot[k, 1, c]
                  + (p[2] - obj_pos[k, 2]) * obj_rot[k, 2, c])
    kind = obj_kind[k]
    if kind == KIND_SPHERE:
        return math.sqrt(loc[0] ** 2 + loc[1] ** 2 + loc[2] ** 2) - obj_par[k, 0]
    if kind == KIND_CYLINDER:
        dr = math.hypot(loc[0], loc[1]) - obj_par[k, 0]
        dz = abs(loc[2]) - obj_par[k, 1]
        return min(max(dr, dz), 0.0) + math.hypot(max(dr, 0.0), max(dz, 0.0))
    out2 = 0.0
    emax = -np.inf
    for c in range(3):
        e = abs(loc[c] - obj_par[k, c]) - obj_par[k, 3 + c]
        emax = max(emax, e)
        if e > 0.0:
            out2 += e * e
    return math.sqrt(out2) + min(emax, 0.0)


@nb.njit(cache=True, nogil=True)
def world_classify(q: Any, cos_q: Any, sin_q: Any, c_rot: Any, c_trans: Any, revolute: Any,
                   q_index: Any, s_frame: Any, s_local: Any, s_need: Any, s_geom: Any, p_frame: Any,
                   p_local: Any, lower: Any, upper: Any, nearest: Any, inv: float,
                   shift: Any, top: Any, strides: Any, margin: float, maybe_below: float,
                   obj_kind: Any, obj_rot: Any, obj_pos: Any, obj_par: Any,
                   near: Any) -> Any:  # pragma: no cover - compiled
    """World sphere test of configurations ``q (n, dof)`` against a distance grid.

    Returns codes ``(n,)`` int8: 0 certainly free (every sphere's cell lower bound exceeds
    ``s_need``), 1 certainly in collision (a surface point's cell upper bound is below
    ``-margin``, or its exact signed distance to the cell's nearest solid is), 2 undecided.
    ``near[j, g]`` is ``True`` where some sphere of geometry ``g`` is not proven apart (every
    row; ``upper`` empty: no solid, no collision proof).
    """
    n_j = c_rot.shape[0]
    rot = np.empty((n_j + 1, 3, 3))
    org = np.empty((n_j + 1, 3))
    scratch = np.empty((3, 3))
    x = np.empty(3)
    code = np.zeros(q.shape[0], dtype=np.int8)
    have_upper = upper.shape[0] > 0
    for j in range(q.shape[0]):
        _frames(q[j], cos_q[j], sin_q[j], c_rot, c_trans, revolute, q_index, rot, org,
                scratch)
        any_near = False
        for s in range(s_local.shape[0]):
            f = s_frame[s]
            for r in range(3):
                x[r] = (org[f, r] + rot[f, r, 0] * s_local[s, 0] + rot[f, r, 1] * s_local[s, 1]
                        + rot[f, r, 2] * s_local[s, 2])
            if lower[_cell(x, inv, shift, top, strides)] <= s_need[s]:
                near[j, s_geom[s]] = True
                any_near = True
        if not any_near:
            continue
        code[j] = 2
        if not have_upper:
            continue
        for s in range(p_local.shape[0]):
            f = p_frame[s]
            for r in range(3):
                x[r] = (org[f, r] + rot[f, r, 0] * p_local[s, 0] + rot[f, r, 1] * p_local[s, 1]
                        + rot[f, r, 2] * p_local[s, 2])
            c = _cell(x, inv, shift, top, strides)
            up = upper[c]
            if up < -margin:
                code[j] = 1
                break
            if up < maybe_below:
                k = nearest[c]
                if k >= 0 and _object_sd(k, x, obj_kind, obj_rot, obj_pos, obj_par) < -margin:
                    code[j] = 1
                    break
    return code
