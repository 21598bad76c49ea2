cmake_minimum_required(VERSION 3.10)
project(baxter_core_msgs)

# Message-only package: the Baxter SDK types bala's stand-in speaks.
find_package(catkin REQUIRED COMPONENTS message_generation)

add_message_files(FILES
  AssemblyState.msg
  CameraControl.msg
  CameraSettings.msg
  DigitalIOState.msg
  HeadPanCommand.msg
  HeadState.msg
  JointCommand.msg
  NavigatorState.msg
)
add_service_files(FILES
  CloseCamera.srv
  ListCameras.srv
  OpenCamera.srv
)
generate_messages()

catkin_package(CATKIN_DEPENDS message_runtime)
