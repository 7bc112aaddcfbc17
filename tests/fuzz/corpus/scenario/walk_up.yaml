# A person (the astronaut photograph from Debian's python3-skimage) walks up to MEXI from
# 3 m away and stays in front of it; a second visitor (an LFW face) passes by later.
name: walk_up
duration: 20
seed: 1
actors:
  - name: visitor
    type: face
    texture: photo:astronaut
    interpolation: smooth
    path:
      - {t: 0,  pos: [3.0, 0.6, 0.47]}
      - {t: 10, pos: [0.8, 0.0, 0.47]}
      - {t: 20, pos: [0.8, 0.0, 0.47]}
  - name: passer
    type: face
    texture: lfw:7
    path:
      - {t: 0,  pos: [2.0, 3.0, 0.5]}
      - {t: 12, pos: [2.0, 3.0, 0.5]}
      - {t: 20, pos: [2.0, -3.0, 0.5]}
expect:
  - {event: "truth.visitor.visible >= 1", name: visitor_seen, within: [0, 1]}
  - {event: "truth.visitor.distance < 1.0", name: visitor_close, after: visitor_seen}
  - {range: truth.visitor.distance, min: 0.6, max: 3.2}
  - {event: "truth.passer.visible >= 1", name: passer_seen, after: visitor_close}
  - {order: [visitor_seen, visitor_close, passer_seen]}
