# Parameters of the q_learner node (private namespace, ~name): every key, its meaning, unit
# and default. The update rule, novelty score and asking policy are described in README.md
# ("q_learner") and in include/bala/q_learner/q_learner_core.h.

# --- memory
# SQLite file of the Q matrix, scene names and counters (WAL, one transaction per update).
# A file that cannot be read as a q_learner memory is moved aside to <path>.corrupt-<time>.
# A leading ~ is expanded. Default: $ROS_HOME/bala/q_matrix.sqlite (ROS_HOME defaults to ~/.ros).
# database_path: ~/.ros/bala/q_matrix.sqlite
# Rows (states) the Q matrix holds at most; past it, new state ids count as unknown. Default: 1000000.
max_states: 1000000
# Episodic memory: LSTM verb vectors the memory keeps per scene, the frames the human confirmed
# as it (an answer's evidence, its follow-through, a label, a demonstration); when a scene is
# full a new vector replaces the stored one nearest to it. 0: no memory (and no "far from
# memory" novelty). Vectors. Default: 100.
exemplars_per_scene: 100
# Frames before a question whose verb vectors its answer stores (at least evidence_frames of
# them). 25, the trigger's whole streak, measured: Acc22 0.864 -> 0.855 on the tuning clips and
# no live change (README "Episodic memory"). Frames. Default: 5.
memory_frames: 5

# --- window: activation of a state = its SceneWords weight x the factor of its kind
# Factor of NOUN states (from the CNN's bag of words), dimensionless. 0 leaves nouns out of the
# scores: the stand-in's noun candidates hardly differ between scenes (held-out noun top-1 equals
# the majority word) and cost accuracy on the tuning clips (README "Cosine scores"); raise it for
# a CNN whose nouns tell scenes apart (an imported AlexNet on real images). Default: 0.0.
noun_factor: 0.0
# Factor of VERB states (from the LSTM's bag of words), dimensionless. Default: 1.0.
verb_factor: 1.0
# Factor of ASSOCIATED states (reached through the knowledge graph, not seen), dimensionless.
# 0: associations shape a new scene's transfer priors only (0.3 cost accuracy on the tuning clips). Default: 0.0.
associated_factor: 0.0
# Windows (frames) averaged into the evidence that an answer or a label rewards. Default: 5.
evidence_frames: 5
# Frames whose scene scores are averaged into the scores that are published, decide, ask and
# feed the novelty score (cleared when the Q matrix changes); 1 = this frame's only. With
# knowledge_node's one-frame window this is where evidence is integrated over time
# (README "Per-frame words, averaged scores"), frames. Default: 20.
score_frames: 20
# A frame whose window has no activation shows nothing, which is no evidence of any score: it is
# not averaged in, and the average so far is what it publishes. This many such frames in a row are
# a gap in the stream (no verbs yet after the LSTM restarted, a broken camera): what came before
# is not the next scene's evidence, so the average starts over. 0: such frames are averaged in as
# zeros (the rule before 2026-12-23, and the default again). 5 cost nothing on the tuning clips and
# cut the novelty FPR95 there from 0.28 to 0.10, but live the strict end-to-end check failed 6 of 6
# runs with it against 5 of 9 passing without (README "Gaps in the evidence"). Frames. Default: 0.
gap_frames: 0

# --- scores and update rule (include/bala/q_learner/q_learner_core.h, README "q_learner")
# true: a scene's score is the cosine between the window's activations and its Q column, and a
# positive reward steps the column toward the window's pattern (Q += rate * (a_i / max a - Q));
# false: the activation-weighted mean of the column, and every reward is the reward-prediction
# error step Q += rate * (a_i / max a) * (reward - score). Default: true.
cosine_scores: true
# Share of the prediction error (cosine: of the step toward the pattern) a YES corrects, in [0, 1]. Default: 0.3.
learning_rate: 0.3
# Share of the prediction error a NO (or a competitor push-down) corrects, in [0, 1]. Default: 0.2.
negative_learning_rate: 0.2
# Share of the error the first example of a new scene corrects, in [0, 1]. Default: 1.0.
new_scene_learning_rate: 1.0
# On a positive reward, other scenes scoring at least this on the window are pushed toward 0;
# above 1 nobody is pushed. Off by default: with cosine scores, scenes share most words, and the
# push-down erased what the others had learned (forgetting, tuning clips). Default: 1.01.
competitor_floor: 1.01
# Q value given to a transfer prior of weight 1 in a new column (the words of the scene's name
# seen in the stream), in [0, 1]. Default: 0.5.
transfer_prior_scale: 0.5

