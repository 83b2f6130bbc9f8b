// Chessboard detection and camera calibration on OpenCV's calib3d.
#include "rvc/camera/calibration.hpp"

#include <Eigen/Core>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "rvc/error.hpp"

namespace rvc::camera {

bool find_chessboard(const GreyImage& image, int cols, int rows, std::vector<double>& corners) {
  if (cols < 2 || rows < 2)
    throw InvalidInput(str("the board needs at least 2 x 2 inner corners, got ", cols, " x ", rows));
  if (image.data == nullptr || image.height < 1 || image.width < 1)
    throw InvalidInput(str("the image is empty: ", image.height, " x ", image.width));
  const cv::Mat m(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data));
  std::vector<cv::Point2f> pts;
  const bool found = cv::findChessboardCorners(m, cv::Size(cols, rows), pts,
                                               cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  corners.clear();
  if (!found) return false;
  cv::cornerSubPix(m, pts, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  for (const cv::Point2f& p : pts) {
    corners.push_back(p.x);
    corners.push_back(p.y);
  }
  return true;
}

ChessboardCalibration calibrate_chessboard(const std::vector<GreyImage>& images, int cols, int rows, double square,
                                           bool fix_distortion) {
  if (!(square > 0.0) || !std::isfinite(square))
    throw InvalidInput(str("square=", square, " must be finite and positive"));
  if (images.empty()) throw InvalidInput("no images given");
  std::vector<cv::Point3f> board;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      board.emplace_back(static_cast<float>(i * square), static_cast<float>(j * square), 0.f);
  ChessboardCalibration out;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_points;
  const cv::Size size(images[0].width, images[0].height);
  std::vector<double> corners;
  for (std::size_t k = 0; k < images.size(); ++k) {
    if (images[k].width != size.width || images[k].height != size.height)
      throw InvalidInput(str("image ", k, " is ", images[k].height, " x ", images[k].width, ", image 0 is ",
                             size.height, " x ", size.width, ": calibrate one camera at one resolution"));
    if (!find_chessboard(images[k], cols, rows, corners)) continue;
    std::vector<cv::Point2f> pts;
    for (std::size_t i = 0; i < corners.size(); i += 2)
      pts.emplace_back(static_cast<float>(corners[i]), static_cast<float>(corners[i + 1]));
    out.corners.insert(out.corners.end(), corners.begin(), corners.end());
    image_points.push_back(pts);
    object.push_back(board);
    out.used.push_back(static_cast<std::int64_t>(k));
  }
  if (out.used.size() < 3)
    throw InvalidInput(str("the ", cols, " x ", rows, " chessboard was found in ", out.used.size(), " of ",
                           images.size(), " images; calibration needs at least 3"));
  cv::Mat camera = cv::Mat::eye(3, 3, CV_64F), dist = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  int flags = cv::CALIB_FIX_K3;
  if (fix_distortion) flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_ZERO_TANGENT_DIST;
  out.rms_px = cv::calibrateCamera(object, image_points, size, camera, dist, rvecs, tvecs, flags);
  out.K =
      Intrinsics{camera.at<double>(0, 0), camera.at<double>(1, 1), camera.at<double>(0, 2), camera.at<double>(1, 2)};
  out.distortion.assign(dist.ptr<double>(), dist.ptr<double>() + 5);
  for (std::size_t k = 0; k < rvecs.size(); ++k) {
    cv::Mat R;
    cv::Rodrigues(rvecs[k], R);
    Pose p;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) p.R(r, c) = R.at<double>(r, c);
      p.t(r) = tvecs[k].at<double>(r);
    }
    out.poses.push_back(p);
  }
  return out;
}

}  // namespace rvc::camera
