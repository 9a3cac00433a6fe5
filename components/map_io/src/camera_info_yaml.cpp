#include <yaml-cpp/yaml.h>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::map_io {
namespace {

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
  if (doc["camera_name"]) c.camera_name = doc["camera_name"].as<std::string>();
  if (doc["distortion_model"]) c.distortion_model = doc["distortion_model"].as<std::string>();
  c.k = matrix(doc, path, "camera_matrix", 3, 3);
  if (!(c.k[0] > 0) || !(c.k[4] > 0)) throw MapFileError(path + ": key 'camera_matrix': fx and fy must be > 0");
  c.d =
      doc["distortion_coefficients"] ? matrix(doc, path, "distortion_coefficients", 1, 0, true) : std::vector<double>{};
  c.r = doc["rectification_matrix"] ? matrix(doc, path, "rectification_matrix", 3, 3)
                                    : std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1};
  c.p = doc["projection_matrix"] ? matrix(doc, path, "projection_matrix", 3, 4)
                                 : std::vector<double>{c.k[0], 0, c.k[2], 0, 0, c.k[4], c.k[5], 0, 0, 0, 1, 0};
  return c;
}

}  // namespace alphanav::map_io
