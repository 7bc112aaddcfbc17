# mexi bench --scenario: 1 drawn face in front of the head for 60 s, for the scaling
# table of docs/performance.md (rtf_full against the number of actors). Rows of four at
# 1.0, 1.5, 2.0 and 2.5 m, spread across the eyes' view; each sways 0.2 m sideways, 10 s a period
# (neighbours in opposite phase), so that the scene and the percepts keep changing. Written from
# that rule; actors_1 is the first actor of actors_16, actors_4 its first row.
name: actors_1
duration: 60
seed: 1
actors:
  - name: alice
    type: face
    texture: "drawn:alice"
    path:
      - {t: 0, pos: [1.00, -0.550, 0.47]}
      - {t: 5, pos: [1.00, -0.350, 0.47]}
      - {t: 10, pos: [1.00, -0.550, 0.47]}
      - {t: 15, pos: [1.00, -0.350, 0.47]}
      - {t: 20, pos: [1.00, -0.550, 0.47]}
      - {t: 25, pos: [1.00, -0.350, 0.47]}
      - {t: 30, pos: [1.00, -0.550, 0.47]}
      - {t: 35, pos: [1.00, -0.350, 0.47]}
      - {t: 40, pos: [1.00, -0.550, 0.47]}
      - {t: 45, pos: [1.00, -0.350, 0.47]}
      - {t: 50, pos: [1.00, -0.550, 0.47]}
      - {t: 55, pos: [1.00, -0.350, 0.47]}
      - {t: 60, pos: [1.00, -0.550, 0.47]}
