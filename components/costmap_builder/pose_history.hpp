// The robot's recent poses (global frame → robot base, REP-105) by stamp, so
// that each depth frame is placed with the pose of the moment it was taken and
// not with the newest one. Depth frames are big and reach the costmap builder
// late while /tf keeps flowing (on a loaded CPU, hundreds of milliseconds late):
// projected with the newest pose, a frame shifts and turns every wall it saw by
// the motion made since, and each smeared cell changes the costmap (and turns
// a reuse into a replan). As tf2's buffer: interpolated between the two samples
// around the stamp (translation linear, rotation slerp), kept for `cache` [s]
// (tf2's default: 10 s). Pure: no DDS, no clock.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <deque>

namespace alphanav::components {

class PoseHistory {
 public:
  enum class Lookup {
    kOk,
    kEmpty,   ///< no pose yet
    kTooOld,  ///< the stamp is before the oldest kept pose
    kTooNew,  ///< the stamp is more than max_ahead past the newest pose
  };

  /// `cache` [s]: how far back poses are kept, counted from the newest.
  explicit PoseHistory(double cache = 10.0) : cache_(cache) {}

  /// The pose at `stamp` [s]. A stamp before the newest is out of order and
  /// ignored, unless it is more than `kRestart` before it: then the clock
  /// started again (a /clock source restarted) and so does the history.
  void add(double stamp, const Eigen::Isometry3d& pose) {
    if (!samples_.empty() && stamp <= samples_.back().stamp) {
      if (stamp == samples_.back().stamp) samples_.back().pose = pose;
      if (samples_.back().stamp - stamp <= kRestart) return;
      samples_.clear();
    }
    samples_.push_back({stamp, pose});
    while (samples_.front().stamp < stamp - cache_) samples_.pop_front();
  }

  /// The pose at `stamp` [s] into `pose`: interpolated between the samples
  /// around it, the newest one if `stamp` is at most `max_ahead` [s] after it
  /// (the newest pose held, as a lookup without history would), else not found.
  Lookup at(double stamp, double max_ahead, Eigen::Isometry3d& pose) const {
    if (samples_.empty()) return Lookup::kEmpty;
    const Sample& newest = samples_.back();
    if (stamp >= newest.stamp) {
      if (stamp - newest.stamp > max_ahead) return Lookup::kTooNew;
      pose = newest.pose;
      return Lookup::kOk;
    }
    if (stamp < samples_.front().stamp) return Lookup::kTooOld;
    // The first sample after the stamp (not the front: stamp >= its); its predecessor is at or before it.
    const auto after = std::upper_bound(samples_.begin(), samples_.end(), stamp,
                                        [](double t, const Sample& x) { return t < x.stamp; });
    const Sample &a = *(after - 1), &b = *after;
    const double s = (stamp - a.stamp) / (b.stamp - a.stamp);
    const Eigen::Quaterniond qa(a.pose.rotation()), qb(b.pose.rotation());
    pose = Eigen::Isometry3d::Identity();
    pose.translate((1 - s) * a.pose.translation() + s * b.pose.translation());
    pose.rotate(qa.slerp(s, qb));
    return Lookup::kOk;
  }

  double oldest() const { return samples_.empty() ? 0.0 : samples_.front().stamp; }  ///< [s]
  double newest() const { return samples_.empty() ? 0.0 : samples_.back().stamp; }   ///< [s]
  std::size_t size() const { return samples_.size(); }

 private:
  static constexpr double kRestart = 1.0;  // [s] a step back this large is a new clock, not reordering
  struct Sample {
    double stamp;
    Eigen::Isometry3d pose;
  };
  double cache_;
  std::deque<Sample> samples_;
};

}  // namespace alphanav::components
