// The costmap_builder's parameters: one struct per concern, each declared in
// one place with its defaults (the struct's), ranges and description, as
// Nav2's ParameterHandler does. The layers' structs are costmap_2d's pure
// cores (they know nothing of the runtime); declaring them is the adapter's job.
//
// Keys follow Nav2's costmap: robot_radius, track_unknown_space and the grid
// at the top level, the layers' own parameters under their layer
// (obstacle_layer.max_range, inflation_layer.inflation_radius).
#pragma once

#include "alphanav/depth_filters/depth_filters.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/runtime/parameters.hpp"
#include "shared/camera_mount_params.hpp"

namespace alphanav::components {

inline costmap_2d::ObstacleParams declare_obstacle_layer_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  costmap_2d::ObstacleParams out;
  out.min_range = p.declare("min_range", out.min_range, describe("[m] nearer depth is ignored").range(0.0, 100.0));
  out.max_range = p.declare("max_range", out.max_range,
                            describe("[m] rays clear up to here, farther points do not mark").range(0.01, 100.0));
  out.min_obstacle_height = p.declare("min_obstacle_height", out.min_obstacle_height,
                                      describe("[m] above the floor; lower points are floor").range(-10.0, 10.0));
  out.max_obstacle_height = p.declare("max_obstacle_height", out.max_obstacle_height,
                                      describe("[m] higher points do not mark").range(-10.0, 10.0));
  out.window =
      p.declare("window", out.window, describe("[m] marking/clearing half-size around the robot").range(0.1, 100.0));
  out.pixel_stride = p.declare("pixel_stride", out.pixel_stride, describe("use every n-th pixel").range(1, 64));
  out.min_points = p.declare("min_points", out.min_points, describe("points in a cell to mark it").range(1, 1e4));
  out.mark_frames = p.declare("mark_frames", out.mark_frames,
                              describe("frames in a row that must mark a cell before it turns lethal").range(1, 255));
  out.clear_frames =
      p.declare("clear_frames", out.clear_frames,
                describe("frames in a row that must see through a cell before it turns free").range(1, 255));
  if (out.min_range >= out.max_range)
    throw p.invalid("min_range", "must be below " + p.key("max_range") + " (" + std::to_string(out.max_range) + ")");
  if (out.min_obstacle_height >= out.max_obstacle_height)
    throw p.invalid("min_obstacle_height", "must be below " + p.key("max_obstacle_height") + " (" +
                                               std::to_string(out.max_obstacle_height) + ")");
  return out;
}

/// `robot_radius` [m] is the inscribed radius (declared at the top level, as in Nav2).
inline costmap_2d::InflationParams declare_inflation_layer_params(const runtime::ParameterScope& p,
                                                                  double robot_radius) {
  using runtime::describe;
  costmap_2d::InflationParams out;
  out.inscribed_radius = robot_radius;
  out.inflation_radius = p.declare("inflation_radius", out.inflation_radius,
                                   describe("[m] how far from a lethal cell costs reach").range(0.0, 50.0));
  out.cost_scaling_factor = p.declare("cost_scaling_factor", out.cost_scaling_factor,
                                      describe("[1/m] how fast costs fall off with distance").range(1e-6, 1e3));
  if (out.inflation_radius < robot_radius)
    throw p.invalid("inflation_radius", "must be >= robot_radius (" + std::to_string(robot_radius) + ")");
  return out;
}

