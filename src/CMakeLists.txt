# one library per folder, in the order they depend on each other (docs/architecture.md,
# "Libraries"; tests/layering checks every include against that table):
# common <- scenario, sim, hardware, perception <- behavior <- emotion; speech, viewer;
# the top floor: loop <- rig <- {run, evaluation} <- cli, outputs -> loop; reports -> common only
foreach(dir common scenario sim hardware perception behavior emotion speech viewer
            loop rig outputs run reports evaluation cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
