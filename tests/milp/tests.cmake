# `vernacopter milp`: exit codes, the JSON answer, the solution file, line-numbered errors.
if(VERNACOPTER_BUILD_TOOLS)
  add_test(NAME tool_milp_mps_optimal
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli>
                   -DFILE=${milp_data}/mixed.mps -DEXPECT_EXIT=0 -DEXPECT_STATUS=optimal
                   -DOBJECTIVE_MIN=11.9999 -DOBJECTIVE_MAX=12.0001
                   -DSOLUTION=${CMAKE_CURRENT_BINARY_DIR}/tool_milp_mixed.sol -P ${milp_cli_check})
  add_test(NAME tool_milp_lp_optimal
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli>
                   -DFILE=${milp_data}/knapsack.lp -DEXPECT_EXIT=0 -DEXPECT_STATUS=optimal
                   -DOBJECTIVE_MIN=20.9999 -DOBJECTIVE_MAX=21.0001 -P ${milp_cli_check})
  add_test(NAME tool_milp_infeasible
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli>
                   -DFILE=${milp_data}/infeasible.lp -DEXPECT_EXIT=1 -DEXPECT_STATUS=infeasible
                   -P ${milp_cli_check})
  add_test(NAME tool_milp_malformed
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli>
                   -DFILE=${milp_data}/malformed.lp -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=malformed\\.lp:4: expected a number after '>='"
                   -P ${milp_cli_check})
  set_tests_properties(tool_milp_mps_optimal tool_milp_lp_optimal tool_milp_infeasible
                       tool_milp_malformed PROPERTIES LABELS "tool;milp")
endif()

# Issue 14 (hardening), hostile but plausible input: each test failed before its fix (the commit
# messages say how). Hangs are capped by TIMEOUT.
if(VERNACOPTER_BUILD_TOOLS)
  add_test(NAME tool_milp_huge_time_limit
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=optimal
                   "-DARGS=milp|${milp_data}/knapsack.lp|--json|--time-limit|1e10" -P ${check_cli})
  # Models without columns are optimal with objective 0 (they were "error").
  add_test(NAME tool_milp_empty_lp
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/empty.lp -DEXPECT_EXIT=0
                   -DEXPECT_STATUS=optimal -DOBJECTIVE_MIN=0 -DOBJECTIVE_MAX=0 -P ${milp_cli_check})
  add_test(NAME tool_milp_empty_columns_mps
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/empty_columns.mps -DEXPECT_EXIT=0
                   -DEXPECT_STATUS=optimal -DOBJECTIVE_MIN=0 -DOBJECTIVE_MAX=0 -P ${milp_cli_check})
  # Non-finite and out-of-range coefficients are refused by the readers, with the line.
  add_test(NAME tool_milp_objective_out_of_range
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/objective_out_of_range.lp
                   -DEXPECT_EXIT=2 "-DEXPECT_STDERR=objective_out_of_range\\.lp:3: coefficient of 'x' -1e\\+308 is out of range"
                   -P ${milp_cli_check})
  add_test(NAME tool_milp_infinite_coefficient
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/infinite_coefficient.mps
                   -DEXPECT_EXIT=2 "-DEXPECT_STDERR=infinite_coefficient\\.mps:7: column 'x', row 'c1': coefficient inf is out of range"
                   -P ${milp_cli_check})
  # A solution file that cannot be written is an error (exit 0 before, nothing written).
  add_test(NAME tool_milp_solution_write_fails
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=cannot write '/dev/full'"
                   "-DARGS=milp|${milp_data}/knapsack.lp|--solution|/dev/full" -P ${check_cli})
  add_test(NAME tool_milp_directory
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=a_directory\\.mps: is a directory, not a model file"
                   "-DARGS=milp|${hardening_dir}/a_directory.mps" -P ${check_cli})
  # Messages that said something else than what happened.
  add_test(NAME tool_milp_gap_message
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=^vernacopter milp: --gap must be >= 0, got '-1'\n$"
                   "-DARGS=milp|${milp_data}/knapsack.lp|--gap|-1" -P ${check_cli})
  add_test(NAME tool_milp_json_unreadable
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DJSON_STATUS=error
                   "-DARGS=milp|${hardening_dir}/a_directory.mps|--json" -P ${check_cli})
  add_test(NAME tool_milp_infeasible_names_the_row
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_STATUS=infeasible
                   "-DEXPECT_STDOUT=row 'odd' \\(bounds \\[1, 1\\]\\) has only column 'x' left, and no value of 'x' in its bounds \\[0, 10\\], integral,"
                   "-DARGS=milp|${milp_data}/infeasible.lp|--json" -P ${check_cli})
  add_test(NAME tool_milp_warns_unclosed_intorg
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/unclosed_intorg.mps -DEXPECT_EXIT=0
                   -DEXPECT_STATUS=optimal -DOBJECTIVE_MIN=3 -DOBJECTIVE_MAX=3
                   "-DEXPECT_STDERR=vernacopter milp: [^\n]*unclosed_intorg\\.mps:10: warning: the 'MARKER' 'INTORG' here is never closed by 'INTEND' before line 13; 2 columns after it are read as integer"
                   -P ${milp_cli_check})
  set_tests_properties(tool_milp_huge_time_limit tool_milp_empty_lp tool_milp_empty_columns_mps
                       tool_milp_objective_out_of_range tool_milp_infinite_coefficient
                       tool_milp_solution_write_fails tool_milp_directory tool_milp_gap_message
                       tool_milp_json_unreadable tool_milp_infeasible_names_the_row
                       tool_milp_warns_unclosed_intorg
                       PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
endif()

