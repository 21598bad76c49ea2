# A change of q_learner's learned scenes, published on q_learner's `scene_events` topic, so that
# the knowledge graph can link a scene to its words (and drop the links when it is forgotten).
std_msgs/Header header   # when the change was made
uint8 LEARNED=0          # a new scene (Q column) was created from the window below
uint8 REINFORCED=1       # a known scene received a positive reward on the window below
uint8 FORGOTTEN=2        # the scene's column was removed (ids, words, weights are empty)
uint8 RESET=3            # all scenes were erased (scene_name is "")
uint8 event
string scene_name
uint32[] ids             # knowledge-graph node ids of the rewarded window
string[] words           # their lemmas, parallel to ids ("" where q_learner has not seen the word)
float32[] weights        # their activations in the rewarded window, in [0, 1], parallel to ids
