"""Probabilistic safety certificate of a convex region (IrisZo-style).

For a region ``P`` let ``f = vol(P ∩ unsafe) / vol(P)`` be its *unsafe fraction* under the uniform
distribution on ``P``. We draw ``m`` i.i.d. uniform points in ``P``, classify each with the true
safety oracle (metric + self-collision, e.g. :class:`~tango_planner.metrics.safety.SafeSet`) and
count the unsafe ones, ``k``. The one-sided Clopper–Pearson upper bound ``f_up(k, m, δ)`` satisfies
``Pr[f > f_up] ≤ δ`` over the draw. The region is **certified** when ``f_up ≤ ε``.

With ``k = 0`` the bound is ``1 − δ^{1/m}``, and ``(1 − ε)^m ≤ δ`` gives the sample size
``m = ⌈ln δ / ln(1 − ε)⌉`` (299 for ``ε = 0.01, δ = 0.05``): a region whose unsafe fraction exceeds
ε passes the test with probability at most δ. With the default ``m`` any unsafe sample fails the
region (``f_up(1, 299, 0.05) ≈ 0.016 > 0.01``).

**Refinement and multiple testing.** A seed's region may be tested up to ``R + 1`` times
(``R = max_refinements``; each failed test adds the unsafe samples as obstacles and regrows).
Keeping the *first* region that passes is sequential testing, so each test uses
``δ' = δ / (R + 1)`` (Bonferroni): ``Pr[the kept region of a seed has f > ε]
≤ Σ_k Pr[test k passes | region k has f > ε] ≤ (R + 1) δ' = δ``. With the defaults
(ε = 0.01, δ = 0.05, R = 5) a test draws ``m = ⌈ln(δ/6) / ln(0.99)⌉ = 477`` samples. (Measured
without this correction on panda4: 2 of 21 kept regions had an independently estimated unsafe
fraction of 1.1–1.5 %.) The statement is per seed; for ``N`` kept regions a union bound gives
``Pr[some kept region has f > ε] ≤ N δ``.

Sampling is **exactly uniform**: rejection from the exact axis-aligned bounding box of ``P`` (2n
LPs), so the samples are i.i.d. and the binomial model above holds without mixing assumptions
(hit-and-run would need a mixing argument we cannot state).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.polytope import Polytope, bounding_box

__all__ = [
    "Certificate",
    "CertificateOptions",
    "SafetyOracle",
    "bisect_to_boundary",
    "certify_region",
    "clopper_pearson_upper",
    "required_samples",
    "sample_uniform",
]

FloatArray = NDArray[np.float64]
#: A safety oracle: configurations of shape ``(n, dof)`` → safe flags of shape ``(n,)``.
SafetyOracle = Callable[[FloatArray], NDArray[np.bool_]]


def required_samples(epsilon: float, delta: float) -> int:
    """Smallest ``m`` with ``(1 − ε)^m ≤ δ``: ``⌈ln δ / ln(1 − ε)⌉``.

    Raises
    ------
    ConfigError
        ``ε`` or ``δ`` outside ``(0, 1)``.
    """
    if not (0.0 < epsilon < 1.0 and 0.0 < delta < 1.0):
        raise ConfigError(f"certificate: epsilon and delta must be in (0, 1), got {epsilon}, "
                          f"{delta}")
    return math.ceil(math.log(delta) / math.log1p(-epsilon))


def clopper_pearson_upper(n_unsafe: int, n_samples: int, delta: float) -> float:
    """One-sided ``1 − δ`` Clopper–Pearson upper bound on a binomial proportion.

    Parameters
    ----------
    n_unsafe : int
        Number of unsafe samples ``k`` (0 ≤ k ≤ m).
    n_samples : int
        Number of samples ``m`` (> 0).
    delta : float
        Error probability in (0, 1).

    Returns
    -------
    float
        ``f_up`` with ``Pr[f > f_up] ≤ δ``; 1 when ``k = m``.

    Raises
    ------
    InputError
        Counts out of range.
    """
    if n_samples <= 0 or not 0 <= n_unsafe <= n_samples:
        raise InputError(f"certificate: need 0 <= n_unsafe <= n_samples, n_samples > 0, "
                         f"got {n_unsafe}, {n_samples}")
    if n_unsafe == n_samples:
        return 1.0
    if n_unsafe == 0:
        return float(1.0 - delta ** (1.0 / n_samples))
    # the Beta(k + 1, m − k) quantile; scipy.special, not scipy.stats (which costs ~1 s of
    # import in every worker process)
    from scipy.special import betaincinv

    return float(betaincinv(n_unsafe + 1, n_samples - n_unsafe, 1.0 - delta))


@dataclass(frozen=True)
class CertificateOptions:
    """Options of the region certificate and refinement.

    Attributes
    ----------
    epsilon : float
        Admissible unsafe fraction ε in (0, 1).
    delta : float
        Error probability δ in (0, 1) of the certificate (confidence 1 − δ).
    n_samples : int or None
        Uniform samples per test; None = ``⌈ln δ' / ln(1 − ε)⌉`` with the per-test
        ``δ' = δ / (max_refinements + 1)`` (477 for the defaults).
    max_refinements : int
        Regrowths with the unsafe samples added as point obstacles before a region is dropped (≥ 0).
    bisection_steps : int
        Before a regrowth, move each unsafe sample towards the seed by this many bisection steps
        on the segment seed → sample, keeping the unsafe end (IrisZo-style; 0 = add the samples
        as drawn). Points stay verified-unsafe; they land within ``2^-steps`` of the segment's
        safe/unsafe transition, so the new planes cut closer to the unsafe set's boundary.
    max_draws : int
        Budget of box draws for the rejection sampler per test (bounds the cost of thin regions).
    refine_samples : int
        Extra uniform samples (≥ 0) drawn in a region that failed its test, to find more unsafe
        points for the regrowth (IrisZo-style particles; in 7-D the test's few unsafe samples
        cut too little per refinement). They shape the next region only; every test draws
        fresh samples, so the certificate's meaning is unchanged.
    bisection_points : {"all", "faces"}
        Which unsafe points get every bisection step before a regrowth: ``all``, or
        ``faces``: every point takes the first ``⌈bisection_steps/2⌉`` steps, the region is
        regrown with them, and the points it draws a face at take the rest (regrown again
        until no unrefined point gives a face, at most 8 rounds; the last regrowth is the next
        region tested). The others stay within ``2^-⌈steps/2⌉`` of their segment's
        transition. Both add only verified-unsafe points and shape the next region only: the
        certificate's meaning is the same.
    """

    epsilon: float = field(default=0.01, metadata={
        "help": "certificate: maximum unsafe volume fraction ε, in (0, 1)"})
    delta: float = field(default=0.05, metadata={
        "help": "certificate: confidence 1 − δ, δ in (0, 1)"})
    n_samples: int | None = field(default=None, metadata={
        "help": "uniform samples per test (None: ⌈ln δ' / ln(1 − ε)⌉, δ' = δ / (refinements + 1))"})
    max_refinements: int = field(default=5, metadata={
        "help": "regrow a region at most this many times with found unsafe points (≥ 0)"})
    bisection_steps: int = field(default=8, metadata={
        "help": "bisection steps (≥ 0) moving unsafe samples towards the seed before a regrowth"})
    max_draws: int = field(default=2_000_000, metadata={
        "help": "budget of box draws of the rejection sampler per test (≥ 1)"})
    refine_samples: int = field(default=0, metadata={
        "help": "extra uniform samples drawn in a region that failed its test, to find "
                "unsafe points for the regrowth (≥ 0)"})
    bisection_points: str = field(default="all", metadata={
        "help": "unsafe points given every bisection step before a regrowth: all, or faces "
                "(half the steps for all, the rest for those the regrown region has a face at)"})

    def __post_init__(self) -> None:
        if self.refine_samples < 0:
            raise ConfigError(f"certificate: refine_samples must be >= 0, got "
                              f"{self.refine_samples}")
        required_samples(self.epsilon, self.delta)  # validates epsilon, delta
        if self.n_samples is not None and self.n_samples < 1:
            raise ConfigError(f"certificate: n_samples must be >= 1 or None, got {self.n_samples}")
        if self.max_refinements < 0:
            raise ConfigError(f"certificate: max_refinements must be >= 0, got "
                              f"{self.max_refinements}")
        if self.bisection_steps < 0:
            raise ConfigError(f"certificate: bisection_steps must be >= 0, got "
                              f"{self.bisection_steps}")
        if self.max_draws < 1:
            raise ConfigError(f"certificate: max_draws must be >= 1, got {self.max_draws}")
        if self.bisection_points not in ("all", "faces"):
            raise ConfigError(f"certificate: bisection_points must be 'all' or 'faces', got "
                              f"{self.bisection_points!r}")

    @property
    def test_delta(self) -> float:
        """Error probability of one test, ``δ / (max_refinements + 1)`` (see the module doc)."""
        return self.delta / (self.max_refinements + 1)

    @property
    def samples(self) -> int:
        """The number of samples per test actually used."""
        return self.n_samples if self.n_samples is not None else required_samples(
            self.epsilon, self.test_delta)


@dataclass(frozen=True)
class Certificate:
    """Outcome of the uniform-sampling safety test of one region.

    Attributes
    ----------
    n_samples : int
        Uniform samples drawn in the final region.
    n_unsafe : int
        Of which unsafe.
    unsafe_upper_bound : float
        One-sided ``1 − test_delta`` Clopper–Pearson upper bound on the unsafe fraction.
    epsilon : float
    delta : float
        Overall error probability per seed (over all its refinements).
    certified : bool
        ``unsafe_upper_bound ≤ ε``; with the refinement loop of
        :func:`~tango_planner.regions.iris.grow_regions`, ``Pr[unsafe fraction > ε] ≤ δ``.
    n_refinements : int
        Regrowths that were needed (unsafe samples added as obstacles).
    n_added_obstacles : int
        Unsafe samples added as point obstacles over all refinements.
    """

    n_samples: int
    n_unsafe: int
    unsafe_upper_bound: float
    epsilon: float
    delta: float
    certified: bool
    n_refinements: int = 0
    n_added_obstacles: int = 0
    test_delta: float = float("nan")


def sample_uniform(polytope: Polytope, n_samples: int, rng: RngLike = None, *,
                   box: tuple[ArrayLike, ArrayLike] | None = None,
                   max_draws: int = 2_000_000) -> FloatArray:
    """Exactly uniform i.i.d. samples in a bounded polytope, by rejection from its bounding box.

    Parameters
    ----------
    polytope : Polytope
    n_samples : int
    rng : Generator, int or None
    box : (lower, upper), optional
        A box containing the polytope (computed exactly by 2n LPs when omitted).
    max_draws : int
        Budget of box draws.

    Returns
    -------
    ndarray of shape (n_samples, n)

    Raises
    ------
    InputError
        ``n_samples < 0`` or a malformed box.
    SolverError
        The budget is exhausted (very thin polytope), or the bounding-box LPs failed.
    """
    if n_samples < 0:
        raise InputError(f"sample_uniform: n_samples must be >= 0, got {n_samples}")
    gen = as_generator(rng)
    if box is None:
        lo, hi = bounding_box(polytope.A, polytope.b)
    else:
        lo = np.asarray(box[0], dtype=np.float64)
        hi = np.asarray(box[1], dtype=np.float64)
        if lo.shape != (polytope.n_dim,) or hi.shape != lo.shape or np.any(hi < lo):
            raise InputError(f"sample_uniform: box must be two ({polytope.n_dim},) arrays with "
                             f"lower <= upper")
    out: list[FloatArray] = []
    have = 0
    drawn = 0
    accepted = 0
    A, b = polytope.A, polytope.b
    first, rest = _face_order(A, b, lo, hi)
    while have < n_samples:
        rate = (accepted + 1) / (drawn + 2)
        batch = int(min(max(64, 1.3 * (n_samples - have) / rate), _MAX_BATCH))
        if drawn + batch > max_draws:
            batch = max_draws - drawn
            if batch <= 0:
                raise SolverError(f"sample_uniform: {drawn} box draws gave only {have} of "
                                  f"{n_samples} samples (acceptance {accepted / drawn:.2e}); "
                                  f"hint: the region is very thin, raise max_draws")
        x = gen.uniform(lo, hi, size=(batch, polytope.n_dim))
        ok = _inside(x, A, b, first, rest)
        drawn += batch
        accepted += int(ok.sum())
        good = x[ok]
        out.append(good)
        have += good.shape[0]
    return np.concatenate(out)[:n_samples] if out else np.empty((0, polytope.n_dim))


#: Largest batch of box draws per round of the rejection sampler (bounds its temporaries).
_MAX_BATCH = 200_000
#: Faces tested on every box draw; the other faces only on the draws these accept.
_FIRST_FACES = 16
#: A face whose plane lies beyond the box by more than this fraction of the range of ``a·x``
#: over the box holds for every box draw and is not tested.
_NO_CUT = 1e-9


def _face_order(A: FloatArray, b: FloatArray, lo: FloatArray, hi: FloatArray
                ) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Faces ordered by how much of the box ``[lo, hi]`` they cut off (most first), split into
    the first :data:`_FIRST_FACES` and the rest.

    The cut-off share is estimated by the position of ``b`` in the range ``[min, max]`` of
    ``a·x`` over the box (closed form); faces that cut nothing (``b`` above the maximum by more
    than :data:`_NO_CUT` of the range) are dropped. Only the order of the tests depends on it,
    never which draws are accepted.
    """
    mid = 0.5 * (lo + hi)
    half = 0.5 * np.abs(A) @ (hi - lo)
    centre = A @ mid
    share = (centre + half - b) / np.maximum(2.0 * half, 1e-300)  # > 0: cuts the box
    order = np.argsort(-share, kind="stable")
    # a face counts as cutting nothing only with a margin far above the round-off of a·x
    cuts = share[order] > -_NO_CUT
    order = order[cuts] if np.any(cuts) else order[:1]
    return order[:_FIRST_FACES], order[_FIRST_FACES:]


