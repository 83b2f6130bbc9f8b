"""The robot cell as a MuJoCo model built by our own code: a table, a UR5 whose kinematic
chain is exactly rvc.robot.UR5's DH table, a parallel two-finger gripper with a TCP and a
wrist camera, four cubes with ArUco markers on top and four destination markers.

World frame = the UR5 base frame, its origin on the table top (z = 0). Every arm body is
gravity-compensated; the joints are driven by position actuators (a PD loop in MuJoCo),
the fingers by position actuators with a force limit, so grasps hold by contact and
friction alone.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass, field

import numpy as np

from rvc import robot as _robot
from rvc import vision
from rvc._repr import short_repr
from rvc.geometry import quat_from_matrix, rot_x, rot_y, rot_z

# Headless rendering: MuJoCo's EGL backend on Mesa (software rasterisation when there is no
# GPU). Set before mujoco is first imported; a caller's own choice wins.
os.environ.setdefault("MUJOCO_GL", "egl")

TOOL_LENGTH = 0.16  # m, flange to TCP (between the finger pads)
FINGER_TRAVEL = 0.05  # m, each finger's slide range
PAD_HALF = (0.012, 0.005, 0.022)  # finger pad half sizes (x, y across the gap, z)
CUBE_SIZE = 0.045  # m
CUBE_MASS = 0.08  # kg
MARKER_SIDE_CUBE = 0.034  # m, printed marker (black border included) on each cube's top
MARKER_SIDE_DEST = 0.05  # m, destination markers on the table
DICTIONARY = "4X4_50"
CUBE_IDS = (0, 1, 2, 3)
DEST_IDS = (10, 11, 12, 13)
# Wrist camera: offset from the flange (m) and tilted outwards about the flange's y axis,
# so that the fingers stay out of its view.
WRIST_CAMERA = {"width": 640, "height": 480, "fovy_deg": 58.0, "offset": (0.085, 0.0, 0.06), "tilt_deg": 18.0}
LINK_MASSES = (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879)


@short_repr
@dataclass
class CellLayout:
    """Seeded initial poses: cube and destination (x, y, yaw) on the table."""

    seed: int
    cubes: dict[int, tuple[float, float, float]]
    destinations: dict[int, tuple[float, float, float]]
    pairs: dict[int, int]  # cube id -> destination id
    extra: dict[str, object] = field(default_factory=dict)


def random_layout(
    seed: int, *, region=((0.28, 0.62), (-0.40, 0.40)), min_separation: float = 0.12, min_radius: float = 0.3
) -> CellLayout:
    """Four cubes and four destinations at random, separated by `min_separation`, within
    `region` ((x range), (y range)) and at least `min_radius` from the robot base."""
    rng = np.random.default_rng(seed)
    placed: list[np.ndarray] = []
    poses = []
    while len(poses) < 8:
        p = np.array([rng.uniform(*region[0]), rng.uniform(*region[1])])
        if np.linalg.norm(p) < min_radius or any(np.linalg.norm(p - q) < min_separation for q in placed):
            continue
        placed.append(p)
        poses.append((float(p[0]), float(p[1]), float(rng.uniform(-np.pi, np.pi))))
    cubes = dict(zip(CUBE_IDS, poses[:4]))
    dests = dict(zip(DEST_IDS, poses[4:]))
    return CellLayout(seed, cubes, dests, dict(zip(CUBE_IDS, DEST_IDS)))


def _png(image: np.ndarray) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(image).save(buf, format="PNG")
    return buf.getvalue()


def marker_texture(marker_id: int, side_px: int, margin: float) -> np.ndarray:
    """An RGB marker texture with a white quiet zone of `margin` (fraction of the marker side)."""
    m = vision.marker_image(marker_id, side_px, dictionary=DICTIONARY)
    pad = int(round(side_px * margin))
    m = np.pad(m, pad, constant_values=255)
    return np.stack([m] * 3, axis=-1)


def _quat(R: np.ndarray) -> str:
    """A rotation as MuJoCo's quat attribute (w x y z, the order of rvc.geometry)."""
    return " ".join(f"{v:.12g}" for v in quat_from_matrix(R))


