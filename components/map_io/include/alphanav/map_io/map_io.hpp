// Map files: nav2_map_server's YAML + PGM (trinary, scale and raw modes, negate,
// thresholds, origin) and Moving AI `.map` / `.scen`. Every error names the
// file and, where there is one, the key or line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::map_io {

class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file's header may claim more than it holds: every reader checks the claimed size
/// against this cap [cells] and against the bytes the file has, before allocating.
/// 64 Mi cells is a 410 m square at 5 cm (64 MiB of costs).
constexpr std::size_t kDefaultMaxMapCells = std::size_t{64} << 20;

/// An 8-bit grey image, row 0 = top.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
};
/// Reads binary (P5) or ASCII (P2) PGM; 16-bit images are scaled to 8 bits.
GreyImage read_pgm(const std::string& path, std::size_t max_cells = kDefaultMaxMapCells);
void write_pgm(const std::string& path, const GreyImage& image);

enum class MapMode { kTrinary, kScale, kRaw };

struct MapMetadata {
  std::string image;             ///< resolved path of the image
  double resolution = 0.0;       ///< [m/cell]
  double origin[3] = {0, 0, 0};  ///< [m, m, rad] of the lower-left pixel's corner
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

/// Parses a map_server YAML (relative `image` resolved against its folder).
MapMetadata load_map_yaml(const std::string& path);

/// A map as nav_msgs/OccupancyGrid data (values −1, 0..100), row 0 = bottom
/// (the ROS convention: my = H − 1 − image row).
struct OccupancyMap {
  MapMetadata meta;
  int width = 0, height = 0;
  std::vector<std::int8_t> data;
};
/// Loads YAML + image exactly as nav2_map_server's loadMapFromYaml does.
OccupancyMap load_occupancy_map(const std::string& yaml_path, std::size_t max_cells = kDefaultMaxMapCells);

/// The static layer's costmap of an occupancy map (−1 → 255, 100 → 254,
/// else round(v·254/100); in trinary mode just 0/254/255).
planner_core::Costmap to_costmap(const OccupancyMap& map);

/// A Moving AI map: '.', 'G' and 'S' free (0), everything else lethal (254).
/// Cell (x, y) is column x, row y from the top (the .scen convention), so
/// here the costmap's row y is the file's line y. Accepts LF and CRLF.
planner_core::Costmap load_movingai_map(const std::string& path, std::size_t max_cells = kDefaultMaxMapCells);

struct MovingAiScenario {
  int bucket = 0;
  planner_core::Cell start, goal;
  double optimal = 0.0;  ///< [cells]
};
std::vector<MovingAiScenario> load_movingai_scen(const std::string& path);

/// Loads either a map_server `.yaml` or a Moving AI `.map` as a costmap.
planner_core::Costmap load_any_map(const std::string& path, std::size_t max_cells = kDefaultMaxMapCells);

}  // namespace alphanav::map_io

namespace alphanav::map_io {

/// An 8-bit RGB image, row 0 = top.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes per pixel
};
void write_png(const std::string& path, const RgbImage& image);

/// Draws a costmap (free white → cost grey → lethal black, unknown blue-grey)
/// with the map frame's y up, and `path` in red over it.
RgbImage render_costmap(const planner_core::Costmap& map, const std::vector<planner_core::Cell>& path);

}  // namespace alphanav::map_io

namespace alphanav::map_io {

/// A 16-bit single-channel image (depth in sensor units), row 0 = top.
struct Depth16Image {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;
  int file_bit_depth = 16;  ///< as stored: 16, or 1-8 for a greyscale PNG that was widened (not depth in mm)
};
/// Reads a 16-bit greyscale PNG (8-bit greyscale is widened); errors name the file.
Depth16Image read_png16(const std::string& path, std::size_t max_pixels = kDefaultMaxMapCells);
void write_png16(const std::string& path, const Depth16Image& image);
/// The same from and to bytes in memory (compressedDepth's PNG); `what` names
/// the bytes in errors. `level`: zlib's 0..9.
Depth16Image decode_png16(const std::uint8_t* data, std::size_t size, const std::string& what,
                          std::size_t max_pixels = kDefaultMaxMapCells);
std::vector<std::uint8_t> encode_png16(const Depth16Image& image, int level = 1);

/// A camera calibration in ROS's camera_info YAML format (camera_calibration_parsers).
struct CameraCalibration {
  std::string camera_name;
  int width = 0, height = 0;
  std::string distortion_model = "plumb_bob";
  std::vector<double> k, d, r, p;  ///< 9, n, 9, 12
};
CameraCalibration load_camera_info_yaml(const std::string& path);

}  // namespace alphanav::map_io
