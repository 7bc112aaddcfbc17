# Someone waves MEXI's favourite toy (a green and a magenta ball joined) in front of it,
# left and right, while a single green ball (not the toy) lies further back. MEXI sees the
# toy through its eyes and follows it with its head.
name: toy_wave
duration: 12
seed: 1
actors:
  - name: toy
    type: toy
    interpolation: smooth
    path:
      - {t: 0,  pos: [0.7, 0.0, 0.45]}
      - {t: 3,  pos: [0.7, 0.3, 0.5]}
      - {t: 6,  pos: [0.7, -0.3, 0.4]}
      - {t: 9,  pos: [0.7, 0.3, 0.5]}
      - {t: 12, pos: [0.7, 0.0, 0.45]}
  - name: green_ball
    type: ball
    color: [0.1, 0.75, 0.2]
    path:
      - {t: 0, pos: [1.8, 0.5, 0.45]}
expect:
  - {event: "percept.toy.strength > 0.3", name: toy_seen, within: [0, 1]}
  - {event: "behavior.FollowToy.influence >= 1", name: follows_toy}
  - {event: "servo.neck_pan.position > 0.15", name: head_left, after: follows_toy}
  - {event: "servo.neck_pan.position < -0.15", name: head_right, after: head_left}
  - {order: [toy_seen, head_left, head_right]}
  - {range: truth.toy.distance, min: 0.5, max: 0.75}
  # the toy satisfies the playing drive, and MEXI is joyful about it
  - {event: "drive.playing < 0", name: play_satisfied, after: follows_toy}
  - {event: "emotion.joy >= 0.9", name: joy_of_play, within: [0, 3]}
