# every shipped scenario runs headless and must meet its own expectations (exit 0)
file(GLOB MEXI_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${MEXI_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.${name}
           COMMAND mexi run ${scenario} --quiet --out ${PROJECT_BINARY_DIR}/scenario_runs/${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.${name} PROPERTIES LABELS "scenario" TIMEOUT 600)
endforeach()
