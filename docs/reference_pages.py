"""Writes the sources of the API reference: one page per module, one entry per public name.

The lists come from the modules themselves (``__all__``, or the public functions and classes
a module defines), so a name added to the package is documented without editing the docs.
An object re-exported by another module (``rvc.vision`` re-exports ``rvc.image`` and
``rvc.camera``) is documented once, where it is defined, and listed as an alias elsewhere.
"""

from __future__ import annotations

import importlib
import inspect
import types
from pathlib import Path

# (module, title, one-line description), in the order of the reference's contents.
MODULES = [
    ("rvc", "rvc", "The package: error types and warnings; the submodules load on first use."),
    ("rvc.traj", "rvc.traj", "Trajectories in joint space and operational space."),
    ("rvc.traj.plot", "rvc.traj.plot", "Plots of trajectories, paths and Cartesian trajectories (matplotlib)."),
    ("rvc.robot", "rvc.robot", "Serial robots: kinematics from DH or URDF, the UR family with analytic IK."),
    ("rvc.robot.export", "rvc.robot.export", "Plans out: CSV, URScript, ROS 2 JointTrajectory."),
    ("rvc.robot.plot", "rvc.robot.plot", "Drawing and animating a robot with matplotlib."),
    ("rvc.robot.ros2", "rvc.robot.ros2", "ROS 2 message definitions and fields, written without a ROS installation."),
    ("rvc.geometry", "rvc.geometry", "Rotations and poses: axis rotations, axis-angle, quaternions, look-at."),
    ("rvc.image", "rvc.image", "2D image analysis: morphology, binarisation, labelling, region properties."),
    ("rvc.image.analysis2d", "rvc.image.analysis2d", "The coin and parts analyses built on rvc.image."),
    ("rvc.camera", "rvc.camera", "Cameras: intrinsics, poses, projection, PnP, markers, reconstruction."),
    ("rvc.camera.reconstruction", "rvc.camera.reconstruction", "3D models from photos on the CPU."),
    ("rvc.camera.reference", "rvc.camera.reference", "Localising a camera against a reference model."),
    ("rvc.camera.dense", "rvc.camera.dense", "Dense depth and points from calibrated views."),
    ("rvc.camera.matching", "rvc.camera.matching", "Image pairs and image sizes for feature matching."),
    ("rvc.camera.intrinsics", "rvc.camera.intrinsics", "Pinhole intrinsics and the 35 mm equivalent focal length."),
    ("rvc.camera.reconstruction_io", "rvc.camera.reconstruction_io", "Reading a reconstruction back from its files."),
    ("rvc.vision", "rvc.vision", "3D vision: clouds, meshes, PCA frames, fitting, boundaries, I/O, display."),
    ("rvc.vision.pipeline", "rvc.vision.pipeline", "The tabletop RGB-D analysis of the report."),
    ("rvc.tasks.pick_and_place", "rvc.tasks.pick_and_place", "The simulated pick-and-place cell."),
    ("rvc.tasks.outputs", "rvc.tasks.outputs", "What a run of the cell writes to disk."),
    ("rvc.synthetic.scenes", "rvc.synthetic.scenes", "Generated tabletop RGB-D scenes."),
    ("rvc.synthetic.parts", "rvc.synthetic.parts", "Rendered images of coins, washers and bolts."),
    ("rvc.synthetic.models", "rvc.synthetic.models", "Textured models and their rendered views."),
    ("rvc.synthetic.markers", "rvc.synthetic.markers", "Rendered marker boards."),
    ("rvc.synthetic.raycast", "rvc.synthetic.raycast", "Ray casting of boxes and meshes."),
    ("rvc.progress", "rvc.progress", "Progress reporting of long calls."),
    ("rvc.batch", "rvc.batch", "Running many calls in parallel."),
]


def public_names(module: types.ModuleType) -> list[str]:
    """The module's ``__all__`` without submodules, or the public objects it defines."""
    names = getattr(module, "__all__", None)
    if names is None:
        names = [
            n
            for n, obj in vars(module).items()
            if not n.startswith("_")
            and (inspect.isfunction(obj) or inspect.isclass(obj))
            and getattr(obj, "__module__", None) == module.__name__
        ]
    return [n for n in names if not isinstance(getattr(module, n), types.ModuleType)]


def entries() -> dict[str, tuple[list[str], list[tuple[str, str]]]]:
    """For each module: the names documented there, and (name, canonical target) of its aliases."""
    home: dict[int, str] = {}
    modules = {name: importlib.import_module(name) for name, _, _ in MODULES}
    # An object is homed in the first module of the list that exports it, the umbrella
    # modules rvc and rvc.vision coming last (rvc.image.label, not rvc.vision.label).
    order = sorted(MODULES, key=lambda m: (m[0] in ("rvc.vision", "rvc"), MODULES.index(m)))
    for name, _, _ in order:
        module = modules[name]
        for n in public_names(module):
            obj = getattr(module, n)
            if _is_shared(obj):
                home.setdefault(id(obj), f"{name}.{n}")
    out = {}
    for name, _, _ in MODULES:
        module = modules[name]
        own, aliases = [], []
        for n in public_names(module):
            obj = getattr(module, n)
            target = home.get(id(obj)) if _is_shared(obj) else None
            if target is None or target == f"{name}.{n}":
                own.append(n)
            else:
                aliases.append((n, target))
        out[name] = (own, aliases)
    return out


def _is_shared(obj) -> bool:
    # Plain values (numbers, strings, tuples) may be equal by accident, so only functions,
    # classes and typing aliases are recognised as the same object exported twice.
    return callable(obj) or inspect.isclass(obj) or type(obj).__module__ == "typing"


def write(directory: Path) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    index = [
        "API reference",
        "=============",
        "",
        "Every public name of the package, with its signature, units and errors, generated from",
        "the docstrings. The modules load on first use: ``import rvc.traj`` loads no vision library.",
        "",
        ".. toctree::",
        "   :maxdepth: 1",
        "",
    ]
    for name, (own, aliases) in entries().items():
        title = dict((m, t) for m, t, _ in MODULES)[name]
        blurb = dict((m, d) for m, _, d in MODULES)[name]
        index.append(f"   {name}")
        lines = [f".. _module-{name}:", "", title, "=" * len(title), "", f".. module:: {name}", "", blurb, ""]
        if own:
            lines += [".. autosummary::", "   :toctree: generated", "   :nosignatures:", ""]
            lines += [f"   {n}" for n in own]
            lines.append("")
        if aliases:
            lines += ["Also available here, documented where they are defined:", ""]
            lines += [f"- ``{name}.{n}``: :py:obj:`{target}`" for n, target in aliases]
            lines.append("")
        _write_if_changed(directory / f"{name}.rst", "\n".join(lines))
    _write_if_changed(directory / "index.rst", "\n".join(index) + "\n")


def _write_if_changed(path: Path, text: str) -> None:
    # Unchanged sources keep their time stamps, so an incremental build stays incremental.
    if not path.exists() or path.read_text() != text:
        path.write_text(text)