/// The layers: static + obstacles + inflation.
inline costmap_2d::LayersParams declare_layers_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  costmap_2d::LayersParams out;
  const double robot_radius = p.declare("robot_radius", out.inflation.inscribed_radius,
                                        describe("[m] the robot's inscribed radius").range(0.0, 10.0));
  out.track_unknown_space =
      p.declare("track_unknown_space", out.track_unknown_space, describe("unseen cells are unknown, not free"));
  out.static_match_distance = p.declare(
      "static_match_distance", out.static_match_distance,
      describe("[m] depth points this close to a static obstacle are that obstacle (0: off; at most robot_radius)")
          .range(0.0, 1.0));
  if (out.static_match_distance > robot_radius)
    throw p.invalid("static_match_distance", "must be <= robot_radius " + std::to_string(robot_radius) +
                                                 " (only cells the robot cannot enter anyway may be explained away)");
  out.obstacles = declare_obstacle_layer_params(p.scope("obstacle_layer"));
  out.inflation = declare_inflation_layer_params(p.scope("inflation_layer"), robot_radius);
  return out;
}

/// The depth filters, named as realsense-ros names librealsense's (all off by default, as it ships them).
inline depth_filters::FilterParams declare_depth_filter_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  depth_filters::FilterParams out;
  const auto d = p.scope("decimation_filter");
  out.decimation.enable = d.declare("enable", out.decimation.enable, describe("median of each n x n block"));
  out.decimation.filter_magnitude = static_cast<int>(d.declare<std::int64_t>(
      "filter_magnitude", out.decimation.filter_magnitude, describe("[px] block side n").range(2, 8)));
  const auto q = p.scope("disparity_filter");
  out.disparity.enable = q.declare("enable", out.disparity.enable,
                                   describe("spatial and temporal filters on disparity (1/32 px), not depth"));
  out.disparity.baseline =
      q.declare("baseline", out.disparity.baseline, describe("[m] stereo baseline (D435: 0.05)").range(0.001, 1.0));
  const auto s = p.scope("spatial_filter");
  out.spatial.enable = s.declare("enable", out.spatial.enable, describe("edge-preserving smoothing"));
  out.spatial.filter_magnitude = static_cast<int>(
      s.declare<std::int64_t>("filter_magnitude", out.spatial.filter_magnitude, describe("passes").range(1, 5)));
  out.spatial.filter_smooth_alpha = s.declare("filter_smooth_alpha", out.spatial.filter_smooth_alpha,
                                              describe("weight of the pixel itself").range(0.25, 1.0));
  out.spatial.filter_smooth_delta = static_cast<int>(s.declare<std::int64_t>(
      "filter_smooth_delta", out.spatial.filter_smooth_delta,
      describe("[depth units; 1/32 px with disparity_filter] a larger step is an edge").range(1, 50)));
  out.spatial.holes_fill = static_cast<int>(
      s.declare<std::int64_t>("holes_fill", out.spatial.holes_fill,
                              describe("[px] holes this wide filled from the left (0: none)").range(0, 16)));
  const auto t = p.scope("temporal_filter");
  out.temporal.enable = t.declare("enable", out.temporal.enable, describe("smoothing and persistence over frames"));
  out.temporal.filter_smooth_alpha = t.declare("filter_smooth_alpha", out.temporal.filter_smooth_alpha,
                                               describe("weight of the new frame").range(0.0, 1.0));
  out.temporal.filter_smooth_delta = static_cast<int>(t.declare<std::int64_t>(
      "filter_smooth_delta", out.temporal.filter_smooth_delta,
      describe("[depth units; 1/32 px with disparity_filter] a larger change is not smoothed").range(1, 100)));
  out.temporal.holes_fill = static_cast<int>(t.declare<std::int64_t>(
      "holes_fill", out.temporal.holes_fill,
      describe("persistence: a missing pixel keeps its last value if valid in this many of the last 8 frames (0: off)")
          .range(0, 8)));
  const auto k = p.scope("speckle_filter");
  out.speckle.enable = k.declare("enable", out.speckle.enable, describe("remove small blobs"));
  out.speckle.max_size = static_cast<int>(k.declare<std::int64_t>(
      "max_size", out.speckle.max_size,
      describe("[px] blobs of at most this many pixels go (cv::filterSpeckles)").range(1, 100000)));
  out.speckle.max_diff = static_cast<int>(k.declare<std::int64_t>(
      "max_diff", out.speckle.max_diff, describe("[depth units] neighbours within this are one blob").range(1, 10000)));
  return out;
}

