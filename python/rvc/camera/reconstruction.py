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
- ``report.json``: which images were registered, the camera mode, the stages' times and
  the statistics; ``dense_failed`` holds the error when the dense stage failed.
- ``dense.ply`` (with ``dense_normals.npy``) and ``mesh.ply`` from the dense stage.

Cameras (``camera_mode``): ``"single"``, one camera shared by every image (all of one
size); ``"per_size"``, one camera for each image size; ``"per_image"``, one camera for
each image (zooming lenses, photos from several phones). The default is ``"single"`` when
every image has one size and ``"per_size"`` otherwise.

Reproducibility: the same photos, options and ``seed`` give the same model (the same
registered images and points, the same poses) on one machine and pycolmap build. With
``deterministic=True`` (the default) matching and mapping run on one thread and every
random choice is seeded from ``seed`` (pycolmap's generator, the RANSAC of the geometric
verification, the mapper). SIFT extraction uses every core either way: each image's
features do not depend on it, only the ids COLMAP gives the images (in the order its
threads finish), and those are renumbered afterwards in the order one thread reads the
images (by image size, then in input order). Matching and
mapping on several threads depend on the order in which the threads finish: two runs of 8 small
photos gave poses 1e-4 of the scene apart, and on hard sets a different number of
registered images. ``deterministic=False`` uses every core (faster on large sets on an
idle machine) and gives up that promise. Nothing is promised across pycolmap versions,
BLAS builds or CPUs. The dense stage (SGBM, voxel fusion, Poisson) repeats given the same
sparse model.

Third-party logging (COLMAP's glog lines on stderr, PCL's Poisson messages on stdout) is
silenced unless ``verbose=True``; the progress bars are rvc's and stay.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import time
import warnings
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from rvc._camera import Intrinsics, Pose, undistort_image
from rvc._camera import undistort_points as _undistort_points
from rvc.errors import DenseStageWarning, IntrinsicsWarning, InvalidInputError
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
    "CAMERA_MODES",
    "PRINCIPAL_POINT_OFFSET",
]

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp")
CAMERA_MODES = ("single", "per_size", "per_image")
# Given intrinsics whose principal point lies farther than this fraction of the image
# width (or height) from the image centre are likely for another image size: a warning.
PRINCIPAL_POINT_OFFSET = 0.2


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


def load_reconstruction(path: str | os.PathLike) -> Reconstruction:
    """A reconstruction from the files :func:`reconstruct` wrote into `path`: cameras,
    sparse cloud and visibility, and the dense cloud and mesh when they are there (the
    files' code is in :mod:`rvc.camera.reconstruction_io`)."""
    from rvc.camera import reconstruction_io

    return reconstruction_io.load_reconstruction(path)


def _camera_groups(paths: Sequence[str], sizes: Sequence[tuple], camera_mode: str | None) -> tuple[str, list]:
    """The camera mode (the default resolved) and the images by size, sizes in increasing
    order (each group one extraction call: one camera, or one per image)."""
    distinct = sorted(set(sizes))
    if camera_mode is None:
        camera_mode = "single" if len(distinct) == 1 else "per_size"
    if camera_mode not in CAMERA_MODES:
        raise InvalidInputError(f"camera_mode={camera_mode!r} must be one of {', '.join(map(repr, CAMERA_MODES))}")
    if camera_mode == "single" and len(distinct) > 1:
        listed = ", ".join(f"{w} x {h}" for w, h in distinct)
        raise InvalidInputError(
            f"camera_mode='single' shares one camera, so the images must share one size; got {len(distinct)} sizes "
            f"({listed}): use camera_mode='per_size' or 'per_image'"
        )
    groups = [(size, [p for p, s in zip(paths, sizes) if s == size]) for size in distinct]
    return camera_mode, groups


def _check_fits(K, width: int, height: int) -> None:
    """InvalidInputError for a principal point outside the image; IntrinsicsWarning when it
    is farther than PRINCIPAL_POINT_OFFSET of the size from the centre."""
    if not (-0.5 <= K.cx <= width - 0.5 and -0.5 <= K.cy <= height - 0.5):
        raise InvalidInputError(
            f"intrinsics: the principal point (cx, cy) = ({K.cx:g}, {K.cy:g}) lies outside the {width} x {height} "
            f"image (cx in [-0.5, {width - 0.5:g}], cy in [-0.5, {height - 0.5:g}]): K is for another image size"
        )
    dx = abs(K.cx - (width - 1) / 2) / width
    dy = abs(K.cy - (height - 1) / 2) / height
    if max(dx, dy) > PRINCIPAL_POINT_OFFSET:
        warnings.warn(
            f"intrinsics: the principal point ({K.cx:g}, {K.cy:g}) is {100 * dx:.0f}% of the width and "
            f"{100 * dy:.0f}% of the height from the centre of the {width} x {height} image (more than "
            f"{100 * PRINCIPAL_POINT_OFFSET:.0f}%): K is likely for another image size",
            IntrinsicsWarning,
            stacklevel=4,
        )


