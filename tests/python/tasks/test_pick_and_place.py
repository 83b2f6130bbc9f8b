"""The simulated cell against rvc's kinematics, the marker geometry, and the whole task end
to end on a seeded layout."""

import json
from functools import cache

import mujoco
import numpy as np
import pytest
import rvc
from rvc import robot, vision
from rvc.geometry import transform
from rvc.tasks import cell, outputs
from rvc.tasks import pick_and_place as pp


@cache
def sim():
    return pp.Simulation(cell.random_layout(0), pp.TaskConfig(animation_period=0))


@pytest.mark.parametrize("model", ["UR5", "UR10", "UR5e", "UR16e"])
def test_simulated_tcp_and_camera_follow_rvc_kinematics(model):
    ur5 = getattr(robot, model)(tool=cell.tcp_tool())
    s = (
        sim()
        if model == "UR5"
        else pp.Simulation(cell.random_layout(0, scale=cell.scale_of(ur5)), pp.TaskConfig(), ur5)
    )
    tcp = mujoco.mj_name2id(s.model, mujoco.mjtObj.mjOBJ_SITE, "tcp")
    cam = mujoco.mj_name2id(s.model, mujoco.mjtObj.mjOBJ_CAMERA, "wrist")
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, 6)
        s.set_configuration(q)
        T = ur5.fk(q)
        np.testing.assert_allclose(s.data.site_xpos[tcp], T[:3, 3], atol=1e-12)
        np.testing.assert_allclose(s.data.site_xmat[tcp].reshape(3, 3), T[:3, :3], atol=1e-12)
        C = T @ cell.camera_in_tcp()
        np.testing.assert_allclose(s.data.cam_xpos[cam], C[:3, 3], atol=1e-12)
        # MuJoCo's camera looks along its -z with y up: OpenCV's axes turned by pi about x.
        np.testing.assert_allclose(s.data.cam_xmat[cam].reshape(3, 3), C[:3, :3] @ np.diag([1, -1, -1]), atol=1e-9)


def test_wrist_camera_sees_markers_where_they_are():
    s = sim()
    ur5 = robot.UR5(tool=cell.tcp_tool())
    q = ur5.ik_nearest(transform(pp.R_DOWN, [0.2, 0.0, 0.32]), [np.pi, -1.7, 1.7, -1.57, -1.57, -1.8])
    s.set_configuration(q)
    img = s.render("wrist", cell.WRIST_CAMERA["width"], cell.WRIST_CAMERA["height"])
    T_cam = ur5.fk(q) @ cell.camera_in_tcp()
    dets = pp.detect(img, T_cam, cell.wrist_intrinsics(), 0.0)
    assert len(dets) >= 3
    lay = s.layout
    upright = 0
    for d in dets:
        truth = lay.cubes.get(d.marker_id) or lay.destinations[d.marker_id]
        assert np.hypot(d.position[0] - truth[0], d.position[1] - truth[1]) < 3e-3, d.marker_id
        # A small marker seen at a slant may come out in its mirrored planar pose: fuse()
        # drops detections whose normal is more than 20 degrees from vertical.
        if d.normal[2] >= np.cos(np.radians(20)):
            upright += 1
            assert abs(np.degrees(pp.wrap(d.yaw - truth[2]))) < 3.0, d.marker_id
        # The projected corners of the true marker are where they were detected.
        side = cell.MARKER_SIDE_CUBE if d.marker_id in cell.CUBE_IDS else cell.MARKER_SIDE_DEST
        z = pp.MARKER_PLANES["cube" if d.marker_id in cell.CUBE_IDS else "destination"]
        c, s_ = np.cos(truth[2]), np.sin(truth[2])
        world = vision.marker_corners(side) @ np.array([[c, s_, 0], [-s_, c, 0], [0, 0, 1]]) + [truth[0], truth[1], z]
        inv = np.linalg.inv(T_cam)
        uv = vision.project(world, cell.wrist_intrinsics(), (inv[:3, :3], inv[:3, 3]))
        # Corners on lines fitted to the markers' edges, on MuJoCo's filtered textures: about
        # 0.4 px (OpenCV's fixed 5 px subpixel window was 6 px off on a 30 px marker).
        err = np.abs(uv - d.corners).max(axis=1)
        assert np.median(err) < 0.6 and err.max() < 1.2
    assert upright >= 2


def test_grasp_yaws_turn_the_cube_onto_its_destination():
    for cube in np.radians([-170, -91, -44, 0, 30, 89, 135, 179]):
        for dest in np.radians([-120, 0, 45, 170]):
            for mode in ("top", "yaw", "tilted"):
                pick, place = pp.grasp_yaws(mode, cube, dest)
                steps = (pick - cube) / (np.pi / 2)
                assert abs(steps - round(steps)) < 1e-9  # the fingers close on two faces
                if mode != "yaw":
                    assert abs(pick) <= np.pi / 4 + 1e-12
                assert abs(pp.wrap(cube + (place - pick) - dest)) < 1e-9
    with pytest.raises(rvc.InvalidInputError, match="orientation mode"):
        pp.grasp_yaws("sideways", 0.0, 0.0)


