"""Scan the table with the wrist camera, locate four cubes and their destinations by their
ArUco markers, and move each cube onto its destination, in a headless MuJoCo simulation.

Planning uses rvc only: Cartesian paths and timing laws from rvc.traj, joint trajectories
from rvc.robot.joint_trajectory (one IK branch along each move), marker poses from
rvc.vision (Fiore's method on the corners, refined). MuJoCo executes the joint
trajectories with PD position actuators and simulates the contacts: the cubes move only
because the fingers squeeze them.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Callable

import numpy as np

import rvc
from rvc import robot as _robot
from rvc import traj, vision
from rvc._repr import short_repr
from rvc.geometry import rot_y, rot_z, transform
from rvc.progress import ProgressLike, track
from rvc.tasks import cell as _cell

R_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP z down, x along the world's x
ORIENTATIONS = ("top", "yaw", "tilted", "top")  # end-effector orientation per cube, in order
# Heights of the marker planes: cube tops (cubes resting on the table) and the table.
MARKER_PLANES = {"cube": _cell.CUBE_SIZE + 4e-4, "destination": 4e-4}


@dataclass
class TaskConfig:
    seed: int = 0
    home: tuple[float, float, float] = (0.42, 0.0, 0.30)  # TCP position at home (m)
    scan_height: float = 0.30  # TCP height while scanning (m)
    scan_lines_x: tuple[float, float] = (0.36, 0.56)  # the camera's view centre passes over these x (m)
    scan_y: tuple[float, float] = (-0.36, 0.36)
    scan_speed: float = 0.25  # m/s along the scan path
    speed: float = 0.4  # m/s cruise of the other moves
    acceleration: float = 0.8  # m/s^2
    approach_height: float = 0.15  # TCP above a cube or destination (m)
    grasp_height: float = 0.030  # TCP height when grasping (m)
    release_clearance: float = 0.003  # cube bottom above the table at release (m)
    tilt_deg: float = 20.0  # tilt of the "tilted" approach
    frame_period: float = 0.2  # s between wrist-camera frames while scanning
    animation_period: float = 0.2  # s between animation frames (0: none)
    animation_size: tuple[int, int] = (320, 240)
    sample_period: float = 0.02  # s between IK samples of a move
    orientations: tuple[str, ...] = ORIENTATIONS


@short_repr
@dataclass
class Detection:
    """One marker seen in one wrist frame, in the world: position of its centre, its normal
    and yaw (of the marker's x axis), and its size in the image."""

    marker_id: int
    time: float
    position: np.ndarray
    normal: np.ndarray
    yaw: float
    pixels: float
    pnp_position: np.ndarray  # the centre as Fiore + refinement gave it, before the plane prior
    corners: np.ndarray = field(default_factory=lambda: np.zeros((4, 2)))  # in the image (px)


@short_repr
@dataclass
class CubeResult:
    id: int
    placed: bool
    reason: str
    orientation: str
    estimated_pose: dict[str, float] | None
    true_initial_pose: dict[str, float]
    destination: dict[str, float] | None
    destination_id: int
    final_pose: dict[str, float]
    position_error_m: float | None
    yaw_error_deg: float | None


def wrap(angle: float) -> float:
    """Angle in (-pi, pi]."""
    return float(-(np.remainder(-angle + np.pi, 2 * np.pi) - np.pi))


def _pose_dict(x, y, z, yaw) -> dict[str, float]:
    return {"x": float(x), "y": float(y), "z": float(z), "yaw_deg": float(np.degrees(yaw))}


class Simulation:
    """MuJoCo model and data of the cell, with the joint indices, the cameras and a log."""

    def __init__(self, layout: _cell.CellLayout, config: TaskConfig):
        import mujoco

        self.mj = mujoco
        self.layout = layout
        self.config = config
        self.model, self.data = _cell.load(layout)
        m = self.model
        jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"j{k}") for k in range(1, 7)]
        self.qadr = np.array([m.jnt_qposadr[j] for j in jid])
        self.vadr = np.array([m.jnt_dofadr[j] for j in jid])
        self.act = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"a{k}") for k in range(1, 7)])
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
        zero = np.zeros(6)
        for _ in range(int(np.ceil(duration / self.dt))):
            self._step(q, zero)

    def cube_pose(self, i: int) -> tuple[np.ndarray, float]:
        """True position and yaw of cube i (its marker's x axis, projected on the table)."""
        b = self.cube_body[i]
        R = self.data.xmat[b].reshape(3, 3)
        return self.data.xpos[b].copy(), float(np.arctan2(R[1, 0], R[0, 0]))


