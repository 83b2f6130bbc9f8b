"""Report section 2.1: a 3D model from photos on the CPU (the original used Zephyr): views of
a textured box on a floor rendered at known cameras, reconstructed by rvc.camera.reconstruction
(pycolmap for the sparse stage; rvc's rectification, OpenCV's SGBM, voxel fusion and PCL's
Poisson for the dense stage), then compared with the truth; the canonical orientation of the
object and the pose pipeline of section 2.6 run on the result, as in the report's workflow."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
from functools import cache

import numpy as np

from rvc import vision
from rvc.camera import reconstruction as rc
from rvc.camera.reference import ReferenceModel, plot_localization
from rvc.geometry import look_at
from rvc.report import Figure, Section
from rvc.synthetic import models

VIEWS = {"count": 40, "size": (800, 600), "distance [m]": 0.5, "elevations [deg]": (20, 45), "35 mm focal": 35.0}
SPARSE = {"matcher": "exhaustive", "max_features": 2048, "intrinsics": "known (pinhole)"}
DENSE = rc.DenseOptions()
HALF = np.array([0.12, 0.09, 0.06])


def _surface_distance(P: np.ndarray) -> np.ndarray:
    q = np.abs(P) - HALF
    box = np.abs(np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0))
    return np.minimum(box, np.abs(P[:, 2] + HALF[2]))


@cache
def _run():
    from PIL import Image

    W, H = VIEWS["size"]
    K = vision.intrinsics_from_35mm(VIEWS["35 mm focal"], W, H)
    scene = models.with_floor(models.textured_box(subdivisions=4))
    poses = models.orbit_poses(VIEWS["count"], distance=VIEWS["distance [m]"], elevation_deg=VIEWS["elevations [deg]"])
    work = tempfile.mkdtemp(prefix="rvc_reconstruction_")
    atexit.register(shutil.rmtree, work, ignore_errors=True)
    photos = os.path.join(work, "photos")
    os.makedirs(photos)
    truth = {}
    for k, p in enumerate(poses):
        name = f"view_{k:02d}.png"
        Image.fromarray(models.render(scene, K, p, W, H, background=(60, 60, 60)).image).save(
            os.path.join(photos, name)
        )
        truth[name] = p
    rec = rc.reconstruct(
        photos, os.path.join(work, "model"), intrinsics=K, max_features=SPARSE["max_features"], dense_options=DENSE
    )
    names = rec.registered
    sim = vision.align_similarity(
        np.array([rec.cameras[n].center for n in names]), np.array([truth[n].center for n in names])
    )
    return scene, K, truth, rec, sim


def _view_pose():
    return vision.Pose.from_matrix(look_at([0.45, -0.55, 0.42], [0.0, 0.0, -0.02]))


def _points_image(ax, P, colors, K, pose, W, H, title, size=0.3):
    uv = vision.project(P, K, pose)
    z = P @ pose.R[2] + pose.t[2]
    order = np.argsort(-z)  # far first
    ok = order[np.isfinite(uv[order]).all(axis=1)]
    ax.scatter(uv[ok, 0], uv[ok, 1], c=colors[ok] / 255.0, s=size, marker="s", linewidths=0)
    ax.set_xlim(0, W)
    ax.set_ylim(H, 0)
    ax.set_facecolor("black")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=9)


def _model_view(rec, sim, Vw, F, C, dense, names):
    """The textured mesh, a subset of the dense cloud and the reconstructed cameras, in the
    true frame (after the similarity alignment), to turn in 3D."""
    cams = []
    for n in names:
        c = rec.cameras[n]
        R = c.R @ sim.R.T  # world-to-camera rotation in the aligned frame
        t = -R @ sim.apply(c.center[None])[0]
        cams.append((c.K, (R, t), c.width, c.height))
    step = max(1, len(dense) // 20_000)
    return vision.show(vision.Mesh(Vw, F, C), dense[::step], cameras=cams, frustum_depth=0.08)


def section() -> Section:
    sec = Section(
        "3D model creation from photos",
        "rvc.camera.reconstruction on the CPU: pycolmap's SIFT, exhaustive matching and incremental mapping "
        "give the cameras and a sparse cloud, exported with every image's K, R, t and the point visibility in "
        "OpenCV's conventions; each view then gets depth maps from three neighbours (rectified by rvc onto a "
        "plane parallel to the baseline, matched by OpenCV's SGBM), kept where two agree within 1 %, fused on "
        "a voxel grid, meshed by PCL's Poisson reconstruction and coloured. The photos are rendered views of "
        "a textured box on a floor, so every stage is compared with the truth after a similarity alignment "
        "of the camera centres (the reconstruction's scale and frame are arbitrary).",
    )
    scene, K, truth, rec, sim = _run()
    names = rec.registered
    W, H = VIEWS["size"]
    c_err = np.linalg.norm(
        sim.apply(np.array([rec.cameras[n].center for n in names])) - np.array([truth[n].center for n in names]), axis=1
    )
    r_err = np.array([vision.rotation_error_deg(truth[n].R @ sim.R, rec.cameras[n].R) for n in names])
    dense = sim.apply(rec.dense_points)
    d = _surface_distance(dense)
    near = np.linalg.norm(dense[:, :2], axis=1) < 0.3
    size = float(np.linalg.norm(2 * HALF))
    V, F, C = rec.mesh.vertices, rec.mesh.faces, rec.mesh.colors
    Vw = sim.apply(V)
    view = _view_pose()
    times = {k: round(v, 1) for k, v in rec.report.get("times_s", {}).items()}

    def f21():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 4, figsize=(15, 3.5), constrained_layout=True)
        _points_image(
            axes[0],
            sim.apply(rec.points),
            rec.colors,
            K,
            view,
            W,
            H,
            f"sparse cloud: {len(rec.points)} points",
            size=2.0,
        )
        _points_image(axes[1], dense, rec.dense_colors, K, view, W, H, f"dense cloud: {len(dense)} points")
        grey = np.full((len(Vw), 3), 200, np.uint8)
        img = vision.render_mesh(Vw, F, K, view, width=W, height=H, colors=grey, background=[0, 0, 0]).image
        axes[2].imshow(img)
        axes[2].set_title(f"mesh: {len(F)} triangles", fontsize=9)
        img = vision.render_mesh(Vw, F, K, view, width=W, height=H, colors=C, ambient=1.0, background=[0, 0, 0]).image
        axes[3].imshow(img)
        axes[3].set_title("textured mesh (vertex colours)", fontsize=9)
        for ax in axes[2:]:
            ax.set_axis_off()
        fig.suptitle("Figure 2.1")
        return fig

    def export(out_dir: str) -> str:
        """The model's files next to the report."""
        rel = "reconstruction"
        os.makedirs(os.path.join(out_dir, rel), exist_ok=True)
        for f in (
            "cameras.json",
            "sparse.ply",
            "sparse_ids.txt",
            "visibility.csv",
            "dense.ply",
            "mesh.ply",
            "report.json",
        ):
            src = os.path.join(rec.out_dir, f)
            if os.path.exists(src):
                shutil.copyfile(src, os.path.join(out_dir, rel, f))
        return os.path.join(rel, "mesh.ply")

    sec.figures.append(
        Figure(
            "2.1",
            "From left to right: sparse point cloud, dense point cloud, mesh and textured mesh",
            {
                **VIEWS,
                **SPARSE,
                "registered": f"{len(names)}/{VIEWS['count']}",
                "dense: median distance to the true surface [% of size]": round(
                    100 * float(np.median(d[near])) / size, 4
                ),
                "mesh triangles": len(F),
                "times [s]": times,
            },
            f21,
            media=export,
            view=lambda: _model_view(rec, sim, Vw, F, C, dense, names),
        )
    )

    def r1():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(12, 4.2), constrained_layout=True)
        ax = fig.add_subplot(1, 2, 1, projection="3d")
        tc = np.array([truth[n].center for n in names])
        ec = sim.apply(np.array([rec.cameras[n].center for n in names]))
        ax.scatter(*tc.T, color="tab:green", s=30, label="true cameras")
        ax.scatter(*ec.T, color="tab:blue", s=8, label="reconstructed (aligned)")
        step = max(1, len(dense) // 4000)
        ax.scatter(*dense[::step].T, c=rec.dense_colors[::step] / 255.0, s=0.5)
        ax.legend(fontsize=7)
        ax.set_box_aspect((1, 1, 0.6))
        ax2 = fig.add_subplot(1, 2, 2)
        ax2.plot(100 * c_err / VIEWS["distance [m]"], "o-", ms=3, label="centre error [% of distance]")
        ax2.plot(r_err, "s-", ms=3, label="rotation error [deg]")
        ax2.set_xlabel("image")
        ax2.legend(fontsize=8)
        fig.suptitle("Figure R.1")
        return fig

    sec.figures.append(
        Figure(
            "R.1",
            "Reconstructed cameras against the true ones after a similarity alignment of the centres",
            {
                "mean centre error [% of distance]": round(100 * float(c_err.mean()) / VIEWS["distance [m]"], 4),
                "mean rotation error [deg]": round(float(r_err.mean()), 4),
                "sparse reprojection error [px]": round(rec.report["mean_reprojection_error_px"], 3),
            },
            r1,
        )
    )

    # The canonical orientation of the object: drop the floor (the dominant plane), keep the box.
    plane = vision.fit_plane(dense, threshold=0.002, seed=0)
    mask = np.ones(len(dense), bool)
    mask[plane.inliers] = False
    obj = dense[mask & (np.linalg.norm(dense[:, :2], axis=1) < 0.25)]
    frame = vision.canonical_frame(obj)

    def r2():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.5, 5.2), constrained_layout=True)
        ax = fig.add_subplot(projection="3d")
        step = max(1, len(obj) // 5000)
        ax.scatter(*obj[::step].T, s=0.5, c="0.5")
        for k, colour in enumerate(("r", "g", "b")):
            ax.quiver(*frame.centroid, *(0.15 * frame.axes[:, k]), color=colour, lw=2)
        ax.scatter(*frame.centroid, color="lime", s=30)
        ax.set_box_aspect((1, 1, 0.6))
        fig.suptitle("Figure R.2")
        return fig

    sec.figures.append(
        Figure(
            "R.2",
            "Canonical orientation of the reconstructed object (floor removed by a plane fit): principal "
            "axes red, green, blue from the largest spread, centroid green",
            {
                "object points": int(len(obj)),
                "centroid [m]": np.round(frame.centroid, 4).tolist(),
                "box centre [m]": [0.0, 0.0, 0.0],
                "note": "the bottom face is never seen, so the cloud's centroid sits above the box centre",
            },
            r2,
        )
    )

    # The pose pipeline on the reconstruction: reference image, K, R, t and visibility from it.
    ref_name = names[0]
    ref = ReferenceModel.from_reconstruction(rec, ref_name)
    new_poses = models.orbit_poses(3, distance=0.45, elevation_deg=(30,), azimuth_range_deg=(-25, 25), seed=7)
    locs = []
    for p in new_poses:
        img = models.render(scene, K, p, W, H, background=(60, 60, 60)).image
        loc = ref.localize(img)
        est_R = loc.pose.R @ sim.R.T
        est_c = sim.apply(loc.pose.center[None])[0]
        locs.append(
            (
                img,
                loc,
                vision.rotation_error_deg(est_R, p.R),
                float(np.linalg.norm(est_c - p.center) / np.linalg.norm(p.center)),
            )
        )

    def r3():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 3, figsize=(13, 3.6), constrained_layout=True)
        for ax, (img, loc, rot, dist) in zip(axes, locs):
            plot_localization(
                ax,
                img,
                loc,
                markersize=2.0,
                title=f"{len(loc.inliers)}/{loc.matches} inliers; {rot:.3f} deg, {100 * dist:.3f} % of distance",
            )
        fig.suptitle("Figure R.3")
        return fig

    sec.figures.append(
        Figure(
            "R.3",
            "New photos located with the reference model built from the reconstruction (reference image "
            f"{ref_name}, its K, R, t and point visibility): detected in red, reprojected in blue",
            {
                "reference keypoints with a point": len(ref),
                "largest rotation error [deg]": round(max(x[2] for x in locs), 4),
                "largest centre error [% of distance]": round(100 * max(x[3] for x in locs), 4),
            },
            r3,
        )
    )
    return sec
