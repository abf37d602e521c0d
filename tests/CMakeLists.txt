# The Boost.Test suites: tests/<area>/<name>.cpp mirrors include/vernacopter/<area>/<name>.hpp (or
# names the concern it tests). New files are picked up without editing this file.
# The Boost suites can be left out of a build (VERNACOPTER_UNIT_TESTS=OFF) that only adds what
# a second compiler checks: CI runs them once, under the sanitizers (see tools/test.sh).
option(VERNACOPTER_UNIT_TESTS "Build and run the Boost.Test suites of tests/<area>/" ON)
if(VERNACOPTER_UNIT_TESTS)
  find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

  add_library(vernacopter_test_main STATIC test_main.cpp)
  target_link_libraries(vernacopter_test_main PUBLIC vernacopter::json vernacopter_warnings
                        Boost::unit_test_framework)
  target_compile_definitions(vernacopter_test_main PUBLIC BOOST_TEST_DYN_LINK
    VERNACOPTER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    VERNACOPTER_SHARE_DIR="${VERNACOPTER_SHARE_DIR}")

  # One executable per area (tests/<area>/*.cpp), built as one translation unit (a unity build):
  # the solver and planner headers are parsed and compiled once per area, not once per file. The
  # areas that run the planner share one executable, test_planning: compiling the planner and
  # solver is most of a test area's build time, so it is paid once for all of them. For that,
  # each file's content lives in a namespace named after it (<area>_<file>_test), and top-level
  # suite names are unique across the tests. Every file is still its own CTest test,
  # <area>_<file>, which runs that file's top-level suites.
  option(VERNACOPTER_UNITY_TESTS "Build each test area as one translation unit" ON)
  set(vernacopter_planning_areas encode plan agent sim viz eval)
  file(GLOB vernacopter_test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  set(vernacopter_test_targets)
  set(vernacopter_suites_seen)
  foreach(dir IN LISTS vernacopter_test_areas)
    get_filename_component(area ${dir} NAME)
    # Fuzz targets are libFuzzer programs, not Boost.Test suites (see fuzz/tests.cmake).
    if(NOT IS_DIRECTORY ${dir} OR area STREQUAL "fuzz")
      continue()
    endif()
    file(GLOB area_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(area STREQUAL "agent" AND NOT TARGET vernacopter_http)
      list(FILTER area_sources EXCLUDE REGEX "/openai\\.cpp$")  # needs libcurl
    endif()
    if(NOT area_sources)
      continue()
    endif()
    set(target test_${area})
    if(area IN_LIST vernacopter_planning_areas)
      set(target test_planning)
    endif()
    list(APPEND vernacopter_test_targets ${target})
    list(APPEND ${target}_sources ${area_sources})
    foreach(src IN LISTS area_sources)
      get_filename_component(file ${src} NAME_WE)
      file(STRINGS ${src} suite_lines REGEX "^BOOST_AUTO_TEST_SUITE\\([a-z_0-9]+\\)")
      if(NOT suite_lines)
        message(FATAL_ERROR "${src}: put its tests in a BOOST_AUTO_TEST_SUITE (ctest runs a file's suites)")
      endif()
      set(suites)
      foreach(line IN LISTS suite_lines)
        string(REGEX REPLACE "^BOOST_AUTO_TEST_SUITE\\(([a-z_0-9]+)\\).*" "\\1" suite "${line}")
        if(suite IN_LIST vernacopter_suites_seen)
          message(FATAL_ERROR "${src}: top-level suite '${suite}' is used by another test file too")
        endif()
        list(APPEND vernacopter_suites_seen ${suite})
        list(APPEND suites ${suite})
      endforeach()
      list(JOIN suites ":" filter)
      add_test(NAME ${area}_${file} COMMAND ${target} --run_test=${filter})
      set_tests_properties(${area}_${file} PROPERTIES LABELS "${area}_${file}")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES vernacopter_test_targets)
  # The longest compiles first (Ninja 1.11 starts ready edges in the order they are defined):
  # the planner's and the solver's suites, then the fuzz program, then the short suites, which
  # fill the cores at the end instead of one long compile ending the build alone.
  function(vernacopter_test_executable target)
    if(TARGET ${target} OR NOT ${target} IN_LIST vernacopter_test_targets)
      return()
    endif()
    add_executable(${target} ${${target}_sources})
    target_link_libraries(${target} PRIVATE vernacopter_test_main)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ${VERNACOPTER_UNITY_TESTS}
                                               UNITY_BUILD_BATCH_SIZE 0)
  endfunction()
  vernacopter_test_executable(test_planning)
  vernacopter_test_executable(test_milp)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)
  foreach(target IN LISTS vernacopter_test_targets)
    vernacopter_test_executable(${target})
  endforeach()
  if(TARGET test_planning AND TARGET vernacopter_http)
    target_link_libraries(test_planning PRIVATE vernacopter::http)
  endif()
  # Under the sanitizers the STL suites build at -O0: they instantiate many formula types and
  # run little (clang 14, ASan+UBSan: 17 CPU s to compile and 13 s to run at -O0, against 49 s
  # and 6 s at -O1). The solver's and planner's suites run long, so they keep -O1.
  if(TARGET test_stl AND CMAKE_CXX_FLAGS MATCHES "sanitize")
    target_compile_options(test_stl PRIVATE -O0)
  endif()
