#include "bala/person/body_model.h"

#include <algorithm>
#include <cmath>

namespace bala {
namespace person {

const char* handName(Hand hand) { return hand == Hand::Left ? "left" : "right"; }

bool parseHand(const std::string& text, Hand* hand) {
  if (text == "left") {
    *hand = Hand::Left;
    return true;
  }
  if (text == "right") {
    *hand = Hand::Right;
    return true;
  }
  return false;
}

Colour colourFromHsv(double hue, double saturation, double value) {
  hue = hue - std::floor(hue);
  saturation = std::clamp(saturation, 0.0, 1.0);
  value = std::clamp(value, 0.0, 1.0);
  const double h6 = hue * 6.0;
  const int sector = std::min(5, static_cast<int>(h6));
  const double f = h6 - sector;
  const double p = value * (1.0 - saturation);
  const double q = value * (1.0 - saturation * f);
  const double t = value * (1.0 - saturation * (1.0 - f));
  switch (sector) {
    case 0: return {value, t, p};
    case 1: return {q, value, p};
    case 2: return {p, value, t};
    case 3: return {p, q, value};
    case 4: return {t, p, value};
    default: return {value, p, q};
  }
}

void colourToHsv(const Colour& c, double* hue, double* saturation, double* value) {
  const double mx = std::max({c.r, c.g, c.b});
  const double mn = std::min({c.r, c.g, c.b});
  const double delta = mx - mn;
  *value = mx;
  *saturation = mx > 0.0 ? delta / mx : 0.0;
  double h = 0.0;
  if (delta > 0.0) {
    if (mx == c.r) {
      h = (c.g - c.b) / delta;
    } else if (mx == c.g) {
      h = 2.0 + (c.b - c.r) / delta;
    } else {
      h = 4.0 + (c.r - c.g) / delta;
    }
    h /= 6.0;
    if (h < 0.0) h += 1.0;
  }
  *hue = h;
}

BodyDimensions BodyDimensions::from(const BodyParams& p) {
  const double h = p.height;
  const double g = p.girth_scale;
  const bool feminine = p.presentation == Presentation::Feminine;
  BodyDimensions d{};
  d.height = h;
  d.ankle_height = 0.039 * h;
  d.shin = 0.246 * h * p.leg_length_scale;
  d.thigh = 0.245 * h * p.leg_length_scale;
  d.head_radius = 0.057 * h * p.head_scale;
  // Shoulder line at 0.818 H; the torso absorbs leg-length changes so the height stays exact.
  const double shoulder_z = h - 0.182 * h;
  const double hip_z = d.ankle_height + d.shin + d.thigh;
  d.torso = shoulder_z - hip_z;
  const double head_centre_z = h - d.head_radius;
  d.neck = head_centre_z - 0.7 * d.head_radius - shoulder_z;
  d.hip_width = 0.10 * h * (feminine ? 1.06 : 1.0);
  d.shoulder_width = 0.205 * h * p.shoulder_width_scale * (feminine ? 0.92 : 1.0);
  d.upper_arm = 0.186 * h * p.arm_length_scale;
  d.forearm = 0.146 * h * p.arm_length_scale;
  d.hand = 0.108 * h * p.arm_length_scale;
  d.palm_offset = 0.4 * d.hand;
  d.foot_length = 0.152 * h;
  d.r_pelvis = 0.055 * h * g * (feminine ? 1.05 : 1.0);
  d.r_torso = 0.074 * h * g * (feminine ? 0.95 : 1.0);
  d.r_shoulders = 0.033 * h * g;
  d.r_neck = 0.028 * h * std::sqrt(g);
  d.r_upper_arm = 0.024 * h * g;
  d.r_forearm = 0.019 * h * g;
  d.r_hand = 0.014 * h;
  d.r_thigh = 0.036 * h * g;
  d.r_shin = 0.026 * h * g;
  d.r_foot = 0.016 * h;
  d.standing_hip_height = d.ankle_height + 0.997 * (d.thigh + d.shin);
  return d;
}

const char* bodyPartName(BodyPart part) {
  switch (part) {
    case BodyPart::Head: return "head";
    case BodyPart::Hair: return "hair";
    case BodyPart::Neck: return "neck";
    case BodyPart::Torso: return "torso";
    case BodyPart::Shoulders: return "shoulders";
    case BodyPart::Pelvis: return "pelvis";
    case BodyPart::UpperArmLeft: return "upper_arm_left";
    case BodyPart::ForearmLeft: return "forearm_left";
    case BodyPart::HandLeft: return "hand_left";
    case BodyPart::UpperArmRight: return "upper_arm_right";
    case BodyPart::ForearmRight: return "forearm_right";
    case BodyPart::HandRight: return "hand_right";
    case BodyPart::ThighLeft: return "thigh_left";
    case BodyPart::ShinLeft: return "shin_left";
    case BodyPart::FootLeft: return "foot_left";
    case BodyPart::ThighRight: return "thigh_right";
    case BodyPart::ShinRight: return "shin_right";
    case BodyPart::FootRight: return "foot_right";
  }
  return "unknown";
}

const char* skeletonJointName(SkeletonJoint joint) {
  static const char* const kNames[kSkeletonJointCount] = {
      "head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand", "right_shoulder", "right_elbow",
      "right_hand", "left_hip", "left_knee", "left_foot", "right_hip", "right_knee", "right_foot"};
  return kNames[static_cast<int>(joint)];
}

}  // namespace person
}  // namespace bala
