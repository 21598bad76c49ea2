# Parameters of the baxter_standin node (private namespace, ~name): every key, its
# meaning, unit, range and default (doc/standin.md, "Parameters"); the node refuses to start on
# a value outside its range. The world itself (room, objects, lights, camera optics,
# noise) lives in the world file (~world_file, config/standin_world.yaml).

# World file: room, furniture, objects, lights, cameras. Path. Default:
# $(find bala)/config/standin_world.yaml.
# world_file: /path/to/standin_world.yaml

# Parameter holding the URDF (resolved in the node's namespace); when it is set, the
# world is built from it, so that rviz and robot_state_publisher see the same robot.
# Parameter name. Default: robot_description.
description_param: robot_description

# URDF file used when description_param is not set. Path. Default:
# $(find bala)/urdf/baxter_standin.urdf.
# urdf_file: /path/to/baxter_standin.urdf

# Seed of image noise and world randomness; -1 keeps the world file's seed. Integer >= -1.
# Default: -1.
seed: -1

# Start with the robot enabled. The real Baxter boots disabled (enable it with
# `rostopic pub -1 /robot/set_super_enable std_msgs/Bool true`); the stand-in starts
# enabled for convenience. Boolean. Default: true.
start_enabled: true

# Cameras to open at start (at most two, like Baxter): head_camera, left_hand_camera,
# right_hand_camera, at their native size from the world file. List of camera names.
# Default: [head_camera].
cameras: [head_camera]

# Encoding of /cameras/<name>/image: bgra8 (as Baxter's cameras), bgr8 or rgb8. One of those.
# Default: bgra8.
camera_encoding: bgra8

# Render a camera only while its image or camera_info topic has subscribers (saves CPU).
# Boolean. Default: true.
lazy_cameras: true

# Rate of /robot/joint_states and of the simulation loop (physics, controllers). Hz, in
# [10, 1000]. Default: 100.
joint_state_rate: 100.0

# Rate of /robot/state, /robot/head/head_state and the navigator states. Hz, in (0, 1000].
# Default: 50.
state_rate: 50.0

# Rate at which every /robot/digital_io/<name>/state and /robot/digital_io_states are
# published (a component's state is also published at once when it changes). Hz, in
# (0, 1000]. Default: 10.
digital_io_rate: 10.0

# Frame of the world (parent of the robot's root "base" on tf). tf frame id. Default: world.
world_frame: world

# Seconds between repeats of the same warning (malformed commands etc.). s, >= 0. Default: 5.0.
warn_throttle: 5.0

# If the loop falls behind real time by more than this, it skips ahead instead of running a
# burst of steps. s, > 0. Default: 0.25.
max_lag: 0.25

# Arms: fraction of the velocity limits used in POSITION_MODE (Baxter's default 0.3;
# /robot/limb/<side>/set_speed_ratio changes it at run time). Fraction, in [0, 1]. Default: 0.3.
speed_ratio: 0.3

# Arms: a VELOCITY_MODE command not refreshed within this time holds the arm, like the real
# robot (/robot/limb/<side>/joint_command_timeout changes it). s, > 0. Default: 0.2.
command_timeout: 0.2

# Arms and head: how fast position errors close before the velocity limits apply. 1/s, > 0.
# Default: 8.0.
position_gain: 8.0

# How long isNodding stays true after /robot/head/command_head_nod. s. Default: 1.0.
nod_duration: 1.0

# The chest RGB-D camera (Kinect style): /camera/rgb/image_raw (rgb8),
# /camera/depth/image_raw (32FC1, metres, registered to RGB) and their camera_info.
chest_camera:
  enabled: true   # boolean. Default: true.
  fps: 30.0       # Hz, in (0, 60]. Default: 30.
  width: 640      # pixels, >= 16 (the optics come from the world file's chest_camera). Default: 640.
  height: 480     # pixels, >= 16. Default: 480.

