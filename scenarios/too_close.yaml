# A visitor comes very close and stays there, right in MEXI's face: MEXI gets angry.
name: too_close
duration: 40
seed: 1
actors:
  - name: visitor
    type: face
    texture: lfw:21
    interpolation: smooth
    path:
      - {t: 0, pos: [2.0, 0.2, 0.47]}
      - {t: 6, pos: [0.42, 0.0, 0.47]}
      - {t: 40, pos: [0.42, 0.0, 0.47]}
expect:
  - {event: "percept.face.strength >= 0.95", name: very_close}
  - {event: "emotion.anger >= 0.6", name: angry, after: very_close}
  - {event: "behavior.LookAngry.gain >= 1", name: looks_angry, after: angry}
