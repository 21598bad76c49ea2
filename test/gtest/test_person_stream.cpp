// gtest of the stream scheduler: schedules (list, repeat, random), ground truth with
// transitions, "perform scene X now" (set_scene, demonstrate), and continuity of the person
// and the objects across scene boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "bala/person/kinematic_world.h"
#include "bala/person/stream_scheduler.h"
#include "person_test_data.h"

using namespace bala::person;
using namespace bala::person::test;

namespace {

ScheduleSpec schedule(ScheduleSpec::Mode mode, std::vector<std::string> scenes, std::uint64_t seed = 5) {
  ScheduleSpec s;
  s.mode = mode;
  s.scenes = std::move(scenes);
  s.first_seed = 200000;
  s.order_seed = seed;
  s.person_seed = seed;
  return s;
}

// One entry per stretch of frames with the same clip and phase.
struct Segment {
  std::string clip_id, scene, phase;
  double t0, t1, start, end;
};

std::vector<Segment> run(StreamScheduler& s, double seconds,
                         const std::function<void(const StreamScheduler&)>& each = nullptr) {
  std::vector<Segment> out;
  const double until = s.time() + seconds;
  while (s.time() < until) {
    s.step(kDt);
    const GroundTruth& g = s.groundTruth();
    if (out.empty() || out.back().clip_id != g.clip_id || out.back().phase != g.phase) {
      out.push_back({g.clip_id, g.scene, g.phase, s.time(), s.time(), g.start, g.end});
    }
    out.back().t1 = s.time();
    if (each) each(s);
  }
  return out;
}

std::vector<std::string> clips(const std::vector<Segment>& segments) {
  std::vector<std::string> out;
  for (const Segment& s : segments)
    if (out.empty() || out.back() != s.clip_id) out.push_back(s.clip_id);
  return out;
}

}  // namespace

TEST(StreamScheduler, ListScheduleAlternatesPerformancesAndTransitions) {
  KinematicWorld world = KinematicWorld::referenceRoom();
  StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"wipe_table", "open_door"}), world, world);
  // The first performance starts at once, at its start pose.
  EXPECT_EQ(s.groundTruth().clip_id, "wipe_table-200000");
  EXPECT_EQ(s.groundTruth().phase, "approach");
  const std::vector<Segment> segs = run(s, 45.0);
  const std::vector<std::string> order = clips(segs);
  ASSERT_GE(order.size(), 4u);
  EXPECT_EQ(order[0], "wipe_table-200000");
  EXPECT_EQ(order[1], "open_door-200001");
  EXPECT_EQ(order[2], "wipe_table-200002");
  EXPECT_EQ(order[3], "open_door-200003");
  // Within each clip: first the transition (except the very first), then the script's phases
  // in their order; the ground truth's start is when the transition ends.
  for (const std::string& clip : {order[1], order[2]}) {
    std::vector<Segment> mine;
    for (const Segment& seg : segs)
      if (seg.clip_id == clip) mine.push_back(seg);
    ASSERT_GE(mine.size(), 3u) << clip;
    EXPECT_EQ(mine.front().phase, "transition") << clip;
    for (size_t i = 1; i < mine.size(); ++i) EXPECT_NE(mine[i].phase, "transition") << clip;
    EXPECT_NEAR(mine[1].t0, mine[1].start, 2 * kDt) << clip;  // start = first scripted frame
    EXPECT_GT(mine.front().t1 - mine.front().t0, 1.0) << clip;   // a real walk over
    const double length = mine.back().end - mine.back().start;
    EXPECT_GT(length, 6.0);
    EXPECT_LT(length, 15.0);
    EXPECT_NEAR(mine.back().t1, mine.back().end, 0.2) << clip;  // ends when planned
    const SceneSpec& spec = library().get(mine[1].scene);
    size_t k = 0;
    for (size_t i = 1; i < mine.size(); ++i) {
      while (k < spec.variants[0].phases.size() && spec.variants[0].phases[k].name != mine[i].phase) ++k;
      EXPECT_LT(k, spec.variants[0].phases.size()) << clip << ": phase " << mine[i].phase << " out of order";
    }
  }
  EXPECT_TRUE(s.actor().errors().empty());
}

