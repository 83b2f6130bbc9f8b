// ArUco markers on OpenCV's contrib aruco module (Debian's libopencv-contrib-dev).
#include "rvc/camera/markers.hpp"

#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include "rvc/error.hpp"

namespace rvc::camera {
namespace {

cv::Ptr<cv::aruco::Dictionary> dictionary_of(const std::string& name) {
  static const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME> names = {
      {"4X4_50", cv::aruco::DICT_4X4_50},
      {"4X4_100", cv::aruco::DICT_4X4_100},
      {"4X4_250", cv::aruco::DICT_4X4_250},
      {"4X4_1000", cv::aruco::DICT_4X4_1000},
      {"5X5_50", cv::aruco::DICT_5X5_50},
      {"5X5_100", cv::aruco::DICT_5X5_100},
      {"5X5_250", cv::aruco::DICT_5X5_250},
      {"5X5_1000", cv::aruco::DICT_5X5_1000},
      {"6X6_50", cv::aruco::DICT_6X6_50},
      {"6X6_100", cv::aruco::DICT_6X6_100},
      {"6X6_250", cv::aruco::DICT_6X6_250},
      {"6X6_1000", cv::aruco::DICT_6X6_1000},
      {"7X7_50", cv::aruco::DICT_7X7_50},
      {"7X7_100", cv::aruco::DICT_7X7_100},
      {"7X7_250", cv::aruco::DICT_7X7_250},
      {"7X7_1000", cv::aruco::DICT_7X7_1000},
      {"ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
  };
  const auto it = names.find(name);
  if (it == names.end()) {
    std::string known;
    for (const auto& [k, v] : names) known += (known.empty() ? "" : ", ") + k;
    throw InvalidInput(str("unknown marker dictionary '", name, "'; known: ", known));
  }
  return cv::aruco::getPredefinedDictionary(it->second);
}

}  // namespace

std::vector<std::uint8_t> marker_image(const std::string& dictionary, int id, int side, int border_bits) {
  const cv::Ptr<cv::aruco::Dictionary> dict = dictionary_of(dictionary);
  const int count = dict->bytesList.rows;
  if (id < 0 || id >= count) throw InvalidInput(str("marker id ", id, " is outside ", dictionary, "'s 0..", count - 1));
  if (border_bits < 1 || border_bits > 4) throw InvalidInput(str("border_bits=", border_bits, " must lie in [1, 4]"));
  const int cells = dict->markerSize + 2 * border_bits;
  if (side < cells || side > 8192)
    throw InvalidInput(str("side=", side, " px must lie in [", cells, ", 8192] (one pixel per cell at least)"));
  cv::Mat img;
  dict->drawMarker(id, side, img, border_bits);
  return std::vector<std::uint8_t>(img.datastart, img.dataend);
}

MarkerDetections detect_markers(const std::uint8_t* grey, int height, int width, const std::string& dictionary) {
  const cv::Ptr<cv::aruco::Dictionary> dict = dictionary_of(dictionary);
  if (height < 1 || width < 1) throw InvalidInput(str("the image is empty: ", height, " x ", width));
  const cv::Mat image(height, width, CV_8UC1, const_cast<std::uint8_t*>(grey));
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  MarkerDetections out;
  cv::aruco::detectMarkers(image, dict, corners, out.ids, params);
  for (const auto& c : corners)
    for (const cv::Point2f& p : c) {
      out.corners.push_back(p.x);
      out.corners.push_back(p.y);
    }
  return out;
}

}  // namespace rvc::camera
