# The pictures and pages (viz/) beyond their Boost suites.

# The pages' scripts and styles, share/vernacopter/pages/ (issue 27).
# The embedded copy (viz/page_assets.hpp) is what the files give, and every script parses
# (node --check; nodejs comes with tools/install-deps.sh).
if(Python3_FOUND)
  add_test(NAME page_assets
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/embed_assets.py --check --lint)
  set_tests_properties(page_assets PROPERTIES LABELS "pages" SKIP_RETURN_CODE 77)
endif()
