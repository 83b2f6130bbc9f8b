"""Reconstruction from rendered photos with known cameras: registration, camera accuracy
after a similarity alignment, exported visibility, dense cloud and mesh against the true
surface, and bad input."""

import os

import numpy as np
import pytest
import rvc
from PIL import Image
from rvc import vision
from rvc.camera import consistent_depth, pair_depth
from rvc.camera import reconstruction as rc
from rvc.geometry import look_at
from rvc.synthetic import models
from scipy.spatial import cKDTree

W, H = 640, 480
DIST = 0.45
HALF = np.array([0.12, 0.09, 0.06])  # the textured box, standing on the floor z = -0.06
SIZE = float(np.linalg.norm(2 * HALF))
K = vision.intrinsics_from_35mm(35.0, W, H)


def scene():
    return models.with_floor(models.textured_box(subdivisions=4))


def surface_distance(P):
    """Distance of points to the box or the floor."""
    q = np.abs(P) - HALF
    box = np.abs(np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0))
    return np.minimum(box, np.abs(P[:, 2] + HALF[2]))


@pytest.fixture(scope="module")
def views(tmp_path_factory):
    folder = tmp_path_factory.mktemp("photos")
    poses = models.orbit_poses(16, distance=DIST, elevation_deg=(20, 45), seed=0)
    mesh = scene()
    truth = {}
    for k, p in enumerate(poses):
        v = models.render(mesh, K, p, W, H, background=(60, 60, 60))
        name = f"view_{k:02d}.png"
        Image.fromarray(v.image).save(folder / name)
        truth[name] = p
    return folder, truth


@pytest.fixture(scope="module")
def result(views, tmp_path_factory):
    folder, _ = views
    out = tmp_path_factory.mktemp("model")
    return rc.reconstruct(folder, out, intrinsics=K, max_features=2048, progress=False)


@pytest.fixture(scope="module")
def alignment(result, views):
    _, truth = views
    names = result.registered
    est = np.array([result.cameras[n].center for n in names])
    real = np.array([truth[n].center for n in names])
    return vision.align_similarity(est, real)


@pytest.mark.slow
def test_every_view_registers_and_the_cameras_match_the_truth(result, views, alignment):
    _, truth = views
    assert result.registered == sorted(truth)
    names = result.registered
    est = alignment.apply(np.array([result.cameras[n].center for n in names]))
    err = np.linalg.norm(est - np.array([truth[n].center for n in names]), axis=1)
    assert err.mean() < 0.001 * DIST
    rot = [vision.rotation_error_deg(truth[n].R @ alignment.R, result.cameras[n].R) for n in names]
    assert np.mean(rot) < 0.1
    np.testing.assert_allclose(result.cameras[names[0]].K, [[K.fx, 0, K.cx], [0, K.fy, K.cy], [0, 0, 1]])


@pytest.mark.slow
def test_visibility_reprojects_within_a_pixel(result):
    loaded = rc.load_reconstruction(result.out_dir)  # through the exported files only
    assert loaded.registered == result.registered and len(loaded.points) == len(result.points)
    errors = []
    for name, cam in loaded.cameras.items():
        _, uv, X = loaded.observations(name)
        assert len(uv) > 50
        errors.append(vision.reprojection_error(X, uv, cam.intrinsics, cam.pose))
    e = np.concatenate(errors)
    assert e.mean() < 1.0
    assert len(e) == len(loaded.visibility["u"])


