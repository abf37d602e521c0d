# Tests not yet filed under an area. The tests that are not one-file Boost suites live in
# tests/<area>/tests.cmake, one file per area (what they test), included from tests/CMakeLists.txt,
# which also sets the names they share (${tool}, ${check_cli}, ${milp_data}, ...). A block
# appended here (marked with its branch) is moved into its area's file when it is merged.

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

# ---- h31v: the pages' scripts and styles, share/vernacopter/pages/ (issue 27) -----------------
# The embedded copy (viz/page_assets.hpp) is what the files give, and every script parses
# (node --check; nodejs comes with tools/install-deps.sh).
if(Python3_FOUND)
  add_test(NAME page_assets
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/embed_assets.py --check --lint)
  set_tests_properties(page_assets PROPERTIES LABELS "pages" SKIP_RETURN_CODE 77)
endif()
