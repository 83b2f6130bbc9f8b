"""The report's notes on the steps at segment joins name the derivative that steps and by how much."""

import numpy as np
from rvc import traj
from rvc.report.traj_section import _joins


def test_a_trapezoid_steps_in_acceleration_by_its_closed_form():
    # h = 10, T = 10, tc = 2: a = h / (tc (T - tc)) = 0.625 (B&M 3.2), a step of 0.625 at each join.
    note = _joins(traj.trapezoidal(0, 10, duration=10, tc=2))
    assert note.startswith("The acceleration steps") and "by up to 0.625)" in note and "impulse" in note


def test_a_cubic_spline_steps_in_jerk_by_the_change_of_its_cubic_coefficients():
    tr = traj.cubic_spline([0, 2, 4, 8, 10], [10, 20, 0, 30, 40], v0=5, vn=2)
    cubic = np.asarray(tr.coefficients)[:, 0, 3]  # piece k, axis 0: sum_i c_i (t - t_k)^i
    step = float(np.max(np.abs(np.diff(6 * cubic))))  # the jerk is 6 c_3 on each piece
    note = _joins(tr)
    assert note.startswith("The jerk steps") and f"by up to {step:.3g})" in note


def test_a_single_polynomial_has_no_joins_and_a_double_s_steps_in_jerk_only():
    assert _joins(traj.polynomial(0, 1, duration=1)) == ""
    assert _joins(traj.double_s(0, 10, vmax=5, amax=10, jmax=30)).startswith("The jerk steps")


def test_a_c1_spline_steps_in_acceleration_and_a_quintic_bspline_not_at_all():
    # Given waypoint velocities: C1 (B&M 4.4.1), the acceleration steps.
    assert _joins(traj.cubic_spline([0, 1, 2], [0, 10, 30], velocities=[0, 20, 20])).startswith(
        "The acceleration steps"
    )
    t = np.linspace(0, 1, 30)
    assert _joins(traj.bspline(t, 100 * np.sin(20 * t), 5)).startswith("Position, velocity, acceleration and jerk")


def test_joins_far_from_the_origin_of_time():
    assert "by up to 0.625)" in _joins(traj.trapezoidal(0, 10, duration=10, tc=2, t0=1e10))
