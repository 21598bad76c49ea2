// Performances in time: one clip (ClipPlayer, for the offline exporter and tests) or a
// continuous stream (StreamScheduler, for the node) in which the person walks from the end of
// one scene to the start of the next (ground-truth phase "transition"), puts back what it
// still holds, stands up or sits down as needed, and can be told to perform a scene now.
// ROS-free; times are seconds of the engine's clock (the node adds its start stamp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bala/person/interfaces.h"
#include "bala/person/person_actor.h"
#include "bala/person/scene_spec.h"
#include "bala/person/variations.h"

namespace bala {
namespace person {

// Ground truth of one frame: the fields of bala/StandinScene.
struct GroundTruth {
  std::string scene;    // the scene being performed (during a transition: the one walked to)
  std::string clip_id;  // "<scene>-<seed, 6 digits>"
  std::uint32_t seed = 0;
  std::string phase;    // script phase name, "transition" while walking between scenes
  double start = 0.0;   // s: when the performance starts (after its transition)
  double end = 0.0;     // s: when it is planned to end
};

// One performance from its start pose, as the exporter renders a clip.
class ClipPlayer {
 public:
  ClipPlayer(const SceneLibrary& library, const std::string& scene, std::uint32_t seed, const ClipVariation& variation,
             AnchorProvider& anchors, InteractionSink& sink);
  void step(double dt);  // events, pose, sink.updatePerson; the world steps its physics after
  bool finished() const { return actor_.finished(); }
  double duration() const { return duration_; }  // planned, s
  double time() const { return actor_.time(); }
  GroundTruth groundTruth() const;
  const PosedBody& pose() const { return actor_.pose(); }
  const PersonActor& actor() const { return actor_; }
  const Performance& performance() const { return performance_; }

 private:
  Performance performance_;
  PersonActor actor_;
  AnchorProvider& anchors_;
  InteractionSink& sink_;
  double duration_ = 0.0;
};

struct ScheduleSpec {
  enum class Mode { List, Random, Repeat };
  Mode mode = Mode::Random;
  // List: played in order, cycling. Random: the pool to draw from (empty: every scene).
  // Repeat: scenes[0] again and again.
  std::vector<std::string> scenes;
  std::uint32_t first_seed = 200000;  // the k-th scheduled performance gets seed first_seed + k
  std::uint64_t order_seed = 0;       // Random: seed of the order
  std::uint64_t person_seed = 0;      // the stream's one person (appearance, pace)
  bool appearance_per_clip = false;   // true: each performance brings its seed's person instead
  // Where the world's look comes from (InteractionSink::beginClip: lighting, colours, placement;
  // the camera view a node films it with: StreamScheduler::worldVariation()).
  //   Stream: one variation for the whole stream, drawn from person_seed
  //     (sampleClipVariation(ranges, person_seed), like the stream's person), given to the world
  //     once, before the first performance, and kept for every performance (scheduled,
  //     setScene, demonstrate). Same person_seed, same look.
  //   Performance: each performance its own seed's variation (as the exporter's clip of that
  //     seed), given to the world when the performance is chosen. The look then jumps at every
  //     performance's start, a scene-boundary cue a real camera does not give: kept only to
  //     measure that cue's effect.
  //   None: beginClip is never called; the world keeps its nominal look.
  enum class WorldVariation { None, Stream, Performance };
  WorldVariation world_variation = WorldVariation::Stream;
};
// "list", "random", "repeat" -> Mode; false for anything else.
bool parseScheduleMode(const std::string& text, ScheduleSpec::Mode* mode);
// "stream", "performance", "none" -> WorldVariation; false for anything else.
bool parseWorldVariation(const std::string& text, ScheduleSpec::WorldVariation* variation);
// The name parseWorldVariation reads: "stream", "performance" or "none".
const char* worldVariationName(ScheduleSpec::WorldVariation variation);

class StreamScheduler {
 public:
  // Validates the schedule (unknown scenes: std::invalid_argument naming the known ones) and
  // places the person at the first performance's start.
  StreamScheduler(const SceneLibrary& library, const VariationRanges& ranges, const ScheduleSpec& schedule,
                  AnchorProvider& anchors, InteractionSink& sink);

  void step(double dt);
  double time() const { return actor_.time(); }
  const GroundTruth& groundTruth() const { return truth_; }
  const PosedBody& pose() const { return actor_.pose(); }
  const PersonActor& actor() const { return actor_; }
  const Performance& performance() const { return *performance_; }  // current or walked to
  const ClipVariation& variation() const { return variation_; }    // of that performance
  // The variation the world shows now and a camera films it with (ScheduleSpec::world_variation):
  // Stream: the stream's (drawn from person_seed, the same for every performance);
  // Performance: variation(); None: nullptr (the world's nominal look and camera view).
  const ClipVariation* worldVariation() const;

  // /standin/set_scene: walk over to `scene` and perform it now; the schedule then continues
  // from it (List: after its place in the list, if it is in it; Repeat: repeats it). seed 0:
  // the schedule's next seed. The ground truth names it from the next frame on.
  bool setScene(const std::string& scene, std::uint32_t seed, std::string* error);
  // /standin/demonstrate: perform `scene` once now, then resume the schedule where it was
  // (the interrupted performance is not repeated). start/end: planned stream times.
  bool demonstrate(const std::string& scene, std::uint32_t seed, double* start, double* end, std::string* error);
  // Seed the next scheduled performance will get.
  std::uint32_t nextSeed() const { return schedule_.first_seed + static_cast<std::uint32_t>(counter_); }

 private:
  enum class Stage { Transition, Performing };
  std::string nextScheduledScene();
  void prepare(const std::string& scene, std::uint32_t seed);
  void beginTransition();
  void beginPerformance();
  std::vector<PhaseSpec> transitionPhases();

  const SceneLibrary& library_;
  VariationRanges ranges_;
  ScheduleSpec schedule_;
  AnchorProvider& anchors_;
  InteractionSink& sink_;
  PersonSample stream_person_;
  ClipVariation stream_variation_;  // WorldVariation::Stream: the world's look for the whole stream
  PersonActor actor_;
  std::unique_ptr<Performance> performance_;
  ClipVariation variation_;
  std::vector<PhaseSpec> planned_;  // the performance's phases, planned from its start pose
  Stage stage_ = Stage::Performing;
  GroundTruth truth_;
  std::uint64_t counter_ = 0;      // performances scheduled so far (seeds and Random order)
  size_t list_position_ = 0;       // List: index of the next scene
  std::string repeat_scene_;
  std::string previous_scene_;
};

}  // namespace person
}  // namespace bala
