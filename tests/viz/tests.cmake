# The pictures and pages (viz/) beyond their Boost suites.

# The pages' scripts and styles, share/vernacopter/pages/ (issue 27).
# Every script parses (node --check; nodejs comes with tools/install-deps.sh); that the pages
# get the files' text, embedded or read, is viz_page_assets (tests/viz/page_assets.cpp).
if(Python3_FOUND)
  add_test(NAME page_assets
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/lint_pages.py)
  set_tests_properties(page_assets PROPERTIES LABELS "pages" SKIP_RETURN_CODE 77)
endif()

# The flight viewer shows the replans (issue 29).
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