def _inside(x: FloatArray, A: FloatArray, b: FloatArray, first: NDArray[np.intp],
            rest: NDArray[np.intp]) -> NDArray[np.bool_]:
    """``A x ≤ b`` row-wise for draws ``x`` of the box: the most cutting faces on every draw,
    the remaining cutting faces on the survivors (faces that cut nothing off the box hold for
    every draw). Each face's test is the same comparison as on the full product."""
    ok = np.all(x @ A[first].T <= b[first], axis=1)
    if rest.size:
        live = np.flatnonzero(ok)
        if live.size:
            ok[live] = np.all(x[live] @ A[rest].T <= b[rest], axis=1)
    return ok


def certify_region(polytope: Polytope, safe_set: SafetyOracle,
                   options: CertificateOptions | None = None, rng: RngLike = None, *,
                   box: tuple[ArrayLike, ArrayLike] | None = None
                   ) -> tuple[Certificate, FloatArray]:
    """Test one region: uniform samples inside, classified by ``safe_set``.

    Guarantee: if the region's unsafe fraction exceeds ``ε``, the returned certificate says
    ``certified=True`` with probability at most ``options.test_delta`` (one-sided
    Clopper–Pearson at level ``test_delta``, i.i.d. uniform samples from exact rejection sampling).

    Parameters
    ----------
    polytope : Polytope
    safe_set : callable
        ``(n, dof)`` → safe flags ``(n,)``, e.g. a :class:`~tango_planner.metrics.safety.SafeSet`.
    options : CertificateOptions, optional
    rng : Generator, int or None
    box : (lower, upper), optional
        Bounding box of the polytope (saves 2n LPs).

    Returns
    -------
    certificate : Certificate
        ``n_refinements`` is 0; the caller fills it in.
    unsafe : ndarray of shape (k, n)
        The unsafe samples found.

    Raises
    ------
    InputError
        The oracle returned a wrong shape.
    SolverError
        See :func:`sample_uniform`.
    """
    opts = options or CertificateOptions()
    m = opts.samples
    x = sample_uniform(polytope, m, rng, box=box, max_draws=opts.max_draws)
    flags = np.asarray(safe_set(x), dtype=bool)
    if flags.shape != (m,):
        raise InputError(f"certificate: safety oracle returned shape {flags.shape}, expected "
                         f"({m},)")
    unsafe = x[~flags]
    k = int(unsafe.shape[0])
    up = clopper_pearson_upper(k, m, opts.test_delta)
    cert = Certificate(n_samples=m, n_unsafe=k, unsafe_upper_bound=up, epsilon=opts.epsilon,
                       delta=opts.delta, certified=up <= opts.epsilon,
                       test_delta=opts.test_delta)
    return cert, unsafe


