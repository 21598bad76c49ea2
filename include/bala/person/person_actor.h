// The scene script engine: a person that performs a list of phases (walks, hand paths,
// posture, gaze, events) against a world seen through AnchorProvider and acted on through
// InteractionSink. Everything is continuous: each phase starts from where the previous one
// ended, so objects the hand drags (cloth, door, phone) move without jumps.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/person/gait.h"
#include "bala/person/interfaces.h"
#include "bala/person/person_model.h"
#include "bala/person/scene_spec.h"
#include "bala/person/variations.h"
#include "bala/person/walk_plan.h"

namespace bala {
namespace person {

// One performance of a scene: the chosen variant with this seed's timing, amplitude and
// offset variation applied (phase durations in seconds at this performance's tempo).
struct Performance {
  std::string scene;
  std::string variant;
  std::uint32_t seed = 0;
  std::string clip_id;  // "<scene>-<seed, 6 digits>", e.g. "wipe_table-000123"
  StartSpec start;
  SceneSetup setup;
  std::vector<PhaseSpec> phases;
  std::vector<std::string> objects;       // reset to their home when the performance starts
  Eigen::Vector2d start_offset_m = Eigen::Vector2d::Zero();  // world x, y added to the start point
  double start_yaw_rad = 0.0;
};

std::string clipId(const std::string& scene, std::uint32_t seed);
Performance makePerformance(const SceneSpec& scene, std::uint32_t seed, const ClipVariation& variation);

struct ScriptError {
  double time = 0.0;
  std::string phase;
  std::string message;
};

class PersonActor {
 public:
  PersonActor(const BodyParams& body, double speed_scale = 1.0, double sway_m = 0.0, std::uint64_t sway_seed = 0);

  // Appearance and pace (a stream may switch to another person between performances).
  void setBody(const BodyParams& body, double speed_scale);
  const PersonModel& model() const { return model_; }

  // Puts the person at a performance's start pose at once (clip start; a stream's first
  // performance; after a transition the start pose is reached by walking). Applies the
  // scene setup through the sink (reset objects, articulations, objects in hand).
  void placeAt(const Performance& performance, const AnchorProvider& anchors, InteractionSink& sink);
  // The start pose of a performance as a floor pose (x, y, yaw), and whether it is seated.
  bool startPose(const Performance& performance, const AnchorProvider& anchors, Eigen::Vector2d* xy, double* yaw) const;
  // Applies a performance's setup (resets, articulations, attachments) now.
  void applySetup(const Performance& performance, const AnchorProvider& anchors, InteractionSink& sink);

  // Plans the durations of a phase list as if it started from floor pose (xy, yaw); walks
  // without a duration get their path's. Returns the phases with durations filled in.
  std::vector<PhaseSpec> planPhases(std::vector<PhaseSpec> phases, const Eigen::Vector2d& xy, double yaw,
                                    const AnchorProvider& anchors) const;
  static double totalDuration(const std::vector<PhaseSpec>& planned);

  // Starts a planned phase list now (the previous one, if any, is cut off where it is).
  void play(std::vector<PhaseSpec> planned, const AnchorProvider& anchors, InteractionSink& sink);
  // Advances by dt (s): events of the phases entered, then the new pose, then sink.updatePerson.
  void step(double dt, const AnchorProvider& anchors, InteractionSink& sink);

  bool finished() const { return phase_index_ >= phases_.size(); }
  // Name of the phase being played ("" before the first, the last one's after the end).
  const std::string& phaseName() const { return phase_name_; }
  double time() const { return time_; }  // s since construction
  const PosedBody& pose() const { return pose_; }
  const std::vector<ScriptError>& errors() const { return errors_; }
  void clearErrors() { errors_.clear(); }

  const std::array<std::string, 2>& held() const { return held_; }
  bool seated() const { return seated_; }
  bool visible() const { return visible_; }
  Eigen::Vector2d base() const { return base_; }
  double yaw() const { return yaw_; }
  // Teleports the (invisible) person to a floor pose, e.g. where it enters the room.
  void moveWhileInvisible(const Eigen::Vector2d& xy, double yaw);
  void setVisible(bool visible) { visible_ = visible; }

  // The person's own frames ("body:base", "body:pelvis", "body:shoulders", "body:chest",
  // "body:shoulder_left|right", "body:head", "body:mouth", "body:ear_left|right"), from the
  // scripted posture (not the automatic lean), or nullopt for an unknown name.
  std::optional<Eigen::Isometry3d> bodyAnchor(const std::string& name) const;
  // Any anchor: "world", body anchors, else the world's.
  std::optional<Eigen::Isometry3d> resolve(const std::string& name, const AnchorProvider& anchors) const;

