# Someone waves MEXI's favourite toy (a green and a magenta ball joined) in front of it,
# left and right, while a single green ball (not the toy) lies further back.
name: toy_wave
duration: 12
seed: 1
actors:
  - name: toy
    type: toy
    interpolation: smooth
    path:
      - {t: 0,  pos: [0.7, 0.0, 0.45]}
      - {t: 2,  pos: [0.7, 0.25, 0.5]}
      - {t: 4,  pos: [0.7, -0.25, 0.4]}
      - {t: 6,  pos: [0.7, 0.25, 0.5]}
      - {t: 8,  pos: [0.7, -0.25, 0.4]}
      - {t: 10, pos: [0.7, 0.0, 0.45]}
  - name: green_ball
    type: ball
    color: [0.1, 0.75, 0.2]
    path:
      - {t: 0, pos: [1.8, 0.5, 0.45]}
expect:
  - {event: "truth.toy.visible >= 1", name: toy_seen, within: [0, 0.2]}
  - {event: "truth.toy.azimuth > 0.25", name: toy_left}
  - {event: "truth.toy.azimuth < -0.25", name: toy_right, after: toy_left}
  - {order: [toy_seen, toy_left, toy_right]}
  - {range: truth.toy.distance, min: 0.55, max: 0.7}
