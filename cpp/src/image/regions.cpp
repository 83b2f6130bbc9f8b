// Hole filling, area opening and region properties. OpenCV traces the outer boundaries
// (the perimeter and the convex hull come from them) and labels components; moments,
// hulls' pixel counts and hole filling are ours.
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "rvc/error.hpp"
#include "rvc/image/regions.hpp"

namespace rvc::image {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_size(int height, int width, const char* what) {
  if (height <= 0 || width <= 0)
    throw InvalidInput(str(what, ": the image must not be empty, got ", height, " x ", width));
}

// Marks (reached = 1) the pixels with inside == 0 that are 4-connected to the border
// through such pixels.
void flood_from_border(const std::uint8_t* inside, int height, int width, std::vector<std::uint8_t>& reached) {
  const std::size_t W = static_cast<std::size_t>(width);
  reached.assign(W * static_cast<std::size_t>(height), 0);
  std::vector<std::size_t> stack;
  auto push = [&](std::size_t i) {
    if (!inside[i] && !reached[i]) {
      reached[i] = 1;
      stack.push_back(i);
    }
  };
  for (int x = 0; x < width; ++x) {
    push(static_cast<std::size_t>(x));
    push(W * static_cast<std::size_t>(height - 1) + x);
  }
  for (int y = 0; y < height; ++y) {
    push(W * static_cast<std::size_t>(y));
    push(W * static_cast<std::size_t>(y) + W - 1);
  }
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    const std::size_t x = i % W;
    if (x > 0) push(i - 1);
    if (x + 1 < W) push(i + 1);
    if (i >= W) push(i - W);
    if (i + W < reached.size()) push(i + W);
  }
}

// MATLAB's perimeter of a closed 8-connected boundary: 0.980 per axis-aligned step,
// 1.406 per diagonal one, -0.091 per change between the two kinds.
double traced_perimeter(const std::vector<cv::Point>& c) {
  const std::size_t n = c.size();
  if (n < 2) return 0;
  auto diagonal = [&](std::size_t i) {
    const cv::Point d = c[(i + 1) % n] - c[i];
    return d.x != 0 && d.y != 0;
  };
  auto squares = [&](std::size_t i) {
    const cv::Point d = c[(i + 1) % n] - c[i];
    return cv::Point(d.x * d.x, d.y * d.y);
  };
  double p = 0;
  for (std::size_t i = 0; i < n; ++i) {
    p += diagonal(i) ? 1.406 : 0.980;
    if (squares(i) != squares((i + 1) % n)) p -= 0.091;
  }
  return p;
}

// Pixel centres inside or on a convex polygon given in doubled coordinates (vertices at
// half-pixel positions become integers).
double pixels_in_hull(const std::vector<cv::Point>& hull2, int y0, int y1) {
  double count = 0;
  const std::size_t n = hull2.size();
  for (int y = y0; y <= y1; ++y) {
    const double Y = 2.0 * y;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Point a = hull2[i], b = hull2[(i + 1) % n];
      if ((a.y - Y) * (b.y - Y) > 0) continue;
      if (a.y == b.y) {
        lo = std::min({lo, double(a.x), double(b.x)});
        hi = std::max({hi, double(a.x), double(b.x)});
      } else {
        const double x = a.x + (Y - a.y) * (b.x - a.x) / double(b.y - a.y);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (hi < lo) continue;
    const double first = std::ceil(lo / 2 - 1e-9), last = std::floor(hi / 2 + 1e-9);
    if (last >= first) count += last - first + 1;
  }
  return count;
}

struct Sums {
  std::int64_t n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
};

// Sum of m^2 for m = 0..k.
std::int64_t squares_to(std::int64_t k) { return k < 0 ? 0 : k * (k + 1) * (2 * k + 1) / 6; }

}  // namespace

void fill_holes(const std::uint8_t* mask, int height, int width, std::uint8_t* out) {
  check_size(height, width, "fill_holes");
  std::vector<std::uint8_t> outside;
  flood_from_border(mask, height, width, outside);
  const std::size_t n = outside.size();
  for (std::size_t i = 0; i < n; ++i) out[i] = !outside[i];
}

