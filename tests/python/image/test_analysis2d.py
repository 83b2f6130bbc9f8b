"""The report's 2D pipelines: the real coins photo, rendered coins with a USB stick, and
rendered washers and bolts with calibration."""

import numpy as np
import pytest
import rvc
import skimage.data
from rvc.image import analysis2d as a2
from rvc.synthetic import parts

# Centres of the 24 coins of skimage.data.coins(), read by eye off the photo (x, y).
COINS = [
    (45, 50),
    (100, 50),
    (155, 50),
    (210, 50),
    (270, 50),
    (335, 45),
    (45, 125),
    (105, 125),
    (155, 125),
    (210, 125),
    (270, 125),
    (330, 125),
    (45, 195),
    (105, 195),
    (155, 195),
    (215, 195),
    (270, 195),
    (340, 185),
    (45, 260),
    (110, 260),
    (170, 260),
    (240, 260),
    (300, 260),
    (355, 265),
]
LARGE = [(335, 45), (340, 185), (45, 260)]  # visibly the largest three


def region_at(labels, point):
    return int(labels[point[1], point[0]])


def test_coins_photo_every_coin_is_one_region():
    result = a2.analyze_coins(skimage.data.coins())
    seg = result.segmentation
    found = [region_at(seg.labels, c) for c in COINS]
    assert 0 not in found, "a coin centre fell on the background"
    assert sorted(found) == list(range(1, 25)), "every region holds exactly one coin"
    for c, k in zip(COINS, found):
        assert np.hypot(*(seg.props["Centroid"][k - 1] - c)) < 10  # the annotation is by eye
    # Whole coins, not fragments: round and solid.
    assert seg.props["Circularity"].min() > 0.88 and seg.props["Solidity"].min() > 0.9
    assert all(cls.endswith("coin") for cls in result.classes)
    for c in LARGE:
        assert result.classes[region_at(seg.labels, c) - 1] == "large coin"
    assert result.classes[region_at(seg.labels, (330, 125)) - 1] == "small coin"
    assert result.overlay.shape == (*seg.labels.shape, 3) and result.overlay.dtype == np.uint8


@pytest.mark.parametrize("seed", range(4))
def test_rendered_coins_and_usb_stick(seed):
    im = parts.coins_and_usb(seed)
    result = a2.analyze_coins(im.image, a2.CoinParams(background_radius=65))
    truth = a2._ground_truth_of(result.segmentation, im.labels)
    assert sorted(truth.tolist()) == list(range(1, len(im.parts) + 1))
    for k, g in enumerate(truth):
        part = im.parts[g - 1]
        assert result.classes[k] == part.name
        if part.kind == "coin":
            d_px = part.size_mm["diameter"] / im.mm_per_px
            assert result.measurements["diameter_px"][k] == pytest.approx(d_px, rel=0.02)


@pytest.fixture(scope="module")
def calibration():
    return a2.calibrate_parts(parts.calibration_set("washer"), parts.calibration_set("bolt"))


def test_calibration_fits(calibration):
    assert calibration.washer_inner.degree == 5 and calibration.bolt_length.degree == 3
    assert calibration.washer_inner.max_error < 0.5
    assert calibration.bolt_length.max_error < 1.0
    assert calibration.bolt_diameter.max_error < 0.5


@pytest.mark.parametrize("seed", range(5))
def test_washers_and_bolts_sizes(seed, calibration):
    im = parts.washers_and_bolts(seed)
    result = a2.analyze_washers_bolts(im.image, calibration)
    truth = a2._ground_truth_of(result.segmentation, im.labels)
    assert sorted(truth.tolist()) == list(range(1, len(im.parts) + 1))
    m = result.measurements
    for k, g in enumerate(truth):
        part = im.parts[g - 1]
        assert result.classes[k] == part.kind
        if part.kind == "washer":
            assert m["inner_diameter_mm"][k] == pytest.approx(part.size_mm["inner_diameter"], abs=0.5)
            assert result.names[k].startswith(part.name + " ")
        else:
            assert m["length_mm"][k] == pytest.approx(part.size_mm["length"], abs=1.0)
            assert m["diameter_mm"][k] == pytest.approx(part.size_mm["diameter"], abs=0.5)
            assert result.names[k].split("x")[0] == part.name.split("x")[0]
            # The head-to-tip direction found from the width profile.
            d = (m["direction_deg"][k] - part.angle_deg + 180) % 360 - 180
            assert abs(d) < 3


def test_bolt_shank_excludes_the_head():
    im = parts.render_parts([parts.PartSpec("bolt", ("M8", 30), center=(320, 240), angle_deg=30)], seed=1)
    result = a2.segment(im.image, a2.PartsParams())
    assert result.count == 1
    p = result.props
    shank, direction = a2.bolt_shank(result.labels, 1, p["Orientation"][0], p["Centroid"][0])
    assert abs(direction - 30) < 2
    mm = im.mm_per_px
    # The shank is about length x diameter, the head (13 x 5.3 mm) gone.
    assert np.count_nonzero(shank) * mm * mm == pytest.approx(30 * 8, rel=0.08)


def test_segment_rejects_bad_input():
    with pytest.raises(rvc.InvalidInputError, match="grey-scale"):
        a2.segment(np.zeros((20, 20, 3), np.uint8))
    with pytest.raises(rvc.InvalidInputError, match="background_radius"):
        a2.segment(np.zeros((20, 20), np.uint8), a2.SegmentParams(background_radius=0))
    with pytest.raises(rvc.InvalidInputError, match="min_area"):
        a2.segment(np.zeros((20, 20), np.uint8), a2.SegmentParams(min_area=-3))
    with pytest.raises(rvc.InvalidInputError, match="empty"):
        a2.analyze_coins(np.zeros((0, 20), np.uint8))


def test_blank_image_finds_nothing():
    result = a2.analyze_coins(np.full((50, 60), 90, np.uint8))
    assert result.segmentation.count == 0 and result.classes == []
