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
              sp_need2: Any, seg_start: Any, seg_dir: Any, v_start: Any, v_local: Any,
              margin: float, b_radius: Any, h_start: Any, h_plane: Any, solid: Any,
              one_piece: Any, p_start: Any, p_local: Any, near: Any,
              sure: Any) -> Any:  # pragma: no cover - compiled
    """Self-collision sphere test of configurations ``q (n, dof)``.

    ``near[j, k]`` is set ``False`` only where pair ``k`` is certainly apart at ``q[j]``:
    the bounding balls of its two covers (centres ``b_local`` in frames ``b_frame``, per
    geometry) are apart by more than ``sqrt(pair_bound2[k])``, or every sphere pair
    ``sp_start[k] <= e < sp_start[k + 1]`` (rows ``sp_i[e]``, ``sp_j[e]``) is farther than
    ``sqrt(sp_need2[e])``, or (:func:`_separated`) a plane separates the two geometries'
    vertex sets (``v_local[v_start[g]:v_start[g + 1]]``, empty: no such test) by more than
    ``margin``, its normal the direction between the closest points of their capsule
    segments (``seg_start + t seg_dir``). Returns the rows with some near pair, ``(n,)``
    bool.

    ``sure[j]`` is set ``True`` only where some near pair is certainly in contact
    (:func:`_contains`); that row's ``near`` flags are then all ``False`` (decided). ``(3,)`` and
    ``(4, 3)`` scratch arrays are made once per call (an allocation per pair would cost more
    than the tests).
    """
    n_j = c_rot.shape[0]
    rot = np.empty((n_j + 1, 3, 3))
    org = np.empty((n_j + 1, 3))
    scratch = np.empty((3, 3))
    x = np.empty((s_local.shape[0], 3))
    bc = np.empty((b_local.shape[0], 3))
    d = np.empty(3)
    tmp = np.empty((4, 3))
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
            if hit and v_start[a + 1] > v_start[a] and v_start[b + 1] > v_start[b]:
                _segment_direction(rot, org, b_frame[a], b_frame[b], seg_start[a],
                                   seg_dir[a], seg_start[b], seg_dir[b], d, tmp)
                if _separated(rot, org, b_frame[a], b_frame[b],
                              v_local[v_start[a]:v_start[a + 1]],
                              v_local[v_start[b]:v_start[b + 1]], d, margin):
                    hit = False
            near[j, k] = hit
            if hit:
                out[j] = True
                if (_contains(rot, org, a, b, b_frame, b_local, b_radius, h_start, h_plane,
                              solid, one_piece, p_start, p_local, v_start, v_local, margin,
                              tmp)
                        or _contains(rot, org, b, a, b_frame, b_local, b_radius, h_start,
                                     h_plane, solid, one_piece, p_start, p_local, v_start,
                                     v_local, margin, tmp)):
                    sure[j] = True
                    for k2 in range(pair_a.shape[0]):
                        near[j, k2] = False
                    out[j] = False
                    break
    return out


