"""Report section 2.6: object-to-camera pose with Fiore's method, on views of a textured box
rendered at known poses (so every estimate has a ground truth), plus the accuracy of the
linear and refined estimates under pixel noise, a chessboard calibration and the corners
and poses of ArUco markers per marker size."""

from __future__ import annotations

from functools import cache

import numpy as np

from rvc import vision
from rvc.camera.reference import ReferenceModel, plot_cameras, plot_localization
from rvc.geometry import look_at, random_rotation
from rvc.report import Figure, Section
from rvc.synthetic import models

W, H = 800, 600
FOCAL_35MM = 40.0
BACKGROUND = (40, 40, 40)
REFERENCE = {"distance [m]": 0.5, "elevation [deg]": 30.0, "azimuth [deg]": -60.0}
NEW_VIEWS = {
    "count": 6,
    "distance [m]": 0.45,
    "elevations [deg]": (15, 35, 50),
    "azimuths [deg]": (-100, -40),
    "jitter [deg]": 4,
    "seed": 3,
}
RANSAC = {"ratio": 0.8, "threshold_px": 2.0, "seed": 0}


@cache
def _scene():
    box = models.textured_box(subdivisions=4)
    K = vision.intrinsics_from_35mm(FOCAL_35MM, W, H)
    ref_pose = models.orbit_poses(
        1,
        distance=REFERENCE["distance [m]"],
        elevation_deg=(REFERENCE["elevation [deg]"],),
        azimuth_range_deg=(REFERENCE["azimuth [deg]"],) * 2,
    )[0]
    ref = models.render(box, K, ref_pose, W, H, background=BACKGROUND)
    model = ReferenceModel.from_mesh(ref.image, K, ref_pose, box.vertices, box.faces)
    poses = models.orbit_poses(
        NEW_VIEWS["count"],
        distance=NEW_VIEWS["distance [m]"],
        elevation_deg=NEW_VIEWS["elevations [deg]"],
        azimuth_range_deg=NEW_VIEWS["azimuths [deg]"],
        jitter_deg=NEW_VIEWS["jitter [deg]"],
        seed=NEW_VIEWS["seed"],
    )
    views = [models.render(box, K, p, W, H, background=BACKGROUND, name=f"view {k + 1}") for k, p in enumerate(poses)]
    locs = [
        model.localize(v.image, ratio=RANSAC["ratio"], threshold_px=RANSAC["threshold_px"], seed=RANSAC["seed"])
        for v in views
    ]
    return box, K, ref, model, views, locs


@cache
def _noise_study():
    """Mean rotation error of Fiore and Fiore + Levenberg-Marquardt over random scenes."""
    rng = np.random.default_rng(0)
    K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])
    sigmas = [0.5, 1.0, 2.0]
    distances = [3.0, 4.0, 6.0, 10.0]

    def trial(sigma, distance):
        X = rng.uniform(-1, 1, (50, 3))
        R = random_rotation(rng)
        t = np.array([0, 0, distance]) + rng.normal(size=3) * 0.2
        c = X @ R.T + t
        x = c[:, :2] / c[:, 2:] * 800 + [320, 240] + rng.normal(size=(50, 2)) * sigma
        p = vision.pnp_fiore(X, x, K)
        r = vision.refine_pose(X, x, K, p)
        return vision.rotation_error_deg(p.R, R), vision.rotation_error_deg(r.R, R)

    by_sigma = {s: np.mean([trial(s, 4.0) for _ in range(100)], axis=0) for s in sigmas}
    by_distance = {d: np.mean([trial(1.0, d) for _ in range(100)], axis=0) for d in distances}
    return by_sigma, by_distance


