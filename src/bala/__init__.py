"""bala: Brain-inspired Active Learning Architecture for a Baxter robot.

ROS-free modules live here (perception, knowledge, teachers, evaluation, tools); the
rospy entry points in scripts/ are thin wrappers around them.
"""
