"""Report sections 2.2, 2.3 and 2.5: RGB-D to cloud and mesh, canonical orientation, and the
3D analysis pipeline, on tabletop frames rendered by rvc.synthetic.scenes (ground truth known)."""

from __future__ import annotations

from functools import cache

import numpy as np

from rvc import vision
from rvc.report import Figure, Section
from rvc.synthetic import scenes
from rvc.vision import pipeline

ZMIN, ZMAX = 0.2, 2.0
MAX_SCATTER = 6000


@cache
def _frame(kind: str, seed: int):
    scene = scenes.tabletop_scene(seed, kind=kind)
    frame = scenes.render(scene, seed=seed)
    return scene, frame


@cache
def _analysis(kind: str, seed: int):
    scene, frame = _frame(kind, seed)
    return pipeline.analyze(frame.rgb, frame.depth, scene.camera.K(), pipeline.PipelineParams(zmin=ZMIN, zmax=ZMAX))


def _subsample(points: np.ndarray, n: int = MAX_SCATTER, seed: int = 0) -> np.ndarray:
    if len(points) <= n:
        return np.arange(len(points))
    return np.sort(np.random.default_rng(seed).choice(len(points), n, replace=False))


def _ax3d(fig, pos=111, title=""):
    ax = fig.add_subplot(pos, projection="3d")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    return ax


def _camera_view(ax):
    # Camera coordinates (x right, y down, z forward) seen from above-behind the camera. Seen
    # so, the x axis would run along the top, under the title: it is drawn along the bottom.
    ax.view_init(elev=-60, azim=-90)
    ax.xaxis.set_label_position("lower")
    ax.xaxis.set_ticks_position("lower")
    ax.set_box_aspect(None, zoom=0.88)  # room for that label inside the figure


def _equal(ax, pts):
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)


def _scatter(ax, pts, colors=None, s=1.0):
    idx = _subsample(pts)
    c = None if colors is None else colors[idx] / 255.0
    ax.scatter(pts[idx, 0], pts[idx, 1], pts[idx, 2], s=s, c=c if c is not None else "0.4", depthshade=False)


def _camera_frame_view(fig):
    """A 3D view of camera coordinates (y down, z forward) seen from behind the camera."""
    fig.update_layout(scene_camera=dict(up=dict(x=0, y=-1, z=0), eye=dict(x=0.4, y=-0.9, z=-1.6)))
    return fig


