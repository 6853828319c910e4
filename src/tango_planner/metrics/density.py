"""Manipulability metrics and the TANGO density ``p(q) = exp(−γ C(q))``.

Notation: ``J(q)`` is the translational TCP Jacobian (``m × dof``, ``m = 2`` planar, 3 spatial),
``λ_i`` the eigenvalues of ``M = J Jᵀ`` (``λ_i = s_i²`` for the singular values ``s_i`` of ``J``).

* **Riemannian index** (paper eq. 5) with ``Σ = σ² I``:
  ``ξ(q) = ‖log(Σ^{-1/2} M Σ^{-1/2})‖²_F = Σ_i ln(λ_i / σ²)² = Σ_i (2 ln(s_i/σ))²``; cost ``C = ξ``.
  ``σ = "auto"`` is the geometric mean of the singular values over uniform joint samples drawn with
  a fixed seed (:func:`auto_sigma`).
* **Yoshikawa** ``w(q) = √det(J Jᵀ) = Π_i s_i``. Read literally, ``exp(−γ w)`` would *peak* at
  singularities, so we use the cost ``C_Y = −ln(w / w_max)`` and ``p_Y = (w / w_max)^γ``, with
  ``w_max`` the maximum of ``w`` over the joint box (estimated by uniform samples refined by a local
  optimiser; ``C_Y`` is clipped at 0 so ``p ≤ 1``).

Both are finite everywhere: eigenvalues are floored at ``λ_floor = 1e-300`` (clearly singular), so
``ξ`` is large but finite and ``p`` underflows cleanly to 0 at exact singularities, without NaN or
warnings.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError
from tango_planner.robots.registry import default_gamma
from tango_planner.robots.robot import Robot

__all__ = [
    "Density",
    "DensityOptions",
    "DensityValues",
    "auto_sigma",
    "make_density",
    "manipulability_eigenvalues",
    "positive_finite",
    "riemannian_index",
    "yoshikawa",
]

FloatArray = NDArray[np.float64]
MetricName = Literal["riemannian", "yoshikawa"]
#: Floor on the eigenvalues of ``J Jᵀ`` so that logs stay finite at exact singularities.
LAMBDA_FLOOR = 1e-300
#: Seed and sample count used for ``σ = "auto"`` and ``w_max`` (fixed: part of the definition).
AUTO_SEED = 20260313
AUTO_SAMPLES = 100_000
#: Batch size used to bound temporaries on large inputs.
CHUNK = 16384


@dataclass(frozen=True)
class DensityOptions:
    """Options of the TANGO density.

    Attributes
    ----------
    metric : {"riemannian", "yoshikawa"}
        Cost: the Riemannian singularity index ξ or the Yoshikawa cost −ln(w/w_max).
    gamma : float or None
        Scale γ > 0 of ``p = exp(−γ C)``; ``None`` (default): the robot's value for the metric
        (:func:`tango_planner.robots.default_gamma`: the paper's 1.0 for planar arms with the
        Riemannian metric, 0.1 otherwise).
    sigma : float or "auto"
        Reference ellipsoid radius σ > 0 in m (Riemannian only); ``"auto"`` = geometric mean of
        singular values over uniform samples.
    """

    metric: MetricName = field(default="riemannian", metadata={"help": "density metric"})
    gamma: float | None = field(default=None, metadata={"help": "density scale γ > 0"})
    sigma: float | Literal["auto"] = field(default="auto", metadata={
        "help": "reference radius σ in m, or 'auto' (geometric mean)"})

    def __post_init__(self) -> None:
        if self.metric not in ("riemannian", "yoshikawa"):
            raise ConfigError(f"metric must be 'riemannian' or 'yoshikawa', got {self.metric!r}")
        if self.gamma is not None and not (np.isfinite(self.gamma) and self.gamma > 0):
            raise ConfigError(f"gamma must be a finite number > 0, got {self.gamma}")
        if self.sigma != "auto":
            if isinstance(self.sigma, str) or not (np.isfinite(self.sigma) and self.sigma > 0):
                raise ConfigError(f"sigma must be 'auto' or a number > 0, got {self.sigma!r}")


def positive_finite(name: str, value: object) -> float:
    """``value`` as a float, required to be a real, finite number > 0 (not a bool).

    Raises
    ------
    ConfigError
        Not a real number, a bool, not finite, or not > 0 (the message names ``name``).
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                      np.floating)):
        raise ConfigError(f"{name} must be a finite number > 0, got {value!r}")
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise ConfigError(f"{name} must be a finite number > 0, got {v!r}")
    return v


