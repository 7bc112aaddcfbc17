# Emotions from drives (paper §5.1), 1 of 3: unsatisfied -> sadness. Nobody comes: the
# communication drive rises from 0 at its excitation (0.02/s) and stays above its upper
# threshold (0); after 30 s held there (config/emotion.yaml, the drive_above rule) sadness rises
# at 0.04/s, reaches its threshold 0.6 and LookSad is configured (gain 1): the ears droop.
# The percept-only "no face for 30 s" rule is switched off in the shipped config, so the
# sadness here comes from the drive alone.
name: drive_unsatisfied_sadness
duration: 50
seed: 1
actors: []
expect:
  - {range: percept.face.strength, max: 0.0}
  - {event: "t >= 0", name: start}
  # the drive is unsatisfied the whole time and keeps rising
  - {range: drive.communication, within: [0.1, 50], min: 0.0, trend: rising, min_change: 0.9, name: drive_unsatisfied}
  - {event: "drive.communication > 0.5", name: drive_high}
  # no sadness before the drive has been unsatisfied for 30 s
  - {range: emotion.sadness, within: [0, 29.9], max: 0.0, name: not_sad_yet}
  - {event: "emotion.sadness > 0.05", name: getting_sad, within: [29.9, 50]}
  - {event: "emotion.sadness >= 0.6", name: sad, after: getting_sad}
  - {event: "behavior.LookSad.gain >= 1", name: looks_sad, after: sad}
  - {event: "servo.ear_left_tilt.position > 0.2", name: ears_droop, after: looks_sad}
  - {order: [start, drive_high, getting_sad, sad, ears_droop]}
