# The live demo's story (the paper's Fig. 8 and Fig. 9), played by demo_director.
# Each phase shows clips of the stand-in's scenes in rotation until its goal is met or
# its time budget runs out. The learner decides by itself when to ask; the teacher answers.
# A phase may also say `settle: true` (boolean, default false): after its goal, go on until the
# learner stops confirming the scenes it teaches (SceneBelief.stable), within the budget; off
# here, since it costs time and questions without ending the later doubts (doc/demo.md, "The
# story").
# Keys of a phase: title (text printed for it); rotate (scene names, shown in turn) or sequence
# (scene names, shown once each); learn (scene names that must be learned); stable_clips;
# max_seconds; expect_novel; final.

phases:
  - title: "Learning wiping the table against doing nothing (paper Fig. 8, left)"
    rotate: [do_nothing, wipe_table]   # clips shown in turn, one performance each
    learn: [do_nothing, wipe_table]    # goal: these are learned ...
    stable_clips: 1                    # ... and each then decided right this many clips in a row; clips, integer >= 1, default 1
    max_seconds: 100                   # time budget of the phase, checked when a clip ends; s, > 0 (required)
  - title: "Learning opening the door next (paper Fig. 8, right)"
    rotate: [open_door, wipe_table, open_door, do_nothing]
    learn: [open_door]
    stable_clips: 1
    max_seconds: 70
  - title: "Meeting taking the phone, never learned (paper Fig. 9)"
    rotate: [take_phone, do_nothing, take_phone, wipe_table]
    learn: [take_phone]
    expect_novel: take_phone           # the scene expected to be flagged as new (for the reader: the summary lists every flagged scene)
    stable_clips: 1
    max_seconds: 70
  - title: "Final pass over all four scenes"
    sequence: [do_nothing, wipe_table, open_door, take_phone]   # shown once each, in this order
    final: true                        # boolean: these clips give the summary's accuracy

# Seconds after a clip starts before its frames count for its decision (q_learner's 2-s score
# average moving onto the clip). s, >= 0. Default: 3.0.
skip_seconds: 3.0
# A novelty score at or above this during an unlearned scene counts as "flagged as new", as does
# a question proposing no scene. Novelty, in [0, 1]. Default: 0.5.
novelty_threshold: 0.5
