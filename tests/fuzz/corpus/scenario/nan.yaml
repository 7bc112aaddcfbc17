duration: .nan
actors:
  - {name: b, type: ball, size: 1e308, path: [{t: 0, pos: [.inf, 0, 0.5]}]}
