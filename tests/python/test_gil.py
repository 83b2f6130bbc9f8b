"""Long C++ calls release the GIL: a Python thread keeps running while each one works.

A spinning thread notes the longest it waited between two of its iterations while the main
thread makes the call. A call that held the GIL for its C++ work stalls the thread for
about that long; one that releases it leaves the thread waiting at most Python's switch
interval (set to 1 ms here) or the operating system's scheduling. Inputs are sized so that
each call takes about 10 ms or more on this machine, well above that noise; a call is measured
up to three times and passes if one run shows the thread running (a call that holds the GIL
stalls it every time). The module is marked serial: it runs alone, not beside other tests."""

from __future__ import annotations

import sys
import threading
import time

import numpy as np
import pytest
from rvc import camera, image, robot, traj, vision

pytestmark = pytest.mark.serial
ATTEMPTS = 3
rng = np.random.default_rng(0)


def longest_stall(fn) -> tuple[float, float]:
    """(seconds the call took, the longest the spinning thread waited during it)."""
    state = {"active": False, "worst": 0.0, "stop": False}

    def spin():
        last = time.perf_counter()
        while not state["stop"]:
            now = time.perf_counter()
            if state["active"] and now - last > state["worst"]:
                state["worst"] = now - last
            last = now

    interval = sys.getswitchinterval()
    sys.setswitchinterval(0.001)
    th = threading.Thread(target=spin, daemon=True)
    th.start()
    try:
        time.sleep(0.01)
        state["active"] = True
        t0 = time.perf_counter()
        fn()
        took = time.perf_counter() - t0
        state["active"] = False
    finally:
        state["stop"] = True
        th.join()
        sys.setswitchinterval(interval)
    return took, state["worst"]


def allowed_stall(took: float) -> float:
    return max(0.35 * took, 0.004)


def test_the_probe_sees_a_call_that_holds_the_gil():
    data = list(rng.random(2_000_000))
    took, stall = longest_stall(lambda: sorted(data))  # list.sort keeps the GIL throughout
    assert took > 0.05 and stall > allowed_stall(took), (took, stall)
    took, stall = longest_stall(lambda: time.sleep(0.05))
    assert stall < allowed_stall(took), (took, stall)


def _inputs():
    n = 1_000_000
    t = np.cumsum(rng.uniform(0.5, 1.5, n))
    q = np.cumsum(rng.normal(size=n))
    depth = (1.0 + rng.uniform(0, 0.01, (1500, 2000))).astype(np.float32)
    img = (rng.random((1500, 1500)) * 255).astype(np.uint8)
    big = (rng.random((5000, 5000)) * 255).astype(np.uint8)
    plane = np.column_stack([rng.uniform(-1, 1, (800_000, 2)), 0.001 * rng.normal(size=800_000)])
    ur5 = robot.UR5()
    Q = rng.uniform(-3, 3, (100_000, 6))
    X3 = rng.uniform(-1, 1, (500_000, 3)) + [0, 0, 5]
    K = camera.Intrinsics(800, 800, 320, 240)
    X2 = camera.project(X3, K, camera.Pose(np.eye(3), np.zeros(3)))
    return dict(t=t, q=q, depth=depth, img=img, big=big, plane=plane, ur5=ur5, Q=Q, X3=X3, X2=X2, K=K)


def _stereo_pair():
    """Two rendered views of the textured box on its floor, and the depth range they span."""
    from rvc.synthetic import models

    mesh = models.with_floor(models.textured_box(subdivisions=4))
    K = vision.intrinsics_from_35mm(35.0, 640, 480)
    poses = models.orbit_poses(20, distance=0.45, elevation_deg=(30,), seed=0)
    a, b = (models.render(mesh, K, poses[i], 640, 480) for i in (0, 1))
    z = a.depth[np.isfinite(a.depth)]
    return K, a, b, float(z.min()) * 0.9, float(np.percentile(z, 99))


D = SK = SA = SB = ZMIN = ZMAX = SPHERE = DEPTHS_BIG = SPLINE = CLOUD = LABELS = PANDA = None


def _ensure_inputs() -> None:
    """Builds the inputs (about half a gigabyte) on first use rather than at import: every test
    process imports this module, even where the serial marker deselects it."""
    global D, SK, SA, SB, ZMIN, ZMAX, SPHERE, DEPTHS_BIG, SPLINE, CLOUD, LABELS, PANDA
    if D is not None:
        return
    D = _inputs()
    SK, SA, SB, ZMIN, ZMAX = _stereo_pair()
    SPHERE = rng.normal(size=(4000, 3))
    SPHERE /= np.linalg.norm(SPHERE, axis=1, keepdims=True)
    DEPTHS_BIG = (1 + rng.uniform(0, 0.01, (4000, 4000))).astype(np.float32)
    SPLINE = traj.cubic_spline(D["t"], D["q"], v0=0, vn=0)
    CLOUD = vision.cloud_from_depth(D["depth"], vision.Intrinsics(1500, 1500, 1000, 750))
    LABELS = image.label(D["img"] > 128).labels
    PANDA = robot.franka_panda()