def _intrinsics_by_size(intrinsics, sizes: Sequence[tuple]) -> dict | None:
    """The Intrinsics of every image size, each checked against its size."""
    from rvc.camera.intrinsics import as_intrinsics

    if intrinsics is None:
        return None
    if isinstance(intrinsics, Mapping):
        table = {}
        for key, K in intrinsics.items():
            try:
                if isinstance(key, str) or len(key) != 2:
                    raise TypeError
                w, h = (int(v) for v in key)
            except (TypeError, ValueError):
                raise InvalidInputError(f"intrinsics: the key {key!r} must be an image size (width, height)") from None
            table[(w, h)] = as_intrinsics(K)
        missing = sorted(set(sizes) - set(table))
        if missing:
            raise InvalidInputError(
                f"intrinsics: no K for the image size {missing[0][0]} x {missing[0][1]} "
                f"(given for {', '.join(f'{w} x {h}' for w, h in sorted(table)) or 'none'})"
            )
    else:
        K = as_intrinsics(intrinsics)
        table = {size: K for size in set(sizes)}
    for w, h in sorted(set(sizes)):
        _check_fits(table[(w, h)], w, h)
    return table


@contextlib.contextmanager
def _third_party_logging(verbose: bool) -> Iterator[None]:
    """COLMAP's glog output on stderr, errors only unless verbose; restored afterwards."""
    import pycolmap

    log = pycolmap.logging
    saved = (log.minloglevel, log.verbose_level)
    if not verbose:
        log.minloglevel = int(log.ERROR)
        log.verbose_level = 0
    try:
        yield
    finally:
        log.minloglevel, log.verbose_level = saved


