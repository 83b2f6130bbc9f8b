"""Which image pairs a reconstruction matches, and how finely SIFT looks at each image.

Exhaustive matching compares every pair: n (n - 1) / 2 of them, 780 for 40 photos. Photos
taken in order (walking around an object, a robot's scan) only overlap their neighbours
in that order, and :func:`sequential_pairs` lists those: each image with the next
`overlap` ones and, as COLMAP's sequential matcher does, with the ones 2^k further on
(k with 2^k > overlap), which tie distant parts of the sequence together. With `loop` the
sequence closes (an orbit: the last photo neighbours the first).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Sequence

from rvc.errors import InvalidInputError

__all__ = ["sequential_pairs", "write_pairs", "upsamples", "renumber_images", "UPSAMPLE_BELOW_PIXELS"]

# Images with fewer pixels than this are doubled before SIFT's first octave (COLMAP's
# default, first_octave=-1): small images give too few features at their own scale. Larger
# ones give more than matching keeps (max_features) at their own scale, so they are not
# doubled (4x fewer pixels in the largest octave: extraction 3.7x faster at 1024 x 768).
UPSAMPLE_BELOW_PIXELS = 500_000


def upsamples(width: int, height: int, upsample: bool | None) -> bool:
    """Whether SIFT doubles an image of this size before its first octave."""
    return bool(upsample) if upsample is not None else width * height < UPSAMPLE_BELOW_PIXELS


def sequential_pairs(names: Sequence[str], overlap: int = 10, loop: bool = False) -> list[tuple[str, str]]:
    """The pairs of sequential matching, each once, in the order of `names`."""
    if isinstance(overlap, bool) or not isinstance(overlap, int) or overlap < 1:
        raise InvalidInputError(f"overlap={overlap!r} must be an integer of at least 1")
    n = len(names)
    steps = list(range(1, overlap + 1))
    k = 1
    while k < n:
        if k > overlap:
            steps.append(k)
        k *= 2
    seen, pairs = set(), []
    for i in range(n):
        for s in steps:
            j = i + s
            if j >= n:
                if not loop:
                    continue
                j %= n
            key = (min(i, j), max(i, j))
            if i != j and key not in seen:
                seen.add(key)
                pairs.append((names[i], names[j]))
    return pairs


def write_pairs(path: str | os.PathLike, pairs: Sequence[tuple[str, str]]) -> None:
    """COLMAP's pair list: one 'name1 name2' line per pair."""
    for a, b in pairs:
        if " " in a or " " in b:
            raise InvalidInputError(f"image names with spaces cannot be listed for sequential matching: {a!r}, {b!r}")
    with open(path, "w", encoding="utf-8") as fh:
        fh.writelines(f"{a} {b}\n" for a, b in pairs)


def renumber_images(database: str | os.PathLike, names: Sequence[str]) -> bool:
    """Gives the images of a COLMAP database the ids 1, 2, ... in the order of `names`.

    COLMAP's extraction on several threads writes each image when its features are done,
    so the ids (and with them the order of matching and mapping) depend on which thread
    finished first; the features themselves do not. Renumbered in the order one thread
    would have read them, the database is the one-thread database. The ids appear in the
    images, keypoints and descriptors tables, in the pose priors of camera data (GPS from
    EXIF) and, with one frame per image (its rig kept), in frames and frame_data. Returns
    whether anything changed; InvalidInputError when the database holds other images or a
    layout this does not know (a frame with several images, tables missing)."""
    import sqlite3

    try:
        with contextlib.closing(sqlite3.connect(os.fspath(database))) as db, db:
            ids = dict(db.execute("SELECT name, image_id FROM images"))
            if sorted(ids) != sorted(names):
                raise InvalidInputError(f"the database holds {len(ids)} images, not the {len(names)} named")
            want = {n: k + 1 for k, n in enumerate(names)}
            if all(ids[n] == want[n] for n in names):
                return False
            frames = dict(db.execute("SELECT data_id, frame_id FROM frame_data WHERE sensor_type = 0"))
            others = db.execute("SELECT COUNT(*) FROM frame_data WHERE sensor_type != 0").fetchone()[0]
            if sorted(frames) != sorted(ids.values()) or any(frames[i] != i for i in frames) or others:
                raise InvalidInputError("the database's frames are not one per image: cannot renumber its images")
            shift = 1 + max(max(ids.values()), len(names))
            pairs = [(ids[n], want[n]) for n in names]
            camera = " AND sensor_type = 0"
            for table, column, where in (
                ("images", "image_id", ""),
                ("keypoints", "image_id", ""),
                ("descriptors", "image_id", ""),
                ("frame_data", "data_id", camera),
                ("frame_data", "frame_id", camera),
                ("frames", "frame_id", ""),
                ("pose_priors", "corr_data_id", " AND corr_sensor_type = 0"),
            ):
                db.executemany(
                    f"UPDATE {table} SET {column} = ? WHERE {column} = ?{where}",
                    [(new + shift, old) for old, new in pairs],
                )
                db.execute(f"UPDATE {table} SET {column} = {column} - ? WHERE {column} >= ?{where}", (shift, shift))
    except sqlite3.Error as e:
        raise InvalidInputError(f"cannot renumber the images of {os.fspath(database)!r}: {e}") from None
    return True
