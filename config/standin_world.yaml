# The stand-in's world: room, furniture, small objects, lights, cameras, physics and
# rendering. Read by the baxter_standin node (~world_file) and by offline tools; every key
# is optional (the values below are the defaults unless marked "example"). A value outside its
# range, or an unknown key, is an error naming the file and the key.
# Coordinates: metres, world frame on the floor, x forward from the robot, y to its left,
# z up. Colours are RGB in 0..1. Angles in radians. Ranges are given as [lo, hi].
# A surface (floor, walls, ...) is {pattern, colour, colour2, repeat, contrast, seed}:
#   pattern: solid | plaster | wood_planks | wood_grain | fabric | stripes | checker |
#            keyboard | book_cover | sky | painting | foliage | metal
#   colour / colour2: main and second colour; repeat: metres per texture repeat, [0.001, 100];
#   contrast: strength of the pattern (1 = normal), [0, 5]; seed: texture noise seed,
#   integer in [0, 2^30].

seed: 1                       # seed of image noise and of any randomness in the world, integer in [0, 2^32 - 1]

physics:
  step: 0.004166666667        # s, fixed physics step (1/240 s), [0.0001, 0.05]
  gravity: 9.81               # m/s^2, pulling along -z, [0, 100]
  solver_iterations: 10       # Bullet constraint-solver iterations per step, integer in [1, 200]

robot:
  pose: [0.0, 0.0, 0.93, 0.0] # x, y, z (m), yaw (rad) of the URDF root "base" (the pedestal top)

room:
  size: [-1.2, 3.8, -2.6, 2.6]  # x_min, x_max, y_min, y_max (m): inner faces of the walls; at least 1 m each way
  height: 2.7                 # floor to ceiling, m, [1.5, 10]
  wall_thickness: 0.1         # m, [0.02, 1]
  floor:   {pattern: wood_planks, colour: [0.56, 0.38, 0.22], repeat: 1.1}
  walls:   {pattern: plaster, colour: [0.85, 0.83, 0.76], repeat: 2.0}
  ceiling: {pattern: plaster, colour: [0.93, 0.93, 0.91], repeat: 2.0}
  hallway: {pattern: plaster, colour: [0.6, 0.62, 0.66], repeat: 2.0}  # seen through the open door
  skirting_colour: [0.93, 0.92, 0.9]  # skirting boards and door frame, RGB
  door:                       # in the far wall (x = x_max), hinged at its y-min edge
    center_y: 1.0             # centre of the opening along the wall, m; the door must fit in the wall with 0.05 m to spare
    width: 0.9                # m, [0.4, 3]
    height: 2.05              # m, [1, room height - 0.05]
    thickness: 0.04           # m, [0.01, 0.2]
    max_angle: 1.75           # how far it opens into the room, rad, [0.1, 3]
    friction: 0.6             # N m, hinge friction torque (a pushed door slows and stops), [0, 100]
    mass: 12.0                # kg, [0.5, 200]
    surface: {pattern: wood_grain, colour: [0.6, 0.42, 0.26], repeat: 1.0}
  window:                     # a view outside (drawn unlit), with frame and sill
    enabled: true             # boolean
    wall: left                # left (y = y_max), right (y = y_min) or back (x = x_min)
    center: 1.5               # position along the wall (x on side walls, y on the back wall), m
    bottom: 0.9               # height of its lower edge, m, [0, 10]
    width: 1.4                # m, [0.05, 20]
    height: 1.1               # m, [0.05, 10]
    surface: {pattern: sky, colour: [0.45, 0.65, 0.92], colour2: [0.2, 0.38, 0.16]}  # colour: sky, colour2: trees
  picture:                    # a framed painting; keys and ranges as the window's
    enabled: true
    wall: right
    center: 1.6
    bottom: 1.25
    width: 0.9
    height: 0.65
    surface: {pattern: painting, colour: [0.85, 0.55, 0.2], colour2: [0.15, 0.3, 0.55]}
  rug:
    enabled: true             # boolean
    center: [2.3, 0.2]        # x, y, m
    size: [2.2, 1.5]          # along x, y, m
    surface: {pattern: stripes, colour: [0.55, 0.18, 0.16], colour2: [0.8, 0.7, 0.5], repeat: 1.5}

table:                        # static; objects placed "on: table" stand on its top
  center: [1.45, 0.0]         # x, y, m
  yaw: 0.0                    # rad
  size: [0.8, 1.3]            # along x, y, m
  height: 0.75                # of the top surface, m, [0.3, 1.5]
  top:  {pattern: wood_grain, colour: [0.72, 0.52, 0.32], repeat: 1.2}
  legs: {pattern: wood_grain, colour: [0.72, 0.52, 0.32], repeat: 1.2}

chair:                        # dynamic: it can be pushed and tipped over
  position: [2.2, -1.25]      # x, y, m
  yaw: 3.14159265             # rad; the seat faces +x of the chair's frame; pi faces the robot
  mass: 5.0                   # kg, [0.5, 100]
  frame:   {pattern: wood_grain, colour: [0.45, 0.3, 0.18], repeat: 1.2}
  cushion: {pattern: fabric, colour: [0.3, 0.45, 0.35], repeat: 0.3}

