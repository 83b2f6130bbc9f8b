"""
rvc C++ core: trajectory planning (traj), robot kinematics (robot) and vision (vision).
"""
from __future__ import annotations
from rvc import Error
from rvc import InfeasibleTrajectoryError
from rvc import InvalidInputError
from rvc import UnreachablePoseError
from . import robot
from . import traj
from . import vision
__all__: list[str] = ['Error', 'InfeasibleTrajectoryError', 'InvalidInputError', 'UnreachablePoseError', 'robot', 'traj', 'vision']
