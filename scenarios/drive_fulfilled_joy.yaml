# Emotions from drives (paper §5.1), 3 of 3: fulfilled -> joy. A visitor walks up and stands at
# 1.2 m. Joy is set to 1 when FollowFace starts to satisfy the communication drive (the paper's
# §6 rule) and then decays while Smile shows it; when the drive is brought back to homeostasis
# (just below 0, config/emotion.yaml, the drive_below rule) joy is set to 1 again.
name: drive_fulfilled_joy
duration: 30
seed: 8
actors:
  - name: visitor
    type: face
    texture: photo:astronaut
    interpolation: smooth
    path:
      - {t: 0, pos: [3.0, 0.2, 0.47]}
      - {t: 2, pos: [3.0, 0.2, 0.47]}
      - {t: 10, pos: [1.2, 0.0, 0.47]}
      - {t: 30, pos: [1.2, 0.0, 0.47]}
expect:
  - {event: "behavior.FollowFace.influence >= 1", name: t1}
  - {event: "emotion.joy >= 1", name: joy_greets, after: t1}
  - {event: "emotion.joy < 0.9", name: joy_decays, after: joy_greets}
  - {event: "drive.communication < 0", name: fulfilled, after: t1}
  - {event: "emotion.joy >= 1", name: joy_fulfilled, after: joy_decays}
  - {event: "behavior.LookAround.weight > behavior.FollowFace.weight", name: t3, after: fulfilled}
  # the second joy comes from the fulfilment, not from a new encounter (that would be after t3)
  - {order: [t1, joy_decays, fulfilled, joy_fulfilled, t3]}
  - {event: "behavior.Smile.gain >= 1", name: smiles, after: joy_fulfilled}
