// The world's variation in the live stand-in (ScheduleSpec::world_variation, the node's
// ~person/world_variation).
// Stream (the default): the world takes one variation, the schedule seed's, for the whole
// stream; consecutive performances, set_scene and demonstrate keep the same lighting, colours,
// placement and head-camera view, unlike the nominal world; the same seed gives the same look.
// Performance: a performance is rendered like the offline exporter's clip of the same seed:
// the live path (PersonStream: scheduled start, set_scene, demonstrate) and the exporter's
// (ClipRenderer) give the world the same variation (lighting, colours, object and chair poses,
// homes) and the head camera the same view (pose perturbation, focal scale, noise, blur,
// exposure); the first performance of a stream is filmed bit for bit like the exported clip;
// variations start from the nominal world and never accumulate; consecutive performances differ.
// None: the nominal room. Recolouring every performance does not grow the texture cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bala/person/scene_spec.h"
#include "bala/person/variations.h"
#include "bala/standin/clip_renderer.h"
#include "bala/standin/clip_variation.h"
#include "bala/standin/person_stream.h"

#include "person_test_data.h"
#include "standin_test_data.h"

using namespace bala::standin;
using bala::person::ClipVariation;
using bala::person::ScheduleSpec;
using WorldLook = bala::person::ScheduleSpec::WorldVariation;

