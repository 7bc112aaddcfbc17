# A scripted tour of every servo and the eyebrow LEDs: the head shows what it can move.
# No actors; the expectations check that each servo reaches its scripted targets.
name: servo_tour
duration: 12
seed: 1
servo_script:
  - {t: 0.0, targets: {neck_pan: 0.6}, velocity: 2.0}
  - {t: 1.0, targets: {neck_pan: -0.6}, velocity: 2.0}
  - {t: 2.0, targets: {neck_pan: 0.0, neck_tilt: 0.3}, velocity: 2.0}
  - {t: 3.0, targets: {neck_tilt: -0.3, neck_draw: 0.25}, velocity: 1.5}
  - {t: 4.0, targets: {neck_tilt: 0.0, neck_draw: 0.0}, velocity: 1.5}
  - {t: 4.5, targets: {eye_left_pan: 0.5, eye_right_pan: 0.5}}
  - {t: 5.0, targets: {eye_left_pan: -0.5, eye_right_pan: -0.5}}
  - {t: 5.5, targets: {eye_left_pan: 0, eye_right_pan: 0, eye_left_tilt: 0.4, eye_right_tilt: 0.4}}
  - {t: 6.0, targets: {eye_left_tilt: 0, eye_right_tilt: 0}}
  - {t: 6.5, targets: {ear_left_tilt: 0.7, ear_right_tilt: 0.7}, velocity: 3.0}
  - {t: 7.5, targets: {ear_left_tilt: -0.5, ear_right_tilt: -0.5, ear_left_turn: 0.4, ear_right_turn: 0.4}, velocity: 3.0}
  - {t: 8.5, targets: {ear_left_tilt: 0, ear_right_tilt: 0, ear_left_turn: 0, ear_right_turn: 0}, velocity: 3.0}
  # a smile (all lip corners up), then sad (all down), then an open mouth
  - {t: 9.0, targets: {mouth_upper_left: 0.4, mouth_upper_right: 0.4, mouth_lower_left: 0.4, mouth_lower_right: 0.4}, leds: [255, 255, 255, 255, 255, 255, 255, 255]}
  - {t: 10.0, targets: {mouth_upper_left: -0.4, mouth_upper_right: -0.4, mouth_lower_left: -0.4, mouth_lower_right: -0.4}, leds: [255, 255, 0, 0, 255, 255, 0, 0]}
  - {t: 11.0, targets: {mouth_upper_left: 0.3, mouth_upper_right: 0.3, mouth_lower_left: -0.3, mouth_lower_right: -0.3}, leds: [0, 0, 0, 0, 0, 0, 0, 0]}
expect:
  - {event: "servo.neck_pan.position > 0.55", name: neck_left, within: [0, 1]}
  - {event: "servo.neck_pan.position < -0.55", name: neck_right, after: neck_left}
  - {event: "servo.neck_draw.position > 0.2", name: lean_forward}
  - {event: "servo.eye_left_pan.position > 0.45", name: eyes_left}
  - {event: "servo.eye_right_pan.position < -0.45", name: eyes_right, after: eyes_left}
  - {event: "servo.ear_left_tilt.position > 0.6", name: ears_droop}
  - {event: "servo.mouth_upper_right.position > 0.35", name: smile}
  - {event: "servo.mouth_lower_left.position < -0.35", name: sad_mouth, after: smile}
  - {event: "led.brow_left_0.level >= 255", name: brows_on}
  - {order: [neck_left, neck_right, lean_forward, eyes_left, eyes_right, ears_droop, smile, sad_mouth]}
  - {range: servo.neck_pan.position, min: -1.0, max: 1.0}
