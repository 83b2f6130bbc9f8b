"""Object-to-camera pose from a reference model: the workflow of report section 2.6.

A reference model is one image of the object with known intrinsics K and pose (R, t) and
a 3D point for each of its SIFT keypoints. The points come from the object's model (a
mesh or a point cloud): the model points visible in the reference image are found with a
z-buffer, and each keypoint takes the 3D point under it. A new image of the object is then
located by matching its SIFT features to the reference ones (Lowe's ratio test) and
solving the 2D-3D correspondences with Fiore's method inside RANSAC, refined by
Levenberg-Marquardt.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from rvc._camera import Intrinsics, Pose, detect_sift, match_descriptors, pnp_ransac, project, render_mesh
from rvc._repr import short_repr
from rvc.errors import InvalidInputError

__all__ = ["ReferenceModel", "Localization", "visible_points", "plot_localization", "plot_cameras"]


def _check_image(image: np.ndarray, name: str = "image") -> np.ndarray:
    a = np.asarray(image)
    if a.dtype != np.uint8 or a.ndim not in (2, 3) or (a.ndim == 3 and a.shape[2] != 3) or a.size == 0:
        raise InvalidInputError(
            f"{name} must be a non-empty (H, W) or (H, W, 3) uint8 image, got shape {a.shape} dtype {a.dtype}"
        )
    return a


def visible_points(
    points: np.ndarray,
    K: Intrinsics,
    pose: Pose,
    width: int,
    height: int,
    *,
    depth: np.ndarray | None = None,
    tolerance: float | None = None,
    splat_px: int = 1,
) -> np.ndarray:
    """Boolean mask of the model points that a camera sees: in front of it, inside the
    image and not hidden. With a `depth` map (H, W) a point is visible where its depth is
    within `tolerance` (relative, default 1 %) of the map at its pixel; without one, the
    points build their own z-buffer, each splatted over (2 splat_px + 1)^2 pixels with the
    nearest depth winning, which needs about a point per pixel to close the surface, and a
    larger default tolerance (3 %) for surfaces seen at a slant, whose depth changes across
    the splat. Points closer than the tolerance to an occluding edge are ambiguous.
    """
    if tolerance is None:
        tolerance = 0.01 if depth is not None else 0.03
    P = np.asarray(points, dtype=float)
    if P.ndim != 2 or P.shape[1] != 3:
        raise InvalidInputError(f"points must have shape (N, 3), got {P.shape}")
    uv = project(P, K, pose)
    z = P @ pose.R[2] + pose.t[2]
    iu = np.rint(uv[:, 0])
    iv = np.rint(uv[:, 1])
    inside = (z > 0) & (iu >= 0) & (iu < width) & (iv >= 0) & (iv < height)
    idx = np.flatnonzero(inside)
    pix = iv[idx].astype(np.int64) * width + iu[idx].astype(np.int64)
    if depth is None:
        zbuf = np.full(width * height, np.inf)
        for dv in range(-splat_px, splat_px + 1):
            for du in range(-splat_px, splat_px + 1):
                u2 = iu[idx].astype(np.int64) + du
                v2 = iv[idx].astype(np.int64) + dv
                ok = (u2 >= 0) & (u2 < width) & (v2 >= 0) & (v2 < height)
                np.minimum.at(zbuf, v2[ok] * width + u2[ok], z[idx][ok])
    else:
        zbuf = np.asarray(depth, dtype=float).ravel()
        if zbuf.size != width * height:
            raise InvalidInputError(f"depth has {zbuf.size} pixels, the image {width} x {height}")
    out = np.zeros(len(P), bool)
    out[idx] = z[idx] <= zbuf[pix] * (1.0 + tolerance)
    return out


@short_repr
@dataclass
class Localization:
    """The pose of a new image and the evidence for it: matched keypoints (points2d) and
    their model points (points3d), the RANSAC inliers among them, their RMS reprojection
    error, and the number of matches that passed the ratio test."""

    pose: Pose
    points2d: np.ndarray
    points3d: np.ndarray
    inliers: np.ndarray
    rms_px: float
    matches: int
    K: Intrinsics

    @property
    def reprojected(self) -> np.ndarray:
        return project(self.points3d, self.K, self.pose)


@short_repr
@dataclass
class ReferenceModel:
    """A reference image with K, its true pose, and SIFT keypoints with 3D model points."""

    image: np.ndarray
    K: Intrinsics
    pose: Pose
    keypoints: np.ndarray  # (N, 2) pixels
    descriptors: np.ndarray  # (N, 128) float32
    points3d: np.ndarray  # (N, 3) model points, world frame

    @staticmethod
    def _sift(image, max_features, contrast_threshold):
        return detect_sift(_check_image(image), max_features=max_features, contrast_threshold=contrast_threshold)

    @classmethod
    def from_mesh(
        cls,
        image: np.ndarray,
        K: Intrinsics,
        pose: Pose,
        vertices: np.ndarray,
        faces: np.ndarray,
        *,
        max_features: int = 0,
        contrast_threshold: float = 0.04,
        max_depth_step: float = 0.01,
    ) -> ReferenceModel:
        """Each keypoint is back-projected through the mesh's z-buffer in the reference view
        (bilinear depth at its subpixel position); keypoints on a depth discontinuity (the
        four depths differ by more than `max_depth_step`, relative) or off the mesh are
        dropped."""
        img = _check_image(image)
        h, w = img.shape[:2]
        colors = np.zeros((len(np.asarray(vertices)), 3), np.uint8)
        depth = render_mesh(vertices, faces, K, pose, width=w, height=h, colors=colors, supersample=1).depth
        f = cls._sift(img, max_features, contrast_threshold)
        kp = f.keypoints
        x0 = np.floor(kp[:, 0]).astype(np.int64)
        y0 = np.floor(kp[:, 1]).astype(np.int64)
        ok = (x0 >= 0) & (y0 >= 0) & (x0 + 1 < w) & (y0 + 1 < h)
        x0, y0, kp_ok = x0[ok], y0[ok], kp[ok]
        d = np.stack([depth[y0, x0], depth[y0, x0 + 1], depth[y0 + 1, x0], depth[y0 + 1, x0 + 1]], axis=1)
        finite = np.isfinite(d).all(axis=1)
        d = np.where(np.isfinite(d), d, 1.0)
        smooth = finite & ((d.max(axis=1) - d.min(axis=1)) <= max_depth_step * d.min(axis=1))
        fx, fy = kp_ok[:, 0] - x0, kp_ok[:, 1] - y0
        z = (1 - fy) * ((1 - fx) * d[:, 0] + fx * d[:, 1]) + fy * ((1 - fx) * d[:, 2] + fx * d[:, 3])
        rays = np.stack([(kp_ok[:, 0] - K.cx) / K.fx, (kp_ok[:, 1] - K.cy) / K.fy, np.ones(len(kp_ok))], axis=1)
        cam = rays * z[:, None]
        world = (cam - pose.t) @ pose.R  # R^T (x_cam - t)
        keep = np.flatnonzero(ok)[smooth]
        return cls(img, K, pose, kp[keep], f.descriptors[keep], world[smooth])

    @classmethod
    def from_points(
        cls,
        image: np.ndarray,
        K: Intrinsics,
        pose: Pose,
        points: np.ndarray,
        *,
        max_px: float = 1.0,
        max_features: int = 0,
        contrast_threshold: float = 0.04,
        depth: np.ndarray | None = None,
        splat_px: int = 1,
    ) -> ReferenceModel:
        """Each keypoint takes the nearest (in the image) of the visible model points (see
        :func:`visible_points`) that project within `max_px` of it and lie on the surface
        nearest the camera there (within 1 % of the smallest depth); keypoints with none
        are dropped. The cloud should be dense: about a point per pixel."""
        img = _check_image(image)
        h, w = img.shape[:2]
        P = np.asarray(points, dtype=float)
        vis = visible_points(P, K, pose, w, h, depth=depth, splat_px=splat_px)
        Pv = P[vis]
        if len(Pv) == 0:
            raise InvalidInputError("no model point is visible in the reference image")
        uv = project(Pv, K, pose)
        f = cls._sift(img, max_features, contrast_threshold)
        kp = f.keypoints
        zv = Pv @ pose.R[2] + pose.t[2]
        # Grid of cells of max_px: candidates for a keypoint are in its 3 x 3 neighbourhood.
        cell = max(float(max_px), 1e-6)
        ncols = int(np.floor(w / cell)) + 3
        key = (np.floor(uv[:, 1] / cell).astype(np.int64) + 1) * ncols + np.floor(uv[:, 0] / cell).astype(np.int64) + 1
        order = np.argsort(key, kind="stable")
        sorted_keys = key[order]
        kx = np.floor(kp[:, 0] / cell).astype(np.int64)
        ky = np.floor(kp[:, 1] / cell).astype(np.int64)
        cands = [[] for _ in range(len(kp))]
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                q = (ky + dy + 1) * ncols + (kx + dx + 1)
                lo = np.searchsorted(sorted_keys, q, "left")
                hi = np.searchsorted(sorted_keys, q, "right")
                for k in np.flatnonzero(hi > lo):
                    cands[k].append(order[lo[k] : hi[k]])
        best = np.full(len(kp), -1, np.int64)
        best_d = np.full(len(kp), np.inf)
        for k, c in enumerate(cands):
            if not c:
                continue
            c = np.concatenate(c)
            dist = np.hypot(uv[c, 0] - kp[k, 0], uv[c, 1] - kp[k, 1])
            c, dist = c[dist <= max_px], dist[dist <= max_px]
            if len(c) == 0:
                continue
            front = zv[c] <= zv[c].min() * 1.01  # the nearest surface under the keypoint
            j = np.argmin(np.where(front, dist, np.inf))
            best[k], best_d[k] = c[j], dist[j]
        keep = np.flatnonzero(best_d <= max_px)
        return cls(img, K, pose, kp[keep], f.descriptors[keep], Pv[best[keep]])

    @classmethod
    def from_reconstruction(
        cls, rec, image: str, *, max_px: float = 1.5, max_features: int = 0, contrast_threshold: float = 0.04
    ) -> ReferenceModel:
        """The report's workflow: the reference image, its K, R, t and its point visibility
        come from a reconstruction (rvc.camera.reconstruction). Each SIFT keypoint of the
        reference image takes the sparse point observed nearest to it, within `max_px`.
        A distorted camera's image and observations are undistorted first, so the model
        is a pinhole one with the camera's K (new images must be undistorted likewise)."""
        from PIL import Image

        from rvc.camera.reconstruction import _undistorted, undistort_points

        if not max_px > 0:
            raise InvalidInputError(f"max_px={max_px} must be positive")
        if image not in rec.cameras:
            raise InvalidInputError(f"image {image!r} is not registered in the reconstruction")
        cam = rec.cameras[image]
        with Image.open(os.path.join(rec.out_dir, "colmap", "images", image)) as im:
            img = _undistorted(np.asarray(im.convert("RGB")), cam)  # the pinhole view K describes
        _, uv, X = rec.observations(image)
        uv = undistort_points(uv, cam)
        f = cls._sift(img, max_features, contrast_threshold)
        kp = f.keypoints
        if len(uv) == 0 or len(kp) == 0:
            raise InvalidInputError(f"image {image!r} has no observed points or no keypoints")
        # Nearest observation of each keypoint, by a grid of max_px cells.
        best = np.full(len(kp), -1)
        best_d = np.full(len(kp), np.inf)
        order = np.lexsort((uv[:, 0], np.floor(uv[:, 1] / max_px)))
        rows = np.floor(uv[order, 1] / max_px)
        for k, (x, y) in enumerate(kp):
            r = np.floor(y / max_px)
            lo, hi = np.searchsorted(rows, r - 1, "left"), np.searchsorted(rows, r + 1, "right")
            cand = order[lo:hi]
            if len(cand) == 0:
                continue
            d = np.hypot(uv[cand, 0] - x, uv[cand, 1] - y)
            j = int(np.argmin(d))
            best[k], best_d[k] = cand[j], d[j]
        keep = np.flatnonzero(best_d <= max_px)
        return cls(img, cam.intrinsics, cam.pose, kp[keep], f.descriptors[keep], X[best[keep]])

    def __len__(self) -> int:
        return len(self.keypoints)

    def localize(
        self,
        image: np.ndarray,
        *,
        K: Intrinsics | None = None,
        ratio: float = 0.8,
        threshold_px: float = 2.0,
        seed: int = 0,
        max_features: int = 0,
        contrast_threshold: float = 0.04,
        min_inliers: int = 12,
    ) -> Localization:
        """The pose of the camera that took `image` (intrinsics K, by default the reference
        camera's). Raises InvalidInputError when fewer than `min_inliers` matches agree."""
        K = self.K if K is None else K
        f = self._sift(image, max_features, contrast_threshold)
        pairs = match_descriptors(f.descriptors, self.descriptors, ratio=ratio).pairs
        if len(pairs) < max(6, min_inliers):
            raise InvalidInputError(
                f"only {len(pairs)} features of the image match the reference model "
                f"(at least {max(6, min_inliers)} needed)"
            )
        x = f.keypoints[pairs[:, 0]]
        X = self.points3d[pairs[:, 1]]
        r = pnp_ransac(X, x, K, threshold_px=threshold_px, seed=seed)
        if len(r.inliers) < min_inliers:
            raise InvalidInputError(
                f"only {len(r.inliers)} of {len(pairs)} matches agree on a pose (min_inliers={min_inliers})"
            )
        return Localization(r.pose, x, X, r.inliers, r.rms_px, len(pairs), K)


