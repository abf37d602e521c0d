# Tests not yet filed under an area. The tests that are not one-file Boost suites live in
# tests/<area>/tests.cmake, one file per area (what they test), included from tests/CMakeLists.txt,
# which also sets the names they share (${tool}, ${check_cli}, ${milp_data}, ...). A block
# appended here (marked with its branch) is moved into its area's file when it is merged.