def manipulability_eigenvalues(jac: FloatArray) -> FloatArray:
    """Eigenvalues of ``J Jᵀ``, ascending, floored at ``LAMBDA_FLOOR``.

    Parameters
    ----------
    jac : ndarray of shape (n, m, dof)

    Returns
    -------
    ndarray of shape (n, m)
    """
    m = jac.shape[1]
    jjt = np.einsum("nij,nkj->nik", jac, jac)
    if m == 2:
        a, b, c = jjt[:, 0, 0], jjt[:, 0, 1], jjt[:, 1, 1]
        mean = 0.5 * (a + c)
        rad = np.sqrt(np.maximum(0.25 * (a - c) ** 2 + b * b, 0.0))
        lam = np.stack([mean - rad, mean + rad], axis=1)
        # the small root by the product formula avoids cancellation
        big = lam[:, 1]
        det = a * c - b * b
        with np.errstate(divide="ignore", invalid="ignore"):
            small = np.where(big > 0, det / np.where(big > 0, big, 1.0), 0.0)
        lam[:, 0] = small
    else:
        lam = np.linalg.eigvalsh(jjt)
    return np.maximum(lam, LAMBDA_FLOOR)


def riemannian_index(lam: FloatArray, sigma: float) -> FloatArray:
    """ξ = Σ_i ln(λ_i/σ²)², shape ``(n,)`` from eigenvalues of shape ``(n, m)``."""
    return np.sum(np.log(lam / (sigma * sigma)) ** 2, axis=1)


def yoshikawa(lam: FloatArray) -> FloatArray:
    """w = √Π λ_i, shape ``(n,)`` from eigenvalues of shape ``(n, m)``."""
    return np.exp(0.5 * np.sum(np.log(lam), axis=1))


def _uniform(robot: Robot, n: int, seed: int) -> FloatArray:
    rng = np.random.default_rng(seed)
    return rng.uniform(robot.lower, robot.upper, size=(n, robot.dof))


def _eigs_chunked(robot: Robot, q: FloatArray) -> FloatArray:
    out = np.empty((q.shape[0], robot.kinematics.n_task))
    for s in range(0, q.shape[0], CHUNK):
        out[s : s + CHUNK] = manipulability_eigenvalues(robot.jacobian(q[s : s + CHUNK]))
    return out


def auto_sigma(robot: Robot, n_samples: int = AUTO_SAMPLES, seed: int = AUTO_SEED) -> float:
    """Geometric mean of the TCP singular values over uniform joint samples (σ ``"auto"``).

    Parameters
    ----------
    robot : Robot
    n_samples : int
        Uniform samples in the joint box.
    seed : int
        Fixed seed: σ auto is a deterministic property of the robot.

    Returns
    -------
    float
        σ in m.
    """
    lam = _eigs_chunked(robot, _uniform(robot, n_samples, seed))
    return float(np.exp(0.5 * np.mean(np.log(lam))))


def _w_max(robot: Robot, n_samples: int = AUTO_SAMPLES, seed: int = AUTO_SEED) -> float:
    from scipy.optimize import minimize

    q = _uniform(robot, n_samples, seed)
    w = yoshikawa(_eigs_chunked(robot, q))
    best = q[np.argsort(w)[-5:]]

    def neg_log_w(x: FloatArray) -> float:
        return float(-np.log(yoshikawa(manipulability_eigenvalues(robot.jacobian(x[None])))[0]))

    bounds = list(zip(robot.lower, robot.upper, strict=True))
    w_best = float(w.max())
    for x0 in best:
        res = minimize(neg_log_w, x0, method="L-BFGS-B", bounds=bounds)
        w_best = max(w_best, float(np.exp(-res.fun)))
    return w_best


@dataclass(frozen=True)
class DensityValues:
    """Metric values at a batch of configurations (all arrays of shape ``(n,)``).

    Attributes
    ----------
    cost : ndarray
        C(q): ξ (Riemannian) or −ln(w/w_max) (Yoshikawa).
    p : ndarray
        exp(−γ C) ∈ [0, 1].
    xi : ndarray or None
        Riemannian index (Riemannian metric only).
    w : ndarray
        Yoshikawa manipulability √det(J Jᵀ) (always computed; cheap).
    singular_values : ndarray of shape (n, m)
        Singular values of J, ascending.
    """

    cost: FloatArray
    p: FloatArray
    xi: FloatArray | None
    w: FloatArray
    singular_values: FloatArray


