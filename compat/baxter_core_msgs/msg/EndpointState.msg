# Pose, twist and wrench of a limb's endpoint.
Header header
geometry_msgs/Pose pose
geometry_msgs/Twist twist
geometry_msgs/Wrench wrench
