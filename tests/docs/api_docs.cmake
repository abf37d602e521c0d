# The API reference builds without a warning (a CTest, cmake -P):
#   -DDOXYGEN=path -DDOXYFILE=BUILD/Doxyfile -DWORK_DIR=dir
# First it proves that a warning fails it: the same settings (@INCLUDE of DOXYFILE) over a
# header with a broken reference must exit non-zero. Without doxygen it fails, saying so: the
# reference cannot be checked (tools/install-deps.sh installs it; CI runs it).
if(NOT DOXYGEN)
  message(FATAL_ERROR "doxygen is not installed (tools/install-deps.sh, or apt-get install doxygen)")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(WRITE "${WORK_DIR}/broken.hpp" "/// Adds; see \\ref no_such_page.\nint add(int x);\n")
file(WRITE "${WORK_DIR}/Doxyfile" "@INCLUDE = ${DOXYFILE}\nINPUT = ${WORK_DIR}/broken.hpp\n"
           "USE_MDFILE_AS_MAINPAGE =\nOUTPUT_DIRECTORY = ${WORK_DIR}/out\n")
execute_process(COMMAND "${DOXYGEN}" "${WORK_DIR}/Doxyfile" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no_such_page")
  message(FATAL_ERROR "self-test: a broken \\ref did not fail doxygen (exit ${rc}):\n${err}")
endif()
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen warned (exit ${rc}): every warning fails the reference")
endif()