 private:
  struct HandState {
    bool free = true;
    AnchorPoint hold;  // where the hand stays when not free and no track moves it
    Eigen::Vector3d tilt_deg = Eigen::Vector3d::Zero();
    double swivel = 0.0;
  };
  struct Posture {
    double lean = 0.0, twist = 0.0;                   // rad
    Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();  // offset in the base frame from the standing pelvis
  };
  // Everything captured when a phase starts.
  struct PhaseStart {
    double time = 0.0, duration = 0.0;
    std::array<Eigen::Vector3d, 2> palm = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    // The start palm in the frame of the track's first key (it moves with that anchor, so a
    // path towards a body-relative target bends with the body).
    std::array<std::optional<AnchorPoint>, 2> palm_in_key_frame;
    std::array<Eigen::Vector3d, 2> tilt_deg = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::array<double, 2> swivel = {0.0, 0.0};
    std::optional<WalkPlan> walk;
    std::vector<Posture> body_keys;                      // resolved body keys
    std::array<std::vector<std::optional<Eigen::Isometry3d>>, 2> latched;  // per hand key: frozen frames of held objects
    std::array<std::optional<Eigen::Isometry3d>, 2> osc_frame;  // latched if the frame is a held object
    std::array<std::optional<Eigen::Vector3d>, 2> arc_pivot;
    std::vector<bool> event_done;
    std::array<bool, 2> reported_unreachable = {false, false};
  };

  void enterPhase(size_t index, double t0, const AnchorProvider& anchors, InteractionSink& sink);
  // Folds the current phase, evaluated at t_end, into the continuous state.
  void finishPhase(const AnchorProvider& anchors, double t_end);
  void fireEvents(double u, const AnchorProvider& anchors, InteractionSink& sink);
  // Anchors of objects now in hand are frozen for the rest of the phase (no feedback loop).
  void latchHeld(const AnchorProvider& anchors);
  // Command for the current phase at time t (or the idle pose after the last phase).
  BodyCommand command(double t, const AnchorProvider& anchors, bool advance, double dt);
  Eigen::Vector3d freePalm(const BodyCommand& c, Hand hand) const;
  bool isHeld(const std::string& object) const;
  Posture resolveBodyKey(const BodyKey& key, const Posture& previous, const AnchorProvider& anchors) const;
  double autoBend(BodyCommand* c, const std::array<bool, 2>& has_target) const;
  void applyBend(BodyCommand* c, double lean, const Eigen::Vector3d& pelvis, double bend) const;
  void error(const std::string& message);
  WalkLimits walkLimits(double speed_scale) const;

  PersonModel model_;
  GaitParams gait_params_;
  Gait gait_;
  double speed_scale_ = 1.0;
  double sway_m_ = 0.0;
  double sway_phase_[2] = {0.0, 0.0};

  // Continuous state.
  double time_ = 0.0;
  bool visible_ = true;
  bool seated_ = false;
  Eigen::Vector2d base_ = Eigen::Vector2d::Zero();
  double yaw_ = 0.0;
  Posture posture_;
  std::array<HandState, 2> hands_;
  std::array<std::string, 2> held_;
  double bend_ = 0.0;           // automatic forward bend in [0, 1] (rate-limited)
  double required_bend_ = 0.0;  // the bend the current targets need
  double last_yaw_ = 0.0;
  bool last_yaw_valid_ = false;
  double step_direction_ = 0.0;  // direction of the steps relative to the heading (rad)
  // Feet in the world: planted while in stance, swinging from where they lifted off to where
  // the gait puts them, drifting back under the hips when standing still.
  struct Foot {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double yaw = 0.0;
    bool stance = true;
    Eigen::Vector2d liftoff = Eigen::Vector2d::Zero();
    double liftoff_yaw = 0.0;
  };
  std::array<Foot, 2> feet_;
  bool feet_valid_ = false;
  // Values of the last command() call, folded into the state when a phase ends.
  Eigen::Vector2d current_base_ = Eigen::Vector2d::Zero();
  double current_yaw_ = 0.0;
  Posture current_posture_;
  std::array<Eigen::Vector3d, 2> current_tilt_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<double, 2> current_swivel_ = {0.0, 0.0};
  std::array<bool, 2> hanging_ = {true, true};  // the hand hangs or is on its way to hanging
  std::optional<std::string> look_;  // anchor looked at; nullopt: ahead
  double gaze_yaw_ = 0.0, gaze_pitch_ = 0.0;  // world direction of the gaze (rad)
  bool gaze_valid_ = false;
  BodyCommand last_command_;
  PosedBody pose_;

  std::vector<PhaseSpec> phases_;
  size_t phase_index_ = 0;
  std::string phase_name_;
  PhaseStart start_;
  std::vector<ScriptError> errors_;
};

}  // namespace person
}  // namespace bala
