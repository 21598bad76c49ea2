// The thin roscpp layer of the stand-in: speaks the Baxter SDK interface (topics and
// services of SDK 1.2.0) on top of the ROS-free World and BaxterController, and runs
// the simulation loop (physics, joint states, cameras) in real time. The room has a person
// performing scenes (standin::PersonStream), stepped with the physics; its ground truth
// (/standin/scene) and skeleton (tf) go out with every head-camera frame, stamped alike.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <baxter_core_msgs/CloseCamera.h>
#include <baxter_core_msgs/DigitalOutputCommand.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/JointCommand.h>
#include <baxter_core_msgs/ListCameras.h>
#include <baxter_core_msgs/OpenCamera.h>
#include <baxter_core_msgs/SolvePositionIK.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include "bala/Demonstrate.h"
#include "bala/PressNavigatorButton.h"
#include "bala/SetScene.h"
#include "bala/standin/baxter_controller.h"
#include "bala/standin/camera_manager.h"
#include "bala/standin/clip_variation.h"
#include "bala/standin/digital_io.h"
#include "bala/standin/endpoint.h"
#include "bala/standin/navigators.h"
#include "bala/standin/person_stream.h"
#include "bala/standin/position_ik.h"
#include "bala/standin/world.h"

namespace bala {

class BaxterStandin {
 public:
  // Reads the private parameters (config/standin.yaml), builds the world and advertises
  // everything. ok() is false (after a FATAL message) when the parameters, the URDF or the
  // world file are unusable.
  BaxterStandin(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }
  // Runs the simulation loop until ROS shuts down (callbacks need a spinner thread).
  void run();

  // For extensions (part 2's scenes): the world and the lock that guards it.
  standin::World& world() { return *world_; }
  std::mutex& mutex() { return mutex_; }

 private:
  struct CameraStream {  // one rendered camera and its topics
    std::string name;     // world camera name
    std::string frame_id;
    ros::Publisher image, info, depth, depth_info;
    bool is_chest = false;
    int width = 640, height = 400;
    double period = 1.0 / 30.0;
    ros::Time next_due;
  };

  bool initialise();
  bool initialisePerson(const std::string& package);
  void warnThrottled(const std::string& text);
  void tick(const ros::Time& now, double dt);
  void publishJointStates(const ros::Time& now);
  void publishStates(const ros::Time& now);
  void publishEndpoints(const ros::Time& now);
  void publishDigital(int component);  // /robot/digital_io/<name>/state of one component
  void publishAllDigital();            // every component's, and /robot/digital_io_states
  bool frameDue(CameraStream& stream, const ros::Time& now);  // true once per frame period (and advances it)
  void renderStream(CameraStream& stream, const ros::Time& now);
  // Ground truth and skeleton tf of the person now, stamped `stamp` (a head-camera frame's).
  void publishPerson(const ros::Time& stamp);
  ros::Time streamStamp(double stream_time) const;  // the ROS time of a time of the person's stream
  void fillImage(const standin::RenderTarget& target, const std::string& encoding, const std::string& frame_id,
                 const ros::Time& stamp, sensor_msgs::Image* msg) const;
  sensor_msgs::CameraInfo cameraInfo(const standin::CameraIntrinsics& k, const std::string& frame_id,
                                     const ros::Time& stamp) const;
  void sendStaticTransforms();
  void report(const standin::CommandResult& result, const std::string& what);

