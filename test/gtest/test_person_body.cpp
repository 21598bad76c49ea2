// gtest of the person's body: two-link IK, the posed body (primitives, skeleton), the random
// streams, the variations file and its loader, the floor planner and the gait.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "bala/person/floor_map.h"
#include "bala/person/kinematic_world.h"
#include "bala/person/person_model.h"
#include "bala/person/rng.h"
#include "bala/person/stream_scheduler.h"
#include "bala/person/two_link_ik.h"
#include "bala/person/variations.h"
#include "person_test_data.h"

using namespace bala::person;
using bala::person::test::kScenesFile;
using bala::person::test::kVariationsFile;

namespace {


std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& text) {
  try {
    loadVariationRanges(writeTemp("variations_bad.yaml", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

BodyCommand standing(const PersonModel& m) {
  BodyCommand c;
  const BodyDimensions& d = m.dims();
  c.pelvis = Eigen::Vector3d(0, 0, d.standing_hip_height);
  for (Hand h : kHands) {
    const double s = h == Hand::Left ? 1.0 : -1.0;
    c.ankle[index(h)] = Eigen::Vector3d(0, s * 0.5 * d.hip_width, d.ankle_height);
    c.palm[index(h)] = m.shoulder(c, h) + Eigen::Vector3d(0.05, s * 0.05, -0.9 * (d.armUpper() + d.armLower()));
  }
  return c;
}

}  // namespace

TEST(TwoLinkIk, ReachesReachableTargetsWithinOneCentimetre) {
  Rng rng(1, "ik");
  const Eigen::Vector3d root(0.1, -0.2, 1.4);
  for (int i = 0; i < 2000; ++i) {
    const double a = rng.uniform(0.2, 0.4), b = rng.uniform(0.2, 0.4);
    const double d = rng.uniform(std::abs(a - b) + 0.01, a + b - 0.001);
    Eigen::Vector3d dir(rng.normal(), rng.normal(), rng.normal());
    dir.normalize();
    const Eigen::Vector3d target = root + d * dir;
    const TwoLinkSolution s = solveTwoLink(root, target, a, b, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0));
    ASSERT_TRUE(s.reachable) << "target " << i;
    EXPECT_LT((s.end - target).norm(), 0.01);
    EXPECT_NEAR((s.middle - root).norm(), a, 1e-9);
    EXPECT_NEAR((s.end - s.middle).norm(), b, 1e-9);
    EXPECT_EQ(s.clamp_distance, 0.0);
  }
}

TEST(TwoLinkIk, ReportsAndClampsUnreachableTargets) {
  const Eigen::Vector3d root(0, 0, 1.4);
  const double a = 0.3, b = 0.33;
  const Eigen::Vector3d far = root + Eigen::Vector3d(0.9, 0.3, -0.2);
  const TwoLinkSolution s = solveTwoLink(root, far, a, b, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0));
  EXPECT_FALSE(s.reachable);
  EXPECT_NEAR((s.end - root).norm(), a + b, 1e-9);                             // on the reachable sphere
  EXPECT_NEAR((s.end - root).normalized().dot((far - root).normalized()), 1.0, 1e-9);  // same direction
  EXPECT_NEAR(s.clamp_distance, (far - root).norm() - (a + b), 1e-9);
  // Too close to the root (closer than |a - b|).
  const TwoLinkSolution near =
      solveTwoLink(root, root + Eigen::Vector3d(0.01, 0, 0), a, b, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0));
  EXPECT_FALSE(near.reachable);
  EXPECT_NEAR((near.end - root).norm(), b - a, 1e-9);
}

TEST(TwoLinkIk, ElbowPointsDownOutAndBackAndSwivelRaisesIt) {
  const Eigen::Matrix3d torso = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d shoulder(0, -0.18, 1.4);  // right shoulder
  const Eigen::Vector3d target(0.45, -0.2, 1.2);  // in front, a little below
  const TwoLinkSolution s = solveTwoLink(shoulder, target, 0.32, 0.33, elbowPole(torso, Hand::Right, shoulder, target, 0.0),
                                         Eigen::Vector3d(-1, 0, 0));
  const Eigen::Vector3d mid = 0.5 * (shoulder + target);
  EXPECT_LT(s.middle.z(), mid.z() - 0.05);  // elbow below the shoulder-hand line
  EXPECT_LT(s.middle.y(), mid.y());         // and out to the right
  const TwoLinkSolution raised = solveTwoLink(shoulder, target, 0.32, 0.33,
                                              elbowPole(torso, Hand::Right, shoulder, target, 1.0), Eigen::Vector3d(-1, 0, 0));
  EXPECT_GT(raised.middle.z(), s.middle.z());
  EXPECT_LT(raised.middle.y(), s.middle.y());
  // A hanging arm bends its elbow backwards.
  const Eigen::Vector3d hang = shoulder + Eigen::Vector3d(0.03, 0, -0.6);
  const TwoLinkSolution down =
      solveTwoLink(shoulder, hang, 0.32, 0.33, elbowPole(torso, Hand::Right, shoulder, hang, 0.0), Eigen::Vector3d(-1, 0, 0));
  EXPECT_LT(down.middle.x(), 0.5 * (shoulder.x() + hang.x()));
}

