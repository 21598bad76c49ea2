// The person in the Bullet world: every anchor the scripts use exists, all 22 scenes run to
// completion without script errors, the door swings and the phone rises because the hand's
// constraint pulls them (bounded change per physics step, only while held), the chair is
// pushed, the lamp lights, and a clip is deterministic under its seed (bit-identical frames).
// The live person (PersonStream): stepped with the physics, seen by the head camera, the
// same seed gives the same stream, set_scene / demonstrate switch at once, bad schedules fail.
#include <gtest/gtest.h>

#include <cmath>

#include "bala/person/scene_spec.h"
#include "bala/person/variations.h"
#include "bala/standin/clip_renderer.h"
#include "bala/standin/person_stream.h"
#include "bala/standin/person_world.h"

#include "person_test_data.h"
#include "standin_test_data.h"

using namespace bala::standin;
using bala::person::ClipPlayer;
using bala::person::ClipVariation;
using bala::person::Hand;

namespace {
using namespace bala::person::test;   // library(), ranges()
using namespace bala::standin::test;  // robot(), settings()

std::string errorText(const std::vector<bala::person::ScriptError>& errors) {
  std::string s;
  for (const auto& e : errors) s += "  " + e.phase + ": " + e.message + "\n";
  return s;
}

// Plays a clip in the Bullet world, the person stepped with every physics step; `each` runs
// after every physics step.
void runClip(const std::string& scene, std::uint32_t seed,
             const std::function<void(const ClipPlayer&, World&, PersonWorld&)>& each,
             std::vector<bala::person::ScriptError>* errors = nullptr) {
  const ClipVariation v = bala::person::sampleClipVariation(ranges(), seed);
  World world(settings(), robot());
  PersonWorld pw(world);
  ClipPlayer player(library(), scene, seed, v, pw, pw);  // gives the world the seed's placement and colours
  const PersonEngineAttachment stepping(world, player);  // each world.step() steps the person first
  while (!player.finished() && player.time() < 30.0) {
    world.step();
    if (each) each(player, world, pw);
  }
  if (errors) *errors = player.actor().errors();
}
}  // namespace

TEST(PersonWorld, EveryAnchorTheScriptsUseExists) {
  World world(settings(), robot());
  PersonWorld pw(world);
  for (const std::string& name : library().anchorsUsed()) EXPECT_TRUE(pw.anchor(name).has_value()) << name;
  EXPECT_FALSE(pw.anchor("no_such_anchor").has_value());
  // The door opens by positive rotation about the hinge frame's z (README "Anchors").
  const Eigen::Isometry3d hinge = *pw.anchor("door_hinge");
  const Eigen::Vector3d handle = hinge.inverse() * pw.anchor("door_handle")->translation();
  EXPECT_GT(handle.x(), 0.6);             // along the closed leaf
  EXPECT_GT(handle.y(), 0.0);             // the room side
  EXPECT_LT(handle.y(), 0.1);
  EXPECT_NEAR(handle.z(), 1.0, 0.05);
}

TEST(PersonWorld, AllTwentyTwoScenesRunToCompletion) {
  ASSERT_EQ(library().scenes().size(), 22u);
  std::uint32_t seed = 300000;
  for (const auto& scene : library().scenes()) {
    std::vector<bala::person::ScriptError> errors;
    bool finished = false;
    runClip(scene.name, seed++, [&](const ClipPlayer& p, World&, PersonWorld&) { finished = p.finished(); }, &errors);
    EXPECT_TRUE(finished) << scene.name;
    EXPECT_TRUE(errors.empty()) << scene.name << ":\n" << errorText(errors);
  }
}