def _line(ur5, T0, T1, q_start, config: TaskConfig, speed: float | None = None):
    """Joint trajectory of a straight TCP line from T0 to T1, the orientation slerped."""
    p0, p1 = T0[:3, 3], T1[:3, 3]
    L = float(np.linalg.norm(p1 - p0))
    if L < 1e-4:
        raise rvc.InvalidInputError("a linear move needs distinct end points")
    v = speed or config.speed
    timing = traj.trapezoidal(0.0, L, amax=config.acceleration, vmax=min(v, np.sqrt(config.acceleration * L)))
    ct = traj.cartesian(traj.line(p0, p1), timing, orientation=(T0[:3, :3], T1[:3, :3]))
    n = max(3, int(np.ceil(ct.duration / config.sample_period)) + 1)
    return _robot.joint_trajectory(ur5, ct, np.linspace(ct.t0, ct.t1, n), q_start)


def scan_path(config: TaskConfig) -> traj.Path:
    """Two passes along y joined by a half circle, for the TCP; the camera, offset along
    the TCP's x, covers the table between and beyond them."""
    off = _cell.camera_in_tcp()  # the camera sits -off[2, 3] above the TCP when it points down
    height = config.scan_height - off[2, 3]
    cam_dx = off[0, 3] + height * np.tan(np.radians(_cell.WRIST_CAMERA["tilt_deg"]))
    x0, x1 = (x - cam_dx for x in config.scan_lines_x)
    y0, y1 = config.scan_y
    z = config.scan_height
    r = (x1 - x0) / 2
    a = np.array([x0, y0, z])
    b = np.array([x0, y1, z])
    c = np.array([x1, y1, z])
    d = np.array([x1, y0, z])
    return (
        traj.compose(
            [traj.line(a, b), traj.arc(center=(b + c) / 2, start=b, normal=[0, 0, -1.0], angle=np.pi), traj.line(c, d)]
        )
        if r > 0
        else traj.line(a, b)
    )


def detect(image: np.ndarray, T_world_cam: np.ndarray, K, t: float) -> list[Detection]:
    """Markers in a wrist frame, each located by Fiore + refinement from its corners and
    carried into the world by the camera pose from the robot's forward kinematics."""
    found = vision.detect_markers(image, dictionary=_cell.DICTIONARY)
    ids, corners = found.ids, found.corners
    out = []
    for i, c in zip(ids.tolist(), corners):
        side = _cell.MARKER_SIDE_CUBE if i in _cell.CUBE_IDS else _cell.MARKER_SIDE_DEST
        if i not in _cell.CUBE_IDS and i not in _cell.DEST_IDS:
            continue
        # Markers lie flat: of the two planar poses a small marker allows, take the one
        # whose normal is nearer the world's up seen from the camera.
        pose = vision.marker_pose(c, side, K, normal_hint=T_world_cam[2, :3])
        W = T_world_cam @ transform(pose.R, pose.t)
        x = W[:3, 0]
        # The marker's distance along the viewing ray is the weak direction of a small
        # planar target; the markers lie on known planes (the table, the top of a cube
        # resting on it), so the centre is where its ray meets that plane.
        centre = T_world_cam[:3, 3]
        ray = W[:3, 3] - centre
        z_plane = MARKER_PLANES["cube"] if i in _cell.CUBE_IDS else MARKER_PLANES["destination"]
        on_plane = centre + ray * (z_plane - centre[2]) / ray[2]
        d1, d2 = c[2] - c[0], c[3] - c[1]
        pixels = float(np.sqrt(abs(d1[0] * d2[1] - d1[1] * d2[0]) / 2))  # sqrt of the quadrilateral's area
        out.append(Detection(i, t, on_plane, W[:3, 2], float(np.arctan2(x[1], x[0])), pixels, W[:3, 3], c))
    return out


