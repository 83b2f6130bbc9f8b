"""Synthetic RGB-D scenes: exact geometry, noise and dropout statistics, layouts in view."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rvc.synthetic import scenes

CLEAN = dict(noise=0.0, dropout=0.0, edge_dropout=0.0)
SEEDS = range(10)
KINDS = ("boxes", "book")


@pytest.fixture(scope="module")
def scene():
    return scenes.tabletop_scene(0)


@pytest.fixture(scope="module")
def clean(scene):
    return scenes.render(scene, **CLEAN)


def box_sdf(box, p_world):
    """Signed distance of world points (N, 3) to a box's surface, computed from its pose alone."""
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    q = np.abs((p_world - box.center) @ R) - box.size / 2
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
    inside = np.minimum(q.max(axis=1), 0.0)
    return outside + inside


def world_points(frame):
    cam = frame.scene.camera
    h, w = frame.depth.shape
    u, v = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    z = frame.depth.astype(float)
    pc = np.stack([(u - cam.cx) * z / cam.fx, (v - cam.cy) * z / cam.fy, z], axis=-1)
    R, t = cam.T_world_cam[:3, :3], cam.T_world_cam[:3, 3]
    return pc @ R.T + t


def edge_mask(z, jump=0.02):
    m = np.zeros(z.shape, dtype=bool)
    dv = np.abs(np.diff(z, axis=0)) > jump
    du = np.abs(np.diff(z, axis=1)) > jump
    m[1:] |= dv
    m[:-1] |= dv
    m[:, 1:] |= du
    m[:, :-1] |= du
    return m


# ----------------------------------------------------------------------------------------------- geometry


def test_box_corners_conventions():
    box = scenes.Box(center=(0.1, -0.2, 0.05), size=(0.2, 0.1, 0.1), yaw=0.3, color=(1.0, 0.0, 0.0))
    R = box.rotation()
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(R[:, 2], [0, 0, 1], atol=1e-12)
    top = box.top_corners()
    np.testing.assert_allclose(top, box.corners()[4:])
    np.testing.assert_allclose(top[0], box.center + R @ np.array([0.1, 0.05, 0.05]), atol=1e-12)
    np.testing.assert_allclose(top[:, 2], 0.1, atol=1e-12)
    np.testing.assert_allclose(box.corners()[:4, 2], 0.0, atol=1e-12)
    x, y = top[:, 0], top[:, 1]
    area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert area == pytest.approx(0.02, rel=1e-9), "counter-clockwise seen from +z"
    axis = box.main_axis()
    np.testing.assert_allclose(np.linalg.norm(axis), 1.0)
    np.testing.assert_allclose(abs(axis @ (top[0] - top[1])) / 0.2, 1.0, atol=1e-12)
    tall = scenes.Box(center=(0, 0, 0.05), size=(0.1, 0.3, 0.1), yaw=0.3, color=(0.0, 0.0, 1.0))
    np.testing.assert_allclose(tall.main_axis(), tall.rotation()[:, 1])


def test_look_at_projects_target_to_principal_point():
    cam = scenes.Camera.looking_at((0.4, -0.3, 0.8), (0.0, 0.0, 0.0))
    assert (cam.cx, cam.cy) == (319.5, 239.5)
    np.testing.assert_allclose(cam.K(), [[525, 0, 319.5], [0, 525, 239.5], [0, 0, 1]])
    np.testing.assert_allclose(cam.to_camera(np.array([0.4, -0.3, 0.8])), 0.0, atol=1e-12)
    pc = cam.to_camera(np.zeros(3))
    np.testing.assert_allclose(pc[:2], 0.0, atol=1e-12)
    assert pc[2] == pytest.approx(math.sqrt(0.4**2 + 0.3**2 + 0.8**2))
    np.testing.assert_allclose(cam.project(np.zeros(3)), [319.5, 239.5], atol=1e-9)
    assert cam.project(np.array([0.0, 0.0, 0.1]))[1] < 239.5, "world up appears upwards"
    R = cam.T_world_cam[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)
    with pytest.raises(ValueError):
        scenes.Camera.looking_at((0, 0, 1), (0, 0, 0))


