"""Robot kinematics: serial chains from DH tables and URDF files (FK, Jacobian, numeric IK
for any number of joints), the Universal Robots arms with analytic IK, drawings of robots,
and joint trajectories that execute Cartesian ones.

>>> from rvc import robot
>>> ur5 = robot.UR5()
>>> ur5.dof, ur5.joint_names[0]
(6, 'shoulder_pan_joint')
"""

from rvc._robot import (
    IkBatch,
    IkNumericBatch,
    IkNumericResult,
    Joint,
    JointAxes,
    SerialRobot,
    UniversalRobot,
    franka_panda,
    ur_models,
)
from rvc.robot.joint_trajectory import JointTrajectoryResult, joint_path, joint_trajectory
from rvc.robot.universal_robot import UR3, UR5, UR10, UR3e, UR5e, UR10e, UR16e, preset

__all__ = [
    "SerialRobot",
    "UniversalRobot",
    "UR3",
    "UR5",
    "UR10",
    "UR3e",
    "UR5e",
    "UR10e",
    "UR16e",
    "preset",
    "franka_panda",
    "ur_models",
    "IkBatch",
    "IkNumericBatch",
    "IkNumericResult",
    "Joint",
    "JointAxes",
    "JointTrajectoryResult",
    "joint_path",
    "joint_trajectory",
]