@nb.njit(cache=True, nogil=True)
def _contains(rot: Any, org: Any, a: int, b: int, b_frame: Any, b_local: Any, b_radius: Any,
              h_start: Any, h_plane: Any, solid: Any, one_piece: Any, p_start: Any,
              p_local: Any, v_start: Any, v_local: Any, margin: float,
              tmp: Any) -> bool:  # pragma: no cover - compiled
    """Whether geometries ``a`` and ``b`` are certainly in contact (coal's answer) because
    of ``b``'s surface points (``p_local[p_start[b]:p_start[b + 1]]``, frame ``b_frame[b]``):

    * one is inside ``a``'s solid by more than ``margin`` (every plane of ``a``,
      ``n·x < o - margin``: the planes' half-spaces meet inside the solid) and ``a`` is a
      solid for coal (a box): ``b``'s surface meets it;
    * or ``b``'s surface is one piece, one of its points is inside ``a`` by more than
      ``margin`` and another is outside ``a`` by more than ``margin`` (outside the ball
      containing ``a``'s cover, or beyond a plane bounding ``a``'s vertices): a path on
      ``b``'s surface between them crosses ``a``'s surface, so triangles of the two meet.
    """
    ha0, ha1 = h_start[a], h_start[a + 1]
    pb0, pb1 = p_start[b], p_start[b + 1]
    if ha1 == ha0 or pb1 == pb0 or not (solid[a] or one_piece[b]):
        return False
    fa, fb = b_frame[a], b_frame[b]
    found_in = False
    found_out = bool(solid[a])
    x, y = tmp[0], tmp[1]
    for i in range(pb0, pb1):
        for r in range(3):
            x[r] = (org[fb, r] + rot[fb, r, 0] * p_local[i, 0] + rot[fb, r, 1] * p_local[i, 1]
                    + rot[fb, r, 2] * p_local[i, 2])
        for c in range(3):  # into a's frame: R_a^T (x - o_a)
            y[c] = ((x[0] - org[fa, 0]) * rot[fa, 0, c] + (x[1] - org[fa, 1]) * rot[fa, 1, c]
                    + (x[2] - org[fa, 2]) * rot[fa, 2, c])
        inside = True
        for h in range(ha0, ha1):
            if (h_plane[h, 0] * y[0] + h_plane[h, 1] * y[1] + h_plane[h, 2] * y[2]
                    >= h_plane[h, 3] - margin):
                inside = False
                break
        if inside:
            found_in = True
        elif not found_out:
            d0 = y[0] - b_local[a, 0]
            d1 = y[1] - b_local[a, 1]
            d2 = y[2] - b_local[a, 2]
            norm = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
            if norm > b_radius[a] + margin:
                found_out = True
            elif norm > 1e-9 and v_start[a + 1] > v_start[a]:
                hi = -np.inf
                for v in range(v_start[a], v_start[a + 1]):
                    t = d0 * v_local[v, 0] + d1 * v_local[v, 1] + d2 * v_local[v, 2]
                    if t > hi:
                        hi = t
                if d0 * y[0] + d1 * y[1] + d2 * y[2] - hi > margin * norm:
                    found_out = True
        if found_in and found_out:
            return True
    return False


@nb.njit(cache=True, nogil=True)
def _clamp01(v: float) -> float:  # pragma: no cover - compiled
    return 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)


@nb.njit(cache=True, nogil=True)
def _segment_direction(rot: Any, org: Any, fa: int, fb: int, pa: Any, da: Any, pb: Any,
                       db: Any, out: Any, tmp: Any) -> None:  # pragma: no cover - compiled
    """``out`` = the vector from segment ``a`` to segment ``b`` between (approximately) their
    closest points (Ericson's clamped solution; only a direction to try, never a bound);
    ``tmp``: a ``(4, 3)`` scratch."""
    p1, d1, p2, d2 = tmp[0], tmp[1], tmp[2], tmp[3]
    for r in range(3):
        p1[r] = org[fa, r] + rot[fa, r, 0] * pa[0] + rot[fa, r, 1] * pa[1] + rot[fa, r, 2] * pa[2]
        d1[r] = rot[fa, r, 0] * da[0] + rot[fa, r, 1] * da[1] + rot[fa, r, 2] * da[2]
        p2[r] = org[fb, r] + rot[fb, r, 0] * pb[0] + rot[fb, r, 1] * pb[1] + rot[fb, r, 2] * pb[2]
        d2[r] = rot[fb, r, 0] * db[0] + rot[fb, r, 1] * db[1] + rot[fb, r, 2] * db[2]
    a = e = f = c = b = 0.0
    for r in range(3):
        w = p1[r] - p2[r]
        a += d1[r] * d1[r]
        e += d2[r] * d2[r]
        f += d2[r] * w
        c += d1[r] * w
        b += d1[r] * d2[r]
    s = 0.0
    t = 0.0
    eps = 1e-18
    if a > eps or e > eps:
        if a <= eps:
            t = _clamp01(f / e)
        elif e <= eps:
            s = _clamp01(-c / a)
        else:
            den = a * e - b * b
            if den > 0.0:
                s = _clamp01((b * f - c * e) / den)
            t = (b * s + f) / e
            if t < 0.0:
                t = 0.0
                s = _clamp01(-c / a)
            elif t > 1.0:
                t = 1.0
                s = _clamp01((b - c) / a)
    for r in range(3):
        out[r] = (p2[r] + t * d2[r]) - (p1[r] + s * d1[r])


