#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::map_io {
namespace {

std::string where(const std::string& path, const YAML::Node& n) {
  const auto m = n.Mark();
  return m.line < 0 ? path : path + ":" + std::to_string(m.line + 1);
}

template <class T>
T required(const YAML::Node& doc, const std::string& path, const char* key, const char* type) {
  const YAML::Node n = doc[key];
  if (!n) throw MapFileError(path + ": missing required key '" + key + "'");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw MapFileError(where(path, n) + ": key '" + key + "' must be " + type + " (got '" +
                       (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "')");
  }
}

}  // namespace

MapMetadata load_map_yaml(const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw MapFileError(path + ": cannot open map YAML");
  } catch (const YAML::ParserException& e) {
    throw MapFileError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!doc.IsMap()) throw MapFileError(path + ": a map YAML must be a mapping (image, resolution, origin, ...)");
  static const char* known[] = {"image", "mode", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"};
  for (const auto& kv : doc) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(std::begin(known), std::end(known), key) == std::end(known))
      throw MapFileError(where(path, kv.first) + ": unknown key '" + key +
                         "' (known: image, mode, resolution, origin, negate, occupied_thresh, free_thresh)");
  }
  MapMetadata m;
  const auto image = required<std::string>(doc, path, "image", "a file name");
  if (image.empty()) throw MapFileError(path + ": key 'image' is empty");
  const std::filesystem::path ip(image);
  m.image = ip.is_absolute() ? image : (std::filesystem::path(path).parent_path() / ip).string();
  m.resolution = required<double>(doc, path, "resolution", "a number [m/cell]");
  if (!(m.resolution > 0.0) || !std::isfinite(m.resolution))
    throw MapFileError(path + ": key 'resolution' must be > 0 (got " + std::to_string(m.resolution) + ")");
  const auto origin = required<std::vector<double>>(doc, path, "origin", "a list [x, y, yaw]");
  if (origin.size() != 3)
    throw MapFileError(path + ": key 'origin' must have 3 elements [x, y, yaw] (got " + std::to_string(origin.size()) +
                       ")");
  for (int i = 0; i < 3; ++i) {
    m.origin[i] = origin[static_cast<std::size_t>(i)];
    if (!std::isfinite(m.origin[i]))
      throw MapFileError(path + ": key 'origin' must hold finite numbers [x, y, yaw] (element " + std::to_string(i) +
                         " is " + std::to_string(m.origin[i]) + ")");
  }
  m.negate = required<int>(doc, path, "negate", "0 or 1") != 0;
  m.occupied_thresh = required<double>(doc, path, "occupied_thresh", "a number in [0, 1]");
  m.free_thresh = required<double>(doc, path, "free_thresh", "a number in [0, 1]");
  if (!(m.occupied_thresh >= 0.0 && m.occupied_thresh <= 1.0))
    throw MapFileError(path + ": key 'occupied_thresh' must be in [0, 1] (got " + std::to_string(m.occupied_thresh) +
                       ")");
  if (!(m.free_thresh >= 0.0 && m.free_thresh <= 1.0))
    throw MapFileError(path + ": key 'free_thresh' must be in [0, 1] (got " + std::to_string(m.free_thresh) + ")");
  if (!(m.free_thresh < m.occupied_thresh))
    throw MapFileError(path + ": key 'free_thresh' (" + std::to_string(m.free_thresh) +
                       ") must be below 'occupied_thresh' (" + std::to_string(m.occupied_thresh) + ")");
  if (doc["mode"]) {
    const auto mode = required<std::string>(doc, path, "mode", "trinary, scale or raw");
    if (mode == "trinary")
      m.mode = MapMode::kTrinary;
    else if (mode == "scale")
      m.mode = MapMode::kScale;
    else if (mode == "raw")
      m.mode = MapMode::kRaw;
    else
      throw MapFileError(path + ": key 'mode' must be trinary, scale or raw (got '" + mode + "')");
  }
  return m;
}

OccupancyMap load_occupancy_map(const std::string& yaml_path, std::size_t max_cells) {
  OccupancyMap map;
  map.meta = load_map_yaml(yaml_path);
  GreyImage img;
  try {
    img = read_pgm(map.meta.image, max_cells);
  } catch (const MapFileError& e) {
    throw MapFileError(yaml_path + ": key 'image': " + e.what());
  }
  map.width = img.width;
  map.height = img.height;
  map.data.resize(img.pixels.size());
  const auto W = static_cast<std::size_t>(img.width);
  for (int row = 0; row < img.height; ++row) {
    for (int col = 0; col < img.width; ++col) {
      const std::uint8_t shade = img.pixels[static_cast<std::size_t>(row) * W + static_cast<std::size_t>(col)];
      std::int8_t value;
      if (map.meta.mode == MapMode::kRaw) {
        value = static_cast<std::int8_t>(shade);
      } else {
        const double occ = map.meta.negate ? shade / 255.0 : (255 - shade) / 255.0;
        if (occ > map.meta.occupied_thresh) {
          value = 100;
        } else if (occ < map.meta.free_thresh) {
          value = 0;
        } else if (map.meta.mode == MapMode::kTrinary) {
          value = -1;
        } else {
          const double ratio = (occ - map.meta.free_thresh) / (map.meta.occupied_thresh - map.meta.free_thresh);
          value = static_cast<std::int8_t>(1 + 98 * ratio);
        }
      }
      map.data[static_cast<std::size_t>(img.height - 1 - row) * W + static_cast<std::size_t>(col)] = value;
    }
  }
  return map;
}

planner_core::Costmap to_costmap(const OccupancyMap& map) {
  planner_core::Costmap c(map.width, map.height, map.meta.resolution, map.meta.origin[0], map.meta.origin[1]);
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    const std::int8_t v = map.data[i];
    c.cells[i] = planner_core::occupancy_to_cost(v);  // 100 → 254
  }
  return c;
}

planner_core::Costmap load_any_map(const std::string& path, std::size_t max_cells) {
  const auto ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return to_costmap(load_occupancy_map(path, max_cells));
  if (ext == ".map") return load_movingai_map(path, max_cells);
  throw MapFileError(path + ": unknown map format (expected a map_server .yaml or a Moving AI .map)");
}

}  // namespace alphanav::map_io