def fuse(detections: Sequence[Detection], *, max_tilt_deg: float = 20.0) -> dict[int, dict[str, float]]:
    """One pose per marker: detections whose normal is within `max_tilt_deg` of vertical
    (markers lie flat: a larger tilt is the planar pose ambiguity of a small marker), then
    the median position and the circular mean of the yaw, weighted by the marker's size in
    the image."""
    by_id: dict[int, list[Detection]] = {}
    for d in detections:
        if np.degrees(np.arccos(np.clip(d.normal[2], -1, 1))) <= max_tilt_deg:
            by_id.setdefault(d.marker_id, []).append(d)
    fused = {}
    for i, ds in by_id.items():
        P = np.array([d.position for d in ds])
        w = np.array([d.pixels for d in ds]) ** 2
        yaw = float(np.arctan2(np.sum(w * np.sin([d.yaw for d in ds])), np.sum(w * np.cos([d.yaw for d in ds]))))
        p = np.median(P, axis=0)
        fused[i] = {"x": float(p[0]), "y": float(p[1]), "z": float(p[2]), "yaw": yaw, "count": len(ds)}
    return fused


def grasp_yaws(mode: str, cube_yaw: float, dest_yaw: float) -> tuple[float, float]:
    """Gripper yaw at the pick and at the place. The fingers close along the TCP's y, so any
    yaw cube_yaw + k pi/2 grips two faces; "yaw" takes cube_yaw itself, "top" and "tilted"
    the one nearest the home yaw 0. The cube turns with the gripper by the difference
    dest_yaw - cube_yaw."""
    if mode == "yaw":
        pick = wrap(cube_yaw)
    elif mode in ("top", "tilted"):
        pick = wrap(cube_yaw - np.pi / 2 * np.round(cube_yaw / (np.pi / 2)))
    else:
        raise rvc.InvalidInputError(f"orientation mode '{mode}' is not one of 'top', 'yaw', 'tilted'")
    return pick, pick + wrap(dest_yaw - cube_yaw)


def tcp_rotation(mode: str, yaw: float, tilt_deg: float) -> np.ndarray:
    R = rot_z(yaw) @ R_DOWN
    return R @ rot_y(np.radians(tilt_deg)) if mode == "tilted" else R


@short_repr
@dataclass
class TaskResult:
    cubes: list[CubeResult]
    cubes_placed: int
    simulated_time_s: float
    wall_time_s: float
    detections: list[Detection] = field(default_factory=list)
    fused: dict[int, dict[str, float]] = field(default_factory=dict)
    frames: list[tuple[float, np.ndarray, list[Detection]]] = field(default_factory=list)
    snapshots: dict[str, list[tuple[int, np.ndarray]]] = field(default_factory=dict)
    scan: object | None = None  # JointTrajectoryResult of the scan
    scan_cartesian: object | None = None  # its CartesianTrajectory
    log: dict[str, np.ndarray] = field(default_factory=dict)
    animation: list[np.ndarray] = field(default_factory=list)
    layout: _cell.CellLayout | None = None

    def to_json(self) -> dict:
        return {
            "cubes": [asdict(c) for c in self.cubes],
            "cubes_placed": self.cubes_placed,
            "simulated_time_s": self.simulated_time_s,
            "wall_time_s": self.wall_time_s,
        }


