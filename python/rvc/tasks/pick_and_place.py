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
from dataclasses import asdict, dataclass, field, replace

import numpy as np

import rvc
from rvc import robot as _robot
from rvc import traj
from rvc._repr import short_repr
from rvc.geometry import rot_y, rot_z, transform
from rvc.progress import ProgressLike, track
from rvc.tasks import cell as _cell
from rvc.tasks import timing as _timing
from rvc.tasks.markers import MARKER_PLANES, Detection, detect, fuse
from rvc.tasks.simulation import Simulation

R_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP z down, x along the world's x
ORIENTATIONS = ("top", "yaw", "tilted", "top")  # end-effector orientation per cube, in order
__all__ = [
    "TaskConfig",
    "TaskResult",
    "CubeResult",
    "Detection",
    "Simulation",
    "run",
    "detect",
    "fuse",
    "MARKER_PLANES",
]


@dataclass
class TaskConfig:
    """The task's parameters, for the UR5; for another arm every length but the cube's and the
    grasp's (home, scan, approach heights, layout) and the speeds are multiplied by the
    arm's reach over the UR5's (:func:`rvc.tasks.cell.scale_of`)."""

    seed: int = 0
    robot: str = "ur5"  # a UR preset of the UR5's reach or more: ur5, ur5e, ur10, ur10e, ur16e
    # boxes standing on the table, (x, y, half x, half y, height) in m (not scaled)
    obstacles: tuple[tuple[float, float, float, float, float], ...] = ()
    check_collisions: bool = True  # check every planned move for contacts before it runs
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
    animation_size: tuple[int, int] = (640, 480)
    sample_period: float = 0.02  # s between IK samples of a move
    orientations: tuple[str, ...] = ORIENTATIONS
    # How moves are timed (rvc.tasks.timing): "trapezoid", "double_s" or "time_optimal".
    timing: str = "trapezoid"
    jerk: float = 8.0  # m/s^3 along the path, for "double_s" (and the scan of "time_optimal")
    # Joint limits of "double_s" and "time_optimal" beside the arm's velocity limits (UR does
    # not publish per-joint acceleration or jerk limits: these are the cell's choice).
    joint_acceleration: float = 6.0  # rad/s^2
    joint_jerk: float = 60.0  # rad/s^3

    def scaled(self, s: float) -> TaskConfig:
        """This configuration for a cell `s` times the UR5's."""
        return replace(
            self,
            home=tuple(s * v for v in self.home),
            scan_height=s * self.scan_height,
            scan_lines_x=tuple(s * v for v in self.scan_lines_x),
            scan_y=tuple(s * v for v in self.scan_y),
            scan_speed=s * self.scan_speed,
            speed=s * self.speed,
            acceleration=s * self.acceleration,
            jerk=s * self.jerk,
            approach_height=max(self.approach_height, s * self.approach_height),
        )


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
    position_error_m: float | None  # in the table's plane: final centre to the destination (xy)
    yaw_error_deg: float | None
    # Height of the final centre above where a cube resting on the table has it (z = half
    # its size): 0 when it sits flat, about 0.045 on top of another cube.
    z_error_m: float | None = None


def wrap(angle: float) -> float:
    """Angle in (-pi, pi]."""
    return float(-(np.remainder(-angle + np.pi, 2 * np.pi) - np.pi))


def _pose_dict(x, y, z, yaw) -> dict[str, float]:
    return {"x": float(x), "y": float(y), "z": float(z), "yaw_deg": float(np.degrees(yaw))}


SPEED_MARGIN = 0.85  # joint speeds stay below this fraction of the arm's limits


def joint_limits(ur5, config: TaskConfig) -> dict[str, np.ndarray]:
    """The limits the jerk-limited timings keep: SPEED_MARGIN of the arm's velocity limits,
    the configuration's joint acceleration and jerk."""
    return {
        "qd": SPEED_MARGIN * np.asarray(ur5.velocity_limits, float),
        "qdd": np.full(6, config.joint_acceleration),
        "qddd": np.full(6, config.joint_jerk),
    }


def _along(ur5, path, orientation, q_start, config: TaskConfig, v: float, a: float, scan: bool = False):
    """Joint trajectory of `path` under the configuration's timing, one IK branch from
    q_start, and its Cartesian trajectory (None for a time-optimal move)."""
    if config.timing != "trapezoid":
        return _along_limited(ur5, path, orientation, q_start, config, v, a, scan)
    return _along_trapezoid(ur5, path, orientation, q_start, config, v, a)


