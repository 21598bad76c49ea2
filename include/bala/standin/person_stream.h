// The person in a running stand-in World: the person engine stepped with the physics, and
// the live person of baxter_standin (a continuous stream of scenes, with transitions, that
// can be switched or asked to demonstrate a scene). ROS-free: the node adds stamps, topics
// and services (doc/standin.md, "The person in the live node").
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "bala/person/scene_spec.h"
#include "bala/person/stream_scheduler.h"
#include "bala/person/variations.h"
#include "bala/standin/person_world.h"
#include "bala/standin/world.h"

namespace bala {
namespace standin {

// Steps a person engine (person::ClipPlayer or person::StreamScheduler) by the physics step
// before every World::step() for as long as it lives: each physics step is "person engine
// step, then world step", so the kinematic hands move in small steps and the grasp
// constraints pull smoothly. World::step() and World::advance() then move the person too.
class PersonEngineAttachment {
 public:
  // The world and the engine must outlive this.
  template <class Engine>
  PersonEngineAttachment(World& world, Engine& engine)
      : world_(world), actor_(std::make_shared<Stepper<Engine>>(engine)) {
    world_.addActor(actor_);
  }
  ~PersonEngineAttachment() { world_.removeActor(actor_.get()); }
  PersonEngineAttachment(const PersonEngineAttachment&) = delete;
  PersonEngineAttachment& operator=(const PersonEngineAttachment&) = delete;

 private:
  template <class Engine>
  struct Stepper : WorldActor {
    explicit Stepper(Engine& e) : engine(e) {}
    void beforeStep(World&, double dt) override { engine.step(dt); }
    Engine& engine;
  };
  World& world_;
  std::shared_ptr<WorldActor> actor_;
};

// One skeleton joint as a tf frame would carry it: name ("head", "left_hand", ...) and its
// pose in the world frame.
using SkeletonFrame = std::pair<std::string, Eigen::Isometry3d>;

// The live person: performs the schedule's scenes one after another in `world` (which must
// outlive it), stepped with the world's physics from construction on. The person is one
// person for the whole stream (unless the schedule says appearance_per_clip); each
// performance gets its seed's timing, amplitude and start pose from the variation ranges.
// Same library, ranges and schedule: the same sequence of performances (scene, seed, phases).
// The world's look follows schedule.world_variation (person::ScheduleSpec): Stream (the
// default) gives the world one variation for the whole stream, drawn from the schedule's
// person_seed, before the first performance, and keeps it for every performance (scheduled,
// setScene, demonstrate); Performance gives every performance its seed's look and placement as
// the exporter's clip of that seed has them (PersonWorld::beginClip, from the nominal world,
// when the performance is chosen, before the person walks over); None keeps the world file's.
// The head camera films it as variedCameraView(..., *worldVariation(), ...) (nominal when null).
class PersonStream {
 public:
  // Throws std::invalid_argument for a schedule with unknown scenes (naming the known ones)
  // or a malformed schedule (repeat without exactly one scene, an empty list). `world` must be
  // as built (its nominal look is saved here).
  PersonStream(World& world, person::SceneLibrary library, const person::VariationRanges& ranges,
               const person::ScheduleSpec& schedule);
  PersonStream(const PersonStream&) = delete;
  PersonStream& operator=(const PersonStream&) = delete;

  double time() const { return scheduler_->time(); }  // s of the stream's clock (physics steps so far)
  const person::GroundTruth& groundTruth() const { return scheduler_->groundTruth(); }
  const person::PosedBody& pose() const { return scheduler_->pose(); }
  bool visible() const { return scheduler_->pose().visible; }
  // The 15 skeleton joints (OpenNI names) in the world frame; empty while the person is out of
  // the room (an empty-room scene), as a skeleton tracker that has lost its user.
  std::vector<SkeletonFrame> skeleton() const;

  // Switch now / perform once now (person::StreamScheduler::setScene, demonstrate). Unknown
  // scene: false with a message naming the known scenes, and nothing changes.
  bool setScene(const std::string& scene, std::uint32_t seed, std::string* error);
  bool demonstrate(const std::string& scene, std::uint32_t seed, double* start, double* end, std::string* error);

  // The current performance's variation (or the one walked to), as drawn for its seed: its
  // timing, start pose and (appearance_per_clip) person; its world part is the world's only in
  // WorldVariation::Performance.
  const person::ClipVariation& variation() const { return scheduler_->variation(); }
  // The variation the world shows and the head camera films with: the stream's (Stream), the
  // performance's (Performance), nullptr (None: the nominal look and view).
  const person::ClipVariation* worldVariation() const { return scheduler_->worldVariation(); }
  person::ScheduleSpec::WorldVariation worldVariationMode() const { return world_variation_; }

  const person::SceneLibrary& library() const { return library_; }
  const person::StreamScheduler& scheduler() const { return *scheduler_; }
  PersonWorld& personWorld() { return person_world_; }
  const std::vector<person::ScriptError>& errors() const { return scheduler_->actor().errors(); }

 private:
  person::SceneLibrary library_;  // the scheduler keeps a reference
  PersonWorld person_world_;
  person::ScheduleSpec::WorldVariation world_variation_;
  std::unique_ptr<person::StreamScheduler> scheduler_;
  std::unique_ptr<PersonEngineAttachment> attachment_;
};

}  // namespace standin
}  // namespace bala