def _arm_xml(ur5) -> str:
    """Nested bodies along the DH chain: body k rotates with q_k about its z axis (DH frame
    k - 1); its child sits at (a_k, 0, d_k) turned by alpha_k about x."""
    dh = ur5.dh
    radii = (0.06, 0.05, 0.04, 0.035, 0.035, 0.035)
    open_tags = []
    for k in range(6):
        a, alpha, d, _ = dh[k]
        geoms = [
            f'<geom type="cylinder" size="{radii[k]} 0.06" rgba="0.35 0.55 0.8 1" '
            f'contype="0" conaffinity="0" mass="{LINK_MASSES[k] * 0.3:.4g}"/>'
        ]
        if abs(a) > 1e-9 or abs(d) > 1e-9:
            geoms.append(
                f'<geom type="capsule" fromto="0 0 0 {a:.12g} 0 {d:.12g}" size="{radii[k] * 0.8:.4g}" '
                f'rgba="0.75 0.78 0.8 1" contype="0" conaffinity="0" mass="{LINK_MASSES[k] * 0.7:.4g}"/>'
            )
        open_tags.append(
            f'<body name="link{k + 1}" gravcomp="1">'
            f'<joint name="j{k + 1}" type="hinge" axis="0 0 1" range="-6.2832 6.2832" armature="0.05" damping="3"/>'
            + "".join(geoms)
            + f'<body name="frame{k + 1}" pos="{a:.12g} 0 {d:.12g}" quat="{_quat(rot_x(alpha))}" gravcomp="1">'
        )
    return "".join(open_tags), "</body></body>" * 6


def _wrist_camera_quat() -> str:
    """MuJoCo camera orientation: its frame is OpenCV's turned by pi about x (it looks along
    -z with image y up)."""
    return _quat(rot_y(np.radians(WRIST_CAMERA["tilt_deg"])) @ np.diag([1.0, -1.0, -1.0]))


def _gripper_xml() -> str:
    cam = WRIST_CAMERA
    px, py, pz = PAD_HALF
    gap0 = FINGER_TRAVEL + py  # pad centre offset from the axis when open
    finger = (
        '<body name="finger_{s}" pos="0 {y:.6g} {z:.6g}" gravcomp="1">'
        '<joint name="finger_{s}" type="slide" axis="0 {ax} 0" range="0 {travel}" damping="2" armature="0.01"/>'
        '<geom name="pad_{s}" type="box" size="{px} {py} {pz}" rgba="0.2 0.2 0.2 1" mass="0.05" '
        'friction="1.5 0.02 0.002" condim="4" solref="0.004 1"/>'
        '<geom type="box" pos="0 {yb:.6g} 0.03" size="{px} 0.006 0.035" rgba="0.3 0.3 0.3 1" mass="0.02" '
        'contype="0" conaffinity="0"/>'
        "</body>"
    )
    return (
        '<body name="gripper" gravcomp="1">'
        '<geom type="cylinder" pos="0 0 0.02" size="0.04 0.02" rgba="0.25 0.25 0.28 1" mass="0.3" '
        'contype="0" conaffinity="0"/>'
        f'<geom type="box" pos="0 0 {TOOL_LENGTH - 0.085:.6g}" size="0.02 0.075 0.01" rgba="0.25 0.25 0.28 1" '
        'mass="0.2" contype="0" conaffinity="0"/>'
        f'<site name="tcp" pos="0 0 {TOOL_LENGTH}" size="0.004" rgba="1 0 0 1"/>'
        f'<camera name="wrist" pos="{cam["offset"][0]} {cam["offset"][1]} {cam["offset"][2]}" '
        f'quat="{_wrist_camera_quat()}" fovy="{cam["fovy_deg"]}"/>'
        f'<geom type="box" pos="{cam["offset"][0]} {cam["offset"][1]} {cam["offset"][2] - 0.012}" '
        'size="0.018 0.018 0.012" rgba="0.1 0.1 0.1 1" mass="0.05" contype="0" conaffinity="0"/>'
        + finger.format(s="left", y=gap0, z=TOOL_LENGTH, ax=-1, travel=FINGER_TRAVEL, px=px, py=py, pz=pz, yb=0.0)
        + finger.format(s="right", y=-gap0, z=TOOL_LENGTH, ax=1, travel=FINGER_TRAVEL, px=px, py=py, pz=pz, yb=0.0)
        + "</body>"
    )


