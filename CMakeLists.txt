cmake_minimum_required(VERSION 3.20)
project(vernacopter VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Natural-language drone planning through Signal Temporal Logic")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(VERNACOPTER_BUILD_TESTS "Build the Boost.Test suites" ${PROJECT_IS_TOP_LEVEL})
option(VERNACOPTER_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(VERNACOPTER_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(VERNACOPTER_BUILD_TOOLS "Build the vernacopter command-line program" ${PROJECT_IS_TOP_LEVEL})
option(VERNACOPTER_WITH_HTTP "Build the agent layer (vernacopter::agent: libcurl chat backend, loops)"
       ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_CXX_EXTENSIONS OFF)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

# The library: headers only. Everything that needs a compiled dependency is a separate target.
add_library(vernacopter INTERFACE)
add_library(vernacopter::vernacopter ALIAS vernacopter)
target_compile_features(vernacopter INTERFACE cxx_std_20)
target_include_directories(vernacopter INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vernacopter INTERFACE Eigen3::Eigen Boost::headers)

# Warnings for our own targets only; users of the installed headers choose their own.
add_library(vernacopter_warnings INTERFACE)
target_compile_options(vernacopter_warnings INTERFACE -Wall -Wextra -Wpedantic)

set(VERNACOPTER_SHARE_DIR "${PROJECT_SOURCE_DIR}/share")

# ---- agent layer (issue 11): chat backends, prompts, the VernaCopter loops --------------------
# Headers under include/vernacopter/agent/; only this target pulls in libcurl and nlohmann/json.
if(VERNACOPTER_WITH_HTTP)
  find_package(CURL REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(vernacopter_agent INTERFACE)
  add_library(vernacopter::agent ALIAS vernacopter_agent)
  set_target_properties(vernacopter_agent PROPERTIES EXPORT_NAME agent)
  target_link_libraries(vernacopter_agent INTERFACE vernacopter::vernacopter CURL::libcurl
                        nlohmann_json::nlohmann_json)
  # Code that can do without the HTTP backend (the `plan` command, tests) asks for it by this.
  target_compile_definitions(vernacopter_agent INTERFACE VERNACOPTER_AGENT_HTTP=1)
  install(TARGETS vernacopter_agent EXPORT vernacopterTargets)
endif()
install(DIRECTORY share/vernacopter/prompts DESTINATION ${CMAKE_INSTALL_DATADIR}/vernacopter)
# ---- end agent layer --------------------------------------------------------------------------

if(VERNACOPTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERNACOPTER_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(VERNACOPTER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(VERNACOPTER_BUILD_TOOLS)
  add_subdirectory(tools)
  # `vernacopter plan` (tools/vernacopter/plan.cpp) uses the HTTP backend when it is built.
  if(TARGET vernacopter_agent)
    target_link_libraries(vernacopter_cli PRIVATE vernacopter::agent)
  endif()
endif()

install(TARGETS vernacopter EXPORT vernacopterTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY share/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/vernacopter)
install(EXPORT vernacopterTargets NAMESPACE vernacopter::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vernacopter)
configure_package_config_file(cmake/vernacopterConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vernacopterConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vernacopter)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vernacopterConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/vernacopterConfig.cmake
              ${PROJECT_BINARY_DIR}/vernacopterConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vernacopter)
