# The learner's rules and how each is removed, for `make ablation` (bala.evaluation.ablation):
# every row of results/tuning/ablation*.md is the tuning protocol run with the shipped settings
# except the `remove` settings of one rule. A rule stays in the learner only while removing it
# costs accuracy, human acts or novelty detection on this tuning stream (doc/learner.md).
# Keys: name (the row's id), rule (what the learner does that the row takes away), remove
# (q_learner settings, as --q-setting NAME=VALUE: the values that switch the rule off).
- name: score_averaging
  rule: scores averaged over the last score_frames frames (1 = this frame's only)
  remove: {score_frames: 1}
- name: evidence_averaging
  rule: an answer rewards the mean of the last evidence_frames windows (1 = the frame asked about)
  remove: {evidence_frames: 1}
- name: episodic_memory
  rule: verb vectors of confirmed frames kept per scene (far-from-memory novelty, remembered looks, look drift)
  remove: {exemplars_per_scene: 0}
- name: remembered_threshold
  rule: a look the memory holds as the best scene is decided at remembered_decision_threshold
  remove: {remembered_decision_threshold: 0.5}
- name: novelty_memory
  rule: novelty signal "far from memory"
  remove: {novelty_weight_memory: 0.0}
- name: novelty_unknown
  rule: novelty signal "unknown mass" (active states no scene knows)
  remove: {novelty_weight_unknown: 0.0}
- name: novelty_low_score
  rule: novelty signal "1 - best score"
  remove: {novelty_weight_low_score: 0.0}
- name: novelty_unstable
  rule: novelty signal "instability" (changes of the best scene)
  remove: {novelty_weight_unstable: 0.0}
- name: look_drift
  rule: '"this looks new" is asked only while the look holds still (max_look_drift)'
  remove: {max_look_drift: 2.0}
- name: same_top_streak
  rule: the frames before a question share one best scene
  remove: {same_top_streak: false}
- name: unanswered_cooldown
  rule: a longer pause after a question the human could not answer
  remove: {unanswered_cooldown: 3.0}
- name: repeat_cooldown
  rule: 'no "Is this X?" again soon after a YES about X'
  remove: {repeat_cooldown: 0.0}
- name: stability
  rule: a scene confirmed by a confident YES is no longer asked about (stable_after_yes)
  remove: {stable_after_yes: 1000000}
- name: named_counts_as_yes
  rule: an answer naming a scene the learner had high counts toward its stability
  remove: {named_counts_as_yes: false}
- name: follow_through
  rule: the frames after a confirmation are learned as the confirmed scene
  remove: {follow_through: 0.0}
- name: follow_through_guard
  rule: a frame that looks new ends the follow-through
  remove: {follow_through_novelty: 2.0}
- name: transfer_priors
  rule: a new scene's column starts from its name's words and their associations
  remove: {transfer_prior_scale: 0.0}
- name: negative_reward
  rule: a NO lowers the proposed scene's column
  remove: {negative_learning_rate: 0.0}
- name: first_example_rate
  rule: a new scene's first example is learned at new_scene_learning_rate (not learning_rate)
  remove: {new_scene_learning_rate: 0.3}