def build_model_xml(layout: CellLayout, ur5=None) -> tuple[str, dict[str, bytes]]:
    """The MJCF text and its texture assets for `layout`."""
    ur5 = ur5 or _robot.UR5()
    assets: dict[str, bytes] = {}
    materials = []
    cube_pad = int(round(120 * (0.98 * CUBE_SIZE / MARKER_SIDE_CUBE - 1) / 2))
    # The marker plate's half side, so that the printed marker is exactly MARKER_SIDE_CUBE.
    plate = MARKER_SIDE_CUBE / 2 * (120 + 2 * cube_pad) / 120
    for i in CUBE_IDS:
        assets[f"marker{i}.png"] = _png(marker_texture(i, 120, cube_pad / 120))
    for i in DEST_IDS:
        assets[f"marker{i}.png"] = _png(marker_texture(i, 120, 0.25))
    for name in assets:
        stem = name[:-4]
        materials.append(f'<texture name="{stem}" type="2d" file="{name}"/><material name="{stem}" texture="{stem}"/>')
    bodies = []
    colours = {0: "0.9 0.3 0.3 1", 1: "0.3 0.75 0.35 1", 2: "0.3 0.45 0.9 1", 3: "0.95 0.75 0.2 1"}
    h = CUBE_SIZE / 2
    for i, (x, y, yaw) in layout.cubes.items():
        bodies.append(
            f'<body name="cube{i}" pos="{x:.6g} {y:.6g} {h + 1e-4:.6g}" quat="{_quat(rot_z(yaw))}">'
            "<freejoint/>"
            f'<geom name="cube{i}" type="box" size="{h} {h} {h}" rgba="{colours[i]}" mass="{CUBE_MASS}" '
            'friction="1.2 0.02 0.002" condim="4"/>'
            f'<geom type="box" pos="0 0 {h + 2e-4:.6g}" size="{plate:.6g} {plate:.6g} 0.0002" '
            f'material="marker{i}" contype="0" conaffinity="0" mass="0.0001"/>'
            "</body>"
        )
    for i, (x, y, yaw) in layout.destinations.items():
        s = MARKER_SIDE_DEST * 1.5 / 2
        bodies.append(
            f'<geom name="dest{i}" type="box" pos="{x:.6g} {y:.6g} 0.0002" quat="{_quat(rot_z(yaw))}" '
            f'size="{s:.6g} {s:.6g} 0.0002" material="marker{i}" contype="0" conaffinity="0"/>'
        )
    arm_open, arm_close = _arm_xml(ur5)
    actuators = "".join(
        f'<position name="a{k}" joint="j{k}" kp="4000" kv="80" ctrlrange="-6.2832 6.2832" forcerange="-300 300"/>'
        for k in range(1, 7)
    )
    actuators += (
        '<position name="finger_left" joint="finger_left" kp="400" kv="10" ctrlrange="0 0.05" '
        'forcerange="-12 12"/>'
        '<position name="finger_right" joint="finger_right" kp="400" kv="10" ctrlrange="0 0.05" '
        'forcerange="-12 12"/>'
    )
    xml = f"""<mujoco model="rvc cell">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="5"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="2048"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.8 0.76" rgb2="0.78 0.76 0.72" width="256"
             height="256"/>
    <material name="table" texture="grid" texrepeat="6 6"/>
    {"".join(materials)}
  </asset>
  <worldbody>
    <light pos="0.4 -0.6 1.8" dir="-0.2 0.3 -1" diffuse="0.7 0.7 0.7"/>
    <light pos="0.3 0.6 1.5" dir="0 -0.2 -1" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="table" type="box" pos="0.3 0 -0.025" size="0.65 0.7 0.025" material="table" friction="0.8 0.01 0.001"/>
    <geom type="cylinder" pos="0 0 0.0" size="0.075 0.005" rgba="0.3 0.3 0.3 1" contype="0" conaffinity="0"/>
    <camera name="overview" pos="1.35 -1.05 0.95" xyaxes="0.62 0.78 0 -0.33 0.27 0.9" fovy="45"/>
    {arm_open}{_gripper_xml()}{arm_close}
    {"".join(bodies)}
  </worldbody>
  <contact><exclude body1="finger_left" body2="finger_right"/></contact>
  <actuator>{actuators}</actuator>
</mujoco>"""
    return xml, assets


def load(layout: CellLayout):
    """(model, data) of the cell for `layout`."""
    import mujoco

    xml, assets = build_model_xml(layout)
    model = mujoco.MjModel.from_xml_string(xml, assets)
    return model, mujoco.MjData(model)


def wrist_intrinsics() -> vision.Intrinsics:
    """OpenCV intrinsics of the wrist camera (MuJoCo: square pixels, principal point at the
    image centre, vertical field of view fovy)."""
    w, h = WRIST_CAMERA["width"], WRIST_CAMERA["height"]
    f = (h / 2.0) / np.tan(np.radians(WRIST_CAMERA["fovy_deg"]) / 2.0)
    return vision.Intrinsics(f, f, (w - 1) / 2.0, (h - 1) / 2.0)


def tcp_tool() -> np.ndarray:
    """Flange-to-TCP transform (4, 4)."""
    T = np.eye(4)
    T[2, 3] = TOOL_LENGTH
    return T


def camera_in_tcp() -> np.ndarray:
    """TCP-to-camera transform (OpenCV axes: the camera looks along the TCP's z turned by
    the tilt about its y axis, image y along the TCP's y)."""
    T = np.eye(4)
    T[:3, :3] = rot_y(np.radians(WRIST_CAMERA["tilt_deg"]))
    T[:3, 3] = np.array(WRIST_CAMERA["offset"]) - [0.0, 0.0, TOOL_LENGTH]
    return T
