"""
rvc C++ core: robot kinematics (serial chains from DH tables and URDF files, the UR arms).
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['IkBatch', 'IkNumericBatch', 'IkNumericResult', 'Joint', 'JointAxes', 'SerialRobot', 'UniversalRobot', 'franka_panda', 'ur_models']
class IkBatch:
    """
    Analytic IK of N poses: solutions (N, 8, 6) padded with NaN, counts (N,).
    """
    def __repr__(self) -> str:
        ...
    @property
    def counts(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        (N,) number of solutions per pose (0: unreachable).
        """
    @property
    def solutions(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 8, 6): the first counts[i] rows of solutions[i] are valid.
        """
class IkNumericBatch:
    """
    Numeric IK of N poses, one row per pose.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attempts(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        (N,) solver runs made.
        """
    @property
    def position_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N,) distance to the target (m).
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, dof) joint values (the best attempt where success is False).
        """
    @property
    def rotation_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N,) angle to the target (rad).
        """
    @property
    def success(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        (N,) within the limits and within the tolerance.
        """
class IkNumericResult:
    """
    A numeric IK solution and how well it reproduces the pose.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attempts(self) -> int:
        """
        Solver runs made (the seed, then restarts).
        """
    @property
    def position_error(self) -> float:
        """
        Distance to the target (m).
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (dof,) joint values.
        """
    @property
    def rotation_error(self) -> float:
        """
        Angle to the target (rad).
        """
    @property
    def success(self) -> bool:
        """
        q is within the limits and reproduces the pose to the tolerance.
        """
class Joint:
    """
    
    One joint and the link it moves, in the parent link's frame: child = parent M(q) tip, where
    M(q) turns by q about (revolute) or slides by q along (prismatic) the line through `point`
    with direction `axis`.
    """
    def __repr__(self) -> str:
        ...
    @property
    def axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) unit direction.
        """
    @property
    def link(self) -> str:
        """
        The name of the link it moves.
        """
    @property
    def lower(self) -> float:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) a point on the axis.
        """
    @property
    def tip(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4, 4) the child's frame at q = 0.
        """
    @property
    def type(self) -> str:
        """
        R or P.
        """
    @property
    def upper(self) -> float:
        ...
    @property
    def velocity(self) -> float:
        """
        Velocity limit (inf if unknown).
        """
