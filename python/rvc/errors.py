"""The errors rvc raises, all under :class:`Error`.

Every message names the offending quantity and the limit it broke.
"""

__all__ = ["Error", "InvalidInputError", "InfeasibleTrajectoryError", "UnreachablePoseError"]


class Error(Exception):
    """Base of every rvc error."""

    __module__ = "rvc"


class InvalidInputError(Error, ValueError):
    """Malformed input: NaN, inf, wrong shapes, bad keyword combinations."""

    __module__ = "rvc"


class InfeasibleTrajectoryError(Error, ValueError):
    """Well-formed input that no trajectory of the requested kind satisfies."""

    __module__ = "rvc"


class UnreachablePoseError(Error):
    """A pose outside the robot's reach."""

    __module__ = "rvc"
