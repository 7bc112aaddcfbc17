# MEXI_SANITIZE (set by the preset asan, docs/reliability.md): the build runs under ASan + UBSan;
# every test executable (and the `mexi` the integration tests start) gets the test-only shim
# tests/test_utils/keep_libraries_loaded.cc, so that LeakSanitizer can name the GL libraries
# that Mesa loads with dlopen() and would unload before the leak check at exit
option(MEXI_SANITIZE "Sanitizer build: link the LeakSanitizer shim into the test executables" OFF)
# the sanitizer job leaves out the end-to-end tests (label e2e, docs/reliability.md): with this ON
# the sanitizer build defines them too, for a developer who wants one under ASan
option(MEXI_SANITIZE_E2E "Sanitizer build: also the end-to-end tests (label e2e)" OFF)
# build time (docs/performance.md#ci-time-step-by-step): each test executable as a unity build
option(MEXI_UNITY_TESTS "Build each test executable from one or two unity sources" ON)

# mexi_keep_libraries_loaded(TARGET): links the shim into an executable (MEXI_SANITIZE only)
function(mexi_keep_libraries_loaded target)
  if(MEXI_SANITIZE)
    set(shim ${PROJECT_SOURCE_DIR}/tests/test_utils/keep_libraries_loaded.cc)
    target_sources(${target} PRIVATE ${shim})
    # its own translation unit: it must not see the test's headers
    set_source_files_properties(${shim} TARGET_DIRECTORY ${target} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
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

# mexi_add_test(NAME SOURCES... DEPS ... [LABELS ...] [NO_UNITY files...] [RUN_SERIAL] [E2E] [MEXI]
# [TIMEOUT s]): one gtest executable per component, a unity build (NO_UNITY: files that compile
# on their own, whose file-local names clash with another file's); RUN_SERIAL for real-time tests
# that must not share the machine with others; MEXI for tests that start `mexi` (built first);
# E2E (label e2e) for end-to-end runs whose project code other tests also run, which the
# sanitizer build leaves out; TIMEOUT for each of its tests (seconds) where the default is too short
function(mexi_add_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL;E2E;MEXI" "TIMEOUT" "SOURCES;DEPS;LABELS;NO_UNITY" ${ARGN})
  if(ARG_E2E AND MEXI_SANITIZE AND NOT MEXI_SANITIZE_E2E)
    return()
  endif()
  if(ARG_E2E)
    list(APPEND ARG_LABELS e2e)
  endif()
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
  if(MEXI_UNITY_TESTS)
    # gtest, gmock and the project's headers parsed once for up to 8 test files, not once each
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    if(ARG_NO_UNITY)
      set_source_files_properties(${ARG_NO_UNITY} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock mexi_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              MEXI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  mexi_keep_libraries_loaded(${name})
  if(ARG_MEXI)
    add_dependencies(${name} mexi)
  endif()
  set(properties RUN_SERIAL FALSE)
  if(ARG_RUN_SERIAL)
    set(properties RUN_SERIAL TRUE)
  endif()
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ${properties})
  # the labels from a file read after the discovered tests': through PROPERTIES a second label
  # was taken for a property name and lost (perception_scene_test had `perception` only)
  if(ARG_LABELS)
    set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${label_file} "foreach(test IN LISTS ${name}_TESTS)\n"
                             "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${ARG_LABELS}\")\n"
                             "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
  endif()
endfunction()
