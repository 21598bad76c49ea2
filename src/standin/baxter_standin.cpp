#include "bala/ros/baxter_standin.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <baxter_core_msgs/AssemblyState.h>
#include <baxter_core_msgs/DigitalIOState.h>
#include <baxter_core_msgs/DigitalIOStates.h>
#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/HeadState.h>
#include <baxter_core_msgs/NavigatorState.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/package.h>
#include <sensor_msgs/JointState.h>

#include "bala/StandinScene.h"

namespace bala {

namespace {
geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& pose, const std::string& parent,
                                            const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = pose.translation().x();
  t.transform.translation.y = pose.translation().y();
  t.transform.translation.z = pose.translation().z();
  const Eigen::Quaterniond q(pose.linear());
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

// s: how far ROS time may run ahead of the person's (physics) clock before it is re-anchored.
constexpr double kStreamClockTolerance = 0.1;

// The Baxter software version the stand-in speaks: rethink/software_version, which the SDK's
// RobotEnable(versioned=True) compares (its first three numbers) with the SDK's own version.
constexpr const char* kSoftwareVersion = "1.2.0";

bool readVector3(const ros::NodeHandle& pnh, const std::string& name, Eigen::Vector3d* out) {
  std::vector<double> values;
  if (!pnh.getParam(name, values)) return true;  // keep the default
  if (values.size() != 3 || !std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]))
    return false;
  *out = Eigen::Vector3d(values[0], values[1], values[2]);
  return true;
}
}  // namespace

BaxterStandin::BaxterStandin(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  try {
    ok_ = initialise();
  } catch (const std::exception& e) {
    ROS_FATAL("baxter_standin: %s", e.what());
    ok_ = false;
  }
}