cabinet:                      # static, with a drawer on a slider at the top
  position: [3.3, -2.35]      # x, y of the footprint centre (against the right wall), m
  yaw: 1.5708                 # rad; the front faces +x of the cabinet's frame; pi/2 faces +y (into the room)
  size: [0.45, 0.8, 0.8]      # depth, width, height, m; each at least 0.3
  drawer_travel: 0.35         # how far the drawer slides out, m, [0.05, 0.9 x depth]
  drawer_friction: 3.0        # N, slide friction, [0, 200]
  drawer_mass: 2.0            # kg, [0.1, 50]
  body:  {pattern: plaster, colour: [0.9, 0.89, 0.86], repeat: 1.0}
  front: {pattern: plaster, colour: [0.86, 0.85, 0.82], repeat: 1.0}

lighting:
  ambient_up: [0.36, 0.36, 0.37]    # ambient light on surfaces facing up, RGB
  ambient_down: [0.28, 0.27, 0.26]  # ambient light on surfaces facing down (blended by the normal), RGB
  lamp_intensity: 0.6               # brightness of a lit lamp (kind "lamp", see objects), dimensionless, [0, 10]
  lights:                           # Lambert lights; the first point light gets a ceiling fixture
    # Per light: type (point | directional), position (point, m) or direction (directional, not
    # zero), colour (RGB), range (point: distance at which it halves, m, [0.05, 1000]).
    - {type: point, position: [1.4, 0.0, 2.55], colour: [0.78, 0.75, 0.68], range: 3.2}  # range: distance at which it halves
    - {type: directional, direction: [0.25, -0.8, -0.45], colour: [0.22, 0.24, 0.28]}    # daylight from the window

# Small objects, all rigid bodies (they fall, slide, and can be grasped). Per object:
#   name (unique, default: the kind), kind (apple ball book bottle bread broom cloth cup
#   keyboard knife lamp phone plant watering_can), position [x, y, z] (m) where z is the height
#   of the object's base above its support, on (floor | table | cabinet | "" for z as
#   given), rpy [roll, pitch, yaw] (rad), colour (RGB, overrides its main colour), mass (kg,
#   [0, 100], 0 = the kind's), lit (lamps: switched on, boolean).
objects:
  # Small objects on the table's far (+x) edge, where the person works facing the robot; the
  # layout matches the person's reference room (doc/standin.md, "Anchors": within reach of a
  # person standing 0.36 m behind the edge).
  - {name: phone,    kind: phone,    position: [1.69, -0.26, 0.0], on: table, rpy: [0, 0, 3.14159]}
  - {name: cup,      kind: cup,      position: [1.65, -0.06, 0.0], on: table, rpy: [0, 0, 3.14159]}
  - {name: bottle,   kind: bottle,   position: [1.53, -0.2, 0.0], on: table}
  - {name: apple,    kind: apple,    position: [1.49, -0.36, 0.0], on: table}
  - {name: knife,    kind: knife,    position: [1.71, 0.18, 0.0], on: table, rpy: [0, 0, 1.5708]}
  - {name: bread,    kind: bread,    position: [1.52, 0.1, 0.0], on: table, rpy: [0, 0, 1.5708]}
  - {name: book,     kind: book,     position: [1.65, -0.48, 0.0], on: table, rpy: [0, 0, 3.14159]}
  - {name: keyboard, kind: keyboard, position: [1.33, 0.02, 0.0], on: table, rpy: [0, 0, 1.5708]}
  - {name: cloth,    kind: cloth,    position: [1.67, 0.34, 0.0], on: table, rpy: [0, 0, 3.14159]}
  - {name: ball,     kind: ball,     position: [1.55, 0.55, 0.0], on: table}
  - {name: lamp,     kind: lamp,     position: [3.5, -2.4, 0.0], on: cabinet}
  - {name: plant,    kind: plant,    position: [2.7, 2.15, 0.0], on: floor}
  - {name: watering_can, kind: watering_can, position: [3.2, 2.15, 0.0], on: floor, rpy: [0, 0, 3.14159]}
  - {name: broom,    kind: broom,    position: [3.5, -0.55, 0.01], on: floor, rpy: [0, 0.22, 0]}
# Per camera: frame (the tf frame it films from, default: the camera's name), hfov (horizontal
# field of view, rad, [0.1, 3]), width and height (pixels, integer in [8, 4096]), fps (Hz,
# [0.1, 240]).
cameras:
  head_camera:       {frame: head_camera, hfov: 1.3372, width: 640, height: 400, fps: 30}
  left_hand_camera:  {frame: left_hand_camera, hfov: 1.3372, width: 640, height: 400, fps: 30}
  right_hand_camera: {frame: right_hand_camera, hfov: 1.3372, width: 640, height: 400, fps: 30}
  chest_camera:      {frame: camera_rgb_optical_frame, hfov: 1.0821, width: 640, height: 480, fps: 30}

render:
  noise_stddev: 0.0           # Gaussian pixel noise, in 0..255 grey levels (0 = off), [0, 60]
  blur_sigma: 0.0             # Gaussian blur, pixels (0 = off), [0, 20]
  background: [0.0, 0.0, 0.0] # colour where nothing is drawn, RGB
