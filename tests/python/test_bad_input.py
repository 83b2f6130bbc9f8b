"""A seeded campaign over the public functions: each argument of a valid call in turn
replaced by NaN, infinities, 1e300, zero, negatives, empty arrays, arrays of the wrong rank or
dtype. Every call must give a valid result (trajectories sample finite, arrays of finite
input stay finite where documented) or raise an rvc.Error: never pybind11's TypeError, a
ValueError or IndexError from numpy, MemoryError, or a crash."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rvc
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rvc import camera, image, robot, traj, vision

rng = np.random.default_rng(7)
PLANE = np.column_stack([rng.uniform(-1, 1, (60, 2)), 0.001 * rng.normal(size=60)])
K = camera.Intrinsics(80.0, 80.0, 16.0, 12.0)
POSE = camera.Pose(np.eye(3), np.array([0.0, 0.0, 0.0]))
X3 = rng.uniform(-1, 1, (12, 3)) + [0.0, 0.0, 5.0]
X2 = camera.project(X3, K, POSE)
DEPTH = np.full((24, 32), 2.0, np.float32)
GREY = (rng.random((24, 32)) * 255).astype(np.uint8)
MASK = np.zeros((24, 32), bool)
MASK[4:12, 5:20] = True
LABELS = MASK.astype(np.int32)
SPLINE = traj.cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0])
PATH = traj.line([0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
ORIENTATION = traj.orientation_spline([0.0, 1.0, 2.0], np.stack([np.eye(3)] * 3))
TIMING = traj.trapezoidal(0.0, 1.0, amax=1.0, vmax=0.5)
UR5 = robot.UR5()
ARM = robot.SerialRobot.from_dh(
    [[0.3, 0.0, 0.1, 0.0], [0.25, 1.2, 0.0, 0.0], [0.0, 0.5, 0.2, 0.0]],
    joint_types="RRP",
    joint_limits=[[-3, 3], [-3, 3], [0, 0.5]],
)
Q3 = np.array([0.2, -0.4, 0.1])
Q = np.array([0.1, -1.2, 1.4, -0.6, 1.1, 0.3])
T = UR5.fk(Q)
CLOUD = vision.cloud_from_depth(DEPTH, K)
TRI_V = np.array([[0.0, 0.0, 3.0], [1.0, 0.0, 3.0], [0.0, 1.0, 3.0]])
TRI_F = np.array([[0, 1, 2]])
DESCRIPTORS = rng.random((8, 128)).astype(np.float32)

# name: (function, positional arguments, keyword arguments) of a valid call
CASES = {
    "traj.trapezoidal": (traj.trapezoidal, (0.0, 1.0), dict(amax=1.0, vmax=0.5)),
    "traj.trapezoidal/duration": (traj.trapezoidal, (0.0, 1.0), dict(duration=3.0, amax=1.0)),
    "traj.trapezoidal/tc": (traj.trapezoidal, (0.0, 1.0), dict(duration=3.0, tc=1.0)),
    "traj.double_s": (traj.double_s, (0.0, 1.0), dict(vmax=1.0, amax=2.0, jmax=10.0, v0=0.2)),
    "traj.double_s/duration": (
        traj.double_s,
        ([0.0, 1.0], [1.0, 0.5]),
        dict(vmax=1.0, amax=2.0, jmax=10.0, duration=4.0),
    ),
    "traj.multipoint_double_s": (
        traj.multipoint_double_s,
        ([0.0, 1.0, 0.5],),
        dict(vmax=1.0, amax=2.0, jmax=10.0),
    ),
    "traj.time_optimal": (
        traj.time_optimal,
        (traj.cubic_spline([0.0, 0.5, 1.0], [[0.0, 0.0], [1.0, 0.5], [0.5, 2.0]], bc="natural"),),
        dict(vmax=1.0, amax=2.0, grid=50),
    ),
    "traj.time_optimal/jmax": (
        traj.time_optimal,
        (traj.cubic_spline([0.0, 0.5, 1.0], [0.0, 1.0, 0.5], bc="natural"),),
        dict(vmax=1.0, amax=2.0, jmax=10.0, grid=50),
    ),
    "traj.bspline": (traj.bspline, ([0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 0.0, 1.0, 0.5]), dict(degree=3)),
    "traj.bspline/bc": (traj.bspline, ([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 0.0, 1.0]), dict(bc="natural")),
    "traj.bspline_fit": (
        traj.bspline_fit,
        ([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0], [0.0, 0.4, 1.0, 0.7, 0.1, 0.5, 0.9]),
        dict(degree=3, n_ctrl=5, smoothing=0.1),
    ),
    "traj.multipoint_blend": (
        traj.multipoint_blend,
        ([[0.0, 0.0], [1.0, 0.5], [0.5, 1.0]],),
        dict(vmax=1.0, amax=2.0, blend_radius=0.05),
    ),
    "traj.orientation_spline": (
        traj.orientation_spline,
        ([0.0, 1.0, 2.5], [[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.38268343, 0.92387953], [0.5, 0.5, 0.5, 0.5]]),
        dict(w0=[0.0, 0.1, 0.0]),
    ),
    "traj.orientation_spline/squad": (
        traj.orientation_spline,
        ([0.0, 1.0, 2.5], np.stack([np.eye(3)] * 3)),
        dict(method="squad", w1=[0.2, 0.0, 0.0]),
    ),
    "OrientationSpline.sample": (ORIENTATION.sample, ([0.0, 0.5, 2.0],), {}),
    "traj.polynomial": (traj.polynomial, (0.0, 1.0), dict(duration=2.0, order=5, v0=0.1)),
    "traj.multipoint_trapezoidal": (traj.multipoint_trapezoidal, ([0.0, 1.0, 0.5],), dict(amax=1.0, vmax=0.5)),
    "traj.cubic_spline": (traj.cubic_spline, ([0.0, 1.0, 2.0], [0.0, 1.0, 0.0]), dict(v0=0.1)),
    "traj.smoothing_spline": (traj.smoothing_spline, ([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 0.0, 1.0]), dict(mu=0.5)),
    "traj.line": (traj.line, ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]), {}),
    "traj.arc": (traj.arc, (), dict(center=[0.0, 0.0, 0.0], start=[1.0, 0.0, 0.0], normal=[0, 0, 1.0], angle=1.0)),
    "traj.arc_through": (traj.arc_through, ([1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 0]), {}),
    "traj.sphere_path": (traj.sphere_path, ([0.0, 0, 0], 1.0, [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]), {}),
    "traj.cartesian": (traj.cartesian, (PATH, TIMING), dict(orientation=np.eye(3))),
    "Trajectory.sample": (SPLINE.sample, (), dict(n=11)),
    "Trajectory.evaluate": (SPLINE.evaluate, ([0.0, 0.5, 2.0],), dict(up_to=2)),
    "Trajectory.__call__": (SPLINE, (0.5,), {}),
    "Trajectory.shifted": (SPLINE.shifted, (1.0,), {}),
    "Path.evaluate": (PATH.evaluate, ([0.0, 0.5],), {}),
    "UR5.fk": (UR5.fk, (Q,), {}),
    "UR5.jacobian": (UR5.jacobian, (Q,), {}),
    "UR5.ik": (UR5.ik, (T,), dict(q6_free=0.0)),
    "UR5.ik_nearest": (UR5.ik_nearest, (T, Q), {}),
    "UR5.ik_numeric": (UR5.ik_numeric, (T, Q), dict(restarts=2, seed=1)),
    "UR5.ik_batch": (UR5.ik_batch, (T[None],), {}),
    "robot.preset": (robot.preset, ("ur10e",), {}),
    "robot.franka_panda": (robot.franka_panda, (), dict(tool=np.eye(4), base=np.eye(4))),
    "robot.UniversalRobot": (robot.UniversalRobot, ("UR5",), dict(tool=np.eye(4), base=np.eye(4))),
    "SerialRobot.from_dh": (
        robot.SerialRobot.from_dh,
        ([[0.3, 0.0, 0.1, 0.0], [0.2, 1.0, 0.0, 0.1]],),
        dict(convention="modified", joint_types="RP", joint_limits=[[-1, 1], [0, 1]], velocity_limits=2.0),
    ),
    "SerialRobot.fk_all": (ARM.fk_all, (Q3,), {}),
    "SerialRobot.joint_axes": (ARM.joint_axes, (Q3,), {}),
    "SerialRobot.manipulability": (ARM.manipulability, (Q3,), {}),
    "SerialRobot.ik_numeric": (ARM.ik_numeric, (ARM.fk(Q3), Q3), dict(restarts=2, tolerance=1e-6, candidates=2)),
    "SerialRobot.ik_numeric_batch": (ARM.ik_numeric_batch, (ARM.fk(Q3)[None], Q3), dict(restarts=1, seed=2)),
    "vision.cloud_from_depth": (vision.cloud_from_depth, (DEPTH, K), dict(zmin=0.1, zmax=10.0)),
    "vision.mesh_from_organized": (vision.mesh_from_organized, (CLOUD,), dict(max_depth_jump=0.05)),
    "vision.canonical_frame": (vision.canonical_frame, (PLANE,), {}),
    "vision.canonicalize": (vision.canonicalize, (PLANE,), {}),
    "vision.fit_plane": (vision.fit_plane, (PLANE,), dict(threshold=0.01, seed=1)),
    "vision.fit_planes": (vision.fit_planes, (PLANE, 2), dict(threshold=0.01, min_inliers=10)),
    "vision.fit_line": (vision.fit_line, (PLANE,), dict(threshold=0.01, max_iterations=50)),
    "vision.show": (vision.show, (PLANE,), dict(max_points=50, point_size=2.0)),
    "vision.show/cameras": (vision.show, (PLANE,), dict(cameras=[(K, np.eye(4), 64, 48)], frustum_depth=0.1)),
    "vision.show/lines": (vision.show, (), dict(lines=[PLANE], frames=[np.eye(4)])),
    "vision.frustum": (vision.frustum, (K, np.eye(4), 64, 48), dict(depth=0.1)),
    "image.binarize": (image.binarize, (GREY,), {}),
    "image.erode": (image.erode, (GREY, 2), {}),
    "image.tophat": (image.tophat, (GREY, 2), {}),
    "image.disk": (image.disk, (3,), {}),
    "image.otsu_threshold": (image.otsu_threshold, (GREY,), {}),
    "image.fill_holes": (image.fill_holes, (MASK,), {}),
    "image.area_open": (image.area_open, (MASK, 5), {}),
    "image.label": (image.label, (MASK,), {}),
    "image.regionprops": (image.regionprops, (LABELS,), {}),
    "image.fit_calibration": (image.fit_calibration, ([10.0, 20.0, 30.0, 40.0], [1.0, 2.1, 2.9, 4.2], 1), {}),
    "camera.project": (camera.project, (X3, K, POSE), {}),
    "camera.reprojection_error": (camera.reprojection_error, (X3, X2, K, POSE), {}),
    "camera.pnp_fiore": (camera.pnp_fiore, (X3, X2, K), {}),
    "camera.refine_pose": (camera.refine_pose, (X3, X2, K, POSE), dict(max_iterations=5)),
    "camera.pnp_ransac": (camera.pnp_ransac, (X3, X2, K), dict(max_iterations=20, seed=2)),
    "camera.coplanar": (camera.coplanar, (X3,), {}),
    "camera.align_similarity": (camera.align_similarity, (X3, 2.0 * X3), {}),
    "camera.render_mesh": (
        camera.render_mesh,
        (TRI_V, TRI_F, K, POSE),
        dict(width=32, height=24, colors=np.full((3, 3), 200, np.uint8)),
    ),
    "camera.detect_sift": (camera.detect_sift, (GREY,), dict(max_features=20)),
    "camera.undistort_points": (camera.undistort_points, (X2, K, [0.1, 0.01, 0.0, 0.0, 0.0]), {}),
    "camera.undistort_image": (camera.undistort_image, (GREY, K, [0.1, 0.01, 0.0, 0.0, 0.0]), {}),
    "camera.fuse_voxels": (camera.fuse_voxels, (X3, np.tile([0.0, 0.0, 1.0], (12, 1))), dict(voxel=0.2)),
    "camera.consistent_depth": (camera.consistent_depth, (DEPTH, DEPTH), {}),
    "camera.intrinsics_from_35mm": (camera.intrinsics_from_35mm, (35.0, 640, 480), {}),
    "camera.marker_corners": (camera.marker_corners, (0.05,), {}),
    "camera.marker_image": (camera.marker_image, (3, 40), dict(border_bits=1)),
    "camera.marker_dictionaries": (camera.marker_dictionaries, (), {}),
    "camera.detect_markers": (camera.detect_markers, (GREY,), {}),
    "camera.marker_pose": (camera.marker_pose, (X2[:4], 0.05, K), {}),
    "camera.rotation_error_deg": (camera.rotation_error_deg, (np.eye(3), np.eye(3)), {}),
    "camera.match_descriptors": (camera.match_descriptors, (DESCRIPTORS, DESCRIPTORS[::-1]), dict(ratio=0.8)),
    "image.binarize_with_threshold": (image.binarize_with_threshold, (GREY,), {}),
    "image.dilate": (image.dilate, (GREY, 1), {}),
    "image.open": (image.open, (GREY, 1), {}),
    "image.close": (image.close, (GREY, 1), {}),
    "image.bottomhat": (image.bottomhat, (GREY, 1), {}),
}

SCALARS = [math.nan, math.inf, -math.inf, 1e300, -1e300, 1e-300, 0.0, -1.0, 0, -1, 2**62]
WRONG_TYPES = ["x", None, [1.0, 2.0], np.array([1.0, 2.0])]  # where a number is expected
ARRAYS = [
    np.array([]),
    np.zeros((0, 3)),
    np.zeros((2, 2, 2)),
    np.array([[np.nan, 0.0, 1.0]] * 3),
    np.full((4, 3), np.inf),
    np.full((3, 3), 1e300),
    np.array(["a", "b", "c"]),
    np.array([1 + 2j, 3j, 0j]),
    np.array([None, None, None], dtype=object),
    [[0.0, 1.0], [2.0]],  # ragged
]
BAD = SCALARS + ARRAYS


def is_scalar_parameter(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def replaceable(value) -> bool:
    """Numbers, arrays and what converts from them (intrinsics, poses); not rvc's own objects
    (a Path where a Path is required is a type, not a value)."""
    return isinstance(value, (int, float, list, tuple, np.ndarray, camera.Intrinsics, camera.Pose))


def check_result(result) -> None:
    """What a valid result must satisfy beyond existing: trajectories sample finite."""
    if isinstance(result, traj.Trajectory):
        s = result.sample(n=11)
        assert np.all(np.isfinite(s.q)) and np.all(np.isfinite(s.qd)) and np.all(np.isfinite(s.qdd))
    elif isinstance(result, traj.OrientationSpline):
        s = result.sample(n=11)
        assert np.all(np.isfinite(s.R)) and np.all(np.isfinite(s.w)) and np.all(np.isfinite(s.dw))
    elif isinstance(result, traj.Path):
        assert np.all(np.isfinite(result.evaluate(np.linspace(0.0, result.length, 5))[0]))
    elif isinstance(result, vision.Plane):
        assert np.isclose(np.linalg.norm(result.normal), 1.0)
    elif isinstance(result, vision.Line):
        assert np.isclose(np.linalg.norm(result.direction), 1.0)


@pytest.mark.parametrize("name", list(CASES))
@settings(max_examples=120, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_bad_input_gives_a_valid_result_or_an_rvc_error(name, data):
    fn, args, kwargs = CASES[name]
    slots = [("arg", i) for i in range(len(args)) if replaceable(args[i])]
    slots += [("kw", k) for k in kwargs if replaceable(kwargs[k])]
    if not slots:  # nothing to spoil: the valid call itself must work
        check_result(fn(*args, **kwargs))
        return
    kind, slot = data.draw(st.sampled_from(slots), label="argument")
    original = args[slot] if kind == "arg" else kwargs[slot]
    pool = SCALARS + WRONG_TYPES if is_scalar_parameter(original) else BAD
    bad = data.draw(st.sampled_from(pool), label="value")
    new_args = list(args)
    new_kwargs = dict(kwargs)
    if kind == "arg":
        new_args[slot] = bad
    else:
        new_kwargs[slot] = bad
    try:
        result = fn(*new_args, **new_kwargs)
    except rvc.Error as e:
        assert str(e), "every error says what is wrong"
        return
    check_result(result)


def test_every_public_function_is_in_the_campaign_or_excused():
    excused = {  # slow, file-system or composite entry points, each tested on its own
        "reconstruct",
        "load_reconstruction",
        "densify",
        "best_view_colors",
        "poisson_mesh",
        "pair_depth",
        "calibrate_chessboard",
        "find_chessboard",
        "detect_markers",
        "marker_image",
        "match_descriptors",
        "read_cloud",
        "write_cloud",
        "read_mesh",
        "write_mesh",
        "fit_boundary",
        "intersect_lines",
        "pose_errors",
        "rotation_error_deg",
        "to_skimage",
        "bottomhat",
        "close",
        "dilate",
        "open",
        "compose",
        "concatenate",
        "plot_trajectory",
        "joint_trajectory",
        "joint_path",
        "ur_models",
        "as_intrinsics",
        "IntrinsicsLike",
        "checked",
        "to_open3d",  # conversions of rvc's own types, tested against Open3D in test_display.py
        "from_open3d",
    }
    covered = {name.split(".")[-1].split("/")[0] for name in CASES}
    import inspect

    missing = []
    for module in (traj, robot, image, camera, vision):
        for n in dir(module):
            obj = getattr(module, n)
            if n.startswith("_") or inspect.isclass(obj) or inspect.ismodule(obj) or not callable(obj):
                continue
            if n not in covered and n not in excused:
                missing.append(f"{module.__name__}.{n}")
    assert not missing, missing


class _Interrupting:
    """An argument whose conversion is cut short by Ctrl-C."""

    def __array__(self, dtype=None, copy=None):
        raise KeyboardInterrupt

    def __index__(self):
        raise KeyboardInterrupt

    def __float__(self):
        raise KeyboardInterrupt


def test_ctrl_c_while_an_argument_converts_stays_a_keyboard_interrupt():
    # A failed conversion is the input's fault (rvc.InvalidInputError naming it), but an
    # interrupt that arrives meanwhile must reach the caller as the interrupt it is.
    for call in (
        lambda: traj.line(_Interrupting(), [1.0, 0.0, 0.0]),  # an array argument
        lambda: traj.trapezoidal(0.0, 1.0, duration=_Interrupting(), tc=0.2),  # a number
        lambda: traj.trapezoidal(0.0, 1.0, amax=1.0, vmax=1.0).sample(n=_Interrupting()),  # an integer
    ):
        with pytest.raises(KeyboardInterrupt):
            call()
