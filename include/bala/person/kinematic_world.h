// A kinematic stand-in world: the reference implementation of AnchorProvider and
// InteractionSink for tests and for the Bullet world's adapter. Objects are frames; a
// grasped free object keeps its pose relative to the grip frame, a released one falls (or
// flies with the hand's velocity) onto the table, the cabinet or the floor; a hinged door's
// angle and a drawer's opening follow the hand that holds their handle; the chair slides on
// the floor after the hand on its backrest; a switch toggles when pressed.
//
// Object and anchor names are those of doc/standin.md, "Anchors"; grasp and press name the anchor the
// hand is at (door_handle, drawer_handle, chair_back, phone, ...).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/person/interfaces.h"
#include "bala/person/variations.h"

namespace bala {
namespace person {

class KinematicWorld : public AnchorProvider, public InteractionSink {
 public:
  // The reference room (doc/standin.md, "Anchors"): table with small objects, door,
  // cabinet with drawer, chair, plant, floor lamp, broom. With a variation, furniture and
  // objects move by its placement offsets.
  static KinematicWorld referenceRoom(const ClipVariation* variation = nullptr);

  // Building blocks. Free objects: the body frame is the grasp point; base_below is the
  // distance from it down to the object's bottom (for landing).
  void addFree(const std::string& name, const Eigen::Isometry3d& home, double base_below);
  // A door: joint frame on the floor at the hinge axis (x along the closed leaf towards the
  // handle, y into the room: positive angles open towards +y); handle offset in the leaf frame.
  void addHinge(const std::string& body, const std::string& handle_anchor, const Eigen::Isometry3d& joint,
                const Eigen::Vector3d& handle, double min_angle, double max_angle, double leaf_width);
  // A drawer: joint frame at the closed drawer's handle, x = pull direction.
  void addSlider(const std::string& body, const std::string& handle_anchor, const Eigen::Isometry3d& joint,
                 double max_opening);
  // A piece of furniture that slides on the floor when the hand on one of its anchors pulls
  // (the chair); anchors are frames relative to the body frame.
  void addFloorSlider(const std::string& body, const Eigen::Isometry3d& home,
                      const std::map<std::string, Eigen::Isometry3d>& anchors, const Eigen::Vector2d& half_extents);
  void addSwitch(const std::string& anchor, const Eigen::Isometry3d& pose);
  void addFixedAnchor(const std::string& name, const Eigen::Isometry3d& pose);
  // A horizontal surface objects come to rest on (rectangle centre, half extents, yaw, height).
  void addSupport(const Eigen::Vector2d& centre, const Eigen::Vector2d& half_extents, double yaw, double z);
  void addObstacle(const FloorObstacle& obstacle);
  void setFloorBounds(double x_min, double x_max, double y_min, double y_max);

  // AnchorProvider.
  std::optional<Eigen::Isometry3d> anchor(const std::string& name) const override;
  FloorMap floorMap() const override;

  // InteractionSink.
  bool grasp(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) override;
  void release(Hand hand, const std::string& object) override;
  void press(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) override;
  void resetObject(const std::string& object) override;
  void setArticulation(const std::string& object, double position) override;
  bool attach(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) override;
  void updatePerson(const PersonFrame& frame) override;

  // Inspection (tests, tools).
  double articulation(const std::string& body) const;  // door angle (rad), drawer opening (m); NaN if unknown
  std::optional<Eigen::Isometry3d> bodyPose(const std::string& body) const;
  bool switchOn(const std::string& anchor) const;
  std::string heldBy(Hand hand) const;  // anchor name held, "" if none
  std::vector<std::string> bodies() const;
  // Grasps farther than this from the anchor fail (m).
  double grasp_tolerance = 0.08;

 private:
  enum class Kind { Free, Hinge, Slider, FloorSlide };
  struct Body {
    Kind kind = Kind::Free;
    Eigen::Isometry3d home = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // free / floor slide: body frame
    double base_below = 0.0;
    // Joints.
    Eigen::Isometry3d joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d handle = Eigen::Vector3d::Zero();
    double position = 0.0, min = 0.0, max = 0.0, leaf_width = 0.0;
    Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();
    std::map<std::string, Eigen::Isometry3d> anchors;  // anchor name -> frame relative to the body frame
    // Motion.
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    bool flying = false;
  };
  struct Grip {
    std::string anchor;  // "" when the hand is empty
    std::string body;
    Eigen::Isometry3d relative = Eigen::Isometry3d::Identity();  // free: body in grip frame
    Eigen::Vector3d hand_at_grasp = Eigen::Vector3d::Zero();
    double position_at_grasp = 0.0, angle_offset = 0.0;
    Eigen::Isometry3d body_at_grasp = Eigen::Isometry3d::Identity();
  };

  const Body* bodyOfAnchor(const std::string& anchor, std::string* body_name) const;
  Eigen::Isometry3d anchorOf(const std::string& body_name, const Body& body, const std::string& anchor) const;
  double supportBelow(const Eigen::Vector3d& point) const;
  void moveHeld(Hand hand, const Eigen::Isometry3d& grip);

  std::map<std::string, Body> bodies_;
  std::map<std::string, std::string> anchor_body_;  // anchor -> body
  std::map<std::string, Eigen::Isometry3d> fixed_anchors_;
  std::map<std::string, bool> switches_;
  struct Support {
    Eigen::Vector2d centre, half_extents;
    double yaw, z;
  };
  std::vector<Support> supports_;
  FloorMap floor_;
  std::array<Grip, 2> grips_;
  std::array<Eigen::Isometry3d, 2> last_grip_;
  std::array<Eigen::Vector3d, 2> grip_velocity_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool have_grips_ = false;
};

}  // namespace person
}  // namespace bala
