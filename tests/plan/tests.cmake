# `vernacopter solve`: a plan, an infeasible spec, bad specs and scenarios.
if(VERNACOPTER_BUILD_TOOLS)
  add_test(NAME tool_solve_reach_avoid_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=satisfied
                   -DARGS=solve|--scenario|reach_avoid|--first-plan|--json|-
                   -DSTDIN=${specs}/reach_avoid_gpt4o.txt -P ${check_cli})
  add_test(NAME tool_solve_infeasible
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=solve|--scenario|reach_avoid|F[0,35] inside(obstacle1) & G[0,35] outside(obstacle1)"
                   "-DEXPECT_STDOUT=status: infeasible.*cannot all hold together.*F\\[0,35\\] inside\\(obstacle1\\)"
                   -P ${check_cli})
  add_test(NAME tool_solve_invalid_caret
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=solve|--scenario|reach_avoid|F[0,35] inside(goall)"
                   "-DEXPECT_STDOUT=status: invalid_spec\nline 1, column 16: unknown object 'goall'.*did you mean 'goal'\\?\n  F\\[0,35\\] inside\\(goall\\)\n                 \\^\n"
                   -P ${check_cli})
  add_test(NAME tool_solve_invalid_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_STATUS=invalid_spec
                   -DJSON_LINE=1 -DJSON_COLUMN=23
                   "-DARGS=solve|--scenario|reach_avoid|--json|F[0,35] inside(goal) &"
                   -P ${check_cli})
  add_test(NAME tool_solve_unknown_scenario
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DARGS=solve|--scenario|nowhere|F[0,3] x >= 1"
                   "-DEXPECT_STDERR=unknown scenario 'nowhere'" -P ${check_cli})
  set_tests_properties(tool_solve_reach_avoid_json tool_solve_infeasible tool_solve_invalid_caret
                       tool_solve_invalid_json tool_solve_unknown_scenario
                       PROPERTIES LABELS "tool;plan")
endif()

# Issue 14 (hardening), hostile but plausible input: each test failed before its fix (the commit
# messages say how). Hangs are capped by TIMEOUT.
if(VERNACOPTER_BUILD_TOOLS)
  # A robustness weight whose scale breaks the arithmetic is refused up front (it hung).
  add_test(NAME tool_solve_robustness_weight_out_of_range
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=--robustness-weight must be between 0 and 1e15"
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit|2|--robustness-weight|1e308|F[0,35] inside(goal)"
                   -P ${check_cli})
  # Time limits that overflow std::chrono mean no limit (they meant "stop at once").
  add_test(NAME tool_solve_huge_time_limit
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=satisfied
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit|1e10|--first-plan|--json|F[0,35] inside(goal)"
                   -P ${check_cli})
  # A spec that holds only with robustness 0 (the start is at z = 0.5, x = -3.5) is not
  # "infeasible": the planner's margin is retried at 0.
  add_test(NAME tool_solve_zero_margin_z
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=satisfied
                   "-DARGS=solve|--scenario|reach_avoid|--first-plan|--json|F[0,35] inside(goal) & G[0,35] outside(obstacle1) & G[0,35] z >= 0.5"
                   -P ${check_cli})
  add_test(NAME tool_solve_zero_margin_x
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DEXPECT_STDOUT=status: satisfied\n.*satisfiable only with zero margin"
                   "-DARGS=solve|--scenario|reach_avoid|--first-plan|--quiet|F[0,35] inside(goal) & G[0,35] x >= -3.5"
                   -P ${check_cli})
  # Nested temporal operators are refused past the encoding budget (55 s and 7.6 GB before).
  string(REPEAT "F[0,1] G[0,1] " 10 nested)
  add_test(NAME tool_solve_encoding_budget
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_STATUS=invalid_spec
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit|5|--json|${nested}inside(goal)"
                   -P ${check_cli})
  set(until_chain "z >= 0")
  foreach(i RANGE 19)  # 20 levels: 2^20 binaries (16 levels, 65535 binaries, fit the budget)
    set(until_chain "z >= 0 U[0,1] (${until_chain})")
  endforeach()
  add_test(NAME tool_solve_encoding_budget_until
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DEXPECT_STDOUT=status: invalid_spec\n.*encoding needs more than 1000000 rows and columns"
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit|5|${until_chain}" -P ${check_cli})
  add_test(NAME tool_solve_empty_time_limit
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=--time-limit needs a number, got ''"
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit=|F[0,3] x >= 1" -P ${check_cli})
  add_test(NAME tool_solve_json_unknown_option
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DJSON_STATUS=error
                   "-DARGS=solve|--json|--bogus|--scenario|reach_avoid|F[0,3] x >= 1" -P ${check_cli})
  add_test(NAME tool_solve_json_warns_empty_inside
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_STATUS=infeasible
                   "-DEXPECT_STDOUT=\"warnings\":\\[\\{\"column\":10,\"line\":1,\"message\":\"'inside\\(goal, tolerance=0\\.6\\)' can never hold: the box is 1 m wide in x"
                   "-DEXPECT_STDERR=warning: line 1, column 10: 'inside\\(goal, tolerance=0\\.6\\)' can never hold"
                   "-DARGS=solve|--scenario|reach_avoid|--json|--time-limit|10|F[0, 35] inside(goal, tolerance=0.6)"
                   -P ${check_cli})
  set_tests_properties(tool_solve_robustness_weight_out_of_range tool_solve_huge_time_limit
                       tool_solve_zero_margin_z tool_solve_zero_margin_x tool_solve_encoding_budget
                       tool_solve_encoding_budget_until tool_solve_empty_time_limit
                       tool_solve_json_unknown_option tool_solve_json_warns_empty_inside
                       PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
endif()


# Issue 28: the ranked relaxations of a command without a plan (solve, plan one-shot, the
# conversation with a scripted person).
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  foreach(group relax_solve relax_plan relax_conversation relax_proof)
    add_test(NAME tool_${group}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plan/relax_cli.py
                     --tool $<TARGET_FILE:vernacopter_cli> --group ${group})
    set_tests_properties(tool_${group} PROPERTIES LABELS "tool;plan" TIMEOUT 300)
  endforeach()
endif()