@nb.njit(cache=True, nogil=True)
def _separated(rot: Any, org: Any, fa: int, fb: int, va: Any, vb: Any, d: Any,
               margin: float) -> bool:  # pragma: no cover - compiled
    """Whether the plane of normal ``d`` separates the points ``va`` (frame ``fa``) from
    ``vb`` (frame ``fb``) by more than ``margin``: ``min_b d·b - max_a d·a > margin |d|``.

    A certificate for any ``d``: the convex hulls of the two sets, hence the geometries they
    contain, are then more than ``margin`` apart.
    """
    norm = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    if not norm > 1e-9:
        return False
    # d in each frame: w = R_f^T d; then d·(R p + o) = w·p + d·o
    wa0 = rot[fa, 0, 0] * d[0] + rot[fa, 1, 0] * d[1] + rot[fa, 2, 0] * d[2]
    wa1 = rot[fa, 0, 1] * d[0] + rot[fa, 1, 1] * d[1] + rot[fa, 2, 1] * d[2]
    wa2 = rot[fa, 0, 2] * d[0] + rot[fa, 1, 2] * d[1] + rot[fa, 2, 2] * d[2]
    wb0 = rot[fb, 0, 0] * d[0] + rot[fb, 1, 0] * d[1] + rot[fb, 2, 0] * d[2]
    wb1 = rot[fb, 0, 1] * d[0] + rot[fb, 1, 1] * d[1] + rot[fb, 2, 1] * d[2]
    wb2 = rot[fb, 0, 2] * d[0] + rot[fb, 1, 2] * d[1] + rot[fb, 2, 2] * d[2]
    hi_a = -np.inf
    for i in range(va.shape[0]):
        v = wa0 * va[i, 0] + wa1 * va[i, 1] + wa2 * va[i, 2]
        if v > hi_a:
            hi_a = v
    hi_a += d[0] * org[fa, 0] + d[1] * org[fa, 1] + d[2] * org[fa, 2]
    lo_b = np.inf
    for i in range(vb.shape[0]):
        v = wb0 * vb[i, 0] + wb1 * vb[i, 1] + wb2 * vb[i, 2]
        if v < lo_b:
            lo_b = v
    lo_b += d[0] * org[fb, 0] + d[1] * org[fb, 1] + d[2] * org[fb, 2]
    return lo_b - hi_a > margin * norm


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
def _to_local(k: int, p: Any, obj_rot: Any, obj_pos: Any
              ) -> tuple[float, float, float]:  # pragma: no cover - compiled
    """``R_kᵀ (p - t_k)``: point ``p`` in object ``k``'s frame (a tuple: no allocation)."""
    x, y, z = p[0] - obj_pos[k, 0], p[1] - obj_pos[k, 1], p[2] - obj_pos[k, 2]
    return (x * obj_rot[k, 0, 0] + y * obj_rot[k, 1, 0] + z * obj_rot[k, 2, 0],
            x * obj_rot[k, 0, 1] + y * obj_rot[k, 1, 1] + z * obj_rot[k, 2, 1],
            x * obj_rot[k, 0, 2] + y * obj_rot[k, 1, 2] + z * obj_rot[k, 2, 2])


@nb.njit(cache=True, nogil=True)
def _object_sd(k: int, p: Any, obj_kind: Any, obj_rot: Any, obj_pos: Any,
               obj_par: Any) -> float:  # pragma: no cover - compiled
    """Exact signed distance of point ``p`` to solid object ``k`` (box, sphere, cylinder)."""
    loc = _to_local(k, p, obj_rot, obj_pos)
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


