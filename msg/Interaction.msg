# One question to the human and its answer, published by every teacher on `interactions`
# after answering (for the terminal, rviz overlays, rosbag record and replay).
std_msgs/Header header     # stamp = when the answer was given
string teacher             # which teacher answered: simulated_cooperator, console_teacher, baxter_face, replay
uint32 question_id
time question_stamp        # the newest frame of the window the question was about
string text                # the question as shown to the person
string proposed_scene      # "" = "this looks new to me"
string[] candidates
uint8 answer               # AskHumanResponse.UNKNOWN / YES / NO
string scene_name          # the scene named by the human, if any
bool will_demonstrate
float32 response_time      # seconds from question to answer
