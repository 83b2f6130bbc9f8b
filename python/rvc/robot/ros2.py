"""ROS 2 message definitions and field helpers, without a ROS installation: the ``.msg``
texts (ROS 2 Humble's common_interfaces) that MCAP files carry as their schemas, and dicts in
the messages' exact field layout."""

from __future__ import annotations

import math

import numpy as np

from rvc.geometry import quat_from_matrix

__all__ = ["MESSAGES", "definition", "stamp", "duration", "header", "transform_stamped"]

_SEPARATOR = "=" * 80

# Each type's own fields; definition() appends its dependencies in the ROS 2 bag layout.
MESSAGES = {
    "builtin_interfaces/Time": "int32 sec\nuint32 nanosec",
    "builtin_interfaces/Duration": "int32 sec\nuint32 nanosec",
    "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id",
    "std_msgs/ColorRGBA": "float32 r\nfloat32 g\nfloat32 b\nfloat32 a",
    "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z",
    "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z",
    "geometry_msgs/Quaternion": "float64 x\nfloat64 y\nfloat64 z\nfloat64 w",
    "geometry_msgs/Pose": "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation",
    "geometry_msgs/Transform": "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation",
    "geometry_msgs/TransformStamped": (
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform"
    ),
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms",
    "sensor_msgs/JointState": (
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort"
    ),
    "sensor_msgs/CompressedImage": "std_msgs/Header header\nstring format\nuint8[] data",
    "sensor_msgs/RegionOfInterest": ("uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify"),
    "sensor_msgs/CameraInfo": (
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n"
        "float64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\n"
        "sensor_msgs/RegionOfInterest roi"
    ),
    "visualization_msgs/UVCoordinate": "float32 u\nfloat32 v",
    "visualization_msgs/MeshFile": "string filename\nuint8[] data",
    "visualization_msgs/Marker": (
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\n"
        "int32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\n"
        "int32 TRIANGLE_LIST=11\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
        "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n"
        "bool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n"
        "sensor_msgs/CompressedImage texture\nvisualization_msgs/UVCoordinate[] uv_coordinates\nstring text\n"
        "string mesh_resource\nvisualization_msgs/MeshFile mesh_file\nbool mesh_use_embedded_materials"
    ),
    "visualization_msgs/MarkerArray": "visualization_msgs/Marker[] markers",
    "trajectory_msgs/JointTrajectoryPoint": (
        "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\n"
        "builtin_interfaces/Duration time_from_start"
    ),
    "trajectory_msgs/JointTrajectory": (
        "std_msgs/Header header\nstring[] joint_names\ntrajectory_msgs/JointTrajectoryPoint[] points"
    ),
}


def _dependencies(name: str, seen: list[str]) -> None:
    for line in MESSAGES[name].splitlines():
        kind = line.split()[0].split("[")[0]
        if "/" in kind and kind not in seen:
            seen.append(kind)
            _dependencies(kind, seen)


def definition(name: str) -> str:
    """The full definition of `name` ("sensor_msgs/msg/JointState" or "sensor_msgs/JointState"):
    its fields, then each type it uses after a separator line and ``MSG: pkg/Type``."""
    key = name.replace("/msg/", "/")
    if key not in MESSAGES:
        import rvc

        raise rvc.InvalidInputError(f"no ROS 2 message definition for {name!r}")
    deps: list[str] = []
    _dependencies(key, deps)
    parts = [MESSAGES[key]] + [f"{_SEPARATOR}\nMSG: {d}\n{MESSAGES[d]}" for d in deps]
    return "\n".join(parts) + "\n"


def _sec_nanosec(t: float) -> dict[str, int]:
    ns = int(round(float(t) * 1e9))
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def stamp(t: float) -> dict[str, int]:
    """builtin_interfaces/Time of `t` seconds: sec, nanosec (rounded to the nanosecond)."""
    if not math.isfinite(t):
        import rvc

        raise rvc.InvalidInputError(f"time {t} is not finite")
    return _sec_nanosec(t)


def duration(t: float) -> dict[str, int]:
    """builtin_interfaces/Duration of `t` seconds."""
    return stamp(t)


def header(t: float, frame_id: str = "") -> dict:
    """std_msgs/Header."""
    return {"stamp": stamp(t), "frame_id": frame_id}


def transform_stamped(T: np.ndarray, parent: str, child: str, t: float) -> dict:
    """geometry_msgs/TransformStamped of the pose `T` (4x4) of `child` in `parent`."""
    w, x, y, z = quat_from_matrix(np.asarray(T)[:3, :3])
    p = np.asarray(T)[:3, 3]
    return {
        "header": header(t, parent),
        "child_frame_id": child,
        "transform": {
            "translation": {"x": float(p[0]), "y": float(p[1]), "z": float(p[2])},
            "rotation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)},
        },
    }
