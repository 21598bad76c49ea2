"""The knowledge graph (the paper's prefrontal pathway), ROS-free.

* store.py: SQLite persistence (WAL, one transaction per update, corrupt files refused or moved aside);
* graph.py: the in-memory graph (CSR arrays), spreading-activation association, learning
  and forgetting scenes;
* build.py: building it from captions (normalised PMI co-occurrence + WordNet relations);
* bow.py: the sliding-window bag of words over word candidates (paper Eq. 1);
* scene_words.py: the knowledge_node's logic (candidates in, scene words out), without ROS;
* synthetic.py: a random graph at the paper's scale for the benchmark.
"""
from .graph import Association, AssociationParams, KnowledgeGraph, Node  # noqa: F401
from .store import NOUN, SCENE, VERB, GraphStore, StoreError, default_database_path  # noqa: F401
