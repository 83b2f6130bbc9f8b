// Grey-scale morphology with an exact disk and Otsu thresholds (MATLAB's definitions).
//
// Images are row-major single-channel buffers (height x width). Masks are bytes, nonzero
// meaning set; the functions here write 0/1 masks.
#pragma once

#include <cstdint>
#include <vector>

namespace rvc::image {

enum class MorphOp { erode, dilate, open, close, tophat, bottomhat };

/// The exact disk of radius r: offsets (dx, dy) with dx^2 + dy^2 <= r^2, as a (2r+1)^2
/// byte mask (row-major, centre at (r, r)). The same set as scikit-image's disk(r) and
/// MATLAB's strel('disk', r, 0).
std::vector<std::uint8_t> disk(int radius);

/// Grey-scale morphology with the exact disk of `radius` (>= 1). Pixels outside the image
/// are ignored (MATLAB's imerode / imdilate padding), so borders do not leak in. open is
/// dilate(erode), close is erode(dilate), tophat = in - open(in), bottomhat = close(in) - in.
/// Cost: about 4 r + 1 vectorised min/max per pixel (row spans of the disk from
/// incremental 1D windows), independent of the disk's area. `out` may not alias `in`.
/// Instantiated for uint8, uint16, float and double.
template <class T>
void morphology(const T* in, int height, int width, MorphOp op, int radius, T* out);

/// Otsu's threshold: the value t maximising the between-class variance of {x <= t} and
/// {x > t}; foreground is x > t. Integer types use their exact histogram (one bin per
/// level between the minimum and maximum); floating-point images 256 bins between their
/// minimum and maximum, t being a bin's upper edge. Instantiated for uint8, uint16, float,
/// double. A constant image gives its value (everything background).
template <class T>
double otsu_threshold(const T* image, std::size_t count);

}  // namespace rvc::image
