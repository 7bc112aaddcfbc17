# Perception (SPEC §4, docs/perception.md). Every threshold of the tower lives here; the
# built-in defaults (DefaultPerceptionConfig) equal this file. Unknown keys are errors.

camera:                 # the eye cameras; the focal length follows the frame height
  width_px: 320
  height_px: 240
  fovy_deg: 60

# Colour classes, tried in this order (the first that holds wins). A class holds when all of
# its rules hold. Spaces: ycrcb (Y, Cr, Cb 0..255), hsv (H deg 0..360, wraps if min > max;
# S, V 0..1), rg (r = R/sum, g = G/sum, sum = R+G+B 0..765), rgb (0..255).
# skin, toy_a, toy_b, tux_black, tux_white and tux_yellow are required names.
color_classes:
  - name: tux_yellow          # beak and feet; before skin so yellow never counts as skin
    space: hsv
    min: [40, 0.55, 0.45]
    max: [70, 1.0, 1.0]
    draw_bgr: [0, 255, 255]
  - name: toy_a               # the toy's first ball: green (the scene's default, 0.1 0.75 0.2)
    space: hsv
    min: [90, 0.45, 0.2]
    max: [150, 1.0, 1.0]
    draw_bgr: [0, 200, 0]
  - name: toy_b               # the toy's second ball: magenta (the scene's default, 0.8 0.1 0.8)
    space: hsv
    min: [270, 0.45, 0.2]
    max: [330, 1.0, 1.0]
    draw_bgr: [255, 0, 255]
  - name: skin                # Chai & Ngan YCrCb box with a luminance gate, AND one of two
    rules:                    # normalised-rg boxes: light skin's (narrow, drops the astronaut's
      - {space: ycrcb, min: [50, 133, 77], max: [240, 173, 127]}   # orange suit), or darker
    any_of:                   # skin's, whose r reaches 0.54-0.6, below Y 120 only
      - [{space: rg, min: [0.36, 0.28, 90], max: [0.465, 0.363, 765]}]
      - [{space: rg, min: [0.36, 0.25, 90], max: [0.60, 0.363, 765]}, {space: ycrcb, min: [0, 0, 0], max: [120, 255, 255]}]
    draw_bgr: [180, 105, 255]
  - name: tux_black
    space: hsv
    min: [0, 0.0, 0.0]
    max: [360, 1.0, 0.18]
    draw_bgr: [90, 90, 90]
  - name: tux_white           # the rendered belly is 165..205 grey; the grey walls ~145 (V 0.57)
    space: hsv
    min: [0, 0.0, 0.64]
    max: [360, 0.15, 1.0]
    draw_bgr: [255, 255, 255]

segmentation:
  min_area_px: 12       # smaller regions are dropped
  connectivity: 8       # 4 or 8
  max_regions: 1024     # the largest kept