class JointAxes:
    """
    Each joint's axis in the world frame: a point on it and its direction.
    """
    def __repr__(self) -> str:
        ...
    @property
    def directions(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (dof, 3) unit direction of each axis.
        """
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (dof, 3) a point on each axis.
        """
class SerialRobot:
    """
    
    A serial chain of revolute and prismatic joints with limits, a base and a tool.
    
    Build one with SerialRobot.from_dh(table) or SerialRobot.from_urdf(path); the UR presets
    (rvc.robot.UR5 ...) are SerialRobots with analytic IK. Frames: `base` (4x4) places the
    chain's root link in the world; fk, fk_all, the Jacobian and IK targets are all in that
    world frame (the robot's base frame when base is the identity). `tool` (4x4) maps the last
    link (the flange) to the TCP. Angles in rad, lengths in m. An object keeps no mutable state:
    one may be shared between threads.
    """
    @staticmethod
    def from_dh(table: numpy.typing.ArrayLike, convention: typing.Literal['standard', 'modified'] = 'standard', *, joint_types: str | None = None, joint_limits: numpy.typing.ArrayLike | None = None, velocity_limits: numpy.typing.ArrayLike | None = None, joint_names: typing.Any = None, base: numpy.typing.ArrayLike | None = None, tool: numpy.typing.ArrayLike | None = None, name: str = '') -> SerialRobot:
        """
        A robot from a DH table (n, 4), one row [a, alpha, d, theta] per joint.
        
        convention="standard": T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i) (Siciliano et al. 2.8.2; the joint
        moves about z of frame i-1). convention="modified" (Craig): T_i = Rx(alpha_{i-1})
        Tx(a_{i-1}) Rz(theta_i) Tz(d_i) (row i holds a_{i-1}, alpha_{i-1}, d_i, theta_i; the joint
        moves about z of frame i). The joint variable adds to theta (revolute) or d (prismatic), so
        those columns hold offsets. joint_types: a string of R and P (default all R). joint_limits
        (n, 2) default to +-2 pi for revolute joints; prismatic joints need them. velocity_limits:
        a number or (n,), default inf. Link frames are the DH frames: fk_all(q)[i] is frame i.
        """
    @staticmethod
    def from_urdf(path: str | os.PathLike[str], base_link: str | None = None, tip_link: str | None = None, *, base: numpy.typing.ArrayLike | None = None, tool: numpy.typing.ArrayLike | None = None) -> SerialRobot:
        """
        A robot from the chain of a URDF file between base_link (default: the root link) and
        tip_link (default: the only leaf below base_link; if the tree branches, an error names the
        leaves). Parsed with urdfdom. Fixed joints are folded into the next moving joint, and those
        after the last moving joint into the last link, so the last link frame is tip_link's.
        Revolute and prismatic joints keep the file's position and velocity limits; continuous
        joints have infinite position limits. The root link's frame is the robot's base frame.
        Mimic tags are ignored (each joint is independent). Raises rvc.InvalidInputError for a
        missing file, a file that is not a URDF, a link that does not exist, a tip not below the
        base, a branch without a tip, or a floating or planar joint.
        """
    def __repr__(self) -> str:
        ...
    def animate(self, *args, **kwargs) -> typing.Any:
        """
        animate(times, Q, path, *, fps=20, dpi=80, trail=True): writes the robot following the
        joint samples Q (N, dof) at `times` to a GIF (or MP4 where ffmpeg is available) at `path`
        and returns the path (rvc.robot.plot.animate_robot).
        """
    def fk(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        TCP pose(s) in the world frame: (dof,) -> (4, 4), (N, dof) -> (N, 4, 4).
        """
    def fk_all(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Every link frame in the world frame: (dof,) -> (dof + 1, 4, 4), (N, dof) -> (N, dof + 1, 4, 4).
        Frame 0 is the base, frame i the link joint i moves (link_names[i]); the TCP is fk(q).
        """
    def fk_kdl(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        The TCP pose through KDL's ChainFkSolverPos_recursive (a reference).
        """
    def ik_numeric(self, T: numpy.typing.ArrayLike, q_seed: numpy.typing.ArrayLike, *, restarts: int = 50, seed: int = 0, tolerance: float = 1e-09, candidates: int = 1) -> IkNumericResult:
        """
        Numeric IK for any number of joints: KDL's ChainIkSolverPos_LMA from q_seed, then from
        `restarts` seeded random configurations within the joint limits, each polished by Newton
        steps (least norm for redundant arms). A solution is within the limits (revolute joints
        moved by whole turns nearest the seed) and reproduces T to `tolerance` (m and rad); of the
        first `candidates` solutions the one nearest q_seed is returned. The result gives q,
        success, attempts and the remaining errors (the best attempt within the limits when none
        succeeds). T[:3, :3] must be a rotation (rvc.InvalidInputError otherwise).
        """
    def ik_numeric_batch(self, T: numpy.typing.ArrayLike, q_seed: numpy.typing.ArrayLike, *, restarts: int = 50, seed: int = 0, tolerance: float = 1e-09, candidates: int = 1) -> IkNumericBatch:
        """
        ik_numeric of (N, 4, 4) poses from one seed (dof,) or one per pose (N, dof); rows of arrays.
        """
    def jacobian(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        The geometric Jacobian (6, dof), or (N, 6, dof) for (N, dof): rows [v; w], linear rows
        first, with v the velocity of the TCP origin (the reference point) and w the angular
        velocity, both expressed in the world frame of fk (the base frame when base is the
        identity): [v; w] = J(q) qd. A revolute joint's column is [z x (p_tcp - p), z], a prismatic
        one's [z, 0], for its axis z through p.
        """
    def joint_axes(self, q: numpy.typing.ArrayLike) -> JointAxes:
        """
        Each joint's axis in the world frame at q: points (dof, 3) and unit directions (dof, 3).
        """
    def manipulability(self, q: numpy.typing.ArrayLike) -> float | numpy.typing.NDArray[numpy.float64]:
        """
        Yoshikawa's manipulability sqrt(det(J J^T)) (of J^T J below 6 joints); (N,) for (N, dof).
        """
    def plot(self, *args, **kwargs) -> typing.Any:
        """
        plot(q, *, ax=None, color=None, frames=True, axes=True, label=None): draws the robot at q in
        a matplotlib 3-D axes (links as lines between the joint axes' feet and the frame origins,
        each joint axis as a short segment, the base and tool frames as RGB triads) and returns the
        axes (rvc.robot.plot.plot_robot).
        """
    @property
    def base(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4, 4) the root link in the world.
        """
    @property
    def dof(self) -> int:
        """
        Number of joints.
        """
    @property
    def joint_limits(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (dof, 2): [lower, upper] per joint (rad or m; +-inf for continuous joints).
        """
    @property
    def joint_names(self) -> list[str]:
        """
        One name per joint.
        """
    @property
    def joint_types(self) -> str:
        """
        One letter per joint: R (revolute) or P (prismatic).
        """
    @property
    def joints(self) -> list[Joint]:
        """
        The chain: one Joint per joint, base to tip.
        """
    @property
    def link_names(self) -> list[str]:
        """
        The root link, then the link each joint moves (dof + 1 names, the frames of fk_all).
        """
    @property
    def name(self) -> str:
        """
        The model's name (the URDF robot name, UR5, ...).
        """
    @property
    def tool(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4, 4) the TCP in the last link's frame.
        """
    @property
    def velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (dof,) maximum joint speeds (rad/s or m/s; inf where the model gives none).
        """
class UniversalRobot(SerialRobot):
    """
    
    A Universal Robots arm (model "UR3", "UR5", "UR10", "UR3e", "UR5e", "UR10e", "UR16e") with
    the standard DH table UR publishes, the controller's joint speed limits, and analytic IK.
    
    Base: the UR base frame (the URDF models' base_link is this frame turned by pi about z:
    T_base_link = Rz(pi) T_base). Flange: DH frame 6, the URDF's "tool0"; `tool` (4x4) maps
    the flange to the TCP. Joint limits default to +-2 pi; `joint_limits` is (6, 2). `base`
    places the arm in the world.
    """
    def __init__(self, model: str = 'UR5', tool: numpy.typing.ArrayLike | None = None, joint_limits: numpy.typing.ArrayLike | None = None, *, base: numpy.typing.ArrayLike | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def ik(self, T: numpy.typing.ArrayLike, *, q6_free: float = 0.0) -> numpy.typing.NDArray[numpy.float64]:
        """
        All analytic IK solutions (k, 6), k <= 8, within the joint limits, each checked by FK.
        At the wrist singularity (sin q5 = 0) q6 is free and set to q6_free reduced to (-pi, pi]
        by whole turns. T[:3, :3] must be a rotation (rvc.InvalidInputError otherwise). Raises
        rvc.UnreachablePoseError saying how far outside the workspace the pose is.
        """
    def ik_batch(self, T: numpy.typing.ArrayLike) -> IkBatch:
        """
        Analytic IK of (N, 4, 4) poses: solutions (N, 8, 6) padded with NaN and counts (N,); an unreachable pose has count 0, a pose whose rotation block is not a rotation raises rvc.InvalidInputError for the batch.
        """
    def ik_nearest(self, T: numpy.typing.ArrayLike, q_ref: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        The analytic solution nearest q_ref (joints shifted by 2 pi k within limits).
        """
    @property
    def dh(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The standard DH table (6, 4), rows [a, alpha, d, theta] per joint (the from_dh layout).
        """
    @property
    def model(self) -> str:
        """
        UR5, UR10e, ...
        """
def franka_panda(*, tool: numpy.typing.ArrayLike | None = None, base: numpy.typing.ArrayLike | None = None) -> SerialRobot:
    """
    The Franka Emika Panda (7 revolute joints) from the modified DH table, joint limits and
    speeds Franka publishes. Frame 0 is the URDF's panda_link0; the last link frame is the
    flange (panda_link8, 0.107 m beyond DH frame 7); `tool` maps it to the TCP. IK: ik_numeric.
    """
def ur_models() -> list[str]:
    """
    The UR models with DH tables and analytic IK.
    """
