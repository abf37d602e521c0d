# The pages the tool writes, opened in headless Chromium. What the browser sees does not depend
# on how the tool was compiled, so one build opens them (the gcc and release presets); the sanitize
# build still writes them, under ASan and UBSan.
option(VERNACOPTER_BROWSER_TESTS "Open the HTML pages the tool writes in headless Chromium" ON)

# ---- install check (issue "STL core") -------------------------------------------------------
# Installs the library from this source tree into a scratch prefix and builds and runs the
# consumer project tests/install/ against it with find_package(vernacopter CONFIG). These check
# packaging, not behaviour: one build (the gcc and release presets) runs them.
option(VERNACOPTER_PACKAGING_TESTS "Install and add_subdirectory consumer tests" ON)
if(VERNACOPTER_PACKAGING_TESTS)
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
# The same library pulled into a parent project with add_subdirectory (tests/subdirectory/).
add_test(NAME subdirectory_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/subdirectory_check
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/subdirectory/run.cmake)
set_tests_properties(install_consumer subdirectory_consumer PROPERTIES LABELS "install" TIMEOUT 600)
endif()
# ---- end install check ----------------------------------------------------------------------

# ---- `vernacopter milp`: exit codes, JSON answer, solution file, line-numbered errors ---------
if(VERNACOPTER_BUILD_TOOLS)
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
# ASan+UBSan (CI runs it in the sanitize preset, whose compiler is clang++). 25k executions from the
# reply fixtures as seeds, with a dictionary of the language's tokens; any crash, leak, UB
# report, timeout or failed property (fuzz/parse_fuzz.cpp) fails the test. The counts keep CI
# short; longer runs by hand: `VERNACOPTER_FUZZ_TARGET=parse tests/vernacopter_fuzz -runs=...`.
if(TARGET vernacopter_fuzz)  # defined in fuzz/fuzz.cmake, before the short suites
  # vernacopter_fuzz_test(NAME RUNS MAX_LEN LABELS SEEDS...): a libFuzzer run of target NAME
  # from the seed folders, with tests/fuzz/NAME.dict; its corpus grows in fuzz_NAME_corpus.
  function(vernacopter_fuzz_test name runs max_len labels)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name}_corpus)
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz_${name}
             COMMAND vernacopter_fuzz -runs=${runs} -seed=1 -max_len=${max_len} -timeout=10
                     -rss_limit_mb=2048 -print_final_stats=1
                     -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}.dict ${work} ${ARGN})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS "${labels}" TIMEOUT 300 ENVIRONMENT
      "VERNACOPTER_FUZZ_TARGET=${name};ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
  endfunction()
  vernacopter_fuzz_test(parse 25000 2048 "fuzz;stl" ${CMAKE_CURRENT_SOURCE_DIR}/data/replies)
  # Issue 14: the scenario JSON reader (seeds share/scenarios) and the MPS/LP readers with the
  # solver on small models (seeds tests/data/milp), the same way; properties in the sources.
  vernacopter_fuzz_test(scenario 25000 4096 "fuzz;plan" ${PROJECT_SOURCE_DIR}/share/scenarios)
  vernacopter_fuzz_test(model 25000 4096 "fuzz;milp" ${CMAKE_CURRENT_SOURCE_DIR}/data/milp)
  # Issue 25: the transcript reader with the replay backend (seeds tests/data/transcripts) and
  # the eval record reader with the tables (seeds tests/data/records), 5000 runs each.
  vernacopter_fuzz_test(transcript 5000 4096 "fuzz;agent" ${CMAKE_CURRENT_SOURCE_DIR}/data/transcripts)
  vernacopter_fuzz_test(records 5000 8192 "fuzz;eval" ${CMAKE_CURRENT_SOURCE_DIR}/data/records)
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
# The Boost suites tests/agent/*.cpp are made by tests/CMakeLists.txt (test_planning, linked to
# vernacopter::http where it exists; without it the HTTP suite is left out).
if(TEST agent_openai)
  set_tests_properties(agent_openai PROPERTIES TIMEOUT 120)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  # `vernacopter plan` against a fake OpenAI-compatible server the script starts itself.
  if(TARGET vernacopter_http)
    foreach(group plan_http plan_faults plan_conversation)
      add_test(NAME tool_${group}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/plan_cli.py
                       --tool $<TARGET_FILE:vernacopter_cli> --group ${group}
                       --work ${CMAKE_CURRENT_BINARY_DIR}/agent_cli)
      set_tests_properties(tool_${group} PROPERTIES LABELS "tool;agent" TIMEOUT 300)
    endforeach()
    # Issue 25 (hardening, second pass): secrets hidden in every output, option ranges, JSON
    # errors, unwritable output, messages, the diagnosis printed once.
    foreach(group harden_secrets harden_values harden_json harden_stdout harden_messages
                  harden_diagnosis)
      add_test(NAME tool_${group}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/hardening_cli.py
                       --tool $<TARGET_FILE:vernacopter_cli> --group ${group}
                       --work ${CMAKE_CURRENT_BINARY_DIR}/hardening_cli)
      set_tests_properties(tool_${group} PROPERTIES LABELS "tool;agent" TIMEOUT 300)
    endforeach()
  endif()
  # Every exit 2 of simulate and plan with --json is one JSON error object (report_error.hpp);
  # simulate reads and reports the spec as solve does.
  set(error_json_http)
  if(TARGET vernacopter_http)
    set(error_json_http --http)
  endif()
  foreach(group errors_simulate simulate_as_solve errors_plan)
    add_test(NAME tool_${group}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/error_json_cli.py
                     --tool $<TARGET_FILE:vernacopter_cli> --group ${group} ${error_json_http})
    set_tests_properties(tool_${group} PROPERTIES LABELS "tool;agent" TIMEOUT 300)
  endforeach()
  # Issue 25: bounded reads of `translate -`, the REPL and transcripts, FIFOs refused, each
  # under `prlimit --as` where the build allows it (input_bounds_cli.py).
  add_test(NAME tool_input_bounds
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/input_bounds_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/input_bounds)
  set_tests_properties(tool_input_bounds PROPERTIES LABELS "tool;agent" TIMEOUT 300)
  # All 67 recorded transcripts through `vernacopter plan --backend replay` (first plans,
  # short limits): no crash, every run ends with a documented status. Label "transcripts": the
  # optimized build runs them (tools/test.sh); under the sanitizers they take minutes, and the
  # replay backend's code runs there in the agent suites and tool_plan_conversation.
  set(VERNACOPTER_REPLAY_EVERY 1 CACHE STRING "Replay every Nth recorded transcript in ctest")
  set(corpus ${VERNACOPTER_SHARE_DIR}/vernacopter/corpus/vernacopter-transcripts.jsonl)
  add_test(NAME tool_plan_replay_corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/replay_corpus.py
                   --tool $<TARGET_FILE:vernacopter_cli> --corpus ${corpus}
                   --every ${VERNACOPTER_REPLAY_EVERY}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/agent_replay)
  set_tests_properties(tool_plan_replay_corpus PROPERTIES LABELS "tool;agent;transcripts" TIMEOUT 600)
