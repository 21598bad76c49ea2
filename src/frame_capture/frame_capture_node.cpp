// Standalone frame_capture: loads the bala/FrameCapture nodelet into this process
// (the image_pipeline pattern), passing on remappings and private parameters.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "frame_capture");
  nodelet::Loader loader;
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string my_argv(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "bala/FrameCapture", remappings, my_argv)) return 1;
  ros::spin();
  return 0;
}
