"""Synthetic top views of parts: determinism, exact ground truth, uneven light, placement and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rvc import InvalidInputError
from rvc.synthetic import parts
from scipy import ndimage as ndi

SEEDS = range(4)


@pytest.fixture(scope="module")
def images():
    out = [parts.coins_and_usb(s) for s in SEEDS] + [parts.washers_and_bolts(s) for s in SEEDS]
    return out + parts.calibration_set("washer") + parts.calibration_set("bolt")


def analytic_area_px(part, mm_per_px):
    if part.kind == "coin":
        r2 = (part.size_mm["diameter"] / 2) ** 2
    else:
        r2 = (part.size_mm["outer_diameter"] / 2) ** 2 - (part.size_mm["inner_diameter"] / 2) ** 2
    return math.pi * r2 / mm_per_px**2


def axis_frame(part, labels):
    """Label pixels projected on the part's axis (head to tip) and across it, in pixels."""
    y, x = np.nonzero(labels == part.label)
    a = math.radians(part.angle_deg)
    dx, dy = x - part.center[0], y - part.center[1]
    return dx * math.cos(a) - dy * math.sin(a), dx * math.sin(a) + dy * math.cos(a)


def otsu(img):
    p = np.bincount(img.ravel(), minlength=256) / img.size
    w, m = np.cumsum(p), np.cumsum(p * np.arange(256))
    with np.errstate(divide="ignore", invalid="ignore"):
        between = (m[-1] * w - m) ** 2 / (w * (1 - w))
    return int(np.nanargmax(between))


def parts_found(mask, result):
    """How many parts a binary mask segments as their own component (IoU > 0.85 with the ground truth)."""
    components, _ = ndi.label(ndi.binary_opening(ndi.binary_closing(mask, iterations=2), iterations=3))
    found = 0
    for part in result.parts:
        truth = result.labels == part.label
        ids, counts = np.unique(components[truth], return_counts=True)
        best = ids[np.argmax(counts)]
        if best != 0:
            comp = components == best
            found += (comp & truth).sum() / (comp | truth).sum() > 0.85
    return found


def test_same_seed_same_image_other_seed_other_image():
    a, b, c = parts.coins_and_usb(3), parts.coins_and_usb(3), parts.coins_and_usb(4)
    assert np.array_equal(a.image, b.image) and np.array_equal(a.labels, b.labels) and a.parts == b.parts
    assert not np.array_equal(a.image, c.image)
    assert [p.center for p in a.parts] != [p.center for p in c.parts]
    bolts = [parts.calibration_set("bolt", 1) for _ in range(2)]
    assert all(np.array_equal(x.image, y.image) and x.parts == y.parts for x, y in zip(*bolts))


@pytest.mark.parametrize("shape", [(480, 640), (300, 420)])
def test_dtype_shape_and_labels(shape):
    result = parts.washers_and_bolts(0, shape=shape)
    assert result.image.dtype == np.uint8 and result.image.shape == shape
    assert result.labels.dtype == np.int32 and result.labels.shape == shape
    assert result.mm_per_px == 0.25 and result.seed == 0
    assert [p.label for p in result.parts] == list(range(1, 8))
    assert set(np.unique(result.labels)) == set(range(8))
    washers = [f"washer M{d}" for d in (4, 6, 8, 10)]
    assert [p.name for p in result.parts] == washers + ["bolt M4x20", "bolt M5x25", "bolt M6x30"]


def test_coins_and_usb_content():
    result = parts.coins_and_usb(0)
    names = [p.name for p in result.parts]
    assert names == ["small coin"] * 3 + ["large coin"] * 3 + ["USB stick"]
    small, large = result.parts[0].size_mm["diameter"], result.parts[3].size_mm["diameter"]
    assert 18 <= small <= 20 and 25 <= large <= 28
    usb = result.parts[6].size_mm
    assert 49 <= usb["length"] <= 55 and 13 <= usb["width"] <= 15 and usb["connector_width"] < usb["width"]


def test_round_part_areas_match_analytic(images):
    checked = 0
    for result in images:
        for part in result.parts:
            if part.kind in ("coin", "washer"):
                area = np.count_nonzero(result.labels == part.label)
                assert area == pytest.approx(analytic_area_px(part, result.mm_per_px), rel=0.02), part.name
                checked += 1
    assert checked > 40


