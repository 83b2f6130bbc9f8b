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

import rvc
from rvc import robot as _robot
from rvc import vision
from rvc._repr import short_repr
from rvc.geometry import quat_from_matrix, rot_y, rot_z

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
LINK_MASSES = (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879)  # the UR5's (kg), scaled with other arms
UR5_REACH = 0.81725  # m, |a2| + |a3| of the UR5


@short_repr
@dataclass
class CellLayout:
    """Seeded initial poses: cube and destination (x, y, yaw) on the table."""

    seed: int
    cubes: dict[int, tuple[float, float, float]]
    destinations: dict[int, tuple[float, float, float]]
    pairs: dict[int, int]  # cube id -> destination id
    extra: dict[str, object] = field(default_factory=dict)
    scale: float = 1.0  # the cell's size relative to the UR5's (the arm's reach over the UR5's)
    # boxes standing on the table: (x, y, half x, half y, height) in m
    obstacles: tuple[tuple[float, float, float, float, float], ...] = ()


def random_layout(
    seed: int,
    *,
    region=((0.28, 0.62), (-0.40, 0.40)),
    min_separation: float = 0.12,
    min_radius: float = 0.3,
    scale: float = 1.0,
    obstacles=(),
) -> CellLayout:
    """Four cubes and four destinations at random, separated by `min_separation`, within
    `region` ((x range), (y range)) and at least `min_radius` from the robot base, all
    lengths multiplied by `scale` (the separation by no less than 0.85: the cubes and the
    gripper keep their size). `obstacles` (boxes (x, y, half x, half y, height) on the
    table) are kept clear by half the separation."""
    if not (np.isfinite(scale) and 0.3 <= scale <= 3.0):
        raise rvc.InvalidInputError(f"scale={scale} must lie in [0.3, 3]")
    region = tuple(tuple(scale * v for v in r) for r in region)
    min_radius *= scale
    min_separation *= max(scale, 0.85)  # on small arms down to 0.85: the cubes keep their size
    rng = np.random.default_rng(seed)
    placed: list[np.ndarray] = []
    poses = []
    obstacles = tuple(tuple(float(v) for v in o) for o in obstacles)
    for _ in range(100_000):
        if len(poses) == 8:
            break
        p = np.array([rng.uniform(*region[0]), rng.uniform(*region[1])])
        if np.linalg.norm(p) < min_radius or any(np.linalg.norm(p - q) < min_separation for q in placed):
            continue
        if any(
            abs(p[0] - o[0]) < o[2] + min_separation / 2 and abs(p[1] - o[1]) < o[3] + min_separation / 2
            for o in obstacles
        ):
            continue
        placed.append(p)
        poses.append((float(p[0]), float(p[1]), float(rng.uniform(-np.pi, np.pi))))
    else:
        raise rvc.InvalidInputError(
            f"no layout of 8 objects {min_separation:.3g} m apart fits the region {region} (scale {scale:.3g})"
        )
    cubes = dict(zip(CUBE_IDS, poses[:4]))
    dests = dict(zip(DEST_IDS, poses[4:]))
    return CellLayout(seed, cubes, dests, dict(zip(CUBE_IDS, DEST_IDS)), scale=float(scale), obstacles=obstacles)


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


def reach(arm) -> float:
    """|a2| + |a3| of a UR arm: the length of its upper arm and forearm (m)."""
    return float(abs(arm.dh[1, 0] + arm.dh[2, 0]))


def scale_of(arm) -> float:
    """The cell's scale for `arm`: its reach over the UR5's, so that the table, the layout
    and the scan grow or shrink with the robot."""
    return reach(arm) / UR5_REACH


def _frame_quat(T: np.ndarray) -> str:
    return f'pos="{T[0, 3]:.12g} {T[1, 3]:.12g} {T[2, 3]:.12g}" quat="{_quat(T[:3, :3])}"'


def link_segments(arm) -> list[list[tuple[np.ndarray, np.ndarray]]]:
    """For each link k, the segments of its collision capsules in the frame of its body
    (the parent link's frame): from the joint's axis point to the link frame's origin, and
    from there to the next joint's axis point (all that moves with joint k)."""
    joints = arm.joints
    out = []
    for k, j in enumerate(joints):
        origin = j.tip[:3, 3]
        pts = [j.point, origin]
        if k + 1 < len(joints):
            pts.append(j.tip[:3, :3] @ joints[k + 1].point + origin)
        segs = [(a, b) for a, b in zip(pts[:-1], pts[1:]) if np.linalg.norm(b - a) > 1e-6]
        out.append(segs)
    return out


