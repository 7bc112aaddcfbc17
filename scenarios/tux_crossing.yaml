# Tux, the penguin MEXI dislikes, crosses its field of view from right to left at 1.2 m,
# with an orange ball (a skin-coloured distractor) lying on the table.
name: tux_crossing
duration: 12
seed: 1
actors:
  - name: tux
    type: tux
    path:
      - {t: 0,  pos: [1.2, -1.5, 0.42]}
      - {t: 12, pos: [1.2, 1.5, 0.42]}
  - name: orange
    type: ball
    color: [1.0, 0.5, 0.1]
    path:
      - {t: 0, pos: [0.9, -0.35, 0.3]}
expect:
  - {event: "truth.tux.visible >= 1", name: tux_enters}
  - {event: "truth.tux.azimuth > 0", name: tux_passes_centre, after: tux_enters}
  - {event: "truth.tux.visible < 1", name: tux_leaves, after: tux_passes_centre}
  - {order: [tux_enters, tux_passes_centre, tux_leaves]}
  - {range: truth.orange.distance, min: 0.8, max: 1.0}
  # MEXI dislikes Tux: disgust rises, and AvoidTux turns the head away
  - {event: "percept.tux.strength > 0.2", name: tux_perceived}
  - {event: "emotion.disgust >= 0.5", name: disgusted, after: tux_perceived}
  - {event: "behavior.AvoidTux.influence >= 1", name: avoids_tux, after: disgusted}