@cache
def _calibration():
    board = models.chessboard_board(9, 6, 0.025)
    truth = vision.Intrinsics(620.0, 620.0, 319.5, 239.5)
    rng = np.random.default_rng(1)
    centre = np.array([0.1, 0.0625, 0.0])
    views = []
    for _ in range(10):
        eye = centre + np.array([rng.uniform(-0.18, 0.18), rng.uniform(-0.18, 0.18), rng.uniform(0.33, 0.5)])
        pose = vision.Pose.from_matrix(look_at(eye, centre + rng.uniform(-0.02, 0.02, 3), up=(0, -1, 0)))
        views.append(models.render(board, truth, pose, 640, 480, background=(128, 128, 128)).image)
    return truth, views, vision.calibrate_chessboard(views, (9, 6), 0.025, fix_distortion=True)


MARKER_SIZES_PX = (20, 34, 50, 100, 200)


@cache
def _marker_study():
    """Corner and pose errors of rvc's marker detection (and of OpenCV's default detector,
    when cv2 is installed) on rendered boards, per marker width in pixels."""
    from rvc.synthetic import markers

    try:
        import cv2
    except ImportError:  # OpenCV's Python package is a test and bench extra
        cv2 = None
    rows = []
    for px in MARKER_SIZES_PX:
        view = markers.marker_board_view(px, rows=1, cols=3, seed=0)
        found = vision.detect_markers(view.image, dictionary=view.dictionary)
        err = np.linalg.norm(found.corners - view.corners[found.ids], axis=-1)
        poses = [vision.marker_pose(c, view.side, view.K) for c in found.corners]
        rot = [vision.rotation_error_deg(p.R, view.pose.R) for p in poses]
        row = {
            "px": px,
            "found": len(found.ids),
            "rvc_rms": float(np.sqrt(np.mean(err**2))),
            "rvc_grid": markers.grid_homography_rms(view.grid[found.ids], found.corners),
            "rot_deg": float(np.median(rot)),
            "cv_rms": None,
            "cv_grid": None,
        }
        if cv2 is not None:
            d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, "DICT_" + view.dictionary))
            corners, ids, _ = cv2.aruco.ArucoDetector(d, cv2.aruco.DetectorParameters()).detectMarkers(view.image)
            if ids is not None:
                ids = ids.ravel()
                c = np.asarray(corners, float).reshape(-1, 4, 2)[ids < len(view.ids)]
                ids = ids[ids < len(view.ids)]
                row["cv_rms"] = float(np.sqrt(np.mean(np.sum((c - view.corners[ids]) ** 2, axis=-1))))
                row["cv_grid"] = markers.grid_homography_rms(view.grid[ids], c)
        rows.append((row, view, found))
    return rows


