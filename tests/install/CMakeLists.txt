# A separate project that uses an *installed* vernacopter, as a user would:
#   cmake -S tests/install -B <dir> -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build <dir>
# run.cmake drives it from CTest (test "install_consumer"). The source is consumer.cxx, not
# .cpp, so that the tests/ glob of one-file Boost suites leaves it alone.
cmake_minimum_required(VERSION 3.20)
project(vernacopter_install_consumer LANGUAGES CXX)

find_package(vernacopter 0.1 CONFIG REQUIRED COMPONENTS json)
message(STATUS "vernacopter found in ${vernacopter_DIR}")
if(DEFINED EXPECTED_PREFIX)
  # Guard against picking up a build tree or a system copy instead of the fresh install.
  file(REAL_PATH "${vernacopter_DIR}" found_dir)
  file(REAL_PATH "${EXPECTED_PREFIX}" expected_dir)
  string(FIND "${found_dir}" "${expected_dir}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "vernacopter_DIR ${found_dir} is not under ${expected_dir}")
  endif()
  if(NOT EXISTS "${expected_dir}/share/vernacopter/scenarios/reach_avoid.json")
    message(FATAL_ERROR "scenarios were not installed under ${expected_dir}/share/vernacopter")
  endif()
endif()

# The core target alone must be enough for the formulas, the solver and the planner.
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE vernacopter::vernacopter)
add_executable(consumer_json consumer_json.cxx)
target_link_libraries(consumer_json PRIVATE vernacopter::json)
