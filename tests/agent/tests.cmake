# The agent layer: backends, loops, `vernacopter plan`, the corpus replay, and the example
# agent loop (run from examples/CMakeLists.txt). The Boost suites tests/agent/*.cpp are made by
# tests/CMakeLists.txt (test_planning, linked to vernacopter::http where it exists; without it
# the HTTP suite is left out).
if(TEST agent_openai)
  set_tests_properties(agent_openai PROPERTIES TIMEOUT 120)
endif()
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
    # Issue 29: libcurl opened only for an HTTP backend (agent/curl_api.hpp).
    add_test(NAME tool_curl_on_demand
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/curl_on_demand_cli.py
                     --tool $<TARGET_FILE:vernacopter_cli>)
    set_tests_properties(tool_curl_on_demand PROPERTIES LABELS "tool;agent" TIMEOUT 300)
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
  add_test(NAME tool_plan_replay_corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/replay_corpus.py
                   --tool $<TARGET_FILE:vernacopter_cli> --corpus ${corpus}
                   --every ${VERNACOPTER_REPLAY_EVERY}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/agent_replay)
  set_tests_properties(tool_plan_replay_corpus PROPERTIES LABELS "tool;agent;transcripts" TIMEOUT 600)
endif()

# The conventional baseline judged against the workspace and the limits, and flown; scenario
# limits beyond the planning model refused (issue 25).
# (It was behind `if(TARGET vernacopter_agent)`, a target that no longer exists: never run.)
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME tool_verdicts_issue25
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/agent/verdicts_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/verdicts_cli)
  set_tests_properties(tool_verdicts_issue25 PROPERTIES LABELS "tool;agent" TIMEOUT 600)
endif()
