# A parent project that pulls vernacopter in with add_subdirectory (as FetchContent does):
#   cmake -S tests/subdirectory -B <dir> -DVERNACOPTER_SOURCE=<this repository>
# run.cmake drives it from CTest (test "subdirectory_consumer"): it builds and runs the program
# and checks that installing the parent installs nothing of vernacopter's (VERNACOPTER_INSTALL
# is off when vernacopter is not the top-level project), and no tests, tools or examples of
# vernacopter's are built.
cmake_minimum_required(VERSION 3.20)
project(vernacopter_subdirectory_consumer LANGUAGES CXX)

add_subdirectory(${VERNACOPTER_SOURCE} vernacopter)
foreach(target test_stl vernacopter_cli example_treasure_hunt)
  if(TARGET ${target})
    message(FATAL_ERROR "vernacopter built its own ${target} inside a parent project")
  endif()
endforeach()

add_executable(parent parent.cxx)
target_link_libraries(parent PRIVATE vernacopter::vernacopter)
install(TARGETS parent RUNTIME DESTINATION bin)
