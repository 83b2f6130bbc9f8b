"""Camera pose from 2D-3D correspondences: rvc's Fiore (linear, O(n)), its RANSAC and its
Levenberg-Marquardt refinement against cv2.solvePnP (EPnP, SQPnP, ITERATIVE) and
cv2.solvePnPRansac on the same points (make bench). Every call goes through Python, so
the figures include the binding overhead on both sides."""

from __future__ import annotations

import numpy as np
from rvc import vision
from rvc.geometry import look_at

K = np.array([[800.0, 0.0, 320.0], [0.0, 800.0, 240.0], [0.0, 0.0, 1.0]])


def _scene(n, rng, noise_px=0.5, outliers=0.0):
    X = rng.uniform(-1, 1, (n, 3))
    a = rng.normal(size=3)
    R = look_at(6.0 * a / np.linalg.norm(a), [0, 0, 0], up=(0.3, 0.2, 1.0))[:3, :3]
    t = np.array([0.0, 0.0, 6.0])
    c = X @ R.T + t
    x = c[:, :2] / c[:, 2:] * 800 + [320, 240] + rng.normal(size=(n, 2)) * noise_px
    bad = rng.choice(n, int(outliers * n), replace=False)
    x[bad] = rng.uniform([0, 0], [640, 480], (len(bad), 2))
    return np.ascontiguousarray(X), np.ascontiguousarray(x), R


def pose_bench(best, row) -> None:
    try:
        import cv2
    except ImportError:  # bench extra not installed
        cv2 = None
    rng = np.random.default_rng(0)
    for n in (100, 2000):
        X, x, R = _scene(n, rng)
        peers = {}
        if cv2 is not None:
            for name, flag in (("SQPnP", cv2.SOLVEPNP_SQPNP), ("EPnP", cv2.SOLVEPNP_EPNP)):
                peers[f"cv2 {name}"] = best(
                    lambda flag=flag, X=X, x=x: cv2.solvePnP(X, x, K, None, flags=flag), repeat=200
                )
        row(f"Fiore pose, {n} points", best(lambda X=X, x=x: vision.pnp_fiore(X, x, K), repeat=200), peers)
    X, x, R = _scene(100, rng)
    start = vision.pnp_fiore(X, x, K)
    peers = {}
    if cv2 is not None:
        peers["cv2 ITERATIVE"] = best(lambda: cv2.solvePnP(X, x, K, None, flags=cv2.SOLVEPNP_ITERATIVE), repeat=100)
    row(
        "Fiore + Levenberg-Marquardt, 100 points",
        best(lambda: vision.refine_pose(X, x, K, vision.pnp_fiore(X, x, K)), repeat=100),
        peers,
    )
    assert vision.rotation_error_deg(vision.refine_pose(X, x, K, start).R, R) < 0.5
    X, x, R = _scene(500, rng, noise_px=1.0, outliers=0.3)
    r = vision.pnp_ransac(X, x, K, threshold_px=3.0)
    peers = {}
    if cv2 is not None:
        peers["cv2 solvePnPRansac"] = best(
            lambda: cv2.solvePnPRansac(X, x, K, None, reprojectionError=3.0, confidence=0.999), repeat=10
        )
        _, rv, _, _ = cv2.solvePnPRansac(X, x, K, None, reprojectionError=3.0, confidence=0.999)
        print(
            f"  (rotation error: rvc {vision.rotation_error_deg(r.R, R):.3f} deg, "
            f"OpenCV {vision.rotation_error_deg(cv2.Rodrigues(rv)[0], R):.3f} deg)"
        )
    row(
        "RANSAC + refinement, 500 points, 30 % outliers",
        best(lambda: vision.pnp_ransac(X, x, K, threshold_px=3.0), repeat=10),
        peers,
    )
