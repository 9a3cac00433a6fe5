#include "alphanav/map_io/scenarios.hpp"

#include <fstream>
#include <sstream>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::map_io {
namespace {

template <class F>
void each_row(const std::string& path, F&& f) {
  std::ifstream in(path);
  if (!in) throw MapFileError(path + ": cannot open scenario file");
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    if (!f(ss)) throw MapFileError(path + ":" + std::to_string(lineno) + ": malformed row '" + line + "'");
  }
}

}  // namespace

std::vector<PlanPair> load_plan_pairs(const std::string& path, int height) {
  std::vector<PlanPair> out;
  each_row(path, [&](std::istringstream& ss) {
    PlanPair p;
    if (!(ss >> p.id >> p.start.x >> p.start.y >> p.goal.x >> p.goal.y)) return false;
    p.start.y = height - 1 - p.start.y;
    p.goal.y = height - 1 - p.goal.y;
    out.push_back(p);
    return true;
  });
  return out;
}

std::vector<ReplanEvent> load_replan_events(const std::string& path, int height) {
  std::vector<ReplanEvent> out;
  each_row(path, [&](std::istringstream& ss) {
    ReplanEvent e;
    int ox0, oy0, ox1, oy1;
    if (!(ss >> e.id >> e.start.x >> e.start.y >> e.goal.x >> e.goal.y >> e.ev >> e.robot.x >> e.robot.y >> ox0 >>
          oy0 >> ox1 >> oy1 >> e.changed_cells >> e.opt_cost_before >> e.opt_cost_after >> e.gdiff_cells >>
          e.gdiff_cells_in_focus >> e.astar_exp_after))
      return false;
    for (auto* c : {&e.start, &e.goal, &e.robot}) c->y = height - 1 - c->y;
    e.obstacle = {ox0, height - 1 - oy1, ox1, height - 1 - oy0};
    out.push_back(e);
    return true;
  });
  return out;
}

}  // namespace alphanav::map_io