endif()
# ---- `vernacopter eval` (issue 16): the paper's tables over N trials -----------------------
# Five offline trials per paper scene, twice (the records must be the same); the reach-avoid
# recordings of the corpus (39 of the 67: the treasure hunt's plans are slow under the
# sanitizers; all 67 are run by hand for benchmarks/README.md); the fake server for the
# conventional baseline, --jobs and --resume. The page of the offline run is opened in Chromium.
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  set(eval_scenes reach_avoid,treasure_hunt)
  set(eval_pictures 3)  # a paths figure per scene and the bar chart
  if(CMAKE_CXX_FLAGS MATCHES "sanitize")
    set(eval_scenes reach_avoid)  # the treasure hunt's offline plan takes minutes under ASan
    set(eval_pictures 2)
  endif()
  set(eval_html ${CMAKE_CURRENT_BINARY_DIR}/eval_report.html)
  add_test(NAME tool_eval_offline
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/eval_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli> --group eval_offline
                   --scenarios ${eval_scenes} --html-out ${eval_html}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/eval_cli)
  # Label "pages": it writes the page the browser check opens, so it runs in the build that has
  # the browser checks (the gcc preset), not again under the sanitizers.
  set_tests_properties(tool_eval_offline PROPERTIES LABELS "tool;agent;eval;pages" TIMEOUT 900
                       FIXTURES_SETUP eval_report)
  add_test(NAME tool_eval_replay
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/eval_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli> --group eval_replay
                   --scenarios reach_avoid --corpus ${corpus}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/eval_cli)
  set_tests_properties(tool_eval_replay PROPERTIES LABELS "tool;agent;eval;transcripts" TIMEOUT 600)
  # Issue 25: records never lost, mixed or counted twice; bounded reads (see eval_cli.py).
  add_test(NAME tool_eval_records
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/eval_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli> --group eval_records
                   --work ${CMAKE_CURRENT_BINARY_DIR}/eval_cli)
  set_tests_properties(tool_eval_records PROPERTIES LABELS "tool;agent;eval" TIMEOUT 600)
  if(TARGET vernacopter_http)
    add_test(NAME tool_eval_http
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/eval_cli.py
                     --tool $<TARGET_FILE:vernacopter_cli> --group eval_http
                     --work ${CMAKE_CURRENT_BINARY_DIR}/eval_cli)
    set_tests_properties(tool_eval_http PROPERTIES LABELS "tool;agent;eval" TIMEOUT 600)
  endif()
  # Issue 30: four shards as parallel processes merge into the unsharded run's report.
  add_test(NAME tool_eval_shards
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/eval_shards.py
                   --tool $<TARGET_FILE:vernacopter_cli> --corpus ${corpus}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/eval_shards)
  set_tests_properties(tool_eval_shards PROPERTIES LABELS "tool;agent;eval;transcripts" TIMEOUT 900)
  if(VERNACOPTER_BROWSER_TESTS)
    add_test(NAME browser_eval_report
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viz/report_browser_check.py
                     --self-test --min-svgs ${eval_pictures} ${eval_html})
    set_tests_properties(browser_eval_report PROPERTIES FIXTURES_REQUIRED eval_report
                         SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "browser;viz;eval")
  endif()
