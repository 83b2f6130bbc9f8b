// Undistortion with OpenCV's five-coefficient model.
#include "rvc/camera/distortion.hpp"

#include <cmath>

#include "rvc/error.hpp"

namespace rvc::camera {

void Distortion::validate() const {
  const double c[5] = {k1, k2, p1, p2, k3};
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
  for (int i = 0; i < 5; ++i)
    if (!std::isfinite(c[i])) throw InvalidInput(str("distortion ", names[i], "=", c[i], " must be finite"));
}

void Distortion::apply(double x, double y, double& xd, double& yd) const {
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
}

void undistort_points(const double* uv, std::size_t n, const Intrinsics& K, const Distortion& D, double* out) {
  K.validate();
  D.validate();
  for (std::size_t i = 0; i < n; ++i) {
    const double xd = (uv[2 * i] - K.cx) / K.fx, yd = (uv[2 * i + 1] - K.cy) / K.fy;
    double x = xd, y = yd;
    for (int it = 0; it < 20; ++it) {
      const double r2 = x * x + y * y;
      const double radial = 1 + r2 * (D.k1 + r2 * (D.k2 + r2 * D.k3));
      const double dx = 2 * D.p1 * x * y + D.p2 * (r2 + 2 * x * x);
      const double dy = D.p1 * (r2 + 2 * y * y) + 2 * D.p2 * x * y;
      x = (xd - dx) / radial;
      y = (yd - dy) / radial;
    }
    out[2 * i] = x * K.fx + K.cx;
    out[2 * i + 1] = y * K.fy + K.cy;
  }
}

void undistort_image(const std::uint8_t* in, int height, int width, int channels, const Intrinsics& K,
                     const Distortion& D, std::uint8_t* out) {
  K.validate();
  D.validate();
  if (height <= 0 || width <= 0) throw InvalidInput(str("image is empty (", height, " x ", width, ")"));
  if (channels < 1 || channels > 4) throw InvalidInput(str("channels=", channels, " must be 1..4"));
  const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(width) * channels;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      double xd, yd;
      D.apply((u - K.cx) / K.fx, (v - K.cy) / K.fy, xd, yd);
      const double su = xd * K.fx + K.cx, sv = yd * K.fy + K.cy;
      std::uint8_t* o = out + v * row + static_cast<std::ptrdiff_t>(u) * channels;
      if (!(su >= 0 && su <= width - 1 && sv >= 0 && sv <= height - 1)) {
        for (int c = 0; c < channels; ++c) o[c] = 0;
        continue;
      }
      const int x0 = static_cast<int>(su), y0 = static_cast<int>(sv);
      const int x1 = x0 + 1 < width ? x0 + 1 : x0, y1 = y0 + 1 < height ? y0 + 1 : y0;
      const double fx = su - x0, fy = sv - y0;
      const std::uint8_t* a = in + y0 * row + static_cast<std::ptrdiff_t>(x0) * channels;
      const std::uint8_t* b = in + y0 * row + static_cast<std::ptrdiff_t>(x1) * channels;
      const std::uint8_t* c0 = in + y1 * row + static_cast<std::ptrdiff_t>(x0) * channels;
      const std::uint8_t* d = in + y1 * row + static_cast<std::ptrdiff_t>(x1) * channels;
      for (int c = 0; c < channels; ++c) {
        const double value = (a[c] * (1 - fx) + b[c] * fx) * (1 - fy) + (c0[c] * (1 - fx) + d[c] * fx) * fy;
        o[c] = static_cast<std::uint8_t>(std::lround(value));
      }
    }
}

}  // namespace rvc::camera
