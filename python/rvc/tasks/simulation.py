"""The simulated cell at run time: MuJoCo's model and data, the arm's joints and actuators,
rendering, execution of joint trajectories with a log, and the arm's contacts (checked before
a move, counted while it runs)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import numpy as np

from rvc import robot as _robot
from rvc import traj
from rvc.robot.export import GripperAction, Wait
from rvc.tasks import cell as _cell
from rvc.tasks import collision as _collision

if TYPE_CHECKING:  # pragma: no cover
    from rvc.tasks.pick_and_place import TaskConfig


class Simulation:
    """MuJoCo model and data of the cell, with the joint indices, the cameras and a log."""

    def __init__(self, layout: _cell.CellLayout, config: TaskConfig, arm=None):
        import mujoco

        self.mj = mujoco
        self.layout = layout
        self.config = config
        self.arm = arm or _robot.UR5()
        self.dof = self.arm.dof
        self.model, self.data = _cell.load(layout, self.arm)
        m = self.model
        jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"j{k}") for k in range(1, self.dof + 1)]
        self.qadr = np.array([m.jnt_qposadr[j] for j in jid])
        self.vadr = np.array([m.jnt_dofadr[j] for j in jid])
        self.act = np.array(
            [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"a{k}") for k in range(1, self.dof + 1)]
        )
        self.fingers = np.array(
            [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in ("finger_left", "finger_right")]
        )
        # MuJoCo's position actuator: force = kp ctrl - kp q - kv qd (gainprm[0] = kp, biasprm = [0, -kp, -kv]).
        self.kv_over_kp = float(-m.actuator_biasprm[self.act[0], 2] / m.actuator_gainprm[self.act[0], 0])
        self.cube_body = {i: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"cube{i}") for i in _cell.CUBE_IDS}
        self.dt = m.opt.timestep
        self.renderers: dict[tuple[int, int], object] = {}
        self.log_t: list[float] = []
        self.log_q: list[np.ndarray] = []
        self.log_cmd: list[np.ndarray] = []
        self.log_grip: list[float] = []
        self.log_qd: list[np.ndarray] = []
        # Every 10th step (50 Hz): the cubes' poses, for the /tf of the MCAP log.
        self.log_cubes_t: list[float] = []
        self.log_cubes: list[np.ndarray] = []  # (4, 7): x, y, z, qw, qx, qy, qz per cube
        # What ran, in order: (start time, Trajectory | GripperAction | Wait), for URScript.
        self.program: list[tuple[float, object]] = []
        self.phase = "start"  # "scan", "pick cube 0", ...; drawn on the animation
        self.phases: list[tuple[float, str]] = []
        self.animation: list[np.ndarray] = []
        self._next_frame = 0.0
        self.gripper = 0.0
        # Contacts of the arm: counted while running; `allowed` is the body of the cube in hand.
        self.is_arm = _collision.arm_geoms(m)
        self.contacts = _collision.ContactLog()
        self.allowed: int | None = None
        self.checker = _collision.MotionChecker(m, self.dof) if config.check_collisions else None

    @property
    def t(self) -> float:
        return float(self.data.time)

    @property
    def q(self) -> np.ndarray:
        return self.data.qpos[self.qadr].copy()

    def set_configuration(self, q) -> None:
        self.data.qpos[self.qadr] = q
        self.data.ctrl[self.act] = q
        self.mj.mj_forward(self.model, self.data)

    def render(self, camera: str, width: int, height: int) -> np.ndarray:
        key = (width, height)
        if key not in self.renderers:
            self.renderers[key] = self.mj.Renderer(self.model, height, width)
        r = self.renderers[key]
        self.mj.mj_forward(self.model, self.data)  # the poses of the state just stepped to
        r.update_scene(self.data, camera=camera)
        return r.render().copy()

    def _step(self, q_cmd: np.ndarray, qd_cmd: np.ndarray) -> None:
        # Position actuators with velocity feed-forward: ctrl = q + (kv / kp) qd makes the
        # actuator force kp (q_cmd - q) + kv (qd_cmd - qd).
        self.data.ctrl[self.act] = q_cmd + self.kv_over_kp * qd_cmd
        self.data.ctrl[self.fingers] = self.gripper
        self.mj.mj_step(self.model, self.data)
        self.log_t.append(self.t)
        self.log_q.append(self.data.qpos[self.qadr].copy())
        self.log_cmd.append(q_cmd.copy())
        self.log_grip.append(self.gripper)
        self.log_qd.append(self.data.qvel[self.vadr].copy())
        if len(self.log_t) % 10 == 1:
            self.log_cubes_t.append(self.t)
            self.log_cubes.append(
                np.array([np.r_[self.data.xpos[b], self.data.xquat[b]] for b in self.cube_body.values()])
            )
        self.contacts.update(self.model, self.data, self.is_arm, self.allowed)
        c = self.config
        if c.animation_period > 0 and self.t >= self._next_frame:
            self.animation.append(self.overview(*c.animation_size, title=True))
            self._next_frame += c.animation_period

    def overview(self, width: int, height: int, *, title: bool = False) -> np.ndarray:
        """The overview camera's image with each cube's id written beside it (and, with
        `title`, the time and the phase in the corner)."""
        img = self.render("overview", width, height)
        cam = self.mj.mj_name2id(self.model, self.mj.mjtObj.mjOBJ_CAMERA, "overview")
        R, c = self.data.cam_xmat[cam].reshape(3, 3), self.data.cam_xpos[cam]
        f = (height / 2) / np.tan(np.radians(self.model.cam_fovy[cam]) / 2)
        labels = []
        for i, b in self.cube_body.items():
            x, y, z = R.T @ (self.data.xpos[b] - c)  # MuJoCo's camera looks along -z, y up
            if z < -1e-3:
                labels.append((f"cube {i}", width / 2 + f * x / -z + 10, height / 2 - f * y / -z - 18))
        return _annotate(img, f"t = {self.t:5.1f} s   {self.phase}" if title else "", labels)

    def set_phase(self, phase: str) -> None:
        """Names what the cell does from now on (the animation and the log show it)."""
        self.phase = phase
        self.phases.append((self.t, phase))

    def run(self, trajectory: traj.Trajectory, on_step: Callable[[float], None] | None = None) -> None:
        """Executes a joint trajectory from the current time."""
        t0 = self.t
        self.program.append((t0, trajectory))
        n = int(np.ceil(trajectory.duration / self.dt))
        times = trajectory.t0 + np.minimum(np.arange(1, n + 1) * self.dt, trajectory.duration)
        q, qd, _ = trajectory.evaluate(times)
        for k in range(n):
            self._step(q[k], qd[k])
            if on_step is not None:
                on_step(self.t - t0)

    def hold(self, duration: float, q: np.ndarray, gripper: float | None = None) -> None:
        """Holds the arm at q for `duration` s, the gripper commanded to `gripper` (m of
        finger travel; 0 is open) from the start."""
        if gripper is not None and gripper != self.gripper:
            self.program.append((self.t, GripperAction(open=gripper == 0.0, duration=duration)))
        else:
            self.program.append((self.t, Wait(duration)))
        if gripper is not None:
            self.gripper = gripper
        zero = np.zeros(self.dof)
        for _ in range(int(np.ceil(duration / self.dt))):
            self._step(q, zero)

    def collision(self, trajectory: traj.Trajectory, allowed: int | None = None):
        """The first contact `trajectory` would make from the present state, or None."""
        if self.checker is None:
            return None
        return self.checker.check(trajectory, self.data.qpos.copy(), allowed)

    def cube_pose(self, i: int) -> tuple[np.ndarray, float]:
        """True position and yaw of cube i (its marker's x axis, projected on the table)."""
        b = self.cube_body[i]
        R = self.data.xmat[b].reshape(3, 3)
        return self.data.xpos[b].copy(), float(np.arctan2(R[1, 0], R[0, 0]))


def _annotate(frame: np.ndarray, title: str, labels: list[tuple[str, float, float]]) -> np.ndarray:
    """The frame with `title` in its top-left corner and each (text, x, y) label drawn on a
    white box."""
    from PIL import Image, ImageDraw, ImageFont

    img = Image.fromarray(frame)
    d = ImageDraw.Draw(img)
    size = max(11, frame.shape[0] // 32)
    try:
        font = ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has one bitmap size
        font = ImageFont.load_default()
    for text, x, y in ([(title, 8.0, 6.0)] if title else []) + labels:
        box = d.textbbox((x, y), text, font=font)
        d.rectangle((box[0] - 3, box[1] - 2, box[2] + 3, box[3] + 2), fill=(255, 255, 255))
        d.text((x, y), text, fill=(20, 20, 20), font=font)
    return np.asarray(img)
