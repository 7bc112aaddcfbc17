# every shipped scenario runs headless and must meet its own expectations (exit 0)
file(GLOB MEXI_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${MEXI_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.${name}
           COMMAND mexi run ${scenario} --quiet --out ${PROJECT_BINARY_DIR}/scenario_runs/${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.${name} PROPERTIES LABELS "scenario" TIMEOUT 600)
endforeach()

# the closed loop works with the mock backend too (commands mirrored into states)
foreach(name example_session toy_wave)
  add_test(NAME scenario.${name}.mock
           COMMAND mexi run ${PROJECT_SOURCE_DIR}/scenarios/${name}.yaml --backend mock --quiet
                   --out ${PROJECT_BINARY_DIR}/scenario_runs/${name}_mock
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.${name}.mock PROPERTIES LABELS "scenario" TIMEOUT 600)
endforeach()

# the whole loop over a real serial line: `mexi firmware --pty` in its own process
# (real time: it runs alone, so that other tests' load does not add latency on the line)
mexi_add_test(integration_test
  SOURCES serial_e2e_test.cc
  DEPS mexi_app
  LABELS integration
  RUN_SERIAL)
add_dependencies(integration_test mexi)

# faults on the serial link (docs/protocol.md): the firmware on a pty behind a FaultyLink, the
# serial bus at the loop's rhythm; real time, so alone on the machine like the test above
mexi_add_test(serial_fault_test
  SOURCES serial_fault_test.cc
  DEPS mexi_hardware
  LABELS integration
  RUN_SERIAL)
