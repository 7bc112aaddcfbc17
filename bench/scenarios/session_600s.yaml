# mexi bench --scenario for the scaling table of docs/performance.md (rtf_full against
# scenario length: --seconds 10, 60 and 600 of this one scene). Ten minutes of the example
# session's scene: the astronaut photograph walks up from 3.6 m to 0.85 m (10 s), stays 30 s
# and walks back (10 s), then waits 10 s; ten times.
name: session_600s
duration: 600
seed: 1
actors:
  - name: visitor
    type: face
    texture: photo:astronaut
    interpolation: smooth
    path:
      - {t: 0, pos: [3.6, 0.5, 0.47]}
      - {t: 4, pos: [3.6, 0.5, 0.47]}
      - {t: 14, pos: [0.85, 0.0, 0.47]}
      - {t: 44, pos: [0.85, 0.0, 0.47]}
      - {t: 54, pos: [3.6, 0.5, 0.47]}
      - {t: 64, pos: [3.6, 0.5, 0.47]}
      - {t: 74, pos: [0.85, 0.0, 0.47]}
      - {t: 104, pos: [0.85, 0.0, 0.47]}
      - {t: 114, pos: [3.6, 0.5, 0.47]}
      - {t: 124, pos: [3.6, 0.5, 0.47]}
      - {t: 134, pos: [0.85, 0.0, 0.47]}
      - {t: 164, pos: [0.85, 0.0, 0.47]}
      - {t: 174, pos: [3.6, 0.5, 0.47]}
      - {t: 184, pos: [3.6, 0.5, 0.47]}
      - {t: 194, pos: [0.85, 0.0, 0.47]}
      - {t: 224, pos: [0.85, 0.0, 0.47]}
      - {t: 234, pos: [3.6, 0.5, 0.47]}
      - {t: 244, pos: [3.6, 0.5, 0.47]}
      - {t: 254, pos: [0.85, 0.0, 0.47]}
      - {t: 284, pos: [0.85, 0.0, 0.47]}
      - {t: 294, pos: [3.6, 0.5, 0.47]}
      - {t: 304, pos: [3.6, 0.5, 0.47]}
      - {t: 314, pos: [0.85, 0.0, 0.47]}
      - {t: 344, pos: [0.85, 0.0, 0.47]}
      - {t: 354, pos: [3.6, 0.5, 0.47]}
      - {t: 364, pos: [3.6, 0.5, 0.47]}
      - {t: 374, pos: [0.85, 0.0, 0.47]}
      - {t: 404, pos: [0.85, 0.0, 0.47]}
      - {t: 414, pos: [3.6, 0.5, 0.47]}
      - {t: 424, pos: [3.6, 0.5, 0.47]}
      - {t: 434, pos: [0.85, 0.0, 0.47]}
      - {t: 464, pos: [0.85, 0.0, 0.47]}
      - {t: 474, pos: [3.6, 0.5, 0.47]}
      - {t: 484, pos: [3.6, 0.5, 0.47]}
      - {t: 494, pos: [0.85, 0.0, 0.47]}
      - {t: 524, pos: [0.85, 0.0, 0.47]}
      - {t: 534, pos: [3.6, 0.5, 0.47]}
      - {t: 544, pos: [3.6, 0.5, 0.47]}
      - {t: 554, pos: [0.85, 0.0, 0.47]}
      - {t: 584, pos: [0.85, 0.0, 0.47]}
      - {t: 594, pos: [3.6, 0.5, 0.47]}
      - {t: 600, pos: [3.6, 0.5, 0.47]}
