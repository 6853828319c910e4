"""TT-cross over the joints a function depends on, extended exactly to the full grid.

Some densities do not depend on some joints: the translational manipulability of an arm is
invariant under the base joint (a rotation about the vertical axis rotates the Jacobian's
rows, leaving ``J Jᵀ``'s spectrum unchanged) and under a last joint whose axis passes through the
TCP (its Jacobian column is zero and the other columns do not depend on it). On panda7 both
q1 and q7 are such joints, so the 7-D density is a 5-D function.

:func:`cross_approximate_invariant` runs TT-cross on the grid of the *kept* joints and inserts,
for each mode of a dropped joint, an identity core ``G[a, i, b] = δ_ab`` (constant along the
mode; rank-preserving). The result is a train on the full grid whose entries are exactly those
of the reduced train, so it equals ``f`` wherever ``f`` really does not depend on the dropped
joints. This is **checked**, not assumed: before the cross, ``f`` is evaluated at ``n_probe``
random grid cells and again with every dropped joint moved to another random bin, and a
relative change above ``probe_rtol`` raises :class:`~tango_planner.errors.ConfigError`;
after the cross, the full train's error is measured on a fresh validation set of the full grid
(``CrossReport.validation_error``), and the probe and validation evaluations are counted in
``n_evals``.

The reshape must keep every mode within one joint (``grid.mode_joints`` without −1): ``none``,
``binary``, ``interleaved``, and ``paper`` when the mode size divides the bins (e.g. ``128³``
with mode size 2). The ``paper`` reshape of ``128⁷`` (``4²⁴·2``) mixes joints in some digits
and is rejected with a hint.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, InputError
from tango_planner.tt.cross import CrossOptions, CrossReport, SweepRecord, cross_approximate
from tango_planner.tt.grid import JointGrid
from tango_planner.tt.tensor_train import TensorTrain

__all__ = ["cross_approximate_invariant", "extend_with_identity", "find_invariant_joints",
           "reduced_grid"]

FloatArray = NDArray[np.float64]


def _values(f: Callable[[FloatArray], ArrayLike], q: FloatArray) -> FloatArray:
    y = np.asarray(f(q), dtype=np.float64).reshape(-1)
    if y.shape != (q.shape[0],) or not np.all(np.isfinite(y)):
        raise InputError(f"f must return {q.shape[0]} finite values, got shape {y.shape}")
    return y


def _probe(f: Callable[[FloatArray], ArrayLike], grid: JointGrid, joints: Sequence[int],
           n_probe: int, gen: np.random.Generator) -> float:
    """Largest relative change of ``f`` when the given joints move to other random bins."""
    b = gen.integers(0, grid.bins, size=(n_probe, grid.dof))
    b2 = b.copy()
    for j in joints:
        b2[:, j] = (b[:, j] + gen.integers(1, grid.bins, size=n_probe)) % grid.bins
    y = _values(f, grid.bins_to_configs(b))
    y2 = _values(f, grid.bins_to_configs(b2))
    scale = max(float(np.max(np.abs(y))), 1e-300)
    return float(np.max(np.abs(y - y2)) / scale)


def find_invariant_joints(f: Callable[[FloatArray], ArrayLike], grid: JointGrid, *,
                          n_probe: int = 256, probe_rtol: float = 1e-9,
                          rng: RngLike = None) -> tuple[tuple[int, ...], int]:
    """Joints along which ``f`` does not change at ``n_probe`` random grid cells.

    Parameters
    ----------
    f : callable
        ``(m, dof)`` configurations → ``(m,)`` finite values.
    grid : JointGrid
    n_probe : int
        Random cells per joint (≥ 1); each costs two evaluations.
    probe_rtol : float
        Largest relative change (to ``max |f|``) still counted as invariant (≥ 0).
    rng : Generator, int or None

    Returns
    -------
    joints : tuple of int
        0-based indices, ascending; never all joints (at least one is kept).
    n_evals : int
        Evaluations of ``f`` spent.

    Raises
    ------
    ConfigError
        ``n_probe < 1`` or a negative ``probe_rtol``.
    InputError
        ``f`` returns a wrong shape or non-finite values.
    """
    if n_probe < 1 or not probe_rtol >= 0:
        raise ConfigError(f"n_probe must be >= 1 and probe_rtol >= 0, got {n_probe}, "
                          f"{probe_rtol}")
    gen = as_generator(rng)
    out = [j for j in range(grid.dof) if _probe(f, grid, [j], n_probe, gen) <= probe_rtol]
    if len(out) == grid.dof:
        out = out[1:]  # a constant function: keep one joint to approximate
    return tuple(out), 2 * n_probe * grid.dof


def reduced_grid(grid: JointGrid, drop: Sequence[int]) -> JointGrid:
    """The grid of the kept joints whose modes are the full grid's modes of those joints.

    Raises
    ------
    ConfigError
        A reshape with a mode that mixes joints, a joint index out of range, or dropping
        every joint.
    """
    dropped = sorted(set(int(j) for j in drop))
    if any(j < 0 or j >= grid.dof for j in dropped) or len(dropped) >= grid.dof:
        raise ConfigError(f"drop: expected distinct joint indices in [0, {grid.dof}) keeping at "
                          f"least one joint, got {list(drop)}")
    owners = grid.mode_joints
    if -1 in owners:
        raise ConfigError(f"reshape {grid.reshape!r} with shape {grid.shape} has modes that mix "
                          f"two joints, so constant cores cannot be inserted; hint: use reshape "
                          f"'binary', 'interleaved' or 'none'")
    kept = [j for j in range(grid.dof) if j not in dropped]
    if grid.reshape == "paper":  # aligned: per-joint base-M digits, joint-major = binary
        sub = JointGrid(grid.lower[kept], grid.upper[kept], grid.bins, "binary",
                        mode_size=grid.mode_size)
    else:
        sub = JointGrid(grid.lower[kept], grid.upper[kept], grid.bins, grid.reshape,
                        mode_size=grid.mode_size)
    want = [grid.shape[i] for i, j in enumerate(owners) if j in kept]
    want_owner = [kept.index(j) for j in owners if j in kept]
    if list(sub.shape) != want or list(sub.mode_joints) != want_owner:  # pragma: no cover
        raise ConfigError(f"internal: reduced grid {sub.shape} does not match the kept modes "
                          f"{tuple(want)} of {grid.shape}")
    return sub


def extend_with_identity(tt_sub: TensorTrain, grid: JointGrid, kept: Sequence[int]
                         ) -> TensorTrain:
    """The train on ``grid`` that equals ``tt_sub`` and is constant along the other joints.

    Parameters
    ----------
    tt_sub : TensorTrain
        A train on the reduced grid of the ``kept`` joints (:func:`reduced_grid`), its cores in
        the order of those joints' modes in ``grid``.
    grid : JointGrid
        The full grid.
    kept : sequence of int
        0-based joints of ``grid`` that ``tt_sub`` covers, ascending.

    Returns
    -------
    TensorTrain
        Shape ``grid.shape``: the cores of ``tt_sub`` on the kept joints' modes, and at every
        mode of a dropped joint an identity core ``I_r`` repeated over the mode (``r`` the
        rank at that bond), so ``full[i] = tt_sub[i restricted to the kept modes]``.
    """
    cores = []
    it = iter(tt_sub.cores)
    r = 1
    for i, j in enumerate(grid.mode_joints):
        if j in kept:
            c = next(it)
            r = int(c.shape[2])
            cores.append(np.asarray(c))
        else:
            cores.append(np.repeat(np.eye(r)[:, None, :], grid.shape[i], axis=1))
    return TensorTrain(cores)


def cross_approximate_invariant(f: Callable[[FloatArray], ArrayLike], grid: JointGrid,
                                drop: Sequence[int], options: CrossOptions | None = None, *,
                                rng: RngLike = None, n_probe: int = 256,
                                probe_rtol: float = 1e-9,
                                on_sweep: Callable[[SweepRecord], None] | None = None
                                ) -> tuple[TensorTrain, CrossReport]:
    """TT-cross of ``f`` over the joints not in ``drop``, extended by identity cores.

    Parameters
    ----------
    f : callable
        ``(m, dof)`` configurations → ``(m,)`` finite values; must not depend on the joints
        in ``drop`` (checked, module docstring).
    grid : JointGrid
        The full grid; the returned train has shape ``grid.shape``.
    drop : sequence of int
        0-based joints ``f`` does not depend on (e.g. from :func:`find_invariant_joints`).
    options : CrossOptions, optional
        TT-cross options of the reduced cross (:func:`~tango_planner.tt.cross.cross_approximate`);
        ``options.n_validation`` is also the size of the full-grid check.
    rng : Generator, int or None
    n_probe : int
        Random cells of the invariance check (≥ 1).
    probe_rtol : float
        Largest accepted relative change of ``f`` in the check.
    on_sweep : callable, optional
        Called with each sweep's :class:`~tango_planner.tt.cross.SweepRecord` (progress).

    Returns
    -------
    tt : TensorTrain
        Shape ``grid.shape``.
    report : CrossReport
        The reduced cross's report with ``ranks``, ``n_params``, ``validation_error`` and
        ``converged`` of the full train (measured on a fresh full-grid validation set),
        ``n_evals`` including the probe and the full-grid validation, and the total time.

    Raises
    ------
    ConfigError
        A reshape that mixes joints, bad joint indices, or ``f`` changes along a dropped joint
        by more than ``probe_rtol``.
    InputError
        ``f`` returns a wrong shape or non-finite values.
    """
    t0 = time.perf_counter()
    opts = options if options is not None else CrossOptions()
    n_validation = opts.n_validation
    gen = as_generator(rng)
    sub = reduced_grid(grid, drop)
    dropped = sorted(set(int(j) for j in drop))
    kept = [j for j in range(grid.dof) if j not in dropped]
    change = _probe(f, grid, dropped, n_probe, gen)
    if change > probe_rtol:
        raise ConfigError(f"f changes by {change:.3g} (relative) along joints "
                          f"{[j + 1 for j in dropped]} (1-based); they cannot be dropped")
    fill = grid.bins_to_configs(np.full((1, grid.dof), grid.bins // 2))[0]

    def f_sub(qs: FloatArray) -> FloatArray:
        q = np.repeat(fill[None, :], qs.shape[0], axis=0)
        q[:, kept] = qs
        return _values(f, q)

    tt_sub, rep = cross_approximate(f_sub, sub, opts, rng=gen, on_sweep=on_sweep)
    full = extend_with_identity(tt_sub, grid, kept)
    mi = grid.random_multi(n_validation, gen)
    y = _values(f, grid.multi_to_configs(mi))
    err = float(np.linalg.norm(full.evaluate(mi) - y) / max(float(np.linalg.norm(y)), 1e-300))
    report = replace(rep, n_evals=rep.n_evals + 2 * n_probe + n_validation,
                     ranks=full.ranks, n_params=full.n_params, validation_error=err,
                     converged=err <= rep.rtol, time_s=time.perf_counter() - t0)
    return full, report
