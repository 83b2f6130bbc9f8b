"""The files a run writes: run.mcap read back with the mcap reader and the ROS 2 decoder,
and program.script replayed in the simulated cell."""

import csv
import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from rvc import robot, traj
from rvc.tasks import cell, outputs, run_log
from rvc.tasks import pick_and_place as pp


@cache
def written(tmp: str):
    r = pp.run(pp.TaskConfig(seed=0, animation_period=0.0))
    return r, outputs.write(r, tmp, animation=False)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return written(str(tmp_path_factory.mktemp("run")))


def read_mcap(path):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(path, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        channels = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()}
        messages = {}
        for _schema, channel, message, ros in reader.iter_decoded_messages():
            messages.setdefault(channel.topic, []).append((message.log_time, ros))
    return channels, messages


def compose(transforms, parent, child):
    """parent -> child through the tree of TransformStamped messages."""
    by_child = {t.child_frame_id: t for t in transforms}
    T, frame = np.eye(4), child
    while frame != parent:
        ts = by_child[frame]
        q, p = ts.transform.rotation, ts.transform.translation
        M = np.eye(4)
        M[:3, :3] = robot_geometry_matrix(q.w, q.x, q.y, q.z)
        M[:3, 3] = [p.x, p.y, p.z]
        T, frame = M @ T, ts.header.frame_id
    return T


def robot_geometry_matrix(w, x, y, z):
    from rvc.geometry import matrix_from_quat

    return matrix_from_quat([w, x, y, z])


@pytest.mark.slow
def test_mcap_has_every_topic_at_its_rate_and_agrees_with_the_csv_and_fk(run):
    r, paths = run
    channels, msgs = read_mcap(paths["mcap"])
    assert channels == run_log.TOPICS
    # /joint_states: every control step of the run, 2 ms apart
    js = msgs["/joint_states"]
    assert len(js) == len(r.log["t"])
    times = np.array([t for t, _ in js]) * 1e-9
    np.testing.assert_allclose(np.diff(times), 0.002, atol=1e-9)
    Q = np.array([m.position for _, m in js])
    assert list(js[0][1].name) == robot.UR5().joint_names
    with open(paths["trajectory"], newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0][0] == "t [s]" and rows[0][1] == "shoulder_pan_joint [rad]" and rows[0][7].endswith("[rad/s]")
    table = np.array(rows[1:], dtype=float)
    np.testing.assert_array_equal(table[:, 1:7], Q[::5])  # the CSV every 10 ms, the same numbers
    np.testing.assert_allclose(table[:, 0], times[::5], atol=1e-9)
    # /tf: world -> tool equals FK of the joint state at the same time
    ur5 = robot.UR5(tool=cell.tcp_tool())
    by_time = {t: m for t, m in js}
    tf = msgs["/tf"]
    assert len(tf) >= len(js) // 10
    for t, m in tf[:: max(1, len(tf) // 25)]:
        q = np.array(by_time[t].position)
        np.testing.assert_allclose(compose(m.transforms, "world", "tool"), ur5.fk(q), atol=1e-9)
        names = {x.child_frame_id for x in m.transforms}
        assert {"base", "link1", "flange", "tool", "wrist_camera", "cube0", "cube3"} <= names
    # a wrist image and its camera info per scan frame; markers; every move's plan
    images = msgs["/wrist_camera/image/compressed"]
    assert len(images) == len(r.frames) == len(msgs["/wrist_camera/camera_info"])
    assert images[0][1].format == "jpeg" and bytes(images[0][1].data[:2]) == b"\xff\xd8"
    info = msgs["/wrist_camera/camera_info"][0][1]
    K = cell.wrist_intrinsics()
    np.testing.assert_allclose(info.k, [K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1])
    ns = {mk.ns for _, m in msgs["/markers"] for mk in m.markers}
    assert {"cubes", "destinations", "detections", "labels"} <= ns
    moves = [item for _, item in r.program if isinstance(item, traj.Trajectory)]
    plans = msgs["/planned_trajectory"]
    assert len(plans) == len(moves)
    np.testing.assert_allclose(plans[0][1].points[-1].positions, moves[0](moves[0].t1), atol=1e-12)


def parse_program(text):
    steps = []
    for line in text.splitlines():
        line = line.strip()
        if m := re.match(r"servoj\(\[([^\]]*)\], t=([\d.e-]+)", line):
            steps.append(("servoj", np.array([float(v) for v in m.group(1).split(",")]), float(m.group(2))))
        elif m := re.match(r"movej\(\[([^\]]*)\]", line):
            steps.append(("movej", np.array([float(v) for v in m.group(1).split(",")]), 0.0))
        elif m := re.match(r"rvc_gripper\((True|False)\)", line):
            steps.append(("gripper", m.group(1) == "True", 0.0))
        elif m := re.match(r"sleep\(([\d.e-]+)\)", line):
            steps.append(("sleep", None, float(m.group(1))))
    return steps


@pytest.mark.slow
def test_program_replayed_in_the_cell_places_every_cube_as_the_run_did(run):
    """servoj targets fed to the position actuators at dt (linear in between), gripper calls
    and sleeps as holds: the cubes end within 2 mm of where the run left them."""
    r, paths = run
    steps = parse_program(Path(paths["program"]).read_text())
    vmax = robot.UR5().velocity_limits
    config = pp.TaskConfig(seed=0, animation_period=0.0)
    sim = pp.Simulation(r.layout, config, robot.UR5(tool=cell.tcp_tool()))
    sim.set_configuration(r.q_start)
    q = r.q_start.copy()
    worst = 0.0
    for kind, value, t in steps:
        if kind == "movej":
            assert np.abs(value - q).max() < 1e-6  # the program starts where the cell does
        elif kind == "servoj":
            n = max(1, int(round(t / sim.dt)))
            qd = (value - q) / t
            worst = max(worst, float((np.abs(qd) / vmax).max()))
            for k in range(1, n + 1):
                sim._step(q + (value - q) * k / n, qd)
            q = value
        elif kind == "gripper":
            sim.gripper = 0.0 if value else cell.FINGER_TRAVEL
        else:
            sim.hold(t, q)
    assert worst <= 1.0  # no servoj step beyond a joint's speed limit
    for c in r.cubes:
        pos, _ = sim.cube_pose(c.id)
        final = np.array([c.final_pose[k] for k in ("x", "y", "z")])
        assert np.linalg.norm(pos - final) < 2e-3, (c.id, np.linalg.norm(pos - final))
