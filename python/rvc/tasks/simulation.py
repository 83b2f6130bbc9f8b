"""The simulated cell at run time: MuJoCo's model and data, the arm's joints and actuators,
rendering, execution of joint trajectories with a log, and the arm's contacts (checked before
a move, counted while it runs)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import numpy as np

from rvc import robot as _robot
from rvc import traj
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
        self.contacts.update(self.model, self.data, self.is_arm, self.allowed)
        c = self.config
        if c.animation_period > 0 and self.t >= self._next_frame:
            self.animation.append(self.render("overview", *c.animation_size))
            self._next_frame += c.animation_period

    def run(self, trajectory: traj.Trajectory, on_step: Callable[[float], None] | None = None) -> None:
        """Executes a joint trajectory from the current time."""
        t0 = self.t
        n = int(np.ceil(trajectory.duration / self.dt))
        times = trajectory.t0 + np.minimum(np.arange(1, n + 1) * self.dt, trajectory.duration)
        q, qd, _ = trajectory.evaluate(times)
        for k in range(n):
            self._step(q[k], qd[k])
            if on_step is not None:
                on_step(self.t - t0)

    def hold(self, duration: float, q: np.ndarray, gripper: float | None = None) -> None:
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
