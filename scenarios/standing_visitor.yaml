# A visitor (an LFW face) walks up and stands 0.9 m away, a little to the side, for 25 s, while a
# second one stands farther off to the other side: the flicker case of issue 13. With tracks the
# face percept holds while the visitor stands still (tests/perception/tracking_scene_test.cc
# counts its dropouts and the neck's reversals).
name: standing_visitor
duration: 30
seed: 3
actors:
  - name: visitor
    type: face
    texture: lfw:57
    interpolation: smooth
    path:
      - {t: 0, pos: [2.6, -0.8, 0.48]}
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
  # once it stands, the face percept holds: its strength stays above 0 after the first second
  - {range: percept.face.strength, min: 0.01, within: [7, 30]}
