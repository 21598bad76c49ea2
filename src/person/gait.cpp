#include "bala/person/gait.h"

#include <algorithm>
#include <cmath>

namespace bala {
namespace person {

namespace {
double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}
}  // namespace

GaitParams GaitParams::forBody(const BodyDimensions& dims) {
  GaitParams p;
  const double leg = dims.legLength();
  p.sweep = 0.68 * leg;
  p.lift = 0.09 * leg;
  p.bob = 0.03 * leg;
  return p;
}

void Gait::advance(double dt, double speed, double turn_rate) {
  const double sweep_target = std::clamp(std::abs(speed) / params_.nominal_speed, 0.0, 1.0);
  const double turn_target =
      std::clamp(std::abs(turn_rate) * params_.turn_step_radius / params_.nominal_speed, 0.0, 0.6);
  const double step_target = std::max(sweep_target, turn_target);
  // Amplitudes follow their targets quickly but never jump (at most 4 per second).
  const double max_change = 4.0 * dt;
  sweep_amp_ += std::clamp(sweep_target - sweep_amp_, -max_change, max_change);
  step_amp_ += std::clamp(step_target - step_amp_, -max_change, max_change);
  if (step_amp_ > 1e-4) {
    // A constant cadence: the stance foot then moves backwards exactly as fast as the body
    // moves forwards (sweep * amplitude per duty fraction of a stride).
    const double cadence = params_.nominal_speed * params_.duty / params_.sweep;  // strides per second
    phase_ += cadence * dt;
    phase_ -= std::floor(phase_);
  }
}

void Gait::foot(Hand side, double* forward, double* lift) const {
  double psi = phase_ + (side == Hand::Right ? 0.5 : 0.0);
  psi -= std::floor(psi);
  const double half = 0.5 * params_.sweep * sweep_amp_;
  if (psi < params_.duty) {
    const double u = psi / params_.duty;
    *forward = half - 2.0 * half * u;
    *lift = 0.0;
  } else {
    const double u = (psi - params_.duty) / (1.0 - params_.duty);
    *forward = -half + 2.0 * half * smoothstep(u);
    *lift = params_.lift * step_amp_ * std::sin(M_PI * u);
  }
}

bool Gait::inStance(Hand side) const {
  double psi = phase_ + (side == Hand::Right ? 0.5 : 0.0);
  psi -= std::floor(psi);
  return psi < params_.duty;
}

double Gait::swingFraction(Hand side) const {
  double psi = phase_ + (side == Hand::Right ? 0.5 : 0.0);
  psi -= std::floor(psi);
  return psi < params_.duty ? 0.0 : (psi - params_.duty) / (1.0 - params_.duty);
}

double Gait::pelvisDrop() const {
  // Lowest twice per stride, when both feet are on the ground.
  return params_.bob * sweep_amp_ * 0.5 * (1.0 + std::cos(4.0 * M_PI * (phase_ - 0.05)));
}

double Gait::armSwing(Hand side) const {
  // Opposite to the leg of the same side: the left foot is furthest forward at phase 0, when
  // the left hand is furthest back.
  const double c = std::cos(2.0 * M_PI * phase_);
  return params_.arm_swing * sweep_amp_ * (side == Hand::Left ? -c : c);
}

}  // namespace person
}  // namespace bala
