"""The safe set: inside the joint limits, free of self-collision, free of collision with the
robot's scene (if it has one, :meth:`~tango_planner.robots.Robot.with_scene`), and ``p(q) ≥ τ``.

τ is absolute or a quantile of ``p`` over uniform samples (default: the 0.2 quantile; see
README, Definitions);
:func:`make_safe_set` resolves it and records both the rule and the value.
"""

from __future__ import annotations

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
        a coarse subset is not.

        Every ``stride``-th row is classified first, then (only if those are all safe) the rest
        in one batch: an unsafe stretch of a densely sampled segment longer than ``stride``
        samples is found by the first, small batch, and a safe ``q`` costs two batched calls
        instead of one (the collision checks have a fixed cost per call). The answer is exactly
        ``bool(np.all(self(q)))``.

        Parameters
        ----------
        q : array_like of shape (n, dof)
        stride : int
            Spacing of the first batch, ≥ 1; ``n ≤ 2·stride`` rows are classified in one batch.

        Raises
        ------
        InputError
            As :meth:`classify`.
        ConfigError
            ``stride < 1``.
        """
        if not (isinstance(stride, (int, np.integer)) and stride >= 1):
            raise ConfigError(f"stride must be an integer >= 1, got {stride!r}")
        qa = self.density.robot.check_configs(q, check_limits=False)
        n = qa.shape[0]
        if n <= 2 * stride:
            return bool(np.all(self.classify(qa).safe))
        coarse = np.zeros(n, dtype=bool)
        coarse[::stride] = True
        coarse[-1] = True
        if not np.all(self.classify(qa[coarse]).safe):
            return False
        return bool(np.all(self.classify(qa[~coarse]).safe))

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