int area_open(const std::uint8_t* mask, int height, int width, int min_area, int connectivity, std::uint8_t* out) {
  check_size(height, width, "area_open");
  if (min_area < 0) throw InvalidInput(str("area_open: min_area must be >= 0, got ", min_area));
  if (connectivity != 4 && connectivity != 8)
    throw InvalidInput(str("area_open: connectivity must be 4 or 8, got ", connectivity));
  const cv::Mat m(height, width, CV_8U, const_cast<std::uint8_t*>(mask));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(m != 0, labels, stats, centroids, connectivity, CV_32S);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(n), 0);
  int kept = 0;
  for (int k = 1; k < n; ++k)
    if (stats.at<int>(k, cv::CC_STAT_AREA) >= min_area) keep[static_cast<std::size_t>(k)] = 1, ++kept;
  const std::int32_t* l = labels.ptr<std::int32_t>();
  const std::size_t count = static_cast<std::size_t>(height) * width;
  for (std::size_t i = 0; i < count; ++i) out[i] = keep[static_cast<std::size_t>(l[i])];
  return kept;
}

int label(const std::uint8_t* mask, int height, int width, int connectivity, std::int32_t* labels) {
  if (height <= 0 || width <= 0) throw InvalidInput(str("mask is empty (", height, " x ", width, ")"));
  if (connectivity != 4 && connectivity != 8) throw InvalidInput(str("connectivity=", connectivity, " must be 4 or 8"));
  const cv::Mat m(height, width, CV_8U, const_cast<std::uint8_t*>(mask));
  cv::Mat out(height, width, CV_32S, labels);
  return cv::connectedComponents(m != 0, out, connectivity, CV_32S) - 1;
}

