mexi_add_library(mexi_emotion
  SOURCES
    emotion_engine.cc
    emotion_params.cc
    model_tower.cc
  DEPS mexi_behavior mexi_common yaml-cpp fmt::fmt)
