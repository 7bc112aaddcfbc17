# Google Benchmark micro-benchmarks: built, never run as timed tests
file(GLOB MEXI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
if(MEXI_BENCH_SOURCES)
  add_executable(mexi_micro_bench ${MEXI_BENCH_SOURCES})
  target_link_libraries(mexi_micro_bench PRIVATE benchmark::benchmark benchmark::benchmark_main mexi_warnings)
  foreach(lib mexi_firmware mexi_perception mexi_behavior mexi_emotion mexi_sim)
    if(TARGET ${lib})
      target_link_libraries(mexi_micro_bench PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(mexi_micro_bench PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# where the eyes' render time goes (docs/performance.md): a diagnostic, not a test
if(TARGET mexi_sim)
  add_executable(mexi_render_probe render_probe.cc)
  target_link_libraries(mexi_render_probe PRIVATE mexi_sim mexi_scenario mexi_warnings)
  target_compile_definitions(mexi_render_probe PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