face:
  detector: ratio_template  # the paper's skin + ratio template: every scenario's renders
  camera_detector: skin_hog # real images (`mexi perceive`, `mexi live --camera`): each skin region
                        # searched by dlib's HOG face detector (docs/perception.md, section 2.8);
                        # skin_haar, ratio_template or blazeface there too on request
  skin_hog:
    min_region_px: 24   # narrower skin regions are not searched
    slack: 0.5          # the search reaches half the region's size past its box
    min_face_fraction: 0  # every face from min_face_px, whatever the region's size
    min_face_px: 32     # dlib's box is 0.96-1.2 of a face's width; the photographs count faces from 40 px
    min_score: 0        # the classifier's score a face needs (dlib's own threshold)
    max_search_px: 12000000  # a search box scaled to at most this many pixels: in a larger one
                        # (a big photograph's big skin) only bigger faces are looked for
  skin_haar:              # OpenCV's Haar cascade in the skin regions (section 2.7)
    cascade: /usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml  # relative: to this file
    min_region_px: 24   # narrower skin regions are not searched
    slack: 0.5          # the search reaches half the region's size past its box
    min_face_fraction: 0.3  # faces from this share of the region's shorter side,
    min_face_px: 24     # and at least this wide
    min_neighbours: 8   # the cascade's detections a face needs (5 gives more false faces)
  width_m: 0.15         # real face width, cheek to cheek (the twin's face pictures)
  window_fraction: 0.62 # template window width / face width, measured on the astronaut crop
  distance_from: window # window: the template's matching scale gives the distance (the paper's,
                        # SPEC's); skin: the skin region's width; skin_within_window: the skin's,
                        # kept between the window's distances at the two shares below (the
                        # accurate one: docs/perception.md, section 2.5)
  skin_fraction: 0.98   # skin region width / face width, measured on rendered faces (astronaut,
                        # LFW and drawn faces 0.88-1.0)
  window_fraction_min: 0.45  # the window's share of a face, measured: LFW crops 0.45-0.50,
  window_fraction_max: 0.70  # drawn faces 0.5-0.7, the astronaut 0.62
  off_axis_correction: true  # size-based depth -> range along the ray, for faces facing the eye
  max_faces: 32         # per eye, best first: a group photograph or a collage shows them all
  max_distance_m: 3.0   # farther matches are not reported
  strength: {near_m: 0.5, far_m: 3.0}   # 1 at <= near_m, linear to 0 at far_m
  candidate:            # shape checks on a skin region before the template looks
    min_area_px: 40
    min_width_px: 10
    max_axis_ratio: 2.2 # ellipse semi-major / semi-minor
    min_fill: 0.50      # area / bbox area; face boards 0.77-0.93, astronaut photo 0.55,
                        # brown floor patches 0.40-0.68
    min_aspect: 0.8     # bbox height / width; face boards 1.0-1.25, floor patches mostly < 0.8
    max_aspect: 2.0
    slack: 0.25         # the cut-out: bbox grown by this fraction on each side
    upsample_to_px: 64  # narrower skin regions are scaled up to this width before the search
    min_window_inside: 0.8 # share of the template window inside the skin bbox: keeps the
                        # window off the chin/neck, where a bright smile over a dark post fits
    border_margin_px: 1 # a region whose bbox comes this close to the image edge is no candidate:
                        # a face cut by the edge (its centre may lie outside) matched falsely
    part_width_ratio: 1.5 # a face inside or beside one 1.5x as wide is a part of it (two eyes
                        # are not two faces); 0 = off
    border_exempt_height: 0.5 # a region this share of the image tall, centred in its middle third,
    close_up_accept_score: 0.85 # is searched at the edges too (a close-up's face meets them), and
                        # accepted there at this score; border_exempt_height 0 = never
  verifier:             # a second opinion on each accepted window, for real photographs and
    model: ""           # cameras: face_verifier.yaml (from tools/train_face_verifier.py, relative
                        # to this file) or `mexi perceive --verify` turns it on; off for the
                        # renders, which it was not trained on (docs/perception.md, 2.6)
    min_score: -0.5     # an accepted window the verifier scores lower is looked for nearby,
    relocate: true      # and the best window there (shifted, rescaled) is the face if it scores
    relocate_min_score: 1.0  # at least this; else the candidate is "unverified"
    min_window_px: 8    # narrower windows are not looked at: too few pixels for a face's edges
    search_refused_min_px: 24     # skin regions this wide refused for their shape or the border
    search_refused_min_score: 1.5 # are searched too, a window there verified at this score
  template:
    ratio_threshold: 1.1
    accept_score: 0.8   # weighted fraction of satisfied relations
    scale_step: 1.1
    min_cell_px: 1.0    # window 14 x 16 cells
    min_window_fraction: 0.4   # window width >= this * skin bbox width
    max_window_fraction: 0.85  # and <= this (faces: 0.48-0.64; a full-width window fits an outline)
    position_steps: 12  # position step = window width / 12
    black_level_percentile: 0  # > 0: the cut-out's grey less this percentile of it before the
                        # ratios. 2 lifts small blurred faces (face protocol, held-out mean 0.90 ->
                        # 0.96) but doubles non-faces accepted on real LFW crops (7 -> 16 of 100)
                        # and finds a face in a photo bubble: off (docs/perception.md)
    above_fraction: 0.15    # a skin region the template rejects is searched once more with its
    above_accept_score: 0.85 # box grown upwards by this share of its height (the forehead may lie
                        # above the skin: hair, a print cropped at the brows), accepted at this
                        # stricter score (0.8 found a face in a photo's bubble; docs/perception.md)
    small_black_level_percentile: 2  # a skin region narrower than small_below_px that the
    small_below_px: 64      # template rejected at a score of at least small_first_look_score is
    small_first_look_score: 0.7 # searched once more with this black level taken off: small,
    small_accept_score: 0.8 # blurred faces at 1.5-2 m; levelled clutter scored far lower at
                        # first (photo survey, docs/perception.md); where it fails, once more
                        # grown upwards, as the taller look is
    refine_top: 3       # the 3 best coarse windows are refined: every 1 px within half a grid
                        # step, at half scale steps (0 = coarse grid only)
    group_weights: [1, 2, 3, 4]   # weight of groups 1..4
    relations:          # [bright, dark, group]: mean(bright) > ratio_threshold * mean(dark)
      - [L_forehead, L_eye, 4]
      - [R_forehead, R_eye, 4]
      - [L_temple, L_eye, 1]
      - [R_temple, R_eye, 1]
      - [nose_bridge, L_eye, 3]
      - [nose_bridge, R_eye, 3]
      - [L_cheek, L_eye, 2]
      - [R_cheek, R_eye, 2]
      - [nose_tip, mouth, 3]
      - [L_cheek, mouth, 2]
      - [R_cheek, mouth, 2]
      - [M_forehead, L_eye, 4]
      - [M_forehead, R_eye, 4]
      - [nose_tip, L_eye, 2]
      - [nose_tip, R_eye, 2]
      - [chin, mouth, 1]
      - [L_jaw, mouth, 1]
      - [R_jaw, mouth, 1]
      - [upper_lip, mouth, 3]
      - [M_forehead, mouth, 3]
      - [nose_bridge, mouth, 3]
      - [L_forehead, mouth, 3]
      - [R_forehead, mouth, 3]

