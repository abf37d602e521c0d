# The libFuzzer program behind every fuzz_* test (tests/fuzz/fuzz_main.cpp; the runs are
# registered in tests/fuzz/tests.cmake). clang only: it needs libFuzzer (Debian libclang-rt-14-dev),
# and is always built with ASan+UBSan. Included by tests/CMakeLists.txt between the long suites
# and the short ones, so that its compile starts early instead of ending the build alone.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()
# One program for the four targets (tests/fuzz/fuzz_main.cpp): the headers they share are
# compiled once. Each CTest run names its target in VERNACOPTER_FUZZ_TARGET.
add_executable(vernacopter_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/parse_fuzz.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scenario_fuzz.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/model_fuzz.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/translate_fuzz.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/transcript_fuzz.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/records_fuzz.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_main.cpp)
target_link_libraries(vernacopter_fuzz PRIVATE vernacopter::json vernacopter_warnings)
target_compile_options(vernacopter_fuzz PRIVATE -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
target_link_options(vernacopter_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
set_target_properties(vernacopter_fuzz PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