def _along_trapezoid(ur5, path, orientation, q_start, config: TaskConfig, v: float, a: float):
    """Joint trajectory of `path` with a trapezoidal timing (cruise v, acceleration a), one
    IK branch from q_start; slowed down, by scaling time, until every joint stays below
    SPEED_MARGIN of its velocity limit (the peak of the sampled joint speeds)."""
    L = path.length
    vmax = ur5.velocity_limits
    for _ in range(4):
        timing = traj.trapezoidal(0.0, L, amax=a, vmax=min(v, np.sqrt(a * L)))
        ct = traj.cartesian(path, timing, orientation=orientation)
        n = max(3, int(np.ceil(ct.duration / config.sample_period)) + 1)
        jt = _robot.joint_trajectory(ur5, ct, np.linspace(ct.t0, ct.t1, n), q_start)
        peak = float((np.abs(jt.trajectory.sample(n=4 * n).qd) / vmax).max())
        if peak <= SPEED_MARGIN:
            return jt, ct
        k = 1.02 * peak / SPEED_MARGIN  # time scaled by k: speeds / k, accelerations / k^2
        v, a = v / k, a / k**2
    raise rvc.InfeasibleTrajectoryError(f"the move needs {peak:.2f} of a joint's speed limit even slowed down")


def _along_limited(ur5, path, orientation, q_start, config: TaskConfig, v: float, a: float, scan: bool):
    """The joint path q(s) of `path` (IK at arc-length samples about sample_period * speed
    apart, a C2 spline through them clamped to the Jacobian's end tangents), timed by a
    double-S along the arc length (slowed down until the joints keep joint_limits) or, for
    "time_optimal" moves other than the scan, by rvc.traj.time_optimal. The result's samples
    stay those of the joint path (its t in arc length, its qd = dq/ds); its trajectory is timed."""
    L = path.length
    q_path, jt = _robot.joint_path(
        ur5, path, q_start, orientation=orientation, spacing=config.sample_period * config.speed
    )
    limits = joint_limits(ur5, config)
    if config.timing == "time_optimal" and not scan:
        tr = traj.time_optimal(q_path, vmax=limits["qd"], amax=limits["qdd"], jmax=limits["qddd"])
        return replace(jt, trajectory=tr), None
    j, total = config.jerk, 1.0
    for _ in range(8):
        timing = traj.double_s(0.0, L, vmax=v, amax=a, jmax=j)
        tr = _timing.compose(q_path, timing, config.sample_period / 4)
        k = _timing.slow_down(_timing.joint_peaks([tr]), limits)
        if k <= 1.0:
            return replace(jt, trajectory=tr), traj.cartesian(path, timing, orientation=orientation)
        k *= 1.02  # time scaled by k: speeds / k, accelerations / k^2, jerks / k^3
        v, a, j, total = v / k, a / k**2, j / k**3, total * k
    raise rvc.InfeasibleTrajectoryError(
        f"the move still exceeds the joint limits by {k:.2f} in time after slowing down {total:.2f} times"
    )


def _line(ur5, T0, T1, q_start, config: TaskConfig, speed: float | None = None):
    """Joint trajectory of a straight TCP line from T0 to T1, the orientation slerped."""
    p0, p1 = T0[:3, 3], T1[:3, 3]
    if float(np.linalg.norm(p1 - p0)) < 1e-4:
        raise rvc.InvalidInputError("a linear move needs distinct end points")
    path = traj.line(p0, p1)
    return _along(ur5, path, (T0[:3, :3], T1[:3, :3]), q_start, config, speed or config.speed, config.acceleration)[0]


