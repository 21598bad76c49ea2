# Parameters of the frame_capture nodelet / node (private namespace, ~name).
# Every key, its meaning, unit, range and default (doc/frame_capture.md); the node refuses to
# start on a value outside its range. period, width and height can also be
# changed at run time with dynamic_reconfigure (rosrun rqt_reconfigure, or
# `rosrun dynamic_reconfigure dynparam set /bala/frame_capture period 0.2`).

# Camera image topic to sample (sensor_msgs/Image), topic name. Default: Baxter's head camera.
# On another robot, set this or remap it (for example to /camera/rgb/image_raw).
image_topic: /cameras/head_camera/image

# image_transport transport for the camera: raw, compressed, theora (if installed). Default: raw.
image_transport: raw

# Subscriber queue length for the camera. 1 keeps latency lowest. Messages, integer >= 1. Default: 1.
queue_size: 1

# Output topic, relative to the node's namespace (bala.launch puts it in /bala), topic name.
# Default: frame.
output_topic: frame

# Seconds between kept frames, by header stamp (the paper: one frame per 100 ms). s, > 0
# (dynamic_reconfigure: 0.005 to 10.0). Default: 0.1.
period: 0.1

# Output size in pixels; the camera image is framed to this aspect (see framing), then resized.
# The CNN expects 227x227. Pixels, integer >= 8 (dynamic_reconfigure: 8 to 4096). Defaults: 227, 227.
width: 227
height: 227

# Framing: "stretch" keeps the camera's whole field of view and resizes each axis on its own
# (the framing of the stand-in exporter's corpora, on which the shipped models were trained:
# keep it for them); "crop" centre-crops to the output aspect first (square pixels, narrower
# view; for models trained on cropped frames, e.g. an imported ImageNet AlexNet). One of
# stretch, crop. Default: stretch.
framing: stretch
# Resize filter: "area" (anti-aliased, best when shrinking) or "linear". One of area, linear.
# Default: area.
interpolation: area

# Subscribe to the camera only while the output has subscribers (true), or always (false).
# Boolean. Default: true.
lazy: true

# Seconds a header stamp may lie ahead of the ROS clock (simulated time under use_sim_time, e.g.
# rosbag play --clock) before the image is refused as stamp_future, with a throttled warning and
# counted in ~stats. A stamp that no clock has reached yet is not a camera's; refusing it keeps
# it from becoming the reference of the "stamp went backwards" check, so the good frames after
# it flow on. The tolerance covers the lag between a camera's clock and this node's (another
# host, /clock messages arriving between two images); a frame accepted within it is that
# reference, so one stamped up to this far ahead can hold the output back for that long. Not
# checked before the first /clock under use_sim_time. s, 0 to 10. Default: 1.0.
max_future_stamp: 1.0

# Minimum seconds between two warnings about rejected images. s, >= 0. Default: 5.0.
warn_throttle: 5.0
