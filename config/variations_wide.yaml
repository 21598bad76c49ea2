# Wider than training: the variation ranges of config/variations.yaml, widened where a real camera
# and room differ from the stand-in's training world: the camera's mounting pose a few
# centimetres and degrees further off, dimmer and brighter light, more sensor noise and blur,
# the person and the furniture placed more widely; everything else as config/variations.yaml.
# Never trained on: only the evaluation renders corpora with it (make eval VARIATIONS=config/variations_wide.yaml
# writes results/shift-variations_wide/).
#
# Randomisation ranges of the stand-in, one file for the node (variations:=FILE) and the
# offline exporter alike. Loaded by bala::person::loadVariationRanges(); each clip seed draws
# its values through bala::person::sampleClipVariation() from independent random streams per
# section, so the same file and seed give the same frames, bit for bit.
#
# [min, max]: drawn uniformly (equal ends = no variation). A missing key keeps its default
# (the value written here); an unknown key, min > max, or a probability outside [0, 1] is an
# error naming the file, key and line. Angles in radians, lengths in metres, colours linear
# RGB in [0, 1], hue as a fraction of the colour circle.

camera:                        # perturbation of the camera's mounting pose and intrinsics, per clip
  x_m: [-0.07, 0.07]           # position offset along the camera's own x (forward), m; training [-0.03, 0.03]
  y_m: [-0.07, 0.07]           # position offset along its y (left), m; training [-0.03, 0.03]
  z_m: [-0.05, 0.05]           # position offset along its z (up), m; training [-0.02, 0.02]
  roll_rad: [-0.06, 0.06]      # extra roll, rad; training [-0.02, 0.02]
  pitch_rad: [-0.08, 0.08]     # extra pitch (+ looks down), rad; training [-0.03, 0.03]
  yaw_rad: [-0.10, 0.10]       # extra yaw (+ looks left), rad; training [-0.04, 0.04]
  focal_scale: [0.92, 1.08]    # x the focal length (zoom), 1; training [0.96, 1.04]

lighting:                      # the renderer's movable directional light plus ambient
  intensity: [0.45, 1.4]       # directional light, x nominal, 1; training [0.7, 1.15]
  ambient: [0.15, 0.55]        # ambient term, fraction of white, 1; training [0.25, 0.45]
  azimuth_rad: [-2.4, 2.4]     # light direction about world z (0 = from +x), rad; default [-2.4, 2.4]
  elevation_rad: [0.6, 1.35]   # light direction above the horizon, rad; default [0.6, 1.35]
  warmth: [-0.08, 0.08]        # colour tint, + warmer (red up, blue down by this fraction), 1; default [-0.08, 0.08]

person:                        # the person performing (a stream keeps one, drawn from its person seed)
  height_m: [1.55, 1.95]       # standing height, floor to crown, m; default [1.55, 1.95]
  shoulder_width_scale: [0.9, 1.1]   # x anthropometric shoulder width, 1; default [0.9, 1.1]
  arm_length_scale: [0.95, 1.05]     # x upper arm, forearm and hand, 1; default [0.95, 1.05]
  leg_length_scale: [0.95, 1.05]     # x thigh and shin (the torso takes the difference), 1; default [0.95, 1.05]
  girth_scale: [0.85, 1.3]           # x radii of torso, pelvis and limbs, 1; default [0.85, 1.3]
  head_scale: [0.93, 1.07]           # x head radius, 1; default [0.93, 1.07]
  feminine_probability: 0.5          # probability of a feminine build and "a woman" captions; default 0.5
  long_hair_probability_feminine: 0.7   # probability of long hair (feminine build); default 0.7
  long_hair_probability_masculine: 0.1  # probability of long hair (masculine build); default 0.1
  long_sleeves_probability: 0.6      # probability of long sleeves (else bare forearms); default 0.6
  skin_tones:                        # skin colours, one picked uniformly, linear RGB; default: these five
    - [0.95, 0.80, 0.70]
    - [0.87, 0.68, 0.55]
    - [0.74, 0.54, 0.40]
    - [0.55, 0.38, 0.26]
    - [0.36, 0.24, 0.16]
  skin_value_scale: [0.92, 1.05]     # x the picked skin tone's brightness, 1; default [0.92, 1.05]
  hair_colours:                      # hair colours, one picked uniformly, linear RGB; default: these five
    - [0.08, 0.06, 0.05]
    - [0.25, 0.16, 0.09]
    - [0.50, 0.35, 0.18]
    - [0.80, 0.68, 0.42]
    - [0.55, 0.55, 0.55]
  shirt_hue: [0.0, 1.0]              # shirt colour hue, fraction of the circle; default [0.0, 1.0]
  shirt_saturation: [0.15, 0.9]      # shirt saturation, 1; default [0.15, 0.9]
  shirt_value: [0.2, 0.95]           # shirt brightness, 1; default [0.2, 0.95]
  trousers_hue: [0.0, 1.0]           # trousers hue, fraction of the circle; default [0.0, 1.0]
  trousers_saturation: [0.0, 0.6]    # trousers saturation, 1; default [0.0, 0.6]
  trousers_value: [0.1, 0.6]         # trousers brightness, 1; default [0.1, 0.6]
  shoes_value: [0.05, 0.5]           # shoe brightness (brownish grey), 1; default [0.05, 0.5]
  speed_scale: [0.85, 1.15]          # x walking and turning speed (nominal 1 m/s, 2.5 rad/s), 1; default [0.85, 1.15]
  start_x_m: [-0.45, 0.45]           # start position offset, world x, m (shrunk near furniture); training [-0.25, 0.25]
  start_y_m: [-0.45, 0.45]           # start position offset, world y, m; training [-0.25, 0.25]
  start_yaw_rad: [-0.35, 0.35]       # start heading offset, rad; default [-0.35, 0.35]
  sway_m: [0.003, 0.015]             # amplitude of the idle weight shift while standing, m; default [0.003, 0.015]