bool BaxterStandin::initialise() {
  // ---- parameters (documented in config/standin.yaml)
  const std::string package = ros::package::getPath("bala");
  std::string world_file, urdf_file, description_param;
  pnh_.param<std::string>("world_file", world_file, package + "/config/standin_world.yaml");
  pnh_.param<std::string>("description_param", description_param, "robot_description");
  pnh_.param<std::string>("urdf_file", urdf_file, package + "/urdf/baxter_standin.urdf");
  int seed = -1;
  pnh_.param("seed", seed, -1);
  bool start_enabled = true;
  pnh_.param("start_enabled", start_enabled, true);
  pnh_.param("joint_state_rate", joint_state_rate_, 100.0);
  pnh_.param("state_rate", state_rate_, 50.0);
  pnh_.param("digital_io_rate", digital_io_rate_, 10.0);
  pnh_.param<std::string>("world_frame", world_frame_, "world");
  pnh_.param<std::string>("camera_encoding", camera_encoding_, "bgra8");
  pnh_.param("lazy_cameras", lazy_cameras_, true);
  pnh_.param("warn_throttle", warn_throttle_, 5.0);
  pnh_.param("max_lag", max_lag_, 0.25);
  std::vector<std::string> open_at_start = {"head_camera"};
  if (pnh_.hasParam("cameras") && !pnh_.getParam("cameras", open_at_start)) {
    ROS_FATAL("baxter_standin: ~cameras must be a list of camera names, for example [head_camera]");
    return false;
  }
  standin::ControllerSettings control;
  pnh_.param("speed_ratio", control.default_speed_ratio, control.default_speed_ratio);
  pnh_.param("command_timeout", control.command_timeout, control.command_timeout);
  pnh_.param("position_gain", control.position_gain, control.position_gain);
  pnh_.param("nod_duration", control.nod_duration, control.nod_duration);
  double chest_fps = 30.0;
  int chest_width = 640, chest_height = 480;
  pnh_.param("chest_camera/enabled", chest_enabled_, true);
  pnh_.param("chest_camera/fps", chest_fps, 30.0);
  pnh_.param("chest_camera/width", chest_width, 640);
  pnh_.param("chest_camera/height", chest_height, 480);
  double observer_fps = 10.0, observer_hfov = 0.9;
  int observer_width = 640, observer_height = 480;
  Eigen::Vector3d observer_position(2.2, 0.0, 1.75), observer_target(0.18, 0.0, 1.6);
  pnh_.param("observer/enabled", observer_enabled_, true);
  pnh_.param("observer/fps", observer_fps, 10.0);
  pnh_.param("observer/width", observer_width, 640);
  pnh_.param("observer/height", observer_height, 480);
  pnh_.param("observer/hfov", observer_hfov, 0.9);
  const bool vectors_ok = readVector3(pnh_, "observer/position", &observer_position) &&
                          readVector3(pnh_, "observer/look_at", &observer_target);

  const bool encoding_ok = camera_encoding_ == "bgra8" || camera_encoding_ == "bgr8" || camera_encoding_ == "rgb8";
  if (!(joint_state_rate_ >= 10.0 && joint_state_rate_ <= 1000.0) || !(state_rate_ > 0.0 && state_rate_ <= 1000.0) ||
      !(digital_io_rate_ > 0.0 && digital_io_rate_ <= 1000.0) ||
      !encoding_ok || !(warn_throttle_ >= 0.0) || !(max_lag_ > 0.0) || !(control.default_speed_ratio >= 0.0 &&
      control.default_speed_ratio <= 1.0) || !(control.command_timeout > 0.0) || !(control.position_gain > 0.0) ||
      !(chest_fps > 0.0 && chest_fps <= 60.0) || chest_width < 16 || chest_height < 16 ||
      !(observer_fps > 0.0 && observer_fps <= 60.0) || observer_width < 16 || observer_height < 16 ||
      !(observer_hfov > 0.05 && observer_hfov < 3.0) || !vectors_ok || seed < -1) {
    ROS_FATAL("baxter_standin: invalid parameters (joint_state_rate %.1f, state_rate %.1f, digital_io_rate %.1f, "
              "camera_encoding '%s', "
              "speed_ratio %.2f, command_timeout %.3f, chest %dx%d@%.1f, observer %dx%d@%.1f hfov %.2f, seed %d); "
              "see config/standin.yaml",
              joint_state_rate_, state_rate_, digital_io_rate_, camera_encoding_.c_str(), control.default_speed_ratio,
              control.command_timeout, chest_width, chest_height, chest_fps, observer_width, observer_height,
              observer_fps, observer_hfov, seed);
    return false;
  }

  // ---- robot model: robot_description when set (so that rviz and the world agree), else the file
  std::string urdf;
  if (nh_.getParam(description_param, urdf) && !urdf.empty()) {
    robot_ = standin::RobotModel::fromUrdfString(urdf);
    ROS_INFO("baxter_standin: robot from parameter %s", nh_.resolveName(description_param).c_str());
  } else {
    robot_ = standin::RobotModel::fromUrdfFile(urdf_file);
    ROS_INFO("baxter_standin: robot from %s", urdf_file.c_str());
  }
  standin::WorldSettings settings = standin::loadWorldSettings(world_file);
  if (seed >= 0) settings.seed = static_cast<std::uint64_t>(seed);
  for (const char* name : {"head_camera", "left_hand_camera", "right_hand_camera"}) {
    if (!settings.cameras.count(name)) {
      ROS_FATAL("baxter_standin: the world file %s defines no camera '%s'", world_file.c_str(), name);
      return false;
    }
  }
  if (chest_enabled_ && !settings.cameras.count("chest_camera")) {
    ROS_FATAL("baxter_standin: the world file %s defines no camera 'chest_camera'", world_file.c_str());
    return false;
  }
  world_.reset(new standin::World(settings, robot_));
  controller_.reset(new standin::BaxterController(*robot_, control));
  controller_->setPositions(world_->jointPositions());
  if (start_enabled) controller_->setEnabled(true);
  cameras_.reset(new standin::CameraManager({"head_camera", "left_hand_camera", "right_hand_camera"}));
  for (const std::string& name : open_at_start) {
    const auto& names = cameras_->cameras();
    const bool known = std::find(names.begin(), names.end(), name) != names.end();
    const standin::CameraSettingsSpec spec = known ? world_->cameraSpec(name) : standin::CameraSettingsSpec();
    std::string message;
    if (cameras_->open(name, spec.width, spec.height, spec.fps, &message) != 0) {
      ROS_FATAL("baxter_standin: ~cameras: %s", message.c_str());
      return false;
    }
  }
  if (!initialisePerson(package)) return false;
  for (const auto& name : robot_->variableNames()) {
    const int v = robot_->variableIndex(name);
    const auto& driven = controller_->jointVariables();
    if (std::find(driven.begin(), driven.end(), v) != driven.end()) joint_state_order_.emplace_back(name, v);
  }
  std::sort(joint_state_order_.begin(), joint_state_order_.end());
  for (const char* side : {"left", "right"})  // Baxter's endpoint: the gripper frame
    endpoints_.emplace_back(side,
                            std::make_unique<standin::EndpointKinematics>(*robot_, std::string(side) + "_gripper"));
  for (const char* side : {"left", "right"})  // Baxter's IK solves for the same frame
    iks_.emplace_back(side, std::make_unique<standin::PositionIk>(*robot_, std::string(side) + "_gripper"));

  // What the robot tells about itself on the parameter server (the root namespace, like Baxter's),
  // set before anything is advertised: RobotEnable checks it before it waits for /robot/state.
  nh_.setParam("rethink/software_version", std::string(kSoftwareVersion));

  // ---- publishers
  joint_states_ = nh_.advertise<sensor_msgs::JointState>("robot/joint_states", 10);
  robot_state_ = nh_.advertise<baxter_core_msgs::AssemblyState>("robot/state", 1);
  head_state_ = nh_.advertise<baxter_core_msgs::HeadState>("robot/head/head_state", 1);
  for (const std::string& n : standin::Navigators::names())
    navigator_pubs_[n] = nh_.advertise<baxter_core_msgs::NavigatorState>("robot/navigators/" + n + "_navigator/state", 1);
  for (const auto& endpoint : endpoints_)
    endpoint_pubs_.push_back(
        nh_.advertise<baxter_core_msgs::EndpointState>("robot/limb/" + endpoint.first + "/endpoint_state", 1));
  for (const standin::DigitalComponent& c : digital_io_.components())
    digital_pubs_.push_back(
        nh_.advertise<baxter_core_msgs::DigitalIOState>("robot/digital_io/" + c.name + "/state", 1));
  digital_states_ = nh_.advertise<baxter_core_msgs::DigitalIOStates>("robot/digital_io_states", 1);
  const ros::Time now = ros::Time::now();
  for (const char* name : {"head_camera", "left_hand_camera", "right_hand_camera"}) {
    CameraStream stream;
    stream.name = name;
    stream.frame_id = world_->cameraSpec(name).frame;
    stream.image = nh_.advertise<sensor_msgs::Image>(std::string("cameras/") + name + "/image", 1);
    stream.info = nh_.advertise<sensor_msgs::CameraInfo>(std::string("cameras/") + name + "/camera_info", 1);
    stream.next_due = now;
    baxter_streams_[name] = stream;
  }
  if (chest_enabled_) {
    chest_.name = "chest_camera";
    chest_.is_chest = true;
    chest_.frame_id = world_->cameraSpec("chest_camera").frame;
    chest_.width = chest_width;
    chest_.height = chest_height;
    chest_.period = 1.0 / chest_fps;
    chest_.image = nh_.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 1);
    chest_.info = nh_.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 1);
    chest_.depth = nh_.advertise<sensor_msgs::Image>("camera/depth/image_raw", 1);
    chest_.depth_info = nh_.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 1);
    chest_.next_due = now;
  }
  if (person_) scene_pub_ = nh_.advertise<bala::StandinScene>("standin/scene", 100);
  next_truth_due_ = now;
  if (observer_enabled_) {
    observer_.name = "observer";
    observer_.frame_id = "standin_observer_optical";
    observer_.width = observer_width;
    observer_.height = observer_height;
    observer_.period = 1.0 / observer_fps;
    observer_.image = nh_.advertise<sensor_msgs::Image>("standin/observer/image", 1);
    observer_.info = nh_.advertise<sensor_msgs::CameraInfo>("standin/observer/camera_info", 1);
    observer_.next_due = now;
    observer_intrinsics_ = standin::CameraIntrinsics::fromHorizontalFov(observer_width, observer_height, observer_hfov);
    observer_pose_ = standin::lookAt(observer_position, observer_target);
  }

  // ---- subscribers and services
  for (const std::string limb : {"left", "right"}) {
    subscribers_.push_back(nh_.subscribe<baxter_core_msgs::JointCommand>(
        "robot/limb/" + limb + "/joint_command", 10,
        [this, limb](const baxter_core_msgs::JointCommand::ConstPtr& msg) { jointCommand(limb, *msg); }));
    subscribers_.push_back(nh_.subscribe<std_msgs::Float64>(
        "robot/limb/" + limb + "/set_speed_ratio", 1, [this, limb](const std_msgs::Float64::ConstPtr& msg) {
          std::lock_guard<std::mutex> lock(mutex_);
          report(controller_->setSpeedRatio(limb, msg->data), limb + " speed ratio");
        }));
    subscribers_.push_back(nh_.subscribe<std_msgs::Float64>(
        "robot/limb/" + limb + "/joint_command_timeout", 1, [this, limb](const std_msgs::Float64::ConstPtr& msg) {
          std::lock_guard<std::mutex> lock(mutex_);
          report(controller_->setCommandTimeout(limb, msg->data), limb + " joint command timeout");
        }));
  }
  subscribers_.push_back(nh_.subscribe<baxter_core_msgs::HeadPanCommand>(
      "robot/head/command_head_pan", 10, [this](const baxter_core_msgs::HeadPanCommand::ConstPtr& m) { headPan(*m); }));
  subscribers_.push_back(nh_.subscribe<std_msgs::Bool>(
      "robot/head/command_head_nod", 10, [this](const std_msgs::Bool::ConstPtr& m) { headNod(*m); }));
  subscribers_.push_back(nh_.subscribe<std_msgs::Bool>(
      "robot/set_super_enable", 10, [this](const std_msgs::Bool::ConstPtr& m) { superEnable(*m); }));
  subscribers_.push_back(
      nh_.subscribe<std_msgs::Empty>("robot/set_super_stop", 10, [this](const std_msgs::Empty::ConstPtr&) { superStop(); }));
  subscribers_.push_back(nh_.subscribe<std_msgs::Empty>("robot/set_super_reset", 10,
                                                        [this](const std_msgs::Empty::ConstPtr&) { superReset(); }));
  subscribers_.push_back(nh_.subscribe<sensor_msgs::Image>(
      "robot/xdisplay", 1, [this](const sensor_msgs::Image::ConstPtr& m) { xdisplay(*m); }));
  subscribers_.push_back(nh_.subscribe<baxter_core_msgs::DigitalOutputCommand>(
      "robot/digital_io/command", 10,
      [this](const baxter_core_msgs::DigitalOutputCommand::ConstPtr& m) { digitalOutput(*m); }));
  if (observer_enabled_) {
    subscribers_.push_back(nh_.subscribe<geometry_msgs::PoseStamped>(
        "standin/observer/pose", 1, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { observerPose(*m); }));
  }
  services_.push_back(nh_.advertiseService("cameras/list", &BaxterStandin::listCameras, this));
  services_.push_back(nh_.advertiseService("cameras/open", &BaxterStandin::openCamera, this));
  services_.push_back(nh_.advertiseService("cameras/close", &BaxterStandin::closeCamera, this));
  services_.push_back(nh_.advertiseService("standin/press_navigator_button", &BaxterStandin::pressNavigator, this));
  services_.push_back(nh_.advertiseService("standin/set_scene", &BaxterStandin::setScene, this));
  services_.push_back(nh_.advertiseService("standin/demonstrate", &BaxterStandin::demonstrate, this));
  for (std::size_t arm = 0; arm < iks_.size(); ++arm)
    services_.push_back(
        nh_.advertiseService<baxter_core_msgs::SolvePositionIK::Request, baxter_core_msgs::SolvePositionIK::Response>(
            "ExternalTools/" + iks_[arm].first + "/PositionKinematicsNode/IKService",
            [this, arm](baxter_core_msgs::SolvePositionIK::Request& req,
                        baxter_core_msgs::SolvePositionIK::Response& res) { return solvePositionIk(arm, req, res); }));

  sendStaticTransforms();
  std::string open_list;
  for (const auto& c : cameras_->openCameras()) open_list += " " + c;
  ROS_INFO("baxter_standin: world %s (seed %llu, %zu bodies), robot %s %s; open cameras:%s%s%s", world_file.c_str(),
           static_cast<unsigned long long>(settings.seed), world_->bodyCount(), robot_->name().c_str(),
           controller_->enabled() ? "enabled" : "disabled", open_list.c_str(),
           chest_enabled_ ? "; chest RGB-D on /camera" : "", observer_enabled_ ? "; observer view on /standin/observer" : "");
  return true;
}

