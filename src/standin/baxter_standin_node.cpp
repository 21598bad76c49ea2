// baxter_standin: plays a Baxter robot and its room where no Baxter is present (see
// doc/standin.md). Callbacks run on a spinner thread, the simulation loop here.
#include <ros/ros.h>

#include "bala/ros/baxter_standin.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "baxter_standin");
  bala::BaxterStandin standin(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!standin.ok()) return 1;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  standin.run();
  return 0;
}
