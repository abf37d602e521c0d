# The `vernacopter` program: one file per subcommand under vernacopter/, each registering itself.
file(GLOB vernacopter_tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vernacopter/*.cpp)
add_executable(vernacopter_cli ${vernacopter_tool_sources})
# One translation unit (the solver and planner compiled once, not once per subcommand): each
# file keeps its names in a namespace of its own (<command>_command).
set_target_properties(vernacopter_cli PROPERTIES OUTPUT_NAME vernacopter UNITY_BUILD ON
                                                 UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(vernacopter_cli PRIVATE vernacopter::json vernacopter_warnings)
# Under the sanitizers the tool builds at -O0: there it runs only the smoke set of short runs
# (the long end-to-end scripts use the gcc build's tool; tests/CMakeLists.txt), and ASan's
# instrumentation at -O1 made its one translation unit the longest compile of the build.
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  target_compile_options(vernacopter_cli PRIVATE -O0)
endif()
# Scenario names resolve against the installed share dir, then the source tree's.
target_compile_definitions(vernacopter_cli PRIVATE
  VERNACOPTER_INSTALL_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/vernacopter"
  VERNACOPTER_SOURCE_SHARE_DIR="${VERNACOPTER_SHARE_DIR}")
if(VERNACOPTER_INSTALL)
  install(TARGETS vernacopter_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