bool BaxterStandin::initialisePerson(const std::string& package) {
  // ---- parameters under ~person (documented in config/standin.yaml)
  bool enabled = true;
  pnh_.param("person/enabled", enabled, true);
  if (!enabled) {
    ROS_INFO("baxter_standin: no person (~person/enabled is false)");
    return true;
  }
  std::string scenes_file, variations_file, mode_name;
  pnh_.param<std::string>("person/scenes_file", scenes_file, package + "/config/scenes.yaml");
  pnh_.param<std::string>("variations_file", variations_file, package + "/config/variations.yaml");
  pnh_.param<std::string>("person/tf_prefix", person_tf_prefix_, "person/");
  pnh_.param<std::string>("person/schedule/mode", mode_name, "random");
  person::ScheduleSpec schedule;
  if (!person::parseScheduleMode(mode_name, &schedule.mode)) {
    ROS_FATAL("baxter_standin: ~person/schedule/mode '%s' is not one of list, random, repeat", mode_name.c_str());
    return false;
  }
  if (pnh_.hasParam("person/schedule/scenes") && !pnh_.getParam("person/schedule/scenes", schedule.scenes)) {
    ROS_FATAL("baxter_standin: ~person/schedule/scenes must be a list of scene names, for example [wipe_table]");
    return false;
  }
  int order_seed = 0, first_seed = 200000;
  pnh_.param("person/schedule/seed", order_seed, 0);
  pnh_.param("person/schedule/first_seed", first_seed, 200000);
  pnh_.param("person/appearance_per_clip", schedule.appearance_per_clip, false);
  std::string world_variation = "stream";
  if (pnh_.hasParam("person/world_variation") && !pnh_.getParam("person/world_variation", world_variation)) {
    ROS_FATAL("baxter_standin: ~person/world_variation must be a string: stream, performance or none");
    return false;
  }
  if (!person::parseWorldVariation(world_variation, &schedule.world_variation)) {
    ROS_FATAL("baxter_standin: ~person/world_variation '%s' is not one of stream, performance, none",
              world_variation.c_str());
    return false;
  }
  pnh_.param("person/variation_image_size", variation_image_size_, 227.0);
  if (order_seed < 0 || first_seed < 1) {
    ROS_FATAL("baxter_standin: ~person/schedule/seed (%d) must be >= 0 and ~person/schedule/first_seed (%d) >= 1",
              order_seed, first_seed);
    return false;
  }
  if (!(variation_image_size_ >= 16.0 && variation_image_size_ <= 4096.0)) {
    ROS_FATAL("baxter_standin: ~person/variation_image_size (%.1f) must be in 16..4096 pixels", variation_image_size_);
    return false;
  }
  schedule.order_seed = static_cast<std::uint64_t>(order_seed);
  schedule.person_seed = static_cast<std::uint64_t>(order_seed);  // same seed, same person
  schedule.first_seed = static_cast<std::uint32_t>(first_seed);

  // ---- the person: its library, the variation ranges and the schedule; any error names its file or scene
  try {
    person_ = std::make_unique<standin::PersonStream>(*world_, person::SceneLibrary::load(scenes_file),
                                                      person::loadVariationRanges(variations_file), schedule);
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("baxter_standin: ~person/schedule: %s", e.what());
    return false;
  }
  stream_epoch_ = ros::Time::now();
  const person::GroundTruth& g = person_->groundTruth();
  const char* look = "the room keeps the world file's look";  // none
  if (schedule.world_variation == person::ScheduleSpec::WorldVariation::Stream)
    look = "one look of the room and the head camera for the whole stream";
  else if (schedule.world_variation == person::ScheduleSpec::WorldVariation::Performance)
    look = "the room and the head camera take each performance's look (a scene-boundary cue)";
  ROS_INFO("baxter_standin: person from %s, variations %s (world_variation %s: %s), schedule %s (seed %d), first %s; "
           "ground truth on /standin/scene, skeleton on tf as %s*",
           scenes_file.c_str(), variations_file.c_str(), person::worldVariationName(schedule.world_variation), look,
           mode_name.c_str(), order_seed, g.clip_id.c_str(), person_tf_prefix_.c_str());
  return true;
}

