// gtest of the scene scripts: the scenes file, every scene running to completion in the
// kinematic reference world, determinism under a seed, objects that follow the script
// physically (no teleporting), and captions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>

#include "bala/person/captions.h"
#include "bala/person/kinematic_world.h"
#include "bala/person/stream_scheduler.h"
#include "person_test_data.h"

using namespace bala::person;
using namespace bala::person::test;

namespace {

struct ClipRun {
  double duration = 0.0;
  std::vector<ScriptError> errors;
  std::vector<std::string> phases;  // one per frame
};

// Runs one clip at 30 Hz, calling `each` after every step.
ClipRun runClip(const std::string& scene, std::uint32_t seed,
                const std::function<void(const ClipPlayer&, const KinematicWorld&)>& each = nullptr,
                const VariationRanges* r = nullptr) {
  const ClipVariation v = sampleClipVariation(r ? *r : ranges(), seed);
  KinematicWorld world = KinematicWorld::referenceRoom(&v);
  ClipPlayer player(library(), scene, seed, v, world, world);
  ClipRun run;
  run.duration = player.duration();
  while (!player.finished() && player.time() < 30.0) {
    player.step(kDt);
    run.phases.push_back(player.groundTruth().phase);
    if (each) each(player, world);
  }
  run.errors = player.actor().errors();
  return run;
}

std::string errorText(const std::vector<ScriptError>& errors) {
  std::string s;
  for (const ScriptError& e : errors) s += "  " + e.phase + ": " + e.message + "\n";
  return s;
}

std::string parseError(const std::string& scene_yaml) {
  const std::string head =
      "format: bala-scenes/1\nsubjects: {masculine: [a man], feminine: [a woman], neutral: [someone], nouns: [man]}\n"
      "scenes:\n";
  try {
    SceneLibrary::parse(head + scene_yaml, "test.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const char* kGoodScene =
    "  - name: s\n    verbs: [v]\n    nouns: [n]\n    start: {at: [table_edge, -1, 0]}\n"
    "    captions: {templates: ['{subject} does']}\n    phases:\n";

}  // namespace

TEST(SceneFile, HasTheTwentyTwoScenesWithWordsScriptsAndCaptions) {
  const SceneLibrary& lib = library();
  ASSERT_EQ(lib.scenes().size(), 22u);
  for (const char* paper : {"do_nothing", "wipe_table", "open_door", "take_phone"}) EXPECT_NE(lib.find(paper), nullptr) << paper;
  for (const SceneSpec& s : lib.scenes()) {
    EXPECT_FALSE(s.verbs.empty()) << s.name;
    EXPECT_FALSE(s.nouns.empty()) << s.name;
    EXPECT_FALSE(s.description.empty()) << s.name;
    for (const SceneVariant& v : s.variants) {
      EXPECT_FALSE(v.phases.empty()) << s.name;
      EXPECT_TRUE(!v.captions.empty() || !s.captions.empty()) << s.name;
    }
  }
  EXPECT_THROW(lib.get("juggle"), std::out_of_range);
}

TEST(SceneFile, BadScriptsAreRejectedWithAReason) {
  EXPECT_EQ(parseError(std::string(kGoodScene) + "      - {name: p, duration: 1}\n"), "");
  EXPECT_NE(parseError(std::string(kGoodScene) + "      - {name: p, duration: 1, lookk: x}\n").find("unknown key 'lookk'"),
            std::string::npos);
  EXPECT_NE(parseError(std::string(kGoodScene) + "      - {name: p}\n").find("needs a duration"), std::string::npos);
  EXPECT_NE(parseError(std::string(kGoodScene) + "      - {name: p, duration: 1, grasp: {hand: middle, object: x}}\n")
                .find("'left' or 'right'"),
            std::string::npos);
  EXPECT_NE(parseError(std::string(kGoodScene) + "      - {name: transition, duration: 1}\n").find("reserved"),
            std::string::npos);
  EXPECT_NE(parseError(std::string(kGoodScene) +
                       "      - {name: p, duration: 1, right: {keys: [{at: 0.8, free: true}, {at: 0.5, free: true}]}}\n")
                .find("must increase"),
            std::string::npos);
  EXPECT_NE(parseError("  - name: s\n    verbs: [v]\n    nouns: [n]\n    start: {at: [t, 0, 0]}\n"
                       "    captions: {templates: ['{subject} {does}']}\n    phases: [{name: p, duration: 1}]\n")
                .find("undefined slot {does}"),
            std::string::npos);
  EXPECT_NE(parseError(std::string(kGoodScene) + "      - {name: p, duration: -1}\n").find("test.yaml:10:"), std::string::npos);
}

TEST(SceneFile, EveryAnchorTheScriptsUseExistsInTheReferenceRoom) {
  const KinematicWorld world = KinematicWorld::referenceRoom();
  for (const std::string& a : library().anchorsUsed()) EXPECT_TRUE(world.anchor(a).has_value()) << a;
  // Objects a scene uses have a home (put back by scripts and transitions).
  for (const SceneSpec& s : library().scenes())
    for (const std::string& o : s.objects) EXPECT_TRUE(world.anchor(o + "_home") || o == "chair") << s.name << ": " << o;
}

TEST(SceneFile, StartPosesAreOnFreeFloor) {
  const VariationRanges nominal = ranges().nominal();
  const ClipVariation v = sampleClipVariation(nominal, 1);
  const KinematicWorld world = KinematicWorld::referenceRoom(&v);
  const FloorMap map = world.floorMap();
  for (const SceneSpec& s : library().scenes()) {
    for (const SceneVariant& variant : s.variants) {
      if (variant.start.sit) continue;  // seated: in front of the chair
      const auto frame = world.anchor(variant.start.at.anchor);
      ASSERT_TRUE(frame) << s.name;
      const Eigen::Vector3d p = *frame * Eigen::Vector3d(variant.start.at.offset.x(), variant.start.at.offset.y(), 0);
      EXPECT_GE(map.clearance(p.head<2>()), 0.2) << s.name << " starts at " << p.transpose();
    }
  }
}

// Every scene, with several seeds (person, timing, placement all varied), runs from its start
// pose to the end with no unreachable hand target, no failed grasp and no unknown anchor.
TEST(Scenes, AllTwentyTwoRunToCompletionWithoutScriptErrors) {
  for (const SceneSpec& s : library().scenes()) {
    for (std::uint32_t seed : {11u, 222u, 3333u}) {
      bool finite = true;
      const ClipRun run = runClip(s.name, seed, [&](const ClipPlayer& p, const KinematicWorld&) {
        for (const Primitive& prim : p.pose().primitives) finite = finite && prim.pose.matrix().allFinite();
      });
      EXPECT_TRUE(run.errors.empty()) << s.name << " seed " << seed << ":\n" << errorText(run.errors);
      EXPECT_TRUE(finite) << s.name;
      EXPECT_GE(run.duration, 7.0) << s.name;   // about 10 s per scene
      EXPECT_LE(run.duration, 14.5) << s.name;
      EXPECT_LE(run.phases.size() * kDt, run.duration + 2 * kDt) << s.name;
    }
  }
}

TEST(Scenes, ScriptIsDeterministicUnderASeed) {
  auto trace = [](std::uint32_t seed) {
    std::vector<double> values;
    runClip("open_door", seed, [&](const ClipPlayer& p, const KinematicWorld& w) {
      for (const Primitive& prim : p.pose().primitives)
        for (int k = 0; k < 16; ++k) values.push_back(prim.pose.matrix().data()[k]);
      values.push_back(w.articulation("door"));
    });
    return values;
  };
  const std::vector<double> a = trace(42), b = trace(42), c = trace(43);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);  // bit for bit
  EXPECT_FALSE(a == c);
}

// The door swings because the hand pulls it: the angle changes only while the handle is
// held, a little per frame, and the handle stays in the hand.
TEST(Scenes, DoorAngleFollowsTheHandContinuously) {
  for (const std::string scene : {"open_door", "close_door"}) {
    double first = NAN, last = NAN, previous = NAN, max_step = 0.0, max_gap = 0.0;
    bool moved_while_free = false;
    runClip(scene, 7, [&](const ClipPlayer& p, const KinematicWorld& w) {
      const double angle = w.articulation("door");
      if (std::isnan(first)) first = angle;
      if (!std::isnan(previous)) {
        max_step = std::max(max_step, std::abs(angle - previous));
        if (w.heldBy(Hand::Right) != "door_handle" && std::abs(angle - previous) > 1e-12) moved_while_free = true;
      }
      if (w.heldBy(Hand::Right) == "door_handle")
        max_gap = std::max(max_gap, (w.anchor("door_handle")->translation() - p.pose().grips[1].translation()).norm());
      previous = last = angle;
    });
    if (scene == "open_door") {
      EXPECT_LT(first, 0.01);
      EXPECT_GT(last, 0.75);  // about 55 degrees open
    } else {
      EXPECT_GT(first, 0.85);
      EXPECT_LT(last, 0.1);
    }
    EXPECT_LT(max_step, 0.05) << scene;  // < 3 degrees per frame at 30 Hz: no jump
    EXPECT_FALSE(moved_while_free) << scene;
    EXPECT_LT(max_gap, 0.03) << scene;
  }
}

// The phone is lifted by the grasp: still on the table until the hand closes, then up with
// the hand, with a bounded speed, and put down again at its place by put_down_phone.
TEST(Scenes, PhoneHeightFollowsTheGraspContinuously) {
  double z0 = NAN, z_max = 0.0, max_step = 0.0, max_gap = 0.0, moved_before = 0.0;
  Eigen::Vector3d previous(NAN, NAN, NAN);
  bool grasped = false;
  runClip("take_phone", 8, [&](const ClipPlayer& p, const KinematicWorld& w) {
    const Eigen::Vector3d phone = w.bodyPose("phone")->translation();
    if (std::isnan(z0)) z0 = phone.z();
    if (w.heldBy(Hand::Right) == "phone") grasped = true;
    if (!grasped && !std::isnan(previous.x())) moved_before = std::max(moved_before, (phone - previous).norm());
    if (grasped) max_gap = std::max(max_gap, (phone - p.pose().grips[1].translation()).norm());
    if (!std::isnan(previous.x())) max_step = std::max(max_step, (phone - previous).norm());
    z_max = std::max(z_max, phone.z());
    previous = phone;
  });
  EXPECT_TRUE(grasped);
  EXPECT_LT(moved_before, 1e-9);
  EXPECT_GT(z_max - z0, 0.3);
  EXPECT_LT(max_step, 0.06);  // < 1.8 m/s
  EXPECT_LT(max_gap, 0.02);

  Eigen::Vector3d home, end;
  double put_step = 0.0;
  Eigen::Vector3d last(NAN, NAN, NAN);
  runClip("put_down_phone", 8, [&](const ClipPlayer&, const KinematicWorld& w) {
    home = w.anchor("phone_home")->translation();
    end = w.bodyPose("phone")->translation();
    if (!std::isnan(last.x())) put_step = std::max(put_step, (end - last).norm());
    last = end;
  });
  EXPECT_LT((end - home).norm(), 0.03);
  EXPECT_LT(put_step, 0.06);
}

TEST(Scenes, ObjectsMoveAsTheScriptSays) {
  // The cloth slides over the table top under the hand and is put back.
  double cloth_travel = 0.0, cloth_dz = 0.0;
  Eigen::Vector3d cloth_home, cloth_end;
  runClip("wipe_table", 4, [&](const ClipPlayer&, const KinematicWorld& w) {
    cloth_home = w.anchor("cloth_home")->translation();
    cloth_end = w.bodyPose("cloth")->translation();
    cloth_travel = std::max(cloth_travel, (cloth_end - cloth_home).head<2>().norm());
    cloth_dz = std::max(cloth_dz, std::abs(cloth_end.z() - cloth_home.z()));
  });
  EXPECT_GT(cloth_travel, 0.2);
  EXPECT_LT(cloth_dz, 0.02);
  EXPECT_LT((cloth_end - cloth_home).norm(), 0.03);

  double drawer = 0.0, chair_moved = 0.0, ball_distance = 0.0, ball_z = 1.0, can_tilt = 0.0, pelvis_z = 2.0;
  bool lamp = false;
  runClip("open_drawer", 4, [&](const ClipPlayer&, const KinematicWorld& w) { drawer = w.articulation("drawer"); });
  EXPECT_GT(drawer, 0.25);
  Eigen::Vector3d chair_home(NAN, NAN, NAN);
  runClip("push_chair", 4, [&](const ClipPlayer&, const KinematicWorld& w) {
    const Eigen::Vector3d c = w.bodyPose("chair")->translation();
    if (std::isnan(chair_home.x())) chair_home = c;
    chair_moved = (c - chair_home).norm();
  });
  EXPECT_GT(chair_moved, 0.35);
  runClip("turn_on_lamp", 4, [&](const ClipPlayer&, const KinematicWorld& w) { lamp = w.switchOn("lamp_switch"); });
  EXPECT_TRUE(lamp);
  runClip("throw_ball", 4, [&](const ClipPlayer&, const KinematicWorld& w) {
    const Eigen::Vector3d b = w.bodyPose("ball")->translation();
    ball_distance = (b - w.anchor("ball_home")->translation()).head<2>().norm();
    ball_z = b.z();
  });
  EXPECT_GT(ball_distance, 1.0);  // flew across the room
  EXPECT_LT(ball_z, 0.1);         // and lies on the floor
  runClip("water_plant", 4, [&](const ClipPlayer&, const KinematicWorld& w) {
    const Eigen::Vector3d up = w.bodyPose("watering_can")->linear().col(2);
    can_tilt = std::max(can_tilt, std::acos(std::clamp(up.z(), -1.0, 1.0)));
  });
  EXPECT_GT(can_tilt, 0.4);  // tipped to pour
  runClip("sit_down", 4, [&](const ClipPlayer& p, const KinematicWorld&) {
    pelvis_z = p.pose().joint(SkeletonJoint::LeftHip).translation().z();
  });
  EXPECT_LT(pelvis_z, 0.65);  // on the seat
}

TEST(Scenes, ConfusablePairsDifferOnlyInTheirMotion) {
  // open_door and close_door use the same places, in opposite order.
  const SceneSpec& open = library().get("open_door");
  const SceneSpec& close = library().get("close_door");
  ASSERT_EQ(open.variants[0].phases.size(), close.variants[0].phases.size());
  EXPECT_EQ(open.variants[0].phases[3].hands[1].arc->angle_deg, -close.variants[0].phases[3].hands[1].arc->angle_deg);
  EXPECT_EQ(open.variants[0].phases[0].walk->goal.offset, close.variants[0].phases[3].walk->goal.offset);
  // The phone scenes share their object and their first phases.
  for (const char* s : {"take_phone", "put_down_phone", "answer_phone"})
    EXPECT_EQ(library().get(s).objects, std::vector<std::string>{"phone"}) << s;
  EXPECT_EQ(library().get("take_phone").variants[0].phases[1].hands[1].keys.size(),
            library().get("answer_phone").variants[0].phases[1].hands[1].keys.size());
}

TEST(Captions, VaryAcrossSeedsAreDeterministicAndFitTheScene) {
  const CaptionGenerator generator(library());
  // Word stems: a verb or noun lemma without a final "e" starts some word of the caption.
  auto containsLemma = [](const std::string& caption, const std::vector<std::string>& lemmas) {
    std::set<std::string> words;
    std::string w;
    for (char c : caption + " ") {
      if (std::isalpha(static_cast<unsigned char>(c))) {
        w += c;
      } else if (!w.empty()) {
        words.insert(w);
        w.clear();
      }
    }
    for (const std::string& lemma : lemmas) {
      const std::string stem = lemma.size() > 3 && lemma.back() == 'e' ? lemma.substr(0, lemma.size() - 1) : lemma;
      for (const std::string& word : words)
        if (word.compare(0, stem.size(), stem) == 0) return true;
    }
    return false;
  };
  for (const SceneSpec& s : library().scenes()) {
    std::set<std::string> all;
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      const ClipVariation v = sampleClipVariation(ranges(), seed);
      const Performance perf = makePerformance(s, seed, v);
      const auto caps = generator.captions(s, perf.variant, v.person.body, seed);
      EXPECT_EQ(caps, generator.captions(s, perf.variant, v.person.body, seed));
      EXPECT_EQ(caps.size(), static_cast<size_t>(library().captionsPerClip())) << s.name;
      EXPECT_EQ(std::set<std::string>(caps.begin(), caps.end()).size(), caps.size()) << s.name;
      for (const std::string& c : caps) {
        all.insert(c);
        EXPECT_EQ(c.find_first_of("{}"), std::string::npos) << c;
        EXPECT_TRUE(containsLemma(c, s.verbs)) << s.name << ": no verb in '" << c << "'";
        EXPECT_TRUE(containsLemma(c, s.nouns)) << s.name << ": no noun in '" << c << "'";
        const bool feminine = v.person.body.presentation == Presentation::Feminine;
        const auto& wrong = feminine ? std::vector<std::string>{" man ", " guy ", " boy "}
                                     : std::vector<std::string>{" woman ", " lady ", " girl "};
        for (const std::string& word : wrong) EXPECT_EQ((" " + c + " ").find(word), std::string::npos) << c;
      }
    }
    EXPECT_GE(all.size(), 20u) << s.name;  // 10 clips x 5 captions: mostly different
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