def clouds_and_meshes() -> Section:
    sec = Section(
        "RGB-D to point cloud and mesh",
        "rvc.vision.cloud_from_depth back-projects a range image, x = (u - cx) z / fx, y = (v - cy) z / fy, "
        "keeping zmin <= z <= zmax; rvc.vision.mesh_from_organized triangulates each 2 x 2 pixel cell of "
        "valid pixels (two triangles, or one when a corner is missing) and skips depth discontinuities. "
        "The frame is rendered by rvc.synthetic.scenes: a pinhole camera over boxes on a table, with depth "
        "noise growing as z^2 and missing pixels (random and at occlusion edges).",
    )
    scene, frame = _frame("boxes", 0)
    K = scene.camera.K()
    cloud = vision.cloud_from_depth(frame.depth, K, zmin=ZMIN, zmax=ZMAX, rgb=frame.rgb)

    def rgbd():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(1, 2, figsize=(9.6, 3.8), constrained_layout=True)
        ax[0].imshow(frame.rgb)
        ax[0].set_title("RGB")
        d = np.where(frame.valid, frame.depth, np.nan)
        im = ax[1].imshow(d, cmap="viridis")
        ax[1].set_title("range image (white: invalid)")
        fig.colorbar(im, ax=ax[1], label="z [m]")
        for a in ax:
            a.axis("off")
        fig.suptitle("Figure V.1")
        return fig

    sec.figures.append(
        Figure(
            "V.1",
            "Rendered RGB image and range image of the tabletop (noise 1 mm at 1 m)",
            {
                "size": f"{frame.depth.shape[1]} x {frame.depth.shape[0]}",
                "fx, fy [px]": [scene.camera.fx, scene.camera.fy],
                "invalid pixels": int((~frame.valid).sum()),
            },
            rgbd,
        )
    )

    def cloud_fig():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.4, 5.0), constrained_layout=True)
        ax = _ax3d(fig, title=f"{cloud.count} points (showing {min(cloud.count, MAX_SCATTER)})")
        pts = cloud.points
        _scatter(ax, pts, cloud.colors)
        _camera_view(ax)
        _equal(ax, pts)
        fig.suptitle("Figure V.2")
        return fig

    sec.figures.append(
        Figure(
            "V.2",
            "Point cloud from the range image by back-projection, coloured by the RGB image",
            {"zmin [m]": ZMIN, "zmax [m]": ZMAX, "valid points": cloud.count},
            cloud_fig,
            view=lambda: _camera_frame_view(
                vision.show(
                    cloud,
                    cameras=[(K, np.eye(4), frame.depth.shape[1], frame.depth.shape[0])],
                    max_points=60_000,
                    frustum_depth=0.15,
                )
            ),
        )
    )

    step = 5
    sub = vision.OrganizedCloud(
        np.ascontiguousarray(cloud.xyz[::step, ::step]),
        np.ascontiguousarray(cloud.valid[::step, ::step]),
        np.ascontiguousarray(cloud.rgb[::step, ::step]),
        cloud.K,
        0,
    )
    full_mesh = vision.mesh_from_organized(cloud)
    mesh = vision.mesh_from_organized(sub)

    def mesh_fig():
        import matplotlib.pyplot as plt
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        fig = plt.figure(figsize=(6.4, 5.0), constrained_layout=True)
        ax = _ax3d(fig, title=f"every {step}th pixel: {len(mesh.faces)} faces")
        tri = mesh.vertices[mesh.faces]
        light = np.array([0.3, -0.5, -0.8]) / np.linalg.norm([0.3, -0.5, -0.8])
        shade = 0.35 + 0.65 * np.clip(mesh.normals() @ light, 0, 1)
        col = mesh.colors[mesh.faces].mean(axis=1) / 255.0 * shade[:, None]
        ax.add_collection3d(Poly3DCollection(tri, facecolors=np.clip(col, 0, 1), edgecolors="none"))
        _camera_view(ax)
        _equal(ax, mesh.vertices)
        fig.suptitle("Figure V.3")
        return fig

    sec.figures.append(
        Figure(
            "V.3",
            "Mesh from the organised cloud: triangles over valid 2 x 2 pixel cells, "
            "none across occlusion edges (shaded by face normal)",
            {"full-resolution faces": len(full_mesh.faces), "max_depth_jump": 0.05, "shown": f"every {step}th pixel"},
            mesh_fig,
            view=lambda: _camera_frame_view(vision.show(mesh)),
        )
    )
    return sec


def canonical() -> Section:
    sec = Section(
        "Canonical orientation",
        "rvc.vision.canonical_frame: PCA of the covariance in double precision (moments about a shift near "
        "the centroid), axes by decreasing variance, signed so the third central moment along the first two "
        "is positive, the third their cross product: the same shape under any rigid motion gets the same pose.",
    )
    scene, frame = _frame("book", 1)
    res = _analysis("book", 1)
    obj = max(res.objects, key=lambda o: len(o.points))
    # The object's points in world coordinates (as a reconstruction would give them).
    pts = scene.camera.to_world(obj.points)
    f = vision.canonical_frame(pts)
    canon, _ = vision.canonicalize(pts)

    def fig22():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(10, 4.6), constrained_layout=True)
        for k, (P, title) in enumerate([(pts, "as captured (world axes in red)"), (canon, "canonical pose")]):
            ax = _ax3d(fig, 121 + k, title)
            _scatter(ax, P, s=0.6)
            L = 0.12
            if k == 0:
                for j in range(3):
                    ax.quiver(*np.zeros(3), *(L * np.eye(3)[:, j]), color="red", linewidth=2)
                for j in range(3):
                    ax.quiver(*f.centroid, *(L * f.axes[:, j]), color="blue", linewidth=2)
                ax.scatter(*f.centroid, color="green", s=40)
            else:
                for j in range(3):
                    ax.quiver(*np.zeros(3), *(L * np.eye(3)[:, j]), color="blue", linewidth=2)
                ax.scatter(0, 0, 0, color="green", s=40)
            _equal(ax, np.vstack([P, np.zeros((1, 3))]))
        fig.suptitle("Figure 2.2")
        return fig

    sec.figures.append(
        Figure(
            "2.2",
            "Original orientation (red) vs canonical orientation (blue), centroids (green): the book's "
            "points in world coordinates and the same points in their canonical frame",
            {
                "points": len(pts),
                "eigenvalues [m^2]": [float(f"{e:.3g}") for e in f.eigenvalues],
                "skewness": [float(f"{s:.3g}") for s in f.skewness],
            },
            fig22,
        )
    )
    return sec