def link_radii(arm) -> list[float]:
    """Capsule radii of the links (m): the UR5's shoulder, upper arm and forearm, then the
    wrists, scaled with the arm's reach."""
    base = (0.06, 0.05, 0.04, 0.032, 0.032, 0.032)
    s = scale_of(arm)
    return [s * base[min(k, len(base) - 1)] for k in range(arm.dof)]


def _arm_xml(arm) -> tuple[str, str]:
    """Nested bodies along the chain: body link{k} turns with q_k about joint k's axis (in
    its parent's frame); its child frame{k} sits at the joint's link transform. Each link
    carries collision capsules along its segments."""
    s = scale_of(arm)
    radii = link_radii(arm)
    open_tags = []
    for k, (j, segs) in enumerate(zip(arm.joints, link_segments(arm))):
        a, b = j.point - 0.06 * s * j.axis, j.point + 0.06 * s * j.axis
        geoms = [
            f'<geom name="link{k + 1}_joint" type="cylinder" fromto="{a[0]:.9g} {a[1]:.9g} {a[2]:.9g} '
            f'{b[0]:.9g} {b[1]:.9g} {b[2]:.9g}" size="{radii[k] * 1.05:.4g}" rgba="0.35 0.55 0.8 1" '
            f'contype="0" conaffinity="0" mass="{LINK_MASSES[min(k, 5)] * 0.3 * s**2:.4g}"/>'
        ]
        for n, (p0, p1) in enumerate(segs):
            geoms.append(
                f'<geom name="link{k + 1}_{n}" type="capsule" fromto="{p0[0]:.9g} {p0[1]:.9g} {p0[2]:.9g} '
                f'{p1[0]:.9g} {p1[1]:.9g} {p1[2]:.9g}" size="{radii[k] * 0.8:.4g}" rgba="0.75 0.78 0.8 1" '
                f'mass="{LINK_MASSES[min(k, 5)] * 0.7 * s**2 / len(segs):.4g}"/>'
            )
        lo, hi = (np.clip(j.lower, -2 * np.pi, 2 * np.pi), np.clip(j.upper, -2 * np.pi, 2 * np.pi))
        kind = "slide" if j.type == "P" else "hinge"
        open_tags.append(
            f'<body name="link{k + 1}" gravcomp="1">'
            f'<joint name="j{k + 1}" type="{kind}" pos="{j.point[0]:.12g} {j.point[1]:.12g} {j.point[2]:.12g}" '
            f'axis="{j.axis[0]:.12g} {j.axis[1]:.12g} {j.axis[2]:.12g}" range="{lo:.6g} {hi:.6g}" '
            'armature="0.05" damping="3"/>'
            + "".join(geoms)
            + f'<body name="frame{k + 1}" {_frame_quat(j.tip)} gravcomp="1">'
        )
    return "".join(open_tags), "</body></body>" * arm.dof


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
        # the finger's back, from the pad up to the crossbar, set back from the pad's face
        '<geom name="finger_back_{s}" type="box" pos="0 {yb:.6g} -0.04" size="{px} 0.003 0.035" '
        'rgba="0.3 0.3 0.3 1" mass="0.02"/>'
        "</body>"
    )
    return (
        '<body name="gripper" gravcomp="1">'
        '<geom name="gripper_flange" type="cylinder" pos="0 0 0.02" size="0.04 0.02" rgba="0.25 0.25 0.28 1" '
        'mass="0.3"/>'
        f'<geom name="gripper_bar" type="box" pos="0 0 {TOOL_LENGTH - 0.085:.6g}" size="0.02 0.075 0.01" '
        'rgba="0.25 0.25 0.28 1" '
        'mass="0.2"/>'
        f'<site name="tcp" pos="0 0 {TOOL_LENGTH}" size="0.004" rgba="1 0 0 1"/>'
        f'<camera name="wrist" pos="{cam["offset"][0]} {cam["offset"][1]} {cam["offset"][2]}" '
        f'quat="{_wrist_camera_quat()}" fovy="{cam["fovy_deg"]}"/>'
        f'<geom name="wrist_camera" type="box" pos="{cam["offset"][0]} {cam["offset"][1]} {cam["offset"][2] - 0.012}" '
        'size="0.018 0.018 0.012" rgba="0.1 0.1 0.1 1" mass="0.05"/>'
        + finger.format(s="left", y=gap0, z=TOOL_LENGTH, ax=-1, travel=FINGER_TRAVEL, px=px, py=py, pz=pz, yb=0.002)
        + finger.format(s="right", y=-gap0, z=TOOL_LENGTH, ax=1, travel=FINGER_TRAVEL, px=px, py=py, pz=pz, yb=-0.002)
        + "</body>"
    )