// The door swings because the hand pulls it through the constraint: it moves only while
// held, by a bounded angle per physics step, and the handle stays in the hand.
TEST(PersonWorld, DoorAngleFollowsTheScriptPhysically) {
  for (const std::string scene : {"open_door", "close_door"}) {
    double first = NAN, last = NAN, previous = NAN, max_step = 0.0, max_gap = 0.0, moved_free = 0.0;
    bool held = false;
    runClip(scene, 7, [&](const ClipPlayer& p, World& w, PersonWorld& pw) {
      const double angle = w.doorAngle();
      const bool holding = pw.heldBy(Hand::Right) == "door_handle";
      held = held || holding;
      if (std::isnan(first)) first = angle;
      if (!std::isnan(previous)) {
        max_step = std::max(max_step, std::abs(angle - previous));
        if (!held) moved_free = std::max(moved_free, std::abs(angle - first));
      }
      if (holding)
        max_gap = std::max(max_gap, (pw.anchor("door_handle")->translation() - p.pose().grips[1].translation()).norm());
      previous = last = angle;
    });
    EXPECT_TRUE(held) << scene;
    if (scene == "open_door") {
      EXPECT_LT(first, 0.02);
      EXPECT_GT(last, 0.7);  // about 55 degrees open
    } else {
      EXPECT_GT(first, 0.85);
      EXPECT_LT(last, 0.15);
    }
    EXPECT_LT(max_step, 0.02) << scene;   // rad per 1/240 s step: no jump
    EXPECT_LT(moved_free, 0.03) << scene;  // nothing turns it before the hand takes it (it settles)
    EXPECT_LT(max_gap, 0.05) << scene;     // the handle stays in the hand
  }
}

// The phone is lifted by the grasp: still on the table until the hand closes on it, then up
// with the hand at a bounded speed.
TEST(PersonWorld, PhoneHeightFollowsTheGraspPhysically) {
  double z0 = NAN, z_max = 0.0, max_step = 0.0, max_gap = 0.0, moved_before = 0.0;
  Eigen::Vector3d previous(NAN, NAN, NAN), start(NAN, NAN, NAN);
  bool grasped = false;
  runClip("take_phone", 8, [&](const ClipPlayer& p, World& w, PersonWorld& pw) {
    const Eigen::Vector3d phone = w.bodyPose(w.findBody("phone")).translation();
    if (std::isnan(z0)) {
      z0 = phone.z();
      start = phone;
    }
    if (pw.heldBy(Hand::Right) == "phone") grasped = true;
    if (!grasped) moved_before = std::max(moved_before, (phone - start).norm());
    if (grasped) max_gap = std::max(max_gap, (pw.anchor("phone")->translation() - p.pose().grips[1].translation()).norm());
    if (!std::isnan(previous.x())) max_step = std::max(max_step, (phone - previous).norm());
    z_max = std::max(z_max, phone.z());
    previous = phone;
  });
  EXPECT_TRUE(grasped);
  EXPECT_LT(moved_before, 0.005);
  EXPECT_GT(z_max - z0, 0.3);
  EXPECT_LT(max_step, 0.015);  // m per 1/240 s step (< 3.6 m/s)
  EXPECT_LT(max_gap, 0.05);
}

TEST(PersonWorld, ChairIsPushedAndTheLampLights) {
  Eigen::Vector3d chair0(NAN, NAN, NAN), chair1;
  runClip("push_chair", 9, [&](const ClipPlayer&, World& w, PersonWorld&) {
    chair1 = w.bodyPose(w.chairId()).translation();
    if (std::isnan(chair0.x())) chair0 = chair1;
  });
  EXPECT_GT((chair1 - chair0).head<2>().norm(), 0.2);
  EXPECT_LT(chair1.x(), chair0.x());  // forward, towards the robot
  bool lit_before = true, lit_after = false;
  runClip("turn_on_lamp", 9, [&](const ClipPlayer& p, World&, PersonWorld& pw) {
    if (p.groundTruth().phase == "approach") lit_before = pw.lampLit();
    lit_after = pw.lampLit();
  });
  EXPECT_FALSE(lit_before);
  EXPECT_TRUE(lit_after);
}

