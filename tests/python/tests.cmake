# The Python module (issue 30): pytest, one CTest per file of tests/python/
# Against the build tree's package (PYTHONPATH), the tool's answers on the same input
# (VERNACOPTER_TOOL), and an install of this build (test_installed.py).
if(TARGET vernacopter_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(name ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "python_" name ${name})
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1
            "VERNACOPTER_BUILD_DIR=${PROJECT_BINARY_DIR}"
            "VERNACOPTER_PYTHON_INSTALL_DIR=${VERNACOPTER_PYTHON_INSTALL_DIR}")
    if(TARGET vernacopter_cli)
      list(APPEND env "VERNACOPTER_TOOL=$<TARGET_FILE:vernacopter_cli>")
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "python" TIMEOUT 300 ENVIRONMENT "${env}")
  endforeach()
  # The example script, as a user runs it (it writes a PNG when matplotlib is installed).
  add_test(NAME python_example_quickstart
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/quickstart.py
                   --save ${CMAKE_CURRENT_BINARY_DIR}/quickstart.png)
  set_tests_properties(python_example_quickstart PROPERTIES LABELS "python;example" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    PASS_REGULAR_EXPRESSION "status: satisfied, robustness [0-9.]+ m, goal-reaching True, collision-free True")
  # pyproject.toml's in-tree backend through pip (a full build of the module, minutes): skipped,
  # saying why, where the interpreter has no pip.
  if(VERNACOPTER_PACKAGING_TESTS)
    add_test(NAME python_pip_wheel
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_wheel.py
                     --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/pip_wheel)
    set_tests_properties(python_pip_wheel PROPERTIES LABELS "python;install" TIMEOUT 3000
                         SKIP_RETURN_CODE 77)
  endif()
endif()
