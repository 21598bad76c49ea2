"""The live demo: the paper's story (Fig. 8 and 9) played on the stand-in."""
