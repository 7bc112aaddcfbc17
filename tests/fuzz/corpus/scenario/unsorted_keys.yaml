duration: 2
actors:
  - {name: b, type: ball, path: [{t: 1, pos: [1,0,0.5]}, {t: 0.5, pos: [2,0,0.5]}]}
