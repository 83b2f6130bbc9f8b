"""rvc on Dask (make bench): the same batch on this machine serially and on a LocalCluster
of one and of two worker processes, with what each task sends and receives. The results
are checked equal to the serial run's; the times give the per-task cost from which the
scaling to N machines follows (time ~ tasks x cost / workers + transfer / bandwidth)."""

from __future__ import annotations

import io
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


def dask_bench(rec=None) -> None:
    try:
        import distributed  # noqa: F401
    except ImportError:  # the dask extra is not installed
        print("dask: not installed (pip install 'rvc[dask]')")
        return
    images = []
    for seed in range(24):
        buf = io.BytesIO()
        Image.fromarray(parts.coins_and_usb(seed).image).save(buf, format="PNG")
        images.append(buf.getvalue())
    paths = []
    import tempfile

    folder = tempfile.mkdtemp(prefix="rvc_bench_dask_")
    for k, data in enumerate(images):
        paths.append(f"{folder}/coins_{k:02d}.png")
        with open(paths[-1], "wb") as fh:
            fh.write(data)
    serial_t, serial = _timed(lambda: a2.analyze_many(paths, progress=False))
    sent = np.mean([len(d) for d in images])
    back = np.mean([len(pickle.dumps(a)) for a in serial])
    line = [f"serial {serial_t:.2f} s"]
    dense_line = []
    for workers in (1, 2):
        cluster, client = _cluster(workers)
        with cluster, client:
            a2.analyze_many(paths[:2], client=client, progress=False)  # workers import rvc
            t, remote = _timed(lambda c=client: a2.analyze_many(paths, client=c, progress=False))
            assert all(a.classes == b.classes for a, b in zip(serial, remote))
            line.append(f"{workers} worker{'s' if workers > 1 else ''} {t:.2f} s")
            if rec is not None:
                from rvc.camera import reconstruction as rc
                from rvc.camera.dense import DenseOptions, densify

                o = DenseOptions(neighbours=2, depth_margin=0.05)
                r = rc.load_reconstruction(rec.out_dir)
                t, r = _timed(lambda r=r, o=o, c=client: densify(r, o, mesh=False, client=c, progress=False))
                dense_line.append((workers, t, r.report["times_s"]["dense_depth"], r.dense_points))
    print(
        f"dask: 2D analysis of 24 images of 480 x 640: {', '.join(line)}; per task {sent / 1e3:.0f} kB out "
        f"(the PNG), {back / 1e6:.1f} MB back (the Analysis)"
    )
    if rec is not None:
        from rvc.camera import reconstruction as rc
        from rvc.camera.dense import DenseOptions, densify

        r = rc.load_reconstruction(rec.out_dir)
        t, r = _timed(lambda: densify(r, DenseOptions(neighbours=2, depth_margin=0.05), mesh=False, progress=False))
        parts_ = [f"serial {r.report['times_s']['dense_depth']:.1f} s"]
        for workers, _, depth_s, points in dense_line:
            assert np.array_equal(points, r.dense_points), "a cluster's dense cloud differs from the serial one"
            parts_.append(f"{workers} worker{'s' if workers > 1 else ''} {depth_s:.1f} s")
        from rvc.camera.dense import view_points, view_tasks

        o = DenseOptions(neighbours=2, depth_margin=0.05)
        W, H = rec.cameras[rec.registered[0]].width, rec.cameras[rec.registered[0]].height
        grey = {n: np.zeros((H, W), np.uint8) for n in rec.registered}
        task = view_tasks(r, o, {n: np.zeros((H, W, 3), np.uint8) for n in rec.registered}, grey)[0]
        sent = sum(a.nbytes for a in [task.grey, task.rgb] + [p[0] for p in task.partners])
        real = view_tasks(r, o, *_images(r))[0]
        back = len(pickle.dumps(view_points(real, o)))
        print(
            f"dask: dense depth of {len(rec.registered)} views ({W} x {H}): {', '.join(parts_)} (equal clouds); "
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
