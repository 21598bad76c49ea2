// Position inverse kinematics of one arm, without ROS: what Baxter's
// /ExternalTools/<side>/PositionKinematicsNode/IKService (baxter_core_msgs/SolvePositionIK)
// answers. It finds the arm's seven joint angles (<side>_s0, s1, e0, e1, w0, w1, w2, in chain
// order) that put the endpoint link, <side>_gripper (the frame /robot/limb/<side>/endpoint_state
// reports, see endpoint.h), at a requested pose in the model's root frame (base), within the
// URDF's joint limits. The other joints of the robot keep the values given as the current state.
//
// Method: damped least squares (Levenberg-Marquardt: the damping halves after a step that lowers
// the error and grows fourfold after one that does not, which is then undone) on the 6-vector
// error (position in m, orientation as the rotation vector of target * current^-1 in rad), with
// RobotModel::forwardKinematics() and EndpointKinematics::jacobian(); each step is clamped to the
// joint limits, and a joint at a limit that the step would push further is held there (its Jacobian
// column dropped) so that the other joints take over. A pose farther from the first joint than the
// arm's reach() is invalid without iterating. A start stops when the error is below the convergence target, when the damping
// runs away, or after kIkMaxIterations. Starts, in the order the seed mode allows (see IkSeedMode):
// the user's seed, the current joint angles, then the middle of the joint ranges and
// kIkRandomStarts pseudo-random in-limit vectors from a fixed seed. The first start that reaches
// the tolerances wins. The same request always gives the same answer (no clock, no global RNG).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/standin/endpoint.h"
#include "bala/standin/robot_model.h"

namespace bala {
namespace standin {

// A solution is valid when the endpoint is within these of the target.
constexpr double kIkPositionTolerance = 1e-3;      // m
constexpr double kIkOrientationTolerance = 1e-2;   // rad (angle of the remaining rotation)
// Each start iterates until it is within these (tighter, so that answers are well inside the tolerances).
constexpr double kIkPositionTarget = 1e-4;         // m
constexpr double kIkOrientationTarget = 1e-3;      // rad
constexpr int kIkMaxIterations = 200;              // per start
constexpr int kIkRandomStarts = 48;                // pseudo-random starts after the middle of the ranges
constexpr std::uint64_t kIkRandomSeed = 0x6a09e667f3bcc909ULL;

// The request's seed_mode (SolvePositionIK's SEED_* values).
enum class IkSeedMode : std::uint8_t {
  kAuto = 0,     // the user's seed (when given), then the current angles, then the stand-in's own starts
  kUser = 1,     // the user's seed only (none given: invalid)
  kCurrent = 2,  // the current joint angles only
  kNsMap = 3,    // the stand-in's own starts only (Baxter: its nullspace setpoints; the stand-in has no
                 // nullspace map and starts from the middle of the ranges, then pseudo-random vectors)
};

// The response's result_type: the kind of start that succeeded (SEED_USER, SEED_CURRENT, SEED_NS_MAP
// values), or kInvalid (RESULT_INVALID).
enum class IkResultType : std::uint8_t { kInvalid = 0, kUser = 1, kCurrent = 2, kNsMap = 3 };

struct IkRequest {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // root (base) <- endpoint
  // All joint positions of the robot now (RobotModel variable order, variableCount() values):
  // the SEED_CURRENT start, and the values of the joints outside the arm.
  std::vector<double> current;
  // The user's seed: the arm's joint angles in jointNames() order, or empty for none.
  std::vector<double> user_seed;
  IkSeedMode mode = IkSeedMode::kAuto;
};

struct IkResult {
  bool valid = false;
  IkResultType result_type = IkResultType::kInvalid;
  std::vector<double> joints;  // jointNames() order: the solution, or the best start's end when invalid
  double position_error = 0.0;     // m, of `joints`
  double orientation_error = 0.0;  // rad, of `joints`
  int starts = 0;                  // starts tried
  int iterations = 0;              // least-squares steps taken over all starts
  std::string message;             // why it is invalid ("" when valid)
};

class PositionIk {
 public:
  // The arm whose endpoint is the link `endpoint` (Baxter: "left_gripper", "right_gripper"); throws
  // std::runtime_error when the model has no such link or no movable joint leads to it. The model
  // must outlive this object.
  PositionIk(const RobotModel& model, const std::string& endpoint);

  const std::string& endpoint() const { return kinematics_.endpoint(); }
  // The arm's joints, root to endpoint (Baxter: <side>_s0, s1, e0, e1, w0, w1, w2).
  const std::vector<std::string>& jointNames() const { return names_; }
  const std::vector<int>& variables() const { return variables_; }  // their RobotModel variable indices
  double lower(int i) const { return lower_[i]; }  // limits used (continuous joints: -pi..pi)
  double upper(int i) const { return upper_[i]; }
  // An upper bound on the distance from the first joint's axis point to the endpoint's origin.
  double reach() const { return reach_; }

  // The endpoint's pose (root <- endpoint) with the arm at `arm` (jointNames() order) and the other
  // joints at `others` (variableCount() values).
  Eigen::Isometry3d endpointPose(const std::vector<double>& arm, const std::vector<double>& others) const;

  // Throws std::invalid_argument when request.current does not have variableCount() values or the
  // user seed is neither empty nor jointNames().size() finite values.
  IkResult solve(const IkRequest& request) const;

 private:
  struct Attempt {
    std::vector<double> arm;
    double position_error = 0.0, orientation_error = 0.0;
    int iterations = 0;
  };
  Attempt descend(const Eigen::Isometry3d& target, std::vector<double> arm, std::vector<double> full) const;
  void errors(const Eigen::Isometry3d& target, const Eigen::Isometry3d& pose, Eigen::Matrix<double, 6, 1>* error) const;

  const RobotModel& model_;
  EndpointKinematics kinematics_;
  int link_ = -1;
  int base_link_ = -1;  // the child link of the first arm joint (its origin is on that joint's axis)
  std::vector<std::string> names_;
  std::vector<int> variables_;
  std::vector<double> lower_, upper_;
  double reach_ = 0.0;
};

}  // namespace standin
}  // namespace bala
