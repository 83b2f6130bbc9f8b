// Camera arguments shared by the bindings: intrinsics and poses in their accepted forms.
#pragma once

#include <pybind11/pybind11.h>

#include "rvc/vision/cloud.hpp"
#include "rvc/vision/pose.hpp"

namespace rvc::bindings {

/// An Intrinsics, or a 3 x 3 camera matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]].
vision::Intrinsics intrinsics_of(pybind11::handle h);

/// A Pose, an (R, t) pair or a 4 x 4 homogeneous world-to-camera matrix.
vision::Pose pose_of(pybind11::handle h);

}  // namespace rvc::bindings