/// Every parameter of the costmap_builder node.
struct CostmapBuilderParams {
  std::string global_frame = "map";
  std::string robot_base_frame = "base_link";
  std::string depth_topic = "/camera/camera/depth/image_rect_raw";
  std::string camera_info_topic = "/camera/camera/depth/camera_info";
  std::string depth_qos = "sensor_data";  ///< runtime::QoS::from_name
  double depth_scale = 0.001;             ///< [m] per unit of 16UC1 depth
  std::string depth_transport =
      "raw";  ///< image_transport's: "raw" (Image) or "compressedDepth" (<depth_topic>/compressedDepth)
  depth_filters::FilterParams filters;
  double max_camera_motion =
      0.01;  ///< [m] the temporal filter starts over after a larger camera motion (rotation over 1 m)
  bool camera_from_tf = false;  ///< mount from /tf_static instead of camera_mount
  CameraMountParams camera_mount;
  std::string pose_source = "tf";  ///< "tf" or "odom"
  std::string odom_topic = "odom";
  double transform_tolerance = 0.5;  ///< [s] max pose age vs the image
  bool use_static_map = true;
  std::string map_topic = "map";
  // The grid without a static map.
  double width = 10.0, height = 10.0;                       ///< [m]
  double resolution = 0.05;                                 ///< [m/cell]
  double origin_x = -5.0, origin_y = -5.0;                  ///< [m] the grid's lower-left corner in global_frame
  std::size_t max_map_cells = map_io::kDefaultMaxMapCells;  ///< [cells] bigger grids are refused before allocating
  costmap_2d::LayersParams layers;
  double publish_frequency = 1.0;  ///< [Hz]
  double depth_timeout = 0.0;      ///< [s] 0: off
  std::string costmap_topic = "costmap";
  /// Nav2's always_send_full_costmap: true, every publish is the whole map
  /// (costmap and costmap_raw); false, whole only when the map is new, its
  /// geometry changed or a reader of it joined, else the window that changed
  /// since the last publish on <costmap_topic>_updates and <costmap_topic>_raw_updates.
  bool always_send_full_costmap = true;
};

/// Keys that moved when the layers' parameters went under their layer:
/// values given under them are errors naming the new key. Drop once no
/// params file uses them.
inline void reject_old_costmap_builder_keys(const runtime::ParameterScope& p) {
  for (const char* k : {"min_range", "max_range", "min_obstacle_height", "max_obstacle_height", "window",
                        "pixel_stride", "min_points", "mark_frames", "clear_frames"})
    p.renamed(k, "obstacle_layer." + std::string(k));
  for (const char* k : {"inflation_radius", "cost_scaling_factor"}) p.renamed(k, "inflation_layer." + std::string(k));
}

