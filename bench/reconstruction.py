"""End-to-end reconstruction of 40 rendered views at 1024 x 768 (make bench): sparse
(pycolmap on the CPU) + dense (rectified SGBM pairs, fusion) + mesh (PCL Poisson), with the
accuracy against the true cameras and surface printed beside the time. No peer runs in the
same process: COLMAP's own dense stage needs CUDA, which this machine does not have."""

from __future__ import annotations

import os
import tempfile
import time

import numpy as np
from PIL import Image
from rvc import vision
from rvc.camera import reconstruction as rc
from rvc.camera.dense import DenseOptions
from rvc.synthetic import models

HALF = np.array([0.12, 0.09, 0.06])


def reconstruction_bench(best, row):
    W, H, n, dist = 1024, 768, 40, 0.5
    K = vision.intrinsics_from_35mm(35.0, W, H)
    scene = models.with_floor(models.textured_box(subdivisions=4))
    poses = models.orbit_poses(n, distance=dist, elevation_deg=(20, 45), seed=0)
    work = tempfile.mkdtemp(prefix="rvc_bench_rec_")
    os.makedirs(os.path.join(work, "photos"))
    truth = {}
    for k, p in enumerate(poses):
        name = f"view_{k:02d}.png"
        Image.fromarray(models.render(scene, K, p, W, H, background=(60, 60, 60)).image).save(
            os.path.join(work, "photos", name)
        )
        truth[name] = p
    t0 = time.perf_counter()
    # The photos are taken in order around the object: sequential matching over a closed
    # loop, two stereo partners per view and a tight depth search (the defaults are
    # exhaustive matching, three partners and a 10 % margin).
    rec = rc.reconstruct(
        os.path.join(work, "photos"),
        os.path.join(work, "model"),
        intrinsics=K,
        max_features=2048,
        matcher="sequential",
        loop=True,
        dense_options=DenseOptions(neighbours=2, depth_margin=0.05),
        progress=False,
    )
    total = time.perf_counter() - t0
    names = rec.registered
    sim = vision.align_similarity(
        np.array([rec.cameras[k].center for k in names]), np.array([truth[k].center for k in names])
    )
    c_err = (
        np.linalg.norm(
            sim.apply(np.array([rec.cameras[k].center for k in names])) - np.array([truth[k].center for k in names]),
            axis=1,
        ).mean()
        / dist
    )
    r_err = np.mean([vision.rotation_error_deg(truth[k].R @ sim.R, rec.cameras[k].R) for k in names])
    P = sim.apply(rec.dense_points)
    q = np.abs(P) - HALF
    d = np.minimum(
        np.abs(np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0)), np.abs(P[:, 2] + HALF[2])
    )
    size = float(np.linalg.norm(2 * HALF))
    near = np.linalg.norm(P[:, :2], axis=1) < 0.3
    times = {k: round(v, 1) for k, v in rec.report["times_s"].items()}
    row(f"reconstruction, {n} views {W} x {H}, end to end", total, {})
    print(
        f"  registered {len(names)}/{n}; camera centres {100 * c_err:.3f} % of the distance, rotations "
        f"{r_err:.3f} deg; dense median distance {100 * np.median(d[near]) / size:.3f} % of the size; "
        f"stages {times}"
    )
    return rec
