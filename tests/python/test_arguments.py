"""Integer arguments out of range, and requests larger than memory: rvc.InvalidInputError
naming the argument and its range (never pybind11's TypeError, MemoryError or a crash)."""

import numpy as np
import pytest
import rvc
from rvc import camera, image, robot, traj, vision

rng = np.random.default_rng(0)
POINTS = rng.normal(size=(50, 3))
SPLINE = traj.cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0])
PATH = traj.line([0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
CART = traj.cartesian(PATH, traj.trapezoidal(0.0, PATH.length, amax=1.0, vmax=0.5))
K = camera.Intrinsics(500.0, 500.0, 32.0, 24.0)
CUBE_V = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (4, 6)], float)
CUBE_F = np.array([[0, 1, 2], [1, 3, 2]])
X3 = rng.uniform(-1, 1, (20, 3)) + [0, 0, 5]
X2 = X3[:, :2] / X3[:, 2:] * 500 + [32, 24]

COUNT = [-1, 2**31, 2**40, 2**62, 2**70]  # a count or size: none of these is in range
SEED = [-1, 2**63, 2**70]  # seeds take [0, 2**63 - 1]

CALLS = {
    "Trajectory.sample(n)": (COUNT, lambda v: SPLINE.sample(n=v)),
    "Trajectory(t, derivative)": (COUNT, lambda v: SPLINE(0.5, v)),
    "Trajectory.evaluate(up_to)": (COUNT, lambda v: SPLINE.evaluate(np.zeros(3), up_to=v)),
    "CartesianTrajectory.sample(n)": (COUNT, lambda v: CART.sample(n=v)),
    "Path.evaluate(up_to)": (COUNT, lambda v: PATH.evaluate(np.zeros(3), up_to=v)),
    "polynomial(order)": (COUNT, lambda v: traj.polynomial(0.0, 1.0, duration=1.0, order=v)),
    "fit_plane(max_iterations)": (COUNT, lambda v: vision.fit_plane(POINTS, threshold=0.1, max_iterations=v)),
    "fit_plane(seed)": (SEED, lambda v: vision.fit_plane(POINTS, threshold=0.1, seed=v)),
    "fit_line(refine_iterations)": (COUNT, lambda v: vision.fit_line(POINTS, threshold=0.1, refine_iterations=v)),
    "fit_planes(count)": (COUNT, lambda v: vision.fit_planes(POINTS, v, threshold=0.1)),
    "fit_planes(min_inliers)": (
        [-5, 2**51, 2**70],
        lambda v: vision.fit_planes(POINTS, 1, threshold=0.1, min_inliers=v),
    ),
    "SerialRobot.ik_numeric(restarts)": (COUNT, lambda v: robot.UR5().ik_numeric(np.eye(4), np.zeros(6), restarts=v)),
    "SerialRobot.ik_numeric(seed)": (
        [-1, 2**32, 2**70],
        lambda v: robot.UR5().ik_numeric(np.eye(4), np.zeros(6), seed=v),
    ),
    "disk(radius)": (COUNT, lambda v: image.disk(v)),
    "area_open(min_area)": (COUNT[:1] + [2**31, 10**12, 2**70], lambda v: image.area_open(np.ones((4, 4), bool), v)),
    "label(connectivity)": ([-1, 2**40, 2**70], lambda v: image.label(np.ones((4, 4), bool), connectivity=v)),
    "erode(radius)": (COUNT, lambda v: image.erode(np.zeros((8, 8), np.uint8), v)),
    "render_mesh(width)": (COUNT, lambda v: camera.render_mesh(CUBE_V, CUBE_F, K, np.eye(4), width=v, height=48)),
    "render_mesh(supersample)": (
        COUNT,
        lambda v: camera.render_mesh(CUBE_V, CUBE_F, K, np.eye(4), width=64, height=48, supersample=v),
    ),
    "refine_pose(max_iterations)": (COUNT, lambda v: camera.refine_pose(X3, X2, K, np.eye(4), max_iterations=v)),
    "pnp_ransac(seed)": (SEED, lambda v: camera.pnp_ransac(X3, X2, K, seed=v)),
    "pnp_ransac(sample_size)": (COUNT, lambda v: camera.pnp_ransac(X3, X2, K, sample_size=v)),
}
CASES = [(call, v) for call, (values, _) in CALLS.items() for v in values]


@pytest.mark.parametrize(("call", "value"), CASES)
def test_integers_out_of_range_name_the_argument_and_its_range(call, value):
    name = call[call.index("(") + 1 : -1].split(", ")[-1]
    with pytest.raises(rvc.InvalidInputError) as info:
        CALLS[call][1](value)
    message = str(info.value)
    assert name in message and ("must be" in message or "would allocate" in message), message


@pytest.mark.parametrize("call", ["Trajectory.sample(n)", "fit_plane(seed)", "disk(radius)"])
def test_integers_must_be_integers(call):
    with pytest.raises(rvc.InvalidInputError, match="must be an integer"):
        CALLS[call][1](2.5)


@pytest.mark.parametrize(
    "call",
    [
        lambda: SPLINE.sample(n=10**9),
        lambda: CART.sample(n=10**9),
        lambda: image.disk(10**5),
    ],
)
def test_requests_larger_than_memory_are_refused_up_front(call):
    with pytest.raises(rvc.InvalidInputError, match=r"would allocate .* GiB, more than the .* GiB"):
        call()


def test_numpy_integers_are_integers():
    assert SPLINE.sample(n=np.int64(5)).q.shape == (5,)
    assert image.disk(np.int32(2)).shape == (5, 5)
