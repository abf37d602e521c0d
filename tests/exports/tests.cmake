# `vernacopter export` (issue 30): plans for Crazyswarm2, setpoint followers, QGroundControl.
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME tool_export
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exports/export_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/export_cli)
  set_tests_properties(tool_export PROPERTIES LABELS "tool;exports" TIMEOUT 900)
endif()
