"""OMPL's space information on a safe set: the joint box, the safe set as state validity, and
motions checked densely (shared by :mod:`tango_planner.baselines` and the planning fallback,
:mod:`tango_planner.planning.fallback`)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import DependencyMissingError
from tango_planner.metrics.safety import SafeSet

__all__ = ["OmplSafeSpace", "densify_segment_points"]

FloatArray = NDArray[np.float64]


def densify_segment_points(a: FloatArray, b: FloatArray, resolution: float) -> FloatArray:
    """Points on segment ``a → b`` spaced ≤ ``resolution`` in the ∞-norm, both ends included.

    Returns
    -------
    ndarray of shape (k, dof), k ≥ 2
    """
    n = max(1, int(np.ceil(np.max(np.abs(b - a)) / resolution)))
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    return a + t * (b - a)


class OmplSafeSpace:
    """OMPL space information on a safe set, shared by the baselines and the planning fallback.

    The state space is the robot's joint box; a state is valid when ``safe_set`` says so (joint
    limits, self- and scene collision, ``p ≥ τ``); a motion is valid when every point of
    :func:`densify_segment_points` at ``resolution`` after its start is (one batched call).

    Parameters
    ----------
    safe_set : SafeSet
    resolution : float
        Motion-checking spacing in rad (∞-norm), > 0.

    Attributes
    ----------
    ob, og, ou : module
        OMPL's ``base``, ``geometric`` and ``util``.
    space : ompl.base.RealVectorStateSpace
    si : ompl.base.SpaceInformation
        Set up, with the validity checker and the motion validator.
    dof : int
    n_state_checks, n_motion_checks : int
        Calls of the validity checker and of the motion validator so far.

    Raises
    ------
    DependencyMissingError
        OMPL is not importable.
    """

    def __init__(self, safe_set: SafeSet, resolution: float) -> None:
        try:
            from ompl import base as ob
            from ompl import geometric as og
            from ompl import util as ou
        except ImportError as exc:  # pragma: no cover - ompl is a pinned dependency
            raise DependencyMissingError(f"OMPL is required for the baselines and the planning "
                                         f"fallback: {exc}") from None
        self.ob, self.og, self.ou = ob, og, ou
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)
        self.safe_set = safe_set
        robot = safe_set.density.robot
        self.dof = dof = int(robot.dof)
        space = ob.RealVectorStateSpace(dof)
        bounds = ob.RealVectorBounds(dof)
        for i in range(dof):
            bounds.setLow(i, float(robot.lower[i]))
            bounds.setHigh(i, float(robot.upper[i]))
        space.setBounds(bounds)
        self.space = space
        self.si = ob.SpaceInformation(space)
        self.n_state_checks = 0
        self.n_motion_checks = 0
        owner = self

        class _Validity(ob.StateValidityChecker):
            def __init__(self, si: Any) -> None:
                super().__init__(si)

            def isValid(self, s: Any) -> bool:
                owner.n_state_checks += 1
                return bool(safe_set(owner.vec(s)[None])[0])

        class _Motion(ob.MotionValidator):
            def __init__(self, si: Any) -> None:
                super().__init__(si)

            def checkMotion(self, s1: Any, s2: Any) -> bool:
                owner.n_motion_checks += 1
                pts = densify_segment_points(owner.vec(s1), owner.vec(s2), resolution)[1:]
                return safe_set.all_safe(pts)

        # kept referenced: OMPL holds them through the space information only
        self._validity = _Validity(self.si)
        self._motion = _Motion(self.si)
        self.si.setStateValidityChecker(self._validity)
        self.si.setMotionValidator(self._motion)
        self.si.setup()

    def vec(self, s: Any) -> FloatArray:
        """The configuration of an OMPL state, shape ``(dof,)``."""
        return np.array(s[0 : self.dof], dtype=np.float64)

    def state(self, q: FloatArray) -> Any:
        """A new OMPL state holding ``q`` (shape ``(dof,)``)."""
        s = self.si.allocState()
        s[0 : self.dof] = [float(v) for v in q]
        return s
