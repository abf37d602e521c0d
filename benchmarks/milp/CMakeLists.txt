# The MILP benchmark set's generator (run.sh drives it; not a Google Benchmark program).
add_executable(milp_gen_models gen_models.cpp)
target_link_libraries(milp_gen_models PRIVATE vernacopter::vernacopter vernacopter_warnings)
# GCC 12 false positive (bug 105329) on `"r" + std::to_string(n)` inside model::add_row once
# inlined here; nothing in this program writes out of bounds.
target_compile_options(milp_gen_models PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
add_dependencies(benchmarks milp_gen_models)