void BaxterStandin::warnThrottled(const std::string& text) {
  // Throttled per message, so that different problems are all reported once in a while.
  const ros::WallTime now = ros::WallTime::now();
  auto it = last_warning_.find(text);
  if (it != last_warning_.end() && (now - it->second).toSec() < warn_throttle_) return;
  if (last_warning_.size() > 256) last_warning_.clear();
  last_warning_[text] = now;
  ROS_WARN("baxter_standin: %s", text.c_str());
}

void BaxterStandin::report(const standin::CommandResult& result, const std::string& what) {
  if (result.status == standin::CommandStatus::kRejected)
    warnThrottled(what + " rejected: " + result.message);
  else if (result.status == standin::CommandStatus::kIgnored)
    warnThrottled(result.message);
  else if (result.clamped)
    warnThrottled(what + ": " + result.message);
}

// ------------------------------------------------------------------ callbacks

void BaxterStandin::jointCommand(const std::string& limb, const baxter_core_msgs::JointCommand& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  report(controller_->jointCommand(limb, msg.mode, msg.names, msg.command, ros::Time::now().toSec()),
         "/robot/limb/" + limb + "/joint_command");
}

void BaxterStandin::headPan(const baxter_core_msgs::HeadPanCommand& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  report(controller_->headPan(msg.target, msg.speed_ratio, msg.enable_pan_request), "/robot/head/command_head_pan");
}

void BaxterStandin::headNod(const std_msgs::Bool& msg) {
  if (!msg.data) return;
  std::lock_guard<std::mutex> lock(mutex_);
  report(controller_->nod(ros::Time::now().toSec()), "/robot/head/command_head_nod");
}

void BaxterStandin::superEnable(const std_msgs::Bool& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  report(controller_->setEnabled(msg.data), "/robot/set_super_enable");
  ROS_INFO("baxter_standin: robot %s", controller_->enabled() ? "enabled" : "disabled");
}

void BaxterStandin::superStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  controller_->stop();
  ROS_INFO("baxter_standin: robot stopped (reset with /robot/set_super_reset)");
}

void BaxterStandin::superReset() {
  std::lock_guard<std::mutex> lock(mutex_);
  controller_->reset();
  ROS_INFO("baxter_standin: robot reset (disabled)");
}

