duration: 1
actors:
  - name: a
    type: robot
    path: []
