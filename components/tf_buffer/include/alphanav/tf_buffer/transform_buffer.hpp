// A small tf2-style buffer: the latest transform of every child frame (from
// /tf, or static from /tf_static), chained to answer "where is frame B in
// frame A". No interpolation: each frame keeps its newest transform, and a
// lookup fails when one in the chain is older than the tolerance allows.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include <tf2_msgs/msg/TFMessage.h>

namespace alphanav::tf_buffer {

class TransformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TransformBuffer {
 public:
  /// parent_T_child at `stamp` [s]. Static transforms never go stale; an
  /// older transform arriving after a newer one (out of order) is ignored.
  void set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& parent_T_child, double stamp,
           bool is_static);
  /// Every transform of a tf2_msgs/TFMessage; returns how many were rejected
  /// (empty frame names, NaN values, a frame made its own parent).
  std::size_t set(const tf2_msgs::msg::TFMessage& message, bool is_static);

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
  };
  // root_T_frame for `frame`, walking up; fills the root's name.
  Eigen::Isometry3d to_root(const std::string& frame, std::string& root, double now, double max_age) const;
  mutable std::mutex mutex_;
  std::map<std::string, Link> links_;  // by child frame
};

}  // namespace alphanav::tf_buffer
