# A walk-up variant of the paper's example session (scenarios/example_session.yaml): another LFW
# face (lfw:12) waits, then walks up briskly (6 s) from the right while the sweep looks right,
# and stands close, at 0.7 m.
# The same Figure 6 events and shape expectations must hold.
name: walk_up_brisk
duration: 60
seed: 5
actors:
  - name: visitor
    type: face
    texture: lfw:12
    interpolation: smooth
    path:
      - {t: 0, pos: [2.9, -1.0, 0.47]}
      - {t: 5.5, pos: [2.9, -1.0, 0.47]}
      - {t: 11.5, pos: [0.7, 0.0, 0.47]}
      - {t: 60, pos: [0.7, 0.0, 0.47]}
expect:
  # t0: the visitor starts to walk up; it stays within LookAround's sweep, so its face is seen
  # while it approaches and FollowFace's vote (= face strength) rises with it
  - {event: "truth.visitor.distance < 2.92", name: t0_walks_up}
  # the rise is looked at from 2.5 m on: beyond that a face this small is found only in single
  # ticks, at scales that may be wrong (docs/perception.md)
  - {event: "truth.visitor.distance < 2.5", name: in_range, after: t0_walks_up}
  - {event: "behavior.FollowFace.weight > 0.25", name: ff_rising, after: in_range}
  # t1: FollowFace outweighs LookAround and wins; its influence goes to 1
  - {event: "behavior.FollowFace.weight > behavior.LookAround.weight", name: t1, after: t0_walks_up}
  - {event: "behavior.FollowFace.influence >= 1", name: t1_influence, after: t0_walks_up}
  # ... its weight rose over the seconds before t1 and crossed LookAround's without a jump > 0.2
  - {range: behavior.FollowFace.weight, between: [ff_rising, t1], trend: rising, min_change: 0.15, slack: 0.2, max_step: 0.2, name: t1_weight_rises}
  # joy goes to 1 as FollowFace's influence rises, and Smile's gain follows
  - {event: "emotion.joy >= 1", name: joy_1, after: t1_influence}
  - {event: "behavior.Smile.gain >= 1", name: smile_1, after: joy_1}
  # t2: the communication drive falls after t1 and crosses 0 (lower threshold) ...
  - {event: "drive.communication < 0", name: t2, after: t1}
  - {range: drive.communication, between: [t1, t2], trend: falling, min_change: 0.05, slack: 0.002, name: t2_drive_falls}
  # ... and FollowFace's gain falls steadily from there, until LookAround wins at t3 (weight
  # highest again) while the face is still seen
  - {event: "behavior.FollowFace.gain < 1", name: t2_gain_falls, after: t2}
  - {event: "behavior.LookAround.weight > behavior.FollowFace.weight", name: t3, after: t2_gain_falls}
  - {range: behavior.FollowFace.gain, between: [t2_gain_falls, t3], trend: falling, min_change: 0.2, name: t3_gain_falls_steadily}
  - {range: percept.face.strength, between: [t3, t3], min: 0.3, name: t3_face_still_seen}
  # t4: the drive rises after t3 and crosses 0 (upper threshold); FollowFace's gain rises
  - {event: "drive.communication > 0", name: t4, after: t3}
  # (slack: one tick's fall at t3 itself, 0.0032: the drive follows the previous tick's influence)
  - {range: drive.communication, between: [t3, t4], trend: rising, min_change: 0.1, slack: 0.004, name: t4_drive_rises}
  - {event: "behavior.FollowFace.gain > 0.05", name: t4_gain_rises, after: t4}
  # t5: FollowFace wins again: MEXI looks at the person again, and joy is set again
  - {event: "behavior.FollowFace.weight > behavior.LookAround.weight", name: t5, after: t4}
  - {range: behavior.FollowFace.gain, between: [t4_gain_rises, t5], trend: rising, min_change: 0.2, name: t5_gain_rises_steadily}
  - {event: "emotion.joy >= 1", name: joy_2, after: t5}
  - {order: [t0_walks_up, t1, t2, t3, t4, t5]}
  - {order: [t1, t2_gain_falls, t3, t4_gain_rises, t5]}
