// A small tf2-style buffer: the latest transform of every child frame (from
// /tf, or static from /tf_static), chained to answer "where is frame B in
// frame A". No interpolation: each frame keeps its newest transform, and a
// lookup fails when one in the chain is older than the tolerance allows.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <tf2_msgs/msg/TFMessage.h>

namespace alphanav::tf_buffer {

class TransformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TransformBuffer {
 public:
  /// Who sent a transform (the DDS writer's GID); all zero: not known.
  using Source = std::array<std::uint8_t, 16>;
  /// Two sources are in conflict over a frame when both set it within this
  /// span [s] of each other: two simulators or localizers on one domain.
  static constexpr double kConflictWindow = 2.0;

  /// What set(message) did besides storing.
  struct SetReport {
    std::size_t rejected = 0;  ///< transforms not used
    std::string rejected_why;  ///< the first of them: which frames and why
    struct Conflict {
      std::string parent, child;
      Source other;  ///< the other source that sets child
    };
    std::vector<Conflict> conflicts;  ///< frames another source set within kConflictWindow
  };

  /// parent_T_child at `stamp` [s]. Static transforms never go stale; an
  /// older transform arriving after a newer one (out of order) is ignored.
  /// Returns the other source when `source` is known and another one set
  /// this frame within kConflictWindow.
  std::optional<Source> set(const std::string& parent, const std::string& child,
                            const Eigen::Isometry3d& parent_T_child, double stamp, bool is_static,
                            const Source& source = {});
  /// Every transform of a tf2_msgs/TFMessage, as tf2 takes them: one with an
  /// empty frame name, a frame made its own parent, a NaN or infinite value
  /// or a quaternion that is not normalised (tf2's 0.01 margin on its norm)
  /// is rejected, and the report says which and why.
  SetReport set(const tf2_msgs::msg::TFMessage& message, bool is_static, const Source& source = {});

  /// target_T_source; every non-static link must be newer than now − max_age
  /// [s]. Throws TransformError naming the frames and what is missing/stale.
  Eigen::Isometry3d lookup(const std::string& target, const std::string& source, double now, double max_age) const;
  bool has_frame(const std::string& frame) const;

 private:
  struct Link {
    std::string parent;
    Eigen::Isometry3d parent_T_child;
    double stamp;
    bool is_static;
    Source source{};
  };
  // root_T_frame for `frame`, walking up; fills the root's name.
  Eigen::Isometry3d to_root(const std::string& frame, std::string& root, double now, double max_age) const;
  mutable std::mutex mutex_;
  std::map<std::string, Link> links_;  // by child frame
};

}  // namespace alphanav::tf_buffer
