# The libFuzzer runs of tests/fuzz/ (the program is defined in fuzz.cmake).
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

# The fuzz target (clang only, always ASan+UBSan like fuzz_parse) starts from the commands of
# the test set, one seed file each, the first byte picking the scene ('0' reach_avoid, '1'
# treasure_hunt, '2' warehouse); 4,000 executions with the grammar's words as a dictionary
# (the feasibility check's flood fill, translate/feasibility.hpp, costs some 40 ms an input under
# ASan: 10,000 ran past the 300 s limit).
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
  vernacopter_fuzz_test(translate 4000 1024 "fuzz;agent" ${fuzz_translate_seeds})
endif()
