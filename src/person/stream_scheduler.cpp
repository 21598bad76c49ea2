#include "bala/person/stream_scheduler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bala/person/rng.h"

namespace bala {
namespace person {

namespace {

const char* const kTransition = "transition";

PhaseSpec transitionPhase(double duration) {
  PhaseSpec p;
  p.name = kTransition;
  p.duration = duration;
  return p;
}

PhaseSpec walkTo(const Eigen::Vector2d& xy, std::optional<double> yaw) {
  PhaseSpec p = transitionPhase(0.0);
  WalkTrack w;
  w.goal = AnchorPoint{"world", Eigen::Vector3d(xy.x(), xy.y(), 0.0)};
  if (yaw) w.yaw_deg = *yaw * 180.0 / M_PI;  // "world" has heading 0
  p.walk = w;
  p.look = "ahead";
  return p;
}

// A free floor point from which a standing person reaches `target`, nearest to `from`.
Eigen::Vector2d standPoseNear(const Eigen::Vector3d& target, const FloorMap& map, const Eigen::Vector2d& from,
                              double* yaw) {
  const Eigen::Vector2d t = target.head<2>();
  Eigen::Vector2d best = t + (from - t).normalized() * 0.5;
  double best_cost = 1e9;
  for (double radius : {0.42, 0.5, 0.6}) {
    for (int k = 0; k < 24; ++k) {
      const double a = 2.0 * M_PI * k / 24;
      const Eigen::Vector2d c = t + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
      if (map.clearance(c) < 0.22) continue;
      const double cost = (c - from).norm() + 2.0 * (radius - 0.42);
      if (cost < best_cost) {
        best_cost = cost;
        best = c;
      }
    }
  }
  *yaw = std::atan2(t.y() - best.y(), t.x() - best.x());
  return best;
}

}  // namespace

bool parseScheduleMode(const std::string& text, ScheduleSpec::Mode* mode) {
  if (text == "list") {
    *mode = ScheduleSpec::Mode::List;
  } else if (text == "random") {
    *mode = ScheduleSpec::Mode::Random;
  } else if (text == "repeat") {
    *mode = ScheduleSpec::Mode::Repeat;
  } else {
    return false;
  }
  return true;
}

bool parseWorldVariation(const std::string& text, ScheduleSpec::WorldVariation* variation) {
  if (text == "stream") {
    *variation = ScheduleSpec::WorldVariation::Stream;
  } else if (text == "performance") {
    *variation = ScheduleSpec::WorldVariation::Performance;
  } else if (text == "none") {
    *variation = ScheduleSpec::WorldVariation::None;
  } else {
    return false;
  }
  return true;
}

const char* worldVariationName(ScheduleSpec::WorldVariation variation) {
  switch (variation) {
    case ScheduleSpec::WorldVariation::Stream:
      return "stream";
    case ScheduleSpec::WorldVariation::Performance:
      return "performance";
    case ScheduleSpec::WorldVariation::None:
      return "none";
  }
  return "none";
}

// ---------------------------------------------------------------- ClipPlayer

ClipPlayer::ClipPlayer(const SceneLibrary& library, const std::string& scene, std::uint32_t seed,
                       const ClipVariation& variation, AnchorProvider& anchors, InteractionSink& sink)
    : performance_(makePerformance(library.get(scene), seed, variation)),
      actor_(variation.person.body, variation.person.speed_scale, variation.person.sway_m, seed),
      anchors_(anchors), sink_(sink) {
  sink_.beginClip(variation);
  actor_.placeAt(performance_, anchors_, sink_);
  std::vector<PhaseSpec> planned = actor_.planPhases(performance_.phases, actor_.base(), actor_.yaw(), anchors_);
  duration_ = PersonActor::totalDuration(planned);
  actor_.play(std::move(planned), anchors_, sink_);
}

void ClipPlayer::step(double dt) { actor_.step(dt, anchors_, sink_); }

GroundTruth ClipPlayer::groundTruth() const {
  GroundTruth g;
  g.scene = performance_.scene;
  g.clip_id = performance_.clip_id;
  g.seed = performance_.seed;
  g.phase = actor_.phaseName();
  g.start = 0.0;
  g.end = duration_;
  return g;
}

// ---------------------------------------------------------------- StreamScheduler

StreamScheduler::StreamScheduler(const SceneLibrary& library, const VariationRanges& ranges,
                                 const ScheduleSpec& schedule, AnchorProvider& anchors, InteractionSink& sink)
    : library_(library), ranges_(ranges), schedule_(schedule), anchors_(anchors), sink_(sink),
      stream_person_(samplePerson(ranges.person, schedule.person_seed)),
      stream_variation_(sampleClipVariation(ranges, schedule.person_seed)),
      actor_(stream_person_.body, stream_person_.speed_scale, stream_person_.sway_m, schedule.person_seed) {
  for (const std::string& s : schedule_.scenes) library_.get(s);  // throws on unknown names
  if (schedule_.mode == ScheduleSpec::Mode::Repeat) {
    if (schedule_.scenes.size() != 1) throw std::invalid_argument("schedule 'repeat' needs exactly one scene");
    repeat_scene_ = schedule_.scenes[0];
  }
  if (schedule_.mode == ScheduleSpec::Mode::List && schedule_.scenes.empty())
    throw std::invalid_argument("schedule 'list' needs at least one scene");
  // The stream's one look, before anything is placed: every performance's anchors are read in it.
  if (schedule_.world_variation == ScheduleSpec::WorldVariation::Stream) sink_.beginClip(stream_variation_);
  // The first performance starts where it starts: no transition.
  const std::string scene = nextScheduledScene();
  prepare(scene, nextSeed());
  ++counter_;
  if (schedule_.appearance_per_clip) actor_.setBody(variation_.person.body, variation_.person.speed_scale);
  actor_.placeAt(*performance_, anchors_, sink_);
  planned_ = actor_.planPhases(performance_->phases, actor_.base(), actor_.yaw(), anchors_);
  truth_.start = actor_.time();
  truth_.end = truth_.start + PersonActor::totalDuration(planned_);
  beginPerformance();
}

std::string StreamScheduler::nextScheduledScene() {
  switch (schedule_.mode) {
    case ScheduleSpec::Mode::List: {
      const std::string s = schedule_.scenes[list_position_ % schedule_.scenes.size()];
      list_position_ = (list_position_ + 1) % schedule_.scenes.size();
      return s;
    }
    case ScheduleSpec::Mode::Repeat:
      return repeat_scene_;
    case ScheduleSpec::Mode::Random: {
      const std::vector<std::string> pool = schedule_.scenes.empty() ? library_.names() : schedule_.scenes;
      Rng rng(schedule_.order_seed, "schedule", counter_);
      std::string s = pool[rng.below(pool.size())];
      if (s == previous_scene_ && pool.size() > 1) {  // no scene twice in a row
        const auto it = std::find(pool.begin(), pool.end(), s);
        s = pool[(static_cast<size_t>(it - pool.begin()) + 1 + rng.below(pool.size() - 1)) % pool.size()];
      }
      return s;
    }
  }
  return repeat_scene_;
}

void StreamScheduler::prepare(const std::string& scene, std::uint32_t seed) {
  variation_ = sampleClipVariation(ranges_, seed);
  if (!schedule_.appearance_per_clip) {
    // One person for the whole stream; the performance seed still varies timing and start.
    variation_.person.body = stream_person_.body;
    variation_.person.speed_scale = stream_person_.speed_scale;
    variation_.person.sway_m = stream_person_.sway_m;
  }
  performance_ = std::make_unique<Performance>(makePerformance(library_.get(scene), seed, variation_));
  truth_.scene = performance_->scene;
  truth_.clip_id = performance_->clip_id;
  truth_.seed = performance_->seed;
  previous_scene_ = scene;
  // WorldVariation::Performance: the world takes this performance's look and placement now,
  // before the walk over is planned (so the person walks to the objects where they now are), as
  // the exporter's clip of the seed. Stream and None: the world keeps the look it has.
  if (schedule_.world_variation == ScheduleSpec::WorldVariation::Performance) sink_.beginClip(variation_);
}

const ClipVariation* StreamScheduler::worldVariation() const {
  switch (schedule_.world_variation) {
    case ScheduleSpec::WorldVariation::Stream:
      return &stream_variation_;
    case ScheduleSpec::WorldVariation::Performance:
      return &variation_;
    case ScheduleSpec::WorldVariation::None:
      return nullptr;
  }
  return nullptr;
}

std::vector<PhaseSpec> StreamScheduler::transitionPhases() {
  std::vector<PhaseSpec> phases;
  const Performance& next = *performance_;
  Eigen::Vector2d here = actor_.base();
  const FloorMap map = anchors_.floorMap();

  // Coming back into the room: enter where people leave it.
  if (!actor_.visible() && next.start.visible) {
    if (const auto exit = anchors_.anchor("room_exit")) {
      const Eigen::Vector2d at = exit->translation().head<2>();
      actor_.moveWhileInvisible(at, std::atan2(-exit->linear()(1, 0), -exit->linear()(0, 0)));
      here = at;
    }
    PhaseSpec appear = transitionPhase(0.1);
    appear.visible = true;
    phases.push_back(appear);
  }
  // Hands: put back what the next scene does not start with.
  for (Hand h : kHands) {
    const std::string held = actor_.held()[index(h)];
    if (held.empty() || next.setup.held[index(h)] == held) continue;
    const auto home = anchors_.anchor(held + "_home");
    if (actor_.seated() && home) {
      PhaseSpec stand = transitionPhase(1.4);
      BodyKey key;
      key.stand = true;
      stand.body.push_back(key);
      phases.push_back(stand);
    }
    if (home) {
      double yaw;
      const Eigen::Vector2d stand_at = standPoseNear(home->translation(), map, here, &yaw);
      phases.push_back(walkTo(stand_at, yaw));
      here = stand_at;
      PhaseSpec reach = transitionPhase(1.0);
      HandKey key;
      key.point = AnchorPoint{held + "_home", Eigen::Vector3d::Zero()};
      reach.hands[index(h)].keys.push_back(key);
      reach.look = held + "_home";
      phases.push_back(reach);
    }
    PhaseSpec release = transitionPhase(0.3);
    PhaseEvent e;
    e.type = EventType::Release;
    e.hand = h;
    release.events.push_back(e);
    phases.push_back(release);
  }
  Eigen::Vector2d start_xy;
  double start_yaw;
  const bool start_known = actor_.startPose(next, anchors_, &start_xy, &start_yaw);
  // Stand up unless staying on the same seat.
  bool seated = actor_.seated();
  for (const PhaseSpec& p : phases)
    for (const BodyKey& k : p.body)
      if (k.stand) seated = false;
  const bool same_seat = next.start.sit && start_known && (start_xy - here).norm() < 0.05;
  if (seated && !same_seat) {
    PhaseSpec stand = transitionPhase(1.4);
    BodyKey key;
    key.stand = true;
    stand.body.push_back(key);
    phases.push_back(stand);
  }
  // Free hands (those not holding what the next scene starts with) hang down.
  {
    PhaseSpec relax = transitionPhase(0.9);
    for (Hand h : kHands) {
      HandKey key;
      key.free = true;
      relax.hands[index(h)].keys.push_back(key);
    }
    phases.push_back(relax);
  }
  // Pick up what the next scene starts with in hand, where it lies now (not conjured into the hand).
  for (Hand h : kHands) {
    const std::string& want = next.setup.held[index(h)];
    if (want.empty() || actor_.held()[index(h)] == want) continue;
    const auto object = anchors_.anchor(want);
    if (!object) continue;  // the world's attach() will have to place it
    double yaw;
    const Eigen::Vector2d stand_at = standPoseNear(object->translation(), map, here, &yaw);
    phases.push_back(walkTo(stand_at, yaw));
    here = stand_at;
    PhaseSpec reach = transitionPhase(1.0);
    HandKey key;
    key.point = AnchorPoint{want, Eigen::Vector3d::Zero()};
    reach.hands[index(h)].keys.push_back(key);
    reach.look = want;
    phases.push_back(reach);
    PhaseSpec grasp = transitionPhase(0.3);
    PhaseEvent e;
    e.type = EventType::Grasp;
    e.hand = h;
    e.object = want;
    grasp.events.push_back(e);
    phases.push_back(grasp);
    PhaseSpec carry = transitionPhase(0.8);
    HandKey held;
    held.point = next.start.hands[index(h)]
                     ? *next.start.hands[index(h)]
                     : AnchorPoint{"body:base", Eigen::Vector3d(0.3, h == Hand::Left ? 0.2 : -0.2, 1.0)};
    carry.hands[index(h)].keys.push_back(held);
    phases.push_back(carry);
  }
  if (!next.start.visible) {
    if (const auto exit = anchors_.anchor("room_exit")) {
      phases.push_back(walkTo(exit->translation().head<2>(), std::atan2(exit->linear()(1, 0), exit->linear()(0, 0))));
    }
    PhaseSpec vanish = transitionPhase(0.1);
    vanish.visible = false;
    phases.push_back(vanish);
    return phases;
  }
  if (start_known && !(same_seat && seated)) {
    if (next.start.sit) {
      // Stand in front of the seat with the back to it, then sit down.
      const auto seat = anchors_.anchor(*next.start.sit);
      if (seat) {
        const Eigen::Vector3d front = *seat * Eigen::Vector3d(0.4, 0.0, 0.0);
        phases.push_back(walkTo(front.head<2>(), std::atan2(seat->linear()(1, 0), seat->linear()(0, 0))));
        PhaseSpec sit = transitionPhase(1.6);
        BodyKey lean, down;
        lean.at = 0.45;
        lean.lean_deg = 30.0;
        down.sit = *next.start.sit;
        sit.body = {lean, down};
        phases.push_back(sit);
      }
    } else {
      phases.push_back(walkTo(start_xy, start_yaw));
    }
  }
  // Hands to where the next scene starts them.
  PhaseSpec hands = transitionPhase(0.5);
  bool any = false;
  for (Hand h : kHands) {
    if (!next.start.hands[index(h)]) continue;
    HandKey key;
    key.point = *next.start.hands[index(h)];
    hands.hands[index(h)].keys.push_back(key);
    any = true;
  }
  if (any) phases.push_back(hands);
  return phases;
}

void StreamScheduler::beginTransition() {
  if (schedule_.appearance_per_clip) actor_.setBody(variation_.person.body, variation_.person.speed_scale);
  std::vector<PhaseSpec> transition = actor_.planPhases(transitionPhases(), actor_.base(), actor_.yaw(), anchors_);
  const double transition_time = PersonActor::totalDuration(transition);
  // The performance is planned from its start pose.
  Eigen::Vector2d start_xy = actor_.base();
  double start_yaw = actor_.yaw();
  actor_.startPose(*performance_, anchors_, &start_xy, &start_yaw);
  planned_ = actor_.planPhases(performance_->phases, start_xy, start_yaw, anchors_);
  truth_.start = actor_.time() + transition_time;
  truth_.end = truth_.start + PersonActor::totalDuration(planned_);
  truth_.phase = kTransition;
  stage_ = Stage::Transition;
  actor_.play(std::move(transition), anchors_, sink_);
  if (actor_.finished()) beginPerformance();
}

void StreamScheduler::beginPerformance() {
  stage_ = Stage::Performing;
  actor_.applySetup(*performance_, anchors_, sink_);
  // The plan made at the transition's start keeps the announced end time.
  truth_.start = actor_.time();
  truth_.end = truth_.start + PersonActor::totalDuration(planned_);
  actor_.play(planned_, anchors_, sink_);
  truth_.phase = actor_.phaseName();
}

void StreamScheduler::step(double dt) {
  actor_.step(dt, anchors_, sink_);
  for (int guard = 0; guard < 4 && actor_.finished(); ++guard) {
    if (stage_ == Stage::Transition) {
      beginPerformance();
    } else {
      prepare(nextScheduledScene(), nextSeed());
      ++counter_;
      beginTransition();
    }
  }
  truth_.phase = stage_ == Stage::Transition ? kTransition : actor_.phaseName();
}

bool StreamScheduler::setScene(const std::string& scene, std::uint32_t seed, std::string* error) {
  if (!library_.find(scene)) {
    std::string known;
    for (const std::string& n : library_.names()) known += (known.empty() ? "" : ", ") + n;
    if (error) *error = "unknown scene '" + scene + "' (known: " + known + ")";
    return false;
  }
  if (seed == 0) {
    seed = nextSeed();
    ++counter_;
  }
  if (schedule_.mode == ScheduleSpec::Mode::List) {
    const auto it = std::find(schedule_.scenes.begin(), schedule_.scenes.end(), scene);
    if (it != schedule_.scenes.end())
      list_position_ = (static_cast<size_t>(it - schedule_.scenes.begin()) + 1) % schedule_.scenes.size();
  } else if (schedule_.mode == ScheduleSpec::Mode::Repeat) {
    repeat_scene_ = scene;
  }
  prepare(scene, seed);
  beginTransition();
  return true;
}

bool StreamScheduler::demonstrate(const std::string& scene, std::uint32_t seed, double* start, double* end,
                                  std::string* error) {
  if (!library_.find(scene)) return setScene(scene, seed, error);  // same message
  if (seed == 0) {
    seed = nextSeed();
    ++counter_;
  }
  prepare(scene, seed);
  beginTransition();
  if (start) *start = truth_.start;
  if (end) *end = truth_.end;
  return true;
}

}  // namespace person
}  // namespace bala