endif()
# ---- end of `vernacopter eval` ---------------------------------------------------------------
# ---- `vernacopter export` (issue 30): plans for Crazyswarm2, setpoint followers, QGroundControl -
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME tool_export
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exports/export_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/export_cli)
  set_tests_properties(tool_export PROPERTIES LABELS "tool;exports" TIMEOUT 900)
endif()
# The example agent loop program is run from examples/CMakeLists.txt (the examples come later).
# ---- end agent layer --------------------------------------------------------------------------

# ---- offline translator: `vernacopter translate`, libFuzzer run (issue 12) -------------------
# The fuzz target (clang only, always ASan+UBSan like fuzz_parse) starts from the commands of
# the test set, one seed file each, the first byte picking the scene ('0' reach_avoid, '1'
# treasure_hunt, '2' warehouse); 30k executions with the grammar's words as a dictionary.
if(TARGET vernacopter_fuzz)
  set(fuzz_translate_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_translate_seeds)
  file(MAKE_DIRECTORY ${fuzz_translate_seeds})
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
  vernacopter_fuzz_test(translate 10000 1024 "fuzz;agent" ${fuzz_translate_seeds})
endif()

if(VERNACOPTER_BUILD_TOOLS)
  set(check_cli ${CMAKE_CURRENT_SOURCE_DIR}/stl/check_cli.cmake)
  set(tool -DTOOL=$<TARGET_FILE:vernacopter_cli>)
  add_test(NAME tool_translate_reach_avoid
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=translate|--scenario|reach_avoid|Reach the goal while avoiding all obstacles."
                   "-DEXPECT_STDOUT=Avoid obstacle1.\n.*<F\\[0s,24.5s\\] inside\\(goal\\) & G\\[0s,24.5s\\] outside\\(obstacle1\\) & .* & G\\[0s,24.5s\\] outside\\(obstacle7\\)>\n$"
                   -P ${check_cli})
  add_test(NAME tool_translate_treasure_hunt_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=translate|--scenario|treasure_hunt|--json|Go to the key in the first 30 seconds, then go to the chest.|Avoid all walls and stay in the room at all times.|The door will open when you reach the key."
                   "-DEXPECT_STDOUT=\"refused\":false,\"spec\":\"F\\[0s,70s\\] inside\\(chest\\) & !inside\\(chest\\) U\\[0s,29.4s\\] inside\\(door_key\\)"
                   -P ${check_cli})
  add_test(NAME tool_translate_refused_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=translate|--scenario|reach_avoid|--json|Reach the goal, then do a backflip."
                   "-DEXPECT_STDOUT=\"refused\":true.*\"spec\":null.*\"unread\":\\[{\"begin\":21,\"end\":34,\"words\":\"do a backflip\"}\\]"
                   -P ${check_cli})
  add_test(NAME tool_translate_refused_text
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=translate|--scenario|reach_avoid|Reach the goal within 30 seconds."
                   "-DEXPECT_STDOUT=^I cannot translate this: a time of 30 s is past the end of the flight \\(25 s\\)"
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
  add_test(NAME tool_translate_question_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DARGS=translate|--scenario|depot|--json|go to the pad"
                   "-DEXPECT_STDOUT=\"question\":true,.*\"reason\":\"A question: which one\\? 'pad' could be pad_a, .*\"unread\":\\[{\"begin\":6,\"end\":13,\"words\":\"the pad\"}\\]"
                   -P ${check_cli})
  # The README lists the phrasings `translate --help` writes from the lexicon's tables.
  add_test(NAME tool_translate_readme_phrasings
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/translate/readme_phrasings.py
                   --tool $<TARGET_FILE:vernacopter_cli> --readme ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(tool_translate_question_json tool_translate_readme_phrasings
                       PROPERTIES LABELS "tool;agent")
  set_tests_properties(tool_translate_reach_avoid tool_translate_treasure_hunt_json
                       tool_translate_refused_json tool_translate_refused_text
                       tool_translate_unknown_scenario tool_translate_empty tool_translate_help
                       PROPERTIES LABELS "tool;agent")
endif()
# ---- end of offline translator ----------------------------------------------------------------

# ---- `vernacopter simulate` and the flight viewer in a real browser (issue 15) ---------------
# The browser test opens the HTML that `simulate --html` writes (the treasure hunt, the README's
# main job) in headless Chromium: no console message, a drawn canvas, a clock that runs; with
# --self-test it also proves that it catches a script error and a viewer that never runs.
# Skipped (exit 77) only where no chromium is installed; tools/install-deps.sh installs it.
if(VERNACOPTER_BUILD_TOOLS)
  set(specs ${CMAKE_CURRENT_SOURCE_DIR}/data/specs)
  set(check_cli ${CMAKE_CURRENT_SOURCE_DIR}/stl/check_cli.cmake)
  set(viewer_html ${CMAKE_CURRENT_BINARY_DIR}/treasure_hunt_flight.html)
  add_test(NAME tool_simulate_treasure_hunt
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli> -DEXPECT_EXIT=0
                   -DJSON_STATUS=satisfied -DSTDIN=${specs}/treasure_hunt_gpt4o.txt
                   "-DARGS=simulate|--scenario|treasure_hunt|--first-plan|--time-limit|120|--json|--html|${viewer_html}|--svg|${CMAKE_CURRENT_BINARY_DIR}/treasure_hunt_flight.svg|-"
                   "-DEXPECT_STDOUT=\"flown_collision_free\":true,\"flown_goal_reaching\":true.*\"kept_promises\":true.*\"max_tracking_error\":0\\.0[0-9]*,.*\"sim_seconds\":72"
                   -P ${check_cli})
  # --time-limit 120: the first plan takes under a second idle, but a loaded machine once took
  # over the default 10 s (wall clock); --first-plan returns as soon as there is one.
  set_tests_properties(tool_simulate_treasure_hunt PROPERTIES FIXTURES_SETUP flight_viewer
                       LABELS "tool;sim;pages")  # see tool_eval_offline
  add_test(NAME tool_simulate_wind_breaks_promise
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli> -DEXPECT_EXIT=1
                   -DJSON_STATUS=satisfied -DSTDIN=${specs}/reach_avoid_gpt4o.txt
                   "-DARGS=simulate|--scenario|reach_avoid|--first-plan|--json|--margin|0|--wind|-40,0,0|-"
                   "-DEXPECT_STDOUT=\"flown_goal_reaching\":false.*\"kept_promises\":false"
                   -P ${check_cli})
  add_test(NAME tool_simulate_bad_wind
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli> -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=--wind needs 3 comma-separated numbers"
                   "-DARGS=simulate|--scenario|reach_avoid|--wind|1,2|F[0,35] inside(goal)"
                   -P ${check_cli})
  add_test(NAME tool_simulate_help
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli> -DEXPECT_EXIT=0
                   "-DEXPECT_STDOUT=^usage: vernacopter simulate --scenario NAME_OR_FILE"
                   "-DARGS=simulate|--help" -P ${check_cli})
  set_tests_properties(tool_simulate_wind_breaks_promise tool_simulate_bad_wind tool_simulate_help
                       PROPERTIES LABELS "tool;sim")
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND AND VERNACOPTER_BROWSER_TESTS)
    add_test(NAME browser_flight_viewer
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viz/browser_check.py
                     --self-test ${viewer_html})
    set_tests_properties(browser_flight_viewer PROPERTIES FIXTURES_REQUIRED flight_viewer
                         SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "browser;viz;sim")
  endif()
endif()
# ---- end of `vernacopter simulate` -----------------------------------------------------------

# ---- issue 25 (h25c): false verdicts, and simulate in bounded time and memory ----------------
# verdicts_cli.py: the conventional baseline judged against the workspace and the limits, and
# flown; scenario limits beyond the planning model refused. bounds_cli.py: simulate's flights
# under `timeout` and `prlimit --as` (1 GiB), the divergence and every refusal naming its bound.
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  if(TARGET vernacopter_agent)
    add_test(NAME tool_verdicts_issue25
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/verdicts_cli.py
                     --tool $<TARGET_FILE:vernacopter_cli>
                     --work ${CMAKE_CURRENT_BINARY_DIR}/verdicts_cli)
    set_tests_properties(tool_verdicts_issue25 PROPERTIES LABELS "tool;agent" TIMEOUT 600)
  endif()
  add_test(NAME tool_simulate_bounds_issue25
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/bounds_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/bounds_cli)
  set_tests_properties(tool_simulate_bounds_issue25 PROPERTIES LABELS "tool;sim" TIMEOUT 900)
endif()
# ---- end of issue 25 (h25c) --------------------------------------------------------------------

# ---- issue 29 (h29m): --margin on solve, simulate, plan and eval -------------------------------
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME tool_margin_issue29
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/margin_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/margin_cli)
  set_tests_properties(tool_margin_issue29 PROPERTIES LABELS "tool;sim" TIMEOUT 900)
