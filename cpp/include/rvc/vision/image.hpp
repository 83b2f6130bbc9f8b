// 2D image analysis: grey-scale and binary morphology with an exact disk, hole filling,
// area opening, Otsu thresholds, labelling and region properties with MATLAB's definitions.
//
// Images are row-major single-channel buffers (height x width). Masks are bytes, nonzero
// meaning set; the functions here write 0/1 masks.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace rvc::vision {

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

/// Holes (background pixels not 4-connected to the border, MATLAB imfill 'holes') set.
void fill_holes(const std::uint8_t* mask, int height, int width, std::uint8_t* out);

/// Keeps the connected components (4 or 8 connectivity) with at least `min_area` pixels
/// (MATLAB bwareaopen). Returns the number kept.
int area_open(const std::uint8_t* mask, int height, int width, int min_area, int connectivity, std::uint8_t* out);

/// Otsu's threshold: the value t maximising the between-class variance of {x <= t} and
/// {x > t}; foreground is x > t. Integer types use their exact histogram (one bin per
/// level between the minimum and maximum); floating-point images 256 bins between their
/// minimum and maximum, t being a bin's upper edge. Instantiated for uint8, uint16, float,
/// double. A constant image gives its value (everything background).
template <class T>
double otsu_threshold(const T* image, std::size_t count);

/// Region properties of a label image (0 background, 1..n regions), MATLAB regionprops
/// semantics in 0-based pixel coordinates (x = column, y = row, pixel centres at
/// integers). One row per label 1..max(labels); absent labels have area 0 and NaN.
struct RegionProps {
  int count = 0;
  std::vector<double> area;                         ///< pixels
  std::vector<std::array<double, 2>> centroid;      ///< (x, y)
  std::vector<std::array<double, 4>> bounding_box;  ///< (x0, y0, w, h), x0 and y0 at the pixel edge (min - 0.5)
  std::vector<double> major_axis, minor_axis;       ///< of the ellipse with the same normalised second moments
  std::vector<double> eccentricity;
  std::vector<double> orientation;                  ///< degrees in (-90, 90], counter-clockwise, y up
  std::vector<double> perimeter;                    ///< of the traced outer boundary (MATLAB's weights)
  std::vector<double> circularity;                  ///< 4 pi A / P^2 with MATLAB's perimeter correction
  std::vector<double> equiv_diameter;               ///< sqrt(4 A / pi)
  std::vector<double> convex_area;                  ///< pixel centres inside the convex hull
  std::vector<double> solidity;                     ///< area / convex area
  std::vector<double> filled_area;                  ///< area with the region's holes filled
  std::vector<double> extent;                       ///< area / bounding-box area
  // With an intensity image:
  std::vector<double> mean_intensity, min_intensity, max_intensity;
  std::vector<std::array<double, 2>> weighted_centroid;
};

/// `intensity` (height x width doubles) may be null. Throws InvalidInput for negative labels.
RegionProps regionprops(const std::int32_t* labels, int height, int width, const double* intensity = nullptr);

}  // namespace rvc::vision
