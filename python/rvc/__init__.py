"""rvc: Robotics, Vision and Control.

Trajectory planning in joint and operational space, robot kinematics and a robot-cell
vision pipeline on a C++17 core. Submodules: :mod:`rvc.traj`, :mod:`rvc.robot`.
"""

from rvc import robot, traj
from rvc._rvc import (
    Error,
    InfeasibleTrajectoryError,
    InvalidInputError,
    UnreachablePoseError,
)

__version__ = "0.1.0"
__all__ = [
    "Error",
    "InvalidInputError",
    "InfeasibleTrajectoryError",
    "UnreachablePoseError",
    "robot",
    "traj",
]