namespace {
using namespace bala::person::test;   // library(), ranges()
using namespace bala::standin::test;  // robot(), settings()

ClipVariation variationOf(std::uint32_t seed) { return bala::person::sampleClipVariation(ranges(), seed); }

ClipRenderOptions exportOptions() {
  ClipRenderOptions o;  // the exporter's defaults: 227 x 227 at 10 Hz
  o.width = o.height = 227;
  return o;
}

// The bodies a variation touches: every catalog object, the table, the chair, the cabinet.
std::vector<std::string> variedBodies(const World& world) {
  std::vector<std::string> names;
  for (const ObjectPlacement& o : world.settings().objects) names.push_back(o.name);
  for (std::uint16_t id : {world.tableId(), world.chairId(), world.cabinetId()}) names.push_back(world.body(id).name);
  return names;
}

Eigen::Vector3f mainColourOf(const World& world, std::uint16_t id) {
  for (const Visual& v : world.body(id).visuals)
    if (v.main_colour) return v.surface.colour;
  return Eigen::Vector3f::Constant(-1.0f);
}

void expectSameLighting(const World& a, const World& b) {
  const Lighting& la = a.lighting();
  const Lighting& lb = b.lighting();
  EXPECT_EQ(la.ambient_up, lb.ambient_up);
  EXPECT_EQ(la.ambient_down, lb.ambient_down);
  ASSERT_EQ(la.lights.size(), lb.lights.size());
  for (size_t i = 0; i < la.lights.size(); ++i) {
    EXPECT_EQ(la.lights[i].colour, lb.lights[i].colour) << "light " << i;
    EXPECT_EQ(la.lights[i].direction, lb.lights[i].direction) << "light " << i;
    EXPECT_EQ(la.lights[i].position, lb.lights[i].position) << "light " << i;
  }
}

// The look a variation sets: lighting and every varied body's main colour, exactly.
void expectSameLook(World& a, World& b) {
  expectSameLighting(a, b);
  for (const std::string& name : variedBodies(a)) {
    const std::uint16_t ia = a.findBody(name), ib = b.findBody(name);
    ASSERT_TRUE(ia && ib) << name;
    EXPECT_EQ(mainColourOf(a, ia), mainColourOf(b, ib)) << name;
  }
}

// The objects a hand holds now (they stay in the hand whatever the variation).
std::vector<std::string> heldObjects(const World& world) {
  std::vector<std::string> held;
  for (const auto& o : world.settings().objects)
    if (world.isHeld(world.findBody(o.name))) held.push_back(o.name);
  return held;
}

// The world state a variation sets, compared body by body: lighting and colours exactly;
// poses within `pose_tolerance` m (0: bit for bit) except for the bodies in `skip_poses`.
void expectSameWorld(World& live, World& exported, double pose_tolerance,
                     const std::vector<std::string>& skip_poses = {}) {
  expectSameLighting(live, exported);
  for (const std::string& name : variedBodies(live)) {
    const std::uint16_t a = live.findBody(name), b = exported.findBody(name);
    ASSERT_TRUE(a && b) << name;
    EXPECT_EQ(mainColourOf(live, a), mainColourOf(exported, b)) << name;
    if (std::find(skip_poses.begin(), skip_poses.end(), name) != skip_poses.end()) continue;
    const Eigen::Isometry3d pa = live.bodyPose(a), pb = exported.bodyPose(b);
    if (pose_tolerance == 0.0) {
      EXPECT_EQ(pa.matrix(), pb.matrix()) << name;
    } else {
      EXPECT_LT((pa.translation() - pb.translation()).norm(), pose_tolerance) << name;
      EXPECT_LT(Eigen::AngleAxisd(pa.linear().transpose() * pb.linear()).angle(), 20 * pose_tolerance) << name;
    }
  }
}

// Every object's home anchor (where resetObject puts it and the person puts it back).
void expectSameHomes(const PersonWorld& live, const PersonWorld& exported, const World& world) {
  for (const ObjectPlacement& o : world.settings().objects) {
    const auto a = live.anchor(o.name + "_home"), b = exported.anchor(o.name + "_home");
    ASSERT_TRUE(a && b) << o.name;
    EXPECT_EQ(a->matrix(), b->matrix()) << o.name << "_home";
  }
}

void expectSameView(const VariedCameraView& a, const VariedCameraView& b) {
  EXPECT_EQ(a.pose.matrix(), b.pose.matrix());
  EXPECT_EQ(a.intrinsics.fx, b.intrinsics.fx);
  EXPECT_EQ(a.intrinsics.fy, b.intrinsics.fy);
  EXPECT_EQ(a.intrinsics.cx, b.intrinsics.cx);
  EXPECT_EQ(a.intrinsics.cy, b.intrinsics.cy);
  EXPECT_EQ(a.options.noise_stddev, b.options.noise_stddev);
  EXPECT_EQ(a.options.blur_sigma, b.options.blur_sigma);
  EXPECT_EQ(a.options.noise_seed, b.options.noise_seed);
  EXPECT_EQ(a.exposure_scale, b.exposure_scale);
}

// The head camera of the live world as the node films frame `frame` of the performance, at
// the exporter's size.
std::vector<std::uint8_t> liveFrame(World& world, const PersonStream& stream, std::uint64_t frame) {
  const ClipRenderOptions o = exportOptions();
  RenderTarget target;
  renderVariedView(world, variedCameraView(world, o.camera, o.width, o.height, *stream.worldVariation(), frame),
                   &target);
  return target.rgb;
}

double meanAbsoluteDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
  return a.empty() ? 0.0 : sum / static_cast<double>(a.size());
}

void stepUntilPerforming(World& world, const PersonStream& stream, double max_seconds) {
  const double until = world.time() + max_seconds;
  while (stream.groundTruth().phase == "transition" && world.time() < until) world.step();
}

// Steps until the next scheduled performance (another clip id) has started (past its walk over).
void stepUntilNextPerformance(World& world, const PersonStream& stream, double max_seconds) {
  const std::string clip = stream.groundTruth().clip_id;
  const double until = world.time() + max_seconds;
  while ((stream.groundTruth().clip_id == clip || stream.groundTruth().phase == "transition") && world.time() < until)
    world.step();
}

// The head camera's view under a variation at frame `frame`, at the exporter's size.
VariedCameraView headView(const World& world, const ClipVariation& variation, std::uint64_t frame) {
  const ClipRenderOptions o = exportOptions();
  return variedCameraView(world, o.camera, o.width, o.height, variation, frame);
}

// A world as built under `variation` alone (what beginClip gives it), nothing performed in it.
struct ReferenceWorld {
  explicit ReferenceWorld(const ClipVariation& variation) : world(settings(), robot()), person(world) {
    person.beginClip(variation);
  }
  World world;
  PersonWorld person;
};
}  // namespace

