"""Trajectories out of rvc: CSV with units, URScript programs for a UR controller, and ROS 2
``trajectory_msgs/msg/JointTrajectory`` messages (dicts in the message's field layout, YAML).

Every function samples the trajectory at t0, t0 + dt, ... and at its end t1, and checks its
arguments (and, for URScript, the robot's joint limits) before it writes anything.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import rvc
from rvc.geometry import axis_angle
from rvc.robot import ros2

__all__ = [
    "GripperAction",
    "Wait",
    "samples",
    "to_csv",
    "to_urscript",
    "to_joint_trajectory_msg",
    "to_joint_trajectory_yaml",
]


@dataclass(frozen=True)
class GripperAction:
    """A gripper call in a program: ``rvc_gripper(open)``, then ``sleep(duration)``."""

    open: bool
    duration: float = 0.5


@dataclass(frozen=True)
class Wait:
    """The arm holds still for `duration` s (``sleep`` in URScript)."""

    duration: float


def _number(x, name: str, lo: float, hi: float) -> float:
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise rvc.InvalidInputError(f"{name} must be a number, got {type(x).__name__}") from None
    if not (math.isfinite(v) and lo <= v <= hi):
        raise rvc.InvalidInputError(f"{name}={x} must be finite and lie in [{lo:g}, {hi:g}]")
    return v


def _trajectory(tr, what: str = "trajectory"):
    if not isinstance(tr, rvc.traj.Trajectory):
        raise rvc.InvalidInputError(f"{what} must be an rvc.traj.Trajectory, got {type(tr).__name__}")
    return tr


def samples(trajectory, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(t, q, qd, qdd) of `trajectory` at t0, t0 + dt, ... and t1; q etc. are (N, dof). The
    last step lies between dt / 2 and 1.5 dt (the sample nearest t1 is moved onto it)."""
    tr = _trajectory(trajectory)
    dt = _number(dt, "dt", 1e-6, 3600.0)
    n = int(math.floor(tr.duration / dt + 1e-9))
    if n + 2 > 50_000_000:
        raise rvc.InvalidInputError(f"dt={dt} gives {n + 2} samples of a {tr.duration:g} s trajectory (at most 5e7)")
    t = tr.t0 + dt * np.arange(n + 1)
    gap = tr.t1 - t[-1]
    if gap > 0.5 * dt or (len(t) == 1 and gap > 0):
        t = np.append(t, tr.t1)  # a last step of dt / 2 to dt
    elif len(t) > 1:
        t[-1] = tr.t1  # a last step of dt to 1.5 dt, never a sliver
    t[-1] = tr.t1
    q, qd, qdd = tr.evaluate(t, up_to=2)
    shape = (len(t), tr.dof)
    return t, q.reshape(shape), qd.reshape(shape), qdd.reshape(shape)


def _names(dof: int, robot, joint_names) -> list[str]:
    if joint_names is not None:
        names = [str(n) for n in joint_names]
    elif robot is not None:
        names = list(robot.joint_names)
    else:
        names = [f"q{i + 1}" for i in range(dof)]
    if len(names) != dof:
        raise rvc.InvalidInputError(f"{len(names)} joint names for a trajectory of {dof} joints")
    return names


def _writable(path) -> Path:
    try:
        p = Path(os.fspath(path))
    except TypeError:
        raise rvc.InvalidInputError(f"path must be a str or a path, got {type(path).__name__}") from None
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise rvc.InvalidInputError(f"cannot write {str(p)!r}: the folder {str(parent)!r} does not exist")
    if not os.access(parent, os.W_OK) or (p.exists() and not os.access(p, os.W_OK)) or p.is_dir():
        raise rvc.InvalidInputError(f"cannot write {str(p)!r}: not writable")
    return p


