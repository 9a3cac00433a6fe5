#include "run_picture.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::components::run_picture {
namespace {

namespace cost = planner_core::cost;

// BGR, as OpenCV draws.
const cv::Scalar kFree(255, 255, 255), kWall(70, 70, 70), kDropped(200, 0, 200), kSeen(20, 140, 240),
    kPlan(230, 180, 120), kLastPlan(200, 90, 30), kTrack(30, 30, 220), kStart(40, 160, 40), kGoal(0, 110, 0),
    kReplan(0, 215, 255), kText(30, 30, 30), kPanel(245, 245, 245);
constexpr int kTitleHeight = 70, kLegendWidth = 250, kMargin = 16, kMapPixels = 640;

struct View {
  const planner_core::Costmap* map;
  double px_per_m;
  int x0, y0;  // the map's top-left pixel
  cv::Point to_px(Point p) const {
    const double u = (p.x - map->origin_x) * px_per_m;
    const double v = (map->origin_y + map->height * map->resolution - p.y) * px_per_m;  // +y up (REP-103)
    return {x0 + static_cast<int>(std::lround(u)), y0 + static_cast<int>(std::lround(v))};
  }
};

void polyline(cv::Mat& img, const View& view, const std::vector<Point>& pts, const cv::Scalar& c, int width) {
  std::vector<cv::Point> px;
  px.reserve(pts.size());
  for (const auto& p : pts) px.push_back(view.to_px(p));
  if (px.size() >= 2) cv::polylines(img, px, false, c, width, cv::LINE_AA);
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, int thick = 1) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kText, thick, cv::LINE_AA);
}

}  // namespace