TEST(ClipRenderer, VariationsChangeTheFramesAndTheWorld) {
  ClipRenderOptions options;
  options.width = options.height = 64;
  const ClipVariation v1 = bala::person::sampleClipVariation(ranges(), 300001);
  const ClipVariation v2 = bala::person::sampleClipVariation(ranges(), 300002);
  const ClipVariation nominal = bala::person::sampleClipVariation(ranges().nominal(), 300001);
  ClipRenderer a(settings(), robot(), library(), "do_nothing", 300001, v1, options);
  ClipRenderer b(settings(), robot(), library(), "do_nothing", 300002, v2, options);
  ClipRenderer n(settings(), robot(), library(), "do_nothing", 300001, nominal, options);
  std::vector<std::uint8_t> fa, fb, fn;
  ASSERT_TRUE(a.next(&fa, nullptr));
  ASSERT_TRUE(b.next(&fb, nullptr));
  ASSERT_TRUE(n.next(&fn, nullptr));
  EXPECT_NE(fa, fb);
  EXPECT_NE(fa, fn);
  // The phone moved by its placement offset and keeps its new place as its home.
  const Eigen::Vector3d home1 = a.personWorld().anchor("phone_home")->translation();
  const Eigen::Vector3d home2 = b.personWorld().anchor("phone_home")->translation();
  EXPECT_GT((home1 - home2).head<2>().norm(), 1e-3);
  EXPECT_LT((home1 - home2).head<2>().norm(), 0.2);
  EXPECT_NE(a.world().lighting().lights[0].colour, b.world().lighting().lights[0].colour);
}

TEST(ClipRenderer, SameSeedSameFramesBitForBit) {
  const ClipVariation v = bala::person::sampleClipVariation(ranges(), 300123);
  ClipRenderOptions options;
  options.width = options.height = 96;
  options.rate_hz = 10.0;
  ClipRenderer a(settings(), robot(), library(), "wipe_table", 300123, v, options);
  ClipRenderer b(settings(), robot(), library(), "wipe_table", 300123, v, options);
  std::vector<std::uint8_t> fa, fb, first;
  ClipFrame ga, gb;
  int frames = 0;
  bool person_seen = false, differs = false;
  while (frames < 40 && a.next(&fa, &ga)) {
    ASSERT_TRUE(b.next(&fb, &gb));
    ASSERT_EQ(fa, fb) << "frame " << frames;
    EXPECT_EQ(ga.phase, gb.phase);
    if (ga.visible.count("person") && ga.visible.at("person") > 0.01) person_seen = true;
    if (frames == 0) first = fa;
    else if (fa != first) differs = true;
    ++frames;
  }
  EXPECT_EQ(frames, 40);
  EXPECT_TRUE(person_seen);
  EXPECT_TRUE(differs);  // the person moves
}

// ---------------------------------------------------------------- the live person (PersonStream)

bala::person::ScheduleSpec liveSchedule(bala::person::ScheduleSpec::Mode mode, std::vector<std::string> scenes,
                                        std::uint64_t seed) {
  bala::person::ScheduleSpec spec;
  spec.mode = mode;
  spec.scenes = std::move(scenes);
  spec.order_seed = spec.person_seed = seed;
  return spec;
}

struct Change {  // one ground-truth state of a stream, from when it began
  std::string clip_id, phase;
  std::uint64_t step;
  bool operator==(const Change& o) const { return clip_id == o.clip_id && phase == o.phase && step == o.step; }
};

// Steps the world (and with it the person) for `seconds`; the ground truth's changes.
std::vector<Change> runStream(World& world, const PersonStream& stream, double seconds) {
  std::vector<Change> changes;
  const std::uint64_t steps = static_cast<std::uint64_t>(seconds / world.stepSize());
  for (std::uint64_t i = 0; i < steps; ++i) {
    world.step();
    const bala::person::GroundTruth& g = stream.groundTruth();
    if (changes.empty() || changes.back().clip_id != g.clip_id || changes.back().phase != g.phase)
      changes.push_back({g.clip_id, g.phase, world.stepCount()});
  }
  return changes;
}

