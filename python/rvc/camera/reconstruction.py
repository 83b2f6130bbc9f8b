"""3D models from photos on the CPU: cameras and a sparse cloud by structure from motion
(pycolmap: SIFT, matching, incremental mapping), exported with every image's intrinsics
and pose and the point visibility in OpenCV's conventions.

Exported files (see :func:`load_reconstruction`):

- ``cameras.json``: per registered image its name, width, height, K (3 x 3), distortion
  (OpenCV's k1, k2, p1, p2, k3; empty for a pinhole camera) and the world-to-camera R, t
  (x_cam = R x_world + t; camera x right, y down, z forward); pixel centres at integer
  coordinates (COLMAP counts from the top-left corner of the top-left pixel, so its
  principal point is 0.5 larger).
- ``sparse.ply``: the points with their colours.
- ``visibility.csv``: ``point_id,image,u,v``, one row per observation of a point in an
  image, (u, v) in the same pixel convention.
- ``report.json``: which images were registered, the stages' times and the statistics.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from rvc._camera import Intrinsics, Pose, undistort_image
from rvc._camera import undistort_points as _undistort_points
from rvc.errors import InvalidInputError
from rvc.progress import ProgressLike, track

if TYPE_CHECKING:
    from rvc.camera.dense import DenseOptions
    from rvc.vision.mesh import Mesh

__all__ = [
    "CameraView",
    "Reconstruction",
    "reconstruct",
    "load_reconstruction",
    "IMAGE_SUFFIXES",
]

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp")


@dataclass
class CameraView:
    """One registered image: size, K (3, 3), OpenCV distortion, world-to-camera R, t."""

    name: str
    width: int
    height: int
    K: np.ndarray
    distortion: np.ndarray
    R: np.ndarray
    t: np.ndarray

    @property
    def pose(self) -> Pose:
        return Pose(self.R, self.t)

    def __repr__(self) -> str:
        c = self.center
        return (
            f"CameraView({self.name!r}, {self.width} x {self.height}, fx={self.K[0, 0]:.6g}, "
            f"center=[{c[0]:.4g}, {c[1]:.4g}, {c[2]:.4g}])"
        )

    @property
    def center(self) -> np.ndarray:
        return -self.R.T @ self.t

    @property
    def intrinsics(self) -> Intrinsics:
        return Intrinsics(self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2])


@dataclass
class Reconstruction:
    """Registered cameras, the sparse cloud and its visibility; dense results when made."""

    cameras: dict[str, CameraView]
    points: np.ndarray  # (N, 3)
    colors: np.ndarray  # (N, 3) uint8
    point_ids: np.ndarray  # (N,) ids used by the visibility
    visibility: dict[str, np.ndarray]  # point_id (M,), image (M,) names, u (M,), v (M,)
    images: list[str]  # every input image
    out_dir: str = ""
    report: dict = field(default_factory=dict)
    dense_points: np.ndarray | None = None  # (P, 3)
    dense_colors: np.ndarray | None = None  # (P, 3) uint8
    dense_normals: np.ndarray | None = None  # (P, 3), towards the cameras
    mesh: Mesh | None = None  # vertices (n, 3), faces (m, 3), colours (n, 3) uint8

    def __repr__(self) -> str:
        dense = "" if self.dense_points is None else f", dense_points={len(self.dense_points)}"
        mesh = "" if self.mesh is None else f", mesh_faces={len(self.mesh.faces)}"
        return (
            f"Reconstruction(registered={len(self.cameras)}/{len(self.images)}, points={len(self.points)}"
            f"{dense}{mesh}, out_dir={self.out_dir!r})"
        )

    @property
    def registered(self) -> list[str]:
        return sorted(self.cameras)

    def observations(self, image: str):
        """(point ids (k,), pixels (k, 2), points (k, 3)) of the points seen in `image`."""
        sel = self.visibility["image"] == image
        ids = self.visibility["point_id"][sel]
        rows = np.searchsorted(self.point_ids, ids)  # point_ids are increasing (as exported)
        uv = np.stack([self.visibility["u"][sel], self.visibility["v"][sel]], axis=1)
        return ids, uv, self.points[rows] if len(rows) else np.zeros((0, 3))


def _list_images(images: str | os.PathLike | Sequence[str | os.PathLike]) -> list[str]:
    if isinstance(images, (str, os.PathLike)):
        folder = os.fspath(images)
        if not os.path.isdir(folder):
            raise InvalidInputError(f"images: {folder!r} is not a folder")
        paths = sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.lower().endswith(IMAGE_SUFFIXES))
    else:
        paths = [os.fspath(p) for p in images]
    if len(paths) < 3:
        raise InvalidInputError(f"reconstruction needs at least 3 images, got {len(paths)}")
    names = [os.path.basename(p) for p in paths]
    if len(set(names)) != len(names):
        raise InvalidInputError("two images share a file name; give them distinct names")
    return paths


def _check_readable(paths: Sequence[str]) -> tuple:
    from PIL import Image

    sizes = []
    for p in paths:
        try:
            with Image.open(p) as im:
                im.load()
                sizes.append(im.size)
        except Exception as e:  # PIL raises many types for broken files
            raise InvalidInputError(f"cannot read image {p!r}: {e}") from None
    return sizes


def _opencv_distortion(cam) -> np.ndarray:
    model = cam.model_name
    p = np.asarray(cam.params, dtype=float)
    if model in ("PINHOLE", "SIMPLE_PINHOLE"):
        return np.zeros(0)
    if model == "SIMPLE_RADIAL":
        return np.array([p[3], 0.0, 0.0, 0.0, 0.0])
    if model == "RADIAL":
        return np.array([p[3], p[4], 0.0, 0.0, 0.0])
    if model == "OPENCV":
        return np.array([p[4], p[5], p[6], p[7], 0.0])
    raise InvalidInputError(f"camera model {model} has no OpenCV equivalent here")


def _export(rec, out_dir: str, images: list[str], report: dict) -> Reconstruction:

    cameras: dict[str, CameraView] = {}
    for img in rec.images.values():
        if not img.has_pose:
            continue
        cam = rec.cameras[img.camera_id]
        K = np.array(cam.calibration_matrix(), dtype=float)
        K[0, 2] -= 0.5  # COLMAP: pixel centres at half-integers
        K[1, 2] -= 0.5
        T = img.cam_from_world()
        cameras[img.name] = CameraView(
            img.name,
            int(cam.width),
            int(cam.height),
            K,
            _opencv_distortion(cam),
            np.array(T.rotation.matrix()),
            np.array(T.translation),
        )
    ids = np.array(sorted(rec.points3D), dtype=np.int64)
    pts = np.array([rec.points3D[i].xyz for i in ids], dtype=float).reshape(-1, 3)
    cols = np.array([rec.points3D[i].color for i in ids], dtype=np.uint8).reshape(-1, 3)
    vis_id, vis_img, vis_u, vis_v = [], [], [], []
    for i in ids:
        for e in rec.points3D[int(i)].track.elements:
            im = rec.images[e.image_id]
            xy = im.points2D[e.point2D_idx].xy
            vis_id.append(int(i))
            vis_img.append(im.name)
            vis_u.append(float(xy[0]) - 0.5)
            vis_v.append(float(xy[1]) - 0.5)
    visibility = {
        "point_id": np.array(vis_id, dtype=np.int64),
        "image": np.array(vis_img, dtype=object),
        "u": np.array(vis_u),
        "v": np.array(vis_v),
    }
    out = Reconstruction(cameras, pts, cols, ids, visibility, [os.path.basename(p) for p in images], out_dir, report)
    _write(out)
    return out


def _write(r: Reconstruction) -> None:
    from rvc import vision

    os.makedirs(r.out_dir, exist_ok=True)
    doc = {
        "convention": "x_cam = R x_world + t; x right, y down, z forward; pixel centres at integers",
        "images": [
            {
                "name": c.name,
                "width": c.width,
                "height": c.height,
                "K": c.K.tolist(),
                "distortion": c.distortion.tolist(),
                "R": c.R.tolist(),
                "t": c.t.tolist(),
            }
            for c in (r.cameras[n] for n in r.registered)
        ],
    }
    with open(os.path.join(r.out_dir, "cameras.json"), "w", encoding="utf-8") as fh:
        json.dump(doc, fh, indent=1)
    if len(r.points):
        vision.write_cloud(os.path.join(r.out_dir, "sparse.ply"), r.points, r.colors, binary=False)
    with open(os.path.join(r.out_dir, "visibility.csv"), "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["point_id", "image", "u", "v"])
        for p, im, u, v in zip(r.visibility["point_id"], r.visibility["image"], r.visibility["u"], r.visibility["v"]):
            w.writerow([int(p), im, f"{u:.4f}", f"{v:.4f}"])
    # The point ids of sparse.ply, in its order (PLY carries no ids).
    np.savetxt(os.path.join(r.out_dir, "sparse_ids.txt"), r.point_ids, fmt="%d")
    with open(os.path.join(r.out_dir, "report.json"), "w", encoding="utf-8") as fh:
        json.dump(r.report, fh, indent=1)


def load_reconstruction(path: str | os.PathLike) -> Reconstruction:
    """A reconstruction from the files :func:`reconstruct` wrote into `path`."""
    from rvc import vision

    folder = os.fspath(path)
    try:
        with open(os.path.join(folder, "cameras.json"), encoding="utf-8") as fh:
            doc = json.load(fh)
    except OSError as e:
        raise InvalidInputError(f"no reconstruction in {folder!r}: {e}") from None
    cameras = {
        d["name"]: CameraView(
            d["name"],
            int(d["width"]),
            int(d["height"]),
            np.array(d["K"], float),
            np.array(d["distortion"], float),
            np.array(d["R"], float),
            np.array(d["t"], float),
        )
        for d in doc["images"]
    }
    ply = os.path.join(folder, "sparse.ply")
    if os.path.exists(ply):
        pts, cols = vision.read_cloud(ply)
        pts = pts.astype(float)
        ids = np.loadtxt(os.path.join(folder, "sparse_ids.txt"), dtype=np.int64, ndmin=1)
    else:
        pts, cols, ids = np.zeros((0, 3)), np.zeros((0, 3), np.uint8), np.zeros(0, np.int64)
    vis = {"point_id": [], "image": [], "u": [], "v": []}
    with open(os.path.join(folder, "visibility.csv"), newline="", encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            vis["point_id"].append(int(row["point_id"]))
            vis["image"].append(row["image"])
            vis["u"].append(float(row["u"]))
            vis["v"].append(float(row["v"]))
    visibility = {
        "point_id": np.array(vis["point_id"], dtype=np.int64),
        "image": np.array(vis["image"], object),
        "u": np.array(vis["u"]),
        "v": np.array(vis["v"]),
    }
    report = {}
    if os.path.exists(os.path.join(folder, "report.json")):
        with open(os.path.join(folder, "report.json"), encoding="utf-8") as fh:
            report = json.load(fh)
    return Reconstruction(
        cameras,
        pts,
        cols if cols is not None else np.zeros((len(pts), 3), np.uint8),
        ids,
        visibility,
        report.get("images", sorted(cameras)),
        folder,
        report,
    )


def reconstruct(
    images,
    out_dir: str | os.PathLike,
    *,
    intrinsics=None,
    matcher: str = "exhaustive",
    dense: bool = True,
    mesh: bool = True,
    texture: bool = True,
    dense_options: DenseOptions | None = None,  # see rvc.camera.dense
    max_features: int = 8192,
    seed: int = 0,
    progress: ProgressLike = True,
    stream=None,
) -> Reconstruction:
    """Cameras and a sparse cloud from photos: pycolmap on the CPU (SIFT, exhaustive or
    sequential matching, incremental mapping; one camera for every image). With
    `intrinsics` (an Intrinsics or 3 x 3 K in OpenCV's pixel convention) the camera is a
    fixed pinhole; without, COLMAP estimates a simple radial camera.

    With `dense`, :func:`densify` follows (`mesh`, `texture` passed on).

    Raises InvalidInputError for fewer than 3 images, unreadable files, or when fewer than
    3 images register (the partial results stay in out_dir, report.json lists them)."""
    import pycolmap

    from rvc.camera.intrinsics import as_intrinsics

    if matcher not in ("exhaustive", "sequential"):
        raise InvalidInputError(f"matcher='{matcher}' must be 'exhaustive' or 'sequential'")
    paths = _list_images(images)
    sizes = _check_readable(paths)
    if len(set(sizes)) != 1:
        raise InvalidInputError(f"the images must share one size (one camera); got {sorted(set(sizes))}")
    out = os.fspath(out_dir)
    work = os.path.join(out, "colmap")
    image_dir = os.path.join(work, "images")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(image_dir)
    for p in paths:
        dst = os.path.join(image_dir, os.path.basename(p))
        try:
            os.link(p, dst)
        except OSError:
            shutil.copyfile(p, dst)
    db = os.path.join(work, "database.db")
    reader = pycolmap.ImageReaderOptions()
    if intrinsics is not None:
        K = as_intrinsics(intrinsics)
        reader.camera_model = "PINHOLE"
        reader.camera_params = f"{K.fx!r},{K.fy!r},{K.cx + 0.5!r},{K.cy + 0.5!r}"
    extraction = pycolmap.FeatureExtractionOptions()
    extraction.sift.max_num_features = int(max_features)
    report = {"images": [os.path.basename(p) for p in paths], "times_s": {}}
    stages = ["features", "matching", "mapping", "export"]
    cpu = pycolmap.Device.cpu
    with track(progress, len(stages), "rvc reconstruct", stream) as bar:
        t = time.perf_counter()
        bar.update(f"SIFT features of {len(paths)} images")
        pycolmap.extract_features(
            db,
            image_dir,
            camera_mode=pycolmap.CameraMode.SINGLE,
            reader_options=reader,
            extraction_options=extraction,
            device=cpu,
        )
        report["times_s"]["features"] = time.perf_counter() - t
        t = time.perf_counter()
        bar.update(f"{matcher} matching")
        if matcher == "exhaustive":
            pycolmap.match_exhaustive(db, device=cpu)
        else:
            pycolmap.match_sequential(db, device=cpu)
        report["times_s"]["matching"] = time.perf_counter() - t
        t = time.perf_counter()
        bar.update("incremental mapping")
        options = pycolmap.IncrementalPipelineOptions()
        options.random_seed = int(seed)
        if intrinsics is not None:
            options.ba_refine_focal_length = False
            options.ba_refine_principal_point = False
            options.ba_refine_extra_params = False
        sparse_dir = os.path.join(work, "sparse")
        os.makedirs(sparse_dir)
        models = pycolmap.incremental_mapping(db, image_dir, sparse_dir, options=options)
        report["times_s"]["mapping"] = time.perf_counter() - t
        bar.update("export")
        best = max(models.values(), key=lambda m: m.num_reg_images(), default=None)
        registered = sorted(img.name for img in best.images.values() if img.has_pose) if best else []
        report["registered"] = registered
        report["unregistered"] = sorted(set(report["images"]) - set(registered))
        report["models"] = len(models)
        if best is None or len(registered) < 3:
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "report.json"), "w", encoding="utf-8") as fh:
                json.dump(report, fh, indent=1)
            raise InvalidInputError(
                f"only {len(registered)} of {len(paths)} images registered ({', '.join(registered) or 'none'}): the "
                f"images share too few features; the partial results and report.json are in {out!r}"
            )
        report["points"] = int(best.num_points3D())
        report["mean_reprojection_error_px"] = float(best.compute_mean_reprojection_error())
        result = _export(best, out, paths, report)
    if dense:
        from rvc.camera.dense import densify

        result = densify(result, dense_options, mesh=mesh, texture=texture, progress=progress, stream=stream)
    return result


def _undistorted(image: np.ndarray, cam: CameraView) -> np.ndarray:
    """The image as a pinhole camera with the same K would see it (the image itself when
    the camera has no distortion)."""
    if not len(cam.distortion) or not np.any(cam.distortion):
        return image
    return undistort_image(image, cam.K, cam.distortion)


def undistort_points(uv: np.ndarray, cam: CameraView) -> np.ndarray:
    """Pixels (N, 2) of a distorted camera as its pinhole counterpart sees them (the inverse
    of OpenCV's distortion model by fixed-point iteration, in C++)."""
    uv = np.asarray(uv, dtype=float)
    if not len(cam.distortion) or not np.any(cam.distortion):
        return uv.copy()
    return _undistort_points(uv, cam.K, cam.distortion)


def __getattr__(name: str):
    if name in ("DenseOptions", "densify", "best_view_colors"):  # the dense stage, in rvc.camera.dense
        import importlib

        return getattr(importlib.import_module("rvc.camera.dense"), name)
    raise AttributeError(f"module 'rvc.camera.reconstruction' has no attribute {name!r}")
