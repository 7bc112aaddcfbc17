# speech: espeak-ng synthesis, the mouth envelope, the run's sound track (libsndfile) and muxing
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)

mexi_add_library(mexi_speech
  SOURCES speech_synth.cc speech_config.cc mouth_envelope.cc speech_track.cc subprocess.cc speaker.cc
  DEPS mexi_common PkgConfig::ESPEAK_NG PkgConfig::SNDFILE fmt::fmt yaml-cpp)
