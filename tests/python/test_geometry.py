"""The rotation and pose vocabulary against scipy's Rotation and closed forms."""

import numpy as np
import pytest
import rvc
from hypothesis import given
from hypothesis import strategies as st
from rvc import geometry as g
from rvc import vision
from scipy.spatial.transform import Rotation

angles = st.floats(-10.0, 10.0, allow_nan=False)


@pytest.mark.parametrize("axis", ["x", "y", "z"])
@given(angle=angles)
def test_axis_rotations_match_scipy(axis, angle):
    R = {"x": g.rot_x, "y": g.rot_y, "z": g.rot_z}[axis](angle)
    np.testing.assert_allclose(R, Rotation.from_euler(axis, angle).as_matrix(), atol=1e-12)


@given(seed=st.integers(0, 2**32 - 1))
def test_quaternions_round_trip_in_scalar_first_order(seed):
    R = g.random_rotation(np.random.default_rng(seed))
    q = g.quat_from_matrix(R)
    xyzw = Rotation.from_matrix(R).as_quat()
    ref = np.r_[xyzw[3], xyzw[:3]]
    ref = -ref if ref[0] < 0 else ref
    np.testing.assert_allclose(q, ref, atol=1e-9)
    assert q[0] >= 0 and np.linalg.norm(q) == pytest.approx(1.0)
    np.testing.assert_allclose(g.matrix_from_quat(q), R, atol=1e-12)


@given(seed=st.integers(0, 2**32 - 1), scale=st.floats(1e-9, np.pi - 1e-6))  # the axis of pi is signless
def test_axis_angle_round_trips_and_matches_scipy(seed, scale):
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=3)
    rv = axis / np.linalg.norm(axis) * scale
    R = g.rotation_from_axis_angle(rv)
    np.testing.assert_allclose(R, Rotation.from_rotvec(rv).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(g.axis_angle(R), rv, atol=1e-9)
    assert g.rotation_angle(R) == pytest.approx(scale, abs=1e-9)
    np.testing.assert_allclose(g.rotation_from_axis_angle(axis, scale), R, atol=1e-12)


def test_near_pi_rotations_keep_their_precision():
    for axis in np.eye(3):
        R = g.rotation_from_axis_angle(axis, np.pi - 1e-7)
        np.testing.assert_allclose(g.matrix_from_quat(g.quat_from_matrix(R)), R, atol=1e-12)


def test_rotation_error_is_accurate_for_tiny_angles():
    R = g.rot_z(1e-9)
    assert g.rotation_error_deg(np.eye(3), R) == pytest.approx(np.degrees(1e-9), rel=1e-6)


def test_transforms_and_their_inverse():
    rng = np.random.default_rng(3)
    T = g.transform(g.random_rotation(rng), rng.normal(size=3))
    np.testing.assert_allclose(g.inverse_transform(T) @ T, np.eye(4), atol=1e-12)
    np.testing.assert_allclose(g.skew([1, 2, 3]) @ [4, 5, 6], np.cross([1, 2, 3], [4, 5, 6]))


def test_look_at_is_world_to_camera_with_opencv_axes():
    eye, target = np.array([0.5, -0.4, 0.3]), np.array([0.0, 0.1, 0.0])
    T = g.look_at(eye, target)
    p = vision.Pose.from_matrix(T)
    np.testing.assert_allclose(p.center, eye, atol=1e-12)
    np.testing.assert_allclose(g.inverse_transform(T)[:3, 3], eye, atol=1e-12)
    kk = vision.Intrinsics(500, 500, 320, 240)
    np.testing.assert_allclose(vision.project(target[None], kk, T)[0], [320, 240], atol=1e-9)
    above = vision.project((target + [0, 0, 0.05])[None], kk, p)[0]
    assert above[1] < 240  # world up is image up (y down)
    assert np.linalg.det(p.R) == pytest.approx(1.0)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: g.look_at([0, 0, 1], [0, 0, 0]), "parallel"),
        (lambda: g.look_at([0, 0, 1], [0, 0, 1]), "coincide"),
        (lambda: g.rot_z(np.nan), "finite"),
        (lambda: g.quat_from_matrix(2 * np.eye(3)), "not a rotation"),
        (lambda: g.matrix_from_quat([0, 0, 0, 0]), "zero"),
        (lambda: g.rotation_from_axis_angle([0, 0, 0], 1.0), "zero"),
        (lambda: g.transform(np.eye(2)), "shape"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        call()
