"""Robot kinematics: the UR5 model (FK, Jacobian, analytic and numeric IK) and joint
trajectories that execute Cartesian ones."""

from rvc._robot import UR5, IkBatch, IkNumericResult
from rvc.robot.joint_trajectory import JointTrajectoryResult, joint_trajectory

__all__ = ["UR5", "IkBatch", "IkNumericResult", "JointTrajectoryResult", "joint_trajectory"]