TEST(PersonModel, StandingBodyHasTheParameterisedHeightAndAllParts) {
  for (double height : {1.55, 1.75, 1.95}) {
    BodyParams p;
    p.height = height;
    p.long_hair = true;
    const PersonModel m(p);
    const PosedBody body = m.pose(standing(m));
    double top = 0.0, bottom = 10.0;
    for (const Primitive& prim : body.primitives) {
      const Eigen::Vector3d axis = prim.pose.linear().col(2) * (0.5 * prim.length);
      for (const Eigen::Vector3d& end : {Eigen::Vector3d(prim.pose.translation() + axis), Eigen::Vector3d(prim.pose.translation() - axis)}) {
        top = std::max(top, end.z() + prim.radius);
        bottom = std::min(bottom, end.z() - prim.radius);
      }
      ASSERT_TRUE(prim.pose.matrix().allFinite());
      ASSERT_GT(prim.radius, 0.0);
    }
    EXPECT_NEAR(top, height, 0.02 * height) << "height " << height;
    EXPECT_NEAR(bottom, 0.0, 0.01);  // soles on the floor
    EXPECT_EQ(body.primitives.size(), 19u);  // 18 parts + long hair
    for (const LimbReport& arm : body.arms) EXPECT_TRUE(arm.reachable);
    for (const LimbReport& leg : body.legs) EXPECT_TRUE(leg.reachable);
  }
}

TEST(PersonModel, SkeletonHasTheKinectJointsAndConstantBones) {
  const PersonModel m{BodyParams()};
  const BodyDimensions& d = m.dims();
  BodyCommand c = standing(m);
  const std::vector<std::string> expected = {"head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand",
                                             "right_shoulder", "right_elbow", "right_hand", "left_hip", "left_knee",
                                             "left_foot", "right_hip", "right_knee", "right_foot"};
  for (int j = 0; j < kSkeletonJointCount; ++j) EXPECT_EQ(expected[j], skeletonJointName(static_cast<SkeletonJoint>(j)));
  Rng rng(3, "poses");
  for (int i = 0; i < 200; ++i) {
    c.lean = rng.uniform(0.0, 0.8);
    c.twist = rng.uniform(-0.3, 0.3);
    c.yaw = rng.uniform(-3.0, 3.0);
    c.palm[1] = m.shoulder(c, Hand::Right) + Eigen::Vector3d(rng.uniform(-0.3, 0.4), rng.uniform(-0.4, 0.2), rng.uniform(-0.5, 0.3));
    const PosedBody b = m.pose(c);
    const auto& sh = b.joint(SkeletonJoint::RightShoulder).translation();
    const auto& el = b.joint(SkeletonJoint::RightElbow).translation();
    const auto& hand = b.joint(SkeletonJoint::RightHand).translation();
    EXPECT_NEAR((el - sh).norm(), d.upper_arm, 1e-9);
    EXPECT_NEAR((hand - el).norm(), d.armLower(), 1e-9);
    if (b.arms[1].reachable) {
      EXPECT_LT((hand - c.palm[1]).norm(), 0.01);
    }
    EXPECT_NEAR((b.joint(SkeletonJoint::LeftKnee).translation() - b.joint(SkeletonJoint::LeftHip).translation()).norm(),
                d.thigh, 1e-9);
    EXPECT_GT(b.joint(SkeletonJoint::Head).translation().z(), b.joint(SkeletonJoint::Neck).translation().z());
  }
}

TEST(PersonModel, InvisiblePersonHasNoPrimitives) {
  const PersonModel m{BodyParams()};
  BodyCommand c = standing(m);
  c.visible = false;
  const PosedBody b = m.pose(c);
  EXPECT_FALSE(b.visible);
  EXPECT_TRUE(b.primitives.empty());
}

