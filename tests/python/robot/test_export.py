"""Trajectories out: CSV with units, URScript (parsed back), ROS 2 JointTrajectory dicts and
YAML, against the trajectory's own samples; bad input refused before anything is written."""

import re

import numpy as np
import pytest
import rvc
import yaml
from rvc import robot, traj
from rvc.robot import export, ros2

Q0 = np.array([0.3, -1.2, 1.4, -0.5, 1.2, 0.4])
Q1 = np.array([0.8, -1.0, 1.1, -0.9, 1.5, 0.1])
MOVE = traj.polynomial(Q0, Q1, duration=2.0, order=5)


def parse_script(text):
    """(kind, values) per line of a URScript program: movej, servoj, movel, gripper, sleep."""
    out = []
    for line in text.splitlines():
        line = line.strip()
        if m := re.match(r"(servoj|movej)\(\[([^\]]*)\](.*)\)", line):
            q = np.array([float(v) for v in m.group(2).split(",")])
            args = dict(re.findall(r"(\w+)=([-\d.e]+)", m.group(3)))
            out.append((m.group(1), q, {k: float(v) for k, v in args.items()}))
        elif m := re.match(r"movel\(p\[([^\]]*)\](.*)\)", line):
            out.append(("movel", np.array([float(v) for v in m.group(1).split(",")]), {}))
        elif m := re.match(r"rvc_gripper\((True|False)\)", line):
            out.append(("gripper", m.group(1) == "True", {}))
        elif m := re.match(r"sleep\(([-\d.e]+)\)", line):
            out.append(("sleep", float(m.group(1)), {}))
    return out


def test_csv_has_units_and_the_trajectory_samples(tmp_path):
    ur5 = robot.UR5()
    path = export.to_csv(MOVE, tmp_path / "move.csv", dt=0.01, robot=ur5)
    header = path.read_text().splitlines()[0].split(",")
    assert header[0] == "t [s]" and header[1] == "shoulder_pan_joint [rad]"
    assert header[7] == "shoulder_pan_joint velocity [rad/s]" and header[13].endswith("acceleration [rad/s^2]")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    assert data.shape == (201, 19)
    np.testing.assert_allclose(data[:, 0], np.linspace(0, 2, 201), atol=1e-15)
    q, qd, qdd = MOVE.evaluate(data[:, 0], up_to=2)
    np.testing.assert_array_equal(data[:, 1:7], q)  # %.17g: exact
    np.testing.assert_array_equal(data[:, 7:13], qd)
    np.testing.assert_array_equal(data[:, 13:19], qdd)
    # a prismatic joint's columns are in m
    arm = robot.SerialRobot.from_dh([[0.3, 0, 0, 0], [0, 0, 0, 0]], joint_types="RP", joint_limits=[[-3, 3], [0, 1]])
    two = traj.polynomial([0.0, 0.1], [1.0, 0.5], duration=1.0)
    head = export.to_csv(two, tmp_path / "rp.csv", robot=arm).read_text().splitlines()[0]
    assert "joint2 [m]" in head and "joint2 velocity [m/s]" in head and "joint2 acceleration [m/s^2]" in head


