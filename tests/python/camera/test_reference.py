"""The reference-model pipeline on views of the textured box rendered at known poses."""

from functools import cache

import numpy as np
import pytest
import rvc
from rvc import vision
from rvc.camera.reference import ReferenceModel, visible_points
from rvc.synthetic import models

W, H = 640, 480
K = vision.intrinsics_from_35mm(40.0, W, H)
BG = (40, 40, 40)


@cache
def box():
    return models.textured_box(subdivisions=4)


@cache
def reference_view():
    pose = models.orbit_poses(1, distance=0.5, elevation_deg=(30,), azimuth_range_deg=(-60, -60))[0]
    return models.render(box(), K, pose, W, H, background=BG)


@cache
def new_views():
    poses = models.orbit_poses(
        5, distance=0.45, elevation_deg=(15, 35, 50), azimuth_range_deg=(-95, -30), jitter_deg=4, seed=2
    )
    return [models.render(box(), K, p, W, H, background=BG) for p in poses]


def test_sift_matches_an_image_with_itself():
    img = reference_view().image
    f = vision.detect_sift(img)
    assert len(f.keypoints) > 200 and f.descriptors.shape == (len(f.keypoints), 128)
    found = vision.match_descriptors(f.descriptors, f.descriptors, ratio=1.0, cross_check=True)
    pairs, dist = found.pairs, found.distances
    same = pairs[:, 0] == pairs[:, 1]
    assert same.mean() > 0.95 and (dist[same] == 0).all()  # duplicates at one place may swap
    g = img[..., 1]
    grey = vision.detect_sift(g)
    rgb = vision.detect_sift(np.stack([g, g, g], axis=-1))  # RGB is converted to grey first
    np.testing.assert_array_equal(grey.keypoints, rgb.keypoints)


def test_reference_points_lie_on_the_model_and_under_their_keypoints():
    ref = reference_view()
    model = ReferenceModel.from_mesh(ref.image, K, ref.pose, box().vertices, box().faces)
    assert len(model) > 200
    uv = vision.project(model.points3d, K, ref.pose)
    assert np.abs(uv - model.keypoints).max() < 1e-3
    half = np.array([0.12, 0.09, 0.06])
    on_face = np.min(np.abs(np.abs(model.points3d) - half), axis=1)
    assert np.percentile(on_face, 99) < 1e-5


def test_visible_points_agree_with_the_mesh_z_buffer():
    ref = reference_view()
    dense = models.textured_box(subdivisions=200).vertices  # about a point per 1.7 pixels
    own = visible_points(dense, K, ref.pose, W, H)
    zbuf = visible_points(dense, K, ref.pose, W, H, depth=ref.depth)
    centre = ref.pose.center
    # A point on a face is visible iff the camera is outside that face's plane (convex box).
    half = np.array([0.12, 0.09, 0.06])
    axis = np.argmin(np.abs(np.abs(dense) - half), axis=1)
    sign = np.sign(dense[np.arange(len(dense)), axis])
    facing = sign * centre[axis] > half[axis]
    # Within the depth tolerance of a box edge visibility is ambiguous: 1 % (z-buffer of
    # the mesh) and 3 % (splatted points) of the distance, about 0.5 m.
    near_edge = np.sort(np.abs(np.abs(dense) - half), axis=1)[:, 1]
    assert (zbuf == facing)[near_edge > 5.5e-3].mean() > 0.999
    assert (own == facing)[near_edge > 16e-3].mean() > 0.995


@pytest.mark.parametrize("kind", ["mesh", "points"])
def test_rendered_views_are_located_within_1_degree_and_1_percent(kind):
    ref = reference_view()
    if kind == "mesh":
        model = ReferenceModel.from_mesh(ref.image, K, ref.pose, box().vertices, box().faces)
    else:  # a dense cloud, as a reconstruction gives
        cloud = models.textured_box(subdivisions=200).vertices
        model = ReferenceModel.from_points(ref.image, K, ref.pose, cloud, max_px=1.0)
    for view in new_views():
        loc = model.localize(view.image, seed=0)
        rot, dist = vision.pose_errors(loc.pose, view.pose)
        assert rot < 1.0 and dist < 0.01, (view.name, rot, dist)
        assert len(loc.inliers) >= 20
        err = vision.reprojection_error(loc.points3d[loc.inliers], loc.points2d[loc.inliers], K, loc.pose)
        assert err.max() <= 2.0 + 1e-9


def test_localize_rejects_an_image_without_the_object():
    ref = reference_view()
    model = ReferenceModel.from_mesh(ref.image, K, ref.pose, box().vertices, box().faces)
    rng = np.random.default_rng(0)
    noise = rng.integers(0, 255, (H, W, 3), dtype=np.uint8)
    with pytest.raises(rvc.InvalidInputError, match="match|agree"):
        model.localize(noise)
    with pytest.raises(rvc.InvalidInputError, match="uint8"):
        model.localize(noise.astype(float))