def to_csv(trajectory, path, dt: float = 0.01, *, robot=None, joint_names=None) -> Path:
    """Write t, then q, qd, qdd of every joint, one row per sample, to `path`; the header
    names each column with its unit: ``t [s]``, ``<joint> [rad]``, ``<joint> velocity
    [rad/s]``, ``<joint> acceleration [rad/s^2]`` (m, m/s, m/s^2 for the prismatic joints
    of `robot`). Joint names from `joint_names`, else `robot`, else q1 ... qN."""
    tr = _trajectory(trajectory)
    names = _names(tr.dof, robot, joint_names)
    kinds = robot.joint_types if robot is not None and robot.dof == tr.dof else "R" * tr.dof
    p = _writable(path)
    t, q, qd, qdd = samples(tr, dt)
    unit = {"R": ("rad", "rad/s", "rad/s^2"), "P": ("m", "m/s", "m/s^2")}
    cols = ["t [s]"]
    cols += [f"{n} [{unit[k][0]}]" for n, k in zip(names, kinds)]
    cols += [f"{n} velocity [{unit[k][1]}]" for n, k in zip(names, kinds)]
    cols += [f"{n} acceleration [{unit[k][2]}]" for n, k in zip(names, kinds)]
    data = np.column_stack([t, q, qd, qdd])
    np.savetxt(p, data, delimiter=",", header=",".join(cols), comments="", fmt="%.17g")
    return p


def _vector(q: np.ndarray) -> str:
    return "[" + ", ".join(f"{v:.9f}" for v in q) + "]"


def _check_limits(robot, t: np.ndarray, q: np.ndarray) -> None:
    """Positions within the limits, and the speed of every step within the velocity limits."""
    lim, vmax, names = robot.joint_limits, robot.velocity_limits, robot.joint_names
    for i in range(q.shape[1]):
        bad = np.flatnonzero((q[:, i] < lim[i, 0] - 1e-9) | (q[:, i] > lim[i, 1] + 1e-9))
        if len(bad):
            k = bad[0]
            raise rvc.InvalidInputError(
                f"at t={t[k]:.4f} s joint {i} ({names[i]}) is at {q[k, i]:.6g}, outside its limits "
                f"[{lim[i, 0]:.6g}, {lim[i, 1]:.6g}]"
            )
    if len(t) > 1:
        step = np.diff(t)
        speed = np.abs(np.diff(q, axis=0)) / step[:, None]
        over = speed > vmax[None, :] * (1 + 1e-9)
        if over.any():
            k, i = np.argwhere(over)[0]
            raise rvc.InvalidInputError(
                f"at t={t[k + 1]:.4f} s joint {i} ({names[i]}) moves {abs(q[k + 1, i] - q[k, i]):.4g} in "
                f"{step[k]:.4g} s: {speed[k, i]:.4g}/s, above its velocity limit {vmax[i]:.4g}/s"
            )


