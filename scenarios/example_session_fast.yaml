# A variant of the paper's example session (scenarios/example_session.yaml): the astronaut hurries up (4 s) and stands close, at 0.65 m.
# The same Figure 6 events must happen in the same order.
name: example_session_fast
duration: 60
seed: 2
actors:
  - name: visitor
    type: face
    texture: photo:astronaut
    interpolation: smooth
    path:
      - {t: 0,  pos: [3.0, -0.4, 0.47]}
      - {t: 4,  pos: [3.0, -0.4, 0.47]}
      - {t: 8,  pos: [0.65, 0.0, 0.47]}
      - {t: 60, pos: [0.65, 0.0, 0.47]}
expect:
  - {event: "truth.visitor.distance < 3.4", name: t0_walks_up}
  # t1: FollowFace outweighs LookAround and wins; its influence goes to 1
  - {event: "behavior.FollowFace.weight > behavior.LookAround.weight", name: t1, after: t0_walks_up}
  - {event: "behavior.FollowFace.influence >= 1", name: t1_influence, after: t0_walks_up}
  # joy goes to 1 as FollowFace's influence rises, and Smile's gain follows
  - {event: "emotion.joy >= 1", name: joy_1, after: t1_influence}
  - {event: "behavior.Smile.gain >= 1", name: smile_1, after: joy_1}
  # t2: the communication drive, falling while FollowFace dominates, goes below 0 ...
  - {event: "drive.communication < 0", name: t2, after: t1}
  # ... and FollowFace's gain starts falling
  - {event: "behavior.FollowFace.gain < 0.95", name: t2_gain_falls, after: t2}
  # t3: LookAround's weight is the highest again: MEXI looks around
  - {event: "behavior.LookAround.weight > behavior.FollowFace.weight", name: t3, after: t2_gain_falls}
  # t4: the drive rises above 0 again and FollowFace's gain rises
  - {event: "drive.communication > 0", name: t4, after: t3}
  - {event: "behavior.FollowFace.gain > 0.1", name: t4_gain_rises, after: t4}
  # t5: FollowFace wins again: MEXI looks at the person again, and joy is set again
  - {event: "behavior.FollowFace.weight > behavior.LookAround.weight", name: t5, after: t4}
  - {event: "emotion.joy >= 1", name: joy_2, after: t5}
  - {order: [t0_walks_up, t1, t2, t3, t4, t5]}
  - {order: [t1, t2_gain_falls, t3, t4_gain_rises, t5]}