def test_joint_trajectory_msg_fields_round_trip_and_samples():
    names = robot.UR5().joint_names
    msg = export.to_joint_trajectory_msg(MOVE, names, 0.05, frame_id="base", stamp=12.25)
    assert list(msg) == ["header", "joint_names", "points"]
    assert msg["header"] == {"stamp": {"sec": 12, "nanosec": 250_000_000}, "frame_id": "base"}
    assert msg["joint_names"] == names and len(msg["points"]) == 41
    assert list(msg["points"][0]) == ["positions", "velocities", "accelerations", "effort", "time_from_start"]
    t = np.array([p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in msg["points"]])
    assert np.all(np.diff(t) > 0) and t[-1] == pytest.approx(2.0, abs=1e-9)
    q, qd, qdd = MOVE.evaluate(t, up_to=2)
    np.testing.assert_allclose([p["positions"] for p in msg["points"]], q, atol=1e-12)
    np.testing.assert_allclose([p["velocities"] for p in msg["points"]], qd, atol=1e-12)
    np.testing.assert_allclose([p["accelerations"] for p in msg["points"]], qdd, atol=1e-12)
    assert yaml.safe_load(export.to_joint_trajectory_yaml(MOVE, names, 0.05, frame_id="base", stamp=12.25)) == msg
    # every field the definition names, nothing else
    fields = [line.split()[1] for line in ros2.MESSAGES["trajectory_msgs/JointTrajectoryPoint"].splitlines()]
    assert fields == list(msg["points"][0])
    # a duration that does not divide by dt ends on the trajectory's end
    odd = export.to_joint_trajectory_msg(traj.polynomial(Q0, Q1, duration=0.33), names, 0.1)
    last = odd["points"][-1]["time_from_start"]
    assert (last["sec"], last["nanosec"]) == (0, 330_000_000)


def test_urscript_streams_the_samples_and_calls_the_gripper():
    items = [
        MOVE,
        export.GripperAction(open=False, duration=0.6),
        export.Wait(0.25),
        traj.polynomial(Q1, Q0, duration=1.0),
    ]
    text = export.to_urscript(items, dt=0.008, name="task")
    assert text.startswith("# task:") and "def task():" in text and text.rstrip().endswith("end")
    assert "def rvc_gripper(open):" in text
    lines = parse_script(text)
    assert lines[0][0] == "movej"
    np.testing.assert_allclose(lines[0][1], Q0, atol=1e-9)
    servo = [v for k, v, _ in lines if k == "servoj"]
    t, q, _, _ = export.samples(MOVE, 0.008)
    np.testing.assert_allclose(servo[: len(t) - 1], q[1:], atol=5e-10)  # written with 9 decimals
    args = [a for k, _, a in lines if k == "servoj"]
    assert all(a["t"] == pytest.approx(0.008) and a["lookahead_time"] == 0.1 and a["gain"] == 300 for a in args[:-1])
    kinds = [k for k, _, _ in lines]
    g = kinds.index("gripper")
    assert lines[g][1] is False and lines[g + 1] == ("sleep", 0.6, {}) and lines[g + 2] == ("sleep", 0.25, {})
    assert len(servo) == (len(t) - 1) + (len(export.samples(items[3], 0.008)[0]) - 1)
    # every step within the UR5's speed limits
    steps = np.abs(np.diff(np.vstack([Q0, servo]), axis=0)) / 0.008
    assert np.all(steps <= robot.UR5().velocity_limits + 1e-9)


def test_urscript_waypoint_modes():
    spline = traj.cubic_spline([0.0, 1.0, 2.5, 3.0], np.vstack([Q0, (Q0 + Q1) / 2, Q1, Q1 + 0.1]))
    lines = parse_script(export.to_urscript(spline, mode="movej", blend_radius=0.02))
    moves = [v for k, v, a in lines if k == "movej"][1:]
    np.testing.assert_allclose(moves, np.vstack([(Q0 + Q1) / 2, Q1, Q1 + 0.1]), atol=1e-9)
    ur5 = robot.UR5()
    text = export.to_urscript(spline, mode="movel", robot=ur5)
    poses = [v for k, v, _ in parse_script(text) if k == "movel"]
    T = ur5.fk(Q1 + 0.1)
    np.testing.assert_allclose(poses[-1][:3], T[:3, 3], atol=1e-9)
    np.testing.assert_allclose(rvc.geometry.rotation_from_axis_angle(poses[-1][3:]), T[:3, :3], atol=1e-8)