void BaxterStandin::xdisplay(const sensor_msgs::Image& msg) {
  // Accept what Baxter's screen accepts: up to 1024x600, 8-bit colour or grey.
  int channels = 0;
  if (msg.encoding == "rgb8" || msg.encoding == "bgr8") channels = 3;
  if (msg.encoding == "rgba8" || msg.encoding == "bgra8") channels = 4;
  if (msg.encoding == "mono8") channels = 1;
  std::string problem;
  if (channels == 0)
    problem = "unsupported encoding '" + msg.encoding + "' (rgb8, bgr8, rgba8, bgra8, mono8)";
  else if (msg.width == 0 || msg.height == 0 || msg.width > 1024 || msg.height > 600)
    problem = "size " + std::to_string(msg.width) + "x" + std::to_string(msg.height) + " outside 1x1..1024x600";
  else if (msg.step < msg.width * channels || msg.data.size() != static_cast<std::size_t>(msg.step) * msg.height)
    problem = "step " + std::to_string(msg.step) + " and " + std::to_string(msg.data.size()) + " bytes do not fit " +
              std::to_string(msg.width) + "x" + std::to_string(msg.height) + " " + msg.encoding;
  if (!problem.empty()) {
    warnThrottled("/robot/xdisplay image rejected: " + problem);
    return;
  }
  const bool bgr = msg.encoding[0] == 'b';
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(msg.width) * msg.height * 3);
  for (std::uint32_t y = 0; y < msg.height; ++y) {
    const std::uint8_t* src = &msg.data[static_cast<std::size_t>(y) * msg.step];
    std::uint8_t* dst = &rgb[static_cast<std::size_t>(y) * msg.width * 3];
    for (std::uint32_t x = 0; x < msg.width; ++x, src += channels, dst += 3) {
      if (channels == 1) {
        dst[0] = dst[1] = dst[2] = src[0];
      } else {
        dst[0] = src[bgr ? 2 : 0];
        dst[1] = src[1];
        dst[2] = src[bgr ? 0 : 2];
      }
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  world_->setFaceImage(static_cast<int>(msg.width), static_cast<int>(msg.height), rgb.data(), msg.width * 3);
}

void BaxterStandin::digitalOutput(const baxter_core_msgs::DigitalOutputCommand& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string message;
  if (!digital_io_.command(msg.name, msg.value, &message)) {
    warnThrottled("/robot/digital_io/command refused: " + message);
    return;
  }
  publishDigital(digital_io_.index(msg.name));  // at once: DigitalIO.set_output() waits for it
}

void BaxterStandin::observerPose(const geometry_msgs::PoseStamped& msg) {
  const auto& p = msg.pose.position;
  const auto& o = msg.pose.orientation;
  const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(q.norm()) ||
      std::fabs(q.norm() - 1.0) > 1e-3 || (!msg.header.frame_id.empty() && msg.header.frame_id != world_frame_)) {
    warnThrottled("/standin/observer/pose rejected: needs a finite pose with a unit quaternion in frame '" +
                  world_frame_ + "'");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  observer_pose_ = Eigen::Isometry3d::Identity();
  observer_pose_.linear() = q.normalized().toRotationMatrix();
  observer_pose_.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  sendStaticTransforms();
}

bool BaxterStandin::listCameras(baxter_core_msgs::ListCameras::Request&, baxter_core_msgs::ListCameras::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.cameras = cameras_->cameras();
  return true;
}

bool BaxterStandin::openCamera(baxter_core_msgs::OpenCamera::Request& req, baxter_core_msgs::OpenCamera::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string message;
  res.err = cameras_->open(req.name, req.settings.width, req.settings.height, req.settings.fps, &message);
  if (res.err != 0) {
    warnThrottled("/cameras/open " + req.name + " failed: " + message);
  } else {
    const standin::CameraMode mode = cameras_->mode(req.name);
    baxter_streams_[req.name].next_due = ros::Time::now();
    ROS_INFO("baxter_standin: camera %s open at %dx%d, %.1f fps", req.name.c_str(), mode.width, mode.height, mode.fps);
  }
  return true;
}

bool BaxterStandin::closeCamera(baxter_core_msgs::CloseCamera::Request& req, baxter_core_msgs::CloseCamera::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string message;
  res.err = cameras_->close(req.name, &message);
  if (res.err != 0)
    warnThrottled("/cameras/close " + req.name + " failed: " + message);
  else
    ROS_INFO("baxter_standin: camera %s closed", req.name.c_str());
  return true;
}

bool BaxterStandin::pressNavigator(bala::PressNavigatorButton::Request& req, bala::PressNavigatorButton::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string message;
  res.success = true;
  if (req.button != -1) {
    const double duration = req.duration == 0.0f ? 0.2 : static_cast<double>(req.duration);
    res.success = navigators_.press(req.navigator, req.button, duration, ros::Time::now().toSec(), &message);
  }
  if (res.success && req.wheel_delta != 0) res.success = navigators_.turn(req.navigator, req.wheel_delta, &message);
  if (res.success && req.button == -1 && req.wheel_delta == 0) {
    res.success = false;
    message = "nothing to do: give a button (0, 1, 2) or a wheel_delta";
  }
  res.message = message;
  if (!res.success) warnThrottled("/standin/press_navigator_button: " + message);
  return true;
}

bool BaxterStandin::setScene(bala::SetScene::Request& req, bala::SetScene::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!person_) {
    res.success = false;
    res.message = "the stand-in has no person (~person/enabled is false)";
  } else {
    std::string error;
    res.success = person_->setScene(req.scene, req.seed, &error);
    res.message = res.success ? "now " + person_->groundTruth().clip_id : error;
  }
  if (res.success)
    ROS_INFO("baxter_standin: /standin/set_scene: %s", res.message.c_str());
  else
    warnThrottled("/standin/set_scene refused: " + res.message);
  return true;
}

bool BaxterStandin::demonstrate(bala::Demonstrate::Request& req, bala::Demonstrate::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  double start = 0.0, end = 0.0;
  if (!person_) {
    res.success = false;
    res.message = "the stand-in has no person (~person/enabled is false)";
  } else {
    std::string error;
    res.success = person_->demonstrate(req.scene, req.seed, &start, &end, &error);
    res.message = res.success ? "demonstrating " + person_->groundTruth().clip_id + ", then the schedule resumes" : error;
  }
  if (res.success) {
    res.start = streamStamp(start);
    res.end = streamStamp(end);
    ROS_INFO("baxter_standin: /standin/demonstrate: %s (%.1f s from now, %.1f s long)", res.message.c_str(),
             (res.start - ros::Time::now()).toSec(), end - start);
  } else {
    warnThrottled("/standin/demonstrate refused: " + res.message);
  }
  return true;
}

