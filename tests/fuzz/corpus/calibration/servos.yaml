# Servo calibration: the one source of truth shared by the host (angle <-> pulse),
# the firmware (limits, home) and the model (joint ranges; tests/sim checks they agree).
#
#   angle_rad = direction * (pulse_us - home_us) * rad_per_us
#
# channel = Maestro channel = index in SPEC §2 order. Mirrored servos on the right side
# are mounted the other way round, hence direction -1. Angle conventions: docs/model.md.
rad_per_us: 0.002          # 500 us of pulse = 1 rad (1000..2000 us = +-57 deg)
servos:
  - {name: neck_pan,          channel: 0,  min_us: 1000, max_us: 2000, home_us: 1500, direction:  1}
  - {name: neck_tilt,         channel: 1,  min_us: 1300, max_us: 1700, home_us: 1500, direction:  1}
  - {name: neck_draw,         channel: 2,  min_us: 1350, max_us: 1650, home_us: 1500, direction:  1}
  - {name: eye_left_pan,      channel: 3,  min_us: 1200, max_us: 1800, home_us: 1500, direction:  1}
  - {name: eye_left_tilt,     channel: 4,  min_us: 1250, max_us: 1750, home_us: 1500, direction:  1}
  - {name: eye_right_pan,     channel: 5,  min_us: 1200, max_us: 1800, home_us: 1500, direction:  1}
  - {name: eye_right_tilt,    channel: 6,  min_us: 1250, max_us: 1750, home_us: 1500, direction: -1}
  - {name: ear_left_turn,     channel: 7,  min_us: 1250, max_us: 1750, home_us: 1500, direction:  1}
  - {name: ear_left_tilt,     channel: 8,  min_us: 1100, max_us: 1900, home_us: 1500, direction:  1}
  - {name: ear_right_turn,    channel: 9,  min_us: 1250, max_us: 1750, home_us: 1500, direction: -1}
  - {name: ear_right_tilt,    channel: 10, min_us: 1100, max_us: 1900, home_us: 1500, direction: -1}
  - {name: mouth_upper_left,  channel: 11, min_us: 1200, max_us: 1800, home_us: 1500, direction:  1}
  - {name: mouth_upper_right, channel: 12, min_us: 1200, max_us: 1800, home_us: 1500, direction: -1}
  - {name: mouth_lower_left,  channel: 13, min_us: 1200, max_us: 1800, home_us: 1500, direction:  1}
  - {name: mouth_lower_right, channel: 14, min_us: 1200, max_us: 1800, home_us: 1500, direction: -1}
# coupled limits the firmware enforces (angles in rad, after calibration):
# the lower lip corner must stay below the upper lip corner on each side, or the lips press together
coupled_limits:
  - {upper: mouth_upper_left,  lower: mouth_lower_left,  max_lower_minus_upper_rad: 0.15}
  - {upper: mouth_upper_right, lower: mouth_lower_right, max_lower_minus_upper_rad: 0.15}