// The stream's first performance starts where the clip starts (no walk over): with the clip's
// person (appearance_per_clip, person seed = clip seed) the live head camera films the same
// frames as the exporter, bit for bit.
TEST(ClipVariation, FirstLivePerformanceIsTheExportedClipBitForBit) {
  const std::uint32_t seed = 300123;
  const std::string scene = "wipe_table";
  ClipRenderer clip(settings(), robot(), library(), scene, seed, variationOf(seed), exportOptions());
  ScheduleSpec schedule;
  schedule.mode = ScheduleSpec::Mode::Repeat;
  schedule.scenes = {scene};
  schedule.first_seed = seed;
  schedule.order_seed = schedule.person_seed = seed;
  schedule.appearance_per_clip = true;
  schedule.world_variation = WorldLook::Performance;
  World world(settings(), robot());
  PersonStream stream(world, library(), ranges(), schedule);
  ASSERT_EQ(stream.groundTruth().clip_id, clip.player().groundTruth().clip_id);
  ASSERT_EQ(stream.worldVariation(), &stream.variation());

  expectSameWorld(world, clip.world(), 0.0);
  expectSameHomes(stream.personWorld(), clip.personWorld(), world);
  const ClipRenderOptions o = exportOptions();
  expectSameView(variedCameraView(world, o.camera, o.width, o.height, *stream.worldVariation(), 0),
                 variedCameraView(clip.world(), o.camera, o.width, o.height, variationOf(seed), 0));
  // The variation is really there: not the nominal light, the phone not at its nominal place.
  World nominal(settings(), robot());
  EXPECT_NE(world.lighting().lights[0].colour, nominal.lighting().lights[0].colour);
  EXPECT_GT((world.bodyPose(world.findBody("phone")).translation() -
             nominal.bodyPose(nominal.findBody("phone")).translation()).norm(), 1e-3);

  // Frame by frame for 1.5 s (the node steps the same physics; the exporter's frame times).
  std::vector<std::uint8_t> exported;
  ClipFrame truth;
  for (std::uint64_t k = 0; k < 15; ++k) {
    ASSERT_TRUE(clip.next(&exported, &truth));
    const double t = static_cast<double>(k) / o.rate_hz;
    while (stream.time() + 0.5 * world.stepSize() < t) world.step();
    ASSERT_EQ(stream.groundTruth().phase, truth.phase) << "frame " << k;
    const std::vector<std::uint8_t> live = liveFrame(world, stream, k);
    ASSERT_EQ(live.size(), exported.size());
    EXPECT_TRUE(live == exported) << "frame " << k << ": mean absolute difference "
                                  << meanAbsoluteDifference(live, exported);
  }
}

