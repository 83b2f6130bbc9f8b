// A thin callable that forwards to a bound function by vectorcall and, when the call fails
// with a TypeError and keywords were given, lets a Python handler explain it (a misspelt
// keyword with the nearest valid one) instead of pybind11's list of signatures. The
// successful call pays one forwarding (tens of nanoseconds), not a Python frame.
#pragma once

#include <pybind11/pybind11.h>

namespace rvc::bindings {

/// Adds rvc.<module>._checked(function, handler) -> callable to `m`.
void add_checked(pybind11::module_& m);

}  // namespace rvc::bindings