@nb.njit(cache=True, nogil=True)
def _project(k: int, p: Any, obj_kind: Any, obj_rot: Any, obj_pos: Any, obj_par: Any,
             out: Any) -> None:  # pragma: no cover - compiled
    """``out`` = the point of solid object ``k`` nearest to ``p`` (a mesh: of its box)."""
    l0, l1, l2 = _to_local(k, p, obj_rot, obj_pos)
    kind = obj_kind[k]
    if kind == KIND_SPHERE:
        nrm = math.sqrt(l0 * l0 + l1 * l1 + l2 * l2)
        if nrm > obj_par[k, 0]:
            f = obj_par[k, 0] / nrm
            l0, l1, l2 = l0 * f, l1 * f, l2 * f
    elif kind == KIND_CYLINDER:
        rad = math.hypot(l0, l1)
        if rad > obj_par[k, 0]:
            f = obj_par[k, 0] / rad
            l0, l1 = l0 * f, l1 * f
        l2 = min(max(l2, -obj_par[k, 1]), obj_par[k, 1])
    else:
        l0 = min(max(l0, obj_par[k, 0] - obj_par[k, 3]), obj_par[k, 0] + obj_par[k, 3])
        l1 = min(max(l1, obj_par[k, 1] - obj_par[k, 4]), obj_par[k, 1] + obj_par[k, 4])
        l2 = min(max(l2, obj_par[k, 2] - obj_par[k, 5]), obj_par[k, 2] + obj_par[k, 5])
    for r in range(3):
        out[r] = (obj_pos[k, r] + obj_rot[k, r, 0] * l0 + obj_rot[k, r, 1] * l1
                  + obj_rot[k, r, 2] * l2)


@nb.njit(cache=True, nogil=True)
def _object_min(k: int, d: Any, obj_kind: Any, obj_rot: Any, obj_pos: Any,
                obj_par: Any) -> float:  # pragma: no cover - compiled
    """``min d·x`` over solid object ``k`` (a mesh: over its box, a lower bound)."""
    u = (d[0] * obj_rot[k, 0, 0] + d[1] * obj_rot[k, 1, 0] + d[2] * obj_rot[k, 2, 0],
         d[0] * obj_rot[k, 0, 1] + d[1] * obj_rot[k, 1, 1] + d[2] * obj_rot[k, 2, 1],
         d[0] * obj_rot[k, 0, 2] + d[1] * obj_rot[k, 1, 2] + d[2] * obj_rot[k, 2, 2])
    base = d[0] * obj_pos[k, 0] + d[1] * obj_pos[k, 1] + d[2] * obj_pos[k, 2]
    kind = obj_kind[k]
    if kind == KIND_SPHERE:
        return base - obj_par[k, 0] * math.sqrt(u[0] ** 2 + u[1] ** 2 + u[2] ** 2)
    if kind == KIND_CYLINDER:
        return (base - obj_par[k, 0] * math.hypot(u[0], u[1])
                - obj_par[k, 1] * abs(u[2]))
    out = base
    for c in range(3):
        out += u[c] * obj_par[k, c] - obj_par[k, 3 + c] * abs(u[c])
    return out