bool BaxterStandin::solvePositionIk(std::size_t arm, baxter_core_msgs::SolvePositionIK::Request& req,
                                    baxter_core_msgs::SolvePositionIK::Response& res) {
  const standin::PositionIk& ik = *iks_[arm].second;
  const std::string service = "/ExternalTools/" + iks_[arm].first + "/PositionKinematicsNode/IKService";
  // The state the request is solved against: the joint positions now, the links' poses at them
  // (a pose may be given in any link's frame) and the robot's place in the world.
  std::vector<double> current;
  std::vector<Eigen::Isometry3d> links;
  Eigen::Isometry3d base_in_world;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current = controller_->positions();
    base_in_world = world_->robotBasePose();
  }
  robot_->forwardKinematics(current, &links);
  const std::string& root = robot_->links()[0].name;
  std::vector<std::string> problems;
  const bool mode_known = req.seed_mode <= baxter_core_msgs::SolvePositionIK::Request::SEED_NS_MAP;
  if (!mode_known)
    problems.push_back("seed_mode " + std::to_string(req.seed_mode) + " is not SEED_AUTO, SEED_USER, SEED_CURRENT or "
                       "SEED_NS_MAP (0..3); every pose is invalid");
  const ros::Time now = ros::Time::now();
  for (std::size_t i = 0; i < req.pose_stamp.size(); ++i) {
    const geometry_msgs::PoseStamped& stamped = req.pose_stamp[i];
    const std::string where = "pose_stamp[" + std::to_string(i) + "]";
    sensor_msgs::JointState joints;
    joints.header.stamp = now;
    joints.name = ik.jointNames();
    joints.position.assign(ik.jointNames().size(), 0.0);  // zeros unless valid
    bool valid = false;
    std::uint8_t result_type = baxter_core_msgs::SolvePositionIK::Response::RESULT_INVALID;
    // The target: a finite position and a non-zero finite quaternion (normalised), in the root
    // frame (base), the world frame or any link of the robot (at the current joint positions).
    const auto& p = stamped.pose.position;
    const auto& o = stamped.pose.orientation;
    const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
    std::string frame = stamped.header.frame_id;
    if (!frame.empty() && frame[0] == '/') frame.erase(0, 1);
    Eigen::Isometry3d frame_pose = Eigen::Isometry3d::Identity();  // root <- frame
    bool frame_known = true;
    if (frame.empty() || frame == root) {
      // as given
    } else if (frame == world_frame_) {
      frame_pose = base_in_world.inverse();
    } else if (robot_->linkIndex(frame) >= 0) {
      frame_pose = links[robot_->linkIndex(frame)];
    } else {
      frame_known = false;
    }
    if (!mode_known) {
      // reported once above
    } else if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(q.norm()) ||
               q.norm() < 1e-6) {
      problems.push_back(where + " is malformed (a position or orientation that is not finite, or a zero quaternion)");
    } else if (!frame_known) {
      problems.push_back(where + " is in frame '" + stamped.header.frame_id + "'; the IK service takes '" + root +
                         "', '" + world_frame_ + "' or a link of the robot");
    } else {
      standin::IkRequest request;
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.linear() = q.normalized().toRotationMatrix();
      target.translation() = Eigen::Vector3d(p.x, p.y, p.z);
      request.target = frame_pose * target;
      request.current = current;
      request.mode = static_cast<standin::IkSeedMode>(req.seed_mode);
      // The user's seed for this pose: seed_angles[i], by joint name (arm joints it does not name
      // keep their current angles), or seven unnamed positions in s0..w2 order.
      if (i < req.seed_angles.size()) {
        const sensor_msgs::JointState& seed = req.seed_angles[i];
        std::vector<double> angles(ik.jointNames().size());
        for (std::size_t j = 0; j < angles.size(); ++j) angles[j] = current[ik.variables()[j]];
        bool usable = true;
        int named = 0;
        if (seed.name.empty() && seed.position.size() == angles.size()) {
          angles = seed.position;
          named = static_cast<int>(angles.size());
        } else if (seed.name.size() != seed.position.size()) {
          usable = false;
        } else {
          for (std::size_t k = 0; k < seed.name.size(); ++k) {
            const auto it = std::find(ik.jointNames().begin(), ik.jointNames().end(), seed.name[k]);
            if (it == ik.jointNames().end()) continue;  // another arm's or the head's: not this arm's seed
            angles[it - ik.jointNames().begin()] = seed.position[k];
            ++named;
          }
        }
        usable = usable && named > 0 &&
                 std::all_of(angles.begin(), angles.end(), [](double a) { return std::isfinite(a); });
        if (usable)
          request.user_seed = angles;
        else if (!seed.name.empty() || !seed.position.empty())
          problems.push_back("seed_angles[" + std::to_string(i) + "] ignored: it needs finite positions of " +
                             iks_[arm].first + " arm joints, one per name");
      }
      if (request.mode == standin::IkSeedMode::kUser && request.user_seed.empty())
        problems.push_back(where + ": seed_mode SEED_USER without a usable seed_angles[" + std::to_string(i) + "]");
      const standin::IkResult r = ik.solve(request);
      valid = r.valid;
      result_type = static_cast<std::uint8_t>(r.result_type);
      if (valid) joints.position = r.joints;
      ROS_DEBUG("baxter_standin: %s %s: %s (%d starts, %d steps, %.2f mm, %.4f rad)%s%s", service.c_str(),
                where.c_str(), valid ? "valid" : "invalid", r.starts, r.iterations, r.position_error * 1e3,
                r.orientation_error, valid ? "" : ": ", r.message.c_str());
    }
    res.joints.push_back(joints);
    res.isValid.push_back(valid);
    res.result_type.push_back(result_type);
  }
  if (!problems.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& problem : problems) warnThrottled(service + ": " + problem);
  }
  return true;
}

// ------------------------------------------------------------------ the loop

void BaxterStandin::run() {
  const double dt = 1.0 / joint_state_rate_;
  ros::WallTime next = ros::WallTime::now();
  while (ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tick(ros::Time::now(), dt);
    }
    next += ros::WallDuration(dt);
    const ros::WallTime now = ros::WallTime::now();
    if ((now - next).toSec() > max_lag_) {
      // Fell behind (a stall): skip ahead instead of running a burst of steps.
      warnThrottled("simulation fell behind real time; skipping ahead");
      next = now;
    }
    if (next > now) (next - now).sleep();
  }
}

