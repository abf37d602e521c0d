# The `vernacopter` program: one file per subcommand under vernacopter/, each registering itself.
file(GLOB vernacopter_tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vernacopter/*.cpp)
add_executable(vernacopter_cli ${vernacopter_tool_sources})
# One translation unit (the solver and planner compiled once, not once per subcommand): each
# file keeps its names in a namespace of its own (<command>_command).
set_target_properties(vernacopter_cli PROPERTIES OUTPUT_NAME vernacopter UNITY_BUILD ON
                                                 UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(vernacopter_cli PRIVATE vernacopter::json vernacopter_warnings)
# Under the sanitizers it stays at the preset's -O1: -O0 builds it in a third of the CPU time
# (clang 14, ASan+UBSan: 83 s against 251 s), but its planner then ran into the 10 s wall-clock
# limits of the smoke tests' solves on a loaded machine (status "limit" instead of a plan).
# Scenario names resolve against the installed share dir, then the source tree's.
target_compile_definitions(vernacopter_cli PRIVATE
  VERNACOPTER_INSTALL_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/vernacopter"
  VERNACOPTER_SOURCE_SHARE_DIR="${VERNACOPTER_SHARE_DIR}")
if(VERNACOPTER_INSTALL)
  install(TARGETS vernacopter_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