def scan_path(config: TaskConfig, min_x: float = 0.0) -> traj.Path:
    """Two passes along y joined by a half circle, for the TCP; the camera, offset along
    the TCP's x, covers the table between and beyond them. The near pass keeps the TCP at
    x >= `min_x` (outside the arm's shoulder singularity)."""
    off = _cell.camera_in_tcp()  # the camera sits -off[2, 3] above the TCP when it points down
    height = config.scan_height - off[2, 3]
    cam_dx = off[0, 3] + height * np.tan(np.radians(_cell.WRIST_CAMERA["tilt_deg"]))
    x0, x1 = (x - cam_dx for x in config.scan_lines_x)
    x0 = max(x0, min_x)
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
    robot: str = "UR5"
    arm_contacts: int = 0  # contacts of the arm with anything but the cube in hand, during the run
    contact_events: list[dict] = field(default_factory=list)
    replanned: list[str] = field(default_factory=list)  # moves planned around a collision
    program: list[tuple[float, object]] = field(default_factory=list)  # what ran: (start, move or gripper)
    phases: list[tuple[float, str]] = field(default_factory=list)  # (start, "scan" | "pick cube 0" | ...)
    q_start: np.ndarray | None = None  # the configuration the run starts from
    timing: str = "trapezoid"
    # Largest |qd|, |qdd|, |qddd| per joint over the commanded moves (rvc.tasks.timing.joint_peaks),
    # and the limits the jerk-limited timings keep.
    joint_peaks: dict[str, np.ndarray] = field(default_factory=dict)
    joint_limits: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def cycle_time_s(self) -> float:
        """Simulated time from the start to the last cube back home (scan included)."""
        return self.simulated_time_s

    def to_json(self) -> dict:
        joints = {
            key: {
                "peak": [float(x) for x in self.joint_peaks.get(key, [])],
                "limit": [float(x) for x in self.joint_limits.get(key, [])],
                "within": bool(np.all(self.joint_peaks[key] <= self.joint_limits[key] * (1 + 1e-9)))
                if key in self.joint_peaks and key in self.joint_limits
                else None,
            }
            for key in ("qd", "qdd", "qddd")
        }
        return {
            "timing": self.timing,
            "cycle_time_s": self.cycle_time_s,
            "joints": joints,
            "robot": self.robot,
            "cubes": [asdict(c) for c in self.cubes],
            "cubes_placed": self.cubes_placed,
            "arm_contacts": self.arm_contacts,
            "arm_contact_events": self.contact_events,
            "replanned": self.replanned,
            "simulated_time_s": self.simulated_time_s,
            "wall_time_s": self.wall_time_s,
        }


MIN_SCALE = 0.9  # the smallest cell: scaled further, the scan passes inside the shoulder's singular cylinder
CELL_ROBOTS = ("ur5", "ur5e", "ur10", "ur10e", "ur16e")  # the UR presets of at least that reach


class Blocked(Exception):
    """Every plan of a move would touch something."""


TRANSIT = ("above cube", "home", "above destination")  # moves that may go round an obstacle