TEST(StreamScheduler, RepeatAndRandomSchedules) {
  KinematicWorld world = KinematicWorld::referenceRoom();
  StreamScheduler repeat(library(), ranges(), schedule(ScheduleSpec::Mode::Repeat, {"wave_hand"}), world, world);
  const std::vector<std::string> order = clips(run(repeat, 32.0));
  ASSERT_GE(order.size(), 3u);
  EXPECT_EQ(order[0], "wave_hand-200000");
  EXPECT_EQ(order[1], "wave_hand-200001");
  EXPECT_EQ(order[2], "wave_hand-200002");

  auto sequence = [](std::uint64_t seed) {
    KinematicWorld w = KinematicWorld::referenceRoom();
    StreamScheduler r(library(), ranges(), schedule(ScheduleSpec::Mode::Random, {}, seed), w, w);
    std::vector<std::string> scenes;
    for (const Segment& seg : run(r, 90.0))
      if (scenes.empty() || scenes.back() != seg.scene) scenes.push_back(seg.scene);
    return scenes;
  };
  const auto a = sequence(11), b = sequence(11), c = sequence(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_GE(a.size(), 6u);
  for (size_t i = 1; i < a.size(); ++i) EXPECT_NE(a[i], a[i - 1]);  // no scene twice in a row
  EXPECT_THROW(StreamScheduler(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"juggle"}), world, world),
               std::out_of_range);
  EXPECT_THROW(StreamScheduler(library(), ranges(), schedule(ScheduleSpec::Mode::Repeat, {}), world, world),
               std::invalid_argument);
}

TEST(StreamScheduler, SetSceneSwitchesTheGroundTruthAtOnce) {
  KinematicWorld world = KinematicWorld::referenceRoom();
  StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"wipe_table", "take_phone"}), world, world);
  run(s, 4.0);
  std::string error;
  ASSERT_TRUE(s.setScene("close_door", 250000, &error)) << error;
  // Before the next frame is even rendered, the ground truth names the new performance.
  EXPECT_EQ(s.groundTruth().scene, "close_door");
  EXPECT_EQ(s.groundTruth().clip_id, "close_door-250000");
  EXPECT_EQ(s.groundTruth().seed, 250000u);
  EXPECT_EQ(s.groundTruth().phase, "transition");
  EXPECT_GT(s.groundTruth().start, s.time());
  const std::vector<Segment> segs = run(s, 25.0);
  EXPECT_EQ(segs.front().clip_id, "close_door-250000");
  bool performed = false;
  for (const Segment& seg : segs) performed = performed || (seg.clip_id == "close_door-250000" && seg.phase == "push");
  EXPECT_TRUE(performed);
  EXPECT_LT(world.articulation("door"), 0.1);  // and the door really got closed
  // The list continues after the interrupted place (close_door is not in it): take_phone next.
  EXPECT_EQ(clips(segs)[1].substr(0, 10), "take_phone");
  // Seed 0 takes the schedule's next seed; unknown scenes are refused with the known names.
  const std::uint32_t next = s.nextSeed();
  ASSERT_TRUE(s.setScene("wave_hand", 0, &error));
  EXPECT_EQ(s.groundTruth().seed, next);
  EXPECT_FALSE(s.setScene("juggle", 1, &error));
  EXPECT_NE(error.find("wave_hand"), std::string::npos);
  EXPECT_EQ(s.groundTruth().scene, "wave_hand");  // nothing changed
  EXPECT_TRUE(s.actor().errors().empty());
}

TEST(StreamScheduler, DemonstrateOnceThenTheScheduleResumes) {
  KinematicWorld world = KinematicWorld::referenceRoom();
  StreamScheduler s(library(), ranges(),
                    schedule(ScheduleSpec::Mode::List, {"wave_hand", "open_door", "take_phone"}), world, world);
  run(s, 14.0);  // into open_door
  ASSERT_EQ(s.groundTruth().scene, "open_door");
  double start = 0, end = 0;
  std::string error;
  ASSERT_TRUE(s.demonstrate("pour_water", 260000, &start, &end, &error)) << error;
  EXPECT_GT(start, s.time());
  EXPECT_GT(end - start, 6.0);
  const std::vector<Segment> segs = run(s, 30.0);
  double first_scripted = -1.0, last_scripted = -1.0;
  for (const Segment& seg : segs)
    if (seg.clip_id == "pour_water-260000" && seg.phase != "transition") {
      if (first_scripted < 0) first_scripted = seg.t0;
      last_scripted = seg.t1;
    }
  EXPECT_NEAR(first_scripted, start, 2 * kDt);
  EXPECT_NEAR(last_scripted, end, 0.2);
  const std::vector<std::string> order = clips(segs);
  ASSERT_GE(order.size(), 2u);
  EXPECT_EQ(order[0], "pour_water-260000");
  EXPECT_EQ(order[1].substr(0, 10), "take_phone");  // the interrupted open_door is not repeated
  EXPECT_TRUE(s.actor().errors().empty());
}

