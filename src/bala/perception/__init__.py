"""bala.perception: the paper's visual pathway (CNN) and hippocampus pathway (LSTM), ROS-free.

Modules:
  cnn         the 5-conv CNN (paper layout or torchvision AlexNet layout) -> 4096-d noun vector
  lstm        the 80-unit LSTM -> 80-d verb vector, and its sliding-window streaming policy
  vocabulary  noun / verb bag-of-words vocabularies: lemmas with prototype vectors, top-k candidates
  model_files save / load of the model set (weights, vocabularies, manifest), with clear errors
  corpus      reader and writer of the on-disk clip corpus (doc/corpus_format.md)
  pretrain    the deterministic, resumable pretraining pipeline (scripts/pretrain)
  importers   torchvision AlexNet checkpoint and MSVD-style corpus importers
  synthetic   a corpus of coloured moving shapes, for tests and benchmarks
  runtime     torch threads and device selection shared by nodes, scripts and benchmarks
  bench       the perception benchmark (scripts/bench_perception)
The ROS wrappers (cnn_node, lstm_node) live in bala.ros.
"""
