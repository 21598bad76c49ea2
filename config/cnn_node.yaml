# Parameters of cnn_node (private namespace, ~name): frame -> 4096-d noun vector + noun candidates.
# Every key, its meaning, unit, range and default; the design is in doc/perception.md.

# Folder of the model set (manifest.json, cnn.pt, nouns.pt, ...). Empty = the package's models/
# ($(find bala)/models, written by `make pretrain`). Select another CNN (for example an imported
# torchvision AlexNet, variant "alexnet") by pointing this at its model set. Path. Default: "".
model_dir: ""

# Input topic (sensor_msgs/Image, rgb8, 227x227, from frame_capture), relative name. Default: frame.
input_topic: frame

# Output topics, relative names: the noun vector (bala/FeatureVector, the frame's header) and the
# top-k noun candidates (bala/WordCandidates, kind NOUN). Defaults: noun_vector, noun_candidates.
vector_topic: noun_vector
candidates_topic: noun_candidates

# Input queue. 1 = always work on the newest frame, drop older ones, so a slow forward never
# falls behind the camera. Messages, integer >= 1. Default: 1.
queue_size: 1

# rospy receive buffer; must hold a whole frame (227*227*3 = 154587 bytes), or rospy delivers
# frames hundreds of milliseconds late. Bytes, >= 154587. Default: 4194304 (4 MiB).
buff_size: 4194304

# Output queues. Messages, integer >= 1. Default: 10.
publish_queue_size: 10

# Number of noun candidates per frame (best first, confidences in [0, 1]). Words, integer >= 1.
# Default: 5.
top_k: 5

# How candidates are ranked and what their confidences are: "evidence" (the calibrated
# confidence without the word's prior: what this frame shows more than the average one;
# doc/perception.md, "Vocabularies") or "probability" (the calibrated probability, which ranks
# the words of nearly every frame first). One of evidence, probability. Default: evidence.
ranking: evidence

# CPU threads for torch and OpenBLAS. Threads, integer >= 1. Default: 2 (this node is the
# pipeline's heaviest).
threads: 2

# Device: auto (CUDA when available, else CPU), cpu, or cuda / cuda:N (N: GPU index).
# Default: auto.
device: auto

# CPU kernels: mkldnn (oneDNN, the fastest of the three in the perception benchmark),
# channels_last or plain. Same vectors up to float rounding. Ignored on CUDA. One of mkldnn,
# channels_last, plain. Default: mkldnn.
cpu_backend: mkldnn

# Minimum seconds between two warnings about malformed frames. s, >= 0. Default: 5.0.
warn_throttle: 5.0