RegionProps regionprops(const std::int32_t* labels, int height, int width, const double* intensity) {
  check_size(height, width, "regionprops");
  const double longest = std::max(height, width);
  if (double(height) * width * longest * longest > 4e18)
    throw InvalidInput(str("regionprops: image of ", height, " x ", width, " is too large for exact moments"));
  const std::size_t W = static_cast<std::size_t>(width);
  const std::size_t N = W * static_cast<std::size_t>(height);
  std::int32_t max_label = 0;
  for (std::size_t i = 0; i < N; ++i) {
    if (labels[i] < 0) throw InvalidInput(str("regionprops: labels must be >= 0, got ", labels[i], " at pixel ", i));
    max_label = std::max(max_label, labels[i]);
  }
  const int n = max_label;
  std::vector<Sums> sums(static_cast<std::size_t>(n) + 1);
  // Moments by runs of equal labels, in closed form per run (exact integers).
  for (int y = 0; y < height; ++y) {
    const std::int32_t* row = labels + W * static_cast<std::size_t>(y);
    for (int a = 0; a < width;) {
      int b = a;
      while (b + 1 < width && row[b + 1] == row[a]) ++b;
      if (row[a] > 0) {
        Sums& s = sums[static_cast<std::size_t>(row[a])];
        const std::int64_t len = b - a + 1, sx = (std::int64_t(a) + b) * len / 2;
        s.n += len;
        s.sx += sx;
        s.sxx += squares_to(b) - squares_to(a - 1);
        s.sy += len * y;
        s.syy += len * y * std::int64_t(y);
        s.sxy += sx * y;
        s.x0 = std::min(s.x0, a);
        s.x1 = std::max(s.x1, b);
        s.y0 = std::min(s.y0, y);
        s.y1 = std::max(s.y1, y);
      }
      a = b + 1;
    }
  }

  RegionProps p;
  p.count = n;
  const std::size_t un = static_cast<std::size_t>(n);
  for (auto* v : {&p.area, &p.major_axis, &p.minor_axis, &p.eccentricity, &p.orientation, &p.perimeter, &p.circularity,
                  &p.equiv_diameter, &p.convex_area, &p.solidity, &p.filled_area, &p.extent})
    v->assign(un, kNaN);
  p.centroid.assign(un, {kNaN, kNaN});
  p.bounding_box.assign(un, {kNaN, kNaN, kNaN, kNaN});

  std::vector<std::uint8_t> roi, outside;
  for (int k = 1; k <= n; ++k) {
    const std::size_t i = static_cast<std::size_t>(k - 1);
    const Sums& s = sums[static_cast<std::size_t>(k)];
    p.area[i] = double(s.n);
    if (s.n == 0) continue;
    const double A = double(s.n), cx = double(s.sx) / A, cy = double(s.sy) / A;
    p.centroid[i] = {cx, cy};
    const int bw = s.x1 - s.x0 + 1, bh = s.y1 - s.y0 + 1;
    p.bounding_box[i] = {s.x0 - 0.5, s.y0 - 0.5, double(bw), double(bh)};
    p.extent[i] = A / (double(bw) * bh);
    p.equiv_diameter[i] = std::sqrt(4 * A / M_PI);

    // Normalised second central moments with the 1/12 of a unit pixel, y pointing up.
    const double uxx = (double(s.sxx) - double(s.sx) * cx) / A + 1.0 / 12;
    const double uyy = (double(s.syy) - double(s.sy) * cy) / A + 1.0 / 12;
    const double uxy = -(double(s.sxy) - double(s.sx) * cy) / A;
    const double common = std::sqrt((uxx - uyy) * (uxx - uyy) + 4 * uxy * uxy);
    const double major = 2 * std::sqrt(2.0) * std::sqrt(uxx + uyy + common);
    const double minor = 2 * std::sqrt(2.0) * std::sqrt(std::max(0.0, uxx + uyy - common));
    p.major_axis[i] = major;
    p.minor_axis[i] = minor;
    p.eccentricity[i] = 2 * std::sqrt(std::max(0.0, major * major / 4 - minor * minor / 4)) / major;
    double num, den;
    if (uyy > uxx) {
      num = uyy - uxx + common;
      den = 2 * uxy;
    } else {
      num = 2 * uxy;
      den = uxx - uyy + common;
    }
    if (num == 0 && den == 0)
      p.orientation[i] = 0;
    else if (den == 0)
      p.orientation[i] = 90;
    else
      p.orientation[i] = std::atan(num / den) * 180 / M_PI + 0.0;  // no -0

    // The region alone in its bounding box with a one-pixel empty margin.
    const int rw = bw + 2, rh = bh + 2;
    roi.assign(static_cast<std::size_t>(rw) * rh, 0);
    for (int y = s.y0; y <= s.y1; ++y) {
      const std::int32_t* row = labels + W * static_cast<std::size_t>(y);
      std::uint8_t* dst = roi.data() + static_cast<std::size_t>(y - s.y0 + 1) * rw + 1;
      for (int x = s.x0; x <= s.x1; ++x) dst[x - s.x0] = row[x] == k;
    }
    flood_from_border(roi.data(), rh, rw, outside);
    p.filled_area[i] = double(roi.size()) - double(std::count(outside.begin(), outside.end(), 1));

    std::vector<std::vector<cv::Point>> contours;
    cv::Mat m(rh, rw, CV_8U, roi.data());
    cv::findContours(m, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    double perimeter = 0;
    std::vector<cv::Point> diamond;
    for (const auto& c : contours) {
      perimeter += traced_perimeter(c);
      for (const cv::Point& q : c) {
        const int X = 2 * (q.x - 1 + s.x0), Y = 2 * (q.y - 1 + s.y0);
        diamond.insert(diamond.end(), {{X - 1, Y}, {X + 1, Y}, {X, Y - 1}, {X, Y + 1}});
      }
    }
    p.perimeter[i] = perimeter;
    if (perimeter > 0) {
      const double r = perimeter / (2 * M_PI) + 0.5;
      const double correction = (1 - 0.5 / r) * (1 - 0.5 / r);
      p.circularity[i] = 4 * M_PI * A / (perimeter * perimeter) * correction;
    }
    std::vector<cv::Point> hull;
    cv::convexHull(diamond, hull);
    p.convex_area[i] = std::max(A, pixels_in_hull(hull, s.y0, s.y1));
    p.solidity[i] = A / p.convex_area[i];
  }

  if (intensity) {
    p.mean_intensity.assign(un, 0.0);
    p.min_intensity.assign(un, std::numeric_limits<double>::infinity());
    p.max_intensity.assign(un, -std::numeric_limits<double>::infinity());
    std::vector<std::array<double, 3>> weighted(un, {0, 0, 0});
    for (std::size_t j = 0; j < N; ++j) {
      if (labels[j] == 0) continue;
      const std::size_t i = static_cast<std::size_t>(labels[j] - 1);
      const double v = intensity[j];
      if (!std::isfinite(v)) throw InvalidInput(str("regionprops: intensity at pixel ", j, " is ", v));
      p.mean_intensity[i] += v;
      p.min_intensity[i] = std::min(p.min_intensity[i], v);
      p.max_intensity[i] = std::max(p.max_intensity[i], v);
      const std::size_t row = j / W, column = j % W;
      weighted[i][0] += v * static_cast<double>(column);
      weighted[i][1] += v * static_cast<double>(row);
      weighted[i][2] += v;
    }
    p.weighted_centroid.assign(un, {kNaN, kNaN});
    for (std::size_t i = 0; i < un; ++i) {
      if (p.area[i] == 0) {
        p.mean_intensity[i] = p.min_intensity[i] = p.max_intensity[i] = kNaN;
        continue;
      }
      p.mean_intensity[i] /= p.area[i];
      if (weighted[i][2] != 0)
        p.weighted_centroid[i] = {weighted[i][0] / weighted[i][2], weighted[i][1] / weighted[i][2]};
    }
  }
  return p;
}

}  // namespace rvc::image
