// Tests of the stand-in's position IK (what /ExternalTools/<side>/PositionKinematicsNode/IKService
// answers), without ROS: poses reached by forward kinematics of random in-limit joint vectors are
// solved to the tolerances within the limits, far poses are invalid, the seed modes pick their
// starts and report them as the SDK's result_type, and the same request gives the same answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bala/standin/endpoint.h"
#include "bala/standin/position_ik.h"
#include "bala/standin/robot_model.h"

using namespace bala::standin;

namespace {
std::shared_ptr<RobotModel> model() {
  static auto m = RobotModel::fromUrdfFile(std::string(BALA_SOURCE_DIR) + "/urdf/baxter_standin.urdf");
  return m;
}
std::vector<double> randomWithin(std::mt19937* rng) {  // every joint of the robot, within its limits
  std::vector<double> q(model()->variableCount());
  for (int v = 0; v < model()->variableCount(); ++v) {
    const RobotJoint& j = model()->variableJoint(v);
    q[v] = std::uniform_real_distribution<double>(j.lower, j.upper)(*rng);
  }
  return q;
}
std::vector<double> armOf(const PositionIk& ik, const std::vector<double>& q) {
  std::vector<double> arm;
  for (const int v : ik.variables()) arm.push_back(q[v]);
  return arm;
}
// Position and orientation error of `arm` (others: the rest of the robot) against `target`, by
// the endpoint_state kinematics (EndpointKinematics), not the solver's own bookkeeping.
std::pair<double, double> errorOf(const PositionIk& ik, const std::vector<double>& arm, const std::vector<double>& others,
                                  const Eigen::Isometry3d& target) {
  std::vector<double> q(others);
  for (std::size_t i = 0; i < arm.size(); ++i) q[ik.variables()[i]] = arm[i];
  const Eigen::Isometry3d pose =
      EndpointKinematics(*model(), ik.endpoint()).compute(q, std::vector<double>(q.size(), 0.0)).pose;
  return {(pose.translation() - target.translation()).norm(),
          Eigen::AngleAxisd(pose.linear() * target.linear().transpose()).angle()};
}
}  // namespace

TEST(PositionIk, SolvesTheSevenBaxterArmJointsForTheGripperFrame) {
  for (const char* side : {"left", "right"}) {
    const PositionIk ik(*model(), std::string(side) + "_gripper");
    const char* joints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
    ASSERT_EQ(ik.jointNames().size(), 7u);
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(ik.jointNames()[i], std::string(side) + "_" + joints[i]);
      const RobotJoint& j = model()->variableJoint(ik.variables()[i]);
      EXPECT_EQ(ik.lower(i), j.lower);
      EXPECT_EQ(ik.upper(i), j.upper);
    }
    EXPECT_GT(ik.reach(), 0.9);
    EXPECT_LT(ik.reach(), 1.6);
  }
  EXPECT_THROW(PositionIk(*model(), "left_flipper"), std::runtime_error);
  EXPECT_THROW(PositionIk(*model(), "base"), std::runtime_error);  // no joint leads to the root
}

TEST(PositionIk, JacobianTimesRatesIsTheEndpointTwist) {
  std::mt19937 rng(5);
  const EndpointKinematics k(*model(), "left_gripper");
  const std::vector<double> q = randomWithin(&rng);
  std::vector<double> qdot(q.size(), 0.0);
  Eigen::VectorXd rates(k.chain().size());
  for (std::size_t c = 0; c < k.chain().size(); ++c)
    qdot[model()->joints()[k.chain()[c]].variable] = rates[c] = 0.1 * (static_cast<double>(c) - 3.0);
  std::vector<Eigen::Isometry3d> poses;
  model()->forwardKinematics(q, &poses);
  const Eigen::Matrix<double, 6, 1> twist = k.jacobian(poses) * rates;
  const EndpointState s = k.compute(poses, qdot);
  EXPECT_LT((twist.head<3>() - s.linear).norm(), 1e-12);
  EXPECT_LT((twist.tail<3>() - s.angular).norm(), 1e-12);
}

TEST(PositionIk, ReachablePosesAreSolvedToToleranceWithinTheLimits) {
  std::mt19937 rng(2024);
  int solved = 0, total = 0;
  for (const char* side : {"left", "right"}) {
    const PositionIk ik(*model(), std::string(side) + "_gripper");
    for (int trial = 0; trial < 100; ++trial) {
      const std::vector<double> answer = randomWithin(&rng);
      const std::vector<double> current = randomWithin(&rng);  // somewhere else
      IkRequest request;
      request.target = ik.endpointPose(armOf(ik, answer), current);
      request.current = current;
      const IkResult r = ik.solve(request);
      ++total;
      ASSERT_TRUE(r.valid) << side << " trial " << trial << ": " << r.message;
      ++solved;
      EXPECT_NE(r.result_type, IkResultType::kInvalid);
      EXPECT_TRUE(r.message.empty());
      ASSERT_EQ(r.joints.size(), 7u);
      for (int i = 0; i < 7; ++i) {
        EXPECT_GE(r.joints[i], ik.lower(i)) << side << " trial " << trial << " joint " << i;
        EXPECT_LE(r.joints[i], ik.upper(i)) << side << " trial " << trial << " joint " << i;
      }
      const auto e = errorOf(ik, r.joints, current, request.target);
      EXPECT_LE(e.first, kIkPositionTolerance) << side << " trial " << trial;
      EXPECT_LE(e.second, kIkOrientationTolerance) << side << " trial " << trial;
      EXPECT_NEAR(e.first, r.position_error, 1e-9);
    }
  }
  EXPECT_EQ(solved, total);
}

