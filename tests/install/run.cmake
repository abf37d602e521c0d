# Install check, run as `cmake -DSOURCE_DIR=... -DWORK_DIR=... [-DGENERATOR=...]
# [-DCXX_COMPILER=...] -P run.cmake`: configures, builds and installs the library from
# SOURCE_DIR into WORK_DIR/prefix (tests, tools, examples and benchmarks off, so it is quick),
# then configures, builds and runs the consumer project in this folder against that prefix.
foreach(var SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run.cmake: -D${var}=... is required")
  endif()
endforeach()
set(generator_args)
if(DEFINED GENERATOR)
  set(generator_args -G "${GENERATOR}")
endif()
set(compiler_args)
if(DEFINED CXX_COMPILER)
  set(compiler_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()

function(step what)
  message(STATUS "install check: ${what}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install check: ${what} failed (${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
step("configure the library" ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/library"
     ${generator_args} ${compiler_args} -DCMAKE_BUILD_TYPE=Release
     "-DCMAKE_INSTALL_PREFIX=${prefix}" -DVERNACOPTER_BUILD_TESTS=OFF
     -DVERNACOPTER_BUILD_TOOLS=OFF -DVERNACOPTER_BUILD_EXAMPLES=OFF
     -DVERNACOPTER_BUILD_BENCHMARKS=OFF -DVERNACOPTER_PYTHON=OFF)
# (The Python module's install is checked by tests/python/test_installed.py, from the build
# that already compiled it.)
step("build the library" ${CMAKE_COMMAND} --build "${WORK_DIR}/library")
step("install the library" ${CMAKE_COMMAND} --install "${WORK_DIR}/library")
step("configure the consumer" ${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}"
     -B "${WORK_DIR}/consumer" ${generator_args} ${compiler_args} -DCMAKE_BUILD_TYPE=Debug
     "-DCMAKE_PREFIX_PATH=${prefix}" "-DEXPECTED_PREFIX=${prefix}")
step("build the consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
step("run the consumer" "${WORK_DIR}/consumer/consumer")
step("run the JSON consumer" "${WORK_DIR}/consumer/consumer_json" "${prefix}/share/vernacopter/scenarios")

# Every library a header includes must be one its target declares: the core headers may use
# the standard library, Eigen and Boost; the *_json.hpp headers, io/json.hpp and exports/ add nlohmann/json; agent/ (and eval/,
# which reads and writes its records) adds nlohmann/json and libcurl. Anything else would compile here only because it happens to sit
# in /usr/include.
file(GLOB_RECURSE installed_headers RELATIVE "${prefix}/include" "${prefix}/include/vernacopter/*.hpp")
foreach(header IN LISTS installed_headers)
  set(allowed "Eigen|boost")
  if(header MATCHES "^vernacopter/([a-z]+/[a-z_]+_json\\.hpp|io/json\\.hpp|exports/)")
    set(allowed "Eigen|boost|nlohmann")
  elseif(header MATCHES "^vernacopter/(agent|eval)/")
    set(allowed "Eigen|boost|nlohmann|curl")
  endif()
  file(STRINGS "${prefix}/include/${header}" includes REGEX "^#include <[^>]+/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include <([^/>]+)/.*" "\\1" top "${line}")
    if(NOT top MATCHES "^(vernacopter|${allowed})$")
      message(FATAL_ERROR "install check: ${header} includes <${top}/...>, which its target does not declare")
    endif()
  endforeach()
endforeach()
list(LENGTH installed_headers count)
message(STATUS "install check: the includes of ${count} installed headers are declared")
