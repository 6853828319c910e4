"""Studies: the experiments behind ``tango demo`` and the benchmarks, as library code.

``planar3`` is the paper's planar 3-DoF study (densities vs tensor trains, draws near
singularities, map, one query, figures and an HTML report); ``pairs`` draws the random start/goal
pairs of the paper's query protocol, ``evaluation`` scores every planner's answer to a pair alike
(per-query seeds, one time parameterization, PDF score) and ``planners`` adapts TANGO and the OMPL
baselines to one query interface; ``machine`` describes the machine a measurement ran on.
These sit above every pipeline stage and ``viz``; ``bench`` and ``cli`` build on them.
"""

from tango_planner.studies.evaluation import (
    PathEvaluation,
    ScoredQuery,
    evaluate_path,
    pair_seed,
    score_query,
)
from tango_planner.studies.machine import machine_info, machine_line, time_runs
from tango_planner.studies.pairs import MIN_DISTANCE_FRACTION, random_pairs

__all__ = ["MIN_DISTANCE_FRACTION", "PathEvaluation", "ScoredQuery", "evaluate_path",
           "machine_info", "machine_line", "pair_seed", "random_pairs", "score_query",
           "time_runs"]
