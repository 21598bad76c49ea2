// Walking gait: feet that stay planted while the body passes over them, swing forward with a
// lift, a pelvis that dips at double support, and arms that swing opposite to the legs.
// All amplitudes scale with the walking speed, so starting and stopping are continuous.
#pragma once

#include "bala/person/body_model.h"

namespace bala {
namespace person {

struct GaitParams {
  double nominal_speed = 1.0;  // m/s at which the steps reach full length
  double sweep = 0.6;          // m, fore-aft travel of a foot relative to the pelvis at full speed
  double lift = 0.08;          // m, foot clearance at mid-swing at full speed
  double duty = 0.6;           // fraction of a stride a foot is on the ground
  double bob = 0.025;          // m, pelvis dip at double support at full speed
  double arm_swing = 0.35;     // rad, arm swing amplitude at full speed
  double turn_step_radius = 0.3;  // m: turning in place at w rad/s steps like walking at w * this
  // Gait parameters scaled to a body (longer legs, longer steps).
  static GaitParams forBody(const BodyDimensions& dims);
};

class Gait {
 public:
  explicit Gait(const GaitParams& params = GaitParams()) : params_(params) {}
  void setParams(const GaitParams& params) { params_ = params; }
  // Advances by dt at forward speed `speed` (m/s) and turn rate `turn_rate` (rad/s).
  void advance(double dt, double speed, double turn_rate);
  // Foot of a side: fore-aft offset (m, + forward) from under the hip, and lift (m) above the floor.
  void foot(Hand side, double* forward, double* lift) const;
  // Whether a foot is on the ground in the gait's cycle, and how far through its swing (0..1).
  bool inStance(Hand side) const;
  double swingFraction(Hand side) const;
  bool stepping() const { return step_amp_ > 0.02; }
  double pelvisDrop() const;       // m, >= 0
  double armSwing(Hand side) const;  // rad, + swings the hand forward
  double phase() const { return phase_; }
  double sweepAmplitude() const { return sweep_amp_; }
  double stepAmplitude() const { return step_amp_; }

 private:
  GaitParams params_;
  double phase_ = 0.0;      // stride cycles, in [0, 1)
  double sweep_amp_ = 0.0;  // 0..1, fore-aft
  double step_amp_ = 0.0;   // 0..1, lifting (also when turning in place)
};

}  // namespace person
}  // namespace bala
