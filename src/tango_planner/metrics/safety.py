"""The safe set: inside the joint limits, free of self-collision, free of collision with the
robot's scene (if it has one, :meth:`~tango_planner.robots.Robot.with_scene`), and ``p(q) ≥ τ``.

τ is absolute or a quantile of ``p`` over uniform samples (default: the 0.2 quantile; see
README, Definitions);
:func:`make_safe_set` resolves it and records both the rule and the value.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError
from tango_planner.metrics.density import Density

__all__ = ["TAU_SAMPLES", "TAU_SEED", "SafeSet", "SafetyReport", "make_safe_set"]

#: Seed and sample count of the uniform sample that defines a quantile τ (part of the definition).
TAU_SEED = 20260314
TAU_SAMPLES = 100_000


#: Spacing of the first (coarse) batch of :meth:`SafeSet.all_safe`.
_STRIDE = 16


@dataclass(frozen=True)
class SafetyReport:
    """Per-configuration safety classification (arrays of shape ``(n,)``).

    Attributes
    ----------
    safe : ndarray of bool
        ``in_limits & ~collides & (p >= tau)``.
    p : ndarray of float
        True density p(q).
    cost : ndarray of float
        True cost C(q).
    in_limits : ndarray of bool
    collides : ndarray of bool
        Any collision: self-collision or collision with the robot's scene (always False for
        robots without a collision model). Checked only where ``in_limits & (p >= tau)``.
    world_collides : ndarray of bool
        Collision with the robot's scene, among the configurations free of self-collision
        (so ``world_collides`` implies ``collides``; ``collides & ~world_collides`` is
        self-collision). All False without a scene. Default (``None``): all False.
    """

    safe: NDArray[np.bool_]
    p: NDArray[np.float64]
    cost: NDArray[np.float64]
    in_limits: NDArray[np.bool_]
    collides: NDArray[np.bool_]
    world_collides: NDArray[np.bool_] = None  # type: ignore[assignment]

    def __post_init__(self) -> None:
        if self.world_collides is None:
            object.__setattr__(self, "world_collides", np.zeros_like(self.collides, dtype=bool))


@dataclass(frozen=True)
class SafeSet:
    """The safe set of a density at threshold τ; callable on ``(n, dof)`` arrays.

    Attributes
    ----------
    density : Density
    tau : float
        Absolute threshold on p, in (0, 1].
    tau_quantile : float or None
        The quantile τ came from (in (0, 1)), if any.

    Raises
    ------
    ConfigError
        (Constructor) τ not in (0, 1] or the quantile not in (0, 1).
    """

    density: Density
    tau: float
    tau_quantile: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.density, Density):
            raise ConfigError(
                f"safe set: density must be a Density, got {type(self.density).__name__}"
            )
        tau = self.tau
        if isinstance(tau, (bool, np.bool_)) or not isinstance(
            tau, (int, float, np.integer, np.floating)
        ) or not (np.isfinite(tau) and 0.0 < tau <= 1.0):
            raise ConfigError(f"tau must be a number in (0, 1], got {tau!r}")
        object.__setattr__(self, "tau", float(tau))
        tq = self.tau_quantile
        if tq is not None:
            if isinstance(tq, (bool, np.bool_)) or not isinstance(
                tq, (int, float, np.integer, np.floating)
            ) or not 0.0 < tq < 1.0:
                raise ConfigError(f"tau_quantile must be None or a number in (0, 1), got {tq!r}")
            object.__setattr__(self, "tau_quantile", float(tq))

    def classify(self, q: ArrayLike, *, check_collision: bool = True) -> SafetyReport:
        """Classify configurations ``q`` of shape ``(dof,)`` or ``(n, dof)`` with the true metric
        and collision.

        Collision is checked only where the configuration is otherwise safe (it is the expensive
        test); ``collides`` is False elsewhere unless ``check_collision`` forces nothing more.
        Configurations outside the joint limits are classified unsafe (not an error).

        Raises
        ------
        InputError
            ``q`` of the wrong shape, not real numbers (bool, complex, object), or not finite.
        """
        robot = self.density.robot
        qa = robot.check_configs(q, check_limits=False)
        in_limits = robot.within_limits(qa)
        vals = self.density.evaluate(qa)
        ok = in_limits & (vals.p >= self.tau)
        collides = np.zeros(qa.shape[0], dtype=bool)
        world = np.zeros(qa.shape[0], dtype=bool)
        if check_collision and robot.has_collision_checks and np.any(ok):
            idx = np.flatnonzero(ok)
            collides[idx] = robot.self_collision(qa[idx])
            free = idx[~collides[idx]]
            if free.size and robot.world is not None:
                world[free] = robot.world_collision(qa[free])
                collides[free] = world[free]
        return SafetyReport(
            safe=ok & ~collides, p=vals.p, cost=vals.cost, in_limits=in_limits, collides=collides,
            world_collides=world,
        )

    def __call__(self, q: ArrayLike) -> NDArray[np.bool_]:
        """Safety flags, shape ``(n,)``; raises InputError as :meth:`classify`."""
        return self.classify(q).safe

    def all_safe(self, q: ArrayLike, *, stride: int = _STRIDE) -> bool:
        """Whether every configuration of ``q`` (shape ``(n, dof)``) is safe, stopping early when
        a coarse subset is not (:meth:`first_all_safe` of the one array).

        Raises
        ------
        InputError
            As :meth:`classify`.
        ConfigError
            ``stride < 1``.
        """
        return self.first_all_safe([q], stride=stride) == 0

    def first_all_safe(self, arrays: Sequence[ArrayLike], *, stride: int = _STRIDE
                       ) -> int | None:
        """Index of the first array of ``arrays`` whose rows are all safe, or None.

        The coarse rows of every array (every ``stride``-th and its last; all of an array of at
        most ``2·stride`` rows) are classified in one batched call first, then the other rows
        of the arrays that passed, in order, one call each until one array is all safe. An
        unsafe stretch of a densely sampled segment longer than ``stride`` samples is found by
        the coarse batch, and the collision checks' fixed cost per call is paid about once per
        array that is checked in full. The answer is exactly that of checking each array in
        full, in order.

        Parameters
        ----------
        arrays : sequence of array_like of shape (n_i, dof)
            E.g. the densely sampled candidate segments of a connector, in order of preference.
        stride : int
            Spacing of the coarse rows, ≥ 1.

        Returns
        -------
        int or None

        Raises
        ------
        InputError
            As :meth:`classify`.
        ConfigError
            ``stride < 1``.
        """
        if not (isinstance(stride, (int, np.integer)) and stride >= 1):
            raise ConfigError(f"stride must be an integer >= 1, got {stride!r}")
        robot = self.density.robot
        qs = [robot.check_configs(q, check_limits=False) for q in arrays]
        if not qs:
            return None
        masks = []
        for qa in qs:
            coarse = np.ones(qa.shape[0], dtype=bool)
            if qa.shape[0] > 2 * stride:
                coarse[:] = False
                coarse[::stride] = True
                coarse[-1] = True
            masks.append(coarse)
        flags = self.classify(np.vstack([qa[c] for qa, c in zip(qs, masks, strict=True)])).safe
        cuts = np.cumsum([int(c.sum()) for c in masks])[:-1]
        for i, (qa, c, ok) in enumerate(zip(qs, masks, np.split(flags, cuts), strict=True)):
            if not ok.all():
                continue
            if c.all() or bool(np.all(self.classify(qa[~c]).safe)):
                return i
        return None

    def describe(self) -> dict[str, object]:
        """JSON-serialisable parameters."""
        return {"tau": self.tau, "tau_quantile": self.tau_quantile}


def make_safe_set(
    density: Density,
    tau: float | None = None,
    *,
    quantile: float = 0.2,
    n_samples: int = TAU_SAMPLES,
    rng: RngLike = TAU_SEED,
) -> SafeSet:
    """Resolve τ and return the :class:`SafeSet`.

    Parameters
    ----------
    density : Density
    tau : float, optional
        Absolute threshold in (0, 1]; if None, τ is the ``quantile`` of p over ``n_samples``
        uniform samples drawn with ``rng`` (fixed by default, so τ is deterministic).
    quantile : float
        Quantile in (0, 1) used when ``tau`` is None.
    n_samples : int
    rng : Generator, int or None

    Returns
    -------
    SafeSet

    Raises
    ------
    ConfigError
        τ or quantile out of range.
    """
    if tau is not None:
        return SafeSet(density=density, tau=tau, tau_quantile=None)
    if not 0.0 < quantile < 1.0:
        raise ConfigError(f"tau quantile must be in (0, 1), got {quantile}")
    robot = density.robot
    q = as_generator(rng).uniform(robot.lower, robot.upper, size=(n_samples, robot.dof))
    value = float(np.quantile(density(q), quantile))
    if not value > 0.0:
        raise ConfigError(
            f"the {quantile} quantile of p over {n_samples} uniform samples is {value:.3g} "
            f"(p = exp(−γ·C) underflows at γ = {density.gamma:g}): τ must be > 0; hint: lower "
            "gamma or raise the quantile"
        )
    return SafeSet(density=density, tau=value, tau_quantile=float(quantile))
