# Parameters of cnn_node (private namespace, ~name): frame -> 4096-d noun vector + noun candidates.
# Every key, its meaning, unit and default.

# Folder of the model set (manifest.json, cnn.pt, nouns.pt, ...). Empty = the package's models/
# ($(find bala)/models, written by `make pretrain`). Select another CNN (for example an imported
# torchvision AlexNet, variant "alexnet") by pointing this at its model set. Default: "".
model_dir: ""

# Input topic (sensor_msgs/Image, rgb8, 227x227, from frame_capture), relative. Default: frame.
input_topic: frame

# Output topics, relative: the noun vector (bala/FeatureVector, the frame's header) and the
# top-k noun candidates (bala/WordCandidates, kind NOUN). Defaults: noun_vector, noun_candidates.
vector_topic: noun_vector
candidates_topic: noun_candidates

# Input queue, messages. 1 = always work on the newest frame, drop older ones. Default: 1.
queue_size: 1

# rospy receive buffer, bytes; must hold a whole frame (227*227*3 = 154587 bytes), or rospy
# delivers frames hundreds of milliseconds late. Default: 4194304 (4 MiB).
buff_size: 4194304

# Output queues, messages. Default: 10.
publish_queue_size: 10

# Number of noun candidates per frame (best first, confidences in [0, 1]). Default: 5.
top_k: 5

# How candidates are ranked and what their confidences are: "evidence" (the calibrated
# confidence without the word's prior: what this frame shows more than the average one;
# README "Candidates") or "probability" (the calibrated probability, which ranks the words of
# nearly every frame first). Default: evidence.
ranking: evidence

# CPU threads for torch and OpenBLAS. Default: 2 (this node is the pipeline's heaviest).
threads: 2

# Device: auto (CUDA when available, else CPU), cpu, or cuda / cuda:N. Default: auto.
device: auto

# CPU kernels: mkldnn (oneDNN, fastest here), channels_last or plain. Same vectors up to
# float rounding. Ignored on CUDA. Default: mkldnn.
cpu_backend: mkldnn

# Minimum seconds between two warnings about malformed frames. Default: 5.0.
warn_throttle: 5.0