def run(
    config: TaskConfig | None = None, *, progress: ProgressLike = None, layout: _cell.CellLayout | None = None
) -> TaskResult:
    """The whole task: scan, fuse, pick and place every cube it can, report.

    ``progress``: True for a line per stage on stderr, a callable ``(done, total, label)``,
    or None for silence (see :mod:`rvc.progress`)."""
    config = config or TaskConfig()
    _timing.check_timing(config.timing)
    wall0 = time.perf_counter()
    bar = track(progress, 0, "rvc pick-and-place")
    say = bar.update
    ur5 = type(_robot.preset(config.robot))(tool=_cell.tcp_tool())
    scale = _cell.scale_of(ur5)
    if scale < MIN_SCALE:
        raise rvc.InvalidInputError(
            f"the {ur5.model}'s reach |a2| + |a3| = {_cell.reach(ur5):.3f} m is below the "
            f"{MIN_SCALE * _cell.UR5_REACH:.3f} m the cell needs: its gripper and wrist camera are sized "
            "for the UR5 class (arms: " + ", ".join(CELL_ROBOTS) + ")"
        )
    layout = layout or _cell.random_layout(config.seed, scale=scale, obstacles=config.obstacles)
    config = config.scaled(layout.scale)
    sim = Simulation(layout, config, ur5)
    replanned: list[str] = []

    def checked(jt, what: str, allowed: int | None = None):
        """jt, after checking it for contacts (Blocked names the first one)."""
        hit = sim.collision(jt.trajectory, allowed)
        if hit is not None:
            raise Blocked(f"{what}: {hit}")
        return jt

    def plan_move(T0, T1, q0, name: str, allowed: int | None, speed=None) -> list:
        """The line T0 -> T1, or, if it would touch something on a transit move, up from T0,
        across and down to T1, 0.15 or 0.3 m (times the scale) above the higher end."""
        try:
            return [checked(_line(ur5, T0, T1, q0, config, speed), name, allowed)]
        except Blocked as first:
            if name not in TRANSIT:
                raise
            for lift in (0.15, 0.3):
                z = max(T0[2, 3], T1[2, 3]) + lift * layout.scale
                up0, up1 = T0.copy(), T1.copy()
                up0[2, 3] = up1[2, 3] = z
                try:
                    segs, q = [], q0
                    for a, b in ((T0, up0), (up0, up1), (up1, T1)):
                        if np.linalg.norm(b[:3, 3] - a[:3, 3]) < 1e-4:
                            continue
                        segs.append(checked(_line(ur5, a, b, q, config), name, allowed))
                        q = segs[-1].q[-1]
                except (Blocked, rvc.UnreachablePoseError, rvc.InfeasibleTrajectoryError):
                    continue
                replanned.append(f"{name}: raised to z = {z:.3f} m ({first})")
                return segs
            raise Blocked(f"{first}; raised 0.15 and 0.3 m above it, it still collides or cannot be reached") from None

    T_home = transform(R_DOWN, config.home)
    # Elbow up, wrist down, the shoulder facing the table: the usual UR working posture.
    q_home = ur5.ik_nearest(T_home, [np.pi, -1.7, 1.7, -1.57, -1.57, -1.8])
    sim.set_configuration(q_home)
    sim.hold(0.3, q_home, gripper=0.0)

    # 1. Scan.
    say("scanning the table")
    sim.set_phase("scan")
    # The wrist centre sits above the TCP: keep it 25 % beyond the shoulder's singular cylinder (radius d4).
    path = scan_path(config, min_x=1.25 * ur5.dh[3, 2])
    R_scan = R_DOWN
    start = transform(R_scan, path.evaluate(0.0, up_to=0)[0])
    scan_blocked, ct = "", None
    try:
        to_start = _line(ur5, T_home, start, q_home, config)
        scan, ct = _along(ur5, path, R_scan, to_start.q[-1], config, config.scan_speed, config.acceleration, True)
        back = _line(ur5, transform(R_scan, path.evaluate(path.length, up_to=0)[0]), T_home, scan.q[-1], config)
    except (rvc.UnreachablePoseError, rvc.InfeasibleTrajectoryError) as e:
        scan_blocked, scan = f"the scan cannot be planned for the {ur5.model}: {e}", None
        say(scan_blocked)
        if ct is None:  # the scan path at its nominal timing, for the plots
            timing = traj.trapezoidal(0.0, path.length, amax=config.acceleration, vmax=config.scan_speed)
            ct = traj.cartesian(path, timing, orientation=R_scan)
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

    try:
        if not scan_blocked:
            for jt, what in ((to_start, "to the scan"), (scan, "scan"), (back, "back from the scan")):
                checked(jt, what)
    except Blocked as e:
        scan_blocked = f"the scan is not run: {e}"
        say(scan_blocked)
    q = q_home
    if not scan_blocked:
        sim.run(to_start.trajectory)
        sim.run(scan.trajectory, on_step=grab)
        sim.run(back.trajectory)
        q = back.q[-1]
    fused = fuse(detections)
    say(f"scan: {len(frames)} frames, {len(detections)} detections, markers {sorted(fused)}")

    # 2. Pick and place.
    results: list[CubeResult] = []
    snapshots: dict[str, list[tuple[int, np.ndarray]]] = {"pick": [], "home": [], "place": []}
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
        body = sim.cube_body[cube_id]
        if scan_blocked:
            reason = scan_blocked
        elif est is None:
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
                for step, (name, T, grip) in enumerate(waypoints):
                    if T is None:
                        plan.append((name, [], grip))
                        continue
                    speed = config.speed / 3 if name == "descend" else None
                    segs = plan_move(T_prev, T, q_prev, name, body if 1 <= step <= 8 else None, speed)
                    plan.append((name, segs, None))
                    T_prev, q_prev = T, segs[-1].q[-1]
            except (rvc.UnreachablePoseError, rvc.InfeasibleTrajectoryError) as e:
                reason = f"cannot be reached with the '{mode}' orientation: {e}"
            except Blocked as e:
                reason = f"every plan collides: {e}"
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
        for step, (_name, segs, grip) in enumerate(plan):
            # From the descent to the pick until the rise after the release, the arm may touch
            # this cube; at any other time a contact with it counts.
            sim.allowed = body if 1 <= step <= 8 else None
            phase = f"{'pick' if step < 4 else 'place'} cube {cube_id}"
            if sim.phase != phase:
                sim.set_phase(phase)
            if not segs:
                sim.hold(0.6 if grip else 0.4, q, gripper=grip)
            for jt in segs:
                sim.run(jt.trajectory)
                q = jt.q[-1]
            if step in shots:
                snapshots[shots[step]].append((cube_id, sim.overview(480, 360)))
        sim.allowed = None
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
                float(pos[2] - h),
            )
        )
    sim.set_phase("done")
    log = {
        "t": np.array(sim.log_t),
        "q": np.array(sim.log_q),
        "qd": np.array(sim.log_qd),
        "q_cmd": np.array(sim.log_cmd),
        "gripper": np.array(sim.log_grip),
        "cubes_t": np.array(sim.log_cubes_t),
        "cubes": np.array(sim.log_cubes),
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
        ur5.model,
        sim.contacts.count,
        sim.contacts.events,
        replanned,
        sim.program,
        sim.phases,
        q_home,
        config.timing,
        _timing.joint_peaks([m for _, m in sim.program if isinstance(m, traj.Trajectory)]),
        joint_limits(ur5, config),
    )
