"""The 3D analysis pipeline on rendered RGB-D frames, against the scenes' ground truth."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from rvc.synthetic import scenes
from rvc.vision import pipeline


def match(scene, frame, result):
    """(box, analysis) pairs: each analysed face to the box whose pixels it covers."""
    pairs = []
    for obj in result.objects:
        ids = frame.labels[obj.face_mask]
        ids = ids[ids > 0]
        assert len(ids), "a face on no box"
        k = int(np.bincount(ids).argmax()) - 1
        pairs.append((scene.boxes[k], obj))
    return pairs


@pytest.mark.parametrize("kind", ["boxes", "book"])
@pytest.mark.parametrize("seed", range(5))
def test_corners_and_orientation_on_rendered_frames(kind, seed):
    scene = scenes.tabletop_scene(seed, kind=kind)
    frame = scenes.render(scene, seed=seed)  # 1 mm depth noise at 1 m, dropouts, edge dropouts
    result = pipeline.analyze(frame.rgb, frame.depth, scene.camera.K())
    pairs = match(scene, frame, result)
    assert sorted(b.name for b, _ in pairs) == sorted(b.name for b in scene.boxes), "every box, once"
    cam = scene.camera
    R_cw = cam.T_world_cam[:3, :3].T
    for box, obj in pairs:
        truth = cam.to_camera(box.top_corners())
        assert obj.corners.shape == (4, 3)
        err = np.linalg.norm(obj.corners[:, None] - truth[None], axis=2)
        assert sorted(err.argmin(axis=1)) == [0, 1, 2, 3]
        assert err.min(axis=1).max() < 0.005
        axis = R_cw @ box.main_axis()
        assert pipeline.axis_angle_deg(obj.main_axis_line, axis) < 1.0
        assert pipeline.axis_angle_deg(obj.main_axis_pca, axis) < 1.0
        assert pipeline.axis_angle_deg(obj.face.normal, R_cw @ [0, 0, 1]) < 1.0
        assert obj.height == pytest.approx(box.center[2] + box.size[2] / 2, abs=0.003)


def test_uint16_millimetres_give_the_same_analysis():
    scene = scenes.tabletop_scene(3, kind="book")
    frame = scenes.render(scene, seed=3)
    a = pipeline.analyze(frame.rgb, frame.depth, scene.camera.K())
    b = pipeline.analyze(frame.rgb, frame.depth_mm(), scene.camera.K())
    assert len(a.objects) == len(b.objects)
    for x, y in zip(a.objects, b.objects):
        assert np.abs(x.corners - y.corners).max() < 0.002


def test_heavy_dropout_does_not_break_it():
    scene = scenes.tabletop_scene(1)
    frame = scenes.render(scene, seed=1, noise=2e-3, dropout=0.15, edge_dropout=1.0)
    result = pipeline.analyze(frame.rgb, frame.depth, scene.camera.K())
    assert len(result.objects) == len(scene.boxes)
    for box, obj in match(scene, frame, result):
        truth = scene.camera.to_camera(box.top_corners())
        assert np.linalg.norm(obj.corners[:, None] - truth[None], axis=2).min(axis=1).max() < 0.01


def test_an_empty_frame_raises_clearly():
    with pytest.raises(rvc.InvalidInputError, match="valid pixels"):
        pipeline.analyze(None, np.zeros((20, 30), np.float32), np.array([[500, 0, 15], [0, 500, 10], [0, 0, 1.0]]))
