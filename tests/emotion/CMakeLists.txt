mexi_add_test(emotion_test
  SOURCES
    emotion_engine_test.cc
    emotion_params_test.cc
    model_tower_test.cc
  NO_UNITY emotion_engine_test.cc
  DEPS mexi_emotion mexi_behavior)
