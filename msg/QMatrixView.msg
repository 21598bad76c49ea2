# A view of q_learner's Q matrix for the viz node's heat map and for rosbag: a few rows (the
# states of the latest window first, or the strongest), published on q_matrix_view at
# ~q_matrix_rate while someone subscribes (config/q_learner.yaml).
std_msgs/Header header    # stamp = when the view was taken
string[] scenes           # the learned scenes: the Q matrix's columns, in column order
uint32[] ids              # the rows shown: state (knowledge-graph node) ids, in display order
string[] words            # their lemmas, parallel to ids ("" when the stream has not named the id)
float32[] activations     # each row's activation in the latest window (0 = not in it), parallel to ids
float32[] values          # Q values, row-major: values[r * len(scenes) + c] is (ids[r], scenes[c])
uint32 total_states       # rows of the whole Q matrix
