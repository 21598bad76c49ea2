# Parameters of simulated_cooperator (private namespace). It answers /bala/ask_human from the
# stand-in's ground truth, like a human watching the same scene. Tests and evaluation only.
# Every key, its meaning, unit, range and default (doc/teachers.md, "simulated_cooperator").

# Ground-truth topic of the stand-in (bala/StandinScene), topic name. Default: /standin/scene.
ground_truth_topic: /standin/scene

# Probability that an answer is wrong (YES <-> NO, no scene name given). Probability, in [0, 1].
# Default: 0.0.
error_rate: 0.0

# Probability of not answering (UNKNOWN). Probability, in [0, 1]. Default: 0.0.
refusal_rate: 0.0

# Seconds before answering (a human needs a moment); capped below the question's timeout.
# s, >= 0. Default: 0.5.
delay: 0.5

# Offer to demonstrate a scene the robot has not been told about yet, through
# ~demonstrate_service. Boolean. Default: false.
demonstrate: false

# Stand-in service that makes the person perform a scene (bala/Demonstrate), service name.
# Default: /standin/demonstrate.
demonstrate_service: /standin/demonstrate

# Seconds of ground truth kept to answer questions about past frames. s, > 0. Default: 300.0.
history: 300.0

# Seed of the random errors and refusals. Integer >= 0. Default: 0.
seed: 0
