// A walk from one floor pose to another: turn towards the path, follow it with a trapezoidal
// speed profile and a heading that looks a little ahead, turn to the final heading. Short
// moves (under `shuffle_distance`) are steps instead: sideways or backwards without turning
// towards the path, the heading blending from the start to the goal.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "bala/person/floor_map.h"

namespace bala {
namespace person {

struct WalkLimits {
  double speed = 1.0;       // m/s cruising
  double accel = 1.2;       // m/s^2
  double turn_speed = 2.5;  // rad/s average when turning in place
  double lookahead = 0.35;  // m, heading follows the path this far ahead
  double shuffle_distance = 0.7;  // m, shorter moves are steps (no turning towards the path)
  double shuffle_speed = 0.45;    // m/s, peak speed of such steps
};

class WalkPlan {
 public:
  WalkPlan() = default;
  // Plans a walk; yaw_to: final heading (nullopt: keep the path's heading).
  static WalkPlan plan(const FloorMap& map, const Eigen::Vector2d& from, double yaw_from, const Eigen::Vector2d& to,
                       std::optional<double> yaw_to, const WalkLimits& limits);
  double duration() const { return turn_in_ + move_ + turn_out_; }
  double length() const { return length_; }
  bool pathFound() const { return found_; }
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  bool shuffle() const { return shuffle_; }
  // Pose at time t in [0, duration()] (clamped); speed in m/s along the path; direction:
  // world heading of the motion (equal to yaw except when stepping sideways or back).
  void evaluate(double t, Eigen::Vector2d* position, double* yaw, double* speed, double* direction = nullptr) const;

 private:
  Eigen::Vector2d pointAt(double s) const;
  double headingAt(double s) const;
  double distanceAt(double t, double* speed) const;  // t within the move part

  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_;
  double length_ = 0.0;
  double yaw_from_ = 0.0, yaw_path_start_ = 0.0, yaw_path_end_ = 0.0, yaw_to_ = 0.0;
  double turn_in_ = 0.0, move_ = 0.0, turn_out_ = 0.0;
  double v_peak_ = 0.0, accel_ = 1.0, t_accel_ = 0.0;
  double lookahead_ = 0.35;
  bool found_ = true;
  bool shuffle_ = false;
};

double wrapAngle(double a);  // to (-pi, pi]
double smoothstep(double u);  // 3u^2 - 2u^3 on [0, 1], clamped

}  // namespace person
}  // namespace bala