TEST(PersonStream, ThePersonStepsWithThePhysicsInViewOfTheHeadCamera) {
  World world(settings(), robot());
  PersonStream stream(world, library(), ranges(), liveSchedule(bala::person::ScheduleSpec::Mode::List, {"wave_hand"}, 3));
  EXPECT_EQ(stream.groundTruth().clip_id, "wave_hand-200000");
  ASSERT_EQ(stream.skeleton().size(), 15u);
  EXPECT_EQ(stream.skeleton()[0].first, "head");
  EXPECT_EQ(stream.skeleton()[5].first, "left_hand");
  // Walks up, raises the hand, then waves: from there the hand moves, the head stays.
  while (stream.groundTruth().phase != "wave" && stream.time() < 6.0) world.step();
  ASSERT_EQ(stream.groundTruth().phase, "wave");
  const Eigen::Vector3d head0 = stream.skeleton()[0].second.translation();
  double hand_travel = 0.0, person_in_view = 0.0;
  Eigen::Vector3d previous_hand[2] = {stream.skeleton()[5].second.translation(), stream.skeleton()[8].second.translation()};
  RenderTarget target;
  for (int frame = 0; frame < 45; ++frame) {  // 1.5 s at the head camera's 30 Hz
    world.advance(1.0 / 30.0);
    EXPECT_NEAR(stream.time(), world.time(), 1e-9);  // one person step per physics step
    const std::vector<SkeletonFrame> joints = stream.skeleton();
    for (int h = 0; h < 2; ++h) {
      const Eigen::Vector3d hand = joints[h == 0 ? 5 : 8].second.translation();
      hand_travel += (hand - previous_hand[h]).norm();
      previous_hand[h] = hand;
    }
    if (frame % 15 == 0) {
      RenderOptions options = world.renderOptions("head_camera");
      options.object_ids = true;
      world.render("head_camera", 160, 100, options, &target);
      const auto labels = stream.personWorld().visibleLabels(target);
      if (labels.count("person")) person_in_view = std::max(person_in_view, labels.at("person"));
    }
  }
  EXPECT_GT(hand_travel, 0.1) << "a waving hand moves";
  EXPECT_LT((stream.skeleton()[0].second.translation() - head0).norm(), 0.1) << "while the person stays in place";
  EXPECT_EQ(stream.groundTruth().phase, "wave");
  EXPECT_GT(person_in_view, 0.02) << "the head camera sees the person";
  EXPECT_TRUE(stream.errors().empty());
}

TEST(PersonStream, SameSeedSameSequenceAndTheSwitchesOfTheServices) {
  using Mode = bala::person::ScheduleSpec::Mode;
  World world_a(settings(), robot()), world_b(settings(), robot()), world_c(settings(), robot());
  PersonStream a(world_a, library(), ranges(), liveSchedule(Mode::Random, {}, 11));
  PersonStream b(world_b, library(), ranges(), liveSchedule(Mode::Random, {}, 11));
  PersonStream c(world_c, library(), ranges(), liveSchedule(Mode::Random, {}, 12));
  const std::vector<Change> seq_a = runStream(world_a, a, 12.0);
  const std::vector<Change> seq_b = runStream(world_b, b, 12.0);
  const std::vector<Change> seq_c = runStream(world_c, c, 12.0);
  ASSERT_GE(seq_a.size(), 3u);
  EXPECT_TRUE(seq_a == seq_b) << "same seed, same performances, phases and times";
  EXPECT_FALSE(seq_a == seq_c) << "another seed, another stream";

  // /standin/set_scene: an unknown scene changes nothing; a known one switches at once.
  const bala::person::GroundTruth before = a.groundTruth();
  std::string error;
  EXPECT_FALSE(a.setScene("juggle", 0, &error));
  EXPECT_NE(error.find("wipe_table"), std::string::npos) << error;
  EXPECT_EQ(a.groundTruth().clip_id, before.clip_id);
  EXPECT_EQ(a.groundTruth().phase, before.phase);
  ASSERT_TRUE(a.setScene("open_door", 250000, &error)) << error;
  EXPECT_EQ(a.groundTruth().clip_id, "open_door-250000");
  EXPECT_EQ(a.groundTruth().phase, "transition");
  double start = 0.0, end = 0.0;
  ASSERT_TRUE(a.demonstrate("pour_water", 0, &start, &end, &error)) << error;
  EXPECT_EQ(a.groundTruth().scene, "pour_water");
  EXPECT_GT(start, a.time());
  EXPECT_GT(end, start);

  // A schedule with unknown scenes or the wrong number of scenes is refused.
  EXPECT_THROW(PersonStream(world_c, library(), ranges(), liveSchedule(Mode::List, {"juggle"}, 0)), std::invalid_argument);
  EXPECT_THROW(PersonStream(world_c, library(), ranges(), liveSchedule(Mode::Repeat, {"wave_hand", "open_door"}, 0)),
               std::invalid_argument);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
