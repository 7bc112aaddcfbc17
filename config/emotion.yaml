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
  # Each rule is a behaviour of the Evaluation component (docs/model-tower.md): a rate rule
  # votes rate_per_s * dt on its emotion's strength while it holds (gain scales it), a set rule
  # votes competitively for set_to once when it starts to hold.
  # on: dominance_start (a behaviour starts to dominate; set_to only), percept / percept_absent
  # (strongest percept of a type with strength >= min_strength and, if given,
  # distance_m <= max_distance_m), drive_above / drive_below (drive >= / <= level; with a
  # percept, only while that percept is present too).
  # The condition must have held after_s seconds; then rate_per_s applies while it holds, or
  # set_to once when it starts to. dominance_start fires only when the behaviour had not
  # dominated for rearm_s (so a dropped frame of the face is not a new encounter).
  # enabled: false keeps a rule checked but out of the engine.
  #
  # from the paper (§5.1, §6): joy is set when FollowFace (FollowToy) starts to satisfy its drive
  - {emotion: joy,     on: dominance_start, behavior: FollowFace, rearm_s: 2.0, set_to: 1.0}
  - {emotion: joy,     on: dominance_start, behavior: FollowToy,  rearm_s: 2.0, set_to: 1.0}
  # emotions from drives (paper §5.1: "by the drives (their fulfillment or oversatisfaction)"):
  # fulfilled: the drive brought back down to homeostasis (just below 0) -> joy
  - {emotion: joy,     on: drive_below, drive: communication, level: -0.01, set_to: 1.0}
  # unsatisfied: communication held at/above its upper threshold (0) for 30 s -> sadness
  - {emotion: sadness, on: drive_above, drive: communication, level: 0.0, after_s: 30.0, rate_per_s: 0.04}
  # oversatisfied: communication driven below -0.25 while a face is still forced on MEXI
  # (strength >= 0.95: right in front of the eyes) -> anger
  - {emotion: anger,   on: drive_below, drive: communication, level: -0.25, percept: face, min_strength: 0.95, rate_per_s: 0.6}
  # this project's additions (percept-only triggers the paper does not name); each can be
  # switched off with enabled: false
  - {emotion: disgust, on: percept, percept: tux,  min_strength: 0.2,  after_s: 0.5,  rate_per_s: 0.5}
  # superseded by the drive rules above, kept switchable for comparison
  - {emotion: anger,   on: percept, percept: face, min_strength: 0.95, after_s: 2.0,  rate_per_s: 0.6, enabled: false}
  - {emotion: sadness, on: percept_absent, percept: face, min_strength: 0.05, after_s: 30.0, rate_per_s: 0.04, enabled: false}

interdependencies:
  # d(to)/dt += rate_per_s * strength(from): negative inhibits, positive enforces
  - {from: joy,     to: sadness, rate_per_s: -0.5}
  - {from: joy,     to: anger,   rate_per_s: -0.3}
  - {from: anger,   to: disgust, rate_per_s: 0.1}
  - {from: sadness, to: joy,     rate_per_s: -0.1}
