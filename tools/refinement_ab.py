"""Paired A/B of certificate-refinement settings: the same seeds, the same obstacles.

Runs a build's stages up to the convex obstacles once (``prepare``, pickled to ``STATE``), then
grows and certifies the same ``K`` seeds (every 7th seedable safe draw, best p first, at least
the coverage seeding's separation apart; one batch, so no seed is skipped and no refinement
point is shared) with the certificate options changed by ``PATH=VALUE`` overrides of
``iris.certificate``. Prints one JSON line: seeds, certified regions, CPU seconds of the growth
(``time.process_time``, one BLAS thread, inline), the seedable draws the regions cover, and the
per-seed ellipsoid volume and refinement count (a paired comparison: seed ``i`` is the same seed
in every run).

Usage (``docs/results.md`` §16)::

    PYTHONPATH=src python tools/refinement_ab.py prepare ur5 STATE.pkl
    PYTHONPATH=src python tools/refinement_ab.py run STATE.pkl 24 [bisection_steps=4 ...]
"""

from __future__ import annotations

import json
import pickle
import sys
import time
from dataclasses import replace
from typing import Any

import numpy as np

from tango_planner.mapping import BuildOptions
from tango_planner.mapping import build as stages
from tango_planner.regions.iris import grow_regions
from tango_planner.robots import get_robot
from tango_planner.tt._blas import one_blas_thread


def prepare(robot_name: str, state: str) -> None:
    """The stages up to the obstacles of ``tango build ROBOT --tau-quantile 0.05`` (seed 0)."""
    robot = get_robot(robot_name)
    opts = BuildOptions(tau_quantile=0.05, workers=1).resolved(robot)
    root, streams = stages._streams(0)
    run = stages._Run(robot=robot, opts=opts, root=root, streams=streams,
                      prog=stages._Progress(False, len(stages.STAGES)), pool=None)
    stages._threshold_stage(run)
    stages._tt_stage(run, None)
    stages._draw_stage(run)
    stages._obstacle_stage(run)
    run.prog = None  # type: ignore[assignment]
    with open(state, "wb") as f:
        pickle.dump(run, f)


def _value(text: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def run(state: str, k: int, overrides: list[str]) -> dict[str, Any]:
    """Grow and certify ``k`` seeds with the certificate ``overrides`` (``NAME=VALUE``)."""
    with open(state, "rb") as f:
        built = pickle.load(f)
    robot, obstacles = built.robot, built.obstacles
    cert = built.opts.iris.certificate
    for item in overrides:
        name, _, text = item.partition("=")
        cert = replace(cert, **{name: _value(text)})
    iris = replace(built.opts.iris, certificate=cert, batch_size=100_000, n_workers=1)
    inside_hull = (obstacles.safe_inside if obstacles.safe_inside is not None
                   else obstacles.contains(built.safe_pts))
    cand = built.safe_pts[~inside_hull]
    pool = cand[::7]
    sep = built.opts.growth.separation * float(np.linalg.norm(robot.extent))
    chunk, _ = stages._next_chunk(pool, np.zeros(pool.shape[0], dtype=bool), 0, k, sep)
    seeds = pool[chunk]
    c0 = time.process_time()
    rs = grow_regions(seeds, obstacles.points, [h.vertices for h in obstacles.hulls],
                      robot.lower, robot.upper, iris, safe_set=built.build_set,
                      rng=np.random.default_rng(5))
    cpu = time.process_time() - c0
    covered = np.zeros(cand.shape[0], dtype=bool)
    for r in rs.regions:
        covered |= r.polytope.contains(cand)
    return {"overrides": overrides, "seeds": len(seeds), "certified": len(rs.regions),
            "cpu_s": round(cpu, 1), "covered_seedable_draws": int(covered.sum()),
            "n_seedable_draws": int(cand.shape[0]),
            "volume": {r.seed_index: r.volume_proxy for r in rs.regions},
            "refinements": {r.seed_index: r.certificate.n_refinements for r in rs.regions
                            if r.certificate is not None}}


def main() -> int:
    with one_blas_thread():
        if sys.argv[1] == "prepare":
            prepare(sys.argv[2], sys.argv[3])
        else:
            print(json.dumps(run(sys.argv[2], int(sys.argv[3]), sys.argv[4:])))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
