mexi_add_library(mexi_behavior
  SOURCES
    accumulator.cc
    behavior_factory.cc
    behavior_system.cc
    behaviors/avoid_tux.cc
    behaviors/expression_behavior.cc
    behaviors/follow_face.cc
    behaviors/follow_toy.cc
    behaviors/look_around.cc
    behaviors/speak.cc
    behaviors/tracking_behavior.cc
    behaviors/turn_to_sound.cc
    vote_channel.cc
  DEPS mexi_common yaml-cpp fmt::fmt spdlog::spdlog)
