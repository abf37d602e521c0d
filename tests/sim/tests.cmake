# `vernacopter simulate` and the flight viewer in a real browser (issue 15), simulate in bounded
# time and memory (issue 25), --margin and --replan (issue 29).
# The browser test opens the HTML that `simulate --html` writes (the treasure hunt, the README's
# main job) in headless Chromium: no console message, a drawn canvas, a clock that runs; with
# --self-test it also proves that it catches a script error and a viewer that never runs.
# Skipped (exit 77) only where no chromium is installed; tools/install-deps.sh installs it.
if(VERNACOPTER_BUILD_TOOLS)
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
  # --observer 0: the DSL loop alone is blown off the goal; the default observer holds the
  # drone in the goal box under this wind (the spec's 0.1 m-shrunk goal is still missed).
  add_test(NAME tool_simulate_wind_breaks_promise
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vernacopter_cli> -DEXPECT_EXIT=1
                   -DJSON_STATUS=satisfied -DSTDIN=${specs}/reach_avoid_gpt4o.txt
                   "-DARGS=simulate|--scenario|reach_avoid|--first-plan|--json|--margin|0|--observer|0|--wind|-40,0,0|-"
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
  if(Python3_Interpreter_FOUND AND VERNACOPTER_BROWSER_TESTS)
    add_test(NAME browser_flight_viewer
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viz/browser_check.py
                     --self-test ${viewer_html})
    set_tests_properties(browser_flight_viewer PROPERTIES FIXTURES_REQUIRED flight_viewer
                         SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "browser;viz;sim")
  endif()
endif()

# simulate's flights under `timeout` and `prlimit --as` (1 GiB), the divergence and every
# refusal naming its bound (issue 25).
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME tool_simulate_bounds_issue25
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/bounds_cli.py
                   --tool $<TARGET_FILE:vernacopter_cli>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/bounds_cli)
  set_tests_properties(tool_simulate_bounds_issue25 PROPERTIES LABELS "tool;sim" TIMEOUT 900)
endif()

# --margin on solve, simulate, plan and eval (issue 29).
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
