"""Sequential pairs, SIFT upsampling by size, and the renumbering that makes threaded
feature extraction give the one-thread database."""

import shutil
import sqlite3

import numpy as np
import pytest
import rvc
from PIL import Image
from rvc import vision
from rvc.camera import matching
from rvc.camera import reconstruction as rc
from rvc.synthetic import models


def brute_pairs(n, overlap, loop):
    steps = set(range(1, overlap + 1)) | {2**k for k in range(n.bit_length() + 1) if overlap < 2**k < n}
    out = set()
    for i in range(n):
        for s in steps:
            j = i + s
            if j >= n and loop:
                j %= n
            if j < n and j != i:
                out.add((min(i, j), max(i, j)))
    return out


@pytest.mark.parametrize(
    "n, overlap, loop", [(40, 10, False), (40, 10, True), (7, 3, True), (5, 10, True), (2, 1, False)]
)
def test_sequential_pairs_are_the_neighbours_and_the_powers_of_two(n, overlap, loop):
    names = [f"v{k:02d}" for k in range(n)]
    pairs = matching.sequential_pairs(names, overlap, loop)
    as_index = [(names.index(a), names.index(b)) for a, b in pairs]
    assert len(set(map(frozenset, as_index))) == len(pairs)  # each pair once
    assert {(min(p), max(p)) for p in as_index} == brute_pairs(n, overlap, loop)
    if loop and n > overlap:
        assert ("v00", names[-1]) in pairs or (names[-1], "v00") in pairs  # the sequence closes


def test_bad_overlap_and_names():
    for bad in (0, -1, 2.5, True):
        with pytest.raises(rvc.InvalidInputError, match="overlap=.* must be an integer of at least 1"):
            matching.sequential_pairs(["a", "b"], bad)
    with pytest.raises(rvc.InvalidInputError, match="names with spaces"):
        matching.write_pairs("/dev/null", [("a b.png", "c.png")])


def test_upsampling_follows_the_image_size_unless_told():
    assert matching.upsamples(320, 240, None) and not matching.upsamples(1024, 768, None)
    assert matching.upsamples(1024, 768, True) and not matching.upsamples(320, 240, False)


@pytest.fixture(scope="module")
def views(tmp_path_factory):
    folder = tmp_path_factory.mktemp("seq")
    K = vision.intrinsics_from_35mm(35.0, 320, 240)
    mesh = models.with_floor(models.textured_box(subdivisions=4))
    poses = models.orbit_poses(18, distance=0.45, elevation_deg=(30, 40), seed=0)
    for k, p in enumerate(poses):
        Image.fromarray(models.render(mesh, K, p, 320, 240, background=(60, 60, 60)).image).save(
            folder / f"view_{k:02d}.png"
        )
    return folder, K, poses


def dump(path):
    with sqlite3.connect(path) as db:
        return {
            t: sorted(db.execute(f"SELECT * FROM {t}"))
            for t in ("images", "keypoints", "descriptors", "frames", "frame_data", "cameras", "rigs", "rig_sensors")
        }


@pytest.mark.slow
def test_renumbering_undoes_a_shuffle_of_the_image_ids(views, tmp_path):
    folder, K, _ = views
    rec = rc.reconstruct(folder, tmp_path / "m", intrinsics=K, max_features=512, dense=False, progress=False)
    db = tmp_path / "m" / "colmap" / "database.db"
    shuffled = tmp_path / "shuffled.db"
    shutil.copyfile(db, shuffled)
    names = rec.images
    perm = np.random.default_rng(0).permutation(len(names)) + 1
    with sqlite3.connect(shuffled) as c:
        c.execute("DELETE FROM matches")
        c.execute("DELETE FROM two_view_geometries")
        for table, col in (
            ("images", "image_id"),
            ("keypoints", "image_id"),
            ("descriptors", "image_id"),
            ("frame_data", "data_id"),
            ("frame_data", "frame_id"),
            ("frames", "frame_id"),
        ):
            c.executemany(
                f"UPDATE {table} SET {col} = ? WHERE {col} = ?", [(100 + int(p), k + 1) for k, p in enumerate(perm)]
            )
            c.execute(f"UPDATE {table} SET {col} = {col} - 100 WHERE {col} > 100")
    assert dump(shuffled)["images"] != dump(db)["images"]
    assert matching.renumber_images(shuffled, names)
    assert dump(shuffled) == dump(db)
    assert not matching.renumber_images(shuffled, names)  # already in order
    with pytest.raises(rvc.InvalidInputError, match="holds 18 images, not the 3 named"):
        matching.renumber_images(shuffled, names[:3])


@pytest.mark.slow
def test_sequential_loop_matching_registers_an_orbit(views, tmp_path):
    folder, K, poses = views
    rec = rc.reconstruct(
        folder,
        tmp_path / "m",
        intrinsics=K,
        max_features=1024,
        matcher="sequential",
        overlap=3,
        loop=True,
        dense=False,
        progress=False,
    )
    assert rec.registered == sorted(rec.images)
    assert rec.report["pairs"] == len(matching.sequential_pairs(rec.images, 3, True)) < 18 * 17 // 2
    truth = np.array([p.center for p in poses])
    C = np.array([rec.cameras[n].center for n in rec.registered])
    sim = vision.align_similarity(C, truth)
    assert np.linalg.norm(sim.apply(C) - truth, axis=1).mean() < 3e-3 * 0.45  # 320 x 240 photos
    with pytest.raises(rvc.InvalidInputError, match="overlap=0"):
        rc.reconstruct(folder, tmp_path / "x", matcher="sequential", overlap=0)
    with pytest.raises(rvc.InvalidInputError, match="upsample='yes'"):
        rc.reconstruct(folder, tmp_path / "x", upsample="yes")
