"""bala.viz: ROS-free renderers of the viz node (doc/viz.md).

overlay.draw_overlay          the camera image with the decision, confidence bars, novelty, question
confidence_plot.render_plot   a rolling plot of every scene's confidence (paper, Fig. 8 and 9)
q_heatmap.render_heatmap      the Q matrix's strongest rows as a heat map
images                        sensor_msgs/Image fields <-> numpy BGR arrays
palette.ScenePalette          one colour per scene, kept for as long as the node runs
All images are numpy uint8 BGR arrays drawn with OpenCV.
"""