def plot_localization(
    ax, image: np.ndarray, loc: Localization, *, title: str = "", inliers_only: bool = True, markersize: float = 3.0
) -> None:
    """The report's figure: detected feature points in red, the model points reprojected
    with the estimated pose in blue."""
    ax.imshow(image)
    sel = loc.inliers if inliers_only else np.arange(len(loc.points2d))
    d = loc.points2d[sel]
    r = loc.reprojected[sel]
    ax.plot(d[:, 0], d[:, 1], "o", mfc="none", mec="red", ms=markersize * 1.6, mew=0.8, label="detected")
    ax.plot(r[:, 0], r[:, 1], "+", color="blue", ms=markersize * 1.6, mew=0.8, label="reprojected")
    ax.set_title(title or f"{len(sel)} inliers of {loc.matches} matches, RMS {loc.rms_px:.2f} px", fontsize=8)
    ax.set_axis_off()


def _frustum(ax, pose: Pose, K: Intrinsics, width: int, height: int, scale: float, color, label=None, lw=1.0, ls="-"):
    corners = np.array([[0, 0], [width - 1, 0], [width - 1, height - 1], [0, height - 1]], float)
    rays = np.stack([(corners[:, 0] - K.cx) / K.fx, (corners[:, 1] - K.cy) / K.fy, np.ones(4)], axis=1) * scale
    world = (rays - pose.t) @ pose.R
    c = pose.center
    for p in world:
        ax.plot(*np.stack([c, p]).T, color=color, lw=lw, ls=ls)
    loop = np.vstack([world, world[:1]])
    ax.plot(*loop.T, color=color, lw=lw, ls=ls, label=label)