endif()

# ---- the tests that are not one-file suites: tests/<area>/tests.cmake -----------------------
# The tool's end-to-end runs, the fuzz runs, the packaging, browser, docs and Python checks, one
# file per area (what they test). Names they share are set here.
# The pages the tool writes, opened in headless Chromium. What the browser sees does not depend
# on how the tool was compiled, so one build opens them (the gcc and release presets); the sanitize
# build still writes them, under ASan and UBSan.
option(VERNACOPTER_BROWSER_TESTS "Open the HTML pages the tool writes in headless Chromium" ON)
# The install and add_subdirectory consumers check packaging, not behaviour: one build runs them.
option(VERNACOPTER_PACKAGING_TESTS "Install and add_subdirectory consumer tests" ON)
find_package(Python3 COMPONENTS Interpreter)
set(check_cli ${CMAKE_CURRENT_SOURCE_DIR}/stl/check_cli.cmake)  # one tool run, its exit and output
set(milp_cli_check ${CMAKE_CURRENT_SOURCE_DIR}/milp/cli_check.cmake)  # `vernacopter milp` runs
set(milp_data ${CMAKE_CURRENT_SOURCE_DIR}/data/milp)
set(replies ${CMAKE_CURRENT_SOURCE_DIR}/data/replies)
set(specs ${CMAKE_CURRENT_SOURCE_DIR}/data/specs)
set(corpus ${VERNACOPTER_SHARE_DIR}/vernacopter/corpus/vernacopter-transcripts.jsonl)
if(VERNACOPTER_BUILD_TOOLS)
  set(tool -DTOOL=$<TARGET_FILE:vernacopter_cli>)
  # Hostile inputs of the hardening tests (issue 14): input is read no further than its bound
  # plus one byte (a 200 MB reply took 4 GB, and /dev/zero grew forever); directories and
  # symlink loops say what they are.
  set(hardening_dir ${CMAKE_CURRENT_BINARY_DIR}/hardening)
  file(MAKE_DIRECTORY ${hardening_dir}/a_directory.json ${hardening_dir}/a_directory.mps)
  string(REPEAT "x" 70000 padding)
  file(WRITE ${hardening_dir}/big_reply.txt "${padding}\n<F[0,35] inside(goal)>\n")
  string(REPEAT " " 1100000 padding)
  file(WRITE ${hardening_dir}/big_scenario.json "${padding}{}")
  file(CREATE_LINK loop.json ${hardening_dir}/loop.json SYMBOLIC)
endif()
foreach(area install milp stl plan agent eval exports translate sim viz fuzz docs python)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}/tests.cmake)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/extra_tests.cmake)  # blocks not yet filed under an area