def test_washers_have_a_hole(images):
    for result in images:
        for part in (p for p in result.parts if p.kind == "washer"):
            x, y = (int(round(c)) for c in part.center)
            assert result.labels[y, x] == 0
            r_mid = (part.size_mm["outer_diameter"] + part.size_mm["inner_diameter"]) / 4 / result.mm_per_px
            assert result.labels[y, int(round(part.center[0] + r_mid))] == part.label
            assert result.labels[int(round(part.center[1] - r_mid)), x] == part.label


def test_parts_are_inside_and_apart(images):
    for result in images:
        h, w = result.labels.shape
        ys, xs = np.nonzero(result.labels)
        assert ys.min() >= 10 and xs.min() >= 10 and ys.max() <= h - 11 and xs.max() <= w - 11
        for part in result.parts:
            mine = result.labels == part.label
            others = (result.labels > 0) & ~mine
            gap_px = ndi.distance_transform_edt(~mine)[others].min()
            assert gap_px >= 3.0 / result.mm_per_px - 1, part.name


def test_each_label_is_the_whole_part():
    for result in (parts.coins_and_usb(1), parts.washers_and_bolts(1)):
        for part in result.parts:
            size = part.size_mm if part.kind in ("coin", "usb") else part.name.split()[1]
            alone = parts.render_parts([parts.PartSpec(part.kind, size, part.center, part.angle_deg)], seed=5)
            assert np.array_equal(alone.labels == 1, result.labels == part.label), part.name


