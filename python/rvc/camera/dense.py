"""The dense stage of a reconstruction: depth maps of view pairs kept where they agree,
fused on a voxel grid, a Poisson mesh and vertex colours from the best-viewing camera.

The numerics are C++ (``rvc.camera``: pair_depth, consistent_depth, organized_normals,
fuse_voxels, poisson_mesh, best_view_colors); this module orchestrates them.
"""

from __future__ import annotations

import dataclasses
import os
import time
from dataclasses import dataclass

import numpy as np

from rvc._camera import best_view_colors as _best_view_colors
from rvc._camera import fuse_voxels
from rvc._vision import organized_normals
from rvc.camera.reconstruction import Reconstruction, _undistorted
from rvc.camera.reconstruction_io import write_dense, write_report
from rvc.errors import InvalidInputError
from rvc.progress import ProgressLike, track

__all__ = ["DenseOptions", "densify", "best_view_colors", "ViewDepth", "ViewPoints", "view_points", "view_tasks"]


@dataclass
class DenseOptions:
    neighbours: int = 3  # stereo partners per view; depths kept where two pairs agree
    min_angle_deg: float = 6.0  # partners' viewing directions differ by at least this
    max_angle_deg: float = 35.0  # and at most this
    tolerance: float = 0.01  # relative depth agreement between the pairs
    block_size: int = 5  # SGBM window
    uniqueness: int = 5  # SGBM uniqueness ratio (percent); the pair check removes the wrong ones
    voxel: float = 0.0  # fusion voxel (world units); 0: two pixels at the median depth
    poisson_depth: int = 8
    trim_voxels: float = 3.0  # mesh triangles farther than this many voxels from the cloud are cut
    # Each view's stereo search covers its sparse points' depths (1st to 99th percentile)
    # widened by this fraction; SGBM's time grows with the width.
    depth_margin: float = 0.1

    def validate(self) -> None:
        """InvalidInputError for options the dense stage would refuse, before any work."""
        checks = [
            ("neighbours", self.neighbours, isinstance(self.neighbours, int) and self.neighbours >= 2, ">= 2"),
            ("min_angle_deg", self.min_angle_deg, 0 <= self.min_angle_deg < 180, "in [0, 180)"),
            ("max_angle_deg", self.max_angle_deg, self.min_angle_deg < self.max_angle_deg <= 180, "in (min, 180]"),
            ("tolerance", self.tolerance, 0 < self.tolerance < 1, "in (0, 1)"),
            ("block_size", self.block_size, self.block_size in (3, 5, 7, 9, 11), "odd, in [3, 11]"),
            ("uniqueness", self.uniqueness, 0 <= self.uniqueness <= 100, "in [0, 100]"),
            ("voxel", self.voxel, np.isfinite(self.voxel) and self.voxel >= 0, "finite, >= 0 (0: automatic)"),
            ("poisson_depth", self.poisson_depth, self.poisson_depth in range(5, 13), "an integer in [5, 12]"),
            (
                "depth_margin",
                self.depth_margin,
                np.isfinite(self.depth_margin) and 0 <= self.depth_margin <= 1,
                "in [0, 1]",
            ),
            ("trim_voxels", self.trim_voxels, np.isfinite(self.trim_voxels) and self.trim_voxels >= 0, ">= 0"),
        ]
        for name, value, ok, limit in checks:
            if not ok:
                raise InvalidInputError(f"DenseOptions.{name}={value!r} must be {limit}")


def _partners(rec: Reconstruction, name: str, o: DenseOptions) -> list[str]:
    cam = rec.cameras[name]
    z = cam.R[2]
    cands = []
    for other, c in rec.cameras.items():
        if other == name:
            continue
        angle = np.degrees(np.arccos(np.clip(z @ c.R[2], -1, 1)))
        if o.min_angle_deg <= angle <= o.max_angle_deg:
            cands.append((np.linalg.norm(c.center - cam.center), other))
    return [n for _, n in sorted(cands)[: o.neighbours]]


def best_view_colors(
    rec: Reconstruction, vertices: np.ndarray, faces: np.ndarray, images: dict[str, np.ndarray]
) -> np.ndarray:
    """Vertex colours from the camera that sees each vertex most squarely: the mesh's own
    z-buffer in every view decides visibility, the angle between the vertex normal and the
    ray to the camera picks the view, the colour is read bilinearly there (C++)."""
    names = list(rec.cameras)
    cams = [rec.cameras[n] for n in names]
    return _best_view_colors(vertices, faces, [images[n] for n in names], [c.K for c in cams], [c.pose for c in cams])


