# `vernacopter translate`, the offline translator (issue 12; its fuzz run is in
# tests/fuzz/tests.cmake), and its test sets (issue 26).
if(VERNACOPTER_BUILD_TOOLS)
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
  # A task that cannot be flown keeps its spec (plan offers the nearest plan) and says why.
  add_test(NAME tool_translate_infeasible_text
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=translate|--scenario|reach_avoid|Reach the goal in 10 seconds."
                   "-DEXPECT_STDOUT=This cannot be flown as asked: 'goal' is 7.6 m from the start along x, and at 0.5 m/s the drone flies at most 4.9 m along an axis by 10 s.\n<F\\[0s,9.8s\\] inside\\(goal\\)>\n$"
                   -P ${check_cli})
  add_test(NAME tool_translate_infeasible_json
           COMMAND ${CMAKE_COMMAND} ${tool} -DEXPECT_EXIT=0
                   "-DARGS=translate|--scenario|depot|--json|never leave the hall, avoid the walls and the gate, and go to pad F"
                   "-DEXPECT_STDOUT=\"infeasible\":\"'pad_f' cannot be reached at all keeping clear of 'wall_low', 'wall_high', 'gate' and staying in 'hall'\".*\"refused\":false,\"spec\":\"F\\[0s,80s\\] inside\\(pad_f\\)"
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

# The translator's test sets are well formed (issue 26).
# Every row of tests/data/translate/*.tsv: three fields, a known scene, an intended spec that
# parses there, no command twice (the feasibility of each intent, by a solve, is checked by hand:
# `check_set.py --tool build/release/tools/vernacopter --jobs 2`, 3.5 min).
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME translate_sets_parse
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/data/translate/check_set.py
                   --tool $<TARGET_FILE:vernacopter_cli> --no-solve)
  set_tests_properties(translate_sets_parse PROPERTIES LABELS "data" TIMEOUT 300)
endif()