@pytest.mark.slow
def test_dense_cloud_lies_on_the_true_surface(result, alignment):
    P = alignment.apply(result.dense_points)
    d = surface_distance(P)
    near = np.linalg.norm(P[:, :2], axis=1) < 0.3
    assert np.median(d[near]) < 0.001 * SIZE
    # Completeness on the five visible faces of the box (2 mm grid).
    g = np.linspace(-1, 1, 101)
    A, B = np.meshgrid(g, g)
    faces = []
    for ax in range(3):
        for sign in (1, -1):
            if ax == 2 and sign == -1:
                continue  # the bottom stands on the floor
            o = [i for i in range(3) if i != ax]
            f = np.zeros((A.size, 3))
            f[:, ax] = sign * HALF[ax]
            f[:, o[0]] = A.ravel() * HALF[o[0]]
            f[:, o[1]] = B.ravel() * HALF[o[1]]
            faces.append(f)
    dist, _ = cKDTree(P).query(np.concatenate(faces))
    # 24 views of 640 x 480 here; the 40 views of 1024 x 768 of `rvc demo` cover more.
    assert (dist < 0.005 * SIZE).mean() > 0.3
    assert os.path.getsize(os.path.join(result.out_dir, "dense.ply")) > 100_000


@pytest.mark.slow
def test_mesh_follows_the_surface_with_the_photos_colours(result, alignment):
    V, F, C = result.mesh.vertices, result.mesh.faces, result.mesh.colors
    assert len(F) > 1000 and C.shape == (len(V), 3)
    Vw = alignment.apply(V)
    d = surface_distance(Vw)
    assert np.median(d) < 0.003 * SIZE
    assert os.path.exists(os.path.join(result.out_dir, "mesh.ply"))
    # Best-view colours: on the box's top face they are the texture there (the top photo),
    # read through the true camera model; compare with a render of the true scene.
    top = (np.abs(Vw[:, 2] - HALF[2]) < 1e-3) & (np.abs(Vw[:, 0]) < 0.09) & (np.abs(Vw[:, 1]) < 0.06)
    assert top.sum() > 100
    cam = vision.Pose.from_matrix(look_at([0.0, -0.05, 0.5], [0.0, 0.0, 0.0]))
    img = models.render(scene(), K, cam, W, H, ambient=1.0).image
    uv = np.rint(vision.project(Vw[top], K, cam)).astype(int)
    truth = img[uv[:, 1], uv[:, 0]].astype(float)
    # Shading differs (the photos had a headlight); compare the normalised colours.
    a = C[top].astype(float) + 1
    b = truth + 1
    ratio = a / a.sum(axis=1, keepdims=True) - b / b.sum(axis=1, keepdims=True)
    assert np.median(np.abs(ratio)) < 0.05


def test_pair_depth_against_the_rendered_depth():
    mesh = scene()
    poses = models.orbit_poses(20, distance=DIST, elevation_deg=(30,), seed=0)
    a, b, c = (models.render(mesh, K, poses[i], W, H) for i in (0, 1, 19))
    z = a.depth[np.isfinite(a.depth)]
    zmin, zmax = float(z.min()) * 0.9, float(np.percentile(z, 99))
    found = [pair_depth(a.image, K, a.pose, o.image, K, o.pose, zmin=zmin, zmax=zmax) for o in (b, c)]
    assert all(isinstance(f, rvc.camera.PairDepth) for f in found)
    assert [f.pixels for f in found] == [int(np.isfinite(f.depth).sum()) for f in found]
    assert found[0].depth.shape == (H, W) and found[0].depth.dtype == np.float32
    maps = [f.depth for f in found]
    both = consistent_depth(maps[0], maps[1], tolerance=0.01)
    ok = np.isfinite(both) & np.isfinite(a.depth)
    assert ok.mean() > 0.3
    rel = np.abs(both[ok] - a.depth[ok]) / a.depth[ok]
    assert np.median(rel) < 0.002
    with pytest.raises(rvc.InvalidInputError, match="centre"):
        pair_depth(a.image, K, a.pose, a.image, K, a.pose, zmin=0.2, zmax=1.0)
    with pytest.raises(rvc.InvalidInputError, match="depth range"):
        pair_depth(a.image, K, a.pose, b.image, K, b.pose, zmin=1.0, zmax=0.5)


