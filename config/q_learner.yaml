# Parameters of the q_learner node (private namespace, ~name): every key, its meaning, unit,
# range and default. The memory, scores, update rule, novelty score and asking policy are
# described in doc/learner.md and include/bala/q_learner/q_learner_core.h; why each default is
# what it is, in doc/experiments.md ("Learner rules and asking policy"). The node refuses to start
# on a value outside a key's range (a negative rate, a rate above 1, a frame count below 1), on a
# Boolean key given as a number or a number given as a Boolean, and on a private key that is not
# listed here (a misspelling), naming it.

# --- memory
# SQLite file of the Q matrix, scene names, counters and episodic memory (WAL, one transaction
# per update). What happens to a file that fails its checks: on_corrupt_memory. A leading ~ is
# expanded. Path. Default: $ROS_HOME/bala/q_matrix.sqlite (ROS_HOME defaults to ~/.ros).
# database_path: ~/.ros/bala/q_matrix.sqlite
# What to do with a memory that fails its checks (not SQLite, a failed integrity check, a Q
# value outside [0, 1], a bad scene name, a malformed counter, ...). "refuse": leave the file
# untouched and do not start, naming the file and the problem; "repair": keep every intact
# scene, Q value and remembered vector, the damaged original kept as <path>.corrupt-<time>
# (also `rosrun bala repair_memory <path>` on a stopped node); "start_empty": move the file to
# <path>.corrupt-<time> and start an empty memory. A file another process holds locked is
# waited for, whatever this says. One of refuse, repair, start_empty. Default: refuse.
on_corrupt_memory: refuse
# Rows (states) the Q matrix holds at most; past it, new state ids count as unknown. Bounds the
# memory's size. Rows, integer >= 1. Default: 1000000.
max_states: 1000000
# Episodic memory: LSTM verb vectors the memory keeps per scene, the frames the human confirmed
# as it (an answer's evidence, its follow-through, a label, a demonstration); when a scene is
# full a new vector replaces the stored one nearest to it, so the memory keeps the scene's
# variety. 0: no memory (and no "far from memory" novelty, no look-drift rule). Vectors,
# integer >= 0. Default: 100.
exemplars_per_scene: 100
# Frames before a question whose verb vectors its answer stores (at least evidence_frames of
# them are stored). Storing more of the trigger's streak did not help on the tuning clips or
# live (doc/experiments.md). Frames, integer >= 1. Default: 5.
memory_frames: 5

# --- window: activation of a state = its SceneWords weight x the factor of its kind
# Factor of NOUN states (from the CNN's bag of words). 0 leaves nouns out of the scores: the
# stand-in's noun candidates hardly differ between scenes, and counting them costs accuracy;
# raise it for a CNN whose nouns tell scenes apart (an imported AlexNet on real images).
# Dimensionless, >= 0. Default: 0.0.
noun_factor: 0.0
# Factor of VERB states (from the LSTM's bag of words). Dimensionless, >= 0. Default: 1.0.
verb_factor: 1.0
# Factor of ASSOCIATED states (reached through the knowledge graph, not seen). 0: associations
# shape only a new scene's transfer priors; counting them as evidence costs accuracy on the
# tuning clips. Dimensionless, >= 0. Default: 0.0.
associated_factor: 0.0
# Windows (frames) averaged into the evidence that an answer or a label rewards; averaging
# removes per-frame word flicker. Frames, integer >= 1. Default: 5.
evidence_frames: 5
# Frames whose scene scores are averaged into the scores that are published, decide, ask and
# feed the novelty score (cleared when the Q matrix changes); 1 = this frame's only. With
# knowledge_node's one-frame window this is where evidence is integrated over time: each frame
# keeps its sharp pattern and the decision still rests on seconds of evidence (doc/learner.md,
# "Scores and the decision"). A frame whose window has no activation enters the average with a
# score of 0 for every scene (doc/learner.md, "Gaps in the evidence"). Frames, integer >= 1.
# Default: 20 (2 s at 10 Hz).
score_frames: 20

# --- scores and update rule (doc/learner.md, "The update rule"; include/bala/q_learner/q_learner_core.h)
# A scene's score is the cosine between the window's activations and its Q column, which keeps a
# column that is high on words many scenes share from scoring high on all of them. A positive
# reward steps the column toward the window's pattern (Q += rate * (a_i / max a - Q)); a NO is the
# reward-prediction-error step Q += rate * (a_i / max a) * (0 - score).
# Share of the step toward the window's pattern a YES takes (and an answer or a label naming a
# learned scene, a follow-through, a demonstration). Dimensionless, in [0, 1]. Default: 0.3.
learning_rate: 0.3
# Share of the prediction error a NO corrects. Dimensionless, in [0, 1]. Default: 0.2.
negative_learning_rate: 0.2
# Share of the step toward the pattern the first example of a new scene takes. Dimensionless, in
# [0, 1]. Default: 1.0.
new_scene_learning_rate: 1.0
# Q value given to a transfer prior of weight 1 in a new column (the words of the scene's name
# seen in the stream, and their associations). Dimensionless, in [0, 1]. Default: 0.5.
transfer_prior_scale: 0.5