def test_clean_backprojection_lies_on_the_labelled_surfaces(scene, clean):
    assert clean.valid.all() or (clean.labels[~clean.valid] == -1).all()
    p = world_points(clean)
    for i, box in enumerate(scene.boxes):
        mask = clean.labels == i + 1
        assert mask.sum() > 500
        d = box_sdf(box, p[mask])
        assert np.abs(d).max() < 1e-6
    table = clean.labels == 0
    pt = p[table]
    assert np.abs(box_sdf(scene.table_box(), pt)).max() < 1e-6
    w, h = scene.table_size
    top = (np.abs(pt[:, 0]) < w / 2 - 1e-3) & (np.abs(pt[:, 1]) < h / 2 - 1e-3)
    assert top.mean() > 0.99
    assert np.abs(pt[top, 2]).max() < 1e-6
    floor = (clean.labels == -1) & clean.valid
    np.testing.assert_allclose(p[floor, 2], scenes.FLOOR_Z, atol=1e-5)


def test_backproject_helper_matches_depth(clean):
    pc = scenes.backproject(clean.depth, clean.scene.camera)
    np.testing.assert_allclose(pc[..., 2], clean.depth)
    np.testing.assert_allclose(
        clean.scene.camera.to_world(pc)[clean.valid], world_points(clean)[clean.valid], atol=1e-9
    )


def test_depth_is_camera_z_not_ray_length(scene, clean):
    p = world_points(clean)
    ray = np.linalg.norm(p - scene.camera.position, axis=-1)
    corner = (slice(0, 20), slice(0, 20))
    assert np.all(ray[corner] > clean.depth[corner] * 1.05), "off-axis pixels: ray length exceeds z"


