# tests mirror the source tree: tests/<component>/<file>_test.cc, one executable per component
foreach(dir common scenario sim hardware perception behavior emotion speech viewer loop rig outputs run reports evaluation
            cli firmware_sim integration cluster fuzz soak layering python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# the sanitizer build's LeakSanitizer shim (cmake/mexi_helpers.cmake) also goes into the `mexi`
# that the integration and app tests start as a child process (it inherits ASAN_OPTIONS)
if(TARGET mexi)
  mexi_keep_libraries_loaded(mexi)
endif()
