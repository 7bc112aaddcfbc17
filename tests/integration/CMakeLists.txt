# every shipped scenario runs headless and must meet its own expectations (exit 0); under the
# sanitizers only two runs (docs/reliability.md): walk_up on the sim backend (faces: rendering,
# detection, tracking, FollowFace, the emotions) and toy_wave on the mock backend (the toy: colour
# segmentation, FollowToy); the others are label e2e like the other end-to-end tests (the same loop)
set(MEXI_SANITIZER_SCENARIOS scenario.walk_up scenario.toy_wave.mock)

# mexi_add_scenario_run(NAME YAML [ARGS...]): the ctest NAME runs `mexi run YAML ARGS`
function(mexi_add_scenario_run name yaml)
  set(labels scenario)
  if(NOT name IN_LIST MEXI_SANITIZER_SCENARIOS)
    list(APPEND labels e2e)
    if(MEXI_SANITIZE AND NOT MEXI_SANITIZE_E2E)
      return()
    endif()
  endif()
  string(REGEX REPLACE "^scenario\\.(.*)\\.mock$" "\\1_mock" folder ${name})
  string(REPLACE "scenario." "" folder ${folder})
  add_test(NAME ${name}
           COMMAND mexi run ${yaml} ${ARGN} --quiet --out ${PROJECT_BINARY_DIR}/scenario_runs/${folder}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
endfunction()

file(GLOB MEXI_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${MEXI_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  mexi_add_scenario_run(scenario.${name} ${scenario})
endforeach()

# the closed loop works with the mock backend too (commands mirrored into states)
foreach(name example_session toy_wave)
  mexi_add_scenario_run(scenario.${name}.mock ${PROJECT_SOURCE_DIR}/scenarios/${name}.yaml --backend mock)
endforeach()

# the whole loop over a real serial line: `mexi firmware --pty` in its own process
# (real time: it runs alone, so that other tests' load does not add latency on the line)
mexi_add_test(integration_test
  SOURCES serial_e2e_test.cc
  DEPS mexi_run
  LABELS integration
  RUN_SERIAL
  MEXI E2E)

# faults on the serial link (docs/protocol.md): the firmware on a pty behind a FaultyLink, the
# serial bus at the loop's rhythm; real time, so alone on the machine like the test above
mexi_add_test(serial_fault_test
  SOURCES serial_fault_test.cc
  DEPS mexi_hardware
  LABELS integration
  RUN_SERIAL
  E2E)