def test_normals_are_unit_and_top_faces_point_up(scene, clean):
    n = clean.normals
    np.testing.assert_allclose(np.linalg.norm(n[clean.labels >= 0], axis=-1), 1.0)
    for box in scene.boxes:
        uv = scene.camera.project(box.center + np.array([0, 0, box.size[2] / 2]))
        u, v = np.round(uv).astype(int)
        np.testing.assert_allclose(n[v, u], [0, 0, 1], atol=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_top_corners_project_onto_their_box(kind):
    for seed in range(3):
        scene = scenes.tabletop_scene(seed, kind=kind)
        frame = scenes.render(scene, **CLEAN)
        for i, box in enumerate(scene.boxes):
            top = box.top_corners()
            centre = top.mean(axis=0)
            for corner in top:
                offset = centre - corner
                inside = corner + offset * (0.006 / np.linalg.norm(offset[:2]))
                u, v = np.round(scene.camera.project(inside)).astype(int)
                assert frame.labels[v, u] == i + 1
                assert frame.normals[v, u, 2] == pytest.approx(1.0)


# ----------------------------------------------------------------------------------------------- noise


def test_determinism(scene):
    a = scenes.render(scene, seed=3)
    b = scenes.render(scene, seed=3)
    for name in ("rgb", "depth", "labels", "valid"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    c = scenes.render(scene, seed=4)
    assert not np.array_equal(a.depth, c.depth)
    assert not np.array_equal(a.rgb, c.rgb)
    assert not np.array_equal(a.valid, c.valid)
    np.testing.assert_array_equal(a.labels, c.labels)
    s1, s2 = scenes.tabletop_scene(5), scenes.tabletop_scene(5)
    for b1, b2 in zip(s1.boxes, s2.boxes):
        np.testing.assert_array_equal(b1.center, b2.center)
        assert b1.yaw == b2.yaw
    np.testing.assert_array_equal(s1.camera.T_world_cam, s2.camera.T_world_cam)
    s3 = scenes.tabletop_scene(6)
    assert not np.allclose(s1.boxes[0].center, s3.boxes[0].center)


def test_labels_unaffected_by_noise_and_dropout(scene, clean):
    noisy = scenes.render(scene, noise=5e-3, dropout=0.2, edge_dropout=1.0, seed=1)
    np.testing.assert_array_equal(noisy.labels, clean.labels)
    assert noisy.labels.dtype == np.int32
    assert noisy.depth.dtype == np.float32 and noisy.rgb.dtype == np.uint8


def test_depth_noise_follows_quadratic_model(scene, clean):
    noise = 2e-3
    noisy = scenes.render(scene, noise=noise, dropout=0.0, edge_dropout=0.0, seed=7)
    both = (clean.labels == 0) & noisy.valid & clean.valid
    z = clean.depth[both].astype(float)
    r = (noisy.depth[both].astype(float) - z) / z**2
    assert r.std() == pytest.approx(noise, rel=0.1)
    assert abs(r.mean()) < 0.05 * noise
    far = z > np.median(z)
    raw = noisy.depth[both].astype(float) - z
    assert raw[far].std() > raw[~far].std() * 1.05, "noise grows with depth"


def test_dropout_fraction(scene, clean):
    frame = scenes.render(scene, noise=0.0, dropout=0.05, edge_dropout=0.0, seed=2)
    lost = clean.valid & ~frame.valid
    assert lost.sum() / clean.valid.sum() == pytest.approx(0.05, abs=0.004)
    np.testing.assert_array_equal(frame.depth[frame.valid], clean.depth[frame.valid])
    assert np.all(frame.depth[~frame.valid] == 0)


def test_edge_dropout_hits_depth_discontinuities(scene, clean):
    edges = edge_mask(clean.depth.astype(float))
    assert edges.sum() > 1000
    frame = scenes.render(scene, noise=0.0, dropout=0.0, edge_dropout=1.0, seed=2)
    assert not frame.valid[edges].any()
    np.testing.assert_array_equal(frame.valid[~edges], clean.valid[~edges])
    half = scenes.render(scene, noise=0.0, dropout=0.0, edge_dropout=0.5, seed=2)
    assert (~half.valid[edges]).mean() == pytest.approx(0.5, abs=0.05)


def test_zmax_invalidates_far_pixels(scene, clean):
    zmax = float(np.max(clean.depth[clean.labels >= 0])) + 0.01
    frame = scenes.render(scene, zmax=zmax, **CLEAN)
    assert not frame.valid[clean.labels == -1].any()
    np.testing.assert_array_equal(frame.valid[clean.labels >= 0], True)
    assert frame.depth.max() <= zmax


def test_depth_mm(scene):
    frame = scenes.render(scene, seed=1)
    mm = frame.depth_mm()
    assert mm.dtype == np.uint16 and mm.shape == frame.depth.shape
    assert np.abs(mm[frame.valid] / 1000.0 - frame.depth[frame.valid]).max() <= 0.5e-3 + 1e-6
    assert np.all(mm[~frame.valid] == 0)
    np.testing.assert_array_equal(frame.valid, frame.depth > 0)


def test_colour_contrast_and_texture():
    scene = scenes.tabletop_scene(0, kind="book")
    frame = scenes.render(scene, light_gradient=0.0, **CLEAN)
    rgb = frame.rgb.astype(float) / 255
    table = np.median(rgb[frame.labels == 0], axis=0)
    top = (frame.labels == 1) & (frame.normals[..., 2] > 0.5)
    cover = np.median(rgb[top], axis=0)
    assert np.linalg.norm(table - cover) > 0.3
    dark = rgb[top].sum(axis=1) < 0.6 * cover.sum()
    assert 0.05 < dark.mean() < 0.5, "book-like text on the top face"
    plain = scenes.render(scenes.tabletop_scene(0), light_gradient=0.0, **CLEAN)
    for i in range(3):
        top = (plain.labels == i + 1) & (plain.normals[..., 2] > 0.5)
        c = plain.rgb[top].astype(float) / 255
        assert c.std(axis=0).max() < 0.03, "untextured tops are uniform"


def test_light_gradient_changes_illumination(scene):
    flat = scenes.render(scene, light_gradient=0.0, **CLEAN)
    ramp = scenes.render(scene, light_gradient=0.4, **CLEAN)
    t = flat.labels == 0
    ratio = ramp.rgb[..., 0].astype(float)[t] / np.maximum(flat.rgb[..., 0].astype(float)[t], 1)
    assert ratio.max() - ratio.min() > 0.2


# ----------------------------------------------------------------------------------------------- layouts


def footprint_grid_counts(scene, grow):
    w, h = scene.table_size
    gx, gy = np.meshgrid(np.arange(-w / 2, w / 2, 0.002), np.arange(-h / 2, h / 2, 0.002))
    g = np.column_stack([gx.ravel(), gy.ravel()])
    count = np.zeros(len(g), dtype=int)
    for box in scene.boxes:
        c, s = math.cos(box.yaw), math.sin(box.yaw)
        local = (g - box.center[:2]) @ np.array([[c, -s], [s, c]])
        count += np.all(np.abs(local) <= box.size[:2] / 2 + grow, axis=1)
    return count


@pytest.mark.parametrize("kind", KINDS)
def test_tabletop_layouts(kind):
    for seed in SEEDS:
        scene = scenes.tabletop_scene(seed, kind=kind)
        cam = scene.camera
        assert (cam.width, cam.height) == (640, 480)
        boxes = scene.boxes
        if kind == "boxes":
            assert len(boxes) == 3
            sizes = {tuple(np.round(b.size, 4)) for b in boxes}
            assert len(sizes) == 3
            for b in boxes:
                assert 0.08 <= b.size[:2].min() and b.size[:2].max() <= 0.25
                assert 0.04 <= b.size[2] <= 0.15
                assert not b.textured
        else:
            assert 1 <= len(boxes) <= 2
            book = boxes[0]
            assert book.textured
            np.testing.assert_allclose(book.size, [0.24, 0.17, 0.03], atol=0.01)
            assert np.linalg.norm(book.center[:2]) < 0.1
        w, h = scene.table_size
        for b in boxes:
            assert b.center[2] == pytest.approx(b.size[2] / 2)
            c = b.corners()
            assert np.all(np.abs(c[:, 0]) < w / 2 - 0.05) and np.all(np.abs(c[:, 1]) < h / 2 - 0.05)
            uv = cam.project(b.corners())
            assert np.all(np.isfinite(uv))
            assert np.all((uv >= 0) & (uv <= [cam.width - 1, cam.height - 1]))
            ray = b.center + [0, 0, b.size[2] / 2] - cam.position
            angle = math.degrees(math.acos(-ray[2] / np.linalg.norm(ray)))
            assert 15.0 <= angle <= 50.0
        assert footprint_grid_counts(scene, grow=0.01).max() <= 1, "footprints at least 2 cm apart"
        eye = cam.position
        assert 0.7 <= eye[2] <= 0.9
        assert 0.3 <= np.linalg.norm(eye[:2]) <= 0.65
        axis = cam.T_world_cam[:3, 2]
        tilt = math.degrees(math.acos(-axis[2]))
        assert 25.0 <= tilt <= 40.0


def test_scene_validation():
    with pytest.raises(ValueError):
        scenes.tabletop_scene(0, kind="teapot")
    with pytest.raises(ValueError):
        scenes.Box(center=(0, 0, 0), size=(0.1, -0.1, 0.1), yaw=0.0, color=(1, 0, 0))
    with pytest.raises(ValueError):
        scenes.render(scenes.tabletop_scene(0), dropout=1.5)
