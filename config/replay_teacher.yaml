# Parameters of replay_teacher (private namespace): answers /bala/ask_human from the answers
# recorded in a bag (replay.launch remaps the bag's /bala/interactions to recorded_interactions).
# Every key, its meaning, unit and default (doc/teachers.md, "replay_teacher").

# Topic of the recorded answers (bala/Interaction), relative name. Default: recorded_interactions.
recorded_topic: recorded_interactions

# A recorded answer counts for new questions about frames within this many seconds of the
# recorded question's frame. s, >= 0. Default: 3.0.
tolerance: 3.0

# Seconds to wait for a recorded answer that the bag has not played yet (the human took a
# moment to answer); capped below the question's timeout. s, >= 0. Default: 2.0.
wait: 2.0

# A recorded label (a YES, or a NO naming the scene) that no replayed question received (none
# came within `tolerance` of it, or one came before the bag played the answer) is given to the
# learner's label service instead, label_after seconds after the bag plays it: the replayed
# learner's questions can fall at other moments than the recorded ones, and the recorded answers
# are still what the human said. false = answers only. Boolean. Default: true.
label_unasked: true

# Seconds to wait, after a recorded answer plays, for a replayed question about its moment
# before labelling in its place (simulated time). s, >= 0. Default: 1.0.
label_after: 1.0

# The learner's label service (bala/Label), relative name. Default: label.
label_service: label
