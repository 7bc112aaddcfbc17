# Emotions from drives (paper §5.1), 2 of 3: oversatisfied -> anger. A visitor comes right up
# to MEXI's eyes (0.42 m, face strength ~1) and stays: FollowFace wins, the communication drive
# is satisfied past homeostasis (0) and, with the face still forced on MEXI, driven below
# -0.25 (config/emotion.yaml, the drive_below rule with a face >= 0.95): anger rises at 0.6/s
# (less joy's inhibition), reaches 0.6 and LookAngry is configured (gain 1).
# The percept-only "face >= 0.95 for 2 s" rule is switched off in the shipped config.
name: drive_oversatisfied_anger
duration: 30
seed: 7
actors:
  - name: visitor
    type: face
    texture: lfw:7
    interpolation: smooth
    path:
      - {t: 0, pos: [2.2, -0.2, 0.47]}
      - {t: 2, pos: [2.2, -0.2, 0.47]}
      - {t: 8, pos: [0.42, 0.0, 0.47]}
      - {t: 30, pos: [0.42, 0.0, 0.47]}
expect:
  - {event: "t >= 0", name: start}
  - {event: "behavior.FollowFace.influence >= 1", name: follows}
  - {event: "drive.communication < 0", name: satisfied, after: follows}
  - {event: "drive.communication < -0.25", name: oversatisfied, after: satisfied}
  # no anger until the drive is oversatisfied
  - {range: emotion.anger, between: [start, oversatisfied], max: 0.0, name: calm_before}
  - {event: "emotion.anger > 0.05", name: getting_angry, after: oversatisfied}
  - {event: "emotion.anger >= 0.6", name: angry, after: getting_angry}
  - {event: "behavior.LookAngry.gain >= 1", name: looks_angry, after: angry}
  - {order: [follows, satisfied, oversatisfied, getting_angry, angry]}
