"""The markers of the cell seen by the wrist camera: each detection located in the world by
Fiore's method on its corners and the plane it lies on, and the detections of a scan fused
into one pose per marker."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from rvc import vision
from rvc._repr import short_repr
from rvc.geometry import transform
from rvc.tasks import cell as _cell

# Heights of the marker planes: cube tops (cubes resting on the table) and the table.
MARKER_PLANES = {"cube": _cell.CUBE_SIZE + 4e-4, "destination": 4e-4}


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
