# Behavior System (SPEC §5, paper §4.2): the motor behaviours, in listing order.
# The order is the accumulator's tie-break: on equal weights the behaviour listed first wins.
# Every entry: name (trace name), type (registered class, defaults to name), gain (initial
# g[b] in [0, 1]; the Emotion Engine sets it from then on, see config/emotion.yaml), and the
# behaviour's own keys. Angles in rad (0 = home, signs as in docs/model.md), speeds in rad/s.
# Documented in docs/model-tower.md.
# Hysteresis of the motor accumulator: a servo's winner keeps it until another behaviour's
# weight exceeds its own by more than this. 0 is the paper's rule (rank by weight alone), which
# Figure 6 needs: LookAround takes over the moment its weight is the highest. 0.05 damps a
# flickering face's hand-overs (docs/model-tower.md, "Hysteresis").
switch_margin: 0

behaviors:
  # exploration: constant vote 0.5 and gain 1.0 (paper §6); a deterministic sum of sines
  - name: LookAround
    gain: 1.0
    vote: 0.5
    mode: cooperative
    velocity_rad_s: 0.8
    motions:
      - {servos: [neck_pan], amplitude_rad: 0.6, period_s: 13.0, phase_rad: 0.0}
      - {servos: [neck_pan], amplitude_rad: 0.15, period_s: 4.7, phase_rad: 1.0}
      - {servos: [neck_tilt], amplitude_rad: 0.12, period_s: 9.0, phase_rad: 0.5}
      - {servos: [eye_left_pan, eye_right_pan], amplitude_rad: 0.3, period_s: 3.3, phase_rad: 0.0}
      - {servos: [eye_left_tilt, eye_right_tilt], amplitude_rad: 0.15, period_s: 5.1, phase_rad: 2.0}

  # vote = face strength (paper §6): competitive on neck pan/tilt and the four eye servos
  - name: FollowFace
    gain: 1.0
    mode: competitive
    vote_scale: 1.0
    min_strength: 0.0
    neck_pan_gain: 0.5
    neck_tilt_gain: 0.3
    eye_pan_gain: 1.0
    eye_tilt_gain: 1.0
    neck_velocity_rad_s: 1.5
    eye_velocity_rad_s: 3.0
    neck_pan_limit_rad: 1.0
    neck_tilt_limit_rad: 0.4
    eye_pan_limit_rad: 0.6
    eye_tilt_limit_rad: 0.5

  # vote = toy strength; satisfies the playing drive
  - name: FollowToy
    gain: 1.0
    mode: competitive
    vote_scale: 1.0
    min_strength: 0.0
    neck_pan_gain: 0.5
    neck_tilt_gain: 0.3
    eye_pan_gain: 1.0
    eye_tilt_gain: 1.0
    neck_velocity_rad_s: 1.5
    eye_velocity_rad_s: 3.0
    neck_pan_limit_rad: 1.0
    neck_tilt_limit_rad: 0.4
    eye_pan_limit_rad: 0.6
    eye_tilt_limit_rad: 0.5

  # vote = loudness; sound has only a left/right direction, so pan only
  - name: TurnToSound
    gain: 1.0
    mode: competitive
    vote_scale: 1.0
    min_strength: 0.2
    neck_pan_gain: 0.8
    neck_tilt_gain: 0.0
    eye_pan_gain: 1.0
    eye_tilt_gain: 0.0
    neck_velocity_rad_s: 2.5
    eye_velocity_rad_s: 4.0
    neck_pan_limit_rad: 1.0
    neck_tilt_limit_rad: 0.4
    eye_pan_limit_rad: 0.6
    eye_tilt_limit_rad: 0.5

  # turn away from Tux; its gain belongs to the emotion disgust (config/emotion.yaml)
  - name: AvoidTux
    gain: 0.0
    mode: competitive
    vote_scale: 1.0
    min_strength: 0.0
    away_rad: 0.9
    eye_avert_rad: 0.3
    neck_pan_limit_rad: 1.0
    eye_pan_limit_rad: 0.6
    neck_velocity_rad_s: 2.0
    eye_velocity_rad_s: 3.0

  # speech (paper §3: nominal values for the mechanics and the audio output): when a situation
  # under `says` begins, Speak says that utterance (its texts, voice and cooldown are in
  # config/speech.yaml) and, while the sound plays, votes competitively on the four mouth
  # servos for the lip pose that follows the audio. Listed before the expressions so that it
  # wins the mouth on equal weights. upper_vote < 1: an expression at full gain keeps the upper
  # corners (and with them its influence, so the Emotion Engine still sees it shown) while
  # the lower corners speak; with no full expression the whole mouth speaks. `when`: behavior_wins (its influence reaches 1),
  # emotion_above (level; default the emotion's threshold), percept (strength; default 0.5).
  # Behaviour and emotion situations are read from the previous tick's tower state.
  - name: Speak
    gain: 1.0
    mode: competitive
    vote: 1.0           # lower lip corners
    upper_vote: 0.8     # upper lip corners
    min_gap_s: 0.0      # between the starts of two utterances; 0: only "not while speaking"
    says:
      - {utterance: greet_face, when: {behavior_wins: FollowFace}}
      - {utterance: toy, when: {behavior_wins: FollowToy}}
      - {utterance: alone, when: {emotion_above: sadness}}
      - {utterance: face_too_close, when: {emotion_above: anger}}
      - {utterance: tux, when: {percept: tux, strength: 0.5}}
      - {utterance: loud_noise, when: {percept: noise, strength: 0.5}}

  # expressions: cooperative, so two active emotions blend by the weighted median.
  # pose: face servos voted with `vote`; posture: neck_tilt/neck_draw voted with the smaller
  # `posture_vote`, so FollowFace (competitive, weight = face strength) keeps the neck while
  # it is engaged and LookAround (0.5) outweighs them on neck_tilt. Nobody else drives
  # neck_draw, so the lean always comes from the expressions.
  # leds: 8 levels 0..255, left brow inner..outer then right brow inner..outer.
  - name: Smile
    gain: 0.0
    mode: cooperative
    vote: 1.0
    posture_vote: 0.3
    led_vote: 1.0
    velocity_rad_s: 1.2
    pose:
      mouth_upper_left: 0.35
      mouth_upper_right: 0.35
      mouth_lower_left: 0.45
      mouth_lower_right: 0.45
      ear_left_turn: 0.2
      ear_right_turn: 0.2
      ear_left_tilt: -0.3
      ear_right_tilt: -0.3
    posture:
      neck_tilt: 0.1
      neck_draw: 0.1
    leds: [40, 200, 255, 200, 40, 200, 255, 200]

  - name: LookSad
    gain: 0.0
    mode: cooperative
    vote: 1.0
    posture_vote: 0.3
    led_vote: 1.0
    velocity_rad_s: 0.5
    pose:
      mouth_upper_left: -0.35
      mouth_upper_right: -0.35
      mouth_lower_left: -0.5
      mouth_lower_right: -0.5
      ear_left_turn: -0.2
      ear_right_turn: -0.2
      ear_left_tilt: 0.7
      ear_right_tilt: 0.7
    posture:
      neck_tilt: -0.3
      neck_draw: -0.1
    leds: [255, 160, 60, 0, 255, 160, 60, 0]

  - name: LookAngry
    gain: 0.0
    mode: cooperative
    vote: 1.0
    posture_vote: 0.3
    led_vote: 1.0
    velocity_rad_s: 1.5
    pose:
      mouth_upper_left: -0.1
      mouth_upper_right: -0.1
      mouth_lower_left: -0.4
      mouth_lower_right: -0.4
      ear_left_turn: 0.4
      ear_right_turn: 0.4
      ear_left_tilt: -0.6
      ear_right_tilt: -0.6
    posture:
      neck_tilt: -0.15
      neck_draw: 0.25
    leds: [255, 255, 60, 0, 255, 255, 60, 0]

  - name: LookDisgusted
    gain: 0.0
    mode: cooperative
    vote: 1.0
    posture_vote: 0.3
    led_vote: 1.0
    velocity_rad_s: 1.0
    pose:
      mouth_upper_left: 0.25
      mouth_upper_right: -0.2
      mouth_lower_left: -0.3
      mouth_lower_right: -0.45
      ear_left_turn: -0.4
      ear_right_turn: -0.4
      ear_left_tilt: 0.3
      ear_right_tilt: 0.3
    posture:
      neck_tilt: 0.15
      neck_draw: -0.25
    leds: [200, 120, 0, 0, 0, 120, 200, 255]

  # the resting face: a low vote, so any active expression (vote 1) outweighs it
  - name: Neutral
    gain: 1.0
    mode: cooperative
    vote: 0.2
    posture_vote: 0.1
    led_vote: 0.2
    velocity_rad_s: 0.6
    pose:
      mouth_upper_left: 0.0
      mouth_upper_right: 0.0
      mouth_lower_left: -0.1
      mouth_lower_right: -0.1
      ear_left_turn: 0.0
      ear_right_turn: 0.0
      ear_left_tilt: 0.0
      ear_right_tilt: 0.0
    posture:
      neck_tilt: 0.0
      neck_draw: 0.0
    leds: [120, 120, 120, 120, 120, 120, 120, 120]