@nb.njit(cache=True, nogil=True)
def world_pairs(q: Any, cos_q: Any, sin_q: Any, c_rot: Any, c_trans: Any, revolute: Any,
                q_index: Any, b_frame: Any, b_local: Any, b_radius: Any, seg_start: Any,
                seg_dir: Any, v_start: Any, v_local: Any, margin: float, obj_kind: Any,
                obj_rot: Any, obj_pos: Any, obj_par: Any, near_geom: Any,
                pair_near: Any) -> Any:  # pragma: no cover - compiled
    """(Geometry, object) test of the undecided configurations ``q (m, dof)``.

    For each geometry ``g`` with ``near_geom[j, g]``, ``pair_near[j, g, w]`` is set
    ``False`` only where geometry ``g`` is certainly apart from object ``w``: the ball
    containing its spheres (``b_local`` in frame ``b_frame``, ``b_radius``) is farther than
    ``margin`` from the object (its exact signed distance; a mesh's box: a lower bound), or
    a plane separates the geometry's vertex set from the object by more than ``margin``
    (normal: from the capsule segment to the object, by three alternating projections).
    Returns the rows with some near pair, ``(m,)`` bool.
    """
    n_j = c_rot.shape[0]
    rot = np.empty((n_j + 1, 3, 3))
    org = np.empty((n_j + 1, 3))
    scratch = np.empty((3, 3))
    n_g, n_w = pair_near.shape[1], pair_near.shape[2]
    centre = np.empty(3)
    p1 = np.empty(3)
    d1 = np.empty(3)
    m = np.empty(3)
    x = np.empty(3)
    d = np.empty(3)
    out = np.zeros(q.shape[0], dtype=np.bool_)
    for j in range(q.shape[0]):
        _frames(q[j], cos_q[j], sin_q[j], c_rot, c_trans, revolute, q_index, rot, org,
                scratch)
        for g in range(n_g):
            if not near_geom[j, g]:
                for w in range(n_w):
                    pair_near[j, g, w] = False
                continue
            f = b_frame[g]
            for r in range(3):
                centre[r] = (org[f, r] + rot[f, r, 0] * b_local[g, 0]
                             + rot[f, r, 1] * b_local[g, 1] + rot[f, r, 2] * b_local[g, 2])
                p1[r] = (org[f, r] + rot[f, r, 0] * seg_start[g, 0]
                         + rot[f, r, 1] * seg_start[g, 1] + rot[f, r, 2] * seg_start[g, 2])
                d1[r] = (rot[f, r, 0] * seg_dir[g, 0] + rot[f, r, 1] * seg_dir[g, 1]
                         + rot[f, r, 2] * seg_dir[g, 2])
            len2 = d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]
            has_points = v_start[g + 1] > v_start[g]
            for w in range(n_w):
                hit = _object_sd(w, centre, obj_kind, obj_rot, obj_pos, obj_par) \
                    <= b_radius[g] + margin
                if hit and has_points:
                    for r in range(3):
                        m[r] = p1[r] + 0.5 * d1[r]
                    for _ in range(3):
                        _project(w, m, obj_kind, obj_rot, obj_pos, obj_par, x)
                        t = 0.0
                        if len2 > 0.0:
                            t = ((x[0] - p1[0]) * d1[0] + (x[1] - p1[1]) * d1[1]
                                 + (x[2] - p1[2]) * d1[2]) / len2
                            t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
                        for r in range(3):
                            m[r] = p1[r] + t * d1[r]
                    _project(w, m, obj_kind, obj_rot, obj_pos, obj_par, x)
                    for r in range(3):
                        d[r] = x[r] - m[r]
                    norm = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
                    if norm > 1e-9:
                        # the geometry's vertices' largest d·v (frame f) against the object
                        w0 = rot[f, 0, 0] * d[0] + rot[f, 1, 0] * d[1] + rot[f, 2, 0] * d[2]
                        w1 = rot[f, 0, 1] * d[0] + rot[f, 1, 1] * d[1] + rot[f, 2, 1] * d[2]
                        w2 = rot[f, 0, 2] * d[0] + rot[f, 1, 2] * d[1] + rot[f, 2, 2] * d[2]
                        hi = -np.inf
                        for i in range(v_start[g], v_start[g + 1]):
                            v = w0 * v_local[i, 0] + w1 * v_local[i, 1] + w2 * v_local[i, 2]
                            if v > hi:
                                hi = v
                        hi += d[0] * org[f, 0] + d[1] * org[f, 1] + d[2] * org[f, 2]
                        lo = _object_min(w, d, obj_kind, obj_rot, obj_pos, obj_par)
                        if lo - hi > margin * norm:
                            hit = False
                pair_near[j, g, w] = hit
                if hit:
                    out[j] = True
    return out
