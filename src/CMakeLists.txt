# one library per tower; dependencies point one way:
# common <- sim, hardware, perception <- behavior, emotion <- app
foreach(dir common scenario sim hardware perception behavior emotion speech viewer app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