# knowledge_node's association service (bala/Associate), asked for a new scene's transfer
# priors: its name's words and what the graph associates with them. "" = use only the
# name's words seen in the stream. Service name, relative. Default: associate (/bala/associate in
# bala.launch).
associate_service: associate

# Seconds to wait for the association service to exist before going without it. s, >= 0.
# Default: 0.2.
associate_wait: 0.2

# --- decision (doc/learner.md, "Scores and the decision")
# The best scene must score at least this to be the decision. Score, in [0, 1]. Default: 0.5.
decision_threshold: 0.5
# ... or only this (when lower) when the frame's LSTM verb vector lies within memory_near of one of
# that scene's remembered vectors (episodic memory): a scene of several looks (do_nothing: a person
# idling, then the empty room) has one Q column that matches no single look fully, and the memory
# shows which scene this look is. Also the bar below which such a scene is "uncertain" and asked
# about. At or above decision_threshold: off (doc/learner.md, "Remembered looks"). Score, in
# [0, 1]. Default: 0.4.
remembered_decision_threshold: 0.4
# ... and lead the second-best by at least this. Score difference, in [0, 1]. Default: 0.15.
decision_margin: 0.15

# --- novelty (weighted mean of unknown mass, 1 - best score, instability, far from memory;
# doc/learner.md, "Novelty score")
# A state whose best Q value reaches this counts as known. Q value, in (0, 1]. Default: 0.25.
familiar_level: 0.25
# Frames of score history for the instability signal. Frames, integer >= 1. Default: 10.
history_frames: 10
# Top-scene changes per frame that count as fully unstable. Changes per frame, > 0 (at most 1
# is meaningful). Default: 0.3.
flip_rate_ref: 0.3
# Weights of the signals (normalised by the sum of those present): unknown mass, 1 - best score,
# instability. Dimensionless, >= 0 (0: the signal is left out). Defaults: 0.5, 0.25, 0.25.
novelty_weight_unknown: 0.5
novelty_weight_low_score: 0.25
novelty_weight_unstable: 0.25
# Weight of "far from memory": the frame's verb vector's cosine distance (1 - cos) to the nearest
# remembered vector, mapped to 0 at memory_near and below, 1 at memory_far and above. Left out
# (with its weight) on frames without a vector and while nothing is remembered. Dimensionless,
# >= 0. Default: 1.0.
novelty_weight_memory: 1.0
# Cosine distances of that mapping; memory_near is also the distance within which a frame counts
# as remembered as the best scene (remembered_decision_threshold). Cosine distance, in [0, 2],
# memory_near < memory_far. Defaults: 0.1, 0.3.
memory_near: 0.1
memory_far: 0.3
# Novelty at or above this means "none of the scenes I know". Novelty, in [0, 1]. Default: 0.4.
novelty_threshold: 0.4