def run(
    config: TaskConfig | None = None, *, progress: ProgressLike = None, layout: _cell.CellLayout | None = None
) -> TaskResult:
    """The whole task: scan, fuse, pick and place every cube it can, report.

    ``progress``: True for a line per stage on stderr, a callable ``(done, total, label)``,
    or None for silence (see :mod:`rvc.progress`)."""
    config = config or TaskConfig()
    wall0 = time.perf_counter()
    bar = track(progress, 0, "rvc pick-and-place")
    say = bar.update
    layout = layout or _cell.random_layout(config.seed)
    sim = Simulation(layout, config)
    ur5 = _robot.UR5(tool=_cell.tcp_tool())
    T_home = transform(R_DOWN, config.home)
    # Elbow up, wrist down, the shoulder facing the table: the usual UR working posture.
    q_home = ur5.ik_nearest(T_home, [np.pi, -1.7, 1.7, -1.57, -1.57, -1.8])
    sim.set_configuration(q_home)
    sim.hold(0.3, q_home, gripper=0.0)

    # 1. Scan.
    say("scanning the table")
    path = scan_path(config)
    R_scan = R_DOWN
    start = transform(R_scan, path.evaluate(0.0, up_to=0)[0])
    to_start = _line(ur5, T_home, start, q_home, config)
    sim.run(to_start.trajectory)
    timing = traj.trapezoidal(0.0, path.length, amax=config.acceleration, vmax=config.scan_speed)
    ct = traj.cartesian(path, timing, orientation=R_scan)
    n = int(np.ceil(ct.duration / config.sample_period)) + 1
    scan = _robot.joint_trajectory(ur5, ct, np.linspace(ct.t0, ct.t1, n), to_start.q[-1])
    K = _cell.wrist_intrinsics()
    T_tcp_cam = _cell.camera_in_tcp()
    detections: list[Detection] = []
    frames = []
    next_frame = [0.0]

    def grab(t_rel: float) -> None:
        if t_rel + 1e-9 < next_frame[0]:
            return
        next_frame[0] += config.frame_period
        img = sim.render("wrist", _cell.WRIST_CAMERA["width"], _cell.WRIST_CAMERA["height"])
        T_world_cam = ur5.fk(sim.q) @ T_tcp_cam
        ds = detect(img, T_world_cam, K, sim.t)
        detections.extend(ds)
        frames.append((sim.t, img, ds))

    sim.run(scan.trajectory, on_step=grab)
    fused = fuse(detections)
    say(f"scan: {len(frames)} frames, {len(detections)} detections, markers {sorted(fused)}")
    back = _line(ur5, transform(R_scan, path.evaluate(path.length, up_to=0)[0]), T_home, scan.q[-1], config)
    sim.run(back.trajectory)

    # 2. Pick and place.
    results: list[CubeResult] = []
    snapshots: dict[str, list[tuple[int, np.ndarray]]] = {"pick": [], "home": [], "place": []}
    q = back.q[-1]
    h = _cell.CUBE_SIZE / 2
    for k, cube_id in enumerate(_cell.CUBE_IDS):
        mode = config.orientations[k % len(config.orientations)]
        dest_id = layout.pairs[cube_id]
        x, y, yaw = layout.cubes[cube_id]
        true_initial = _pose_dict(x, y, h, yaw)
        dx, dy, dyaw = layout.destinations[dest_id]
        est = fused.get(cube_id)
        dest = fused.get(dest_id)
        reason = ""
        if est is None:
            reason = f"marker {cube_id} of the cube was never seen"
        elif dest is None:
            reason = f"destination marker {dest_id} was never seen"
        plan = []
        if not reason:
            pick_yaw, place_yaw = grasp_yaws(mode, est["yaw"], dest["yaw"])
            R_pick = tcp_rotation(mode, pick_yaw, config.tilt_deg)
            R_place = tcp_rotation(mode, place_yaw, config.tilt_deg)
            pc = np.array([est["x"], est["y"]])
            pd = np.array([dest["x"], dest["y"]])
            z_grasp = config.grasp_height
            z_place = config.grasp_height + config.release_clearance
            waypoints = [
                ("above cube", transform(R_pick, [*pc, config.approach_height]), None),
                ("descend", transform(R_pick, [*pc, z_grasp]), None),
                ("close", None, _cell.FINGER_TRAVEL),
                ("rise", transform(R_pick, [*pc, config.approach_height]), None),
                ("home", T_home, None),
                ("above destination", transform(R_place, [*pd, config.approach_height]), None),
                ("descend", transform(R_place, [*pd, z_place]), None),
                ("open", None, 0.0),
                ("rise", transform(R_place, [*pd, config.approach_height]), None),
                ("home", T_home, None),
            ]
            try:
                T_prev, q_prev = T_home, q
                for name, T, grip in waypoints:
                    if T is None:
                        plan.append((name, None, grip))
                        continue
                    jt = _line(ur5, T_prev, T, q_prev, config, speed=config.speed / 3 if name == "descend" else None)
                    plan.append((name, jt, None))
                    T_prev, q_prev = T, jt.q[-1]
            except (rvc.UnreachablePoseError, rvc.InfeasibleTrajectoryError) as e:
                reason = f"cannot be reached with the '{mode}' orientation: {e}"
        if reason:
            say(f"cube {cube_id}: skipped, {reason}")
            pos, yaw_now = sim.cube_pose(cube_id)
            results.append(
                CubeResult(
                    cube_id,
                    False,
                    reason,
                    mode,
                    None if est is None else _pose_dict(est["x"], est["y"], est["z"] - h, est["yaw"]),
                    true_initial,
                    None if dest is None else _pose_dict(dest["x"], dest["y"], dest["z"], dest["yaw"]),
                    dest_id,
                    _pose_dict(*pos, yaw_now),
                    None,
                    None,
                )
            )
            continue
        say(f"cube {cube_id}: {mode} grasp, to destination {dest_id}")
        shots = {3: "pick", 4: "home", 8: "place"}  # after the rise with the cube, at home, after release
        for step, (_name, jt, grip) in enumerate(plan):
            if jt is None:
                sim.hold(0.6 if grip else 0.4, q, gripper=grip)
            else:
                sim.run(jt.trajectory)
                q = jt.q[-1]
            if step in shots:
                snapshots[shots[step]].append((cube_id, sim.render("overview", 480, 360)))
        sim.hold(0.3, q)
        pos, yaw_now = sim.cube_pose(cube_id)
        err = float(np.linalg.norm(pos[:2] - [dx, dy]))
        yaw_err = abs(np.degrees(wrap(yaw_now - dyaw)))
        on_table = abs(pos[2] - h) < 0.005
        placed = bool(on_table and err <= 0.01 and yaw_err <= 5.0)
        results.append(
            CubeResult(
                cube_id,
                placed,
                "" if placed else f"ended {err * 1000:.1f} mm and {yaw_err:.1f} deg from its destination",
                mode,
                _pose_dict(est["x"], est["y"], est["z"] - h, est["yaw"]),
                true_initial,
                _pose_dict(dest["x"], dest["y"], dest["z"], dest["yaw"]),
                dest_id,
                _pose_dict(*pos, yaw_now),
                err,
                float(yaw_err),
            )
        )
    log = {
        "t": np.array(sim.log_t),
        "q": np.array(sim.log_q),
        "q_cmd": np.array(sim.log_cmd),
        "gripper": np.array(sim.log_grip),
    }
    return TaskResult(
        results,
        sum(r.placed for r in results),
        sim.t,
        time.perf_counter() - wall0,
        detections,
        fused,
        frames,
        snapshots,
        scan,
        ct,
        log,
        sim.animation,
        layout,
    )
