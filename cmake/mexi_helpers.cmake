# MEXI_SANITIZE (set by the preset asan, docs/reliability.md): the build runs under ASan + UBSan;
# every test executable (and the `mexi` the integration tests start) gets the test-only shim
# tests/test_utils/keep_libraries_loaded.cc, so that LeakSanitizer can name the GL libraries
# that Mesa loads with dlopen() and would unload before the leak check at exit
option(MEXI_SANITIZE "Sanitizer build: link the LeakSanitizer shim into the test executables" OFF)

# mexi_keep_libraries_loaded(TARGET): links the shim into an executable (MEXI_SANITIZE only)
function(mexi_keep_libraries_loaded target)
  if(MEXI_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_utils/keep_libraries_loaded.cc)
    # exported, so that it also interposes for libraries dlopen()ed later (their references
    # to dlclose bind to the first definition in the global scope: the executable's)
    target_link_options(${target} PRIVATE "LINKER:--export-dynamic-symbol=dlclose")
  endif()
endfunction()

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
  mexi_keep_libraries_loaded(${name})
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
