// q_learner: the dynamic Q matrix node (see include/bala/ros/q_learner_node.h).
#include "bala/ros/q_learner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "q_learner");
  bala::QLearnerNode node{ros::NodeHandle(), ros::NodeHandle("~")};
  std::string error;
  if (!node.start(&error)) {
    ROS_FATAL("q_learner: %s", error.c_str());
    return 1;
  }
  ros::spin();
  return 0;
}