TEST(PositionIk, APoseThreeMetresAwayIsInvalid) {
  const PositionIk ik(*model(), "left_gripper");
  IkRequest request;
  request.current = std::vector<double>(model()->variableCount(), 0.0);
  request.target = ik.endpointPose(armOf(ik, request.current), request.current);
  request.target.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  for (const IkSeedMode mode : {IkSeedMode::kAuto, IkSeedMode::kCurrent, IkSeedMode::kNsMap}) {
    request.mode = mode;
    const IkResult r = ik.solve(request);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.result_type, IkResultType::kInvalid);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.joints.size(), 7u);
  }
  // Within the reach bound but not reachable (the arm straight out is shorter than the sum of its
  // offsets): every start is tried, and it is still invalid.
  request.mode = IkSeedMode::kAuto;
  std::vector<Eigen::Isometry3d> poses;
  model()->forwardKinematics(request.current, &poses);
  const int first_joint = EndpointKinematics(*model(), "left_gripper").chain()[0];
  const Eigen::Vector3d shoulder = poses[model()->joints()[first_joint].child_link].translation();
  request.target.translation() = shoulder + Eigen::Vector3d(0.0, 0.0, ik.reach() - 0.02);  // straight up
  const IkResult r = ik.solve(request);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.starts, 2 + kIkRandomStarts);  // the current angles, the middle of the ranges, the random ones
}

TEST(PositionIk, AUserSeedAtTheAnswerReturnsAtOnce) {
  std::mt19937 rng(99);
  const PositionIk ik(*model(), "right_gripper");
  const std::vector<double> answer = randomWithin(&rng), current = randomWithin(&rng);
  IkRequest request;
  request.target = ik.endpointPose(armOf(ik, answer), current);
  request.current = current;
  request.user_seed = armOf(ik, answer);
  for (const IkSeedMode mode : {IkSeedMode::kUser, IkSeedMode::kAuto}) {
    request.mode = mode;
    const IkResult r = ik.solve(request);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.result_type, IkResultType::kUser);
    EXPECT_EQ(r.starts, 1);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.joints, request.user_seed);
  }
}

TEST(PositionIk, SeedModesChooseTheirStartsAndReportThem) {
  std::mt19937 rng(17);
  const PositionIk ik(*model(), "left_gripper");
  const std::vector<double> answer = randomWithin(&rng), elsewhere = randomWithin(&rng);
  IkRequest request;
  request.target = ik.endpointPose(armOf(ik, answer), answer);
  // SEED_CURRENT from the answer: at once.
  request.current = answer;
  request.mode = IkSeedMode::kCurrent;
  IkResult r = ik.solve(request);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.result_type, IkResultType::kCurrent);
  EXPECT_EQ(r.iterations, 0);
  // SEED_AUTO without a user seed starts from the current angles.
  request.mode = IkSeedMode::kAuto;
  r = ik.solve(request);
  EXPECT_EQ(r.result_type, IkResultType::kCurrent);
  EXPECT_EQ(r.starts, 1);
  // SEED_NS_MAP ignores the current angles and the user's seed.
  request.mode = IkSeedMode::kNsMap;
  request.user_seed = armOf(ik, answer);
  r = ik.solve(request);
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.result_type, IkResultType::kNsMap);
  // SEED_USER without a seed: invalid, saying why; a seed of the wrong size or not finite is refused.
  request.mode = IkSeedMode::kUser;
  request.user_seed.clear();
  r = ik.solve(request);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.message.find("SEED_USER"), std::string::npos) << r.message;
  request.user_seed = {0.0, 0.0};
  EXPECT_THROW(ik.solve(request), std::invalid_argument);
  request.user_seed = std::vector<double>(7, std::nan(""));
  EXPECT_THROW(ik.solve(request), std::invalid_argument);
  request.user_seed.clear();
  request.current = {0.0};
  EXPECT_THROW(ik.solve(request), std::invalid_argument);
  // SEED_AUTO with a user seed elsewhere that does not converge alone still solves it (current, then own starts).
  request.current = elsewhere;
  request.user_seed = armOf(ik, elsewhere);
  request.mode = IkSeedMode::kAuto;
  r = ik.solve(request);
  EXPECT_TRUE(r.valid) << r.message;
}

TEST(PositionIk, MalformedTargetsAreInvalidNotFatal) {
  const PositionIk ik(*model(), "left_gripper");
  IkRequest request;
  request.current = std::vector<double>(model()->variableCount(), 0.0);
  request.target.translation() = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  IkResult r = ik.solve(request);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.result_type, IkResultType::kInvalid);
  request.target = Eigen::Isometry3d::Identity();
  request.target.linear() = Eigen::Matrix3d::Zero();  // what a zero quaternion would give
  r = ik.solve(request);
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.message.empty());
}

TEST(PositionIk, TheSameRequestGivesTheSameAnswer) {
  std::mt19937 rng(3);
  const std::vector<double> answer = randomWithin(&rng), current = randomWithin(&rng);
  IkResult first;
  for (int run = 0; run < 3; ++run) {
    const PositionIk ik(*model(), "right_gripper");  // a fresh solver each time
    IkRequest request;
    request.target = ik.endpointPose(armOf(ik, answer), current);
    request.target.translation() += Eigen::Vector3d(0.02, -0.03, 0.01);
    request.current = current;
    const IkResult r = ik.solve(request);
    if (run == 0) {
      first = r;
      continue;
    }
    EXPECT_EQ(r.valid, first.valid);
    EXPECT_EQ(r.result_type, first.result_type);
    EXPECT_EQ(r.joints, first.joints);  // bit for bit
    EXPECT_EQ(r.iterations, first.iterations);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