@dataclass(frozen=True)
class Density:
    """A resolved density: callable ``p(q)`` on ``(n, dof)`` arrays.

    Build with :func:`make_density`, which resolves σ ``"auto"`` and ``w_max``. The constructor
    validates every parameter (γ, σ and ``w_max`` finite and > 0), so a density read from a map
    file or built by hand cannot hold values for which ``p`` is not a density in [0, 1].

    Raises
    ------
    ConfigError
        (Constructor) unknown metric, γ/σ/``w_max`` not finite numbers > 0, or a Yoshikawa
        density without ``w_max``.

    Attributes
    ----------
    robot : Robot
    metric : {"riemannian", "yoshikawa"}
    gamma : float
    sigma : float
        σ in m (used by the Riemannian metric; recorded for both).
    w_max : float or None
        Maximum Yoshikawa manipulability over the joint box (Yoshikawa metric only, else None).
    sigma_auto : bool
        Whether σ came from ``"auto"``.
    """

    robot: Robot = field(repr=False)
    metric: MetricName
    gamma: float
    sigma: float
    w_max: float | None
    sigma_auto: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.robot, Robot):
            raise ConfigError(f"density: robot must be a Robot, got {type(self.robot).__name__}")
        if self.metric not in ("riemannian", "yoshikawa"):
            raise ConfigError(f"metric must be 'riemannian' or 'yoshikawa', got {self.metric!r}")
        object.__setattr__(self, "gamma", positive_finite("gamma", self.gamma))
        object.__setattr__(self, "sigma", positive_finite("sigma", self.sigma))
        if self.w_max is not None:
            object.__setattr__(self, "w_max", positive_finite("w_max", self.w_max))
        elif self.metric == "yoshikawa":
            raise ConfigError("the Yoshikawa density needs w_max (a finite number > 0)")
        if not isinstance(self.sigma_auto, (bool, np.bool_)):
            raise ConfigError(f"sigma_auto must be a bool, got {self.sigma_auto!r}")
        object.__setattr__(self, "sigma_auto", bool(self.sigma_auto))

    def evaluate(self, q: ArrayLike) -> DensityValues:
        """All metric values at ``q`` of shape ``(dof,)`` or ``(n, dof)`` (no limit check).

        Raises
        ------
        InputError
            ``q`` of the wrong shape, not real numbers (bool, complex, object), or not finite.
        """
        qa = self.robot.check_configs(q, check_limits=False)
        lam = _eigs_chunked(self.robot, qa)
        w = yoshikawa(lam)
        xi: FloatArray | None
        if self.metric == "riemannian":
            xi = riemannian_index(lam, self.sigma)
            cost = xi
        else:
            xi = None
            assert self.w_max is not None  # set by make_density for the Yoshikawa metric
            cost = np.maximum(0.0, -np.log(w / self.w_max))
        return DensityValues(
            cost=cost, p=np.exp(-self.gamma * cost), xi=xi, w=w, singular_values=np.sqrt(lam)
        )

    def cost(self, q: ArrayLike) -> FloatArray:
        """C(q), shape ``(n,)``; raises InputError as :meth:`evaluate`."""
        return self.evaluate(q).cost

    def __call__(self, q: ArrayLike) -> FloatArray:
        """p(q) = exp(−γ C(q)), shape ``(n,)``; raises InputError as :meth:`evaluate`."""
        return self.evaluate(q).p

    def describe(self) -> dict[str, object]:
        """JSON-serialisable parameters."""
        return {
            "metric": self.metric,
            "gamma": self.gamma,
            "sigma": self.sigma,
            "sigma_auto": self.sigma_auto,
            "w_max": self.w_max,
        }


def make_density(robot: Robot, options: DensityOptions | None = None) -> Density:
    """Resolve ``options`` for ``robot`` into a callable :class:`Density`.

    Parameters
    ----------
    robot : Robot
    options : DensityOptions, optional
        Default ``DensityOptions()`` (Riemannian, the robot's γ, σ auto).

    Returns
    -------
    Density

    Raises
    ------
    ConfigError
        ``options.gamma`` is ``None`` and the robot has no default γ (a URDF robot).

    Notes
    -----
    σ ``"auto"`` and ``w_max`` are computed from 10⁵ uniform samples with a fixed seed, so the
    density is a deterministic function of (robot, options).
    """
    options = options or DensityOptions()
    sigma_auto = options.sigma == "auto"
    sigma = auto_sigma(robot) if sigma_auto else float(options.sigma)
    w_max = _w_max(robot) if options.metric == "yoshikawa" else None
    return Density(
        robot=robot,
        metric=options.metric,
        gamma=float(default_gamma(robot, options.metric) if options.gamma is None
                    else options.gamma),
        sigma=sigma,
        w_max=w_max,
        sigma_auto=sigma_auto,
    )
