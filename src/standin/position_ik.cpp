#include "bala/standin/position_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bala {
namespace standin {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInitialDamping = 1e-2;  // lambda^2 of the first step
constexpr double kMinDamping = 1e-6;
constexpr double kMaxDamping = 1e3;       // beyond this the start is stuck (a limit or a local minimum)
constexpr double kMaxLinearStep = 0.2;    // m: the position error a step aims at is capped at this
constexpr double kMaxAngularStep = 0.5;   // rad: and the orientation error at this

// splitmix64: a small counter-based generator whose output is the same on every platform
// (std::uniform_real_distribution is not).
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  double uniform() {  // [0, 1)
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t state_;
};

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

PositionIk::PositionIk(const RobotModel& model, const std::string& endpoint)
    : model_(model), kinematics_(model, endpoint), link_(model.linkIndex(endpoint)) {
  if (kinematics_.chain().empty())
    throw std::runtime_error("PositionIk: no movable joint leads to the endpoint '" + endpoint + "'");
  bool prismatic = false;
  for (const int j : kinematics_.chain()) {
    const RobotJoint& joint = model.joints()[j];
    names_.push_back(joint.name);
    variables_.push_back(joint.variable);
    const bool bounded = std::isfinite(joint.lower) && std::isfinite(joint.upper);
    lower_.push_back(bounded ? joint.lower : -kPi);
    upper_.push_back(bounded ? joint.upper : kPi);
    prismatic = prismatic || joint.type == RobotJoint::Type::kPrismatic;
  }
  base_link_ = model.joints()[kinematics_.chain().front()].child_link;
  // Every joint below the first one moves the endpoint by at most its origin's offset.
  for (int link = link_; link != base_link_;) {
    const RobotJoint& joint = model.joints()[model.links()[link].parent_joint];
    reach_ += joint.origin.translation().norm();
    link = joint.parent_link;
  }
  if (prismatic) reach_ = std::numeric_limits<double>::infinity();
}

Eigen::Isometry3d PositionIk::endpointPose(const std::vector<double>& arm, const std::vector<double>& others) const {
  if (arm.size() != variables_.size() || static_cast<int>(others.size()) != model_.variableCount())
    throw std::invalid_argument("PositionIk::endpointPose: expected " + std::to_string(variables_.size()) +
                                " arm angles and " + std::to_string(model_.variableCount()) + " joint positions");
  std::vector<double> full(others);
  for (std::size_t i = 0; i < arm.size(); ++i) full[variables_[i]] = arm[i];
  std::vector<Eigen::Isometry3d> poses;
  model_.forwardKinematics(full, &poses);
  return poses[link_];
}

void PositionIk::errors(const Eigen::Isometry3d& target, const Eigen::Isometry3d& pose,
                        Eigen::Matrix<double, 6, 1>* error) const {
  error->head<3>() = target.translation() - pose.translation();
  const Eigen::AngleAxisd turn(target.linear() * pose.linear().transpose());  // root frame
  error->tail<3>() = turn.axis() * turn.angle();
}

PositionIk::Attempt PositionIk::descend(const Eigen::Isometry3d& target, std::vector<double> arm,
                                        std::vector<double> full) const {
  const int n = static_cast<int>(arm.size());
  for (int i = 0; i < n; ++i) {
    arm[i] = std::min(upper_[i], std::max(lower_[i], arm[i]));
    full[variables_[i]] = arm[i];
  }
  std::vector<Eigen::Isometry3d> poses;
  model_.forwardKinematics(full, &poses);
  Eigen::Matrix<double, 6, 1> error;
  errors(target, poses[link_], &error);
  Attempt out;
  double damping = kInitialDamping;
  std::vector<double> trial_arm(arm), trial_full(full);
  std::vector<Eigen::Isometry3d> trial_poses;
  Eigen::Matrix<double, 6, 1> trial_error;
  while (true) {
    out.position_error = error.head<3>().norm();
    out.orientation_error = error.tail<3>().norm();
    if ((out.position_error <= kIkPositionTarget && out.orientation_error <= kIkOrientationTarget) ||
        out.iterations >= kIkMaxIterations || damping > kMaxDamping)
      break;
    ++out.iterations;
    // The error this step aims at, capped so that far targets are approached in a few safe strides.
    Eigen::Matrix<double, 6, 1> aim = error;
    if (out.position_error > kMaxLinearStep) aim.head<3>() *= kMaxLinearStep / out.position_error;
    if (out.orientation_error > kMaxAngularStep) aim.tail<3>() *= kMaxAngularStep / out.orientation_error;
    // A joint at a limit that the step would push further is held there (its column dropped),
    // so that the others do the work instead of the clamped step stalling.
    Eigen::Matrix<double, 6, Eigen::Dynamic> j = kinematics_.jacobian(poses);
    Eigen::VectorXd step;
    for (int pass = 0; pass <= n; ++pass) {
      const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
      step = j.transpose() * jjt.ldlt().solve(aim);
      bool held = false;
      for (int i = 0; i < n; ++i) {
        if (j.col(i).isZero()) continue;
        if ((arm[i] <= lower_[i] && step[i] < 0.0) || (arm[i] >= upper_[i] && step[i] > 0.0)) {
          j.col(i).setZero();
          held = true;
        }
      }
      if (!held) break;
    }
    for (int i = 0; i < n; ++i) {
      trial_arm[i] = std::min(upper_[i], std::max(lower_[i], arm[i] + step[i]));
      trial_full[variables_[i]] = trial_arm[i];
    }
    model_.forwardKinematics(trial_full, &trial_poses);
    errors(target, trial_poses[link_], &trial_error);
    if (trial_error.squaredNorm() < error.squaredNorm()) {
      arm.swap(trial_arm);
      full.swap(trial_full);
      poses.swap(trial_poses);
      error = trial_error;
      damping = std::max(kMinDamping, damping * 0.5);
    } else {
      damping *= 4.0;
    }
  }
  out.arm = arm;
  return out;
}

IkResult PositionIk::solve(const IkRequest& request) const {
  if (static_cast<int>(request.current.size()) != model_.variableCount())
    throw std::invalid_argument("PositionIk::solve: expected " + std::to_string(model_.variableCount()) +
                                " current joint positions");
  if (!request.user_seed.empty() && (request.user_seed.size() != variables_.size() || !allFinite(request.user_seed)))
    throw std::invalid_argument("PositionIk::solve: the user seed must be " + std::to_string(variables_.size()) +
                                " finite joint angles");
  IkResult result;
  std::vector<double> current_arm(variables_.size());
  for (std::size_t i = 0; i < variables_.size(); ++i) current_arm[i] = request.current[variables_[i]];
  result.joints = current_arm;
  const Eigen::Isometry3d& t = request.target;
  const Eigen::Quaterniond q(t.linear());
  if (!t.translation().allFinite() || !t.linear().allFinite() || !(std::fabs(q.norm() - 1.0) < 1e-6) ||
      !((t.linear() * t.linear().transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6)) {
    result.message = "the target pose is not a finite rigid transform";
    return result;
  }
  if (!allFinite(request.current)) {
    result.message = "the current joint positions are not finite";
    return result;
  }
  // Out of reach whatever the angles: no need to iterate.
  std::vector<Eigen::Isometry3d> poses;
  model_.forwardKinematics(request.current, &poses);
  const double distance = (t.translation() - poses[base_link_].translation()).norm();
  if (distance > reach_) {
    result.message = "the target is " + std::to_string(distance) + " m from the arm's first joint, beyond its reach of " +
                     std::to_string(reach_) + " m";
    result.position_error = distance - reach_;
    return result;
  }

  const bool user = request.mode == IkSeedMode::kUser || request.mode == IkSeedMode::kAuto;
  const bool current = request.mode == IkSeedMode::kCurrent || request.mode == IkSeedMode::kAuto;
  const bool own = request.mode == IkSeedMode::kNsMap || request.mode == IkSeedMode::kAuto;
  if (request.mode == IkSeedMode::kUser && request.user_seed.empty()) {
    result.message = "seed mode SEED_USER without a seed";
    return result;
  }
  if (!user && !current && !own) {
    result.message = "unknown seed mode " + std::to_string(static_cast<int>(request.mode));
    return result;
  }

  double best = std::numeric_limits<double>::infinity();
  auto attempt = [&](const std::vector<double>& start, IkResultType kind) {
    const Attempt a = descend(t, start, request.current);
    ++result.starts;
    result.iterations += a.iterations;
    const double score = a.position_error / kIkPositionTolerance + a.orientation_error / kIkOrientationTolerance;
    if (score < best) {
      best = score;
      result.joints = a.arm;
      result.position_error = a.position_error;
      result.orientation_error = a.orientation_error;
    }
    if (a.position_error <= kIkPositionTolerance && a.orientation_error <= kIkOrientationTolerance) {
      result.valid = true;
      result.result_type = kind;
      result.joints = a.arm;
      result.position_error = a.position_error;
      result.orientation_error = a.orientation_error;
    }
    return result.valid;
  };
  if (user && !request.user_seed.empty() && attempt(request.user_seed, IkResultType::kUser)) return result;
  if (current && attempt(current_arm, IkResultType::kCurrent)) return result;
  if (own) {
    std::vector<double> start(variables_.size());
    for (std::size_t i = 0; i < start.size(); ++i) start[i] = 0.5 * (lower_[i] + upper_[i]);
    if (attempt(start, IkResultType::kNsMap)) return result;
    SplitMix rng(kIkRandomSeed);
    for (int k = 0; k < kIkRandomStarts; ++k) {
      for (std::size_t i = 0; i < start.size(); ++i) start[i] = lower_[i] + (upper_[i] - lower_[i]) * rng.uniform();
      if (attempt(start, IkResultType::kNsMap)) return result;
    }
  }
  result.message = "no start reached the pose within " + std::to_string(kIkPositionTolerance * 1e3) + " mm and " +
                   std::to_string(kIkOrientationTolerance) + " rad (best: " +
                   std::to_string(result.position_error * 1e3) + " mm, " + std::to_string(result.orientation_error) +
                   " rad, " + std::to_string(result.starts) + " starts)";
  return result;
}

}  // namespace standin
}  // namespace bala