toy:                    # two touching balls, toy_a and toy_b
  ball_diameter_m: 0.07
  min_roundness: 0.6    # semi-minor / semi-major of each ball
  max_area_ratio: 2.5
  touch_tolerance: 0.3  # centre distance = (rA + rB) * (1 +- 0.3)
  min_area_px: 12
  strength: {near_m: 0.3, far_m: 3.0}

tux:
  height_m: 0.35        # body height (black + belly)
  min_black_area_px: 40
  min_white_fraction: 0.05
  max_white_fraction: 1.2
  max_white_offset: 0.35
  yellow_margin: 0.25
  min_yellow_area_px: 4
  min_yellow_fraction: 0.01 # beak and feet together: at least this share of the body's area (the
                        # renders' Tux 0.032-0.124; yellow specks by a black helmet 0.0005)
  min_belly_inside: 0.8 # parts in their places: the belly's box 80 % inside the body's, no wider,
  min_belly_width: 0.35 # at least 0.35 of the body's width (white spots on dark bark are no belly)
  min_belly_fill: 0.45  # an oval, its area at least this share of its box (the renders' bellies
                        # 0.52-0.79; the grey panels of graffiti between black bands 0.08-0.36)
  min_belly_height: 0.3 # its centre in the lower 70 %; a yellow part is the beak (above the
                        # belly's centre, near the body's column) or a foot (bottom quarter)
  min_distance_m: 0.25  # plausible size: a Tux nearer than this (taller in the image) is none
  max_tilt_deg: 30      # Tux stands: a body over 1.5x as long as wide whose long axis leans more
  round_axis_ratio: 1.5 # than 30 deg from the vertical is a slanted band (graffiti), no Tux
  strength: {near_m: 0.5, far_m: 3.5}

sound:                  # head frame: +x forward, +y left, +z up
  left_mic_m: [0.0, 0.08, 0.0]
  right_mic_m: [0.0, -0.08, 0.0]
  min_distance_m: 0.1
  head_shadow: 0.5
  full_scale: 1.0       # mic level giving strength 1 (loudness 1 at 1 m, facing the mic)
  min_strength: 0.02

fusion:
  max_angle_deg: 10     # one object when the eyes' directions differ less

tracking:               # one track per object across ticks (docs/perception.md#tracks)
  enabled: true
  tick_s: 0.04          # the run's tick (25 Hz)
  gate_deg: 8           # a detection joins the track predicted this close to it ...
  max_distance_ratio: 1.6   # ... at a distance within this factor
  max_missed_ticks: 8   # a track (seen at least twice) lives on 8 ticks (0.32 s) unseen
  miss_decay: 0.85      # its strength x 0.85 per missed tick
  strength_alpha: 0.5   # strength and distance: s += 0.5 (detected - s)
  measurement_noise_deg: 0.6      # a detection's direction noise (1 sigma, ~2 px)
  acceleration_noise_deg_s2: 150  # the constant-velocity filter's process noise (1 sigma)
  coast_velocity_decay: 0.5       # a missed tick halves the track's rate
  smooth_direction: true          # the filter's direction (a 3 deg step within 10 % in 3 ticks);
                                  # false: the detection's own (no lag, but a window's jitter)
  max_tracks: 8         # per type
