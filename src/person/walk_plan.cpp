#include "bala/person/walk_plan.h"

#include <algorithm>
#include <cmath>

namespace bala {
namespace person {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

namespace {
constexpr double kMinMove = 0.02;  // m; shorter walks only turn
}

WalkPlan WalkPlan::plan(const FloorMap& map, const Eigen::Vector2d& from, double yaw_from, const Eigen::Vector2d& to,
                        std::optional<double> yaw_to, const WalkLimits& limits) {
  WalkPlan w;
  w.lookahead_ = limits.lookahead;
  w.accel_ = limits.accel;
  w.yaw_from_ = yaw_from;
  if ((to - from).norm() >= kMinMove) {
    const FloorPath fp = planFloorPath(map, from, to);
    w.found_ = fp.found;
    w.path_ = fp.points;
  } else {
    w.path_ = {from, from};
  }
  w.cumulative_.assign(w.path_.size(), 0.0);
  for (size_t i = 1; i < w.path_.size(); ++i)
    w.cumulative_[i] = w.cumulative_[i - 1] + (w.path_[i] - w.path_[i - 1]).norm();
  w.length_ = w.cumulative_.back();
  if (w.length_ >= kMinMove && w.length_ < limits.shuffle_distance && w.path_.size() == 2) {
    // A step: minimum-jerk translation (peak speed 1.875 L / T) while the heading blends.
    w.shuffle_ = true;
    w.yaw_path_start_ = yaw_from;
    w.yaw_to_ = yaw_to ? *yaw_to : yaw_from;
    w.yaw_path_end_ = w.yaw_to_;
    const double turn = std::abs(wrapAngle(w.yaw_to_ - yaw_from));
    w.move_ = std::max({1.875 * w.length_ / (limits.shuffle_speed * limits.speed), turn / limits.turn_speed, 0.4});
    return w;
  }
  if (w.length_ >= kMinMove) {
    w.yaw_path_start_ = w.headingAt(0.0);
    w.yaw_path_end_ = w.headingAt(w.length_);
    w.turn_in_ = std::abs(wrapAngle(w.yaw_path_start_ - yaw_from)) / limits.turn_speed;
    // Trapezoid (or triangle for short walks).
    const double v = limits.speed;
    if (w.length_ >= v * v / limits.accel) {
      w.v_peak_ = v;
      w.t_accel_ = v / limits.accel;
      w.move_ = 2.0 * w.t_accel_ + (w.length_ - v * v / limits.accel) / v;
    } else {
      w.v_peak_ = std::sqrt(w.length_ * limits.accel);
      w.t_accel_ = w.v_peak_ / limits.accel;
      w.move_ = 2.0 * w.t_accel_;
    }
  } else {
    w.length_ = 0.0;
    w.yaw_path_start_ = w.yaw_path_end_ = yaw_from;
  }
  w.yaw_to_ = yaw_to ? *yaw_to : w.yaw_path_end_;
  w.turn_out_ = std::abs(wrapAngle(w.yaw_to_ - w.yaw_path_end_)) / limits.turn_speed;
  return w;
}

Eigen::Vector2d WalkPlan::pointAt(double s) const {
  s = std::clamp(s, 0.0, length_);
  for (size_t i = 1; i < path_.size(); ++i) {
    if (s <= cumulative_[i] || i + 1 == path_.size()) {
      const double seg = cumulative_[i] - cumulative_[i - 1];
      const double u = seg > 1e-12 ? (s - cumulative_[i - 1]) / seg : 1.0;
      return path_[i - 1] + (path_[i] - path_[i - 1]) * std::clamp(u, 0.0, 1.0);
    }
  }
  return path_.back();
}

double WalkPlan::headingAt(double s) const {
  // The chord of length `lookahead` that ends a lookahead ahead of s: continuous in s.
  const double end = std::min(s + lookahead_, length_);
  const double begin = std::max(0.0, end - lookahead_);
  const Eigen::Vector2d d = pointAt(end) - pointAt(begin);
  return std::atan2(d.y(), d.x());
}

double WalkPlan::distanceAt(double t, double* speed) const {
  const double a = accel_;
  if (t <= 0.0) {
    *speed = 0.0;
    return 0.0;
  }
  if (t >= move_) {
    *speed = 0.0;
    return length_;
  }
  const double cruise = move_ - 2.0 * t_accel_;
  if (t < t_accel_) {
    *speed = a * t;
    return 0.5 * a * t * t;
  }
  const double s_accel = 0.5 * a * t_accel_ * t_accel_;
  if (t < t_accel_ + cruise) {
    *speed = v_peak_;
    return s_accel + v_peak_ * (t - t_accel_);
  }
  const double td = move_ - t;
  *speed = a * td;
  return length_ - 0.5 * a * td * td;
}

void WalkPlan::evaluate(double t, Eigen::Vector2d* position, double* yaw, double* speed, double* direction) const {
  t = std::clamp(t, 0.0, duration());
  *speed = 0.0;
  if (shuffle_) {
    const double tau = move_ > 0.0 ? t / move_ : 1.0;
    const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    const double ds = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
    const Eigen::Vector2d d = path_.back() - path_.front();
    *position = path_.front() + d * s;
    *yaw = yaw_from_ + wrapAngle(yaw_to_ - yaw_from_) * s;
    *speed = move_ > 0.0 ? length_ * ds / move_ : 0.0;
    if (direction) *direction = std::atan2(d.y(), d.x());
    return;
  }
  if (t < turn_in_) {
    *position = path_.front();
    *yaw = yaw_from_ + wrapAngle(yaw_path_start_ - yaw_from_) * smoothstep(t / turn_in_);
    if (direction) *direction = *yaw;
    return;
  }
  t -= turn_in_;
  if (t < move_) {
    const double s = distanceAt(t, speed);
    *position = pointAt(s);
    *yaw = headingAt(s);
    if (direction) *direction = *yaw;
    return;
  }
  t -= move_;
  *position = path_.back();
  if (turn_out_ > 0.0) {
    *yaw = yaw_path_end_ + wrapAngle(yaw_to_ - yaw_path_end_) * smoothstep(t / turn_out_);
  } else {
    *yaw = yaw_to_;
  }
  if (direction) *direction = *yaw;
}

}  // namespace person
}  // namespace bala
