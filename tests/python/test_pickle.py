"""rvc's value types and functions pickle (multiprocessing, Dask and joblib send them
between processes): every member survives the round trip, functions travel by reference,
and a damaged state is refused with rvc's error."""

import pickle

import numpy as np
import pytest
import rvc
from rvc import traj, vision
from rvc.camera import Pose
from rvc.synthetic import scenes
from rvc.vision import pipeline


def test_trajectories_round_trip_with_their_coefficients():
    rng = np.random.default_rng(0)
    for tr in (
        traj.cubic_spline(np.arange(6.0), rng.normal(size=(6, 3))),
        traj.trapezoidal(0.0, 1.0, amax=1.0, vmax=0.5),
        traj.trapezoidal(2.0, 2.0, amax=1.0, vmax=0.5),  # a zero move: one point in time
    ):
        back = pickle.loads(pickle.dumps(tr))
        assert np.array_equal(back.breaks, tr.breaks) and np.array_equal(back.coefficients, tr.coefficients)
        t = np.linspace(tr.t0 - 1, tr.t1 + 1, 101)
        assert np.array_equal(back(t), tr(t))


def test_vision_results_round_trip_member_by_member():
    scene = scenes.tabletop_scene(0, kind="boxes")
    frame = scenes.render(scene, seed=0)
    a = pipeline.analyze(frame.rgb, frame.depth, scene.camera.K(), pipeline.PipelineParams(zmin=0.2, zmax=2.0))
    b = pickle.loads(pickle.dumps(a))
    assert (b.cloud.K.fx, b.cloud.K.cy) == (a.cloud.K.fx, a.cloud.K.cy) and np.array_equal(
        b.cloud.xyz, a.cloud.xyz, equal_nan=True
    )
    assert np.array_equal(b.table.normal, a.table.normal) and np.array_equal(b.table.inliers, a.table.inliers)
    for x, y in zip(a.objects, b.objects):
        assert np.array_equal(x.frame.axes, y.frame.axes) and np.array_equal(x.frame.skewness, y.frame.skewness)
        assert np.array_equal(x.boundary.contour, y.boundary.contour)
        assert np.array_equal(x.boundary.points, y.boundary.points)
        assert np.array_equal(x.boundary.polygon, y.boundary.polygon)
        assert np.array_equal(x.corners, y.corners)
        for l1, l2 in zip(x.boundary.lines, y.boundary.lines):
            assert (l1.s_min, l1.s_max, l1.rms, l1.iterations) == (l2.s_min, l2.s_max, l2.rms, l2.iterations)
            assert np.array_equal(l1.inliers, l2.inliers) and np.array_equal(l1.direction, l2.direction)
    P = Pose(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), [1.0, 2.0, 3.0])
    Q = pickle.loads(pickle.dumps(P))
    assert np.array_equal(Q.R, P.R) and np.array_equal(Q.t, P.t)


def test_functions_travel_by_reference():
    for f in (traj.trapezoidal, traj.cubic_spline, vision.fit_plane):
        assert pickle.loads(pickle.dumps(f)) is f


def test_a_damaged_state_is_refused():
    with pytest.raises(rvc.InvalidInputError, match="cannot unpickle Plane: its state has 2 entries, 5 expected"):
        vision.Plane.__new__(vision.Plane).__setstate__((1, 2))
    with pytest.raises(rvc.InvalidInputError, match="breaks must be strictly increasing"):
        traj.Trajectory.__new__(traj.Trajectory).__setstate__((np.array([1.0, 0.0]), np.zeros((1, 1, 2))))
    with pytest.raises(rvc.InvalidInputError):
        vision.Intrinsics.__new__(vision.Intrinsics).__setstate__((-1.0, 1.0, 0.0, 0.0))
