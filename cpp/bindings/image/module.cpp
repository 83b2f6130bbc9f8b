// The extension module rvc._image: 2D image analysis (morphology, regions).
#include "../common/errors.hpp"
#include "image.hpp"

PYBIND11_MODULE(_image, m) {
  m.doc() = "rvc C++ core: grey-scale morphology with an exact disk, Otsu, hole filling, labelling, regionprops.";
  rvc::bindings::register_errors();
  rvc::bindings::bind_morphology(m);
  rvc::bindings::bind_regions(m);
}
