"""Robot kinematics: the UR5 model (FK, Jacobian, analytic and numeric IK) and joint
trajectories that execute Cartesian ones."""

from rvc._rvc.robot import UR5
from rvc.robot.joint_trajectory import JointTrajectoryResult, joint_trajectory

__all__ = ["UR5", "JointTrajectoryResult", "joint_trajectory"]