def to_urscript(
    program,
    dt: float = 0.008,
    *,
    robot=None,
    lookahead_time: float = 0.1,
    gain: float = 300,
    name: str = "rvc_program",
    mode: str = "servoj",
    start_speed: float = 0.5,
    start_acceleration: float = 1.0,
    blend_radius: float = 0.0,
) -> str:
    """A URScript program (str) that executes `program` on a UR controller.

    `program` is a Trajectory, or a sequence of Trajectory, GripperAction and Wait items
    run in order. The program first moves to the first trajectory's start with ``movej``
    at `start_speed` (rad/s) and `start_acceleration` (rad/s^2), then, with
    ``mode="servoj"``, streams each trajectory sampled every `dt` s (125 Hz by default, the
    CB3 controller's rate) as ``servoj(q, t=dt, lookahead_time, gain)`` calls; with
    ``mode="movej"`` it visits each trajectory's breaks with ``movej(q, a, v, r)`` (the
    largest speed and acceleration of each piece, `blend_radius` in m), with
    ``mode="movel"`` with ``movel(p[x, y, z, rx, ry, rz], a, v, r)`` of robot.fk at the
    breaks, in the robot's base frame (set the controller's TCP to robot.tool). Each
    trajectory must start where the one before it ends. A GripperAction becomes
    ``rvc_gripper(True|False)`` and ``sleep(duration)``: rvc_gripper is defined at the top
    of the program with a textmsg only; replace its body with your gripper's calls.

    `robot` (default rvc.robot.UR5()) gives the joint limits: a sample outside the position
    limits, or a step faster than a velocity limit at that dt, raises InvalidInputError
    naming the time and the joint, before anything is returned.
    """
    robot = robot if robot is not None else rvc.robot.UR5()
    items = [program] if isinstance(program, rvc.traj.Trajectory) else list(program)
    if not items:
        raise rvc.InvalidInputError("the program is empty")
    for k, it in enumerate(items):
        if isinstance(it, rvc.traj.Trajectory):
            if it.dof != robot.dof:
                raise rvc.InvalidInputError(f"item {k}: a trajectory of {it.dof} joints for a {robot.dof}-joint robot")
        elif isinstance(it, (GripperAction, Wait)):
            _number(it.duration, f"item {k}: duration", 0.0, 3600.0)
        else:
            raise rvc.InvalidInputError(f"item {k} is a {type(it).__name__}, not a Trajectory, GripperAction or Wait")
    dt = _number(dt, "dt", 0.002, 0.2)
    lookahead_time = _number(lookahead_time, "lookahead_time", 0.03, 0.2)  # UR's ranges
    gain = _number(gain, "gain", 100, 2000)
    start_speed = _number(start_speed, "start_speed", 1e-3, 3.15)
    start_acceleration = _number(start_acceleration, "start_acceleration", 1e-3, 40.0)
    blend_radius = _number(blend_radius, "blend_radius", 0.0, 2.0)
    if mode not in ("servoj", "movej", "movel"):
        raise rvc.InvalidInputError(f"mode={mode!r} must be 'servoj', 'movej' or 'movel'")
    if not (isinstance(name, str) and name.isidentifier()):
        raise rvc.InvalidInputError(f"name={name!r} must be an identifier")
    trajectories = [it for it in items if isinstance(it, rvc.traj.Trajectory)]
    sampled = {}
    previous = None
    for k, it in enumerate(items):  # check every move before writing a line
        if isinstance(it, rvc.traj.Trajectory):
            t, q, qd, qdd = samples(it, dt)
            _check_limits(robot, t, q)
            if previous is not None:
                jump = np.abs(q[0] - sampled[previous][1][-1])
                if jump.max() > 1e-6:
                    i = int(jump.argmax())
                    raise rvc.InvalidInputError(
                        f"item {k} starts {jump[i]:.4g} away from where item {previous} ends (joint {i}, "
                        f"{robot.joint_names[i]}): the moves must join"
                    )
            sampled[k], previous = (t, q, qd, qdd), k
    steps = sum(len(s[0]) - 1 for s in sampled.values())
    out = [
        f"# {name}: written by rvc {rvc.__version__} for a {robot.name or 'robot'}; {len(trajectories)} moves, "
        + (f"{steps} servoj steps at dt = {dt:g} s" if mode == "servoj" else f"{mode} through the breaks"),
        f"def {name}():",
        "  # Grippers differ: replace this body with your gripper's calls (open: True opens).",
        "  def rvc_gripper(open):",
        "    if open:",
        '      textmsg("rvc: open the gripper")',
        "    else:",
        '      textmsg("rvc: close the gripper")',
        "    end",
        "  end",
    ]
    if trajectories:
        q0 = sampled[next(iter(sampled))][1][0]
        out.append(f"  movej({_vector(q0)}, a={start_acceleration:g}, v={start_speed:g})  # to the start")
    for k, it in enumerate(items):
        if isinstance(it, GripperAction):
            out.append(f"  rvc_gripper({'True' if it.open else 'False'})")
            if it.duration > 0:
                out.append(f"  sleep({it.duration:g})")
        elif isinstance(it, Wait):
            if it.duration > 0:
                out.append(f"  sleep({it.duration:g})")
        else:
            t, q, qd, qdd = sampled[k]
            if mode == "servoj":
                for j in range(1, len(t)):
                    out.append(
                        f"  servoj({_vector(q[j])}, t={t[j] - t[j - 1]:.6g}, lookahead_time={lookahead_time:g}, "
                        f"gain={gain:g})"
                    )
                out.append("  stopj(4.0)")
            else:
                out += _waypoints(it, robot, mode, blend_radius, t, q, qd, qdd)
    out.append("end")
    return "\n".join(out) + "\n"