def plot_cameras(
    ax,
    poses: Sequence[Pose],
    K: Intrinsics,
    width: int,
    height: int,
    *,
    truth: Sequence[Pose] | None = None,
    points: np.ndarray | None = None,
    scale: float = 0.08,
    labels: Sequence[str] | None = None,
) -> None:
    """Camera frustums in 3D (estimated in blue, true in green dashed when given) around the
    model points."""
    if points is not None and len(points):
        P = np.asarray(points)
        step = max(1, len(P) // 3000)
        ax.scatter(P[::step, 0], P[::step, 1], P[::step, 2], s=0.5, c="0.5", depthshade=False)
    for k, p in enumerate(poses):
        _frustum(ax, p, K, width, height, scale, "tab:blue", "estimated" if k == 0 else None, lw=1.6)
        if labels is not None:
            ax.text(*p.center, f" {labels[k]}", fontsize=7)
    if truth is not None:
        for k, p in enumerate(truth):
            _frustum(ax, p, K, width, height, scale, "tab:green", "true" if k == 0 else None, lw=0.9, ls="--")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(fontsize=7, loc="upper left")
    try:
        ax.set_box_aspect((1, 1, 1))
        extent = np.array([p.center for p in poses])
        if points is not None and len(points):
            extent = np.vstack([extent, np.asarray(points)])
        lo, hi = extent.min(axis=0), extent.max(axis=0)
        mid, half = (lo + hi) / 2, (hi - lo).max() / 2 + scale
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_zlim(mid[2] - half, mid[2] + half)
    except AttributeError:  # older matplotlib
        pass