@dataclass
class ViewDepth:
    """What the depth of one view needs: its grey image and colours, its camera, the depth
    range of its sparse points, and its stereo partners' grey images and cameras. On a
    cluster this is one task's input (the images are sent once per worker that needs them)."""

    name: str
    K: np.ndarray
    R: np.ndarray
    t: np.ndarray
    zmin: float
    zmax: float
    grey: np.ndarray  # (H, W) uint8
    rgb: np.ndarray  # (H, W, 3) uint8
    partners: list  # (grey, K, R, t) of each partner


@dataclass
class ViewPoints:
    """One view's agreed depths as world points (P, 3) float64, their normals (P, 3) towards
    the camera, colours (P, 3) uint8, and the view's pixel footprint at its median depth."""

    points: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    pixel_size: float


def view_points(task: ViewDepth, options: DenseOptions) -> ViewPoints | None:
    """Depth maps of a view against each partner (rectified SGBM), kept where two agree,
    back-projected with normals and colours into the world frame; None when fewer than two
    partners gave a map or no depth stands. A pure function of its input: the same on any
    machine with the same libraries, so a cluster's results equal the serial run's."""
    from rvc import vision
    from rvc._camera import Pose
    from rvc.camera import consistent_depth, pair_depth

    o = options
    pose = Pose(task.R, task.t)
    maps = []
    for g2, K2, R2, t2 in task.partners:
        try:
            maps.append(
                pair_depth(
                    task.grey,
                    task.K,
                    pose,
                    g2,
                    K2,
                    Pose(R2, t2),
                    zmin=task.zmin,
                    zmax=task.zmax,
                    block_size=o.block_size,
                    uniqueness=o.uniqueness,
                    max_disparities=768,
                ).depth
            )
        except InvalidInputError:
            continue
    if len(maps) < 2:
        return None
    # A depth stands where two of the partners' maps agree on it.
    d = np.full(maps[0].shape, np.nan, np.float32)
    for i in range(len(maps)):
        for j in range(i + 1, len(maps)):
            c = consistent_depth(maps[i], maps[j], tolerance=o.tolerance)
            d = np.where(np.isnan(d), c, d)
    K = task.K
    cloud = vision.cloud_from_depth(d, vision.Intrinsics(K[0, 0], K[1, 1], K[0, 2], K[1, 2]))
    normals = organized_normals(cloud.xyz)
    ok = cloud.valid & np.isfinite(normals).all(axis=-1)
    if not ok.any():
        return None
    P = cloud.xyz[ok].astype(float)
    return ViewPoints(
        (P - task.t) @ task.R,  # R^T (x - t)
        normals[ok] @ task.R,
        task.rgb[ok],
        float(np.median(P[:, 2]) / K[0, 0]),
    )


def view_tasks(rec: Reconstruction, options: DenseOptions, rgb: dict, grey: dict) -> list[ViewDepth]:
    """The depth task of every registered view with at least 10 sparse points, in name order."""
    tasks = []
    for n in rec.registered:
        cam = rec.cameras[n]
        _, _, X = rec.observations(n)
        if len(X) < 10:
            continue
        z = X @ cam.R[2] + cam.t[2]
        m = options.depth_margin
        zmin, zmax = float(np.percentile(z, 1)) / (1 + m), float(np.percentile(z, 99)) * (1 + m)
        partners = [(grey[p], rec.cameras[p].K, rec.cameras[p].R, rec.cameras[p].t) for p in _partners(rec, n, options)]
        tasks.append(ViewDepth(n, cam.K, cam.R, cam.t, zmin, zmax, grey[n], rgb[n], partners))
    return tasks


def _run_tasks(tasks: list[ViewDepth], o: DenseOptions, client, bar) -> list:
    """view_points of every task, in task order: here, or one task per view on a Dask client
    (each image scattered to the cluster once, the results gathered as they finish)."""
    from rvc.batch import run_many

    def done(i: int) -> None:
        bar.update(f"depth of {tasks[i].name}")

    if client is None:
        return run_many(view_points, [(task, o) for task in tasks], done=done)
    images = {id(a): a for task in tasks for a in [task.grey, task.rgb] + [p[0] for p in task.partners]}
    keys = list(images)
    remote = dict(zip(keys, client.scatter([images[k] for k in keys])))
    args = []
    for task in tasks:
        cameras = [(None, K, R, t) for _, K, R, t in task.partners]
        meta = dataclasses.replace(task, grey=None, rgb=None, partners=cameras)
        partners = [remote[id(p[0])] for p in task.partners]
        args.append((meta, remote[id(task.grey)], remote[id(task.rgb)], partners, o))
    return run_many(_view_points_remote, args, client=client, done=done)