// set_scene and demonstrate in a running stream (the person holding things, objects moved by
// earlier performances): at once the world has exactly the exporter's variation of the new
// seed, from the nominal world (two in a row do not accumulate); once the person has walked
// over, the performance starts from the exporter's setup.
TEST(ClipVariation, SetSceneAndDemonstrateApplyTheExportersVariationWithoutAccumulating) {
  ScheduleSpec schedule;
  schedule.mode = ScheduleSpec::Mode::List;
  schedule.scenes = {"pour_water", "take_phone"};
  schedule.world_variation = WorldLook::Performance;
  World world(settings(), robot());
  PersonStream stream(world, library(), ranges(), schedule);
  for (int i = 0; i < static_cast<int>(9.0 / world.stepSize()); ++i) world.step();  // things have moved
  std::string error;

  const std::uint32_t seeds[] = {310001, 310002, 310003};
  const std::string scenes[] = {"cut_bread", "drink_from_cup", "answer_phone"};
  for (int n = 0; n < 3; ++n) {
    SCOPED_TRACE(scenes[n]);
    std::vector<std::string> held;
    for (const auto& o : settings().objects)
      if (world.isHeld(world.findBody(o.name))) held.push_back(o.name);
    if (n == 1) {
      ASSERT_EQ(held, std::vector<std::string>{"knife"});
    }
    const Eigen::Isometry3d knife_before = world.bodyPose(world.findBody("knife"));
    if (n < 2) {
      ASSERT_TRUE(stream.setScene(scenes[n], seeds[n], &error)) << error;
    } else {
      double start = 0.0, end = 0.0;
      ASSERT_TRUE(stream.demonstrate(scenes[n], seeds[n], &start, &end, &error)) << error;
    }
    ClipRenderer clip(settings(), robot(), library(), scenes[n], seeds[n], variationOf(seeds[n]), exportOptions());
    // Held objects stay in the hand (their homes are the varied ones all the same).
    expectSameWorld(world, clip.world(), 0.0, held);
    if (n == 1) {
      EXPECT_EQ(world.bodyPose(world.findBody("knife")).matrix(), knife_before.matrix()) << "stays in the hand";
    }
    expectSameHomes(stream.personWorld(), clip.personWorld(), world);
    const ClipRenderOptions o = exportOptions();
    expectSameView(variedCameraView(world, o.camera, o.width, o.height, *stream.worldVariation(), 3),
                   variedCameraView(clip.world(), o.camera, o.width, o.height, variationOf(seeds[n]), 3));
    stepUntilPerforming(world, stream, 25.0);
    ASSERT_NE(stream.groundTruth().phase, "transition");
    // Every object not in a hand was put back at its varied home when the performance started
    // (resetRoom: the walk over may have kicked one, the held one was put down near its new
    // home), then one physics step ran: within 3 mm (0.06 rad) of the exporter's clip at t = 0.
    std::vector<std::string> in_hand;
    for (const auto& o : settings().objects)
      if (world.isHeld(world.findBody(o.name))) in_hand.push_back(o.name);
    expectSameWorld(world, clip.world(), 0.003, in_hand);
    EXPECT_TRUE(stream.errors().empty());
    if (n == 0) {  // the next switch comes while the person holds the knife
      while (stream.groundTruth().phase != "cut" && world.time() < 60.0) world.step();
      ASSERT_TRUE(world.isHeld(world.findBody("knife")));
    }
  }
}

// Scheduled performances one after another: each takes its own seed's look (the exporter's
// clip of that seed), so the room and the head camera's view jump at the performance's start.
TEST(ClipVariation, PerformanceVariationChangesTheLookAtEveryPerformance) {
  ScheduleSpec schedule;
  schedule.mode = ScheduleSpec::Mode::List;
  schedule.scenes = {"take_phone", "pour_water"};
  schedule.world_variation = WorldLook::Performance;
  World world(settings(), robot());
  PersonStream stream(world, library(), ranges(), schedule);
  ASSERT_EQ(stream.groundTruth().seed, 200000u);
  ReferenceWorld first(variationOf(200000));
  expectSameWorld(world, first.world, 0.0, heldObjects(world));
  expectSameHomes(stream.personWorld(), first.person, world);
  const VariedCameraView first_view = headView(world, *stream.worldVariation(), 5);
  expectSameView(first_view, headView(first.world, variationOf(200000), 5));

  stepUntilNextPerformance(world, stream, 60.0);
  ASSERT_EQ(stream.groundTruth().seed, 200001u);
  ASSERT_NE(stream.groundTruth().phase, "transition");
  ReferenceWorld second(variationOf(200001));
  expectSameWorld(world, second.world, 0.003, heldObjects(world));
  expectSameHomes(stream.personWorld(), second.person, world);
  const VariedCameraView second_view = headView(world, *stream.worldVariation(), 5);
  expectSameView(second_view, headView(second.world, variationOf(200001), 5));
  // The jump: another light, other colours, the camera elsewhere.
  EXPECT_NE(world.lighting().lights[0].colour, first.world.lighting().lights[0].colour);
  EXPECT_NE(mainColourOf(world, world.findBody("phone")), mainColourOf(first.world, first.world.findBody("phone")));
  EXPECT_NE(second_view.pose.matrix(), first_view.pose.matrix());
  EXPECT_NE(second_view.options.noise_seed, first_view.options.noise_seed);
  EXPECT_EQ(stream.personWorld().variedClips(), 2u);
}

