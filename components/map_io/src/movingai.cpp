#include <fstream>
#include <sstream>

#include "alphanav/map_io/map_io.hpp"
#include "size_checks.hpp"

namespace alphanav::map_io {
namespace {

bool next_line(std::istream& in, std::string& line) {
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
  return true;
}

}  // namespace

planner_core::Costmap load_movingai_map(const std::string& path, std::size_t max_cells) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapFileError(path + ": cannot open Moving AI map");
  std::string line;
  int width = -1, height = -1, lineno = 0;
  while (next_line(in, line)) {
    ++lineno;
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "map") break;
    if (key == "type") continue;
    int v = 0;
    if (!(ss >> v) || v <= 0)
      throw MapFileError(path + ":" + std::to_string(lineno) + ": bad header line '" + line + "'");
    if (key == "height")
      height = v;
    else if (key == "width")
      width = v;
    else
      throw MapFileError(path + ":" + std::to_string(lineno) + ": unknown header key '" + key + "'");
  }
  if (width <= 0 || height <= 0) throw MapFileError(path + ": header lacks width/height before 'map'");
  const std::size_t n = detail::checked_cells(path, "Moving AI map", width, height, max_cells);
  // Every row holds `width` characters and all but the last a line end.
  detail::require_bytes(path, "Moving AI map", in, n + static_cast<std::size_t>(height) - 1,
                        std::to_string(width) + "x" + std::to_string(height));
  planner_core::Costmap map(width, height, 1.0);
  for (int y = 0; y < height; ++y) {
    ++lineno;
    if (!next_line(in, line))
      throw MapFileError(path + ": " + std::to_string(height) + " rows declared, file ends after " + std::to_string(y));
    if (static_cast<int>(line.size()) != width)
      throw MapFileError(path + ":" + std::to_string(lineno) + ": row has " + std::to_string(line.size()) +
                         " characters, width is " + std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      map.at({x, y}) = (c == '.' || c == 'G' || c == 'S') ? planner_core::cost::kFree : planner_core::cost::kLethal;
    }
  }
  return map;
}

std::vector<MovingAiScenario> load_movingai_scen(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapFileError(path + ": cannot open Moving AI scenario file");
  std::vector<MovingAiScenario> out;
  std::string line;
  int lineno = 0;
  while (next_line(in, line)) {
    ++lineno;
    if (line.empty() || line.rfind("version", 0) == 0) continue;
    std::istringstream ss(line);
    MovingAiScenario s;
    std::string map_name;
    int w, h;
    if (!(ss >> s.bucket >> map_name >> w >> h >> s.start.x >> s.start.y >> s.goal.x >> s.goal.y >> s.optimal))
      throw MapFileError(path + ":" + std::to_string(lineno) + ": expected 9 fields, got '" + line + "'");
    out.push_back(s);
  }
  return out;
}

}  // namespace alphanav::map_io