# knowledge_node's association service (bala/Associate), asked for a new scene's transfer
# priors: its name's words and what the graph associates with them. "" = use only the
# name's words seen in the stream. Default: associate (/bala/associate in bala.launch).
associate_service: associate

# Seconds to wait for the association service to exist before going without it. Default: 0.2.
associate_wait: 0.2

# --- decision
# The best scene must score at least this to be the decision, in [0, 1]. Default: 0.5.
decision_threshold: 0.5
# ... or only this (when lower) when the frame's LSTM verb vector lies within memory_near of one of
# that scene's remembered vectors (episodic memory): a scene of several looks (do_nothing: a person
# idling, then the empty room) has one Q column that matches no single look fully, and the memory
# shows which scene this look is. Also the bar below which such a scene is "uncertain" and asked
# about. Tuning clips: no change at all (Acc22 0.964, the same questions); live, the stand-in's empty
# room scored a stable do_nothing 0.48-0.49 for seconds and was asked about in 2 of 3 failed strict
# e2e runs (README "Remembered looks"). At or above decision_threshold: off. In [0, 1]. Default: 0.4.
remembered_decision_threshold: 0.4
# ... and lead the second-best by at least this, in [0, 1]. Default: 0.15.
decision_margin: 0.15
# true: a frame whose LSTM verb vector lies within memory_near of a remembered vector of another,
# stable scene (the nearest remembered vector) raises no "Is this X?" (uncertain or confirm) about
# the best scene X: the human confirmed this look as the other scene, and the scores, averaged over
# score_frames, still carry the last seconds (live, the person walking out past the door scored
# open_door about 0.5 while its frames lay within memory_near of a remembered vector (far from
# memory 0.00-0.02) and do_nothing took over a second or two later; asked about in 2
# of 16 strict e2e runs). "This looks new" is still asked, and the decision is the scores'.
# Tuning and test clips: the same accuracy, one question fewer in 110 steps. Off: live (12 runs)
# it removed those questions but once silenced a lasting confusion (an empty room scored open_door
# 0.50 against do_nothing 0.40 for 10 s, remembered as another stable scene, never asked, the clip
# decided wrong; README "Remembered looks"). Default: false.
memory_vetoes_proposal: false

# --- novelty (weighted mean of unknown mass, 1 - best score, instability, far from memory)
# A state whose best Q value reaches this counts as known, in (0, 1]. Default: 0.25.
familiar_level: 0.25
# Frames of score history for the instability signal, frames. Default: 10.
history_frames: 10
# Top-scene changes per frame that count as fully unstable, per frame. Default: 0.3.
flip_rate_ref: 0.3
# Weights of the signals (normalised by the sum of those present), dimensionless.
# Defaults: 0.5, 0.25, 0.25, 1.0.
novelty_weight_unknown: 0.5
novelty_weight_low_score: 0.25
novelty_weight_unstable: 0.25
# Weight of "far from memory": the frame's verb vector's cosine distance (1 - cos) to the nearest
# remembered vector, mapped to 0 at memory_near and below, 1 at memory_far and above. Left out
# (with its weight) on frames without a vector and while nothing is remembered. Default: 1.0.
novelty_weight_memory: 1.0
# Cosine distances of that mapping, dimensionless. Defaults: 0.1, 0.3.
memory_near: 0.1
memory_far: 0.3
# Scales the whole novelty score by 1 - memory_discount x (1 - far from memory), in [0, 1]: a
# vector close to a remembered one lowers it (measured and left off, README "Episodic memory").
# Default: 0.0.
memory_discount: 0.0
# How much the unknown-mass signal counts states the best scene has no weight on (1) rather than
# states no scene has weight on (0), in [0, 1]. Default: 0.0.
novelty_unknown_top_weight: 0.0
# Novelty at or above this means "none of the scenes I know", in [0, 1]. Default: 0.4.
novelty_threshold: 0.4