TEST(Rng, StreamsAreDeterministicAndIndependent) {
  Rng a(42, "camera"), b(42, "camera"), c(42, "lighting"), d(43, "camera");
  int same_c = 0, same_d = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    same_c += x == c.next();
    same_d += x == d.next();
  }
  EXPECT_EQ(same_c, 0);
  EXPECT_EQ(same_d, 0);
  Rng u(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform(-2.0, 3.0);
    EXPECT_GE(x, -2.0);
    EXPECT_LT(x, 3.0);
    EXPECT_LT(u.below(7), 7u);
  }
}

TEST(Variations, ShippedFileLoadsAndTheSameSeedGivesTheSameValuesBitForBit) {
  const VariationRanges r = loadVariationRanges(kVariationsFile);
  EXPECT_EQ(r.source, kVariationsFile);
  for (std::uint64_t seed : {0ull, 1ull, 200000ull, 399999ull}) {
    const ClipVariation a = sampleClipVariation(r, seed), b = sampleClipVariation(r, seed);
    EXPECT_EQ(0, std::memcmp(&a.camera, &b.camera, sizeof(a.camera)));
    EXPECT_EQ(0, std::memcmp(&a.lighting, &b.lighting, sizeof(a.lighting)));
    EXPECT_EQ(0, std::memcmp(&a.image, &b.image, sizeof(a.image)));
    EXPECT_EQ(0, std::memcmp(&a.room, &b.room, sizeof(a.room)));
    EXPECT_EQ(a.person.body.height, b.person.body.height);
    EXPECT_TRUE(a.person.body.shirt == b.person.body.shirt);
    EXPECT_EQ(a.person.speed_scale, b.person.speed_scale);
    const AppearanceSample oa = a.object("cup"), ob = b.object("cup");
    EXPECT_EQ(oa.hue_shift, ob.hue_shift);
    EXPECT_EQ(oa.value_scale, ob.value_scale);
    EXPECT_EQ(oa.offset_m, ob.offset_m);
    EXPECT_EQ(oa.yaw_rad, ob.yaw_rad);
  }
  // Different seeds differ, and every value lies in its range.
  double min_h = 10, max_h = 0;
  int feminine = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const ClipVariation v = sampleClipVariation(r, seed);
    min_h = std::min(min_h, v.person.body.height);
    max_h = std::max(max_h, v.person.body.height);
    feminine += v.person.body.presentation == Presentation::Feminine;
    EXPECT_GE(v.camera.focal_scale, r.camera.focal_scale.min);
    EXPECT_LE(v.camera.focal_scale, r.camera.focal_scale.max);
    EXPECT_GE(v.image.noise_sigma, r.image.noise_sigma.min);
    EXPECT_LE(v.image.noise_sigma, r.image.noise_sigma.max);
    EXPECT_LE(std::abs(v.object("phone").offset_m.x()), r.objects.x_m.max);
  }
  EXPECT_GE(min_h, r.person.height_m.min);
  EXPECT_LE(max_h, r.person.height_m.max);
  EXPECT_GT(max_h - min_h, 0.3);
  EXPECT_GT(feminine, 120);
  EXPECT_LT(feminine, 280);
  EXPECT_NE(sampleClipVariation(r, 1).person.body.height, sampleClipVariation(r, 2).person.body.height);
  // The object draws do not depend on the order of the calls.
  const ClipVariation v = sampleClipVariation(r, 9);
  const AppearanceSample first = v.object("phone");
  v.object("cup");
  const AppearanceSample again = v.object("phone");
  EXPECT_EQ(first.offset_m, again.offset_m);
  EXPECT_EQ(first.saturation_scale, again.saturation_scale);
}

TEST(Variations, EveryKeyOfTheShippedFileIsDocumented) {
  std::ifstream in(kVariationsFile);
  std::string line;
  int keys = 0;
  const std::regex leaf("^\\s+[a-z_]+:\\s*\\S.*$");  // an indented key with a value
  while (std::getline(in, line)) {
    if (!std::regex_match(line, leaf)) continue;
    ++keys;
    EXPECT_NE(line.find('#'), std::string::npos) << "undocumented: " << line;
    EXPECT_NE(line.find("default"), std::string::npos) << "no default given: " << line;
  }
  EXPECT_GE(keys, 55);
}

