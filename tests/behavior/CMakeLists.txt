mexi_add_test(behavior_test
  SOURCES
    accumulator_test.cc
    bad_values_test.cc
    behavior_system_test.cc
    behaviors/avoid_tux_test.cc
    behaviors/expression_behavior_test.cc
    behaviors/look_around_test.cc
    behaviors/speak_test.cc
    behaviors/tracking_behavior_test.cc
    vote_channel_test.cc
  DEPS mexi_behavior)
