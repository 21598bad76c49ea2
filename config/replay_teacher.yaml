# Parameters of replay_teacher (private namespace): answers /bala/ask_human from the answers
# recorded in a bag (replay.launch remaps the bag's /bala/interactions to recorded_interactions).

# Topic of the recorded answers (bala/Interaction), relative. Default: recorded_interactions.
recorded_topic: recorded_interactions

# A recorded answer counts for new questions about frames within this many seconds of the
# recorded question's frame. Default: 3.0.
tolerance: 3.0

# Seconds to wait for a recorded answer that the bag has not played yet (the human took a
# moment to answer); capped below the question's timeout. Default: 2.0.
wait: 2.0
