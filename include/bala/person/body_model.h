// The stand-in person's body: parameters drawn per clip, derived segment dimensions, and the
// per-frame output (primitives the world renders and makes kinematic bodies of, skeleton
// joints published as tf frames like a Kinect skeleton tracker). ROS-free, no Bullet.
//
// Frames: world and body frames follow REP 103 (x forward, y left, z up, metres, radians).
// "Left" and "right" are the person's own (anatomical) sides.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bala {
namespace person {

enum class Hand { Left = 0, Right = 1 };
constexpr std::array<Hand, 2> kHands = {Hand::Left, Hand::Right};
inline int index(Hand hand) { return static_cast<int>(hand); }
const char* handName(Hand hand);  // "left", "right"
// Parses "left"/"right"; false for anything else.
bool parseHand(const std::string& text, Hand* hand);

// Linear RGB in [0, 1].
struct Colour {
  double r = 0.0, g = 0.0, b = 0.0;
  bool operator==(const Colour& o) const { return r == o.r && g == o.g && b == o.b; }
};
Colour colourFromHsv(double hue, double saturation, double value);  // hue in [0, 1) turns
void colourToHsv(const Colour& c, double* hue, double* saturation, double* value);

enum class Presentation { Masculine, Feminine };

// What varies from one person to the next (config/variations.yaml, section person).
struct BodyParams {
  double height = 1.75;               // m, floor to crown, standing
  double shoulder_width_scale = 1.0;  // x the anthropometric shoulder width
  double arm_length_scale = 1.0;      // x upper arm, forearm and hand lengths
  double leg_length_scale = 1.0;      // x thigh and shin (the torso takes up the difference)
  double girth_scale = 1.0;           // x the radii of torso, pelvis and limbs
  double head_scale = 1.0;            // x the head radius
  Presentation presentation = Presentation::Masculine;  // used for captions ("a man"/"a woman") and hair
  bool long_hair = false;
  bool long_sleeves = true;            // forearms in shirt colour (true) or skin (false)
  Colour skin{0.80, 0.62, 0.50};
  Colour hair{0.15, 0.10, 0.07};
  Colour shirt{0.20, 0.35, 0.70};
  Colour trousers{0.15, 0.15, 0.20};
  Colour shoes{0.10, 0.08, 0.07};
};

// Segment lengths and radii (m) derived from BodyParams (proportions after Winter,
// "Biomechanics and Motor Control of Human Movement": shoulder 0.818 H, upper arm 0.186 H, ...).
struct BodyDimensions {
  double height, ankle_height, shin, thigh, hip_width, torso, neck, head_radius;
  double shoulder_width, upper_arm, forearm, hand, palm_offset, foot_length;
  double r_pelvis, r_torso, r_shoulders, r_neck, r_upper_arm, r_forearm, r_hand, r_thigh, r_shin, r_foot;
  // Hip joint height when standing with the small knee flex the body keeps (m).
  double standing_hip_height;
  // Shoulder to palm centre, the arm's two IK segments (m).
  double armUpper() const { return upper_arm; }
  double armLower() const { return forearm + palm_offset; }
  double legLength() const { return thigh + shin; }
  static BodyDimensions from(const BodyParams& params);
};

enum class BodyPart {
  Head, Hair, Neck, Torso, Shoulders, Pelvis,
  UpperArmLeft, ForearmLeft, HandLeft, UpperArmRight, ForearmRight, HandRight,
  ThighLeft, ShinLeft, FootLeft, ThighRight, ShinRight, FootRight,
};
const char* bodyPartName(BodyPart part);  // "head", "upper_arm_left", ...

enum class PrimitiveShape { Sphere, Capsule };

// One rigid piece of the body. A capsule is Bullet's btCapsuleShapeZ(radius, length): a
// cylinder of `length` along the local z axis, capped by half spheres of `radius`.
struct Primitive {
  PrimitiveShape shape = PrimitiveShape::Sphere;
  BodyPart part = BodyPart::Head;
  double radius = 0.0;    // m
  double length = 0.0;    // m between the two cap centres (0 for a sphere)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world frame, centre of the shape
  Colour colour;
};

// The 15 joints of OpenNI's skeleton tracker (openni_tracker's tf frame names).
enum class SkeletonJoint {
  Head, Neck, Torso,
  LeftShoulder, LeftElbow, LeftHand, RightShoulder, RightElbow, RightHand,
  LeftHip, LeftKnee, LeftFoot, RightHip, RightKnee, RightFoot,
};
constexpr int kSkeletonJointCount = 15;
const char* skeletonJointName(SkeletonJoint joint);  // "head", "left_elbow", ...

struct LimbReport {
  bool reachable = true;        // the target lay within the limb's reach
  double clamp_distance = 0.0;  // m from the requested target to the reached point (0 if reachable)
};

// Everything the world needs about the person in one frame.
struct PosedBody {
  bool visible = true;  // false: the person is out of the room (empty-room scenes); no primitives
  std::vector<Primitive> primitives;
  // World poses of the skeleton joints. Neck (centre of the shoulder line) and torso (middle of
  // the spine): the torso frame (x forward, z up the spine); head: the head's frame (x = gaze).
  // Shoulder, elbow, hip, knee: z along the segment that starts there (to the elbow, wrist,
  // knee, ankle), x towards the body's front. Hands: the palm centre, z along the forearm;
  // feet: the ankle, x along the foot, z up.
  std::array<Eigen::Isometry3d, kSkeletonJointCount> skeleton;
  // Grip frames (index: Hand): origin at the palm centre; orientation = torso heading x the
  // script's tilt. A grasped object keeps its pose relative to this frame.
  std::array<Eigen::Isometry3d, 2> grips;
  std::array<LimbReport, 2> arms;  // index: Hand
  std::array<LimbReport, 2> legs;  // index: Hand (the leg on that side)
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // floor point under the pelvis, x = heading
  const Eigen::Isometry3d& joint(SkeletonJoint j) const { return skeleton[static_cast<int>(j)]; }
};

}  // namespace person
}  // namespace bala