void BaxterStandin::tick(const ros::Time& now, double dt) {
  const double t = now.toSec();
  controller_->update(dt, t);
  navigators_.update(t);
  for (const int component : digital_io_.syncNavigators(&navigators_)) publishDigital(component);
  world_->setJointPositions(controller_->positions());
  world_->advance(dt);  // each physics step steps the person first (PersonEngineAttachment)
  // The person's clock is the physics clock; ROS time runs ahead of it after a stall (the
  // loop skips ahead, max_lag). Re-anchor then, so that stamps of planned starts and ends
  // stay true; the usual few ms of loop jitter leave them unchanged.
  if (person_ && std::fabs((now - streamStamp(person_->time())).toSec()) > kStreamClockTolerance)
    stream_epoch_ = now - ros::Duration(person_->time());
  publishJointStates(now);
  publishEndpoints(now);
  if (t >= next_digital_io_time_) {
    publishAllDigital();
    next_digital_io_time_ = std::max(next_digital_io_time_ + 1.0 / digital_io_rate_, t);
  }
  if (t >= next_state_time_) {
    publishStates(now);
    next_state_time_ = std::max(next_state_time_ + 1.0 / state_rate_, t);
  }
  for (const std::string& name : cameras_->openCameras()) {
    CameraStream& stream = baxter_streams_[name];
    const standin::CameraMode mode = cameras_->mode(name);
    stream.width = mode.width;
    stream.height = mode.height;
    stream.period = 1.0 / mode.fps;
    if (!frameDue(stream, now)) continue;
    const bool head = name == "head_camera";
    // Ground truth for every head-camera frame (rendered or not: a subscriber to the truth
    // alone still gets the frames' stamps), with the frame's stamp.
    if (head && person_) publishPerson(now);
    renderStream(stream, now);
  }
  if (cameras_->isOpen("head_camera")) {
    next_truth_due_ = now;
  } else if (person_ && now >= next_truth_due_) {  // no head frames: the truth keeps Baxter's 30 Hz
    publishPerson(now);
    next_truth_due_ = std::max(next_truth_due_ + ros::Duration(1.0 / 30.0), now);
  }
  if (chest_enabled_ && frameDue(chest_, now)) renderStream(chest_, now);
  if (observer_enabled_ && frameDue(observer_, now)) renderStream(observer_, now);
}

ros::Time BaxterStandin::streamStamp(double stream_time) const {
  return stream_epoch_ + ros::Duration(std::max(0.0, stream_time));
}

void BaxterStandin::publishPerson(const ros::Time& stamp) {
  const person::GroundTruth& g = person_->groundTruth();
  bala::StandinScenePtr msg(new bala::StandinScene);
  msg->header.stamp = stamp;
  msg->header.frame_id = baxter_streams_["head_camera"].frame_id;
  msg->scene = g.scene;
  msg->clip_id = g.clip_id;
  msg->seed = g.seed;
  msg->phase = g.phase;
  msg->start = streamStamp(g.start);
  msg->end = streamStamp(g.end);
  scene_pub_.publish(msg);
  // The skeleton, while the person is in the room (like a skeleton tracker's user).
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (const standin::SkeletonFrame& joint : person_->skeleton())
    transforms.push_back(toTransform(joint.second, world_frame_, person_tf_prefix_ + joint.first, stamp));
  if (!transforms.empty()) person_tf_.sendTransform(transforms);
}

void BaxterStandin::publishJointStates(const ros::Time& now) {
  sensor_msgs::JointState msg;
  msg.header.stamp = now;
  const auto& q = controller_->positions();
  const auto& v = controller_->velocities();
  for (const auto& entry : joint_state_order_) {
    msg.name.push_back(entry.first);
    msg.position.push_back(q[entry.second]);
    msg.velocity.push_back(v[entry.second]);
    msg.effort.push_back(0.0);
  }
  joint_states_.publish(msg);
}

void BaxterStandin::publishEndpoints(const ros::Time& now) {
  robot_->forwardKinematics(controller_->positions(), &link_poses_);
  for (std::size_t i = 0; i < endpoints_.size(); ++i) {
    const standin::EndpointState e = endpoints_[i].second->compute(link_poses_, controller_->velocities());
    baxter_core_msgs::EndpointState msg;
    msg.header.stamp = now;
    msg.header.frame_id = robot_->links()[0].name;  // base
    msg.pose.position.x = e.pose.translation().x();
    msg.pose.position.y = e.pose.translation().y();
    msg.pose.position.z = e.pose.translation().z();
    const Eigen::Quaterniond q(e.pose.linear());
    msg.pose.orientation.x = q.x();
    msg.pose.orientation.y = q.y();
    msg.pose.orientation.z = q.z();
    msg.pose.orientation.w = q.w();
    msg.twist.linear.x = e.linear.x();
    msg.twist.linear.y = e.linear.y();
    msg.twist.linear.z = e.linear.z();
    msg.twist.angular.x = e.angular.x();
    msg.twist.angular.y = e.angular.y();
    msg.twist.angular.z = e.angular.z();
    // wrench: zero, the stand-in senses no forces
    endpoint_pubs_[i].publish(msg);
  }
}

namespace {
baxter_core_msgs::DigitalIOState digitalState(const standin::DigitalComponent& c) {
  baxter_core_msgs::DigitalIOState msg;
  msg.state = c.state ? baxter_core_msgs::DigitalIOState::ON : baxter_core_msgs::DigitalIOState::OFF;
  msg.isInputOnly = !c.output;
  return msg;
}
}  // namespace

void BaxterStandin::publishDigital(int component) {
  if (component < 0 || component >= static_cast<int>(digital_pubs_.size())) return;
  digital_pubs_[component].publish(digitalState(digital_io_.components()[component]));
}

void BaxterStandin::publishAllDigital() {
  baxter_core_msgs::DigitalIOStates all;
  for (std::size_t i = 0; i < digital_pubs_.size(); ++i) {
    const standin::DigitalComponent& c = digital_io_.components()[i];
    all.names.push_back(c.name);
    all.states.push_back(digitalState(c));
    digital_pubs_[i].publish(all.states.back());
  }
  digital_states_.publish(all);
}

