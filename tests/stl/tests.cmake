# `vernacopter check`: the spec parser through the tool (the parser's fuzz run is in
# tests/fuzz/tests.cmake).
if(VERNACOPTER_BUILD_TOOLS)
  add_test(NAME tool_check_valid
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=check|--scenario|reach_avoid|F[0,35] inside(goal) & G[0,35] outside(obstacle1)"
                   "-DEXPECT_STDOUT=^F\\[0,35\\] inside\\(goal\\) & G\\[0,35\\] outside\\(obstacle1\\)\nhorizon: 35 steps"
                   -P ${check_cli})
  add_test(NAME tool_check_invalid_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_OK=false -DJSON_LINE=1
                   -DJSON_COLUMN=36 "-DJSON_MESSAGE=unknown object 'goal_region'.*did you mean 'goal'"
                   "-DARGS=check|--scenario|reach_avoid|--json|STL_formulas.inside_cuboid(objects[\"goal_region\"]).eventually(0, 35)"
                   -P ${check_cli})
  add_test(NAME tool_check_invalid_caret
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=check|--scenario|reach_avoid|F[0,35] inside(goal) &|G[0,40] outside(wall)"
                   "-DEXPECT_STDOUT=error: line 1, column 28: the time 40 is beyond the horizon of 35 steps.*\n  F\\[0,35\\] inside\\(goal\\) & G\\[0,40\\] outside\\(wall\\)\n                             \\^\n"
                   -P ${check_cli})
  add_test(NAME tool_check_reply
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_OK=true -DJSON_HORIZON=100
                   "-DARGS=check|--scenario|treasure_hunt|--json|--reply|${replies}/th_conversation_until.txt"
                   -P ${check_cli})
  add_test(NAME tool_check_reply_stdin_seconds
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DSTDIN=${replies}/var_seconds_math.txt
                   "-DARGS=check|--scenario|${PROJECT_SOURCE_DIR}/share/scenarios/reach_avoid.json|--seconds|--reply|-"
                   "-DEXPECT_STDOUT=^F\\[0,35\\] inside\\(goal\\) & G\\[0,35\\] \\(outside\\(obstacle1\\)"
                   -P ${check_cli})
  add_test(NAME tool_check_reply_without_spec
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_OK=false -DJSON_LINE=0
                   "-DARGS=check|--scenario|treasure_hunt|--json|--reply|${replies}/th_conversation_unbracketed.txt"
                   -P ${check_cli})
  add_test(NAME tool_check_usage
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=--scenario is required"
                   "-DARGS=check|F[0,35] inside(goal)" -P ${check_cli})
  add_test(NAME tool_check_unknown_scenario
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=unknown scenario 'nowhere'; available: .* reach_avoid treasure_hunt "
                   "-DARGS=check|--scenario|nowhere|F[0,35] inside(goal)" -P ${check_cli})
  add_test(NAME tool_check_help
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DEXPECT_STDOUT=^usage: vernacopter check --scenario NAME_OR_FILE"
                   "-DARGS=check|--help" -P ${check_cli})
  add_test(NAME tool_check_installed
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/check_installed
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/stl/check_installed.cmake)
  set_tests_properties(tool_check_valid tool_check_invalid_json tool_check_invalid_caret
                       tool_check_reply tool_check_reply_stdin_seconds
                       tool_check_reply_without_spec tool_check_usage tool_check_unknown_scenario
                       tool_check_help tool_check_installed PROPERTIES LABELS "tool;stl")
endif()

# Issue 14 (hardening), hostile but plausible input: each test failed before its fix (the commit
# messages say how). Hangs are capped by TIMEOUT.
if(VERNACOPTER_BUILD_TOOLS)
  add_test(NAME tool_check_reply_too_large
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=big_reply\\.txt: the reply file is larger than the limit of 64 KiB"
                   "-DARGS=check|--scenario|reach_avoid|--reply|${hardening_dir}/big_reply.txt"
                   -P ${check_cli})
  add_test(NAME tool_check_stdin_too_large
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DSTDIN=${hardening_dir}/big_reply.txt
                   "-DEXPECT_STDERR=standard input is larger than the limit of 64 KiB"
                   "-DARGS=check|--scenario|reach_avoid|-" -P ${check_cli})
  add_test(NAME tool_check_scenario_too_large
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=the scenario file is larger than the limit of 1 MiB"
                   "-DARGS=check|--scenario|${hardening_dir}/big_scenario.json|F[0,3] x >= 1"
                   -P ${check_cli})
  add_test(NAME tool_check_scenario_directory
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=a_directory\\.json: is a directory, not a scenario file"
                   "-DARGS=check|--scenario|${hardening_dir}/a_directory.json|F[0,3] x >= 1"
                   -P ${check_cli})
  add_test(NAME tool_check_scenario_symlink_loop
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=loop\\.json: cannot open the scenario file: Too many levels of symbolic links"
                   "-DARGS=check|--scenario|${hardening_dir}/loop.json|F[0,3] x >= 1"
                   -P ${check_cli})
  add_test(NAME tool_check_reply_directory
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=a_directory\\.json: is a directory, not a reply file"
                   "-DARGS=check|--scenario|reach_avoid|--reply|${hardening_dir}/a_directory.json"
                   -P ${check_cli})
  add_test(NAME tool_check_json_usage_error
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DJSON_STATUS=error
                   "-DARGS=check|--json|F[0,3] x >= 1" -P ${check_cli})
  add_test(NAME tool_check_non_ascii_name
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DEXPECT_STDOUT=unknown object 'g' \\(the name stops at 'ö'"
                   "-DARGS=check|--scenario|reach_avoid|F[0,35] inside(göal)" -P ${check_cli})
  # Accepted, but said: a window end past the scenario, an inside() the tolerance empties, an
  # integer block that COLUMNS ends without INTEND (all three passed silently).
  add_test(NAME tool_check_warns_window_past_the_end
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DEXPECT_STDERR=^vernacopter check: warning: line 1, column 7: the end time 25\\.1s is past the scenario's end \\(25 s\\); the window ends at its last sample, step 35 \\(24\\.5 s\\)\n$"
                   "-DARGS=check|--scenario|reach_avoid|F[0s, 25.1s] inside(goal)" -P ${check_cli})
  add_test(NAME tool_check_no_warning_at_the_end
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 "-DEXPECT_STDERR=^$"
                   "-DARGS=check|--scenario|reach_avoid|F[0s, 25s] inside(goal)" -P ${check_cli})
  set_tests_properties(tool_check_reply_too_large tool_check_stdin_too_large
                       tool_check_scenario_too_large tool_check_scenario_directory
                       tool_check_scenario_symlink_loop tool_check_reply_directory
                       tool_check_json_usage_error tool_check_non_ascii_name
                       tool_check_warns_window_past_the_end tool_check_no_warning_at_the_end
                       PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
endif()

