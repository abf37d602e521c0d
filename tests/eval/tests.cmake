# `vernacopter eval` (issue 16): the paper's tables over N trials.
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

# A one-trial offline run: `eval` once under the sanitizers (the scripts above run in the gcc
# build, tests/CMakeLists.txt says why), from an empty folder each time.
if(VERNACOPTER_BUILD_TOOLS)
  set(eval_smoke ${CMAKE_CURRENT_BINARY_DIR}/eval_smoke)
  add_test(NAME tool_eval_smoke_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${eval_smoke})
  add_test(NAME tool_eval_smoke
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=eval|--scenario|reach_avoid|--trials|1|--backend|offline|--first-plan|--time-limit|300|--out|${eval_smoke}"
                   "-DEXPECT_STDOUT=\\| vernacopter \\| 1 \\| 1/1 \\(100 %\\) \\|.*records: [^\n]*eval_smoke/trials\\.jsonl"
                   "-DEXPECT_STDERR=1 trials, 0 already recorded, 1 to run"
                   -P ${check_cli})
  set_tests_properties(tool_eval_smoke_clean PROPERTIES FIXTURES_SETUP eval_smoke LABELS "tool;eval")
  set_tests_properties(tool_eval_smoke PROPERTIES FIXTURES_REQUIRED eval_smoke LABELS "tool;eval"
                       TIMEOUT 600)
endif()
