# perception measured against ground truth: scenes, the face protocol, annotated photographs
mexi_add_library(mexi_evaluation
  SOURCES bench_passes.cc face_protocol_summary.cc perceive_media.cc perception_eval.cc photo_eval.cc scene_scores.cc
  DEPS mexi_rig mexi_outputs nlohmann_json::nlohmann_json)
