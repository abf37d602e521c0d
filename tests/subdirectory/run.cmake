# Subdirectory check, run as `cmake -DSOURCE_DIR=... -DWORK_DIR=... [-DGENERATOR=...]
# [-DCXX_COMPILER=...] -P run.cmake`: configures, builds, runs and installs the parent project
# in this folder, then checks that the install holds the parent's program and nothing of
# vernacopter's.
foreach(var SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run.cmake: -D${var}=... is required")
  endif()
endforeach()
set(extra)
if(DEFINED GENERATOR)
  list(APPEND extra -G "${GENERATOR}")
endif()
if(DEFINED CXX_COMPILER)
  list(APPEND extra "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()

function(step what)
  message(STATUS "subdirectory check: ${what}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "subdirectory check: ${what} failed (${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
step("configure the parent" ${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}" -B "${WORK_DIR}/build"
     ${extra} -DCMAKE_BUILD_TYPE=Debug "-DVERNACOPTER_SOURCE=${SOURCE_DIR}"
     "-DCMAKE_INSTALL_PREFIX=${prefix}")
step("build the parent" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
step("run the parent" "${WORK_DIR}/build/parent")
step("install the parent" ${CMAKE_COMMAND} --install "${WORK_DIR}/build")
if(NOT EXISTS "${prefix}/bin/parent")
  message(FATAL_ERROR "subdirectory check: the parent's own program was not installed")
endif()
foreach(path include/vernacopter share/vernacopter lib/cmake/vernacopter bin/vernacopter)
  if(EXISTS "${prefix}/${path}")
    message(FATAL_ERROR "subdirectory check: ${path} was installed by a parent project")
  endif()
endforeach()
message(STATUS "subdirectory check: built, ran, and installed nothing of vernacopter's")
