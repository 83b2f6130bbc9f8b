"""Chessboard calibration on rendered views recovers the intrinsics."""

import numpy as np
import pytest
import rvc
from rvc import vision
from rvc.geometry import look_at
from rvc.synthetic import models

K = vision.Intrinsics(500.0, 500.0, 159.5, 119.5)
W, H = 320, 240


def test_chessboard_calibration_recovers_the_intrinsics():
    board = models.chessboard_board(9, 6, 0.025)
    truth = vision.Intrinsics(620.0, 615.0, 322.0, 236.5)
    rng = np.random.default_rng(3)
    views = []
    centre = np.array([0.1, 0.0625, 0.0])
    for _ in range(8):
        eye = (
            centre
            + np.array([rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), 0.0])
            + np.array([0, 0, rng.uniform(0.35, 0.5)])
        )
        pose = vision.Pose.from_matrix(look_at(eye, centre + rng.uniform(-0.02, 0.02, 3), up=(0, -1, 0)))
        views.append(models.render(board, truth, pose, 640, 480, background=(128, 128, 128)).image)
    views.append(np.full((480, 640, 3), 90, np.uint8))  # a view without the board
    cal = vision.calibrate_chessboard(views, (9, 6), 0.025)
    assert cal.used == list(range(8))
    assert cal.rms_px < 0.2
    for got, want in [(cal.K.fx, truth.fx), (cal.K.fy, truth.fy), (cal.K.cx, truth.cx), (cal.K.cy, truth.cy)]:
        assert got == pytest.approx(want, rel=0.01)
    corners = vision.find_chessboard(views[0], (9, 6))
    assert corners.shape == (54, 2)
    assert vision.find_chessboard(views[-1], (9, 6)) is None
    with pytest.raises(rvc.InvalidInputError, match="at least 3"):
        vision.calibrate_chessboard(views[-3:], (9, 6), 0.025)
