# ---- install check (issue "STL core") -------------------------------------------------------
# Installs the library from this source tree into a scratch prefix and builds and runs the
# consumer project tests/install/ against it with find_package(vernacopter CONFIG).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "install" TIMEOUT 600)
# ---- end install check ----------------------------------------------------------------------

# ---- `vernacopter milp`: exit codes, JSON answer, solution file, line-numbered errors ---------
# (only where the subcommand exists: tools/vernacopter/milp.cpp lands with the solver)
if(VERNACOPTER_BUILD_TOOLS AND EXISTS ${PROJECT_SOURCE_DIR}/tools/vernacopter/milp.cpp)
  set(milp_cli_check ${CMAKE_CURRENT_SOURCE_DIR}/milp/cli_check.cmake)
  set(milp_data ${CMAKE_CURRENT_SOURCE_DIR}/data/milp)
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
# ---- end of `vernacopter milp` ----------------------------------------------------------------

# ---- spec parser: libFuzzer run, `vernacopter check` (issue "parser, extractor, fuzzing") ------
# The fuzz target needs clang's libFuzzer (Debian libclang-rt-14-dev); it is always built with
# ASan+UBSan (CI runs it in the sanitize preset, whose compiler is clang++). 100k executions from the
# reply fixtures as seeds, with a dictionary of the language's tokens; any crash, leak, UB
# report, timeout or failed property (fuzz/parse_fuzz.cpp) fails the test.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_parse ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/parse_fuzz.cpp)
  target_link_libraries(fuzz_parse PRIVATE vernacopter::vernacopter vernacopter_warnings)
  target_compile_options(fuzz_parse PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(fuzz_parse PRIVATE -fsanitize=fuzzer,address,undefined)
  set(fuzz_parse_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_parse_corpus)
  file(MAKE_DIRECTORY ${fuzz_parse_work})
  add_test(NAME fuzz_parse
           COMMAND fuzz_parse -runs=100000 -seed=1 -max_len=2048 -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/parse.dict
                   ${fuzz_parse_work} ${CMAKE_CURRENT_SOURCE_DIR}/data/replies)
  set_tests_properties(fuzz_parse PROPERTIES LABELS "fuzz;stl" TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
endif()

if(VERNACOPTER_BUILD_TOOLS)
  set(check_cli ${CMAKE_CURRENT_SOURCE_DIR}/stl/check_cli.cmake)
  set(replies ${CMAKE_CURRENT_SOURCE_DIR}/data/replies)
  set(tool -DTOOL=$<TARGET_FILE:vernacopter_cli>)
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
                   "-DEXPECT_STDERR=unknown scenario 'nowhere'; available: reach_avoid treasure_hunt"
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
# ---- end of spec parser ---------------------------------------------------------------------

# ---- `vernacopter solve`: a plan, an infeasible spec, bad specs and scenarios ----------------
if(VERNACOPTER_BUILD_TOOLS)
  set(specs ${CMAKE_CURRENT_SOURCE_DIR}/data/specs)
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

# ---- agent layer (issue 11): backends, loops, `vernacopter plan`, the corpus replay -----------
# The Boost suites tests/agent/*.cpp are made by the glob above; the HTTP one needs libcurl.
foreach(t agent_openai agent_loop agent_parts)
  if(TARGET test_${t} AND TARGET vernacopter_agent)
    target_link_libraries(test_${t} PRIVATE vernacopter::agent)
  elseif(TARGET test_${t} AND t STREQUAL "agent_openai")
    set_target_properties(test_${t} PROPERTIES EXCLUDE_FROM_ALL ON)
    set_tests_properties(${t} PROPERTIES DISABLED ON)
  endif()
endforeach()
if(TARGET test_agent_openai)
  set_tests_properties(agent_openai PROPERTIES TIMEOUT 120)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  # `vernacopter plan` against a fake OpenAI-compatible server the script starts itself.
  if(TARGET vernacopter_agent)
    foreach(group plan_http plan_faults plan_conversation)
      add_test(NAME tool_${group}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/plan_cli.py
                       --tool $<TARGET_FILE:vernacopter_cli> --group ${group}
                       --work ${CMAKE_CURRENT_BINARY_DIR}/agent_cli)
      set_tests_properties(tool_${group} PROPERTIES LABELS "tool;agent" TIMEOUT 300)
    endforeach()
  endif()
  # All 67 recorded transcripts through `vernacopter plan --backend replay` (first plans,
  # short limits): no crash, every run ends with a documented status.
  set(corpus ${PROJECT_SOURCE_DIR}/../shared/corpus/vernacopter-transcripts.jsonl)
  add_test(NAME tool_plan_replay_corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/replay_corpus.py
                   --tool $<TARGET_FILE:vernacopter_cli> --corpus ${corpus}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/agent_replay)
  set_tests_properties(tool_plan_replay_corpus PROPERTIES LABELS "tool;agent" TIMEOUT 600)
  if(NOT EXISTS ${corpus})
    set_tests_properties(tool_plan_replay_corpus PROPERTIES DISABLED ON)
  endif()
endif()
# The example agent loop program is run from examples/CMakeLists.txt (the examples come later).
# ---- end agent layer --------------------------------------------------------------------------

# ---- offline translator: `vernacopter translate`, libFuzzer run (issue 12) -------------------
# The fuzz target (clang only, always ASan+UBSan like fuzz_parse) starts from the commands of
# the test set, one seed file each, the first byte picking the scene ('0' reach_avoid, '1'
# treasure_hunt, '2' warehouse); 30k executions with the grammar's words as a dictionary.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_translate ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/translate_fuzz.cpp)
  target_link_libraries(fuzz_translate PRIVATE vernacopter::vernacopter vernacopter_warnings)
  target_compile_options(fuzz_translate PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(fuzz_translate PRIVATE -fsanitize=fuzzer,address,undefined)
  set(fuzz_translate_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_translate_corpus)
  set(fuzz_translate_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_translate_seeds)
  file(MAKE_DIRECTORY ${fuzz_translate_work} ${fuzz_translate_seeds})
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/data/translate/commands.tsv translate_lines)
  set(translate_seed 0)
  foreach(line IN LISTS translate_lines)
    if(line MATCHES "^(reach_avoid|treasure_hunt|warehouse)\t([^\t]*)\t")
      set(scene_byte 0)
      if(CMAKE_MATCH_1 STREQUAL "treasure_hunt")
        set(scene_byte 1)
      elseif(CMAKE_MATCH_1 STREQUAL "warehouse")
        set(scene_byte 2)
      endif()
      math(EXPR translate_seed "${translate_seed} + 1")
      file(WRITE ${fuzz_translate_seeds}/seed_${translate_seed} "${scene_byte}${CMAKE_MATCH_2}")
    endif()
  endforeach()
  add_test(NAME fuzz_translate
           COMMAND fuzz_translate -runs=30000 -seed=1 -max_len=1024 -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/translate.dict
                   ${fuzz_translate_work} ${fuzz_translate_seeds})
  set_tests_properties(fuzz_translate PROPERTIES LABELS "fuzz;agent" TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
endif()

if(VERNACOPTER_BUILD_TOOLS)
  set(check_cli ${CMAKE_CURRENT_SOURCE_DIR}/stl/check_cli.cmake)
  set(tool -DTOOL=$<TARGET_FILE:vernacopter_cli>)
  add_test(NAME tool_translate_reach_avoid
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=translate|--scenario|reach_avoid|Reach the goal while avoiding all obstacles."
                   "-DEXPECT_STDOUT=Never enter obstacle1, .*\n<F\\[0s,25s\\] inside\\(goal\\) & G\\[0s,25s\\] outside\\(obstacle1\\) & .* & G\\[0s,25s\\] outside\\(obstacle7\\)>\n$"
                   -P ${check_cli})
  add_test(NAME tool_translate_treasure_hunt_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=translate|--scenario|treasure_hunt|--json|Go to the key in the first 30 seconds, then go to the chest.|Avoid all walls and stay in the room at all times.|The door will open when you reach the key."
                   "-DEXPECT_STDOUT=\"refused\":false,\"spec\":\"\\(\\(!inside\\(chest\\) & outside\\(door\\)\\) U\\[0s,30s\\] inside\\(door_key\\)\\) & F\\[0s,70s\\] inside\\(chest\\)"
                   -P ${check_cli})
  add_test(NAME tool_translate_refused_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=translate|--scenario|reach_avoid|--json|Reach the goal, then do a backflip."
                   "-DEXPECT_STDOUT=\"refused\":true.*\"spec\":null.*\"unread\":\\[{\"begin\":21,\"end\":34,\"words\":\"do a backflip\"}\\]"
                   -P ${check_cli})
  add_test(NAME tool_translate_refused_text
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=translate|--scenario|reach_avoid|Reach the goal within 30 seconds."
                   "-DEXPECT_STDOUT=^I cannot translate this command: 'within 30 seconds': 30 s is beyond the horizon of scenario 'reach_avoid', 25 s"
                   -P ${check_cli})
  add_test(NAME tool_translate_unknown_scenario
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DARGS=translate|--scenario|nowhere|Reach the goal."
                   "-DEXPECT_STDERR=unknown scenario 'nowhere'" -P ${check_cli})
  add_test(NAME tool_translate_empty
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DARGS=translate|--scenario|reach_avoid| "
                   "-DEXPECT_STDERR=the command is empty" -P ${check_cli})
  add_test(NAME tool_translate_help
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DEXPECT_STDOUT=^usage: vernacopter translate --scenario NAME_OR_FILE"
                   "-DARGS=translate|--help" -P ${check_cli})
  set_tests_properties(tool_translate_reach_avoid tool_translate_treasure_hunt_json
                       tool_translate_refused_json tool_translate_refused_text
                       tool_translate_unknown_scenario tool_translate_empty tool_translate_help
                       PROPERTIES LABELS "tool;agent")
endif()
# ---- end of offline translator ----------------------------------------------------------------