  // Callbacks
  void jointCommand(const std::string& limb, const baxter_core_msgs::JointCommand& msg);
  void headPan(const baxter_core_msgs::HeadPanCommand& msg);
  void headNod(const std_msgs::Bool& msg);
  void superEnable(const std_msgs::Bool& msg);
  void superStop();
  void superReset();
  void xdisplay(const sensor_msgs::Image& msg);
  void digitalOutput(const baxter_core_msgs::DigitalOutputCommand& msg);
  void observerPose(const geometry_msgs::PoseStamped& msg);
  bool listCameras(baxter_core_msgs::ListCameras::Request&, baxter_core_msgs::ListCameras::Response& res);
  bool openCamera(baxter_core_msgs::OpenCamera::Request& req, baxter_core_msgs::OpenCamera::Response& res);
  bool closeCamera(baxter_core_msgs::CloseCamera::Request& req, baxter_core_msgs::CloseCamera::Response& res);
  bool pressNavigator(bala::PressNavigatorButton::Request& req, bala::PressNavigatorButton::Response& res);
  bool setScene(bala::SetScene::Request& req, bala::SetScene::Response& res);
  bool demonstrate(bala::Demonstrate::Request& req, bala::Demonstrate::Response& res);
  // /ExternalTools/<side>/PositionKinematicsNode/IKService of the arm iks_[arm]. Reads the joint
  // state under the lock and solves without it (a far pose tries every start: tens of ms).
  bool solvePositionIk(std::size_t arm, baxter_core_msgs::SolvePositionIK::Request& req,
                       baxter_core_msgs::SolvePositionIK::Response& res);

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  std::mutex mutex_;  // guards everything below that callbacks touch
  std::shared_ptr<standin::RobotModel> robot_;
  std::unique_ptr<standin::World> world_;
  std::unique_ptr<standin::BaxterController> controller_;
  std::unique_ptr<standin::CameraManager> cameras_;
  standin::Navigators navigators_;
  standin::DigitalIO digital_io_;  // its navigator buttons and lights are navigators_'s
  std::vector<std::pair<std::string, std::unique_ptr<standin::EndpointKinematics>>> endpoints_;  // left, right
  std::vector<Eigen::Isometry3d> link_poses_;  // forward kinematics buffer (base <- link)
  // The arms' position IK (left, right; endpoints <side>_gripper as endpoints_). Const after
  // initialise(), so the IK services use them without the lock.
  std::vector<std::pair<std::string, std::unique_ptr<standin::PositionIk>>> iks_;
  std::map<std::string, CameraStream> baxter_streams_;  // head and hand cameras
  CameraStream chest_, observer_;
  bool chest_enabled_ = true, observer_enabled_ = true;
  Eigen::Isometry3d observer_pose_ = Eigen::Isometry3d::Identity();
  standin::CameraIntrinsics observer_intrinsics_;
  standin::RenderTarget target_;
  // The person (nullptr when ~person/enabled is false); declared after world_, destroyed first.
  std::unique_ptr<standin::PersonStream> person_;
  std::string person_tf_prefix_ = "person/";
  // ~person/world_variation (stream, performance): the head camera films under the world's
  // variation; frames are counted from when the world took it (the noise seed: from the
  // stream's start, or per performance), the noise and blur scaled from the exported frames'
  // pixels (~person/variation_image_size) to the camera's.
  double variation_image_size_ = 227.0;
  std::uint64_t head_clip_ = ~std::uint64_t{0}, head_clip_frame_ = 0;
  ros::Time stream_epoch_;          // ROS time at which the person's stream clock read 0
  ros::Time next_truth_due_;        // ground-truth clock while the head camera is closed
  ros::Publisher scene_pub_;
  tf2_ros::TransformBroadcaster person_tf_;

  // Parameters
  std::string world_frame_ = "world";
  std::string camera_encoding_ = "bgra8";
  double joint_state_rate_ = 100.0, state_rate_ = 50.0, digital_io_rate_ = 10.0;
  double warn_throttle_ = 5.0;
  bool lazy_cameras_ = true;
  double max_lag_ = 0.25;
  std::map<std::string, ros::WallTime> last_warning_;

  ros::Publisher joint_states_, robot_state_, head_state_;
  std::map<std::string, ros::Publisher> navigator_pubs_;
  std::vector<ros::Publisher> endpoint_pubs_;  // parallel to endpoints_
  std::vector<ros::Publisher> digital_pubs_;   // parallel to digital_io_.components()
  ros::Publisher digital_states_;
  std::vector<ros::Subscriber> subscribers_;
  std::vector<ros::ServiceServer> services_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::vector<std::pair<std::string, int>> joint_state_order_;  // name, variable (sorted by name)
  double next_state_time_ = 0.0, next_digital_io_time_ = 0.0;
};

}  // namespace bala
