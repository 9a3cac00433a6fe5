// The run picture (run.png), drawn with OpenCV: the true world, the costmap's
// lethal cells as seen, every plan (the last one bold), the driven
// trajectory, start and goal, where the obstacles dropped and where the plan
// was replanned; a title with the run summary, a legend and a 1 m scale bar.
// Pure drawing on grids and points in the map frame [m]; no DDS.
#pragma once

#include <string>
#include <vector>

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::components::run_picture {

struct Point {
  double x = 0, y = 0;  ///< [m] in the map frame
};

struct RunPicture {
  planner_core::Costmap world;         ///< the true world at the end (lethal = obstacle)
  planner_core::Costmap static_world;  ///< the world as the map file has it (what dropped is the difference)
  std::vector<Point> lethal_seen;      ///< centres of the costmap's lethal cells
  std::vector<std::vector<Point>> plans;
  std::vector<Point> track;          ///< driven (ground truth)
  std::vector<Point> replans;        ///< where the robot was when a replan was asked
  std::string title;                 ///< first line: what the run was
  std::vector<std::string> summary;  ///< lines under it (reached, time, requests by reason, ...)
};

/// Writes `picture` as a PNG at `path`. Throws std::runtime_error naming the path when it cannot.
void write_run_picture(const RunPicture& picture, const std::string& path);

}  // namespace alphanav::components::run_picture
