#include "bala/person/person_actor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bala/person/rng.h"

namespace bala {
namespace person {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kReachMargin = 0.96;     // fraction of the arm's length a target may need
constexpr double kBendRate = 1.4;         // per second: how fast the automatic bend may change
constexpr double kUnreachableTol = 0.01;  // m of clamping tolerated before a target counts as unreachable
constexpr double kBendLookahead = 0.3;    // s: the bend prepares for where the hands will be
constexpr double kGazeRate = 3.5;         // rad/s: how fast the gaze turns to a new target

using Vector5d = Eigen::Matrix<double, 5, 1>;

class NoAnchors : public AnchorProvider {
 public:
  std::optional<Eigen::Isometry3d> anchor(const std::string&) const override { return std::nullopt; }
};

Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

Eigen::Isometry3d floorFrame(const Eigen::Vector2d& xy, double yaw, double z = 0.0) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = rotZ(yaw);
  f.translation() = Eigen::Vector3d(xy.x(), xy.y(), z);
  return f;
}

double headingOf(const Eigen::Isometry3d& frame) { return std::atan2(frame.linear()(1, 0), frame.linear()(0, 0)); }

Eigen::Matrix3d tiltRotation(const Eigen::Vector3d& tilt_deg) {
  return (Eigen::AngleAxisd(tilt_deg.z() * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(tilt_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(tilt_deg.x() * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Cubic Hermite through (at[i], value[i]) with Catmull-Rom tangents inside and zero
// velocity at both ends; holds the last value after the last key.
template <class V>
V hermite(const std::vector<double>& at, const std::vector<V>& values, double u) {
  const size_t n = values.size();
  if (n == 1 || u <= at.front()) return values.front();
  if (u >= at.back()) return values.back();
  size_t k = 0;
  while (k + 2 < n && u > at[k + 1]) ++k;
  auto tangent = [&](size_t i) -> V {
    if (i == 0 || i + 1 >= n) return values[i] * 0.0;
    return (values[i + 1] - values[i - 1]) / (at[i + 1] - at[i - 1]);
  };
  const double h = at[k + 1] - at[k];
  const double s = (u - at[k]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return values[k] * (2 * s3 - 3 * s2 + 1) + tangent(k) * (h * (s3 - 2 * s2 + s)) + values[k + 1] * (-2 * s3 + 3 * s2) +
         tangent(k + 1) * (h * (s3 - s2));
}

Vector5d toVector(double lean, double twist, const Eigen::Vector3d& pelvis) {
  Vector5d v;
  v << lean, twist, pelvis.x(), pelvis.y(), pelvis.z();
  return v;
}

}  // namespace

std::string clipId(const std::string& scene, std::uint32_t seed) {
  char digits[16];
  std::snprintf(digits, sizeof(digits), "%06u", static_cast<unsigned>(seed));
  return scene + "-" + digits;
}

Performance makePerformance(const SceneSpec& scene, std::uint32_t seed, const ClipVariation& variation) {
  Performance p;
  p.scene = scene.name;
  p.seed = seed;
  p.clip_id = clipId(scene.name, seed);
  // Variant by weight.
  Rng pick(seed, "variant:" + scene.name);
  double total = 0.0;
  for (const SceneVariant& v : scene.variants) total += v.weight;
  double x = pick.uniform() * total;
  const SceneVariant* chosen = &scene.variants.back();
  for (const SceneVariant& v : scene.variants) {
    if (x < v.weight) {
      chosen = &v;
      break;
    }
    x -= v.weight;
  }
  p.variant = chosen->name;
  p.start = chosen->start;
  p.setup = chosen->setup;
  p.phases = chosen->phases;
  p.objects = scene.objects;
  p.start_offset_m = variation.person.start_offset_m;
  p.start_yaw_rad = variation.person.start_yaw_rad;

  const VariationRanges::Timing& t = variation.timing;
  Rng rng(seed, "timing:" + scene.name);
  const double tempo = t.tempo_scale.sample(rng);
  for (PhaseSpec& ph : p.phases) {
    const double scale = tempo * t.phase_duration_scale.sample(rng);
    if (ph.duration > 0.0) ph.duration *= scale;
    if (ph.walk) {
      ph.walk->speed_scale /= tempo;
      ph.walk->goal.offset.x() += t.offset_m.sample(rng);
      ph.walk->goal.offset.y() += t.offset_m.sample(rng);
    }
    for (HandTrack& track : ph.hands) {
      for (HandKey& key : track.keys) {
        if (!key.point) continue;
        for (int i = 0; i < 3; ++i) key.point->offset[i] += t.offset_m.sample(rng);
      }
      if (track.oscillate) {
        track.oscillate->amplitude *= t.amplitude_scale.sample(rng);
        track.oscillate->amplitude2 *= t.amplitude_scale.sample(rng);
        track.oscillate->cycles *= t.cycles_scale.sample(rng);
      }
    }
  }
  return p;
}

PersonActor::PersonActor(const BodyParams& body, double speed_scale, double sway_m, std::uint64_t sway_seed)
    : model_(body), gait_params_(GaitParams::forBody(model_.dims())), gait_(gait_params_),
      speed_scale_(speed_scale), sway_m_(sway_m) {
  Rng rng(sway_seed, "sway");
  sway_phase_[0] = rng.uniform(0.0, 2.0 * M_PI);
  sway_phase_[1] = rng.uniform(0.0, 2.0 * M_PI);
  NoAnchors none;
  last_command_ = command(0.0, none, false, 0.0);
  pose_ = model_.pose(last_command_);
}

void PersonActor::setBody(const BodyParams& body, double speed_scale) {
  model_ = PersonModel(body);
  gait_params_ = GaitParams::forBody(model_.dims());
  gait_.setParams(gait_params_);
  speed_scale_ = speed_scale;
}

WalkLimits PersonActor::walkLimits(double speed_scale) const {
  WalkLimits w;
  const double s = speed_scale_ * speed_scale;
  w.speed = 1.0 * s;
  w.accel = 1.2 * s;
  w.turn_speed = 2.5 * s;
  return w;
}

std::optional<Eigen::Isometry3d> PersonActor::bodyAnchor(const std::string& name) const {
  if (!isBodyAnchor(name)) return std::nullopt;
  const std::string part = name.substr(5);
  const BodyDimensions& d = model_.dims();
  const Eigen::Isometry3d base = floorFrame(base_, yaw_);
  if (part == "base") return base;
  // The scripted posture of the last command (not the automatic bend), so that targets
  // relative to the body do not feed back on the bend they cause.
  const Eigen::Vector3d pelvis = base * Eigen::Vector3d(posture_.pelvis.x(), posture_.pelvis.y(),
                                                        d.standing_hip_height + posture_.pelvis.z());
  const double heading = yaw_ + posture_.twist;
  const Eigen::Matrix3d r_heading = rotZ(heading);
  const Eigen::Matrix3d r_torso = r_heading * Eigen::AngleAxisd(posture_.lean, Eigen::Vector3d::UnitY());
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = r_heading;
  if (part == "pelvis") {
    f.linear() = rotZ(yaw_);
    f.translation() = pelvis;
    return f;
  }
  const Eigen::Vector3d shoulders = pelvis + r_torso * Eigen::Vector3d(0, 0, d.torso);
  const Eigen::Vector3d head = shoulders + r_heading * Eigen::Vector3d(0.1 * d.head_radius, 0, d.neck + 0.7 * d.head_radius);
  if (part == "shoulders") {
    f.translation() = shoulders;
  } else if (part == "chest") {
    f.translation() = pelvis + r_torso * Eigen::Vector3d(d.r_torso, 0, 0.65 * d.torso);
  } else if (part == "shoulder_left" || part == "shoulder_right") {
    const double side = part == "shoulder_left" ? 1.0 : -1.0;
    f.translation() = shoulders + r_torso * Eigen::Vector3d(0, side * 0.5 * d.shoulder_width, 0);
  } else if (part == "head") {
    f.translation() = head;
  } else if (part == "mouth") {
    f.translation() = head + r_heading * Eigen::Vector3d(0.95 * d.head_radius, 0, -0.45 * d.head_radius);
  } else if (part == "ear_left" || part == "ear_right") {
    const double side = part == "ear_left" ? 1.0 : -1.0;
    f.translation() = head + r_heading * Eigen::Vector3d(0, side * 1.05 * d.head_radius, 0);
  } else {
    return std::nullopt;
  }
  return f;
}

std::optional<Eigen::Isometry3d> PersonActor::resolve(const std::string& name, const AnchorProvider& anchors) const {
  if (name == "world") return Eigen::Isometry3d::Identity();
  if (isBodyAnchor(name)) return bodyAnchor(name);
  return anchors.anchor(name);
}

bool PersonActor::isHeld(const std::string& object) const {
  return !object.empty() && (held_[0] == object || held_[1] == object);
}

void PersonActor::error(const std::string& message) { errors_.push_back({time_, phase_name_, message}); }

bool PersonActor::startPose(const Performance& perf, const AnchorProvider& anchors, Eigen::Vector2d* xy,
                            double* yaw) const {
  const auto frame = resolve(perf.start.at.anchor, anchors);
  if (!frame) return false;
  const Eigen::Vector3d p = *frame * Eigen::Vector3d(perf.start.at.offset.x(), perf.start.at.offset.y(), 0.0);
  const Eigen::Vector2d nominal(p.x(), p.y());
  // The seed's start jitter, shrunk where it would put the person into furniture.
  const FloorMap map = anchors.floorMap();
  Eigen::Vector2d chosen = nominal;
  if (!perf.start.sit) {
    for (double scale : {1.0, 0.5, 0.25, 0.0}) {
      const Eigen::Vector2d candidate = nominal + scale * perf.start_offset_m;
      if (map.clearance(candidate) >= 0.2 || scale == 0.0) {
        chosen = candidate;
        break;
      }
    }
  }
  *xy = chosen;
  if (perf.start.face) {
    const auto face = resolve(*perf.start.face, anchors);
    if (!face) return false;
    *yaw = std::atan2(face->translation().y() - chosen.y(), face->translation().x() - chosen.x());
  } else {
    *yaw = headingOf(*frame) + perf.start.yaw_deg * kDeg;
  }
  if (!perf.start.sit) *yaw += perf.start_yaw_rad;
  return true;
}

PersonActor::Posture PersonActor::resolveBodyKey(const BodyKey& key, const Posture& previous,
                                                 const AnchorProvider& anchors) const {
  Posture p = previous;
  if (key.stand) {
    p.pelvis = Eigen::Vector3d::Zero();
    p.lean = 0.0;
  }
  if (key.drop_m) p.pelvis.z() = -*key.drop_m;
  if (key.sit) {
    const auto seat = resolve(*key.sit, anchors);
    if (seat) {
      const BodyDimensions& d = model_.dims();
      const Eigen::Vector3d target = seat->translation() + seat->linear().col(0) * 0.03 +
                                     Eigen::Vector3d(0, 0, 0.9 * d.r_pelvis);
      const Eigen::Vector3d local = floorFrame(base_, yaw_).inverse() * target;
      p.pelvis = Eigen::Vector3d(local.x(), local.y(), local.z() - d.standing_hip_height);
      p.lean = 0.08;
    }
  }
  if (key.lean_deg) p.lean = *key.lean_deg * kDeg;
  if (key.twist_deg) p.twist = *key.twist_deg * kDeg;
  return p;
}

std::vector<PhaseSpec> PersonActor::planPhases(std::vector<PhaseSpec> phases, const Eigen::Vector2d& xy, double yaw,
                                               const AnchorProvider& anchors) const {
  Eigen::Vector2d base = xy;
  double heading = yaw;
  const FloorMap map = anchors.floorMap();
  for (PhaseSpec& ph : phases) {
    if (!ph.walk) continue;
    const WalkTrack& w = *ph.walk;
    std::optional<Eigen::Isometry3d> frame =
        w.goal.anchor == "body:base" ? std::optional<Eigen::Isometry3d>(floorFrame(base, heading)) : resolve(w.goal.anchor, anchors);
    if (!frame) continue;  // reported when the phase starts
    const Eigen::Vector3d g = *frame * Eigen::Vector3d(w.goal.offset.x(), w.goal.offset.y(), 0.0);
    const Eigen::Vector2d goal(g.x(), g.y());
    std::optional<double> yaw_to;
    if (w.yaw_deg) yaw_to = headingOf(*frame) + *w.yaw_deg * kDeg;
    if (w.face) {
      if (const auto f = resolve(*w.face, anchors))
        yaw_to = std::atan2(f->translation().y() - goal.y(), f->translation().x() - goal.x());
    }
    const WalkPlan plan = WalkPlan::plan(map, base, heading, goal, yaw_to, walkLimits(w.speed_scale));
    if (ph.duration <= 0.0) ph.duration = plan.duration();
    base = goal;
    Eigen::Vector2d end;
    double speed;
    plan.evaluate(plan.duration(), &end, &heading, &speed);
  }
  return phases;
}

double PersonActor::totalDuration(const std::vector<PhaseSpec>& planned) {
  double total = 0.0;
  for (const PhaseSpec& p : planned) total += p.duration;
  return total;
}

void PersonActor::placeAt(const Performance& perf, const AnchorProvider& anchors, InteractionSink& sink) {
  phases_.clear();
  phase_index_ = 0;
  Eigen::Vector2d xy;
  double yaw;
  if (!startPose(perf, anchors, &xy, &yaw)) {
    error("start anchor '" + perf.start.at.anchor + "' is unknown to the world");
    xy = base_;
    yaw = yaw_;
  }
  base_ = xy;
  yaw_ = yaw;
  last_yaw_valid_ = false;
  visible_ = perf.start.visible;
  posture_ = Posture();
  seated_ = false;
  if (perf.start.sit) {
    BodyKey sit;
    sit.sit = perf.start.sit;
    posture_ = resolveBodyKey(sit, posture_, anchors);
    seated_ = true;
  }
  gait_ = Gait(gait_params_);
  feet_valid_ = false;
  bend_ = 0.0;
  gaze_valid_ = false;
  look_.reset();
  for (Hand h : kHands) {
    HandState& hs = hands_[index(h)];
    hs = HandState();
    if (perf.start.hands[index(h)]) {
      hs.free = false;
      hs.hold = *perf.start.hands[index(h)];
    }
  }
  last_command_ = command(time_, anchors, false, 0.0);
  bend_ = required_bend_;
  last_command_ = command(time_, anchors, false, 0.0);
  pose_ = model_.pose(last_command_);
  applySetup(perf, anchors, sink);
  sink.updatePerson(PersonFrame{time_, 0.0, &pose_});
}

void PersonActor::applySetup(const Performance& perf, const AnchorProvider&, InteractionSink& sink) {
  sink.resetRoom();
  for (const std::string& object : perf.objects)
    if (!isHeld(object)) sink.resetObject(object);
  for (const auto& [name, position] : perf.setup.articulations) sink.setArticulation(name, position);
  for (Hand h : kHands) {
    const std::string& want = perf.setup.held[index(h)];
    if (want.empty() || held_[index(h)] == want) continue;
    if (!held_[index(h)].empty()) {
      sink.release(h, held_[index(h)]);
      held_[index(h)].clear();
    }
    if (sink.attach(h, want, pose_.grips[index(h)])) {
      held_[index(h)] = want;
    } else {
      error(std::string("setup: the world could not put '") + want + "' in the " + handName(h) + " hand");
    }
  }
}

void PersonActor::moveWhileInvisible(const Eigen::Vector2d& xy, double yaw) {
  base_ = xy;
  yaw_ = yaw;
  feet_valid_ = false;
  last_yaw_valid_ = false;
  posture_ = Posture();
  seated_ = false;
}

void PersonActor::play(std::vector<PhaseSpec> planned, const AnchorProvider& anchors, InteractionSink& sink) {
  if (!finished()) finishPhase(anchors, time_);  // cut the current phase off where it is
  phases_ = std::move(planned);
  phase_index_ = 0;
  if (phases_.empty()) return;
  enterPhase(0, time_, anchors, sink);
  // Phases of zero length (walks to where the person already is) end at once.
  while (!finished() && start_.duration <= 0.0) {
    fireEvents(1.0, anchors, sink);
    const double end = start_.time;
    finishPhase(anchors, end);
    if (phase_index_ + 1 >= phases_.size()) {
      phase_index_ = phases_.size();
      break;
    }
    enterPhase(phase_index_ + 1, end, anchors, sink);
  }
}

void PersonActor::enterPhase(size_t i, double t0, const AnchorProvider& anchors, InteractionSink& sink) {
  phase_index_ = i;
  const PhaseSpec& ph = phases_[i];
  phase_name_ = ph.name;
  start_ = PhaseStart();
  start_.time = t0;
  start_.duration = ph.duration;
  start_.event_done.assign(ph.events.size(), false);
  if (ph.visible) visible_ = *ph.visible;
  // Where everything is now (the end of the previous phase, or the current pose when cut in).
  const BodyCommand& now = last_command_;
  for (Hand h : kHands) {
    start_.palm[index(h)] = now.palm[index(h)];
    start_.tilt_deg[index(h)] = hands_[index(h)].tilt_deg;
    start_.swivel[index(h)] = hands_[index(h)].swivel;
  }
  // Hold points on objects now in hand become fixed in the world (no feedback loop).
  for (HandState& hs : hands_) {
    if (!hs.free && isHeld(hs.hold.anchor)) {
      if (const auto f = resolve(hs.hold.anchor, anchors)) hs.hold = AnchorPoint{"world", *f * hs.hold.offset};
    }
  }
  if (ph.walk) {
    const WalkTrack& w = *ph.walk;
    std::optional<Eigen::Isometry3d> frame = resolve(w.goal.anchor, anchors);
    if (!frame) {
      error("walk: unknown anchor '" + w.goal.anchor + "'");
    } else {
      const Eigen::Vector3d g = *frame * Eigen::Vector3d(w.goal.offset.x(), w.goal.offset.y(), 0.0);
      const Eigen::Vector2d goal(g.x(), g.y());
      std::optional<double> yaw_to;
      if (w.yaw_deg) yaw_to = headingOf(*frame) + *w.yaw_deg * kDeg;
      if (w.face) {
        if (const auto f = resolve(*w.face, anchors)) {
          yaw_to = std::atan2(f->translation().y() - goal.y(), f->translation().x() - goal.x());
        } else {
          error("walk: unknown anchor '" + *w.face + "' to face");
        }
      }
      start_.walk = WalkPlan::plan(anchors.floorMap(), base_, yaw_, goal, yaw_to, walkLimits(w.speed_scale));
      if (!start_.walk->pathFound()) error("walk: no free path to the goal; walking straight");
    }
  }
  Posture previous = posture_;
  for (const BodyKey& key : ph.body) {
    if (key.sit && !resolve(*key.sit, anchors)) error("body: unknown seat anchor '" + *key.sit + "'");
    previous = resolveBodyKey(key, previous, anchors);
    start_.body_keys.push_back(previous);
  }
  for (Hand h : kHands) {
    const HandTrack& track = ph.hands[index(h)];
    if (track.arc) {
      if (const auto pivot = resolve(track.arc->pivot, anchors)) {
        start_.arc_pivot[index(h)] = pivot->translation();
      } else {
        error("arc: unknown pivot anchor '" + track.arc->pivot + "'");
      }
    }
    for (const HandKey& key : track.keys)
      if (key.point && !resolve(key.point->anchor, anchors)) error("hand: unknown anchor '" + key.point->anchor + "'");
    for (const HandKey& key : track.keys) {
      if (!key.point && !key.free) continue;
      const std::string frame_name = key.free ? std::string("body:base") : key.point->anchor;
      if (!isHeld(frame_name) && frame_name != "world") {
        if (const auto f = resolve(frame_name, anchors))
          start_.palm_in_key_frame[index(h)] = AnchorPoint{frame_name, f->inverse() * start_.palm[index(h)]};
      }
      break;
    }
    if (track.oscillate && !resolve(track.oscillate->frame, anchors))
      error("oscillate: unknown frame '" + track.oscillate->frame + "'");
  }
  if (ph.look && *ph.look != "ahead" && !resolve(*ph.look, anchors)) error("look: unknown anchor '" + *ph.look + "'");
  fireEvents(0.0, anchors, sink);
  latchHeld(anchors);
}

void PersonActor::latchHeld(const AnchorProvider& anchors) {
  if (finished()) return;
  const PhaseSpec& ph = phases_[phase_index_];
  for (Hand h : kHands) {
    const HandTrack& track = ph.hands[index(h)];
    auto& latched = start_.latched[index(h)];
    latched.resize(track.keys.size());
    for (size_t k = 0; k < track.keys.size(); ++k) {
      const HandKey& key = track.keys[k];
      if (key.point && !latched[k] && isHeld(key.point->anchor)) latched[k] = resolve(key.point->anchor, anchors);
    }
    if (track.oscillate && !start_.osc_frame[index(h)] && isHeld(track.oscillate->frame))
      start_.osc_frame[index(h)] = resolve(track.oscillate->frame, anchors);
  }
  for (HandState& hs : hands_) {
    if (!hs.free && isHeld(hs.hold.anchor)) {
      if (const auto f = resolve(hs.hold.anchor, anchors)) hs.hold = AnchorPoint{"world", *f * hs.hold.offset};
    }
  }
}

void PersonActor::fireEvents(double u, const AnchorProvider& anchors, InteractionSink& sink) {
  if (finished()) return;
  const PhaseSpec& ph = phases_[phase_index_];
  bool grasped = false;
  for (size_t i = 0; i < ph.events.size(); ++i) {
    const PhaseEvent& e = ph.events[i];
    if (start_.event_done[i] || e.at > u) continue;
    start_.event_done[i] = true;
    const int h = index(e.hand);
    const Eigen::Isometry3d& grip = pose_.grips[h];
    switch (e.type) {
      case EventType::Grasp:
        if (!held_[h].empty()) {
          error(std::string("grasp '") + e.object + "': the " + handName(e.hand) + " hand already holds '" + held_[h] + "'");
        } else if (isHeld(e.object)) {
          error("grasp '" + e.object + "': the other hand holds it");
        } else if (sink.grasp(e.hand, e.object, grip)) {
          held_[h] = e.object;
          grasped = true;
        } else {
          error(std::string("grasp '") + e.object + "' with the " + handName(e.hand) + " hand failed in the world");
        }
        break;
      case EventType::Release:
        if (held_[h].empty()) {
          error(std::string("release: the ") + handName(e.hand) + " hand holds nothing");
        } else {
          sink.release(e.hand, held_[h]);
          held_[h].clear();
        }
        break;
      case EventType::Press:
        sink.press(e.hand, e.object, grip);
        break;
    }
  }
  if (grasped) latchHeld(anchors);
}

Eigen::Vector3d PersonActor::freePalm(const BodyCommand& c, Hand hand) const {
  const BodyDimensions& d = model_.dims();
  const double side = hand == Hand::Left ? 1.0 : -1.0;
  const double reach = d.armUpper() + d.armLower();
  const Eigen::Vector3d hang(0.03, side * 0.06, -0.94 * reach);
  const double swing = gait_.armSwing(hand);
  return model_.shoulder(c, hand) +
         rotZ(c.yaw + c.twist) * Eigen::AngleAxisd(-swing, Eigen::Vector3d::UnitY()) * hang;
}

void PersonActor::applyBend(BodyCommand* c, double lean, const Eigen::Vector3d& pelvis, double b) const {
  // The first 60 % of the bend lean the torso forward (up to 60 degrees), the last 60 % bend
  // the knees (up to a fifth of the height); seated, only the torso leans.
  const double max_extra = std::max(0.0, (seated_ ? 0.9 : 1.05) - lean);
  c->lean = lean + max_extra * smoothstep(b / 0.6);
  const double drop = seated_ ? 0.0 : 0.2 * model_.dims().height * smoothstep((b - 0.4) / 0.6);
  c->pelvis = pelvis - Eigen::Vector3d(0, 0, drop);
}

double PersonActor::autoBend(BodyCommand* c, const std::array<bool, 2>& has_target) const {
  // How far the torso must bend forward (then the knees) for the hand targets to come within
  // reach: for each hand the smallest bend in [0, 1] that brings its target within reach (or
  // the bend that comes closest), then the larger of the two. Per hand, so that a target that
  // bending cannot help (above the shoulder) never makes the other hand's bend jump.
  const BodyDimensions& d = model_.dims();
  const double reach = kReachMargin * (d.armUpper() + d.armLower());
  const double base_lean = c->lean;
  const Eigen::Vector3d base_pelvis = c->pelvis;
  auto excess = [&](Hand h, double b) {
    BodyCommand cmd = *c;
    applyBend(&cmd, base_lean, base_pelvis, b);
    return (c->palm[index(h)] - model_.shoulder(cmd, h)).norm() - reach;
  };
  double required = 0.0;
  for (Hand h : kHands) {
    if (!has_target[index(h)] || excess(h, 0.0) <= 0.0) continue;
    double best_b = 0.0, best_excess = excess(h, 0.0), feasible = -1.0;
    for (int i = 1; i <= 40; ++i) {
      const double b = i / 40.0;
      const double e = excess(h, b);
      if (e <= 0.0) {
        feasible = b;
        break;
      }
      if (e < best_excess) {
        best_excess = e;
        best_b = b;
      }
    }
    if (feasible >= 0.0) {
      double lo = feasible - 1.0 / 40.0, hi = feasible;
      for (int k = 0; k < 12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (excess(h, mid) <= 0.0 ? hi : lo) = mid;
      }
      best_b = hi;
    }
    required = std::max(required, best_b);
  }
  return required;
}

BodyCommand PersonActor::command(double t, const AnchorProvider& anchors, bool advance, double dt) {
  const BodyDimensions& d = model_.dims();
  BodyCommand c;
  c.visible = visible_;
  const PhaseSpec* ph = finished() ? nullptr : &phases_[phase_index_];
  double u = 1.0;
  if (ph && start_.duration > 0.0) u = std::clamp((t - start_.time) / start_.duration, 0.0, 1.0);

  // Floor pose.
  Eigen::Vector2d base = base_;
  double yaw = yaw_;
  double speed = 0.0;
  double direction = yaw;
  if (ph && start_.walk) {
    const double walk_time = start_.walk->duration();
    start_.walk->evaluate(u * walk_time, &base, &yaw, &speed, &direction);
    if (start_.duration > 0.0) speed *= walk_time / start_.duration;
  }
  double yaw_rate = 0.0;
  if (advance && dt > 0.0) {
    if (last_yaw_valid_) yaw_rate = wrapAngle(yaw - last_yaw_) / dt;
    gait_.advance(dt, speed, yaw_rate);
    last_yaw_ = yaw;
    last_yaw_valid_ = true;
    if (speed > 1e-3) step_direction_ = wrapAngle(direction - yaw);
  }

  // Posture.
  Posture posture = posture_;
  if (ph && !start_.body_keys.empty()) {
    std::vector<double> at{0.0};
    std::vector<Vector5d> values{toVector(posture_.lean, posture_.twist, posture_.pelvis)};
    for (size_t k = 0; k < ph->body.size(); ++k) {
      at.push_back(ph->body[k].at);
      const Posture& p = start_.body_keys[k];
      values.push_back(toVector(p.lean, p.twist, p.pelvis));
    }
    const Vector5d v = hermite(at, values, u);
    posture.lean = v[0];
    posture.twist = v[1];
    posture.pelvis = v.tail<3>();
  }
  current_posture_ = posture;
  const Eigen::Isometry3d floor = floorFrame(base, yaw);
  Eigen::Vector3d sway = Eigen::Vector3d::Zero();
  if (sway_m_ > 0.0) {
    const double still = 1.0 - gait_.sweepAmplitude();
    sway = floor.linear() * Eigen::Vector3d(0.4 * std::sin(2 * M_PI * 0.11 * t + sway_phase_[0]),
                                            std::sin(2 * M_PI * 0.23 * t + sway_phase_[1]), 0.0) *
           (sway_m_ * still);
  }
  c.yaw = yaw;
  c.twist = posture.twist;
  c.lean = posture.lean;
  c.pelvis = floor * Eigen::Vector3d(posture.pelvis.x(), posture.pelvis.y(), d.standing_hip_height + posture.pelvis.z()) +
             sway - Eigen::Vector3d(0, 0, gait_.pelvisDrop());

  // Feet: where the gait puts them relative to the body (nominal), planted in the world
  // while in stance so they do not slide when the body turns or speeds up.
  for (Hand side : kHands) {
    const int i = index(side);
    double forward, lift;
    gait_.foot(side, &forward, &lift);
    const double s = side == Hand::Left ? 1.0 : -1.0;
    // Feet travel along the direction of motion (sideways or backwards when stepping).
    const Eigen::Vector3d nominal3 = floor * Eigen::Vector3d(forward * std::cos(step_direction_),
                                                             s * 0.5 * d.hip_width + forward * std::sin(step_direction_), 0.0);
    const Eigen::Vector2d nominal = nominal3.head<2>();
    Foot foot = feet_[i];
    if (!feet_valid_) {
      foot.position = nominal;
      foot.yaw = yaw;
      foot.stance = true;
    } else if (!gait_.stepping()) {
      // Standing: settle under the hips (at most 0.3 m/s), the foot turned with the body.
      const Eigen::Vector2d gap = nominal - foot.position;
      const double max_move = 0.3 * dt;
      foot.position += gap.norm() > max_move ? Eigen::Vector2d(gap.normalized() * max_move) : gap;
      foot.yaw += std::clamp(wrapAngle(yaw - foot.yaw), -2.0 * dt, 2.0 * dt);
      foot.stance = true;
      lift = 0.0;
    } else if (gait_.inStance(side)) {
      foot.stance = true;  // planted
    } else {
      if (foot.stance) {
        foot.liftoff = foot.position;
        foot.liftoff_yaw = foot.yaw;
        foot.stance = false;
      }
      const double u = smoothstep(gait_.swingFraction(side));
      foot.position = foot.liftoff + (nominal - foot.liftoff) * u;
      foot.yaw = foot.liftoff_yaw + wrapAngle(yaw - foot.liftoff_yaw) * u;
    }
    if (advance) feet_[i] = foot;
    c.ankle[i] = Eigen::Vector3d(foot.position.x(), foot.position.y(), d.ankle_height + lift);
    c.foot_yaw[i] = foot.yaw;
  }
  if (advance) feet_valid_ = true;

  // Hands: targets of this phase's tracks, else the hold points, else hanging.
  // Temporarily place the state so body anchors see this moment's floor pose.
  const Eigen::Vector2d saved_base = base_;
  const double saved_yaw = yaw_;
  const Posture saved_posture = posture_;
  base_ = base;
  yaw_ = yaw;
  posture_ = posture;
  std::array<bool, 2> targeted = {false, false};
  auto evaluateHands = [&](BodyCommand* cmd, double u) {
    for (Hand h : kHands) {
      const int i = index(h);
      const HandState& hs = hands_[i];
      const HandTrack* track = ph ? &ph->hands[i] : nullptr;
      Eigen::Vector3d hold_point;
      bool hold_free = hs.free;
      if (!hold_free) {
        const auto f = resolve(hs.hold.anchor, anchors);
        hold_point = f ? *f * hs.hold.offset : start_.palm[i];
      } else {
        hold_point = freePalm(*cmd, h);
      }
      Eigen::Vector3d palm = hold_point;
      Eigen::Vector3d tilt = hs.tilt_deg;
      double swivel = hs.swivel;
      bool any_free = hold_free;
      bool free_involved = hold_free;
      if (track && track->active()) {
        std::vector<double> at{0.0};
        Eigen::Vector3d from = start_.palm[i];
        if (start_.palm_in_key_frame[i]) {
          if (const auto f = resolve(start_.palm_in_key_frame[i]->anchor, anchors))
            from = *f * start_.palm_in_key_frame[i]->offset;
        }
        std::vector<Eigen::Vector3d> points{from};
        std::vector<double> tilt_at{0.0};
        std::vector<Eigen::Vector3d> tilts{start_.tilt_deg[i]};
        bool positional = false;
        bool last_free = false;
        double last_at = 0.0;
        for (size_t k = 0; k < track->keys.size(); ++k) {
          const HandKey& key = track->keys[k];
          if (key.free || key.point) {
            positional = true;
            at.push_back(key.at);
            last_at = key.at;
            last_free = key.free;
            if (key.free) {
              points.push_back(freePalm(*cmd, h));
              free_involved = true;
            } else {
              std::optional<Eigen::Isometry3d> f;
              if (k < start_.latched[i].size() && start_.latched[i][k]) f = start_.latched[i][k];
              if (!f) f = resolve(key.point->anchor, anchors);
              points.push_back(f ? *f * key.point->offset : points.back());
            }
          }
          if (key.tilt_deg) {
            tilt_at.push_back(key.at);
            tilts.push_back(*key.tilt_deg);
          }
        }
        if (positional) {
          palm = hermite(at, points, u);
          // Only a hand that has arrived at hanging is free of the bend; on its way down it
          // still counts, so the torso straightens up no faster than the hand comes back.
          any_free = last_free && u >= last_at;
        } else if (track->arc && start_.arc_pivot[i]) {
          const Eigen::Vector3d pivot = *start_.arc_pivot[i];
          const double angle = track->arc->angle_deg * kDeg * smoothstep(u);
          palm = pivot + rotZ(angle) * (start_.palm[i] - pivot);
          any_free = false;
        } else if (!hold_free) {
          palm = hold_point;
        }
        if (!positional && !track->arc && hold_free) any_free = true;
        if (tilts.size() > 1) tilt = hermite(tilt_at, tilts, u);
        if (track->oscillate) {
          const Oscillation& o = *track->oscillate;
          std::optional<Eigen::Isometry3d> f = start_.osc_frame[i];
          if (!f) f = resolve(o.frame, anchors);
          if (f) {
            const double fade = smoothstep(u / 0.15) * smoothstep((1.0 - u) / 0.15);
            const double phase = 2.0 * M_PI * o.cycles * u;
            palm += f->linear() * (o.axis * (o.amplitude * std::sin(phase)) + o.axis2 * (o.amplitude2 * std::cos(phase))) * fade;
          }
        }
        if (track->swivel_deg) swivel = start_.swivel[i] + (*track->swivel_deg * kDeg - start_.swivel[i]) * smoothstep(u);
      }
      cmd->palm[i] = palm;
      cmd->swivel[i] = swivel;
      cmd->grip_rotation[i] = rotZ(cmd->yaw + cmd->twist) * tiltRotation(tilt);
      current_tilt_[i] = tilt;
      current_swivel_[i] = swivel;
      targeted[i] = !any_free;
      hanging_[i] = any_free || free_involved;
    }
  };
  // Bend forward where the targets need it (rate-limited, so the torso never jumps). The
  // need is judged with hanging hands hanging from the upright torso (so a hand on its way
  // down never holds the torso bent); the final targets hang from the torso as it is bent.
  auto bent = [&](const BodyCommand& upright, double b) {
    BodyCommand out = upright;
    applyBend(&out, upright.lean, upright.pelvis, b);
    return out;
  };
  // Anticipating a little, as people start bending before the hand gets there.
  double required = 0.0;
  if (ph && start_.duration > 0.0) {
    BodyCommand ahead = c;
    evaluateHands(&ahead, std::min(1.0, u + kBendLookahead / start_.duration));
    required = autoBend(&ahead, targeted);
  }
  evaluateHands(&c, u);
  required_bend_ = std::max(required, autoBend(&c, targeted));
  if (advance && dt > 0.0) bend_ += std::clamp(required_bend_ - bend_, -kBendRate * dt, kBendRate * dt);
  c = bent(c, bend_);
  evaluateHands(&c, u);
  base_ = saved_base;
  yaw_ = saved_yaw;
  posture_ = saved_posture;

  // Legs must reach the feet: lower the pelvis where a stride would overstretch them.
  for (Hand side : kHands) {
    const Eigen::Vector3d hip = model_.hip(c, side);
    const Eigen::Vector3d& ankle = c.ankle[index(side)];
    const double horizontal = std::hypot(hip.x() - ankle.x(), hip.y() - ankle.y());
    const double leg = 0.995 * d.legLength();
    if (horizontal < leg) c.pelvis.z() = std::min(c.pelvis.z(), ankle.z() + std::sqrt(leg * leg - horizontal * horizontal));
  }

  // Gaze: the head turns towards the target at a bounded angular speed (a new target never
  // makes it snap round).
  std::optional<std::string> look = look_;
  if (ph && ph->look) look = *ph->look == "ahead" ? std::nullopt : std::optional<std::string>(*ph->look);
  const Eigen::Vector3d eye = model_.neckBase(c) + Eigen::Vector3d(0, 0, d.neck + 0.9 * d.head_radius);
  Eigen::Vector3d target = floorFrame(base, yaw + posture.twist) * Eigen::Vector3d(2.0, 0.0, 0.85 * d.height);
  if (look) {
    if (const auto f = resolve(*look, anchors)) target = f->translation();
  }
  const Eigen::Vector3d to = target - eye;
  // Within the neck's reach of the torso heading, so a target passing behind the person
  // makes the head turn across the front instead of flipping.
  const double heading = yaw + posture.twist;
  const double want_yaw = heading + std::clamp(wrapAngle(std::atan2(to.y(), to.x()) - heading), -1.15, 1.15);
  const double want_pitch = std::atan2(to.z(), std::max(1e-6, std::hypot(to.x(), to.y())));
  double gaze_yaw = gaze_yaw_, gaze_pitch = gaze_pitch_;
  if (!gaze_valid_) {
    gaze_yaw = want_yaw;
    gaze_pitch = want_pitch;
  } else if (advance) {
    gaze_yaw += std::clamp(wrapAngle(want_yaw - gaze_yaw), -kGazeRate * dt, kGazeRate * dt);
    gaze_pitch += std::clamp(want_pitch - gaze_pitch, -kGazeRate * dt, kGazeRate * dt);
  }
  if (advance) {
    gaze_yaw_ = gaze_yaw;
    gaze_pitch_ = gaze_pitch;
    gaze_valid_ = true;
  }
  c.has_look = true;
  c.look_at = eye + 2.0 * Eigen::Vector3d(std::cos(gaze_pitch) * std::cos(gaze_yaw),
                                          std::cos(gaze_pitch) * std::sin(gaze_yaw), std::sin(gaze_pitch));
  current_base_ = base;
  current_yaw_ = yaw;
  return c;
}

void PersonActor::finishPhase(const AnchorProvider& anchors, double t_end) {
  const PhaseSpec& ph = phases_[phase_index_];
  last_command_ = command(t_end, anchors, false, 0.0);
  pose_ = model_.pose(last_command_);
  base_ = current_base_;
  yaw_ = current_yaw_;
  posture_ = current_posture_;
  if (ph.look) look_ = *ph.look == "ahead" ? std::nullopt : std::optional<std::string>(*ph.look);
  for (const BodyKey& key : ph.body) {
    if (key.sit) seated_ = true;
    if (key.stand) seated_ = false;
  }
  const double u = start_.duration > 0.0 ? std::clamp((t_end - start_.time) / start_.duration, 0.0, 1.0) : 1.0;
  for (Hand h : kHands) {
    const int i = index(h);
    const HandTrack& track = ph.hands[i];
    HandState& hs = hands_[i];
    hs.tilt_deg = current_tilt_[i];
    hs.swivel = current_swivel_[i];
    if (!track.active()) continue;
    // Which frame the hand keeps to from now on: the last key's anchor reached so far.
    std::string reference = hs.free ? std::string("body:base") : hs.hold.anchor;
    bool free = hs.free;
    for (const HandKey& key : track.keys) {
      if (key.at > u + 1e-9 && u < 1.0) break;
      if (key.free) {
        free = true;
      } else if (key.point) {
        free = false;
        reference = key.point->anchor;
      }
    }
    if (track.arc) {
      free = false;
      reference = track.arc->pivot;
    }
    if (free && u >= 1.0) {
      hs.free = true;
      continue;
    }
    if (free) reference = "body:base";  // cut off on the way down: hold where the hand is
    if (isHeld(reference)) reference = "world";
    const auto f = resolve(reference, anchors);
    hs.free = false;
    hs.hold = f ? AnchorPoint{reference, f->inverse() * last_command_.palm[i]}
                : AnchorPoint{"world", last_command_.palm[i]};
  }
}

void PersonActor::step(double dt, const AnchorProvider& anchors, InteractionSink& sink) {
  time_ += dt;
  while (!finished()) {
    const double end = start_.time + start_.duration;
    const double u = start_.duration > 0.0 ? std::clamp((time_ - start_.time) / start_.duration, 0.0, 1.0) : 1.0;
    fireEvents(u, anchors, sink);
    if (time_ < end) break;
    finishPhase(anchors, end);
    if (phase_index_ + 1 >= phases_.size()) {
      phase_index_ = phases_.size();
      break;
    }
    enterPhase(phase_index_ + 1, end, anchors, sink);
  }
  last_command_ = command(time_, anchors, true, dt);
  pose_ = model_.pose(last_command_);
  if (!finished()) {
    for (Hand h : kHands) {
      const int i = index(h);
      const LimbReport& arm = pose_.arms[i];
      // Scripted targets must be reachable; a hand on its way to hanging may lag a little.
      if (!hanging_[i] && !arm.reachable && arm.clamp_distance > kUnreachableTol && !start_.reported_unreachable[i]) {
        start_.reported_unreachable[i] = true;
        std::ostringstream s;
        s << handName(h) << " hand target out of reach by " << arm.clamp_distance << " m";
        error(s.str());
      }
    }
  }
  sink.updatePerson(PersonFrame{time_, dt, &pose_});
}

}  // namespace person
}  // namespace bala
