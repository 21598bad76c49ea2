"""Servers of /bala/ask_human: a person at a terminal, a simulated cooperator that reads the
stand-in's ground truth, and Baxter's face screen with its navigator buttons."""
