# The repository's documents: the README's commands, the layers of docs/architecture.md, the API
# reference.
# Every `vernacopter` command of README.md's sh blocks in one empty scratch directory, in order;
# those that need a model server or take minutes are listed as skipped by the script.
if(VERNACOPTER_BUILD_TOOLS AND Python3_FOUND)
  add_test(NAME readme_commands
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py
                   --tool $<TARGET_FILE:vernacopter_cli> --readme ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(readme_commands PROPERTIES LABELS "readme" TIMEOUT 600)
endif()

# The layers of docs/architecture.md: no header includes a layer above its own (issue 27).
if(Python3_FOUND)
  add_test(NAME layer_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py --self-test
                   --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(layer_check PROPERTIES LABELS "layers")
endif()

# The API reference builds without a warning (issue 27); fails where doxygen is missing.
add_test(NAME api_docs
         COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${PROJECT_BINARY_DIR}/Doxyfile
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/api_docs_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/api_docs.cmake)
set_tests_properties(api_docs PROPERTIES LABELS "docs" TIMEOUT 300)