# ---- every public header compiles on its own (as Boost.Hana's test/ does) ----------------------
# One generated translation unit per header, holding nothing but its #include: a header that
# uses what it does not include fails here. Off in the gcc preset (it checks the text of the
# headers, not their behaviour, so one build is enough; clang parses them faster).
option(VERNACOPTER_HEADER_CHECK "Compile every public header on its own" ON)
if(VERNACOPTER_HEADER_CHECK)
  file(GLOB_RECURSE vernacopter_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/vernacopter/*.hpp)
  if(NOT TARGET vernacopter_http)  # the HTTP backend's headers need libcurl's target
    list(FILTER vernacopter_headers EXCLUDE REGEX "agent/(openai|curl_api)\\.hpp$")
  endif()
  set(header_check_sources)
  foreach(header IN LISTS vernacopter_headers)
    string(REGEX REPLACE "[/.]" "_" stem ${header})
    set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cpp)
    file(CONFIGURE OUTPUT ${src} CONTENT "#include <${header}>\n")
    list(APPEND header_check_sources ${src})
  endforeach()
  # And all of them in one translation unit: two headers that define the same name in one
  # namespace (two detail::metres did) fail a user who includes both.
  list(TRANSFORM vernacopter_headers PREPEND "#include <" OUTPUT_VARIABLE all_includes)
  list(TRANSFORM all_includes APPEND ">")
  list(JOIN all_includes "\n" all_includes)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/header_check/all_headers.cpp
       CONTENT "${all_includes}\n")
  list(APPEND header_check_sources ${CMAKE_CURRENT_BINARY_DIR}/header_check/all_headers.cpp)
  # Built by a test, not by `all`: its hundred small compiles then run beside the other tests
  # (ctest -j), filling the cores while the long ones run, instead of holding up the build.
  add_library(header_check OBJECT EXCLUDE_FROM_ALL ${header_check_sources})
  target_link_libraries(header_check PRIVATE vernacopter::json vernacopter_warnings)
  # Parsed and checked, not compiled: a third less time, and code generation (sanitizer
  # instrumentation included) tells nothing about whether a header includes what it uses.
  target_compile_options(header_check PRIVATE -fsyntax-only)
  if(TARGET vernacopter_http)
    target_link_libraries(header_check PRIVATE vernacopter::http)
  endif()
  add_test(NAME header_check
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target header_check -j 2)
  set_tests_properties(header_check PROPERTIES LABELS "headers" TIMEOUT 1200 COST 200)
endif()

# ---- the tool's end-to-end scripts that plan for long: run on the non-ASan tool ---------------
# They plan, simulate and evaluate for tens of seconds each under ASan+UBSan: the nine took 102
# CPU s (556 s wall) against the sanitize build's tool and 15 CPU s (127 s) against a g++ -O3
# one, measured one after the other at a load average of 8 to 12. Label "e2e": the gcc preset runs them against its
# -O2 tool; the sanitize preset leaves them out (CMakePresets.json). What stays under the
# sanitizers is a smoke set that runs every subcommand at least once: the `cmake -P` runs of
# check, milp, solve, translate and simulate (stl/, milp/, plan/, translate/, sim/tests.cmake),
# tool_eval_smoke, and the short scripts of plan (fake server: tool_plan_http,
# tool_plan_conversation, tool_plan_faults), export (tool_export) and the error and input
# paths (tool_harden_secrets/json/stdout/messages/diagnosis, tool_errors_*, tool_input_bounds).
# The Boost suites and the fuzz runs cover the library's code under the sanitizers in full.
foreach(test tool_eval_http tool_eval_records tool_simulate_bounds_issue25 tool_margin_issue29
             tool_replan_issue29 tool_harden_values tool_relax_solve tool_relax_plan
             tool_relax_conversation tool_verdicts_issue25)
  if(TEST ${test})
    set_property(TEST ${test} APPEND PROPERTY LABELS e2e)
  endif()
endforeach()

# ---- the long tests first ------------------------------------------------------------------
# A clean build has no timings from earlier runs (CTest's COST), so `ctest -j2` would start
# the long tests wherever they fall and end on one of them alone. These took 20 s or more in
# one of the two CI builds (tools/test.sh); started first, the short ones fill the other slot.
foreach(test tool_plan_replay_corpus install_consumer browser_eval_report browser_flight_viewer
             plan_planner milp_branch_and_bound tool_eval_replay tool_eval_http plan_legs
             fuzz_parse fuzz_model fuzz_scenario fuzz_translate subdirectory_consumer)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES COST 100)
  endif()
endforeach()