TEST(Variations, BadFilesAreRejectedWithFileKeyAndLine) {
  EXPECT_NE(loadError("camera:\n  x_mm: [0, 1]\n").find("unknown key 'camera.x_mm'"), std::string::npos);
  EXPECT_NE(loadError("camera:\n  x_m: [0, 1]\n  y_m: [1, 0]\n").find(":3:"), std::string::npos);
  EXPECT_NE(loadError("person:\n  feminine_probability: 1.5\n").find("probability"), std::string::npos);
  EXPECT_NE(loadError("image:\n  noise_sigma: [0, abc]\n").find("not a number"), std::string::npos);
  EXPECT_NE(loadError("person:\n  skin_tones: [[1, 2, 3]]\n").find("[0, 1]"), std::string::npos);
  EXPECT_NE(loadError("lighting: [1, 2]\n").find("expected a mapping"), std::string::npos);
  EXPECT_THROW(loadVariationRanges("/nonexistent/variations.yaml"), std::runtime_error);
  // Missing keys keep the defaults; nominal() removes all variation.
  const VariationRanges partial = loadVariationRanges(writeTemp("variations_partial.yaml", "person:\n  height_m: [1.7, 1.7]\n"));
  EXPECT_EQ(partial.person.height_m.min, 1.7);
  EXPECT_EQ(partial.camera.x_m.max, VariationRanges().camera.x_m.max);
  const VariationRanges nominal = partial.nominal();
  EXPECT_EQ(sampleClipVariation(nominal, 1).lighting.intensity, sampleClipVariation(nominal, 2).lighting.intensity);
}

TEST(FloorPlanner, PathsGoAroundFurnitureAndKeepTheirEnds) {
  FloorMap map;
  map.x_min = -3;
  map.x_max = 3;
  map.y_min = -3;
  map.y_max = 3;
  map.obstacles.push_back({"table", Eigen::Vector2d(0, 0), Eigen::Vector2d(0.4, 0.8), 0.2});
  const Eigen::Vector2d start(-1.5, 0.1), goal(1.5, -0.1);
  const FloorPath path = planFloorPath(map, start, goal);
  ASSERT_TRUE(path.found);
  ASSERT_GE(path.points.size(), 3u);  // not straight through the table
  EXPECT_EQ(path.points.front(), start);
  EXPECT_EQ(path.points.back(), goal);
  for (size_t i = 1; i < path.points.size(); ++i)
    for (int k = 0; k <= 20; ++k) {
      const Eigen::Vector2d p = path.points[i - 1] + (path.points[i] - path.points[i - 1]) * (k / 20.0);
      EXPECT_GE(map.clearance(p), 0.16 - 1e-6);
    }
  EXPECT_LT(path.length(), 5.0);
  // In the open a path is the straight line.
  const FloorPath open = planFloorPath(map, Eigen::Vector2d(-2, 2), Eigen::Vector2d(2, 2));
  EXPECT_EQ(open.points.size(), 2u);
}

TEST(Gait, StanceFeetStayPlantedWhileWalking) {
  const SceneLibrary library = SceneLibrary::load(kScenesFile);
  const VariationRanges ranges = loadVariationRanges(kVariationsFile).nominal();
  const ClipVariation v = sampleClipVariation(ranges, 5);
  KinematicWorld world = KinematicWorld::referenceRoom(&v);
  ClipPlayer player(library, "walk_across", 5, v, world, world);
  const double dt = 1.0 / 30.0;
  std::array<Eigen::Vector3d, 2> last = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool have = false;
  int planted_steps = 0, swing_steps = 0;
  double max_slide = 0.0, max_base_speed = 0.0;
  Eigen::Vector3d last_base = player.pose().base.translation();
  while (!player.finished()) {
    player.step(dt);
    const PosedBody& b = player.pose();
    max_base_speed = std::max(max_base_speed, (b.base.translation() - last_base).norm() / dt);
    last_base = b.base.translation();
    for (Hand side : kHands) {
      const Eigen::Vector3d foot = b.joint(side == Hand::Left ? SkeletonJoint::LeftFoot : SkeletonJoint::RightFoot).translation();
      if (have) {
        const double lift = foot.z() - player.actor().model().dims().ankle_height;
        if (lift < 1e-4 && last[index(side)].z() - player.actor().model().dims().ankle_height < 1e-4) {
          ++planted_steps;
          max_slide = std::max(max_slide, (foot - last[index(side)]).head<2>().norm());
        } else {
          ++swing_steps;
        }
      }
      last[index(side)] = foot;
    }
    have = true;
  }
  EXPECT_GT(max_base_speed, 0.8);   // it really walked (m/s)
  EXPECT_GT(swing_steps, 60);       // with steps
  EXPECT_GT(planted_steps, 200);
  EXPECT_LT(max_slide, 0.012);      // a planted foot slides less than 12 mm per frame (the body moves ~33)
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
