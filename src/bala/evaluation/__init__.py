"""Evaluation of bala against the paper's Table 1: metrics, baselines, the offline harness."""
