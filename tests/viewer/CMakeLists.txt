# the viewer test starts its own Xvfb (and skips without one); the GL context tests need a
# process each, since a process keeps the first GL platform it loads
mexi_add_test(viewer_test
  SOURCES viewer_test.cc
  DEPS mexi_viewer mexi_sim
  LABELS viewer)
mexi_add_test(gl_context_test
  SOURCES gl_context_test.cc
  DEPS mexi_sim
  LABELS viewer)
mexi_add_test(egl_context_test
  SOURCES egl_context_test.cc
  DEPS mexi_sim
  LABELS viewer)
# `mexi run --viewer` from the command line, keys sent with xdotool
mexi_add_test(viewer_cli_test
  SOURCES viewer_cli_test.cc
  DEPS nlohmann_json::nlohmann_json
  LABELS viewer
  MEXI)