endif()

# simulate --replan: the gusty flight that breaks its spec open loop keeps it replanning.
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME tool_replan_issue29
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/replan_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/replan_cli)
  set_tests_properties(tool_replan_issue29 PROPERTIES LABELS "tool;sim" TIMEOUT 900)
endif()

# ---- issue 14 (hardening): hostile but plausible input -----------------------------------------
# Each test failed before its fix (the commit messages say how). Hangs are capped by TIMEOUT.
if(VERNACOPTER_BUILD_TOOLS)
  set(milp_data ${CMAKE_CURRENT_SOURCE_DIR}/data/milp)
  # 1. A robustness weight whose scale breaks the arithmetic is refused up front (it hung).
  add_test(NAME tool_solve_robustness_weight_out_of_range
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=--robustness-weight must be between 0 and 1e15"
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit|2|--robustness-weight|1e308|F[0,35] inside(goal)"
                   -P ${check_cli})
  # 2. Time limits that overflow std::chrono mean no limit (they meant "stop at once").
  add_test(NAME tool_solve_huge_time_limit
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=satisfied
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit|1e10|--first-plan|--json|F[0,35] inside(goal)"
                   -P ${check_cli})
  add_test(NAME tool_milp_huge_time_limit
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=optimal
                   "-DARGS=milp|${milp_data}/knapsack.lp|--json|--time-limit|1e10" -P ${check_cli})
  # 4. Models without columns are optimal with objective 0 (they were "error").
  add_test(NAME tool_milp_empty_lp
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/empty.lp -DEXPECT_EXIT=0
                   -DEXPECT_STATUS=optimal -DOBJECTIVE_MIN=0 -DOBJECTIVE_MAX=0 -P ${milp_cli_check})
  add_test(NAME tool_milp_empty_columns_mps
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/empty_columns.mps -DEXPECT_EXIT=0
                   -DEXPECT_STATUS=optimal -DOBJECTIVE_MIN=0 -DOBJECTIVE_MAX=0 -P ${milp_cli_check})
  # 5. Non-finite and out-of-range coefficients are refused by the readers, with the line.
  add_test(NAME tool_milp_objective_out_of_range
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/objective_out_of_range.lp
                   -DEXPECT_EXIT=2 "-DEXPECT_STDERR=objective_out_of_range\\.lp:3: coefficient of 'x' -1e\\+308 is out of range"
                   -P ${milp_cli_check})
  add_test(NAME tool_milp_infinite_coefficient
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/infinite_coefficient.mps
                   -DEXPECT_EXIT=2 "-DEXPECT_STDERR=infinite_coefficient\\.mps:7: column 'x', row 'c1': coefficient inf is out of range"
                   -P ${milp_cli_check})
  # 6. A solution file that cannot be written is an error (exit 0 before, nothing written).
  add_test(NAME tool_milp_solution_write_fails
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=cannot write '/dev/full'"
                   "-DARGS=milp|${milp_data}/knapsack.lp|--solution|/dev/full" -P ${check_cli})
  # 9. Input is read no further than its bound plus one byte (a 200 MB reply took 4 GB, and
  #    /dev/zero grew forever); directories and symlink loops say what they are.
  set(hardening_dir ${CMAKE_CURRENT_BINARY_DIR}/hardening)
  file(MAKE_DIRECTORY ${hardening_dir}/a_directory.json ${hardening_dir}/a_directory.mps)
  string(REPEAT "x" 70000 padding)
  file(WRITE ${hardening_dir}/big_reply.txt "${padding}\n<F[0,35] inside(goal)>\n")
  string(REPEAT " " 1100000 padding)
  file(WRITE ${hardening_dir}/big_scenario.json "${padding}{}")
  file(CREATE_LINK loop.json ${hardening_dir}/loop.json SYMBOLIC)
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
  add_test(NAME tool_milp_directory
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=a_directory\\.mps: is a directory, not a model file"
                   "-DARGS=milp|${hardening_dir}/a_directory.mps" -P ${check_cli})
  # 3. A spec that holds only with robustness 0 (the start is at z = 0.5, x = -3.5) is not
  #    "infeasible": the planner's margin is retried at 0.
  add_test(NAME tool_solve_zero_margin_z
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 -DJSON_STATUS=satisfied
                   "-DARGS=solve|--scenario|reach_avoid|--first-plan|--json|F[0,35] inside(goal) & G[0,35] outside(obstacle1) & G[0,35] z >= 0.5"
                   -P ${check_cli})
  add_test(NAME tool_solve_zero_margin_x
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DEXPECT_STDOUT=status: satisfied\n.*satisfiable only with zero margin"
                   "-DARGS=solve|--scenario|reach_avoid|--first-plan|--quiet|F[0,35] inside(goal) & G[0,35] x >= -3.5"
                   -P ${check_cli})
  # 7. Nested temporal operators are refused past the encoding budget (55 s and 7.6 GB before).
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
  set_tests_properties(tool_solve_zero_margin_z tool_solve_zero_margin_x tool_solve_encoding_budget
                       tool_solve_encoding_budget_until PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
  # Messages that said something else than what happened.
  add_test(NAME tool_milp_gap_message
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=^vernacopter milp: --gap must be non-negative\n$"
                   "-DARGS=milp|${milp_data}/knapsack.lp|--gap|-1" -P ${check_cli})
  add_test(NAME tool_solve_empty_time_limit
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2
                   "-DEXPECT_STDERR=--time-limit needs a number, got ''"
                   "-DARGS=solve|--scenario|reach_avoid|--time-limit=|F[0,3] x >= 1" -P ${check_cli})
  add_test(NAME tool_check_json_usage_error
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DJSON_STATUS=error
                   "-DARGS=check|--json|F[0,3] x >= 1" -P ${check_cli})
  add_test(NAME tool_solve_json_unknown_option
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DJSON_STATUS=error
                   "-DARGS=solve|--json|--bogus|--scenario|reach_avoid|F[0,3] x >= 1" -P ${check_cli})
  add_test(NAME tool_milp_json_unreadable
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=2 -DJSON_STATUS=error
                   "-DARGS=milp|${hardening_dir}/a_directory.mps|--json" -P ${check_cli})
  add_test(NAME tool_check_non_ascii_name
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1
                   "-DEXPECT_STDOUT=unknown object 'g' \\(the name stops at 'ö'"
                   "-DARGS=check|--scenario|reach_avoid|F[0,35] inside(göal)" -P ${check_cli})
  add_test(NAME tool_milp_infeasible_names_the_row
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_STATUS=infeasible
                   "-DEXPECT_STDOUT=row 'odd' \\(bounds \\[1, 1\\]\\) has only column 'x' left, and no value of 'x' in its bounds \\[0, 10\\], integral,"
                   "-DARGS=milp|${milp_data}/infeasible.lp|--json" -P ${check_cli})
  set_tests_properties(tool_milp_infeasible_names_the_row tool_milp_gap_message tool_solve_empty_time_limit
                       tool_check_json_usage_error tool_solve_json_unknown_option
                       tool_milp_json_unreadable tool_check_non_ascii_name
                       PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
  # Accepted, but said: a window end past the scenario, an inside() the tolerance empties, an
  # integer block that COLUMNS ends without INTEND (all three passed silently).
  add_test(NAME tool_check_warns_window_past_the_end
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DEXPECT_STDERR=^vernacopter check: warning: line 1, column 7: the end time 25\\.1s is past the scenario's end \\(25 s\\); the window ends at its last sample, step 35 \\(24\\.5 s\\)\n$"
                   "-DARGS=check|--scenario|reach_avoid|F[0s, 25.1s] inside(goal)" -P ${check_cli})
  add_test(NAME tool_check_no_warning_at_the_end
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0 "-DEXPECT_STDERR=^$"
                   "-DARGS=check|--scenario|reach_avoid|F[0s, 25s] inside(goal)" -P ${check_cli})
  add_test(NAME tool_solve_json_warns_empty_inside
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=1 -DJSON_STATUS=infeasible
                   "-DEXPECT_STDOUT=\"warnings\":\\[\\{\"column\":10,\"line\":1,\"message\":\"'inside\\(goal, tolerance=0\\.6\\)' can never hold: the box is 1 m wide in x"
                   "-DEXPECT_STDERR=warning: line 1, column 10: 'inside\\(goal, tolerance=0\\.6\\)' can never hold"
                   "-DARGS=solve|--scenario|reach_avoid|--json|--time-limit|10|F[0, 35] inside(goal, tolerance=0.6)"
                   -P ${check_cli})
  add_test(NAME tool_milp_warns_unclosed_intorg
           COMMAND ${CMAKE_COMMAND} ${tool} -DFILE=${milp_data}/unclosed_intorg.mps -DEXPECT_EXIT=0
                   -DEXPECT_STATUS=optimal -DOBJECTIVE_MIN=3 -DOBJECTIVE_MAX=3
                   "-DEXPECT_STDERR=vernacopter milp: [^\n]*unclosed_intorg\\.mps:10: warning: the 'MARKER' 'INTORG' here is never closed by 'INTEND' before line 13; 2 columns after it are read as integer"
                   -P ${milp_cli_check})
  set_tests_properties(tool_check_warns_window_past_the_end tool_check_no_warning_at_the_end
                       tool_solve_json_warns_empty_inside tool_milp_warns_unclosed_intorg
                       PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
  set_tests_properties(tool_check_reply_too_large tool_check_stdin_too_large
                       tool_check_scenario_too_large tool_check_scenario_directory
                       tool_check_scenario_symlink_loop tool_check_reply_directory
                       tool_milp_directory PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
  set_tests_properties(tool_milp_solution_write_fails tool_solve_robustness_weight_out_of_range tool_solve_huge_time_limit
                       tool_milp_huge_time_limit tool_milp_empty_lp tool_milp_empty_columns_mps
                       tool_milp_objective_out_of_range tool_milp_infinite_coefficient
                       PROPERTIES LABELS "tool;hardening" TIMEOUT 60)
endif()
# ---- end of issue 14 ---------------------------------------------------------------------------

# ---- the README's commands, run as written from the tree (issue 24) ---------------------------
# Every `vernacopter` command of README.md's sh blocks in one empty scratch directory, in order;
# those that need a model server or take minutes are listed as skipped by the script.
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME readme_commands
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py
                   --tool $<TARGET_FILE:vernacopter_cli> --readme ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(readme_commands PROPERTIES LABELS "readme" TIMEOUT 600)
endif()

# ---- the layers of docs/architecture.md: no header includes a layer above its own (issue 27) ---
if(Python3_FOUND)
  add_test(NAME layer_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py --self-test
                   --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(layer_check PROPERTIES LABELS "layers")
endif()

# ---- the API reference builds without a warning (issue 27) ---------------------------------------
if(DOXYGEN_FOUND)
  add_test(NAME api_docs COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile)
else()
  add_test(NAME api_docs COMMAND ${CMAKE_COMMAND} -E echo "doxygen is not installed (apt-get install doxygen)")
  set_tests_properties(api_docs PROPERTIES DISABLED ON)
endif()
set_tests_properties(api_docs PROPERTIES LABELS "docs" TIMEOUT 300)

# ---- the translator's test sets are well formed (issue 26) --------------------------------------
# Every row of tests/data/translate/*.tsv: three fields, a known scene, an intended spec that
# parses there, no command twice (the feasibility of each intent, by a solve, is checked by hand:
# `check_set.py --tool build/release/tools/vernacopter --jobs 2`, 3.5 min).
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME translate_sets_parse
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/data/translate/check_set.py
                   --tool $<TARGET_FILE:vernacopter_cli> --no-solve)
  set_tests_properties(translate_sets_parse PROPERTIES LABELS "data" TIMEOUT 300)
endif()

# ---- the Python module (issue 30): pytest, one CTest per file of tests/python/ ---------------
# Against the build tree's package (PYTHONPATH), the tool's answers on the same input
# (VERNACOPTER_TOOL), and an install of this build (test_installed.py).
if(TARGET vernacopter_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(name ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "python_" name ${name})
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1
            "VERNACOPTER_BUILD_DIR=${PROJECT_BINARY_DIR}"
            "VERNACOPTER_PYTHON_INSTALL_DIR=${VERNACOPTER_PYTHON_INSTALL_DIR}")
    if(TARGET vernacopter_cli)
      list(APPEND env "VERNACOPTER_TOOL=$<TARGET_FILE:vernacopter_cli>")
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "python" TIMEOUT 300 ENVIRONMENT "${env}")
  endforeach()
  # The example script, as a user runs it (it writes a PNG when matplotlib is installed).
  add_test(NAME python_example_quickstart
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/quickstart.py
                   --save ${CMAKE_CURRENT_BINARY_DIR}/quickstart.png)
  set_tests_properties(python_example_quickstart PROPERTIES LABELS "python;example" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    PASS_REGULAR_EXPRESSION "status: satisfied, robustness [0-9.]+ m, goal-reaching True, collision-free True")
  # pyproject.toml's in-tree backend through pip (a full build of the module, minutes): skipped,
  # saying why, where the interpreter has no pip.
  if(VERNACOPTER_PACKAGING_TESTS)
    add_test(NAME python_pip_wheel
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_wheel.py
                     --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/pip_wheel)
    set_tests_properties(python_pip_wheel PROPERTIES LABELS "python;install" TIMEOUT 3000
                         SKIP_RETURN_CODE 77)
  endif()
endif()

# Issue 28: the ranked relaxations of a command without a plan (solve, plan one-shot, the
# conversation with a scripted person).
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  foreach(group relax_solve relax_plan relax_conversation)
    add_test(NAME tool_${group}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plan/relax_cli.py
                     --tool $<TARGET_FILE:vernacopter_cli> --group ${group})
    set_tests_properties(tool_${group} PROPERTIES LABELS "tool;plan" TIMEOUT 300)
  endforeach()
endif()

# ---- h31a (issue 29): the flight viewer shows the replans --------------------------------------
# replan_viewer_cli.py: simulate --replan --html, the page's replans against the command's JSON,
# then the page in headless Chromium (browser_check.py --expect-replans; skipped without it).
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND AND VERNACOPTER_BROWSER_TESTS)
  add_test(NAME browser_replan_viewer
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viz/replan_viewer_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/replan_viewer)
  set_tests_properties(browser_replan_viewer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200
                       LABELS "browser;viz;sim;tool")
endif()