# An extra view of the scene from a viewpoint of your choice (not a Baxter camera; for
# people, docs and tests): /standin/observer/image (rgb8) and camera_info, frame
# standin_observer_optical on tf. /standin/observer/pose (geometry_msgs/PoseStamped,
# frame world, the optical frame's pose) moves it.
observer:
  enabled: true              # boolean. Default: true.
  fps: 10.0                  # Hz, in (0, 60]. Default: 10.
  width: 640                 # pixels, >= 16. Default: 640.
  height: 480                # pixels, >= 16. Default: 480.
  hfov: 0.9                  # horizontal field of view, rad, in (0.05, 3.0). Default: 0.9.
  position: [2.2, 0.0, 1.75] # [x, y, z], m, in the world frame. Default: in front of the robot.
  look_at: [0.18, 0.0, 1.6]  # [x, y, z], m, the point it looks at. Default: the robot's face screen.

# The person performing scenes in the room (doc/standin.md, "The person in the live node"). It is
# stepped with every physics step; /standin/scene (bala/StandinScene, ground truth for the
# simulated cooperator and the evaluation only) and its skeleton on tf go out with every
# head-camera frame, with that frame's stamp. /standin/set_scene and /standin/demonstrate
# switch it.
person:
  enabled: true                  # boolean. Default: true.
  # Scene scripts (format bala-scenes/1). Path. Default: $(find bala)/config/scenes.yaml.
  # scenes_file: /path/to/scenes.yaml
  # Prefix of the skeleton's tf frames (head, neck, torso, left/right_shoulder, _elbow,
  # _hand, _hip, _knee, _foot; children of world_frame), so that person/head and
  # person/torso never clash with the robot's own head and torso links. tf frame prefix.
  # Default: person/.
  tf_prefix: person/
  # true: every performance brings its own seed's person (appearance, build, pace); false:
  # one person for the whole stream (drawn from schedule/seed). Boolean. Default: false.
  appearance_per_clip: false
  # Where the room's look and the head camera's view come from (config/variations.yaml:
  # lighting, colours and placement of the objects and furniture, applied from the world file's
  # nominal room; the head camera's pose perturbation, focal scale, image noise, blur and
  # exposure). The robot, the hand, chest and observer cameras are not perturbed (they see the
  # room's lighting and colours). A string, one of:
  #   stream: one variation for the whole stream, drawn from schedule/seed (the seed of the
  #     stream's person), taken at the start and kept for every performance (scheduled,
  #     /standin/set_scene, /standin/demonstrate); the same seed gives the same look.
  #   performance: every performance takes its own seed's variation, exactly as the offline
  #     exporter's clip of that seed has it, when it is chosen (before the person walks over).
  #     The picture then jumps at every performance's start: a scene-boundary cue a real camera
  #     does not give, kept only to measure its effect.
  #   none: the room keeps the world file's look and the head camera its nominal view.
  # Default: stream.
  world_variation: stream
  # Side in pixels of the square exported frames in which the variations' image noise and blur
  # are given (export_corpus --size; frame_capture's output, the CNN's input). frame_capture
  # resizes the camera image to this size, its shorter side min(width, height) to this many
  # pixels, so the head camera scales noise and blur by min(width, height) / this (640 x 400:
  # 1.76), and the CNN sees them as in the exported frames. Pixels, in [16, 4096]. Default: 227.
  variation_image_size: 227
  schedule:
    # Order of the scenes: random (drawn from `scenes`, or from every scene when it is
    # empty; never the same scene twice in a row), list (`scenes` in order, cycling) or
    # repeat (the one scene in `scenes`, again and again). One of random, list, repeat.
    # Default: random.
    mode: random
    # Scene names from the scenes file; see mode. List of names. Default: [].
    scenes: []
    # Seed of the random order and of the stream's person: the same seed gives the same
    # sequence of performances. Integer >= 0. Default: 0.
    seed: 0
    # Performance seed of the first scheduled performance; the k-th gets first_seed + k
    # (the tuning split's interactive seeds, doc/evaluation.md, "Splits"). Integer >= 1 (seed 0
    # in /standin/set_scene and /standin/demonstrate means "the schedule's next"). Default: 200000.
    first_seed: 200000

# Randomisation ranges of the performances: timing, amplitudes, start pose, the person, and
# (person/world_variation) the room's look and the head camera's view (config/variations.yaml;
# the offline exporter reads the same file). Path. Default: $(find bala)/config/variations.yaml.
# variations_file: /path/to/variations.yaml