def test_bad_input_is_refused_before_anything_is_written(tmp_path):
    fast = traj.polynomial(Q0, Q0 + [0, 0, 0, 0, 0, 3.0], duration=0.5, order=5)  # 11 rad/s on wrist 3
    with pytest.raises(rvc.InvalidInputError, match=r"joint 5 \(wrist_3_joint\).*velocity limit 3.14"):
        export.to_urscript(fast)
    narrow = robot.UR5(joint_limits=np.tile([-1.0, 1.0], (6, 1)))
    with pytest.raises(rvc.InvalidInputError, match=r"at t=0.0000 s joint 1 \(shoulder_lift_joint\).*outside"):
        export.to_urscript(MOVE, robot=narrow)
    for dt in (0.0, -1.0, np.nan, np.inf):
        with pytest.raises(rvc.InvalidInputError, match="dt"):
            export.to_urscript(MOVE, dt=dt)
        with pytest.raises(rvc.InvalidInputError, match="dt"):
            export.to_joint_trajectory_msg(MOVE, robot.UR5().joint_names, dt)
        with pytest.raises(rvc.InvalidInputError, match="dt"):
            export.to_csv(MOVE, tmp_path / "x.csv", dt=dt)
    with pytest.raises(rvc.InvalidInputError, match="5 joint names for a trajectory of 6"):
        export.to_joint_trajectory_msg(MOVE, ["a", "b", "c", "d", "e"], 0.1)
    with pytest.raises(rvc.InvalidInputError, match="does not exist"):
        export.to_csv(MOVE, tmp_path / "no" / "x.csv")
    with pytest.raises(rvc.InvalidInputError, match="not writable"):
        export.to_csv(MOVE, tmp_path)
    with pytest.raises(rvc.InvalidInputError, match="7 joints for a 6-joint"):
        export.to_urscript(traj.polynomial(np.zeros(7), np.ones(7), duration=1.0))
    with pytest.raises(rvc.InvalidInputError, match="not a Trajectory, GripperAction or Wait"):
        export.to_urscript([MOVE, "open"])
    with pytest.raises(rvc.InvalidInputError, match="mode"):
        export.to_urscript(MOVE, mode="speedj")
    with pytest.raises(rvc.InvalidInputError, match="lookahead_time"):
        export.to_urscript(MOVE, lookahead_time=1.0)
    assert list(tmp_path.iterdir()) == []  # nothing was written


def test_message_definitions_resolve_every_type():
    for name in (
        "sensor_msgs/msg/JointState",
        "tf2_msgs/msg/TFMessage",
        "visualization_msgs/msg/MarkerArray",
        "sensor_msgs/msg/CameraInfo",
        "trajectory_msgs/msg/JointTrajectory",
    ):
        text = ros2.definition(name)
        defined = {line[5:] for line in text.splitlines() if line.startswith("MSG: ")}
        used = {
            w.split("[")[0]
            for line in text.splitlines()
            if line and not line.startswith(("=", "MSG"))
            for w in line.split()[:1]
            if "/" in w
        }
        assert used <= defined, (name, used - defined)
    with pytest.raises(rvc.InvalidInputError, match="no ROS 2 message"):
        ros2.definition("std_msgs/msg/String")


def test_moves_must_join_and_the_last_step_is_never_a_sliver():
    with pytest.raises(rvc.InvalidInputError, match=r"item 1 starts .* from where item 0 ends"):
        export.to_urscript([MOVE, traj.polynomial(Q0, Q1, duration=1.0)])
    for duration in (1.0, 1.0 + 1e-7, 1.004, 1.0041, 0.003):
        t, q, _, _ = export.samples(traj.polynomial(Q0, Q1, duration=duration), 0.008)
        assert t[-1] == duration and t[0] == 0
        steps = np.diff(t)
        assert np.all(steps[:-1] == pytest.approx(0.008)) and (
            0.004 - 1e-12 <= steps[-1] <= 0.012 + 1e-12 or len(t) == 2
        )


def test_movel_poses_are_in_the_robot_base_frame():
    base = np.eye(4)
    base[:3, 3] = [1.0, 2.0, 0.5]
    ur5 = robot.UR5(base=base)
    poses = [v for k, v, _ in parse_script(export.to_urscript(MOVE, mode="movel", robot=ur5)) if k == "movel"]
    np.testing.assert_allclose(poses[-1][:3], robot.UR5().fk(Q1)[:3, 3], atol=1e-9)