void write_run_picture(const RunPicture& in, const std::string& path) {
  const auto& w = in.world;
  if (w.width <= 0 || w.height <= 0) throw std::runtime_error(path + ": no world to draw");
  const double width_m = w.width * w.resolution, height_m = w.height * w.resolution;
  const double px_per_m = kMapPixels / std::max(width_m, height_m);
  const int map_w = static_cast<int>(std::lround(width_m * px_per_m)),
            map_h = static_cast<int>(std::lround(height_m * px_per_m));
  cv::Mat img(kTitleHeight + map_h + 2 * kMargin + 30, map_w + 2 * kMargin + kLegendWidth, CV_8UC3, kPanel);
  const View view{&w, px_per_m, kMargin, kTitleHeight + kMargin};

  // The world: free, walls, dropped obstacles (in the world, not in its map file).
  const bool can_diff = w.same_geometry(in.static_world);
  const int cell_px = std::max(1, static_cast<int>(std::ceil(w.resolution * px_per_m)));
  cv::rectangle(img, {view.x0, view.y0, map_w, map_h}, kFree, cv::FILLED);
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(w.width) + static_cast<std::size_t>(x);
      if (w.cells[i] != cost::kLethal) continue;
      const bool dropped = can_diff && in.static_world.cells[i] != cost::kLethal;
      const cv::Point tl = view.to_px({w.origin_x + x * w.resolution, w.origin_y + (y + 1) * w.resolution});
      cv::rectangle(img, {tl.x, tl.y, cell_px, cell_px}, dropped ? kDropped : kWall, cv::FILLED);
    }
  // The costmap's lethal cells as seen: a dot in each, over the world (so a miss and a false one both show).
  for (const auto& p : in.lethal_seen)
    cv::circle(img, view.to_px(p), std::max(2, cell_px / 3), kSeen, cv::FILLED, cv::LINE_AA);
  for (std::size_t i = 0; i + 1 < in.plans.size(); ++i) polyline(img, view, in.plans[i], kPlan, 1);
  if (!in.plans.empty()) polyline(img, view, in.plans.back(), kLastPlan, 3);
  polyline(img, view, in.track, kTrack, 3);
  for (const auto& p : in.replans) {
    const cv::Point c = view.to_px(p);
    const std::vector<cv::Point> diamond = {{c.x, c.y - 7}, {c.x + 7, c.y}, {c.x, c.y + 7}, {c.x - 7, c.y}};
    cv::fillConvexPoly(img, diamond, kReplan, cv::LINE_AA);
    cv::polylines(img, diamond, true, kText, 1, cv::LINE_AA);
  }
  if (!in.track.empty()) cv::circle(img, view.to_px(in.track.front()), 9, kStart, cv::FILLED, cv::LINE_AA);
  if (!in.plans.empty() && !in.plans.back().empty()) {
    const cv::Point g = view.to_px(in.plans.back().back());
    cv::drawMarker(img, g, kGoal, cv::MARKER_TILTED_CROSS, 20, 4, cv::LINE_AA);
  }
  cv::rectangle(img, {view.x0, view.y0, map_w, map_h}, kText, 1);

  // Title and summary.
  text(img, in.title, {kMargin, 28}, 0.7, 2);
  for (std::size_t i = 0; i < in.summary.size() && i < 2; ++i)
    text(img, in.summary[i], {kMargin, 50 + static_cast<int>(i) * 18}, 0.45);
  // The scale bar: 1 m under the map.
  const int bar = static_cast<int>(std::lround(px_per_m));
  const int by = view.y0 + map_h + 18;
  cv::line(img, {view.x0, by}, {view.x0 + bar, by}, kText, 3);
  cv::line(img, {view.x0, by - 5}, {view.x0, by + 5}, kText, 2);
  cv::line(img, {view.x0 + bar, by - 5}, {view.x0 + bar, by + 5}, kText, 2);
  text(img, "1 m", {view.x0 + bar + 8, by + 5}, 0.5);
  // The legend.
  const int lx = view.x0 + map_w + 24;
  int ly = view.y0 + 10;
  auto entry = [&](const std::string& name, auto&& swatch) {
    swatch(cv::Point(lx + 12, ly));
    text(img, name, {lx + 32, ly + 5}, 0.5);
    ly += 28;
  };
  auto box = [&](const cv::Scalar& c) {
    return [&, c](cv::Point p) { cv::rectangle(img, {p.x - 9, p.y - 8, 18, 16}, c, cv::FILLED); };
  };
  auto line = [&](const cv::Scalar& c, int width) {
    return [&, c, width](cv::Point p) { cv::line(img, {p.x - 10, p.y}, {p.x + 10, p.y}, c, width, cv::LINE_AA); };
  };
  entry("wall (map file)", box(kWall));
  entry("dropped obstacle", box(kDropped));
  entry("costmap: lethal", [&](cv::Point p) { cv::circle(img, p, 5, kSeen, cv::FILLED, cv::LINE_AA); });
  entry("plans", line(kPlan, 1));
  entry("last plan", line(kLastPlan, 3));
  entry("driven (truth)", line(kTrack, 3));
  entry("replan asked here", [&](cv::Point p) {
    const std::vector<cv::Point> d = {{p.x, p.y - 7}, {p.x + 7, p.y}, {p.x, p.y + 7}, {p.x - 7, p.y}};
    cv::fillConvexPoly(img, d, kReplan, cv::LINE_AA);
  });
  entry("start", [&](cv::Point p) { cv::circle(img, p, 8, kStart, cv::FILLED, cv::LINE_AA); });
  entry("goal", [&](cv::Point p) { cv::drawMarker(img, p, kGoal, cv::MARKER_TILTED_CROSS, 18, 4, cv::LINE_AA); });
  ly += 10;
  for (std::size_t i = 2; i < in.summary.size(); ++i) {
    text(img, in.summary[i], {lx, ly}, 0.42);
    ly += 18;
  }
  // OpenCV draws BGR; the PNG goes through map_io (libpng), RGB.
  map_io::RgbImage out{img.cols, img.rows,
                       std::vector<std::uint8_t>(static_cast<std::size_t>(img.cols * img.rows) * 3)};
  cv::Mat rgb(img.rows, img.cols, CV_8UC3, out.rgb.data());
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  try {
    map_io::write_png(path, out);
  } catch (const map_io::MapFileError& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace alphanav::components::run_picture