def _example(sec: Section, kind: str, seed: int, first: int) -> None:
    scene, frame = _frame(kind, seed)
    res = _analysis(kind, seed)
    cam = scene.camera
    R_cw = cam.T_world_cam[:3, :3].T
    objs = res.objects
    truth = {}
    for o in objs:
        ids = frame.labels[o.face_mask]
        k = int(np.bincount(ids[ids > 0]).argmax()) - 1
        truth[id(o)] = scene.boxes[k]
    n = [f"2.{first + i}" for i in range(7)]
    all_pts = np.vstack([o.points for o in objs])

    def corner_err(o):
        t = cam.to_camera(truth[id(o)].top_corners())
        if len(o.corners) == 0:
            return float("nan")
        return float(np.linalg.norm(o.corners[:, None] - t[None], axis=2).min(axis=1).max())

    def ang(o, a):
        return pipeline.axis_angle_deg(a, R_cw @ truth[id(o)].main_axis())

    def f_rgbd():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(1, 2, figsize=(9.6, 3.8), constrained_layout=True)
        ax[0].imshow(frame.rgb)
        im = ax[1].imshow(np.where(frame.valid, frame.depth, np.nan), cmap="viridis")
        for a, t in zip(ax, ["RGB image", "range image"]):
            a.set_title(t)
            a.axis("off")
        fig.colorbar(im, ax=ax[1], label="z [m]")
        fig.suptitle(f"Figure {n[0]}")
        return fig

    sec.figures.append(
        Figure(
            n[0],
            "RGB image (left) vs range image (right)",
            {"scene": f"{kind}, seed {seed}", "objects": len(scene.boxes)},
            f_rgbd,
        )
    )

    def f_masks():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(1, 3, figsize=(12, 3.4), constrained_layout=True)
        ax[0].imshow(res.labels, cmap="nipy_spectral", interpolation="nearest")
        ax[0].set_title("extracted shapes (height above table)")
        masked = frame.rgb.copy()
        masked[~res.mask] = 0
        ax[1].imshow(masked)
        ax[1].set_title("masked image")
        ax[2].imshow(frame.rgb // 3 + 85)
        for o in objs:
            c = o.boundary.contour
            ax[2].plot(c[:, 0], c[:, 1], "r-", linewidth=1.2)
        ax[2].set_title("extracted boundary (top faces)")
        for a in ax:
            a.axis("off")
        fig.suptitle(f"Figure {n[1]}")
        return fig

    sec.figures.append(
        Figure(
            n[1],
            "Extracted shapes (left) vs masked image (middle) vs extracted boundary (right)",
            {"table plane inliers": len(res.table.inliers), "min height [m]": 0.012, "min area [px]": 400},
            f_masks,
        )
    )

    def f_cloud():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.4, 5.0), constrained_layout=True)
        ax = _ax3d(fig, title=f"{len(all_pts)} object points")
        cols = np.vstack([frame.rgb[o.mask & res.cloud.valid] for o in objs])
        _scatter(ax, all_pts, cols, s=1.5)
        _camera_view(ax)
        _equal(ax, all_pts)
        fig.suptitle(f"Figure {n[2]}")
        return fig

    sec.figures.append(Figure(n[2], "Extracted point cloud of the objects", {"points": len(all_pts)}, f_cloud))

    def axes_fig(num, use_pca):
        def draw():
            import matplotlib.pyplot as plt

            fig = plt.figure(figsize=(6.4, 5.0), constrained_layout=True)
            ax = _ax3d(fig)
            _scatter(ax, all_pts, s=0.6)
            for o in objs:
                c = o.frame.centroid
                if use_pca:
                    for j, col in enumerate(["red", "green", "blue"]):
                        ax.quiver(*c, *(0.08 * o.frame.axes[:, j]), color=col, linewidth=2)
                elif o.main_line is not None:
                    e = o.main_line.endpoints
                    ax.plot(e[:, 0], e[:, 1], e[:, 2], "r-", linewidth=3)
            _camera_view(ax)
            _equal(ax, all_pts)
            fig.suptitle(f"Figure {num}")
            return fig

        return draw

    errs_line = [ang(o, o.main_axis_line) for o in objs if o.main_line is not None]
    errs_pca = [ang(o, o.main_axis_pca) for o in objs]
    sec.figures.append(
        Figure(
            n[3],
            "Main orientation - 3D line fitting (the longest side of each top face, RANSAC "
            "line on its boundary points)",
            {"max angle to truth [deg]": round(max(errs_line), 3)},
            axes_fig(n[3], False),
        )
    )
    sec.figures.append(
        Figure(
            n[4],
            "Orientation - PCA of each top face (axes red, green, blue by decreasing variance)",
            {"max main-axis angle to truth [deg]": round(max(errs_pca), 3)},
            axes_fig(n[4], True),
        )
    )

    def f_plane():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.4, 5.0), constrained_layout=True)
        ax = _ax3d(fig)
        _scatter(ax, all_pts, s=0.4)
        for o, col in zip(objs, ["tab:red", "tab:blue", "tab:orange", "tab:purple"]):
            fp = res.cloud.xyz[o.face_mask & res.cloud.valid]
            idx = _subsample(fp, 2000)
            ax.scatter(fp[idx, 0], fp[idx, 1], fp[idx, 2], s=1.5, color=col, depthshade=False)
        _camera_view(ax)
        _equal(ax, all_pts)
        fig.suptitle(f"Figure {n[5]}")
        return fig

    sec.figures.append(
        Figure(
            n[5],
            "Plane fitting: RANSAC plane with least-squares refinement; the top-face inliers of each object in colour",
            {"face threshold [m]": 0.004, "rms [mm]": [round(o.face.rms * 1000, 2) for o in objs]},
            f_plane,
        )
    )

    def f_boundary():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.4, 5.0), constrained_layout=True)
        ax = _ax3d(fig)
        for o in objs:
            b = o.boundary.points
            ax.scatter(b[:, 0], b[:, 1], b[:, 2], s=0.8, color="0.5", depthshade=False)
            for ln in o.boundary.lines:
                e = ln.endpoints
                ax.plot(e[:, 0], e[:, 1], e[:, 2], "b-", linewidth=2)
            c = o.corners
            ax.scatter(c[:, 0], c[:, 1], c[:, 2], color="red", s=30, depthshade=False)
            t = cam.to_camera(truth[id(o)].top_corners())
            ax.scatter(t[:, 0], t[:, 1], t[:, 2], color="green", marker="x", s=40, depthshade=False)
        _camera_view(ax)
        _equal(ax, np.vstack([o.boundary.points for o in objs]))
        fig.suptitle(f"Figure {n[6]}")
        return fig

    sec.figures.append(
        Figure(
            n[6],
            "Boundary with 3D line fitting (blue) and corner detection (red; ground truth green crosses)",
            {"line threshold [m]": 0.003, "max corner error [mm]": round(1000 * max(corner_err(o) for o in objs), 2)},
            f_boundary,
        )
    )


def analysis() -> Section:
    sec = Section(
        "3D analysis pipeline",
        "rvc.vision.pipeline.analyze: the table is the largest RANSAC plane; pixels more than 12 mm above it "
        "form the objects' 2D mask, split into components; in each, planes parallel to the table are top "
        "faces; each face gets a least-squares plane, a PCA frame, and a boundary: the outer contour of its "
        "mask lifted to 3D, projected on the plane, simplified to a polygon whose sides are fitted with RANSAC "
        "3D lines, and corners where consecutive sides meet. Example 1: three boxes; example 2: a book.",
    )
    _example(sec, "boxes", 0, 6)
    _example(sec, "book", 1, 13)
    return sec