timing:                        # how each performance of a script varies (drawn per clip and per phase)
  tempo_scale: [0.9, 1.1]            # x every phase duration of a clip (and 1/x walking speed), 1; default [0.9, 1.1]
  phase_duration_scale: [0.88, 1.12] # x each phase's duration on top of the tempo, 1; default [0.88, 1.12]
  amplitude_scale: [0.8, 1.2]        # x oscillation amplitudes (wiping, sawing, waving), 1; default [0.8, 1.2]
  cycles_scale: [0.85, 1.15]         # x oscillation counts, 1; default [0.85, 1.15]
  offset_m: [-0.015, 0.015]          # added to each hand keyframe offset per axis and to walk goals, m; default [-0.015, 0.015]

objects:                       # small objects (phone, cup, bottle, ...): appearance and placement per clip
  hue_shift: [-0.06, 0.06]           # added to the hue, fraction of the circle; default [-0.06, 0.06]
  saturation_scale: [0.75, 1.25]     # x saturation, 1; default [0.75, 1.25]
  value_scale: [0.8, 1.2]            # x brightness, 1; default [0.8, 1.2]
  x_m: [-0.04, 0.04]                 # home position offset, world x, m; default [-0.04, 0.04]
  y_m: [-0.04, 0.04]                 # home position offset, world y, m; default [-0.04, 0.04]
  yaw_rad: [-0.5, 0.5]               # home heading offset, rad; default [-0.5, 0.5]

furniture:                     # table, chair, plant, lamp (the door and the cabinet are built in)
  x_m: [-0.16, 0.16]                 # position offset, world x, m; training [-0.08, 0.08]
  y_m: [-0.16, 0.16]                 # position offset, world y, m; training [-0.08, 0.08]
  yaw_rad: [-0.12, 0.12]             # heading offset, rad; training [-0.06, 0.06]
  hue_shift: [-0.04, 0.04]           # added to the hue, fraction of the circle; default [-0.04, 0.04]
  value_scale: [0.85, 1.15]          # x brightness, 1; default [0.85, 1.15]

room:                          # walls and floor
  wall_hue_shift: [-0.05, 0.05]      # added to the walls' hue, fraction of the circle; default [-0.05, 0.05]
  wall_value_scale: [0.8, 1.1]       # x the walls' brightness, 1; default [0.8, 1.1]
  floor_hue_shift: [-0.04, 0.04]     # added to the floor's hue, fraction of the circle; default [-0.04, 0.04]
  floor_value_scale: [0.75, 1.15]    # x the floor's brightness, 1; default [0.75, 1.15]

image:                         # sensor effects on the rendered frame
  noise_sigma: [2.0, 10.0]           # additive Gaussian noise, standard deviation in 8-bit levels; training [0.0, 5.0]
  blur_sigma_px: [0.3, 1.8]          # Gaussian blur sigma, pixels (below 0.3: no blur); training [0.0, 1.0]
  exposure_scale: [0.75, 1.25]       # x pixel values before noise, 1; training [0.88, 1.12]
