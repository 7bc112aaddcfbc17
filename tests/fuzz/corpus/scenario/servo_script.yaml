duration: 1
servo_script:
  - {t: 0.5, targets: {neck_pan: 0.3, bogus: 1}, velocity: -1, leds: [1,2,3]}
