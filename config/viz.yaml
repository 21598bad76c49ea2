# Parameters of the viz node (private namespace, ~name): every key, its meaning, unit, range
# and default. The node draws what the learner believes on images for rviz, rqt_image_view and
# image_view (doc/viz.md). Each image is rendered only while someone subscribes to it.

# --- overlay (the camera image with the decision, confidence bars, novelty, question)
# Which image the overlay is drawn on: "camera" (topic camera_image, remapped by viz.launch to
# the head camera, 640x400) or "frame" (frame_capture's 227x227 frame). One of camera, frame.
# Default: camera.
overlay_source: camera
# Overlays per second at most; each camera image is drawn once. Hz, > 0. Default: 10.0.
overlay_rate: 10.0
# A narrower image is scaled up to this width (keeping its aspect) so the text stays
# readable; 0 = never scale. Pixels, integer >= 0. Default: 640.
overlay_min_width: 640
# Seconds the latest question and its answer stay on the overlay. s, >= 0. Default: 10.0.
answer_hold: 10.0

# --- confidence_plot (every scene's confidence over time, like the paper's Fig. 8 and 9)
# Seconds of history the plot shows (time = the beliefs' stamps, so a replayed bag plots right).
# s, > 0. Default: 60.0.
plot_window: 60.0
# Plots per second. Hz, > 0. Default: 4.0.
plot_rate: 4.0
# Size of the plot image, width and height. Pixels, integer > 0. Defaults: 640 x 360.
plot_width: 640
plot_height: 360

# --- q_matrix (the heat map of q_learner's QMatrixView: rows = states, columns = scenes)
# Heat maps per second (q_learner publishes its view at its own ~q_matrix_rate). Hz, > 0.
# Default: 1.0.
q_matrix_rate: 1.0
# Size of the heat map image, width and height. Pixels, integer > 0. Defaults: 640 x 480.
q_matrix_width: 640
q_matrix_height: 480

# --- levels drawn on the bars and the plot (keep them equal to q_learner's)
# q_learner's ~decision_threshold: the dashed line of the plot, the tick on each bar. Score, in
# [0, 1]. Default: 0.5.
decision_threshold: 0.5
# q_learner's ~novelty_threshold: novelty at or above it is shaded on the plot. Novelty, in
# [0, 1]. Default: 0.4.
novelty_threshold: 0.4

# Minimum seconds between two warnings about refused input. s, >= 0. Default: 5.0.
warn_throttle: 5.0
