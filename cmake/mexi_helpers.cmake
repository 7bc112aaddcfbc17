# warnings shared by every target of the project
add_library(mexi_warnings INTERFACE)
target_compile_options(mexi_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# mexi_add_library(NAME SOURCES... DEPS ...): one library per src/ folder, includes rooted at src/
function(mexi_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE mexi_warnings)
endfunction()

# mexi_add_test(NAME SOURCES... DEPS ... [LABELS ...] [RUN_SERIAL] [TIMEOUT s]): one gtest
# executable per component; RUN_SERIAL for real-time tests that must not share the machine with
# others; TIMEOUT for each of its tests (seconds) where the default is too short
function(mexi_add_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  # developer builds beside colleagues' half-written test folders can skip them (never in CI)
  if(MEXI_SKIP_INCOMPLETE_TESTS)
    foreach(src ${ARG_SOURCES})
      if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
        message(WARNING "skipping ${name}: ${src} does not exist yet")
        return()
      endif()
    endforeach()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock mexi_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              MEXI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(properties RUN_SERIAL FALSE)
  if(ARG_RUN_SERIAL)
    set(properties RUN_SERIAL TRUE)
  endif()
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ${properties})
endfunction()
