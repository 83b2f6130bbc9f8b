"""Work on a Dask cluster (a LocalCluster of two worker processes): the dense stage of a
reconstruction, the 2D analysis of many images and the 3D analysis of many RGB-D frames
give the serial run's results bit for bit; results come back in input order; a task's
error reaches the caller."""

import functools

import numpy as np
import pytest
import rvc
from PIL import Image
from rvc import traj, vision
from rvc.batch import run_many
from rvc.camera import reconstruction as rc
from rvc.camera.dense import DenseOptions, densify
from rvc.image import analysis2d as a2
from rvc.synthetic import models, parts, scenes
from rvc.vision import pipeline

distributed = pytest.importorskip("distributed", reason="the dask extra (rvc[dask]) is part of make test")


@pytest.fixture(scope="module")
def client():
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, env={"RVC_NUM_THREADS": "1"}
        ) as cluster,
        distributed.Client(cluster) as c,
    ):
        yield c


def test_results_come_back_in_order_and_errors_reach_the_caller(client):
    plan = functools.partial(traj.trapezoidal, amax=1.0, vmax=2.0)
    ends = [float(k + 1) for k in range(12)]
    got = run_many(plan, [(0.0, b) for b in ends], client=client)
    assert [g.t1 for g in got] == [plan(0.0, b).t1 for b in ends]
    seen = []
    run_many(np.sqrt, [(float(k),) for k in range(5)], client=client, done=seen.append)
    assert sorted(seen) == list(range(5))
    with pytest.raises(rvc.InvalidInputError, match="not finite"):
        run_many(plan, [(0.0, 1.0), (0.0, float("nan"))], client=client)


def same_analysis(a, b):
    assert a.classes == b.classes and a.names == b.names
    for k in a.segmentation.props:
        assert np.array_equal(a.segmentation.props[k], b.segmentation.props[k], equal_nan=True), k
    assert np.array_equal(a.overlay, b.overlay)


def test_2d_analysis_of_many_images_equals_the_serial_run(client, tmp_path):
    import skimage.data

    paths = []
    for k, image in enumerate([skimage.data.coins(), parts.coins_and_usb(0).image, parts.coins_and_usb(1).image]):
        paths.append(tmp_path / f"coins_{k}.png")
        Image.fromarray(image).save(paths[-1])
    serial = a2.analyze_many(paths, progress=False)
    remote = a2.analyze_many(paths, client=client, progress=False)
    assert len(serial) == 3 and sum(len(a.classes) for a in serial) > 10
    for a, b in zip(serial, remote):
        same_analysis(a, b)
    same_analysis(serial[0], a2.analyze_coins(skimage.data.coins()))  # read from the file as given
    calibration = a2.calibrate_parts(parts.calibration_set("washer"), parts.calibration_set("bolt"))
    images = [parts.washers_and_bolts(s).image for s in (0, 1)]
    for a, b in zip(
        a2.analyze_many(images, "washers_bolts", calibration=calibration, progress=False),
        a2.analyze_many(images, "washers_bolts", calibration=calibration, client=client, progress=False),
    ):
        same_analysis(a, b)


def test_2d_analysis_refuses_bad_input(tmp_path):
    with pytest.raises(rvc.InvalidInputError, match="kind='bolts' must be"):
        a2.analyze_many([], "bolts")
    with pytest.raises(rvc.InvalidInputError, match="needs calibration="):
        a2.analyze_many([], "washers_bolts")
    with pytest.raises(rvc.InvalidInputError, match=r"images\[0\]: cannot read"):
        a2.analyze_many([tmp_path / "missing.png"], progress=False)


def test_3d_analysis_of_many_frames_equals_the_serial_run(client):
    frames, K = [], None
    for seed, kind in ((0, "boxes"), (1, "boxes"), (2, "boxes")):
        scene = scenes.tabletop_scene(seed, kind=kind)
        frames.append(scenes.render(scene, seed=seed))
        K = scene.camera.K()
    params = pipeline.PipelineParams(zmin=0.2, zmax=2.0)
    serial = pipeline.analyze_many(frames, K, params, progress=False)
    remote = pipeline.analyze_many(frames, K, params, client=client, progress=False)
    assert sum(len(s.objects) for s in serial) >= 3
    for s, r in zip(serial, remote):
        assert np.array_equal(s.table.normal, r.table.normal) and s.table.d == r.table.d
        assert np.array_equal(s.labels, r.labels)
        assert len(s.objects) == len(r.objects)
        for a, b in zip(s.objects, r.objects):
            assert np.array_equal(a.corners, b.corners) and np.array_equal(a.frame.axes, b.frame.axes)
    with pytest.raises(rvc.InvalidInputError, match=r"frames\[0\] must be"):
        pipeline.analyze_many([np.zeros((4, 4))], K)


@pytest.mark.slow
def test_dense_stage_on_a_cluster_equals_the_serial_run(client, tmp_path):
    K = vision.intrinsics_from_35mm(35.0, 320, 240)
    mesh = models.with_floor(models.textured_box(subdivisions=4))
    poses = models.orbit_poses(8, distance=0.45, elevation_deg=(30, 40), azimuth_range_deg=(0, 120), seed=0)
    (tmp_path / "photos").mkdir()
    for k, p in enumerate(poses):
        image = models.render(mesh, K, p, 320, 240, background=(60, 60, 60)).image
        Image.fromarray(image).save(tmp_path / "photos" / f"view_{k:02d}.png")
    rec = rc.reconstruct(
        tmp_path / "photos", tmp_path / "m", intrinsics=K, max_features=1024, dense=False, progress=False
    )
    o = DenseOptions(poisson_depth=6)
    serial = densify(rec, o, texture=False, progress=False)
    P, N, C, V = serial.dense_points.copy(), serial.dense_normals.copy(), serial.dense_colors.copy(), serial.mesh
    remote = densify(rc.load_reconstruction(tmp_path / "m"), o, texture=False, client=client, progress=False)
    assert len(P) > 1000
    assert np.array_equal(P, remote.dense_points) and np.array_equal(N, remote.dense_normals)
    assert np.array_equal(C, remote.dense_colors)
    assert np.array_equal(V.vertices, remote.mesh.vertices) and np.array_equal(V.faces, remote.mesh.faces)
