"""densify (vectorized) against the per-segment loop it replaced: the same samples, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.planning.verify import densify


def _loop(W, max_step, norm):
    D = np.diff(W, axis=0)
    lens = np.max(np.abs(D), axis=1) if norm == "inf" else np.linalg.norm(D, axis=1)
    counts = np.maximum(np.ceil(lens / max_step - 1e-12).astype(np.int64), 1)
    parts = [W[k] + (np.arange(counts[k]) / counts[k])[:, None] * D[k]
             for k in range(D.shape[0])]
    return np.vstack([*parts, W[-1:]])


@pytest.mark.parametrize("norm", ["inf", "2"])
def test_densify_equals_the_segment_loop(norm):
    gen = np.random.default_rng(4)
    for _ in range(60):
        W = gen.normal(size=(int(gen.integers(2, 10)), int(gen.integers(1, 8))))
        W *= gen.uniform(0.01, 3.0)
        if gen.random() < 0.3:
            W[1] = W[0]  # a zero-length segment keeps one sample
        for step in (0.005, 0.05, 0.7):
            np.testing.assert_array_equal(densify(W, step, norm), _loop(W, step, norm))
