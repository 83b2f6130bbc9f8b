"""rvc on Dask (make bench): the same batch on this machine serially and on a LocalCluster
of one and of two worker processes, with what each task sends and receives. The results
are checked equal to the serial run's; the times give the per-task cost from which the
scaling to N machines follows (time ~ tasks x cost / workers + transfer / bandwidth)."""

from __future__ import annotations

import pickle
import time

import numpy as np
from PIL import Image
from rvc.image import analysis2d as a2
from rvc.synthetic import parts


def _cluster(workers: int):
    import distributed

    cluster = distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None, env={"RVC_NUM_THREADS": "1"}
    )
    return cluster, distributed.Client(cluster)


def _timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def _workers(k: int) -> str:
    return f"{k} worker{'s' if k > 1 else ''}"


def dask_bench(rec=None) -> None:
    try:
        import distributed  # noqa: F401
    except ImportError:  # the dask extra is not installed
        print("dask: not installed (pip install 'rvc[dask]')")
        return
    import os
    import tempfile

    from rvc.camera import reconstruction as rc
    from rvc.camera.dense import DenseOptions, densify, view_points, view_tasks
    from rvc.synthetic import scenes
    from rvc.vision import pipeline

    folder = tempfile.mkdtemp(prefix="rvc_bench_dask_")
    paths = []
    for seed in range(24):
        paths.append(os.path.join(folder, f"coins_{seed:02d}.png"))
        Image.fromarray(parts.coins_and_usb(seed).image).save(paths[-1])
    scene = scenes.tabletop_scene(0, kind="boxes")
    frame = scenes.render(scene, seed=0)
    o = DenseOptions(neighbours=2, depth_margin=0.05)

    serial_t, serial = _timed(lambda: a2.analyze_many(paths, progress=False))
    times2d, dense = [f"serial {serial_t:.2f} s"], []
    for workers in (1, 2):
        cluster, client = _cluster(workers)
        with cluster, client:
            a2.analyze_many(paths[:2], client=client, progress=False)  # workers import rvc
            t, remote = _timed(lambda c=client: a2.analyze_many(paths, client=c, progress=False))
            assert all(a.classes == b.classes for a, b in zip(serial, remote))
            times2d.append(f"{_workers(workers)} {t:.2f} s")
            if rec is not None:
                r = densify(rc.load_reconstruction(rec.out_dir), o, mesh=False, client=client, progress=False)
                dense.append((workers, r.report["times_s"]["dense_depth"], r.dense_points))
    sent = np.mean([os.path.getsize(p) for p in paths])
    back = np.mean([len(pickle.dumps(a)) for a in serial])
    print(
        f"dask: 2D analysis of 24 images of 480 x 640: {', '.join(times2d)}; per task {sent / 1e3:.0f} kB out "
        f"(the PNG), {back / 1e6:.1f} MB back (the Analysis)"
    )
    K = scene.camera.K()
    frame_out = len(pickle.dumps((frame.rgb, frame.depth.astype(np.float32))))
    frame_back = len(pickle.dumps(pipeline.analyze(frame.rgb, frame.depth, K, pipeline.PipelineParams())))
    H, W = frame.depth.shape
    print(
        f"dask: an RGB-D frame of {W} x {H} sends {frame_out / 1e6:.1f} MB ({frame_out / (W * H):.0f} bytes per "
        f"pixel, depth as float32) and gets {frame_back / 1e6:.1f} MB back (the SceneAnalysis)"
    )
    if rec is None:
        return
    r = densify(rc.load_reconstruction(rec.out_dir), o, mesh=False, progress=False)
    times = [f"serial {r.report['times_s']['dense_depth']:.1f} s"]
    for workers, depth_s, points in dense:
        assert np.array_equal(points, r.dense_points), "a cluster's dense cloud differs from the serial one"
        times.append(f"{_workers(workers)} {depth_s:.1f} s")
    task = view_tasks(r, o, *_images(r))[0]
    sent = sum(a.nbytes for a in [task.grey, task.rgb] + [p[0] for p in task.partners])
    back = len(pickle.dumps(view_points(task, o)))
    W, H = rec.cameras[task.name].width, rec.cameras[task.name].height
    print(
        f"dask: dense depth of {len(rec.registered)} views ({W} x {H}): {', '.join(times)} (equal clouds); "
        f"per task {sent / 1e6:.1f} MB of images out (each image once per worker), {back / 1e6:.1f} MB of "
        "points, normals and colours back"
    )


def _images(rec):
    """The registered views' colour and grey images, as the dense stage reads them."""
    import os

    rgb, grey = {}, {}
    for n in rec.registered:
        with Image.open(os.path.join(rec.out_dir, "colmap", "images", n)) as im:
            rgb[n] = np.asarray(im.convert("RGB"))
        grey[n] = np.round(rgb[n] @ [0.299, 0.587, 0.114]).astype(np.uint8)
    return rgb, grey
