// The two interfaces through which the person and its scene scripts meet a world: the world
// tells where things are (AnchorProvider) and receives what the person does to them
// (InteractionSink). The Bullet stand-in world implements both; KinematicWorld is the
// reference implementation used by the tests.
//
// Per simulation step the engine (PersonActor / StreamScheduler) calls, in this order:
//   1. anchor(...) / floorMap() as needed,
//   2. the events of the phases entered in this step (grasp, release, press; scene setup
//      calls at the start of a performance),
//   3. updatePerson(frame) with the person's new pose;
// then the world steps its physics by the same dt and renders.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "bala/person/body_model.h"
#include "bala/person/floor_map.h"
#include "bala/person/variations.h"

namespace bala {
namespace person {

class AnchorProvider {
 public:
  virtual ~AnchorProvider() = default;
  // World pose of a named anchor now (an object's grasp point, a door handle, a table top
  // frame, ...; see doc/standin.md, "Anchors"), or nullopt if the world has no such anchor.
  virtual std::optional<Eigen::Isometry3d> anchor(const std::string& name) const = 0;
  // The floor for path planning (furniture at its current place). Default: an empty 10 x 10 m floor.
  virtual FloorMap floorMap() const { return FloorMap(); }
};

// The person's pose in one step, for the world's kinematic person bodies and the tf publisher.
struct PersonFrame {
  double time = 0.0;  // s, the engine's clock (stream time or clip time)
  double dt = 0.0;    // s since the previous frame
  const PosedBody* body = nullptr;
};

class InteractionSink {
 public:
  virtual ~InteractionSink() = default;
  // The hand closes on `object` (an anchor name). grip: the hand's grip frame now. The object
  // must from now on keep its pose relative to the grip frame (Bullet: a fixed constraint
  // between the kinematic hand and the body; a hinged door or a drawer then moves along its
  // joint as the hand pulls). Returns false if the grasp is impossible (unknown object, out of
  // reach, already held by the other hand); the engine records it as a script error.
  virtual bool grasp(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) = 0;
  // The hand opens; a free object then falls or flies with the hand's velocity.
  virtual void release(Hand hand, const std::string& object) = 0;
  // The hand presses a button or switch (lamp_switch toggles the lamp).
  virtual void press(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) = 0;

  // A clip (a performance) of this variation begins: the world takes the variation's look and
  // placement (lighting, colours, where the objects are) from its nominal state, before the
  // person is placed or walks over, so that the anchors read from now on are the varied ones.
  // Called by ClipPlayer and StreamScheduler with the performance's variation, as they draw
  // it (person::sampleClipVariation of the performance's seed). Default: the world keeps its look.
  virtual void beginClip(const ClipVariation& /*variation*/) {}

  // Scene setup, applied when a performance starts (never in the middle of one):
  // put every small object that no hand holds back at its home if something moved it (the
  // performance starts with the room as its clip has it; default: nothing),
  virtual void resetRoom() {}
  // put an object back at its home pose for this clip (its `<object>_home` anchor),
  virtual void resetObject(const std::string& object) = 0;
  // set a joint's position (door: hinge angle in rad, 0 = closed; drawer: opening in m;
  // a switch: 0 off, 1 on),
  virtual void setArticulation(const std::string& object, double position) = 0;
  // place an object in a hand (its anchor at the grip frame) and grasp it.
  virtual bool attach(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) = 0;

  // The person's new pose, once per step after the events.
  virtual void updatePerson(const PersonFrame& frame) = 0;
};

}  // namespace person
}  // namespace bala