// The default: one variation for the whole stream, the schedule seed's, from the first frame
// on; the next scheduled performance, set_scene and demonstrate keep its lighting, colours,
// placement (homes, and every free object there when a performance starts) and head-camera
// view, which are not the nominal world's.
TEST(ClipVariation, StreamVariationKeepsOneLookForEveryPerformance) {
  ScheduleSpec schedule;
  schedule.mode = ScheduleSpec::Mode::List;
  schedule.scenes = {"take_phone", "pour_water"};
  schedule.order_seed = schedule.person_seed = 17;
  ASSERT_EQ(schedule.world_variation, WorldLook::Stream);  // the default
  World world(settings(), robot());
  PersonStream stream(world, library(), ranges(), schedule);
  ASSERT_NE(stream.worldVariation(), nullptr);
  const ClipVariation look = bala::person::sampleClipVariation(ranges(), 17);
  ReferenceWorld reference(look);
  expectSameWorld(world, reference.world, 0.0, heldObjects(world));
  expectSameHomes(stream.personWorld(), reference.person, world);
  const VariedCameraView view = headView(world, *stream.worldVariation(), 5);
  expectSameView(view, headView(reference.world, look, 5));

  // Not the nominal world: another light, the phone elsewhere, the camera perturbed.
  World nominal(settings(), robot());
  EXPECT_NE(world.lighting().lights[0].colour, nominal.lighting().lights[0].colour);
  EXPECT_GT((world.bodyPose(world.findBody("phone")).translation() -
             nominal.bodyPose(nominal.findBody("phone")).translation()).norm(), 1e-3);
  EXPECT_NE(view.pose.matrix(), nominal.cameraPose(exportOptions().camera).matrix());
  EXPECT_NE(view.intrinsics.fx, nominal.cameraIntrinsics(exportOptions().camera, 227, 227).fx);

  auto expectTheStreamsLook = [&](double pose_tolerance) {
    expectSameWorld(world, reference.world, pose_tolerance, heldObjects(world));
    expectSameHomes(stream.personWorld(), reference.person, world);
    expectSameView(headView(world, *stream.worldVariation(), 5), view);
    EXPECT_EQ(stream.personWorld().variedClips(), 1u);  // taken once, at the stream's start
  };
  // The next scheduled performance (another seed, which would have given another look).
  stepUntilNextPerformance(world, stream, 60.0);
  ASSERT_EQ(stream.groundTruth().seed, 200001u);
  ASSERT_NE(stream.groundTruth().phase, "transition");
  {
    SCOPED_TRACE("second scheduled performance");
    expectTheStreamsLook(0.003);
    ReferenceWorld own(variationOf(200001));
    EXPECT_NE(world.lighting().lights[0].colour, own.world.lighting().lights[0].colour);
  }
  // set_scene and demonstrate: the look stays at once, and when the performance starts.
  std::string error;
  ASSERT_TRUE(stream.setScene("answer_phone", 310011, &error)) << error;
  {
    SCOPED_TRACE("set_scene");
    expectSameLook(world, reference.world);
    expectSameHomes(stream.personWorld(), reference.person, world);
    expectSameView(headView(world, *stream.worldVariation(), 5), view);
    stepUntilPerforming(world, stream, 25.0);
    ASSERT_NE(stream.groundTruth().phase, "transition");
    expectTheStreamsLook(0.003);
  }
  double start = 0.0, end = 0.0;
  ASSERT_TRUE(stream.demonstrate("drink_from_cup", 310012, &start, &end, &error)) << error;
  {
    SCOPED_TRACE("demonstrate");
    expectSameLook(world, reference.world);
    expectSameHomes(stream.personWorld(), reference.person, world);
    stepUntilPerforming(world, stream, 25.0);
    ASSERT_NE(stream.groundTruth().phase, "transition");
    expectTheStreamsLook(0.003);
  }
  EXPECT_TRUE(stream.errors().empty());
}

