# What q_learner believes about the current window, published once per frame.
std_msgs/Header header      # stamp of the window's newest frame
string[] scenes             # learned scene names (the Q matrix's columns)
float32[] confidences       # per-scene confidence in [0, 1], parallel to scenes
string decision             # the recognised scene, or "" when none is confident
float32 decision_confidence # confidence of the decision, in [0, 1]
float32 novelty             # in [0, 1]: how strongly the window looks like none of the learned scenes
uint8 WAITING_NOTHING=0
uint8 WAITING_ANSWER=1      # a question to the human is outstanding
uint8 WAITING_COOLDOWN=2    # asked recently; not asking again yet
uint8 WAITING_WINDOW=3      # the bag-of-words window is still filling
uint8 WAITING_DEMONSTRATION=4  # watching the demonstration the human announced (will_demonstrate)
uint8 waiting_for
uint32 interactions         # questions answered YES or NO since the memory was created
bool[] stable               # per scene, parallel to scenes: the stopping rule holds (no more confirmation questions)
float32 unknown_mass        # novelty part: share of the window's activation on states no scene knows, in [0, 1]
float32 instability         # novelty part: rate of top-scene changes over the recent frames, in [0, 1]
float32 far_from_memory     # novelty part: the verb vector's distance from the remembered ones, in [0, 1]; -1: none
