# Ground truth of the stand-in (/standin/scene): what the simulated person is doing.
# Only the simulated cooperator and the evaluation read this; the learner never does.
std_msgs/Header header   # stamp of the camera frame rendered with this state
string scene             # scene being performed (a name from config/scenes.yaml)
string clip_id           # identifies one performance ("<scene>-<seed>")
uint32 seed              # seed of the performance
string phase             # script phase name; "transition" while walking between scenes
time start               # stamp at which this performance started
time end                 # stamp at which it ends (planned)
