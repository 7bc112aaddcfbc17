duration: 1
expect:
  - {event: 'servo.neck_pan.position > 0.1', name: e, within: [0, 1]}
  - {order: [e, f]}
  - {range: t, min: 0, max: 2}
