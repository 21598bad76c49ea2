# Parameters of baxter_face (private namespace): the question on Baxter's face screen,
# answered with a navigator (OK = yes, back = no). Same topics on a real Baxter and the stand-in.
# Every key, its meaning, type and default (doc/teachers.md, "baxter_face").

# Face screen topic (sensor_msgs/Image, at most 1024x600, latched), topic name. Default: /robot/xdisplay.
display_topic: /robot/xdisplay

# Navigators whose buttons answer, list of navigator names. Default: all four.
navigators: [left_navigator, right_navigator, torso_left_navigator, torso_right_navigator]

# Topic of a navigator's state (baxter_core_msgs/NavigatorState); {} is the navigator name.
# Topic name pattern. Default: /robot/navigators/{}/state (Baxter SDK 1.2).
navigator_topic_format: /robot/navigators/{}/state

# Digital outputs lit while a question waits for an answer, list of output names. Default: the
# four inner lights.
lights: [left_inner_light, right_inner_light, torso_left_inner_light, torso_right_inner_light]

# Digital output command topic (baxter_core_msgs/DigitalOutputCommand), topic name.
# Default: /robot/digital_io/command.
light_topic: /robot/digital_io/command

# Text on the face screen between questions, one line. Default: "bala is watching".
idle_message: bala is watching
