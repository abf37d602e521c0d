# Packaging: the library installed into a scratch prefix and found by tests/install/ with
# find_package(vernacopter CONFIG), and pulled into tests/subdirectory/ with add_subdirectory.
# These check packaging, not behaviour: one build (the gcc and release presets) runs them.
if(VERNACOPTER_PACKAGING_TESTS)
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
# The same library pulled into a parent project with add_subdirectory (tests/subdirectory/).
add_test(NAME subdirectory_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/subdirectory_check
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/subdirectory/run.cmake)
set_tests_properties(install_consumer subdirectory_consumer PROPERTIES LABELS "install" TIMEOUT 600)
endif()