def _view_points_remote(meta: ViewDepth, grey, rgb, partner_greys, options: DenseOptions) -> ViewPoints | None:
    """view_points on a worker: the images arrive as separate arguments (scattered once)."""
    task = dataclasses.replace(
        meta, grey=grey, rgb=rgb, partners=[(g, K, R, t) for g, (_, K, R, t) in zip(partner_greys, meta.partners)]
    )
    return view_points(task, options)


def densify(
    rec: Reconstruction,
    options: DenseOptions | None = None,
    *,
    mesh: bool = True,
    texture: bool = True,
    client=None,
    verbose: bool = False,
    progress: ProgressLike = True,
    stream=None,
) -> Reconstruction:
    """Dense cloud (and mesh) of a reconstruction: for every registered view, depth maps
    from its stereo partners (rvc's rectification, OpenCV's SGBM) kept where they agree,
    back-projected with normals and colours, fused on a voxel grid; then a Poisson mesh
    (PCL) trimmed to the cloud, its vertex colours from the best-viewing camera (`texture`)
    or from the nearest cloud point. Every view keeps its own intrinsics and size (photos of
    several cameras). Writes dense.ply (dense_normals.npy) and mesh.ply next to the sparse
    results; `verbose` lets PCL print its messages.

    `client`, a ``dask.distributed.Client``, runs the views' depths as one task each on its
    workers (:func:`view_points`; install ``rvc[dask]``): the result is the serial run's,
    bit for bit. Fusion and the mesh run here."""
    from PIL import Image

    from rvc import vision
    from rvc.camera import poisson_mesh

    o = options or DenseOptions()
    o.validate()
    image_dir = os.path.join(rec.out_dir, "colmap", "images")
    names = rec.registered
    grey, rgb = {}, {}
    for n in names:
        with Image.open(os.path.join(image_dir, n)) as im:
            a = _undistorted(np.asarray(im.convert("RGB")), rec.cameras[n])
        rgb[n] = a
        grey[n] = np.round(a @ [0.299, 0.587, 0.114]).astype(np.uint8)
    times = {}
    t0 = time.perf_counter()
    tasks = view_tasks(rec, o, rgb, grey)
    with track(progress, len(tasks) + (1 if mesh else 0), "rvc dense", stream) as bar:
        views = [v for v in _run_tasks(tasks, o, client, bar) if v is not None]
        pts = [v.points for v in views]
        nors = [v.normals for v in views]
        cols = [v.colors for v in views]
        depth_scale = [v.pixel_size for v in views]
        times["depth"] = time.perf_counter() - t0
        if not pts:
            raise InvalidInputError("no view had two stereo partners that agreed on a depth")
        P = np.concatenate(pts)
        N = np.concatenate(nors)
        C = np.concatenate(cols)
        voxel = o.voxel or 2.0 * float(np.median(depth_scale))
        fused = fuse_voxels(P, N, C, voxel=voxel)
        k = len(fused)
        rec.dense_points, rec.dense_normals, rec.dense_colors = fused.points, fused.normals, fused.colors
        write_dense(rec)
        rec.report["dense"] = {"points": int(k), "voxel": voxel, "views": len(pts)}
        if mesh:
            bar.update("Poisson mesh")
            t1 = time.perf_counter()
            surface = poisson_mesh(
                rec.dense_points,
                rec.dense_normals,
                rec.dense_colors,
                depth=o.poisson_depth,
                trim_distance=o.trim_voxels * voxel,
                verbose=verbose,
            )
            V, F = surface.vertices, surface.faces
            if texture and len(F):
                surface.colors = best_view_colors(rec, V, F, rgb)
            rec.mesh = surface
            vision.write_mesh(os.path.join(rec.out_dir, "mesh.ply"), surface)
            times["mesh"] = time.perf_counter() - t1
            rec.report["mesh"] = {"vertices": int(len(V)), "faces": int(len(F))}
    rec.report.setdefault("times_s", {}).update({f"dense_{k}": v for k, v in times.items()})
    rec.report.pop("dense_failed", None)
    write_report(rec)
    return rec