TEST(StreamScheduler, TransitionsPutThingsBackAndKeepWhatTheNextSceneNeeds) {
  {
    KinematicWorld world = KinematicWorld::referenceRoom();
    StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"take_phone", "wave_hand"}), world, world);
    bool checked = false;
    run(s, 30.0, [&](const StreamScheduler& st) {
      if (!checked && st.groundTruth().scene == "wave_hand" && st.groundTruth().phase != "transition") {
        checked = true;
        EXPECT_EQ(world.heldBy(Hand::Right), "");
        EXPECT_LT((world.bodyPose("phone")->translation() - world.anchor("phone_home")->translation()).norm(), 0.05);
      }
    });
    EXPECT_TRUE(checked);
    EXPECT_TRUE(s.actor().errors().empty());
  }
  {
    // put_down_phone starts with the phone in hand: after take_phone it simply stays there.
    KinematicWorld world = KinematicWorld::referenceRoom();
    StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"take_phone", "put_down_phone"}), world,
                      world);
    bool dropped = false, reached = false;
    run(s, 22.0, [&](const StreamScheduler& st) {
      if (st.groundTruth().scene == "put_down_phone" && st.groundTruth().phase == "transition")
        dropped = dropped || world.heldBy(Hand::Right) != "phone";
      if (st.groundTruth().scene == "put_down_phone" && st.groundTruth().phase == "put_down") reached = true;
    });
    EXPECT_FALSE(dropped);
    EXPECT_TRUE(reached);
    EXPECT_TRUE(s.actor().errors().empty());
  }
  {
    // A scene that starts with the phone in hand, after one that left it on the table: the
    // transition walks over and picks it up (grasped where it lies, not teleported).
    KinematicWorld world = KinematicWorld::referenceRoom();
    StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"wave_hand", "put_down_phone"}), world,
                      world);
    double max_phone_step = 0.0;
    Eigen::Vector3d last(NAN, NAN, NAN);
    bool held_in_transition = false, put_down = false;
    run(s, 36.0, [&](const StreamScheduler& st) {
      const Eigen::Vector3d phone = world.bodyPose("phone")->translation();
      if (!std::isnan(last.x())) max_phone_step = std::max(max_phone_step, (phone - last).norm());
      last = phone;
      if (st.groundTruth().scene == "put_down_phone" && st.groundTruth().phase == "transition")
        held_in_transition = held_in_transition || world.heldBy(Hand::Right) == "phone";
      if (st.groundTruth().scene == "put_down_phone" && st.groundTruth().phase == "release") put_down = true;
    });
    EXPECT_TRUE(held_in_transition);
    EXPECT_TRUE(put_down);
    EXPECT_LT(max_phone_step, 0.06);
    EXPECT_TRUE(s.actor().errors().empty());
  }
  {
    // From sitting to walking: the transition stands up first; a seated start sits down.
    KinematicWorld world = KinematicWorld::referenceRoom();
    StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::List, {"sit_down", "walk_across", "stand_up"}),
                      world, world);
    double seated_at_stand_up = 2.0;
    run(s, 40.0, [&](const StreamScheduler& st) {
      if (st.groundTruth().scene == "stand_up" && st.groundTruth().phase == "sit")
        seated_at_stand_up = std::min(seated_at_stand_up, st.pose().joint(SkeletonJoint::LeftHip).translation().z());
    });
    EXPECT_LT(seated_at_stand_up, 0.65);
    EXPECT_TRUE(s.actor().errors().empty());
  }
}

// A long random stream: every scene may follow every other; the person never teleports while
// visible, and the skeleton moves with the body.
TEST(StreamScheduler, LongRandomStreamIsContinuous) {
  KinematicWorld world = KinematicWorld::referenceRoom();
  StreamScheduler s(library(), ranges(), schedule(ScheduleSpec::Mode::Random, {}, 21), world, world);
  Eigen::Vector3d last_head(NAN, NAN, NAN), last_palm(NAN, NAN, NAN);
  bool last_visible = true;
  double max_head_step = 0.0, max_palm_step = 0.0;
  std::set<std::string> scenes;
  run(s, 420.0, [&](const StreamScheduler& st) {
    const PosedBody& b = st.pose();
    scenes.insert(st.groundTruth().scene);
    const Eigen::Vector3d head = b.joint(SkeletonJoint::Head).translation();
    const Eigen::Vector3d palm = b.grips[1].translation();
    if (b.visible && last_visible && !std::isnan(last_head.x())) {
      max_head_step = std::max(max_head_step, (head - last_head).norm());
      max_palm_step = std::max(max_palm_step, (palm - last_palm).norm());
    }
    EXPECT_LT((head - b.base.translation()).head<2>().norm(), 0.8);  // the skeleton stays with the body
    last_head = head;
    last_palm = palm;
    last_visible = b.visible;
  });
  EXPECT_GE(scenes.size(), 14u);
  EXPECT_LT(max_head_step, 0.1);   // < 3 m/s
  EXPECT_LT(max_palm_step, 0.25);  // the throw is the fastest hand motion
  std::string errors;
  for (const ScriptError& e : s.actor().errors()) errors += e.phase + ": " + e.message + "\n";
  EXPECT_TRUE(errors.empty()) << errors;
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
