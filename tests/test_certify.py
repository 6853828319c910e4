"""Region certificate: sample size, Clopper–Pearson bound, exact uniform sampling, guarantee."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import binom

from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.certify import (
    CertificateOptions,
    bisect_to_boundary,
    certify_region,
    clopper_pearson_upper,
    required_samples,
    sample_uniform,
)
from tango_planner.regions.polytope import Polytope


def test_required_samples_paper_defaults() -> None:
    assert required_samples(0.01, 0.05) == 299
    assert (1 - 0.01) ** 299 <= 0.05 < (1 - 0.01) ** 298
    assert CertificateOptions(max_refinements=0).samples == 299
    # Bonferroni over the 1 + 5 tests of a seed: δ' = δ/6
    assert CertificateOptions().test_delta == pytest.approx(0.05 / 6)
    assert CertificateOptions().samples == required_samples(0.01, 0.05 / 6) == 477
    assert CertificateOptions(n_samples=50).samples == 50


@pytest.mark.parametrize(("k", "m"), [(0, 299), (1, 299), (5, 100), (40, 50)])
def test_clopper_pearson_matches_binomial_tail(k: int, m: int) -> None:
    up = clopper_pearson_upper(k, m, 0.05)
    # the upper bound p solves Pr[Bin(m, p) ≤ k] = δ
    assert binom.cdf(k, m, up) == pytest.approx(0.05, abs=1e-6)
    if k == 0:
        assert up == pytest.approx(1 - 0.05 ** (1 / m))
    assert clopper_pearson_upper(m, m, 0.05) == 1.0
    assert clopper_pearson_upper(1, 299, 0.05) > 0.01  # one unsafe sample fails the default test


def test_uniform_sampling_is_uniform_on_triangle() -> None:
    # triangle x ≥ 0, y ≥ 0, x + y ≤ 1: mean (1/3, 1/3), Pr[x < 1/2] = 3/4
    P = Polytope(np.array([[-1.0, 0], [0, -1], [1, 1]]), np.array([0.0, 0, 1]))
    x = sample_uniform(P, 40000, 0)
    assert x.shape == (40000, 2)
    assert np.all(P.contains(x, tol=0.0))
    np.testing.assert_allclose(x.mean(0), [1 / 3, 1 / 3], atol=0.006)
    assert np.mean(x[:, 0] < 0.5) == pytest.approx(0.75, abs=0.01)
    # reproducible
    np.testing.assert_array_equal(sample_uniform(P, 10, 3), sample_uniform(P, 10, 3))


def test_staged_face_tests_accept_exactly_the_full_test() -> None:
    # a 7-D polytope with many faces (more than the first stage tests) in a box that some
    # faces do not cut: the sampler must return the draws the one-shot test A x <= b accepts,
    # in the same order, from the same stream
    rng = np.random.default_rng(5)
    n = 7
    normals = rng.normal(size=(60, n))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    offsets = rng.uniform(0.3, 1.5, size=60)
    A = np.vstack([np.eye(n), -np.eye(n), normals])
    b = np.concatenate([np.ones(n), np.ones(n), offsets])
    P = Polytope(A, b)
    lo, hi = -np.ones(n), np.ones(n)
    got = sample_uniform(P, 500, 11, box=(lo, hi))
    gen = np.random.default_rng(11)
    ref: list[np.ndarray] = []
    while sum(r.shape[0] for r in ref) < 500:
        x = gen.uniform(lo, hi, size=(200_000, n))
        ref.append(x[np.all(x @ A.T <= b, axis=1)])
    np.testing.assert_array_equal(got, np.concatenate(ref)[:500])
    assert np.all(P.contains(got, tol=0.0))


def test_certificate_guarantee_by_monte_carlo() -> None:
    # Unit square, unsafe where x > 1 - f: true unsafe fraction f.
    P = Polytope.from_box([0, 0], [1, 1])
    rng = np.random.default_rng(0)
    one = CertificateOptions(max_refinements=0)  # a single test at level δ

    def oracle(f: float):
        return lambda q: q[:, 0] <= 1 - f

    trials = 300
    # f = 2ε: passing is a false certificate; it must happen with probability ≤ δ (here ≈ 0.25 %)
    passes = sum(certify_region(P, oracle(0.02), one, rng, box=([0, 0], [1, 1]))[0].certified
                 for _ in range(trials))
    assert passes / trials <= 0.05
    # f = ε/10: the test should usually pass ((1 − 0.001)^299 ≈ 0.74)
    passes = sum(certify_region(P, oracle(0.001), one, rng, box=([0, 0], [1, 1]))[0].certified
                 for _ in range(trials))
    assert 0.6 <= passes / trials <= 0.88


def test_certify_returns_the_unsafe_samples() -> None:
    P = Polytope.from_box([0, 0], [1, 1])
    cert, unsafe = certify_region(P, lambda q: q[:, 0] < 0.5, rng=1)
    m = CertificateOptions().samples
    assert not cert.certified
    assert cert.n_unsafe == unsafe.shape[0] > 100
    assert np.all(unsafe[:, 0] >= 0.5)
    assert cert.unsafe_upper_bound == pytest.approx(
        clopper_pearson_upper(cert.n_unsafe, m, 0.05 / 6))
    cert, unsafe = certify_region(P, lambda q: np.ones(q.shape[0], bool), rng=1)
    assert cert.certified and unsafe.shape == (0, 2)
    assert cert.unsafe_upper_bound == pytest.approx(1 - (0.05 / 6) ** (1 / m))
    assert cert.test_delta == pytest.approx(0.05 / 6)


def test_bisect_to_boundary_keeps_points_unsafe() -> None:
    def oracle(q: np.ndarray) -> np.ndarray:
        return q[:, 0] < 0.3

    unsafe = np.array([[1.0, 0.0], [0.9, 0.6], [0.35, -0.2]])
    out = bisect_to_boundary(oracle, np.zeros(2), unsafe, 8)
    assert np.all(~oracle(out))
    # on the segment seed → point, within 2^-8 of the transition x = 0.3
    t = out[:, 0] / unsafe[:, 0]
    np.testing.assert_allclose(out, t[:, None] * unsafe, atol=1e-12)
    assert np.all(out[:, 0] - 0.3 <= unsafe[:, 0] / 256 + 1e-12)
    np.testing.assert_array_equal(bisect_to_boundary(oracle, np.zeros(2), unsafe, 0), unsafe)
    assert bisect_to_boundary(oracle, np.zeros(2), np.empty((0, 2)), 5).shape == (0, 2)
    with pytest.raises(InputError):
        bisect_to_boundary(oracle, np.zeros(3), unsafe, 2)


def test_errors() -> None:
    P = Polytope.from_box([0, 0], [1, 1])
    for bad in ({"epsilon": 0.0}, {"delta": 1.0}, {"n_samples": 0}, {"max_refinements": -1},
                {"max_draws": 0}, {"bisection_steps": -1}):
        with pytest.raises(ConfigError):
            CertificateOptions(**bad)  # type: ignore[arg-type]
    with pytest.raises(ConfigError):
        required_samples(1.5, 0.1)
    with pytest.raises(InputError):
        clopper_pearson_upper(3, 2, 0.05)
    with pytest.raises(InputError, match="shape"):
        certify_region(P, lambda q: np.ones(3, bool), rng=0)
    with pytest.raises(InputError):
        sample_uniform(P, -1)
    with pytest.raises(InputError, match="box"):
        sample_uniform(P, 5, box=(np.zeros(3), np.ones(3)))
    thin = Polytope.from_box([0, 0], [1, 1e-7])
    with pytest.raises(SolverError, match="thin"):
        sample_uniform(thin, 10, 0, box=([0, 0], [1, 1]), max_draws=1000)
    assert math.isfinite(clopper_pearson_upper(0, 1, 0.5))
