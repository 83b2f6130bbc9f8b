"""The interactive 3D views of the documentation, written into ``_static/views`` when the
site is built: each a page of its own that loads plotly's JavaScript from the installed
package (``plotly.min.js`` beside it), so the site needs no network."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _cloud_and_camera():
    from rvc import vision
    from rvc.synthetic import scenes

    scene = scenes.tabletop_scene(0)
    frame = scenes.render(scene, seed=0)
    K = scene.camera.K()
    cloud = vision.cloud_from_depth(frame.depth, K, zmin=0.3, zmax=1.5, rgb=frame.rgb)
    h, w = frame.depth.shape
    fig = vision.show(cloud, cameras=[(K, np.eye(4), w, h)], max_points=40_000, frustum_depth=0.15)
    # Camera coordinates (y down, z forward), seen from behind the camera.
    fig.update_layout(scene_camera=dict(up=dict(x=0, y=-1, z=0), eye=dict(x=0.4, y=-0.9, z=-1.6)))
    return fig


def _mesh():
    from rvc import vision
    from rvc.synthetic import scenes

    scene = scenes.tabletop_scene(1)
    frame = scenes.render(scene, seed=0)
    full = vision.cloud_from_depth(frame.depth, scene.camera.K(), zmin=0.3, zmax=1.5, rgb=frame.rgb)
    # Every 4th pixel of every 4th row: a light mesh of the same surfaces.
    sub = [np.ascontiguousarray(a[::4, ::4]) for a in (full.xyz, full.valid, full.rgb)]
    fig = vision.show(vision.mesh_from_organized(vision.OrganizedCloud(*sub, full.K, int(sub[1].sum()))))
    fig.update_layout(scene_camera=dict(up=dict(x=0, y=-1, z=0), eye=dict(x=0.4, y=-0.9, z=-1.6)))
    return fig


def _cameras_around_a_box():
    from rvc import vision
    from rvc.synthetic import models

    K = vision.Intrinsics(400, 400, 159.5, 119.5)
    poses = models.orbit_poses(12, distance=0.6, elevation_deg=(20.0, 45.0))
    rng = np.random.default_rng(0)
    half = np.array([0.12, 0.09, 0.06])
    pts = rng.uniform(-1, 1, (6000, 3)) * half
    axis = rng.integers(0, 3, len(pts))
    pts[np.arange(len(pts)), axis] = np.sign(pts[np.arange(len(pts)), axis]) * half[axis]  # on the faces
    return vision.show(pts, cameras=[(K, p, 320, 240) for p in poses], frustum_depth=0.08)


def _robot():
    from rvc import robot, vision
    from rvc.robot.plot import skeleton

    ur5 = robot.UR5()
    q = np.array([0.3, -1.2, 1.4, -1.8, -1.57, 0.4])
    fig = vision.show(lines=[skeleton(ur5, q)], frames=[np.eye(4), ur5.fk(q)])
    for trace, name in zip(fig.data, ["UR5 links"] + ["base frame"] * 3 + ["tool frame"] * 3):
        trace.name = name
    return fig


VIEWS = {
    "cloud": _cloud_and_camera,
    "mesh": _mesh,
    "cameras": _cameras_around_a_box,
    "robot": _robot,
}


def write(directory: Path) -> None:
    from plotly.offline import get_plotlyjs

    directory.mkdir(parents=True, exist_ok=True)
    js = directory / "plotly.min.js"
    if not js.exists() or js.read_text(encoding="utf-8") != get_plotlyjs():  # missing, or another plotly's
        js.write_text(get_plotlyjs(), encoding="utf-8")
    for name, make in VIEWS.items():
        make().write_html(
            directory / f"{name}.html",
            include_plotlyjs="plotly.min.js",
            full_html=True,
            config={"displaylogo": False, "responsive": True},
            default_height="100%",
        )
