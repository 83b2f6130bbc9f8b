"""Intrinsics from a 35 mm-equivalent focal length."""

import numpy as np
import pytest
import rvc
from rvc import vision


def test_intrinsics_from_35mm():
    k = vision.intrinsics_from_35mm(36.0, 1024, 768)  # 36 mm across 36 mm: fx equals the width
    assert (k.fx, k.fy, k.cx, k.cy) == (1024.0, 1024.0, 511.5, 383.5)
    portrait = vision.intrinsics_from_35mm(24.0, 600, 900)
    assert portrait.fx == pytest.approx(24.0 * 900 / 36.0)
    # The horizontal field of view of a 36 mm wide sensor behind a 24 mm lens.
    wide = vision.intrinsics_from_35mm(24.0, 3000, 2000)
    assert 2 * np.degrees(np.arctan(1500 / wide.fx)) == pytest.approx(2 * np.degrees(np.arctan(18 / 24)))
    with pytest.raises(rvc.InvalidInputError, match="focal_35mm"):
        vision.intrinsics_from_35mm(-5, 100, 100)