// The stream's look comes from the schedule seed alone: the same seed gives the same look
// whatever the performances (other scenes, other performance seeds); another seed another.
TEST(ClipVariation, SameScheduleSeedSameStreamLook) {
  ScheduleSpec a;
  a.mode = ScheduleSpec::Mode::Random;
  a.order_seed = a.person_seed = 23;
  ScheduleSpec b = a;
  b.mode = ScheduleSpec::Mode::Repeat;
  b.scenes = {"wave_hand"};
  b.first_seed = 250000;
  ScheduleSpec c = a;
  c.order_seed = c.person_seed = 24;
  World wa(settings(), robot()), wb(settings(), robot()), wc(settings(), robot());
  PersonStream sa(wa, library(), ranges(), a), sb(wb, library(), ranges(), b), sc(wc, library(), ranges(), c);
  ASSERT_NE(sa.groundTruth().clip_id, sb.groundTruth().clip_id);

  expectSameLook(wa, wb);
  expectSameHomes(sa.personWorld(), sb.personWorld(), wa);
  expectSameView(headView(wa, *sa.worldVariation(), 7), headView(wb, *sb.worldVariation(), 7));
  EXPECT_NE(wa.lighting().lights[0].colour, wc.lighting().lights[0].colour);
  EXPECT_NE(headView(wa, *sa.worldVariation(), 7).pose.matrix(), headView(wc, *sc.worldVariation(), 7).pose.matrix());
  // Another World, the same seed: the same look again (deterministic).
  World wa2(settings(), robot());
  PersonStream sa2(wa2, library(), ranges(), a);
  expectSameWorld(wa, wa2, 0.0);
  expectSameView(headView(wa, *sa.worldVariation(), 7), headView(wa2, *sa2.worldVariation(), 7));
}

TEST(ClipVariation, NoWorldVariationKeepsTheNominalRoom) {
  ScheduleSpec schedule;
  schedule.mode = ScheduleSpec::Mode::Repeat;
  schedule.scenes = {"take_phone"};
  schedule.world_variation = WorldLook::None;
  World world(settings(), robot()), nominal(settings(), robot());
  PersonStream stream(world, library(), ranges(), schedule);
  EXPECT_EQ(stream.worldVariation(), nullptr);
  expectSameWorld(world, nominal, 0.0, heldObjects(world));
  std::string error;
  ASSERT_TRUE(stream.setScene("answer_phone", 310007, &error)) << error;
  EXPECT_EQ(stream.worldVariation(), nullptr);
  EXPECT_EQ(stream.personWorld().variedClips(), 0u);
  expectSameWorld(world, nominal, 0.0, heldObjects(world));
}

TEST(ClipVariation, WorldVariationNames) {
  const struct {
    const char* name;
    WorldLook value;
  } names[] = {{"stream", WorldLook::Stream}, {"performance", WorldLook::Performance}, {"none", WorldLook::None}};
  for (const auto& n : names) {
    WorldLook parsed = n.value == WorldLook::None ? WorldLook::Stream : WorldLook::None;
    ASSERT_TRUE(bala::person::parseWorldVariation(n.name, &parsed)) << n.name;
    EXPECT_EQ(parsed, n.value) << n.name;
    EXPECT_STREQ(bala::person::worldVariationName(n.value), n.name);
  }
  WorldLook untouched = WorldLook::Performance;
  for (const char* bad : {"", "true", "false", "Stream", "per_performance", "clip"}) {
    EXPECT_FALSE(bala::person::parseWorldVariation(bad, &untouched)) << bad;
    EXPECT_EQ(untouched, WorldLook::Performance) << bad;
  }
}

TEST(ClipVariation, RecolouringEveryPerformanceKeepsTheTextureCacheBounded) {
  World world(settings(), robot());
  WorldVariation variation(world);
  variation.apply(variationOf(1));
  const std::size_t textures = world.cachedTextureCount();
  for (std::uint32_t seed = 2; seed < 16; ++seed) variation.apply(variationOf(seed));
  EXPECT_LE(world.cachedTextureCount(), textures);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
