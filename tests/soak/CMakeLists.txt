# one simulated hour through the whole loop; its own label, not in every CI run
mexi_add_test(soak_test
  SOURCES soak_test.cc
  DEPS nlohmann_json::nlohmann_json fmt::fmt
  LABELS soak
  TIMEOUT 5400
  MEXI E2E)