def section() -> Section:
    sec = Section(
        "Object-to-camera pose with Fiore's method",
        "rvc.camera.reference: a reference image with known intrinsics and pose gets a 3D model point for "
        "each SIFT keypoint (back-projected through the model's z-buffer); a new image is located by SIFT "
        "matching with Lowe's ratio test and rvc.vision.pnp_ransac (Fiore's linear exterior orientation on "
        "minimal samples, MSAC scoring, re-estimation on the inliers, Levenberg-Marquardt). The object is a "
        "box textured with scikit-image's photos, rendered by rvc's rasteriser at known poses, so every "
        "estimated camera is compared with the truth. The original used a reconstruction's reference camera "
        "and point visibility; here the model and cameras are exact by construction.",
    )
    box, K, ref, model, views, locs = _scene()
    errors = [vision.pose_errors(loc.pose, v.pose) for loc, v in zip(locs, views)]
    intr = {
        "fx = fy [px]": round(K.fx, 2),
        "cx, cy [px]": (K.cx, K.cy),
        "35 mm focal [mm]": FOCAL_35MM,
        "image [px]": f"{W} x {H}",
    }

    def f220():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7.2, 5.6), constrained_layout=True)
        ax.imshow(ref.image)
        ax.plot(model.keypoints[:, 0], model.keypoints[:, 1], ".", ms=2.5, color="lime")
        ax.set_title(f"{len(model)} SIFT keypoints with a model point", fontsize=9)
        ax.set_axis_off()
        fig.suptitle("Figure 2.20")
        return fig

    sec.figures.append(
        Figure(
            "2.20",
            "Reference image: the rendered reference view and its keypoints that carry a 3D model point",
            {**REFERENCE, **intr},
            f220,
        )
    )

    def f221():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 3, figsize=(12.5, 6.6), constrained_layout=True)
        for ax, view, loc, (rot, dist) in zip(axes.ravel(), views, locs, errors):
            plot_localization(
                ax,
                view.image,
                loc,
                markersize=2.2,
                title=f"{view.name}: {len(loc.inliers)}/{loc.matches} inliers, "
                f"RMS {loc.rms_px:.2f} px\nerror {rot:.3f} deg, {100 * dist:.3f} % of distance",
            )
        axes.ravel()[0].legend(fontsize=7, loc="lower left")
        fig.suptitle("Figure 2.21")
        return fig

    sec.figures.append(
        Figure(
            "2.21",
            "Some results: in red the actual 2D feature points, in blue the reprojection using the computed "
            "camera poses (inliers of the robust estimate)",
            {
                **NEW_VIEWS,
                **RANSAC,
                "largest rotation error [deg]": round(max(e[0] for e in errors), 4),
                "largest camera-centre error [% of distance]": round(100 * max(e[1] for e in errors), 4),
            },
            f221,
        )
    )

    def f222():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(7.5, 6.4), constrained_layout=True)
        ax = fig.add_subplot(projection="3d")
        pts = models.textured_box(subdivisions=24).vertices
        plot_cameras(
            ax,
            [ref.pose] + [loc.pose for loc in locs],
            K,
            W,
            H,
            truth=[ref.pose] + [v.pose for v in views],
            points=pts,
            scale=0.06,
            labels=["ref"] + [str(k + 1) for k in range(len(views))],
        )
        ax.view_init(elev=28, azim=-120)
        fig.suptitle("Figure 2.22")
        return fig

    sec.figures.append(
        Figure(
            "2.22",
            "Reconstructed camera poses (blue) and the true ones (green) around the model",
            {"views": len(views) + 1},
            f222,
        )
    )

    by_sigma, by_distance = _noise_study()

    def fp1():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10.5, 3.8), constrained_layout=True)
        s = sorted(by_sigma)
        axes[0].plot(s, [by_sigma[k][0] for k in s], "o-", label="Fiore (linear)")
        axes[0].plot(s, [by_sigma[k][1] for k in s], "s-", label="Fiore + Levenberg-Marquardt")
        axes[0].set_xlabel("pixel noise sigma [px]")
        axes[0].set_ylabel("mean rotation error [deg]")
        axes[0].set_title("50 points in a cube of side 2 at distance 4", fontsize=9)
        axes[0].legend(fontsize=8)
        d = sorted(by_distance)
        axes[1].plot(d, [by_distance[k][0] / by_distance[k][1] for k in d], "o-", color="tab:red")
        axes[1].set_xlabel("camera distance (cube side 2)")
        axes[1].set_ylabel("linear / refined error")
        axes[1].set_title("1 px noise: the linear estimate degrades as the view narrows", fontsize=9)
        fig.suptitle("Figure P.1")
        return fig

    sec.figures.append(
        Figure(
            "P.1",
            "Accuracy of Fiore's linear estimate and of its refinement under Gaussian pixel noise "
            "(100 random scenes per point)",
            {
                "f [px]": 800,
                "points": 50,
                "mean error at 1 px [deg]": {
                    "linear": round(float(by_sigma[1.0][0]), 3),
                    "refined": round(float(by_sigma[1.0][1]), 3),
                },
            },
            fp1,
        )
    )

    truth, cal_views, cal = _calibration()

    def fp2():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.0), constrained_layout=True)
        for ax, k in zip(axes, (0, 1)):
            ax.imshow(cal_views[k])
            c = vision.find_chessboard(cal_views[k], (9, 6))
            ax.plot(c[:, 0], c[:, 1], "r+", ms=6)
            ax.set_axis_off()
        axes[0].set_title(f"calibration: fx {cal.K.fx:.2f} (true {truth.fx:g}), fy {cal.K.fy:.2f}", fontsize=9)
        axes[1].set_title(
            f"cx {cal.K.cx:.2f} (true {truth.cx:g}), cy {cal.K.cy:.2f} (true {truth.cy:g}), RMS {cal.rms_px:.3f} px",
            fontsize=9,
        )
        fig.suptitle("Figure P.2")
        return fig

    sec.figures.append(
        Figure(
            "P.2",
            "Intrinsics from a chessboard (OpenCV calibrateCamera, pinhole model): rendered views with the "
            "detected inner corners",
            {
                "board": "9 x 6 inner corners, 25 mm",
                "views": len(cal_views),
                "used": len(cal.used),
                "RMS reprojection [px]": round(cal.rms_px, 4),
            },
            fp2,
        )
    )

    study = _marker_study()

    def fp3():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10.5, 3.8), constrained_layout=True)
        px = [r["px"] for r, _, _ in study]
        axes[0].loglog(px, [r["rvc_rms"] for r, _, _ in study], "o-", label="rvc detect_markers")
        if all(r["cv_rms"] is not None for r, _, _ in study):
            axes[0].loglog(px, [r["cv_rms"] for r, _, _ in study], "s-", label="OpenCV ArucoDetector (defaults)")
        axes[0].minorticks_off()
        axes[0].set_xticks(px, [str(p) for p in px])
        axes[0].set_xlabel("marker width [px]")
        axes[0].set_ylabel("corner RMS error vs truth [px]")
        axes[0].set_title("rendered 6X6 boards, blur 0.6 px, noise 2 grey levels", fontsize=9)
        axes[0].legend(fontsize=8)
        _, view, found = study[1]
        lo = np.floor(view.corners.reshape(-1, 2).min(axis=0) - 12).astype(int)
        hi = np.ceil(view.corners.reshape(-1, 2).max(axis=0) + 12).astype(int)
        crop = view.image[max(lo[1], 0) : hi[1], max(lo[0], 0) : hi[0]]
        off = np.maximum(lo, 0)
        axes[1].imshow(crop, cmap="gray", vmin=0, vmax=255)
        t, c = view.corners.reshape(-1, 2) - off, found.corners.reshape(-1, 2) - off
        axes[1].plot(*t.T, "o", mfc="none", mec="tab:green", ms=9, label="truth")
        axes[1].plot(*c.T, "r+", ms=9, label="rvc")
        axes[1].set_title(f"{study[1][0]['px']} px markers (cells of {study[1][0]['px'] / 8:.1f} px)", fontsize=9)
        axes[1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))  # beside the crop, off its corners
        axes[1].set_axis_off()
        fig.suptitle("Figure P.3")
        return fig

    def fmt(v):
        return "n/a (no cv2)" if v is None else round(v, 3)

    sec.figures.append(
        Figure(
            "P.3",
            "ArUco corners per marker size: rvc.vision.detect_markers (OpenCV's quads, then lines fitted to the "
            "marker's outer edges within its one-cell border) against OpenCV's default detector, both against "
            "the rendering's true corners; marker_pose's median rotation error",
            {
                f"{r['px']} px: corner RMS [px] rvc / OpenCV": f"{fmt(r['rvc_rms'])} / {fmt(r['cv_rms'])}"
                for r, _, _ in study
            }
            | {
                f"{r['px']} px: grid homography RMS [px] rvc / OpenCV": f"{fmt(r['rvc_grid'])} / {fmt(r['cv_grid'])}"
                for r, _, _ in study
            }
            | {"marker_pose median rotation error [deg]": [round(r["rot_deg"], 3) for r, _, _ in study]},
            fp3,
        )
    )
    return sec
