# The bag of words over a sliding window (paper Eq. 1) plus knowledge-graph associations:
# the states the Q matrix reads.
std_msgs/Header header   # stamp of the newest frame in the window
time window_start        # stamp of the oldest frame in the window
time window_end          # stamp of the newest frame in the window
uint8 NOUN=0
uint8 VERB=1
uint8 ASSOCIATED=2       # reached through the knowledge graph, not seen directly
uint32[] ids             # knowledge-graph node ids (the Q matrix's row keys)
string[] words           # lemmas, parallel to ids
uint8[] kinds            # NOUN, VERB or ASSOCIATED, parallel to ids
float32[] weights        # activation in [0, 1], parallel to ids
