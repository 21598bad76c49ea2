// The person in the Bullet world: bala::standin::World seen through the person library's
// two interfaces (AnchorProvider, InteractionSink). Anchors (doc/standin.md, "Anchors") come from the
// world's real body poses; the person's primitives are kinematic Bullet bodies drawn by the
// rasterizer in their colours; a grasp is a Bullet constraint between the hand's kinematic
// body and the object (fixed for small objects, a ball joint on the door handle, the
// drawer's handle and the chair's backrest, so the door swings on its hinge because the
// hand pulls it); a press on the lamp switch toggles the lamp. ROS-free.
//
// Drive it with the person engine stepped once per physics step (PersonActor /
// ClipPlayer / StreamScheduler.step(world.stepSize()), then world.step()): the kinematic
// hands then move in small steps and the constraints pull smoothly.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/person/interfaces.h"
#include "bala/person/variations.h"
#include "bala/standin/clip_variation.h"
#include "bala/standin/world.h"

namespace bala {
namespace standin {

class PersonWorld : public person::AnchorProvider, public person::InteractionSink {
 public:
  // Reads the furniture and object poses of `world` (which must outlive this) as their
  // homes, and saves the world's nominal look (WorldVariation): make it on a world as built.
  // The world must have the catalog's objects the scripts use (doc/standin.md, "Anchors").
  explicit PersonWorld(World& world);

  // A clip begins (ClipPlayer; StreamScheduler as its ScheduleSpec::world_variation says: once
  // per stream, once per performance or never): the world takes the variation from its nominal
  // state (WorldVariation::apply: lighting, colours, placement; held objects stay in the hand)
  // and the varied placements become the homes.
  void beginClip(const person::ClipVariation& variation) override;
  // How many times the world took a variation (the live head camera counts its noise frames
  // from the last one: from the stream's start, or from the performance's).
  std::uint64_t variedClips() const { return varied_clips_; }

  // AnchorProvider.
  std::optional<Eigen::Isometry3d> anchor(const std::string& name) const override;
  person::FloorMap floorMap() const override;

  // InteractionSink.
  bool grasp(person::Hand hand, const std::string& object, const Eigen::Isometry3d& grip) override;
  void release(person::Hand hand, const std::string& object) override;
  void press(person::Hand hand, const std::string& object, const Eigen::Isometry3d& grip) override;
  void resetRoom() override;
  void resetObject(const std::string& object) override;
  void setArticulation(const std::string& object, double position) override;
  bool attach(person::Hand hand, const std::string& object, const Eigen::Isometry3d& grip) override;
  void updatePerson(const person::PersonFrame& frame) override;

  // Inspection (tests, tools).
  World& world() { return world_; }
  bool lampLit() const { return lamp_lit_; }
  std::string heldBy(person::Hand hand) const { return grips_[person::index(hand)].anchor; }
  const std::vector<std::uint16_t>& personBodies() const { return person_bodies_; }
  // Fraction of the target's pixels per body label ("person", "table", "phone", ...), for
  // the labels covering at least min_fraction. The target must have been rendered with ids.
  std::map<std::string, double> visibleLabels(const RenderTarget& target, double min_fraction = 0.0) const;
  // Grasps farther than this from the anchor fail (m), as in the kinematic reference world.
  double grasp_tolerance = 0.08;

 private:
  enum class Kind { Free, Door, Drawer, Chair };
  struct Grip {
    std::string anchor;  // "" when the hand is empty
    std::uint16_t body = 0;
    Kind kind = Kind::Free;
    bool pending = false;  // the constraint is made in the next updatePerson
    bool attach = false;   // pending attach: the object is first put into the hand
    int handle = 0;        // World grasp handle once made
  };
  struct Target {
    std::uint16_t body = 0;
    Kind kind = Kind::Free;
  };
  std::optional<Target> targetOf(const std::string& anchor) const;
  Eigen::Isometry3d graspOffset(std::uint16_t body) const;  // object frame <- grasp point
  Eigen::Isometry3d yawOnly(const Eigen::Isometry3d& pose) const;
  void dropGrip(int hand);
  void buildPerson(const person::PosedBody& body);
  void applyGrips(const person::PosedBody& body);

  World& world_;
  WorldVariation variation_;  // the nominal look, saved at construction
  std::uint64_t varied_clips_ = 0;
  std::map<std::string, std::uint16_t> objects_;        // catalog object name -> body
  std::map<std::uint16_t, Eigen::Isometry3d> homes_;    // dynamic body -> home pose
  std::map<std::uint16_t, Eigen::Vector3d> grasp_points_;  // object frame, per free object
  Eigen::Isometry3d door_closed_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d door_hinge_ = Eigen::Vector3d::Zero();  // world, on the floor
  Eigen::Vector3d door_handle_local_ = Eigen::Vector3d::Zero();  // door body frame, room side
  Eigen::Isometry3d drawer_closed_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d drawer_handle_local_ = Eigen::Vector3d::Zero();
  std::uint16_t lamp_ = 0;
  bool lamp_lit_ = false;
  std::array<Grip, 2> grips_;
  // The person's bodies, one per primitive, in the primitives' order; rebuilt when the
  // primitives' shapes change (another person).
  std::vector<std::uint16_t> person_bodies_;
  std::vector<std::pair<double, double>> person_shapes_;  // radius, length per body
  std::vector<Eigen::Vector3f> person_colours_;
  std::array<std::uint16_t, 2> hand_bodies_ = {0, 0};
  int person_generation_ = 0;
  bool person_parked_ = false;
};

}  // namespace standin
}  // namespace bala