def build_model_xml(layout: CellLayout, arm=None, exclude=()) -> tuple[str, dict[str, bytes]]:
    """The MJCF text and its texture assets for `layout` and `arm` (a UR preset; the UR5 by
    default). `exclude`: further (body, body) pairs whose contacts MuJoCo skips."""
    arm = arm or _robot.UR5()
    sc = layout.scale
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
    for k, (x, y, hx, hy, height) in enumerate(layout.obstacles):
        bodies.append(
            f'<geom name="obstacle{k}" type="box" pos="{x:.6g} {y:.6g} {height / 2:.6g}" '
            f'size="{hx:.6g} {hy:.6g} {height / 2:.6g}" rgba="0.55 0.35 0.25 1"/>'
        )
    arm_open, arm_close = _arm_xml(arm)
    actuators = "".join(
        f'<position name="a{k}" joint="j{k}" kp="{4000 * sc**2:.6g}" kv="{80 * sc**2:.6g}" ctrlrange="-6.2832 6.2832" '
        f'forcerange="{-300 * sc**3:.6g} {300 * sc**3:.6g}"/>'
        for k in range(1, arm.dof + 1)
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
    <geom name="table" type="box" pos="{0.3 * sc:.6g} 0 -0.025" size="{0.65 * sc:.6g} {0.7 * sc:.6g} 0.025"
          material="table" friction="0.8 0.01 0.001"/>
    <geom type="cylinder" pos="0 0 0.0" size="{0.075 * sc:.6g} 0.005" rgba="0.3 0.3 0.3 1" contype="0" conaffinity="0"/>
    <camera name="overview" pos="{1.35 * sc:.6g} {-1.05 * sc:.6g} {0.95 * sc:.6g}" xyaxes="0.62 0.78 0 -0.33 0.27 0.9"
            fovy="45"/>
    {arm_open}{_gripper_xml()}{arm_close}
    {"".join(bodies)}
  </worldbody>
  <contact>{"".join(f'<exclude body1="{a}" body2="{b}"/>' for a, b in fixed_exclusions(arm) + list(exclude))}</contact>
  <actuator>{actuators}</actuator>
</mujoco>"""
    return xml, assets


def fixed_exclusions(arm) -> list[tuple[str, str]]:
    """Body pairs that touch by construction: the first link and the table it stands on,
    neighbouring links (joined at their joint), the gripper and the last two links, the
    two fingers."""
    pairs = [("world", "link1")]
    pairs += [(f"link{k}", f"link{k + 1}") for k in range(1, arm.dof)]
    for g in ("gripper", "finger_left", "finger_right"):
        pairs += [(g, f"link{arm.dof}"), (g, f"link{arm.dof - 1}")]
    pairs.append(("finger_left", "finger_right"))
    return pairs


def load(layout: CellLayout, arm=None):
    """(model, data) of the cell for `layout` and `arm` (the UR5 by default). Arm link pairs
    found in contact in nearly every configuration (collision capsules that overlap where
    the real housings nest, as MoveIt's setup assistant finds them) are excluded from
    contact, once, by sampling."""
    import mujoco

    from rvc.tasks import collision

    arm = arm or _robot.UR5()
    xml, assets = build_model_xml(layout, arm)
    model = mujoco.MjModel.from_xml_string(xml, assets)
    always = collision.always_in_contact(model, arm)
    if always:
        xml, assets = build_model_xml(layout, arm, exclude=always)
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
