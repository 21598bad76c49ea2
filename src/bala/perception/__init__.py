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
The ROS wrappers are cnn_node.py and lstm_node.py (the only modules here that import rospy).

OpenMP wait policy: importing this package sets OMP_WAIT_POLICY=PASSIVE unless the environment
already sets it (it must be set before torch loads libgomp). With the default (spinning) policy a
2-thread CNN forward on a 2-core machine shared with other processes is several times slower: a
thread waiting at a barrier spins on the core its preempted partner needs. PASSIVE threads
sleep there instead (doc/perception.md, "Threads and the perception benchmark").
"""
import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
