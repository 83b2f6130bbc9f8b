"""Interactive 3D views (plotly) of clouds, meshes, cameras, lines and frames; Open3D conversions."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from rvc import camera, geometry, vision


def _points(n=500, seed=0):
    return np.random.default_rng(seed).normal(size=(n, 3))


def test_points_are_shown_as_given_or_through_a_seeded_subset():
    pts = _points(500)
    fig = vision.show(pts)
    (trace,) = fig.data
    assert trace.type == "scatter3d" and trace.mode == "markers"
    np.testing.assert_array_equal(np.c_[trace.x, trace.y, trace.z], pts)
    small = vision.show(pts, max_points=100, seed=3).data[0]
    sub = np.c_[small.x, small.y, small.z]
    assert len(sub) == 100 and len(np.unique(sub, axis=0)) == 100
    # Every shown point is one of the cloud's, kept in the cloud's order.
    index = [int(np.flatnonzero((pts == p).all(axis=1))[0]) for p in sub]
    assert index == sorted(index)
    again = vision.show(pts, max_points=100, seed=3).data[0]
    np.testing.assert_array_equal(np.c_[again.x, again.y, again.z], sub)
    assert fig.layout.scene.aspectmode == "data" and fig.layout.scene.xaxis.title.text == "x [m]"


def test_colours_uint8_and_float_give_the_same_css_colours():
    pts = _points(4)
    c8 = np.array([[255, 0, 0], [0, 128, 0], [0, 0, 255], [10, 20, 30]], np.uint8)
    a = vision.show(pts, colors=c8).data[0].marker.color
    b = vision.show(pts, colors=c8 / 255.0).data[0].marker.color
    assert list(a) == list(b) == ["rgb(255,0,0)", "rgb(0,128,0)", "rgb(0,0,255)", "rgb(10,20,30)"]


def test_organized_cloud_shows_its_valid_points_in_their_colours():
    depth = np.full((6, 8), 1.0, np.float32)
    depth[2, 3] = 0  # one invalid pixel
    rgb = np.zeros((6, 8, 3), np.uint8)
    rgb[..., 0] = np.arange(8)
    cloud = vision.cloud_from_depth(depth, vision.Intrinsics(10, 10, 3.5, 2.5), rgb=rgb)
    trace = vision.show(cloud).data[0]
    np.testing.assert_allclose(np.c_[trace.x, trace.y, trace.z], cloud.points)
    assert len(trace.x) == 47 and list(trace.marker.color) == [f"rgb({r},0,0)" for r in cloud.colors[:, 0]]


def test_mesh_faces_and_vertex_colours_reach_the_view():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
    F = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3]], np.int32)
    C = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [9, 9, 9]], np.uint8)
    (trace,) = vision.show(vision.Mesh(V, F, C)).data
    assert trace.type == "mesh3d"
    np.testing.assert_array_equal(np.c_[trace.i, trace.j, trace.k], F)
    np.testing.assert_array_equal(np.c_[trace.x, trace.y, trace.z], V)
    assert trace.vertexcolor[3] == "rgb(9,9,9)"
    assert vision.show(vision.Mesh(V, F)).data[0].color is not None  # grey without colours


def test_frustum_corners_project_onto_the_image_corners():
    K = vision.Intrinsics(500, 480, 319.5, 239.5)
    pose = camera.Pose.from_matrix(geometry.look_at([0.4, -0.3, 0.5], [0, 0, 0]))
    p = vision.frustum(K, pose, 640, 480, depth=0.2)
    np.testing.assert_allclose(p[0], pose.center.ravel(), atol=1e-12)
    uv = camera.project(p[1:], K, pose)
    np.testing.assert_allclose(uv, [[-0.5, -0.5], [639.5, -0.5], [639.5, 479.5], [-0.5, 479.5]], atol=1e-9)
    z = (p[1:] @ pose.R.T + pose.t.ravel())[:, 2]  # camera-frame depth of the corners
    np.testing.assert_allclose(z, 0.2, atol=1e-12)
    fig = vision.show(_points(20), cameras=[(K, pose, 640, 480)], frustum_depth=0.2)
    drawn = fig.data[1]
    assert drawn.mode == "lines"
    assert {tuple(np.round(q, 9)) for q in np.c_[drawn.x, drawn.y, drawn.z]} == {tuple(np.round(q, 9)) for q in p}


def test_lines_and_frames():
    T = geometry.transform(t=[1.0, 2.0, 3.0])
    fig = vision.show(lines=[[[0, 0, 0], [1, 1, 1]]], frames=[T])
    line, x_axis, y_axis, z_axis = fig.data
    assert list(line.x) == [0, 1] and line.mode == "lines+markers"
    assert x_axis.x[1] > x_axis.x[0] and y_axis.y[1] > y_axis.y[0] and z_axis.z[1] > z_axis.z[0]
    assert (x_axis.x[0], x_axis.y[0], x_axis.z[0]) == (1.0, 2.0, 3.0)


def test_a_robot_skeleton_ends_at_the_tcp():
    from rvc import robot
    from rvc.robot.plot import skeleton

    ur5 = robot.UR5()
    q = np.array([0.3, -1.2, 1.4, -0.5, 1.2, 0.4])
    pts = skeleton(ur5, q)
    np.testing.assert_allclose(pts[-1], ur5.fk(q)[:3, 3], atol=1e-12)
    np.testing.assert_allclose(pts[0], ur5.fk_all(q)[0, :3, 3], atol=1e-12)
    with pytest.raises(rvc.InvalidInputError, match=r"shape \(6,\)"):
        skeleton(ur5, q[:5])


def test_bad_input_is_named():
    with pytest.raises(rvc.InvalidInputError, match="at least one"):
        vision.show()
    with pytest.raises(rvc.InvalidInputError, match=r"item 0 must be an \(N, 3\) array"):
        vision.show(np.zeros((4, 2)))
    with pytest.raises(rvc.InvalidInputError, match="point 2 is not finite"):
        vision.show(np.array([[0, 0, 0], [1, 1, 1], [np.nan, 0, 0]]))
    with pytest.raises(rvc.InvalidInputError, match=r"colors must be \(3, 3\)"):
        vision.show(_points(3), colors=np.zeros((2, 3), np.uint8))
    with pytest.raises(rvc.InvalidInputError, match=r"float colours must lie in \[0, 1\]"):
        vision.show(_points(3), colors=np.full((3, 3), 2.0))
    with pytest.raises(rvc.InvalidInputError, match="face indices"):
        vision.show(vision.Mesh(np.zeros((3, 3), np.float32), np.array([[0, 1, 5]], np.int32)))
    with pytest.raises(rvc.InvalidInputError, match=r"camera 0 must be \(K, pose, width, height\)"):
        vision.show(_points(3), cameras=[(np.eye(3), np.eye(4))])
    with pytest.raises(rvc.InvalidInputError, match="width must be a positive"):
        vision.frustum(np.eye(3), np.eye(4), 0, 10)
    with pytest.raises(rvc.InvalidInputError, match="got booleans"):
        vision.show(_points(3), colors=np.ones((3, 3), bool))
    with pytest.raises(rvc.InvalidInputError, match="it is Mesh"):
        vision.show(vision.Mesh(np.zeros((3, 3), np.float32), np.array([[0, 1, 2]], np.int32)), colors=[[1, 1, 1]])
    with pytest.raises(rvc.InvalidInputError, match="vertex 1 is not finite"):
        vision.show(vision.Mesh(np.array([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]], np.float32), np.array([[0, 1, 2]])))
    with pytest.raises(rvc.InvalidInputError, match="max_points"):
        vision.show(_points(3), max_points=0)
    with pytest.raises(rvc.InvalidInputError, match=r"frames\[0\] must be a finite 4 x 4"):
        vision.show(frames=[np.eye(3)])


def test_open3d_round_trip():
    import open3d as o3d  # the optional extra rvc[open3d], installed for the tests

    pts = _points(50).astype(np.float32)
    colors = np.random.default_rng(1).integers(0, 256, (50, 3)).astype(np.uint8)
    pc = vision.to_open3d(vision.Cloud(pts, colors))
    assert isinstance(pc, o3d.geometry.PointCloud)
    np.testing.assert_allclose(np.asarray(pc.points), pts)
    back = vision.from_open3d(pc)
    np.testing.assert_array_equal(back.points, pts)
    np.testing.assert_array_equal(back.colors, colors)
    assert vision.from_open3d(vision.to_open3d(pts)).colors is None
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    m = vision.from_open3d(vision.to_open3d(vision.Mesh(V, np.array([[0, 1, 2]], np.int32), colors[:3])))
    np.testing.assert_array_equal(m.vertices, V)
    np.testing.assert_array_equal(m.faces, [[0, 1, 2]])
    np.testing.assert_array_equal(m.colors, colors[:3])
    with pytest.raises(rvc.InvalidInputError, match="PointCloud or TriangleMesh"):
        vision.from_open3d(o3d.geometry.LineSet())
