# `mexi` as a user runs it: its subcommands, their messages and exit codes, the gallery, the
# sound; every test starts the built binary
mexi_add_test(cli_test
  SOURCES cli_test.cc gallery_test.cc sound_test.cc
  DEPS mexi_run opencv_videoio nlohmann_json::nlohmann_json
  MEXI)

# input faults through `mexi`: devices, a FIFO, a 50 MB file, caps, bad numbers, one line per
# error (docs/reliability.md#input-faults-and-what-each-does); the timeout ends a run that hangs
mexi_add_test(input_faults_test
  SOURCES input_faults_test.cc
  DEPS fmt::fmt
  TIMEOUT 60
  MEXI)