def _waypoints(tr, robot, mode: str, blend: float, t, q, qd, qdd) -> list[str]:
    """movej / movel through the breaks of `tr`, each with its piece's peak speed and
    acceleration; no blend at the last."""
    lines = []
    breaks = tr.breaks
    for b in range(1, len(breaks)):
        piece = (t >= breaks[b - 1]) & (t <= breaks[b])
        qb = np.asarray(tr(breaks[b])).reshape(-1)
        r = blend if b < len(breaks) - 1 else 0.0
        if mode == "movej":
            v = max(float(np.abs(qd[piece]).max()) if piece.any() else 0.0, 1e-3)
            a = max(float(np.abs(qdd[piece]).max()) if piece.any() else 0.0, 1e-3)
            lines.append(f"  movej({_vector(qb)}, a={a:.6g}, v={v:.6g}, r={r:g})")
        else:  # poses in the controller's base frame: without robot.base
            base_inv = np.linalg.inv(robot.base)
            T = base_inv @ robot.fk(qb)
            rv = axis_angle(T[:3, :3])
            P = base_inv @ robot.fk(q[piece]) if piece.any() else T[None]
            dP = np.linalg.norm(np.diff(P[:, :3, 3], axis=0), axis=1)
            dtp = np.diff(t[piece]) if piece.sum() > 1 else np.array([1.0])
            v = max(float((dP / dtp).max()) if len(dP) else 0.0, 1e-3)
            a = max(float(np.abs(np.diff(dP / dtp)).max() / dtp.min()) if len(dP) > 1 else 0.0, 1e-3)
            pose = ", ".join(f"{x:.9f}" for x in (*T[:3, 3], *rv))
            lines.append(f"  movel(p[{pose}], a={min(a, 40.0):.6g}, v={v:.6g}, r={r:g})")
    return lines


def to_joint_trajectory_msg(
    trajectory, joint_names: Sequence[str], dt: float, *, frame_id: str = "", stamp: float = 0.0
) -> dict:
    """The trajectory as a dict with exactly the fields of ROS 2's
    ``trajectory_msgs/msg/JointTrajectory``: header (stamp sec/nanosec at `stamp` s,
    frame_id), joint_names, and points with positions, velocities, accelerations, effort
    (empty) and time_from_start (sec, nanosec from the trajectory's t0), sampled every dt."""
    tr = _trajectory(trajectory)
    names = [str(n) for n in joint_names]
    if len(names) != tr.dof:
        raise rvc.InvalidInputError(f"{len(names)} joint names for a trajectory of {tr.dof} joints")
    t, q, qd, qdd = samples(tr, dt)
    points = [
        {
            "positions": q[k].tolist(),
            "velocities": qd[k].tolist(),
            "accelerations": qdd[k].tolist(),
            "effort": [],
            "time_from_start": ros2.duration(t[k] - tr.t0),
        }
        for k in range(len(t))
    ]
    return {"header": ros2.header(stamp, frame_id), "joint_names": names, "points": points}


def to_joint_trajectory_yaml(trajectory, joint_names: Sequence[str], dt: float, **kwargs) -> str:
    """to_joint_trajectory_msg as YAML (``ros2 topic pub`` reads this layout)."""
    import yaml

    return yaml.safe_dump(to_joint_trajectory_msg(trajectory, joint_names, dt, **kwargs), sort_keys=False)
