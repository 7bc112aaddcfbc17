# Speech: the voice of each emotion, how the mouth follows the audio, and what MEXI says in which
# situation. Format and choices: docs/speech-and-viewer.md.
enabled: true
language: en            # espeak-ng voice for every emotion unless an emotion sets its own

# per emotion: pitch and range 0..100 (50 = normal), rate_wpm 80..450 (175 = normal),
# volume 0..200; mouth_upper_rad / mouth_lower_rad: how far a fully open mouth lifts the upper
# and drops the lower lip corners (rad, 0..0.6)
emotions:
  neutral: {pitch: 50, range: 50, rate_wpm: 165, volume: 100, mouth_upper_rad: 0.10, mouth_lower_rad: 0.28}
  joy:     {pitch: 72, range: 85, rate_wpm: 190, volume: 110, mouth_upper_rad: 0.16, mouth_lower_rad: 0.34}
  sadness: {pitch: 28, range: 15, rate_wpm: 115, volume: 80,  mouth_upper_rad: 0.04, mouth_lower_rad: 0.18}
  anger:   {pitch: 40, range: 65, rate_wpm: 200, volume: 130, mouth_upper_rad: 0.08, mouth_lower_rad: 0.36}
  disgust: {pitch: 35, range: 35, rate_wpm: 145, volume: 100, mouth_upper_rad: 0.14, mouth_lower_rad: 0.12}

# the mouth envelope: per tick RMS (fraction of full scale) -> opening 0..1
mouth:
  period_s: 0.04        # one loop tick at 25 Hz
  full_open_rms: 0.12   # this loud opens the mouth fully
  gate_rms: 0.005       # quieter than this is silence (mouth closes)
  attack_s: 0.02        # opens within about one tick
  release_s: 0.06       # closes over two to three ticks

# what MEXI says: the Speak behaviour (config/behavior.yaml, `says:`) fires a trigger by name
# when its situation begins; texts are said in turn; a trigger is not repeated within
# cooldown_s, and nothing is said while MEXI is still speaking
utterances:
  - trigger: greet_face          # a face appears after a while without one
    emotion: joy
    texts: ["Hello there!", "Oh, hi! Nice to see you!", "Hello! Come closer."]
    cooldown_s: 20
  - trigger: alone               # alone for a long time
    emotion: sadness
    texts: ["Is anybody there?", "I am so lonely."]
    cooldown_s: 30
  - trigger: face_too_close      # a face right in front of the eyes
    emotion: anger
    texts: ["Hey! Too close!", "Step back, please!"]
    cooldown_s: 10
  - trigger: tux                 # the penguin
    emotion: disgust
    texts: ["Yuck, a penguin.", "Take that penguin away."]
    cooldown_s: 15
  - trigger: toy                 # the favourite toy
    emotion: joy
    texts: ["My toy! Let's play!", "Yay, my favourite toy!"]
    cooldown_s: 15
  - trigger: loud_noise          # a sudden loud sound
    emotion: anger
    texts: ["Whoa! What was that?", "Hey, not so loud!"]
    cooldown_s: 8
