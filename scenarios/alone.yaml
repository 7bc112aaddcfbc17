# Nobody comes: after a long time without anyone MEXI grows sad and shows it.
name: alone
duration: 50
seed: 1
actors:
  - name: orange
    type: ball
    path:
      - {t: 0, pos: [0.9, -0.4, 0.3]}
expect:
  - {range: percept.face.strength, max: 0.0}
  - {event: "emotion.sadness > 0.1", name: getting_sad, within: [28, 50]}
  - {event: "emotion.sadness >= 0.6", name: sad, after: getting_sad}
  - {event: "behavior.LookSad.gain >= 1", name: looks_sad, after: sad}
  - {event: "servo.mouth_upper_left.position < -0.1", name: mouth_down, after: looks_sad}