def test_bad_input(tmp_path):
    with pytest.raises(rvc.InvalidInputError, match="at least 3 images"):
        rc.reconstruct([str(tmp_path / "a.png")], tmp_path / "out")
    folder = tmp_path / "broken"
    folder.mkdir()
    rng = np.random.default_rng(0)
    for k in range(3):
        Image.fromarray(rng.integers(0, 255, (120, 160), dtype=np.uint8)).save(folder / f"noise_{k}.png")
    (folder / "bad.png").write_bytes(b"not an image")
    with pytest.raises(rvc.InvalidInputError, match="cannot read image .*bad.png"):
        rc.reconstruct(folder, tmp_path / "out")
    (folder / "bad.png").unlink()
    with pytest.raises(rvc.InvalidInputError, match="registered"):
        rc.reconstruct(folder, tmp_path / "out", progress=False, dense=False)
    assert (tmp_path / "out" / "report.json").exists()  # the partial report stays
    with pytest.raises(rvc.InvalidInputError, match="matcher"):
        rc.reconstruct(folder, tmp_path / "out", matcher="spatial")
    with pytest.raises(rvc.InvalidInputError, match="no reconstruction"):
        rc.load_reconstruction(tmp_path / "nowhere")


def test_undistortion_matches_opencv():
    import cv2

    rng = np.random.default_rng(3)
    img = rng.integers(0, 255, (60, 80, 3)).astype(float)
    img = np.round(cv2.GaussianBlur(img, (0, 0), 3)).astype(np.uint8)  # smooth, so interpolation agrees
    Kmat = np.array([[90.0, 0, 39.5], [0, 90.0, 29.5], [0, 0, 1]])
    dist = np.array([-0.2, 0.05, 0.001, -0.002, 0.0])
    cam = rc.CameraView("a", 80, 60, Kmat, dist, np.eye(3), np.zeros(3))
    ours = rc._undistorted(img, cam).astype(float)
    ref = cv2.undistort(img, Kmat, dist).astype(float)
    inner = (slice(8, -8), slice(8, -8))
    assert np.median(np.abs(ours[inner] - ref[inner])) <= 1.0
    # Points: undistorting the distortion of a pinhole pixel gives it back.
    pts = np.array([[10.0, 12.0], [39.5, 29.5], [70.0, 50.0]])
    rays = np.c_[(pts - Kmat[:2, 2]) / 90.0, np.ones(3)]
    distorted, _ = cv2.projectPoints(rays, np.zeros(3), np.zeros(3), Kmat, dist)
    np.testing.assert_allclose(rc.undistort_points(distorted.reshape(-1, 2), cam), pts, atol=1e-6)
    pinhole = rc.CameraView("b", 80, 60, Kmat, np.zeros(0), np.eye(3), np.zeros(3))
    assert rc._undistorted(img, pinhole) is img


def test_poisson_mesh_of_a_sphere():
    from rvc.camera import poisson_mesh

    rng = np.random.default_rng(0)
    n = rng.normal(size=(4000, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    found = poisson_mesh(0.5 * n, n, depth=6)
    V, F, C = found.vertices, found.faces, found.colors
    assert C is None and len(F) > 500  # no colours given, none made up
    r = np.linalg.norm(V, axis=1)
    assert np.abs(r - 0.5).max() < 0.03
    colors = np.tile(np.array([[10, 200, 30]], np.uint8), (len(n), 1))
    found = poisson_mesh(0.5 * n, n, colors, depth=6)
    _, _, C2 = found.vertices, found.faces, found.colors
    assert (C2 == [10, 200, 30]).all()
    with pytest.raises(rvc.InvalidInputError, match="extent"):
        poisson_mesh(np.zeros((20, 3)), np.ones((20, 3)), depth=6)
    with pytest.raises(rvc.InvalidInputError, match="depth"):
        poisson_mesh(0.5 * n, n, depth=3)
