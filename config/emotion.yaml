# Emotion Engine (SPEC §6, paper §5): emotions, drives, and the rules that connect them to
# percepts and to the behaviours of config/behavior.yaml (by name). Rates are per second of
# simulated time; strengths: emotions [0, 1], drives [-1, 1] (0 = homeostasis).
# Documented in docs/model-tower.md.

# Evaluation: a behaviour dominates the actions performed when its influence I[b] is
# >= competitive_influence (competitive behaviours, i.e. 1) or >= cooperative_influence
dominance:
  competitive_influence: 1.0
  cooperative_influence: 0.5

emotions:
  # behaviors: shown by them; at/above threshold their gains are set to gain_on, below it
  # they fall at gain_fall_per_s. Once one of them dominates, the emotion decays at
  # decay_per_s (+ base_decay_per_s, always on) until it reaches 0 or is set again.
  - {name: joy,     initial: 0.0, threshold: 1.0, gain_on: 1.0, gain_fall_per_s: 0.25, decay_per_s: 0.1,  base_decay_per_s: 0.0,  behaviors: [Smile]}
  - {name: anger,   initial: 0.0, threshold: 0.6, gain_on: 1.0, gain_fall_per_s: 0.25, decay_per_s: 0.1,  base_decay_per_s: 0.01, behaviors: [LookAngry]}
  - {name: sadness, initial: 0.0, threshold: 0.6, gain_on: 1.0, gain_fall_per_s: 0.25, decay_per_s: 0.05, base_decay_per_s: 0.0,  behaviors: [LookSad]}
  - {name: disgust, initial: 0.0, threshold: 0.5, gain_on: 1.0, gain_fall_per_s: 0.25, decay_per_s: 0.2,  base_decay_per_s: 0.01, behaviors: [LookDisgusted, AvoidTux]}

drives:
  # strength += (excitation_per_s - satisfaction_per_s while a satisfied_by behaviour
  # dominates) * dt. At/above upper_threshold the satisfiers' gains rise at gain_rise_per_s,
  # at/below lower_threshold they fall at gain_fall_per_s. priority 1 wins conflicts.
  - name: communication
    initial: 0.0
    excitation_per_s: 0.02
    upper_threshold: 0.0
    lower_threshold: 0.0
    satisfaction_per_s: 0.1
    gain_rise_per_s: 0.1
    gain_fall_per_s: 0.1
    priority: 1
    satisfied_by: [FollowFace]
  - name: playing
    initial: 0.0
    excitation_per_s: 0.02
    upper_threshold: 0.0
    lower_threshold: 0.0
    satisfaction_per_s: 0.1
    gain_rise_per_s: 0.1
    gain_fall_per_s: 0.1
    priority: 2
    satisfied_by: [FollowToy]

# the exploratory drive behind LookAround: constant gain (paper §6); drive.exploration
# reads 1 while no homeostatic drive is being satisfied, else 0
exploration:
  name: exploration
  behaviors: [LookAround]
  gain: 1.0

stimuli:
  # on: dominance_start (a behaviour starts to dominate; set_to only), percept / percept_absent
  # (strongest percept of a type with strength >= min_strength and, if given,
  # distance_m <= max_distance_m), drive_above / drive_below (drive >= / <= level).
  # The condition must have held after_s seconds; then rate_per_s applies while it holds, or
  # set_to once when it starts to. dominance_start fires only when the behaviour had not
  # dominated for rearm_s (so a dropped frame of the face is not a new encounter).
  - {emotion: joy,     on: dominance_start, behavior: FollowFace, rearm_s: 2.0, set_to: 1.0}
  - {emotion: joy,     on: dominance_start, behavior: FollowToy,  rearm_s: 2.0, set_to: 1.0}
  - {emotion: disgust, on: percept, percept: tux,  min_strength: 0.2,  after_s: 0.5,  rate_per_s: 0.5}
  - {emotion: anger,   on: percept, percept: face, min_strength: 0.95, after_s: 2.0,  rate_per_s: 0.6}
  - {emotion: sadness, on: percept_absent, percept: face, min_strength: 0.05, after_s: 30.0, rate_per_s: 0.04}

interdependencies:
  # d(to)/dt += rate_per_s * strength(from): negative inhibits, positive enforces
  - {from: joy,     to: sadness, rate_per_s: -0.5}
  - {from: joy,     to: anger,   rate_per_s: -0.3}
  - {from: anger,   to: disgust, rate_per_s: 0.1}
  - {from: sadness, to: joy,     rate_per_s: -0.1}