CALLS = {
    "cubic_spline": lambda: traj.cubic_spline(D["t"], D["q"], v0=0, vn=0),
    "cubic_spline natural": lambda: traj.cubic_spline(D["t"], D["q"], bc="natural"),
    "smoothing_spline": lambda: traj.smoothing_spline(D["t"], D["q"], mu=0.5),
    "multipoint_trapezoidal": lambda: traj.multipoint_trapezoidal(D["q"][:20_000], amax=1.0, vmax=1.0),
    "Trajectory.evaluate": lambda: SPLINE.evaluate(np.linspace(D["t"][0], D["t"][-1], 1_000_000)),
    "CartesianTrajectory.sample": lambda: traj.cartesian(
        traj.line([0, 0, 0], [1, 0, 0]), traj.trapezoidal(0, 1, amax=1, vmax=1)
    ).sample(n=1_500_000),
    "SerialRobot.fk": lambda: D["ur5"].fk(D["Q"]),
    "SerialRobot.fk_all": lambda: D["ur5"].fk_all(D["Q"]),
    "SerialRobot.jacobian": lambda: D["ur5"].jacobian(D["Q"]),
    "SerialRobot.manipulability": lambda: D["ur5"].manipulability(D["Q"]),
    "UniversalRobot.ik_batch": lambda: D["ur5"].ik_batch(D["ur5"].fk(D["Q"][:20_000])),
    "SerialRobot.ik_numeric_batch": lambda: PANDA.ik_numeric_batch(PANDA.fk(np.zeros((40, 7)) + 0.3), np.zeros(7)),
    "cloud_from_depth": lambda: vision.cloud_from_depth(DEPTHS_BIG, vision.Intrinsics(3000, 3000, 2000, 2000)),
    "mesh_from_organized": lambda: vision.mesh_from_organized(CLOUD),
    "canonical_frame": lambda: vision.canonical_frame(rng.normal(size=(1_000_000, 3))),
    "fit_plane": lambda: vision.fit_plane(D["plane"], threshold=0.005, seed=0),
    "fit_planes": lambda: vision.fit_planes(D["plane"], 2, threshold=0.005),
    "fit_line": lambda: vision.fit_line(D["plane"][:50_000], threshold=0.005, seed=0),
    "erode": lambda: image.erode(D["big"], 7),
    "tophat": lambda: image.tophat(D["big"], 7),
    "label": lambda: image.label(D["big"] > 128),
    "regionprops": lambda: image.regionprops(LABELS),
    "fill_holes": lambda: image.fill_holes(D["big"] > 128),
    "area_open": lambda: image.area_open(D["img"] > 128, 20),
    "pnp_fiore": lambda: camera.pnp_fiore(D["X3"], D["X2"], D["K"]),
    "pnp_ransac": lambda: camera.pnp_ransac(D["X3"][:60_000], D["X2"][:60_000], D["K"]),
    "detect_sift": lambda: camera.detect_sift(D["img"][:800, :800]),
    "match_descriptors": lambda: camera.match_descriptors(
        rng.random((3000, 128)).astype(np.float32), rng.random((3000, 128)).astype(np.float32)
    ),
    "detect_markers": lambda: camera.detect_markers(D["img"][:1000, :1000]),
    "undistort_image": lambda: camera.undistort_image(D["img"], D["K"], [0.1, 0.01, 0, 0, 0]),
    "pair_depth": lambda: camera.pair_depth(SA.image, SK, SA.pose, SB.image, SK, SB.pose, zmin=ZMIN, zmax=ZMAX),
    "consistent_depth": lambda: camera.consistent_depth(DEPTHS_BIG, DEPTHS_BIG[::-1]),
    "fuse_voxels": lambda: camera.fuse_voxels(D["plane"], np.tile([0.0, 0.0, 1.0], (len(D["plane"]), 1)), voxel=0.01),
    "poisson_mesh": lambda: camera.poisson_mesh(0.5 * SPHERE[:2000], SPHERE[:2000], depth=5),
}


@pytest.mark.parametrize("name", list(CALLS))
def test_a_python_thread_runs_during_the_call(name):
    _ensure_inputs()
    runs = []
    for _ in range(ATTEMPTS):
        took, stall = longest_stall(CALLS[name])
        if stall < allowed_stall(took):
            return
        runs.append(f"a {took * 1e3:.1f} ms call stalled the thread {stall * 1e3:.1f} ms")
    pytest.fail(f"{name}: " + "; ".join(runs))
