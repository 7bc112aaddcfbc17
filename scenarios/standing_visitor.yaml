# A visitor (an LFW face) walks up and stands 0.9 m away, a little to the side, for 25 s, while a
# second one stands farther off to the other side: the flicker case (docs/perception.md#tracks).
# With tracks the face percept holds while the visitor stands still, and the neck holds on it
# while FollowFace has it (tests/perception/tracking_scene_test.cc counts dropouts, reversals and
# velocity). The visitor comes from 5.5 m, beyond the 3 m a face is reported at, so that
# FollowFace takes the neck as the visitor arrives rather than while the face is still far off.
name: standing_visitor
duration: 30
seed: 3
actors:
  - name: visitor
    type: face
    texture: lfw:57
    interpolation: smooth
    path:
      - {t: 0, pos: [5.5, -1.6, 0.48]}
      - {t: 3.5, pos: [3.3, -0.95, 0.48]}
      - {t: 5, pos: [1.0, -0.25, 0.48]}
      - {t: 30, pos: [1.0, -0.25, 0.48]}
  - name: bystander
    type: face
    texture: lfw:12
    path:
      - {t: 0, pos: [1.6, 0.9, 0.5]}
      - {t: 30, pos: [1.6, 0.9, 0.5]}
expect:
  - {event: "truth.visitor.distance < 1.0", name: visitor_close}
  - {event: "behavior.FollowFace.weight > behavior.LookAround.weight", name: follows, within: [0, 8]}
  # FollowFace takes the neck once the visitor stands (t = 5 s), and keeps it until its gain has fallen
  # (the communication drive satisfied, Figure 6's t3); the face percept holds all that while
  - {event: "behavior.FollowFace.influence >= 1", name: holds, within: [5, 7]}
  - {event: "behavior.LookAround.weight > behavior.FollowFace.weight", name: looks_away, after: holds}
  - {range: percept.face.strength, min: 0.01, between: [holds, looks_away]}
