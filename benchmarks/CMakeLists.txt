find_package(benchmark REQUIRED)
file(GLOB vernacopter_benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_target(benchmarks)
foreach(src IN LISTS vernacopter_benchmarks)
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  add_dependencies(benchmarks bench_${name})
  target_link_libraries(bench_${name} PRIVATE vernacopter::json vernacopter_warnings
                        benchmark::benchmark benchmark::benchmark_main)
  target_compile_options(bench_${name} PRIVATE -march=x86-64-v2)
endforeach()

# The MILP solver comparison set (generator for benchmarks/milp/run.sh).
add_subdirectory(milp)
