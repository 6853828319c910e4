"""Tensor-train engine: the :class:`TensorTrain` value, the :class:`JointGrid`, TT-cross and
exact TT sampling (paper §II-A, §II-B; Dolgov et al. 2020 for sampling)."""

from tango_planner.tt.cross import (
    CrossOptions,
    CrossReport,
    SweepRecord,
    cross_approximate,
    cross_tensor,
)
from tango_planner.tt.grid import RESHAPES, JointGrid, paper_mode_size
from tango_planner.tt.sampling import inverse_density, sample, sample_configs
from tango_planner.tt.tensor_train import TensorTrain, ones, tt_svd

__all__ = [
    "RESHAPES",
    "CrossOptions",
    "CrossReport",
    "JointGrid",
    "SweepRecord",
    "TensorTrain",
    "cross_approximate",
    "cross_tensor",
    "inverse_density",
    "ones",
    "paper_mode_size",
    "sample",
    "sample_configs",
    "tt_svd",
]