inline CostmapBuilderParams declare_costmap_builder_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  reject_old_costmap_builder_keys(p);
  CostmapBuilderParams out;
  out.global_frame = p.declare("global_frame", out.global_frame, describe("frame of the costmap"));
  out.robot_base_frame = p.declare("robot_base_frame", out.robot_base_frame, describe("the robot's base frame"));
  out.depth_topic = p.declare("depth_topic", out.depth_topic, describe("sensor_msgs/Image, 16UC1 or 32FC1"));
  out.camera_info_topic = p.declare("camera_info_topic", out.camera_info_topic, describe("sensor_msgs/CameraInfo"));
  out.depth_qos = p.declare("depth_qos", out.depth_qos,
                            describe("QoS of the depth subscription (best effort matches any camera)")
                                .choices({"sensor_data", "default", "realsense_default"}));
  out.depth_scale =
      p.declare("depth_scale", out.depth_scale, describe("metres per unit of 16UC1 depth").range(1e-6, 1.0));
  out.camera_from_tf =
      p.declare("camera_from_tf", out.camera_from_tf, describe("camera mount from /tf_static instead of camera_mount"));
  out.camera_mount = declare_camera_mount_params(p.scope("camera_mount"));
  out.depth_transport = p.declare<std::string>(
      "depth_transport", out.depth_transport,
      describe("raw: sensor_msgs/Image on depth_topic; compressedDepth: sensor_msgs/CompressedImage on "
               "<depth_topic>/compressedDepth (image_transport's compressed_depth)")
          .choices({"raw", "compressedDepth"}));
  out.filters = declare_depth_filter_params(p);
  out.filters.disparity.depth_scale = out.depth_scale;
  out.max_camera_motion =
      p.declare("temporal_filter.max_camera_motion", out.max_camera_motion,
                describe("[m] the temporal filter starts over when the camera moved more between two "
                         "frames (its rotation counted over a 1 m lever): it holds for a still camera")
                    .range(0.0, 10.0));
  out.pose_source = p.declare("pose_source", out.pose_source,
                              describe("robot pose from /tf or an Odometry topic").choices({"tf", "odom"}));
  out.odom_topic = p.declare("odom_topic", out.odom_topic, describe("nav_msgs/Odometry, with pose_source odom"));
  out.transform_tolerance = p.declare("transform_tolerance", out.transform_tolerance,
                                      describe("max pose age vs the image [s]").range(0.0, 60.0));
  out.use_static_map =
      p.declare("use_static_map", out.use_static_map, describe("static layer from the latched map topic"));
  out.map_topic = p.declare("map_topic", out.map_topic, describe("nav_msgs/OccupancyGrid, latched"));
  out.width = p.declare("width", out.width, describe("costmap size without a static map [m]").range(0.1, 1e4));
  out.height = p.declare("height", out.height, describe("[m]").range(0.1, 1e4));
  out.resolution = p.declare("resolution", out.resolution, describe("[m/cell]").range(0.005, 10.0));
  out.origin_x = p.declare("origin_x", out.origin_x, describe("[m]"));
  out.origin_y = p.declare("origin_y", out.origin_y, describe("[m]"));
  out.layers = declare_layers_params(p);
  out.publish_frequency = p.declare("publish_frequency", out.publish_frequency, describe("[Hz]").range(0.01, 100.0));
  out.depth_timeout = p.declare(
      "depth_timeout", out.depth_timeout,
      describe("no usable depth for this long: stop refreshing the costmap so planners see it stale [s] (0: off)")
          .range(0.0, 1e4));
  out.costmap_topic = p.declare("costmap_topic", out.costmap_topic,
                                describe("nav_msgs/OccupancyGrid, latched (and nav2_msgs/Costmap on <topic>_raw)"));
  out.always_send_full_costmap =
      p.declare("always_send_full_costmap", out.always_send_full_costmap,
                describe("every publish the whole map; false: the changed window on <topic>_updates and "
                         "<topic>_raw_updates"));
  out.max_map_cells = static_cast<std::size_t>(p.declare<std::int64_t>(
      "max_map_cells", static_cast<std::int64_t>(out.max_map_cells),
      describe("[cells] refuse a bigger grid (width x height / resolution^2)").range(1.0, 4e9)));
  // Checked before anything is allocated: width 1e4 at 0.005 m/cell asked for 4e12 cells (std::bad_alloc).
  const double cells =
      std::round(out.width / out.resolution) * std::round(out.height / out.resolution);  // as allocated
  if (!out.use_static_map && cells > static_cast<double>(out.max_map_cells)) {
    std::ostringstream why;
    why << "and height " << out.height << " m at resolution " << out.resolution << " m/cell make " << cells
        << " cells, more than max_map_cells " << out.max_map_cells;
    throw p.invalid("width", why.str());
  }
  return out;
}

}  // namespace alphanav::components
