# A run that fails on purpose (the cluster test): nobody is in the scene, yet a face is expected.
name: fails
duration: 2
seed: 1
expect:
  - {event: "percept.face.strength > 0.5", name: a_face_nobody_brought, within: [0, 2]}