def reconstruct(
    images,
    out_dir: str | os.PathLike,
    *,
    intrinsics=None,
    camera_mode: str | None = None,
    matcher: str = "exhaustive",
    overlap: int = 10,
    loop: bool = False,
    upsample: bool | None = None,
    dense: bool = True,
    mesh: bool = True,
    texture: bool = True,
    dense_options: DenseOptions | None = None,  # see rvc.camera.dense
    max_features: int = 8192,
    seed: int = 0,
    deterministic: bool = True,
    verbose: bool = False,
    progress: ProgressLike = True,
    stream=None,
) -> Reconstruction:
    """Cameras and a sparse cloud from photos: pycolmap on the CPU (SIFT, exhaustive or
    sequential matching, incremental mapping).

    `matcher="sequential"` matches each image only with the next `overlap` ones in the
    order of `images` (a folder: sorted file names) and with those 2^k further on
    (:func:`rvc.camera.matching.sequential_pairs`); `loop` closes the sequence (photos all
    around an object). For photos taken in order it is much faster than ``"exhaustive"``.
    `upsample` doubles every image before SIFT's first octave (COLMAP's default); None
    (the default) does so for images under 0.5 Mpx only
    (:data:`rvc.camera.matching.UPSAMPLE_BELOW_PIXELS`).

    `camera_mode` is ``"single"`` (one camera for every image; they must share one size),
    ``"per_size"`` (one camera per image size) or ``"per_image"``; by default ``"single"``
    when the images share one size, ``"per_size"`` otherwise. With `intrinsics` (an
    Intrinsics or 3 x 3 K in OpenCV's pixel convention, or a mapping from image size
    ``(width, height)`` to one) the cameras are fixed pinholes; without, COLMAP estimates
    a simple radial camera for each. A principal point outside its image raises
    InvalidInputError; one farther than PRINCIPAL_POINT_OFFSET (20%) of the image size from
    its centre gives an IntrinsicsWarning (K likely for another size).

    `seed` (>= 0) seeds every random choice; with `deterministic` the same input gives the
    same model (see the module's notes). `verbose` lets COLMAP and PCL log.

    With `dense`, :func:`densify` follows (`mesh`, `texture` passed on). When it fails,
    the sparse result is returned all the same, with a DenseStageWarning and the error in
    report.json (``dense_failed``).

    Raises InvalidInputError for fewer than 3 images, unreadable files, or when fewer than
    3 images register (the partial results stay in out_dir, report.json lists them)."""
    import pycolmap

    from rvc.camera.dense import DenseOptions, densify
    from rvc.camera.matching import renumber_images, sequential_pairs, upsamples, write_pairs
    from rvc.camera.reconstruction_io import export, write_report

    if matcher not in ("exhaustive", "sequential"):
        raise InvalidInputError(f"matcher='{matcher}' must be 'exhaustive' or 'sequential'")
    if matcher == "sequential":
        sequential_pairs([], overlap)  # InvalidInputError for a bad overlap, before any work
    if upsample is not None and not isinstance(upsample, (bool, np.bool_)):
        raise InvalidInputError(f"upsample={upsample!r} must be True, False or None")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**31:
        raise InvalidInputError(f"seed={seed!r} must be an integer in [0, 2**31)")
    if isinstance(max_features, bool) or not isinstance(max_features, (int, np.integer)) or max_features < 16:
        raise InvalidInputError(f"max_features={max_features!r} must be an integer of at least 16")
    if dense_options is not None:
        dense_options.validate()
    elif dense:
        dense_options = DenseOptions()
    paths = _list_images(images)
    sizes = _check_readable(paths)
    camera_mode, groups = _camera_groups(paths, sizes, camera_mode)
    K_of_size = _intrinsics_by_size(intrinsics, sizes)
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
    extraction = pycolmap.FeatureExtractionOptions()
    threads = 1 if deterministic else -1
    extraction.sift.max_num_features = int(max_features)
    extraction.num_threads = -1  # every core: the features do not depend on it (renumbered below)
    matching = pycolmap.FeatureMatchingOptions()
    matching.num_threads = threads
    verification = pycolmap.TwoViewGeometryOptions()
    verification.ransac.random_seed = int(seed)
    report = {
        "images": [os.path.basename(p) for p in paths],
        "camera_mode": camera_mode,
        "seed": int(seed),
        "deterministic": bool(deterministic),
        "times_s": {},
    }
    stages = ["features", "matching", "mapping", "export"]
    cpu = pycolmap.Device.cpu
    with track(progress, len(stages), "rvc reconstruct", stream) as bar, _third_party_logging(verbose):
        pycolmap.set_random_seed(int(seed))
        t = time.perf_counter()
        bar.update(f"SIFT features of {len(paths)} images")
        for (w, h), group in groups:
            reader = pycolmap.ImageReaderOptions()
            extraction.sift.first_octave = -1 if upsamples(w, h, upsample) else 0
            if extraction.sift.first_octave < 0:
                report.setdefault("sift_upsampled_sizes", []).append(f"{w} x {h}")
            if K_of_size is not None:
                K = K_of_size[(w, h)]
                reader.camera_model = "PINHOLE"
                reader.camera_params = f"{K.fx!r},{K.fy!r},{K.cx + 0.5!r},{K.cy + 0.5!r}"
            # One call per size: SINGLE makes one camera for the call, PER_IMAGE one per image.
            pycolmap.extract_features(
                db,
                image_dir,
                image_names=[os.path.basename(p) for p in group],
                camera_mode=pycolmap.CameraMode.PER_IMAGE if camera_mode == "per_image" else pycolmap.CameraMode.SINGLE,
                reader_options=reader,
                extraction_options=extraction,
                device=cpu,
            )
        renumber_images(db, [os.path.basename(p) for _, group in groups for p in group])
        report["times_s"]["features"] = time.perf_counter() - t
        t = time.perf_counter()
        bar.update(f"{matcher} matching")
        if matcher == "exhaustive":
            pycolmap.match_exhaustive(db, matching_options=matching, verification_options=verification, device=cpu)
            report["pairs"] = len(paths) * (len(paths) - 1) // 2
        else:
            pairs = sequential_pairs(report["images"], overlap, bool(loop))
            pairs_file = os.path.join(work, "pairs.txt")
            write_pairs(pairs_file, pairs)
            pycolmap.match_image_pairs(
                db,
                matching_options=matching,
                pairing_options=pycolmap.ImportedPairingOptions(match_list_path=pairs_file),
                verification_options=verification,
                device=cpu,
            )
            report["pairs"] = len(pairs)
        report["times_s"]["matching"] = time.perf_counter() - t
        t = time.perf_counter()
        bar.update("incremental mapping")
        options = pycolmap.IncrementalPipelineOptions()
        options.random_seed = int(seed)
        options.num_threads = threads
        if K_of_size is not None:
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
        report["cameras"] = int(best.num_cameras())
        report["points"] = int(best.num_points3D())
        report["mean_reprojection_error_px"] = float(best.compute_mean_reprojection_error())
        result = export(best, out, paths, report)
    if dense:
        try:
            result = densify(
                result, dense_options, mesh=mesh, texture=texture, verbose=verbose, progress=progress, stream=stream
            )
        except Exception as e:  # any failure there leaves the sparse model standing
            result.report["dense_failed"] = f"{type(e).__name__}: {e}"
            write_report(result)
            warnings.warn(
                f"the dense stage failed ({type(e).__name__}: {e}); the sparse model is kept in {out!r} "
                "(report.json: dense_failed)",
                DenseStageWarning,
                stacklevel=2,
            )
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
    import importlib

    if name in ("DenseOptions", "densify", "best_view_colors"):  # the dense stage, in rvc.camera.dense
        return getattr(importlib.import_module("rvc.camera.dense"), name)
    raise AttributeError(f"module 'rvc.camera.reconstruction' has no attribute {name!r}")
