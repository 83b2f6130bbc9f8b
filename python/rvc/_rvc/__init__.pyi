"""
rvc C++ core: trajectory planning (traj).
"""
from __future__ import annotations
from rvc import Error
from rvc import InfeasibleTrajectoryError
from rvc import InvalidInputError
from rvc import UnreachablePoseError
from . import traj
__all__: list[str] = ['Error', 'InfeasibleTrajectoryError', 'InvalidInputError', 'UnreachablePoseError', 'traj']
