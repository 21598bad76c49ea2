// Scene scripts as read from config/scenes.yaml (format in doc/standin.md, "Scene file format").
// A scene is a start pose, a setup (articulations, objects already in hand) and a sequence of
// phases; each phase moves the walk, the body, each hand and the gaze along keyframes that are
// relative to named anchors, and may emit events (grasp, release, press).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bala/person/body_model.h"

namespace bala {
namespace person {

// A point given in an anchor's frame. Anchor names are the world's (AnchorProvider) or the
// person's own "body:..." frames (see doc/standin.md, "Anchors"); "world" is the world frame itself.
struct AnchorPoint {
  std::string anchor;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m, in the anchor's frame
};

struct HandKey {
  double at = 1.0;                          // fraction of the phase at which the key is reached, (0, 1]
  std::optional<AnchorPoint> point;         // where the palm centre goes
  bool free = false;                        // the arm hangs (and swings while walking) instead
  std::optional<Eigen::Vector3d> tilt_deg;  // grip roll, pitch, yaw relative to the torso heading (deg)
};

// A back-and-forth (or, with a second axis, elliptic) motion added to the hand's path, faded
// in and out over the first and last 15 % of the phase so the path stays continuous.
struct Oscillation {
  std::string frame;                           // anchor whose axes the axes are in ("body:base" for the person's)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  double amplitude = 0.0;                      // m
  Eigen::Vector3d axis2 = Eigen::Vector3d::UnitX();
  double amplitude2 = 0.0;                     // m, on axis2, a quarter period later
  double cycles = 1.0;                         // full periods over the phase
};

// The hand turns about the vertical axis through `pivot` (a hinge) by `angle_deg`.
struct Arc {
  std::string pivot;
  double angle_deg = 0.0;  // positive: counter-clockwise seen from above
};

struct HandTrack {
  std::vector<HandKey> keys;
  std::optional<Oscillation> oscillate;
  std::optional<Arc> arc;
  std::optional<double> swivel_deg;  // elbow swivel (positive: elbow out and up)
  bool active() const { return !keys.empty() || oscillate || arc || swivel_deg; }
};

struct BodyKey {
  double at = 1.0;
  std::optional<double> lean_deg;   // torso forward pitch
  std::optional<double> twist_deg;  // torso yaw relative to the pelvis
  std::optional<double> drop_m;     // pelvis lower than standing (knee bend)
  std::optional<std::string> sit;   // anchor of a seat: the pelvis goes onto it (feet stay)
  bool stand = false;               // pelvis back to standing over the feet
};

struct WalkTrack {
  AnchorPoint goal;                   // x, y of the floor point (z ignored)
  std::optional<double> yaw_deg;      // final heading relative to the anchor's heading
  std::optional<std::string> face;    // or: end facing this anchor
  double speed_scale = 1.0;
};

enum class EventType { Grasp, Release, Press };
struct PhaseEvent {
  EventType type = EventType::Grasp;
  Hand hand = Hand::Right;
  std::string object;  // grasp/press: anchor name of the object; release: filled in at run time
  double at = 0.0;     // fraction of the phase at which it happens, [0, 1)
};

struct PhaseSpec {
  std::string name;         // ground-truth phase name
  double duration = 0.0;    // s at the default tempo; 0 with a walk: from the path
  std::optional<WalkTrack> walk;
  std::array<HandTrack, 2> hands;  // index: Hand
  std::vector<BodyKey> body;
  std::optional<std::string> look;  // anchor to look at, or "ahead"
  std::vector<PhaseEvent> events;
  std::optional<bool> visible;      // false: the person leaves the room (no primitives)
  int line = 0;                     // source line, for messages
};

struct StartSpec {
  AnchorPoint at;                   // floor point (x, y) where the person stands
  double yaw_deg = 0.0;             // heading relative to the anchor's heading
  std::optional<std::string> face;  // or: facing this anchor
  std::optional<std::string> sit;   // seated on this anchor's seat
  bool visible = true;
  std::array<std::optional<AnchorPoint>, 2> hands;  // starting palm positions (body anchors), else hanging
};

struct SceneSetup {
  std::map<std::string, double> articulations;  // door: rad, drawer: m
  std::array<std::string, 2> held;              // objects in the hands at the start ("" = none)
};

struct CaptionSpec {
  std::vector<std::string> templates;                       // "{subject} is {wiping} the {table}"
  std::map<std::string, std::vector<std::string>> slots;    // synonyms per slot
  bool empty() const { return templates.empty(); }
};

struct SceneVariant {
  std::string name;
  double weight = 1.0;
  StartSpec start;
  SceneSetup setup;
  std::vector<PhaseSpec> phases;
  CaptionSpec captions;  // empty: the scene's
};

struct SceneSpec {
  std::string name;
  std::string description;
  std::vector<std::string> verbs;    // lemmas
  std::vector<std::string> nouns;    // lemmas
  std::vector<std::string> objects;  // objects the scene uses (reset to home when it starts)
  std::vector<SceneVariant> variants;
  CaptionSpec captions;
  int line = 0;
};

// Subject phrases for captions by the person's appearance.
struct SubjectWords {
  std::vector<std::string> masculine, feminine, neutral;
  std::vector<std::string> young_masculine, young_feminine;  // also used below young_below_m
  double young_below_m = 0.0;
  std::vector<std::string> nouns;  // lemmas of the subject words ("man", "woman", "person", ...)
};

class SceneLibrary {
 public:
  // Parses and validates a scenes file; std::runtime_error with file:line on any problem.
  static SceneLibrary load(const std::string& path);
  static SceneLibrary parse(const std::string& yaml_text, const std::string& source_name);

  const std::vector<SceneSpec>& scenes() const { return scenes_; }
  const SceneSpec* find(const std::string& name) const;  // nullptr if unknown
  const SceneSpec& get(const std::string& name) const;   // throws std::out_of_range with the known names
  std::vector<std::string> names() const;
  const SubjectWords& subjects() const { return subjects_; }
  int captionsPerClip() const { return captions_per_clip_; }
  // Every anchor name the scripts use (world anchors only, not "body:..."), sorted.
  std::vector<std::string> anchorsUsed() const;
  const std::string& source() const { return source_; }

 private:
  std::vector<SceneSpec> scenes_;
  SubjectWords subjects_;
  int captions_per_clip_ = 5;
  std::string source_;
};

bool isBodyAnchor(const std::string& name);  // "body:..." frames of the person itself

}  // namespace person
}  // namespace bala
