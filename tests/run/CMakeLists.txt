# runs of whole scenarios: the runner, the expectations, batches, the start-up's stages
mexi_add_test(run_test
  SOURCES expectations_test.cc runner_test.cc batch_test.cc startup_test.cc
  NO_UNITY batch_test.cc
  DEPS mexi_run opencv_videoio nlohmann_json::nlohmann_json
  MEXI)

# how runs end: signals mid-run, MuJoCo warnings, the limit check (each runs `mexi`)
mexi_add_test(run_endings_test
  SOURCES run_endings_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio
  LABELS integration
  MEXI)

# sound and mouth in step: the Speak behaviour's first mouth frame in the tick its sound starts
mexi_add_test(lip_sync_test
  SOURCES lip_sync_test.cc
  DEPS mexi_run nlohmann_json::nlohmann_json
  LABELS speech)

# faults a run must not hide: a full disk (RLIMIT_FSIZE), failed starts, stale outputs, a servo
# controller killed mid-run over a real pty (real time: alone on the machine)
mexi_add_test(run_faults_test
  SOURCES run_faults_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio opencv_imgproc
  LABELS integration
  RUN_SERIAL
  MEXI)
