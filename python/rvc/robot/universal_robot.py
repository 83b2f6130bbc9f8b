"""The Universal Robots presets: each is a :class:`UniversalRobot` (a SerialRobot of UR's
published DH table, with analytic IK) under its model's name."""

from __future__ import annotations

from numpy.typing import ArrayLike

from rvc._robot import UniversalRobot

__all__ = ["UR3", "UR5", "UR10", "UR3e", "UR5e", "UR10e", "UR16e"]


class _Preset(UniversalRobot):
    _model = ""

    def __init__(self, tool: ArrayLike | None = None, joint_limits: ArrayLike | None = None, *, base=None):
        super().__init__(self._model, tool, joint_limits, base=base)


def _doc(model: str, series: str, reach: str, payload: str) -> str:
    return (
        f"The {model} ({series}, reach {reach}, payload {payload}): UR's standard DH table, "
        "the controller's joint speed limits, analytic IK (ik, ik_nearest, ik_batch).\n\n"
        "Base: the UR base frame (the URDF's base_link is this frame turned by pi about z). "
        "Flange: DH frame 6 (the URDF's tool0); tool (4x4) maps the flange to the TCP. "
        "joint_limits (6, 2) default to +-2 pi; base (4x4) places the arm in the world."
    )


class UR3(_Preset):
    __doc__ = _doc("UR3", "CB3", "500 mm", "3 kg")
    _model = "UR3"


class UR5(_Preset):
    __doc__ = _doc("UR5", "CB3", "850 mm", "5 kg")
    _model = "UR5"


class UR10(_Preset):
    __doc__ = _doc("UR10", "CB3", "1300 mm", "10 kg")
    _model = "UR10"


class UR3e(_Preset):
    __doc__ = _doc("UR3e", "e-Series", "500 mm", "3 kg")
    _model = "UR3e"


class UR5e(_Preset):
    __doc__ = _doc("UR5e", "e-Series", "850 mm", "5 kg")
    _model = "UR5e"


class UR10e(_Preset):
    __doc__ = _doc("UR10e", "e-Series", "1300 mm", "12.5 kg")
    _model = "UR10e"


class UR16e(_Preset):
    __doc__ = _doc("UR16e", "e-Series", "900 mm", "16 kg")
    _model = "UR16e"


PRESETS = {cls._model.lower(): cls for cls in (UR3, UR5, UR10, UR3e, UR5e, UR10e, UR16e)}


def preset(name: str) -> UniversalRobot:
    """The preset of a model name, case-insensitive ("ur5e" -> UR5e())."""
    import rvc

    key = str(name).lower()
    if key not in PRESETS:
        raise rvc.InvalidInputError(f"unknown robot {name!r}: one of {', '.join(sorted(PRESETS))}")
    return PRESETS[key]()