def bisect_to_boundary(safe_set: SafetyOracle, inner: ArrayLike, unsafe: ArrayLike,
                       steps: int) -> FloatArray:
    """Move unsafe points towards a safe point by bisection, keeping them unsafe.

    For each unsafe ``x``, bisect the segment ``[inner, x]`` ``steps`` times (one batched oracle
    call per step): the unsafe end of the final bracket is returned. Each output point was
    classified unsafe by the oracle (or is the input point itself).

    Parameters
    ----------
    safe_set : callable
        ``(n, dof)`` → safe flags ``(n,)``.
    inner : ndarray of shape (dof,)
        A safe point (the seed).
    unsafe : ndarray of shape (k, dof)
        Points classified unsafe.
    steps : int
        Bisection steps (≥ 0).

    Returns
    -------
    ndarray of shape (k, dof)

    Raises
    ------
    InputError
        Shapes that do not match, or a negative ``steps``.
    """
    q0 = np.asarray(inner, dtype=np.float64)
    hi = np.array(unsafe, dtype=np.float64)
    if steps < 0 or hi.ndim != 2 or q0.shape != (hi.shape[1],):
        raise InputError(f"bisect_to_boundary: expected inner (n,), unsafe (k, n), steps >= 0; "
                         f"got {q0.shape}, {hi.shape}, {steps}")
    lo = np.broadcast_to(q0, hi.shape).copy()
    for _ in range(steps if hi.shape[0] else 0):
        mid = 0.5 * (lo + hi)
        ok = np.asarray(safe_set(mid), dtype=bool)
        lo[ok] = mid[ok]
        hi[~ok] = mid[~ok]
    return hi