void BaxterStandin::publishStates(const ros::Time& now) {
  baxter_core_msgs::AssemblyState state;
  state.ready = true;
  state.enabled = controller_->enabled();
  state.stopped = controller_->stopped();
  state.error = controller_->error();
  state.estop_button = baxter_core_msgs::AssemblyState::ESTOP_BUTTON_UNPRESSED;
  state.estop_source = baxter_core_msgs::AssemblyState::ESTOP_SOURCE_NONE;
  robot_state_.publish(state);
  baxter_core_msgs::HeadState head;
  head.pan = static_cast<float>(controller_->headPanAngle());
  head.isTurning = controller_->headTurning();
  head.isNodding = controller_->nodding(now.toSec());
  head.isPanEnabled = controller_->panEnabled();
  head_state_.publish(head);
  for (const std::string& n : standin::Navigators::names()) {
    const standin::NavigatorState& s = navigators_.state(n);
    baxter_core_msgs::NavigatorState msg;
    msg.button_names = standin::Navigators::buttonNames();
    msg.buttons.assign(s.buttons.begin(), s.buttons.end());
    msg.wheel = s.wheel;
    msg.light_names = standin::Navigators::lightNames();
    msg.lights.assign(s.lights.begin(), s.lights.end());
    navigator_pubs_[n].publish(msg);
  }
}

bool BaxterStandin::frameDue(CameraStream& stream, const ros::Time& now) {
  if (now < stream.next_due) return false;
  stream.next_due += ros::Duration(stream.period);
  if (stream.next_due < now) stream.next_due = now + ros::Duration(stream.period);
  return true;
}

void BaxterStandin::renderStream(CameraStream& stream, const ros::Time& now) {
  const bool want_image = !lazy_cameras_ || stream.image.getNumSubscribers() > 0 || stream.info.getNumSubscribers() > 0;
  const bool want_depth = stream.is_chest && (!lazy_cameras_ || stream.depth.getNumSubscribers() > 0 ||
                                              stream.depth_info.getNumSubscribers() > 0);
  if (!want_image && !want_depth) return;
  standin::VariedCameraView view;
  if (stream.name == "observer") {
    view.intrinsics = observer_intrinsics_;
    view.pose = observer_pose_;
  } else if (stream.name == "head_camera" && person_ && person_->worldVariation()) {
    // Filmed under the world's variation (~person/world_variation; stream: the stream's one,
    // performance: the performance's, as the exporter films its clip): its camera pose
    // perturbation, focal scale, noise (seeded per frame since the world took the variation:
    // the stream's start, or the performance's), blur and exposure.
    const std::uint64_t clip = person_->personWorld().variedClips();
    if (clip != head_clip_) {
      head_clip_ = clip;
      head_clip_frame_ = 0;
    }
    view = standin::variedCameraView(*world_, stream.name, stream.width, stream.height, *person_->worldVariation(),
                                     head_clip_frame_++, std::min(stream.width, stream.height) / variation_image_size_);
  } else {
    view.intrinsics = world_->cameraIntrinsics(stream.name, stream.width, stream.height);
    view.pose = world_->cameraPose(stream.name);
    view.options = world_->renderOptions(stream.name);
  }
  view.options.depth = want_depth;
  standin::renderVariedView(*world_, view, &target_);
  // camera_info keeps the nominal calibration: the perturbation plays an unknown mounting and
  // zoom error (and varied intrinsics would give the variation away to a listener).
  const sensor_msgs::CameraInfo info =
      cameraInfo(stream.name == "observer" ? observer_intrinsics_
                                           : world_->cameraIntrinsics(stream.name, stream.width, stream.height),
                 stream.frame_id, now);
  if (want_image) {
    sensor_msgs::ImagePtr image(new sensor_msgs::Image);
    fillImage(target_, stream.is_chest || stream.name == "observer" ? "rgb8" : camera_encoding_, stream.frame_id, now,
              image.get());
    stream.image.publish(image);
    stream.info.publish(info);
  }
  if (want_depth) {
    sensor_msgs::ImagePtr depth(new sensor_msgs::Image);
    depth->header.stamp = now;
    depth->header.frame_id = "camera_depth_optical_frame";
    depth->width = static_cast<std::uint32_t>(target_.width);
    depth->height = static_cast<std::uint32_t>(target_.height);
    depth->encoding = "32FC1";
    depth->is_bigendian = 0;
    depth->step = depth->width * 4;
    depth->data.resize(static_cast<std::size_t>(depth->step) * depth->height);
    std::memcpy(depth->data.data(), target_.depth.data(), depth->data.size());
    stream.depth.publish(depth);
    sensor_msgs::CameraInfo depth_info = info;
    depth_info.header.frame_id = depth->header.frame_id;
    stream.depth_info.publish(depth_info);
  }
}

void BaxterStandin::fillImage(const standin::RenderTarget& target, const std::string& encoding,
                              const std::string& frame_id, const ros::Time& stamp, sensor_msgs::Image* msg) const {
  msg->header.stamp = stamp;
  msg->header.frame_id = frame_id;
  msg->width = static_cast<std::uint32_t>(target.width);
  msg->height = static_cast<std::uint32_t>(target.height);
  msg->encoding = encoding;
  msg->is_bigendian = 0;
  const std::size_t pixels = static_cast<std::size_t>(target.width) * target.height;
  const std::uint8_t* src = target.rgb.data();
  if (encoding == "rgb8") {
    msg->step = msg->width * 3;
    msg->data.assign(src, src + pixels * 3);
    return;
  }
  const int channels = encoding == "bgra8" ? 4 : 3;
  msg->step = msg->width * channels;
  msg->data.resize(pixels * channels);
  std::uint8_t* dst = msg->data.data();
  for (std::size_t i = 0; i < pixels; ++i, src += 3, dst += channels) {
    dst[0] = src[2];
    dst[1] = src[1];
    dst[2] = src[0];
    if (channels == 4) dst[3] = 255;
  }
}

sensor_msgs::CameraInfo BaxterStandin::cameraInfo(const standin::CameraIntrinsics& k, const std::string& frame_id,
                                                  const ros::Time& stamp) const {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = frame_id;
  info.width = static_cast<std::uint32_t>(k.width);
  info.height = static_cast<std::uint32_t>(k.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

void BaxterStandin::sendStaticTransforms() {
  std::vector<geometry_msgs::TransformStamped> transforms;
  const ros::Time now = ros::Time::now();
  transforms.push_back(toTransform(world_->robotBasePose(), world_frame_, robot_->links()[0].name, now));
  if (observer_enabled_) transforms.push_back(toTransform(observer_pose_, world_frame_, observer_.frame_id, now));
  static_tf_.sendTransform(transforms);
}

}  // namespace bala
