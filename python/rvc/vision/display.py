"""Interactive 3D views of clouds, meshes and cameras, to turn in a notebook or a browser.

:func:`show` returns a `plotly <https://plotly.com/python/>`_ figure: it displays itself
in a Jupyter notebook, and ``fig.write_html(path, include_plotlyjs=True)`` writes a page
that works without a network (plotly's JavaScript is inside it).
:func:`to_open3d` and :func:`from_open3d` convert to and from Open3D's geometry, when
Open3D is installed (``pip install rvc[open3d]``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from rvc._arrays import as_array, as_number
from rvc.errors import InvalidInputError
from rvc.vision.cloud import OrganizedCloud
from rvc.vision.io import Cloud
from rvc.vision.mesh import Mesh

__all__ = ["show", "frustum", "to_open3d", "from_open3d"]

_GREY = "rgb(150,150,150)"


def _points_and_colors(item, name: str) -> tuple[np.ndarray, np.ndarray | None]:
    if isinstance(item, OrganizedCloud):
        return item.points, item.colors
    if isinstance(item, Cloud):
        return np.asarray(item.points, np.float64), item.colors
    pts = as_array(item, name, np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise InvalidInputError(
            f"{name} must be an (N, 3) array of points, an OrganizedCloud, a Cloud or a Mesh; got shape {pts.shape}"
        )
    return pts, None


def _colors(colors, n: int, name: str) -> np.ndarray | None:
    if colors is None:
        return None
    c = as_array(colors, name)
    if c.dtype.kind == "b":
        raise InvalidInputError(f"{name} must be colours (uint8, or floats in [0, 1]), got booleans")
    if c.shape != (n, 3):
        raise InvalidInputError(f"{name} must be ({n}, 3) colours, got shape {c.shape}")
    if c.dtype.kind == "f":
        if not np.isfinite(c).all() or c.min(initial=0) < 0 or c.max(initial=0) > 1:
            raise InvalidInputError(f"{name}: float colours must lie in [0, 1]")
        c = np.round(c * 255)
    elif c.min(initial=0) < 0 or c.max(initial=0) > 255:
        raise InvalidInputError(f"{name}: integer colours must lie in [0, 255]")
    return c.astype(np.uint8)


def _positive(x, name: str) -> float:
    v = as_number(x, name)
    if not (np.isfinite(v) and v > 0):
        raise InvalidInputError(f"{name} must be a positive finite number, got {v!r}")
    return v


def _sequence(x, name: str, rank: int) -> list:
    """A list of items: x itself when it is a sequence, [x] when it is one array of ``rank``
    dimensions (one line, one frame)."""
    if isinstance(x, np.ndarray):
        if x.ndim == rank:
            return [x]
        if x.ndim == rank + 1:
            return list(x)
        raise InvalidInputError(f"{name} must be a sequence of {rank}-D arrays, got an array of shape {x.shape}")
    if isinstance(x, (list, tuple)):
        return list(x)
    raise InvalidInputError(f"{name} must be a list, got {type(x).__name__}")


def _css(c: np.ndarray) -> list[str]:
    return [f"rgb({r},{g},{b})" for r, g, b in c.tolist()]


def frustum(K, pose, width: int, height: int, depth: float = 0.1) -> np.ndarray:
    """The 5 corners (apex first, then the image corners at ``depth`` metres in front of the
    camera, clockwise from the top left) of the viewing pyramid of a camera with intrinsics
    ``K`` (3 x 3 or :class:`~rvc.camera.Intrinsics`) and world-to-camera ``pose`` (a
    :class:`~rvc.camera.Pose`, (R, t) or 4 x 4), in world coordinates, (5, 3)."""
    from rvc.camera import Pose, as_intrinsics

    Ki = as_intrinsics(K)
    P = Pose.from_matrix(pose)
    for v, n in ((width, "width"), (height, "height")):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
            raise InvalidInputError(f"{n} must be a positive number of pixels, got {v!r}")
    depth = _positive(depth, "depth")
    u = np.array([-0.5, width - 0.5, width - 0.5, -0.5])
    v = np.array([-0.5, -0.5, height - 0.5, height - 0.5])
    corners = np.c_[(u - Ki.cx) / Ki.fx, (v - Ki.cy) / Ki.fy, np.ones(4)] * depth
    cam = np.vstack([np.zeros(3), corners])
    return (cam - P.t.ravel()) @ P.R  # x_world = R^T (x_cam - t)


def show(
    *items,
    colors=None,
    cameras: Iterable[Sequence] = (),
    lines: Iterable = (),
    frames: Iterable = (),
    frustum_depth: float | None = None,
    max_points: int = 200_000,
    point_size: float = 1.5,
    title: str | None = None,
    seed: int = 0,
):
    """An interactive 3D view (a ``plotly.graph_objects.Figure``) of point clouds, meshes and
    cameras, in metres with equal axes.

    Each item is an (N, 3) array of points, an :class:`~rvc.vision.OrganizedCloud` (its valid
    points, in their colours when it has them), a :class:`~rvc.vision.Cloud` or a
    :class:`~rvc.vision.Mesh` (in its vertex colours, or grey). ``colors`` colours the first
    item, which must then be an array of points: (N, 3) uint8, or floats in [0, 1]. ``cameras`` are
    (K, pose, width, height) tuples, drawn as viewing pyramids ``frustum_depth`` metres deep
    (by default a tenth of the scene's extent), named in the legend; the pose is world-to-camera
    (OpenCV axes). Clouds of more than ``max_points`` points are shown through a random
    subset of that many (seeded by ``seed``), so that the page stays light. ``lines`` are
    polylines, (N, 3) each (a path, or a robot's links: :func:`rvc.robot.plot.skeleton`);
    ``frames`` are 4 x 4 poses drawn as x, y, z axes in red, green, blue.

    In a notebook the figure shows itself; ``fig.write_html("view.html")`` writes a page with
    plotly's JavaScript inside, which opens without a network. Anything else raises
    :class:`rvc.InvalidInputError` naming the item.
    """
    import plotly.graph_objects as go

    if isinstance(max_points, bool) or not isinstance(max_points, (int, np.integer)) or max_points < 1:
        raise InvalidInputError(f"max_points must be a positive integer, got {max_points!r}")
    if colors is not None and (not items or isinstance(items[0], (Mesh, OrganizedCloud, Cloud))):
        what = type(items[0]).__name__ if items else "nothing"
        raise InvalidInputError(f"colors= colours a first item that is an (N, 3) array of points; it is {what}")
    lines, frames = _sequence(lines, "lines", 2), _sequence(frames, "frames", 2)
    cameras = _sequence(cameras, "cameras", 1)
    point_size = _positive(point_size, "point_size")
    if frustum_depth is not None:
        frustum_depth = _positive(frustum_depth, "frustum_depth")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise InvalidInputError(f"seed must be a non-negative integer, got {seed!r}")
    if title is not None and not isinstance(title, str):
        raise InvalidInputError(f"title must be a string, got {type(title).__name__}")
    if not items and not cameras and not lines and not frames:
        raise InvalidInputError("show needs at least one cloud, mesh, camera, line or frame")
    rng = np.random.default_rng(seed)
    traces, extent = [], []
    for i, item in enumerate(items):
        name = f"item {i}"
        if isinstance(item, Mesh):
            v = as_array(item.vertices, f"{name}.vertices", np.float64)
            f = as_array(item.faces, f"{name}.faces")
            if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3:
                raise InvalidInputError(
                    f"{name}: a mesh has (N, 3) vertices and (M, 3) faces, got {v.shape}, {f.shape}"
                )
            if not np.isfinite(v).all():
                raise InvalidInputError(
                    f"{name}: vertex {int(np.flatnonzero(~np.isfinite(v).all(axis=1))[0])} is not finite"
                )
            if len(f) and (f.min() < 0 or f.max() >= len(v)):
                raise InvalidInputError(f"{name}: face indices must lie in [0, {len(v)})")
            c = _colors(item.colors, len(v), f"{name}.colors")
            mesh = dict(x=v[:, 0], y=v[:, 1], z=v[:, 2], i=f[:, 0], j=f[:, 1], k=f[:, 2], name=f"mesh {i}")
            if c is not None:
                mesh["vertexcolor"] = _css(c)
            else:
                mesh["color"] = _GREY
            traces.append(go.Mesh3d(**mesh, flatshading=True, showlegend=True))
            if len(v):
                extent.append(v)
            continue
        pts, c = _points_and_colors(item, name)
        if i == 0 and colors is not None:
            c = _colors(colors, len(pts), "colors")
        else:
            c = _colors(c, len(pts), f"{name}.colors")
        finite = np.isfinite(pts).all(axis=1)
        if not finite.all():
            raise InvalidInputError(f"{name}: point {int(np.flatnonzero(~finite)[0])} is not finite")
        if len(pts) > max_points:
            keep = np.sort(rng.choice(len(pts), max_points, replace=False))
            pts, c = pts[keep], None if c is None else c[keep]
        marker = dict(size=point_size, color=_css(c) if c is not None else None)
        traces.append(
            go.Scatter3d(x=pts[:, 0], y=pts[:, 1], z=pts[:, 2], mode="markers", marker=marker, name=f"cloud {i}")
        )
        if len(pts):
            extent.append(pts)
    for k, line in enumerate(lines):
        p = as_array(line, f"lines[{k}]", np.float64)
        if p.ndim != 2 or p.shape[1] != 3 or not np.isfinite(p).all():
            raise InvalidInputError(f"lines[{k}] must be a finite (N, 3) polyline, got shape {p.shape}")
        traces.append(
            go.Scatter3d(
                x=p[:, 0],
                y=p[:, 1],
                z=p[:, 2],
                mode="lines+markers",
                line=dict(width=6),
                marker=dict(size=3),
                name=f"line {k}",
            )
        )
        extent.append(p)
    poses = []
    for k, T in enumerate(frames):
        T = as_array(T, f"frames[{k}]", np.float64)
        if T.shape != (4, 4) or not np.isfinite(T).all():
            raise InvalidInputError(f"frames[{k}] must be a finite 4 x 4 pose, got shape {T.shape}")
        poses.append(T)
        extent.append(T[None, :3, 3])
    span = np.ptp(np.vstack(extent), axis=0).max() if extent else 0.0
    length = 0.08 * span if span > 0 else 0.05
    for k, T in enumerate(poses):
        for a, color in enumerate(("rgb(214,39,40)", "rgb(44,160,44)", "rgb(31,119,180)")):
            end = T[:3, 3] + length * T[:3, a]
            traces.append(
                go.Scatter3d(
                    x=[T[0, 3], end[0]],
                    y=[T[1, 3], end[1]],
                    z=[T[2, 3], end[2]],
                    mode="lines",
                    line=dict(color=color, width=5),
                    name=f"frame {k}",
                    legendgroup=f"frame {k}",
                    showlegend=a == 0,
                )
            )
    if frustum_depth is None:
        frustum_depth = 0.1 * span if span > 0 else 0.1
    for k, cam in enumerate(cameras):
        if not isinstance(cam, (tuple, list)) or len(cam) != 4:
            got = f"{len(cam)} items" if isinstance(cam, (tuple, list)) else type(cam).__name__
            raise InvalidInputError(f"camera {k} must be (K, pose, width, height), got {got}")
        p = frustum(*cam, depth=frustum_depth)
        edges = [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1, 2, 3, 4]  # apex to each corner, and the rim
        traces.append(
            go.Scatter3d(
                x=p[edges, 0],
                y=p[edges, 1],
                z=p[edges, 2],
                mode="lines",
                line=dict(color="rgb(214,39,40)", width=3),
                name="cameras",
                hovertext=f"camera {k}",
                showlegend=k == 0,
                legendgroup="cameras",
            )
        )
    fig = go.Figure(traces)
    axis = dict(showbackground=False)
    fig.update_layout(
        title=title,
        margin=dict(l=0, r=0, t=40 if title else 0, b=0),
        scene=dict(
            aspectmode="data",
            xaxis=dict(title="x [m]", **axis),
            yaxis=dict(title="y [m]", **axis),
            zaxis=dict(title="z [m]", **axis),
        ),
        # Top left, clear of plotly's tool bar at the top right.
        legend=dict(itemsizing="constant", x=0.01, y=0.99, bgcolor="rgba(255,255,255,0.7)"),
    )
    return fig


def _open3d():
    try:
        import open3d
    except ImportError:
        raise ImportError("Open3D is not installed: pip install rvc[open3d] (or open3d)") from None
    return open3d


def to_open3d(item):
    """The Open3D geometry of a cloud or a mesh: an (N, 3) array, an
    :class:`~rvc.vision.OrganizedCloud` or a :class:`~rvc.vision.Cloud` becomes an
    ``open3d.geometry.PointCloud`` (with colours in [0, 1] when the cloud has them), a
    :class:`~rvc.vision.Mesh` an ``open3d.geometry.TriangleMesh`` (with vertex colours)."""
    o3d = _open3d()
    if isinstance(item, Mesh):
        m = o3d.geometry.TriangleMesh(
            o3d.utility.Vector3dVector(np.asarray(item.vertices, np.float64)),
            o3d.utility.Vector3iVector(np.asarray(item.faces, np.int32)),
        )
        if item.colors is not None:
            m.vertex_colors = o3d.utility.Vector3dVector(np.asarray(item.colors, np.float64) / 255.0)
        return m
    pts, c = _points_and_colors(item, "item")
    if not np.isfinite(pts).all():
        raise InvalidInputError(f"item: point {int(np.flatnonzero(~np.isfinite(pts).all(axis=1))[0])} is not finite")
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    if c is not None:
        pc.colors = o3d.utility.Vector3dVector(np.asarray(c, np.float64) / 255.0)
    return pc


def from_open3d(geometry) -> Cloud | Mesh:
    """A :class:`~rvc.vision.Cloud` (points (N, 3) float32, colours (N, 3) uint8 or None) of an
    ``open3d.geometry.PointCloud``, or a :class:`~rvc.vision.Mesh` (vertices float32, faces
    int32, vertex colours uint8 or None) of an ``open3d.geometry.TriangleMesh``."""
    o3d = _open3d()

    def colors(c) -> np.ndarray | None:
        c = np.asarray(c)
        return None if len(c) == 0 else np.round(np.clip(c, 0, 1) * 255).astype(np.uint8)

    if isinstance(geometry, o3d.geometry.PointCloud):
        return Cloud(np.asarray(geometry.points, np.float32), colors(geometry.colors))
    if isinstance(geometry, o3d.geometry.TriangleMesh):
        return Mesh(
            np.asarray(geometry.vertices, np.float32),
            np.asarray(geometry.triangles, np.int32),
            colors(geometry.vertex_colors),
        )
    raise InvalidInputError(
        f"from_open3d takes an open3d.geometry.PointCloud or TriangleMesh, got {type(geometry).__name__}"
    )
