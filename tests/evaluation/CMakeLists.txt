# the evaluations and the bench's passes as functions: what the commands print and judge
mexi_add_test(evaluation_test
  SOURCES face_protocol_summary_test.cc bench_passes_test.cc perceive_media_test.cc
  DEPS mexi_evaluation)