# --- asking policy (doc/learner.md, "Asking policy")
# Ask the human at all (false: the learner only learns from ~label). Boolean. Default: true.
ask_enabled: true
# Frames in a row some trigger (novel, uncertain, unconfirmed) must hold before asking. Chosen
# together with cooldown and stable_after_yes on the tuning clips, never the test clips: shorter
# streaks ask about passing doubts, longer ones starve short clips. Frames, integer >= 1.
# Default: 30 (3 s at 10 Hz).
ask_after_frames: 30
# true: those frames must also share one best scene (a change of the best scene starts the count
# again, also in a run of "this looks new" frames, whose closest known scene it is): a window
# whose best scene keeps changing is between scenes, not showing one. Boolean. Default: true.
same_top_streak: true
# Seconds after a question is resolved (answered, refused, expired) before the next one. s, >= 0.
# Default: 3.0.
cooldown: 3.0
# "This looks new" is asked only while the look holds still: the cosine distance (1 - cos) between
# the frame's LSTM verb vector and the one look_drift_frames frames earlier must be at most this.
# A look that keeps changing is a person on the move (a walk between scenes typically drifts
# more than 0.3 in 1 s, hand work mostly less); a question then is one the human cannot answer, or is
# about a walk that looks like another scene's approach (doc/learner.md, "Looks that hold
# still"). Cosine distance, in [0, 2]; 2: off. Default: 0.3.
max_look_drift: 0.3
# Frames over which that drift is measured. Frames, integer >= 1. Default: 10 (1 s at 10 Hz).
look_drift_frames: 10
# Seconds after a question the human could not answer (UNKNOWN, or expired unanswered) before the
# next one. Live, such questions come while the person walks between scenes, and the next
# seconds are more of the walk. s, >= 0. Default: 8.0.
unanswered_cooldown: 8.0
# Seconds after a YES about X during which "Is this X?" is not asked again while X stays the best
# scene: the human just said so. It follows a YES only, and holds back no "This looks new to me
# (closest: X)". s, >= 0. Default: 10.0.
repeat_cooldown: 10.0
# An answer naming a learned scene X is a miss, which breaks X's run of YES answers (and its
# stability), only when the question confidently proposed another scene (it scored >=
# stable_confidence); an unsure proposal or "what is it?" claimed nothing about X. true: such an
# answer, when it is not a miss, counts as a YES toward X's stability if X scored at least
# stable_confidence when asked ("This looks new to me (closest: X)" answered "X": the human
# confirmed it and the learner had it high). Boolean. Default: true.
named_counts_as_yes: true
# Confident YES answers in a row that make a scene stable (no more confirmation questions). One
# is enough with the episodic memory, which keeps a look the human confirmed as that scene:
# without it, a scene made stable by one YES could stay confidently wrong; with it, one costs no
# accuracy and removes most live confirmations. Answers, integer >= 1. Default: 1.
stable_after_yes: 1
# A YES counts toward stability only when the scene scored at least this when asked. Score, in
# [0, 1]. Default: 0.5.
stable_confidence: 0.5
# Seconds the human has to answer (sent as AskHuman.timeout). s, >= 0. Default: 10.0.
question_timeout: 10.0
# Extra seconds q_learner waits for the transport before the question expires (changing
# nothing). s, >= 0. Default: 2.0.
answer_grace: 2.0
# Seconds of frames learned as the scene after an answer with will_demonstrate. s, >= 0.
# Default: 5.0.
demonstration_duration: 5.0
# After a YES, an answer naming the scene, or a label: the frames that follow, while that scene
# stays the best of the scores since the answer and no frame looks new (novelty below
# follow_through_novelty), are learned as the scene too, as one prototype step at learning_rate when
# they end (an empty window, another best scene, a novel frame, or this long). The human said
# the scene is going on now; the seconds after the answer are more of it. 0: off. s, >= 0.
# Default: 5.0.
follow_through: 5.0
# A frame whose novelty reaches this ends the follow-through (above 1: novelty never ends it; it
# still ends at another best scene, an empty window or follow_through). The guard keeps a first
# scene, the best of one, from absorbing whatever follows it; a ceiling of its own, above
# novelty_threshold, makes later questions about a learned scene rarer. Novelty, >= 0 (in
# [0, 1], or above 1: off). Default: 0.7.
follow_through_novelty: 0.7
# ask_human calls that may be in flight at once (a teacher that never answers holds one). Calls,
# integer >= 1. Default: 2.
max_pending_calls: 2

# --- ROS plumbing
# Subscriber queue of the words topic (every message gets a belief). Messages, integer >= 1.
# Default: 10.
words_queue_size: 10
# Subscribe to verb_vector (lstm_node's FeatureVector) for the episodic memory and the look-drift
# rule; false: words only. Boolean. Default: true.
use_verb_vectors: true
# A words message gets the newest verb vector not after its stamp and at most this much older
# (lstm_node publishes both from one frame, so they share the stamp). s, >= 0. Default: 0.5.
verb_vector_max_age: 0.5
# Period of the check that expires unanswered questions. s, > 0. Default: 0.5.
tick_period: 0.5
# Minimum seconds between two warnings about refused input. s, >= 0. Default: 5.0.
warn_throttle: 5.0

# --- Q matrix view (bala/QMatrixView on q_matrix_view, for the viz node's heat map)
# Views per second, each published only while someone subscribes; 0 = q_matrix_view is not
# advertised. Hz, >= 0. Default: 1.0.
q_matrix_rate: 1.0
# Rows a view shows at most. Rows, integer >= 1. Default: 24.
q_matrix_rows: 24
# Which rows: "active" = the latest window's states (largest activation first), topped up with
# the strongest rows; "strongest" = the rows with the largest Q value in any column. One of
# active, strongest. Default: active.
q_matrix_order: active
