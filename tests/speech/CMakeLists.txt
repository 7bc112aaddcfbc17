mexi_add_test(speech_test
  SOURCES speech_synth_test.cc mouth_envelope_test.cc speech_track_test.cc speech_track_alloc_test.cc speech_config_test.cc speaker_test.cc
  DEPS mexi_speech
  LABELS speech)
