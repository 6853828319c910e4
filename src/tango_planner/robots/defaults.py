"""The paper's per-robot parameters: density scale γ per metric and the draw/seed counts.

The paper (Reinerth et al., TANGO, §VII) fixes these per experiment, and this module is the one
place that says so:

=================  ===============  ===============  =====================  ===========
robot               γ (Riemannian)   γ (Yoshikawa)    k_c / n_o (draws)       k'_c / n'_o
=================  ===============  ===============  =====================  ===========
planar arms          1.0              0.1              15 000 / 15 000         500 / 10 000
Franka Panda         0.1              0.1              50 000 / 50 000         1000 / 10 000
=================  ===============  ===============  =====================  ===========

``max_regions`` (our coverage seeding, not in the paper) is 500 for planar arms, 180 for panda4
and 200 for panda7 (57 % coverage at seed 0; 300 would add about 2 points for half as much
again of the region stage), with the certificate's refinement budget and the TT settings per robot:
panda4 reaches the same coverage with 180 regions and one refinement as with 300 and three;
the 7-D cross needs rank 128 and converges over the five joints the density depends on; 7-D
regions need more refinements to certify. panda7 builds its regions at ``p ≥ 1.2 τ`` instead
of ``1.5 τ``: its density is more concentrated, and at 1.5 only 69 % of the configurations
safe at τ are safe at the build threshold (an upper bound on coverage), against 89 % at 1.2;
and its regions share the unsafe points their refinements found with later rounds (the
measurements are in docs/results.md §11).

Any other robot (the built-in ``ur5``, a robot from a URDF or a robot file) gets its defaults
from **one rule** (:func:`derive_defaults`), which reproduces the Panda rows above but for
panda7's bisection:

* **γ** (Riemannian): the power of ten nearest (in log scale) to ``ln 2 / median ξ``, the median
  over :data:`RULE_SAMPLES` uniform joint samples (seed :data:`RULE_SEED`): the decade of γ at
  which the median configuration of the joint box has p = 1/2. Panda: ln 2 / 7.7 (panda4) and
  ln 2 / 4.9 (panda7) both round to 0.1. **γ** (Yoshikawa): 0.1 for every robot, the paper's
  value in all its Yoshikawa experiments (the same p = 1/2 rule would give 1.0 on every
  built-in: the paper's Yoshikawa density is deliberately flat, so it is not derived).
* **σ** stays ``auto`` (the geometric mean of the TCP singular values over uniform samples of
  the joint ranges) and **τ** the 0.2 quantile of p over uniform samples: both are already
  properties of the robot's joint box, computed at build time.
* **draw counts, region budget, certificate and TT settings** by dimension: a planar arm (two
  task rows) takes the planar study's counts (§VII-A), a spatial arm of ≤ 4 joints panda4's,
  one of ≥ 5 joints panda7's (rank-128 TT over the joints the density depends on, found by
  probing; 8 certificate refinements; build threshold 1.2 τ; shared refinement points) with
  the certificate's ``faces`` bisection (half the steps for every unsafe point, the rest for
  the points the regrown region has a face at: on the UR5 16 % less build CPU at the same
  coverage, docs/results.md §16).

What the rule gives for each built-in (docs/robots.md has the table): panda4 exactly its row;
panda7 its row but the ``faces`` bisection, where its table keeps ``all`` (what its
measurements were made with); planar3 its row but γ = 0.1 with the Riemannian metric, where
the paper's planar study used 1.0 (kept: the table wins for a built-in); ur5 panda7's row
with the ``faces`` bisection (γ 0.1, 6 joints).
:data:`GENERIC_DEFAULTS` (the Panda's values) stays as a documented starting point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from tango_planner.errors import ConfigError

if TYPE_CHECKING:
    from tango_planner.robots.robot import Robot

__all__ = [
    "GENERIC_DEFAULTS", "METRICS", "PANDA7_DEFAULTS", "PANDA_DEFAULTS", "PLANAR_DEFAULTS",
    "RULE_SAMPLES", "RULE_SEED", "RobotDefaults", "decade_gamma", "derive_defaults",
    "median_costs", "per_robot_text",
]

#: Density metrics the defaults are given for.
METRICS = ("riemannian", "yoshikawa")


@dataclass(frozen=True)
class RobotDefaults:
    """Per-robot defaults of the density and the map build.

    Attributes
    ----------
    gamma_riemannian : float
        γ of ``p = exp(−γ ξ)`` with the Riemannian index (> 0).
    gamma_yoshikawa : float
        γ of ``p = (w / w_max)^γ`` with Yoshikawa's manipulability (> 0).
    n_good : int
        k_c: draws from p_TT (≥ 1).
    n_bad : int
        n_o: draws from 1 ⊖ p_TT (≥ 1).
    n_seeds : int
        k'_c: best safe draws used as IRIS seeds (≥ 1).
    n_obstacles : int
        n'_o: unsafe draws kept as obstacles (≥ 1).
    max_regions : int
        Coverage seeding: regions grown at most (≥ 1).
    source : str
        Where the values come from (shown in messages and ``tango robots --json``).
    max_refinements : int
        Certificate refinements per region (≥ 0).
    refine_samples : int
        Extra samples drawn after a failed certificate test to find unsafe points (≥ 0).
    reshape : str
        TT reshape of the grid (``paper``, ``none``, ``binary``, ``interleaved``).
    tt_max_rank : int
        TT-cross maximum rank (≥ 1).
    tt_drop_joints : str
        ``none``, ``auto`` (joints the density does not depend on, found by probing) or a
        comma-separated list of 1-based joints.
    tau_margin : float
        Regions are built and certified at ``p ≥ tau_margin·τ`` (≥ 1).
    refinement_points : str
        ``own`` or ``shared``: whether the unsafe points a region's certificate refinements
        found also become obstacles of the regions grown in later rounds.
    bisection_points : str
        ``all`` or ``faces``: which unsafe points a refinement bisects towards the seed
        (:class:`~tango_planner.regions.certify.CertificateOptions`).
    """

    gamma_riemannian: float
    gamma_yoshikawa: float
    n_good: int
    n_bad: int
    n_seeds: int
    n_obstacles: int
    max_regions: int
    source: str
    max_refinements: int = 3
    refine_samples: int = 0
    reshape: str = "paper"
    tt_max_rank: int = 64
    tt_drop_joints: str = "none"
    tau_margin: float = 1.5
    refinement_points: str = "own"
    bisection_points: str = "all"

    def __post_init__(self) -> None:
        if not (self.gamma_riemannian > 0 and self.gamma_yoshikawa > 0):
            raise ConfigError(f"γ must be > 0, got {self.gamma_riemannian}, "
                              f"{self.gamma_yoshikawa}")
        counts = (self.n_good, self.n_bad, self.n_seeds, self.n_obstacles, self.max_regions,
                  self.tt_max_rank)
        if min(counts) < 1:
            raise ConfigError(f"counts must be >= 1 (draws, seeds, obstacles, regions, TT "
                              f"rank), got {counts}")
        if not self.tau_margin >= 1.0 or self.refinement_points not in ("own", "shared"):
            raise ConfigError(f"tau_margin must be >= 1 and refinement_points 'own' or "
                              f"'shared', got {self.tau_margin}, {self.refinement_points!r}")
        if self.bisection_points not in ("all", "faces"):
            raise ConfigError(f"bisection_points must be 'all' or 'faces', got "
                              f"{self.bisection_points!r}")
        if min(self.max_refinements, self.refine_samples) < 0:
            raise ConfigError(f"max_refinements and refine_samples must be >= 0, got "
                              f"{self.max_refinements}, {self.refine_samples}")

    def gamma(self, metric: str) -> float:
        """γ for ``metric`` (``"riemannian"`` or ``"yoshikawa"``).

        Raises
        ------
        ConfigError
            Unknown metric.
        """
        if metric == "riemannian":
            return self.gamma_riemannian
        if metric == "yoshikawa":
            return self.gamma_yoshikawa
        raise ConfigError(f"unknown metric {metric!r}; expected one of {', '.join(METRICS)}")

    def build_fields(self, metric: str) -> dict[str, Any]:
        """The map-build fields these defaults fill for ``metric``: γ, the counts, the
        certificate budget and the TT settings.

        Raises
        ------
        ConfigError
            Unknown metric.
        """
        return {"gamma": self.gamma(metric), "n_good": self.n_good, "n_bad": self.n_bad,
                "n_seeds": self.n_seeds, "n_obstacles": self.n_obstacles,
                "max_regions": self.max_regions, "max_refinements": self.max_refinements,
                "refine_samples": self.refine_samples, "reshape": self.reshape,
                "tt_max_rank": self.tt_max_rank, "tt_drop_joints": self.tt_drop_joints,
                "tau_margin": self.tau_margin, "refinement_points": self.refinement_points,
                "bisection_points": self.bisection_points}


#: Planar arms: the paper's planar 3R study (§VII-A).
PLANAR_DEFAULTS = RobotDefaults(
    gamma_riemannian=1.0, gamma_yoshikawa=0.1, n_good=15_000, n_bad=15_000, n_seeds=500,
    n_obstacles=10_000, max_regions=500, source="paper §VII-A (planar 3R arm)")

#: The Franka Panda with the wrist locked (panda4): the paper's §VII-B; 180 regions with one
#: refinement give the coverage of 300 with three (docs/results.md).
PANDA_DEFAULTS = RobotDefaults(
    gamma_riemannian=0.1, gamma_yoshikawa=0.1, n_good=50_000, n_bad=50_000, n_seeds=1000,
    n_obstacles=10_000, max_regions=180, max_refinements=1,
    source="paper §VII-B (Franka Panda)")

#: All seven Panda joints (panda7): the paper's draw counts; TT over the five joints the density
#: depends on at rank 128 (the 7-D cross stagnates at rank 64); more certificate refinements,
#: since 7-D regions grown from 10⁴ obstacle points rarely certify at the first test.
PANDA7_DEFAULTS = RobotDefaults(
    gamma_riemannian=0.1, gamma_yoshikawa=0.1, n_good=50_000, n_bad=50_000, n_seeds=1000,
    n_obstacles=10_000, max_regions=200, max_refinements=8, refine_samples=3000,
    reshape="none", tt_max_rank=128, tt_drop_joints="auto", tau_margin=1.2,
    refinement_points="shared",
    source="paper §VII-B (Franka Panda), 7-D TT, margin and certificate settings measured here")

#: A documented starting point for a URDF arm without paper parameters: the Panda's values.
#: Never applied silently; pass it explicitly (see :func:`tango_planner.robots.robot_defaults`).
GENERIC_DEFAULTS = RobotDefaults(
    gamma_riemannian=0.1, gamma_yoshikawa=0.1, n_good=50_000, n_bad=50_000, n_seeds=1000,
    n_obstacles=10_000, max_regions=180, max_refinements=1,
    source="generic (the Panda's values as a starting point for a spatial arm)")


#: Uniform joint samples and seed of the γ rule (fixed: part of the rule's definition).
RULE_SAMPLES = 20_000
RULE_SEED = 20260313
#: γ of the Yoshikawa density for every robot of the rule (the paper's value, not derived).
YOSHIKAWA_GAMMA = 0.1
#: Eigenvalues of J Jᵀ are floored here (as the density does) so that ln is finite.
_LAMBDA_FLOOR = 1e-12


def median_costs(robot: Robot, n_samples: int = RULE_SAMPLES,
                 seed: int = RULE_SEED) -> tuple[float, float]:
    """Median Riemannian index ξ and median Yoshikawa cost −ln(w/w_max) over uniform samples.

    σ is the geometric mean of the TCP singular values over the same samples (what σ ``auto``
    computes over more) and ``w_max`` their largest w; the definitions are those of
    :mod:`tango_planner.metrics.density` (a test checks that the two agree).

    Parameters
    ----------
    robot : Robot
    n_samples : int
        Uniform samples in the joint box (≥ 1).
    seed : int

    Returns
    -------
    (float, float)
        ``(median ξ, median C_Y)``.
    """
    q = np.random.default_rng(seed).uniform(robot.lower, robot.upper,
                                            size=(n_samples, robot.dof))
    lam = np.empty((n_samples, robot.kinematics.n_task))
    for s in range(0, n_samples, 4096):
        jac = robot.jacobian(q[s:s + 4096])
        lam[s:s + 4096] = np.linalg.eigvalsh(np.einsum("nij,nkj->nik", jac, jac))
    log_lam = np.log(np.maximum(lam, _LAMBDA_FLOOR))
    log_sigma2 = float(np.mean(log_lam))  # ln σ² with σ the geometric mean of the √λ
    xi = np.sum((log_lam - log_sigma2) ** 2, axis=1)
    log_w = 0.5 * np.sum(log_lam, axis=1)
    return float(np.median(xi)), float(np.median(log_w.max() - log_w))


def decade_gamma(median_cost: float) -> float:
    """γ of the rule: the power of ten nearest (in log scale) to ``ln 2 / median_cost``.

    Raises
    ------
    ConfigError
        ``median_cost`` not finite and > 0.
    """
    if not (math.isfinite(median_cost) and median_cost > 0):
        raise ConfigError(f"the γ rule needs a finite median cost > 0, got {median_cost}")
    return float(10.0 ** round(math.log10(math.log(2.0) / median_cost)))


def derive_defaults(robot: Robot) -> RobotDefaults:
    """The defaults the rule of this module gives for ``robot`` (see the module notes).

    Parameters
    ----------
    robot : Robot

    Returns
    -------
    RobotDefaults
        γ per metric from the density's quantiles, the rest by dimension; ``source`` says so.

    Raises
    ------
    ConfigError
        A robot whose costs are degenerate (e.g. a Jacobian that is zero everywhere).
    """
    xi, _ = median_costs(robot)
    if robot.kinematics.n_task == 2:
        base, family = PLANAR_DEFAULTS, "planar arm: the planar study's counts"
    elif robot.dof <= 4:
        base, family = PANDA_DEFAULTS, "spatial arm of <= 4 joints: panda4's settings"
    else:
        # the certificate's faces bisection: on the UR5 16 % less build CPU at the same
        # coverage (docs/results.md §16); panda7's table keeps what was measured there
        base = replace(PANDA7_DEFAULTS, bisection_points="faces")
        family = "spatial arm of >= 5 joints: panda7's settings, faces bisection"
    g_r = decade_gamma(xi)
    return replace(base, gamma_riemannian=g_r, gamma_yoshikawa=YOSHIKAWA_GAMMA,
                   source=f"rule (docs/robots.md): γ = decade of ln 2 / median ξ (median ξ "
                          f"{xi:.3g} → {g_r:g}; Yoshikawa {YOSHIKAWA_GAMMA:g}); {family}")


def per_robot_text(name: str) -> str:
    """The built-in robots' defaults of one map-build field, for help texts.

    Parameters
    ----------
    name : str
        A key of :meth:`RobotDefaults.build_fields` (``n_good``, ``tt_max_rank``, ...).

    Returns
    -------
    str
        ``"per robot: planar 15000, panda4 50000, panda7 50000"`` (γ with the Riemannian
        metric, and its Yoshikawa value when it differs).

    Raises
    ------
    ConfigError
        Not a per-robot field.
    """
    rows = (("planar", PLANAR_DEFAULTS), ("panda4", PANDA_DEFAULTS), ("panda7", PANDA7_DEFAULTS))
    if name not in PLANAR_DEFAULTS.build_fields("riemannian"):
        raise ConfigError(f"{name!r} has no per-robot default")
    text = ", ".join(f"{robot} {d.build_fields('riemannian')[name]:g}"
                     if isinstance(d.build_fields("riemannian")[name], float)
                     else f"{robot} {d.build_fields('riemannian')[name]}" for robot, d in rows)
    if name == "gamma":
        text += "; with --metric yoshikawa 0.1"
    return f"per robot: {text}"
