# A loud bang on MEXI's left, then one on its right (loudness 4 at 1 m: a bang, not a voice):
# the head turns towards each.
name: loud_noise
duration: 10
seed: 1
sounds:
  - {t: 2, pos: [0.5, 2.0, 0.5], loudness: 4.0, duration: 1.5}
  - {t: 6, pos: [0.5, -2.0, 0.5], loudness: 4.0, duration: 1.5}
expect:
  - {event: "percept.noise.strength > 0.2", name: heard_left, within: [2, 3]}
  - {event: "percept.noise.azimuth > 0.3", name: sound_left, within: [2, 3.5]}
  - {event: "behavior.TurnToSound.influence >= 1", name: turns, within: [2, 3.5]}
  - {event: "servo.neck_pan.position > 0.4", name: head_left, within: [2, 4]}
  - {event: "percept.noise.azimuth < -0.3", name: sound_right, within: [6, 7.5]}
  - {event: "servo.neck_pan.position < -0.4", name: head_right, within: [6, 8]}
  - {order: [head_left, head_right]}