def test_fuse_rejects_tilted_detections_and_averages_the_rest():
    def det(i, p, yaw, tilt_deg=0.0, px=40.0):
        t = np.radians(tilt_deg)
        return pp.Detection(i, 0.0, np.array(p, float), np.array([np.sin(t), 0, np.cos(t)]), yaw, px, np.array(p))

    ds = [
        det(1, [0.5, 0.1, 0.045], 0.10),
        det(1, [0.502, 0.1, 0.045], 0.12),
        det(1, [0.7, 0.3, 0.045], 2.0, tilt_deg=40),
        det(2, [0.3, -0.2, 0.0], np.pi - 0.01),
        det(2, [0.3, -0.2, 0.0], -np.pi + 0.03),
    ]
    f = pp.fuse(ds)
    assert f[1]["count"] == 2 and f[1]["x"] == pytest.approx(0.501) and f[1]["yaw"] == pytest.approx(0.11)
    assert abs(pp.wrap(f[2]["yaw"] - (np.pi + 0.01))) < 1e-9  # circular mean across +-pi


@cache
def task(seed=0):
    return pp.run(pp.TaskConfig(seed=seed, animation_period=0.0))


@pytest.mark.slow
def test_task_places_every_cube_end_to_end(tmp_path):
    r = task()
    assert r.cubes_placed == 4
    for c in r.cubes:
        assert c.placed, c.reason
        assert c.position_error_m < 0.01 and c.yaw_error_deg < 5.0
        est, true = c.estimated_pose, c.true_initial_pose
        assert np.hypot(est["x"] - true["x"], est["y"] - true["y"]) < 5e-3  # the scan's estimate
    assert sorted(c.orientation for c in r.cubes) == ["tilted", "top", "top", "yaw"]
    # The errors in the result are MuJoCo's: recompute them from the final poses.
    for c in r.cubes:
        dx, dy, _ = r.layout.destinations[c.destination_id]
        assert np.hypot(c.final_pose["x"] - dx, c.final_pose["y"] - dy) == pytest.approx(c.position_error_m)
        # z: the final centre above a cube resting on the table (half its size), flat: about 0
        assert c.z_error_m == pytest.approx(c.final_pose["z"] - cell.CUBE_SIZE / 2) and abs(c.z_error_m) < 2e-3
    paths = outputs.write(r, str(tmp_path), animation=False)
    with open(paths["result"], encoding="utf-8") as fh:
        data = json.load(fh)
    assert set(data) == {
        "robot",
        "cubes",
        "cubes_placed",
        "arm_contacts",
        "arm_contact_events",
        "replanned",
        "simulated_time_s",
        "wall_time_s",
        "timing",
        "cycle_time_s",
        "joints",
    }
    assert data["timing"] == "trapezoid" and data["cycle_time_s"] == pytest.approx(r.simulated_time_s)
    assert set(data["joints"]) == {"qd", "qdd", "qddd"} and len(data["joints"]["qd"]["peak"]) == 6
    assert data["robot"] == "UR5" and data["arm_contacts"] == 0 and data["arm_contact_events"] == []
    assert set(data["cubes"][0]) >= {
        "id",
        "placed",
        "estimated_pose",
        "true_initial_pose",
        "destination",
        "position_error_m",
        "yaw_error_deg",
    }
    assert data["cubes_placed"] == 4
    rows = (tmp_path / "joint_trajectory.csv").read_text().splitlines()
    assert rows[0].startswith("t [s],shoulder_pan_joint [rad]") and len(rows) > 1000
    assert (tmp_path / "program.script").stat().st_size > 100_000 and (tmp_path / "run.mcap").stat().st_size > 1_000_000
    for name in ("scan_path", "frames", "pick", "home", "place", "joints", "end_effector"):
        assert (tmp_path / f"{name}.png").stat().st_size > 10_000
    # The joints tracked their commands: a PD loop, not a teleport.
    err = np.abs(r.log["q"] - r.log["q_cmd"]).max()
    assert 1e-6 < err < np.radians(3)


@pytest.mark.slow
def test_a_cube_out_of_reach_is_reported_and_skipped():
    layout = cell.random_layout(1)
    layout.cubes[3] = (0.86, -0.42, 0.3)  # on the table, beyond the arm's reach with the tool down
    r = pp.run(pp.TaskConfig(seed=1, animation_period=0.0), layout=layout)
    by_id = {c.id: c for c in r.cubes}
    assert not by_id[3].placed and by_id[3].position_error_m is None
    assert "reach" in by_id[3].reason or "never seen" in by_id[3].reason
    assert all(by_id[i].placed for i in (0, 1, 2))


