"""ArUco markers: generation, detection on rendered views, pose from the corners."""

import numpy as np
import pytest
import rvc
from rvc import vision
from rvc.geometry import look_at

K = vision.Intrinsics(600.0, 600.0, 319.5, 239.5)
SIDE = 0.05  # m, black border included


def marker_quad(marker_id, side=SIDE, margin=0.2):
    """A square of `side` * (1 + 2 margin) in the plane z = 0: the marker in a white frame."""
    img = vision.marker_image(marker_id, 120)
    pad = int(round(120 * margin))
    tex = np.pad(img, pad, constant_values=255)
    tex = np.stack([tex] * 3, axis=-1)
    h = side * (0.5 + margin)
    V = np.array([[-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0], [-h, -h, 0.0]])  # image top-left first
    F = np.array([[0, 1, 2], [0, 2, 3]])
    uv = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    return V, F, uv, tex


def test_marker_image_is_binary_with_a_black_border():
    m = vision.marker_image(3, 60)
    assert m.shape == (60, 60) and set(np.unique(m)) <= {0, 255}
    assert (m[:10] == 0).all() and (m[:, :10] == 0).all()  # one cell of 6 is the border
    assert not np.array_equal(m, vision.marker_image(4, 60))
    with pytest.raises(rvc.InvalidInputError, match="outside"):
        vision.marker_image(50, 60)
    with pytest.raises(rvc.InvalidInputError, match="unknown marker dictionary"):
        vision.marker_image(1, 60, dictionary="3X3")


@pytest.mark.parametrize("marker_id, tilt_deg, yaw_deg", [(0, 0.0, 10.0), (7, 25.0, -70.0), (42, 40.0, 160.0)])
def test_marker_pose_from_a_rendered_view(marker_id, tilt_deg, yaw_deg):
    V, F, uv, tex = marker_quad(marker_id)
    t, y = np.radians(tilt_deg), np.radians(yaw_deg)
    eye = 0.35 * np.array([np.sin(t) * np.cos(y), np.sin(t) * np.sin(y), np.cos(t)])
    up = (np.cos(y + 0.5), np.sin(y + 0.5), 0.0) if tilt_deg == 0 else (0, 0, 1)
    cam = vision.Pose.from_matrix(look_at(eye, [0.01, -0.005, 0.0], up=up))
    found = vision.render_mesh(
        V, F, K, cam, width=640, height=480, uv=uv, texture=tex, background=(90, 90, 90), ambient=1.0
    )
    img, _ = found.image, found.depth
    found = vision.detect_markers(img)
    ids, corners = found.ids, found.corners
    assert ids.tolist() == [marker_id]
    # The corners are where the marker's corners project.
    truth_px = vision.project(vision.marker_corners(SIDE), K, cam)
    assert np.abs(corners[0] - truth_px).max() < 0.5
    pose = vision.marker_pose(corners[0], SIDE, K)
    assert vision.rotation_error_deg(pose.R, cam.R) < 1.0
    assert np.linalg.norm(pose.t - cam.t) < 1e-3
    linear = vision.marker_pose(corners[0], SIDE, K, refine=False)
    assert vision.rotation_error_deg(linear.R, cam.R) < 3.0


def test_no_markers_and_bad_images():
    found = vision.detect_markers(np.full((100, 100), 200, np.uint8))
    ids, corners = found.ids, found.corners
    assert ids.shape == (0,) and corners.shape == (0, 4, 2)
    with pytest.raises(rvc.InvalidInputError, match="uint8"):
        vision.detect_markers(np.zeros((10, 10)))
