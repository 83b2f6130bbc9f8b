"""Polynomial size calibration against a known polynomial."""

import numpy as np
import pytest
import rvc
from rvc.image import fit_calibration


def test_calibration_recovers_polynomial():
    x = np.linspace(20, 160, 12)
    true = np.polynomial.Polynomial([1.0, 0.2, -3e-3, 4e-5, -2e-7, 3e-10])
    cal = fit_calibration(x, true(x), 5)
    np.testing.assert_allclose(cal(x), true(x), atol=1e-8)
    assert cal.rms < 1e-9 and cal.domain == (20.0, 160.0)
    rng = np.random.default_rng(0)
    noisy = fit_calibration(x, 0.5 * x + rng.normal(0, 0.1, x.size), 1)
    assert noisy(100.0) == pytest.approx(50.0, abs=0.2)
    with pytest.raises(rvc.InvalidInputError, match="needs >= 6 distinct"):
        fit_calibration([1, 2, 3, 4, 5], [1, 2, 3, 4, 5], 5)
    with pytest.raises(rvc.InvalidInputError, match="finite"):
        fit_calibration([1, 2, np.nan], [1, 2, 3], 1)
