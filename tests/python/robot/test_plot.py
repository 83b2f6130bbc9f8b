"""robot.plot draws the chain where FK puts it; robot.animate writes one frame per period."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import rvc
from PIL import Image
from rvc import robot


def test_plot_draws_every_link_origin_and_the_tcp():
    ur = robot.UR10e(tool=np.diag([1.0, 1, 1, 1]))
    q = np.array([0.4, -1.0, 1.2, -0.3, 1.1, 0.2])
    ax = ur.plot(q)
    assert ax.name == "3d"
    line = ax.lines[0]  # the links
    xs, ys, zs = line.get_data_3d()
    drawn = np.column_stack([xs, ys, zs])
    origins = ur.fk_all(q)[:, :3, 3]
    for p in origins:  # every link frame's origin is a vertex of the drawing
        assert np.min(np.linalg.norm(drawn - p, axis=1)) < 1e-12
    np.testing.assert_allclose(drawn[-1], ur.fk(q)[:3, 3], atol=1e-12)
    # one segment per joint axis, centred on the axis point, along its direction
    axes = ur.joint_axes(q)
    segments = ax.lines[1 : 1 + ur.dof]
    for seg, p, d in zip(segments, axes.points, axes.directions):
        a = np.column_stack(seg.get_data_3d())
        np.testing.assert_allclose(a.mean(axis=0), p, atol=1e-12)
        u = (a[1] - a[0]) / np.linalg.norm(a[1] - a[0])
        np.testing.assert_allclose(u, d, atol=1e-12)
    # equal scales: a cubic box
    spans = [np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()), np.ptp(ax.get_zlim())]
    np.testing.assert_allclose(spans, spans[0], rtol=1e-12)
    with pytest.raises(rvc.InvalidInputError, match=r"q must have shape \(6,\)"):
        ur.plot(np.zeros(5))
    import matplotlib.pyplot as plt

    plt.close("all")


def test_animate_writes_one_frame_per_period(tmp_path):
    arm = robot.SerialRobot.from_dh([[0.4, 0, 0, 0], [0.3, 0, 0, 0]])
    t = np.linspace(0.0, 1.0, 101)
    Q = np.column_stack([np.sin(t), t])
    out = arm.animate(t, Q, tmp_path / "arm.gif", fps=10, dpi=40)
    assert out == tmp_path / "arm.gif"
    with Image.open(out) as im:
        assert im.n_frames == 11  # t = 0, 0.1, ..., 1.0
    seen = []
    arm.animate(t, Q, tmp_path / "b.gif", fps=5, dpi=30, progress=lambda done, total, label: seen.append(total))
    assert seen and set(seen) == {6}
    with pytest.raises(rvc.InvalidInputError, match=r"\.gif or \.mp4"):
        arm.animate(t, Q, tmp_path / "arm.txt")
    with pytest.raises(rvc.InvalidInputError, match=r"Q must have shape \(101, 2\)"):
        arm.animate(t, Q[:, :1], tmp_path / "c.gif")
    with pytest.raises(rvc.InvalidInputError, match="non-decreasing"):
        arm.animate(t[::-1], Q, tmp_path / "c.gif")
    with pytest.raises(rvc.InvalidInputError, match="fps"):
        arm.animate(t, Q, tmp_path / "c.gif", fps=0)
