#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::map_io {
namespace {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::vector<double> matrix(const YAML::Node& doc, const std::string& path, const char* key, std::size_t rows,
                           std::size_t cols, bool any_cols = false) {
  const YAML::Node m = doc[key];
  if (!m) throw MapFileError(path + ": missing required key '" + key + "'");
  try {
    const auto data = m["data"].as<std::vector<double>>();
    const auto r = m["rows"].as<std::size_t>(), c = m["cols"].as<std::size_t>();
    if (r != rows || (!any_cols && c != cols) || data.size() != r * c)
      throw MapFileError(path + ": key '" + key + "' must be " + std::to_string(rows) + " x " +
                         (any_cols ? std::string("n") : std::to_string(cols)) + " with rows*cols data values");
    return data;
  } catch (const YAML::Exception&) {
    throw MapFileError(path + ": key '" + key + "' must be {rows: R, cols: C, data: [...]}");
  }
}

}  // namespace

CameraCalibration load_camera_info_yaml(const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw MapFileError(path + ": cannot open camera_info YAML");
  } catch (const YAML::ParserException& e) {
    throw MapFileError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  CameraCalibration c;
  try {
    c.width = doc["image_width"].as<int>();
    c.height = doc["image_height"].as<int>();
  } catch (const YAML::Exception&) {
    throw MapFileError(path + ": keys 'image_width' and 'image_height' are required integers");
  }
  if (c.width <= 0 || c.height <= 0) throw MapFileError(path + ": image_width/image_height must be > 0");
  auto text = [&](const char* key) {
    const YAML::Node n = doc[key];
    if (!n.IsScalar()) throw MapFileError(path + ": key '" + key + "' must be a string");
    return n.Scalar();
  };
  if (doc["camera_name"]) c.camera_name = text("camera_name");
  if (doc["distortion_model"]) c.distortion_model = text("distortion_model");
  c.k = matrix(doc, path, "camera_matrix", 3, 3);
  // K = [fx 0 cx; 0 fy cy; 0 0 1]: the focal lengths positive, the principal point
  // on the image (a few pixels outside it is possible after cropping; far outside
  // is a typo), everything finite.
  const double fx = c.k[0], fy = c.k[4], cx = c.k[2], cy = c.k[5];
  if (!(std::isfinite(fx) && fx > 0) || !(std::isfinite(fy) && fy > 0))
    throw MapFileError(path + ": key 'camera_matrix': fx and fy must be finite and > 0 (got fx " + number(fx) +
                       ", fy " + number(fy) + ")");
  if (!(std::isfinite(cx) && cx >= -c.width && cx <= 2.0 * c.width) ||
      !(std::isfinite(cy) && cy >= -c.height && cy <= 2.0 * c.height))
    throw MapFileError(path + ": key 'camera_matrix': the principal point (cx " + number(cx) + ", cy " + number(cy) +
                       ") must be finite and near the " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                       " image");
  c.d =
      doc["distortion_coefficients"] ? matrix(doc, path, "distortion_coefficients", 1, 0, true) : std::vector<double>{};
  c.r = doc["rectification_matrix"] ? matrix(doc, path, "rectification_matrix", 3, 3)
                                    : std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1};
  c.p = doc["projection_matrix"] ? matrix(doc, path, "projection_matrix", 3, 4)
                                 : std::vector<double>{c.k[0], 0, c.k[2], 0, 0, c.k[4], c.k[5], 0, 0, 0, 1, 0};
  for (const auto* m : {&c.d, &c.r, &c.p})
    for (double v : *m)
      if (!std::isfinite(v)) throw MapFileError(path + ": distortion, rectification and projection must be finite");
  return c;
}

}  // namespace alphanav::map_io
