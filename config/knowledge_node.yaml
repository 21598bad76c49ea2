# Parameters of knowledge_node (private namespace, ~name). Every key, its meaning, unit, range
# and default; the design is in doc/knowledge_graph.md.
# Topics (relative, remap as needed): subscribes noun_candidates, verb_candidates
# (bala/WordCandidates); publishes words (bala/SceneWords), graph_markers
# (visualization_msgs/MarkerArray); serves learn_scene (bala/LearnScene),
# forget_scene (bala/Forget), associate (bala/Associate).

# --- the graph
# SQLite file of the knowledge graph (learned scenes are written here, one transaction per
# update). Path; "" = $ROS_HOME/bala/knowledge.db (ROS_HOME defaults to ~/.ros). Default: "".
database: ""
# What to do with a database that SQLite cannot read or that fails its integrity check:
# "refuse" = leave the file untouched and do not start, naming the file and the problem;
# "start_empty" = move it to <path>.corrupt-<time> (kept) and start an empty graph, filled from
# initial_graph. One of refuse, start_empty. Default: refuse.
on_corrupt_graph: refuse
# What fills the database when it is new or empty (also after a corrupt one was moved aside):
# a knowledge-graph .db to copy, or a corpus (folder, index.json or MSVD video_corpus.csv) to
# build from. Path; "" = start empty (no associations until scripts/build_knowledge_graph runs).
# Default: "".
initial_graph: ""
# Words the perception nodes report that the graph lacks: true = add them as new nodes (new ids,
# with their WordNet links); false = ignore such a message with a warning. Boolean. Default: true.
add_unknown_words: true
# WordNet senses per word used for the links of words added at run time (as the builder's
# --senses). Senses, integer >= 1. Default: 3.
wordnet_senses: 3
# Largest WordNet sibling / shared-hyponym group that is linked (as the builder's --max-group);
# larger groups are too general to mean anything. Members, integer >= 1. Default: 40.
wordnet_max_group: 40

# --- bag of words (paper Eq. 1): score(w) = sum of w's confidences over the window's frames / frames
# Window length, seconds of frame stamps. The LSTM already sees seconds of frames per verb
# vector; 0.1 s is one frame at 10 Hz, so each SceneWords message carries that frame's words
# unblurred and q_learner averages scene scores over its score_frames instead: a window of
# several seconds blurs the frames' word patterns into one (doc/knowledge_graph.md,
# "knowledge_node"; doc/learner.md, "Scores and the decision"). s, > 0. Default: 0.1.
window: 0.1
# Candidates with a lower confidence are not counted. Confidence, in [0, 1]. Default: 0.1.
min_confidence: 0.1
# Words with a lower window score are left out. Score, in [0, 1]. Default: 0.15.
min_score: 0.15
# At most this many nouns and verbs per SceneWords message, best first. Words, integer >= 0.
# Defaults: 10, 10.
max_nouns: 10
max_verbs: 10
# Publish a frame only once its verbs arrived too (true), or on its nouns alone (false, no lstm_node).
# With true, a frame whose verbs are late is still published when the next frame arrives.
# Boolean. Default: true.
require_verbs: true

# --- association (spreading activation, doc/knowledge_graph.md, "Association")
# Hops from the window's words: 0 (none), 1 or 2. Hops, one of 0, 1, 2. Default: 2.
hops: 2
# Factor applied to the activation per hop. Dimensionless, in (0, 1]. Default: 0.8.
hop_decay: 0.8
# Strongest edges followed from each node per hop. Edges, integer >= 1. Default: 32.
fanout: 32
# Most active first-hop nodes that spread a second hop. Nodes, integer >= 0. Default: 16.
hop2_sources: 16
# Associations below this activation are dropped. Activation, in [0, 1]. Default: 0.05.
min_association: 0.05
# At most this many ASSOCIATED entries per SceneWords message (and per associate call). Words,
# integer >= 0. Default: 10.
max_associated: 10

# --- learning scenes (learn_scene service)
# Link weight of the words of a scene's own name ("wipe_table" -> wipe, table). Weight, in
# (0, 1]. Default: 1.0.
label_word_weight: 1.0
# When a scene is learned again, each link moves this fraction toward the new weight.
# Dimensionless, in (0, 1]. Default: 0.5.
relearn_rate: 0.5

# --- rviz markers (graph_markers; published only while someone subscribes)
# tf frame of the markers. Frame id. Default: base (Baxter's base frame).
marker_frame: base
# Where the graph is drawn in marker_frame, metres [x, y, z]. Default: [0.0, 1.5, 0.5] (beside the robot).
marker_origin: [0.0, 1.5, 0.5]
# Radius of the drawn graph, metres, > 0. Default: 1.0.
marker_radius: 1.0
# Most marker updates per second of frame time; 0 = every frame. Hz, >= 0. Default: 2.0.
marker_rate: 2.0

# Minimum seconds between two warnings about the same kind of bad input. s, >= 0. Default: 5.0.
warn_throttle: 5.0