def test_contacts_of_the_arm_are_found_before_and_counted_during_a_move():
    """A move that drives the TCP through the table is caught by the checker, and executed,
    counted once per pair that starts touching; the same move above the table is clean."""
    from rvc import traj
    from rvc.tasks import collision

    s = pp.Simulation(cell.random_layout(0), pp.TaskConfig(animation_period=0))
    ur5 = robot.UR5(tool=cell.tcp_tool())
    q0 = ur5.ik_nearest(transform(pp.R_DOWN, [0.42, 0.1, 0.2]), [np.pi, -1.7, 1.7, -1.57, -1.57, -1.8])
    q1 = ur5.ik_nearest(transform(pp.R_DOWN, [0.42, 0.1, -0.05]), q0)  # 5 cm into the table
    s.set_configuration(q0)
    down = traj.polynomial(q0, q1, duration=1.0, order=5)
    hit = s.collision(down)
    assert hit is not None and "table" in hit.geoms
    assert 0.3 < hit.time < 1.0  # the pads reach the table on the way, not at the start
    up = traj.polynomial(q0, ur5.ik_nearest(transform(pp.R_DOWN, [0.42, 0.1, 0.3]), q0), duration=1.0, order=5)
    assert s.collision(up) is None
    assert s.contacts.count == 0
    s.run(down)
    assert s.contacts.count >= 1 and any("table" in e["geoms"] for e in s.contacts.events)
    n = s.contacts.count
    s.hold(0.2, q1)  # resting on the table: the same pairs, no new onsets
    assert s.contacts.count == n
    # The arm's geoms are the chain's and the gripper's; no link pair touches everywhere.
    names = {s.model.geom(i).name for i in np.flatnonzero(collision.arm_geoms(s.model))}
    assert {"link2_0", "gripper_bar", "pad_left", "wrist_camera"} <= names and "table" not in names
    assert collision.always_in_contact(s.model, ur5) == []


def test_an_arm_too_small_for_the_cell_is_refused_by_name():
    with pytest.raises(rvc.InvalidInputError, match=r"UR3e's reach .* 0\.457 m is below"):
        pp.run(pp.TaskConfig(robot="ur3e"))
    with pytest.raises(rvc.InvalidInputError, match="unknown robot"):
        pp.run(pp.TaskConfig(robot="kuka"))


def test_layouts_scale_with_the_arm_and_keep_clear_of_obstacles():
    big = cell.random_layout(3, scale=1.45, obstacles=((0.6, 0.0, 0.05, 0.05, 0.2),))
    xy = np.array([p[:2] for p in [*big.cubes.values(), *big.destinations.values()]])
    assert np.all(np.linalg.norm(xy, axis=1) >= 0.3 * 1.45)
    assert np.all((xy[:, 0] >= 0.28 * 1.45) & (xy[:, 0] <= 0.62 * 1.45))
    assert np.all((np.abs(xy[:, 0] - 0.6) >= 0.05 + 0.06 * 1.45) | (np.abs(xy[:, 1]) >= 0.05 + 0.06 * 1.45))
    d = np.linalg.norm(xy[:, None] - xy[None], axis=2) + np.eye(8)
    assert d.min() >= 0.12 * 1.45
    with pytest.raises(rvc.InvalidInputError, match="scale"):
        cell.random_layout(0, scale=10.0)
    with pytest.raises(rvc.InvalidInputError, match="no layout"):
        cell.random_layout(0, region=((0.3, 0.35), (0.0, 0.05)))


@pytest.mark.slow
@pytest.mark.parametrize("model", ["ur10", "ur5e"])
@pytest.mark.parametrize("seed", range(3))
def test_other_arms_place_every_cube_without_touching_anything(model, seed):
    r = pp.run(pp.TaskConfig(seed=seed, robot=model, animation_period=0.0))
    assert r.robot.lower() == model
    for c in r.cubes:
        assert c.placed, c.reason
        assert c.position_error_m < 0.01 and c.yaw_error_deg < 5.0
    assert r.arm_contacts == 0, r.contact_events


@pytest.mark.slow
def test_an_obstacle_in_the_way_is_planned_around_or_reported():
    """A wall between home and cube 0: unchecked, the arm runs into it; checked, every move
    that would touch it is raised over it or the cube is reported, and nothing is touched."""
    layout = cell.random_layout(0)
    mid = (np.array([0.42, 0.0]) + np.array(layout.cubes[0][:2])) / 2
    wall = ((float(mid[0]), float(mid[1]), 0.01, 0.05, 0.26),)
    blind = pp.run(pp.TaskConfig(seed=0, obstacles=wall, check_collisions=False, animation_period=0.0))
    assert blind.arm_contacts > 0 and any("obstacle0" in e["geoms"] for e in blind.contact_events)
    r = pp.run(pp.TaskConfig(seed=0, obstacles=wall, animation_period=0.0))
    assert r.arm_contacts == 0, r.contact_events
    assert r.replanned and all("obstacle0" in m for m in r.replanned)
    by_id = {c.id: c for c in r.cubes}
    assert by_id[0].placed  # raised over the wall
    for c in r.cubes:
        assert c.placed or "collides" in c.reason, c.reason
