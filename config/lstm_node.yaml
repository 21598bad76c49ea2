# Parameters of lstm_node (private namespace, ~name): noun vectors -> 80-d verb vector + verb candidates.
# Every key, its meaning, unit, range and default; the design is in doc/perception.md.

# Folder of the model set (manifest.json, lstm.pt, verbs.pt, ...). Empty = the package's models/.
# Must be the set whose CNN cnn_node runs (checked, see check_feature_model). Path. Default: "".
model_dir: ""

# Input topic (bala/FeatureVector from cnn_node), relative name. Default: noun_vector.
input_topic: noun_vector

# Output topics, relative names: the verb vector (bala/FeatureVector, the newest frame's header) and
# the top-k verb candidates (bala/WordCandidates, kind VERB). Defaults: verb_vector, verb_candidates.
vector_topic: verb_vector
candidates_topic: verb_candidates

# Input queue. Noun vectors are small and every frame belongs in the window, so keep a few
# rather than dropping. Messages, integer >= 1. Default: 10.
queue_size: 10

# Output queues. Messages, integer >= 1. Default: 10.
publish_queue_size: 10

# Sliding window, frames: each frame, the LSTM runs from a zero state over the newest `window`
# noun vectors; nothing is published until the window is full. 0 = the window the LSTM was
# trained with (lstm.pt, recorded in the manifest), which is what the LSTM's verbs were learned
# on. Frames, integer >= 0. Default: 0.
window: 0

# Seconds between two frames' stamps above which the window and the running baseline are
# cleared (frames were lost). A stamp older than the previous one (a looped bag) also clears
# it. s, > 0. Default: 1.0.
max_gap: 1.0

# Settle restart of the running baseline (doc/perception.md, "Settle restart of the running
# baseline"): the LSTM learned its verbs with the baseline started at a clip's first frame; on a
# stream the baseline lags behind a change of scene, and a still scene after a walk reads as the
# lag. When the view has changed by at least settle_motion over settle_lag frames and then by
# less than settle_still for settle_frames frames in a row, the baseline starts again at that
# frame (once per motion). The node refuses to start unless 0 <= settle_still <= settle_motion
# and settle_frames, settle_lag >= 1.
# A frame is still below this relative change ||x_t - x_(t-lag)|| / ||x_t|| of the noun vectors.
# Relative change, >= 0 and <= settle_motion; 0 = never restart. Default: 0.03.
settle_still: 0.03
# Still frames in a row, after motion, that restart the baseline. Frames, integer >= 1. Default: 10.
settle_frames: 10
# Change over settle_lag frames that counts as motion (arms the next restart). Relative change,
# >= settle_still. Default: 0.10.
settle_motion: 0.10
# Frames over which the change is measured. Frames, integer >= 1. Default: 5.
settle_lag: 5

# Drop noun vectors whose `model` field names a CNN other than the one the LSTM was trained on:
# another CNN's vectors mean nothing to this LSTM. Boolean. Default: true.
check_feature_model: true

# The largest magnitude of a noun vector's value accepted; a vector with a larger one, or with
# NaN or inf, is dropped (throttled warning) before it changes the window or the running
# baseline. The CNN's noun vectors follow a ReLU and a max pool: >= 0, and at most 13.4 in the
# shipped CNN's vectors of the 724 pretraining and held-out clips. A value like 1e38 overflows
# the LSTM's input projection and would give NaN verb vectors until the window and the baseline
# forget it. The node refuses to start outside the range; 1e6 is above anything an 8-bit frame
# can give through the shipped CNN (2.7e5, interval arithmetic). Value, > 0 and <= 1e6.
# Default: 1e4.
max_noun_value: 1.0e+4

# Number of verb candidates per frame (best first, confidences in [0, 1]). Words, integer >= 1.
# Default: 5.
top_k: 5

# How candidates are ranked and what their confidences are: "evidence" (the calibrated
# confidence without the word's prior: what this frame shows more than the average one) or
# "probability" (the calibrated probability, which ranks the words of nearly every frame first).
# The read-out behind both is the verb vocabulary file's: the shipped one votes by the nearest
# pretraining windows (doc/perception.md, "Vocabularies"). One of evidence, probability.
# Default: evidence.
ranking: evidence

# CPU threads for torch and OpenBLAS. Threads, integer >= 1. Default: 1 (a frame's step is cheap
# next to the CNN's forward, which gets the cores).
threads: 1

# Device: auto (CUDA when available, else CPU), cpu, or cuda / cuda:N (N: GPU index).
# Default: auto.
device: auto

# Minimum seconds between two warnings about dropped noun vectors. s, >= 0. Default: 5.0.
warn_throttle: 5.0