def test_illumination_is_uneven_and_parts_are_brighter(images):
    for result in images:
        img = result.image.astype(float)
        table = ~ndi.binary_dilation(result.labels > 0, iterations=3)
        h, w = img.shape
        halves = [(slice(0, h // 2), slice(h // 2, h)), (slice(0, w // 2), slice(w // 2, w))]
        quadrants = [img[r, c][table[r, c]].mean() for r in halves[0] for c in halves[1]]
        assert max(quadrants) - min(quadrants) > 0.2 * img[table].mean()
        for part in result.parts:
            mask = result.labels == part.label
            ring = ndi.binary_dilation(mask, iterations=10) & table
            assert img[ndi.binary_erosion(mask)].mean() > 1.5 * img[ring].mean(), part.name


def test_global_threshold_fails_where_a_tophat_works():
    raw_failures = 0
    for seed in range(6):
        for result in (parts.coins_and_usb(seed), parts.washers_and_bolts(seed)):
            img = result.image
            raw_failures += parts_found(img > otsu(img), result) < len(result.parts)
            tophat = np.clip(ndi.white_tophat(img.astype(float), size=(141, 141)), 0, 255).astype(np.uint8)
            assert parts_found(tophat > otsu(tophat), result) == len(result.parts)
    assert raw_failures >= 6


def test_bolt_extent_and_direction(images):
    checked = 0
    for result in images:
        for part in (p for p in result.parts if p.kind == "bolt"):
            along, across = axis_frame(part, result.labels)
            mm = part.size_mm
            assert np.ptp(along) == pytest.approx((mm["head_height"] + mm["length"]) / result.mm_per_px, abs=2)
            assert np.ptp(across) == pytest.approx(mm["head_width"] / result.mm_per_px, abs=2)
            assert (along.max() + along.min()) / 2 == pytest.approx(0, abs=1)
            head, tip = along < along.min() + 2, along > along.max() - 2
            assert np.ptp(across[head]) > np.ptp(across[tip]) + 2  # the head end is wider
            checked += 1
    assert checked >= 24 + 4 * 3


def test_usb_connector_at_the_angle_end():
    for seed in SEEDS:
        result = parts.coins_and_usb(seed)
        usb = result.parts[-1]
        along, across = axis_frame(usb, result.labels)
        assert np.ptp(along) == pytest.approx(usb.size_mm["length"] / result.mm_per_px, abs=2)
        tip, middle = along > along.max() - 8, np.abs(along + 10) < 3
        assert np.ptp(across[middle]) == pytest.approx(usb.size_mm["width"] / result.mm_per_px, abs=2)
        assert np.ptp(across[tip]) == pytest.approx(usb.size_mm["connector_width"] / result.mm_per_px, abs=2)


def test_calibration_sets():
    washers = parts.calibration_set("washer", 2)
    assert len(washers) == 1
    found = [p.name for r in washers for p in r.parts]
    assert sorted(found) == sorted(f"washer {n}" for n in parts.WASHERS_ISO7089)
    assert len({p.size_mm["outer_diameter"] for r in washers for p in r.parts}) >= 8
    bolts = parts.calibration_set("bolt", 2)
    assert len(bolts) <= 3
    sizes = [p.size_mm for r in bolts for p in r.parts]
    assert len(sizes) == 24
    assert len({s["length"] for s in sizes}) >= 6 and len({s["diameter"] for s in sizes}) >= 5
    assert [r.seed for r in bolts] == [2000 + i for i in range(len(bolts))]
    twice = parts.calibration_set("washer", 0, repeats=2)
    assert sum(len(r.parts) for r in twice) == 20


def test_tables_are_iso():
    assert parts.WASHERS_ISO7089["M6"] == (6.4, 12.0, 1.6) and parts.WASHERS_ISO7089["M20"] == (21.0, 37.0, 3.0)
    assert parts.BOLT_HEADS["M8"] == (13.0, 5.3) and list(parts.BOLT_HEADS) == ["M3", "M4", "M5", "M6", "M8", "M10"]


def test_specs_as_dicts_and_fixed_poses():
    result = parts.render_parts(
        [
            {"kind": "bolt", "size": "M8x40", "center": (300.0, 200.0), "angle_deg": 30.0},
            parts.PartSpec("coin", {"diameter": 20.0}, name="test coin"),
            {"kind": "usb"},
        ],
        seed=1,
    )
    bolt, coin, usb = result.parts
    assert bolt.center == (300.0, 200.0) and bolt.angle_deg == 30.0 and bolt.name == "bolt M8x40"
    expected = {"length": 40.0, "diameter": 8.0, "head_width": 13.0, "head_height": 5.3, "thread_length": 22.0}
    assert bolt.size_mm == expected
    assert coin.angle_deg == 0.0 and coin.name == "test coin"
    assert usb.name == "USB stick" and usb.size_mm["length"] == 52.0


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: parts.render_parts([{"kind": "nut"}]), "nut"),
        (lambda: parts.render_parts([{"kind": "washer", "size": "M7"}]), "M7"),
        (lambda: parts.render_parts([{"kind": "bolt", "size": "M7x20"}]), "M7x20"),
        (lambda: parts.render_parts([{"kind": "bolt", "size": ("M5", 0)}]), "M5"),
        (lambda: parts.render_parts([{"kind": "bolt", "size": "M5xlong"}]), "M5xlong"),
        (lambda: parts.render_parts([{"kind": "bolt", "size": ("M5",)}]), "M5"),
        (lambda: parts.render_parts([], shape=480), "shape"),
        (lambda: parts.render_parts([{"kind": "coin", "size": {"diameter": -3}}]), "-3"),
        (lambda: parts.render_parts([{"kind": "coin", "size": {"radius": 3}}]), "radius"),
        (lambda: parts.render_parts([{"kind": "coin", "colour": "red"}]), "colour"),
        (lambda: parts.render_parts([], mm_per_px=0), "mm_per_px"),
        (lambda: parts.render_parts([], mm_per_px=-0.1), "mm_per_px"),
        (lambda: parts.render_parts([], shape=(0, 640)), "shape"),
        (lambda: parts.render_parts([], shape=(480, -640)), "shape"),
        (lambda: parts.render_parts([], shape=(480,)), "shape"),
        (lambda: parts.render_parts([], noise=-1), "noise"),
        (lambda: parts.render_parts([], illumination=1.0), "illumination"),
        (lambda: parts.render_parts([], supersample=0), "supersample"),
        (lambda: parts.render_parts([{"kind": "coin", "size": {"diameter": 28}}] * 40), "could not place"),
        (lambda: parts.render_parts([{"kind": "coin", "center": (5, 100)}]), "leaves the image"),
        (lambda: parts.render_parts([{"kind": "coin", "center": (200, 200)}] * 2), "overlaps"),
        (lambda: parts.coins_and_usb(0, shape=(100, 120)), "could not place"),
        (lambda: parts.calibration_set("nut"), "nut"),
        (lambda: parts.calibration_set("bolt", shape=(120, 160)), "does not fit"),
        (lambda: parts.calibration_set("washer", repeats=0), "repeats"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(InvalidInputError, match=match):
        call()
