"""Benchmarks of rvc.vision against numpy and Open3D, measured in the same run (make bench)."""

from __future__ import annotations

import numpy as np
from rvc import vision


def _angle(a, b) -> float:
    return float(np.degrees(np.arccos(min(1.0, abs(float(np.dot(a, b)) / np.linalg.norm(a) / np.linalg.norm(b))))))


def vision_bench(best, row) -> None:
    try:
        import open3d as o3d
    except ImportError:  # bench extra not installed
        o3d = None
    rng = np.random.default_rng(0)
    H, W = 480, 640
    fx = fy = 525.0
    cx, cy = 319.5, 239.5
    K = vision.Intrinsics(fx, fy, cx, cy)
    v, u = np.mgrid[0:H, 0:W]
    depth = (1.0 + 0.3 * u / W + 0.05 * np.sin(v / 30)).astype(np.float32)
    depth[rng.random(depth.shape) < 0.02] = 0

    a, b = ((np.arange(W) - cx) / fx).astype(np.float32), ((np.arange(H) - cy) / fy).astype(np.float32)

    def numpy_cloud():
        ok = (depth > 0.3) & (depth < 2.0)
        z = np.where(ok, depth, np.nan)
        return np.stack([z * a[None, :], z * b[:, None], z], axis=-1), ok

    c = vision.cloud_from_depth(depth, K, zmin=0.3, zmax=2.0)
    ref, ok = numpy_cloud()
    np.testing.assert_array_equal(c.valid, ok)
    np.testing.assert_allclose(c.xyz[ok], ref[ok], rtol=1e-6)
    peers = {"numpy": best(numpy_cloud, repeat=30)}
    if o3d is not None:
        img = o3d.geometry.Image(depth)
        intr = o3d.camera.PinholeCameraIntrinsic(W, H, fx, fy, cx, cy)
        pc = o3d.geometry.PointCloud.create_from_depth_image(img, intr, depth_scale=1.0, depth_trunc=2.0)
        assert abs(len(pc.points) - int((depth > 0).sum())) < 0.01 * depth.size
        peers["Open3D"] = best(
            lambda: o3d.geometry.PointCloud.create_from_depth_image(img, intr, depth_scale=1.0, depth_trunc=2.0),
            repeat=30,
        )
    row(
        "640 x 480 depth -> organised cloud",
        best(lambda: vision.cloud_from_depth(depth, K, zmin=0.3, zmax=2.0), repeat=50),
        peers,
    )

    row(
        "organised mesh of a 640 x 480 cloud", best(lambda: vision.mesh_from_organized(c), repeat=30), {}
    )  # PCL OrganizedFastMesh: see rvc_vision_bench

    P = rng.normal(size=(1_000_000, 3)) * [0.3, 0.2, 0.05] + [1.0, -2.0, 3.0]
    f = vision.canonical_frame(P)

    def numpy_pca():
        return np.linalg.eigh(np.cov(P.T, bias=True))

    np.testing.assert_allclose(f.eigenvalues, numpy_pca()[0][::-1], rtol=1e-10)
    peers = {"numpy": best(numpy_pca, repeat=10)}
    if o3d is not None:
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P))
        peers["Open3D"] = best(lambda: np.linalg.eigh(pcd.compute_mean_and_covariance()[1]), repeat=20)
    row("PCA of 1,000,000 points (double)", best(lambda: vision.canonical_frame(P), repeat=20), peers)

    n, ni = 300_000, 210_000
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    X = np.r_[np.c_[rng.uniform(-1, 1, (ni, 2)), rng.normal(0, 0.001, ni)], rng.uniform(-1, 1, (n - ni, 3))]
    X = X @ q.T + [0.1, 0.2, 1.5]
    truth = q[:, 2]
    pl = vision.fit_plane(X, threshold=0.003)
    pp = vision.fit_plane(X, threshold=0.003, backend="pcl")
    peers = {"rvc backend=pcl": best(lambda: vision.fit_plane(X, threshold=0.003, backend="pcl"), repeat=5)}
    errs = f"normal error rvc {_angle(pl.normal, truth):.5f} deg, pcl {_angle(pp.normal, truth):.5f} deg"
    if o3d is not None:
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(X))
        model, _ = pcd.segment_plane(0.003, 3, 1000)
        errs += f", Open3D {_angle(model[:3], truth):.5f} deg"
        peers["Open3D segment_plane"] = best(lambda: pcd.segment_plane(0.003, 3, 1000), repeat=5)
    row(
        "plane RANSAC, 300,000 points, 30 % outliers",
        best(lambda: vision.fit_plane(X, threshold=0.003), repeat=10),
        peers,
    )
    print(f"    {errs}")
