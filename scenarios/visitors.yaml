# A minute at an exhibition: three visitors (the astronaut photograph, an LFW face and a drawn
# face) come up to MEXI one after another, Tux wanders by, an orange ball lies on the table.
name: visitors
duration: 60
seed: 3
actors:
  - name: astronaut
    type: face
    texture: photo:astronaut
    interpolation: smooth
    path:
      - {t: 0,  pos: [2.8, 1.2, 0.47]}
      - {t: 8,  pos: [0.9, 0.15, 0.47]}
      - {t: 16, pos: [0.9, 0.15, 0.47]}
      - {t: 22, pos: [2.5, 2.8, 0.47]}
  - name: lfw_visitor
    type: face
    texture: lfw:12
    interpolation: smooth
    path:
      - {t: 0,  pos: [3.5, -3.0, 0.5]}
      - {t: 18, pos: [3.5, -3.0, 0.5]}
      - {t: 28, pos: [1.0, -0.2, 0.5]}
      - {t: 38, pos: [1.2, 0.1, 0.5]}
      - {t: 44, pos: [3.5, -3.0, 0.5]}
  - name: drawn_visitor
    type: face
    texture: drawn:carla
    interpolation: smooth
    path:
      - {t: 0,  pos: [3.0, 3.5, 0.45]}
      - {t: 40, pos: [3.0, 3.5, 0.45]}
      - {t: 50, pos: [0.7, 0.0, 0.45]}
      - {t: 60, pos: [0.8, -0.1, 0.45]}
  - name: tux
    type: tux
    path:
      - {t: 0,  pos: [2.0, -3.5, 0.42]}
      - {t: 30, pos: [2.0, -3.5, 0.42]}
      - {t: 45, pos: [2.0, 3.5, 0.42]}
  - name: orange
    type: ball
    path:
      - {t: 0, pos: [0.8, -0.4, 0.3]}
expect:
  - {event: "truth.astronaut.distance < 1.0", name: astronaut_arrives}
  - {event: "truth.lfw_visitor.distance < 1.2", name: lfw_arrives, after: astronaut_arrives}
  - {event: "truth.tux.visible >= 1", name: tux_seen, after: lfw_arrives}
  - {event: "truth.drawn_visitor.distance < 1.0", name: drawn_arrives, after: tux_seen}
  - {order: [astronaut_arrives, lfw_arrives, tux_seen, drawn_arrives]}