# --- asking policy
# Ask the human at all (false: the learner only learns from ~label). Default: true.
ask_enabled: true
# Frames in a row some trigger (novel, uncertain, unconfirmed) must hold before asking, frames.
# ask_after_frames, cooldown and stable_after_yes were chosen together on the tuning clips (seeds
# 250000-250065, never the test clips; README "Choosing the asking parameters"). 25 until
# 2026-12-22; re-chosen for the model set with the CNN scene head: 25 / 28 / 30 / 32 / 35 / 40 gave
# Acc22 0.921 / 0.958 / 0.958 / 0.955 / 0.955 / 0.894 on the tuning clips (README "Asking on a live
# stream"). Default: 30.
ask_after_frames: 30
# true: those frames must also share one best scene (a change of the best scene starts the count
# again): a window whose best scene keeps changing is between scenes, not showing one. Chosen on
# the tuning clips and recorded live runs (README "Asking on a live stream"). Default: true.
same_top_streak: true
# true: with same_top_streak, a run of "this looks new" frames restarts too when the closest known
# scene changes. false: it does not (the question proposes no scene). Made for make e2e run 32,
# where a new scene's best guess changed once while its look held still, its first clip went
# unasked and the phase ran out of time. false, measured: recorded live runs (tools/live_replay.py,
# 41 bags) asked about every first meeting in its first clip (5 of 123 in the second with true);
# but tuning clips Acc22 0.9636 -> 0.9545, Cost22 2.11 -> 2.15, test clips Acc22 0.933 -> 0.931,
# Cost22 2.11 -> 2.15, so it stays true (README "Looks that hold still"). Default: true.
same_top_streak_novel: true
# Seconds after a question is resolved (answered, refused, expired) before the next one, s. Default: 3.0.
cooldown: 3.0
# "This looks new" is asked only while the look holds still: the cosine distance (1 - cos) between
# the frame's LSTM verb vector and the one look_drift_frames frames earlier must be at most this.
# A look that keeps changing is a person on the move (recorded live runs: a median of 0.41 over
# 1 s while walking between scenes, 0.10-0.30 in the hand phases); a question then is one the
# human cannot answer, or is about a walk that looks like another scene's approach. Tuning clips:
# Acc22 0.9636 either way, Cost22 2.17 -> 2.11; recorded live runs (tools/live_replay.py, 41
# bags): questions per run 15.9 -> 8.6, during walks 5.5 -> 0; live (make e2e, 12 runs): the
# strict check passed 11 of 12, against 15 of 28 before (README "Looks that hold still").
# In [0, 2]; 2: off. Default: 0.3.
max_look_drift: 0.3
# Frames over which that drift is measured, frames (1 s at 10 Hz). Default: 10.
look_drift_frames: 10
# Seconds after a question the human could not answer (UNKNOWN, or expired unanswered) before the
# next one, s. Live, such questions come while the person walks between scenes, and the next
# seconds are more of the walk (tools/live_replay.py on recorded demo runs; README "Asking on a
# live stream"). Default: 8.0.
unanswered_cooldown: 8.0
# Seconds after a YES about X during which "Is this X?" is not asked again while X stays the best
# scene, s. Default: 10.0.
repeat_cooldown: 10.0
# true: the repeat cool-down also starts when the human names X (an answer "it is X"), and it
# also holds back "This looks new to me (closest: X)" while X stays the best scene. The human just
# said what this is: the next seconds look new only because one answer's window covers one part
# of the scene. false: novelty asks at any time. Tuning clips: Acc22 0.830 either way, forgetting
# 0.051 -> 0.035; recorded live runs: questions per run 19.4 -> 17.4; but live (make e2e, 2 runs)
# the fewer phase-1 answers left wipe_table weaker, and one run's take_phone phase ran out of
# time, so it is off (README "Asking on a live stream"). Default: false.
repeat_cooldown_novel: false
# true: an answer naming a learned scene X breaks X's run of YES answers (and its stability) only
# when the question confidently proposed another scene (it scored >= stable_confidence); an
# unsure proposal or "what is it?" claimed nothing about X. false: whenever X is named as the
# correction of a question (the rule until 2026-12-22). Tuning clips, 22 scenes, 5 orders: Acc22
# 0.858 -> 0.864, Cost22 2.9 -> 2.8; live replays: later questions about learned scenes 1.0 -> 0.4
# a run (README "Episodic memory"). Default: true.
miss_needs_confident_proposal: true
# true: an answer naming a learned scene X, when it is not a miss (above), counts as a YES toward
# X's stability if X scored at least stable_confidence when asked ("This looks new to me
# (closest: X)" answered "X": the human confirmed it and the learner had it high). Tuning clips:
# Acc22 0.864 -> 0.873, forgetting 0.051 -> 0.038 (README "Episodic memory"). Default: true.
named_counts_as_yes: true
# Confident YES answers in a row that make a scene stable (no more confirmation questions).
# 2 until 2026-12-22; with the episodic memory 1 (and stable_confidence 0.5) costs the 22 tuning
# scenes nothing (Acc22 0.858 against 0.858 with 2) and removes most live confirmations (README
# "Episodic memory"). Default: 1.
stable_after_yes: 1
# A YES counts toward stability only when the scene scored at least this when asked, in [0, 1].
# 0.6 until 2026-12-22. Default: 0.5.
stable_confidence: 0.5
# The bag-of-words window (window_end - window_start) must span at least this before asking, s.
# 0: any window with activation (knowledge_node's window is one frame; no verbs arrive before the
# LSTM's window is full, so a filling window has no activation anyway). Default: 0.0.
min_window: 0.0
# Seconds the human has to answer (sent as AskHuman.timeout), s. Default: 10.0.
question_timeout: 10.0
# Extra seconds q_learner waits for the transport before the question expires (changing nothing), s. Default: 2.0.
answer_grace: 2.0
# Seconds of frames learned as the scene after an answer with will_demonstrate, s. Default: 5.0.
demonstration_duration: 5.0
# After a YES, an answer naming the scene, or a label: the frames that follow, while that scene
# stays the best of the scores since the answer and no frame looks new (novelty below
# follow_through_novelty), are learned as the scene too, as one prototype step at learning_rate when
# they end (an empty window, another best scene, a novel frame, or this long), s. The human said
# the scene is going on now; the seconds after the answer are more of it. 0: off. Default: 5.0.
follow_through: 5.0
# A frame whose novelty reaches this ends the follow-through, in [0, 1] (above 1: novelty never
# ends it; it still ends at another best scene, an empty window or follow_through). The guard
# keeps a first scene, the best of one, from absorbing whatever follows it. Until 2026-12-22 it
# was novelty_threshold (0.4); with the CNN-scene-head models a learned wipe_table was asked about
# again live, and a higher ceiling made that rarer in the recorded runs.
# Tuning clips 0.4 / 0.7 / 0.8 / above 1: Acc22 0.958 at Cost22 2.15 each, novelty AUROC 0.941 /
# 0.949 / 0.949 / 0.949; recorded live runs: later questions about learned scenes 0.5 / 0.1 / 0.2 /
# 0.1 a run (README "Asking on a live stream"). Default: 0.7.
follow_through_novelty: 0.7
# ask_human calls that may be in flight at once (a teacher that never answers holds one), calls. Default: 2.
max_pending_calls: 2

# --- ROS plumbing
# Subscriber queue of the words topic, messages (every message gets a belief). Default: 10.
words_queue_size: 10
# Subscribe to verb_vector (lstm_node's FeatureVector) for the episodic memory; false: words only.
# Default: true.
use_verb_vectors: true
# A words message gets the newest verb vector not after its stamp and at most this much older
# (lstm_node publishes both from one frame, so they share the stamp), s. Default: 0.5.
verb_vector_max_age: 0.5
# Period of the check that expires unanswered questions, s. Default: 0.5.
tick_period: 0.5
# Minimum seconds between two warnings about refused input. Default: 5.0.
warn_throttle: 5.0

# --- Q matrix view (bala/QMatrixView on q_matrix_view, for the viz node's heat map)
# Views per second, each published only while someone subscribes; 0 = q_matrix_view is not advertised, Hz. Default: 1.0.
q_matrix_rate: 1.0
# Rows a view shows at most, rows. Default: 24.
q_matrix_rows: 24
# Which rows: "active" = the latest window's states (largest activation first), topped up with
# the strongest rows; "strongest" = the rows with the largest Q value in any column. Default: active.
q_matrix_order: active
