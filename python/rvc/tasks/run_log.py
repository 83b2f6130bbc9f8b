"""The run of the cell as an MCAP file of ROS 2 (CDR) messages, which Foxglove opens as it is:

- ``/joint_states`` (sensor_msgs/msg/JointState): every control step (500 Hz), positions and
  velocities of the arm's joints;
- ``/tf`` (tf2_msgs/msg/TFMessage) at 50 Hz: world -> base -> every link -> flange -> tool
  -> wrist_camera (OpenCV optical axes), and world -> cube0 ... cube3;
- ``/wrist_camera/image/compressed`` (sensor_msgs/msg/CompressedImage, JPEG) and
  ``/wrist_camera/camera_info`` (sensor_msgs/msg/CameraInfo) for every scan frame;
- ``/markers`` (visualization_msgs/msg/MarkerArray): the cubes (on their frames), the
  destinations, and after the scan the fused detections and their labels;
- ``/planned_trajectory`` (trajectory_msgs/msg/JointTrajectory): every move as planned,
  published when it starts.

Log and publish times are the simulation's clock (ns from 0).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from rvc import traj
from rvc.geometry import matrix_from_quat, quat_from_matrix, rot_z, transform
from rvc.robot import ros2
from rvc.robot.export import to_joint_trajectory_msg
from rvc.tasks import cell as _cell

TOPICS = {
    "/joint_states": "sensor_msgs/msg/JointState",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/wrist_camera/image/compressed": "sensor_msgs/msg/CompressedImage",
    "/wrist_camera/camera_info": "sensor_msgs/msg/CameraInfo",
    "/markers": "visualization_msgs/msg/MarkerArray",
    "/planned_trajectory": "trajectory_msgs/msg/JointTrajectory",
}
COLOURS = {0: (0.9, 0.3, 0.3), 1: (0.3, 0.75, 0.35), 2: (0.3, 0.45, 0.9), 3: (0.95, 0.75, 0.2)}


def _ns(t: float) -> int:
    return int(round(t * 1e9))


def _marker(ns: str, mid: int, kind: int, frame: str, t: float, T: np.ndarray, scale, rgba, text: str = "") -> dict:
    w, x, y, z = quat_from_matrix(T[:3, :3])
    empty_image = {"header": ros2.header(0.0), "format": "", "data": b""}
    return {
        "header": ros2.header(t, frame),
        "ns": ns,
        "id": mid,
        "type": kind,
        "action": 0,
        "pose": {
            "position": {"x": float(T[0, 3]), "y": float(T[1, 3]), "z": float(T[2, 3])},
            "orientation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)},
        },
        "scale": {"x": float(scale[0]), "y": float(scale[1]), "z": float(scale[2])},
        "color": {"r": float(rgba[0]), "g": float(rgba[1]), "b": float(rgba[2]), "a": float(rgba[3])},
        "lifetime": ros2.duration(0.0),
        "frame_locked": frame.startswith("cube"),
        "points": [],
        "colors": [],
        "texture_resource": "",
        "texture": empty_image,
        "uv_coordinates": [],
        "text": text,
        "mesh_resource": "",
        "mesh_file": {"filename": "", "data": b""},
        "mesh_use_embedded_materials": False,
    }


def _scene_markers(result, t: float) -> dict:
    """The cubes (drawn on their own frames) and the destination pads."""
    s = _cell.CUBE_SIZE
    markers = []
    for i in _cell.CUBE_IDS:
        markers.append(_marker("cubes", i, 1, f"cube{i}", t, np.eye(4), (s, s, s), (*COLOURS[i], 1.0)))
        markers.append(
            _marker(
                "labels", i, 9, f"cube{i}", t, transform(None, [0, 0, 0.05]), (0, 0, 0.025), (0, 0, 0, 1), f"cube {i}"
            )
        )
    for i, (x, y, yaw) in result.layout.destinations.items():
        T = transform(rot_z(yaw), [x, y, 0.0005])
        side = _cell.MARKER_SIDE_DEST * 1.5
        markers.append(_marker("destinations", i, 1, "world", t, T, (side, side, 0.001), (0.2, 0.2, 0.2, 0.8)))
    return {"markers": markers}


def _detection_markers(result, t: float) -> dict:
    markers = []
    for i, f in sorted(result.fused.items()):
        T = transform(rot_z(f["yaw"]), [f["x"], f["y"], f["z"]])
        markers.append(_marker("detections", i, 0, "world", t, T, (0.04, 0.006, 0.006), (1.0, 0.5, 0.0, 1.0)))
        markers.append(
            _marker(
                "detections",
                100 + i,
                9,
                "world",
                t,
                transform(None, [f["x"], f["y"], f["z"] + 0.03]),
                (0, 0, 0.02),
                (1.0, 0.5, 0.0, 1.0),
                f"marker {i} ({f['count']} views)",
            )
        )
    return {"markers": markers}


def _tf(arm, q: np.ndarray, cubes: np.ndarray | None, t: float) -> dict:
    frames = arm.fk_all(q)
    names = ["base"] + [f"link{i}" for i in range(1, arm.dof)] + ["flange"]
    out = [ros2.transform_stamped(frames[0], "world", "base", t)]
    for k in range(1, len(frames)):
        out.append(ros2.transform_stamped(np.linalg.inv(frames[k - 1]) @ frames[k], names[k - 1], names[k], t))
    out.append(ros2.transform_stamped(arm.tool, "flange", "tool", t))
    out.append(ros2.transform_stamped(_cell.camera_in_tcp(), "tool", "wrist_camera", t))
    if cubes is not None:
        for i, c in zip(_cell.CUBE_IDS, cubes):
            out.append(ros2.transform_stamped(transform(matrix_from_quat(c[3:]), c[:3]), "world", f"cube{i}", t))
    return {"transforms": out}


def _camera_info(t: float) -> dict:
    K = _cell.wrist_intrinsics()
    w, h = _cell.WRIST_CAMERA["width"], _cell.WRIST_CAMERA["height"]
    k = [K.fx, 0.0, K.cx, 0.0, K.fy, K.cy, 0.0, 0.0, 1.0]
    return {
        "header": ros2.header(t, "wrist_camera"),
        "height": h,
        "width": w,
        "distortion_model": "plumb_bob",
        "d": [0.0] * 5,
        "k": k,
        "r": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        "p": [K.fx, 0.0, K.cx, 0.0, 0.0, K.fy, K.cy, 0.0, 0.0, 0.0, 1.0, 0.0],
        "binning_x": 0,
        "binning_y": 0,
        "roi": {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0, "do_rectify": False},
    }


def write(result, path, arm, *, tf_rate_divider: int = 10, trajectory_dt: float = 0.02) -> Path:
    """Write the run `result` of `arm` (its TCP tool set) to the MCAP file `path`."""
    from mcap_ros2.writer import Writer
    from PIL import Image

    path = Path(path)
    log = result.log
    t, Q, Qd = log["t"], log["q"], log["qd"]
    with open(path, "wb") as fh:
        writer = Writer(fh)
        schema = {topic: writer.register_msgdef(name, ros2.definition(name)) for topic, name in TOPICS.items()}

        def put(topic: str, message: dict, time: float) -> None:
            writer.write_message(topic, schema[topic], message, log_time=_ns(time), publish_time=_ns(time))

        put("/markers", _scene_markers(result, 0.0), 0.0)
        items = sorted(
            [(ts, 0, k) for k, ts in enumerate(t)]
            + [(ts, 1, k) for k, (ts, _, _) in enumerate(result.frames)]
            + [(ts, 2, k) for k, (ts, _) in enumerate(result.program)]
        )
        cubes_t = log["cubes_t"]
        scan_end = max((ts for ts, _, _ in result.frames), default=None)
        sent_detections = False
        names = list(arm.joint_names)
        for ts, kind, k in items:
            if kind == 0:
                put(
                    "/joint_states",
                    {
                        "header": ros2.header(ts),
                        "name": names,
                        "position": Q[k].tolist(),
                        "velocity": Qd[k].tolist(),
                        "effort": [],
                    },
                    ts,
                )
                if k % tf_rate_divider == 0:
                    c = int(np.clip(np.searchsorted(cubes_t, ts, side="right") - 1, 0, len(cubes_t) - 1))
                    put("/tf", _tf(arm, Q[k], log["cubes"][c] if len(cubes_t) else None, ts), ts)
                if scan_end is not None and not sent_detections and ts > scan_end:
                    put("/markers", _detection_markers(result, ts), ts)
                    sent_detections = True
            elif kind == 1:
                _, img, _ = result.frames[k]
                buf = io.BytesIO()
                Image.fromarray(img).save(buf, format="JPEG", quality=90)
                put(
                    "/wrist_camera/image/compressed",
                    {"header": ros2.header(ts, "wrist_camera"), "format": "jpeg", "data": buf.getvalue()},
                    ts,
                )
                put("/wrist_camera/camera_info", _camera_info(ts), ts)
            else:
                _, item = result.program[k]
                if isinstance(item, traj.Trajectory):
                    msg = to_joint_trajectory_msg(item, names, trajectory_dt, frame_id="base", stamp=ts)
                    put("/planned_trajectory", msg, ts)
        writer.finish()
    return path
