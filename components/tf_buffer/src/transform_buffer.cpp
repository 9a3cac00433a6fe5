#include "alphanav/tf_buffer/transform_buffer.hpp"

#include <cmath>

namespace alphanav::tf_buffer {

namespace {
std::string strip(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}
}  // namespace

std::optional<TransformBuffer::Source> TransformBuffer::set(const std::string& parent, const std::string& child,
                                                            const Eigen::Isometry3d& t, double stamp, bool is_static,
                                                            const Source& source) {
  static constexpr Source kUnknown{};
  std::lock_guard<std::mutex> lock(mutex_);
  auto& link = links_[strip(child)];
  std::optional<Source> conflict;
  if (!link.parent.empty()) {
    if (source != kUnknown && link.source != kUnknown && link.source != source && link.is_static == is_static &&
        (is_static || std::abs(stamp - link.stamp) <= kConflictWindow))
      conflict = link.source;
    if (!is_static && link.is_static) return conflict;  // /tf does not override /tf_static
    if (!is_static && stamp < link.stamp && link.parent == strip(parent)) return conflict;  // late, out of order
  }
  link = {strip(parent), t, stamp, is_static, source};
  return conflict;
}

TransformBuffer::SetReport TransformBuffer::set(const tf2_msgs::msg::TFMessage& message, bool is_static,
                                                const Source& source) {
  SetReport report;
  for (const auto& ts : message.transforms()) {
    const auto& tr = ts.transform().translation();
    const auto& r = ts.transform().rotation();
    const std::string parent = strip(ts.header().frame_id()), child = strip(ts.child_frame_id());
    const double norm = std::sqrt(r.x() * r.x() + r.y() * r.y() + r.z() * r.z() + r.w() * r.w());
    std::string why;
    if (parent.empty() || child.empty())
      why = "an empty frame name";
    else if (parent == child)
      why = "the frame is its own parent";
    else if (!std::isfinite(tr.x()) || !std::isfinite(tr.y()) || !std::isfinite(tr.z()))
      why = "a translation that is not finite";
    else if (!std::isfinite(r.x()) || !std::isfinite(r.y()) || !std::isfinite(r.z()) || !std::isfinite(r.w()))
      why = "a rotation that is not finite";
    else if (std::abs(norm - 1.0) > 0.01)
      why = "a quaternion that is not normalised (norm " + std::to_string(norm) + ")";
    if (!why.empty()) {
      if (report.rejected++ == 0)
        report.rejected_why = "transform '" + ts.header().frame_id() + "' -> '" + ts.child_frame_id() + "' has " + why;
      continue;
    }
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(tr.x(), tr.y(), tr.z()));
    t.rotate(Eigen::Quaterniond(r.w(), r.x(), r.y(), r.z()).normalized());
    if (const auto other =
            set(parent, child, t, ts.header().stamp().sec() + ts.header().stamp().nanosec() * 1e-9, is_static, source))
      report.conflicts.push_back({parent, child, *other});
  }
  return report;
}

bool TransformBuffer::has_frame(const std::string& frame) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string f = strip(frame);
  if (links_.count(f)) return true;
  for (const auto& [child, link] : links_)
    if (link.parent == f) return true;
  return false;
}

Eigen::Isometry3d TransformBuffer::to_root(const std::string& frame, std::string& root, double now,
                                           double max_age) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  std::string f = frame;
  for (std::size_t depth = 0; depth <= links_.size(); ++depth) {
    const auto it = links_.find(f);
    if (it == links_.end()) {
      root = f;
      return t;
    }
    const Link& l = it->second;
    if (!l.is_static && now - l.stamp > max_age)
      throw TransformError("transform " + l.parent + " -> " + f + " is " + std::to_string(now - l.stamp) +
                           " s old (tolerance " + std::to_string(max_age) + " s)");
    t = l.parent_T_child * t;
    f = l.parent;
  }
  throw TransformError("frame " + frame + " is part of a loop in the transform tree");
}

Eigen::Isometry3d TransformBuffer::lookup(const std::string& target, const std::string& source, double now,
                                          double max_age) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string t = strip(target), s = strip(source);
  if (t == s) return Eigen::Isometry3d::Identity();
  std::string root_t, root_s;
  const Eigen::Isometry3d rt = to_root(t, root_t, now, max_age);
  const Eigen::Isometry3d rs = to_root(s, root_s, now, max_age);
  if (root_t != root_s)
    throw TransformError("no transform from " + s + " to " + t + ": the chain does not connect (" + s + " leads to " +
                         root_s + ", " + t + " to " + root_t + ")");
  return rt.inverse() * rs;
}

}  // namespace alphanav::tf_buffer
