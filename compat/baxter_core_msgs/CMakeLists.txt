cmake_minimum_required(VERSION 3.10)
project(baxter_core_msgs)

# Message-only package: the whole baxter_core_msgs interface of the Baxter SDK 1.2.0.
find_package(catkin REQUIRED COMPONENTS
  message_generation
  geometry_msgs
  sensor_msgs
  std_msgs
)

add_message_files(FILES
  AnalogIOState.msg
  AnalogIOStates.msg
  AnalogOutputCommand.msg
  AssemblyState.msg
  AssemblyStates.msg
  CameraControl.msg
  CameraSettings.msg
  CollisionAvoidanceState.msg
  CollisionDetectionState.msg
  DigitalIOState.msg
  DigitalIOStates.msg
  DigitalOutputCommand.msg
  EndEffectorCommand.msg
  EndEffectorProperties.msg
  EndEffectorState.msg
  EndpointState.msg
  EndpointStates.msg
  HeadPanCommand.msg
  HeadState.msg
  JointCommand.msg
  NavigatorState.msg
  NavigatorStates.msg
  RobustControllerStatus.msg
  SEAJointState.msg
  URDFConfiguration.msg
)
add_service_files(FILES
  CloseCamera.srv
  ListCameras.srv
  OpenCamera.srv
  SolvePositionIK.srv
)
generate_messages(DEPENDENCIES
  geometry_msgs
  sensor_msgs
  std_msgs
)

catkin_package(CATKIN_DEPENDS message_runtime geometry_msgs sensor_msgs std_msgs)
